# Texts of the polynomial answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"s^3 + 2s^2 + K"'
  pt: '"s^3 + 2s^2 + K"'
not-polynomial:
  en: 'Not correct: a polynomial in {var} was expected.'
  pt: 'Incorreto: era esperado um polinômio em {var}.'
wrong-degree:
  en: 'Not correct: the degree is wrong.'
  pt: 'Incorreto: o grau está errado.'
not-expanded:
  en: 'The polynomial is right, but write it in powers of {var}: expand the products.'
  pt: 'O polinômio está certo, mas escreva-o em potências de {var}: desenvolva os produtos.'
# how the answer is asked in a Moodle Cloze question
moodle-hint:
  en: '(each coefficient, from the highest power of {var} down, a decimal number with {digits} significant figures)'
  pt: '(cada coeficiente, da maior potência de {var} ao termo independente, um número decimal com {digits} algarismos significativos)'
moodle-hint-monic:
  en: '(normalized so that the coefficient of the highest power of {var} is 1; each coefficient a decimal number with {digits} significant figures)'
  pt: '(normalizado para que o coeficiente da maior potência de {var} seja 1; cada coeficiente um número decimal com {digits} algarismos significativos)'
