type: expression
groups:
  - name: rational-in-K
    spec: {id: ex5.gain, type: expression, expected: "K/(1 + K)", names: [K]}
    cases:
      - {a: "K/(K+1)", correct: true, note: correct}
      - {a: "1 - 1/(1+K)", correct: true, note: correct}
      - {a: "1/(1+1/K)", correct: true, note: correct}
      - {a: "0.5K/(0.5+0.5K)", correct: true, note: correct}
      - {a: "(K^2+K)/((K+1)^2)", correct: true, note: correct}
      - {a: "T = K/(1+K)", correct: true, note: correct, understood_has: "T = "}
      - {a: "K/(1.0002+K)", correct: true, note: correct, why: "within rtol at every point"}
      - {a: "1/(1+K)", correct: false, note: wrong}
      - {a: "2K/(1+K)", correct: false, note: constant-factor}
      - {a: "-K/(1+K)", correct: false, note: wrong-sign}
      - {a: "K/(2+K)", correct: false, note: wrong}
      - {a: "K", correct: false, note: wrong}
      - {a: "k/(1+k)", correct: true, note: correct, why: "issue 11: k is the usual spelling of K"}
      - {a: "K/(1+K", correct: false, note: unparsable}
      - {a: "x/(1+x)", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: exact-only
    spec: {type: expression, expected: "K/(1 + K)", names: [K], exact: true}
    cases:
      - {a: "K/(K+1)", correct: true, note: correct}
      - {a: "K/(1.0002+K)", correct: false, note: not-exact}
  - name: overshoot
    spec: {id: ex6.mp, type: expression, expected: "exp(-zeta*pi/sqrt(1 - zeta^2))", names: [zeta]}
    cases:
      - {a: "exp(-zeta*pi/sqrt(1-zeta^2))", correct: true, note: correct}
      - {a: "e^(-pi*zeta/sqrt(1-zeta**2))", correct: true, note: correct}
      - {a: "exp(-ζ*pi/sqrt(1-ζ²))", correct: true, note: correct}
      - {a: "exp(-zeta*pi/(1-zeta^2)^(1/2))", correct: true, note: correct}
      - {a: "1/exp(zeta*pi/sqrt(1-zeta^2))", correct: true, note: correct}
      - {a: "exp(-zeta*pi/sqrt(1-zeta))", correct: false, note: wrong}
      - {a: "exp(zeta*pi/sqrt(1-zeta^2))", correct: false, note: wrong}
      - {a: "100*exp(-zeta*pi/sqrt(1-zeta^2))", correct: false, note: constant-factor}
  - name: aliases
    spec: {type: expression, expected: "sqrt(K_P)", names: [K_P], aliases: {Kp: K_P, KP: K_P, K_p: K_P}}
    cases:
      - {a: "sqrt(K_P)", correct: true, note: correct}
      - {a: "sqrt(Kp)", correct: true, note: correct}
      - {a: "sqrt(KP)", correct: true, note: correct}
      - {a: "K_p^(1/2)", correct: true, note: correct}
      - {a: "K_P/2", correct: false, note: wrong}
      - {a: "sqrt(kp)", correct: true, note: correct, why: "issue 11: usual spelling of K_P"}
  - name: known-mistake
    spec:
      type: expression
      expected: "1/(1 + K*K_0)"
      names: [K, K_0]
      mistakes:
        - {expected: "1/(K*K_0)", note: "mistake:one-over-kv",
           feedback: {en: "1/Kv is the ramp error; this input is a step.",
                      pt: "1/Kv é o erro à rampa; esta entrada é um degrau."}}
    cases:
      - {a: "1/(1+K K_0)", correct: true, note: correct}
      - {a: "1/(K*K_0)", correct: false, note: "mistake:one-over-kv"}
      - {a: "1/(K_0 K)", lang: pt, correct: false, note: "mistake:one-over-kv", feedback_has: "degrau"}
      - {a: "1/(1+K)", correct: false, note: wrong}
