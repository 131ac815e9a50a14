type: assignments
groups:
  - name: pd-gains
    spec:
      id: ex11.gains
      type: assignments
      expected: {K_P: "9", K_D: "2"}
      aliases: {Kp: K_P, KP: K_P, K_p: K_P, Kd: K_D, KD: K_D, K_d: K_D}
      mistakes:
        - {expected: {K_P: "9", K_D: "3"}, note: "mistake:forgot-plant-damping",
           feedback: {en: "K_D = 2ζωn − 1: the plant 1/(s² + s) already has damping.",
                      pt: "K_D = 2ζωn − 1: a planta 1/(s² + s) já tem amortecimento."}}
    cases:
      - {a: "K_P = 9, K_D = 2", correct: true, note: correct, understood: "Understood: K_P = 9, K_D = 2"}
      - {a: "K_D = 2, K_P = 9", correct: true, note: correct}
      - {a: "Kp = 9, Kd = 2", correct: true, note: correct}
      - {a: "KP=9, KD=2", correct: true, note: correct}
      - {a: "K_p = 9, K_d = 2", correct: true, note: correct}
      - {a: "K_P = 9; K_D = 2", lang: pt, correct: true, note: correct}
      - {a: "K_P = 9,0; K_D = 2,0", lang: pt, correct: true, note: correct}
      - {a: "K_P = 3^2, K_D = 2", correct: true, note: correct}
      - {a: "K_P = 9.001, K_D = 2", correct: true, note: correct}
      - {a: "K_P = 9, K_D = 4", correct: false, score: 0.5, note: wrong-value, feedback_has: "Right: K_P"}
      - {a: "K_P = 8, K_D = 2", correct: false, score: 0.5, note: wrong-value, feedback_has: "Wrong: K_P"}
      - {a: "K_P = 8; K_D = 2", lang: pt, correct: false, score: 0.5, note: wrong-value, feedback_has: "Certo: K_D"}
      - {a: "Kp = 10, Kd = 1", correct: false, score: 0, note: wrong-value}
      - {a: "K_P = 9", correct: false, score: 0.5, note: missing-value, feedback_has: "Missing: K_D"}
      - {a: "K_P = 9, K_D = 3", correct: false, note: "mistake:forgot-plant-damping", feedback_has: "already has damping"}
      - {a: "Kp = 9; Kd = 3", lang: pt, correct: false, note: "mistake:forgot-plant-damping", feedback_has: "já tem amortecimento"}
      - {a: "k_p = 9, k_d = 2", correct: true, note: correct}  # issue 11: usual spellings
      - {a: "K_P = , K_D = 2", correct: false, note: unparsable}
      - {a: "9, 2", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: extra-name-allowed
    spec: {type: assignments, expected: {K_P: "9", K_D: "2"}, names: [K_P, K_D, K_I]}
    cases:
      - {a: "K_P = 9, K_D = 2", correct: true, note: correct}
      - {a: "K_P = 9, K_D = 2, K_I = 1", correct: false, score: 0.6667, note: extra-value}
  - name: single-gain
    spec: {type: assignments, expected: {K: "15/2"}}
    cases:
      - {a: "K = 7.5", correct: true, note: correct}
      - {a: "7.5", correct: true, note: correct}
      - {a: "7,5", lang: pt, correct: true, note: correct}
      - {a: "K = 7", correct: false, note: wrong-value}
  - name: symbolic-values
    spec:
      type: assignments
      expected: {K_P: "omega_n^2", K_D: "2*zeta*omega_n - 1"}
      names: [omega_n, zeta]
    cases:
      - {a: "K_P = omega_n^2, K_D = 2 zeta omega_n - 1", correct: true, note: correct}
      - {a: "K_P = ω_n², K_D = 2ζω_n − 1", correct: true, note: correct}
      - {a: "K_P = omega_n^2, K_D = 2*zeta*omega_n", correct: false, score: 0.5, note: wrong-value}
  - name: expected-as-text
    spec: {type: assignments, expected: "K_P = 9, K_D = 2", partial: {each: 0.5}}
    cases:
      - {a: "K_P = 9, K_D = 2", correct: true, note: correct}
      - {a: "K_P = 9, K_D = 5", correct: false, score: 0.25, note: wrong-value}
