# expect: bad-exercise-id.yaml:4:9: exercises[0].id: expected an id (letters, digits, '_', '-', '.'; starting with a letter or digit), got 'my exercise'
bank: bad
exercises:
  - id: my exercise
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
      en: "$p(s) = {{ p }}$"
