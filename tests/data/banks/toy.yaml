# A bank for the tests: every feature of the format, on the test-only kind "toy".
bank: toy
title: {pt: Banco de teste, en: Test bank}
languages: [pt, en]

exercises:
  - id: linear
    kind: toy
    title: {pt: Raiz de um polinômio, en: Root of a polynomial}
    params:
      a: {int: [1, 9]}
      b: {int: [2, 6], step: 2, exclude: [4]}
      c: {rational: ["1/2", 3], step: 1/2}
      d: {choice: [1, 3, "5/2"]}
      e: {value: a + b}
      f: 7
    constraints:
      - a != b
      - a*b < 40
    setup:
      p: "b*s + a"
    filters:
      max_denominator: 6
      positive: [total]
    questions:
      root: 2
      total: {points: 1, prompt: {pt: "Some os parâmetros de ${{ p }}$.", en: "Add up the parameters of ${{ p }}$."}}
    statement:
      pt: |
        Seja $p(s) = {{ p }}$, com $a = {{ params.a }}$ e $c = {{ params.c }}$ ({{ word }}).
      en: |
        Let $p(s) = {{ p }}$, with $a = {{ params.a }}$ and $c = {{ params.c }}$ ({{ word }}).

  - id: odd
    kind: toy
    title: {pt: Raiz ímpar, en: Odd root}
    params:
      k: {int: [1, 30]}
    setup:
      p: "s + k"
      mode: plain
    filters:
      odd_root: true
    questions:
      root: 1
      poly: 1
    statement:
      pt: "Seja $p(s) = {{ p }}$."
      en: "Let $p(s) = {{ p }}$."

  - id: small
    kind: toy
    title: {pt: Poucas variantes, en: Few variants}
    params:
      k: {choice: [1, 2, 3]}
    setup:
      p: "s + k"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
