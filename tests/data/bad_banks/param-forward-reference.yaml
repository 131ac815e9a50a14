# expect: param-forward-reference.yaml:8:20: exercises[0].params.a.int[1]: 'c' is declared below 'a'; a parameter may use only the parameters above it
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, c]}
      c: {int: [2, 5]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
