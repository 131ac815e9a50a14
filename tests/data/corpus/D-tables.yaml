# Corpus D: Routh arrays typed as students type them: rows by lines or ;, entries by spaces,
# commas or |, row labels, trailing zeros, ε rows (case I), the derivative row (case II),
# scaled rows; right and wrong. Labelled by someone who has not read the grader.
category: tables
items:
  - id: D-tables-001
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: '1, 3, 5; 2, 4; 1, 5; -6; 5'
    accept: true
    why: 'as the sheet asks'
  - id: D-tables-002
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: "s^4: 1 3 5\ns^3: 2 4\ns^2: 1 5\ns^1: -6\ns^0: 5"
    accept: true
    why: 'row labels, entries by spaces'
  - id: D-tables-003
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: "s4 | 1 | 3 | 5\ns3 | 2 | 4\ns2 | 1 | 5\ns1 | -6\ns0 | 5"
    accept: true
    why: 'labels and | separators'
  - id: D-tables-004
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: "1 3 5\n2 4 0\n1 5 0\n-6 0 0\n5 0 0"
    accept: true
    why: 'trailing zeros written'
  - id: D-tables-005
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: '1, 3, 5; 2, 4; 1, 5; 6; 5'
    accept: false
    why: 'one wrong entry (sign of the s^1 row)'
  - id: D-tables-006
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: '1, 3, 5; 2, 4; 1, 5; 5'
    accept: false
    why: 'the s^1 row is missing'
  - id: D-tables-007
    lang: en
    medium: notebook
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: '[[1, 3, 5], [2, 4], [1, 5], [-6], [5]]'
    accept: true
    why: 'a Python list of lists'
  - id: D-tables-008
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: 's⁴: 1 3 5; s³: 2 4; s²: 1 5; s¹: −6; s⁰: 5'
    accept: true
    why: 'superscript labels, unicode minus'
  - id: D-tables-009
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: '1 | 3 | 5; 2 | 4; 1 | 5; -6; 5'
    accept: true
    why: '| separators'
  - id: D-tables-010
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: '1,3,5;2,4;1,5;-6;5'
    accept: true
    why: 'no spaces; in English the comma separates entries'
  - id: D-tables-011
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: '1,3,5;2,4;1,5;-6;5'
    accept: false
    why: 'in pt 1,5 and 2,4 read as decimals 1.5 and 2.4: two readings'
  - id: D-tables-012
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: '1 3 5; 1 2; 1 5; -3; 5'
    accept: true
    why: 'row s^3 divided by 2 (a positive constant) and the rest computed from it: a legitimate Routh table'
  - id: D-tables-013
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: "1 3 5\n2 4\n1 5\n-6\n5\n"
    accept: true
    why: 'trailing line break'
  - id: D-tables-014
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: '1; 2; 1; -6; 5'
    accept: false
    why: 'only the first column; the full table was asked'
  - id: D-tables-015
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic"}
    answer: '1, 3, 5; 2, 4; 1, 5; -6; 5; 0'
    accept: false
    why: 'an extra row'
  - id: D-tables-016
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "3", "5"], ["2", "4"], ["1", "5"], ["-6"], ["5"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 3s^2 + 4s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic"}
    answer: "s^4 | 1  3  5\ns^3 | 2  4\ns^2 | 1  5\ns^1 | -6\ns^0 | 5"
    accept: true
    why: 'label then | then entries by double spaces'
  - id: D-tables-017
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete the Routh table of s^3 + 3s^2 + 2s + 1 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.cubic-frac"}
    answer: '1 2; 3 1; 1.67; 1'
    accept: true
    why: '3 significant figures'
  - id: D-tables-018
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete the Routh table of s^3 + 3s^2 + 2s + 1 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.cubic-frac"}
    answer: '1 2; 3 1; 1.7; 1'
    accept: false
    why: '2 significant figures'
  - id: D-tables-019
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete a tabela de Routh de s^3 + 3s^2 + 2s + 1 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.cubic-frac"}
    answer: '1, 2; 3, 1; 5/3; 1'
    accept: true
    why: 'exact fraction'
  - id: D-tables-020
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete a tabela de Routh de s^3 + 3s^2 + 2s + 1 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.cubic-frac"}
    answer: '1 | 2; 3 | 1; 1,67; 1'
    accept: true
    why: 'pt decimal comma in a table with | separators'
  - id: D-tables-021
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete a tabela de Routh de s^3 + 3s^2 + 2s + 1 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.cubic-frac"}
    answer: '1 2; 3 1; 1,67; 1'
    accept: true
    why: 'the s^1 row of a cubic has one entry, so 1,67 can only be 1.67 in pt'
  - id: D-tables-022
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete the Routh table of s^3 + 3s^2 + 2s + 1 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.cubic-frac"}
    answer: "1 2\n3 1\n5/3 0\n1 0"
    accept: true
    why: 'trailing zeros'
  - id: D-tables-023
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete the Routh table of s^3 + 3s^2 + 2s + 1 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.cubic-frac"}
    answer: '1 2; 3 1; 0.6; 1'
    accept: false
    why: 'inverted fraction 3/5'
  - id: D-tables-024
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete a tabela de Routh de s^3 + 3s^2 + 2s + 1 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.cubic-frac"}
    answer: '1, 2; 3, 1; 2; 1'
    accept: false
    why: '5/3 rounded to 2 (an exact integer is compared exactly)'
  - id: D-tables-025
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete the Routh table of s^3 + 3s^2 + 2s + 1 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.cubic-frac"}
    answer: '1, 2; 3, 1; 1.667; 1'
    accept: true
    why: '4 significant figures'
  - id: D-tables-026
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "2"], ["3", "1"], ["5/3"], ["1"]], "points": 1, "title": "Complete a tabela de Routh de s^3 + 3s^2 + 2s + 1 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.cubic-frac"}
    answer: '1, 2; 3, 1; 1.6667; 1'
    accept: true
    why: 'decimal point on a pt sheet'
  - id: D-tables-027
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-II"}
    answer: "s^5: 1 24 -25\ns^4: 2 48 -50\ns^3: 0 0 0\ns^3: 8 96\ns^2: 24 -50\ns^1: 112.7 0\ns^0: -50"
    accept: true
    why: 'the notes'' layout: the row of zeros, then the derivative row with the same label; 112.7 has 4 figures'
  - id: D-tables-028
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 8 96; 24 -50; 338/3; -50'
    accept: true
    why: 'exact'
  - id: D-tables-029
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 8 96; 24 -50; 113; -50'
    accept: false
    why: 'an integer is compared exactly: 113 is not 338/3 (write 112.7 or 338/3)'
  - id: D-tables-030
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 8 96; 24 -50; 112,7; -50'
    accept: true
    why: 'the s^1 row has one entry here, so 112,7 can only be the pt decimal 112.7'
  - id: D-tables-031
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 0 0 0; 24 -50; 112.7; -50'
    accept: false
    why: 'the row of zeros is not replaced (and the next row cannot follow from it)'
  - id: D-tables-032
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 2 48 -50; 24 -50; 112.7; -50'
    accept: false
    why: 'the auxiliary polynomial itself instead of its derivative'
  - id: D-tables-033
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 1 12; 24 -50; 14.1; -50'
    accept: true
    why: 'derivative row divided by 8 and the rest computed from it: legitimate'
  - id: D-tables-034
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-II"}
    answer: "s5 | 1 | 24 | -25\ns4 | 2 | 48 | -50\ns3 | 8 | 96\ns2 | 24 | -50\ns1 | 112,7\ns0 | -50"
    accept: true
    why: '| separators with a pt decimal comma'
  - id: D-tables-035
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 8 96; 24 -50; 112.7; 50'
    accept: false
    why: 'sign of the last entry'
  - id: D-tables-036
    lang: en
    medium: notebook
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete the Routh table of s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-II"}
    answer: '[[1, 24, -25], [2, 48, -50], [8, 96], [24, -50], [112.66666666666667], [-50]]'
    accept: true
    why: 'Python list, float within tolerance'
  - id: D-tables-037
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-II"}
    answer: '1 24 -25; 2 48 -50; 8 96; 24 -50; -50'
    accept: false
    why: 'the s^1 row is missing'
  - id: D-tables-038
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: '1, -3; eps, 2; -3 - 2/eps; 2'
    accept: true
    why: 'as the sheet asks'
  - id: D-tables-039
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: "s^3: 1 -3\ns^2: ε 2\ns^1: -3-2/ε\ns^0: 2"
    accept: true
    why: 'labels, ε'
  - id: D-tables-040
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1, -3; 0, 2; -3 - 2/eps; 2'
    accept: false
    why: '0 kept in the first column instead of ε'
  - id: D-tables-041
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: '1, -3; ε, 2; (-3ε - 2)/ε; 2'
    accept: true
    why: 'same entry over a common denominator'
  - id: D-tables-042
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1 -3; ε 2; -2/ε; 2'
    accept: false
    why: 'the -3 of the s^1 entry was dropped: right sign, wrong entry'
  - id: D-tables-043
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1, -3; epsilon, 2; -3 - 2/epsilon; 2'
    accept: true
    why: 'epsilon spelt out'
  - id: D-tables-044
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1 | -3; ε | 2; -3 - 2/ε; 2'
    accept: true
    why: '| separators'
  - id: D-tables-045
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: "1 -3\nε 2\n-3 -2/ε\n2"
    accept: false
    why: 'two readings of the s^1 row: one entry -3 - 2/ε or two entries -3 and -2/ε'
  - id: D-tables-046
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1 -3; ε 2; -3ε - 2; 2'
    accept: true
    why: 'row s^1 multiplied by ε > 0: legitimate, same signs'
  - id: D-tables-047
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: '1, -3; e, 2; -3 - 2/e; 2'
    accept: false
    why: 'e is Euler''s number, not ε; the sheet asks for eps'
  - id: D-tables-048
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete a tabela de Routh de s^3 - 3s + 2 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.notes-I"}
    answer: '1, -3; eps, 2; -3 + 2/eps; 2'
    accept: false
    why: 'wrong sign in the s^1 entry'
  - id: D-tables-049
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]], "names": ["epsilon"], "points": 1, "title": "Complete the Routh table of s^3 - 3s + 2 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.notes-I"}
    answer: '1, -3; eps, 2; -3 - 2/eps'
    accept: false
    why: 'the s^0 row is missing'
  - id: D-tables-050
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '1; 1; 4; 2.5; 0.4; 6'
    accept: true
    why: 'the first column only, which the sheet allows'
  - id: D-tables-051
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui; a primeira coluna basta). (dê 3 algarismos significativos)", "id": "D-tables.signs-II"}
    answer: '1 5 6; 1 5 6; 4 10; 2,5 | 6; 0,4; 6'
    accept: true
    why: 'whole rows; the decimal commas read as decimals (and the signs are what is compared)'
  - id: D-tables-052
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '1 5 6; 1 5 6; 4 10; 2.5 6; 0.4; 6'
    accept: true
    why: 'whole rows'
  - id: D-tables-053
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui; a primeira coluna basta). (dê 3 algarismos significativos)", "id": "D-tables.signs-II"}
    answer: "s5: 1 5 6\ns4: 1 5 6\ns3: 0 0\ns3: 4 10\ns2: 2,5 6\ns1: 0,4\ns0: 6"
    accept: true
    why: 'notes'' layout with the zero row and its replacement; entries by spaces with pt decimal commas, each one a single decimal'
  - id: D-tables-054
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui; a primeira coluna basta). (dê 3 algarismos significativos)", "id": "D-tables.signs-II"}
    answer: '1; 1; 4; 2,5; 0,4; 6'
    accept: true
    why: 'first column with pt decimals: read as (2, 5) the first entry 2 has the same sign, so the verdict does not depend on the reading'
  - id: D-tables-055
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '1; 1; 4; 2.5; -0.4; 6'
    accept: false
    why: 'wrong sign in the first column'
  - id: D-tables-056
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '1; 1; 4; 2.5; 6'
    accept: false
    why: 'a row missing'
  - id: D-tables-057
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete a tabela de Routh de s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui; a primeira coluna basta). (dê 3 algarismos significativos)", "id": "D-tables.signs-II"}
    answer: '1; 1; 0; 2,5; 0,4; 6'
    accept: false
    why: 'the row of zeros left as 0 in the first column'
  - id: D-tables-058
    lang: en
    medium: notebook
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '[[1, 5, 6], [1, 5, 6], [4, 10], [2.5, 6], [0.4], [6]]'
    accept: true
    why: 'Python list'
  - id: D-tables-059
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "signs", "expected": [["1", "5", "6"], ["1", "5", "6"], ["4", "10"], ["5/2", "6"], ["2/5"], ["6"]], "points": 2, "title": "Complete the Routh table of s^5 + s^4 + 5s^3 + 5s^2 + 6s + 6 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it; the first column is enough). (give 3 significant figures)", "id": "D-tables.signs-II"}
    answer: '1; 1; ε; 2.5; 0.4; 6'
    accept: false
    why: 'ε used for a row of zeros (special case I method in case II)'
  - id: D-tables-060
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; (K-128)/2; 6K'
    accept: true
    why: 'as the sheet asks'
  - id: D-tables-061
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: "s^3: 1  K-64\ns^2: 12  6K\ns^1: (K-128)/2\ns^0: 6K"
    accept: true
    why: 'labels, entries by two spaces'
  - id: D-tables-062
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1 K-64; 12 6K; (12(K-64) - 6K)/12; 6K'
    accept: true
    why: 's^1 entry not simplified, equal'
  - id: D-tables-063
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1 K - 64; 12 6K; (K - 128)/2; 6K'
    accept: true
    why: 'spaces around the minus: a lone operator joins K and 64'
  - id: D-tables-064
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; K/2 - 64; 6K'
    accept: true
    why: 'equal form'
  - id: D-tables-065
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; (K-128)/12; 6K'
    accept: false
    why: 'wrong divisor'
  - id: D-tables-066
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; K - 128; 6K'
    accept: true
    why: 'row s^1 multiplied by 2: legitimate'
  - id: D-tables-067
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; (K-128)/2'
    accept: false
    why: 'the s^0 row is missing'
  - id: D-tables-068
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6*K; 0.5K - 64; 6K'
    accept: true
    why: '0.5 is exact'
  - id: D-tables-069
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1 | K − 64; 12 | 6K; (K − 128)/2; 6K'
    accept: true
    why: '| separators, unicode minus'
  - id: D-tables-070
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, k-64; 12, 6k; (k-128)/2; 6k'
    accept: true
    why: 'lower-case k'
  - id: D-tables-071
    lang: en
    medium: notebook
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '[[1, K-64], [12, 6*K], [(K-128)/2], [6*K]]'
    accept: true
    why: 'list of lists'
  - id: D-tables-072
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; (K-128)/2; 6K;'
    accept: true
    why: 'trailing semicolon'
  - id: D-tables-073
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 2, K; (K-128)/2; K'
    accept: true
    why: 'row s^2 divided by 6 and the rest computed from it: legitimate'
  - id: D-tables-074
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "Para 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, isto é s^3 + 12s^2 + (K - 64)s + 6K = 0: complete a tabela de Routh em função de K (uma linha por potência de s, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas). (dê 3 algarismos significativos)", "id": "D-tables.loop-K"}
    answer: '1, K+64; 12, 6K; (K+128)/2; 6K'
    accept: false
    why: 'sign of 64 copied wrong'
  - id: D-tables-075
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "K - 64"], ["12", "6*K"], ["(K - 128)/2"], ["6*K"]], "names": ["K"], "aliases": {"k": "K"}, "points": 1, "title": "For 1 + K(s + 6)/(s(s - 4)(s + 16)) = 0, i.e. s^3 + 12s^2 + (K - 64)s + 6K = 0: complete the Routh table as a function of K (one row per power of s, highest first; rows separated by semicolons or line breaks, entries by commas). (give 3 significant figures)", "id": "D-tables.loop-K"}
    answer: '1, K-64; 12, 6K; (K-128)/2; K'
    accept: false
    why: 's^0 entry wrong (K instead of 6K, rows above not scaled)'
  - id: D-tables-076
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete the Routh table of s^4 + s^3 + 4s^2 + 3s + 3 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-II"}
    answer: '1 4 3; 1 3; 1 3; 2; 3'
    accept: true
    why: 'row of zeros replaced by A''(s) = 2s'
  - id: D-tables-077
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + s^3 + 4s^2 + 3s + 3 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-II"}
    answer: "s4: 1 4 3\ns3: 1 3\ns2: 1 3\ns1: 0 0\ns1: 2 0\ns0: 3"
    accept: true
    why: 'notes'' layout with the zero row then its replacement'
  - id: D-tables-078
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete the Routh table of s^4 + s^3 + 4s^2 + 3s + 3 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-II"}
    answer: '1 4 3; 1 3; 1 3; 0; 3'
    accept: false
    why: 'the row of zeros not replaced'
  - id: D-tables-079
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + s^3 + 4s^2 + 3s + 3 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-II"}
    answer: '1 4 3; 1 3; 1 3; ε; 3'
    accept: false
    why: 'ε used for a row of zeros'
  - id: D-tables-080
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete the Routh table of s^4 + s^3 + 4s^2 + 3s + 3 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-II"}
    answer: '1, 4, 3; 1, 3; 1, 3; 2, 0; 3'
    accept: true
    why: 'trailing zero written'
  - id: D-tables-081
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete a tabela de Routh de s^4 + s^3 + 4s^2 + 3s + 3 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-II"}
    answer: '1; 1; 1; 2; 3'
    accept: false
    why: 'only the first column; the full table was asked'
  - id: D-tables-082
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "3"], ["1", "3"], ["1", "3"], ["2"], ["3"]], "points": 2, "title": "Complete the Routh table of s^4 + s^3 + 4s^2 + 3s + 3 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-II"}
    answer: '1 4 3; 1 3; 1 3; 2; 3; 0'
    accept: false
    why: 'an extra row'
  - id: D-tables-083
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-I"}
    answer: '1 4 5; 2 8; eps 5; 8 - 10/eps; 5'
    accept: true
    why: 'as the sheet asks'
  - id: D-tables-084
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-I"}
    answer: '1, 4, 5; 2, 8; 0, 5; 8 - 10/eps; 5'
    accept: false
    why: '0 instead of ε'
  - id: D-tables-085
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-I"}
    answer: "1 4 5\n2 8 0\nε 5 0\n8-10/ε 0\n5"
    accept: true
    why: 'trailing zeros'
  - id: D-tables-086
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-I"}
    answer: '1 4 5; 2 8; ε 5; -10/ε; 5'
    accept: false
    why: 'the 8 of the s^1 entry dropped'
  - id: D-tables-087
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-I"}
    answer: '1, 4, 5; 2, 8; ε, 5; (8ε - 10)/ε; 5'
    accept: true
    why: 'common denominator'
  - id: D-tables-088
    lang: pt
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-I"}
    answer: '1 4 5; 1 4; ε 5; 4 - 5/ε; 5'
    accept: true
    why: 'row s^3 divided by 2 and the rest computed from it: legitimate'
  - id: D-tables-089
    lang: en
    medium: paper
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-I"}
    answer: '1 4 5 ; 2 8 ; ε 5 ; 8 − 10/ε ; 5'
    accept: true
    why: 'spaces around ;, unicode minus'
  - id: D-tables-090
    lang: pt
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete a tabela de Routh de s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (uma linha por potência de s, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva ε como eps e, para uma linha de zeros, a linha que a substitui). (dê 3 algarismos significativos)", "id": "D-tables.quartic-I"}
    answer: '1 | 4 | 5; 2 | 8; eps | 5; 8 - 10/eps | ; 5'
    accept: true
    why: 'a trailing | on a row'
  - id: D-tables-091
    lang: en
    medium: moodle
    spec: {"type": "table", "compare": "rows", "expected": [["1", "4", "5"], ["2", "8"], ["epsilon", "5"], ["8 - 10/epsilon"], ["5"]], "names": ["epsilon"], "points": 2, "title": "Complete the Routh table of s^4 + 2s^3 + 4s^2 + 8s + 5 = 0 (one row per power of s, highest first, rows separated by semicolons or line breaks, entries by commas; write ε as eps and, for a row of zeros, the row that replaces it). (give 3 significant figures)", "id": "D-tables.quartic-I"}
    answer: '1 4 5; 2 8; eps 5; 8 - 10*eps; 5'
    accept: false
    why: 'ε multiplied instead of divided'
