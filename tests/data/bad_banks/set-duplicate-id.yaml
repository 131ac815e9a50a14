# expect: set-duplicate-id.yaml:6:41: exercises[1].exercise: exercise id 'linear' is already used at line 5; give this one an 'id:'
set: week
title: {pt: Semana, en: Week}
exercises:
  - {bank: ../banks/toy.yaml, exercise: linear}
  - {bank: ../banks/toy.yaml, exercise: linear}
