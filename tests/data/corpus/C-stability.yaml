# Stability ranges of a gain K (set answers), written as students write them.
# Corpus C (see README.md): labelled without reading the grader.
category: stability
items:
  - id: C-stability-001
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0<K<7.5
    accept: true
    why: right
  - id: C-stability-002
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7.5
    accept: true
    why: right
  - id: C-stability-003
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K ∈ (0, 7.5)
    accept: true
    why: right
  - id: C-stability-004
    lang: en
    medium: notebook
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0, 15/2)
    accept: true
    why: exact endpoints
  - id: C-stability-005
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: ']0, 15/2['
    accept: true
    why: French/Bourbaki open-interval brackets
  - id: C-stability-006
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K>0 and K<7.5
    accept: true
    why: right
  - id: C-stability-007
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < k < 7.5
    accept: true
    why: lower-case k is the usual spelling of K
  - id: C-stability-008
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 ≤ K < 7.5
    accept: false
    why: 'K = 0 leaves the open-loop pole at s = 0 in closed loop: not stable, the lower end is open'
  - id: C-stability-009
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K ≤ 7.5
    accept: false
    why: 'at K = 7.5 the closed loop has poles at ±j3.67 (marginal): the upper end is open'
  - id: C-stability-010
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: '[0, 7.5]'
    accept: false
    why: both ends closed; both are marginal, not stable
  - id: C-stability-011
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 7.5 < K < 0
    accept: false
    why: 'bounds swapped: as written the set is empty'
  - id: C-stability-012
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K < 7.5
    accept: false
    why: missing the lower bound K > 0 (from the s^0 row, 9K > 0)
  - id: C-stability-013
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7.50
    accept: true
    why: a trailing zero is still 7.5
  - id: C-stability-014
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7.49
    accept: false
    why: upper bound 7.49 is not 7.5 (off by more than the 1e-3 tolerance and half a unit of the last digit)
  - id: C-stability-015
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0<K<7.5.
    accept: true
    why: trailing full stop of a sentence
  - id: C-stability-016
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K in (0, 7.5)
    accept: true
    why: '''in'' for ∈'
  - id: C-stability-017
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 30/4
    accept: true
    why: 30/4 = 15/2 exactly, not reduced but right
  - id: C-stability-018
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K > 0, K < 7.5
    accept: true
    why: 'two conditions separated by a comma: both must hold'
  - id: C-stability-019
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: $0 < K < 7.5$
    accept: true
    why: Moodle LaTeX delimiters
  - id: C-stability-020
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < \frac{15}{2}
    accept: true
    why: LaTeX fraction
  - id: C-stability-021
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0,7.5)
    accept: true
    why: 'English: the comma separates the endpoints'
  - id: C-stability-022
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K < 7.5 and K > 0
    accept: true
    why: same conditions in another order
  - id: C-stability-023
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 6
    accept: false
    why: wrong upper bound
  - id: C-stability-024
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K > 7.5
    accept: false
    why: the complement side of the critical gain
  - id: C-stability-025
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: -7.5 < K < 7.5
    accept: false
    why: negative K makes the s^0 entry 9K negative
  - id: C-stability-026
    lang: en
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0, 7.5]
    accept: false
    why: 'at K = 7.5 the closed loop has poles at ±j3.67 (marginal): the upper end is open'
  - id: C-stability-027
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: '{K | 0 < K < 7.5}'
    accept: true
    why: set-builder notation
  - id: C-stability-028
    lang: en
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7.5 (stable)
    accept: true
    why: a remark in parentheses after the answer
  - id: C-stability-029
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7,5
    accept: true
    why: decimal comma
  - id: C-stability-030
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K ∈ (0; 7,5)
    accept: true
    why: pt interval with ; and decimal comma
  - id: C-stability-031
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: ']0, 15/2['
    accept: true
    why: right
  - id: C-stability-032
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K>0 e K<7.5
    accept: true
    why: pt 'e' = and; decimal point is fine in pt too
  - id: C-stability-033
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K entre 0 e 7.5
    accept: true
    why: '''entre 0 e 7.5'' in a stability answer is the open range; nobody reads it as including the marginal
      gains'
  - id: C-stability-034
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K entre 0 e 7,5
    accept: true
    why: as above, with a decimal comma
  - id: C-stability-035
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7,50
    accept: true
    why: right
  - id: C-stability-036
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0; 7,5)
    accept: true
    why: right
  - id: C-stability-037
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0, 7,5)
    accept: true
    why: 'comma-space separates the endpoints, 7,5 is a decimal comma: one reading'
  - id: C-stability-038
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: (0,7,5)
    accept: false
    why: 'two readings: (0,7; 5) or (0; 7,5)'
  - id: C-stability-039
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 <= K < 7,5
    accept: false
    why: 'K = 0 leaves the open-loop pole at s = 0 in closed loop: not stable, the lower end is open'
  - id: C-stability-040
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K <= 7,5
    accept: false
    why: 'at K = 7.5 the closed loop has poles at ±j3.67 (marginal): the upper end is open'
  - id: C-stability-041
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K < 7,5
    accept: false
    why: falta o limite inferior K > 0
  - id: C-stability-042
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K > 0
    accept: false
    why: only the coefficient condition; the s^1 row bounds K above
  - id: C-stability-043
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: ']0; 7,5['
    accept: true
    why: right
  - id: C-stability-044
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: '0 < K < 7.5 '
    accept: true
    why: trailing space
  - id: C-stability-045
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K ∈ ]0 , 7,5[
    accept: true
    why: space-comma-space separates the endpoints; 7,5 decimal
  - id: C-stability-046
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K ∈ (0; 7,5]
    accept: false
    why: 'at K = 7.5 the closed loop has poles at ±j3.67 (marginal): the upper end is open'
  - id: C-stability-047
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 7,6
    accept: false
    why: wrong upper bound
  - id: C-stability-048
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 7,5 > K > 0
    accept: true
    why: inequalities written right to left
  - id: C-stability-049
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K>0 e K<15/2
    accept: true
    why: right
  - id: C-stability-050
    lang: pt
    medium: paper
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: nenhum K
    accept: false
    why: the range is not empty
  - id: C-stability-051
    lang: pt
    medium: moodle
    spec:
      id: c.stab.a
      type: set
      expected: (0, 15/2)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 9)/(s (s + 2)(s + 3)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: 0 < K < 15/2 = 7,5
    accept: true
    why: a chain of equal values
  - id: C-stability-052
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: 0 < K < 1 or K > 3
    accept: true
    why: right
  - id: C-stability-053
    lang: en
    medium: paper
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: (0, 1) U (3, ∞)
    accept: true
    why: right
  - id: C-stability-054
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: (0,1) ∪ (3,inf)
    accept: true
    why: right
  - id: C-stability-055
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: K > 3
    accept: false
    why: missing the part 0 < K < 1 of the union
  - id: C-stability-056
    lang: en
    medium: paper
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: 0 < K < 1
    accept: false
    why: missing the part K > 3 of the union
  - id: C-stability-057
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: K > 0
    accept: false
    why: 1 <= K <= 3 makes the s^1 entry (K-1)(K-3) non-positive
  - id: C-stability-058
    lang: pt
    medium: paper
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: 0 < K < 1 ou K > 3
    accept: true
    why: right
  - id: C-stability-059
    lang: pt
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: K ∈ (0; 1) ∪ (3; +∞)
    accept: true
    why: right
  - id: C-stability-060
    lang: pt
    medium: paper
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: ']0; 1[ U ]3; +∞['
    accept: true
    why: right
  - id: C-stability-061
    lang: pt
    medium: paper
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: (0; 1] ∪ [3; ∞)
    accept: false
    why: 'K = 1 and K = 3 give roots on the imaginary axis: open ends'
  - id: C-stability-062
    lang: pt
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: 1 < K < 3
    accept: false
    why: that is the unstable gap
  - id: C-stability-063
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: K < 1 or K > 3
    accept: false
    why: includes K <= 0, where the s^0 entry 4K is not positive
  - id: C-stability-064
    lang: en
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: 0<K<1, K>3
    accept: false
    why: 'two readings: a comma between conditions may be ''and'' (empty set) or a list of parts'
  - id: C-stability-065
    lang: pt
    medium: moodle
    spec:
      id: c.stab.union
      type: set
      expected: (0, 1) U (3, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 4 s^2 + (K^2 - 3K + 3) s + 4K = 0: stability range (a union)'
    answer: K > 3 ou 0 < K < 1
    accept: true
    why: the parts in another order
  - id: C-stability-066
    lang: en
    medium: moodle
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: K > 0, K ≠ 5
    accept: true
    why: right
  - id: C-stability-067
    lang: en
    medium: paper
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: K > 0 and K != 5
    accept: true
    why: right
  - id: C-stability-068
    lang: en
    medium: moodle
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: K > 0
    accept: false
    why: 'K = 5 makes the s^1 entry (K-5)^2 zero: it must be excluded'
  - id: C-stability-069
    lang: pt
    medium: paper
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: K > 0 e K ≠ 5
    accept: true
    why: right
  - id: C-stability-070
    lang: pt
    medium: moodle
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: (0; 5) ∪ (5; ∞)
    accept: true
    why: right
  - id: C-stability-071
    lang: pt
    medium: paper
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: (0, 5) U (5, +inf)
    accept: true
    why: comma-space separators in pt
  - id: C-stability-072
    lang: en
    medium: paper
    spec:
      id: c.stab.isolated
      type: set
      expected: (0, 5) U (5, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 3
      title: 's^3 + 5 s^2 + (K^2 - 9K + 25) s + 5K = 0: stability range'
    answer: (0, 5) ∪ (5, ∞)
    accept: true
    why: right
  - id: C-stability-073
    lang: en
    medium: paper
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: -50 < K < 990
    accept: true
    why: right
  - id: C-stability-074
    lang: en
    medium: moodle
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: −50 < K < 990
    accept: true
    why: unicode minus sign
  - id: C-stability-075
    lang: pt
    medium: paper
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: -50 < K < 990
    accept: true
    why: right
  - id: C-stability-076
    lang: en
    medium: moodle
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: 0 < K < 990
    accept: false
    why: 'K may be negative here: -50 < K <= 0 is stable too'
  - id: C-stability-077
    lang: pt
    medium: moodle
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: K ∈ (−50; 990)
    accept: true
    why: right
  - id: C-stability-078
    lang: en
    medium: paper
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: (-50, 990)
    accept: true
    why: right
  - id: C-stability-079
    lang: pt
    medium: paper
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: K > -50 e K < 990
    accept: true
    why: right
  - id: C-stability-080
    lang: en
    medium: moodle
    spec:
      id: c.stab.neg
      type: set
      expected: (-50, 990)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: '1 + K/((s + 1)(s + 5)(s + 10)) = 0, K of either sign: stability range'
    answer: -50 < K < 99
    accept: false
    why: wrong upper bound (a digit dropped)
  - id: C-stability-081
    lang: en
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K > 6
    accept: true
    why: right
  - id: C-stability-082
    lang: pt
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K > 6
    accept: true
    why: right
  - id: C-stability-083
    lang: pt
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K>6.
    accept: true
    why: trailing full stop
  - id: C-stability-084
    lang: en
    medium: moodle
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K ≥ 6
    accept: false
    why: K = 6 puts closed-loop roots on the imaginary axis
  - id: C-stability-085
    lang: en
    medium: moodle
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: (6, ∞)
    accept: true
    why: right
  - id: C-stability-086
    lang: pt
    medium: moodle
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: ']6; +∞['
    accept: true
    why: right
  - id: C-stability-087
    lang: en
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K > 4
    accept: false
    why: only the coefficient condition K - 4 > 0
  - id: C-stability-088
    lang: pt
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: 6 < K
    accept: true
    why: right
  - id: C-stability-089
    lang: en
    medium: moodle
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: 6 < K < ∞
    accept: true
    why: right
  - id: C-stability-090
    lang: en
    medium: paper
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: 2K > 12
    accept: true
    why: a linear condition equivalent to K > 6
  - id: C-stability-091
    lang: pt
    medium: moodle
    spec:
      id: c.stab.half
      type: set
      expected: (6, oo)
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = (s + 1)/(s (s - 1)(s + 4)), 1 + K G(s) = 0: stability range'
    answer: K > 6,0
    accept: true
    why: 6,0 is 6
  - id: C-stability-092
    lang: en
    medium: paper
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: no K
    accept: true
    why: 'the s^1 coefficient is missing: no gain stabilizes'
  - id: C-stability-093
    lang: pt
    medium: paper
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: nenhum K
    accept: true
    why: right
  - id: C-stability-094
    lang: pt
    medium: paper
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: nenhum valor de K
    accept: true
    why: right
  - id: C-stability-095
    lang: en
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: none
    accept: true
    why: right
  - id: C-stability-096
    lang: en
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: ∅
    accept: true
    why: right
  - id: C-stability-097
    lang: pt
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: vazio
    accept: true
    why: right
  - id: C-stability-098
    lang: en
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: K > 0
    accept: false
    why: s^3 + s^2 + K has two right-half-plane roots for every K > 0
  - id: C-stability-099
    lang: pt
    medium: paper
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: não existe K
    accept: true
    why: '''there is no K'' in words'
  - id: C-stability-100
    lang: en
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: '{}'
    accept: true
    why: right
  - id: C-stability-101
    lang: pt
    medium: moodle
    spec:
      id: c.stab.empty
      type: set
      expected: EmptySet
      variable: K
      names:
      - K
      aliases:
        k: K
      points: 2
      title: 'G(s) = 1/(s^2 (s + 1)), 1 + K G(s) = 0: for which K is the closed loop stable?'
    answer: ∅ (o termo em s falta)
    accept: true
    why: a remark in parentheses after the empty set
