# expect: param-step-with-choice.yaml:8:27: exercises[0].params.a.step: 'step' goes with int or rational ranges, not with choice
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {choice: [1, 2], step: 1}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
