# expect: filter-unknown-question.yaml:12:18: exercises[0].filters.positive[0]: 'roots' is not a question of this exercise (expected one of: root)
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
      positive: [roots]
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
