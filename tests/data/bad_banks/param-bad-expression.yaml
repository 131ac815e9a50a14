# expect: param-bad-expression.yaml:9:22: exercises[0].params.b.value: cannot parse expression: unexpected '*'
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
      b: {value: "a +* 2"}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
