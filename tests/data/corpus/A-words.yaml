# Corpus A — answers with words: numbers in words, none/all, infinity, "tipo 1", ranges in words,
# yes/no, options by their label. Labelled by the instructor, independently of the grader.
# "K entre 0 e 20" / "K between 0 and 20" is read as the open interval (the usual reading of a
# stability range); a harmless remark in parentheses is ignored.
category: words
items:
  # ---------------------------------------------------------------- pt
  # s^3 - 3s + 2 = (s-1)^2 (s+2): two roots in the RHP
  - id: words-pt-001
    lang: pt
    medium: moodle
    spec: &w_rhp2
      type: integer
      expected: "2"
    answer: "duas"
    accept: true
  - id: words-pt-002
    lang: pt
    medium: moodle
    spec: *w_rhp2
    answer: "dois"
    accept: true
    why: "wrong gender, same number"
  - id: words-pt-003
    lang: pt
    medium: moodle
    spec: *w_rhp2
    answer: "2 raízes"
    accept: true
  - id: words-pt-004
    lang: pt
    medium: paper
    spec: *w_rhp2
    answer: "Duas raízes no semiplano direito"
    accept: true
  - id: words-pt-005
    lang: pt
    medium: notebook
    spec: *w_rhp2
    answer: "2,0"
    accept: true
    why: "a count written as a decimal is still 2"
  - id: words-pt-006
    lang: pt
    medium: moodle
    spec: *w_rhp2
    answer: "uma"
    accept: false
    why: "the double root s = 1 counts twice"
  # s^3 + 2s^2 + s + 2 = (s+2)(s^2+1): no RHP root, two on the axis
  - id: words-pt-007
    lang: pt
    medium: moodle
    spec: &w_rhp0
      type: integer
      expected: "0"
      mistakes:
        - {expected: "2", note: "axis-as-rhp"}
    answer: "nenhuma"
    accept: true
  - id: words-pt-008
    lang: pt
    medium: moodle
    spec: *w_rhp0
    answer: "zero"
    accept: true
  - id: words-pt-009
    lang: pt
    medium: moodle
    spec: *w_rhp0
    answer: "não há raízes no SPD"
    accept: true
  - id: words-pt-010
    lang: pt
    medium: paper
    spec: *w_rhp0
    answer: "duas (sobre o eixo jω)"
    accept: false
    why: "roots on the axis are not in the RHP"
  - id: words-pt-011
    lang: pt
    medium: moodle
    spec: &w_jw2
      type: integer
      expected: "2"
      mistakes:
        - {expected: "0", note: "zero-row-ignored"}
    answer: "duas: ±j"
    accept: true
    why: "the remark after the count is harmless"
  - id: words-pt-012
    lang: pt
    medium: moodle
    spec: *w_jw2
    answer: "nenhuma"
    accept: false
    why: "the row of zeros gives ±j on the axis"
  # PI on a 2nd-order plant: order 3, type 1
  - id: words-pt-013
    lang: pt
    medium: moodle
    spec: &w_order3
      type: integer
      expected: "3"
      mistakes:
        - {expected: "2", note: "order-unchanged"}
    answer: "três"
    accept: true
  - id: words-pt-014
    lang: pt
    medium: paper
    spec: *w_order3
    answer: "3ª ordem"
    accept: true
  - id: words-pt-015
    lang: pt
    medium: moodle
    spec: *w_order3
    answer: "segunda ordem"
    accept: false
    why: "the PI adds a pole at the origin"
  - id: words-pt-016
    lang: pt
    medium: moodle
    spec: &w_type1
      type: integer
      expected: "1"
      mistakes:
        - {expected: "0", note: "type-unchanged"}
    answer: "tipo 1"
    accept: true
  - id: words-pt-017
    lang: pt
    medium: moodle
    spec: *w_type1
    answer: "sistema do tipo um"
    accept: true
  - id: words-pt-018
    lang: pt
    medium: moodle
    spec: *w_type1
    answer: "tipo 0"
    accept: false
    why: "type of the plant, not of K(s)P(s)"
  # PID: two zeros
  - id: words-pt-019
    lang: pt
    medium: moodle
    spec: &w_zc2
      type: integer
      expected: "2"
    answer: "dois zeros"
    accept: true
  # P action: the controller adds no zero
  - id: words-pt-020
    lang: pt
    medium: moodle
    spec: &w_nozeros
      type: list
      expected: "[]"
    answer: "nenhum"
    accept: true
  - id: words-pt-021
    lang: pt
    medium: moodle
    spec: *w_nozeros
    answer: "não há zeros"
    accept: true
  - id: words-pt-022
    lang: pt
    medium: moodle
    spec: *w_nozeros
    answer: "0"
    accept: false
    why: "0 is a zero at s = 0, not 'none'"
  # e_ss to a ramp, type 0: infinite
  - id: words-pt-023
    lang: pt
    medium: moodle
    spec: &w_inf
      type: number
      expected: "oo"
    answer: "infinito"
    accept: true
  - id: words-pt-024
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "Infinito"
    accept: true
  - id: words-pt-025
    lang: pt
    medium: paper
    spec: *w_inf
    answer: "infinita"
    accept: true
    why: "feminine (a diferença é infinita)"
  - id: words-pt-026
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "tende a infinito"
    accept: true
  - id: words-pt-027
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "∞"
    accept: true
  - id: words-pt-028
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "o erro cresce sem limite"
    accept: true
    why: "the prompt's own words for oo"
  - id: words-pt-029
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "não existe"
    accept: false
    why: "vague: could mean an unstable loop; oo or ∞ is asked"
  - id: words-pt-030
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: "-∞"
    accept: false
    why: "wrong sign"
  # s^3 + 3s^2 + (K^2 + 3)s + 1: stable for every real K
  - id: words-pt-031
    lang: pt
    medium: moodle
    spec: &w_allK
      type: set
      expected: "(-oo, oo)"
      variable: K
      names: [K]
    answer: "todo K"
    accept: true
  - id: words-pt-032
    lang: pt
    medium: moodle
    spec: *w_allK
    answer: "qualquer K"
    accept: true
  - id: words-pt-033
    lang: pt
    medium: moodle
    spec: *w_allK
    answer: "para todo K > 0"
    accept: false
    why: "negative K are stable too"
  # s^3 + 4s^2 + (K+3)s + 2K: stable for K > 0
  - id: words-pt-034
    lang: pt
    medium: moodle
    spec: &w_posK
      type: set
      expected: "(0, oo)"
      variable: K
      names: [K]
    answer: "para todo K > 0"
    accept: true
  - id: words-pt-035
    lang: pt
    medium: moodle
    spec: *w_posK
    answer: "K positivo"
    accept: true
  - id: words-pt-036
    lang: pt
    medium: moodle
    spec: *w_posK
    answer: "qualquer K"
    accept: false
    why: "K ≤ 0 is not stable"
  # (0, 20): G = 1/(s(s+2)), H = 8/(s+8)
  - id: words-pt-037
    lang: pt
    medium: moodle
    spec: &w_r20
      type: set
      expected: "(0, 20)"
      variable: K
      names: [K]
    answer: "K entre 0 e 20"
    accept: true
    why: "'entre' read as the open interval"
  - id: words-pt-038
    lang: pt
    medium: moodle
    spec: *w_r20
    answer: "K > 0 e K < 20"
    accept: true
  - id: words-pt-039
    lang: pt
    medium: moodle
    spec: *w_r20
    answer: "K > 0 ou K < 20"
    accept: false
    why: "'ou' is a union: every K"
  - id: words-pt-040
    lang: pt
    medium: paper
    spec: *w_r20
    answer: "K maior que zero e menor que vinte"
    accept: true
  - id: words-pt-041
    lang: pt
    medium: moodle
    spec: *w_r20
    answer: "K menor que 20"
    accept: false
    why: "lower bound missing"
  # (15/2, oo)
  - id: words-pt-042
    lang: pt
    medium: moodle
    spec: &w_range
      type: set
      expected: "(15/2, oo)"
      variable: K
      names: [K]
    answer: "K maior que 7,5"
    accept: true
  - id: words-pt-043
    lang: pt
    medium: moodle
    spec: *w_range
    answer: "K maior ou igual a 7,5"
    accept: false
    why: "closed at 7.5"
  - id: words-pt-044
    lang: pt
    medium: moodle
    spec: *w_range
    answer: "K > 7,5 (acima do ganho crítico)"
    accept: true
  - id: words-pt-045
    lang: pt
    medium: moodle
    spec: &w_kcr
      type: number
      expected: "15/2"
    answer: "7,5 (ganho crítico)"
    accept: true
    why: "remark in parentheses ignored"
  - id: words-pt-046
    lang: pt
    medium: paper
    spec: *w_kcr
    answer: "sete e meio"
    accept: true
  # P control: is a step d_u rejected? no
  - id: words-pt-047
    lang: pt
    medium: moodle
    spec: &w_no
      type: yesno
      expected: false
      mistakes:
        - {expected: true, note: "p-rejects-du"}
    answer: "não"
    accept: true
  - id: words-pt-048
    lang: pt
    medium: moodle
    spec: *w_no
    answer: "Nao, o P deixa erro"
    accept: true
    why: "no accent; the explanation is harmless"
  - id: words-pt-049
    lang: pt
    medium: moodle
    spec: *w_no
    answer: "sim"
    accept: false
    why: "a P controller leaves a step d_u in y_ss"
  # PI: step d_u rejected? yes
  - id: words-pt-050
    lang: pt
    medium: moodle
    spec: &w_yes
      type: yesno
      expected: true
    answer: "Sim."
    accept: true
  - id: words-pt-051
    lang: pt
    medium: moodle
    spec: &w_rej
      type: choice
      expected: "du_dy"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "du", label: {pt: "só d_u", en: "only d_u"}}
        - {id: "dy", label: {pt: "só d_y", en: "only d_y"}}
        - {id: "du_dy", label: {pt: "d_u e d_y", en: "d_u and d_y"}}
        - {id: "dn", label: {pt: "só d_n", en: "only d_n"}}
        - {id: "all", label: {pt: "d_u, d_y e d_n", en: "d_u, d_y and d_n"}}
      mistakes:
        - {expected: "all", note: "dn-rejected"}
        - {expected: "none", note: "integrator-ignored"}
    answer: "d_u e d_y"
    accept: true
    why: "the option's label"
  - id: words-pt-052
    lang: pt
    medium: moodle
    spec: *w_rej
    answer: "todos"
    accept: false
    why: "d_n is never rejected"
  - id: words-pt-053
    lang: pt
    medium: moodle
    spec: &w_verdict
      type: choice
      expected: "marginal"
      options:
        - {id: "stable", label: {pt: "estável", en: "stable"}}
        - {id: "marginal", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "unstable", label: {pt: "instável", en: "unstable"}}
      mistakes:
        - {expected: "stable", note: "zero-row-stable"}
    answer: "marginalmente estável"
    accept: true
  - id: words-pt-054
    lang: pt
    medium: moodle
    spec: *w_verdict
    answer: "estável"
    accept: false
    why: "the row of zeros puts ±j on the axis: marginally stable"
  - id: words-pt-055
    lang: pt
    medium: moodle
    spec: &w_ctrl
      type: choice
      expected: "PI"
      options:
        - {id: "P", label: {pt: "P (proporcional)", en: "P (proportional)"}}
        - {id: "PD", label: {pt: "PD (proporcional-derivativo)", en: "PD (proportional-derivative)"}}
        - {id: "PI", label: {pt: "PI (proporcional-integral)", en: "PI (proportional-integral)"}}
    answer: "o proporcional-integral"
    accept: true

  - id: words-pt-056
    lang: pt
    medium: moodle
    spec: *w_rhp2
    answer: 'nenhuma'
    accept: false
    why: "two sign changes in the first column"
  - id: words-pt-057
    lang: pt
    medium: moodle
    spec: *w_order3
    answer: 'quatro'
    accept: false
    why: "order 3"
  - id: words-pt-058
    lang: pt
    medium: moodle
    spec: *w_inf
    answer: 'zero'
    accept: false
    why: "a type-0 loop does not follow a ramp"
  - id: words-pt-059
    lang: pt
    medium: moodle
    spec: *w_r20
    answer: 'K maior que 20'
    accept: false
    why: "that is the unstable side"
  - id: words-pt-060
    lang: pt
    medium: moodle
    spec: *w_range
    answer: 'K menor que 7,5'
    accept: false
    why: "that is the unstable side"
  - id: words-pt-061
    lang: pt
    medium: paper
    spec: *w_kcr
    answer: 'sete'
    accept: false
    why: "7.5, not 7"
  - id: words-pt-062
    lang: pt
    medium: moodle
    spec: *w_yes
    answer: 'não'
    accept: false
    why: "the PI integrator rejects a step d_u"
  - id: words-pt-063
    lang: pt
    medium: moodle
    spec: *w_ctrl
    answer: 'P'
    accept: false
    why: "a P controller leaves an offset"
  - id: words-pt-064
    lang: pt
    medium: moodle
    spec: *w_zc2
    answer: 'um zero'
    accept: false
    why: "a PID adds two zeros"

  - id: words-pt-065
    lang: pt
    medium: moodle
    spec: *w_kcr
    answer: "7.5 (ganho crítico)"
    accept: true
    why: "decimal point in Portuguese; remark ignored"
  - id: words-pt-066
    lang: pt
    medium: moodle
    spec: *w_r20
    answer: "K positivo e menor que 20"
    accept: true

  # ---------------------------------------------------------------- en
  - id: words-en-001
    lang: en
    medium: moodle
    spec: *w_rhp2
    answer: "two"
    accept: true
  - id: words-en-002
    lang: en
    medium: moodle
    spec: *w_rhp2
    answer: "2 roots"
    accept: true
  - id: words-en-003
    lang: en
    medium: paper
    spec: *w_rhp2
    answer: "Two roots in the RHP"
    accept: true
  - id: words-en-004
    lang: en
    medium: moodle
    spec: *w_rhp2
    answer: "one"
    accept: false
    why: "the double root counts twice"
  - id: words-en-005
    lang: en
    medium: notebook
    spec: *w_rhp2
    answer: "2.0"
    accept: true
    why: "a count written as a decimal is still 2"
  - id: words-en-006
    lang: en
    medium: moodle
    spec: *w_rhp0
    answer: "none"
    accept: true
  - id: words-en-007
    lang: en
    medium: moodle
    spec: *w_rhp0
    answer: "zero"
    accept: true
  - id: words-en-008
    lang: en
    medium: moodle
    spec: *w_rhp0
    answer: "no roots"
    accept: true
  - id: words-en-009
    lang: en
    medium: moodle
    spec: *w_rhp0
    answer: "0 (two on the jw axis)"
    accept: true
    why: "remark in parentheses"
  - id: words-en-010
    lang: en
    medium: moodle
    spec: *w_rhp0
    answer: "two"
    accept: false
    why: "axis roots counted as RHP"
  - id: words-en-011
    lang: en
    medium: moodle
    spec: *w_jw2
    answer: "2 (±j)"
    accept: true
  - id: words-en-012
    lang: en
    medium: moodle
    spec: *w_order3
    answer: "third order"
    accept: true
  - id: words-en-013
    lang: en
    medium: moodle
    spec: *w_order3
    answer: "3rd"
    accept: true
  - id: words-en-014
    lang: en
    medium: moodle
    spec: &w_type2
      type: integer
      expected: "2"
    answer: "type 2"
    accept: true
  - id: words-en-015
    lang: en
    medium: moodle
    spec: *w_type2
    answer: "type two"
    accept: true
  - id: words-en-016
    lang: en
    medium: moodle
    spec: *w_type2
    answer: "type 1"
    accept: false
    why: "two integrators in the loop: type 2"
  - id: words-en-017
    lang: en
    medium: moodle
    spec: *w_nozeros
    answer: "none"
    accept: true
  - id: words-en-018
    lang: en
    medium: moodle
    spec: *w_nozeros
    answer: "no zeros"
    accept: true
  - id: words-en-019
    lang: en
    medium: moodle
    spec: *w_nozeros
    answer: "0"
    accept: false
    why: "a zero at s = 0"
  - id: words-en-020
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "infinite"
    accept: true
  - id: words-en-021
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "Infinity"
    accept: true
  - id: words-en-022
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "inf"
    accept: true
  - id: words-en-023
    lang: en
    medium: notebook
    spec: *w_inf
    answer: "np.inf"
    accept: true
  - id: words-en-024
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "goes to infinity"
    accept: true
  - id: words-en-025
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "unbounded"
    accept: true
  - id: words-en-026
    lang: en
    medium: notebook
    spec: *w_inf
    answer: "-inf"
    accept: false
    why: "wrong sign"
  - id: words-en-027
    lang: en
    medium: moodle
    spec: *w_inf
    answer: "undefined"
    accept: false
    why: "oo is asked"
  - id: words-en-028
    lang: en
    medium: moodle
    spec: &w_kpinf
      type: number
      expected: "oo"
    answer: "∞"
    accept: true
  - id: words-en-029
    lang: en
    medium: moodle
    spec: *w_kpinf
    answer: "0"
    accept: false
    why: "Kp of a type-1 loop is infinite"
  - id: words-en-030
    lang: en
    medium: moodle
    spec: *w_allK
    answer: "all K"
    accept: true
  - id: words-en-031
    lang: en
    medium: moodle
    spec: *w_allK
    answer: "for every real K"
    accept: true
  - id: words-en-032
    lang: en
    medium: moodle
    spec: *w_allK
    answer: "all K > 0"
    accept: false
    why: "negative K are stable too"
  - id: words-en-033
    lang: en
    medium: moodle
    spec: *w_posK
    answer: "all K > 0"
    accept: true
  - id: words-en-034
    lang: en
    medium: moodle
    spec: *w_posK
    answer: "any K"
    accept: false
    why: "K ≤ 0 is not stable"
  - id: words-en-035
    lang: en
    medium: moodle
    spec: *w_r20
    answer: "K between 0 and 20"
    accept: true
  - id: words-en-036
    lang: en
    medium: moodle
    spec: *w_r20
    answer: "K > 0 and K < 20"
    accept: true
  - id: words-en-037
    lang: en
    medium: moodle
    spec: *w_r20
    answer: "K > 0 or K < 20"
    accept: false
    why: "'or' is a union: every K"
  - id: words-en-038
    lang: en
    medium: moodle
    spec: *w_r20
    answer: "0 < K < 20 (critical gain 20)"
    accept: true
  - id: words-en-039
    lang: en
    medium: moodle
    spec: *w_range
    answer: "K greater than 7.5"
    accept: true
  - id: words-en-040
    lang: en
    medium: moodle
    spec: *w_range
    answer: "K at least 7.5"
    accept: false
    why: "closed at 7.5"
  - id: words-en-041
    lang: en
    medium: moodle
    spec: *w_range
    answer: "K greater than 7,5"
    accept: false
    why: "decimal comma in English"
  - id: words-en-042
    lang: en
    medium: moodle
    spec: *w_kcr
    answer: "7.5 (critical gain)"
    accept: true
  - id: words-en-043
    lang: en
    medium: paper
    spec: *w_kcr
    answer: "seven and a half"
    accept: true
  - id: words-en-044
    lang: en
    medium: moodle
    spec: *w_no
    answer: "No, the P controller leaves an offset"
    accept: true
  - id: words-en-045
    lang: en
    medium: notebook
    spec: *w_no
    answer: "False"
    accept: true
    why: "Python boolean for 'no'"
  - id: words-en-046
    lang: en
    medium: moodle
    spec: *w_no
    answer: "yes"
    accept: false
    why: "a P controller leaves a step d_u in y_ss"
  - id: words-en-047
    lang: en
    medium: notebook
    spec: *w_yes
    answer: "True"
    accept: true
  - id: words-en-048
    lang: en
    medium: moodle
    spec: *w_rej
    answer: "d_u and d_y"
    accept: true
  - id: words-en-049
    lang: en
    medium: moodle
    spec: *w_rej
    answer: "all"
    accept: false
    why: "d_n is never rejected"
  - id: words-en-050
    lang: en
    medium: moodle
    spec: *w_verdict
    answer: "unstable"
    accept: false
    why: "roots ±j on the axis, none in the RHP: marginally stable"
  - id: words-en-051
    lang: en
    medium: moodle
    spec: *w_ctrl
    answer: "PD"
    accept: false
    why: "only the integrator rejects a step d_u"
  - id: words-en-052
    lang: en
    medium: moodle
    spec: *w_zc2
    answer: 'one'
    accept: false
    why: "a PID adds two zeros"
  - id: words-en-053
    lang: en
    medium: moodle
    spec: *w_order3
    answer: 'second order'
    accept: false
    why: "the PI adds a pole"
  - id: words-en-054
    lang: en
    medium: moodle
    spec: *w_rhp2
    answer: 'none'
    accept: false
    why: "two sign changes"
  - id: words-en-055
    lang: en
    medium: moodle
    spec: *w_range
    answer: 'K less than 7.5'
    accept: false
    why: "the unstable side"
  - id: words-en-056
    lang: en
    medium: moodle
    spec: *w_r20
    answer: 'K > 20'
    accept: false
    why: "the unstable side"
  - id: words-en-057
    lang: en
    medium: moodle
    spec: *w_yes
    answer: 'no'
    accept: false
    why: "the PI integrator rejects a step d_u"
  - id: words-en-058
    lang: en
    medium: moodle
    spec: *w_kcr
    answer: 'fifteen'
    accept: false
    why: "15/2, not 15"
  - id: words-en-059
    lang: en
    medium: moodle
    spec: *w_type1
    answer: 'type zero'
    accept: false
    why: "the PI makes the loop type 1"
  - id: words-en-060
    lang: en
    medium: moodle
    spec: *w_posK
    answer: "K positive"
    accept: true
