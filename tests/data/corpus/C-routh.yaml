# Routh tables, root counts, yes/no and verdict answers, lists of roots, written as students write them.
# Corpus C (see README.md): labelled without reading the grader. The spec's title holds the prompt.
category: routh
items:
  - id: C-routh-001
    lang: en
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 1, 5; -6; 5
    accept: true
    why: right
  - id: C-routh-002
    lang: en
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 's^4: 1 3 5

      s^3: 2 4

      s^2: 1 5

      s^1: -6

      s^0: 5'
    accept: true
    why: row labels, entries split at spaces
  - id: C-routh-003
    lang: en
    medium: notebook
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: '1 3 5

      2 4

      1 5

      -6

      5'
    accept: true
    why: right
  - id: C-routh-004
    lang: en
    medium: notebook
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: '[[1, 3, 5], [2, 4], [1, 5], [-6], [5]]'
    accept: true
    why: Python list of lists
  - id: C-routh-005
    lang: en
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 1, 2; 1, 5; -3; 5
    accept: true
    why: row s^3 divided by 2 (allowed) and the rows below computed from it
  - id: C-routh-006
    lang: en
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 1, 5; 6; 5
    accept: false
    why: sign of the s^1 entry wrong
  - id: C-routh-007
    lang: en
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 1, 5; -6
    accept: false
    why: row s^0 missing
  - id: C-routh-008
    lang: en
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 2, 10; -6; 5
    accept: true
    why: row s^2 multiplied by 2; s^1 from it is still -6
  - id: C-routh-009
    lang: pt
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1 | 3 | 5; 2 | 4; 1 | 5; -6; 5
    accept: true
    why: right
  - id: C-routh-010
    lang: pt
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 's4: 1, 3, 5

      s3: 2, 4

      s2: 1, 5

      s1: -6

      s0: 5'
    accept: true
    why: right
  - id: C-routh-011
    lang: pt
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1 3 5; 2 4; 1 5; −6; 5
    accept: true
    why: unicode minus
  - id: C-routh-012
    lang: pt
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4, 0; 1, 5, 0; -6, 0; 5
    accept: true
    why: trailing zeros written out
  - id: C-routh-013
    lang: pt
    medium: moodle
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 1, 5; -6; -5
    accept: false
    why: last row wrong
  - id: C-routh-014
    lang: pt
    medium: paper
    spec:
      id: c.routh.num
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
        - '5'
      - - '2'
        - '4'
      - - '1'
        - '5'
      - - '-6'
      - - '5'
      title: Complete the Routh table of s^4 + 2 s^3 + 3 s^2 + 4 s + 5 (one row per power of s, highest
        first; rows separated by semicolons or line breaks, entries by commas).
    answer: 1, 3, 5; 2, 4; 2, 5; -1; 5
    accept: false
    why: row s^2 wrong (6 - 4 = 2, divided by 2 forgotten in the first entry only)
  - id: C-routh-015
    lang: en
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; (30-4K)/5; 9K
    accept: true
    why: right
  - id: C-routh-016
    lang: en
    medium: paper
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, 6+K; 5, 9K; 6-0.8K; 9K
    accept: true
    why: 6 - 0.8K = (30 - 4K)/5 exactly
  - id: C-routh-017
    lang: en
    medium: paper
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 's^3: 1  K+6

      s^2: 5  9K

      s^1: (30-4K)/5

      s^0: 9K'
    accept: true
    why: right
  - id: C-routh-018
    lang: en
    medium: paper
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; 30-4K; 9K
    accept: true
    why: row s^1 multiplied by 5 > 0
  - id: C-routh-019
    lang: en
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; 4K-30; 9K
    accept: false
    why: 'row s^1 multiplied by -1: changes the sign, not allowed'
  - id: C-routh-020
    lang: en
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9*K; (30-9K)/5; 9K
    accept: false
    why: s^1 entry wrong
  - id: C-routh-021
    lang: en
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; (30-4K)/5
    accept: false
    why: row s^0 missing
  - id: C-routh-022
    lang: pt
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; (30-4K)/5; 9K
    accept: true
    why: right
  - id: C-routh-023
    lang: pt
    medium: paper
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: '1 | K+6

      5 | 9K

      6 - 0,8K

      9K'
    accept: true
    why: 'entries by |: 0,8 is a decimal comma'
  - id: C-routh-024
    lang: pt
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, K+6; 5, 9K; 6 - 0,8K; 9K
    accept: false
    why: 'two readings in a comma table: 6 - 0,8K or the entries 6 - 0 and 8K'
  - id: C-routh-025
    lang: pt
    medium: moodle
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 1, k+6; 5, 9k; (30-4k)/5; 9k
    accept: true
    why: lower-case k
  - id: C-routh-026
    lang: pt
    medium: paper
    spec:
      id: c.routh.K
      type: table
      compare: rows
      points: 2
      names:
      - K
      aliases:
        k: K
      expected:
      - - '1'
        - K + 6
      - - '5'
        - 9*K
      - - (30 - 4*K)/5
      - - 9*K
      title: Complete the Routh table of s^3 + 5 s^2 + (6 + K) s + 9K as a function of K.
    answer: 's³: 1, K+6

      s²: 5, 9K

      s¹: (30−4K)/5

      s⁰: 9K'
    accept: true
    why: superscript labels, unicode minus
  - id: C-routh-027
    lang: en
    medium: moodle
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; eps, 3; (2eps-3)/eps; 3
    accept: true
    why: right
  - id: C-routh-028
    lang: en
    medium: paper
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1 2 3; 1 2; ε 3; 2 - 3/ε; 3
    accept: true
    why: 2 - 3/ε = (2ε - 3)/ε
  - id: C-routh-029
    lang: en
    medium: paper
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; ε, 3; -3/ε; 3
    accept: false
    why: the s^1 entry is (2ε - 3)/ε; -3/ε is only its limit (the notes write the entry exactly)
  - id: C-routh-030
    lang: en
    medium: moodle
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; 0, 3; -oo; 3
    accept: false
    why: zero not replaced by ε
  - id: C-routh-031
    lang: pt
    medium: moodle
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; epsilon, 3; (2*epsilon - 3)/epsilon; 3
    accept: true
    why: right
  - id: C-routh-032
    lang: pt
    medium: paper
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 's4: 1 2 3

      s3: 1 2

      s2: ε 3

      s1: (2ε - 3)/ε

      s0: 3'
    accept: true
    why: right
  - id: C-routh-033
    lang: pt
    medium: moodle
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; ε, 3; (2ε+3)/ε; 3
    accept: false
    why: sign error in the s^1 entry
  - id: C-routh-034
    lang: en
    medium: paper
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: 1, 2, 3; 1, 2; ε, 3; 2ε - 3; 3
    accept: true
    why: row s^1 multiplied by ε > 0, which keeps the sign
  - id: C-routh-035
    lang: pt
    medium: paper
    spec:
      id: c.routh.eps
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '2'
        - '3'
      - - '1'
        - '2'
      - - epsilon
        - '3'
      - - (2*epsilon - 3)/epsilon
      - - '3'
      title: Complete the Routh table of s^4 + s^3 + 2 s^2 + 2 s + 3 (write ε as eps when a zero appears
        in the first column).
    answer: '1, 2, 3

      1, 2

      ε, 3

      2 − 3/ε

      3'
    accept: true
    why: right
  - id: C-routh-036
    lang: en
    medium: moodle
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 2, 8; 4; 8
    accept: true
    why: right
  - id: C-routh-037
    lang: en
    medium: paper
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 's^3: 1 4

      s^2: 2 8

      s^1: 0

      s^1: 4

      s^0: 8'
    accept: true
    why: 'the notes'' layout: the zero row, then the row from dA/ds = 4s'
  - id: C-routh-038
    lang: en
    medium: moodle
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 2, 8; eps; 8
    accept: false
    why: row of zeros replaced by ε instead of the auxiliary polynomial's derivative
  - id: C-routh-039
    lang: en
    medium: paper
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 1, 4; 2; 4
    accept: true
    why: rows s^2 and s^1 halved (positive factor); s^0 computed from them
  - id: C-routh-040
    lang: pt
    medium: moodle
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 2, 8; 4; 8
    accept: true
    why: right
  - id: C-routh-041
    lang: pt
    medium: moodle
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 2, 8; 0; 8
    accept: false
    why: the zero row was not replaced
  - id: C-routh-042
    lang: pt
    medium: paper
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 's³: 1, 4

      s²: 2, 8

      s¹: 4

      s⁰: 8'
    accept: true
    why: right
  - id: C-routh-043
    lang: pt
    medium: paper
    spec:
      id: c.routh.zero-row
      type: table
      compare: rows
      points: 4
      names:
      - epsilon
      expected:
      - - '1'
        - '4'
      - - '2'
        - '8'
      - - '4'
      - - '8'
      mistakes:
      - expected:
        - - '1'
          - '4'
        - - '2'
          - '8'
        - - epsilon
        - - '8'
        note: mistake:zero-row-as-epsilon
        score: 0
        feedback:
          en: 'A whole row of zeros: use the derivative of the auxiliary polynomial, not ε.'
          pt: 'Linha inteira nula: use a derivada do polinômio auxiliar, não ε.'
      title: Complete the Routh table of s^3 + 2 s^2 + 4 s + 8 (for a row of zeros, write the row that replaces
        it).
    answer: 1, 4; 2, 8; 4s; 8
    accept: false
    why: wrote dA/ds = 4s instead of its coefficient; s in a table entry
  - id: C-routh-044
    lang: en
    medium: moodle
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1, 3; 2, 5; 0.5; 5
    accept: true
    why: right
  - id: C-routh-045
    lang: en
    medium: paper
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1, 3; 2, 5; 1/2; 5
    accept: true
    why: right
  - id: C-routh-046
    lang: pt
    medium: moodle
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1, 3; 2, 5; 0,5; 5
    accept: false
    why: 'two readings in a comma table: 0,5 as 0.5 or as the entries 0 and 5'
  - id: C-routh-047
    lang: pt
    medium: moodle
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1 | 3; 2 | 5; 0,5; 5
    accept: true
    why: 'entries by |: 0,5 is a decimal comma'
  - id: C-routh-048
    lang: pt
    medium: paper
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1, 3; 2, 5; 0.5; 5
    accept: true
    why: right
  - id: C-routh-049
    lang: pt
    medium: notebook
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: "1\t3\n2\t5\n0,5\n5"
    accept: true
    why: 'entries by tabs: decimal comma'
  - id: C-routh-050
    lang: en
    medium: moodle
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: 1, 3; 2, 5; -0.5; 5
    accept: false
    why: wrong
  - id: C-routh-051
    lang: pt
    medium: paper
    spec:
      id: c.routh.half
      type: table
      compare: rows
      points: 2
      expected:
      - - '1'
        - '3'
      - - '2'
        - '5'
      - - 1/2
      - - '5'
      title: Complete the Routh table of s^3 + 2 s^2 + 3 s + 5.
    answer: '1 3

      2 5

      .5

      5'
    accept: true
    why: .5 for 0.5
  - id: C-routh-052
    lang: en
    medium: moodle
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: '2'
    accept: true
    why: right
  - id: C-routh-053
    lang: pt
    medium: paper
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: 2 raízes
    accept: true
    why: right
  - id: C-routh-054
    lang: pt
    medium: paper
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: duas
    accept: true
    why: the number in words
  - id: C-routh-055
    lang: en
    medium: paper
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: two
    accept: true
    why: right
  - id: C-routh-056
    lang: pt
    medium: moodle
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: '2.0'
    accept: true
    why: right
  - id: C-routh-057
    lang: en
    medium: paper
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: 2 roots in the RHP
    accept: true
    why: right
  - id: C-routh-058
    lang: pt
    medium: paper
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: 2 (duas trocas de sinal)
    accept: true
    why: remark in parentheses
  - id: C-routh-059
    lang: en
    medium: moodle
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: '0'
    accept: false
    why: wrong
  - id: C-routh-060
    lang: pt
    medium: moodle
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: '4'
    accept: false
    why: wrong
  - id: C-routh-061
    lang: pt
    medium: moodle
    spec:
      id: c.routh.rhp
      type: integer
      expected: '2'
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: how many roots have a positive real part?'
    answer: '1'
    accept: false
    why: wrong
  - id: C-routh-062
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw
      type: integer
      expected: '2'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots lie on the imaginary axis?'
    answer: '2'
    accept: true
    why: right
  - id: C-routh-063
    lang: pt
    medium: paper
    spec:
      id: c.routh.jw
      type: integer
      expected: '2'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots lie on the imaginary axis?'
    answer: 2 (±2j)
    accept: true
    why: right
  - id: C-routh-064
    lang: pt
    medium: paper
    spec:
      id: c.routh.jw
      type: integer
      expected: '2'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots lie on the imaginary axis?'
    answer: dois
    accept: true
    why: right
  - id: C-routh-065
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw
      type: integer
      expected: '2'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots lie on the imaginary axis?'
    answer: '0'
    accept: false
    why: wrong
  - id: C-routh-066
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw
      type: integer
      expected: '2'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots lie on the imaginary axis?'
    answer: '1'
    accept: false
    why: the conjugate pair counts as two roots
  - id: C-routh-067
    lang: pt
    medium: moodle
    spec:
      id: c.routh.rhp0
      type: integer
      expected: '0'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots have a positive real part?'
    answer: '0'
    accept: true
    why: right
  - id: C-routh-068
    lang: pt
    medium: paper
    spec:
      id: c.routh.rhp0
      type: integer
      expected: '0'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots have a positive real part?'
    answer: nenhuma
    accept: true
    why: '''none'' (feminine, raízes)'
  - id: C-routh-069
    lang: en
    medium: paper
    spec:
      id: c.routh.rhp0
      type: integer
      expected: '0'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots have a positive real part?'
    answer: zero
    accept: true
    why: right
  - id: C-routh-070
    lang: en
    medium: paper
    spec:
      id: c.routh.rhp0
      type: integer
      expected: '0'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots have a positive real part?'
    answer: none
    accept: true
    why: right
  - id: C-routh-071
    lang: pt
    medium: moodle
    spec:
      id: c.routh.rhp0
      type: integer
      expected: '0'
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: how many roots have a positive real part?'
    answer: '2'
    accept: false
    why: the ±2j roots are on the axis, not in the right half plane
  - id: C-routh-072
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: 'no'
    accept: true
    why: right
  - id: C-routh-073
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: não
    accept: true
    why: right
  - id: C-routh-074
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: Não.
    accept: true
    why: right
  - id: C-routh-075
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: instável
    accept: true
    why: right
  - id: C-routh-076
    lang: en
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: unstable
    accept: true
    why: right
  - id: C-routh-077
    lang: en
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: No, it is unstable
    accept: true
    why: right
  - id: C-routh-078
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: not stable
    accept: true
    why: right
  - id: C-routh-079
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: N
    accept: true
    why: right
  - id: C-routh-080
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: não é estável
    accept: true
    why: right
  - id: C-routh-081
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: sim
    accept: false
    why: wrong
  - id: C-routh-082
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: 'yes'
    accept: false
    why: wrong
  - id: C-routh-083
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: estável
    accept: false
    why: wrong
  - id: C-routh-084
    lang: en
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: stable
    accept: false
    why: wrong
  - id: C-routh-085
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: não sei
    accept: false
    why: '''I do not know'' is no answer'
  - id: C-routh-086
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-no
      type: yesno
      expected: 'no'
      points: 1
      title: 'Characteristic polynomial s^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the closed loop stable?'
    answer: Não, 2 raízes no SPD
    accept: true
    why: right
  - id: C-routh-087
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: 'yes'
    accept: true
    why: right
  - id: C-routh-088
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: sim
    accept: true
    why: right
  - id: C-routh-089
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: Sim.
    accept: true
    why: right
  - id: C-routh-090
    lang: en
    medium: paper
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: stable
    accept: true
    why: right
  - id: C-routh-091
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: estável
    accept: true
    why: right
  - id: C-routh-092
    lang: pt
    medium: paper
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: é estável
    accept: true
    why: right
  - id: C-routh-093
    lang: en
    medium: paper
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: Yes, all first-column entries are positive
    accept: true
    why: right
  - id: C-routh-094
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: 'no'
    accept: false
    why: wrong
  - id: C-routh-095
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: instável
    accept: false
    why: wrong
  - id: C-routh-096
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: s
    accept: true
    why: s for sim
  - id: C-routh-097
    lang: en
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: y
    accept: true
    why: right
  - id: C-routh-098
    lang: pt
    medium: moodle
    spec:
      id: c.routh.stable-yes
      type: yesno
      expected: 'yes'
      points: 1
      title: 'Characteristic polynomial s^3 + 2 s^2 + 3 s + 5: is the closed loop stable?'
    answer: verdadeiro
    accept: true
    why: right
  - id: C-routh-099
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±2j
    accept: true
    why: right
  - id: C-routh-100
    lang: en
    medium: paper
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: j2, -j2
    accept: true
    why: engineering order j2
  - id: C-routh-101
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: +-2i
    accept: true
    why: +- typed for ±, i for j
  - id: C-routh-102
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: 2j
    accept: false
    why: the conjugate -2j is missing
  - id: C-routh-103
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±2
    accept: false
    why: real, not on the imaginary axis
  - id: C-routh-104
    lang: pt
    medium: paper
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: s = ±j2
    accept: true
    why: right
  - id: C-routh-105
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: 2j; -2j
    accept: true
    why: right
  - id: C-routh-106
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±2i
    accept: true
    why: right
  - id: C-routh-107
    lang: pt
    medium: paper
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±j2
    accept: true
    why: right
  - id: C-routh-108
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: -2j, 2j
    accept: true
    why: order does not matter
  - id: C-routh-109
    lang: en
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±4j
    accept: false
    why: s^2 = -4 gives ±2j
  - id: C-routh-110
    lang: en
    medium: paper
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±2j, -2
    accept: false
    why: '-2 is a root but not on the imaginary axis: extra item'
  - id: C-routh-111
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: 2j, -2j
    accept: true
    why: right
  - id: C-routh-112
    lang: pt
    medium: moodle
    spec:
      id: c.routh.jw-roots
      type: list
      expected: 2*I, -2*I
      points: 1
      rtol: 0.001
      title: 's^3 + 2 s^2 + 4 s + 8: which roots lie on the imaginary axis? (use j for the imaginary unit)'
    answer: ±2 j
    accept: true
    why: right
  - id: C-routh-113
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 3.46j
    accept: true
    why: right
  - id: C-routh-114
    lang: en
    medium: paper
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2±j2√3
    accept: true
    why: right
  - id: C-routh-115
    lang: en
    medium: paper
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 2√3i
    accept: true
    why: right
  - id: C-routh-116
    lang: pt
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: −2 ± j3,46
    accept: true
    why: unicode minus, decimal comma
  - id: C-routh-117
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 + 3.46j
    accept: false
    why: conjugate missing
  - id: C-routh-118
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: 2 ± 3.46j
    accept: false
    why: wrong sign of the real part
  - id: C-routh-119
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 3.5j
    accept: false
    why: fewer than 3 significant figures
  - id: C-routh-120
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 3.46i
    accept: true
    why: right
  - id: C-routh-121
    lang: en
    medium: paper
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± j 3.46
    accept: true
    why: right
  - id: C-routh-122
    lang: en
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2+3.46j, -2-3.46j
    accept: true
    why: right
  - id: C-routh-123
    lang: pt
    medium: moodle
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 3,46j
    accept: true
    why: right
  - id: C-routh-124
    lang: pt
    medium: paper
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: -2 ± 12j
    accept: false
    why: forgot the square root
  - id: C-routh-125
    lang: pt
    medium: paper
    spec:
      id: c.routh.poles
      type: list
      expected: -2 + 2*sqrt(3)*I, -2 - 2*sqrt(3)*I
      points: 1
      rtol: 0.001
      title: 'Closed-loop characteristic polynomial s^2 + 4 s + 16: what are the closed-loop poles? (use
        j for the imaginary unit)'
    answer: s = -2 ± j2√3
    accept: true
    why: right
  - id: C-routh-126
    lang: pt
    medium: moodle
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: instável
    accept: true
    why: right
  - id: C-routh-127
    lang: en
    medium: moodle
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: unstable
    accept: true
    why: right
  - id: C-routh-128
    lang: pt
    medium: paper
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: O sistema é instável
    accept: true
    why: right
  - id: C-routh-129
    lang: pt
    medium: moodle
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: estável
    accept: false
    why: wrong
  - id: C-routh-130
    lang: pt
    medium: paper
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: marginalmente estável
    accept: false
    why: wrong
  - id: C-routh-131
    lang: en
    medium: paper
    spec:
      id: c.routh.verdict-u
      type: choice
      expected: unstable
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^4 + 2 s^3 + 3 s^2 + 4 s + 5: is the system stable, marginally stable or unstable?'
    answer: it's unstable.
    accept: true
    why: right
  - id: C-routh-132
    lang: pt
    medium: moodle
    spec:
      id: c.routh.verdict-m
      type: choice
      expected: marginal
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: is the system stable, marginally stable or unstable?'
    answer: marginalmente estável
    accept: true
    why: right
  - id: C-routh-133
    lang: en
    medium: moodle
    spec:
      id: c.routh.verdict-m
      type: choice
      expected: marginal
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: is the system stable, marginally stable or unstable?'
    answer: marginally stable
    accept: true
    why: right
  - id: C-routh-134
    lang: en
    medium: moodle
    spec:
      id: c.routh.verdict-m
      type: choice
      expected: marginal
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: is the system stable, marginally stable or unstable?'
    answer: marginal
    accept: true
    why: right
  - id: C-routh-135
    lang: pt
    medium: moodle
    spec:
      id: c.routh.verdict-m
      type: choice
      expected: marginal
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: is the system stable, marginally stable or unstable?'
    answer: estável
    accept: false
    why: 'roots ±2j on the axis: not asymptotically stable'
  - id: C-routh-136
    lang: en
    medium: moodle
    spec:
      id: c.routh.verdict-m
      type: choice
      expected: marginal
      options:
      - id: stable
        label:
          en: stable
          pt: estável
      - id: marginal
        label:
          en: marginally stable
          pt: marginalmente estável
      - id: unstable
        label:
          en: unstable
          pt: instável
      points: 1
      title: 's^3 + 2 s^2 + 4 s + 8: is the system stable, marginally stable or unstable?'
    answer: unstable
    accept: false
    why: no root in the right half plane and the axis roots are simple
