# Textbook cases for `exgen solve ... --json` (the contract of DESIGN.md), checked by
# tests/exgen/commands/test_textbook_cases.py.
#
# Every expected value was derived independently of exgen: by hand (the Routh recurrence,
# final-value theorem, coefficient matching), then checked with SymPy (exact limits, factoring,
# roots of p(jw)) and numpy.roots / python-control (root counts, dc gains, a scan of K for the
# stable ranges). Sources are cited as remembered; "textbook-style" marks a case built here in
# the manner of the books, its answer derived here. Where a book rounds (Ogata's K = 12.5,
# the notes' 112.7), the key is exact and the rounded figure is kept as `approx`.
#
# Case fields: id, family (routh | ess | pd | disturbance), source, args (the command's
# arguments), expect (JSON fields of the contract, exact values in SymPy syntax; "oo"/"-oo";
# null), optionally approx ({field: [value, absolute tolerance]}) and note.
#
# Routh expectations: first_column is the unscaled table (no row divided by a constant),
# epsilon replaces a lone zero in the first column, a zero row is replaced by the derivative of
# the auxiliary polynomial formed from the row above it (as in the EM707 notes).
# special_cases: kind, power (the row that was zero), aux and aux_roots (all roots of the
# auxiliary polynomial, with multiplicity) for kind II. critical: gain -> the crossing
# frequencies w >= 0 at which p(jw) = 0 (null: a degree drop, no frequency asserted).

cases:

# ---------------------------------------------------------------- Routh: fixed polynomials
- id: nise-6.1-two-sign-changes
  family: routh
  source: "Nise, Control Systems Engineering, ch. 6, Example 6.1 (unity feedback of 1000/((s+2)(s+3)(s+5)))"
  args: {poly: "s^3+10s^2+31s+1030"}
  expect:
    first_column: ["1", "10", "-72", "1030"]
    rhp: 2
    jw: 0
    lhp: 1
    stable: false
    marginal: false
    special_cases: []

- id: nise-6.2-epsilon
  family: routh
  source: "Nise, ch. 6, Example 6.2 (zero only in the first column, epsilon method)"
  args: {poly: "s^5+2s^4+3s^3+6s^2+5s+3"}
  expect:
    first_column: ["1", "2", "epsilon", "(6*epsilon - 7)/epsilon",
                   "(42*epsilon - 6*epsilon**2 - 49)/(12*epsilon - 14)", "3"]
    rhp: 2
    jw: 0
    lhp: 3
    stable: false
    marginal: false
    special_cases: [{kind: I, power: 3}]

- id: nise-6.4-row-of-zeros-all-on-axis
  family: routh
  source: "Nise, ch. 6, Example 6.4 (entire row of zeros; = (s+7)(s^2+2)(s^2+4))"
  args: {poly: "s^5+7s^4+6s^3+42s^2+8s+56"}
  expect:
    first_column: ["1", "7", "28", "21", "28/3", "56"]
    rhp: 0
    jw: 4
    lhp: 1
    stable: false
    marginal: true
    special_cases:
      - {kind: II, power: 3, aux: "7*s**4 + 42*s**2 + 56",
         aux_roots: ["sqrt(2)*I", "-sqrt(2)*I", "2*I", "-2*I"]}

- id: nise-6.8-fourth-order-loop
  family: routh
  source: "Nise, ch. 6 (Example 6.8 as remembered: unity feedback of 200/(s(s+1)(s+2)(s+3)))"
  args: {poly: "s^4+6s^3+11s^2+6s+200"}
  expect:
    first_column: ["1", "6", "10", "-114", "200"]
    rhp: 2
    jw: 0
    lhp: 2
    stable: false
    special_cases: []

- id: nise-6.5-eighth-order-even-part
  family: routh
  source: "Nise, ch. 6, Example 6.5 (row of zeros in an 8th-order polynomial; = (s+1)^2 (s^2+1)(s^2+2)(s^2-s+10))"
  args: {poly: "s^8+s^7+12s^6+22s^5+39s^4+59s^3+48s^2+38s+20"}
  expect:
    first_column: ["1", "1", "-10", "20", "10", "40", "15", "20/3", "20"]
    rhp: 2
    jw: 4
    lhp: 2
    stable: false
    marginal: false
    special_cases:
      - {kind: II, power: 3, aux: "10*s**4 + 30*s**2 + 20",
         aux_roots: ["I", "-I", "sqrt(2)*I", "-sqrt(2)*I"]}

- id: nise-6.7-aux-with-rhp-roots
  family: routh
  source: "Nise, ch. 6 (Example 6.7 as remembered; = (s+1)(s+2)(s^2+4)(s^2-2s+4)(s^2+2s+4))"
  args: {poly: "s^8+3s^7+10s^6+24s^5+48s^4+96s^3+128s^2+192s+128"}
  expect:
    first_column: ["1", "3", "2", "12", "16/3", "-32", "16", "96", "128"]
    rhp: 2
    jw: 2
    lhp: 4
    stable: false
    marginal: false
    special_cases:
      - {kind: II, power: 5, aux: "2*s**6 + 16*s**4 + 64*s**2 + 128",
         aux_roots: ["2*I", "-2*I", "1 + sqrt(3)*I", "1 - sqrt(3)*I", "-1 + sqrt(3)*I", "-1 - sqrt(3)*I"]}

- id: nise-6.10-factoring-via-routh
  family: routh
  source: "Nise, ch. 6, Example 6.10 (factor s^4+3s^3+30s^2+30s+200 = (s^2+10)(s^2+3s+20))"
  args: {poly: "s^4+3s^3+30s^2+30s+200"}
  expect:
    first_column: ["1", "3", "20", "40", "200"]
    rhp: 0
    jw: 2
    lhp: 2
    stable: false
    marginal: true
    special_cases:
      - {kind: II, power: 1, aux: "20*s**2 + 200", aux_roots: ["sqrt(10)*I", "-sqrt(10)*I"]}

- id: em707-one-element-zero-row
  family: routh
  source: "EM707 notes, Routh 'Caso Especial I' slide (also Ogata MCE §5-6): s^3+2s^2+s+2 = (s+2)(s^2+1); the s^1 row is a zero row (reference/README.md)"
  args: {poly: "s^3+2s^2+s+2"}
  expect:
    first_column: ["1", "2", "4", "2"]
    rhp: 0
    jw: 2
    lhp: 1
    stable: false
    marginal: true
    special_cases: [{kind: II, power: 1, aux: "2*s**2 + 2", aux_roots: ["I", "-I"]}]

- id: em707-epsilon-double-rhp
  family: routh
  source: "EM707 notes, 'Caso Especial I' (Ogata MCE §5-6): s^3-3s+2 = (s-1)^2 (s+2)"
  args: {poly: "s^3-3s+2"}
  expect:
    first_column: ["1", "epsilon", "-3 - 2/epsilon", "2"]
    rhp: 2
    jw: 0
    lhp: 1
    stable: false
    marginal: false
    special_cases: [{kind: I, power: 2}]

- id: em707-case-II-fifth-order
  family: routh
  source: "EM707 notes, 'Caso Especial II' (Ogata MCE §5-6): roots -2, +-5j, +-1"
  args: {poly: "s^5+2s^4+24s^3+48s^2-25s-50"}
  expect:
    first_column: ["1", "2", "8", "24", "338/3", "-50"]
    rhp: 1
    jw: 2
    lhp: 2
    stable: false
    marginal: false
    special_cases:
      - {kind: II, power: 3, aux: "2*s**4 + 48*s**2 - 50", aux_roots: ["1", "-1", "5*I", "-5*I"]}
  note: "the notes print the s^1 entry as 112.7 (= 338/3)"

- id: em707-case-II-real-pair
  family: routh
  source: "EM707 notes, 'Caso Especial II' second example: s^3+2s^2-s-2 = (s+2)(s+1)(s-1)"
  args: {poly: "s^3+2s^2-s-2"}
  expect:
    first_column: ["1", "2", "4", "-2"]
    rhp: 1
    jw: 0
    lhp: 2
    stable: false
    marginal: false
    special_cases: [{kind: II, power: 1, aux: "2*s**2 - 2", aux_roots: ["1", "-1"]}]

- id: ogata-quartic-two-changes
  family: routh
  source: "Ogata, Modern Control Engineering, §5-6 Routh's stability criterion, first example (s^4+2s^3+3s^2+4s+5)"
  args: {poly: "s^4+2s^3+3s^2+4s+5"}
  expect:
    first_column: ["1", "2", "1", "-6", "5"]
    rhp: 2
    jw: 0
    lhp: 2
    stable: false
    special_cases: []

- id: dorf-cubic-two-changes
  family: routh
  source: "Dorf & Bishop, Modern Control Systems, §6.2 (as remembered: s^3+s^2+2s+24 = (s+3)(s^2-2s+8))"
  args: {poly: "s^3+s^2+2s+24"}
  expect:
    first_column: ["1", "1", "-22", "24"]
    rhp: 2
    jw: 0
    lhp: 1
    stable: false
    special_cases: []

- id: dorf-epsilon-fifth-order
  family: routh
  source: "Dorf & Bishop, §6.2 zero-in-first-column example (as remembered: s^5+2s^4+2s^3+4s^2+11s+10)"
  args: {poly: "s^5+2s^4+2s^3+4s^2+11s+10"}
  expect:
    first_column: ["1", "2", "epsilon", "4 - 12/epsilon",
                   "(12*epsilon - 5*epsilon**2 - 36)/(2*epsilon - 6)", "10"]
    rhp: 2
    jw: 0
    lhp: 3
    stable: false
    special_cases: [{kind: I, power: 3}]

- id: franklin-sixth-order
  family: routh
  source: "Franklin, Powell & Emami-Naeini, Feedback Control of Dynamic Systems, §3.6 Routh's test example (as remembered)"
  args: {poly: "s^6+4s^5+3s^4+2s^3+s^2+4s+4"}
  expect:
    first_column: ["1", "4", "5/2", "2", "3", "-76/15", "4"]
    rhp: 2
    jw: 0
    lhp: 4
    stable: false
    special_cases: []

- id: repeated-axis-pair-two-zero-rows
  family: routh
  source: "textbook-style (Nise ch. 6 remark: repeated jw roots mean instability): (s+1)(s^2+1)^2"
  args: {poly: "s^5+s^4+2s^3+2s^2+s+1"}
  expect:
    first_column: ["1", "1", "4", "1", "2", "1"]
    rhp: 0
    jw: 4
    lhp: 1
    stable: false
    marginal: false
    special_cases:
      - {kind: II, power: 3, aux: "s**4 + 2*s**2 + 1", aux_roots: ["I", "I", "-I", "-I"]}
      - {kind: II, power: 1, aux: "s**2 + 1", aux_roots: ["I", "-I"]}

- id: even-polynomial-zero-row-at-once
  family: routh
  source: "textbook-style: an even polynomial, the s^3 row is zero at once; (s^2+1)(s^2+4)"
  args: {poly: "s^4+5s^2+4"}
  expect:
    first_column: ["1", "4", "5/2", "18/5", "4"]
    rhp: 0
    jw: 4
    lhp: 0
    stable: false
    marginal: true
    special_cases:
      - {kind: II, power: 3, aux: "s**4 + 5*s**2 + 4", aux_roots: ["I", "-I", "2*I", "-2*I"]}

- id: simple-root-at-origin
  family: routh
  source: "EM707 notes, method step 2 (a_n = 0: remove the roots at s = 0): s(s+1)^2"
  args: {poly: "s^3+2s^2+s"}
  expect:
    rhp: 0
    jw: 1
    lhp: 2
    stable: false
    marginal: true

- id: missing-s2-term
  family: routh
  source: "textbook-style (a missing coefficient: necessary condition fails): s^3+4s+5 = (s+1)(s^2-s+5)"
  args: {poly: "s^3+4s+5"}
  expect:
    first_column: ["1", "epsilon", "4 - 5/epsilon", "5"]
    rhp: 2
    jw: 0
    lhp: 1
    stable: false
    special_cases: [{kind: I, power: 2}]

- id: epsilon-quartic
  family: routh
  source: "textbook-style (Dorf & Bishop §6.2 'zero in the first column' pattern): s^4+s^3+2s^2+2s+3"
  args: {poly: "s^4+s^3+2s^2+2s+3"}
  expect:
    first_column: ["1", "1", "epsilon", "2 - 3/epsilon", "3"]
    rhp: 2
    jw: 0
    lhp: 2
    stable: false
    special_cases: [{kind: I, power: 2}]

- id: epsilon-sign-from-above
  family: routh
  source: "textbook-style (Nise ch. 6 skill-assessment pattern): s^5+s^4+2s^3+2s^2+3s+5; the entry after epsilon tends to +oo"
  args: {poly: "s^5+s^4+2s^3+2s^2+3s+5"}
  expect:
    first_column: ["1", "1", "epsilon", "2 + 2/epsilon",
                   "-(5*epsilon**2 + 4*epsilon + 4)/(2*epsilon + 2)", "5"]
    rhp: 2
    jw: 0
    lhp: 3
    stable: false
    special_cases: [{kind: I, power: 3}]

- id: negative-coefficient-quartic
  family: routh
  source: "textbook-style (EM707 notes step 3: a negative coefficient already means instability; the table counts 2)"
  args: {poly: "s^4+2s^3-3s^2+4s+5"}
  expect:
    first_column: ["1", "2", "-5", "6", "5"]
    rhp: 2
    jw: 0
    lhp: 2
    stable: false
    special_cases: []

- id: negative-coefficient-cubic
  family: routh
  source: "textbook-style (negative s^2 coefficient): s^3-s^2+2s+3"
  args: {poly: "s^3-s^2+2s+3"}
  expect:
    first_column: ["1", "-1", "5", "3"]
    rhp: 2
    jw: 0
    lhp: 1
    stable: false
    special_cases: []

- id: all-negative-coefficients
  family: routh
  source: "textbook-style: -(s^3+2s^2+3s+1), all coefficients negative is the same polynomial times -1 (stable)"
  args: {poly: "-s^3-2s^2-3s-1"}
  expect:
    rhp: 0
    jw: 0
    lhp: 3
    stable: true
    marginal: false

# ---------------------------------------------------------------- Routh: a gain K
- id: em707-franklin-unstable-plant
  family: routh
  source: "EM707 notes, Routh example 1 + K(s+1)/(s(s-1)(s+6)) (Franklin, Powell & Emami-Naeini §3.6): K > 7.5"
  args: {poly: "s^3+5s^2+(K-6)s+K", param: K}
  expect:
    first_column: ["1", "5", "(4*K - 30)/5", "K"]
    stable_range: "(15/2, oo)"
    critical: {"0": ["0"], "15/2": ["sqrt(6)/2"]}

- id: classic-K-over-s-s1-s2
  family: routh
  source: "Ogata MCE §5-6 / Nise ch. 6 / Dorf §6.3: unity feedback of K/(s(s+1)(s+2)): 0 < K < 6, oscillation at sqrt(2) rad/s"
  args: {poly: "s^3+3s^2+2s+K", param: K}
  expect:
    first_column: ["1", "3", "(6 - K)/3", "K"]
    stable_range: "(0, 6)"
    critical: {"0": ["0"], "6": ["sqrt(2)"]}

- id: nise-6.9-K-over-s-s7-s11
  family: routh
  source: "Nise, ch. 6, Example 6.9: unity feedback of K/(s(s+7)(s+11)): 0 < K < 1386"
  args: {poly: "s^3+18s^2+77s+K", param: K}
  expect:
    first_column: ["1", "18", "(1386 - K)/18", "K"]
    stable_range: "(0, 1386)"
    critical: {"0": ["0"], "1386": ["sqrt(77)"]}

- id: ogata-quartic-loop-14-over-9
  family: routh
  source: "Ogata MCE §5-6, application example: unity feedback of K/(s(s^2+s+1)(s+2)): 0 < K < 14/9"
  args: {poly: "s^4+3s^3+3s^2+2s+K", param: K}
  expect:
    first_column: ["1", "3", "7/3", "2 - 9*K/7", "K"]
    stable_range: "(0, 14/9)"
    critical: {"0": ["0"], "14/9": ["sqrt(6)/3"]}

- id: dorf-cubic-K-8
  family: routh
  source: "Dorf & Bishop §6.2 (as remembered: s^3+2s^2+4s+K, marginal at K = 8 with roots +-2j)"
  args: {poly: "s^3+2s^2+4s+K", param: K}
  expect:
    first_column: ["1", "2", "(8 - K)/2", "K"]
    stable_range: "(0, 8)"
    critical: {"0": ["0"], "8": ["2"]}

- id: never-stable-epsilon-in-K
  family: routh
  source: "textbook-style (Dorf & Bishop §6.2 pattern: s^4+s^3+s^2+s+K, unstable for every K); at K = 0, s(s+1)(s^2+1)"
  args: {poly: "s^4+s^3+s^2+s+K", param: K}
  expect:
    first_column: ["1", "1", "epsilon", "(epsilon - K)/epsilon", "K"]
    stable_range: "EmptySet"
    critical: {"0": ["0", "1"]}

- id: nise-K-s20-over-s-s2-s3
  family: routh
  source: "Nise ch. 6 skill-assessment style: unity feedback of K(s+20)/(s(s+2)(s+3)): 0 < K < 2"
  args: {poly: "s^3+5s^2+(6+K)s+20K", param: K}
  expect:
    first_column: ["1", "5", "6 - 3*K", "20*K"]
    stable_range: "(0, 2)"
    critical: {"0": ["0"], "2": ["2*sqrt(2)"]}

- id: ogata-problem-K-in-s2-coefficient
  family: routh
  source: "textbook-style (Ogata ch. 5 problem pattern: s^4+2s^3+(4+K)s^2+9s+25): K > 109/18"
  args: {poly: "s^4+2s^3+(4+K)s^2+9s+25", param: K}
  expect:
    first_column: ["1", "2", "(2*K - 1)/2", "(18*K - 109)/(2*K - 1)", "25"]
    stable_range: "(109/18, oo)"
    critical: {"109/18": ["3*sqrt(2)/2"]}

- id: triple-lag-minus-1-to-8
  family: routh
  source: "Franklin, Powell & Emami-Naeini ch. 3/6 (K/(s+1)^3 loop, as remembered): -1 < K < 8"
  args: {poly: "s^3+3s^2+3s+1+K", param: K}
  expect:
    first_column: ["1", "3", "(8 - K)/3", "K + 1"]
    stable_range: "(-1, 8)"
    critical: {"-1": ["0"], "8": ["sqrt(3)"]}

- id: two-interval-range
  family: routh
  source: "textbook-style: s^3+s^2+(K^2-3K+3)s+1, stable iff (K-1)(K-2) > 0"
  args: {poly: "s^3+s^2+(K^2-3K+3)s+1", param: K}
  expect:
    first_column: ["1", "1", "(K - 1)*(K - 2)", "1"]
    stable_range: "(-oo, 1) U (2, oo)"
    critical: {"1": ["1"], "2": ["1"]}

- id: degree-drop-leading-K-cubic
  family: routh
  source: "textbook-style degree drop: K s^3+2s^2+3s+1; K = 0 leaves (s+1)(2s+1), stable"
  args: {poly: "K s^3+2s^2+3s+1", param: K}
  expect:
    first_column: ["K", "2", "(6 - K)/2", "1"]
    stable_range: "[0, 6)"
    critical: {"0": null, "6": ["sqrt(2)/2"]}

- id: degree-drop-unstable-and-axis-pair
  family: routh
  source: "textbook-style degree drop: (K+1)s^2+Ks+1; K = -1 leaves 1-s (unstable), K = 0 gives s^2+1"
  args: {poly: "(K+1)s^2+K s+1", param: K}
  expect:
    first_column: ["K + 1", "K", "1"]
    stable_range: "(0, oo)"
    critical: {"-1": null, "0": ["1"]}

- id: degree-drop-first-order-stable
  family: routh
  source: "textbook-style degree drop: K s^2+2s+1; K = 0 leaves 2s+1, stable"
  args: {poly: "K s^2+2s+1", param: K}
  expect:
    first_column: ["K", "2", "1"]
    stable_range: "[0, oo)"
    critical: {"0": null}

# ---------------------------------------------------------------- steady-state error
- id: nise-type0-step
  family: ess
  source: "Nise, ch. 7, §7.3 example 'no integrations': G = 120(s+2)/((s+3)(s+4)); 5u(t) gives 5/21"
  args: {G: "120(s+2)/((s+3)(s+4))", input: step}
  expect: {type: 0, Kp: "20", Kv: "0", Ka: "0", e_ss: "1/21", e_y_ss: "1/21", stable: true}

- id: nise-type0-ramp-infinite
  family: ess
  source: "Nise, ch. 7, §7.3 (same G: ramp error infinite)"
  args: {G: "120(s+2)/((s+3)(s+4))", input: ramp}
  expect: {type: 0, Kp: "20", Kv: "0", Ka: "0", e_ss: "oo", e_y_ss: "oo", stable: true}

- id: nise-type0-parabola-infinite
  family: ess
  source: "Nise, ch. 7, §7.3 (same G: parabola error infinite)"
  args: {G: "120(s+2)/((s+3)(s+4))", input: parabola}
  expect: {type: 0, Kp: "20", e_ss: "oo", stable: true}

- id: nise-type1-step-zero
  family: ess
  source: "Nise, ch. 7, §7.3 example 'one integration': G = 100(s+2)(s+6)/(s(s+3)(s+4))"
  args: {G: "100(s+2)(s+6)/(s(s+3)(s+4))", input: step}
  expect: {type: 1, Kp: "oo", Kv: "100", Ka: "0", e_ss: "0", e_y_ss: "0", stable: true}

- id: nise-type1-ramp
  family: ess
  source: "Nise, ch. 7, §7.3 (same G: 5t u(t) gives 1/20, so a unit ramp 1/100)"
  args: {G: "100(s+2)(s+6)/(s(s+3)(s+4))", input: ramp}
  expect: {type: 1, Kp: "oo", Kv: "100", Ka: "0", e_ss: "1/100", e_y_ss: "1/100", stable: true}

- id: nise-type2-parabola
  family: ess
  source: "Nise, ch. 7, §7.3 example 'two integrations': G = 500(s+2)(s+5)(s+6)/(s^2(s+8)(s+10)(s+12)), Ka = 31.25"
  args: {G: "500(s+2)(s+5)(s+6)/(s^2(s+8)(s+10)(s+12))", input: parabola}
  expect: {type: 2, Kp: "oo", Kv: "oo", Ka: "125/4", e_ss: "4/125", e_y_ss: "4/125", stable: true}
  approx: {Ka: [31.25, 1.0e-9]}

- id: nise-7.6-nonunity-step
  family: ess
  source: "Nise, ch. 7, Example 7.6 (non-unity feedback): G = 100/(s(s+10)), H = 1/(s+5); e(oo) = -4 for a unit step"
  args: {G: "100/(s(s+10))", H: "1/(s+5)", input: step}
  expect: {type: 1, Kp: "oo", Kv: "2", Ka: "0", e_ss: "0", e_y_ss: "-4", stable: true}

- id: nise-7.6-nonunity-ramp
  family: ess
  source: "Nise, ch. 7, Example 7.6 system under a ramp (textbook-style extension): r - y -> -oo, actuating error 1/Kv"
  args: {G: "100/(s(s+10))", H: "1/(s+5)", input: ramp}
  expect: {type: 1, Kv: "2", e_ss: "1/2", e_y_ss: "-oo", stable: true}

- id: nise-gain-for-10-percent-ramp-error
  family: ess
  source: "Nise, ch. 7 (Example 7.8 as remembered): K(s+5)/(s(s+6)(s+7)(s+8)) with K = 672 gives Kv = 10"
  args: {G: "672(s+5)/(s(s+6)(s+7)(s+8))", input: ramp}
  expect: {type: 1, Kp: "oo", Kv: "10", Ka: "0", e_ss: "1/10", e_y_ss: "1/10", stable: true}

- id: em707-sensor-ramp
  family: ess
  source: "EM707 notes, 'Adição da dinâmica do sensor' example: Kv = 1/10, e_ss = 10, y_ss = 50 (y error unbounded)"
  args: {G: "5/(s+1)", H: "(s+1)/(s(s+50))", input: ramp}
  expect: {type: 1, Kp: "oo", Kv: "1/10", Ka: "0", e_ss: "10", e_y_ss: "oo", stable: true}

- id: em707-sensor-ramp-prefilter
  family: ess
  source: "EM707 notes, same example with F = H: e-hat_ss = 10"
  args: {G: "5/(s+1)", H: "(s+1)/(s(s+50))", F: "(s+1)/(s(s+50))", input: ramp}
  expect: {type: 1, Kv: "1/10", e_ss: "10", e_y_ss: "10", stable: true}

- id: em707-sensor-step
  family: ess
  source: "EM707 notes sensor example under a step (textbook-style extension): z follows r, but Y/R(0) = 0 so r - y -> 1"
  args: {G: "5/(s+1)", H: "(s+1)/(s(s+50))", input: step}
  expect: {type: 1, Kp: "oo", e_ss: "0", e_y_ss: "1", stable: true}

- id: sensor-lag-ramp
  family: ess
  source: "textbook-style (Dorf & Bishop ch. 5 sensor-lag pattern): G = 20/(s(s+2)), H = 10/(s+10) (H(0) = 1)"
  args: {G: "20/(s(s+2))", H: "10/(s+10)", input: ramp}
  expect: {type: 1, Kp: "oo", Kv: "10", Ka: "0", e_ss: "1/10", e_y_ss: "0", stable: true}

- id: sensor-lag-parabola
  family: ess
  source: "textbook-style, same loop under a unit parabola: 1 - G/(1+HG) = s^2(s+12)/(s^3+12s^2+20s+200)"
  args: {G: "20/(s(s+2))", H: "10/(s+10)", input: parabola}
  expect: {type: 1, Ka: "0", e_ss: "oo", e_y_ss: "3/50", stable: true}

- id: constant-sensor-gain
  family: ess
  source: "textbook-style (Nise ch. 7 non-unity feedback with a gain): G = 10/(s+2), H = 1/2"
  args: {G: "10/(s+2)", H: "1/2", input: step}
  expect: {type: 0, Kp: "5/2", Kv: "0", Ka: "0", e_ss: "2/7", e_y_ss: "-3/7", stable: true}

- id: constant-sensor-gain-prefilter
  family: ess
  source: "textbook-style, same loop with F = H (EM707 notes: F = H makes e-hat = e)"
  args: {G: "10/(s+2)", H: "1/2", F: "1/2", input: step}
  expect: {type: 0, Kp: "5/2", e_ss: "2/7", e_y_ss: "2/7", stable: true}

- id: type2-parabola-Ka-1
  family: ess
  source: "textbook-style (Ogata ch. 5 type-2 pattern): G = 10(s+1)/(s^2(s+10)), Ka = 1"
  args: {G: "10(s+1)/(s^2(s+10))", input: parabola}
  expect: {type: 2, Kp: "oo", Kv: "oo", Ka: "1", e_ss: "1", e_y_ss: "1", stable: true}

- id: unstable-loop-no-steady-state
  family: ess
  source: "textbook-style (Nise ch. 7: check stability first): K/(s(s+1)(s+2)) with K = 10 > 6"
  args: {G: "10/(s(s+1)(s+2))", input: ramp}
  expect: {type: 1, Kp: "oo", Kv: "5", Ka: "0", e_ss: null, e_y_ss: null, stable: false}

# ---------------------------------------------------------------- PD design
- id: em707-pd-design
  family: pd
  source: "EM707 notes, PD on 1/(s^2+s): KP = wn^2, KD = 2 zeta wn - 1, zero -KP/KD"
  args: {plant: "1/(s^2+s)", zeta: "1/2", wn: "4"}
  expect: {KP: "16", KD: "3", zero: "-16/3", zeta: "1/2", wn: "4"}

- id: ogata-overshoot-peak-time-exact
  family: pd
  source: "Ogata MCE ch. 5 example (Mp = 0.2, tp = 1 s on 1/(s(s+1)): K = 12.5, Kh = 0.178, same characteristic polynomial as PD with KP = K, KD = K Kh); zeta = ln5/sqrt(pi^2+ln^2 5), wn = pi/sqrt(1-zeta^2) = sqrt(pi^2+ln^2 5)"
  args: {plant: "1/(s^2+s)", zeta: "log(5)/sqrt(pi^2+log(5)^2)", wn: "sqrt(pi^2+log(5)^2)"}
  expect:
    KP: "pi**2 + log(5)**2"
    KD: "2*log(5) - 1"
    zero: "-(pi**2 + log(5)**2)/(2*log(5) - 1)"
    zeta: "log(5)/sqrt(pi**2 + log(5)**2)"
    wn: "sqrt(pi**2 + log(5)**2)"
  approx: {KP: [12.46, 0.01], KD: [2.2189, 0.0001]}

- id: motor-pd-zeta-sqrt2-over-2
  family: pd
  source: "textbook-style (Franklin ch. 4/5 DC-motor position loop 4/(s(s+2))): zeta = sqrt(2)/2, wn = 10"
  args: {plant: "4/(s(s+2))", zeta: "sqrt(2)/2", wn: "10"}
  expect: {KP: "25", KD: "(5*sqrt(2) - 1)/2", zero: "-50/(5*sqrt(2) - 1)", zeta: "sqrt(2)/2", wn: "10"}

- id: plant-with-stiffness
  family: pd
  source: "textbook-style: PD on 1/(s^2+2s+5): s^2 + (2+KD)s + (5+KP) = s^2 + 4s + 16"
  args: {plant: "1/(s^2+2s+5)", zeta: "1/2", wn: "4"}
  expect: {KP: "11", KD: "2", zero: "-11/2", zeta: "1/2", wn: "4"}

- id: settling-time-spec
  family: pd
  source: "textbook-style (Nise ch. 4 specs: Ts = 4/(zeta wn) = 1 s with zeta = 0.8 gives wn = 5) on 1/(s^2+s)"
  args: {plant: "1/(s^2+s)", zeta: "4/5", wn: "5"}
  expect: {KP: "25", KD: "7", zero: "-25/7", zeta: "4/5", wn: "5"}

- id: overshoot-and-settling-spec-exact
  family: pd
  source: "textbook-style (Nise ch. 4: %OS = 10 gives zeta = ln10/sqrt(pi^2+ln^2 10); Ts = 4/(zeta wn) = 2 s) on 1/(s^2+s)"
  args: {plant: "1/(s^2+s)", zeta: "log(10)/sqrt(pi^2+log(10)^2)", wn: "2 sqrt(pi^2+log(10)^2)/log(10)"}
  expect:
    KP: "4 + 4*pi**2/log(10)**2"
    KD: "3"
    zero: "-(4 + 4*pi**2/log(10)**2)/3"
    zeta: "log(10)/sqrt(pi**2 + log(10)**2)"
    wn: "2*sqrt(pi**2 + log(10)**2)/log(10)"

- id: em707-gains-to-zeta-wn
  family: pd
  source: "EM707 notes, inverse: wn = sqrt(KP), zeta = (1 + KD)/(2 sqrt(KP)); KP = 4, KD = 1"
  args: {plant: "1/(s^2+s)", KP: "4", KD: "1"}
  expect: {KP: "4", KD: "1", zero: "-4", zeta: "1/2", wn: "2"}

- id: em707-gains-to-zeta-wn-irrational
  family: pd
  source: "EM707 notes, inverse with KP = 2, KD = 1: wn = sqrt(2), zeta = sqrt(2)/2"
  args: {plant: "1/(s^2+s)", KP: "2", KD: "1"}
  expect: {KP: "2", KD: "1", zero: "-2", zeta: "sqrt(2)/2", wn: "sqrt(2)"}

# ---------------------------------------------------------------- disturbance rejection
- id: em707-P-first-order
  family: disturbance
  source: "EM707 notes, disturbance Example 1 (P on K0/(Ts+1))"
  args: {plant: "K0/(T s + 1)", controller: "K_P"}
  expect:
    y_ss: "(K0*K_P*(r - d_n) + K0*d_u + d_y)/(1 + K0*K_P)"
    rejected: []
    Y_R: "K0*K_P/(T*s + 1 + K0*K_P)"
    Y_Du: "K0/(T*s + 1 + K0*K_P)"
    Y_Dy: "(T*s + 1)/(T*s + 1 + K0*K_P)"
    Y_Dn: "-K0*K_P/(T*s + 1 + K0*K_P)"

- id: em707-PI-first-order
  family: disturbance
  source: "EM707 notes, disturbance Example 2 (PI): y_ss = r - d_n, du and dy rejected for any gains"
  args: {plant: "K0/(T s + 1)", controller: "K_P + K_I/s"}
  expect:
    y_ss: "r - d_n"
    rejected: [du, dy]
    Y_R: "K0*(K_P*s + K_I)/(T*s**2 + (K0*K_P + 1)*s + K0*K_I)"
    Y_Du: "K0*s/(T*s**2 + (K0*K_P + 1)*s + K0*K_I)"
    Y_Dy: "s*(T*s + 1)/(T*s**2 + (K0*K_P + 1)*s + K0*K_I)"
    Y_Dn: "-K0*(K_P*s + K_I)/(T*s**2 + (K0*K_P + 1)*s + K0*K_I)"

- id: em707-PD-first-order
  family: disturbance
  source: "EM707 notes, disturbance Example 3 (PD): the same y_ss as P"
  args: {plant: "K0/(T s + 1)", controller: "K_P + K_D s"}
  expect:
    y_ss: "(K0*K_P*(r - d_n) + K0*d_u + d_y)/(1 + K0*K_P)"
    rejected: []
    Y_Du: "K0/(T*s + 1 + K0*(K_P + K_D*s))"

- id: em707-PID-first-order
  family: disturbance
  source: "EM707 notes, disturbance Example 4 (PID): y_ss = r - d_n"
  args: {plant: "K0/(T s + 1)", controller: "K_P + K_I/s + K_D s"}
  expect:
    y_ss: "r - d_n"
    rejected: [du, dy]
    Y_Dy: "(T*s + 1)*s/((K0*K_D + T)*s**2 + (K0*K_P + 1)*s + K0*K_I)"

- id: nise-7.7-step-disturbance
  family: disturbance
  source: "Nise, ch. 7, Example 7.7 (as remembered): G1 = 1000, G2 = 1/(s(s+25)); e(oo) = -1/1000 for a unit step disturbance"
  args: {plant: "1/(s(s+25))", controller: "1000"}
  expect:
    y_ss: "r + d_u/1000 - d_n"
    rejected: [dy]
    Y_R: "1000/(s**2 + 25*s + 1000)"
    Y_Du: "1/(s**2 + 25*s + 1000)"
    Y_Dy: "s*(s + 25)/(s**2 + 25*s + 1000)"
    Y_Dn: "-1000/(s**2 + 25*s + 1000)"
    stable: true

- id: nise-7.7-with-amplitudes
  family: disturbance
  source: "Nise ch. 7 Example 7.7 loop with given step amplitudes r = 2, du = 1, dy = 3, dn = 1 (textbook-style)"
  args: {plant: "1/(s(s+25))", controller: "1000", r: "2", du: "1", dy: "3", dn: "1"}
  expect: {y_ss: "1001/1000", rejected: [dy], stable: true}

- id: P-numeric-first-order
  family: disturbance
  source: "textbook-style (EM707 Example 1 with K0 = 2, T = 1, KP = 10): y_ss = (20 r + 2 du + dy - 20 dn)/21"
  args: {plant: "2/(s+1)", controller: "10", r: "1", du: "1", dy: "1", dn: "1/2"}
  expect: {y_ss: "13/21", rejected: [], stable: true}

- id: PI-numeric-first-order
  family: disturbance
  source: "textbook-style (EM707 Example 2 with K0 = 2, T = 1, KP = 10, KI = 5): loop s^2+21s+10"
  args: {plant: "2/(s+1)", controller: "10 + 5/s", r: "1", du: "1", dy: "1", dn: "1/2"}
  expect: {y_ss: "1/2", rejected: [du, dy], stable: true}

- id: unstable-loop-no-output-steady-state
  family: disturbance
  source: "textbook-style: P = 1/(s-1), K = 1/2 gives the closed-loop pole s = 1/2"
  args: {plant: "1/(s-1)", controller: "1/2"}
  expect: {y_ss: null, stable: false}
