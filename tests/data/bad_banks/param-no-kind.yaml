# expect: param-no-kind.yaml:8:10: exercises[0].params.a: expected exactly one of int, rational, choice, value (got none)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {step: 2}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
