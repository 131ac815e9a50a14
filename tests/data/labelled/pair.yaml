type: pair
groups:
  - name: crossing-point
    spec:
      id: ex1.crossing
      type: pair
      expected: "(55/4, sqrt(5))"
      mistakes:
        - {expected: "(55/4, 5)", note: "mistake:omega-squared",
           feedback: {en: "That is ω², not ω: take the square root.",
                      pt: "Isso é ω², não ω: tire a raiz quadrada."}}
    cases:
      - {a: "(55/4, sqrt(5))", correct: true, note: correct, understood: "Understood: (13.75, √(5))"}
      - {a: "55/4, sqrt(5)", correct: true, note: correct}
      - {a: "(13.75, 2.236)", correct: true, note: correct, feedback_has: "Exact value"}
      - {a: "[13.75, 2.2361]", correct: true, note: correct}
      - {a: "(13,75; 2,236)", lang: pt, correct: true, note: correct, understood: "Entendi: (13,75; 2,236)"}
      - {a: "13,75; √5", lang: pt, correct: true, note: correct}
      - {a: "(2.236, 13.75)", correct: false, note: swapped, feedback_has: "wrong order"}
      - {a: "(2,236; 13,75)", lang: pt, correct: false, note: swapped, feedback_has: "ordem errada"}
      - {a: "(13.75, 3)", correct: false, note: one-right, score: 0.5, feedback_has: "first number is right"}
      - {a: "(10, sqrt(5))", lang: pt, correct: false, note: one-right, score: 0.5, feedback_has: "segundo número"}
      - {a: "(10, 3)", correct: false, note: wrong}
      - {a: "(-55/4, -sqrt(5))", correct: false, note: wrong}
      - {a: "(55/4, 5)", correct: false, note: "mistake:omega-squared", feedback_has: "square root"}
      - {a: "(13,75; 5)", lang: pt, correct: false, note: "mistake:omega-squared", feedback_has: "raiz quadrada"}
      - {a: "(13.75)", correct: false, note: unparsable}
      - {a: "(1, 2, 3)", correct: false, note: unparsable, feedback_has: "two numbers were expected"}
      - {a: "(K, 2)", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: no-partial-credit
    spec: {type: pair, expected: "(2, 3)", partial: false}
    cases:
      - {a: "(2, 3)", correct: true, note: correct}
      - {a: "(2, 4)", correct: false, note: one-right, score: 0}
