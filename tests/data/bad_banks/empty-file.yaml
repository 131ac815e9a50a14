# expect: empty-file.yaml:1:1: top level: expected a bank (a mapping with key 'bank') or a set recipe (a mapping with key 'set'), got nothing (an empty value)
# nothing here
