# Labelled answers for the "number" type. Each case: a (the answer as typed), lang (default en),
# correct, score (default 1 if correct else 0), note; optional understood / feedback_has.
type: number
groups:
  - name: fraction-or-decimal
    spec: {id: ex1.ess, type: number, expected: "15/2"}
    cases:
      - {a: "7.5", correct: true, note: correct, understood: "Understood: 7.5"}
      - {a: "15/2", correct: true, note: correct}
      - {a: "7,5", lang: pt, correct: true, note: correct}
      - {a: "30/4", correct: true, note: correct}
      - {a: "3*5/2", correct: true, note: correct}
      - {a: "7.5e0", correct: true, note: correct}
      - {a: " 7.5 ", correct: true, note: correct}
      - {a: "7.501", correct: true, note: correct, why: "relative error 1.3e-4 < 1e-3"}
      - {a: "7.494", correct: true, note: correct}
      - {a: "K = 7.5", correct: true, note: correct}
      - {a: "7.52", correct: false, note: wrong, why: "relative error 2.7e-3"}
      - {a: "7.509", correct: false, note: wrong}
      - {a: "8", correct: false, note: wrong}
      - {a: "-7.5", correct: false, note: wrong-sign}
      - {a: "-15/2", correct: false, note: wrong-sign}
      - {a: "oo", correct: false, note: wrong}
      - {a: "2/15", correct: false, note: wrong}
      - {a: "abc", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
      - {a: "7.5.3", correct: false, note: unparsable}
      - {a: "(7.5", correct: false, note: unparsable}
      - {a: "__import__('os').system('true')", correct: false, note: unparsable}
      - {a: "K > 7.5", correct: false, note: unparsable}
      - {a: "7.5 + K", correct: false, note: unparsable}
  - name: infinity
    spec: {type: number, expected: "oo"}
    cases:
      - {a: "oo", correct: true, note: correct}
      - {a: "inf", correct: true, note: correct}
      - {a: "∞", correct: true, note: correct}
      - {a: "+∞", correct: true, note: correct}
      - {a: "infinito", lang: pt, correct: true, note: correct}
      - {a: "-oo", correct: false, note: wrong}
      - {a: "1e9", correct: false, note: wrong}
      - {a: "0", correct: false, note: wrong}
  - name: minus-infinity
    spec: {type: number, expected: "-oo"}
    cases:
      - {a: "-inf", correct: true, note: correct}
      - {a: "-∞", correct: true, note: correct}
      - {a: "−∞", correct: true, note: correct, why: "Unicode minus"}
      - {a: "oo", correct: false, note: wrong}
  - name: algebraic
    spec: {type: number, expected: "sqrt(5)/2 + 3/2"}
    cases:
      - {a: "2.618", correct: true, note: correct}
      - {a: "(3+sqrt(5))/2", correct: true, note: correct}
      - {a: "(1+sqrt(5))/2 + 1", correct: true, note: correct}
      - {a: "2,618", lang: pt, correct: true, note: correct}
      - {a: "2.6", correct: false, note: too-few-digits, why: "issue 11: 2 significant figures, close"}
      - {a: "sqrt(5)/2", correct: false, note: wrong}
  - name: exact-only
    spec: {type: number, expected: "sqrt(2)", exact: true}
    cases:
      - {a: "sqrt(2)", correct: true, note: correct}
      - {a: "2^(1/2)", correct: true, note: correct}
      - {a: "sqrt(8)/2", correct: true, note: correct}
      - {a: "1.4142", correct: false, note: not-exact}
      - {a: "1.5", correct: false, note: wrong}
  - name: exact-only-with-partial
    spec: {type: number, expected: "1/3", exact: true, partial: {approximate: 0.5}}
    cases:
      - {a: "1/3", correct: true, note: correct}
      - {a: "0.3333", correct: false, score: 0.5, note: not-exact}
      - {a: "0.4", correct: false, note: wrong}
  - name: known-mistake
    spec:
      id: ex2.ess
      type: number
      expected: "1/4"
      mistakes:
        - {expected: "1/3", note: "mistake:one-over-kp", score: 0.25,
           feedback: {en: "That is 1/Kp; for a step the error is 1/(1 + Kp).",
                      pt: "Isso é 1/Kp; para um degrau o erro é 1/(1 + Kp)."}}
        - {expected: "0", id: zero-error}
    cases:
      - {a: "0.25", correct: true, note: correct}
      - {a: "1/4", correct: true, note: correct}
      - {a: "0,25", lang: pt, correct: true, note: correct}
      - {a: "1/3", correct: false, score: 0.25, note: "mistake:one-over-kp", feedback_has: "1/(1 + Kp)"}
      - {a: "0.3333", correct: false, score: 0.25, note: "mistake:one-over-kp"}
      - {a: "0,3333", lang: pt, correct: false, score: 0.25, note: "mistake:one-over-kp", feedback_has: "Isso é 1/Kp"}
      - {a: "0", correct: false, note: "mistake:zero-error"}
      - {a: "0.2", correct: false, note: wrong}
  - name: zero-and-atol
    spec: {type: number, expected: "0"}
    cases:
      - {a: "0", correct: true, note: correct}
      - {a: "0.0", correct: true, note: correct}
      - {a: "1e-12", correct: true, note: correct}
      - {a: "0.001", correct: false, note: wrong}
  - name: looser-rtol
    spec: {type: number, expected: "10", rtol: 0.05}
    cases:
      - {a: "10.4", correct: true, note: correct}
      - {a: "9.6", correct: true, note: correct}
      - {a: "10.6", correct: false, note: wrong}
