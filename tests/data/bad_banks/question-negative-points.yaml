# expect: question-negative-points.yaml:12:22: exercises[0].questions.root.points: expected a number >= 0, got -1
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
      root: {points: -1}
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
