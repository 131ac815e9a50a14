type: set
groups:
  - name: open-ray-with-known-mistake
    spec:
      id: ex1.range
      type: set
      expected: "(15/2, oo)"
      variable: K
      aliases: {k: K}
      mistakes:
        - {expected: "(0, oo)", note: "mistake:positive-coefficients",
           feedback: {en: "K > 0 makes every coefficient positive, which is necessary but not sufficient: use the s^1 row.",
                      pt: "K > 0 deixa todos os coeficientes positivos, o que é necessário mas não suficiente: use a linha s^1."}}
        - {expected: "(6, oo)", note: "mistake:coefficient-of-s"}
    cases:
      - {a: "K > 7.5", correct: true, note: correct, understood: "Understood: K ∈ (7.5, ∞)"}
      - {a: "K > 15/2", correct: true, note: correct}
      - {a: "(7.5, oo)", correct: true, note: correct}
      - {a: "(7.5, ∞)", correct: true, note: correct}
      - {a: "]7,5; +∞[", lang: pt, correct: true, note: correct}
      - {a: "]7.5, +inf[", correct: true, note: correct}
      - {a: "K>7,5", lang: pt, correct: true, note: correct}
      - {a: "7.5 < K", correct: true, note: correct}
      - {a: "k > 7.5", correct: true, note: correct, why: "declared alias"}
      - {a: "K > 7.501", correct: true, note: correct}
      - {a: "K ≥ 7.5", correct: false, score: 0.5, note: endpoint-closed}
      - {a: "K >= 7.5", correct: false, score: 0.5, note: endpoint-closed}
      - {a: "[7.5, oo)", correct: false, score: 0.5, note: endpoint-closed}
      - {a: "[7,5; +∞[", lang: pt, correct: false, score: 0.5, note: endpoint-closed}
      - {a: "K > 0", correct: false, note: "mistake:positive-coefficients", feedback_has: "necessary but not sufficient"}
      - {a: "(0, oo)", lang: pt, correct: false, note: "mistake:positive-coefficients", feedback_has: "necessário"}
      - {a: "K > 6", correct: false, note: "mistake:coefficient-of-s"}
      - {a: "K > 8", correct: false, note: wrong-endpoint}
      - {a: "K > 7", correct: false, note: wrong-endpoint}
      - {a: "7.5 < K < 100", correct: false, score: 0.5, note: extra-bound}
      - {a: "K < 7.5", correct: false, note: wrong}
      - {a: "K > 7.5 and K != 10", correct: false, note: extra-excluded-point}
      - {a: "K > 7.5 or K < -1", correct: false, note: extra-part}
      - {a: "R", correct: false, note: missing-lower-bound, why: "no bound of R is right: no credit"}
      - {a: "{}", correct: false, note: wrong}
      - {a: "", correct: false, note: unparsable}
      - {a: "K >", correct: false, note: unparsable}
      - {a: "x > 7.5", correct: false, note: unparsable}
      - {a: "K > 7.5 U", correct: false, note: unparsable}
      - {a: "7.5", correct: false, note: unparsable}
      - {a: "K = 7.5", correct: false, note: not-a-range, why: "the critical gain, not the range"}
      - {a: "{7.5}", correct: false, note: not-a-range}
  - name: bounded-interval
    spec: {id: ex10.range, type: set, expected: "(0, 20)", variable: K}
    cases:
      - {a: "0 < K < 20", correct: true, note: correct}
      - {a: "(0, 20)", correct: true, note: correct}
      - {a: "]0; 20[", lang: pt, correct: true, note: correct}
      - {a: "K > 0 and K < 20", correct: true, note: correct}
      - {a: "K < 20 and K > 0", correct: true, note: correct}
      - {a: "0 < K < 20.01", correct: true, note: correct}
      - {a: "K < 20", correct: false, score: 0.5, note: missing-lower-bound}
      - {a: "K > 0", correct: false, score: 0.5, note: missing-upper-bound}
      - {a: "0 < K < 25", correct: false, score: 0.5, note: wrong-endpoint}
      - {a: "5 < K < 20", correct: false, score: 0.5, note: wrong-endpoint}
      - {a: "0 <= K < 20", correct: false, score: 0.5, note: endpoint-closed}
      - {a: "[0, 20]", correct: false, score: 0.5, note: endpoint-closed}
      - {a: "-1 < K < 20", correct: false, score: 0.5, note: wrong-endpoint}
      - {a: "5 < K < 25", correct: false, note: wrong}
      - {a: "(0, 20) U (30, 40)", correct: false, note: extra-part}
      - {a: "K < 0 or K > 20", correct: false, note: wrong}
  - name: bounded-interval-custom-partial
    spec: {type: set, expected: "(0, 20)", variable: K, partial: {bounds: 0.25, endpoints: 0.75}}
    cases:
      - {a: "K < 20", correct: false, score: 0.25, note: missing-lower-bound}
      - {a: "0 <= K < 20", correct: false, score: 0.75, note: endpoint-closed}
  - name: bounded-interval-no-partial
    spec: {type: set, expected: "(0, 20)", variable: K, partial: false}
    cases:
      - {a: "K < 20", correct: false, score: 0, note: missing-lower-bound}
      - {a: "0 < K < 20", correct: true, note: correct}
  - name: punctured
    spec: {type: set, expected: "(0, 1) U (1, oo)", variable: K}
    cases:
      - {a: "K > 0 and K != 1", correct: true, note: correct}
      - {a: "K > 0 and K ≠ 1", correct: true, note: correct}
      - {a: "(0,1) U (1,oo)", correct: true, note: correct}
      - {a: "(0,1) ∪ (1,∞)", correct: true, note: correct}
      - {a: "0<K<1 or K>1", correct: true, note: correct}
      - {a: "]0; 1[ ∪ ]1; +∞[", lang: pt, correct: true, note: correct}
      - {a: "K > 0", correct: false, score: 0.5, note: missing-excluded-point}
      - {a: "(0,1] U (1,oo)", correct: false, score: 0.5, note: missing-excluded-point}
      - {a: "(0, 1)", correct: false, score: 0.25, note: union-missing-part}
      - {a: "K > 1", correct: false, score: 0.25, note: union-missing-part}
      - {a: "(0,1) U (2,oo)", correct: false, note: wrong-endpoint}
      - {a: "K > 0 and K != 2", correct: false, note: wrong}
  - name: closed-ray
    spec: {type: set, expected: "(-oo, 5]", variable: K}
    cases:
      - {a: "K <= 5", correct: true, note: correct}
      - {a: "K ≤ 5", correct: true, note: correct}
      - {a: "(-∞, 5]", correct: true, note: correct}
      - {a: "]-∞; 5]", lang: pt, correct: true, note: correct}
      - {a: "K < 5", correct: false, score: 0.5, note: endpoint-open}
      - {a: "K <= 6", correct: false, note: wrong-endpoint}
  - name: empty
    spec: {type: set, expected: "EmptySet", variable: K}
    cases:
      - {a: "∅", correct: true, note: correct}
      - {a: "{}", correct: true, note: correct}
      - {a: "K > 0", correct: false, note: wrong}
  - name: other-variable
    spec: {type: set, expected: "(0, 4/3)", variable: T}
    cases:
      - {a: "0 < T < 4/3", correct: true, note: correct}
      - {a: "0 < T < 1.333", correct: true, note: correct}
      - {a: "0 < T < 1,333", lang: pt, correct: true, note: correct}
      - {a: "0 < K < 4/3", correct: false, note: unparsable}
