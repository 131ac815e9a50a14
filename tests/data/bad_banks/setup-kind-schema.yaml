# expect: setup-kind-schema.yaml:11:13: exercises[0].setup.mode: expected one of: plain, flaky, broken; got 'fast'
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
      mode: fast
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
