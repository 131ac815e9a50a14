# Steady-state error: system type, error constants, e_ss to step/ramp/parabola; sensor dynamics
# H(s) and the prefilter F = H, as in the course notes. Kind `ess` (exgen/kinds/ess.py).
bank: ess
title: {pt: Erro em regime permanente, en: Steady-state error}
description:
  pt: Tipo do sistema, constantes de erro, erro estacionário; dinâmica do sensor e pré-filtro.
  en: System type, error constants, steady-state error; sensor dynamics and prefilter.
languages: [pt, en]

exercises:
  # Unity feedback, type 0, 1 or 2, the three unit inputs.
  - id: ess_unity
    kind: ess
    title: {pt: "Tipo do sistema e erro ao degrau, à rampa e à parábola", en: "System type and the error to a step, a ramp and a parabola"}
    params:
      n: {choice: [0, 1, 2]}
      k: {int: [2, 12]}
      a: {int: [1, 4]}
      b: {int: [2, 6]}
      c: {int: [b + 1, 8]}
    setup:
      G: "k (s + a)/(s^n (s + b) (s + c))"
      input: [step, ramp, parabola]
    filters:
      max_denominator: 100
    questions:
      type: 1
      Kp: 1
      Kv: 1
      Ka: 1
      e_ss_step: 1
      e_ss_ramp: 1
      e_ss_parabola: 1
    statement:
      pt: |
        Considere a malha com realimentação unitária negativa e
        $$G(s) = {{ G }}.$$
        A malha fechada é estável. Analise o erro estacionário $e(t) = r(t) - y(t)$ para {{ inputs }}.
      en: |
        Consider the loop with negative unity feedback and
        $$G(s) = {{ G }}.$$
        The closed loop is stable. Analyse the steady-state error $e(t) = r(t) - y(t)$ for a {{ inputs }}.

  # The notes' sensor example, G = 5/(s+1), H = (s+1)/(s(s+50)) (Kv = 1/10, e_ss = 10, y -> 50,
  # e^_ss = 10 with F = H), with its structure drawn: the type n of H·G (0, 1 or 2, about a third
  # each), whether the sensor integrates (q) and the plant does (m = n - q), the sensor's DC gain
  # (c = 1 or H(0) = 1 without an integrator) and the input (step, ramp or parabola).
  - id: ess_sensor_ramp
    kind: ess
    title: {pt: Dinâmica do sensor e pré-filtro, en: Sensor dynamics and prefilter}
    params:
      n: {choice: [0, 0, 1, 2, 2]}
      q: {choice: [0, 1]}
      m: {value: n - q}
      i: {choice: [0, 0, 1, 1, 2]}
      k: {int: [2, 9]}
      a: {int: [1, 4]}
      z: {int: [1, 6], exclude: [a]}
      b: {choice: [20, 25, 30, 40, 50, 60]}
      c: {choice: [1, b/a]}
    constraints:
      - m >= 0
      - m <= 1
    setup:
      G: "k (s + z)^m/(s^m (s + a))"
      H: "c (s + a)/(s^q (s + b))"
      input: {by: i, cases: [step, ramp, parabola]}
    questions:
      type: 1
      Kv: 1
      e_ss: 1
      y_ss: 1
      e_y_ss: 1
      prefilter: 1
      e_y_ss_H: 1
    statement:
      pt: |
        Na malha de controle com realimentação negativa, a planta e o sensor são
        $$G(s) = {{ G }} \ \text{[rad/mA]} \quad \text{e} \quad H(s) = {{ H }} \ \text{[mA/rad]}.$$
        O sinal medido é $z = H y$ e o erro é $e = r - z$. A referência é ${{ input_r }}$ ({{ input }}).
      en: |
        In the negative-feedback control loop, the plant and the sensor are
        $$G(s) = {{ G }} \ \text{[rad/mA]} \quad \text{and} \quad H(s) = {{ H }} \ \text{[mA/rad]}.$$
        The measured signal is $z = H y$ and the error is $e = r - z$. The reference is ${{ input_r }}$ (a {{ input }}).

  # A sensor with a DC gain other than 1: z follows a step, y does not.
  - id: ess_sensor_step
    kind: ess
    title: {pt: Sensor com ganho estático diferente de 1, en: A sensor whose DC gain is not 1}
    params:
      k: {int: [1, 10]}
      a: {int: [1, 5]}
      c: {choice: [5, 10, 20]}
      h: {choice: [2, 4, 5, 10, "1/2"]}
    setup:
      G: "k/(s (s + a))"
      H: "h c/(s + c)"
      input: step
    questions:
      type: {points: 1, same_for_all: true}
      e_ss: {points: 1, same_for_all: true}
      y_ss: 1
      e_y_ss: 1
      prefilter: 1
      y_ss_H: {points: 1, same_for_all: true}
    statement:
      pt: |
        Uma planta $G(s) = {{ G }}$ é controlada com realimentação por um sensor $H(s) = {{ H }}$.
        O sinal medido é $z = H y$, o erro é $e = r - z$ e a referência é um degrau unitário.
      en: |
        A plant $G(s) = {{ G }}$ is controlled with feedback through a sensor $H(s) = {{ H }}$.
        The measured signal is $z = H y$, the error is $e = r - z$ and the reference is a unit step.

  # Type of H·G against the type of G; the loop transfer functions.
  - id: ess_sensor_type
    kind: ess
    title: {pt: O tipo é o de H·G, en: The type is that of H·G}
    params:
      k: {int: [1, 8]}
      a: {int: [1, 5]}
      b: {int: [2, 10]}
    constraints:
      - a != b
    setup:
      G: "k (s + a)/((s + b) (s + 2 b))"
      H: "1/s"
      input: ramp
    filters:
      finite_error: true
    questions:
      type: {points: 1, same_for_all: true}
      Kv: 1
      e_ss: 1
      E_R: 1
      Y_R: 1
    statement:
      pt: |
        A planta $G(s) = {{ G }}$ é realimentada por um sensor que integra a saída, $H(s) = {{ H }}$.
        Com $z = Hy$ e $e = r - z$, considere uma referência em rampa unitária.
      en: |
        The plant $G(s) = {{ G }}$ is fed back through a sensor that integrates the output, $H(s) = {{ H }}$.
        With $z = Hy$ and $e = r - z$, consider a unit-ramp reference.

  # Check stability first: the gain may make the loop unstable (no steady state then).
  - id: ess_stability_first
    kind: ess
    title: {pt: Primeiro a estabilidade, en: Stability first}
    params:
      a: {int: [1, 4]}
      b: {int: [a + 1, 6]}
      k: {int: [2, 90]}
    setup:
      G: "k/(s (s + a) (s + b))"
      input: ramp
    filters:
      stable_nominal: false
    questions:
      stable: 1
      steady_state: 1
      type: {points: 1, same_for_all: true}
      Kv: 1
    statement:
      pt: |
        Com realimentação unitária negativa e $G(s) = {{ G }}$, o que acontece com o erro $e(t) = r(t) - y(t)$
        para uma rampa unitária? Verifique antes a estabilidade da malha fechada.
      en: |
        With negative unity feedback and $G(s) = {{ G }}$, what happens to the error $e(t) = r(t) - y(t)$
        for a unit ramp? Check the closed-loop stability first.
