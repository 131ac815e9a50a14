# Corpus A — answers typed in LaTeX (Moodle text boxes with MathJax, notebooks' Markdown cells,
# papers transcribed by TAs). Labelled by the instructor, independently of the grader.
# LaTeX is read as TeX reads it: braces group (e^{-2t} is unambiguous), \sqrt11 is \sqrt{1}1.
category: latex
items:
  # ---------------------------------------------------------------- pt
  # Critical gain of the notes' example s^3 + 5s^2 + (K-6)s + K
  - id: latex-pt-001
    lang: pt
    medium: moodle
    spec: &l_kcr
      type: number
      expected: "15/2"
    answer: '\frac{15}{2}'
    accept: true
  - id: latex-pt-002
    lang: pt
    medium: moodle
    spec: *l_kcr
    answer: '$K_{cr} = \dfrac{15}{2}$'
    accept: true
    why: "name before the value, $ delimiters"
  - id: latex-pt-003
    lang: pt
    medium: notebook
    spec: *l_kcr
    answer: '\frac{15}{2} = 7{,}5'
    accept: true
    why: "the LaTeX idiom {,} for the decimal comma"
  - id: latex-pt-004
    lang: pt
    medium: moodle
    spec: *l_kcr
    answer: '\frac{2}{15}'
    accept: false
    why: "inverted fraction"
  # Oscillation frequency at K* for G = (s+2)/(s(s-1)(s+11)): sqrt(11)/2 rad/s
  - id: latex-pt-005
    lang: pt
    medium: moodle
    spec: &l_w55
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
      mistakes:
        - {expected: "11/4", note: "omega-squared"}
        - {expected: "sqrt(11)/(4*pi)", note: "hertz"}
    answer: '\dfrac{\sqrt{11}}{2}\ \text{rad/s}'
    accept: true
  - id: latex-pt-006
    lang: pt
    medium: moodle
    spec: *l_w55
    answer: '\sqrt{\frac{11}{4}}'
    accept: true
    why: "equal value"
  - id: latex-pt-007
    lang: pt
    medium: moodle
    spec: *l_w55
    answer: '\sqrt{11/2}'
    accept: false
    why: "sqrt(11/2) = 2.35, not sqrt(11)/2"
  - id: latex-pt-008
    lang: pt
    medium: moodle
    spec: *l_w55
    answer: '\sqrt11/2'
    accept: false
    why: "ambiguous: TeX reads \\sqrt11 as \\sqrt{1}1 (= 1/2); the student surely meant sqrt(11)/2"
  - id: latex-pt-009
    lang: pt
    medium: paper
    spec: *l_w55
    answer: '\omega = \frac{\sqrt{11}}{2} \approx 1{,}658\ \mathrm{rad/s}'
    accept: true
    why: "exact form and its decimal, name and unit"
  # Stability range (15/2, oo)
  - id: latex-pt-010
    lang: pt
    medium: moodle
    spec: &l_range
      type: set
      expected: "(15/2, oo)"
      variable: K
      names: [K]
      mistakes:
        - {expected: "(6, oo)", note: "positive-coefficients"}
    answer: 'K \in \left(\frac{15}{2}, +\infty\right)'
    accept: true
  - id: latex-pt-011
    lang: pt
    medium: moodle
    spec: *l_range
    answer: 'K \in \left]7{,}5;\ +\infty\right['
    accept: true
    why: "Brazilian open-interval brackets ]a; b["
  - id: latex-pt-012
    lang: pt
    medium: moodle
    spec: *l_range
    answer: 'K > \frac{15}{2}'
    accept: true
  - id: latex-pt-013
    lang: pt
    medium: moodle
    spec: *l_range
    answer: 'K \geq \frac{15}{2}'
    accept: false
    why: "closed at 15/2: at K = 15/2 the loop oscillates"
  - id: latex-pt-014
    lang: pt
    medium: notebook
    spec: *l_range
    answer: '\{K \in \mathbb{R} \mid K > 7{,}5\}'
    accept: true
    why: "set-builder notation"
  - id: latex-pt-015
    lang: pt
    medium: moodle
    spec: *l_range
    answer: 'K > 6'
    accept: false
    why: "only the positive-coefficient condition"
  # Bounded range (0, 20): G = 1/(s(s+2)), H = 8/(s+8)
  - id: latex-pt-016
    lang: pt
    medium: moodle
    spec: &l_range20
      type: set
      expected: "(0, 20)"
      variable: K
      names: [K]
    answer: 'K \in ]0, 20['
    accept: true
    why: "]0, 20[ is the open interval"
  - id: latex-pt-017
    lang: pt
    medium: moodle
    spec: *l_range20
    answer: '$0 < K < 20$'
    accept: true
  - id: latex-pt-018
    lang: pt
    medium: moodle
    spec: *l_range20
    answer: '0 \leq K \leq 20'
    accept: false
    why: "closed interval"
  # Union (0, 1) U (3, oo)
  - id: latex-pt-019
    lang: pt
    medium: moodle
    spec: &l_union
      type: set
      expected: "(0, 1) U (3, oo)"
      variable: K
      names: [K]
    answer: '(0,1) \cup (3,\infty)'
    accept: true
    why: "an interval has two bounds, so (0,1) is the interval from 0 to 1 even in Portuguese"
  - id: latex-pt-020
    lang: pt
    medium: moodle
    spec: *l_union
    answer: 'K \in (0, 1) \cup [3, \infty)'
    accept: false
    why: "closed at 3"
  # Characteristic polynomial of the notes' example
  - id: latex-pt-021
    lang: pt
    medium: moodle
    spec: &l_poly
      type: polynomial
      expected: "s^3 + 5*s^2 + (K - 6)*s + K"
      variable: s
      names: [s, K]
      mistakes:
        - {expected: "s^3 + 5*s^2 - (K + 6)*s - K", note: "positive-feedback"}
    answer: 's^{3} + 5s^{2} + (K-6)s + K = 0'
    accept: true
    why: "trailing = 0 of the characteristic equation"
  - id: latex-pt-022
    lang: pt
    medium: notebook
    spec: *l_poly
    answer: 's^3+5s^2+\left(K-6\right)s+K'
    accept: true
  - id: latex-pt-023
    lang: pt
    medium: moodle
    spec: *l_poly
    answer: 's^{3} + 5s^{2} - (K+6)s - K'
    accept: false
    why: "positive feedback"
  # P action, K_P = 10, on 1/(s^2 + 2s): closed loop
  - id: latex-pt-024
    lang: pt
    medium: moodle
    spec: &l_tf10
      type: tf
      expected: "10/(s^2 + 2*s + 10)"
      variable: s
      names: [s]
      mistakes:
        - {expected: "10/(s^2 + 2*s)", note: "open-loop"}
    answer: '\frac{10}{s^2+2s+10}'
    accept: true
  - id: latex-pt-025
    lang: pt
    medium: moodle
    spec: *l_tf10
    answer: 'T(s) = \dfrac{10}{s^{2} + 2 s + 10}'
    accept: true
  - id: latex-pt-026
    lang: pt
    medium: moodle
    spec: *l_tf10
    answer: '\frac{10}{s^2+2s}'
    accept: false
    why: "open loop G(s), not T(s)"
  # PD on 1/(s^2 + s), zeta = 1/2, wn = 4
  - id: latex-pt-027
    lang: pt
    medium: moodle
    spec: &l_tfpd
      type: tf
      expected: "(3*s + 16)/(s^2 + 4*s + 16)"
      variable: s
      names: [s]
      mistakes:
        - {expected: "16/(s^2 + 4*s + 16)", note: "tm-without-zero"}
    answer: '\frac{3s+16}{s^2+4s+16}'
    accept: true
  - id: latex-pt-028
    lang: pt
    medium: moodle
    spec: *l_tfpd
    answer: '\frac{16}{s^2+4s+16}'
    accept: false
    why: "T_m without the zero"
  - id: latex-pt-029
    lang: pt
    medium: moodle
    spec: &l_gains
      type: assignments
      expected: {"K_P": "16", "K_D": "3"}
      names: [K_P, K_D]
      mistakes:
        - {expected: {"K_P": "3", "K_D": "16"}, note: "swapped"}
    answer: 'K_{P}=16,\ K_{D}=3'
    accept: true
  - id: latex-pt-030
    lang: pt
    medium: paper
    spec: *l_gains
    answer: 'K_P = 4^2 = 16;\quad K_D = 2 \cdot \frac{1}{2} \cdot 4 - 1 = 3'
    accept: true
    why: "work shown; the final values are right"
  # Symbolic PD gains of the notes
  - id: latex-pt-031
    lang: pt
    medium: moodle
    spec: &l_gains_sym
      type: assignments
      expected: {"K_P": "omega_n^2", "K_D": "2*zeta*omega_n - 1"}
      names: [K_P, K_D, zeta, omega_n]
    answer: 'K_P = \omega_n^2; \; K_D = 2\zeta\omega_n - 1'
    accept: true
  - id: latex-pt-032
    lang: pt
    medium: paper
    spec: *l_gains_sym
    answer: 'K_P = \omega_n^2,\ K_D = 2\xi\omega_n - 1'
    accept: true
    why: "ξ for ζ, as Brazilian books write it"
  - id: latex-pt-033
    lang: pt
    medium: moodle
    spec: *l_gains_sym
    answer: 'K_P = \omega_n,\ K_D = 2\zeta\omega_n - 1'
    accept: false
    why: "K_P = ωn², not ωn"
  # PI on the notes' plant: e_ss to a ramp
  - id: latex-pt-034
    lang: pt
    medium: moodle
    spec: &l_pi_ess
      type: expression
      expected: "omega_n^2/K_I"
      names: [omega_n, zeta, K_P, K_I]
    answer: 'e_{ss} = \frac{\omega_n^{2}}{K_{I}}'
    accept: true
  - id: latex-pt-035
    lang: pt
    medium: moodle
    spec: *l_pi_ess
    answer: '\frac{K_I}{\omega_n^2}'
    accept: false
    why: "inverted"
  # Impulse response of 1/((s+1)(s+2))
  - id: latex-pt-036
    lang: pt
    medium: moodle
    spec: &l_imp
      type: expression
      expected: "exp(-t) - exp(-2*t)"
      variable: t
      names: [t]
    answer: 'e^{-t} - e^{-2t}'
    accept: true
    why: "braces make the exponents unambiguous"
  - id: latex-pt-037
    lang: pt
    medium: moodle
    spec: *l_imp
    answer: 'e^{-t}-e^{-2}t'
    accept: false
    why: "as typed the second term is e^{-2}·t (the brace closes before t)"
  # e_ss to a ramp of a type-0 loop: oo
  - id: latex-pt-038
    lang: pt
    medium: moodle
    spec: &l_inf
      type: number
      expected: "oo"
    answer: '\infty'
    accept: true
  - id: latex-pt-039
    lang: pt
    medium: moodle
    spec: *l_inf
    answer: '-\infty'
    accept: false
    why: "wrong sign of infinity"
  # Peak time of T_m with K_P = 10, K_D = 4 on 1/(s^2 + 2s): pi s
  - id: latex-pt-040
    lang: pt
    medium: moodle
    spec: &l_tp
      type: number
      expected: "pi"
      unit: "s"
    answer: '\pi\ \text{s}'
    accept: true
  - id: latex-pt-041
    lang: pt
    medium: moodle
    spec: *l_tp
    answer: '\frac{\pi}{2}'
    accept: false
    why: "ωd = 1 rad/s, so tp = π"
  - id: latex-pt-042
    lang: pt
    medium: notebook
    spec: &t_notes_l
      type: table
      expected: [["1", "K - 6"], ["5", "K"], ["(4*K - 30)/5"], ["K"]]
      names: [K]
    answer: '\begin{array}{c|cc} s^3 & 1 & K-6 \\ s^2 & 5 & K \\ s^1 & \frac{4K-30}{5} & \\ s^0 & K & \end{array}'
    accept: true
    why: "LaTeX array: \\\\ ends a row, & separates entries"
  - id: latex-pt-043
    lang: pt
    medium: moodle
    spec: &l_pole
      type: complex
      expected: "-3 + j"
    answer: '-3 + j'
    accept: true
  - id: latex-pt-044
    lang: pt
    medium: moodle
    spec: &l_poles
      type: list
      expected: "[-2 + 2*sqrt(3)*j, -2 - 2*sqrt(3)*j]"
    answer: '-2 \pm j2\sqrt{3}'
    accept: true
  - id: latex-pt-045
    lang: pt
    medium: moodle
    spec: &l_zero
      type: number
      expected: "-16/3"
      mistakes:
        - {expected: "-3/16", note: "zero-inverted"}
        - {expected: "16/3", note: "zero-sign"}
    answer: 's = -\frac{16}{3}'
    accept: true
  - id: latex-pt-046
    lang: pt
    medium: moodle
    spec: *l_zero
    answer: '-\frac{3}{16}'
    accept: false
    why: "inverted: the zero is -K_P/K_D"
  - id: latex-pt-047
    lang: pt
    medium: moodle
    spec: &l_ess11
      type: number
      expected: "1/11"
    answer: '\frac{1}{1+10} = \frac{1}{11}'
    accept: true
    why: "work shown; final value right"
  - id: latex-pt-048
    lang: pt
    medium: moodle
    spec: &l_case
      type: choice
      expected: "II"
      options:
        - {id: "none", label: {pt: "nenhum", en: "none"}}
        - {id: "I", label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: "II", label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    answer: '\text{caso II}'
    accept: true
  - id: latex-pt-049
    lang: pt
    medium: moodle
    spec: &l_yes_no
      type: yesno
      expected: false
    answer: '\text{não}'
    accept: true
  - id: latex-pt-050
    lang: pt
    medium: moodle
    spec: &l_type1
      type: integer
      expected: "1"
    answer: '$1$'
    accept: true

  - id: latex-pt-051
    lang: pt
    medium: moodle
    spec: *l_kcr
    answer: '\frac{15}{4}'
    accept: false
    why: "wrong value"
  - id: latex-pt-052
    lang: pt
    medium: moodle
    spec: *l_w55
    answer: '\frac{\sqrt{11}}{2}\ \text{Hz}'
    accept: false
    why: "a different quantity (Hz, not rad/s)"
  - id: latex-pt-053
    lang: pt
    medium: moodle
    spec: *l_range
    answer: '\left(0, \frac{15}{2}\right)'
    accept: false
    why: "that is the unstable interval"
  - id: latex-pt-054
    lang: pt
    medium: moodle
    spec: *l_range20
    answer: 'K \in [0, 20]'
    accept: false
    why: "closed interval"
  - id: latex-pt-055
    lang: pt
    medium: moodle
    spec: *l_tf10
    answer: '\frac{s^2+2s}{s^2+2s+10}'
    accept: false
    why: "that is E/R, not Y/R"
  - id: latex-pt-056
    lang: pt
    medium: moodle
    spec: *l_gains
    answer: 'K_P = 4,\ K_D = 3'
    accept: false
    why: "K_P = ωn² = 16"
  - id: latex-pt-057
    lang: pt
    medium: moodle
    spec: *l_pi_ess
    answer: '\frac{\omega_n^2}{K_P}'
    accept: false
    why: "K_I, not K_P"
  - id: latex-pt-058
    lang: pt
    medium: moodle
    spec: *l_imp
    answer: 'e^{t} - e^{2t}'
    accept: false
    why: "signs of the exponents"
  - id: latex-pt-059
    lang: pt
    medium: moodle
    spec: *l_inf
    answer: '0'
    accept: false
    why: "a type-0 loop cannot follow a ramp"

  # ---------------------------------------------------------------- en
  - id: latex-en-001
    lang: en
    medium: moodle
    spec: *l_kcr
    answer: '$\frac{15}{2}$'
    accept: true
  - id: latex-en-002
    lang: en
    medium: notebook
    spec: *l_kcr
    answer: '\(K^* = 7.5\)'
    accept: true
  - id: latex-en-003
    lang: en
    medium: moodle
    spec: *l_kcr
    answer: '7{,}5'
    accept: false
    why: "decimal comma in English"
  - id: latex-en-004
    lang: en
    medium: moodle
    spec: *l_kcr
    answer: '\frac{15}2'
    accept: true
    why: "valid TeX: \\frac{15}2 is 15/2"
  - id: latex-en-005
    lang: en
    medium: moodle
    spec: *l_w55
    answer: '\frac{\sqrt{11}}{2}'
    accept: true
  - id: latex-en-006
    lang: en
    medium: moodle
    spec: *l_w55
    answer: '\frac{1}{2}\sqrt{11}\,\mathrm{rad/s}'
    accept: true
  - id: latex-en-007
    lang: en
    medium: moodle
    spec: *l_w55
    answer: '\frac{11}{4}'
    accept: false
    why: "that is ω², not ω"
  - id: latex-en-008
    lang: en
    medium: moodle
    spec: *l_w55
    answer: '\frac{\sqrt{11}}{4\pi}'
    accept: false
    why: "converted to hertz; rad/s asked"
  - id: latex-en-009
    lang: en
    medium: moodle
    spec: *l_range
    answer: 'K \in (7.5, \infty)'
    accept: true
  - id: latex-en-010
    lang: en
    medium: moodle
    spec: *l_range
    answer: '(\tfrac{15}{2}, \infty)'
    accept: true
  - id: latex-en-011
    lang: en
    medium: moodle
    spec: *l_range
    answer: 'K \in [7.5, \infty)'
    accept: false
    why: "closed at 7.5"
  - id: latex-en-012
    lang: en
    medium: moodle
    spec: *l_range20
    answer: '\left(0,\, 20\right)'
    accept: true
  - id: latex-en-013
    lang: en
    medium: moodle
    spec: *l_range20
    answer: 'K < 20'
    accept: false
    why: "lower bound 0 missing"
  - id: latex-en-014
    lang: en
    medium: moodle
    spec: *l_union
    answer: 'K \in (0,1) \cup (3, +\infty)'
    accept: true
  - id: latex-en-015
    lang: en
    medium: moodle
    spec: *l_union
    answer: '(1, 3)'
    accept: false
    why: "that is the unstable interval"
  - id: latex-en-016
    lang: en
    medium: moodle
    spec: *l_tf10
    answer: '\frac{10}{s^{2}+2s+10}'
    accept: true
  - id: latex-en-017
    lang: en
    medium: moodle
    spec: *l_tf10
    answer: '\dfrac{10}{(s+1)^2 + 9}'
    accept: true
    why: "equal transfer function (completed square)"
  - id: latex-en-018
    lang: en
    medium: notebook
    spec: *l_tf10
    answer: '10 \times \frac{1}{s^2 + 2s + 10}'
    accept: true
    why: "\\times"
  - id: latex-en-019
    lang: en
    medium: moodle
    spec: *l_tfpd
    answer: '\frac{16 + 3s}{s^2 + 4s + 16}'
    accept: true
  - id: latex-en-020
    lang: en
    medium: moodle
    spec: *l_tfpd
    answer: '\frac{3s+16}{s^2+s}'
    accept: false
    why: "open loop G(s) = K(s)P(s)"
  - id: latex-en-021
    lang: en
    medium: moodle
    spec: *l_poly
    answer: 's^3 + 5 s^2 + (K - 6) s + K'
    accept: true
  - id: latex-en-022
    lang: en
    medium: paper
    spec: *l_poly
    answer: 's(s-1)(s+6) + K(s+1)'
    accept: true
    why: "tricky: not expanded, but the same polynomial"
  - id: latex-en-023
    lang: en
    medium: moodle
    spec: *l_gains
    answer: 'K_P = 16,\; K_D = 3'
    accept: true
  - id: latex-en-024
    lang: en
    medium: moodle
    spec: *l_gains
    answer: 'K_{P} = 3, K_{D} = 16'
    accept: false
    why: "gains swapped"
  - id: latex-en-025
    lang: en
    medium: moodle
    spec: *l_gains_sym
    answer: 'K_P=\omega_n^{2},\ K_D=2\zeta\omega_n-1'
    accept: true
  # Kv = K/2 for K/(s(s+2))
  - id: latex-en-026
    lang: en
    medium: moodle
    spec: &l_kv
      type: expression
      expected: "K/2"
      names: [K]
    answer: '\frac{1}{2}K'
    accept: true
    why: "in TeX the fraction is a group: (1/2)·K"
  - id: latex-en-027
    lang: en
    medium: moodle
    spec: *l_kv
    answer: '\frac{1}{2K}'
    accept: false
    why: "1/(2K) is the inverse"
  - id: latex-en-028
    lang: en
    medium: moodle
    spec: *l_imp
    answer: '\exp(-t) - \exp(-2t)'
    accept: true
  - id: latex-en-029
    lang: en
    medium: moodle
    spec: *l_imp
    answer: 'e^{-t} + e^{-2t}'
    accept: false
    why: "sign of the second term"
  - id: latex-en-030
    lang: en
    medium: moodle
    spec: *l_pi_ess
    answer: '\dfrac{\omega_n^2}{K_I}'
    accept: true
  - id: latex-en-031
    lang: en
    medium: moodle
    spec: *l_inf
    answer: 'e_{ss} \to \infty'
    accept: true
    why: "tends to infinity"
  - id: latex-en-032
    lang: en
    medium: moodle
    spec: *l_tp
    answer: '\pi \approx 3.14\,\mathrm{s}'
    accept: true
  - id: latex-en-033
    lang: en
    medium: moodle
    spec: *l_pole
    answer: '-3 - j'
    accept: false
    why: "conjugate: the pole with positive imaginary part is asked"
  - id: latex-en-034
    lang: en
    medium: moodle
    spec: *l_poles
    answer: '-2 \pm 2\sqrt{3}\,j'
    accept: true
  - id: latex-en-035
    lang: en
    medium: moodle
    spec: *l_poles
    answer: '-2 \pm 2\sqrt{3}'
    accept: false
    why: "j missing: these are two real numbers"
  - id: latex-en-036
    lang: en
    medium: moodle
    spec: *l_zero
    answer: '\frac{16}{3}'
    accept: false
    why: "sign: the zero is at -K_P/K_D"
  - id: latex-en-037
    lang: en
    medium: moodle
    spec: *l_ess11
    answer: '\dfrac{1}{11} \approx 0.0909'
    accept: true
  - id: latex-en-038
    lang: en
    medium: moodle
    spec: *l_ess11
    answer: '\frac{1}{10}'
    accept: false
    why: "1/Kp instead of 1/(1 + Kp)"
  - id: latex-en-039
    lang: en
    medium: notebook
    spec: &t_40_l
      type: table
      expected: [["1", "K - 20"], ["8", "4*K"], ["(K - 40)/2"], ["4*K"]]
      names: [K]
    answer: '\begin{array}{cc} 1 & K-20 \\ 8 & 4K \\ \frac{K-40}{2} & \\ 4K & \end{array}'
    accept: true
  - id: latex-en-040
    lang: en
    medium: moodle
    spec: &l_kv10
      type: number
      expected: "1/10"
    answer: '1 \times 10^{-1}'
    accept: true
    why: "scientific notation, equal"
  - id: latex-en-041
    lang: en
    medium: moodle
    spec: &l_verdict
      type: choice
      expected: "marginal"
      options:
        - {id: "stable", label: {pt: "estável", en: "stable"}}
        - {id: "marginal", label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: "unstable", label: {pt: "instável", en: "unstable"}}
    answer: '\text{marginally stable}'
    accept: true
  - id: latex-en-042
    lang: en
    medium: moodle
    spec: &l_type2
      type: integer
      expected: "2"
    answer: '$2$'
    accept: true
  - id: latex-en-043
    lang: en
    medium: moodle
    spec: *l_range
    answer: 'K < 7.5'
    accept: false
    why: "the unstable side"
  - id: latex-en-044
    lang: en
    medium: moodle
    spec: *l_union
    answer: '(0, 1) \cap (3, \infty)'
    accept: false
    why: "intersection (empty), not union"
  - id: latex-en-045
    lang: en
    medium: moodle
    spec: *l_tfpd
    answer: '\frac{3s+16}{s^2+3s+16}'
    accept: false
    why: "the plant pole at -1 was forgotten: s^2 + (K_D + 1)s + K_P"
  - id: latex-en-046
    lang: en
    medium: moodle
    spec: *l_gains_sym
    answer: 'K_P=\omega_n^{2},\ K_D=2\zeta\omega_n'
    accept: false
    why: "K_D = 2ζωn - 1"
  - id: latex-en-047
    lang: en
    medium: moodle
    spec: *l_kv
    answer: '\frac{2}{K}'
    accept: false
    why: "that is e_ss = 1/Kv"
  - id: latex-en-048
    lang: en
    medium: moodle
    spec: *l_poles
    answer: '-2 \pm j\sqrt{3}'
    accept: false
    why: "imaginary part is 2√3"
