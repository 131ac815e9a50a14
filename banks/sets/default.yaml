# The shipped weekly set: one exercise of each family of the course (EM707), so that
# `exgen generate` alone gives a complete, verified problem set.
set: weekly
title: {pt: "Lista semanal — Controle de Sistemas Mecânicos", en: "Weekly set — Control of Mechanical Systems"}
languages: [pt, en]
exercises:
  - bank: ../routh.yaml
    exercise: routh_loop
    points: {table: 2}  # the table in K is the work the range comes from
  - bank: ../routh.yaml
    exercise: routh_zero_row
    points: {table: 4}  # the work (ε or the auxiliary polynomial) weighs more than each verdict
  - bank: ../ess.yaml
    exercise: ess_sensor_ramp
    points: {prefilter: 2}
  - bank: ../pd.yaml
    exercise: notes-plant
  - bank: ../actions.yaml
    exercise: pi-numeric
    points: {closed_loop: 2}
  - bank: ../disturbance.yaml
    exercise: example-2-pi
