# expect: question-unknown.yaml:12:7: exercises[0].questions.rot: kind toy has no question 'rot' (expected one of: poly, root, total); did you mean 'root'?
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
      rot: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
