# expect: top-level-list.yaml:2:1: top level: expected a bank (a mapping with key 'bank') or a set recipe (a mapping with key 'set'), got a list
- bank: bad
- exercises: []
