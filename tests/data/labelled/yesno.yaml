type: yesno
groups:
  - name: pd-load-step
    spec:
      id: ex13.rejects
      type: yesno
      expected: "no"
      mistakes:
        - {expected: "yes", note: "mistake:pd-rejects-load-step",
           feedback: {en: "A PD controller has no integrator: a step load disturbance leaves an error.",
                      pt: "Um controlador PD não tem integrador: um degrau de carga deixa erro."}}
    cases:
      - {a: "no", correct: true, note: correct, understood: "Understood: no"}
      - {a: "não", lang: pt, correct: true, note: correct, understood: "Entendi: não"}
      - {a: "nao", lang: pt, correct: true, note: correct}
      - {a: "NÃO", lang: pt, correct: true, note: correct}
      - {a: "n", correct: true, note: correct}
      - {a: "No.", correct: true, note: correct}
      - {a: "false", correct: true, note: correct}
      - {a: "falso", lang: pt, correct: true, note: correct}
      - {a: "não, porque não há integrador", lang: pt, correct: true, note: correct}
      - {a: "yes", correct: false, note: "mistake:pd-rejects-load-step", feedback_has: "no integrator"}
      - {a: "sim", lang: pt, correct: false, note: "mistake:pd-rejects-load-step", feedback_has: "integrador"}
      - {a: "s", lang: pt, correct: false, note: "mistake:pd-rejects-load-step"}
      - {a: "y", correct: false, note: "mistake:pd-rejects-load-step"}
      - {a: "true", correct: false, note: "mistake:pd-rejects-load-step"}
      - {a: "talvez", lang: pt, correct: false, note: unparsable}
      - {a: "maybe", correct: false, note: unparsable}
      - {a: "n/a", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: boolean-expected
    spec: {type: yesno, expected: true}
    cases:
      - {a: "sim", lang: pt, correct: true, note: correct}
      - {a: "Yes", correct: true, note: correct}
      - {a: "verdadeiro", lang: pt, correct: true, note: correct}
      - {a: "no", correct: false, note: wrong}
      - {a: "não", lang: pt, correct: false, note: wrong}
      - {a: "n", correct: false, note: wrong}
