# Routh-Hurwitz: stability ranges in a gain K, critical gain and frequency, numeric polynomials
# with both special cases, completing a Routh table. Kind `routh` (exgen/kinds/routh.py).
bank: routh
title: {pt: Critério de Routh-Hurwitz, en: Routh-Hurwitz criterion}
description:
  pt: Faixas de estabilidade em K (inclusive uniões), ganho crítico, casos especiais I e II.
  en: Stability ranges in K (unions included), critical gain, special cases I and II.
languages: [pt, en]

exercises:
  # The example of the notes, K(s+1)/(s(s-1)(s+6)) -> K > 15/2, as a randomized family.
  - id: routh_loop
    kind: routh
    title: {pt: Faixa de estabilidade de uma malha com polo instável, en: Stability range of a loop with an unstable pole}
    params:
      a: {int: [1, 4]}
      b: {int: [1, 4]}
      c: {int: [a + b + 1, 12]}
    setup:
      G: "(s + a)/(s (s - b) (s + c))"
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

  # Special case I: a zero first element (epsilon), s^4 + a s^3 + b s^2 + ab s + c.
  - id: routh_case_I
    kind: routh
    title: {pt: Caso especial I (zero na primeira coluna), en: Special case I (a zero in the first column)}
    params:
      a: {int: [1, 4]}
      b: {int: [1, 5]}
      c: {int: [-6, 6], exclude: [0]}
    setup:
      poly: "s^4 + a s^3 + b s^2 + a b s + c"
    filters:
      special_case: I
    questions:
      rhp: 1
      jw: 1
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

  # Special case I of the notes: (s - a)^2 (s + 2a) = s^3 - 3a^2 s + 2a^3, and its relatives s^3 + b s + c.
  - id: routh_case_I_cubic
    kind: routh
    title: {pt: Caso especial I em um polinômio cúbico, en: Special case I in a cubic}
    params:
      b: {int: [-6, 6]}
      c: {int: [-8, 8], exclude: [0]}
    setup:
      poly: "s^3 + b s + c"
    filters:
      special_case: I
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

  # Special case II with a one-element row of zeros: (s + a)(s^2 + b), the notes' s^3 + 2s^2 + s + 2.
  - id: routh_zero_row
    kind: routh
    title: {pt: Caso especial II (linha de zeros), en: Special case II (a row of zeros)}
    params:
      a: {int: [1, 8]}
      b: {int: [1, 12]}
    setup:
      poly: "(s + a) (s^2 + b)"
    filters:
      special_case: II
    questions:
      rhp: 1
      jw: 1
      verdict: 2
      special_case: 1
      table: 1
    statement:
      pt: |
        Considere o polinômio característico $${{ equation }}.$$
        Monte a tabela de Routh e classifique o sistema.
      en: |
        Consider the characteristic polynomial $${{ equation }}.$$
        Build the Routh table and classify the system.

  # Special case II of the notes: s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = (s + 2)(s^2 + 25)(s^2 - 1).
  - id: routh_zero_row_unstable
    kind: routh
    title: {pt: Linha de zeros com raízes reais simétricas, en: A row of zeros with symmetric real roots}
    params:
      a: {int: [1, 5]}
      b: {choice: [1, 4, 9, 16, 25, 2, 3]}
      c: {choice: [1, 4, 9, 2]}
    constraints:
      - b != c
    setup:
      poly: "(s + a) (s^2 + b) (s^2 - c)"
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

  # Completing a regular table.
  - id: routh_table
    kind: routh
    title: {pt: Completar a tabela de Routh, en: Completing a Routh table}
    params:
      a: {int: [1, 6]}
      b: {int: [1, 9]}
      c: {int: [-4, 9]}
      d: {int: [1, 8]}
    setup:
      poly: "s^4 + a s^3 + b s^2 + c s + d"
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
