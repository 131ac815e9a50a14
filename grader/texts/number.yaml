# Texts of the number answer type: `example` (the comment of a notebook answer cell)
# (the feedback of its notes is shared: verdicts.yaml).
example:
  en: '"15/2" or 7.5'
  pt: '"15/2" ou 7.5'
