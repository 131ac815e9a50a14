bank: flaky
title: {pt: Oráculo instável, en: Flaky oracle}
exercises:
  - id: flaky
    kind: toy
    title: {pt: Instável, en: Flaky}
    params:
      k: {int: [1, 6]}
    setup:
      p: "s + k"
      mode: flaky
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
  - id: broken
    kind: toy
    title: {pt: Com erro, en: Broken}
    params:
      k: {int: [1, 6]}
    setup:
      p: "s + k"
      mode: broken
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
  - id: impossible
    kind: toy
    title: {pt: Impossível, en: Impossible}
    params:
      a: {int: [1, 5]}
      b: {int: [1, 5]}
    constraints:
      - a + b > 20
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: "$p(s) = {{ p }}$"
