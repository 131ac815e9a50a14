# The shipped weekly set: one exercise of each family of the course (EM707), so that
# `exgen generate` alone gives a complete, verified problem set.
set: weekly
title: {pt: "Lista semanal — Controle de Sistemas Mecânicos", en: "Weekly set — Control of Mechanical Systems"}
languages: [pt, en]
exercises:
  - bank: ../routh.yaml
    exercise: routh_loop
  - bank: ../routh.yaml
    exercise: routh_zero_row
  - bank: ../ess.yaml
    exercise: ess_sensor_ramp
  - bank: ../pd.yaml
    exercise: notes-plant
  - bank: ../actions.yaml
    exercise: pi-numeric
  - bank: ../disturbance.yaml
    exercise: example-2-pi
