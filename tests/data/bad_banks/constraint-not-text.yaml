# expect: constraint-not-text.yaml:10:9: exercises[0].constraints[0]: expected a relation in grader syntax, e.g. 'a != b', got a mapping
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    constraints:
      - {a: 1}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
