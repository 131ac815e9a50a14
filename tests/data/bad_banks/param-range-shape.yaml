# expect: param-range-shape.yaml:8:16: exercises[0].params.a.int: expected a range [low, high], got a list
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
