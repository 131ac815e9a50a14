# expect: param-misspelt-key.yaml:8:24: exercises[0].params.a.exlude: unknown key 'exlude' (expected one of: choice, exclude, int, rational, step, value); did you mean 'exclude'?
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9], exlude: [3]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
