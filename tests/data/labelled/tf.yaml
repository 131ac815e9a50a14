type: tf
groups:
  - name: second-order
    spec: {id: ex7.G, type: tf, expected: "1/(s^2 + 3*s + 2)"}
    cases:
      - {a: "1/(s^2+3s+2)", correct: true, note: correct}
      - {a: "1/((s+1)(s+2))", correct: true, note: correct}
      - {a: "1/((s+2)*(s+1))", correct: true, note: correct}
      - {a: "0.5/(0.5s^2+1.5s+1)", correct: true, note: correct}
      - {a: "G(s) = 1/((s+1)(s+2))", correct: true, note: correct, understood_has: "G(s) = "}
      - {a: "1/(s² + 3s + 2)", correct: true, note: correct}
      - {a: "1/(s^2+3s+2.001)", correct: true, note: correct, why: "within tolerance"}
      - {a: "(s+3)/(s^3+6s^2+11s+6)", correct: true, note: cancelled-pole-zero, feedback_has: "s + 3"}
      - {a: "2/(s^2+3s+2)", correct: false, note: constant-factor}
      - {a: "-1/(s^2+3s+2)", correct: false, note: wrong-sign}
      - {a: "1/(s^2+3s)", correct: false, note: wrong}
      - {a: "1/(s^2+2s+3)", correct: false, note: wrong}
      - {a: "s/(s^2+3s+2)", correct: false, note: wrong}
      - {a: "1/(s^2+3s+2.1)", correct: false, note: wrong}
      - {a: "exp(-s)/(s^2+3s+2)", correct: false, note: not-rational}
      - {a: "1/(s^2+3s+2", correct: false, note: unparsable}
      - {a: "1/(x^2+3x+2)", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: forbid-cancellation
    spec: {type: tf, expected: "1/(s + 2)", cancellation: forbid}
    cases:
      - {a: "1/(s+2)", correct: true, note: correct}
      - {a: "2/(2s+4)", correct: true, note: correct, why: "a constant common factor is not a pole-zero pair"}
      - {a: "(s-1)/(s^2+s-2)", correct: false, note: cancelled-pole-zero}
  - name: forbid-keeps-hidden-mode
    spec: {type: tf, expected: "(s - 1)/(s^2 + s - 2)", cancellation: forbid, partial: {cancellation: 0.5}}
    cases:
      - {a: "(s-1)/(s^2+s-2)", correct: true, note: correct}
      - {a: "(2s-2)/(2s^2+2s-4)", correct: true, note: correct}
      - {a: "1/(s+2)", correct: false, score: 0.5, note: missing-pole-zero}
  - name: closed-loop-with-gain
    spec:
      id: ex8.T
      type: tf
      expected: "K/(s*(s + 2) + K)"
      names: [K, s]
      mistakes:
        - {expected: "K/(s*(s + 2))", note: "mistake:open-loop",
           feedback: {en: "That is the open-loop transfer function.",
                      pt: "Essa é a função de transferência de malha aberta."}}
    cases:
      - {a: "K/(s^2+2s+K)", correct: true, note: correct}
      - {a: "K/(s(s+2)+K)", correct: true, note: correct}
      - {a: "1/(s^2/K + 2s/K + 1)", correct: true, note: correct}
      - {a: "K/(s^2+2s)", correct: false, note: "mistake:open-loop", feedback_has: "open-loop"}
      - {a: "K/(s(s+2))", lang: pt, correct: false, note: "mistake:open-loop", feedback_has: "malha aberta"}
      - {a: "1/(s^2+2s+K)", correct: false, note: wrong}
      - {a: "K/(s^2+2s+1)", correct: false, note: wrong}
      - {a: "k/(s^2+2s+k)", correct: true, note: correct, why: "issue 11: usual spelling"}
