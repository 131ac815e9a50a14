# expect: param-reserved-name.yaml:9:7: exercises[0].params.s: 's' is a reserved name (a variable, constant or function of the grader's syntax)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
      s: {int: [1, 3]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
