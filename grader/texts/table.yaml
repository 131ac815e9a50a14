# Texts of the table answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes. The table syntax is the same in both languages: rows
# separated by ";" or line breaks, entries by "," (or " | ", or tabs).
example:
  en: '"1, 3; 2, K" (rows separated by ; or line breaks, entries by , or |)'
  pt: '"1, 3; 2, K" (linhas separadas por ; ou quebras de linha, entradas por , ou |)'
wrong-rows:
  en: 'Not correct: wrong rows: {rows} (of {total}).'
  pt: 'Incorreto: linhas erradas: {rows} (de {total}).'
wrong-row-count:
  en: 'Not correct: the table has {count} rows; {total} were expected.'
  pt: 'Incorreto: a tabela tem {count} linhas; eram esperadas {total}.'
wrong-signs:
  en: 'Not correct: the signs of the first column are not right.'
  pt: 'Incorreto: os sinais da primeira coluna não estão certos.'
epsilon-not-here:
  en: 'Not correct: ε replaces a zero that starts a row whose other entries are not all zero; this table needs no ε (a whole row of zeros is replaced by the derivative of the auxiliary polynomial).'
  pt: 'Incorreto: ε substitui um zero no início de uma linha que não é toda nula; esta tabela não precisa de ε (uma linha inteira de zeros é substituída pela derivada do polinômio auxiliar).'
wrong-row-count-one:
  en: 'Not correct: the table has 1 row; {total} were expected.'
  pt: 'Incorreto: a tabela tem 1 linha; eram esperadas {total}.'
# how the answer is asked in a Moodle Cloze question
moodle-row:
  en: 'row {n}'
  pt: 'linha {n}'
moodle-hint:
  en: '(each entry as the algorithm gives it, no row multiplied by a constant; decimal numbers with {digits} significant figures)'
  pt: '(cada entrada como o algoritmo a dá, sem multiplicar nenhuma linha por uma constante; números decimais com {digits} algarismos significativos)'
