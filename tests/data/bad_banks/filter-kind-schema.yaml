# expect: filter-kind-schema.yaml:12:17: exercises[0].filters.odd_root: expected true or false, got 'maybe'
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
      odd_root: maybe
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
