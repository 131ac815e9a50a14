type: integer
groups:
  - name: rhp-count
    spec:
      id: ex3.rhp
      type: integer
      expected: "2"
      mistakes:
        - {expected: "0", note: "mistake:positive-coefficients",
           feedback: {en: "Positive coefficients are not enough: count the sign changes.",
                      pt: "Coeficientes positivos não bastam: conte as trocas de sinal."}}
    cases:
      - {a: "2", correct: true, note: correct}
      - {a: "2.0", correct: true, note: correct}
      - {a: "2,0", lang: pt, correct: true, note: correct}
      - {a: "4/2", correct: true, note: correct}
      - {a: "sqrt(4)", correct: true, note: correct}
      - {a: "2e0", correct: true, note: correct}
      - {a: " 2", correct: true, note: correct}
      - {a: "3", correct: false, note: wrong}
      - {a: "1", correct: false, note: wrong}
      - {a: "-2", correct: false, note: wrong-sign}
      - {a: "2.5", correct: false, note: not-integer}
      - {a: "1.9999", correct: false, note: not-integer}
      - {a: "oo", correct: false, note: not-integer}
      - {a: "0", correct: false, note: "mistake:positive-coefficients", feedback_has: "sign changes"}
      - {a: "0", lang: pt, correct: false, note: "mistake:positive-coefficients", feedback_has: "trocas de sinal"}
      - {a: "two", correct: true, note: correct}
      - {a: "", correct: false, note: unparsable}
      - {a: "2 2", correct: false, note: unparsable}
  - name: zero
    spec: {type: integer, expected: 0}
    cases:
      - {a: "0", correct: true, note: correct}
      - {a: "-0", correct: true, note: correct}
      - {a: "1", correct: false, note: wrong}
