# Corpus D: list answers (closed-loop poles, controller zeros, roots on the jω axis),
# written as students write them on paper, in Moodle and in notebooks (pt and en).
# Labelled by someone who has not read the grader; accept = full credit.
category: roots
items:
  - id: D-roots-001
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6 ± 8j'
    accept: true
    why: 'both poles, with ±'
  - id: D-roots-002
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6 ± j8'
    accept: true
    why: 'engineering notation j8 = 8j'
  - id: D-roots-003
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6+8j, -6-8j'
    accept: true
    why: 'both poles listed'
  - id: D-roots-004
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: 's1 = -6 + j8; s2 = -6 - j8'
    accept: true
    why: 'named roots s1, s2; pt semicolon separator'
  - id: D-roots-005
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6 + 8j'
    accept: false
    why: 'the conjugate pole is missing'
  - id: D-roots-006
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-1 ± j√2'
    accept: false
    why: 'open-loop poles of the plant, not the closed loop'
  - id: D-roots-007
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '−6 ± 8i'
    accept: true
    why: 'unicode minus and i for the imaginary unit'
  - id: D-roots-008
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: 'array([-6.+8.j, -6.-8.j])'
    accept: true
    why: 'numpy array pasted from a notebook, values exact'
  - id: D-roots-009
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '[(-6+8j), (-6-8j)]'
    accept: true
    why: 'Python list of complex numbers'
  - id: D-roots-010
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '6 ± 8j'
    accept: false
    why: 'wrong sign of the real part (right half plane)'
  - id: D-roots-011
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6 ± 8'
    accept: false
    why: 'j forgotten: two real numbers 2 and -14'
  - id: D-roots-012
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "Para P(s) = 4/(s^2 + 2s + 3) com um PD projetado para ζ = 3/5 e ω_n = 10 rad/s: quais são os polos de malha fechada? (use j para a unidade imaginária)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: 's = -6 ± 8j'
    accept: true
    why: 's = before the value'
  - id: D-roots-013
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-8 ± 6j'
    accept: false
    why: 'real and imaginary parts swapped'
  - id: D-roots-014
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-6 + 8*I, -6 - 8*I", "rtol": 0.001, "points": 1, "title": "For P(s) = 4/(s^2 + 2s + 3) with a PD designed for ζ = 3/5 and ω_n = 10 rad/s: what are the closed-loop poles? (use j for the imaginary unit)", "mistakes": [{"expected": "-1 + sqrt(2)*I, -1 - sqrt(2)*I", "note": "mistake:open-loop-poles", "score": 0, "feedback": {"pt": "Estes são os polos da planta (malha aberta).", "en": "These are the plant's (open-loop) poles."}}], "id": "D-roots.pd-poles"}
    answer: '-6 \pm 8j'
    accept: true
    why: 'LaTeX \pm typed in Moodle'
  - id: D-roots-015
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: '±2j'
    accept: true
    why: 'both roots on the axis'
  - id: D-roots-016
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: 'j2, -j2'
    accept: true
    why: 'engineering notation'
  - id: D-roots-017
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: '+-2i'
    accept: true
    why: '+- typed for ±, i for j'
  - id: D-roots-018
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: '±j2'
    accept: true
    why: 'both roots'
  - id: D-roots-019
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: '2j'
    accept: false
    why: 'the conjugate -2j is missing'
  - id: D-roots-020
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: 's = ±2j'
    accept: true
    why: 's = before the value'
  - id: D-roots-021
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: '±2'
    accept: false
    why: 'real numbers ±2 are not on the imaginary axis'
  - id: D-roots-022
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: '-2, ±2j'
    accept: false
    why: 'the real root -2 is not on the imaginary axis: an extra item'
  - id: D-roots-023
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: '2i e -2i'
    accept: true
    why: 'pt ''e'' joining the two roots; unambiguous'
  - id: D-roots-024
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: '±4j'
    accept: false
    why: 'wrong magnitude (ω^2 = 4 gives ω = 2)'
  - id: D-roots-025
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: '-2j; 2j'
    accept: true
    why: 'pt semicolon separator'
  - id: D-roots-026
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "For s^3 + 2s^2 + 4s + 8 = 0 (row s^1 of zeros, auxiliary polynomial 2s^2 + 8): which roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-2"}
    answer: 's^2 = -4'
    accept: false
    why: 'an equation, not the list of roots asked'
  - id: D-roots-027
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "2*I, -2*I", "points": 1, "title": "Para s^3 + 2s^2 + 4s + 8 = 0 (linha s^1 nula, polinômio auxiliar 2s^2 + 8): quais raízes estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-2"}
    answer: '±j2 (ω = 2 rad/s)'
    accept: true
    why: 'right roots followed by a remark in parentheses'
  - id: D-roots-028
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: 's = ±j√2'
    accept: true
    why: 'exact form'
  - id: D-roots-029
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: '±1.41j'
    accept: true
    why: '3 significant figures, within half a unit of the last digit'
  - id: D-roots-030
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: '±1.414j'
    accept: true
    why: '4 significant figures'
  - id: D-roots-031
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: '±1,4j'
    accept: false
    why: 'only 2 significant figures (3 asked by default)'
  - id: D-roots-032
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: '±j sqrt(2)'
    accept: true
    why: 'exact form with sqrt'
  - id: D-roots-033
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: '±sqrt(2)*1j'
    accept: true
    why: 'Python-style 1j'
  - id: D-roots-034
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: '±√2 i'
    accept: true
    why: '√2 times i'
  - id: D-roots-035
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: '±√2'
    accept: false
    why: 'real numbers, j forgotten'
  - id: D-roots-036
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: 'j√2'
    accept: false
    why: 'the conjugate -j√2 is missing'
  - id: D-roots-037
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: '1,41j; -1,41j'
    accept: true
    why: 'pt decimal comma, items separated by ;'
  - id: D-roots-038
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is A(s) = 3s^2 + 6. Which closed-loop roots lie on the imaginary axis? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.jw-sqrt2"}
    answer: '1,41j, -1,41j'
    accept: false
    why: 'on an English sheet the comma separates items: 1, 41j, -1, 41j; two readings'
  - id: D-roots-039
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "sqrt(2)*I, -sqrt(2)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é A(s) = 3s^2 + 6. Quais raízes de malha fechada estão sobre o eixo imaginário? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.jw-sqrt2"}
    answer: '±j√6'
    accept: false
    why: 'forgot to divide by 3: 3s^2 + 6 = 0 gives s^2 = -2'
  - id: D-roots-040
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '-2, -3'
    accept: true
    why: 'both poles'
  - id: D-roots-041
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '-3, -2'
    accept: true
    why: 'order does not matter'
  - id: D-roots-042
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '-2; -3'
    accept: true
    why: 'pt semicolon'
  - id: D-roots-043
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: 's1 = -2, s2 = -3'
    accept: true
    why: 'named roots'
  - id: D-roots-044
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '[-2, -3]'
    accept: true
    why: 'Python list'
  - id: D-roots-045
    lang: pt
    medium: notebook
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: 'array([-2.+0.j, -3.+0.j])'
    accept: true
    why: 'numpy complex array with zero imaginary parts, exact values'
  - id: D-roots-046
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: 'array([-3., -2.])'
    accept: true
    why: 'numpy float array'
  - id: D-roots-047
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '-2 e -3'
    accept: true
    why: 'pt ''e'' between the two roots'
  - id: D-roots-048
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: 's = -2 e s = -3'
    accept: true
    why: 'two equations joined by ''e'''
  - id: D-roots-049
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '2, 3'
    accept: false
    why: 'signs dropped: these are in the right half plane'
  - id: D-roots-050
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '-2; -3; 0'
    accept: false
    why: 'an extra root 0'
  - id: D-roots-051
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '-2'
    accept: false
    why: 'a root is missing'
  - id: D-roots-052
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '-2 -3'
    accept: false
    why: 'two readings: the list -2, -3 or the difference -5'
  - id: D-roots-053
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '−2 ; −3 .'
    accept: true
    why: 'unicode minus, spaces, trailing period'
  - id: D-roots-054
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '(s+2)(s+3)'
    accept: false
    why: 'the factored polynomial, not the poles asked'
  - id: D-roots-055
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '-2; -3 (reais)'
    accept: true
    why: 'remark in parentheses'
  - id: D-roots-056
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^2 + 5s + 6. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.real-2-3"}
    answer: '-2, -3'
    accept: true
    why: 'comma followed by a space separates items in pt too'
  - id: D-roots-057
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^2 + 5s + 6. What are the closed-loop poles? (a list)", "id": "D-roots.real-2-3"}
    answer: '-2,-3'
    accept: true
    why: 'comma without spaces; no digit-comma-digit'
  - id: D-roots-058
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 2, K_I = 2, K_D = 1. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1 ± j'
    accept: true
    why: 'both zeros'
  - id: D-roots-059
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 2, K_I = 2, K_D = 1. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1±i'
    accept: true
    why: 'i for j, no spaces'
  - id: D-roots-060
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 2, K_I = 2, K_D = 1. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1 + j, -1 - j'
    accept: true
    why: 'both listed'
  - id: D-roots-061
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 2, K_I = 2, K_D = 1. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '[(-1+1j), (-1-1j)]'
    accept: true
    why: 'Python complex literals'
  - id: D-roots-062
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 2, K_I = 2, K_D = 1. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1 ± j1'
    accept: true
    why: 'j1 = j'
  - id: D-roots-063
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 2, K_I = 2, K_D = 1. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '1 ± j'
    accept: false
    why: 'wrong sign of the real part'
  - id: D-roots-064
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 2, K_I = 2, K_D = 1. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1 + j'
    accept: false
    why: 'conjugate missing'
  - id: D-roots-065
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 2, K_I = 2, K_D = 1. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-1 ± 1'
    accept: false
    why: 'j forgotten'
  - id: D-roots-066
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 2, K_I = 2, K_D = 1. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: '-0.5 ± 0.5j'
    accept: false
    why: 'inverted polynomial (roots of K_I s^2 + K_P s + K_D)'
  - id: D-roots-067
    lang: pt
    medium: notebook
    spec: {"type": "list", "expected": "-1 + I, -1 - I", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 2, K_I = 2, K_D = 1. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-1/2 + I/2, -1/2 - I/2", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-1j"}
    answer: 'array([-1.+1.j, -1.-1.j])'
    accept: true
    why: 'numpy array'
  - id: D-roots-068
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "none", "points": 1, "title": "The plant 1/(s^2 + 5s) is controlled by a proportional action K(s) = K_P = 19. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.p-zeros-none"}
    answer: 'none'
    accept: true
    why: 'the P action adds no zero'
  - id: D-roots-069
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "none", "points": 1, "title": "A planta 1/(s^2 + 5s) é controlada por uma ação proporcional K(s) = K_P = 19. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.p-zeros-none"}
    answer: 'nenhum'
    accept: true
    why: 'pt word for none'
  - id: D-roots-070
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "none", "points": 1, "title": "A planta 1/(s^2 + 5s) é controlada por uma ação proporcional K(s) = K_P = 19. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.p-zeros-none"}
    answer: 'Nenhum zero.'
    accept: true
    why: 'a short sentence saying none'
  - id: D-roots-071
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "none", "points": 1, "title": "The plant 1/(s^2 + 5s) is controlled by a proportional action K(s) = K_P = 19. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.p-zeros-none"}
    answer: '∅'
    accept: true
    why: 'empty set symbol'
  - id: D-roots-072
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "none", "points": 1, "title": "The plant 1/(s^2 + 5s) is controlled by a proportional action K(s) = K_P = 19. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.p-zeros-none"}
    answer: '[]'
    accept: true
    why: 'empty Python list'
  - id: D-roots-073
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "none", "points": 1, "title": "A planta 1/(s^2 + 5s) é controlada por uma ação proporcional K(s) = K_P = 19. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.p-zeros-none"}
    answer: '0'
    accept: false
    why: 'claims a zero at s = 0'
  - id: D-roots-074
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "none", "points": 1, "title": "A planta 1/(s^2 + 5s) é controlada por uma ação proporcional K(s) = K_P = 19. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "id": "D-roots.p-zeros-none"}
    answer: '-19'
    accept: false
    why: 'claims a zero'
  - id: D-roots-075
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "none", "points": 1, "title": "The plant 1/(s^2 + 5s) is controlled by a proportional action K(s) = K_P = 19. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "id": "D-roots.p-zeros-none"}
    answer: 'None.'
    accept: true
    why: 'capital and full stop'
  - id: D-roots-076
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^3 + 5s^2 + 7s + 3. What are the closed-loop poles? (a list; repeat a root as often as its multiplicity)", "id": "D-roots.repeated"}
    answer: '-1, -1, -3'
    accept: true
    why: 'double root repeated'
  - id: D-roots-077
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^3 + 5s^2 + 7s + 3. Quais são os polos de malha fechada? (uma lista; repita uma raiz tantas vezes quanto sua multiplicidade)", "id": "D-roots.repeated"}
    answer: '-1; -1; -3'
    accept: true
    why: 'pt separators'
  - id: D-roots-078
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^3 + 5s^2 + 7s + 3. What are the closed-loop poles? (a list; repeat a root as often as its multiplicity)", "id": "D-roots.repeated"}
    answer: '-3, -1, -1'
    accept: true
    why: 'order does not matter'
  - id: D-roots-079
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^3 + 5s^2 + 7s + 3. Quais são os polos de malha fechada? (uma lista; repita uma raiz tantas vezes quanto sua multiplicidade)", "id": "D-roots.repeated"}
    answer: '-1, -3'
    accept: false
    why: 'the multiplicity of -1 is missing (title asks to repeat it)'
  - id: D-roots-080
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^3 + 5s^2 + 7s + 3. What are the closed-loop poles? (a list; repeat a root as often as its multiplicity)", "id": "D-roots.repeated"}
    answer: '-1, -3, -3'
    accept: false
    why: 'wrong multiplicity'
  - id: D-roots-081
    lang: pt
    medium: notebook
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "O polinômio característico de malha fechada é s^3 + 5s^2 + 7s + 3. Quais são os polos de malha fechada? (uma lista; repita uma raiz tantas vezes quanto sua multiplicidade)", "id": "D-roots.repeated"}
    answer: 'array([-3., -1., -1.])'
    accept: true
    why: 'numpy roots output, exact'
  - id: D-roots-082
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-1, -1, -3", "points": 1, "title": "The closed-loop characteristic polynomial is s^3 + 5s^2 + 7s + 3. What are the closed-loop poles? (a list; repeat a root as often as its multiplicity)", "id": "D-roots.repeated"}
    answer: 'array([-3.+0.00000000e+00j, -1.+1.47388836e-08j, -1.-1.47388836e-08j])'
    accept: true
    why: 'numpy.roots output pasted as is: the 1e-8 imaginary parts are floating-point noise of the double root'
  - id: D-roots-083
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 5, K_I = 14, K_D = 3. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '(-5 ± j√143)/6'
    accept: true
    why: 'exact form, one ± inside the item'
  - id: D-roots-084
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 5, K_I = 14, K_D = 3. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-0.833 ± 1.99j'
    accept: true
    why: '3 significant figures on each part'
  - id: D-roots-085
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 5, K_I = 14, K_D = 3. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-0,833 ± 1,99j'
    accept: true
    why: 'pt decimal comma'
  - id: D-roots-086
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 5, K_I = 14, K_D = 3. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-0.83 ± 1.99j'
    accept: false
    why: 'real part with 2 significant figures only'
  - id: D-roots-087
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 5, K_I = 14, K_D = 3. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-5/6 ± j√143/6'
    accept: true
    why: 'exact'
  - id: D-roots-088
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 5, K_I = 14, K_D = 3. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: 'array([-0.83333333+1.99304346j, -0.83333333-1.99304346j])'
    accept: true
    why: 'numpy output'
  - id: D-roots-089
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "Um PID tem K_P = 5, K_I = 14, K_D = 3. Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-5/28 ± j√143/28'
    accept: false
    why: 'roots of the inverted polynomial'
  - id: D-roots-090
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-5/6 - sqrt(143)*I/6, -5/6 + sqrt(143)*I/6", "rtol": 0.001, "points": 1, "title": "A PID has K_P = 5, K_I = 14, K_D = 3. Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-5/28 - sqrt(143)*I/28, -5/28 + sqrt(143)*I/28", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: os zeros são as raízes de K_D s^2 + K_P s + K_I.", "en": "Inverted: the zeros are the roots of K_D s^2 + K_P s + K_I."}}], "id": "D-roots.pid-zeros-143"}
    answer: '-5/6 ± j√143'
    accept: false
    why: 'imaginary part not divided by 6'
  - id: D-roots-091
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "List all the roots of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (the auxiliary polynomial is 2s^4 + 48s^2 - 50). (a list; use j for the imaginary unit)", "id": "D-roots.notes-five"}
    answer: '-2, ±5j, ±1'
    accept: true
    why: 'all five roots'
  - id: D-roots-092
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "Liste todas as raízes de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (o polinômio auxiliar é 2s^4 + 48s^2 - 50). (uma lista; use j para a unidade imaginária)", "id": "D-roots.notes-five"}
    answer: '-2; ±5j; ±1'
    accept: true
    why: 'pt separators'
  - id: D-roots-093
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "List all the roots of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (the auxiliary polynomial is 2s^4 + 48s^2 - 50). (a list; use j for the imaginary unit)", "id": "D-roots.notes-five"}
    answer: '-2, 5j, -5j, 1, -1'
    accept: true
    why: 'each root separately'
  - id: D-roots-094
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "Liste todas as raízes de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (o polinômio auxiliar é 2s^4 + 48s^2 - 50). (uma lista; use j para a unidade imaginária)", "id": "D-roots.notes-five"}
    answer: '-2; ±5j; 1'
    accept: false
    why: 'the root -1 is missing'
  - id: D-roots-095
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "List all the roots of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (the auxiliary polynomial is 2s^4 + 48s^2 - 50). (a list; use j for the imaginary unit)", "id": "D-roots.notes-five"}
    answer: '-2, ±5j, ±1, 0'
    accept: false
    why: 'an extra root 0'
  - id: D-roots-096
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "Liste todas as raízes de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (o polinômio auxiliar é 2s^4 + 48s^2 - 50). (uma lista; use j para a unidade imaginária)", "id": "D-roots.notes-five"}
    answer: '-2; ±5; ±1'
    accept: false
    why: 'j forgotten on ±5j'
  - id: D-roots-097
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "List all the roots of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (the auxiliary polynomial is 2s^4 + 48s^2 - 50). (a list; use j for the imaginary unit)", "id": "D-roots.notes-five"}
    answer: '±1, ±5j, -2'
    accept: true
    why: 'another order'
  - id: D-roots-098
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "Liste todas as raízes de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (o polinômio auxiliar é 2s^4 + 48s^2 - 50). (uma lista; use j para a unidade imaginária)", "id": "D-roots.notes-five"}
    answer: '-2; ±j5; ±1'
    accept: true
    why: 'engineering j5'
  - id: D-roots-099
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-2, 5*I, -5*I, 1, -1", "points": 2, "title": "Liste todas as raízes de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (o polinômio auxiliar é 2s^4 + 48s^2 - 50). (uma lista; use j para a unidade imaginária)", "id": "D-roots.notes-five"}
    answer: '±5j; ±1'
    accept: false
    why: 'the root -2 is missing (only the auxiliary polynomial''s roots)'
  - id: D-roots-100
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "O PD dá a malha fechada s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Quais são os polos de malha fechada? (use j para a unidade imaginária)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± j2√3'
    accept: true
    why: 'exact'
  - id: D-roots-101
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "The PD gives the closed loop s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What are the closed-loop poles? (use j for the imaginary unit)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± 3.46j'
    accept: true
    why: '3 significant figures'
  - id: D-roots-102
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "O PD dá a malha fechada s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Quais são os polos de malha fechada? (use j para a unidade imaginária)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± 3,46j'
    accept: true
    why: 'pt decimal comma'
  - id: D-roots-103
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "The PD gives the closed loop s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What are the closed-loop poles? (use j for the imaginary unit)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± 2√3 j'
    accept: true
    why: 'exact, j after'
  - id: D-roots-104
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "The PD gives the closed loop s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What are the closed-loop poles? (use j for the imaginary unit)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± 3.5j'
    accept: false
    why: '2 significant figures'
  - id: D-roots-105
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "O PD dá a malha fechada s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Quais são os polos de malha fechada? (use j para a unidade imaginária)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± j√12'
    accept: true
    why: '√12 = 2√3'
  - id: D-roots-106
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "The PD gives the closed loop s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What are the closed-loop poles? (use j for the imaginary unit)", "id": "D-roots.poles-2sqrt3"}
    answer: '-2 ± j12'
    accept: false
    why: 'j√12 mis-written as j12'
  - id: D-roots-107
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I", "rtol": 0.001, "points": 1, "title": "O PD dá a malha fechada s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Quais são os polos de malha fechada? (use j para a unidade imaginária)", "id": "D-roots.poles-2sqrt3"}
    answer: '−2 ± j3,464'
    accept: true
    why: '4 significant figures, unicode minus'
  - id: D-roots-108
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "A PD with K_P = 9, K_D = 11/2 controls 1/(s^2 + 5s). Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '-18/11'
    accept: true
    why: 'exact'
  - id: D-roots-109
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "A PD with K_P = 9, K_D = 11/2 controls 1/(s^2 + 5s). Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '-1.64'
    accept: true
    why: '3 significant figures within half a unit of the last digit'
  - id: D-roots-110
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "Um PD com K_P = 9, K_D = 11/2 controla 1/(s^2 + 5s). Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '-1,64'
    accept: true
    why: 'pt decimal comma'
  - id: D-roots-111
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "Um PD com K_P = 9, K_D = 11/2 controla 1/(s^2 + 5s). Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: 's = -18/11'
    accept: true
    why: 's = before the value'
  - id: D-roots-112
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "A PD with K_P = 9, K_D = 11/2 controls 1/(s^2 + 5s). Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '-11/18'
    accept: false
    why: 'inverted'
  - id: D-roots-113
    lang: en
    medium: notebook
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "A PD with K_P = 9, K_D = 11/2 controls 1/(s^2 + 5s). Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '[-1.6363636363636365]'
    accept: true
    why: 'Python list with a float'
  - id: D-roots-114
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "Um PD com K_P = 9, K_D = 11/2 controla 1/(s^2 + 5s). Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '-1,6'
    accept: false
    why: '2 significant figures'
  - id: D-roots-115
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "A PD with K_P = 9, K_D = 11/2 controls 1/(s^2 + 5s). Which zeros does the controller add? (a list; use j for the imaginary unit; write none if there is none)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: '18/11'
    accept: false
    why: 'wrong sign'
  - id: D-roots-116
    lang: pt
    medium: paper
    spec: {"type": "list", "expected": "-18/11", "rtol": 0.001, "points": 1, "title": "Um PD com K_P = 9, K_D = 11/2 controla 1/(s^2 + 5s). Quais zeros o controlador acrescenta? (uma lista; use j para a unidade imaginária; escreva nenhum se não houver)", "mistakes": [{"expected": "-11/18", "note": "mistake:zeros-inverted", "score": 0, "feedback": {"pt": "Invertido: o zero é a raiz de K_D s + K_P.", "en": "Inverted: the zero is the root of K_D s + K_P."}}], "id": "D-roots.pd-zero"}
    answer: 'z = −1,636'
    accept: true
    why: 'z = before the value, 4 significant figures'
  - id: D-roots-117
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-5/2, -3", "points": 1, "title": "O polinômio característico de malha fechada é 2s^2 + 11s + 15. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.half"}
    answer: '-2,5; -3'
    accept: true
    why: 'pt decimal comma with ; separating items'
  - id: D-roots-118
    lang: pt
    medium: moodle
    spec: {"type": "list", "expected": "-5/2, -3", "points": 1, "title": "O polinômio característico de malha fechada é 2s^2 + 11s + 15. Quais são os polos de malha fechada? (uma lista)", "id": "D-roots.half"}
    answer: '-2,5, -3'
    accept: true
    why: 'on a pt sheet a comma between digits is the decimal comma and a comma followed by a space separates items: one reading, -2.5 and -3 (the quadratic has two roots)'
  - id: D-roots-119
    lang: en
    medium: moodle
    spec: {"type": "list", "expected": "-5/2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is 2s^2 + 11s + 15. What are the closed-loop poles? (a list)", "id": "D-roots.half"}
    answer: '-2.5, -3'
    accept: true
    why: 'decimal point'
  - id: D-roots-120
    lang: en
    medium: paper
    spec: {"type": "list", "expected": "-5/2, -3", "points": 1, "title": "The closed-loop characteristic polynomial is 2s^2 + 11s + 15. What are the closed-loop poles? (a list)", "id": "D-roots.half"}
    answer: '-5/2, -3'
    accept: true
    why: 'exact'
