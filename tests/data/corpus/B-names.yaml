# Corpus B, category 8: names.
# Usual spellings of the course's symbols are accepted (k for K; Kp, kp, K_p, K_{P}, KP for K_P;
# Kd, Ki likewise; wn, ω_n, ωn, omega_n, Wn for ω_n; ξ or zeta for ζ; K0 for K_0), unless the
# question declares its names case-sensitive (case_sensitive: true), where k and K are two
# different quantities.
# Exercises: notes K(s+1)/(s(s-1)(s+6)): s^3 + 5s^2 + (K-6)s + K, K > 15/2, omega = sqrt(6)/2;
#   K/(s(s+2)): Kv = K/2, e_ss(ramp) = 2/K, T = K/(s^2 + 2s + K);
#   s^3 + 5s^2 + 6s + K: 0 < K < 30;  (s+1)(s+2)(s+3) + K: -6 < K < 60;
#   s^3 + 2s^2 + ((K-1)(K-3) + K)s + 2K: (0, 1) U (3, oo);
#   PD on 1/(s^2+s): K_P = wn^2, K_D = 2 zeta wn - 1; zeta = 1/2, wn = 4: K_P = 16, K_D = 3;
#   from the gains: wn = sqrt(K_P), zeta = (1 + K_D)/(2 sqrt(K_P));
#   PI on 1/(s^2 + 2 zeta wn s + wn^2): e_ss(ramp) = wn^2/K_I;
#   P on K_0/(Ts+1) (example 1 of the notes): y_ss, Y/D_u, large-gain limit r - d_n.
#   case-sensitive: plant gain k and controller gain K on k/((s+2)(s+3)): e_ss(step) = 6/(6 + K k),
#   stable for 0 < K < 30/k with k/(s(s+2)(s+3)); step response K_0 (1 - exp(-t/T)).
category: names
items:
  # ---------------------------------------------------------------- pt
  - id: names-pt-001
    lang: pt
    medium: paper
    spec: &range152
      type: set
      expected: "(15/2, oo)"
      variable: K
      names: [K]
    answer: 'k > 7,5'
    accept: true
    why: "k para K"
  - id: names-pt-002
    lang: pt
    medium: moodle
    spec: *range152
    answer: 'k>15/2'
    accept: true
  - id: names-pt-003
    lang: pt
    medium: paper
    spec: *range152
    answer: 'K > K_cr = 7,5'
    accept: true
    why: "o valor de K_cr é dado; a faixa é K > 7,5"
  - id: names-pt-004
    lang: pt
    medium: paper
    spec: *range152
    answer: 'k ∈ ]7,5; +∞['
    accept: true
  - id: names-pt-005
    lang: pt
    medium: paper
    spec: &range030
      type: set
      expected: "(0, 30)"
      variable: K
      names: [K]
    answer: '0 < k < 30'
    accept: true
  - id: names-pt-006
    lang: pt
    medium: paper
    spec: &range660
      type: set
      expected: "(-6, 60)"
      variable: K
      names: [K]
    answer: '-6 < k < 60'
    accept: true
  - id: names-pt-007
    lang: pt
    medium: paper
    spec: &range_union
      type: set
      expected: "(0, 1) U (3, oo)"
      variable: K
      names: [K]
    answer: '0 < k < 1 ou k > 3'
    accept: true
  - id: names-pt-008
    lang: pt
    medium: paper
    spec: *range_union
    answer: '0 < K < 1 e K > 3'
    accept: false
    why: "ambíguo: lido ao pé da letra, 'e' é interseção (vazia); o aluno quis dizer união"
  - id: names-pt-009
    lang: pt
    medium: paper
    spec: &gains16
      type: assignments
      expected: {"K_P": "16", "K_D": "3"}
      names: [K_P, K_D]
    answer: 'Kp = 16, Kd = 3'
    accept: true
  - id: names-pt-010
    lang: pt
    medium: moodle
    spec: *gains16
    answer: 'kp=16; kd=3'
    accept: true
  - id: names-pt-011
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'K_p = 16 e K_d = 3'
    accept: true
  - id: names-pt-012
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'K_{P} = 16; K_{D} = 3'
    accept: true
    why: "índices em LaTeX"
  - id: names-pt-013
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'K_P = 3; K_D = 16'
    accept: false
    why: "ganhos trocados"
  - id: names-pt-014
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'Kp = 16'
    accept: false
    why: "falta K_D"
  - id: names-pt-015
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'Kd = 3, Kp = 16'
    accept: true
    why: "ordem não importa"
  - id: names-pt-016
    lang: pt
    medium: paper
    spec: *gains16
    answer: 'K_P = 16; K_I = 3'
    accept: false
    why: "K_I não é K_D: nome errado"
  - id: names-pt-017
    lang: pt
    medium: paper
    spec: &ess2K
      type: expression
      expected: "2/K"
      names: [K]
    answer: '2/k'
    accept: true
  - id: names-pt-018
    lang: pt
    medium: paper
    spec: *ess2K
    answer: '1/Kv'
    accept: false
    why: "em função de Kv, não de K (a resposta pedida é 2/K)"
  - id: names-pt-019
    lang: pt
    medium: paper
    spec: &kvK
      type: expression
      expected: "K/2"
      names: [K]
    answer: '0,5k'
    accept: true
  - id: names-pt-020
    lang: pt
    medium: paper
    spec: &esspi
      type: expression
      expected: "omega_n^2/K_I"
      names: [K_P, K_I, zeta, omega_n]
    answer: 'ωn²/Ki'
    accept: true
  - id: names-pt-021
    lang: pt
    medium: paper
    spec: *esspi
    answer: 'ω_n^2/K_P'
    accept: false
    why: "K_P em vez de K_I"
  - id: names-pt-022
    lang: pt
    medium: notebook
    spec: *esspi
    answer: 'wn**2/Ki'
    accept: true
  - id: names-pt-023
    lang: pt
    medium: paper
    spec: &gainsym
      type: assignments
      expected: {"K_P": "omega_n^2", "K_D": "2*zeta*omega_n - 1"}
      names: [K_P, K_D, zeta, omega_n]
    answer: 'Kp = wn^2; Kd = 2ξwn − 1'
    accept: true
    why: "ξ para ζ, wn para ω_n, sinal de menos Unicode"
  - id: names-pt-024
    lang: pt
    medium: paper
    spec: *gainsym
    answer: 'Kp = ω_n²; Kd = 2ζω_n'
    accept: false
    why: "esqueceu o -1 (o 1 do polo da planta em s = -1)"
  - id: names-pt-025
    lang: pt
    medium: paper
    spec: &wn_gains
      type: expression
      expected: "sqrt(K_P)"
      names: [K_P, K_D]
    answer: '√Kp'
    accept: true
  - id: names-pt-026
    lang: pt
    medium: paper
    spec: &zeta_gains
      type: expression
      expected: "(1 + K_D)/(2*sqrt(K_P))"
      names: [K_P, K_D]
    answer: '(1 + Kd)/(2√Kp)'
    accept: true
  - id: names-pt-027
    lang: pt
    medium: moodle
    spec: *zeta_gains
    answer: '(1+Kd)/2*sqrt(Kp)'
    accept: false
    why: "precedência: é (1 + Kd)·sqrt(Kp)/2"
  - id: names-pt-028
    lang: pt
    medium: paper
    spec: &yss_p
      type: expression
      expected: "(K_0*K_P*(r - d_n) + K_0*d_u + d_y)/(1 + K_0*K_P)"
      names: [K_0, T, K_P, r, d_u, d_y, d_n]
    answer: '(K0 Kp (r - dn) + K0 du + dy)/(1 + K0 Kp)'
    accept: true
    why: "K0 para K_0, du para d_u"
  - id: names-pt-029
    lang: pt
    medium: paper
    spec: *yss_p
    answer: 'K_0 K_P/(1 + K_0 K_P) (r - d_n) + K_0/(1 + K_0 K_P) d_u + 1/(1 + K_0 K_P) d_y'
    accept: true
    why: "forma das notas"
  - id: names-pt-030
    lang: pt
    medium: paper
    spec: *yss_p
    answer: '(K0*Kp*(r + dn) + K0*du + dy)/(1 + K0*Kp)'
    accept: false
    why: "sinal de d_n errado"
  - id: names-pt-031
    lang: pt
    medium: paper
    spec: &large
      type: expression
      expected: "r - d_n"
      names: [K_0, T, K_P, r, d_u, d_y, d_n]
    answer: 'r - dn'
    accept: true
  - id: names-pt-032
    lang: pt
    medium: paper
    spec: &poly_K
      type: polynomial
      expected: "s^3 + 5*s^2 + (K - 6)*s + K"
      variable: s
      names: [s, K]
    answer: 's³ + 5s² + (k − 6)s + k'
    accept: true
  - id: names-pt-033
    lang: pt
    medium: paper
    spec: *poly_K
    answer: 's^3 + 5s^2 + (k - 6)s + 6'
    accept: false
    why: "termo independente errado (é K)"
  - id: names-pt-034
    lang: pt
    medium: paper
    spec: &table_K
      type: table
      expected: [["1", "K - 6"], ["5", "K"], ["(4*K - 30)/5"], ["K"]]
      names: [K]
    answer: |
      1   k-6
      5   k
      (4k-30)/5
      k
    accept: true
    why: "colunas separadas por espaços, k para K"
  - id: names-pt-035
    lang: pt
    medium: paper
    spec: &kcr
      type: number
      expected: "15/2"
    answer: 'K_cr = 7,5'
    accept: true
  - id: names-pt-036
    lang: pt
    medium: paper
    spec: *kcr
    answer: 'K_crit = 15/2'
    accept: true
  - id: names-pt-037
    lang: pt
    medium: paper
    spec: &zeta_half
      type: number
      expected: "1/2"
    answer: 'ξ = 0,5'
    accept: true
    why: "ξ é o ζ dos livros brasileiros"
  - id: names-pt-038
    lang: pt
    medium: paper
    spec: &wn4
      type: number
      expected: "4"
      unit: "rad/s"
    answer: 'ω_n = 4 rad/s'
    accept: true
  - id: names-pt-039
    lang: pt
    medium: paper
    spec: &cs_ess
      type: expression
      expected: "6/(6 + K*k)"
      names: [K, k]
      case_sensitive: true
    answer: '6/(6 + k*K)'
    accept: true
  - id: names-pt-040
    lang: pt
    medium: paper
    spec: *cs_ess
    answer: '6/(6 + k^2)'
    accept: false
    why: "k (ganho da planta) e K (ganho do controlador) são grandezas distintas nesta questão"
  - id: names-pt-041
    lang: pt
    medium: paper
    spec: *cs_ess
    answer: '1/(1 + K*k/6)'
    accept: true
  - id: names-pt-042
    lang: pt
    medium: paper
    spec: &cs_range
      type: set
      expected: "(0, 30/k)"
      variable: K
      names: [K, k]
      case_sensitive: true
    answer: '0 < K < 30/k'
    accept: true
  - id: names-pt-043
    lang: pt
    medium: paper
    spec: *cs_range
    answer: '0 < k < 30/K'
    accept: false
    why: "K e k trocados (nomes sensíveis a maiúsculas)"
  - id: names-pt-044
    lang: pt
    medium: paper
    spec: &tf_K
      type: tf
      expected: "K/(s^2 + 2*s + K)"
      variable: s
      names: [s, K]
    answer: 'k/(s² + 2s + k)'
    accept: true

  # ---------------------------------------------------------------- en
  - id: names-en-001
    lang: en
    medium: paper
    spec: *range152
    answer: 'k > 7.5'
    accept: true
  - id: names-en-002
    lang: en
    medium: notebook
    spec: *range152
    answer: 'K > 7.5'
    accept: true
  - id: names-en-003
    lang: en
    medium: paper
    spec: *range152
    answer: 'k ∈ (15/2, ∞)'
    accept: true
  - id: names-en-004
    lang: en
    medium: paper
    spec: *range030
    answer: '0 < k < 30'
    accept: true
  - id: names-en-005
    lang: en
    medium: paper
    spec: *range030
    answer: 'k < 30'
    accept: false
    why: "missing the lower bound K > 0"
  - id: names-en-006
    lang: en
    medium: paper
    spec: *range660
    answer: '−6 < k < 60'
    accept: true
    why: "Unicode minus sign"
  - id: names-en-007
    lang: en
    medium: paper
    spec: *range_union
    answer: '0 < k < 1 or k > 3'
    accept: true
  - id: names-en-008
    lang: en
    medium: paper
    spec: *range_union
    answer: 'k ∈ (0, 1) ∪ (3, ∞)'
    accept: true
  - id: names-en-009
    lang: en
    medium: paper
    spec: *gains16
    answer: 'KP = 16, KD = 3'
    accept: true
  - id: names-en-010
    lang: en
    medium: notebook
    spec: *gains16
    answer: 'Kp = 16; Kd = 3.0'
    accept: true
  - id: names-en-011
    lang: en
    medium: paper
    spec: *gains16
    answer: 'K_P = 16, K_D = 3'
    accept: true
  - id: names-en-012
    lang: en
    medium: paper
    spec: *gains16
    answer: 'Kp = 16, Kd = 4'
    accept: false
    why: "K_D = 2 zeta wn - 1 = 3"
  - id: names-en-013
    lang: en
    medium: paper
    spec: *gains16
    answer: 'Kd = 3'
    accept: false
    why: "K_P missing"
  - id: names-en-014
    lang: en
    medium: paper
    spec: *ess2K
    answer: '2*k^-1'
    accept: true
  - id: names-en-015
    lang: en
    medium: paper
    spec: *ess2K
    answer: 'K/2'
    accept: false
    why: "that is Kv; e_ss = 1/Kv"
  - id: names-en-016
    lang: en
    medium: paper
    spec: *kvK
    answer: 'k/2'
    accept: true
  - id: names-en-017
    lang: en
    medium: paper
    spec: *esspi
    answer: 'omega_n^2/K_I'
    accept: true
  - id: names-en-018
    lang: en
    medium: paper
    spec: *esspi
    answer: 'Wn^2/KI'
    accept: true
  - id: names-en-019
    lang: en
    medium: paper
    spec: *esspi
    answer: 'ω_n^2/K_I^2'
    accept: false
    why: "K_I squared"
  - id: names-en-020
    lang: en
    medium: paper
    spec: *gainsym
    answer: 'K_P = ωn², K_D = 2ζωn − 1'
    accept: true
  - id: names-en-021
    lang: en
    medium: notebook
    spec: *gainsym
    answer: 'Kp = wn**2, Kd = 2*zeta*wn - 1'
    accept: true
  - id: names-en-022
    lang: en
    medium: paper
    spec: *gainsym
    answer: 'Kp = wn^2, Kd = 2*zeta*wn + 1'
    accept: false
    why: "sign of the 1"
  - id: names-en-023
    lang: en
    medium: paper
    spec: *wn_gains
    answer: 'Kp^0.5'
    accept: true
    why: "exponent 0.5 is exactly 1/2"
  - id: names-en-024
    lang: en
    medium: paper
    spec: *wn_gains
    answer: 'sqrt(Kd)'
    accept: false
    why: "wrong gain"
  - id: names-en-025
    lang: en
    medium: notebook
    spec: *zeta_gains
    answer: '(1 + kd)/(2*sqrt(kp))'
    accept: true
  - id: names-en-026
    lang: en
    medium: paper
    spec: *yss_p
    answer: '(k0*kp*(r - dn) + k0*du + dy)/(1 + k0*kp)'
    accept: true
  - id: names-en-027
    lang: en
    medium: paper
    spec: *large
    answer: 'r - d_n'
    accept: true
  - id: names-en-028
    lang: en
    medium: paper
    spec: *large
    answer: 'r'
    accept: false
    why: "the noise d_n is not rejected"
  - id: names-en-029
    lang: en
    medium: notebook
    spec: *poly_K
    answer: 's**3 + 5*s**2 + (k - 6)*s + k'
    accept: true
  - id: names-en-030
    lang: en
    medium: paper
    spec: *poly_K
    answer: 's^3 + 5s^2 + ks - 6s + k'
    accept: true
    why: "expanded"
  - id: names-en-031
    lang: en
    medium: moodle
    spec: *table_K
    answer: '1, k - 6; 5, k; (4k - 30)/5; k'
    accept: true
  - id: names-en-032
    lang: en
    medium: paper
    spec: *kcr
    answer: 'Kcr = 7.5'
    accept: true
  - id: names-en-033
    lang: en
    medium: paper
    spec: *kcr
    answer: 'K* = 7.5 (critical gain)'
    accept: true
  - id: names-en-034
    lang: en
    medium: paper
    spec: *zeta_half
    answer: 'zeta = 0.5'
    accept: true
  - id: names-en-035
    lang: en
    medium: paper
    spec: *zeta_half
    answer: 'ζ = 1/2'
    accept: true
  - id: names-en-036
    lang: en
    medium: moodle
    spec: *wn4
    answer: 'wn = 4 rad/s'
    accept: true
  - id: names-en-037
    lang: en
    medium: paper
    spec: *wn4
    answer: 'ωn = 16'
    accept: false
    why: "that is wn^2 = K_P"
  - id: names-en-038
    lang: en
    medium: paper
    spec: *cs_ess
    answer: '6/(6 + K*k)'
    accept: true
  - id: names-en-039
    lang: en
    medium: paper
    spec: *cs_ess
    answer: '6/(6 + K^2)'
    accept: false
    why: "K for k: the names are case-sensitive here (plant gain k, controller gain K)"
  - id: names-en-040
    lang: en
    medium: paper
    spec: *cs_range
    answer: '0 < K < 30/K'
    accept: false
    why: "the bound is 30/k (plant gain), not 30/K"
  - id: names-en-041
    lang: en
    medium: paper
    spec: &cs_step
      type: expression
      expected: "K_0*(1 - exp(-t/T))"
      variable: t
      names: [K_0, T, t]
      case_sensitive: true
    answer: 'K_0*(1 - e^(-t/T))'
    accept: true
  - id: names-en-042
    lang: en
    medium: paper
    spec: *cs_step
    answer: 'K_0*(1 - exp(-t/t))'
    accept: false
    why: "t (time) for T (time constant): case-sensitive names"
  - id: names-en-043
    lang: en
    medium: paper
    spec: *tf_K
    answer: 'K/(s^2 + 2s + K)'
    accept: true
  - id: names-en-044
    lang: en
    medium: paper
    spec: *tf_K
    answer: 'k/(s^2 + 2s)'
    accept: false
    why: "that is the forward path, not the closed loop"
