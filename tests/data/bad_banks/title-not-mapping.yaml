# expect: title-not-mapping.yaml:6:12: exercises[0].title: expected a mapping language -> text, e.g. {pt: ..., en: ...}, got 'Title'
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: Title
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
