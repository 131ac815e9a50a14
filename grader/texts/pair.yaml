# Texts of the pair answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"(13.75, 2.24)" or (13.75, 2.24)'
  pt: '"(13,75; 2,24)" ou (13.75, 2.24)'
not-a-pair:
  en: two numbers were expected, not {count}.
  pt: eram esperados dois números, não {count}.
swapped:
  en: 'Not correct: the two numbers are in the wrong order.'
  pt: 'Incorreto: os dois números estão na ordem errada.'
one-right:
  en: 'Not correct: the {which} number is right, the other is not.'
  pt: 'Incorreto: o {which} número está certo, o outro não.'
# the numbers named by one-right
first:
  en: first
  pt: primeiro
second:
  en: second
  pt: segundo
