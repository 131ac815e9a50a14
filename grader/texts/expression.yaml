# Texts of the expression answer type: `example` (the comment of a notebook answer cell)
# (the feedback of its notes is shared: verdicts.yaml).
example:
  en: '"2*zeta*wn - 1"'
  pt: '"2*zeta*wn - 1"'
