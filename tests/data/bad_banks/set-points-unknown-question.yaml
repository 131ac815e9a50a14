# expect: set-points-unknown-question.yaml:7:14: exercises[0].points.roots: exercise linear has no question 'roots' (expected one of: root, total)
set: week
title: {pt: Semana, en: Week}
exercises:
  - bank: ../banks/toy.yaml
    exercise: linear
    points: {roots: 2}
