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
