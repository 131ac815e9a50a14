# expect: set-missing-exercise.yaml:6:15: exercises[0].exercise: bank toy has no exercise 'linaer' (expected one of: linear, odd, small); did you mean 'linear'?
set: week
title: {pt: Semana, en: Week}
exercises:
  - bank: ../banks/toy.yaml
    exercise: linaer
