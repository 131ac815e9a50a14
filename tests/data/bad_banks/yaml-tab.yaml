# expect: yaml-tab.yaml:4:1: YAML syntax error: a tab character: indent with spaces
bank: bad
exercises:
	- id: ex1
