type: choice
groups:
  - name: stability-class
    spec:
      id: ex12.class
      type: choice
      expected: b
      options:
        - {id: a, label: {pt: "estável", en: "stable"}}
        - {id: b, label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: c, label: {pt: "instável", en: "unstable"}}
      mistakes:
        - {expected: a, note: "mistake:epsilon-as-stable",
           feedback: {en: "A row of zeros means roots on the imaginary axis.",
                      pt: "Uma linha de zeros indica raízes no eixo imaginário."}}
    cases:
      - {a: "b", correct: true, note: correct, understood: "Understood: (b) marginally stable"}
      - {a: "B", correct: true, note: correct}
      - {a: "(b)", correct: true, note: correct}
      - {a: "b)", correct: true, note: correct}
      - {a: "b.", correct: true, note: correct}
      - {a: "  b  ", correct: true, note: correct}
      - {a: "opção b", lang: pt, correct: true, note: correct, understood: "Entendi: (b) marginalmente estável"}
      - {a: "option b", correct: true, note: correct}
      - {a: "marginally stable", correct: true, note: correct}
      - {a: "(b) marginally stable", correct: true, note: correct}
      - {a: "(a) marginally stable", correct: false, note: unparsable, why: "id and label disagree"}
      - {a: "Marginalmente estável", lang: pt, correct: true, note: correct}
      - {a: "marginalmente estavel", lang: pt, correct: true, note: correct}
      - {a: "a", correct: false, note: "mistake:epsilon-as-stable", feedback_has: "imaginary axis"}
      - {a: "stable", correct: false, note: "mistake:epsilon-as-stable"}
      - {a: "estável", lang: pt, correct: false, note: "mistake:epsilon-as-stable", feedback_has: "eixo imaginário"}
      - {a: "c", correct: false, note: wrong}
      - {a: "instável", lang: pt, correct: false, note: wrong}
      - {a: "d", correct: false, note: unparsable, feedback_has: "a, b and c"}
      - {a: "maybe", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: options-as-object
    spec: {type: choice, expected: "P", options: {P: "P", PI: "PI", PD: "PD", PID: "PID"}}
    cases:
      - {a: "P", correct: true, note: correct}
      - {a: "p", correct: true, note: correct}
      - {a: "PI", correct: false, note: wrong}
      - {a: "pid", correct: false, note: wrong}
