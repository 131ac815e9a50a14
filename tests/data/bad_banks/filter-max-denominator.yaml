# expect: filter-max-denominator.yaml:12:24: exercises[0].filters.max_denominator: expected a number >= 1, got 0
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
      max_denominator: 0
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
