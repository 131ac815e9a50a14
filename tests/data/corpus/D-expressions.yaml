# Corpus D: symbolic expressions in the spec's names (error formulas, PD gains in ζ, ω_n,
# disturbance approximations), Greek letters and their spellings, LaTeX, two-reading forms.
# Labelled by someone who has not read the grader; accept = full credit.
category: expressions
items:
  - id: D-expressions-001
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/(1+K_p)'
    accept: true
    why: 'the formula'
  - id: D-expressions-002
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'e_ss = A/(1+Kp)'
    accept: true
    why: 'left side e_ss =, Kp for K_p'
  - id: D-expressions-003
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/(1 + Kp)'
    accept: true
    why: 'Kp spelling'
  - id: D-expressions-004
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/1+Kp'
    accept: false
    why: 'without parentheses this is A + Kp'
  - id: D-expressions-005
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/Kp'
    accept: false
    why: '1/K_p instead of 1/(1 + K_p)'
  - id: D-expressions-006
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: '1/(1+Kp)'
    accept: false
    why: 'amplitude A missing (unit step only)'
  - id: D-expressions-007
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/(1 − K_p)'
    accept: false
    why: 'wrong sign'
  - id: D-expressions-008
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: '\frac{A}{1+K_p}'
    accept: true
    why: 'LaTeX typed in Moodle'
  - id: D-expressions-009
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A·(1+K_p)^-1'
    accept: true
    why: 'middle dot and a negative power'
  - id: D-expressions-010
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A(1+Kp)⁻¹'
    accept: true
    why: 'superscript -1'
  - id: D-expressions-011
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "A type-0 loop gets a step of amplitude A. Write e_ss in terms of A and the position error constant K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/(K_p+1)'
    accept: true
    why: 'terms swapped'
  - id: D-expressions-012
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "A/(1 + K_p)", "names": ["A", "K_p"], "points": 1, "title": "Uma malha de tipo 0 recebe um degrau de amplitude A. Escreva e_ss em função de A e da constante de erro de posição K_p.", "mistakes": [{"expected": "A/K_p", "note": "mistake:one-over-kp", "score": 0, "feedback": {"pt": "Para o degrau, e_ss = A/(1 + K_p), não A/K_p.", "en": "For a step, e_ss = A/(1 + K_p), not A/K_p."}}], "id": "D-expressions.ess-step"}
    answer: 'A/(1+kp)'
    accept: true
    why: 'lower-case spelling of K_p'
  - id: D-expressions-013
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: 'K_D = 2*zeta*wn - 1'
    accept: true
    why: 'name = value, wn for omega_n'
  - id: D-expressions-014
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ζωn - 1'
    accept: true
    why: 'Greek letters, ωn'
  - id: D-expressions-015
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2\zeta\omega_n - 1'
    accept: true
    why: 'LaTeX in Moodle'
  - id: D-expressions-016
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2 zeta omega_n - 1'
    accept: true
    why: 'spaces for products'
  - id: D-expressions-017
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2*ζ*ω_n − 1'
    accept: true
    why: 'unicode minus'
  - id: D-expressions-018
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ζω_n - 1'
    accept: true
    why: 'ω_n'
  - id: D-expressions-019
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2*xi*wn - 1'
    accept: true
    why: 'xi is a usual spelling of the damping ratio'
  - id: D-expressions-020
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ζωn + 1'
    accept: false
    why: 'wrong sign of the plant term'
  - id: D-expressions-021
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ζωn'
    accept: false
    why: 'plant damping not subtracted'
  - id: D-expressions-022
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: 'ζωn - 1'
    accept: false
    why: 'factor 2 missing'
  - id: D-expressions-023
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ζ/ωn - 1'
    accept: false
    why: 'divides instead of multiplying'
  - id: D-expressions-024
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '-1 + 2 zeta wn'
    accept: true
    why: 'other order'
  - id: D-expressions-025
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2zetawn - 1'
    accept: true
    why: 'names run together; only one split (zeta·wn)'
  - id: D-expressions-026
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2·ζ·ωₙ − 1'
    accept: true
    why: 'middle dots, subscript n'
  - id: D-expressions-027
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the notes' plant 1/(s^2 + s) with a PD, write K_D in terms of ζ and ω_n (using zeta and omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2ξωn - 1'
    accept: true
    why: 'ξ for ζ'
  - id: D-expressions-028
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a planta das notas 1/(s^2 + s) com um PD, escreva K_D em função de ζ e ω_n (usando zeta e omega_n).", "mistakes": [{"expected": "2*zeta*omega_n", "note": "mistake:kd-without-a1", "score": 0, "feedback": {"pt": "Desconte o amortecimento próprio da planta.", "en": "Subtract the plant's own damping."}}], "id": "D-expressions.kd"}
    answer: '2*zeta*w_n-1'
    accept: true
    why: 'w_n'
  - id: D-expressions-029
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'wn^2'
    accept: true
    why: 'wn'
  - id: D-expressions-030
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'ω_n²'
    accept: true
    why: 'superscript'
  - id: D-expressions-031
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'omega_n^2'
    accept: true
    why: 'full name'
  - id: D-expressions-032
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: '\omega_n^2'
    accept: true
    why: 'LaTeX'
  - id: D-expressions-033
    lang: en
    medium: notebook
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'wn**2'
    accept: true
    why: 'Python power'
  - id: D-expressions-034
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'ωn^2'
    accept: true
    why: 'ωn'
  - id: D-expressions-035
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'wn2'
    accept: false
    why: 'two readings: wn² or a name wn2'
  - id: D-expressions-036
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: '2wn'
    accept: false
    why: 'wrong'
  - id: D-expressions-037
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'wn'
    accept: false
    why: 'not squared'
  - id: D-expressions-038
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: '(ωn)^2'
    accept: true
    why: 'parentheses'
  - id: D-expressions-039
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For the same plant 1/(s^2 + s), write K_P in terms of ζ and ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: '\omega_n^{2}'
    accept: true
    why: 'LaTeX braces'
  - id: D-expressions-040
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para a mesma planta 1/(s^2 + s), escreva K_P em função de ζ e ω_n.", "mistakes": [{"expected": "omega_n", "note": "mistake:kp-not-squared", "score": 0, "feedback": {"pt": "O termo independente é ω_n², não ω_n.", "en": "The constant term is ω_n², not ω_n."}}], "id": "D-expressions.kp"}
    answer: 'K_P = ω_n²'
    accept: true
    why: 'name = value'
  - id: D-expressions-041
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) com um PD que coloca os polos em s^2 + 2ζω_n s + ω_n^2. Escrevendo T(s) = β T_m(s) + s α T_m(s), quanto vale α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '(2ζωn − 3)/ωn²'
    accept: true
    why: 'the formula'
  - id: D-expressions-042
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) with a PD placing the poles at s^2 + 2ζω_n s + ω_n^2. Writing T(s) = β T_m(s) + s α T_m(s), what is α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '(2*zeta*wn - 3)/wn^2'
    accept: true
    why: 'typed'
  - id: D-expressions-043
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) with a PD placing the poles at s^2 + 2ζω_n s + ω_n^2. Writing T(s) = β T_m(s) + s α T_m(s), what is α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '2ζ/ωn − 3/ωn²'
    accept: true
    why: 'split into two terms, equal'
  - id: D-expressions-044
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) com um PD que coloca os polos em s^2 + 2ζω_n s + ω_n^2. Escrevendo T(s) = β T_m(s) + s α T_m(s), quanto vale α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '2ζωn − 3/ωn²'
    accept: false
    why: 'parentheses lost: only the 3 is divided'
  - id: D-expressions-045
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) com um PD que coloca os polos em s^2 + 2ζω_n s + ω_n^2. Escrevendo T(s) = β T_m(s) + s α T_m(s), quanto vale α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '\frac{2\zeta\omega_n - 3}{\omega_n^2}'
    accept: true
    why: 'LaTeX fraction'
  - id: D-expressions-046
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) with a PD placing the poles at s^2 + 2ζω_n s + ω_n^2. Writing T(s) = β T_m(s) + s α T_m(s), what is α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '2zeta/wn - 3/wn^2'
    accept: true
    why: 'typed, equal'
  - id: D-expressions-047
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) com um PD que coloca os polos em s^2 + 2ζω_n s + ω_n^2. Escrevendo T(s) = β T_m(s) + s α T_m(s), quanto vale α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '(2ζωn − 3)ωn⁻²'
    accept: true
    why: 'negative superscript power'
  - id: D-expressions-048
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) with a PD placing the poles at s^2 + 2ζω_n s + ω_n^2. Writing T(s) = β T_m(s) + s α T_m(s), what is α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '2ζ/ωn'
    accept: false
    why: 'notes'' plant formula'
  - id: D-expressions-049
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "(2*omega_n*zeta - 3)/omega_n**2", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "P(s) = 1/(s^2 + 3s + 3) with a PD placing the poles at s^2 + 2ζω_n s + ω_n^2. Writing T(s) = β T_m(s) + s α T_m(s), what is α?", "mistakes": [{"expected": "2*zeta/omega_n", "note": "mistake:alpha-notes-plant", "score": 0, "feedback": {"pt": "Essa é a fórmula da planta das notas.", "en": "That is the formula for the notes' plant."}}], "id": "D-expressions.alpha"}
    answer: '(2ζωn − 3)/ωn'
    accept: false
    why: 'not squared'
  - id: D-expressions-050
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) com um PI K_P + K_I/s em realimentação unitária. Qual é o e_ss para uma rampa unitária (supondo a malha estável)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: 'ωn²/(5K_I)'
    accept: true
    why: 'the formula'
  - id: D-expressions-051
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) with a PI K_P + K_I/s in unity feedback. What is e_ss to a unit ramp (assuming a stable loop)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: 'wn^2/(5*Ki)'
    accept: true
    why: 'typed with Ki'
  - id: D-expressions-052
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) with a PI K_P + K_I/s in unity feedback. What is e_ss to a unit ramp (assuming a stable loop)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: 'wn^2/5Ki'
    accept: false
    why: 'two readings: (wn^2/5)·Ki or wn^2/(5 Ki)'
  - id: D-expressions-053
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) com um PI K_P + K_I/s em realimentação unitária. Qual é o e_ss para uma rampa unitária (supondo a malha estável)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: '1/Kv = ωn²/(5 KI)'
    accept: true
    why: 'chain 1/Kv = value; the value is right'
  - id: D-expressions-054
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) com um PI K_P + K_I/s em realimentação unitária. Qual é o e_ss para uma rampa unitária (supondo a malha estável)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: '0,2ωn²/K_I'
    accept: true
    why: 'pt decimal 0,2 = 1/5 exactly'
  - id: D-expressions-055
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) with a PI K_P + K_I/s in unity feedback. What is e_ss to a unit ramp (assuming a stable loop)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: '0.2*wn^2/Ki'
    accept: true
    why: '0.2 = 1/5 exactly'
  - id: D-expressions-056
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) com um PI K_P + K_I/s em realimentação unitária. Qual é o e_ss para uma rampa unitária (supondo a malha estável)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: '5K_I/ωn²'
    accept: false
    why: 'this is K_v'
  - id: D-expressions-057
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) with a PI K_P + K_I/s in unity feedback. What is e_ss to a unit ramp (assuming a stable loop)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: '1/K_I'
    accept: false
    why: 'plant gain and ω_n² missing'
  - id: D-expressions-058
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n**2/(5*K_I)", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 2, "title": "P(s) = 5/(s^2 + 2ζω_n s + ω_n^2) com um PI K_P + K_I/s em realimentação unitária. Qual é o e_ss para uma rampa unitária (supondo a malha estável)?", "mistakes": [{"expected": "5*K_I/omega_n**2", "note": "mistake:kv-not-inverted", "score": 0, "feedback": {"pt": "Isso é K_v; e_ss = 1/K_v.", "en": "That is K_v; e_ss = 1/K_v."}}], "id": "D-expressions.ess-ramp-pi"}
    answer: 'e_ss = wn^2/(5*K_I)'
    accept: true
    why: 'e_ss = before'
  - id: D-expressions-059
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Write the settling time t_s (2 % criterion) of T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) in terms of ζ and ω_n.", "id": "D-expressions.ts"}
    answer: '4/(ζωn)'
    accept: true
    why: 'the formula'
  - id: D-expressions-060
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Escreva o tempo de acomodação t_s (critério de 2 %) de T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) em função de ζ e ω_n.", "id": "D-expressions.ts"}
    answer: '4/ζωn'
    accept: false
    why: 'two readings: 4/(ζωn) or (4/ζ)·ωn'
  - id: D-expressions-061
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Write the settling time t_s (2 % criterion) of T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) in terms of ζ and ω_n.", "id": "D-expressions.ts"}
    answer: '4/(zeta*wn)'
    accept: true
    why: 'typed'
  - id: D-expressions-062
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Escreva o tempo de acomodação t_s (critério de 2 %) de T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) em função de ζ e ω_n.", "id": "D-expressions.ts"}
    answer: 't_s = 4/(ζ·ω_n)'
    accept: true
    why: 't_s = before'
  - id: D-expressions-063
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Write the settling time t_s (2 % criterion) of T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) in terms of ζ and ω_n.", "id": "D-expressions.ts"}
    answer: '4/zeta/wn'
    accept: true
    why: 'left-associative division, one reading'
  - id: D-expressions-064
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Escreva o tempo de acomodação t_s (critério de 2 %) de T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) em função de ζ e ω_n.", "id": "D-expressions.ts"}
    answer: '4(ζωn)^-1'
    accept: true
    why: 'negative power'
  - id: D-expressions-065
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Write the settling time t_s (2 % criterion) of T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) in terms of ζ and ω_n.", "id": "D-expressions.ts"}
    answer: '4/ζ*ωn'
    accept: false
    why: 'by precedence (4/ζ)·ωn: wrong'
  - id: D-expressions-066
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Escreva o tempo de acomodação t_s (critério de 2 %) de T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) em função de ζ e ω_n.", "id": "D-expressions.ts"}
    answer: '3/(ζωn)'
    accept: false
    why: '5 % criterion'
  - id: D-expressions-067
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "4/(zeta*omega_n)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Write the settling time t_s (2 % criterion) of T_m(s) = ω_n^2/(s^2 + 2ζω_n s + ω_n^2) in terms of ζ and ω_n.", "id": "D-expressions.ts"}
    answer: '\frac{4}{\zeta\omega_n}'
    accept: true
    why: 'LaTeX'
  - id: D-expressions-068
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For G(s) = ω_n^2/(s(s + 2ζω_n)) in unity feedback, what is the velocity error constant K_v?", "id": "D-expressions.kv"}
    answer: 'ωn/(2ζ)'
    accept: true
    why: 'the formula'
  - id: D-expressions-069
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para G(s) = ω_n^2/(s(s + 2ζω_n)) em realimentação unitária, qual é a constante de erro de velocidade K_v?", "id": "D-expressions.kv"}
    answer: 'ωn/2ζ'
    accept: false
    why: 'two readings: ωn/(2ζ) or (ωn/2)·ζ'
  - id: D-expressions-070
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For G(s) = ω_n^2/(s(s + 2ζω_n)) in unity feedback, what is the velocity error constant K_v?", "id": "D-expressions.kv"}
    answer: 'wn/2/zeta'
    accept: true
    why: 'left-associative, one reading'
  - id: D-expressions-071
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para G(s) = ω_n^2/(s(s + 2ζω_n)) em realimentação unitária, qual é a constante de erro de velocidade K_v?", "id": "D-expressions.kv"}
    answer: '0,5*wn/zeta'
    accept: true
    why: 'pt decimal 0,5 exact'
  - id: D-expressions-072
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For G(s) = ω_n^2/(s(s + 2ζω_n)) in unity feedback, what is the velocity error constant K_v?", "id": "D-expressions.kv"}
    answer: 'wn/(2*zeta)'
    accept: true
    why: 'typed'
  - id: D-expressions-073
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para G(s) = ω_n^2/(s(s + 2ζω_n)) em realimentação unitária, qual é a constante de erro de velocidade K_v?", "id": "D-expressions.kv"}
    answer: '2ζ/ωn'
    accept: false
    why: 'inverted: that is e_ss to a ramp'
  - id: D-expressions-074
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "For G(s) = ω_n^2/(s(s + 2ζω_n)) in unity feedback, what is the velocity error constant K_v?", "id": "D-expressions.kv"}
    answer: 'ω_n/2*ζ'
    accept: false
    why: 'by precedence ω_n·ζ/2: wrong'
  - id: D-expressions-075
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "omega_n/(2*zeta)", "names": ["zeta", "omega_n"], "aliases": {"w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Para G(s) = ω_n^2/(s(s + 2ζω_n)) em realimentação unitária, qual é a constante de erro de velocidade K_v?", "id": "D-expressions.kv"}
    answer: 'K_v = ω_n/(2ζ)'
    accept: true
    why: 'name = value'
  - id: D-expressions-076
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "For G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) in unity feedback, what is K_v in terms of ζ?", "id": "D-expressions.kv-wn1"}
    answer: '1/2zeta'
    accept: false
    why: 'two readings: 1/(2ζ) or ζ/2'
  - id: D-expressions-077
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "Para G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) em realimentação unitária, quanto vale K_v em função de ζ?", "id": "D-expressions.kv-wn1"}
    answer: '1/(2ζ)'
    accept: true
    why: 'the formula'
  - id: D-expressions-078
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "For G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) in unity feedback, what is K_v in terms of ζ?", "id": "D-expressions.kv-wn1"}
    answer: '1/(2 zeta)'
    accept: true
    why: 'space for product inside parentheses'
  - id: D-expressions-079
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "Para G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) em realimentação unitária, quanto vale K_v em função de ζ?", "id": "D-expressions.kv-wn1"}
    answer: '(2ζ)^-1'
    accept: true
    why: 'negative power'
  - id: D-expressions-080
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "For G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) in unity feedback, what is K_v in terms of ζ?", "id": "D-expressions.kv-wn1"}
    answer: '0.5/zeta'
    accept: true
    why: '0.5 exact'
  - id: D-expressions-081
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "Para G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) em realimentação unitária, quanto vale K_v em função de ζ?", "id": "D-expressions.kv-wn1"}
    answer: '1/2ζ'
    accept: false
    why: 'two readings'
  - id: D-expressions-082
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "1/(2*zeta)", "names": ["zeta"], "points": 1, "title": "For G(s) = 1/(s(s + 2ζ)) (ω_n = 1 rad/s) in unity feedback, what is K_v in terms of ζ?", "id": "D-expressions.kv-wn1"}
    answer: '½ζ'
    accept: false
    why: 'half times ζ (or a misplaced 1/(2ζ)): wrong either way'
  - id: D-expressions-083
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) with K(s) = K_P + 3/2 s. For a large K_P, approximate y_ss by the leading term of each contribution.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r - d_n + d_u/K_P + d_y/(3K_P)'
    accept: true
    why: 'the expression'
  - id: D-expressions-084
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) com K(s) = K_P + 3/2 s. Para K_P grande, aproxime y_ss pelo termo dominante de cada contribuição.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r - dn + du/Kp + dy/(3Kp)'
    accept: true
    why: 'short spellings'
  - id: D-expressions-085
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) com K(s) = K_P + 3/2 s. Para K_P grande, aproxime y_ss pelo termo dominante de cada contribuição.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r − d_n + (3d_u + d_y)/(3K_P)'
    accept: true
    why: 'terms combined, equal'
  - id: D-expressions-086
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) with K(s) = K_P + 3/2 s. For a large K_P, approximate y_ss by the leading term of each contribution.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r - d_n'
    accept: false
    why: 'the limit, not the approximation'
  - id: D-expressions-087
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) com K(s) = K_P + 3/2 s. Para K_P grande, aproxime y_ss pelo termo dominante de cada contribuição.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r + d_n + du/Kp + dy/(3Kp)'
    accept: false
    why: 'sign of d_n'
  - id: D-expressions-088
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) with K(s) = K_P + 3/2 s. For a large K_P, approximate y_ss by the leading term of each contribution.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'y_ss ≈ r − d_n + d_u/K_P + d_y/(3K_P)'
    accept: true
    why: 'y_ss ≈ before'
  - id: D-expressions-089
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) com K(s) = K_P + 3/2 s. Para K_P grande, aproxime y_ss pelo termo dominante de cada contribuição.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r - dn + du/Kp + dy/3Kp'
    accept: false
    why: 'two readings of dy/3Kp'
  - id: D-expressions-090
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r + d_u/K_P + d_y/(3*K_P)", "names": ["K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 1, "title": "P(s) = 3/(3/2 s + 1) with K(s) = K_P + 3/2 s. For a large K_P, approximate y_ss by the leading term of each contribution.", "mistakes": [{"expected": "-d_n + r", "note": "mistake:limit-not-approximation", "score": 0, "feedback": {"pt": "Esse é o limite; mantenha os termos em 1/K_P.", "en": "That is the limit; keep the 1/K_P terms."}}], "id": "D-expressions.large-gain"}
    answer: 'r - d_n + d_u/K_P + d_y/K_P'
    accept: false
    why: 'factor 3 missing in the d_y term'
  - id: D-expressions-091
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) com um PI K_P + K_I/s, degraus r, d_u, d_y, d_n. Qual é y_ss (supondo a malha estável)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'r - d_n'
    accept: true
    why: 'the expression'
  - id: D-expressions-092
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) with a PI K_P + K_I/s, steps r, d_u, d_y, d_n. What is y_ss (assuming a stable loop)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'r − dn'
    accept: true
    why: 'unicode minus, dn'
  - id: D-expressions-093
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) com um PI K_P + K_I/s, degraus r, d_u, d_y, d_n. Qual é y_ss (supondo a malha estável)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'y_ss = r - d_n'
    accept: true
    why: 'y_ss ='
  - id: D-expressions-094
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) with a PI K_P + K_I/s, steps r, d_u, d_y, d_n. What is y_ss (assuming a stable loop)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'r'
    accept: false
    why: 'noise forgotten'
  - id: D-expressions-095
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) com um PI K_P + K_I/s, degraus r, d_u, d_y, d_n. Qual é y_ss (supondo a malha estável)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'r + d_n'
    accept: false
    why: 'sign of d_n'
  - id: D-expressions-096
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "-d_n + r", "names": ["K_I", "K_P", "d_n", "d_u", "d_y", "r"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "dn": "d_n", "du": "d_u", "dy": "d_y"}, "points": 2, "title": "P(s) = 6/(3s + 1) with a PI K_P + K_I/s, steps r, d_u, d_y, d_n. What is y_ss (assuming a stable loop)?", "mistakes": [{"expected": "r", "note": "mistake:dn-forgotten", "score": 0, "feedback": {"pt": "O ruído d_n não é rejeitado.", "en": "The noise d_n is not rejected."}}], "id": "D-expressions.yss-pi"}
    answer: 'r-d_n.'
    accept: true
    why: 'trailing full stop'
  - id: D-expressions-097
    lang: en
    medium: paper
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "With the PI K(s) = K_P + K_I/s, where is the zero added by the controller?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: '-K_I/K_P'
    accept: true
    why: 'the zero'
  - id: D-expressions-098
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Com o PI K(s) = K_P + K_I/s, onde fica o zero acrescentado pelo controlador?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: 's = -Ki/Kp'
    accept: true
    why: 's = before'
  - id: D-expressions-099
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "With the PI K(s) = K_P + K_I/s, where is the zero added by the controller?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: '-KI/KP'
    accept: true
    why: 'capital spelling'
  - id: D-expressions-100
    lang: pt
    medium: moodle
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Com o PI K(s) = K_P + K_I/s, onde fica o zero acrescentado pelo controlador?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: '−K_I/K_P'
    accept: true
    why: 'unicode minus'
  - id: D-expressions-101
    lang: en
    medium: moodle
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "With the PI K(s) = K_P + K_I/s, where is the zero added by the controller?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: '-Kp/Ki'
    accept: false
    why: 'inverted'
  - id: D-expressions-102
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Com o PI K(s) = K_P + K_I/s, onde fica o zero acrescentado pelo controlador?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: 'Ki/Kp'
    accept: false
    why: 'sign'
  - id: D-expressions-103
    lang: pt
    medium: paper
    spec: {"type": "expression", "expected": "-K_I/K_P", "names": ["K_I", "K_P", "omega_n", "s", "zeta"], "aliases": {"Kp": "K_P", "kp": "K_P", "K_p": "K_P", "KP": "K_P", "k_p": "K_P", "kP": "K_P", "k_P": "K_P", "Ki": "K_I", "ki": "K_I", "K_i": "K_I", "KI": "K_I", "k_i": "K_I", "kI": "K_I", "k_I": "K_I", "w_n": "omega_n", "wn": "omega_n"}, "points": 1, "title": "Com o PI K(s) = K_P + K_I/s, onde fica o zero acrescentado pelo controlador?", "mistakes": [{"expected": "-K_P/K_I", "note": "mistake:zero-inverted", "score": 0, "feedback": {"pt": "Invertido.", "en": "Inverted."}}], "id": "D-expressions.pi-zero"}
    answer: 'z = -K_I/K_P'
    accept: true
    why: 'z = before'
