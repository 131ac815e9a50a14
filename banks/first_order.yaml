# Step response of a first-order plant (course notes: the plant K_0/(Ts + 1) of the disturbance examples).
bank: first_order
title: {pt: Resposta de 1ª ordem, en: First-order response}
description:
  pt: Ganho DC, constante de tempo, tempo de acomodação (2 %) e valor final da resposta ao degrau de K/(τs + 1).
  en: DC gain, time constant, settling time (2 %) and final value of the step response of K/(τs + 1).
languages: [pt, en]

exercises:
  - id: notes-form
    kind: first_order
    title: {pt: Planta K_0/(Ts + 1), en: The plant K_0/(Ts + 1)}
    params:
      k: {int: [1, 10]}
      T: {rational: ["0.5", 5], step: 0.5}
      A: {int: [1, 5]}
    setup: {plant: "k/(T s + 1)", amplitude: A}
    questions: {gain: 1, time_constant: 1, settling_time: 1, final_value: 1}
    statement:
      pt: A planta $P(s) = {{ plant }}$ recebe em $t = 0$ um degrau de amplitude $A = {{ amplitude }}$.
      en: The plant $P(s) = {{ plant }}$ gets a step of amplitude $A = {{ amplitude }}$ at $t = 0$.

  - id: pole-form
    kind: first_order
    title: {pt: Planta b/(s + a), en: The plant b/(s + a)}
    params:
      b: {int: [1, 20]}
      a: {int: [1, 8]}
    setup: {plant: "b/(s + a)"}
    questions: {gain: 1, time_constant: 1, settling_time: 1, final_value: 1}
    statement:
      pt: Um degrau unitário é aplicado à planta $P(s) = {{ plant }}$.
      en: A unit step is applied to the plant $P(s) = {{ plant }}$.
