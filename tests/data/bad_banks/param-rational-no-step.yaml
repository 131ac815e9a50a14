# expect: param-rational-no-step.yaml:8:10: exercises[0].params.a: a rational range needs a step, e.g. step: 1/2
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {rational: ["1/2", 4]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
