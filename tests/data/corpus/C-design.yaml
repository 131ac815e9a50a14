# PD/PID gains (assignments), characteristic polynomials and symbolic expressions, written as students write them.
# Corpus C (see README.md): labelled without reading the grader. The spec's title holds the prompt.
category: design
items:
  - id: C-design-001
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 16, Kd = 3
    accept: true
    why: right
  - id: C-design-002
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P=16; K_D=3
    accept: true
    why: right
  - id: C-design-003
    lang: en
    medium: notebook
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: kp=16 kd=3
    accept: true
    why: separated by a space only; one reading
  - id: C-design-004
    lang: en
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kd = 3, Kp = 16
    accept: true
    why: names in the other order
  - id: C-design-005
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P = 16
    accept: false
    why: K_D missing
  - id: C-design-006
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 3, Kd = 16
    accept: false
    why: swapped
  - id: C-design-007
    lang: en
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 16, Kd = 4
    accept: false
    why: K_D without subtracting the plant's damping
  - id: C-design-008
    lang: en
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp=4, Kd=3
    accept: false
    why: ω_n not squared
  - id: C-design-009
    lang: en
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: KP = 16 and KD = 3
    accept: true
    why: right
  - id: C-design-010
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P = 16,\ K_D = 3
    accept: true
    why: LaTeX spacing from the prompt
  - id: C-design-011
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: $K_P = 16$, $K_D = 3$
    accept: true
    why: LaTeX delimiters
  - id: C-design-012
    lang: en
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: 16, 3
    accept: false
    why: 'bare values: the prompt asks for named gains, and an unnamed pair can be read in either order'
  - id: C-design-013
    lang: pt
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P = 16; K_D = 3
    accept: true
    why: right
  - id: C-design-014
    lang: pt
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 16 e Kd = 3
    accept: true
    why: right
  - id: C-design-015
    lang: pt
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: KP=16, KD=3
    accept: true
    why: right
  - id: C-design-016
    lang: pt
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P = 16,0; K_D = 3,0
    accept: true
    why: right
  - id: C-design-017
    lang: pt
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 16; Kd = 3.
    accept: true
    why: trailing full stop
  - id: C-design-018
    lang: pt
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_D = 3; K_P = 16
    accept: true
    why: right
  - id: C-design-019
    lang: pt
    medium: moodle
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 16
    accept: false
    why: falta K_D
  - id: C-design-020
    lang: pt
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: Kp = 4² = 16; Kd = 2·0,5·4 − 1 = 3
    accept: true
    why: chains of equal values with the working
  - id: C-design-021
    lang: pt
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: 'Kp: 16, Kd: 3'
    accept: true
    why: colon instead of =
  - id: C-design-022
    lang: en
    medium: paper
    spec:
      id: c.des.notes
      type: assignments
      expected:
        K_P: '16'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      mistakes:
      - expected:
          K_P: '16'
          K_D: '4'
        note: mistake:kd-without-a1
        score: 0.5
        feedback:
          en: 'K_P is right, K_D is not: subtract the plant''s own damping.'
          pt: 'K_P está certo, K_D não: desconte o amortecimento da planta.'
      - expected:
          K_P: '4'
          K_D: '3'
        note: mistake:kp-not-squared
        score: 0.5
        feedback:
          en: 'K_D is right, K_P is not: the constant term is ω_n².'
          pt: 'K_D está certo, K_P não: o termo independente é ω_n².'
      - expected:
          K_P: '3'
          K_D: '16'
        note: mistake:swapped
        score: 0
        feedback:
          en: The values are swapped.
          pt: Os valores estão trocados.
      title: 'P(s) = 1/(s^2 + s), PD K(s) = K_P + K_D s, unity feedback; ζ = 1/2, ω_n = 4 rad/s: find K_P
        and K_D (answer as K_P = …, K_D = …).'
    answer: K_P = 16, K_D = 3, K_I = 0
    accept: true
    why: a PD has no integral gain; writing K_I = 0 says the same
  - id: C-design-023
    lang: en
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 10.5, Kd = 2
    accept: true
    why: right
  - id: C-design-024
    lang: pt
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: K_P = 10,5; K_D = 2
    accept: true
    why: right
  - id: C-design-025
    lang: pt
    medium: paper
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 10,5, Kd = 2
    accept: true
    why: '10,5 decimal comma, then comma-space separator: one reading'
  - id: C-design-026
    lang: en
    medium: paper
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 21/2, Kd = 2
    accept: true
    why: right
  - id: C-design-027
    lang: en
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 10, Kd = 2
    accept: false
    why: wrong
  - id: C-design-028
    lang: en
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 12.5, Kd = 2
    accept: false
    why: the plant's constant term 4 not subtracted
  - id: C-design-029
    lang: pt
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 10,5; Kd = 3
    accept: false
    why: the plant's s coefficient 2 not subtracted
  - id: C-design-030
    lang: pt
    medium: paper
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: Kp = 10,5 Kd = 2
    accept: true
    why: separated by a space only
  - id: C-design-031
    lang: pt
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: K_P = 10.5; K_D = 2.0
    accept: true
    why: right
  - id: C-design-032
    lang: en
    medium: moodle
    spec:
      id: c.des.general
      type: assignments
      expected:
        K_P: 21/2
        K_D: '2'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s + 4), PD controller; ζ = 0.6, ω_n = 5 rad/s: find K_P and K_D (answer
        as K_P = …; K_D = …).'
    answer: K_D = 2, K_P = 10.5
    accept: true
    why: right
  - id: C-design-033
    lang: en
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kp = 12, Kd = 3
    accept: true
    why: right
  - id: C-design-034
    lang: en
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: K_P=12; K_D=3
    accept: true
    why: right
  - id: C-design-035
    lang: en
    medium: notebook
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: kp=12 kd=3
    accept: true
    why: right
  - id: C-design-036
    lang: en
    medium: paper
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kd = 3, Kp = 12
    accept: true
    why: right
  - id: C-design-037
    lang: en
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kp = 12
    accept: false
    why: K_D missing
  - id: C-design-038
    lang: pt
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kd = 3
    accept: false
    why: K_P missing
  - id: C-design-039
    lang: pt
    medium: paper
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: KP = 12 e KD = 3
    accept: true
    why: right
  - id: C-design-040
    lang: pt
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kp=12;Kd=3
    accept: true
    why: right
  - id: C-design-041
    lang: en
    medium: moodle
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: K_p = 12, K_d = 3
    accept: true
    why: right
  - id: C-design-042
    lang: pt
    medium: paper
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: Kp = 2√3, Kd = 3
    accept: false
    why: ω_n not squared
  - id: C-design-043
    lang: pt
    medium: paper
    spec:
      id: c.des.twelve
      type: assignments
      expected:
        K_P: '12'
        K_D: '3'
      names:
      - K_P
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s), PD controller; ζ = √3/2, ω_n = 2√3 rad/s: find K_P and K_D (answer as
        K_P = …, K_D = …).'
    answer: 'K_P = 12

      K_D = 3'
    accept: true
    why: one per line
  - id: C-design-044
    lang: en
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp = 24, Ki = 32, Kd = 7
    accept: true
    why: right
  - id: C-design-045
    lang: en
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: K_P = 24; K_I = 32; K_D = 7
    accept: true
    why: right
  - id: C-design-046
    lang: en
    medium: paper
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp=24, Kd=7, Ki=32
    accept: true
    why: right
  - id: C-design-047
    lang: en
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp = 24, Ki = 7, Kd = 32
    accept: false
    why: K_I and K_D swapped
  - id: C-design-048
    lang: en
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp = 24, Kd = 7
    accept: false
    why: K_I missing
  - id: C-design-049
    lang: pt
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp = 24; Ki = 32; Kd = 7
    accept: true
    why: right
  - id: C-design-050
    lang: pt
    medium: paper
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: KI = 32, KP = 24, KD = 7
    accept: true
    why: right
  - id: C-design-051
    lang: pt
    medium: moodle
    spec:
      id: c.des.pid
      type: assignments
      expected:
        K_P: '24'
        K_I: '32'
        K_D: '7'
      names:
      - K_P
      - K_I
      - K_D
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 3
      title: 'P(s) = 1/(s^2 + s), PID K(s) = K_P + K_I/s + K_D s; closed-loop poles at -4 and -2 ± 2j: find
        K_P, K_I and K_D.'
    answer: Kp = 24; Ki = 32; Kd = 8
    accept: false
    why: the plant's own s^2 coefficient not subtracted
  - id: C-design-052
    lang: pt
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2 + 4s + 16
    accept: true
    why: right
  - id: C-design-053
    lang: en
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s² + 4s + 16
    accept: true
    why: right
  - id: C-design-054
    lang: en
    medium: notebook
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s**2 + 4*s + 16
    accept: true
    why: right
  - id: C-design-055
    lang: pt
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2+4s+16 = 0
    accept: true
    why: written as the characteristic equation
  - id: C-design-056
    lang: en
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: (s+2)^2 + 12
    accept: true
    why: same monic polynomial, completed square
  - id: C-design-057
    lang: pt
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: 2s^2 + 8s + 32
    accept: false
    why: the prompt asks for the monic polynomial
  - id: C-design-058
    lang: en
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2 + 4s + 4
    accept: false
    why: wrong
  - id: C-design-059
    lang: pt
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2 + 16s + 4
    accept: false
    why: coefficients swapped
  - id: C-design-060
    lang: pt
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2 + 4s + 16
    accept: true
    why: right
  - id: C-design-061
    lang: pt
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s² + 4·s + 16
    accept: true
    why: right
  - id: C-design-062
    lang: pt
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: 16 + 4s + s^2
    accept: true
    why: ascending powers
  - id: C-design-063
    lang: pt
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: s^2 + 2ζωn s + ωn^2
    accept: false
    why: the symbolic form, not the values
  - id: C-design-064
    lang: en
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: (s+2-2√3j)(s+2+2√3j)
    accept: true
    why: 'product of the root factors: the same polynomial'
  - id: C-design-065
    lang: pt
    medium: paper
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: Δ(s) = s^2 + 4s + 16
    accept: true
    why: right
  - id: C-design-066
    lang: pt
    medium: moodle
    spec:
      id: c.des.charpoly
      type: polynomial
      expected: s**2 + 4*s + 16
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: With the gains of (a), what is the closed-loop characteristic polynomial (monic, in s)?
    answer: S^2 + 4S + 16
    accept: true
    why: capital S
  - id: C-design-067
    lang: pt
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3 + 5s^2 + (6+K)s + 9K
    accept: true
    why: right
  - id: C-design-068
    lang: en
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3+5s^2+6s+Ks+9K
    accept: true
    why: right
  - id: C-design-069
    lang: pt
    medium: paper
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3 + 5s^2 + (6 + K)s + 9K = 0
    accept: true
    why: right
  - id: C-design-070
    lang: en
    medium: paper
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: 2s^3 + 10s^2 + (12+2K)s + 18K
    accept: true
    why: a constant multiple; the question accepts one
  - id: C-design-071
    lang: pt
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3 + 5s^2 + 6s + K
    accept: false
    why: the plant zero (s + 9) forgotten
  - id: C-design-072
    lang: en
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3+5s^2+(6+K)s+9
    accept: false
    why: K missing in the constant term
  - id: C-design-073
    lang: pt
    medium: paper
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s³ + 5s² + (6 + K)s + 9K
    accept: true
    why: right
  - id: C-design-074
    lang: pt
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3 + 5s^2 + (K+6)s + 9k
    accept: true
    why: lower-case k
  - id: C-design-075
    lang: pt
    medium: paper
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s(s+2)(s+3) + K(s+9)
    accept: false
    why: not in powers of s, as the prompt asks
  - id: C-design-076
    lang: pt
    medium: moodle
    spec:
      id: c.des.charK
      type: polynomial
      expected: K*s + 9*K + s**3 + 5*s**2 + 6*s
      variable: s
      names:
      - s
      - K
      aliases:
        k: K
      up_to_constant: true
      expanded: true  # added by the lead: the routh kind asks "in powers of s" with this key
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): write the closed-loop characteristic polynomial, 1 + K
        G(s) = 0, in powers of s.'
    answer: s^3 + 5s^2 + (6 − K)s − 9K
    accept: false
    why: positive-feedback sign
  - id: C-design-077
    lang: en
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: 1/Kp
    accept: true
    why: right
  - id: C-design-078
    lang: en
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: 1/kp
    accept: true
    why: right
  - id: C-design-079
    lang: en
    medium: paper
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: Kp^-1
    accept: true
    why: right
  - id: C-design-080
    lang: en
    medium: notebook
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: K_P**(-1)
    accept: true
    why: right
  - id: C-design-081
    lang: en
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: 1/(1+Kp)
    accept: false
    why: the step formula
  - id: C-design-082
    lang: pt
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: 1/Kd
    accept: false
    why: wrong
  - id: C-design-083
    lang: pt
    medium: paper
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: e_ss = 1/K_P
    accept: true
    why: right
  - id: C-design-084
    lang: pt
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: 1/K_P
    accept: true
    why: right
  - id: C-design-085
    lang: en
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: \frac{1}{K_P}
    accept: true
    why: right
  - id: C-design-086
    lang: pt
    medium: moodle
    spec:
      id: c.des.ess
      type: expression
      expected: 1/K_P
      names:
      - K_D
      - K_P
      - s
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      rtol: 0.001
      points: 2
      title: 'P(s) = 2/(s^2 + 2 s), PD controller: steady-state error e_ss to a unit ramp (assuming a stable
        loop)?'
    answer: Kp
    accept: false
    why: that is K_v, not e_ss
  - id: C-design-087
    lang: en
    medium: paper
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: (2ζωn - 3)/ωn²
    accept: true
    why: right
  - id: C-design-088
    lang: en
    medium: notebook
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: (2*zeta*omega_n - 3)/omega_n**2
    accept: true
    why: right
  - id: C-design-089
    lang: en
    medium: paper
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: 2ζ/ωn - 3/ωn^2
    accept: true
    why: split into two terms
  - id: C-design-090
    lang: en
    medium: moodle
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: 2ζ/ωn
    accept: false
    why: the plant's s coefficient 3 forgotten
  - id: C-design-091
    lang: en
    medium: moodle
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: (2 zeta wn - 3)/wn^2
    accept: true
    why: spelled-out zeta, wn for ω_n
  - id: C-design-092
    lang: pt
    medium: paper
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: (2ζω_n − 3)/ω_n²
    accept: true
    why: right
  - id: C-design-093
    lang: pt
    medium: moodle
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: ωn²/(2ζωn − 3)
    accept: false
    why: inverted
  - id: C-design-094
    lang: pt
    medium: paper
    spec:
      id: c.des.alpha
      type: expression
      expected: (2*omega_n*zeta - 3)/omega_n**2
      names:
      - zeta
      - omega_n
      rtol: 0.001
      points: 1
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD design for ζ and ω_n: writing T(s) = β T_m(s) + s α T_m(s), what
        is α?'
    answer: (2ξωn−3)/ωn²
    accept: true
    why: ξ for ζ, a common spelling in Brazil
  - id: C-design-095
    lang: en
    medium: moodle
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: -Ki/Kp
    accept: true
    why: right
  - id: C-design-096
    lang: en
    medium: paper
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: s = -KI/KP
    accept: true
    why: right
  - id: C-design-097
    lang: en
    medium: moodle
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: -Kp/Ki
    accept: false
    why: inverted
  - id: C-design-098
    lang: pt
    medium: moodle
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: Ki/Kp
    accept: false
    why: wrong sign
  - id: C-design-099
    lang: pt
    medium: paper
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: −K_I/K_P
    accept: true
    why: right
  - id: C-design-100
    lang: pt
    medium: moodle
    spec:
      id: c.des.zero
      type: expression
      expected: -K_I/K_P
      names:
      - K_I
      - K_P
      - omega_n
      - s
      - zeta
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KI: K_I
        Ki: K_I
        K_i: K_I
        kI: K_I
        k_I: K_I
        ki: K_I
        k_i: K_I
      rtol: 0.001
      points: 1
      title: 'PI controller K(s) = K_P + K_I/s: where is the zero the controller adds?'
    answer: -(Ki/Kp)
    accept: true
    why: right
  - id: C-design-101
    lang: en
    medium: paper
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: K_P = ωn² − 5, K_D = 2ζωn − 3
    accept: true
    why: right
  - id: C-design-102
    lang: en
    medium: moodle
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: Kp = wn^2 - 5, Kd = 2*zeta*wn - 3
    accept: true
    why: right
  - id: C-design-103
    lang: pt
    medium: paper
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: K_P = ω_n² − 5; K_D = 2ζω_n − 3
    accept: true
    why: right
  - id: C-design-104
    lang: en
    medium: moodle
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: Kp = ωn^2, Kd = 2ζωn
    accept: false
    why: the notes' formula for another plant
  - id: C-design-105
    lang: pt
    medium: moodle
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: Kp = ωn − 5; Kd = 2ζωn − 3
    accept: false
    why: ω_n not squared
  - id: C-design-106
    lang: pt
    medium: moodle
    spec:
      id: c.des.symgains
      type: assignments
      expected:
        K_P: omega_n**2 - 5
        K_D: 2*omega_n*zeta - 3
      names:
      - K_P
      - K_D
      - zeta
      - omega_n
      aliases:
        KP: K_P
        Kp: K_P
        K_p: K_P
        kP: K_P
        k_P: K_P
        kp: K_P
        k_p: K_P
        KD: K_D
        Kd: K_D
        K_d: K_D
        kD: K_D
        k_D: K_D
        kd: K_D
        k_d: K_D
      partial:
        each: 1.0
      rtol: 0.001
      points: 2
      title: 'P(s) = 1/(s^2 + 3 s + 5), PD: K_P and K_D in terms of ζ and ω_n?'
    answer: Kd = 2ζωn - 3; Kp = ωn² - 5
    accept: true
    why: right
  - id: C-design-107
    lang: en
    medium: paper
    spec:
      id: c.des.desired
      type: polynomial
      expected: s**3 + 8*s**2 + 24*s + 32
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'Closed-loop poles wanted at -4 and -2 ± 2j: what is the desired characteristic polynomial
        (monic)?'
    answer: (s+4)(s^2+4s+8)
    accept: true
    why: 'factored: the same monic polynomial; the prompt does not ask for powers of s'
  - id: C-design-108
    lang: en
    medium: moodle
    spec:
      id: c.des.desired
      type: polynomial
      expected: s**3 + 8*s**2 + 24*s + 32
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'Closed-loop poles wanted at -4 and -2 ± 2j: what is the desired characteristic polynomial
        (monic)?'
    answer: s^3 + 8s^2 + 24s + 32
    accept: true
    why: right
  - id: C-design-109
    lang: pt
    medium: paper
    spec:
      id: c.des.desired
      type: polynomial
      expected: s**3 + 8*s**2 + 24*s + 32
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'Closed-loop poles wanted at -4 and -2 ± 2j: what is the desired characteristic polynomial
        (monic)?'
    answer: (s+4)((s+2)^2+4)
    accept: true
    why: right
  - id: C-design-110
    lang: pt
    medium: moodle
    spec:
      id: c.des.desired
      type: polynomial
      expected: s**3 + 8*s**2 + 24*s + 32
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'Closed-loop poles wanted at -4 and -2 ± 2j: what is the desired characteristic polynomial
        (monic)?'
    answer: s^3 + 8s^2 + 24s + 16
    accept: false
    why: wrong
  - id: C-design-111
    lang: pt
    medium: moodle
    spec:
      id: c.des.desired
      type: polynomial
      expected: s**3 + 8*s**2 + 24*s + 32
      variable: s
      names:
      - s
      rtol: 0.001
      points: 1
      title: 'Closed-loop poles wanted at -4 and -2 ± 2j: what is the desired characteristic polynomial
        (monic)?'
    answer: s³ + 8s² + 24s + 32
    accept: true
    why: right
