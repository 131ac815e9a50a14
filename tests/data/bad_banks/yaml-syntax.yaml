# expect: yaml-syntax.yaml:6:4: YAML syntax error: bad indentation: this line does not line up with the lines above (expected <block end>, but found '<block mapping start>')
bank: bad
exercises:
  - id: ex1
    kind: toy
   title: oops
