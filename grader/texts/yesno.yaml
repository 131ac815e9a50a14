# Texts of the yesno answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: True or False
  pt: True ou False
yesno-unknown:
  en: answer yes or no.
  pt: responda sim ou não.
yesno-ambiguous:
  en: 'the answer is not a clear yes or no: answer either yes or no.'
  pt: 'a resposta não é um sim ou um não claro: responda sim ou não.'
