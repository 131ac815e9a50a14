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
      - {a: "d", correct: false, note: unparsable, feedback_has: "a (stable); b (marginally stable); c (unstable)"}
      - {a: "maybe", correct: false, note: unparsable}
      - {a: "", correct: false, note: unparsable}
  - name: options-as-object
    spec: {type: choice, expected: "P", options: {P: "P", PI: "PI", PD: "PD", PID: "PID"}}
    cases:
      - {a: "P", correct: true, note: correct}
      - {a: "p", correct: true, note: correct}
      - {a: "PI", correct: false, note: wrong}
      - {a: "pid", correct: false, note: wrong}
  # issue 11: the words of the labels and the usual phrasings, in both languages
  - name: special-case-words
    spec:
      type: choice
      expected: c
      options:
        - {id: a, label: {pt: "nenhum caso especial", en: "no special case"}}
        - {id: b, label: {pt: "caso especial I (zero na primeira coluna)", en: "special case I (a zero in the first column)"}}
        - {id: c, label: {pt: "caso especial II (linha de zeros)", en: "special case II (a row of zeros)"}}
    cases:
      - {a: "caso II", lang: pt, correct: true, note: correct}
      - {a: "caso especial 2", lang: pt, correct: true, note: correct}
      - {a: "linha de zeros", lang: pt, correct: true, note: correct}
      - {a: "alternativa c", lang: pt, correct: true, note: correct}
      - {a: "c) caso especial II: a linha s^1 é nula", lang: pt, correct: true, note: correct}
      - {a: "\\text{caso II}", lang: pt, correct: true, note: correct}
      - {a: "row of zeros", correct: true, note: correct}
      - {a: "case 2", correct: true, note: correct}
      - {a: "Case II (row of zeros at s^1)", correct: true, note: correct}
      - {a: "zero na primeira coluna", lang: pt, correct: false, note: wrong}
      - {a: "b ou c", lang: pt, correct: false, note: unparsable, feedback_has: "mais de uma opção"}
      - {a: "I and II", correct: false, note: unparsable}
      - {a: "caso", lang: pt, correct: false, note: unparsable, feedback_has: "c (caso especial II (linha de zeros))"}
      - {a: "case", correct: false, note: unparsable, feedback_has: "c (special case II (a row of zeros))"}
      - {a: "b) linha de zeros", lang: pt, correct: false, note: unparsable, why: "id and label disagree"}
  - name: verdict-sentences
    spec:
      type: choice
      expected: marginal
      options:
        - {id: stable, label: {pt: "estável", en: "stable"}}
        - {id: marginal, label: {pt: "marginalmente estável", en: "marginally stable"}}
        - {id: unstable, label: {pt: "instável", en: "unstable"}}
    cases:
      - {a: "O sistema é marginalmente estável", lang: pt, correct: true, note: correct}
      - {a: "The system is marginally stable.", correct: true, note: correct}
      - {a: "não é estável", lang: pt, correct: false, note: unparsable, why: "marginal or unstable"}
      - {a: "not stable", correct: false, note: unparsable}
      - {a: "estável ou marginalmente estável", lang: pt, correct: false, note: unparsable}
      - {a: "Instável (1 raiz no semiplano direito)", lang: pt, correct: false, note: wrong}
  - name: controller-words
    spec:
      type: choice
      expected: b
      options:
        - {id: a, label: {pt: "controlador P", en: "P controller"}}
        - {id: b, label: {pt: "controlador PI", en: "PI controller"}}
        - {id: c, label: {pt: "controlador PD", en: "PD controller"}}
        - {id: d, label: {pt: "controlador PID", en: "PID controller"}}
    cases:
      - {a: "controlador PI", lang: pt, correct: true, note: correct}
      - {a: "PI", correct: true, note: correct}
      - {a: "proporcional-integral", lang: pt, correct: true, note: correct}
      - {a: "proportional-integral", correct: true, note: correct}
      - {a: "PID", correct: false, note: wrong}
      - {a: "PI ou PID", lang: pt, correct: false, note: unparsable}
