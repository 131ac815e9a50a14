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
  # issue 11: yes/no must be unambiguous
  - name: unambiguous
    spec: {type: yesno, expected: true}
    cases:
      - {a: "Sim, rejeita", lang: pt, correct: true, note: correct}
      - {a: "Yes, the integrator rejects it.", correct: true, note: correct}
      - {a: "sim e não", lang: pt, correct: false, note: unparsable, feedback_has: "sim ou não"}
      - {a: "yes and no", correct: false, note: unparsable, feedback_has: "yes or no"}
      - {a: "não sei", lang: pt, correct: false, note: unparsable}
      - {a: "no idea", correct: false, note: unparsable}
      - {a: "talvez", lang: pt, correct: false, note: unparsable}
      - {a: "depende dos ganhos", lang: pt, correct: false, note: unparsable}
      - {a: "I don't know", correct: false, note: unparsable}
      - {a: "maybe", correct: false, note: unparsable}
  - name: stability-question
    spec: {type: yesno, expected: false}
    cases:
      - {a: "instável", lang: pt, correct: true, note: correct}
      - {a: "Não, é instável (40 > 30)", lang: pt, correct: true, note: correct}
      - {a: "It is not stable.", correct: true, note: correct}
      - {a: "não sei", lang: pt, correct: false, note: unparsable, why: "starts with não but says nothing"}
      - {a: "é estável", lang: pt, correct: false, note: wrong}
