# expect: misspelt-top-key.yaml:3:1: exercices: unknown key 'exercices' (expected one of: bank, description, exercises, languages, title); did you mean 'exercises'?
bank: bad
exercices:
  - id: ex1
