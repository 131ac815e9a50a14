# Texts of the list answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"-1, -2 + 3j, -2 - 3j"'
  pt: '"-1; -2 + 3j; -2 - 3j"'
extra-items:
  en: 'Not correct: every expected value is there, plus {count} more.'
  pt: 'Incorreto: todos os valores esperados estão lá, e mais {count}.'
extra-items-one:
  en: 'Not correct: every expected value is there, plus one more.'
  pt: 'Incorreto: todos os valores esperados estão lá, e mais um.'
missing-items:
  en: The values given are right, but {count} are missing.
  pt: Os valores dados estão certos, mas faltam {count}.
missing-items-one:
  en: The values given are right, but one is missing.
  pt: Os valores dados estão certos, mas falta um.
missing-conjugate:
  en: 'Not correct: a complex value appears without its conjugate.'
  pt: 'Incorreto: um valor complexo aparece sem o seu conjugado.'
wrong-items:
  en: 'Not correct: {right} of the {total} values are right.'
  pt: 'Incorreto: {right} dos {total} valores estão certos.'
wrong-items-one:
  en: 'Not correct: 1 of the {total} values is right.'
  pt: 'Incorreto: 1 dos {total} valores está certo.'
wrong-items-none:
  en: 'Not correct: none of the values is right.'
  pt: 'Incorreto: nenhum dos valores está certo.'
