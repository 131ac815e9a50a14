# Effect of the control actions P, PI, PD and PID on a second-order plant (course notes:
# "Efeito das ações de controle no desempenho do sistema").
bank: actions
title: {pt: Efeito das ações de controle, en: Effect of the control actions}
description:
  pt: Ramo direto, malha fechada, ordem, tipo, zeros acrescentados e erro à rampa com P, PI, PD e PID.
  en: Forward path, closed loop, order, type, added zeros and ramp error with P, PI, PD and PID.
languages: [pt, en]

exercises:
  # The action drawn (P, PD, PI or PID: i integral, d derivative) on a second-order plant with or
  # without a pole at s = 0 (u); the type n = 1 - u + i is 0, 1 or 2 about a third each (type 2
  # is drawn more often: the filter rejects many of its loops) and the order 2 or 3 about half each.
  - id: pi-numeric
    kind: actions
    title: {pt: Ação de controle numa planta de 2ª ordem, en: A control action on a second-order plant}
    params:
      n: {choice: [0, 0, 1, 2, 2, 2]}
      u: {choice: [0, 1]}
      i: {choice: [0, 1]}
      d: {choice: [0, 1]}
      c: {value: 2 i + d}
      z: {rational: ["0.2", "0.9"], step: 0.1}
      w: {int: [1, 5]}
      kp: {int: [1, 20]}
      ki: {int: [1, 20]}
      kd: {int: [1, 10]}
    constraints:
      - n = 1 - u + i
    setup:
      controller: {by: c, cases: [P, PD, PI, PID]}
      plant: "1/(s^2 + 2 z w s + u w^2)"
      KP: kp
      KI: ki
      KD: kd
    filters:
      stable_nominal: true
      max_denominator: 100
    questions:
      forward: 1
      closed_loop: 1
      order: 1
      type: 1
      zeros: 1
      ess_ramp: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada com realimentação unitária por uma ação
        {{ controller_name }}, ${{ controller }}$, com ${{ gains }}$.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled in unity feedback by a
        {{ controller_name }} action, ${{ controller }}$, with ${{ gains }}$.

  - id: pid-numeric
    kind: actions
    title: {pt: Ação PID numa planta de 2ª ordem, en: PID action on a second-order plant}
    params:
      z: {rational: ["0.2", "0.9"], step: 0.1}
      w: {int: [1, 4]}
      kp: {int: [1, 20]}
      ki: {int: [1, 20]}
      kd: {int: [1, 10]}
    setup:
      controller: PID
      plant: "1/(s^2 + 2 z w s + w^2)"
      KP: kp
      KI: ki
      KD: kd
    filters:
      stable_nominal: true
    questions:
      closed_loop: 1
      order: {points: 1, same_for_all: true}
      type: {points: 1, same_for_all: true}
      zero_count: {points: 1, same_for_all: true}
      zeros: 1
      ess_ramp: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada com realimentação unitária por uma ação
        {{ controller_name }}, ${{ controller }}$, com ${{ gains }}$.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled in unity feedback by a
        {{ controller_name }} action, ${{ controller }}$, with ${{ gains }}$.

  - id: pd-numeric
    kind: actions
    title: {pt: Ação PD numa planta de 2ª ordem, en: PD action on a second-order plant}
    params:
      a: {int: [1, 5]}
      kp: {int: [1, 30]}
      kd: {rational: ["1/2", 6], step: 1/2}
    setup:
      controller: PD
      plant: "1/(s^2 + a s)"
      KP: kp
      KD: kd
    filters:
      stable_nominal: true
    questions:
      forward: 1
      closed_loop: 1
      order: {points: 1, same_for_all: true}
      type: {points: 1, same_for_all: true}
      zeros: 1
      ess_ramp: 1
    statement:
      pt: |
        A planta de 2ª ordem $P(s) = {{ plant }}$ é controlada com realimentação unitária por
        uma ação {{ controller_name }}, ${{ controller }}$, com ${{ gains }}$.
      en: |
        The second-order plant $P(s) = {{ plant }}$ is controlled in unity feedback by a
        {{ controller_name }} action, ${{ controller }}$, with ${{ gains }}$.

  - id: p-numeric
    kind: actions
    title: {pt: Ação proporcional, en: Proportional action}
    params:
      a: {int: [1, 6]}
      c: {int: [0, 6]}
      kp: {int: [1, 30]}
    setup:
      controller: P
      plant: "1/(s^2 + a s + c)"
      KP: kp
    filters:
      stable_nominal: true
    questions:
      closed_loop: 1
      order: {points: 1, same_for_all: true}
      type: 1
      ess_step: 1
      ess_ramp: 1
    statement:
      pt: |
        A planta $P(s) = {{ plant }}$ é controlada com realimentação unitária por uma ação
        {{ controller_name }}, ${{ controller }}$, com ${{ gains }}$.
      en: |
        The plant $P(s) = {{ plant }}$ is controlled in unity feedback by a
        {{ controller_name }} action, ${{ controller }}$, with ${{ gains }}$.

  - id: pi-symbolic
    kind: actions
    title: {pt: PI na planta das notas (simbólico), en: PI on the notes' plant (symbolic)}
    params:
      b: {int: [1, 5]}
    setup:
      controller: PI
      plant: "b/(s^2 + 2 zeta omega_n s + omega_n^2)"
    questions:
      forward: 1
      closed_loop: 1
      order: {points: 1, same_for_all: true}
      type: {points: 1, same_for_all: true}
      zeros: {points: 1, same_for_all: true}
      ess_ramp: 2
    statement:
      pt: |
        Considere a planta de 2ª ordem $P(s) = {{ plant }}$ com a ação {{ controller_name }}
        ${{ controller }}$ e realimentação unitária. Responda em função de $K_P$, $K_I$, $\zeta$ e
        $\omega_n$ (escreva `K_P`, `K_I`, `zeta`, `omega_n`).
      en: |
        Consider the second-order plant $P(s) = {{ plant }}$ with the {{ controller_name }} action
        ${{ controller }}$ in unity feedback. Answer in terms of $K_P$, $K_I$, $\zeta$ and
        $\omega_n$ (write `K_P`, `K_I`, `zeta`, `omega_n`).

  - id: pid-symbolic
    kind: actions
    title: {pt: PID na planta das notas (simbólico), en: PID on the notes' plant (symbolic)}
    params:
      b: {int: [1, 5]}
    setup:
      controller: PID
      plant: "b/(s^2 + 2 zeta omega_n s + omega_n^2)"
    questions:
      closed_loop: 2
      characteristic: 1
      order: {points: 1, same_for_all: true}
      type: {points: 1, same_for_all: true}
      zero_count: {points: 1, same_for_all: true}
      ess_ramp: 2
    statement:
      pt: |
        Considere a planta de 2ª ordem $P(s) = {{ plant }}$ com a ação {{ controller_name }}
        ${{ controller }}$ e realimentação unitária. Responda em função de $K_P$, $K_I$, $K_D$,
        $\zeta$ e $\omega_n$.
      en: |
        Consider the second-order plant $P(s) = {{ plant }}$ with the {{ controller_name }} action
        ${{ controller }}$ in unity feedback. Answer in terms of $K_P$, $K_I$, $K_D$, $\zeta$ and
        $\omega_n$.

  - id: pd-symbolic
    kind: actions
    title: {pt: PD numa planta de 2ª ordem (simbólico), en: PD on a second-order plant (symbolic)}
    params:
      b: {int: [1, 4]}
      a: {int: [1, 6]}
    setup:
      controller: PD
      plant: "b/(s^2 + a s)"
    questions:
      forward: 1
      closed_loop: 1
      order: {points: 1, same_for_all: true}
      type: {points: 1, same_for_all: true}
      ess_ramp: 2
    statement:
      pt: |
        A planta de 2ª ordem $P(s) = {{ plant }}$ é controlada pela ação
        {{ controller_name }} ${{ controller }}$ com realimentação unitária. Responda em função de
        $K_P$ e $K_D$.
      en: |
        The second-order plant $P(s) = {{ plant }}$ is controlled by the
        {{ controller_name }} action ${{ controller }}$ in unity feedback. Answer in terms of $K_P$
        and $K_D$.
