# expect: exercises-not-list.yaml:4:3: exercises: expected a list, got a mapping
bank: bad
exercises:
  id: ex1
