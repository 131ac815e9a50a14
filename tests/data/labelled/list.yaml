type: list
groups:
  - name: poles-with-a-complex-pair
    spec: {id: ex4.poles, type: list, expected: "-1, -2 + 3*I, -2 - 3*I"}
    cases:
      - {a: "-1, -2+3j, -2-3j", correct: true, note: correct}
      - {a: "-2-3j, -1, -2+3j", correct: true, note: correct, why: "order does not matter"}
      - {a: "-2+3i, -2-3i, -1", correct: true, note: correct}
      - {a: "-1; -2+3j; -2-3j", lang: pt, correct: true, note: correct}
      - {a: "-1,0; -2+3j; -2-3j", lang: pt, correct: true, note: correct}
      - {a: "-1.0005, -2+3j, -2-3j", correct: true, note: correct}
      - {a: "-1, -2+3j", correct: false, score: 0.3333, note: missing-items}
      - {a: "-1, -2+3j, -2-3j, 0", correct: false, score: 0.375, note: extra-items}
      - {a: "-1, -2+3j, -2+3j", correct: false, score: 0.3333, note: missing-conjugate}
      - {a: "1, 2-3j, 2+3j", correct: false, note: wrong-sign}
      - {a: "-1, -2, -3", correct: false, score: 0.1667, note: wrong-items}
      - {a: "1, 2, 3", correct: false, note: wrong-items}
      - {a: "-1, -1, -1", correct: false, score: 0.1667, note: wrong-items}
      - {a: "none", correct: false, note: wrong}
      - {a: "", correct: false, note: unparsable}
      - {a: "-1, -2+3j, abc", correct: false, note: unparsable}
      - {a: "-1, , -2", correct: false, note: unparsable}
  - name: no-zeros
    spec: {type: list, expected: "none"}
    cases:
      - {a: "none", correct: true, note: correct}
      - {a: "nenhum", lang: pt, correct: true, note: correct}
      - {a: "∅", correct: true, note: correct}
      - {a: "{}", correct: true, note: correct}
      - {a: "-1", correct: false, note: extra-items}
  - name: repeated-roots
    spec: {type: list, expected: "-1, -1, -2"}
    cases:
      - {a: "-1, -2, -1", correct: true, note: correct}
      - {a: "-1, -2", correct: false, score: 0.3333, note: missing-items}
      - {a: "-1, -2, -2", correct: false, score: 0.3333, note: wrong-items}
      - {a: "1, 1, 2", correct: false, note: wrong-sign}
  - name: no-partial
    spec: {type: list, expected: "-1, -2", partial: false}
    cases:
      - {a: "-2, -1", correct: true, note: correct}
      - {a: "-1", correct: false, score: 0, note: missing-items}
      - {a: "-0,5; -2", lang: pt, correct: false, score: 0, note: wrong-items}
  - name: known-mistake
    spec:
      type: list
      expected: "-1/2, -2"
      partial: {items: 1}
      mistakes:
        - {expected: "-2", note: "mistake:dropped-pole",
           feedback: {en: "The sensor adds a pole.", pt: "O sensor acrescenta um polo."}}
    cases:
      - {a: "-0,5; -2", lang: pt, correct: true, note: correct}
      - {a: "-2, -0.5", correct: true, note: correct}
      - {a: "-2", correct: false, note: "mistake:dropped-pole", feedback_has: "sensor"}
      - {a: "-1/2", correct: false, score: 0.5, note: missing-items}
