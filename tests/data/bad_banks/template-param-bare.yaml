# expect: template-param-bare.yaml:15:20: exercises[0].statement.en: undefined template variable 'a' (expected one of: lang, p, params, root, word); parameters are written params.a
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
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$a = {{ a }}$"
