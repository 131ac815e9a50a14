# Corpus A — engineering and student notation: j before or after the number, ±, lists with "e"/"and",
# "= 0" after a polynomial, "≈", a name before the value, gains without separators, implicit
# multiplication, Python-isms. Labelled by the instructor, independently of the grader.
# A writing with two plausible readings that give different values is rejected as ambiguous
# (the student is asked to rewrite it): e^-2t, 1/2s, 1/2K, a/s(b).
category: notation
items:
  # ---------------------------------------------------------------- pt
  # P action K_P = 5 on 1/(s^2 + 2s): closed-loop poles -1 ± 2j
  - id: notation-pt-001
    lang: pt
    medium: paper
    spec: &n_p5
      type: list
      expected: "[-1 + 2*j, -1 - 2*j]"
    answer: "-1 ± j2"
    accept: true
    why: "engineering j before the number"
  - id: notation-pt-002
    lang: pt
    medium: moodle
    spec: *n_p5
    answer: "-1 +- 2j"
    accept: true
  - id: notation-pt-003
    lang: pt
    medium: moodle
    spec: *n_p5
    answer: "s = -1 ± 2j"
    accept: true
  - id: notation-pt-004
    lang: pt
    medium: moodle
    spec: *n_p5
    answer: "-1 ± 2"
    accept: false
    why: "j missing: two real numbers"
  - id: notation-pt-005
    lang: pt
    medium: moodle
    spec: *n_p5
    answer: "s1 = -1 + 2j, s2 = -1 - 2j"
    accept: true
  - id: notation-pt-006
    lang: pt
    medium: moodle
    spec: *n_p5
    answer: "-1+2j"
    accept: false
    why: "the conjugate pole is missing"
  - id: notation-pt-007
    lang: pt
    medium: moodle
    spec: &n_c5
      type: complex
      expected: "-1 + 2*j"
    answer: "-1 + j2"
    accept: true
  - id: notation-pt-008
    lang: pt
    medium: notebook
    spec: *n_c5
    answer: "(-1+2j)"
    accept: true
  - id: notation-pt-009
    lang: pt
    medium: notebook
    spec: *n_c5
    answer: "complex(-1, 2)"
    accept: true
    why: "Python's complex(re, im)"
  # PD, zeta = 1/2, wn = 4: poles -2 ± j2√3
  - id: notation-pt-010
    lang: pt
    medium: moodle
    spec: &n_ppd
      type: list
      expected: "[-2 + 2*sqrt(3)*j, -2 - 2*sqrt(3)*j]"
    answer: "-2 ± j3,46"
    accept: true
    why: "decimal comma; 3.46 is 2√3 to 3 s.f."
  - id: notation-pt-011
    lang: pt
    medium: moodle
    spec: *n_ppd
    answer: "-2 ± j3,5"
    accept: false
    why: "2 significant figures"
  - id: notation-pt-012
    lang: pt
    medium: paper
    spec: *n_ppd
    answer: "−2 ± j2√3"
    accept: true
    why: "Unicode minus and root"
  # PI, K_P = 9, K_I = 6: zero at -2/3
  - id: notation-pt-013
    lang: pt
    medium: moodle
    spec: &n_zpi
      type: list
      expected: "[-2/3]"
      mistakes:
        - {expected: "[-3/2]", note: "zeros-inverted"}
    answer: "s = -2/3"
    accept: true
  - id: notation-pt-014
    lang: pt
    medium: moodle
    spec: *n_zpi
    answer: "-0,667"
    accept: true
  - id: notation-pt-015
    lang: pt
    medium: moodle
    spec: *n_zpi
    answer: "-0,67"
    accept: false
    why: "2 significant figures"
  - id: notation-pt-016
    lang: pt
    medium: moodle
    spec: *n_zpi
    answer: "z = -2/3"
    accept: true
  - id: notation-pt-017
    lang: pt
    medium: moodle
    spec: *n_zpi
    answer: "-3/2"
    accept: false
    why: "inverted: the zero is -K_I/K_P"
  # roots of s^3 + 6s^2 + 11s + 6
  - id: notation-pt-018
    lang: pt
    medium: moodle
    spec: &n_r3
      type: list
      expected: "[-1, -2, -3]"
    answer: "-1, -2 e -3"
    accept: true
    why: "'e' before the last item"
  - id: notation-pt-019
    lang: pt
    medium: moodle
    spec: *n_r3
    answer: "s1 = -1, s2 = -2, s3 = -3"
    accept: true
  - id: notation-pt-020
    lang: pt
    medium: moodle
    spec: *n_r3
    answer: "-1; -2; -3"
    accept: true
  - id: notation-pt-021
    lang: pt
    medium: moodle
    spec: *n_r3
    answer: "-1, -2"
    accept: false
    why: "a root is missing"
  - id: notation-pt-022
    lang: pt
    medium: moodle
    spec: *n_r3
    answer: "-3, -1, -2"
    accept: true
    why: "order is free"
  # PD closed-loop characteristic polynomial (monic)
  - id: notation-pt-023
    lang: pt
    medium: moodle
    spec: &n_cpd
      type: polynomial
      expected: "s^2 + 4*s + 16"
      variable: s
      names: [s]
    answer: "s^2 + 4s + 16 = 0"
    accept: true
    why: "trailing = 0"
  - id: notation-pt-024
    lang: pt
    medium: paper
    spec: *n_cpd
    answer: "s² + 4s + 16"
    accept: true
  - id: notation-pt-025
    lang: pt
    medium: moodle
    spec: *n_cpd
    answer: "2s^2 + 8s + 32"
    accept: false
    why: "not monic, and the prompt asks for the monic polynomial"
  - id: notation-pt-026
    lang: pt
    medium: moodle
    spec: *n_cpd
    answer: "(s+2)^2 + 12"
    accept: true
    why: "the same polynomial"
  # Notes: K* = 15/2, and sqrt(11)/2 for G = (s+2)/(s(s-1)(s+11))
  - id: notation-pt-027
    lang: pt
    medium: moodle
    spec: &n_kcr
      type: number
      expected: "15/2"
    answer: "K = 7,5"
    accept: true
  - id: notation-pt-028
    lang: pt
    medium: moodle
    spec: *n_kcr
    answer: "Kcr = 7,5"
    accept: true
  - id: notation-pt-029
    lang: pt
    medium: moodle
    spec: *n_kcr
    answer: "K ≈ 7,5"
    accept: true
  - id: notation-pt-030
    lang: pt
    medium: moodle
    spec: &n_w55
      type: number
      expected: "sqrt(11)/2"
    answer: "ω = 1,658"
    accept: true
  - id: notation-pt-031
    lang: pt
    medium: moodle
    spec: *n_w55
    answer: "≈ 1,66"
    accept: true
  - id: notation-pt-032
    lang: pt
    medium: paper
    spec: *n_w55
    answer: "ω² = 11/4"
    accept: false
    why: "gives ω², not ω"
  # PD gains
  - id: notation-pt-033
    lang: pt
    medium: moodle
    spec: &n_g16
      type: assignments
      expected: {"K_P": "16", "K_D": "3"}
      names: [K_P, K_D]
      mistakes:
        - {expected: {"K_P": "3", "K_D": "16"}, note: "swapped"}
    answer: "Kp = 16 Kd = 3"
    accept: true
    why: "no separator, but each value has its name"
  - id: notation-pt-034
    lang: pt
    medium: moodle
    spec: *n_g16
    answer: "Kp: 16, Kd: 3"
    accept: true
  - id: notation-pt-035
    lang: pt
    medium: moodle
    spec: *n_g16
    answer: "K_P=16; K_D=3"
    accept: true
  - id: notation-pt-036
    lang: pt
    medium: moodle
    spec: *n_g16
    answer: "16, 3"
    accept: false
    why: "values without names; the prompt asks K_P = …; K_D = …"
  - id: notation-pt-037
    lang: pt
    medium: moodle
    spec: *n_g16
    answer: "Kp = 3; Kd = 16"
    accept: false
    why: "swapped"
  - id: notation-pt-038
    lang: pt
    medium: moodle
    spec: &n_g4
      type: assignments
      expected: {"K_P": "4", "K_D": "7/5"}
      names: [K_P, K_D]
    answer: "K_P = 4, K_D = 1,4"
    accept: true
    why: "tricky: the names make it readable (1,4 after K_D = is the decimal 1.4)"
  - id: notation-pt-039
    lang: pt
    medium: moodle
    spec: *n_g4
    answer: "Kp = 4 e Kd = 1,4"
    accept: true
  # tfs with implicit multiplication
  - id: notation-pt-040
    lang: pt
    medium: moodle
    spec: &n_fw
      type: tf
      expected: "(9*s + 6)/(s^3 + 3*s^2 + 9*s)"
      variable: s
      names: [s]
    answer: "(9s+6)/(s^3+3s^2+9s)"
    accept: true
  - id: notation-pt-041
    lang: pt
    medium: moodle
    spec: *n_fw
    answer: "(9s+6)/s(s²+3s+9)"
    accept: false
    why: "ambiguous: ((9s+6)/s)·(s²+3s+9) as written, or (9s+6)/(s(s²+3s+9)) as meant"
  - id: notation-pt-042
    lang: pt
    medium: moodle
    spec: &n_imp
      type: expression
      expected: "exp(-t) - exp(-2*t)"
      variable: t
      names: [t]
    answer: "e^-t - e^-2t"
    accept: false
    why: "ambiguous: e^-2t is e^(-2t) or e^(-2)·t"
  - id: notation-pt-043
    lang: pt
    medium: moodle
    spec: *n_imp
    answer: "exp(-t) - exp(-2t)"
    accept: true
  - id: notation-pt-044
    lang: pt
    medium: moodle
    spec: &n_kv
      type: expression
      expected: "K/2"
      names: [K]
    answer: "1/2K"
    accept: false
    why: "ambiguous: (1/2)K or 1/(2K)"
  - id: notation-pt-045
    lang: pt
    medium: moodle
    spec: *n_kv
    answer: "K/2"
    accept: true
  # prefilter F = H for the sensor H(s) = 1/(2s)
  - id: notation-pt-046
    lang: pt
    medium: moodle
    spec: &n_f2s
      type: tf
      expected: "1/(2*s)"
      variable: s
      names: [s]
    answer: "1/2s"
    accept: false
    why: "ambiguous: s/2 or 1/(2s)"
  - id: notation-pt-047
    lang: pt
    medium: moodle
    spec: *n_f2s
    answer: "1/(2s)"
    accept: true
  - id: notation-pt-048
    lang: pt
    medium: paper
    spec: &n_p123
      type: polynomial
      expected: "s^3 + 6*s^2 + 11*s + 6"
      variable: s
      names: [s]
    answer: "(s+1)(s+2)(s+3) = 0"
    accept: true
    why: "factored, same polynomial"
  - id: notation-pt-049
    lang: pt
    medium: moodle
    spec: &n_p40
      type: polynomial
      expected: "s^3 + 8*s^2 + (K - 20)*s + 4*K"
      variable: s
      names: [s, K]
    answer: "s^3 + 8s^2 + K - 20s + 4K"
    accept: false
    why: "parentheses missing: K - 20s is not (K - 20)s"
  - id: notation-pt-050
    lang: pt
    medium: moodle
    spec: *n_p40
    answer: "s³+8s²+(K−20)s+4K"
    accept: true
  # sets in Portuguese notation
  - id: notation-pt-051
    lang: pt
    medium: moodle
    spec: &n_range
      type: set
      expected: "(15/2, oo)"
      variable: K
      names: [K]
    answer: "]7,5; +∞["
    accept: true
    why: "Brazilian interval notation"
  - id: notation-pt-052
    lang: pt
    medium: moodle
    spec: *n_range
    answer: "K ∈ (7,5, ∞)"
    accept: true
    why: "tricky: an interval has two bounds, so 7,5 can only be the decimal 7.5"
  - id: notation-pt-053
    lang: pt
    medium: moodle
    spec: *n_range
    answer: "K ≥ 7,5"
    accept: false
    why: "closed at 7.5"
  - id: notation-pt-054
    lang: pt
    medium: moodle
    spec: &n_yss
      type: expression
      expected: "r - d_n"
      names: [K_P, K_I, r, d_u, d_y, d_n]
      mistakes:
        - {expected: "r + d_n", note: "dn-sign"}
    answer: "r - dn"
    accept: true
    why: "dn for d_n"
  - id: notation-pt-055
    lang: pt
    medium: moodle
    spec: *n_yss
    answer: "r + d_n"
    accept: false
    why: "sign of d_n"

  - id: notation-pt-056
    lang: pt
    medium: moodle
    spec: *n_c5
    answer: '-1 - j2'
    accept: false
    why: "the conjugate"
  - id: notation-pt-057
    lang: pt
    medium: moodle
    spec: *n_r3
    answer: '1, 2 e 3'
    accept: false
    why: "signs of the roots"
  - id: notation-pt-058
    lang: pt
    medium: moodle
    spec: *n_g16
    answer: 'Kp = 16, Kd = 4'
    accept: false
    why: "K_D = 2ζωn - 1 = 3"
  - id: notation-pt-059
    lang: pt
    medium: moodle
    spec: *n_cpd
    answer: 's^2 + 3s + 16'
    accept: false
    why: "the plant damping was forgotten: s^2 + (K_D + 1)s + K_P"
  - id: notation-pt-060
    lang: pt
    medium: moodle
    spec: *n_kcr
    answer: 'K = 6'
    accept: false
    why: "the positive-coefficient bound, not K*"
  - id: notation-pt-061
    lang: pt
    medium: moodle
    spec: *n_yss
    answer: 'r - d_u'
    accept: false
    why: "d_u is rejected; d_n is not"

  - id: notation-pt-062
    lang: pt
    medium: paper
    spec: &n_gsym
      type: assignments
      expected: {"K_P": "omega_n^2", "K_D": "2*zeta*omega_n - 1"}
      names: [K_P, K_D, zeta, omega_n]
    answer: "K_P = ωn², K_D = 2ξωn − 1"
    accept: true
    why: "ξ for ζ, ωn for ω_n, Unicode minus"
  - id: notation-pt-063
    lang: pt
    medium: moodle
    spec: *n_gsym
    answer: "Kp = ω_n^2 ; Kd = 2ζω_n"
    accept: false
    why: "K_D = 2ζωn - 1 (the plant's own damping)"

  # ---------------------------------------------------------------- en
  - id: notation-en-001
    lang: en
    medium: paper
    spec: *n_p5
    answer: "-1 ± j2"
    accept: true
  - id: notation-en-002
    lang: en
    medium: moodle
    spec: *n_p5
    answer: "-1+-2j"
    accept: true
  - id: notation-en-003
    lang: en
    medium: notebook
    spec: *n_p5
    answer: "[-1+2j, -1-2j]"
    accept: true
  - id: notation-en-004
    lang: en
    medium: moodle
    spec: *n_p5
    answer: "-1 ± 2i"
    accept: true
    why: "tricky: i for the imaginary unit is unambiguous here"
  - id: notation-en-005
    lang: en
    medium: moodle
    spec: *n_p5
    answer: "1 ± 2j"
    accept: false
    why: "sign of the real part"
  - id: notation-en-006
    lang: en
    medium: moodle
    spec: *n_c5
    answer: "-1 + 2j"
    accept: true
  - id: notation-en-007
    lang: en
    medium: notebook
    spec: *n_c5
    answer: "-1+2*1j"
    accept: true
  - id: notation-en-008
    lang: en
    medium: moodle
    spec: *n_c5
    answer: "-1 - 2j"
    accept: false
    why: "the conjugate"
  - id: notation-en-009
    lang: en
    medium: moodle
    spec: *n_ppd
    answer: "-2 ± 3.46j"
    accept: true
  - id: notation-en-010
    lang: en
    medium: moodle
    spec: *n_ppd
    answer: "-2 ± j√12"
    accept: true
    why: "√12 = 2√3"
  - id: notation-en-011
    lang: en
    medium: moodle
    spec: *n_ppd
    answer: "-2 ± j12"
    accept: false
    why: "the square root was dropped"
  - id: notation-en-012
    lang: en
    medium: moodle
    spec: *n_zpi
    answer: "s = −2/3"
    accept: true
    why: "Unicode minus"
  - id: notation-en-013
    lang: en
    medium: notebook
    spec: *n_zpi
    answer: "[-0.6667]"
    accept: true
  - id: notation-en-014
    lang: en
    medium: moodle
    spec: *n_zpi
    answer: "-.67"
    accept: false
    why: "2 significant figures"
  - id: notation-en-015
    lang: en
    medium: moodle
    spec: *n_r3
    answer: "-1, -2 and -3"
    accept: true
  - id: notation-en-016
    lang: en
    medium: moodle
    spec: *n_r3
    answer: "-1,-2,-3"
    accept: true
    why: "a list in English: three items"
  - id: notation-en-017
    lang: en
    medium: moodle
    spec: *n_r3
    answer: "s = -1, -2, -3"
    accept: true
  - id: notation-en-018
    lang: en
    medium: moodle
    spec: *n_r3
    answer: "-1, -2, -3, -3"
    accept: false
    why: "-3 is a simple root, listed twice"
  - id: notation-en-019
    lang: en
    medium: notebook
    spec: *n_cpd
    answer: "s**2 + 4*s + 16"
    accept: true
  - id: notation-en-020
    lang: en
    medium: moodle
    spec: *n_cpd
    answer: "s^2 + 2s + 16"
    accept: false
    why: "2ζωn = 4"
  - id: notation-en-021
    lang: en
    medium: moodle
    spec: *n_kcr
    answer: "K = 7.5"
    accept: true
  - id: notation-en-022
    lang: en
    medium: moodle
    spec: *n_kcr
    answer: "Kcr = 15/2"
    accept: true
  - id: notation-en-023
    lang: en
    medium: moodle
    spec: *n_kcr
    answer: "K = 7,5"
    accept: false
    why: "decimal comma in English"
  - id: notation-en-024
    lang: en
    medium: moodle
    spec: *n_w55
    answer: "w = 1.658 rad/s"
    accept: true
    why: "w for ω, unit harmless"
  - id: notation-en-025
    lang: en
    medium: moodle
    spec: *n_w55
    answer: "≈ 1.66"
    accept: true
  - id: notation-en-026
    lang: en
    medium: moodle
    spec: *n_g16
    answer: "Kp = 16 Kd = 3"
    accept: true
  - id: notation-en-027
    lang: en
    medium: moodle
    spec: *n_g16
    answer: "Kd = 3, Kp = 16"
    accept: true
    why: "order of the names is free"
  - id: notation-en-028
    lang: en
    medium: notebook
    spec: *n_g16
    answer: "{'Kp': 16, 'Kd': 3}"
    accept: true
    why: "Python dict"
  - id: notation-en-029
    lang: en
    medium: moodle
    spec: *n_g16
    answer: "kp=16, kd=3.0"
    accept: true
  - id: notation-en-030
    lang: en
    medium: moodle
    spec: *n_g4
    answer: "K_P = 4, K_D = 1,4"
    accept: false
    why: "decimal comma in English: reads as K_D = 1 and a stray 4"
  - id: notation-en-031
    lang: en
    medium: moodle
    spec: &n_tf10
      type: tf
      expected: "10/(s^2 + 2*s + 10)"
      variable: s
      names: [s]
    answer: "10/(s**2 + 2*s + 10)"
    accept: true
  - id: notation-en-032
    lang: en
    medium: moodle
    spec: *n_tf10
    answer: "10/s^2+2s+10"
    accept: false
    why: "parentheses missing: reads as 10/s^2 + 2s + 10"
  - id: notation-en-033
    lang: en
    medium: moodle
    spec: *n_imp
    answer: "e^-t - e^-2t"
    accept: false
    why: "ambiguous: e^-2t is e^(-2t) or e^(-2)·t"
  - id: notation-en-034
    lang: en
    medium: notebook
    spec: *n_imp
    answer: "np.exp(-t) - np.exp(-2*t)"
    accept: true
  - id: notation-en-035
    lang: en
    medium: moodle
    spec: *n_kv
    answer: "0.5K"
    accept: true
  - id: notation-en-036
    lang: en
    medium: moodle
    spec: *n_kv
    answer: "1/2K"
    accept: false
    why: "ambiguous: (1/2)K or 1/(2K)"
  - id: notation-en-037
    lang: en
    medium: moodle
    spec: *n_f2s
    answer: "1/2s"
    accept: false
    why: "ambiguous: s/2 or 1/(2s)"
  - id: notation-en-038
    lang: en
    medium: moodle
    spec: *n_f2s
    answer: "0.5/s"
    accept: true
  - id: notation-en-039
    lang: en
    medium: notebook
    spec: *n_fw
    answer: "(9*s+6)/(s*(s**2+3*s+9))"
    accept: true
  - id: notation-en-040
    lang: en
    medium: moodle
    spec: *n_fw
    answer: "(9s+6)/s(s^2+3s+9)"
    accept: false
    why: "ambiguous: ((9s+6)/s)(s^2+3s+9) as written, or the intended (9s+6)/(s(s^2+3s+9))"
  - id: notation-en-041
    lang: en
    medium: moodle
    spec: *n_p123
    answer: "(s+1)(s+2)(s+3)"
    accept: true
  - id: notation-en-042
    lang: en
    medium: moodle
    spec: *n_p123
    answer: "(s-1)(s-2)(s-3)"
    accept: false
    why: "signs of the roots"
  - id: notation-en-043
    lang: en
    medium: notebook
    spec: *n_range
    answer: "K > 7.5"
    accept: true
  - id: notation-en-044
    lang: en
    medium: moodle
    spec: *n_range
    answer: "7.5 < K"
    accept: true
  - id: notation-en-045
    lang: en
    medium: moodle
    spec: *n_range
    answer: "K ≥ 7.5"
    accept: false
    why: "closed at 7.5"
  - id: notation-en-046
    lang: en
    medium: notebook
    spec: *n_range
    answer: "(7.5, np.inf)"
    accept: true
  - id: notation-en-047
    lang: en
    medium: moodle
    spec: *n_yss
    answer: "y_ss = r − d_n"
    accept: true
  - id: notation-en-048
    lang: en
    medium: moodle
    spec: *n_yss
    answer: "r"
    accept: false
    why: "d_n is not rejected"
  - id: notation-en-049
    lang: en
    medium: moodle
    spec: *n_p5
    answer: '-2 ± j'
    accept: false
    why: "wrong poles"
  - id: notation-en-050
    lang: en
    medium: moodle
    spec: *n_zpi
    answer: 's = 2/3'
    accept: false
    why: "sign"
  - id: notation-en-051
    lang: en
    medium: moodle
    spec: *n_g16
    answer: 'Kp = 4, Kd = 3'
    accept: false
    why: "K_P = ωn² = 16"
  - id: notation-en-052
    lang: en
    medium: moodle
    spec: *n_kcr
    answer: 'K = 6'
    accept: false
    why: "the positive-coefficient bound, not K*"
  - id: notation-en-053
    lang: en
    medium: moodle
    spec: *n_p40
    answer: 's^3 + 8s^2 + (K+20)s + 4K'
    accept: false
    why: "sign: s(s-2)(s+10) gives -20s"
  - id: notation-en-054
    lang: en
    medium: moodle
    spec: *n_tf10
    answer: '10/(s^2+2s)'
    accept: false
    why: "open loop"
  - id: notation-en-055
    lang: en
    medium: notebook
    spec: *n_gsym
    answer: "Kp = wn**2, Kd = 2*zeta*wn - 1"
    accept: true
    why: "wn for omega_n, Python powers"
