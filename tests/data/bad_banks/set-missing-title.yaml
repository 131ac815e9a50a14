# expect: set-missing-title.yaml:2:1: top level: missing required key 'title'
set: week
exercises:
  - {bank: ../banks/toy.yaml, exercise: linear}
