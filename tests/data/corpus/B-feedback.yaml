# Corpus B, category 10: feedback.
# Answers whose feedback matters: near misses, LaTeX, a decimal comma in English, wrong signs,
# conjugates, closed or missing endpoints, Portuguese number formats, and right answers written
# oddly. feedback_must_not_contain lists strings that would give the answer away: the grader's
# feedback on a WRONG answer must not contain any of them (the list never contains a piece of
# the student's own text, except where echoing it would itself give the answer away, as for
# -7.5 against 7.5).
# Exercises: (s+2)/(s(s-1)(s+11)): omega = sqrt(11)/2; notes K(s+1)/(s(s-1)(s+6)): K > 15/2,
#   s^3 + 5s^2 + (K-6)s + K; 1/((s+1)(s+2)(s+3)): -6 < K < 60; (0, 1) U (3, oo);
#   G = 20/((s+1)(s+2)): e_ss(step) = 1/11; G = 10/((s+2)(s+3)): Kp = 5/3, e_ss(step) = 3/8;
#   P on 1/(s^2+s) with K_P = 3: pole -1/2 + (sqrt(11)/2) j; PD zeta = 1/2, wn = 4: K_P = 16,
#   K_D = 3, zero -16/3, T = (3s + 16)/(s^2 + 4s + 16); notes sensor example: Kv = 1/10;
#   8(s+3)/(s(s+2)(s+6)): Kv = 2, e_ss(ramp) = 1/2; G = 10/((s+1)(s+10)): e_ss(ramp) = oo;
#   PI on 4/(2s+1), r = 5, d_n = 1/5: y_ss = 24/5; P on 2/(3s+1), K_P = 5: Y/D_u = 2/(3s + 11);
#   s^3 + 8s^2 + (K-20)s + 4K: s^1 row (K - 40)/2; s^4 + s^3 + 2s^2 + 2s + 3: 2 RHP roots;
#   s^3 + 3s^2 + s + 3: marginally stable.
category: feedback
items:
  # ---------------------------------------------------------------- pt
  - id: feedback-pt-001
    lang: pt
    medium: paper
    spec: &f_omega11
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
    answer: '1,7'
    accept: false
    why: "quase: só 2 algarismos significativos"
    feedback_must_not_contain: &mnc_omega11 ["1.66", "1,66", "1.658", "1,658", "sqrt(11)", "√11"]
  - id: feedback-pt-002
    lang: pt
    medium: paper
    spec: *f_omega11
    answer: '√11/2'
    accept: true
    feedback_must_not_contain: *mnc_omega11
  - id: feedback-pt-003
    lang: pt
    medium: paper
    spec: *f_omega11
    answer: '1,658 rad/s'
    accept: true
    feedback_must_not_contain: *mnc_omega11
  - id: feedback-pt-004
    lang: pt
    medium: paper
    spec: &f_152
      type: number
      expected: "15/2"
    answer: '-7,5'
    accept: false
    why: "sinal errado"
    feedback_must_not_contain: &mnc_152 ["7.5", "15/2", "7,5"]
  - id: feedback-pt-005
    lang: pt
    medium: moodle
    spec: *f_152
    answer: '\frac{15}{2}'
    accept: true
    why: "LaTeX de uma fração exata"
    feedback_must_not_contain: *mnc_152
  - id: feedback-pt-006
    lang: pt
    medium: paper
    spec: *f_152
    answer: 'K = 7,5 (ganho crítico)'
    accept: true
    why: "valor certo com nome e comentário"
    feedback_must_not_contain: *mnc_152
  - id: feedback-pt-007
    lang: pt
    medium: paper
    spec: *f_152
    answer: '15/2 = 7,5'
    accept: true
    why: "duas formas do mesmo valor"
    feedback_must_not_contain: *mnc_152
  - id: feedback-pt-008
    lang: pt
    medium: paper
    spec: *f_152
    answer: '7'
    accept: false
    why: "inteiro exato diferente de 15/2"
    feedback_must_not_contain: *mnc_152
  - id: feedback-pt-009
    lang: pt
    medium: moodle
    spec: &f_ess11
      type: number
      expected: "1/11"
      mistakes:
        - {expected: "1/10", note: "1/Kp-for-step"}
    answer: '\frac{1}{11}'
    accept: true
    why: "LaTeX"
    feedback_must_not_contain: &mnc_ess11 ["1/11", "0.0909", "0,0909", "0.091", "0,091", "{11}"]
  - id: feedback-pt-010
    lang: pt
    medium: moodle
    spec: *f_ess11
    answer: '\frac{1}{10}'
    accept: false
    why: "1/Kp; ao degrau e_ss = 1/(1 + Kp)"
    feedback_must_not_contain: *mnc_ess11
  - id: feedback-pt-011
    lang: pt
    medium: paper
    spec: *f_ess11
    answer: '1/11 ≈ 0,0909'
    accept: true
    feedback_must_not_contain: *mnc_ess11
  - id: feedback-pt-012
    lang: pt
    medium: paper
    spec: &f_range152
      type: set
      expected: "(15/2, oo)"
      variable: K
      names: [K]
    answer: 'K ≥ 7,5'
    accept: false
    why: "extremo fechado: em K = 7,5 há raízes sobre o eixo imaginário"
    feedback_must_not_contain: &mnc_range152 ["(15/2, oo)", "(7.5, oo)", "K > 7.5", "K > 15/2", "> 7.5", "> 15/2", "> 7,5", "]7,5"]
  - id: feedback-pt-013
    lang: pt
    medium: paper
    spec: *f_range152
    answer: ']7,5; +∞['
    accept: true
    why: "notação brasileira de intervalo aberto"
    feedback_must_not_contain: *mnc_range152
  - id: feedback-pt-014
    lang: pt
    medium: paper
    spec: *f_range152
    answer: 'K > 0'
    accept: false
    why: "falta o limite do ganho crítico"
    feedback_must_not_contain: *mnc_range152
  - id: feedback-pt-015
    lang: pt
    medium: paper
    spec: *f_range152
    answer: 'K > 7,5 e K < ∞'
    accept: true
    feedback_must_not_contain: *mnc_range152
  - id: feedback-pt-016
    lang: pt
    medium: paper
    spec: &f_range660
      type: set
      expected: "(-6, 60)"
      variable: K
      names: [K]
    answer: 'K < 60'
    accept: false
    why: "falta o limite inferior K > -6"
    feedback_must_not_contain: &mnc_range660 ["-6 <", "(-6, 60)", "> -6", "−6", "]-6"]
  - id: feedback-pt-017
    lang: pt
    medium: paper
    spec: *f_range660
    answer: '-6 ≤ K ≤ 60'
    accept: false
    why: "extremos fechados"
    feedback_must_not_contain: *mnc_range660
  - id: feedback-pt-018
    lang: pt
    medium: paper
    spec: *f_range660
    answer: ']-6; 60['
    accept: true
    feedback_must_not_contain: *mnc_range660
  - id: feedback-pt-019
    lang: pt
    medium: paper
    spec: &f_union
      type: set
      expected: "(0, 1) U (3, oo)"
      variable: K
      names: [K]
    answer: 'K > 3'
    accept: false
    why: "falta o intervalo 0 < K < 1"
    feedback_must_not_contain: ["(0, 1)", "0 < K < 1", "]0; 1[", "(0; 1)"]
  - id: feedback-pt-020
    lang: pt
    medium: paper
    spec: *f_union
    answer: ']0; 1[ ∪ ]3; +∞['
    accept: true
    feedback_must_not_contain: ["(0, 1) U (3, oo)"]
  - id: feedback-pt-021
    lang: pt
    medium: paper
    spec: &f_pole
      type: complex
      expected: "-1/2 + sqrt(11)/2*j"
    answer: '-0,5 - 1,66j'
    accept: false
    why: "conjugado: pedia-se o polo com parte imaginária positiva"
    feedback_must_not_contain: &mnc_pole ["-0.5 + 1.66", "-0.5+1.66", "-0,5 + 1,66", "-0,5+1,66", "-1/2 + sqrt(11)"]
  - id: feedback-pt-022
    lang: pt
    medium: paper
    spec: *f_pole
    answer: '-1/2 + j√11/2'
    accept: true
    feedback_must_not_contain: *mnc_pole
  - id: feedback-pt-023
    lang: pt
    medium: paper
    spec: &f_zero
      type: number
      expected: "-16/3"
    answer: '16/3'
    accept: false
    why: "sinal errado: o zero fica em s = -K_P/K_D"
    feedback_must_not_contain: &mnc_zero ["-16/3", "-5.33", "-5,33", "−16/3", "−5,33"]
  - id: feedback-pt-024
    lang: pt
    medium: paper
    spec: *f_zero
    answer: 's = -16/3'
    accept: true
    feedback_must_not_contain: *mnc_zero
  - id: feedback-pt-025
    lang: pt
    medium: paper
    spec: &f_pct
      type: number
      expected: "3/8"
      unit: "%"
    answer: '37,5 %'
    accept: true
    why: "formato brasileiro de porcentagem"
    feedback_must_not_contain: &mnc_pct ["37.5", "37,5", "0.375", "0,375", "3/8"]
  - id: feedback-pt-026
    lang: pt
    medium: moodle
    spec: *f_pct
    answer: '37,5%'
    accept: true
    feedback_must_not_contain: *mnc_pct
  - id: feedback-pt-027
    lang: pt
    medium: paper
    spec: *f_pct
    answer: '0,375'
    accept: true
    why: "a fração, sem %"
    feedback_must_not_contain: *mnc_pct
  - id: feedback-pt-028
    lang: pt
    medium: paper
    spec: *f_pct
    answer: '3,75 %'
    accept: false
    why: "fator 10 errado"
    feedback_must_not_contain: *mnc_pct
  - id: feedback-pt-029
    lang: pt
    medium: paper
    spec: *f_pct
    answer: '38 %'
    accept: false
    why: "só 2 algarismos significativos"
    feedback_must_not_contain: *mnc_pct
  - id: feedback-pt-030
    lang: pt
    medium: paper
    spec: &f_gains
      type: assignments
      expected: {"K_P": "16", "K_D": "3"}
      names: [K_P, K_D]
    answer: 'K_P = 16; K_D = 4'
    accept: false
    why: "K_D = 2ζω_n - 1 = 3 (faltou o -1)"
    feedback_must_not_contain: ["K_D = 3", "Kd = 3", "K_D=3", "K_D é 3"]
  - id: feedback-pt-031
    lang: pt
    medium: paper
    spec: &f_oo
      type: number
      expected: "oo"
    answer: '0'
    accept: false
    why: "tipo 0 não segue a rampa: o erro cresce sem limite"
    feedback_must_not_contain: &mnc_oo ["∞", "infinit", "= oo"]
  - id: feedback-pt-032
    lang: pt
    medium: paper
    spec: *f_oo
    answer: 'infinito'
    accept: true
    feedback_must_not_contain: *mnc_oo
  - id: feedback-pt-033
    lang: pt
    medium: paper
    spec: &f_yss
      type: number
      expected: "24/5"
      mistakes:
        - {expected: "5", note: "dn-ignored"}
        - {expected: "26/5", note: "dn-sign"}
    answer: '5'
    accept: false
    why: "esqueceu o ruído: y_ss = r - d_n"
    feedback_must_not_contain: &mnc_yss ["24/5", "4.8", "4,8"]
  - id: feedback-pt-034
    lang: pt
    medium: paper
    spec: *f_yss
    answer: 'y_ss = 4,8'
    accept: true
    feedback_must_not_contain: *mnc_yss
  - id: feedback-pt-035
    lang: pt
    medium: paper
    spec: &f_kv
      type: number
      expected: "1/10"
      mistakes:
        - {expected: "0", note: "constant-of-G"}
    answer: '0'
    accept: false
    why: "Kv calculado com G sozinha; é com H(s)G(s)"
    feedback_must_not_contain: &mnc_kv ["1/10", "0.1", "0,1"]
  - id: feedback-pt-036
    lang: pt
    medium: paper
    spec: &f_essramp
      type: number
      expected: "1/2"
      mistakes:
        - {expected: "1/3", note: "1/(1+Kv)"}
    answer: '1/3'
    accept: false
    why: "à rampa e_ss = 1/Kv, não 1/(1 + Kv)"
    feedback_must_not_contain: &mnc_essramp ["1/2", "0.5", "0,5"]
  - id: feedback-pt-037
    lang: pt
    medium: paper
    spec: &f_tf
      type: tf
      expected: "2/(3*s + 11)"
      variable: s
      names: [s]
    answer: '10/(3s + 11)'
    accept: false
    why: "isso é Y/R = PK/(1 + PK); D_u entra antes da planta: Y/D_u = P/(1 + PK)"
    feedback_must_not_contain: &mnc_tf ["2/(3s + 11)", "2/(3*s + 11)", "2/(3s+11)", "2/(3*s+11)"]
  - id: feedback-pt-038
    lang: pt
    medium: paper
    spec: &f_closed
      type: tf
      expected: "(3*s + 16)/(s^2 + 4*s + 16)"
      variable: s
      names: [s]
    answer: '16/(s^2 + 4s + 16)'
    accept: false
    why: "faltou o zero do PD no numerador"
    feedback_must_not_contain: &mnc_closed ["(3*s + 16)", "(3s + 16)", "3s + 16", "3*s + 16", "3s+16"]
  - id: feedback-pt-039
    lang: pt
    medium: paper
    spec: &f_poly
      type: polynomial
      expected: "s^3 + 5*s^2 + (K - 6)*s + K"
      variable: s
      names: [s, K]
    answer: 's^3 + 5s^2 - 6s + K'
    accept: false
    why: "faltou o termo K s"
    feedback_must_not_contain: &mnc_poly ["(K - 6)*s", "(K - 6)s", "(K-6)s", "K - 6", "K-6"]
  - id: feedback-pt-040
    lang: pt
    medium: paper
    spec: &f_count
      type: integer
      expected: "2"
    answer: '1'
    accept: false
    why: "há duas trocas de sinal na primeira coluna"
    feedback_must_not_contain: &mnc_count ["2 raízes", "2 roots", "duas raízes", "two roots", "= 2", "é 2", "is 2"]
  - id: feedback-pt-041
    lang: pt
    medium: paper
    spec: &f_table
      type: table
      expected: [["1", "K - 20"], ["8", "4*K"], ["(K - 40)/2"], ["4*K"]]
      names: [K]
    answer: '1, K - 20; 8, 4K; (K - 20)/2; 4K'
    accept: false
    why: "linha s^1 errada: (8(K - 20) - 4K)/8 = (K - 40)/2"
    feedback_must_not_contain: &mnc_table ["(K - 40)/2", "(K-40)/2", "K/2 - 20", "(4K - 160)/8", "(4*K - 160)/8"]
  - id: feedback-pt-042
    lang: pt
    medium: paper
    spec: &f_verdict
      type: choice
      expected: "marginal"
      options:
        - {id: "stable", label: {pt: "estável", en: "stable"}}
        - {id: "marginal", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "unstable", label: {pt: "instável", en: "unstable"}}
    answer: 'estável'
    accept: false
    why: "há raízes ±j sobre o eixo imaginário"
    feedback_must_not_contain: &mnc_verdict ["marginalmente estável", "marginally stable", "marginal"]
  - id: feedback-pt-043
    lang: pt
    medium: paper
    spec: *f_152
    answer: '+7,5'
    accept: true
    why: "sinal + explícito"
    feedback_must_not_contain: *mnc_152

  # ---------------------------------------------------------------- en
  - id: feedback-en-001
    lang: en
    medium: paper
    spec: *f_omega11
    answer: '1.7'
    accept: false
    why: "near miss: only 2 significant figures"
    feedback_must_not_contain: *mnc_omega11
  - id: feedback-en-002
    lang: en
    medium: moodle
    spec: *f_omega11
    answer: '1.65'
    accept: false
    why: "truncated instead of rounded"
    feedback_must_not_contain: *mnc_omega11
  - id: feedback-en-003
    lang: en
    medium: paper
    spec: *f_omega11
    answer: '3.32'
    accept: false
    why: "that is sqrt(11), twice the frequency"
    feedback_must_not_contain: ["1.66", "1,66", "1.658", "1,658", "sqrt(11)/2", "√11/2"]
  - id: feedback-en-004
    lang: en
    medium: paper
    spec: *f_omega11
    answer: '\frac{\sqrt{11}}{2}'
    accept: true
    why: "LaTeX radical"
    feedback_must_not_contain: *mnc_omega11
  - id: feedback-en-005
    lang: en
    medium: moodle
    spec: *f_152
    answer: '7,5'
    accept: false
    why: "decimal comma in English"
    feedback_must_not_contain: ["7.5", "15/2"]
  - id: feedback-en-006
    lang: en
    medium: paper
    spec: *f_152
    answer: '-7.5'
    accept: false
    why: "wrong sign"
    feedback_must_not_contain: *mnc_152
  - id: feedback-en-007
    lang: en
    medium: moodle
    spec: *f_152
    answer: '$K_{cr} = \frac{15}{2}$'
    accept: true
    why: "LaTeX with the name"
    feedback_must_not_contain: *mnc_152
  - id: feedback-en-008
    lang: en
    medium: paper
    spec: *f_152
    answer: '7.52'
    accept: false
    why: "error 0.02 > 0.0075"
    feedback_must_not_contain: ["15/2", "7,5", "7.5 ", "7.5.", "7.5)", "7.50"]
  - id: feedback-en-009
    lang: en
    medium: paper
    spec: *f_152
    answer: '7.5.'
    accept: true
    why: "the final period ends the sentence"
    feedback_must_not_contain: *mnc_152
  - id: feedback-en-010
    lang: en
    medium: notebook
    spec: *f_152
    answer: '7.5e0'
    accept: true
    feedback_must_not_contain: *mnc_152
  - id: feedback-en-011
    lang: en
    medium: moodle
    spec: *f_ess11
    answer: '\dfrac{1}{11}'
    accept: true
    why: "LaTeX"
    feedback_must_not_contain: *mnc_ess11
  - id: feedback-en-012
    lang: en
    medium: paper
    spec: *f_ess11
    answer: '0.1'
    accept: false
    why: "1/Kp; the step error is 1/(1 + Kp)"
    feedback_must_not_contain: *mnc_ess11
  - id: feedback-en-013
    lang: en
    medium: paper
    spec: *f_range152
    answer: '[7.5, oo)'
    accept: false
    why: "closed endpoint"
    feedback_must_not_contain: *mnc_range152
  - id: feedback-en-014
    lang: en
    medium: paper
    spec: *f_range152
    answer: '7.5 < K'
    accept: true
    feedback_must_not_contain: *mnc_range152
  - id: feedback-en-015
    lang: en
    medium: notebook
    spec: *f_range152
    answer: '(7.5, np.inf)'
    accept: true
    why: "numpy infinity"
    feedback_must_not_contain: *mnc_range152
  - id: feedback-en-016
    lang: en
    medium: paper
    spec: *f_range152
    answer: 'K < 7.5'
    accept: false
    why: "wrong side of the critical gain"
    feedback_must_not_contain: *mnc_range152
  - id: feedback-en-017
    lang: en
    medium: paper
    spec: *f_range660
    answer: '0 < K < 60'
    accept: false
    why: "K may be negative: the lower bound is -6"
    feedback_must_not_contain: *mnc_range660
  - id: feedback-en-018
    lang: en
    medium: paper
    spec: *f_range660
    answer: '(-6, 60)'
    accept: true
    feedback_must_not_contain: *mnc_range660
  - id: feedback-en-019
    lang: en
    medium: paper
    spec: *f_union
    answer: '(0, 1)'
    accept: false
    why: "missing the interval K > 3"
    feedback_must_not_contain: ["(3, oo)", "(3, ∞)", "K > 3", "> 3"]
  - id: feedback-en-020
    lang: en
    medium: paper
    spec: *f_union
    answer: '(0, 1) ∪ (3, ∞)'
    accept: true
    feedback_must_not_contain: ["(0, 1) U (3, oo)"]
  - id: feedback-en-021
    lang: en
    medium: paper
    spec: *f_pole
    answer: '-0.5 - 1.66j'
    accept: false
    why: "the conjugate; the question asks for the pole with a positive imaginary part"
    feedback_must_not_contain: *mnc_pole
  - id: feedback-en-022
    lang: en
    medium: paper
    spec: *f_pole
    answer: '0.5 + 1.66j'
    accept: false
    why: "wrong sign of the real part (unstable pole)"
    feedback_must_not_contain: *mnc_pole
  - id: feedback-en-023
    lang: en
    medium: paper
    spec: *f_zero
    answer: '5.33'
    accept: false
    why: "wrong sign"
    feedback_must_not_contain: *mnc_zero
  - id: feedback-en-024
    lang: en
    medium: paper
    spec: *f_zero
    answer: '-3/16'
    accept: false
    why: "inverted: the zero is -K_P/K_D"
    feedback_must_not_contain: *mnc_zero
  - id: feedback-en-025
    lang: en
    medium: paper
    spec: *f_pct
    answer: '37.5 %'
    accept: true
    feedback_must_not_contain: *mnc_pct
  - id: feedback-en-026
    lang: en
    medium: moodle
    spec: *f_pct
    answer: '37,5 %'
    accept: false
    why: "decimal comma in English"
    feedback_must_not_contain: ["37.5", "0.375", "3/8"]
  - id: feedback-en-027
    lang: en
    medium: paper
    spec: *f_pct
    answer: '62.5 %'
    accept: false
    why: "that is y_ss/r = Kp/(1 + Kp), not the error"
    feedback_must_not_contain: *mnc_pct
  - id: feedback-en-028
    lang: en
    medium: paper
    spec: *f_gains
    answer: 'Kp = 4, Kd = 3'
    accept: false
    why: "K_P = wn^2 = 16, not wn"
    feedback_must_not_contain: ["K_P = 16", "Kp = 16", "KP = 16", "K_P=16", "K_P is 16"]
  - id: feedback-en-029
    lang: en
    medium: paper
    spec: *f_gains
    answer: 'K_P = 16, K_D = 3'
    accept: true
    feedback_must_not_contain: []
  - id: feedback-en-030
    lang: en
    medium: paper
    spec: *f_oo
    answer: '1'
    accept: false
    why: "type 0 cannot follow a ramp"
    feedback_must_not_contain: *mnc_oo
  - id: feedback-en-031
    lang: en
    medium: paper
    spec: *f_oo
    answer: '∞'
    accept: true
    feedback_must_not_contain: *mnc_oo
  - id: feedback-en-032
    lang: en
    medium: paper
    spec: *f_oo
    answer: 'infinite'
    accept: true
    feedback_must_not_contain: *mnc_oo
  - id: feedback-en-033
    lang: en
    medium: paper
    spec: *f_yss
    answer: '5.2'
    accept: false
    why: "sign of d_n: y_ss = r - d_n"
    feedback_must_not_contain: *mnc_yss
  - id: feedback-en-034
    lang: en
    medium: paper
    spec: *f_kv
    answer: 'Kv = 0'
    accept: false
    why: "Kv of G alone; use H(s)G(s)"
    feedback_must_not_contain: *mnc_kv
  - id: feedback-en-035
    lang: en
    medium: paper
    spec: *f_kv
    answer: '0.100'
    accept: true
    feedback_must_not_contain: *mnc_kv
  - id: feedback-en-036
    lang: en
    medium: paper
    spec: *f_essramp
    answer: '0.333'
    accept: false
    why: "1/(1 + Kv) instead of 1/Kv"
    feedback_must_not_contain: *mnc_essramp
  - id: feedback-en-037
    lang: en
    medium: paper
    spec: *f_tf
    answer: '2/(3s + 1)'
    accept: false
    why: "that is the plant, without the loop"
    feedback_must_not_contain: *mnc_tf
  - id: feedback-en-038
    lang: en
    medium: paper
    spec: *f_closed
    answer: '(3s + 16)/(s² + 4s + 16)'
    accept: true
    feedback_must_not_contain: *mnc_closed
  - id: feedback-en-039
    lang: en
    medium: paper
    spec: *f_poly
    answer: 's^3 + 5s^2 + (K + 6)s + K'
    accept: false
    why: "sign: the open loop has the pole at s = 1, s(s - 1)(s + 6) = s^3 + 5s^2 - 6s"
    feedback_must_not_contain: *mnc_poly
  - id: feedback-en-040
    lang: en
    medium: paper
    spec: *f_poly
    answer: 'K s + K + s^3 + 5 s^2 - 6 s'
    accept: true
    why: "expanded, terms in another order"
    feedback_must_not_contain: *mnc_poly
  - id: feedback-en-041
    lang: en
    medium: paper
    spec: *f_count
    answer: '0'
    accept: false
    why: "two sign changes in the first column (special case I, epsilon)"
    feedback_must_not_contain: *mnc_count
  - id: feedback-en-042
    lang: en
    medium: moodle
    spec: *f_table
    answer: '1, K - 20; 8, 4K; (K - 40)/2; 4K'
    accept: true
    feedback_must_not_contain: *mnc_table
  - id: feedback-en-043
    lang: en
    medium: paper
    spec: *f_verdict
    answer: 'unstable'
    accept: false
    why: "no root in the right half plane; roots ±j on the axis"
    feedback_must_not_contain: *mnc_verdict
