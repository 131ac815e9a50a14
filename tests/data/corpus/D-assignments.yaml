# Corpus D: PID and PD gain sets (numbers and expressions in ζ, ω_n): names in any order and
# spelling, dicts, table-like forms, LaTeX, pt decimal commas, missing, extra and wrong gains.
# Labelled by someone who has not read the grader; accept = full credit.
category: assignments
items:
  - id: D-assignments-001
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 3'
    accept: true
    why: 'all three gains'
  - id: D-assignments-002
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K_P=12; K_I=8; K_D=3'
    accept: true
    why: 'pt semicolons'
  - id: D-assignments-003
    lang: en
    medium: notebook
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: '{''Kp'': 12, ''Ki'': 8, ''Kd'': 3}'
    accept: true
    why: 'a Python dict'
  - id: D-assignments-004
    lang: pt
    medium: notebook
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: '{"K_P": 12, "K_I": 8, "K_D": 3}'
    accept: true
    why: 'a dict with double quotes'
  - id: D-assignments-005
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp 12 Ki 8 Kd 3'
    accept: true
    why: 'table-like: each name followed by its value'
  - id: D-assignments-006
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp: 12, Ki: 8, Kd: 3'
    accept: true
    why: 'colons instead of ='
  - id: D-assignments-007
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kd = 3, Kp = 12, Ki = 8'
    accept: true
    why: 'another order'
  - id: D-assignments-008
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Kd = 3'
    accept: false
    why: 'K_I missing'
  - id: D-assignments-009
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 3, Ti = 2'
    accept: false
    why: 'an extra value that is wrong: T_i = K_P/K_I = 1.5'
  - id: D-assignments-010
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 3, Ti = 1,5'
    accept: true
    why: 'the extra integral time T_i = K_P/K_I = 1.5 is right and consistent'
  - id: D-assignments-011
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 4, Kd = 3'
    accept: false
    why: 'one wrong value'
  - id: D-assignments-012
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'KP = 12,0; KI = 8,0; KD = 3,0'
    accept: true
    why: 'pt decimal commas equal to the integers'
  - id: D-assignments-013
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K_{P} = 12, K_{I} = 8, K_{D} = 3'
    accept: true
    why: 'LaTeX subscripts in Moodle'
  - id: D-assignments-014
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K_P = 12 \quad K_I = 8 \quad K_D = 3'
    accept: true
    why: 'LaTeX \quad as separators'
  - id: D-assignments-015
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'kp=12 ki=8 kd=3'
    accept: true
    why: 'spaces only between assignments'
  - id: D-assignments-016
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K_P = 12 e K_I = 8 e K_D = 3'
    accept: true
    why: 'pt ''e'''
  - id: D-assignments-017
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8 and Kd = 3'
    accept: true
    why: '''and'''
  - id: D-assignments-018
    lang: en
    medium: notebook
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: "Kp = 12\nKi = 8\nKd = 3"
    accept: true
    why: 'one per line'
  - id: D-assignments-019
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 8, Ki = 12, Kd = 3'
    accept: false
    why: 'K_P and K_I swapped'
  - id: D-assignments-020
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = -3'
    accept: false
    why: 'wrong sign'
  - id: D-assignments-021
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'P = 12, I = 8, D = 3'
    accept: true
    why: 'P, I, D for the three gains of a PID: unmistakable in context'
  - id: D-assignments-022
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K_p = 12, K_i = 8, K_d = 3'
    accept: true
    why: 'lower-case subscripts'
  - id: D-assignments-023
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 24/2, Ki = 8, Kd = 3'
    accept: true
    why: '24/2 = 12'
  - id: D-assignments-024
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12.0, Ki = 8.00, Kd = 3.0'
    accept: true
    why: 'decimals equal to the exact values'
  - id: D-assignments-025
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp=12,Ki=8,Kd=3'
    accept: true
    why: 'no spaces'
  - id: D-assignments-026
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp=12,Ki=8,Kd=3'
    accept: true
    why: 'no spaces; no digit-comma-digit'
  - id: D-assignments-027
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 3'
    accept: true
    why: 'commas in pt between assignments'
  - id: D-assignments-028
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'K(s) = 12 + 8/s + 3s'
    accept: true
    why: 'the controller written out: the three gains read off unambiguously'
  - id: D-assignments-029
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12; Ki = 8; Kd = 3.'
    accept: true
    why: 'trailing full stop'
  - id: D-assignments-030
    lang: en
    medium: notebook
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: "Kp  Ki  Kd\n12  8  3"
    accept: true
    why: 'a two-line table with a header'
  - id: D-assignments-031
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 5'
    accept: false
    why: 'plant damping not subtracted (partial credit only)'
  - id: D-assignments-032
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8'
    accept: false
    why: 'K_D missing'
  - id: D-assignments-033
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 1/(s^2 + 2s) é controlada por um PID K(s) = K_P + K_I/s + K_D s em realimentação unitária. Encontre os ganhos que colocam os polos de malha fechada em -1 e -2 ± 2j (responda como K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = Ki = 12, Kd = 3'
    accept: false
    why: 'chain gives K_I = 12: wrong'
  - id: D-assignments-034
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "12", "K_I": "8", "K_D": "3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 1/(s^2 + 2s) is controlled by a PID K(s) = K_P + K_I/s + K_D s in unity feedback. Find the gains that place the closed-loop poles at -1 and -2 ± 2j (answer as K_P = …, K_I = …, K_D = …).", "mistakes": [{"expected": {"K_P": "12", "K_I": "8", "K_D": "5"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_D deve descontar o coeficiente 2 da planta.", "en": "K_D must subtract the plant's coefficient 2."}}], "id": "D-assignments.pid"}
    answer: 'Kp = 12, Ki = 8, Kd = 3 (poles at -1, -2 ± 2j)'
    accept: true
    why: 'a correct remark in parentheses'
  - id: D-assignments-035
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 2/(s^2 + s) é controlada por um PID em realimentação unitária. Encontre K_P, K_I e K_D para que o polinômio característico seja (s + 2)(s^2 + 2s + 5) (responda como K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'K_P = 4,5; K_I = 5; K_D = 1,5'
    accept: true
    why: 'pt decimal commas, ; separators'
  - id: D-assignments-036
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 9/2, Ki = 5, Kd = 3/2'
    accept: true
    why: 'exact'
  - id: D-assignments-037
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 4.5, Ki = 5, Kd = 1.5'
    accept: true
    why: 'decimals equal to the exact values'
  - id: D-assignments-038
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 2/(s^2 + s) é controlada por um PID em realimentação unitária. Encontre K_P, K_I e K_D para que o polinômio característico seja (s + 2)(s^2 + 2s + 5) (responda como K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'K_P = 4,5, K_I = 5, K_D = 1,5'
    accept: true
    why: 'pt decimal commas with , separators: 1,5 has no space, each name takes one value, one reading'
  - id: D-assignments-039
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 2/(s^2 + s) é controlada por um PID em realimentação unitária. Encontre K_P, K_I e K_D para que o polinômio característico seja (s + 2)(s^2 + 2s + 5) (responda como K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 4.5; Ki = 5; Kd = 1.5'
    accept: true
    why: 'decimal points on a pt sheet'
  - id: D-assignments-040
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 4.50, Ki = 5.00, Kd = 1.50'
    accept: true
    why: 'trailing zeros'
  - id: D-assignments-041
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 2/(s^2 + s) é controlada por um PID em realimentação unitária. Encontre K_P, K_I e K_D para que o polinômio característico seja (s + 2)(s^2 + 2s + 5) (responda como K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 4; Ki = 5; Kd = 1,5'
    accept: false
    why: 'K_P wrong'
  - id: D-assignments-042
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 4.5, Ki = 5, Kd = 1.6'
    accept: false
    why: 'K_D wrong'
  - id: D-assignments-043
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 2/(s^2 + s) é controlada por um PID em realimentação unitária. Encontre K_P, K_I e K_D para que o polinômio característico seja (s + 2)(s^2 + 2s + 5) (responda como K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 9/2 = 4,5; Ki = 5; Kd = 3/2 = 1,5'
    accept: true
    why: '= chains of equal values'
  - id: D-assignments-044
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: 'Kp = 9, Ki = 10, Kd = 3'
    accept: false
    why: 'forgot to divide by the plant gain 2'
  - id: D-assignments-045
    lang: en
    medium: notebook
    spec: {"type": "assignments", "expected": {"K_P": "9/2", "K_I": "5", "K_D": "3/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 2/(s^2 + s) is controlled by a PID in unity feedback. Find K_P, K_I and K_D so that the characteristic polynomial is (s + 2)(s^2 + 2s + 5) (answer as K_P = …, K_I = …, K_D = …).", "id": "D-assignments.pid-frac"}
    answer: '{''Kp'': 4.5, ''Ki'': 5, ''Kd'': 1.5}'
    accept: true
    why: 'dict'
  - id: D-assignments-046
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'K_P = 25, K_D = 2.5'
    accept: true
    why: 'both gains'
  - id: D-assignments-047
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp=25 e Kd=2,5'
    accept: true
    why: 'pt ''e'', decimal comma'
  - id: D-assignments-048
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'K_D = 5/2, K_P = 25'
    accept: true
    why: 'another order'
  - id: D-assignments-049
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 25, Kd = 11/4'
    accept: false
    why: 'K_D wrong (partial credit only)'
  - id: D-assignments-050
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 5/2, Kd = 5/2'
    accept: false
    why: 'K_P wrong'
  - id: D-assignments-051
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'K_P = 25; K_D = 2,5; K_I = 0'
    accept: true
    why: 'K_I = 0 is true of a PD and adds nothing wrong'
  - id: D-assignments-052
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 25, Kd = 2.50'
    accept: true
    why: 'trailing zero'
  - id: D-assignments-053
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 25,0; Kd = 2,5'
    accept: true
    why: 'pt decimals'
  - id: D-assignments-054
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 100, Kd = 10'
    accept: false
    why: 'the notes'' formulas K_P = ω_n², K_D = 2ζω_n − 1 hold only for 1/(s^2 + s), not for this plant with b = 4'
  - id: D-assignments-055
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 25'
    accept: false
    why: 'K_D missing'
  - id: D-assignments-056
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "The plant P(s) = 4/(s^2 + s) is controlled by a PD K(s) = K_P + K_D s in unity feedback, for ζ = 11/20 and ω_n = 10 rad/s. Find the gains K_P and K_D (answer as K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'Kp = 25, Kd = 2.5, Ki = 1'
    accept: false
    why: 'an extra integral gain that a PD does not have'
  - id: D-assignments-057
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "25", "K_D": "5/2"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D"}, "points": 2, "title": "A planta P(s) = 4/(s^2 + s) é controlada por um PD K(s) = K_P + K_D s em realimentação unitária, para ζ = 11/20 e ω_n = 10 rad/s. Encontre os ganhos K_P e K_D (responda como K_P = …, K_D = …).", "mistakes": [{"expected": {"K_P": "25", "K_D": "11/4"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}, {"expected": {"K_P": "5/2", "K_D": "5/2"}, "note": "mistake:kp-not-squared", "score": 0.5, "feedback": {"pt": "K_D está certo, K_P não.", "en": "K_D is right, K_P is not."}}], "id": "D-assignments.pd"}
    answer: 'K_D = 2,5 ; K_P = 25 .'
    accept: true
    why: 'spaces before ; and .'
  - id: D-assignments-058
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) with K(s) = K_P + K_D s; the characteristic polynomial should be s^2 + 2ζω_n s + ω_n^2. In terms of ζ and ω_n, find K_P and K_D (answer as K_P = …, K_D = …, using zeta and omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'K_P = ωn² − 3, K_D = 2ζωn − 3'
    accept: true
    why: 'both'
  - id: D-assignments-059
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) com K(s) = K_P + K_D s; o polinômio característico deve ser s^2 + 2ζω_n s + ω_n^2. Em função de ζ e ω_n, encontre K_P e K_D (responda como K_P = …, K_D = …, usando zeta e omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'Kp = wn^2 - 3; Kd = 2*zeta*wn - 3'
    accept: true
    why: 'typed'
  - id: D-assignments-060
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) with K(s) = K_P + K_D s; the characteristic polynomial should be s^2 + 2ζω_n s + ω_n^2. In terms of ζ and ω_n, find K_P and K_D (answer as K_P = …, K_D = …, using zeta and omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'K_D = 2\zeta\omega_n - 3, K_P = \omega_n^2 - 3'
    accept: true
    why: 'LaTeX'
  - id: D-assignments-061
    lang: pt
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) com K(s) = K_P + K_D s; o polinômio característico deve ser s^2 + 2ζω_n s + ω_n^2. Em função de ζ e ω_n, encontre K_P e K_D (responda como K_P = …, K_D = …, usando zeta e omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'Kp = wn^2 - 3, Kd = 2 zeta wn'
    accept: false
    why: 'K_D without subtracting 3'
  - id: D-assignments-062
    lang: en
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) with K(s) = K_P + K_D s; the characteristic polynomial should be s^2 + 2ζω_n s + ω_n^2. In terms of ζ and ω_n, find K_P and K_D (answer as K_P = …, K_D = …, using zeta and omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'K_P = ωn² − 3, K_D = 2ζωn − 3.'
    accept: true
    why: 'trailing period'
  - id: D-assignments-063
    lang: pt
    medium: paper
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) com K(s) = K_P + K_D s; o polinômio característico deve ser s^2 + 2ζω_n s + ω_n^2. Em função de ζ e ω_n, encontre K_P e K_D (responda como K_P = …, K_D = …, usando zeta e omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'K_P = ω_n² - 3 e K_D = 2ζω_n - 3'
    accept: true
    why: 'pt ''e'''
  - id: D-assignments-064
    lang: en
    medium: moodle
    spec: {"type": "assignments", "expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta - 3"}, "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Kd": "K_D", "kd": "K_D", "K_d": "K_D", "KD": "K_D", "k_d": "K_D", "kD": "K_D", "k_D": "K_D", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 1/(s^2 + 3s + 3) with K(s) = K_P + K_D s; the characteristic polynomial should be s^2 + 2ζω_n s + ω_n^2. In terms of ζ and ω_n, find K_P and K_D (answer as K_P = …, K_D = …, using zeta and omega_n).", "mistakes": [{"expected": {"K_P": "omega_n**2 - 3", "K_D": "2*omega_n*zeta"}, "note": "mistake:kd-without-a1", "score": 0.5, "feedback": {"pt": "K_P está certo, K_D não.", "en": "K_P is right, K_D is not."}}], "id": "D-assignments.pd-sym"}
    answer: 'Kp = wn^2 + 3, Kd = 2*zeta*wn + 3'
    accept: false
    why: 'signs'
