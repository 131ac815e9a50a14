# The "default set" of the test banks folder (EXGEN_BANKS=tests/data/banks).
set: toy-default
title: {pt: Padrão de teste, en: Test default}
exercises:
  - {bank: ../toy, exercise: linear}
  - {bank: ../toy, exercise: odd}
