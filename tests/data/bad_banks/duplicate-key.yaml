# expect: duplicate-key.yaml:6:5: exercises[0].kind: duplicate key 'kind' (first at line 5)
bank: bad
exercises:
  - id: ex1
    kind: toy
    kind: toy2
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
