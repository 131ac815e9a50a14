# Texts of the complex answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"-1 + 2j"'
  pt: '"-1 + 2j"'
conjugate:
  en: 'Not correct: that is the complex conjugate.'
  pt: 'Incorreto: esse é o conjugado complexo.'
