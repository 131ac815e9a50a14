# Corpus D: yes/no answers (stability, disturbance rejection, zero or finite error),
# words, letters, booleans, sentences with a justification, hedges, contradictions.
# Labelled by someone who has not read the grader; accept = full credit.
category: yesno
items:
  - id: D-yesno-001
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'sim'
    accept: true
    why: 'plain yes'
  - id: D-yesno-002
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'Sim.'
    accept: true
    why: 'capital and full stop'
  - id: D-yesno-003
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'S'
    accept: true
    why: 'S for sim'
  - id: D-yesno-004
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 's'
    accept: true
    why: 'lower-case s for sim'
  - id: D-yesno-005
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'yes'
    accept: true
    why: 'plain yes'
  - id: D-yesno-006
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'Yes, it is stable.'
    accept: true
    why: 'yes then a sentence that agrees'
  - id: D-yesno-007
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'Y'
    accept: true
    why: 'Y for yes'
  - id: D-yesno-008
    lang: en
    medium: notebook
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'true'
    accept: true
    why: 'boolean word'
  - id: D-yesno-009
    lang: en
    medium: notebook
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'True'
    accept: true
    why: 'Python bool'
  - id: D-yesno-010
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'verdadeiro'
    accept: true
    why: 'pt boolean word'
  - id: D-yesno-011
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'É estável.'
    accept: true
    why: 'a sentence saying it is stable'
  - id: D-yesno-012
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'estável'
    accept: true
    why: 'the property itself for a stability question'
  - id: D-yesno-013
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'Stable.'
    accept: true
    why: 'the property itself'
  - id: D-yesno-014
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'instável'
    accept: false
    why: 'says unstable; it is stable (14 < 48)'
  - id: D-yesno-015
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'sim e não'
    accept: false
    why: 'both answers'
  - id: D-yesno-016
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'não sei'
    accept: false
    why: 'no answer'
  - id: D-yesno-017
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'talvez'
    accept: false
    why: 'a hedge'
  - id: D-yesno-018
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'probably yes'
    accept: false
    why: 'a hedge'
  - id: D-yesno-019
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'yes/no'
    accept: false
    why: 'both answers'
  - id: D-yesno-020
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'Sim, é estável, mas só se K < 48'
    accept: true
    why: 'yes without condition for this loop; the remark (a gain in place of 14 must stay below 48) is a correct justification, and 14 < 48'
  - id: D-yesno-021
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'YES'
    accept: true
    why: 'capitals'
  - id: D-yesno-022
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 14/(s(s + 2)(s + 4)): a malha fechada é estável?", "id": "D-yesno.stable-yes"}
    answer: 'Sim! Pela tabela de Routh não há trocas de sinal.'
    accept: true
    why: 'yes with a correct justification'
  - id: D-yesno-023
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "With negative unity feedback and G(s) = 14/(s(s + 2)(s + 4)): is the closed loop stable?", "id": "D-yesno.stable-yes"}
    answer: 'no'
    accept: false
    why: 'wrong'
  - id: D-yesno-024
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'No, it''s unstable because the first column of the Routh table changes sign twice.'
    accept: true
    why: 'no with a correct justification'
  - id: D-yesno-025
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'unstable'
    accept: true
    why: 'the property for a stability question'
  - id: D-yesno-026
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'not stable'
    accept: true
    why: 'negated property'
  - id: D-yesno-027
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'não é estável'
    accept: true
    why: 'negated property'
  - id: D-yesno-028
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'Não, instável (60 > 48).'
    accept: true
    why: 'no with a justification'
  - id: D-yesno-029
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'estável'
    accept: false
    why: 'says stable; 60 > 48 makes it unstable'
  - id: D-yesno-030
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'It is not stable'
    accept: true
    why: 'sentence saying not stable'
  - id: D-yesno-031
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'N'
    accept: true
    why: 'N for não'
  - id: D-yesno-032
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'n'
    accept: true
    why: 'lower-case n'
  - id: D-yesno-033
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'nao'
    accept: true
    why: 'não without the tilde'
  - id: D-yesno-034
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'NÃO'
    accept: true
    why: 'capitals'
  - id: D-yesno-035
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'yes'
    accept: false
    why: 'wrong (positive coefficients are not enough)'
  - id: D-yesno-036
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "With negative unity feedback and G(s) = 60/(s(s + 2)(s + 4)): is the closed loop stable?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'Yes, it is unstable'
    accept: false
    why: 'starts with yes but says unstable: contradicts itself'
  - id: D-yesno-037
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Com realimentação unitária negativa e G(s) = 60/(s(s + 2)(s + 4)): a malha fechada é estável?", "mistakes": [{"expected": "yes", "note": "mistake:positive-coefficients", "score": 0, "feedback": {"pt": "Coeficientes positivos não bastam: confira a primeira coluna de Routh.", "en": "Positive coefficients are not enough: check the first column of the Routh table."}}], "id": "D-yesno.stable-no"}
    answer: 'depende de K'
    accept: false
    why: 'a hedge; the gain is fixed'
  - id: D-yesno-038
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'Não, o PD não rejeita.'
    accept: true
    why: 'no with an agreeing clause'
  - id: D-yesno-039
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) with the PD K(s) = 14 + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'No. The PD acts as a P in steady state.'
    accept: true
    why: 'no with a justification'
  - id: D-yesno-040
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'Não rejeita.'
    accept: true
    why: 'a sentence starting with não'
  - id: D-yesno-041
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) with the PD K(s) = 14 + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'It is not rejected.'
    accept: true
    why: 'sentence meaning no'
  - id: D-yesno-042
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'falso'
    accept: true
    why: 'false = not rejected'
  - id: D-yesno-043
    lang: en
    medium: notebook
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) with the PD K(s) = 14 + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'False'
    accept: true
    why: 'Python bool'
  - id: D-yesno-044
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'Sim, não rejeita'
    accept: false
    why: 'starts with sim and then says it does not reject: contradicts itself'
  - id: D-yesno-045
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'sim'
    accept: false
    why: 'wrong: a PD has no integrator'
  - id: D-yesno-046
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) with the PD K(s) = 14 + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'Nope.'
    accept: true
    why: 'informal no'
  - id: D-yesno-047
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) with the PD K(s) = 14 + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'yes, no'
    accept: false
    why: 'both answers'
  - id: D-yesno-048
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "P(s) = 1/(9/2 s + 1) com o PD K(s) = 14 + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:pd-rejects-du", "score": 0, "feedback": {"pt": "Em regime o PD age como um P e só atenua d_u.", "en": "In steady state the PD acts as a P and only attenuates d_u."}}], "id": "D-yesno.pd-du"}
    answer: 'Não; só atenua (y_ss depende de d_u)'
    accept: true
    why: 'no with a justification after a semicolon'
  - id: D-yesno-049
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) com o PID K(s) = 12 + 2/s + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "id": "D-yesno.pid-du"}
    answer: 'Sim, rejeita, pois o PID tem integrador.'
    accept: true
    why: 'yes with a justification'
  - id: D-yesno-050
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) with the PID K(s) = 12 + 2/s + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "id": "D-yesno.pid-du"}
    answer: 'Yes — the integrator in K(s) makes y_ss independent of d_u.'
    accept: true
    why: 'yes, dash, justification'
  - id: D-yesno-051
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) com o PID K(s) = 12 + 2/s + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "id": "D-yesno.pid-du"}
    answer: 'Rejeita.'
    accept: true
    why: 'the verb itself means yes'
  - id: D-yesno-052
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) with the PID K(s) = 12 + 2/s + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "id": "D-yesno.pid-du"}
    answer: 'It is rejected.'
    accept: true
    why: 'sentence meaning yes'
  - id: D-yesno-053
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) with the PID K(s) = 12 + 2/s + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "id": "D-yesno.pid-du"}
    answer: 'No, it is rejected'
    accept: false
    why: 'starts with no but says rejected: contradicts itself'
  - id: D-yesno-054
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) com o PID K(s) = 12 + 2/s + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "id": "D-yesno.pid-du"}
    answer: 'Não; rejeita sim'
    accept: false
    why: 'não then rejeita sim: contradicts itself'
  - id: D-yesno-055
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) with the PID K(s) = 12 + 2/s + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "id": "D-yesno.pid-du"}
    answer: 'Yes it rejects d_u but not d_n'
    accept: true
    why: 'yes for d_u; the extra remark about d_n is correct'
  - id: D-yesno-056
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) com o PID K(s) = 12 + 2/s + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "id": "D-yesno.pid-du"}
    answer: 'sim!'
    accept: true
    why: 'exclamation mark'
  - id: D-yesno-057
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) with the PID K(s) = 12 + 2/s + 7/4 s in unity feedback. Is a step in d_u rejected (no effect on y_ss)? Answer yes or no.", "id": "D-yesno.pid-du"}
    answer: 'yes.'
    accept: true
    why: 'full stop'
  - id: D-yesno-058
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "P(s) = 4/(7/2 s + 1) com o PID K(s) = 12 + 2/s + 7/4 s em realimentação unitária. Um degrau em d_u é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "id": "D-yesno.pid-du"}
    answer: 'não'
    accept: false
    why: 'wrong'
  - id: D-yesno-059
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Mesma malha com PID. Um degrau em d_n (ruído do sensor) é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:dn-rejected", "score": 0, "feedback": {"pt": "O ruído de medição entra como a referência.", "en": "Measurement noise enters like the reference."}}], "id": "D-yesno.pid-dn"}
    answer: 'Não. O ruído entra como a referência.'
    accept: true
    why: 'no with a justification'
  - id: D-yesno-060
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Same PID loop. Is a step in d_n (sensor noise) rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:dn-rejected", "score": 0, "feedback": {"pt": "O ruído de medição entra como a referência.", "en": "Measurement noise enters like the reference."}}], "id": "D-yesno.pid-dn"}
    answer: 'no'
    accept: true
    why: 'plain no'
  - id: D-yesno-061
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Same PID loop. Is a step in d_n (sensor noise) rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:dn-rejected", "score": 0, "feedback": {"pt": "O ruído de medição entra como a referência.", "en": "Measurement noise enters like the reference."}}], "id": "D-yesno.pid-dn"}
    answer: 'Yes, the integrator rejects every step disturbance.'
    accept: false
    why: 'wrong: d_n enters like r'
  - id: D-yesno-062
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Mesma malha com PID. Um degrau em d_n (ruído do sensor) é rejeitado (sem efeito em y_ss)? Responda sim ou não.", "mistakes": [{"expected": "yes", "note": "mistake:dn-rejected", "score": 0, "feedback": {"pt": "O ruído de medição entra como a referência.", "en": "Measurement noise enters like the reference."}}], "id": "D-yesno.pid-dn"}
    answer: 'sim'
    accept: false
    why: 'wrong'
  - id: D-yesno-063
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "no", "points": 1, "title": "Same PID loop. Is a step in d_n (sensor noise) rejected (no effect on y_ss)? Answer yes or no.", "mistakes": [{"expected": "yes", "note": "mistake:dn-rejected", "score": 0, "feedback": {"pt": "O ruído de medição entra como a referência.", "en": "Measurement noise enters like the reference."}}], "id": "D-yesno.pid-dn"}
    answer: 'No, y_ss = r - d_n.'
    accept: true
    why: 'no with the right formula'
  - id: D-yesno-064
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Para G(s) = 14/(s(s + 2)(s + 4)) e r(t) = t, o erro e(t) = r(t) - y(t) tende a um valor finito?", "id": "D-yesno.finite-ramp"}
    answer: 'Sim, e_ss = 1/Kv = 4/7'
    accept: true
    why: 'yes with the value'
  - id: D-yesno-065
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "For G(s) = 14/(s(s + 2)(s + 4)) and r(t) = t, does the error e(t) = r(t) - y(t) tend to a finite value?", "id": "D-yesno.finite-ramp"}
    answer: 'Yes (type 1, Kv = 7/4)'
    accept: true
    why: 'yes with a remark in parentheses'
  - id: D-yesno-066
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Para G(s) = 14/(s(s + 2)(s + 4)) e r(t) = t, o erro e(t) = r(t) - y(t) tende a um valor finito?", "id": "D-yesno.finite-ramp"}
    answer: 'sim'
    accept: true
    why: 'plain yes'
  - id: D-yesno-067
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "For G(s) = 14/(s(s + 2)(s + 4)) and r(t) = t, does the error e(t) = r(t) - y(t) tend to a finite value?", "id": "D-yesno.finite-ramp"}
    answer: 'No, it grows without bound'
    accept: false
    why: 'wrong: type 1 and stable'
  - id: D-yesno-068
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Para G(s) = 14/(s(s + 2)(s + 4)) e r(t) = t, o erro e(t) = r(t) - y(t) tende a um valor finito?", "id": "D-yesno.finite-ramp"}
    answer: 'Tende.'
    accept: true
    why: 'in Portuguese one answers yes by repeating the verb of the question (tende?  tende.)'
  - id: D-yesno-069
    lang: pt
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Para a malha estável de tipo 1 G(s) = 14/(s(s + 2)(s + 4)), o erro em regime para um degrau unitário é nulo?", "id": "D-yesno.zero-step"}
    answer: 'Sim, o erro é zero (tipo 1).'
    accept: true
    why: 'yes with a justification'
  - id: D-yesno-070
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "For the stable type-1 loop G(s) = 14/(s(s + 2)(s + 4)), is the steady-state error to a unit step zero?", "id": "D-yesno.zero-step"}
    answer: 'yes since Kp = ∞'
    accept: true
    why: 'yes with a justification'
  - id: D-yesno-071
    lang: en
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "For the stable type-1 loop G(s) = 14/(s(s + 2)(s + 4)), is the steady-state error to a unit step zero?", "id": "D-yesno.zero-step"}
    answer: 'No'
    accept: false
    why: 'wrong'
  - id: D-yesno-072
    lang: pt
    medium: moodle
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "Para a malha estável de tipo 1 G(s) = 14/(s(s + 2)(s + 4)), o erro em regime para um degrau unitário é nulo?", "id": "D-yesno.zero-step"}
    answer: 'Verdadeiro.'
    accept: true
    why: 'pt boolean word, capital, full stop'
  - id: D-yesno-073
    lang: en
    medium: paper
    spec: {"type": "yesno", "expected": "yes", "points": 1, "title": "For the stable type-1 loop G(s) = 14/(s(s + 2)(s + 4)), is the steady-state error to a unit step zero?", "id": "D-yesno.zero-step"}
    answer: 'yes, e_ss = 1/(1 + Kp) = 0'
    accept: true
    why: 'yes with the formula'
