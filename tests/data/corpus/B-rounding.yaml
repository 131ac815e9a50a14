# Corpus B, category 6: rounding.
# Labels follow the course policy: 3 significant figures asked; a decimal equal to the exact
# value is right whatever its digits; otherwise it must show >= 3 significant figures and lie
# within max(half a unit of its last digit, 1e-3 relative) of the exact value. Exact forms
# (integers, fractions, radicals) are compared exactly. Counts are integers ("2.0" is 2).
# Values come from `exgen solve` on plants of the banks and of the notes:
#   omega at K* for (s+2)/(s(s-1)(s+11)):  K* = 55/4, omega = sqrt(11)/2 = 1.65831...
#   notes: K(s+1)/(s(s-1)(s+6)):            K* = 15/2, omega = sqrt(6)/2 = 1.22474...
#   sensor 1/(s(s+2)), H = 3/(s+3):         K* = 10,   omega = sqrt(6)   = 2.44948...
#   1/((s+1)(s+2)(s+3)):                    -6 < K < 60, omega = sqrt(11) = 3.31662...
#   (s+1)/(s(s-1)(s+5)):                    K > 20/3, omega = sqrt(15)/3 = 1.29099...
#   (s+2)/(s(s-2)(s+7)):                    K > 70/3, omega = 2 sqrt(21)/3 = 3.05505...
#   G = 20/((s+1)(s+2)), unit step:         Kp = 10, e_ss = 1/11 = 0.090909...
#   P, 2/(3s+1), K_P = 5, r=2, du=1, dy=1/2, dn=1/10:   y_ss = 43/22 = 1.95454...,  Y/Du = 2/(3s+11)
#   PD, 4/(2s+1), K = 3 + s/2, r=1, du=2, dy=1, dn=1/5: y_ss = 93/65 = 1.43076...
#   PD on 1/(s^2+s), zeta=1/2, wn=4: K_P=16, K_D=3, zero -16/3, alpha 3/16, poles -2 +- 2 sqrt(3) j
#   PD on 1/(s^2+s), Mp = 10 %, tp = 1 s: zeta wn = ln 10, wn^2 = pi^2 + ln(10)^2 = 15.1715...
#   P on 1/(s^2+s), K_P = 3: poles of s^2 + s + 3 = -1/2 +- (sqrt(11)/2) j
#   (s+2)(s^2+1296) = s^3 + 2s^2 + 1296s + 2592: row of zeros, auxiliary polynomial s^2 + 1296
category: rounding
items:
  # ---------------------------------------------------------------- pt
  - id: rounding-pt-001
    lang: pt
    medium: paper
    spec: &omega11
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
    answer: '1,66'
    accept: true
    why: "3 algarismos significativos, vírgula decimal"
  - id: rounding-pt-002
    lang: pt
    medium: moodle
    spec: *omega11
    answer: '1.66'
    accept: true
    why: "ponto decimal numa questão em português também é legível"
  - id: rounding-pt-003
    lang: pt
    medium: paper
    spec: *omega11
    answer: '1,658'
    accept: true
  - id: rounding-pt-004
    lang: pt
    medium: paper
    spec: *omega11
    answer: '1,65'
    accept: false
    why: "truncado: 1,6583 - 1,65 = 0,0083 > 0,005 (meia unidade) e erro relativo 5e-3 > 1e-3"
  - id: rounding-pt-005
    lang: pt
    medium: moodle
    spec: *omega11
    answer: '1,7'
    accept: false
    why: "só 2 algarismos significativos"
  - id: rounding-pt-006
    lang: pt
    medium: paper
    spec: *omega11
    answer: '√11/2'
    accept: true
    why: "forma exata (radical)"
  - id: rounding-pt-007
    lang: pt
    medium: paper
    spec: *omega11
    answer: '1,66·10^0'
    accept: true
    why: "notação científica com vírgula decimal, 3 algarismos"
  - id: rounding-pt-008
    lang: pt
    medium: notebook
    spec: *omega11
    answer: '1.6583123951777'
    accept: true
    why: "saída de float do Python, mais algarismos que o pedido"
  - id: rounding-pt-009
    lang: pt
    medium: paper
    spec: *omega11
    answer: '1,655'
    accept: false
    why: "4 algarismos mas errado: |1,655 - 1,6583| = 0,0033 > max(0,0005; 0,00166)"
  - id: rounding-pt-010
    lang: pt
    medium: paper
    spec: &omega6
      type: number
      expected: "sqrt(6)/2"
      unit: "rad/s"
    answer: '1,22'
    accept: true
    why: "1,2247 arredondado a 3 algarismos"
  - id: rounding-pt-011
    lang: pt
    medium: paper
    spec: *omega6
    answer: '1,23'
    accept: false
    why: "arredondamento duplo (1,2247 -> 1,225 -> 1,23): erro 0,0053 > 0,005"
  - id: rounding-pt-012
    lang: pt
    medium: moodle
    spec: *omega6
    answer: 'sqrt(6)/2'
    accept: true
  - id: rounding-pt-013
    lang: pt
    medium: paper
    spec: *omega6
    answer: 'ω = 1,225 rad/s'
    accept: true
    why: "nome da grandeza e unidade são comentários inofensivos"
  - id: rounding-pt-014
    lang: pt
    medium: paper
    spec: &ess11
      type: number
      expected: "1/11"
    answer: '0,0909'
    accept: true
  - id: rounding-pt-015
    lang: pt
    medium: moodle
    spec: *ess11
    answer: '0,091'
    accept: false
    why: "só 2 algarismos significativos (os zeros à esquerda não contam)"
  - id: rounding-pt-016
    lang: pt
    medium: paper
    spec: *ess11
    answer: '9,09·10^-2'
    accept: true
  - id: rounding-pt-017
    lang: pt
    medium: paper
    spec: *ess11
    answer: '1/11'
    accept: true
    why: "fração exata"
  - id: rounding-pt-018
    lang: pt
    medium: paper
    spec: *ess11
    answer: '0,09'
    accept: false
    why: "1 algarismo significativo"
  - id: rounding-pt-019
    lang: pt
    medium: paper
    spec: &kcr152
      type: number
      expected: "15/2"
    answer: '7,5'
    accept: true
    why: "decimal igual ao valor exato"
  - id: rounding-pt-020
    lang: pt
    medium: paper
    spec: *kcr152
    answer: '7,503'
    accept: true
    why: "erro relativo 4e-4 < 1e-3"
  - id: rounding-pt-021
    lang: pt
    medium: moodle
    spec: *kcr152
    answer: '7,52'
    accept: false
    why: "erro 0,02 > max(0,005; 0,0075)"
  - id: rounding-pt-022
    lang: pt
    medium: paper
    spec: *kcr152
    answer: '8'
    accept: false
    why: "inteiro exato 8 diferente de 15/2 (arredondado a inteiro)"
  - id: rounding-pt-023
    lang: pt
    medium: paper
    spec: &kp1296
      type: number
      expected: "1296"
    answer: '1297'
    accept: false
    why: "inteiro exato errado: 1297 != 1296"
  - id: rounding-pt-024
    lang: pt
    medium: moodle
    spec: *kp1296
    answer: '1.296'
    accept: false
    why: "ambíguo em português: ponto de milhar (1296) ou ponto decimal (1,296)"
  - id: rounding-pt-025
    lang: pt
    medium: paper
    spec: *kp1296
    answer: '1,296·10^3'
    accept: true
    why: "notação científica igual ao valor exato"
  - id: rounding-pt-026
    lang: pt
    medium: paper
    spec: &aux1296
      type: polynomial
      expected: "s^2 + 1296"
      variable: s
      names: [s]
    answer: 's^2 + 1297'
    accept: false
    why: "coeficiente inteiro errado (1297 != 1296)"
  - id: rounding-pt-027
    lang: pt
    medium: paper
    spec: *aux1296
    answer: 's² + 1296'
    accept: true
  - id: rounding-pt-028
    lang: pt
    medium: moodle
    spec: &rhp2
      type: integer
      expected: "2"
    answer: '2,0'
    accept: true
    why: "contagem: 2,0 raízes é 2"
  - id: rounding-pt-029
    lang: pt
    medium: paper
    spec: *rhp2
    answer: '2 raízes no semiplano direito'
    accept: true
    why: "valor certo com comentário"
  - id: rounding-pt-030
    lang: pt
    medium: paper
    spec: &yss4322
      type: number
      expected: "43/22"
    answer: '1,95'
    accept: true
    why: "1,9545 -> 1,95 (erro 0,0045 < 0,005)"
  - id: rounding-pt-031
    lang: pt
    medium: paper
    spec: *yss4322
    answer: '1,96'
    accept: false
    why: "erro 0,0055 > max(0,005; 0,002)"
  - id: rounding-pt-032
    lang: pt
    medium: paper
    spec: &poles3
      type: list
      expected: "[-1/2 + sqrt(11)/2*j, -1/2 - sqrt(11)/2*j]"
    answer: '-0,5 ± 1,66j'
    accept: true
    why: "par conjugado com parte imaginária em 3 algarismos"
  - id: rounding-pt-033
    lang: pt
    medium: paper
    spec: *poles3
    answer: '-0,5 ± 1,65j'
    accept: false
    why: "parte imaginária truncada (1,6583 -> 1,65)"
  - id: rounding-pt-034
    lang: pt
    medium: paper
    spec: &polespd
      type: list
      expected: "[-2 + 2*sqrt(3)*j, -2 - 2*sqrt(3)*j]"
    answer: '-2 ± j3,46'
    accept: true
    why: "notação de engenharia j antes do número; 2√3 = 3,464"
  - id: rounding-pt-035
    lang: pt
    medium: paper
    spec: &gainsmp
      type: assignments
      expected: {"K_P": "pi^2 + ln(10)^2", "K_D": "2*ln(10) - 1"}
      names: [K_P, K_D]
    answer: 'K_P = 15,2; K_D = 3,61'
    accept: true
  - id: rounding-pt-036
    lang: pt
    medium: moodle
    spec: *gainsmp
    answer: 'Kp = 15,2; Kd = 3,6'
    accept: false
    why: "K_D com só 2 algarismos significativos"
  - id: rounding-pt-037
    lang: pt
    medium: paper
    spec: &tfdu
      type: tf
      expected: "2/(3*s + 11)"
      variable: s
      names: [s]
    answer: '0,667/(s + 3,67)'
    accept: true
    why: "forma mônica com coeficientes em 3 algarismos (2/3, 11/3)"
  - id: rounding-pt-038
    lang: pt
    medium: paper
    spec: &charmp
      type: polynomial
      expected: "s^2 + 2*ln(10)*s + pi^2 + ln(10)^2"
      variable: s
      names: [s]
    answer: 's^2 + 4,61s + 15,2'
    accept: true
  - id: rounding-pt-039
    lang: pt
    medium: paper
    spec: &range203
      type: set
      expected: "(20/3, oo)"
      variable: K
      names: [K]
    answer: 'K > 6,67'
    accept: true
    why: "extremo arredondado a 3 algarismos"
  - id: rounding-pt-040
    lang: pt
    medium: moodle
    spec: *range203
    answer: 'K > 6,7'
    accept: false
    why: "extremo com só 2 algarismos significativos"
  - id: rounding-pt-041
    lang: pt
    medium: paper
    spec: &omega11p2
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
      precision: 2
    answer: '1,7'
    accept: true
    why: "a questão pede 2 algarismos significativos"
  - id: rounding-pt-042
    lang: pt
    medium: paper
    spec: &table5
      type: table
      expected: [["1", "24", "-25"], ["2", "48", "-50"], ["8", "96"], ["24", "-50"], ["338/3"], ["-50"]]
    answer: |
      1 | 24 | -25
      2 | 48 | -50
      8 | 96
      24 | -50
      112,7
      -50
    accept: true
    why: "338/3 = 112,67 arredondado (4 algarismos); colunas separadas por |"
  - id: rounding-pt-043
    lang: pt
    medium: paper
    spec: &zeropd
      type: number
      expected: "-16/3"
    answer: '-5,33'
    accept: true
  - id: rounding-pt-044
    lang: pt
    medium: paper
    spec: &alpha316
      type: number
      expected: "3/16"
    answer: '0,1875'
    accept: true
    why: "decimal exato"
  - id: rounding-pt-045
    lang: pt
    medium: moodle
    spec: *alpha316
    answer: '0,19'
    accept: false
    why: "2 algarismos significativos"
  - id: rounding-pt-046
    lang: pt
    medium: paper
    spec: &kv110
      type: number
      expected: "1/10"
    answer: '0,1'
    accept: true
    why: "decimal igual ao valor exato: vale com 1 algarismo"
  - id: rounding-pt-047
    lang: pt
    medium: paper
    spec: &zetamp
      type: number
      expected: "ln(10)/sqrt(pi^2 + ln(10)^2)"
    answer: 'ξ ≈ 0,591'
    accept: true
    why: "ξ é o ζ dos livros brasileiros; ≈ é inofensivo"
  - id: rounding-pt-048
    lang: pt
    medium: paper
    spec: *zetamp
    answer: '0,59'
    accept: false
    why: "2 algarismos significativos"
  - id: rounding-pt-049
    lang: pt
    medium: paper
    spec: &omega6s
      type: number
      expected: "sqrt(6)"
      unit: "rad/s"
    answer: '2,44'
    accept: false
    why: "truncado: 2,4495 -> 2,44 (erro 0,0095)"
  - id: rounding-pt-050
    lang: pt
    medium: paper
    spec: *omega6s
    answer: '2,45 rad/s'
    accept: true
  - id: rounding-pt-051
    lang: pt
    medium: paper
    spec: &ess14
      type: number
      expected: "1/4"
    answer: '0,25'
    accept: true
    why: "decimal exato de 1/4 (e_ss = 2/K com K = 8)"
  - id: rounding-pt-052
    lang: pt
    medium: paper
    spec: *ess14
    answer: '2/8'
    accept: true
    why: "fração não simplificada, mas igual"
  - id: rounding-pt-053
    lang: pt
    medium: moodle
    spec: *ess14
    answer: '0,3'
    accept: false
    why: "1 algarismo e diferente de 0,25"

  # ---------------------------------------------------------------- en
  - id: rounding-en-001
    lang: en
    medium: paper
    spec: *omega11
    answer: '1.66'
    accept: true
  - id: rounding-en-002
    lang: en
    medium: moodle
    spec: *omega11
    answer: '1.658'
    accept: true
  - id: rounding-en-003
    lang: en
    medium: paper
    spec: *omega11
    answer: '1.65'
    accept: false
    why: "truncated: 1.6583 - 1.65 = 0.0083 > 0.005 and relative error 5e-3 > 1e-3"
  - id: rounding-en-004
    lang: en
    medium: moodle
    spec: *omega11
    answer: '1.7'
    accept: false
    why: "only 2 significant figures"
  - id: rounding-en-005
    lang: en
    medium: notebook
    spec: *omega11
    answer: '1.66e0'
    accept: true
  - id: rounding-en-006
    lang: en
    medium: moodle
    spec: *omega11
    answer: '1,658'
    accept: false
    why: "decimal comma in English (1,658 reads as one thousand six hundred fifty-eight)"
  - id: rounding-en-007
    lang: en
    medium: paper
    spec: *omega11
    answer: 'sqrt(11)/2 rad/s'
    accept: true
  - id: rounding-en-008
    lang: en
    medium: notebook
    spec: *omega11
    answer: 'np.sqrt(11)/2'
    accept: true
    why: "numpy spelling of the exact radical"
  - id: rounding-en-009
    lang: en
    medium: paper
    spec: *omega11
    answer: '1.659'
    accept: true
    why: "off by 1 in the 4th digit but within the relative 1e-3 (0.0007 < 0.00166)"
  - id: rounding-en-010
    lang: en
    medium: paper
    spec: *omega6
    answer: '1.22'
    accept: true
  - id: rounding-en-011
    lang: en
    medium: paper
    spec: *omega6
    answer: '1.2'
    accept: false
    why: "2 significant figures"
  - id: rounding-en-012
    lang: en
    medium: moodle
    spec: *omega6
    answer: '1.23'
    accept: false
    why: "double rounding 1.2247 -> 1.225 -> 1.23: error 0.0053 > 0.005"
  - id: rounding-en-013
    lang: en
    medium: paper
    spec: *omega6s
    answer: '2.45'
    accept: true
  - id: rounding-en-014
    lang: en
    medium: paper
    spec: *omega6s
    answer: '2.44 rad/s'
    accept: false
    why: "truncated: 2.4495 -> 2.44"
  - id: rounding-en-015
    lang: en
    medium: paper
    spec: &omega11full
      type: number
      expected: "sqrt(11)"
      unit: "rad/s"
    answer: '3.32 rad/s'
    accept: true
  - id: rounding-en-016
    lang: en
    medium: moodle
    spec: *omega11full
    answer: '3.31'
    accept: false
    why: "truncated: 3.3166 -> 3.31 (error 0.0066 > 0.005)"
  - id: rounding-en-017
    lang: en
    medium: paper
    spec: *ess11
    answer: '0.0909'
    accept: true
  - id: rounding-en-018
    lang: en
    medium: notebook
    spec: *ess11
    answer: '9.09e-2'
    accept: true
  - id: rounding-en-019
    lang: en
    medium: moodle
    spec: *ess11
    answer: '0.091'
    accept: false
    why: "2 significant figures (leading zeros do not count)"
  - id: rounding-en-020
    lang: en
    medium: notebook
    spec: *ess11
    answer: '0.09090909090909091'
    accept: true
  - id: rounding-en-021
    lang: en
    medium: paper
    spec: *kcr152
    answer: '7.50'
    accept: true
  - id: rounding-en-022
    lang: en
    medium: paper
    spec: *kcr152
    answer: '7.505'
    accept: true
    why: "relative error 6.7e-4 < 1e-3"
  - id: rounding-en-023
    lang: en
    medium: moodle
    spec: *kcr152
    answer: '7.51'
    accept: false
    why: "error 0.01 > max(0.005, 0.0075)"
  - id: rounding-en-024
    lang: en
    medium: notebook
    spec: *kp1296
    answer: '1296.0'
    accept: true
    why: "decimal equal to the exact value"
  - id: rounding-en-025
    lang: en
    medium: paper
    spec: *kp1296
    answer: '1297'
    accept: false
    why: "wrong exact integer"
  - id: rounding-en-026
    lang: en
    medium: paper
    spec: *kp1296
    answer: '1,296'
    accept: true
    why: "English thousands separator: one thousand two hundred ninety-six"
  - id: rounding-en-027
    lang: en
    medium: notebook
    spec: *kp1296
    answer: '1.30e3'
    accept: true
    why: "a decimal with 3 significant figures; 1300 - 1296 = 4 < half a unit of its last digit (5)"
  - id: rounding-en-028
    lang: en
    medium: paper
    spec: *kp1296
    answer: '1300'
    accept: false
    why: "an exact integer, compared exactly: 1300 != 1296"
  - id: rounding-en-029
    lang: en
    medium: paper
    spec: *aux1296
    answer: 's^2 + 1297'
    accept: false
    why: "wrong integer coefficient"
  - id: rounding-en-030
    lang: en
    medium: notebook
    spec: *aux1296
    answer: 's**2 + 1296'
    accept: true
  - id: rounding-en-031
    lang: en
    medium: notebook
    spec: *rhp2
    answer: '2.0'
    accept: true
    why: "a count: 2.0 roots is 2"
  - id: rounding-en-032
    lang: en
    medium: paper
    spec: *rhp2
    answer: '3.0'
    accept: false
    why: "wrong count"
  - id: rounding-en-033
    lang: en
    medium: paper
    spec: &yss9365
      type: number
      expected: "93/65"
    answer: '1.43'
    accept: true
  - id: rounding-en-034
    lang: en
    medium: moodle
    spec: *yss9365
    answer: '1.4'
    accept: false
    why: "2 significant figures"
  - id: rounding-en-035
    lang: en
    medium: paper
    spec: *poles3
    answer: '-0.5 ± 1.66j'
    accept: true
  - id: rounding-en-036
    lang: en
    medium: notebook
    spec: *poles3
    answer: '[-0.5+1.658j, -0.5-1.658j]'
    accept: true
  - id: rounding-en-037
    lang: en
    medium: moodle
    spec: *poles3
    answer: '-0.5 ± 1.7j'
    accept: false
    why: "imaginary part with 2 significant figures"
  - id: rounding-en-038
    lang: en
    medium: paper
    spec: &poleup
      type: complex
      expected: "-1/2 + sqrt(11)/2*j"
    answer: '-0.5 + 1.66j'
    accept: true
  - id: rounding-en-039
    lang: en
    medium: paper
    spec: *poleup
    answer: '-1/2 + 1.65j'
    accept: false
    why: "imaginary part truncated"
  - id: rounding-en-040
    lang: en
    medium: paper
    spec: *polespd
    answer: '-2 ± 3.47j'
    accept: false
    why: "2*sqrt(3) = 3.4641: 3.47 is off by 0.0059 > 0.005"
  - id: rounding-en-041
    lang: en
    medium: paper
    spec: *polespd
    answer: '-2 ± 3.464j'
    accept: true
  - id: rounding-en-042
    lang: en
    medium: paper
    spec: *gainsmp
    answer: 'K_P = 15.17, K_D = 3.605'
    accept: true
  - id: rounding-en-043
    lang: en
    medium: paper
    spec: *gainsmp
    answer: 'K_P = 15.1, K_D = 3.60'
    accept: false
    why: "both truncated: 15.17 -> 15.1 and 3.605 -> 3.60"
  - id: rounding-en-044
    lang: en
    medium: paper
    spec: *tfdu
    answer: '0.182/(0.273*s + 1)'
    accept: true
    why: "normalized to a unit constant term: 2/11 and 3/11 in 3 significant figures"
  - id: rounding-en-045
    lang: en
    medium: moodle
    spec: *tfdu
    answer: '0.67/(s + 3.67)'
    accept: false
    why: "numerator 0.67 has 2 significant figures"
  - id: rounding-en-046
    lang: en
    medium: paper
    spec: *charmp
    answer: 's^2 + 4.60s + 15.2'
    accept: false
    why: "2 ln 10 = 4.6052 truncated to 4.60 (error 0.0052 > 0.005)"
  - id: rounding-en-047
    lang: en
    medium: notebook
    spec: *charmp
    answer: 's**2 + 4.605*s + 15.17'
    accept: true
  - id: rounding-en-048
    lang: en
    medium: paper
    spec: &range703
      type: set
      expected: "(70/3, oo)"
      variable: K
      names: [K]
    answer: '(23.3, oo)'
    accept: true
  - id: rounding-en-049
    lang: en
    medium: moodle
    spec: *range703
    answer: 'K > 23.4'
    accept: false
    why: "23.333 rounds to 23.3"
  - id: rounding-en-050
    lang: en
    medium: paper
    spec: &omega703
      type: number
      expected: "2*sqrt(21)/3"
      unit: "rad/s"
    answer: '3.06'
    accept: true
    why: "3.0551 -> 3.06 (error 0.0049 < 0.005)"
  - id: rounding-en-051
    lang: en
    medium: paper
    spec: *omega703
    answer: '3.05'
    accept: false
    why: "truncated: error 0.0051 > 0.005"
  - id: rounding-en-052
    lang: en
    medium: paper
    spec: &wnmp
      type: number
      expected: "sqrt(pi^2 + ln(10)^2)"
      unit: "rad/s"
    answer: 'wn = 3.90 rad/s'
    accept: true
  - id: rounding-en-053
    lang: en
    medium: paper
    spec: *wnmp
    answer: '3.89'
    accept: false
    why: "3.8951 truncated"
  - id: rounding-en-054
    lang: en
    medium: paper
    spec: &kv18
      type: number
      expected: "1/8"
    answer: '0.125'
    accept: true
  - id: rounding-en-055
    lang: en
    medium: moodle
    spec: *kv18
    answer: '0.13'
    accept: false
    why: "2 significant figures"
  - id: rounding-en-056
    lang: en
    medium: moodle
    spec: *table5
    answer: '1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112.67; -50'
    accept: true
  - id: rounding-en-057
    lang: en
    medium: paper
    spec: *table5
    answer: '1, 24, -25; 2, 48, -50; 8, 96; 24, -50; 112; -50'
    accept: false
    why: "338/3 = 112.67 written as the integer 112"
  - id: rounding-en-058
    lang: en
    medium: paper
    spec: &omega11p4
      type: number
      expected: "sqrt(11)/2"
      unit: "rad/s"
      precision: 4
    answer: '1.66'
    accept: false
    why: "the question asks for 4 significant figures"
  - id: rounding-en-059
    lang: en
    medium: paper
    spec: *omega11p4
    answer: '1.658'
    accept: true
  - id: rounding-en-060
    lang: en
    medium: paper
    spec: *zeropd
    answer: '-5.34'
    accept: false
    why: "-16/3 = -5.333: error 0.0067 > 0.005"
  - id: rounding-en-061
    lang: en
    medium: notebook
    spec: *ess14
    answer: '0.25'
    accept: true
    why: "exact decimal"
  - id: rounding-en-062
    lang: en
    medium: paper
    spec: *ess14
    answer: '0.250'
    accept: true
  - id: rounding-en-063
    lang: en
    medium: paper
    spec: *ess14
    answer: '0.249'
    accept: false
    why: "a decimal not equal to 1/4: error 0.001 > max(0.0005, 0.00025)"
