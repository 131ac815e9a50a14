# expect: constraint-unknown-name.yaml:10:11: exercises[0].constraints[0]: unknown name 'x' in the constraint (allowed: a)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    constraints:
      - a*x < 12
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
