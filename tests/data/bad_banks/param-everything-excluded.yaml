# expect: param-everything-excluded.yaml:8:10: exercises[0].params.a: no value left to draw (every value is excluded)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 3], exclude: [1, 2, 3]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
