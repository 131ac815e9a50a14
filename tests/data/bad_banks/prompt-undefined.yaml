# expect: prompt-undefined.yaml:12:50: exercises[0].questions.root.prompt.pt: undefined template variable 'q' (expected one of: lang, p, params, root, word)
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
      root: {points: 1, prompt: {pt: "Raiz de {{ q }}?", en: "Root of {{ p }}?"}}
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
