set: toy-week
title: {pt: Semana de teste, en: Test week}
languages: [pt, en]
seed: course-secret
exercises:
  - bank: ../toy.yaml
    exercise: linear
    points: {root: 3}
  - {bank: ../toy, exercise: odd}
  - {bank: ../toy.yaml, exercise: linear, id: linear-again}
