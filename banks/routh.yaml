# Routh-Hurwitz: stability ranges in a gain K, critical gain and frequency, numeric polynomials
# with both special cases, completing a Routh table. Kind `routh` (exgen/kinds/routh.py).
bank: routh
title: {pt: Critério de Routh-Hurwitz, en: Routh-Hurwitz criterion}
description:
  pt: Faixas de estabilidade em K (inclusive uniões), ganho crítico, casos especiais I e II.
  en: Stability ranges in K (unions included), critical gain, special cases I and II.
languages: [pt, en]

exercises:
  # The example of the notes, K(s+1)/(s(s-1)(s+6)) -> K > 15/2, as a randomized family of two
  # structures: an unstable pole (s - b), stable for K above K* = bc(c-b)/(c-b-a) (c > a + b), or
  # a stable pole (s + b) with the zero left of both poles, stable for 0 < K < K* = bc(b+c)/(a-b-c)
  # (a > b + c). u = 0 or 1 picks the structure; x is the margin c - a - b or a - b - c.
  - id: routh_loop
    kind: routh
    title: {pt: Faixa de estabilidade de uma malha com ganho ajustável, en: Stability range of a loop with an adjustable gain}
    params:
      u: {choice: [0, 1]}
      b: {int: [1, 6]}
      x: {int: [1, 10]}
      z0: {int: [1, 6]}
      p0: {int: [1, 8]}
      a: {value: "(1 - u) z0 + u (b + p0 + x)"}
      c: {value: "(1 - u) (z0 + b + x) + u p0"}
      sigma: {value: "2 u - 1"}
    setup:
      G: "(s + a)/(s (s + sigma b) (s + c))"
    filters:
      critical_gain: true
      nonempty_range: true
      max_denominator: 12
    questions:
      char_poly: 1
      range: 2
      critical_gain: 1
      omega: 1
      table: 1
    statement:
      pt: |
        Considere a malha de controle com realimentação unitária negativa, ganho ajustável $K > 0$ no ramo direto e a planta
        $$G(s) = {{ G }}.$$
        A equação característica é $1 + K\,G(s) = 0$. Use o critério de Routh-Hurwitz.
      en: |
        Consider the control loop with negative unity feedback, an adjustable gain $K > 0$ in the forward path and the plant
        $$G(s) = {{ G }}.$$
        The characteristic equation is $1 + K\,G(s) = 0$. Use the Routh-Hurwitz criterion.

  # A bounded range with a sensor: 0 < K < a(a+b), oscillation at sqrt(ab).
  - id: routh_sensor_bounded
    kind: routh
    title: {pt: Ganho crítico com dinâmica do sensor, en: Critical gain with sensor dynamics}
    params:
      a: {int: [1, 8]}
      b: {int: [2, 15]}
    constraints:
      - a != b
    setup:
      G: "1/(s (s + a))"
      H: "b/(s + b)"
    filters:
      range_shape: bounded
      critical_gain: true
    questions:
      char_poly: 1
      range: 2
      critical_gain: 1
      omega: 1
    statement:
      pt: |
        Um servomecanismo tem planta $G(s) = {{ G }}$, controlador proporcional de ganho $K$ e sensor
        $H(s) = {{ H }}$ na realimentação negativa. A equação característica é $1 + K\,G(s)H(s) = 0$.
      en: |
        A servomechanism has the plant $G(s) = {{ G }}$, a proportional controller of gain $K$ and the sensor
        $H(s) = {{ H }}$ in the negative feedback path. The characteristic equation is $1 + K\,G(s)H(s) = 0$.

  # Three stable poles: the range includes negative gains, -abc < K < K*.
  - id: routh_three_poles
    kind: routh
    title: {pt: Faixa de K com limite inferior negativo, en: Range of K with a negative lower bound}
    params:
      a: {int: [1, 5]}
      b: {int: [a + 1, a + 5]}
      c: {int: [b + 1, b + 6]}
    setup:
      G: "1/((s + a) (s + b) (s + c))"
    filters:
      range_shape: bounded
      critical_gain: true
    questions:
      range: 2
      critical_gain: 1
      omega: 1
      table: 1
    statement:
      pt: |
        Para a malha $1 + K\,G(s) = 0$ com $G(s) = {{ G }}$, em que $K$ pode ser positivo ou negativo,
        determine a faixa de estabilidade.
      en: |
        For the loop $1 + K\,G(s) = 0$ with $G(s) = {{ G }}$, where $K$ may be positive or negative,
        find the stability range.

  # A union: (0, r) U (q, oo).
  - id: routh_union
    kind: routh
    title: {pt: Faixa de estabilidade formada por dois intervalos, en: A stability range made of two intervals}
    params:
      a: {int: [1, 4]}
      c: {int: [1, 3]}
      r: {int: [1, 3]}
      q: {int: [r + 1, r + 4]}
    setup:
      poly: "s^3 + a s^2 + (c (K - r) (K - q) + K) s + a K"
    filters:
      range_shape: union
    questions:
      range: 3
      table: 1
    statement:
      pt: |
        A equação característica de uma malha fechada, com ganho ajustável $K$, é
        $$ {{ equation }}. $$
        Determine todos os valores de $K$ para os quais a malha fechada é estável.
      en: |
        The characteristic equation of a closed loop with an adjustable gain $K$ is
        $$ {{ equation }}. $$
        Find every value of $K$ for which the closed loop is stable.

  # An isolated excluded point: (0, r) U (r, oo) (at K = r the notes' s^3 + 2s^2 + s + 2 kind of row of zeros).
  - id: routh_isolated
    kind: routh
    title: {pt: Um ponto isolado fora da faixa, en: An isolated point outside the range}
    params:
      a: {int: [1, 5]}
      c: {int: [1, 3]}
      r: {int: [1, 6]}
    setup:
      poly: "s^3 + a s^2 + (c (K - r)^2 + K) s + a K"
    filters:
      range_shape: union
    questions:
      range: 3
      table: 1
    statement:
      pt: |
        A equação característica de uma malha fechada é
        $$ {{ equation }}. $$
        Para que valores de $K$ a malha fechada é estável? Atenção aos pontos isolados.
      en: |
        The characteristic equation of a closed loop is
        $$ {{ equation }}. $$
        For which values of $K$ is the closed loop stable? Mind isolated points.

  # A quartic s^4 + a s^3 + b s^2 + a (b - g) s + C of one of five structures. z = 0 (g = 0):
  # special case I (a zero first element in row s^2, epsilon), 2 RHP roots for C > 0, 1 for C < 0.
  # z = 1 (g = d > 0), with h = g (b - g): C = h is special case II, (s^2 + b - g)(s^2 + a s + g),
  # marginally stable; C = h - g is stable; C = h + e has 2 RHP roots, no special case.
  - id: routh_case_I
    kind: routh
    title: {pt: Tabela de Routh de um polinômio de quarto grau, en: The Routh table of a quartic}
    params:
      a: {int: [1, 4]}
      d: {int: [1, 3]}
      b: {int: [d + 2, d + 7]}
      e: {int: [1, 6]}
      c0: {int: [-6, 6], exclude: [0]}
      z: {choice: [0, 1, 1]}
      g: {value: "z d"}
      h: {value: "g (b - g)"}
      w: {choice: [h, h - g, h + e]}
      C: {value: "(1 - z) c0 + z w"}
    setup:
      poly: "s^4 + a s^3 + b s^2 + a (b - g) s + C"
    questions:
      rhp: 1
      verdict: 1
      special_case: 1
      table: 2
    statement:
      pt: |
        Considere o polinômio característico
        $$ {{ equation }}. $$
        Monte a tabela de Routh e analise a estabilidade.
      en: |
        Consider the characteristic polynomial
        $$ {{ equation }}. $$
        Build the Routh table and analyse the stability.

  # Special case I of the notes: (s - a)^2 (s + 2a) = s^3 - 3a^2 s + 2a^3, and its relatives
  # s^3 + b s + c (z = 0); or (z = 1) s^3 + q s^2 + b s + c with c = qb (special case II,
  # (s + q)(s^2 + b)), c = qb - e (stable when positive) or c = qb + e (2 RHP roots).
  - id: routh_case_I_cubic
    kind: routh
    title: {pt: Critério de Routh-Hurwitz em um polinômio cúbico, en: The Routh-Hurwitz criterion for a cubic}
    params:
      z: {choice: [0, 1]}
      b0: {int: [-6, 6]}
      b1: {int: [1, 9]}
      c0: {int: [-8, 8], exclude: [0]}
      q: {int: [1, 4]}
      e: {int: [1, 6]}
      b: {value: "(1 - z) b0 + z b1"}
      w: {choice: [q b, q b - e, q b + e]}
      c: {value: "(1 - z) c0 + z w"}
      m: {value: "z q"}
    setup:
      poly: "s^3 + m s^2 + b s + c"
    questions:
      rhp: 1
      jw: 1
      special_case: 1
      table: 1
    statement:
      pt: |
        Aplique o critério de Routh-Hurwitz ao polinômio $${{ equation }}.$$
      en: |
        Apply the Routh-Hurwitz criterion to the polynomial $${{ equation }}.$$

  # A cubic (s + v)(c s^2 + m s + b), v = ±a, of one of six structures: m = 0 is special case II
  # (a one-element row of zeros, the notes' s^3 + 2s^2 + s + 2), marginally stable for v > 0 and
  # unstable for v < 0; m = -cv zeroes the s^2 coefficient: special case I (epsilon), 2 RHP roots
  # (v > 0) or 1 (v < 0); m = q > 0: no special case, stable for v > 0, 1 RHP root for v < 0.
  - id: routh_zero_row
    kind: routh
    title: {pt: Estabilidade de um polinômio de terceiro grau, en: Stability of a third-degree polynomial}
    params:
      a: {int: [1, 8]}
      b: {int: [1, 15]}
      c: {int: [1, 3]}
      q: {int: [1, 6]}
      v: {choice: [a, a, -a]}
      m: {choice: [q, q, 0, 0, 0, -c v, -c v]}
    setup:
      poly: "(s + v) (c s^2 + m s + b)"
    questions:
      rhp: 1
      jw: 1
      verdict: 1
      special_case: 1
      table: 2
    statement:
      pt: |
        Considere o polinômio característico $${{ equation }}.$$
        Monte a tabela de Routh (tratando um caso especial, se ocorrer) e classifique o sistema.
      en: |
        Consider the characteristic polynomial $${{ equation }}.$$
        Build the Routh table (handling a special case, if one occurs) and classify the system.

  # Special case II of the notes: s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = (s + 2)(s^2 + 25)(s^2 - 1),
  # and its relatives (s + v)(s^2 + w)(s^2 + y) with the signs drawn: a pair on the imaginary axis
  # for each positive w, y (repeated when w = y: unstable), symmetric real roots for each negative
  # one, the real root v on either side.
  - id: routh_zero_row_unstable
    kind: routh
    title: {pt: Contagem de raízes com o polinômio auxiliar, en: Counting roots with the auxiliary polynomial}
    params:
      a: {int: [1, 5]}
      b: {choice: [1, 4, 9, 16, 25, 2, 3]}
      c: {choice: [1, 4, 9, 2]}
      v: {choice: [a, a, a, a, -a]}
      w: {choice: [b, b, b, b, -b]}
      y: {choice: [c, c, c, -c]}
    setup:
      poly: "(s + v) (s^2 + w) (s^2 + y)"
      table_compare: signs
    filters:
      special_case: II
    questions:
      rhp: 1
      jw: 1
      lhp: 1
      verdict: 1
      table: 2
    statement:
      pt: |
        Para o polinômio $${{ equation }},$$
        monte a tabela de Routh (use o polinômio auxiliar onde for preciso) e conte as raízes em cada região do plano $s$.
      en: |
        For the polynomial $${{ equation }},$$
        build the Routh table (use the auxiliary polynomial where needed) and count the roots in each region of the $s$-plane.

  # Completing a regular table: (s^2 + m s + p)(s^2 + n s + r), stable for n = q > 0, two roots in
  # the right half plane for n = -q.
  - id: routh_table
    kind: routh
    title: {pt: Completar a tabela de Routh, en: Completing a Routh table}
    params:
      m: {int: [1, 5]}
      p: {int: [1, 9]}
      q: {int: [1, 5]}
      r: {int: [1, 9]}
      n: {choice: [q, q, -q]}
    setup:
      poly: "(s^2 + m s + p) (s^2 + n s + r)"
    filters:
      special_case: none
      max_denominator: 12
    questions:
      table: 2
      rhp: 1
      verdict: 1
    statement:
      pt: |
        Complete a tabela de Routh do polinômio $${{ equation }}$$ e conclua sobre a estabilidade.
      en: |
        Complete the Routh table of the polynomial $${{ equation }}$$ and conclude about the stability.
