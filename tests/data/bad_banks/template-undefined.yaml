# expect: template-undefined.yaml:15:23: exercises[0].statement.en: undefined template variable 'G' (expected one of: lang, p, params, root, word)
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
      en: "$G(s) = {{ G }}$"
