# Disturbance rejection with P, PI, PD and PID on a first-order plant (course notes: "Efeito do
# distúrbio na saída do sistema", examples 1 to 4).
bank: disturbance
title: {pt: Efeito dos distúrbios na saída, en: Effect of disturbances on the output}
description:
  pt: Saída em regime para degraus em r, d_u, d_y e d_n com P, PI, PD e PID em K0/(Ts + 1).
  en: Steady-state output for steps in r, d_u, d_y and d_n with P, PI, PD and PID on K0/(Ts + 1).
languages: [pt, en]

exercises:
  - id: example-1-p
    kind: disturbance
    title: {pt: Controlador P e distúrbios, en: P controller and disturbances}
    params:
      k0: {int: [1, 6]}
      tau: {rational: ["1/2", 5], step: 1/2}
      kp: {int: [1, 20]}
      r0: {int: [1, 5]}
      u0: {choice: [-2, -1, 1, 2, 3]}
      y0: {choice: [-1, "1/2", 1, 2]}
      n0: {choice: ["1/10", "1/5", "1/2", "-1/10"]}
    setup:
      controller: P
      plant: "k0/(tau s + 1)"
      KP: kp
      r: r0
      du: u0
      dy: y0
      dn: n0
    filters:
      stable_nominal: true
    questions:
      y_ss: 2
      rejects_du: {points: 1, same_for_all: true}
      rejects_dy: {points: 1, same_for_all: true}
      rejects_dn: {points: 1, same_for_all: true}
    statement:
      pt: |
        Na malha da figura das notas, a planta $P(s) = {{ plant }}$ é controlada por um controlador
        {{ controller_name }}, ${{ controller }}$, com ${{ gains }}$. Aplicam-se degraus na referência e
        nos distúrbios, com ${{ amplitudes }}$: $d_u$ na entrada da planta, $d_y$ na saída e $d_n$
        (ruído) no sensor.
      en: |
        In the loop of the notes, the plant $P(s) = {{ plant }}$ is controlled by a
        {{ controller_name }} controller, ${{ controller }}$, with ${{ gains }}$. Steps are applied to the
        reference and the disturbances, with ${{ amplitudes }}$: $d_u$ at the plant input, $d_y$ at the
        output and $d_n$ (noise) at the sensor.

  # Examples 1 to 4 with the structure drawn: the action (P, PD, PI or PID: i integral, d
  # derivative) and a plant with or without a pole at s = 0 (u), so that the rejected disturbances
  # are none, d_y alone, or d_u and d_y, about a third each.
  - id: example-2-pi
    kind: disturbance
    title: {pt: Ação de controle e distúrbios, en: Control action and disturbances}
    params:
      i: {choice: [0, 0, 1]}
      d: {choice: [0, 1]}
      c: {value: 2 i + d}
      u: {choice: [0, 1]}
      k0: {int: [1, 6]}
      tau: {rational: ["1/2", 5], step: 1/2}
      kp: {int: [1, 12]}
      ki: {int: [1, 12]}
      kd: {rational: ["1/4", 3], step: 1/4}
      r0: {int: [1, 5]}
      u0: {choice: [-2, -1, 1, 2, 3]}
      y0: {choice: [-1, "1/2", 1, 2]}
      n0: {choice: ["1/10", "1/5", "1/2", "-1/10"]}
    setup:
      controller: {by: c, cases: [P, PD, PI, PID]}
      plant: "k0/(s^u (tau s + 1))"
      KP: kp
      KI: ki
      KD: kd
      r: r0
      du: u0
      dy: y0
      dn: n0
    filters:
      stable_nominal: true
    questions:
      y_ss: 2
      tf_du: 1
      rejected: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por um controlador {{ controller_name }},
        ${{ controller }}$, com ${{ gains }}$ e realimentação unitária. Aplicam-se degraus com
        ${{ amplitudes }}$ ($d_u$ na entrada da planta, $d_y$ na saída, $d_n$ no sensor).
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by a {{ controller_name }} controller,
        ${{ controller }}$, with ${{ gains }}$ in unity feedback. Steps are applied with
        ${{ amplitudes }}$ ($d_u$ at the plant input, $d_y$ at the output, $d_n$ at the sensor).

  - id: example-3-pd
    kind: disturbance
    title: {pt: Controlador PD e distúrbios, en: PD controller and disturbances}
    params:
      k0: {int: [1, 6]}
      tau: {rational: ["1/2", 5], step: 1/2}
      kp: {int: [1, 20]}
      kd: {rational: ["1/4", 3], step: 1/4}
      r0: {int: [1, 5]}
      u0: {choice: [-2, -1, 1, 2, 3]}
      y0: {choice: [-1, "1/2", 1, 2]}
      n0: {choice: ["1/10", "1/5", "1/2", "-1/10"]}
    setup:
      controller: PD
      plant: "k0/(tau s + 1)"
      KP: kp
      KD: kd
      r: r0
      du: u0
      dy: y0
      dn: n0
    filters:
      stable_nominal: true
    questions:
      y_ss: 2
      rejects_du: {points: 1, same_for_all: true}
      rejected: {points: 1, same_for_all: true}
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por um controlador {{ controller_name }},
        ${{ controller }}$, com ${{ gains }}$ e realimentação unitária. Aplicam-se degraus com
        ${{ amplitudes }}$ ($d_u$ na entrada da planta, $d_y$ na saída, $d_n$ no sensor).
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by a {{ controller_name }} controller,
        ${{ controller }}$, with ${{ gains }}$ in unity feedback. Steps are applied with
        ${{ amplitudes }}$ ($d_u$ at the plant input, $d_y$ at the output, $d_n$ at the sensor).

  - id: example-4-pid
    kind: disturbance
    title: {pt: Controlador PID e distúrbios, en: PID controller and disturbances}
    params:
      k0: {int: [1, 6]}
      tau: {rational: ["1/2", 5], step: 1/2}
      kp: {int: [1, 12]}
      ki: {int: [1, 12]}
      kd: {rational: ["1/4", 2], step: 1/4}
      r0: {int: [1, 5]}
      u0: {choice: [-2, -1, 1, 2, 3]}
      y0: {choice: [-1, "1/2", 1, 2]}
      n0: {choice: ["1/10", "1/5", "1/2", "-1/10"]}
    setup:
      controller: PID
      plant: "k0/(tau s + 1)"
      KP: kp
      KI: ki
      KD: kd
      r: r0
      du: u0
      dy: y0
      dn: n0
    filters:
      stable_nominal: true
    questions:
      characteristic: 1
      y_ss: 2
      rejects_dn: {points: 1, same_for_all: true}
      rejected: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por um controlador {{ controller_name }},
        ${{ controller }}$, com ${{ gains }}$ e realimentação unitária. Aplicam-se degraus com
        ${{ amplitudes }}$ ($d_u$ na entrada da planta, $d_y$ na saída, $d_n$ no sensor).
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by a {{ controller_name }} controller,
        ${{ controller }}$, with ${{ gains }}$ in unity feedback. Steps are applied with
        ${{ amplitudes }}$ ($d_u$ at the plant input, $d_y$ at the output, $d_n$ at the sensor).

  - id: p-symbolic-large-gain
    kind: disturbance
    title: {pt: Controlador P — caso geral e ganho grande, en: P controller — general case and large gain}
    setup:
      controller: P
      plant: "K_0/(T s + 1)"
    questions:
      y_ss: 2
      tf_du: 1
      large_gain: 1
      large_gain_approx: 1
    statement:
      pt: |
        Exemplo 1 das notas: $P(s) = {{ plant }}$ com ${{ controller }}$ e realimentação unitária,
        degraus de amplitudes $r$, $d_u$, $d_y$ e $d_n$. Responda em função de `K_0`, `T`, `K_P`, `r`,
        `d_u`, `d_y`, `d_n` (com $K_0 > 0$, $T > 0$, $K_P > 0$).
      en: |
        Example 1 of the notes: $P(s) = {{ plant }}$ with ${{ controller }}$ in unity feedback, steps
        of amplitudes $r$, $d_u$, $d_y$ and $d_n$. Answer in terms of `K_0`, `T`, `K_P`, `r`, `d_u`,
        `d_y`, `d_n` (with $K_0 > 0$, $T > 0$, $K_P > 0$).

  - id: pd-large-gain
    kind: disturbance
    title: {pt: PD com K_P grande, en: PD with a large K_P}
    params:
      k0: {int: [1, 8]}
      tau: {rational: ["1/2", 4], step: 1/2}
      kd: {rational: ["1/2", 2], step: 1/2}
    setup:
      controller: PD
      plant: "k0/(tau s + 1)"
      KD: kd
    questions:
      y_ss: 2
      large_gain: 1
      large_gain_approx: 1
      rejects_du: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por ${{ controller }}$ com $K_D = {{ KD }}$ e
        realimentação unitária, com degraus de amplitudes $r$, $d_u$, $d_y$ e $d_n$. Responda em função
        de `K_P`, `r`, `d_u`, `d_y` e `d_n` ($K_P > 0$).
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by ${{ controller }}$ with $K_D = {{ KD }}$ in
        unity feedback, with steps of amplitudes $r$, $d_u$, $d_y$ and $d_n$. Answer in terms of `K_P`,
        `r`, `d_u`, `d_y` and `d_n` ($K_P > 0$).

  - id: pi-symbolic-gains
    kind: disturbance
    title: {pt: Controlador PI — ganhos quaisquer, en: PI controller — any gains}
    params:
      k0: {int: [1, 8]}
      tau: {rational: ["1/2", 4], step: 1/2}
    setup:
      controller: PI
      plant: "k0/(tau s + 1)"
    questions:
      y_ss: 2
      tf_dy: 1
      tf_du: 1
      rejected: 1
    statement:
      pt: |
        Como no exemplo 2 das notas: $P(s) = {{ plant }}$ com o PI ${{ controller }}$ (ganhos
        $K_P > 0$, $K_I > 0$ quaisquer) e realimentação unitária, degraus de amplitudes $r$, $d_u$,
        $d_y$ e $d_n$. Responda em função de `K_P`, `K_I`, `r`, `d_u`, `d_y`, `d_n`.
      en: |
        As in example 2 of the notes: $P(s) = {{ plant }}$ with the PI ${{ controller }}$ (any gains
        $K_P > 0$, $K_I > 0$) in unity feedback, steps of amplitudes $r$, $d_u$, $d_y$ and $d_n$.
        Answer in terms of `K_P`, `K_I`, `r`, `d_u`, `d_y`, `d_n`.
