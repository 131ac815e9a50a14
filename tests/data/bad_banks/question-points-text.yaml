# expect: question-points-text.yaml:12:13: exercises[0].questions.root: expected points (a number) or a mapping {points: ..., prompt: ..., same_for_all: ...}, got 'many'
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
      root: many
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
