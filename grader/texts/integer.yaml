# Texts of the integer answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '2'
  pt: '2'
not-integer:
  en: 'Not correct: the answer is an integer.'
  pt: 'Incorreto: a resposta é um número inteiro.'
