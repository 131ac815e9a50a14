# expect: template-unknown-param.yaml:15:27: exercises[0].statement.en: unknown parameter 'params.b' in template (parameters: a)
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
      en: "$a = {{ params.b }}$"
