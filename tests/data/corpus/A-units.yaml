# Corpus A — numeric answers whose question has a unit. Labelled by the instructor, independently
# of the grader. A bare number is read in the unit the question asks; a prefix of that unit (ms for
# s) is fine; a different unit (s for a frequency, Hz for rad/s, rpm, mA for rad) is rejected.
# "%": the expected value is a fraction; a percentage with its % sign is the same value.
category: units
items:
  # ---------------------------------------------------------------- pt
  # Oscillation frequency at K* = 55/4 for G = (s+2)/(s(s-1)(s+11)): sqrt(11)/2 = 1.6583 rad/s
  - id: units-pt-001
    lang: pt
    medium: moodle
    spec: &u_w55
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
      mistakes:
        - {expected: "11/4", note: "omega-squared"}
        - {expected: "sqrt(11)/(4*pi)", note: "hertz"}
    answer: "1,658 rad/s"
    accept: true
    why: "decimal comma, unit asked"
  - id: units-pt-002
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "1,66 rad/s"
    accept: true
  - id: units-pt-003
    lang: pt
    medium: paper
    spec: *u_w55
    answer: "1,7 rad/s"
    accept: false
    why: "too few significant figures (3 asked)"
  - id: units-pt-004
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "1,658 s"
    accept: false
    why: "wrong unit: a time for a frequency"
  - id: units-pt-005
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "1,658 Hz"
    accept: false
    why: "different quantity: 1.658 Hz is 10.4 rad/s"
  - id: units-pt-006
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "0,264 Hz"
    accept: false
    why: "the question asks rad/s; this is the course's 'hertz' mistake (ω/2π)"
  - id: units-pt-007
    lang: pt
    medium: paper
    spec: *u_w55
    answer: "1,6583 rad/seg"
    accept: true
    why: "'seg' is the Portuguese abbreviation of segundo"
  - id: units-pt-008
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "1.658 rad/s"
    accept: true
    why: "decimal point is fine in Portuguese too"
  - id: units-pt-009
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: "1,658"
    accept: true
    why: "bare number, read in the unit asked"
  # Notes' example: sqrt(6)/2 = 1.2247 rad/s at K = 15/2
  - id: units-pt-010
    lang: pt
    medium: moodle
    spec: &u_w6
      type: number
      expected: "sqrt(6)/2"
      unit: "rad/s"
    answer: "1,22 rad/s"
    accept: true
  - id: units-pt-011
    lang: pt
    medium: moodle
    spec: *u_w6
    answer: "1,23 rad/s"
    accept: false
    why: "badly rounded: 1.2247 rounds to 1.22"
  - id: units-pt-012
    lang: pt
    medium: paper
    spec: *u_w6
    answer: "ω = 1,225 rad/s"
    accept: true
  - id: units-pt-013
    lang: pt
    medium: moodle
    spec: *u_w6
    answer: "2,45 rad/s"
    accept: false
    why: "sqrt(6) without the /2"
  # Three stable poles 1/((s+1)(s+2)(s+3)): sqrt(11) = 3.3166 rad/s
  - id: units-pt-014
    lang: pt
    medium: moodle
    spec: &u_w11
      type: number
      expected: "sqrt(11)"
      unit: "rad/s"
      mistakes:
        - {expected: "11", note: "omega-squared"}
    answer: "3,32 rad/s"
    accept: true
  - id: units-pt-015
    lang: pt
    medium: moodle
    spec: *u_w11
    answer: "3,317 rad/s"
    accept: true
  - id: units-pt-016
    lang: pt
    medium: moodle
    spec: *u_w11
    answer: "11 rad/s"
    accept: false
    why: "ω² instead of ω"
  - id: units-pt-017
    lang: pt
    medium: moodle
    spec: *u_w11
    answer: "3,32 rpm"
    accept: false
    why: "wrong unit"
  # Overshoot of T_m for zeta = 1/2: exp(-pi/sqrt(3)) = 0.16303
  - id: units-pt-018
    lang: pt
    medium: moodle
    spec: &u_mp
      type: number
      expected: "exp(-pi/sqrt(3))"
      unit: "%"
    answer: "16,3 %"
    accept: true
    why: "percentage of the fraction 0.163"
  - id: units-pt-019
    lang: pt
    medium: moodle
    spec: *u_mp
    answer: "16,3%"
    accept: true
  - id: units-pt-020
    lang: pt
    medium: moodle
    spec: *u_mp
    answer: "0,163"
    accept: true
    why: "the fraction itself"
  - id: units-pt-021
    lang: pt
    medium: paper
    spec: *u_mp
    answer: "16 %"
    accept: false
    why: "2 significant figures"
  - id: units-pt-022
    lang: pt
    medium: moodle
    spec: *u_mp
    answer: "16,30 %"
    accept: true
  - id: units-pt-023
    lang: pt
    medium: moodle
    spec: *u_mp
    answer: "0,163 %"
    accept: false
    why: "0.163 % is the fraction 0.00163"
  # P control, K0 = 1, T = 2, K_P = 7: closed-loop time constant T/(1 + K0 K_P) = 1/4 s
  - id: units-pt-024
    lang: pt
    medium: moodle
    spec: &u_tau
      type: number
      expected: "1/4"
      unit: "s"
      mistakes:
        - {expected: "2", note: "open-loop-time-constant"}
    answer: "0,25 s"
    accept: true
  - id: units-pt-025
    lang: pt
    medium: moodle
    spec: *u_tau
    answer: "250 ms"
    accept: true
    why: "milliseconds: the same value"
  - id: units-pt-026
    lang: pt
    medium: paper
    spec: *u_tau
    answer: "τ = 1/4 s"
    accept: true
  - id: units-pt-027
    lang: pt
    medium: moodle
    spec: *u_tau
    answer: "0,25 Hz"
    accept: false
    why: "wrong unit"
  - id: units-pt-028
    lang: pt
    medium: moodle
    spec: *u_tau
    answer: "250"
    accept: false
    why: "bare 250 is read in seconds"
  - id: units-pt-029
    lang: pt
    medium: moodle
    spec: *u_tau
    answer: "2 s"
    accept: false
    why: "open-loop time constant T"
  # Settling time 4/(zeta wn) = 2 s for zeta = 1/2, wn = 4
  - id: units-pt-030
    lang: pt
    medium: moodle
    spec: &u_ts2
      type: number
      expected: "2"
      unit: "s"
      mistakes:
        - {expected: "3/2", note: "ts-5-percent"}
        - {expected: "1", note: "ts-4-over-wn"}
    answer: "2 s"
    accept: true
  - id: units-pt-031
    lang: pt
    medium: paper
    spec: *u_ts2
    answer: "ts = 2 seg"
    accept: true
  - id: units-pt-032
    lang: pt
    medium: moodle
    spec: *u_ts2
    answer: "2000 ms"
    accept: true
  - id: units-pt-033
    lang: pt
    medium: moodle
    spec: *u_ts2
    answer: "2 min"
    accept: false
    why: "wrong unit"
  - id: units-pt-034
    lang: pt
    medium: moodle
    spec: *u_ts2
    answer: "1,5 s"
    accept: false
    why: "5 % criterion (3/(ζωn)); the question asks 2 %"
  # Notes' sensor example: y -> 50 [rad], e_ss = 10 [mA]
  - id: units-pt-035
    lang: pt
    medium: moodle
    spec: &u_yss
      type: number
      expected: "50"
      unit: "rad"
    answer: "50 rad"
    accept: true
  - id: units-pt-036
    lang: pt
    medium: moodle
    spec: *u_yss
    answer: "50 mA"
    accept: false
    why: "y is in rad; mA is the unit of r and z"
  - id: units-pt-037
    lang: pt
    medium: moodle
    spec: &u_ess
      type: number
      expected: "10"
      unit: "mA"
    answer: "10 mA"
    accept: true
  - id: units-pt-038
    lang: pt
    medium: moodle
    spec: *u_ess
    answer: "10 rad"
    accept: false
    why: "e = r - z is in mA"
  # Peak time of T_m, zeta = 1/2, wn = 4: pi/(2 sqrt 3) = 0.9069 s
  - id: units-pt-039
    lang: pt
    medium: moodle
    spec: &u_tp
      type: number
      expected: "pi/(2*sqrt(3))"
      unit: "s"
    answer: "0,907 s"
    accept: true
  - id: units-pt-040
    lang: pt
    medium: moodle
    spec: *u_tp
    answer: "907 ms"
    accept: true
  - id: units-pt-041
    lang: pt
    medium: moodle
    spec: *u_tp
    answer: "0,91 s"
    accept: false
    why: "2 significant figures"

  - id: units-pt-042
    lang: pt
    medium: moodle
    spec: *u_w55
    answer: '1,658 rad/s²'
    accept: false
    why: "wrong unit (an angular acceleration)"
  - id: units-pt-043
    lang: pt
    medium: moodle
    spec: *u_mp
    answer: '1,63 %'
    accept: false
    why: "wrong scale: 0.163 is 16.3 %"
  - id: units-pt-044
    lang: pt
    medium: moodle
    spec: *u_tau
    answer: '25 ms'
    accept: false
    why: "25 ms is 0.025 s"
  - id: units-pt-045
    lang: pt
    medium: moodle
    spec: *u_tp
    answer: '0,907 rad/s'
    accept: false
    why: "wrong unit for a time"
  - id: units-pt-046
    lang: pt
    medium: moodle
    spec: *u_ts2
    answer: '2 Hz'
    accept: false
    why: "wrong unit for a time"

  - id: units-pt-047
    lang: pt
    medium: moodle
    spec: &u_w55_p4
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
      precision: 4
    answer: "1,658 rad/s"
    accept: true
    why: "4 significant figures asked and given"
  - id: units-pt-048
    lang: pt
    medium: moodle
    spec: *u_w55_p4
    answer: "1,66 rad/s"
    accept: false
    why: "this question asks 4 significant figures"

  # ---------------------------------------------------------------- en
  - id: units-en-001
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.658 rad/s"
    accept: true
  - id: units-en-002
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.66 rad/s"
    accept: true
  - id: units-en-003
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.658 s"
    accept: false
    why: "wrong unit"
  - id: units-en-004
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.658 Hz"
    accept: false
    why: "a different quantity"
  - id: units-en-005
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1,658 rad/s"
    accept: false
    why: "decimal comma in English"
  - id: units-en-006
    lang: en
    medium: paper
    spec: *u_w55
    answer: "1.6583 rad/sec"
    accept: true
  - id: units-en-007
    lang: en
    medium: notebook
    spec: *u_w55
    answer: "1.658rad/s"
    accept: true
    why: "no space before the unit"
  - id: units-en-008
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.7 rad/s"
    accept: false
    why: "too few digits"
  - id: units-en-009
    lang: en
    medium: moodle
    spec: *u_w55
    answer: "1.658 rad"
    accept: false
    why: "rad is an angle, not a frequency"
  - id: units-en-010
    lang: en
    medium: moodle
    spec: *u_w6
    answer: "1.224 rad/s"
    accept: true
    why: "tricky: truncated, not rounded, but within a relative 1e-3 of 1.22474"
  - id: units-en-011
    lang: en
    medium: moodle
    spec: *u_w6
    answer: "1.2 rad/s"
    accept: false
    why: "2 significant figures"
  - id: units-en-012
    lang: en
    medium: moodle
    spec: *u_w11
    answer: "3.32 rad/s"
    accept: true
  - id: units-en-013
    lang: en
    medium: moodle
    spec: *u_w11
    answer: "0.528 Hz"
    accept: false
    why: "rad/s asked; ω/2π in Hz is the 'hertz' mistake"
  - id: units-en-014
    lang: en
    medium: moodle
    spec: *u_w11
    answer: "3.31 rad/s"
    accept: false
    why: "badly rounded (3.3166 -> 3.32)"
  # K_P = 10, K_D = 4 on 1/(s^2 + 2s): wn = sqrt(10), ts = 4/3 s
  - id: units-en-015
    lang: en
    medium: moodle
    spec: &u_wn10
      type: number
      expected: "sqrt(10)"
      unit: "rad/s"
      mistakes:
        - {expected: "10", note: "wn-not-sqrt"}
    answer: "3.16 rad/s"
    accept: true
  - id: units-en-016
    lang: en
    medium: notebook
    spec: *u_wn10
    answer: "wn = 3.162 rad/s"
    accept: true
  - id: units-en-017
    lang: en
    medium: moodle
    spec: *u_wn10
    answer: "10 rad/s"
    accept: false
    why: "wn² instead of wn"
  - id: units-en-018
    lang: en
    medium: moodle
    spec: *u_wn10
    answer: "3.16 s"
    accept: false
    why: "wrong unit"
  - id: units-en-019
    lang: en
    medium: moodle
    spec: *u_mp
    answer: "16.3 %"
    accept: true
    why: "percentage of the fraction 0.163"
  - id: units-en-020
    lang: en
    medium: moodle
    spec: *u_mp
    answer: "16.3%"
    accept: true
  - id: units-en-021
    lang: en
    medium: notebook
    spec: *u_mp
    answer: "0.163"
    accept: true
  - id: units-en-022
    lang: en
    medium: moodle
    spec: *u_mp
    answer: "16,3 %"
    accept: false
    why: "decimal comma in English"
  - id: units-en-023
    lang: en
    medium: moodle
    spec: *u_mp
    answer: "16.3"
    accept: false
    why: "ambiguous: without % it is the fraction 16.3 (1630 %); must be asked to rewrite"
  - id: units-en-024
    lang: en
    medium: moodle
    spec: *u_mp
    answer: "0.16"
    accept: false
    why: "2 significant figures"
  - id: units-en-025
    lang: en
    medium: moodle
    spec: *u_tau
    answer: "0.25 s"
    accept: true
  - id: units-en-026
    lang: en
    medium: moodle
    spec: *u_tau
    answer: "250 ms"
    accept: true
  - id: units-en-027
    lang: en
    medium: moodle
    spec: *u_tau
    answer: "0.25 ms"
    accept: false
    why: "wrong prefix: 0.25 ms is 1/4000 s"
  - id: units-en-028
    lang: en
    medium: notebook
    spec: *u_tau
    answer: ".25 s"
    accept: true
    why: "leading dot"
  - id: units-en-029
    lang: en
    medium: paper
    spec: *u_tau
    answer: "0.25 sec"
    accept: true
  - id: units-en-030
    lang: en
    medium: moodle
    spec: &u_ts43
      type: number
      expected: "4/3"
      unit: "s"
    answer: "1.33 s"
    accept: true
  - id: units-en-031
    lang: en
    medium: moodle
    spec: *u_ts43
    answer: "1.3 s"
    accept: false
    why: "2 significant figures"
  - id: units-en-032
    lang: en
    medium: moodle
    spec: *u_ts43
    answer: "4/3 s"
    accept: true
  - id: units-en-033
    lang: en
    medium: moodle
    spec: *u_ts43
    answer: "1.33 rad/s"
    accept: false
    why: "wrong unit"
  - id: units-en-034
    lang: en
    medium: moodle
    spec: *u_yss
    answer: "50 rad"
    accept: true
  - id: units-en-035
    lang: en
    medium: moodle
    spec: *u_yss
    answer: "50 mA"
    accept: false
    why: "y is in rad"
  - id: units-en-036
    lang: en
    medium: moodle
    spec: *u_ess
    answer: "10"
    accept: true
    why: "bare number, read in the unit asked"
  - id: units-en-037
    lang: en
    medium: moodle
    spec: *u_tp
    answer: "0.907 s"
    accept: true
  - id: units-en-038
    lang: en
    medium: moodle
    spec: *u_tp
    answer: "0.907 Hz"
    accept: false
    why: "wrong unit"
  - id: units-en-039
    lang: en
    medium: moodle
    spec: *u_ts2
    answer: "2.0 s"
    accept: true
  - id: units-en-040
    lang: en
    medium: moodle
    spec: *u_ts2
    answer: "1 s"
    accept: false
    why: "4/ωn instead of 4/(ζωn)"
  - id: units-en-041
    lang: en
    medium: moodle
    spec: *u_w6
    answer: '1.22 Hz'
    accept: false
    why: "a different quantity"
  - id: units-en-042
    lang: en
    medium: moodle
    spec: *u_ts43
    answer: '0.75 s'
    accept: false
    why: "inverted: ζωn/4 instead of 4/(ζωn)"
  - id: units-en-043
    lang: en
    medium: moodle
    spec: *u_tau
    answer: '0.25 rad/s'
    accept: false
    why: "wrong unit for a time constant"
  - id: units-en-044
    lang: en
    medium: moodle
    spec: *u_mp
    answer: '0.163 %'
    accept: false
    why: "0.163 % is the fraction 0.00163"
  - id: units-en-045
    lang: en
    medium: moodle
    spec: *u_yss
    answer: '50 mrad'
    accept: false
    why: "wrong prefix: 50 mrad is 0.05 rad"
  - id: units-en-046
    lang: en
    medium: moodle
    spec: *u_w55_p4
    answer: "1.6583 rad/s"
    accept: true
  - id: units-en-047
    lang: en
    medium: moodle
    spec: *u_w55_p4
    answer: "1.66 rad/s"
    accept: false
    why: "this question asks 4 significant figures"
