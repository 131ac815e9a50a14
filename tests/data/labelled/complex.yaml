type: complex
groups:
  - name: pole
    spec: {type: complex, expected: "-2 + 3*I"}
    cases:
      - {a: "-2+3j", correct: true, note: correct}
      - {a: "-2+3i", correct: true, note: correct}
      - {a: "-2 + 3*I", correct: true, note: correct}
      - {a: "3j - 2", correct: true, note: correct}
      - {a: "−2 + 3j", correct: true, note: correct, why: "Unicode minus"}
      - {a: "-2+3.001j", correct: true, note: correct}
      - {a: "sqrt(-9) - 2", correct: true, note: correct}
      - {a: "-2,0 + 3,0j", lang: pt, correct: true, note: correct}
      - {a: "-2-3j", correct: false, note: conjugate}
      - {a: "2-3j", correct: false, note: wrong-sign}
      - {a: "2+3j", correct: false, note: wrong}
      - {a: "-2", correct: false, note: wrong}
      - {a: "3j", correct: false, note: wrong}
      - {a: "-2+3jj", correct: false, note: unparsable}
      - {a: "abc", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: real-value
    spec: {type: complex, expected: "-5"}
    cases:
      - {a: "-5", correct: true, note: correct}
      - {a: "-5+0j", correct: true, note: correct}
      - {a: "5", correct: false, note: wrong-sign}
