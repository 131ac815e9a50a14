# Corpus D: counts (roots per region, system type, order, zeros) as digits, words,
# ordinals, roman numerals and sentences in pt and en; hedged and double answers.
# Labelled by someone who has not read the grader; accept = full credit.
category: integers
items:
  - id: D-integers-001
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2'
    accept: true
    why: 'digit'
  - id: D-integers-002
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'duas'
    accept: true
    why: 'pt word (feminine, raízes)'
  - id: D-integers-003
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'two'
    accept: true
    why: 'English word'
  - id: D-integers-004
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'Há duas raízes no semiplano direito.'
    accept: true
    why: 'a sentence with the count'
  - id: D-integers-005
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2 raízes'
    accept: true
    why: 'count and noun'
  - id: D-integers-006
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2 polos instáveis'
    accept: true
    why: 'count and noun'
  - id: D-integers-007
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'two roots in the RHP'
    accept: true
    why: 'sentence'
  - id: D-integers-008
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '1 ou 2'
    accept: false
    why: 'two candidate answers'
  - id: D-integers-009
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '1 or 2'
    accept: false
    why: 'two candidate answers'
  - id: D-integers-010
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2 (duas trocas de sinal)'
    accept: true
    why: 'count with a remark'
  - id: D-integers-011
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2.'
    accept: true
    why: 'trailing full stop'
  - id: D-integers-012
    lang: en
    medium: notebook
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2.0'
    accept: true
    why: 'a float equal to 2'
  - id: D-integers-013
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '0'
    accept: false
    why: 'ε sign ignored'
  - id: D-integers-014
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '-2'
    accept: false
    why: 'a count cannot be negative; wrong'
  - id: D-integers-015
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'dois'
    accept: true
    why: 'masculine form for a count of raízes: a grammar slip, the number is clear'
  - id: D-integers-016
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2 trocas de sinal, logo 2 raízes no SPD'
    accept: true
    why: 'sentence; both numbers are the same count'
  - id: D-integers-017
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2 RHP poles'
    accept: true
    why: 'count and noun'
  - id: D-integers-018
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '2,0'
    accept: true
    why: 'pt decimal comma, equal to 2'
  - id: D-integers-019
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: "2 "
    accept: true
    why: 'trailing space'
  - id: D-integers-020
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Aplique o critério de Routh-Hurwitz a s^3 + 5s + 2 = 0. Quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: 'duas raízes com parte real positiva'
    accept: true
    why: 'sentence'
  - id: D-integers-021
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Apply the Routh-Hurwitz criterion to s^3 + 5s + 2 = 0. How many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "0", "note": "mistake:epsilon-sign-ignored", "score": 0, "feedback": {"pt": "Ao tomar ε → 0⁺ os termos em 1/ε dominam.", "en": "As ε → 0⁺ the 1/ε terms dominate."}}], "id": "D-integers.rhp-2"}
    answer: '~2'
    accept: false
    why: 'approximately two: a count is exact, the ~ is a hedge'
  - id: D-integers-022
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "Para s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: '1 no SPD, 2 no eixo jω e 2 no SPE'
    accept: true
    why: 'the count asked first, followed by the correct counts of the other regions'
  - id: D-integers-023
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "For s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, how many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: '1'
    accept: true
    why: 'digit'
  - id: D-integers-024
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "Para s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: 'uma'
    accept: true
    why: 'pt word'
  - id: D-integers-025
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "For s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, how many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: 'one (s = 1)'
    accept: true
    why: 'word with the root in parentheses'
  - id: D-integers-026
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "Para s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: '3'
    accept: false
    why: 'counted the axis roots as RHP'
  - id: D-integers-027
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "For s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0, how many roots have a positive real part (right half plane)?", "mistakes": [{"expected": "3", "note": "mistake:axis-as-rhp", "score": 0, "feedback": {"pt": "As raízes sobre o eixo imaginário não estão no semiplano direito.", "en": "The roots on the imaginary axis are not in the right half plane."}}], "id": "D-integers.rhp-1"}
    answer: 'one root in the right half-plane'
    accept: true
    why: 'sentence'
  - id: D-integers-028
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "Para s^4 + s^3 + 4s^2 + 3s + 3 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "id": "D-integers.rhp-0"}
    answer: 'nenhuma'
    accept: true
    why: 'pt word for none'
  - id: D-integers-029
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "For s^4 + s^3 + 4s^2 + 3s + 3 = 0, how many roots have a positive real part (right half plane)?", "id": "D-integers.rhp-0"}
    answer: 'none'
    accept: true
    why: 'none = 0'
  - id: D-integers-030
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "For s^4 + s^3 + 4s^2 + 3s + 3 = 0, how many roots have a positive real part (right half plane)?", "id": "D-integers.rhp-0"}
    answer: 'zero'
    accept: true
    why: 'word'
  - id: D-integers-031
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "Para s^4 + s^3 + 4s^2 + 3s + 3 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "id": "D-integers.rhp-0"}
    answer: '0 (nenhuma troca de sinal)'
    accept: true
    why: 'count with a remark'
  - id: D-integers-032
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "Para s^4 + s^3 + 4s^2 + 3s + 3 = 0, quantas raízes têm parte real positiva (semiplano direito)?", "id": "D-integers.rhp-0"}
    answer: '2'
    accept: false
    why: 'counted the axis roots'
  - id: D-integers-033
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "For s^4 + s^3 + 4s^2 + 3s + 3 = 0, how many roots have a positive real part (right half plane)?", "id": "D-integers.rhp-0"}
    answer: 'No roots in the RHP.'
    accept: true
    why: 'sentence meaning 0'
  - id: D-integers-034
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "Para s^3 + 5s + 2 = 0, quantas raízes estão sobre o eixo imaginário (contando s = 0 e multiplicidades)?", "mistakes": [{"expected": "2", "note": "mistake:zero-means-axis", "score": 0, "feedback": {"pt": "Um zero só no primeiro elemento (caso I) não indica raízes no eixo.", "en": "A zero first element alone (case I) does not mean roots on the axis."}}], "id": "D-integers.jw-0"}
    answer: 'nenhuma raiz no eixo'
    accept: true
    why: 'sentence meaning 0'
  - id: D-integers-035
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "For s^3 + 5s + 2 = 0, how many roots lie on the imaginary axis (counting s = 0 and multiplicities)?", "mistakes": [{"expected": "2", "note": "mistake:zero-means-axis", "score": 0, "feedback": {"pt": "Um zero só no primeiro elemento (caso I) não indica raízes no eixo.", "en": "A zero first element alone (case I) does not mean roots on the axis."}}], "id": "D-integers.jw-0"}
    answer: '0'
    accept: true
    why: 'digit'
  - id: D-integers-036
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "Para s^3 + 5s + 2 = 0, quantas raízes estão sobre o eixo imaginário (contando s = 0 e multiplicidades)?", "mistakes": [{"expected": "2", "note": "mistake:zero-means-axis", "score": 0, "feedback": {"pt": "Um zero só no primeiro elemento (caso I) não indica raízes no eixo.", "en": "A zero first element alone (case I) does not mean roots on the axis."}}], "id": "D-integers.jw-0"}
    answer: '2'
    accept: false
    why: 'zero in the first column taken for axis roots'
  - id: D-integers-037
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "For s^3 + 5s + 2 = 0, how many roots lie on the imaginary axis (counting s = 0 and multiplicities)?", "mistakes": [{"expected": "2", "note": "mistake:zero-means-axis", "score": 0, "feedback": {"pt": "Um zero só no primeiro elemento (caso I) não indica raízes no eixo.", "en": "A zero first element alone (case I) does not mean roots on the axis."}}], "id": "D-integers.jw-0"}
    answer: 'none'
    accept: true
    why: 'word'
  - id: D-integers-038
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Para s^4 + s^3 + 4s^2 + 3s + 3 = 0, quantas raízes estão sobre o eixo imaginário (contando s = 0 e multiplicidades)?", "id": "D-integers.jw-2"}
    answer: '2'
    accept: true
    why: 'digit'
  - id: D-integers-039
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "For s^4 + s^3 + 4s^2 + 3s + 3 = 0, how many roots lie on the imaginary axis (counting s = 0 and multiplicities)?", "id": "D-integers.jw-2"}
    answer: '2 (±j√3)'
    accept: true
    why: 'count with the roots, which are right'
  - id: D-integers-040
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Para s^4 + s^3 + 4s^2 + 3s + 3 = 0, quantas raízes estão sobre o eixo imaginário (contando s = 0 e multiplicidades)?", "id": "D-integers.jw-2"}
    answer: 'duas (±j√3)'
    accept: true
    why: 'word with the roots'
  - id: D-integers-041
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "For s^4 + s^3 + 4s^2 + 3s + 3 = 0, how many roots lie on the imaginary axis (counting s = 0 and multiplicities)?", "id": "D-integers.jw-2"}
    answer: '1'
    accept: false
    why: 'counted the pair once'
  - id: D-integers-042
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'type 1'
    accept: true
    why: 'word and digit'
  - id: D-integers-043
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'tipo 1'
    accept: true
    why: 'pt'
  - id: D-integers-044
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'tipo um'
    accept: true
    why: 'pt word'
  - id: D-integers-045
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'Tipo I'
    accept: true
    why: 'roman numeral, usual for system types'
  - id: D-integers-046
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: '1'
    accept: true
    why: 'digit'
  - id: D-integers-047
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'um'
    accept: true
    why: 'pt word'
  - id: D-integers-048
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'one'
    accept: true
    why: 'word'
  - id: D-integers-049
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'Type 1 system'
    accept: true
    why: 'sentence'
  - id: D-integers-050
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'sistema do tipo 1'
    accept: true
    why: 'sentence'
  - id: D-integers-051
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'type 0'
    accept: false
    why: 'type of G alone'
  - id: D-integers-052
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'tipo 1 (um integrador)'
    accept: true
    why: 'with a remark'
  - id: D-integers-053
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: '1 polo na origem'
    accept: true
    why: 'the definition of the type: one pole at s = 0'
  - id: D-integers-054
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) and H(s) = (s + 4)/(s(s + 40)). What is the system type (number of poles of H(s)G(s) at s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: 'type 1 or 2'
    accept: false
    why: 'two candidate answers'
  - id: D-integers-055
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "1", "points": 1, "title": "G(s) = 9/(s + 4) e H(s) = (s + 4)/(s(s + 40)). Qual é o tipo do sistema (número de polos de H(s)G(s) em s = 0)?", "mistakes": [{"expected": "0", "note": "mistake:type-of-G", "score": 0, "feedback": {"pt": "O tipo que importa é o de H(s)G(s).", "en": "The type that matters is that of H(s)G(s)."}}], "id": "D-integers.type-1"}
    answer: '2'
    accept: false
    why: 'wrong'
  - id: D-integers-056
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) in unity feedback. What is the system type (number of poles of G(s) at s = 0)?", "id": "D-integers.type-0"}
    answer: '0'
    accept: true
    why: 'digit'
  - id: D-integers-057
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) em realimentação unitária. Qual é o tipo do sistema (número de polos de G(s) em s = 0)?", "id": "D-integers.type-0"}
    answer: 'tipo 0'
    accept: true
    why: 'pt'
  - id: D-integers-058
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) em realimentação unitária. Qual é o tipo do sistema (número de polos de G(s) em s = 0)?", "id": "D-integers.type-0"}
    answer: 'tipo zero'
    accept: true
    why: 'pt word'
  - id: D-integers-059
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) in unity feedback. What is the system type (number of poles of G(s) at s = 0)?", "id": "D-integers.type-0"}
    answer: 'type zero'
    accept: true
    why: 'word'
  - id: D-integers-060
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) in unity feedback. What is the system type (number of poles of G(s) at s = 0)?", "id": "D-integers.type-0"}
    answer: 'no poles at the origin, so type 0'
    accept: true
    why: 'sentence ending with the answer'
  - id: D-integers-061
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "0", "points": 1, "title": "G(s) = (10s + 30)/((s + 6)(s + 7)) em realimentação unitária. Qual é o tipo do sistema (número de polos de G(s) em s = 0)?", "id": "D-integers.type-0"}
    answer: '1'
    accept: false
    why: 'wrong'
  - id: D-integers-062
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '3'
    accept: true
    why: 'digit'
  - id: D-integers-063
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'terceira ordem'
    accept: true
    why: 'pt ordinal'
  - id: D-integers-064
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '3ª ordem'
    accept: true
    why: 'pt ordinal with ª'
  - id: D-integers-065
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'third order'
    accept: true
    why: 'English ordinal'
  - id: D-integers-066
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '3rd order'
    accept: true
    why: 'English ordinal with digits'
  - id: D-integers-067
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'ordem 3'
    accept: true
    why: 'pt'
  - id: D-integers-068
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'n = 3'
    accept: true
    why: 'n = 3'
  - id: D-integers-069
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '2'
    accept: false
    why: 'order unchanged: integrator forgotten'
  - id: D-integers-070
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '4'
    accept: false
    why: 'counted the zeros too'
  - id: D-integers-071
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'três'
    accept: true
    why: 'pt word'
  - id: D-integers-072
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: 'tres'
    accept: true
    why: 'pt word without accent'
  - id: D-integers-073
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) com o PID K(s) = 5 + 14/s + 3s em realimentação unitária. Qual é a ordem do sistema em malha fechada?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '3 polos'
    accept: true
    why: 'count of closed-loop poles = order'
  - id: D-integers-074
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '2 or 3'
    accept: false
    why: 'two candidate answers'
  - id: D-integers-075
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "3", "points": 1, "title": "P(s) = 1/(s^2 + 28/5 s + 16) with the PID K(s) = 5 + 14/s + 3s in unity feedback. What is the order of the closed-loop system?", "mistakes": [{"expected": "2", "note": "mistake:order-unchanged", "score": 0, "feedback": {"pt": "O integrador do PID acrescenta um polo em s = 0.", "en": "The PID's integrator adds a pole at s = 0."}}, {"expected": "4", "note": "mistake:pid-order-plus-two", "score": 0, "feedback": {"pt": "O PID acrescenta dois zeros mas um só polo.", "en": "The PID adds two zeros but a single pole."}}], "id": "D-integers.order-3"}
    answer: '3, since the PID adds a pole at s = 0'
    accept: true
    why: 'answer then justification'
  - id: D-integers-076
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Mesmo PID. Quantos zeros o controlador acrescenta?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: '2 zeros'
    accept: true
    why: 'count and noun'
  - id: D-integers-077
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Mesmo PID. Quantos zeros o controlador acrescenta?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: 'dois'
    accept: true
    why: 'pt word (masculine, zeros)'
  - id: D-integers-078
    lang: pt
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Mesmo PID. Quantos zeros o controlador acrescenta?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: 'dois zeros complexos conjugados'
    accept: true
    why: 'count with a correct description (roots of 3s^2 + 5s + 14)'
  - id: D-integers-079
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Same PID. How many zeros does the controller add?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: '1'
    accept: false
    why: 'one zero only'
  - id: D-integers-080
    lang: en
    medium: paper
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Same PID. How many zeros does the controller add?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: 'two zeros'
    accept: true
    why: 'sentence'
  - id: D-integers-081
    lang: en
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Same PID. How many zeros does the controller add?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: '2'
    accept: true
    why: 'digit'
  - id: D-integers-082
    lang: pt
    medium: moodle
    spec: {"type": "integer", "expected": "2", "points": 1, "title": "Mesmo PID. Quantos zeros o controlador acrescenta?", "mistakes": [{"expected": "1", "note": "mistake:pid-one-zero", "score": 0, "feedback": {"pt": "O numerador K_D s^2 + K_P s + K_I é de 2º grau.", "en": "The numerator K_D s^2 + K_P s + K_I is of second degree."}}], "id": "D-integers.zeros-2"}
    answer: '1-2'
    accept: false
    why: 'a range of counts: two candidate answers'
