# PD design for second-order plants (course notes: "Ação de controle proporcional-derivativo (PD)").
bank: pd
title: {pt: Projeto de controlador PD, en: PD controller design}
description:
  pt: Ganhos K_P e K_D a partir de ζ e ωn ou das especificações; ζ e ωn a partir dos ganhos; zero de malha fechada.
  en: Gains K_P and K_D from ζ and ωn or from the specs; ζ and ωn from the gains; closed-loop zero.
languages: [pt, en]

exercises:
  # The notes' plant 1/(s^2 + s), with its gain b and its pole -a drawn (b/(s^2 + a s)).
  - id: notes-plant
    kind: pd
    title: {pt: "PD para b/(s² + a s), como nas notas", en: "PD for b/(s² + a s), as in the notes"}
    params:
      b: {int: [1, 4]}
      a: {int: [1, 3]}
      z: {rational: ["0.4", "0.9"], step: 0.05}
      w: {rational: [2, 12], step: 0.5}
    setup:
      plant: "b/(s^2 + a s)"
      given: zeta_wn
      zeta: z
      wn: w
    filters:
      positive_gains: true
      zeta_range: ["0.4", "0.9"]
      max_denominator: 3000
    questions:
      gains: 2
      zero: 1
      alpha: 1
      closed_loop: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por um controlador PD, ${{ controller }}$, com
        realimentação unitária. Deseja-se que os polos de malha fechada tenham coeficiente de
        amortecimento $\zeta = {{ zeta }}$ e frequência natural $\omega_n = {{ wn }}$ rad/s.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by a PD controller, ${{ controller }}$, in
        unity feedback. The closed-loop poles should have damping ratio $\zeta = {{ zeta }}$ and
        natural frequency $\omega_n = {{ wn }}$ rad/s.

  - id: general-plant
    kind: pd
    title: {pt: PD para uma planta de 2ª ordem, en: PD for a second-order plant}
    params:
      b: {int: [1, 5]}
      a1: {int: [0, 4]}
      a0: {int: [-2, 6]}
      z: {rational: ["0.3", "0.9"], step: 0.1}
      w: {int: [2, 10]}
    setup:
      plant: "b/(s^2 + a1 s + a0)"
      given: zeta_wn
      zeta: z
      wn: w
    filters:
      positive_gains: true
      max_denominator: 100
    questions:
      gains: 2
      poles: 1
      characteristic: 1
      zero: 1
      settling_time: 1
    statement:
      pt: |
        Para a planta $P(s) = {{ plant }}$ em realimentação unitária com ${{ controller }}$, projete o
        controlador para $\zeta = {{ zeta }}$ e $\omega_n = {{ wn }}$ rad/s.
      en: |
        For the plant $P(s) = {{ plant }}$ in unity feedback with ${{ controller }}$, design the
        controller for $\zeta = {{ zeta }}$ and $\omega_n = {{ wn }}$ rad/s.

  - id: from-gains
    kind: pd
    title: {pt: Desempenho a partir dos ganhos, en: Performance from the gains}
    params:
      a: {int: [1, 3]}
      kp: {int: [2, 40]}
      kd: {rational: [0.5, 8], step: 0.5}
    setup:
      plant: "1/(s^2 + a s)"
      given: gains
      KP: kp
      KD: kd
    filters:
      zeta_range: ["0.2", "0.95"]
    questions:
      wn: 1
      zeta: 1
      zero: 1
      peak_time: 1
      settling_time: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada, com realimentação unitária, pelo PD
        ${{ controller }}$ com $K_P = {{ KP }}$ e $K_D = {{ KD }}$.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled, in unity feedback, by the PD controller
        ${{ controller }}$ with $K_P = {{ KP }}$ and $K_D = {{ KD }}$.

  - id: specs-peak-time
    kind: pd
    title: {pt: PD a partir de sobressinal e tempo de pico, en: PD from overshoot and peak time}
    params:
      mp: {choice: [5, 10, 15, 20, 25, 30]}
      tp: {choice: ["1/2", 1, "3/2", 2, "5/2"]}
      a: {int: [1, 2]}
    setup:
      plant: "1/(s^2 + a s)"
      given: overshoot_peak_time
      overshoot: mp
      peak_time: tp
      rtol: 0.01
    filters:
      positive_gains: true
    questions:
      zeta: 1
      wn: 1
      gains: 2
    statement:
      pt: |
        Para a planta $P(s) = {{ plant }}$ com o controlador PD ${{ controller }}$ em realimentação
        unitária, deseja-se (pelas fórmulas do sistema de 2ª ordem padrão, sem o zero) sobressinal
        máximo de ${{ overshoot }}\,\%$ e tempo de pico $t_p = {{ peak_time }}$ s.
      en: |
        For the plant $P(s) = {{ plant }}$ with the PD controller ${{ controller }}$ in unity
        feedback, the specs (by the formulas of the standard second-order system, without the zero)
        are a maximum overshoot of ${{ overshoot }}\,\%$ and a peak time $t_p = {{ peak_time }}$ s.

  - id: specs-settling-time
    kind: pd
    title: {pt: PD a partir de sobressinal e tempo de acomodação, en: PD from overshoot and settling time}
    params:
      mp: {choice: [5, 10, 15, 20, 25]}
      ts: {choice: [1, 2, 3, 4, 5, 6]}
    setup:
      plant: "1/(s^2 + s)"
      given: overshoot_settling_time
      overshoot: mp
      settling_time: ts
    filters:
      positive_gains: true
    questions:
      zeta: 1
      wn: 1
      gains: 2
      peak_time: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por ${{ controller }}$ com realimentação unitária.
        Especificações (sistema de 2ª ordem padrão): sobressinal máximo de ${{ overshoot }}\,\%$ e tempo
        de acomodação $t_s = {{ settling_time }}$ s (critério de 2 %, $t_s = 4/(\zeta\omega_n)$).
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by ${{ controller }}$ in unity feedback. Specs
        (standard second-order system): maximum overshoot ${{ overshoot }}\,\%$ and settling time
        $t_s = {{ settling_time }}$ s (2 % criterion, $t_s = 4/(\zeta\omega_n)$).

  - id: symbolic-gains
    kind: pd
    title: {pt: Fórmulas do projeto PD, en: PD design formulas}
    params:
      a1: {int: [1, 4]}
      a0: {int: [0, 5]}
    setup:
      plant: "1/(s^2 + a1 s + a0)"
      given: symbolic
    questions:
      gains: 2
      zero: 1
      alpha: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada por ${{ controller }}$ com realimentação unitária.
        Deseja-se que o polinômio característico de malha fechada seja
        $s^2 + 2\zeta\omega_n s + \omega_n^2$, com $\zeta$ e $\omega_n$ quaisquer.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled by ${{ controller }}$ in unity feedback. The
        closed-loop characteristic polynomial should be $s^2 + 2\zeta\omega_n s + \omega_n^2$, for
        any $\zeta$ and $\omega_n$.
