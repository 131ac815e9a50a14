# expect: param-int-fraction.yaml:8:17: exercises[0].params.a.int[0]: expected an integer low bound, got 3/2
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1.5, 9]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
