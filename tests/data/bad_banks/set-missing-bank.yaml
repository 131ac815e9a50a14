# expect: set-missing-bank.yaml:5:11: exercises[0].bank: no bank file '../banks/nope.yaml' (a path relative to this set's folder)
set: week
title: {pt: Semana, en: Week}
exercises:
  - bank: ../banks/nope.yaml
    exercise: linear
