# expect: setup-block-unknown-name.yaml:12:15: exercises[0].setup.p: unknown name 'z' in the expression (allowed: a, s)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: |
        s +
        2*a + z
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
