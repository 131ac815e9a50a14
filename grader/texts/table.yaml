# Texts of the table answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"1, 3\n2, K" (one row per line)'
  pt: '"1; 3\n2; K" (uma linha por linha)'
wrong-rows:
  en: 'Not correct: wrong rows: {rows} (of {total}).'
  pt: 'Incorreto: linhas erradas: {rows} (de {total}).'
wrong-row-count:
  en: 'Not correct: the table has {count} rows; {total} were expected.'
  pt: 'Incorreto: a tabela tem {count} linhas; eram esperadas {total}.'
wrong-signs:
  en: 'Not correct: the signs of the first column are not right.'
  pt: 'Incorreto: os sinais da primeira coluna não estão certos.'
