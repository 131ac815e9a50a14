# Corpus A — Routh tables typed by students (labelled by the instructor, independently of the grader).
# Expected tables come from `exgen solve routh …`. A row may be multiplied by a positive constant
# (Routh allows it); a negative factor, a missing row or a wrong entry is rejected.
# Policy for decimal commas in tables: the table syntax separates entries with ",", so a decimal
# comma (a comma between two digits, no space) is only readable when the student separated the
# entries with " | " or tabs; otherwise the writing is ambiguous and must be rewritten. A comma
# followed by a space is always a separator.
category: tables
items:
  # ---------------------------------------------------------------- pt
  # Notes' example: 1 + K(s+1)/(s(s-1)(s+6)) = 0  ->  s^3 + 5s^2 + (K-6)s + K
  - id: tables-pt-001
    lang: pt
    medium: paper
    spec: &t_notes
      type: table
      expected: [["1", "K - 6"], ["5", "K"], ["(4*K - 30)/5"], ["K"]]
      names: [K]
      mistakes:
        - {expected: [["1", "K - 6"], ["5", "K"], ["K - 6"], ["K"]], note: "forgot-a3-term"}
    answer: "s^3: 1, K-6; s^2: 5, K; s^1: (4K-30)/5; s^0: K"
    accept: true
    why: "row labels s^n: are harmless"
  - id: tables-pt-002
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1, K-6; 5, K; (4K-30)/5; K"
    accept: true
    why: "the course syntax"
  - id: tables-pt-003
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: |-
      1, K-6
      5, K
      (4K-30)/5
      K
    accept: true
    why: "rows on new lines"
  - id: tables-pt-004
    lang: pt
    medium: notebook
    spec: *t_notes
    answer: "1, K-6; 5, K; 4*K-30; K"
    accept: true
    why: "s^1 row multiplied by 5 (a positive constant)"
  - id: tables-pt-005
    lang: pt
    medium: paper
    spec: *t_notes
    answer: "1, K-6; 5, K; (4K-30)/5, 0; K, 0"
    accept: true
    why: "trailing zeros"
  - id: tables-pt-006
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1, K-6; 5, K; K-6; K"
    accept: false
    why: "s^1 entry wrong: (5(K-6) - K)/5, the a3 term was forgotten"
  - id: tables-pt-007
    lang: pt
    medium: paper
    spec: *t_notes
    answer: "1, K-6; 5, K; (30-4K)/5; K"
    accept: false
    why: "sign of the s^1 entry inverted"
  - id: tables-pt-008
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1, K-6; 5, K; (4K-30)/5"
    accept: false
    why: "s^0 row missing"
  - id: tables-pt-009
    lang: pt
    medium: notebook
    spec: *t_notes
    answer: "[[1, K-6], [5, K], [(4*K-30)/5], [K]]"
    accept: true
    why: "Python list of rows: rows and entries are unmistakable"
  - id: tables-pt-010
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1 | K-6 ; 5 | K ; (4K-30)/5 ; K"
    accept: true
    why: "entries separated by |"
  - id: tables-pt-011
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1\tK-6\n5\tK\n(4K-30)/5\nK"
    accept: true
    why: "pasted from a spreadsheet: tabs between entries, new lines between rows"
  - id: tables-pt-012
    lang: pt
    medium: paper
    spec: *t_notes
    answer: "1, K-6; -5, -K; (4K-30)/5; K"
    accept: false
    why: "s^2 row multiplied by a negative constant: changes the sign count"
  - id: tables-pt-013
    lang: pt
    medium: paper
    spec: *t_notes
    answer: "1, K−6; 1, K/5; (4K−30)/5; K"
    accept: true
    why: "s^2 row divided by 5 (positive); Unicode minus"
  - id: tables-pt-014
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1, K-6; 5, K; 0,8K-6; K"
    accept: false
    why: "ambiguous: must be asked to rewrite (0,8K-6 is 0.8K-6 or the two entries 0 and 8K-6)"
  - id: tables-pt-015
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: "1 | K-6; 5 | K; 0,8K - 6; K"
    accept: true
    why: "entries separated by |, so 0,8K - 6 is the decimal 0.8K - 6 = (4K-30)/5"
  # Special case I of the notes: s^3 - 3s + 2
  - id: tables-pt-016
    lang: pt
    medium: paper
    spec: &t_eps3
      type: table
      expected: [["1", "-3"], ["epsilon", "2"], ["(-3*epsilon - 2)/epsilon"], ["2"]]
      names: [epsilon]
    answer: "s³: 1, -3; s²: ε, 2; s¹: -3 - 2/ε; s⁰: 2"
    accept: true
    why: "ε and superscript labels from paper"
  - id: tables-pt-017
    lang: pt
    medium: moodle
    spec: *t_eps3
    answer: "1, -3; eps, 2; (-3eps - 2)/eps; 2"
    accept: true
    why: "eps as the prompt asks"
  - id: tables-pt-018
    lang: pt
    medium: moodle
    spec: *t_eps3
    answer: "1, -3; 0, 2; -3 - 2/0; 2"
    accept: false
    why: "the zero was kept instead of ε: division by zero"
  - id: tables-pt-019
    lang: pt
    medium: paper
    spec: *t_eps3
    answer: "1, -3; ε, 2; -2/ε; 2"
    accept: false
    why: "s^1 entry is -3 - 2/ε; only its dominant term was written"
  - id: tables-pt-020
    lang: pt
    medium: paper
    spec: *t_eps3
    answer: "1, -3; ε, 2; -3ε - 2; 2"
    accept: true
    why: "tricky: s^1 row multiplied by ε, which is a positive constant"
  # s^4 + 2s^3 + 3s^2 + 6s + 4 (zero in the first column at s^2)
  - id: tables-pt-021
    lang: pt
    medium: moodle
    spec: &t_eps4
      type: table
      expected: [["1", "3", "4"], ["2", "6"], ["epsilon", "4"], ["(6*epsilon - 8)/epsilon"], ["4"]]
      names: [epsilon]
    answer: "1, 3, 4; 2, 6; eps, 4; (6eps-8)/eps; 4"
    accept: true
  - id: tables-pt-022
    lang: pt
    medium: paper
    spec: *t_eps4
    answer: "1, 3, 4; 2, 6, 0; ε, 4; 6 - 8/ε; 4"
    accept: true
    why: "trailing zero; entry simplified but equal"
  - id: tables-pt-023
    lang: pt
    medium: moodle
    spec: *t_eps4
    answer: "1, 3, 4; 2, 6; eps, 4; 4"
    accept: false
    why: "s^1 row missing"
  # Special case II: s^3 + 2s^2 + s + 2 (row of zeros at s^1, aux 2s^2 + 2, derivative 4s)
  - id: tables-pt-024
    lang: pt
    medium: paper
    spec: &t_zr3
      type: table
      expected: [["1", "1"], ["2", "2"], ["4"], ["2"]]
      names: [epsilon]
      mistakes:
        - {expected: [["1", "1"], ["2", "2"], ["epsilon"], ["2"]], note: "zero-row-as-epsilon"}
    answer: "s^3: 1, 1; s^2: 2, 2; s^1: 4; s^0: 2"
    accept: true
    why: "row of zeros replaced by the derivative of 2s^2 + 2"
  - id: tables-pt-025
    lang: pt
    medium: moodle
    spec: *t_zr3
    answer: "1, 1; 2, 2; ε; 2"
    accept: false
    why: "row of zeros treated as case I (ε); the prompt asks for the row that replaces it"
  - id: tables-pt-026
    lang: pt
    medium: moodle
    spec: *t_zr3
    answer: "1, 1; 1, 1; 2; 1"
    accept: true
    why: "s^2 row divided by 2 and the rest computed from it: every row a positive multiple"
  - id: tables-pt-027
    lang: pt
    medium: paper
    spec: *t_zr3
    answer: "1, 1; 2, 2; 0; 2"
    accept: false
    why: "row of zeros left in, not replaced"
  - id: tables-pt-028
    lang: pt
    medium: paper
    spec: *t_zr3
    answer: |-
      s^3: 1  1
      s^2: 2  2
      s^1: 0
      s^1: 4
      s^0: 2
    accept: true
    why: "tricky: the notes' own layout (zero row, then its replacement, both labelled s^1)"
  # s^4 + 2s^3 + 5s^2 + 3s + 4 (regular, stable)
  - id: tables-pt-029
    lang: pt
    medium: moodle
    spec: &t_num
      type: table
      expected: [["1", "5", "4"], ["2", "3"], ["7/2", "4"], ["5/7"], ["4"]]
      names: []
    answer: "1, 5, 4; 2, 3; 7/2, 4; 5/7; 4"
    accept: true
  - id: tables-pt-030
    lang: pt
    medium: paper
    spec: *t_num
    answer: "1 5 4; 2 3; 3,5 4; 0,714; 4"
    accept: false
    why: "ambiguous: must be asked to rewrite (3,5 4 is 3.5 and 4, or 3 and 5 4)"
  - id: tables-pt-031
    lang: pt
    medium: paper
    spec: *t_num
    answer: |-
      1 | 5 | 4
      2 | 3
      3,5 | 4
      0,714
      4
    accept: true
    why: "| separators make the decimal commas readable; 0,714 is 5/7 to 3 s.f."
  - id: tables-pt-032
    lang: pt
    medium: moodle
    spec: *t_num
    answer: "1 | 5 | 4; 2 | 3; 3,5 | 4; 0,71; 4"
    accept: false
    why: "0,71 has only 2 significant figures"
  - id: tables-pt-033
    lang: pt
    medium: moodle
    spec: *t_num
    answer: "1,5,4;2,3;7/2,4;5/7"
    accept: false
    why: "s^0 row missing (and, without spaces, 1,5,4 is ambiguous in Portuguese)"
  # s^4 + 3s^3 + 2s^2 - s + 6 (regular, two sign changes)
  - id: tables-pt-034
    lang: pt
    medium: moodle
    spec: &t_num_u
      type: table
      expected: [["1", "2", "6"], ["3", "-1"], ["7/3", "6"], ["-61/7"], ["6"]]
      names: []
    answer: "1, 2, 6; 3, -1; 7/3, 6; -61/7; 6"
    accept: true
  - id: tables-pt-035
    lang: pt
    medium: moodle
    spec: *t_num_u
    answer: "1, 2, 6; 3, -1; 7/3, 6; 61/7; 6"
    accept: false
    why: "sign of the s^1 entry"
  - id: tables-pt-036
    lang: pt
    medium: paper
    spec: *t_num_u
    answer: "1, 2, 6; 3, -1; 7, 18; -61; 18"
    accept: true
    why: "s^2 row multiplied by 3 and s^1 row by 7 (positive); s^0 computed from them"
  # Notes' case II: s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50
  - id: tables-pt-037
    lang: pt
    medium: paper
    spec: &t_s5
      type: table
      expected: [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]]
      names: [epsilon]
    answer: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 338/3; -50"
    accept: true
  - id: tables-pt-038
    lang: pt
    medium: paper
    spec: *t_s5
    answer: "1, 24, -25; 2, 48, -50; 1, 12; 24, -50; 169/12; -50"
    accept: true
    why: "row 8s^3 + 96s divided by 8; the next rows follow from it (positive multiples)"
  - id: tables-pt-039
    lang: pt
    medium: moodle
    spec: *t_s5
    answer: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112,7; -50"
    accept: false
    why: "ambiguous: must be asked to rewrite (112,7 is 112.7 or the entries 112 and 7)"
  # Union range: s^3 + 2s^2 + ((K-1)(K-3) + K)s + 2K
  - id: tables-pt-040
    lang: pt
    medium: moodle
    spec: &t_union
      type: table
      expected: [["1", "K^2 - 3*K + 3"], ["2", "2*K"], ["(K - 1)*(K - 3)"], ["2*K"]]
      names: [K]
    answer: "1, K^2-3K+3; 2, 2K; (K-1)(K-3); 2K"
    accept: true
    why: "factored entry, implicit multiplication"
  - id: tables-pt-041
    lang: pt
    medium: paper
    spec: *t_union
    answer: "1, K²-3K+3; 2, 2K; K²-4K+3; 2K"
    accept: true
    why: "expanded entry, superscript squares"
  - id: tables-pt-042
    lang: pt
    medium: moodle
    spec: *t_union
    answer: "1, K^2-3K+3; 2, 2K; K^2-3K+3; 2K"
    accept: false
    why: "s^1 entry: the 2K/2 term was not subtracted"
  # Three stable poles: 1/((s+1)(s+2)(s+3)), K of any sign
  - id: tables-pt-043
    lang: pt
    medium: paper
    spec: &t_three
      type: table
      expected: [["1", "11"], ["6", "K + 6"], ["(60 - K)/6"], ["K + 6"]]
      names: [K]
    answer: "1, 11; 6, K+6; (60-K)/6; K+6"
    accept: true
  - id: tables-pt-044
    lang: pt
    medium: moodle
    spec: *t_three
    answer: "1, 11; 6, K+6; (66-K)/6; K+6"
    accept: false
    why: "s^1 entry is (6·11 - (K+6))/6 = (60-K)/6"

  - id: tables-pt-045
    lang: pt
    medium: moodle
    spec: *t_notes
    answer: '1, 5; K-6, K; (4K-30)/5; K'
    accept: false
    why: "written by columns: the rows are 1, K-6 and 5, K"
  - id: tables-pt-046
    lang: pt
    medium: paper
    spec: *t_notes
    answer: '5, K; 1, K-6; (4K-30)/5; K'
    accept: false
    why: "s^3 and s^2 rows swapped"
  - id: tables-pt-047
    lang: pt
    medium: moodle
    spec: *t_eps3
    answer: '1, -3; ε, 2; (3ε+2)/ε; 2'
    accept: false
    why: "sign of the s^1 entry"
  - id: tables-pt-048
    lang: pt
    medium: moodle
    spec: *t_zr3
    answer: '1, 1; 2, 2; 4, 2; 2'
    accept: false
    why: "the replacing row is 4s (derivative of 2s^2 + 2): a single entry 4"
  - id: tables-pt-049
    lang: pt
    medium: moodle
    spec: *t_num
    answer: '1, 5, 4; 2, 3; 7/2, 4; 5/7, 4; 4'
    accept: false
    why: "a non-zero second entry in the s^1 row"
  - id: tables-pt-050
    lang: pt
    medium: paper
    spec: *t_s5
    answer: '1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 338/3; 50'
    accept: false
    why: "sign of the s^0 entry"

  - id: tables-pt-051
    lang: pt
    medium: moodle
    spec: *t_zr3
    answer: "1,1;2,2;4;2"
    accept: false
    why: "ambiguous: must be asked to rewrite (1,1 is the decimal 1.1 or the entries 1 and 1)"

  # ---------------------------------------------------------------- en
  # s^3 + 8s^2 + (K-20)s + 4K  (G = (s+4)/(s(s-2)(s+10)))
  - id: tables-en-001
    lang: en
    medium: moodle
    spec: &t_40
      type: table
      expected: [["1", "K - 20"], ["8", "4*K"], ["(K - 40)/2"], ["4*K"]]
      names: [K]
    answer: "1, K-20; 8, 4*K; (K-40)/2; 4*K"
    accept: true
    why: "rows separated by ;"
  - id: tables-en-002
    lang: en
    medium: paper
    spec: *t_40
    answer: "s^3: 1, K-20; s^2: 8, 4K; s^1: (K-40)/2; s^0: 4K"
    accept: true
    why: "row labels; implicit multiplication 4K"
  - id: tables-en-003
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1, K - 20; 2, K; (K - 40)/2; 4K"
    accept: true
    why: "s^2 row divided by 4 (positive)"
  - id: tables-en-004
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1; 8; (K-40)/2; 4K"
    accept: false
    why: "first column only; the second column is missing"
  - id: tables-en-005
    lang: en
    medium: notebook
    spec: *t_40
    answer: |-
      1, K - 20
      8, 4*K
      (8*(K - 20) - 4*K)/8
      4*K
    accept: true
    why: "unsimplified but equal s^1 entry"
  - id: tables-en-006
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1, K-20; 8, 4K; (K-20)/2; 4K"
    accept: false
    why: "wrong s^1 entry"
  - id: tables-en-007
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1, K-20; 8, 4K; K-40; 4K"
    accept: true
    why: "s^1 row multiplied by 2"
  - id: tables-en-008
    lang: en
    medium: paper
    spec: *t_40
    answer: "1, K-20; 8, 4K; (K-40)/2; 4K; 0"
    accept: false
    why: "an extra row: the table of a cubic has four rows"
  - id: tables-en-009
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1 K-20; 8 4K; (K-40)/2; 4K"
    accept: true
    why: "entries separated by spaces"
  - id: tables-en-010
    lang: en
    medium: moodle
    spec: *t_40
    answer: "1, K-20; 8, 4K; (40-K)/2; 4K"
    accept: false
    why: "s^1 row multiplied by -1"
  # s^3 + 10s^2 + (K-11)s + 2K (G = (s+2)/(s(s-1)(s+11)))
  - id: tables-en-011
    lang: en
    medium: moodle
    spec: &t_55
      type: table
      expected: [["1", "K - 11"], ["10", "2*K"], ["(4*K - 55)/5"], ["2*K"]]
      names: [K]
    answer: "1, K-11; 10, 2K; (4K-55)/5; 2K"
    accept: true
  - id: tables-en-012
    lang: en
    medium: moodle
    spec: *t_55
    answer: "1, K-11; 10, 2K; 0,8K-11; 2K"
    accept: false
    why: "decimal comma in English: in a table the comma separates entries (0 and 8K-11)"
  - id: tables-en-013
    lang: en
    medium: notebook
    spec: *t_55
    answer: "1, K-11; 10, 2*K; 0.8*K - 11; 2*K"
    accept: true
    why: "0.8K - 11 equals (4K-55)/5 exactly"
  - id: tables-en-014
    lang: en
    medium: moodle
    spec: *t_55
    answer: "1, k-11; 10, 2k; (4k-55)/5; 2k"
    accept: true
    why: "lower-case k for K"
  - id: tables-en-015
    lang: en
    medium: notebook
    spec: *t_55
    answer: "[[1, K-11], [10, 2*K], [(4*K-55)/5, 0], [2*K, 0]]"
    accept: true
    why: "Python list with trailing zeros"
  - id: tables-en-016
    lang: en
    medium: moodle
    spec: *t_55
    answer: "1, K-11; 10, 2K; (4K-55)/5; K"
    accept: false
    why: "s^0 entry is 2K"
  # s^3 - 3s + 2 (case I)
  - id: tables-en-017
    lang: en
    medium: moodle
    spec: *t_eps3
    answer: "1, -3; eps, 2; -3 - 2/eps; 2"
    accept: true
  - id: tables-en-018
    lang: en
    medium: notebook
    spec: *t_eps3
    answer: "1, -3; epsilon, 2; (-3*epsilon - 2)/epsilon; 2"
    accept: true
  - id: tables-en-019
    lang: en
    medium: moodle
    spec: *t_eps3
    answer: "1, -3; 0, 2; 2"
    accept: false
    why: "zero kept and the s^1 row dropped"
  - id: tables-en-020
    lang: en
    medium: paper
    spec: *t_eps3
    answer: "1, -3; e, 2; -3 - 2/e; 2"
    accept: false
    why: "ambiguous: e is Euler's number or a hand-written ε; must be asked to rewrite"
  - id: tables-en-021
    lang: en
    medium: paper
    spec: *t_eps3
    answer: "s3 | 1 | -3\ns2 | ε | 2\ns1 | -3-2/ε\ns0 | 2"
    accept: true
    why: "labels without ^, | separators, new lines"
  # s^4 + 2s^3 + 3s^2 + 6s + 4
  - id: tables-en-022
    lang: en
    medium: moodle
    spec: *t_eps4
    answer: "1, 3, 4; 2, 6; ε, 4; 6 - 8/ε; 4"
    accept: true
  - id: tables-en-023
    lang: en
    medium: moodle
    spec: *t_eps4
    answer: "1, 3, 4; 2, 6; eps, 4; (6*eps+8)/eps; 4"
    accept: false
    why: "sign error in the s^1 entry"
  - id: tables-en-024
    lang: en
    medium: paper
    spec: *t_eps4
    answer: "1, 3, 4; 1, 3; ε, 4; 3 - 4/ε; 4"
    accept: true
    why: "s^3 row halved and the s^1 row recomputed from it (half of 6 - 8/ε): positive multiples"
  # s^3 + 2s^2 + s + 2 (case II)
  - id: tables-en-025
    lang: en
    medium: moodle
    spec: *t_zr3
    answer: "1, 1; 2, 2; 4; 2"
    accept: true
    why: "row of zeros replaced by the derivative of the auxiliary polynomial"
  - id: tables-en-026
    lang: en
    medium: moodle
    spec: *t_zr3
    answer: "1, 1; 2, 2; eps; 2"
    accept: false
    why: "row of zeros treated as case I; the prompt asks for the replacing row"
  - id: tables-en-027
    lang: en
    medium: moodle
    spec: *t_zr3
    answer: "1, 1; 2, 2; 4s; 2"
    accept: false
    why: "the entry is the coefficient 4, not the term 4s"
  # s^3 + 2s^2 - s - 2 = (s+2)(s+1)(s-1), notes' case II
  - id: tables-en-028
    lang: en
    medium: paper
    spec: &t_zr_unst
      type: table
      expected: [["1", "-1"], ["2", "-2"], ["4"], ["-2"]]
      names: [epsilon]
    answer: "s^3: 1, -1; s^2: 2, -2; s^1: 4, 0; s^0: -2"
    accept: true
    why: "the notes' table (trailing zero)"
  - id: tables-en-029
    lang: en
    medium: moodle
    spec: *t_zr_unst
    answer: "1, -1; 2, -2; 4; 2"
    accept: false
    why: "s^0 entry is -2"
  # s^4 + 2s^3 + 5s^2 + 3s + 4
  - id: tables-en-030
    lang: en
    medium: moodle
    spec: *t_num
    answer: "1, 5, 4; 2, 3; 3.5, 4; 0.714; 4"
    accept: true
    why: "3.5 is exact; 0.714 is 5/7 to 3 s.f."
  - id: tables-en-031
    lang: en
    medium: moodle
    spec: *t_num
    answer: "1, 5, 4; 2, 3; 3,5, 4; 5/7; 4"
    accept: false
    why: "decimal comma in English: the s^2 row reads as three entries 3, 5, 4"
  - id: tables-en-032
    lang: en
    medium: notebook
    spec: *t_num
    answer: "1, 5, 4; 2, 3; 7/2, 4; 0.7143; 4"
    accept: true
    why: "4 s.f. decimal within half a unit of its last digit"
  - id: tables-en-033
    lang: en
    medium: moodle
    spec: *t_num
    answer: "1, 5, 4; 2, 3; 7, 8; 10; 8"
    accept: true
    why: "s^2 row doubled, s^1 row multiplied by 14, s^0 row doubled: every row a positive multiple"
  # s^4 + 3s^3 + 2s^2 - s + 6
  - id: tables-en-034
    lang: en
    medium: moodle
    spec: *t_num_u
    answer: "1, 2, 6; 3, -1; 2.33, 6; -8.71; 6"
    accept: true
    why: "3 s.f. decimals for 7/3 and -61/7"
  - id: tables-en-035
    lang: en
    medium: moodle
    spec: *t_num_u
    answer: "1, 2, 6; 3, -1; 2.3, 6; -8.7; 6"
    accept: false
    why: "2 s.f. only"
  # s^5 example of the notes
  - id: tables-en-036
    lang: en
    medium: paper
    spec: *t_s5
    answer: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112.7, 0; -50"
    accept: true
    why: "the notes' 112.7 for 338/3 (4 s.f., within half a unit); trailing zero"
  - id: tables-en-037
    lang: en
    medium: moodle
    spec: *t_s5
    answer: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 113; -50"
    accept: false
    why: "113 is an integer, compared exactly with 338/3 (not a rounded decimal)"
  - id: tables-en-038
    lang: en
    medium: moodle
    spec: *t_s5
    answer: "1, 24, -25; 2, 48, -50; 0, 0, 0; 24, -50; 338/3; -50"
    accept: false
    why: "row of zeros not replaced by 8s^3 + 96s"
  # union
  - id: tables-en-039
    lang: en
    medium: notebook
    spec: *t_union
    answer: "1, K**2 - 3*K + 3; 2, 2*K; (K - 1)*(K - 3); 2*K"
    accept: true
  - id: tables-en-040
    lang: en
    medium: moodle
    spec: *t_three
    answer: "1, 11; 6, K+6; 10 - K/6; K+6"
    accept: true
    why: "equal to (60-K)/6"
  - id: tables-en-041
    lang: en
    medium: moodle
    spec: *t_three
    answer: "1, 11; 6, K+6; (60-K)/6; 6"
    accept: false
    why: "s^0 entry is K + 6"
  - id: tables-en-042
    lang: en
    medium: moodle
    spec: *t_40
    answer: '1, 8; K-20, 4K; (K-40)/2; 4K'
    accept: false
    why: "written by columns"
  - id: tables-en-043
    lang: en
    medium: moodle
    spec: *t_40
    answer: '8, 4K; 1, K-20; (K-40)/2; 4K'
    accept: false
    why: "s^3 and s^2 rows swapped"
  - id: tables-en-044
    lang: en
    medium: moodle
    spec: *t_eps4
    answer: '1, 3, 4; 2, 6; eps, 4; (6eps-8)/eps'
    accept: false
    why: "s^0 row missing"
  - id: tables-en-045
    lang: en
    medium: moodle
    spec: *t_union
    answer: '1, K^2-3K+3; 2, 2K; (K+1)(K-3); 2K'
    accept: false
    why: "wrong s^1 entry"
  - id: tables-en-046
    lang: en
    medium: moodle
    spec: *t_three
    answer: '1, 11; 6, K; (66-K)/6; K'
    accept: false
    why: "constant 6 of (s+1)(s+2)(s+3) forgotten"
