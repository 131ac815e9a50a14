# expect: unknown-language.yaml:3:17: languages[1]: expected one of: pt, en; got 'es'
bank: bad
languages: [pt, es]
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
      en: "$p(s) = {{ p }}$"
