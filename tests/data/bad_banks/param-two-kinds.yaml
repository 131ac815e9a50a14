# expect: param-two-kinds.yaml:8:10: exercises[0].params.a: expected exactly one of int, rational, choice, value (got int, choice)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9], choice: [1, 2]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
