# expect: param-bad-name.yaml:9:7: exercises[0].params.2b: '2b' is not a parameter name (a letter, then letters, digits or '_')
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
      2b: {int: [1, 3]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
