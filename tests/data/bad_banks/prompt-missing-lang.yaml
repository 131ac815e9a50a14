# expect: prompt-missing-lang.yaml:12:33: exercises[0].questions.root.prompt: missing required key 'en'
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
      root: {points: 1, prompt: {pt: "Raiz?"}}
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
