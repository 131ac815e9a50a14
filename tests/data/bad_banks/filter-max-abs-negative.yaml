# expect: filter-max-abs-negative.yaml:12:16: exercises[0].filters.max_abs: expected a positive number, got -5
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
    filters:
      max_abs: -5
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
