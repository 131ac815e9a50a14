# Transfer functions (closed loop, controller, loop G(s)H(s)), written as students write them.
# Corpus C (see README.md): labelled without reading the grader. The spec's title holds the prompt.
category: tf
items:
  - id: C-tf-001
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s+10)
    accept: true
    why: right
  - id: C-tf-002
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s²+3s+10)
    accept: true
    why: superscript square
  - id: C-tf-003
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: T(s) = 10/(s^2 + 3s + 10)
    accept: true
    why: '''T(s) ='' before the answer'
  - id: C-tf-004
    lang: en
    medium: notebook
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s**2+3*s+10)
    accept: true
    why: Python syntax
  - id: C-tf-005
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s(s+3)+10)
    accept: true
    why: denominator not expanded, same function
  - id: C-tf-006
    lang: en
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s+10).
    accept: true
    why: trailing full stop
  - id: C-tf-007
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10 / (s^2 + 3 s + 10)
    accept: true
    why: spaces
  - id: C-tf-008
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 20/(2s^2+6s+20)
    accept: true
    why: 'numerator and denominator times 2: the same function'
  - id: C-tf-009
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/s^2+3s+10
    accept: false
    why: without parentheses this is 10/s^2 + 3s + 10, one reading and a different function
  - id: C-tf-010
    lang: en
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: (s^2+3s+10)/10
    accept: false
    why: numerator and denominator swapped
  - id: C-tf-011
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s)
    accept: false
    why: open-loop G(s)
  - id: C-tf-012
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s-10)
    accept: false
    why: positive feedback
  - id: C-tf-013
    lang: en
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: \frac{10}{s^2+3s+10}
    accept: true
    why: LaTeX
  - id: C-tf-014
    lang: en
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: $\frac{10}{s^{2}+3s+10}$
    accept: true
    why: LaTeX with delimiters and braced exponent
  - id: C-tf-015
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 1/(0.1s^2+0.3s+1)
    accept: true
    why: normalized to a unit constant term; exact decimals
  - id: C-tf-016
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/((s+1.5)^2+7.75)
    accept: true
    why: 'completed square: (s + 1.5)^2 + 7.75 = s^2 + 3s + 10'
  - id: C-tf-017
    lang: en
    medium: notebook
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10*(s**2 + 3*s + 10)**-1
    accept: true
    why: negative power
  - id: C-tf-018
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: Y(s)/R(s) = 10/(s^2+3s+10)
    accept: true
    why: right
  - id: C-tf-019
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: (10/(s(s+3)))/(1+10/(s(s+3)))
    accept: true
    why: G/(1+G) not simplified, but it is the right function and the prompt does not ask for lowest terms
  - id: C-tf-020
    lang: en
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10s(s+3)/(s(s+3)(s^2+3s+10))
    accept: true
    why: an uncancelled common factor s(s+3); the prompt does not ask for lowest terms and the function
      is the same
  - id: C-tf-021
    lang: en
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 12/(s^2+3s+12)
    accept: false
    why: wrong gain
  - id: C-tf-022
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s+10)
    accept: true
    why: right
  - id: C-tf-023
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: T(s) = 10/(s² + 3s + 10)
    accept: true
    why: right
  - id: C-tf-024
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 1/(0,1s^2+0,3s+1)
    accept: true
    why: decimal commas, same function
  - id: C-tf-025
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3*s+10)
    accept: true
    why: right
  - id: C-tf-026
    lang: pt
    medium: notebook
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s**2 + 3*s + 10)
    accept: true
    why: right
  - id: C-tf-027
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: (s^2+3s)/(s^2+3s+10)
    accept: false
    why: E/R, not Y/R
  - id: C-tf-028
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s+10) (malha fechada)
    accept: true
    why: remark in parentheses after the answer
  - id: C-tf-029
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2 + 10 + 3s)
    accept: true
    why: terms in another order
  - id: C-tf-030
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2+3s+1)
    accept: false
    why: wrong constant term
  - id: C-tf-031
    lang: pt
    medium: paper
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(s^2-3s+10)
    accept: false
    why: wrong sign of the s term
  - id: C-tf-032
    lang: pt
    medium: moodle
    spec:
      id: c.tf.closed
      type: tf
      expected: 10/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 2
      title: 'G(s) = 10/(s (s + 3)) in negative unity feedback: what is the closed-loop transfer function
        T(s) = Y(s)/R(s)?'
      mistakes:
      - expected: 10/(s**2 + 3*s)
        note: mistake:open-loop
        score: 0
        feedback:
          en: This is the forward path G(s); T = G/(1 + G).
          pt: Este é o ramo direto G(s); T = G/(1 + G).
      - expected: 10/(s**2 + 3*s - 10)
        note: mistake:positive-feedback
        score: 0
        feedback:
          en: 'Wrong sign: the feedback is negative.'
          pt: 'Sinal errado: a realimentação é negativa.'
      - expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
        note: mistake:error-tf
        score: 0
        feedback:
          en: That is E/R = 1/(1 + G).
          pt: Essa é E/R = 1/(1 + G).
    answer: 10/(S^2+3S+10)
    accept: true
    why: 'capital S for s on a typed answer: nothing else it could mean'
  - id: C-tf-033
    lang: en
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 16 + 3s
    accept: true
    why: right
  - id: C-tf-034
    lang: en
    medium: moodle
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3s+16
    accept: true
    why: right
  - id: C-tf-035
    lang: en
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: K(s) = 16 + 3s
    accept: true
    why: right
  - id: C-tf-036
    lang: en
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3(s+16/3)
    accept: true
    why: factored
  - id: C-tf-037
    lang: en
    medium: moodle
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3 + 16s
    accept: false
    why: gains swapped
  - id: C-tf-038
    lang: pt
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3s + 16
    accept: true
    why: right
  - id: C-tf-039
    lang: pt
    medium: moodle
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 16+3*s
    accept: true
    why: right
  - id: C-tf-040
    lang: pt
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3·s + 16
    accept: true
    why: middle dot for multiplication
  - id: C-tf-041
    lang: pt
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 3×s + 16
    accept: true
    why: × for multiplication
  - id: C-tf-042
    lang: pt
    medium: moodle
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 16 + 3 s
    accept: true
    why: right
  - id: C-tf-043
    lang: pt
    medium: paper
    spec:
      id: c.tf.pd
      type: tf
      expected: 3*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With K_P = 16 and K_D = 3 found in (a), write the PD controller K(s) = K_P + K_D s.
    answer: 16 + 3/s
    accept: false
    why: that is a PI shape, K_D s is asked
  - id: C-tf-044
    lang: en
    medium: paper
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/((s+2)(s+5))
    accept: true
    why: factored
  - id: C-tf-045
    lang: en
    medium: moodle
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/(s^2+7s+10)
    accept: true
    why: expanded
  - id: C-tf-046
    lang: en
    medium: paper
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: G(s)H(s) = 10/((s+2)(s+5))
    accept: true
    why: right
  - id: C-tf-047
    lang: en
    medium: notebook
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/((s + 2)*(s + 5))
    accept: true
    why: right
  - id: C-tf-048
    lang: en
    medium: moodle
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/(s^2+7s+7)
    accept: false
    why: wrong constant term
  - id: C-tf-049
    lang: en
    medium: moodle
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 7/(s^2+7s+10)
    accept: false
    why: wrong gain
  - id: C-tf-050
    lang: pt
    medium: paper
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/((s+2)·(s+5))
    accept: true
    why: right
  - id: C-tf-051
    lang: pt
    medium: moodle
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/(s²+7s+10)
    accept: true
    why: right
  - id: C-tf-052
    lang: pt
    medium: paper
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 2/(s+2) · 5/(s+5)
    accept: true
    why: 'product of the two blocks, not multiplied out: the same function'
  - id: C-tf-053
    lang: pt
    medium: paper
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: (s^2+7s+10)/10
    accept: false
    why: swapped
  - id: C-tf-054
    lang: pt
    medium: moodle
    spec:
      id: c.tf.loop
      type: tf
      expected: 10/(s**2 + 7*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 2/(s + 2), H(s) = 5/(s + 5): what is the loop transfer function G(s)H(s)?'
    answer: 10/(s+2)(s+5)
    accept: false
    why: 'two readings: 10/((s+2)(s+5)) or (10/(s+2))·(s+5)'
  - id: C-tf-055
    lang: en
    medium: paper
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: 3/s
    accept: true
    why: right
  - id: C-tf-056
    lang: en
    medium: paper
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: 3(s+2)/(s(s+2))
    accept: true
    why: uncancelled common factor; the prompt does not ask to keep or cancel it, the function is equal
  - id: C-tf-057
    lang: en
    medium: moodle
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: (3s+6)/(s^2+2s)
    accept: true
    why: multiplied out, equal function
  - id: C-tf-058
    lang: pt
    medium: paper
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: 3/s
    accept: true
    why: right
  - id: C-tf-059
    lang: pt
    medium: moodle
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: (3s+6)/(s(s+2))
    accept: true
    why: equal function, factor kept
  - id: C-tf-060
    lang: pt
    medium: paper
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: 3s
    accept: false
    why: inverted
  - id: C-tf-061
    lang: pt
    medium: moodle
    spec:
      id: c.tf.pi-allow
      type: tf
      expected: 3/s
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): what is the forward-path transfer function G(s) = K(s)P(s)?'
    answer: 6/s
    accept: false
    why: wrong gain
  - id: C-tf-062
    lang: en
    medium: paper
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: (3s+6)/(s^2+2s)
    accept: true
    why: right
  - id: C-tf-063
    lang: en
    medium: paper
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: 3(s+2)/(s(s+2))
    accept: true
    why: the pair (s+2) kept visible as asked
  - id: C-tf-064
    lang: en
    medium: moodle
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: 3/s
    accept: false
    why: the prompt asks NOT to cancel the controller zero against the plant pole
  - id: C-tf-065
    lang: pt
    medium: paper
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: (3s+6)/(s(s+2))
    accept: true
    why: right
  - id: C-tf-066
    lang: pt
    medium: moodle
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: (3*s+6)/(s^2+2*s)
    accept: true
    why: right
  - id: C-tf-067
    lang: pt
    medium: paper
    spec:
      id: c.tf.pi-keep
      type: tf
      expected: (3*s + 6)/(s**2 + 2*s)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: 'K(s) = 3 + 6/s, P(s) = 1/(s + 2): write G(s) = K(s)P(s) as a ratio of polynomials WITHOUT
        cancelling the controller zero against the plant pole (the cancellation must stay visible).'
    answer: 3/s
    accept: false
    why: cancelou o par polo-zero, contra o enunciado
  - id: C-tf-068
    lang: en
    medium: paper
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: 1/(s+2)
    accept: true
    why: right
  - id: C-tf-069
    lang: en
    medium: moodle
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: (s+1)/(s^2+3s+2)
    accept: false
    why: not simplified, and the prompt asks for lowest terms
  - id: C-tf-070
    lang: en
    medium: paper
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: (s+1)/((s+1)(s+2))
    accept: false
    why: factored but the common factor (s+1) not cancelled, as the prompt asks
  - id: C-tf-071
    lang: pt
    medium: paper
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: 1/(2+s)
    accept: true
    why: right
  - id: C-tf-072
    lang: pt
    medium: moodle
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: 1/(s+1)
    accept: false
    why: cancelled the wrong factor
  - id: C-tf-073
    lang: pt
    medium: paper
    spec:
      id: c.tf.simplify
      type: tf
      expected: 1/(s + 2)
      variable: s
      names:
      - s
      cancellation: forbid
      rtol: 0.001
      points: 1
      title: Simplify T(s) = (s + 1)/(s^2 + 3 s + 2) completely, cancelling every common factor (lowest
        terms).
    answer: T(s) = 1/(s + 2)
    accept: true
    why: right
  - id: C-tf-074
    lang: en
    medium: paper
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: 2(Kd s + Kp)/(s^2 + (2+2Kd)s + 2Kp)
    accept: true
    why: Kd, Kp spellings
  - id: C-tf-075
    lang: en
    medium: moodle
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (2K_D s + 2K_P)/(s^2 + (2 + 2K_D)s + 2K_P)
    accept: true
    why: right
  - id: C-tf-076
    lang: en
    medium: notebook
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (2*K_D*s + 2*K_P)/(s**2 + (2 + 2*K_D)*s + 2*K_P)
    accept: true
    why: right
  - id: C-tf-077
    lang: en
    medium: paper
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (2K_D s + 2K_P)/(s^2 + 2s)
    accept: false
    why: open loop
  - id: C-tf-078
    lang: pt
    medium: paper
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: 2(K_P + K_D s)/(s^2 + 2(1+K_D)s + 2K_P)
    accept: true
    why: right
  - id: C-tf-079
    lang: pt
    medium: moodle
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (2*Kd*s+2*Kp)/(s^2+(2+2*Kd)*s+2*Kp)
    accept: true
    why: right
  - id: C-tf-080
    lang: pt
    medium: paper
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (2K_P s + 2K_D)/(s^2 + (2+2K_D)s + 2K_P)
    accept: false
    why: K_P and K_D swapped in the numerator
  - id: C-tf-081
    lang: pt
    medium: moodle
    spec:
      id: c.tf.sym
      type: tf
      expected: (2*K_D*s + 2*K_P)/(2*K_P + s**2 + s*(2*K_D + 2))
      variable: s
      names:
      - K_D
      - K_P
      - s
      rtol: 0.001
      points: 1
      title: 'P(s) = 2/(s^2 + 2 s), PD controller K(s) = K_P + K_D s, unity feedback: T(s) = Y(s)/R(s)?'
    answer: (K_D s + K_P)/(s^2 + (1+K_D)s + K_P)
    accept: false
    why: plant gain 2 dropped
  - id: C-tf-082
    lang: en
    medium: paper
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: (25s+50)/(2s(s+25))
    accept: true
    why: right
  - id: C-tf-083
    lang: en
    medium: moodle
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: 25(s+2)/(2s^2+50s)
    accept: true
    why: right
  - id: C-tf-084
    lang: en
    medium: paper
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: 12.5(s+2)/(s(s+25))
    accept: true
    why: exact decimal 12.5 = 25/2
  - id: C-tf-085
    lang: en
    medium: moodle
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: (2s^2+50s)/(25s+50)
    accept: false
    why: 'inverted: 1/H'
  - id: C-tf-086
    lang: pt
    medium: paper
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: 12,5(s+2)/(s(s+25))
    accept: true
    why: decimal comma
  - id: C-tf-087
    lang: pt
    medium: moodle
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: F(s) = H(s) = (25s+50)/(2s(s+25))
    accept: true
    why: chain of equal expressions
  - id: C-tf-088
    lang: pt
    medium: paper
    spec:
      id: c.tf.prefilter
      type: tf
      expected: (25*s + 50)/(2*s**2 + 50*s)
      variable: s
      names:
      - s
      points: 2
      title: 'H(s) = (25 s + 50)/(2 s (s + 25)): which prefilter F(s) makes Y/R^ = Z/R? (F = H)'
    answer: '1'
    accept: false
    why: F = 1 is the setup of the question, not the prefilter asked
  - id: C-tf-089
    lang: en
    medium: paper
    spec:
      id: c.tf.error
      type: tf
      expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 10/(s (s + 3)), unity feedback: write E(s)/R(s).'
    answer: (s^2+3s)/(s^2+3s+10)
    accept: true
    why: right
  - id: C-tf-090
    lang: en
    medium: moodle
    spec:
      id: c.tf.error
      type: tf
      expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 10/(s (s + 3)), unity feedback: write E(s)/R(s).'
    answer: s(s+3)/(s^2+3s+10)
    accept: true
    why: right
  - id: C-tf-091
    lang: en
    medium: paper
    spec:
      id: c.tf.error
      type: tf
      expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 10/(s (s + 3)), unity feedback: write E(s)/R(s).'
    answer: 1/(1+10/(s(s+3)))
    accept: true
    why: 1/(1 + G) not simplified, equal function
  - id: C-tf-092
    lang: pt
    medium: paper
    spec:
      id: c.tf.error
      type: tf
      expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 10/(s (s + 3)), unity feedback: write E(s)/R(s).'
    answer: E/R = s(s+3)/(s²+3s+10)
    accept: true
    why: right
  - id: C-tf-093
    lang: pt
    medium: moodle
    spec:
      id: c.tf.error
      type: tf
      expected: (s**2 + 3*s)/(s**2 + 3*s + 10)
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'G(s) = 10/(s (s + 3)), unity feedback: write E(s)/R(s).'
    answer: 10/(s^2+3s+10)
    accept: false
    why: Y/R, not E/R
