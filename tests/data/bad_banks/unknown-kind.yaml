# expect: unknown-kind.yaml:5:11: exercises[0].kind: unknown kind 'toi' (expected one of: toy); did you mean 'toy'?
bank: bad
exercises:
  - id: ex1
    kind: toi
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
