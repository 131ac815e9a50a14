type: table
groups:
  - name: routh-in-K
    spec:
      id: ex14.routh
      type: table
      expected: [["1", "K - 6"], ["5", "K"], ["(4*K - 30)/5"], ["K"]]
      names: [K]
    cases:
      - {a: "1, K-6; 5, K; (4K-30)/5; K", correct: true, note: correct}
      - {a: "1, K-6\n5, K\n(4K-30)/5, 0\nK, 0", correct: true, note: correct, why: "trailing zeros"}
      - {a: "1, K-6; 5, K; 4K-30; K", correct: true, note: correct, why: "row 3 times 5"}
      - {a: "1, K-6; 1, K/5; (4K-30)/5; K", correct: true, note: correct, why: "row 2 over 5"}
      - {a: "1, K-6; 5, K; 0.8K-6; K", correct: true, note: correct}
      - {a: "1, K-6; 5, K; (30-4K)/5; K", correct: false, score: 0.375, note: wrong-rows, feedback_has: "3"}
      - {a: "1, K-6; 5, K; (4K-6)/5; K", correct: false, score: 0.375, note: wrong-rows}
      - {a: "1, K+6; 5, K; (4K+30)/5; K", correct: false, score: 0.25, note: wrong-rows}
      - {a: "1, K-6; 5, K; (4K-30)/5", correct: false, note: wrong-row-count}
      - {a: "1, K-6; 5, K; (4K-30/5; K", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: epsilon
    spec:
      type: table
      expected: [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]]
    cases:
      - {a: "1, -3; ε, 2; -3 - 2/ε; 2", correct: true, note: correct}
      - {a: "1, -3; eps, 2; -3-2/eps; 2", correct: true, note: correct}
      - {a: "1, -3; epsilon, 2; (-3*epsilon - 2)/epsilon; 2", correct: true, note: correct}
      - {a: "1, -3; ε, 2; -3ε - 2; 2", correct: true, note: correct, why: "row 3 times ε > 0"}
      - {a: "1, -3; ε, 2; 3 + 2/ε; 2", correct: false, score: 0.375, note: wrong-rows}
      - {a: "1, -3; 0, 2; -3 - 2/ε; 2", correct: false, score: 0.375, note: wrong-rows}
  - name: epsilon-signs
    spec:
      type: table
      compare: signs
      expected: [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]]
    cases:
      - {a: "1, -3; ε, 2; -3 - 2/ε; 2", correct: true, note: correct}
      - {a: "1, ε, -2/ε, 2", correct: true, note: correct, why: "the first column alone"}
      - {a: "1; ε; -3 - 2/ε; 2", correct: true, note: correct}
      - {a: "2, 1; 3ε, 0; -1, 0; 7, 0", correct: true, note: correct, why: "same signs"}
      - {a: "1; -ε; -3 - 2/ε; 2", correct: false, note: wrong-signs}
      - {a: "1, 1, 1, 1", correct: false, note: wrong-signs}
      - {a: "1, ε, -2/ε", correct: false, note: wrong-row-count}
  - name: zero-row-known-mistake
    spec:
      type: table
      expected: [["1", "1"], ["2", "2"], ["4"], ["2"]]
      mistakes:
        - {expected: [["1", "1"], ["2", "2"], ["epsilon"], ["2"]], note: "mistake:epsilon-for-zero-row",
           feedback: {en: "The s^1 row is entirely zero: use the derivative of the auxiliary polynomial 2s^2 + 2.",
                      pt: "A linha s^1 é toda nula: use a derivada do polinômio auxiliar 2s^2 + 2."}}
    cases:
      - {a: "1, 1; 2, 2; 4; 2", correct: true, note: correct}
      - {a: "1, 1; 1, 1; 1; 1", correct: true, note: correct, why: "every row up to a positive factor"}
      - {a: "1, 1; 2, 2; ε; 2", correct: false, note: "mistake:epsilon-for-zero-row", feedback_has: "auxiliary"}
      - {a: "1, 1; 2, 2; 0; 2", correct: false, score: 0.375, note: wrong-rows}
      - {a: "1, 1; 2, 2; -4; 2", correct: false, score: 0.375, note: wrong-rows}
      - {a: "1, , 1; 2, 2; 4; 2", correct: false, note: unparsable}
      - {a: "1, 1; 2, 2; 4; K", correct: false, note: unparsable, why: "no K in this table"}
  # issue 11: one table syntax for both languages (rows ; or line breaks, entries , | tabs)
  - name: one-syntax-both-languages
    spec:
      type: table
      expected: [["1", "K - 20"], ["8", "4*K"], ["(K - 40)/2"], ["4*K"]]
      names: [K]
    cases:
      - {a: "1, K-20; 8, 4*K; (K-40)/2; 4*K", lang: pt, correct: true, note: correct, why: "the sheets' syntax, in Portuguese"}
      - {a: "1, K-20; 8, 4*K; (K-40)/2; 4*K", correct: true, note: correct}
      - {a: "1  K-20; 8  4K; (K-40)/2; 4K", lang: pt, correct: true, note: correct, why: "spaces between entries: 1 and K-20, never K-20 alone"}
      - {a: "1 | K-20\n8 | 4K\n(K-40)/2\n4K", lang: pt, correct: true, note: correct}
      - {a: "1\tK-20\n8\t4K\n(K-40)/2\n4K", lang: pt, correct: true, note: correct, why: "pasted from a spreadsheet"}
      - {a: "s^3: 1, K-20; s^2: 8, 4K; s^1: (K-40)/2; s^0: 4K", lang: pt, correct: true, note: correct}
      - {a: "s3 | 1 | K-20\ns2 | 8 | 4K\ns1 | (K-40)/2\ns0 | 4K", correct: true, note: correct}
      - {a: "[[1, K-20], [8, 4K], [(K-40)/2], [4K]]", lang: pt, correct: true, note: correct}
      - {a: "1 | K-20; 8 | 4K; 0,5K - 20; 4K", lang: pt, correct: true, note: correct, why: "| separators: 0,5 is a decimal"}
      - {a: "1, K-20; 8, 4K; 0,5K - 20; 4K", lang: pt, correct: false, note: unparsable, feedback_has: "duas leituras", why: "0,5 is 0.5 or two entries: asked, never guessed"}
      - {a: "1, K-20; 8, 4K; 0,5K - 20; 4K", correct: false, score: 0.375, note: wrong-rows, why: "English: the comma separates entries"}
      - {a: "1, K-20; 8, 4K; (K-40)/2; 2K", correct: false, score: 0.375, note: wrong-rows, why: "the last row is never scaled on its own"}
      - {a: "\\begin{array}{c|cc} s^3 & 1 & K-20 \\\\ s^2 & 8 & 4K \\\\ s^1 & (K-40)/2 & \\\\ s^0 & 4K & \\end{array}", lang: pt, correct: true, note: correct, why: "a LaTeX array: & between entries, \\\\ between rows"}
      - {a: "1, K-20, 8, 4K", lang: pt, correct: false, note: wrong-row-count, feedback_has: "tem 1 linha;"}
  - name: rounded-entries
    spec:
      type: table
      expected: [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]]
    cases:
      - {a: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112.7; -50", correct: true, note: correct}
      - {a: "1 | 24 | -25\n2 | 48 | -50\n8 | 96\n24 | -50\n112,7\n-50", lang: pt, correct: true, note: correct}
      - {a: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 113; -50", correct: false, score: 0.4167, note: wrong-rows, why: "an integer is exact: 113 is not 338/3 (a rounding, not a scaling)"}
      - {a: "1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112.67; -50", correct: true, note: correct}
      - {a: "1, 24, -25; 2, 48, -50; 1, 12; 24, -50; 169/12; -50", correct: true, note: correct, why: "row 3 over 8, the next rows computed from it"}
  - name: epsilon-factor
    spec:
      type: table
      expected: [["1", "-3"], ["epsilon", "2"], ["(-3*epsilon - 2)/epsilon"], ["2"]]
    cases:
      - {a: "1, -3; ε, 2; -3ε - 2; 2", lang: pt, correct: true, note: correct, why: "row times ε"}
      - {a: "1, -3; ε, 2; -2/ε; 2", lang: pt, correct: false, score: 0.375, note: wrong-rows, why: "2/(3ε + 2) is not a scaling"}
