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
      - {a: "-2+3j)", correct: false, note: unparsable}
      - {a: "abc", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: real-value
    spec: {type: complex, expected: "-5"}
    cases:
      - {a: "-5", correct: true, note: correct}
      - {a: "-5+0j", correct: true, note: correct}
      - {a: "5", correct: false, note: wrong-sign}
  - name: known-mistake
    spec:
      type: complex
      expected: "-1 + 2*I"
      mistakes:
        - {expected: "1 + 2*I", note: "mistake:sign-of-real-part",
           feedback: {en: "A pole of a stable system has a negative real part.",
                      pt: "Um polo de um sistema estável tem parte real negativa."}}
    cases:
      - {a: "-1+2j", correct: true, note: correct}
      - {a: "1+2j", correct: false, note: "mistake:sign-of-real-part", feedback_has: "negative real part"}
      - {a: "1+2i", lang: pt, correct: false, note: "mistake:sign-of-real-part", feedback_has: "parte real negativa"}
      - {a: "-1-2j", correct: false, note: conjugate}
