type: polynomial
groups:
  - name: characteristic-polynomial-in-K
    spec: {id: ex9.char, type: polynomial, expected: "s^3 + 5*s^2 + (K - 6)*s + K", names: [K, s]}
    cases:
      - {a: "s^3+5s^2+(K-6)s+K", correct: true, note: correct}
      - {a: "s^3 + 5s^2 + Ks - 6s + K", correct: true, note: correct}
      - {a: "s(s-1)(s+6) + K(s+1)", correct: true, note: correct}
      - {a: "p(s) = s^3+5s^2+(K-6)s+K", correct: true, note: correct}
      - {a: "2s^3+10s^2+2(K-6)s+2K", correct: false, note: constant-factor}
      - {a: "s^3+5s^2+(K+6)s+K", correct: false, note: wrong}
      - {a: "s^3+5s^2+Ks+K", correct: false, note: wrong}
      - {a: "s^3+5s^2+(K-6)s", correct: false, note: wrong}
      - {a: "s^2+5s+K", correct: false, note: wrong-degree}
      - {a: "1/s", correct: false, note: not-polynomial}
      - {a: "s^3+5s^2+(K-6)s+", correct: false, note: unparsable}
  - name: numeric
    spec: {type: polynomial, expected: "s^3 + 2*s^2 + s + 2"}
    cases:
      - {a: "(s+2)(s^2+1)", correct: true, note: correct}
      - {a: "s^3+2s^2+s+2", correct: true, note: correct}
      - {a: "s³ + 2s² + s + 2", correct: true, note: correct}
      - {a: "s^3+2s^2+s+2.001", correct: true, note: correct}
      - {a: "(s^4+2s^3+s^2+2s)/s", correct: true, note: correct}
      - {a: "2s^3+4s^2+2s+4", correct: false, note: constant-factor}
      - {a: "-s^3-2s^2-s-2", correct: false, note: wrong-sign}
      - {a: "s^3+2s^2+s+2.01", correct: false, note: wrong}
      - {a: "s^3+2s^2+s", correct: false, note: wrong}
      - {a: "s^4+2s^3+s^2+2s", correct: false, note: wrong-degree}
      - {a: "s^3+2s^2+s+2+1/s", correct: false, note: not-polynomial}
  - name: up-to-constant
    spec: {type: polynomial, expected: "s^3 + 2*s^2 + s + 2", up_to_constant: true}
    cases:
      - {a: "2s^3+4s^2+2s+4", correct: true, note: correct}
      - {a: "-(s+2)(s^2+1)", correct: true, note: correct}
      - {a: "0.5s^3+s^2+0.5s+1", correct: true, note: correct}
      - {a: "s^3+2s^2+s+3", correct: false, note: wrong}
  - name: known-mistake
    spec:
      type: polynomial
      expected: "s^2 + 3*s + 2 + K"
      names: [K]
      mistakes:
        - {expected: "s^2 + 3*s + 2", note: "mistake:open-loop-denominator",
           feedback: {en: "That is the open-loop denominator; the closed loop adds K.",
                      pt: "Esse é o denominador de malha aberta; a malha fechada soma K."}}
    cases:
      - {a: "s^2+3s+2+K", correct: true, note: correct}
      - {a: "(s+1)(s+2) + K", correct: true, note: correct}
      - {a: "(s+1)(s+2)", correct: false, note: "mistake:open-loop-denominator", feedback_has: "closed loop adds K"}
      - {a: "s^2+3s+2-K", correct: false, note: wrong}
      - {a: "s^2 + * 3", correct: false, note: unparsable}
      - {a: "s^^2+3s+2+K", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
