# Corpus B, category 7: choices (types choice and yesno).
# A student may answer with the option id, with the words of a label (in either language) or
# with yes/no in any usual form; an answer that names two options, hedges or cannot be read is
# not accepted.
# Exercises: s^3 + 3s^2 + s + 3 (row of zeros, marginally stable);
#   s^4 + s^3 + 2s^2 + 2s + 3 (zero in the first column, 2 roots in the RHP);
#   s^4 + 2s^3 + 3s^2 + 4s + 5 (no special case, unstable);
#   s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (notes: row of zeros, 1 RHP root, unstable);
#   PI on K0/(Ts + 1): d_u and d_y rejected, d_n never; P: nothing rejected;
#   1/(s(s+2)(s+3)) with gain 40 (> 30): unstable; with gain 20: stable.
category: choices
items:
  # ---------------------------------------------------------------- pt
  - id: choices-pt-001
    lang: pt
    medium: paper
    spec: &sc_abc
      type: choice
      expected: "c"
      options:
        - {id: "a", label: {pt: "nenhum caso especial", en: "no special case"}}
        - {id: "b", label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: "c", label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    answer: 'c'
    accept: true
  - id: choices-pt-002
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: '(c)'
    accept: true
  - id: choices-pt-003
    lang: pt
    medium: moodle
    spec: *sc_abc
    answer: 'opção c'
    accept: true
  - id: choices-pt-004
    lang: pt
    medium: moodle
    spec: *sc_abc
    answer: 'alternativa C'
    accept: true
  - id: choices-pt-005
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'caso II'
    accept: true
    why: "palavras do rótulo da opção c"
  - id: choices-pt-006
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'caso especial 2'
    accept: true
    why: "2 em algarismo arábico para II"
  - id: choices-pt-007
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'linha de zeros'
    accept: true
  - id: choices-pt-008
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'zero na primeira coluna'
    accept: false
    why: "é o rótulo da opção b (caso I)"
  - id: choices-pt-009
    lang: pt
    medium: moodle
    spec: *sc_abc
    answer: 'b ou c'
    accept: false
    why: "ambíguo: duas opções"
  - id: choices-pt-010
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'I e II'
    accept: false
    why: "ambíguo: dois casos"
  - id: choices-pt-011
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'c) caso especial II: aparece uma linha de zeros na linha de s^1'
    accept: true
    why: "opção com justificativa"
  - id: choices-pt-012
    lang: pt
    medium: paper
    spec: &sc_II
      type: choice
      expected: "II"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "I", label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: "II", label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    answer: 'II'
    accept: true
  - id: choices-pt-013
    lang: pt
    medium: moodle
    spec: *sc_II
    answer: '2'
    accept: false
    why: "ambíguo: a 2ª opção da lista (I) ou o caso 2 (II)"
  - id: choices-pt-014
    lang: pt
    medium: paper
    spec: *sc_II
    answer: 'caso I'
    accept: false
    why: "opção errada"
  - id: choices-pt-015
    lang: pt
    medium: paper
    spec: *sc_II
    answer: 'nenhum caso especial'
    accept: false
    why: "opção errada (none)"
  - id: choices-pt-016
    lang: pt
    medium: paper
    spec: &sc_I
      type: choice
      expected: "I"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "I", label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: "II", label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    answer: 'zero na primeira coluna'
    accept: true
  - id: choices-pt-017
    lang: pt
    medium: paper
    spec: *sc_I
    answer: 'Caso I'
    accept: true
  - id: choices-pt-018
    lang: pt
    medium: paper
    spec: *sc_I
    answer: 'linha de zeros'
    accept: false
    why: "rótulo do caso II"
  - id: choices-pt-019
    lang: pt
    medium: paper
    spec: &sc_none
      type: choice
      expected: "none"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "I", label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: "II", label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    answer: 'nenhum caso especial'
    accept: true
  - id: choices-pt-020
    lang: pt
    medium: moodle
    spec: *sc_none
    answer: 'nenhum'
    accept: true
  - id: choices-pt-021
    lang: pt
    medium: paper
    spec: &verdict_marg
      type: choice
      expected: "marginal"
      options:
        - {id: "stable", label: {pt: "estável", en: "stable"}}
        - {id: "marginal", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "unstable", label: {pt: "instável", en: "unstable"}}
    answer: 'marginalmente estável'
    accept: true
  - id: choices-pt-022
    lang: pt
    medium: paper
    spec: *verdict_marg
    answer: 'O sistema é marginalmente estável'
    accept: true
  - id: choices-pt-023
    lang: pt
    medium: moodle
    spec: *verdict_marg
    answer: 'marginalmente estavel'
    accept: true
    why: "sem acento"
  - id: choices-pt-024
    lang: pt
    medium: paper
    spec: *verdict_marg
    answer: 'estável'
    accept: false
    why: "opção errada: as raízes ±j estão sobre o eixo imaginário"
  - id: choices-pt-025
    lang: pt
    medium: paper
    spec: *verdict_marg
    answer: 'não é estável'
    accept: false
    why: "ambíguo: pode ser marginalmente estável ou instável"
  - id: choices-pt-026
    lang: pt
    medium: paper
    spec: *verdict_marg
    answer: 'marginally stable'
    accept: true
    why: "rótulo na outra língua"
  - id: choices-pt-027
    lang: pt
    medium: paper
    spec: *verdict_marg
    answer: 'estável ou marginalmente estável'
    accept: false
    why: "ambíguo: duas opções"
  - id: choices-pt-028
    lang: pt
    medium: paper
    spec: &verdict_unst
      type: choice
      expected: "unstable"
      options:
        - {id: "stable", label: {pt: "estável", en: "stable"}}
        - {id: "marginal", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "unstable", label: {pt: "instável", en: "unstable"}}
    answer: 'Instável (1 raiz no semiplano direito)'
    accept: true
  - id: choices-pt-029
    lang: pt
    medium: moodle
    spec: *verdict_unst
    answer: 'instavel'
    accept: true
  - id: choices-pt-030
    lang: pt
    medium: paper
    spec: *verdict_unst
    answer: 'marginalmente estável'
    accept: false
    why: "há uma raiz em s = 1: instável"
  - id: choices-pt-031
    lang: pt
    medium: paper
    spec: &verdict_abc
      type: choice
      expected: "b"
      options:
        - {id: "a", label: {pt: "estável", en: "stable"}}
        - {id: "b", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "c", label: {pt: "instável", en: "unstable"}}
    answer: 'alternativa B'
    accept: true
  - id: choices-pt-032
    lang: pt
    medium: paper
    spec: *verdict_abc
    answer: 'b) estável'
    accept: false
    why: "contraditório: id b (marginalmente estável) com o rótulo de a (estável)"
  - id: choices-pt-033
    lang: pt
    medium: paper
    spec: &ctrl_pi
      type: choice
      expected: "b"
      options:
        - {id: "a", label: {pt: "controlador P", en: "P controller"}}
        - {id: "b", label: {pt: "controlador PI", en: "PI controller"}}
        - {id: "c", label: {pt: "controlador PD", en: "PD controller"}}
        - {id: "d", label: {pt: "controlador PID", en: "PID controller"}}
    answer: 'controlador PI'
    accept: true
  - id: choices-pt-034
    lang: pt
    medium: paper
    spec: *ctrl_pi
    answer: 'proporcional-integral'
    accept: true
  - id: choices-pt-035
    lang: pt
    medium: moodle
    spec: *ctrl_pi
    answer: 'PID'
    accept: false
    why: "opção d, errada"
  - id: choices-pt-036
    lang: pt
    medium: paper
    spec: *ctrl_pi
    answer: 'PI ou PID'
    accept: false
    why: "ambíguo: duas opções"
  - id: choices-pt-037
    lang: pt
    medium: paper
    spec: &rejected_pi
      type: choice
      expected: "du_dy"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "du", label: {pt: "só d_u", en: "only d_u"}}
        - {id: "dy", label: {pt: "só d_y", en: "only d_y"}}
        - {id: "du_dy", label: {pt: "d_u e d_y", en: "d_u and d_y"}}
        - {id: "dn", label: {pt: "só d_n", en: "only d_n"}}
        - {id: "all", label: {pt: "d_u, d_y e d_n", en: "d_u, d_y and d_n"}}
    answer: 'd_u e d_y'
    accept: true
  - id: choices-pt-038
    lang: pt
    medium: moodle
    spec: *rejected_pi
    answer: 'du e dy'
    accept: true
  - id: choices-pt-039
    lang: pt
    medium: paper
    spec: *rejected_pi
    answer: 'só d_u'
    accept: false
    why: "o integrador também rejeita d_y"
  - id: choices-pt-040
    lang: pt
    medium: paper
    spec: *rejected_pi
    answer: 'd_u, d_y e d_n'
    accept: false
    why: "d_n nunca é rejeitado"
  - id: choices-pt-041
    lang: pt
    medium: paper
    spec: &yn_pi_du
      type: yesno
      expected: true
    answer: 'sim'
    accept: true
  - id: choices-pt-042
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'Sim.'
    accept: true
  - id: choices-pt-043
    lang: pt
    medium: moodle
    spec: *yn_pi_du
    answer: 's'
    accept: true
  - id: choices-pt-044
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'Sim, rejeita'
    accept: true
  - id: choices-pt-045
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'verdadeiro'
    accept: true
  - id: choices-pt-046
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'sim e não'
    accept: false
    why: "ambíguo"
  - id: choices-pt-047
    lang: pt
    medium: moodle
    spec: *yn_pi_du
    answer: 'não sei'
    accept: false
    why: "sem resposta"
  - id: choices-pt-048
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'depende dos ganhos'
    accept: false
    why: "não responde; o PI rejeita d_u quaisquer que sejam os ganhos"
  - id: choices-pt-049
    lang: pt
    medium: paper
    spec: *yn_pi_du
    answer: 'talvez'
    accept: false
    why: "não responde"
  - id: choices-pt-050
    lang: pt
    medium: paper
    spec: &yn_dn
      type: yesno
      expected: false
    answer: 'não'
    accept: true
  - id: choices-pt-051
    lang: pt
    medium: moodle
    spec: *yn_dn
    answer: 'nao'
    accept: true
  - id: choices-pt-052
    lang: pt
    medium: moodle
    spec: *yn_dn
    answer: 'n'
    accept: true
  - id: choices-pt-053
    lang: pt
    medium: paper
    spec: *yn_dn
    answer: 'não rejeita'
    accept: true
  - id: choices-pt-054
    lang: pt
    medium: paper
    spec: *yn_dn
    answer: 'falso'
    accept: true
  - id: choices-pt-055
    lang: pt
    medium: paper
    spec: *yn_dn
    answer: 'Sim, rejeita'
    accept: false
    why: "errado: d_n entra como a referência, y_ss = r - d_n"
  - id: choices-pt-056
    lang: pt
    medium: notebook
    spec: *yn_dn
    answer: 'False'
    accept: true
  - id: choices-pt-057
    lang: pt
    medium: paper
    spec: &yn_stable_no
      type: yesno
      expected: false
    answer: 'Não, é instável (40 > 30)'
    accept: true
  - id: choices-pt-058
    lang: pt
    medium: paper
    spec: *yn_stable_no
    answer: 'instável'
    accept: true
    why: "responde sem ambiguidade que não é estável"
  - id: choices-pt-059
    lang: pt
    medium: paper
    spec: &yn_stable_yes
      type: yesno
      expected: true
    answer: 'Sim, pois 20 < 30'
    accept: true
  - id: choices-pt-060
    lang: pt
    medium: moodle
    spec: *yn_stable_yes
    answer: 'S'
    accept: true
  - id: choices-pt-061
    lang: pt
    medium: moodle
    spec: *yn_dn
    answer: 'não sei'
    accept: false
    why: "sem resposta, embora comece com não"
  - id: choices-pt-062
    lang: pt
    medium: paper
    spec: *sc_abc
    answer: 'nenhum caso especial'
    accept: false
    why: "opção a, errada"

  # ---------------------------------------------------------------- en
  - id: choices-en-001
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'c'
    accept: true
  - id: choices-en-002
    lang: en
    medium: moodle
    spec: *sc_abc
    answer: 'option c'
    accept: true
  - id: choices-en-003
    lang: en
    medium: paper
    spec: *sc_abc
    answer: '(C)'
    accept: true
  - id: choices-en-004
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'row of zeros'
    accept: true
  - id: choices-en-005
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'special case II'
    accept: true
  - id: choices-en-006
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'case 2'
    accept: true
  - id: choices-en-007
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'a zero in the first column'
    accept: false
    why: "label of option b"
  - id: choices-en-008
    lang: en
    medium: moodle
    spec: *sc_abc
    answer: 'a or b'
    accept: false
    why: "ambiguous: two options"
  - id: choices-en-009
    lang: en
    medium: paper
    spec: *sc_abc
    answer: 'linha de zeros'
    accept: true
    why: "the Portuguese label of option c"
  - id: choices-en-010
    lang: en
    medium: paper
    spec: *sc_II
    answer: 'II'
    accept: true
  - id: choices-en-011
    lang: en
    medium: paper
    spec: *sc_II
    answer: 'Case II (row of zeros at s^1)'
    accept: true
  - id: choices-en-012
    lang: en
    medium: paper
    spec: *sc_II
    answer: 'I and II'
    accept: false
    why: "ambiguous: two cases"
  - id: choices-en-013
    lang: en
    medium: paper
    spec: *sc_II
    answer: 'no idea'
    accept: false
    why: "no answer"
  - id: choices-en-014
    lang: en
    medium: paper
    spec: *sc_I
    answer: 'I'
    accept: true
  - id: choices-en-015
    lang: en
    medium: paper
    spec: *sc_I
    answer: 'zero in the first column'
    accept: true
  - id: choices-en-016
    lang: en
    medium: moodle
    spec: *sc_I
    answer: 'none'
    accept: false
    why: "wrong option: the s^2 row starts with 0"
  - id: choices-en-017
    lang: en
    medium: paper
    spec: *sc_none
    answer: 'no special case'
    accept: true
  - id: choices-en-018
    lang: en
    medium: paper
    spec: *sc_none
    answer: 'case I'
    accept: false
    why: "wrong option"
  - id: choices-en-019
    lang: en
    medium: paper
    spec: *verdict_marg
    answer: 'marginally stable'
    accept: true
  - id: choices-en-020
    lang: en
    medium: paper
    spec: *verdict_marg
    answer: 'The system is marginally stable.'
    accept: true
  - id: choices-en-021
    lang: en
    medium: paper
    spec: *verdict_marg
    answer: 'stable'
    accept: false
    why: "wrong option: roots ±j on the imaginary axis"
  - id: choices-en-022
    lang: en
    medium: paper
    spec: *verdict_marg
    answer: 'not stable'
    accept: false
    why: "ambiguous: marginally stable or unstable"
  - id: choices-en-023
    lang: en
    medium: moodle
    spec: *verdict_marg
    answer: 'marginal'
    accept: true
    why: "the option id"
  - id: choices-en-024
    lang: en
    medium: paper
    spec: *verdict_unst
    answer: 'unstable'
    accept: true
  - id: choices-en-025
    lang: en
    medium: paper
    spec: *verdict_unst
    answer: 'instável'
    accept: true
    why: "Portuguese label"
  - id: choices-en-026
    lang: en
    medium: paper
    spec: *verdict_unst
    answer: 'stable or unstable, depends'
    accept: false
    why: "ambiguous"
  - id: choices-en-027
    lang: en
    medium: paper
    spec: *verdict_abc
    answer: 'b'
    accept: true
  - id: choices-en-028
    lang: en
    medium: paper
    spec: *verdict_abc
    answer: '(b) marginally stable'
    accept: true
  - id: choices-en-029
    lang: en
    medium: paper
    spec: *verdict_abc
    answer: 'c'
    accept: false
    why: "wrong option"
  - id: choices-en-030
    lang: en
    medium: paper
    spec: *ctrl_pi
    answer: 'PI'
    accept: true
  - id: choices-en-031
    lang: en
    medium: moodle
    spec: *ctrl_pi
    answer: 'option b'
    accept: true
  - id: choices-en-032
    lang: en
    medium: paper
    spec: *ctrl_pi
    answer: 'PD controller'
    accept: false
    why: "wrong option"
  - id: choices-en-033
    lang: en
    medium: paper
    spec: *ctrl_pi
    answer: 'proportional-integral'
    accept: true
  - id: choices-en-034
    lang: en
    medium: paper
    spec: *rejected_pi
    answer: 'd_u and d_y'
    accept: true
  - id: choices-en-035
    lang: en
    medium: notebook
    spec: *rejected_pi
    answer: 'du_dy'
    accept: true
  - id: choices-en-036
    lang: en
    medium: paper
    spec: *rejected_pi
    answer: 'none'
    accept: false
    why: "the PI's integrator rejects step d_u and d_y"
  - id: choices-en-037
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'yes'
    accept: true
  - id: choices-en-038
    lang: en
    medium: moodle
    spec: *yn_pi_du
    answer: 'y'
    accept: true
  - id: choices-en-039
    lang: en
    medium: notebook
    spec: *yn_pi_du
    answer: 'true'
    accept: true
  - id: choices-en-040
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'Yes, the integrator rejects it.'
    accept: true
  - id: choices-en-041
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'no'
    accept: false
    why: "wrong"
  - id: choices-en-042
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'yes and no'
    accept: false
    why: "ambiguous"
  - id: choices-en-043
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'maybe'
    accept: false
    why: "no answer"
  - id: choices-en-044
    lang: en
    medium: paper
    spec: *yn_pi_du
    answer: 'it depends'
    accept: false
    why: "no answer; the PI rejects d_u whatever the gains"
  - id: choices-en-045
    lang: en
    medium: paper
    spec: *yn_dn
    answer: 'no'
    accept: true
  - id: choices-en-046
    lang: en
    medium: moodle
    spec: *yn_dn
    answer: 'N'
    accept: true
  - id: choices-en-047
    lang: en
    medium: notebook
    spec: *yn_dn
    answer: 'False'
    accept: true
  - id: choices-en-048
    lang: en
    medium: paper
    spec: *yn_dn
    answer: 'No, it does not reject d_n.'
    accept: true
  - id: choices-en-049
    lang: en
    medium: paper
    spec: *yn_dn
    answer: 'yes'
    accept: false
    why: "wrong: y_ss = r - d_n"
  - id: choices-en-050
    lang: en
    medium: paper
    spec: *yn_dn
    answer: 'I don''t know'
    accept: false
    why: "no answer"
  - id: choices-en-051
    lang: en
    medium: paper
    spec: *yn_dn
    answer: 'não'
    accept: true
    why: "Portuguese 'no', unambiguous"
  - id: choices-en-052
    lang: en
    medium: paper
    spec: *yn_stable_no
    answer: 'No, it is unstable (40 > 30).'
    accept: true
  - id: choices-en-053
    lang: en
    medium: paper
    spec: *yn_stable_yes
    answer: 'Yes.'
    accept: true
  - id: choices-en-054
    lang: en
    medium: paper
    spec: *yn_stable_yes
    answer: 'no, unstable'
    accept: false
    why: "wrong: 20 < 30, the loop is stable"
  - id: choices-en-055
    lang: en
    medium: moodle
    spec: *yn_dn
    answer: 'no idea'
    accept: false
    why: "no answer, although it starts with 'no'"
