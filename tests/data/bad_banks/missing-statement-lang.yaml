# expect: missing-statement-lang.yaml:14:7: exercises[0].statement: missing required key 'en'
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
