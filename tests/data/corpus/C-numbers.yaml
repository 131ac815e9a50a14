# Numbers: Kp/Kv/Ka, e_ss, critical gains, frequencies, overshoot, times, written as students write them.
# Corpus C (see README.md): labelled without reading the grader. The spec's title holds the prompt.
category: numbers
items:
  - id: C-numbers-001
    lang: pt
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: '1.25'
    accept: true
    why: right
  - id: C-numbers-002
    lang: en
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 5/4
    accept: true
    why: right
  - id: C-numbers-003
    lang: en
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: Kv = 5/4 = 1.25
    accept: true
    why: a chain of equal values
  - id: C-numbers-004
    lang: pt
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: '1.3'
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-005
    lang: en
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: '1.250'
    accept: true
    why: right
  - id: C-numbers-006
    lang: en
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 1.25 s⁻¹
    accept: true
    why: K_v has the unit 1/s; the value is right
  - id: C-numbers-007
    lang: en
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 1,25
    accept: true
    why: a decimal comma on the English sheet; 1,25 is no thousands grouping, one reading
  - id: C-numbers-008
    lang: en
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 1,250
    accept: false
    why: 'two readings in English: 1250 (thousands) or 1.25'
  - id: C-numbers-009
    lang: en
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: Kv = 5/2 = 2.5
    accept: false
    why: wrong value
  - id: C-numbers-010
    lang: en
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: Kv = 5/4 = 1.3
    accept: true
    why: 'the exact value 5/4 followed by its 2-figure rounding 1.3 (1.25 rounds half up to 1.3): one value,
      not two readings; the exact form is given'
  - id: C-numbers-011
    lang: pt
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 1,25
    accept: true
    why: right
  - id: C-numbers-012
    lang: pt
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 5/4
    accept: true
    why: right
  - id: C-numbers-013
    lang: pt
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: Kv = 1,25
    accept: true
    why: right
  - id: C-numbers-014
    lang: pt
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: '1.25'
    accept: true
    why: decimal point on the pt sheet
  - id: C-numbers-015
    lang: pt
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: 0,8
    accept: false
    why: that is e_ss = 1/K_v
  - id: C-numbers-016
    lang: pt
    medium: paper
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: Kv=5/4=1,25
    accept: true
    why: right
  - id: C-numbers-017
    lang: pt
    medium: moodle
    spec:
      id: c.num.kv
      type: number
      expected: 5/4
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: velocity error constant K_v? (give 3 significant
        figures)'
    answer: K_v = 1,25.
    accept: true
    why: trailing full stop
  - id: C-numbers-018
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: '0.8'
    accept: true
    why: 0.8 is exactly 4/5
  - id: C-numbers-019
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 4/5
    accept: true
    why: right
  - id: C-numbers-020
    lang: en
    medium: paper
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: e_ss = 0.8
    accept: true
    why: right
  - id: C-numbers-021
    lang: en
    medium: paper
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 1/Kv = 0.8
    accept: true
    why: formula then its value
  - id: C-numbers-022
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: '0.800'
    accept: true
    why: right
  - id: C-numbers-023
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 0,8
    accept: true
    why: right
  - id: C-numbers-024
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 0,80
    accept: true
    why: right
  - id: C-numbers-025
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 4/5
    accept: true
    why: right
  - id: C-numbers-026
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: 1,25
    accept: false
    why: K_v, not e_ss
  - id: C-numbers-027
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-ramp
      type: number
      expected: 4/5
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: steady-state error to a unit ramp? (give
        3 significant figures)'
    answer: '0'
    accept: false
    why: type 1 follows a ramp with a finite error, not zero
  - id: C-numbers-028
    lang: pt
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: ∞
    accept: true
    why: right
  - id: C-numbers-029
    lang: en
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: inf
    accept: true
    why: right
  - id: C-numbers-030
    lang: pt
    medium: paper
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: infinito
    accept: true
    why: right
  - id: C-numbers-031
    lang: en
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: oo
    accept: true
    why: right
  - id: C-numbers-032
    lang: en
    medium: paper
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: Kp = ∞
    accept: true
    why: right
  - id: C-numbers-033
    lang: en
    medium: paper
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: infinity
    accept: true
    why: right
  - id: C-numbers-034
    lang: pt
    medium: paper
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: +∞
    accept: true
    why: right
  - id: C-numbers-035
    lang: en
    medium: paper
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: ∞ (type 1)
    accept: true
    why: remark in parentheses
  - id: C-numbers-036
    lang: pt
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: '0'
    accept: false
    why: wrong
  - id: C-numbers-037
    lang: en
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: '1.25'
    accept: false
    why: that is K_v
  - id: C-numbers-038
    lang: pt
    medium: moodle
    spec:
      id: c.num.kp-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: position error constant K_p? (write oo
        or ∞ for infinity)'
    answer: Kp = infinito
    accept: true
    why: right
  - id: C-numbers-039
    lang: pt
    medium: moodle
    spec:
      id: c.num.ka
      type: number
      expected: '0'
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: acceleration error constant K_a?'
    answer: '0'
    accept: true
    why: right
  - id: C-numbers-040
    lang: en
    medium: paper
    spec:
      id: c.num.ka
      type: number
      expected: '0'
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: acceleration error constant K_a?'
    answer: Ka = 0
    accept: true
    why: right
  - id: C-numbers-041
    lang: pt
    medium: paper
    spec:
      id: c.num.ka
      type: number
      expected: '0'
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: acceleration error constant K_a?'
    answer: zero
    accept: true
    why: the word
  - id: C-numbers-042
    lang: pt
    medium: moodle
    spec:
      id: c.num.ka
      type: number
      expected: '0'
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: acceleration error constant K_a?'
    answer: 0,0
    accept: true
    why: right
  - id: C-numbers-043
    lang: en
    medium: moodle
    spec:
      id: c.num.ka
      type: number
      expected: '0'
      points: 1
      title: 'G(s) = 5(s + 3)/(s (s + 2)(s + 6)), unity feedback: acceleration error constant K_a?'
    answer: ∞
    accept: false
    why: wrong
  - id: C-numbers-044
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 2/7
    accept: true
    why: right
  - id: C-numbers-045
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: '0.286'
    accept: true
    why: right
  - id: C-numbers-046
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 0,286
    accept: true
    why: right
  - id: C-numbers-047
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: '0.2857'
    accept: true
    why: right
  - id: C-numbers-048
    lang: en
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 1/(1+5/2)
    accept: true
    why: exact, unsimplified
  - id: C-numbers-049
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 1/(1+2,5)
    accept: true
    why: exact, unsimplified, decimal comma
  - id: C-numbers-050
    lang: en
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 1/(1 + Kp) = 0.286
    accept: true
    why: formula then the value
  - id: C-numbers-051
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: '0.29'
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-052
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: '0.285'
    accept: false
    why: 'wrongly truncated: 0.2857 rounds to 0.286; 0.285 is off by more than half a unit'
  - id: C-numbers-053
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 2/5
    accept: false
    why: 1/K_p instead of 1/(1 + K_p)
  - id: C-numbers-054
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 0,4
    accept: false
    why: 1/K_p
  - id: C-numbers-055
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 1/(1+5/2
    accept: false
    why: 'unbalanced parenthesis: unreadable'
  - id: C-numbers-056
    lang: en
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 28.6%
    accept: true
    why: 'the error as a percentage of the unit step: 0.286'
  - id: C-numbers-057
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: Kp = 2,5
    accept: false
    why: answered K_p, not e_ss
  - id: C-numbers-058
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: 2/7 ≈ 0,286
    accept: true
    why: exact value and its rounding
  - id: C-numbers-059
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-step
      type: number
      expected: 2/7
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit step? (give 3 significant
        figures)'
      mistakes:
      - expected: 2/5
        note: mistake:one-over-kp
        score: 0
        feedback:
          en: e_ss = 1/(1 + K_p) for a step, not 1/K_p.
          pt: e_ss = 1/(1 + K_p) para o degrau, não 1/K_p.
    answer: '0.286'
    accept: true
    why: right
  - id: C-numbers-060
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: ∞
    accept: true
    why: right
  - id: C-numbers-061
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: infinito
    accept: true
    why: right
  - id: C-numbers-062
    lang: en
    medium: moodle
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: inf
    accept: true
    why: right
  - id: C-numbers-063
    lang: pt
    medium: paper
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: e_ss = ∞
    accept: true
    why: right
  - id: C-numbers-064
    lang: en
    medium: paper
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: '0'
    accept: false
    why: wrong
  - id: C-numbers-065
    lang: pt
    medium: moodle
    spec:
      id: c.num.ess-inf
      type: number
      expected: oo
      points: 1
      title: 'G(s) = 10/((s + 1)(s + 4)), unity feedback: steady-state error to a unit ramp? (write oo or
        ∞ if it grows without bound)'
    answer: 2/7
    accept: false
    why: step error, not the ramp error
  - id: C-numbers-066
    lang: pt
    medium: moodle
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: '7.5'
    accept: true
    why: right
  - id: C-numbers-067
    lang: pt
    medium: moodle
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: 7,5
    accept: true
    why: right
  - id: C-numbers-068
    lang: en
    medium: paper
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: K* = 7.5
    accept: true
    why: right
  - id: C-numbers-069
    lang: pt
    medium: paper
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: 15/2
    accept: true
    why: right
  - id: C-numbers-070
    lang: pt
    medium: paper
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: Kcr = 7,5
    accept: true
    why: right
  - id: C-numbers-071
    lang: en
    medium: paper
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: K_crit = 15/2 = 7.5
    accept: true
    why: right
  - id: C-numbers-072
    lang: en
    medium: moodle
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: '7.50'
    accept: true
    why: right
  - id: C-numbers-073
    lang: pt
    medium: moodle
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: '7.6'
    accept: false
    why: wrong
  - id: C-numbers-074
    lang: pt
    medium: moodle
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: '7'
    accept: false
    why: wrong
  - id: C-numbers-075
    lang: en
    medium: paper
    spec:
      id: c.num.kcrit
      type: number
      expected: 15/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): critical gain K*? (give 3 significant figures)'
    answer: 15/2 = 7.6
    accept: false
    why: 'two readings: 15/2 and 7.6 differ'
  - id: C-numbers-076
    lang: en
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3.67 rad/s
    accept: true
    why: right
  - id: C-numbers-077
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3,67 rad/s
    accept: true
    why: right
  - id: C-numbers-078
    lang: en
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3.674 rad/s
    accept: true
    why: right
  - id: C-numbers-079
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: '3.67'
    accept: true
    why: a bare number is read in the unit asked
  - id: C-numbers-080
    lang: en
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3√6/2 rad/s
    accept: true
    why: right
  - id: C-numbers-081
    lang: en
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: sqrt(13.5)
    accept: true
    why: '13.5 = 27/2 exactly: the exact value'
  - id: C-numbers-082
    lang: pt
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: sqrt(27/2)
    accept: true
    why: right
  - id: C-numbers-083
    lang: en
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: (3/2)√6
    accept: true
    why: right
  - id: C-numbers-084
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3/2√6
    accept: false
    why: 'two readings: (3/2)√6 or 3/(2√6)'
  - id: C-numbers-085
    lang: pt
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3,67 rad/seg
    accept: true
    why: pt spelling of the unit
  - id: C-numbers-086
    lang: en
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3.68 rad/s
    accept: false
    why: 3.674 rounds to 3.67
  - id: C-numbers-087
    lang: en
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3.7 rad/s
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-088
    lang: en
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 0.585 Hz
    accept: false
    why: the question asks rad/s
  - id: C-numbers-089
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3,67 s
    accept: false
    why: a time unit for a frequency
  - id: C-numbers-090
    lang: en
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: ω = 3.67 rad/s
    accept: true
    why: right
  - id: C-numbers-091
    lang: pt
    medium: paper
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 13,5
    accept: false
    why: ω², not ω
  - id: C-numbers-092
    lang: en
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3.67 rad/sec
    accept: true
    why: right
  - id: C-numbers-093
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega-unit
      type: number
      expected: 3*sqrt(6)/2
      points: 1
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)): frequency of oscillation at K* (rad/s)? (give 3 significant
        figures)'
      unit: rad/s
    answer: 3,674 rad/s
    accept: true
    why: right
  - id: C-numbers-094
    lang: en
    medium: paper
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: √15
    accept: true
    why: right
  - id: C-numbers-095
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '3.87'
    accept: true
    why: right
  - id: C-numbers-096
    lang: pt
    medium: paper
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: sqrt(15) rad/s
    accept: true
    why: the unit the question names
  - id: C-numbers-097
    lang: en
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '3.873'
    accept: true
    why: right
  - id: C-numbers-098
    lang: en
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '3.872'
    accept: true
    why: within the relative 1e-3 of 3.87298
  - id: C-numbers-099
    lang: en
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '3.88'
    accept: false
    why: 3.873 rounds to 3.87
  - id: C-numbers-100
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '15'
    accept: false
    why: ω²
  - id: C-numbers-101
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '0.616'
    accept: false
    why: divided by 2π (Hz)
  - id: C-numbers-102
    lang: pt
    medium: moodle
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: 3,87
    accept: true
    why: right
  - id: C-numbers-103
    lang: en
    medium: notebook
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: '3.87298'
    accept: true
    why: right
  - id: C-numbers-104
    lang: pt
    medium: paper
    spec:
      id: c.num.omega
      type: number
      expected: sqrt(15)
      points: 1
      title: At which frequency (in rad/s) does the closed loop oscillate at the critical gain? (give 3
        significant figures)
      mistakes:
      - expected: '15'
        note: mistake:omega-squared
        score: 0
        feedback:
          en: That is ω².
          pt: Isso é ω².
      - expected: sqrt(15)/(2*pi)
        note: mistake:hertz
        score: 0
        feedback:
          en: That is in Hz.
          pt: Isso está em Hz.
    answer: ω = √15 ≈ 3,87 rad/s
    accept: true
    why: right
  - id: C-numbers-105
    lang: en
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16.3%
    accept: true
    why: right
  - id: C-numbers-106
    lang: pt
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16,3%
    accept: true
    why: right
  - id: C-numbers-107
    lang: en
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: '0.163'
    accept: true
    why: the fraction itself
  - id: C-numbers-108
    lang: pt
    medium: paper
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 0,163
    accept: true
    why: the fraction itself
  - id: C-numbers-109
    lang: en
    medium: paper
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16.3 %
    accept: true
    why: right
  - id: C-numbers-110
    lang: en
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16%
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-111
    lang: pt
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: '16.3'
    accept: false
    why: 'a bare 16.3 where a percentage is asked: fraction or percent, write the % sign (unit policy)'
  - id: C-numbers-112
    lang: pt
    medium: paper
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: Mp = 16,3%
    accept: true
    why: right
  - id: C-numbers-113
    lang: en
    medium: paper
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: e^(-π/√3)
    accept: true
    why: exact
  - id: C-numbers-114
    lang: en
    medium: notebook
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: exp(-pi/sqrt(3))
    accept: true
    why: right
  - id: C-numbers-115
    lang: en
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16.30%
    accept: true
    why: right
  - id: C-numbers-116
    lang: pt
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 0,16
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-117
    lang: en
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 1.63%
    accept: false
    why: off by a factor 10
  - id: C-numbers-118
    lang: pt
    medium: moodle
    spec:
      id: c.num.overshoot
      type: number
      expected: exp(-pi/sqrt(3))
      points: 1
      title: 'ζ = 0.5: percent overshoot M_p (in %)? (give 3 significant figures)'
      unit: '%'
    answer: 16,4%
    accept: false
    why: 0.16303 rounds to 16.3 %
  - id: C-numbers-119
    lang: en
    medium: moodle
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 0.167 s
    accept: true
    why: right
  - id: C-numbers-120
    lang: en
    medium: moodle
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 167 ms
    accept: true
    why: milliseconds
  - id: C-numbers-121
    lang: pt
    medium: moodle
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 0,167 s
    accept: true
    why: right
  - id: C-numbers-122
    lang: en
    medium: paper
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 1/6 s
    accept: true
    why: right
  - id: C-numbers-123
    lang: en
    medium: moodle
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 0.17 s
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-124
    lang: pt
    medium: paper
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 6 s
    accept: false
    why: that is a, not 1/a
  - id: C-numbers-125
    lang: en
    medium: moodle
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: '0.167'
    accept: true
    why: bare number in the unit asked
  - id: C-numbers-126
    lang: pt
    medium: paper
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: 0,167 seg
    accept: true
    why: right
  - id: C-numbers-127
    lang: pt
    medium: paper
    spec:
      id: c.num.tau
      type: number
      expected: 1/6
      points: 1
      title: 'P(s) = 2/(s + 6): time constant τ (s)?'
      unit: s
      rtol: 0.001
    answer: τ = 1/6 s
    accept: true
    why: right
  - id: C-numbers-128
    lang: en
    medium: moodle
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 0.667 s
    accept: true
    why: right
  - id: C-numbers-129
    lang: en
    medium: paper
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 2/3 s
    accept: true
    why: right
  - id: C-numbers-130
    lang: pt
    medium: moodle
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 0,667 s
    accept: true
    why: right
  - id: C-numbers-131
    lang: en
    medium: moodle
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 0.67 s
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-132
    lang: pt
    medium: moodle
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 667 ms
    accept: true
    why: right
  - id: C-numbers-133
    lang: en
    medium: moodle
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: 0.6667 s
    accept: true
    why: right
  - id: C-numbers-134
    lang: pt
    medium: paper
    spec:
      id: c.num.ts
      type: number
      expected: 2/3
      points: 1
      title: 'P(s) = 2/(s + 6): settling time t_s (2 % criterion, in s)?'
      unit: s
      rtol: 0.001
    answer: ts = 4τ = 2/3 s
    accept: true
    why: formula then value
  - id: C-numbers-135
    lang: en
    medium: moodle
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: '4.91'
    accept: true
    why: right
  - id: C-numbers-136
    lang: en
    medium: paper
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: 221/45
    accept: true
    why: right
  - id: C-numbers-137
    lang: pt
    medium: moodle
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: 4,91
    accept: true
    why: right
  - id: C-numbers-138
    lang: en
    medium: moodle
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: '4.9'
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-139
    lang: en
    medium: moodle
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: '4.911'
    accept: true
    why: right
  - id: C-numbers-140
    lang: pt
    medium: paper
    spec:
      id: c.num.yss
      type: number
      expected: 221/45
      points: 2
      title: steady-state output y_ss for the given steps?
      rtol: 0.001
    answer: '5'
    accept: false
    why: wrong
  - id: C-numbers-141
    lang: en
    medium: moodle
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: '-6.15'
    accept: true
    why: right
  - id: C-numbers-142
    lang: en
    medium: paper
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: s = -6.15
    accept: true
    why: right
  - id: C-numbers-143
    lang: en
    medium: moodle
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: '6.15'
    accept: false
    why: wrong sign
  - id: C-numbers-144
    lang: pt
    medium: moodle
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: -6,15
    accept: true
    why: right
  - id: C-numbers-145
    lang: en
    medium: moodle
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: −6.154
    accept: true
    why: unicode minus
  - id: C-numbers-146
    lang: pt
    medium: paper
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: -13/80
    accept: false
    why: inverted
  - id: C-numbers-147
    lang: pt
    medium: paper
    spec:
      id: c.num.zero
      type: number
      expected: -80/13
      points: 1
      title: 'PD design: where is the closed-loop zero?'
      rtol: 0.001
    answer: z = -80/13
    accept: true
    why: right
  - id: C-numbers-148
    lang: en
    medium: moodle
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: '0.491'
    accept: true
    why: right
  - id: C-numbers-149
    lang: pt
    medium: moodle
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: 0,491
    accept: true
    why: right
  - id: C-numbers-150
    lang: en
    medium: moodle
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: '0.49'
    accept: false
    why: fewer than the 3 significant figures asked
  - id: C-numbers-151
    lang: en
    medium: paper
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: ζ = 0.491
    accept: true
    why: right
  - id: C-numbers-152
    lang: en
    medium: paper
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: 3√21/28
    accept: true
    why: right
  - id: C-numbers-153
    lang: pt
    medium: moodle
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: 0,4910
    accept: true
    why: right
  - id: C-numbers-154
    lang: en
    medium: moodle
    spec:
      id: c.num.zeta
      type: number
      expected: 3*sqrt(21)/28
      points: 1
      title: 'from the gains: closed-loop damping ratio ζ?'
      rtol: 0.001
    answer: '0.5'
    accept: false
    why: wrong
