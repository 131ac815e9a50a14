# Corpus D: complex-number answers (a closed-loop pole, a root on the jω axis),
# rectangular, engineering j, polar and exponential forms, pt decimal commas.
# Labelled by someone who has not read the grader; accept = full credit.
category: complex
items:
  - id: D-complex-001
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 + 3.46j'
    accept: true
    why: '3 significant figures on each part'
  - id: D-complex-002
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '-2+j2√3'
    accept: true
    why: 'exact, engineering j'
  - id: D-complex-003
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '−2 + 3,46i'
    accept: true
    why: 'unicode minus, pt decimal comma, i'
  - id: D-complex-004
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 - 3.46j'
    accept: false
    why: 'the conjugate (negative imaginary part)'
  - id: D-complex-005
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 + 3.5j'
    accept: false
    why: 'imaginary part with 2 significant figures'
  - id: D-complex-006
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 + 3.464j'
    accept: true
    why: '4 significant figures'
  - id: D-complex-007
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '2 + 3.46j'
    accept: false
    why: 'wrong sign of the real part'
  - id: D-complex-008
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '-2 + j3,46'
    accept: true
    why: 'engineering j before a pt decimal'
  - id: D-complex-009
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '-2 + 2√3 j'
    accept: true
    why: 'exact'
  - id: D-complex-010
    lang: en
    medium: notebook
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '(-2+3.4641016151377544j)'
    accept: true
    why: 'Python complex repr'
  - id: D-complex-011
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: 's = -2 + j3.46'
    accept: true
    why: 's = before; decimal point accepted in pt too'
  - id: D-complex-012
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 ± 3.46j'
    accept: false
    why: 'two values given where one is asked'
  - id: D-complex-013
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: 'p = -2 + j 3,46'
    accept: true
    why: 'name = before the value, j then a space'
  - id: D-complex-014
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 + j√12'
    accept: true
    why: '√12 = 2√3'
  - id: D-complex-015
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2+3.46'
    accept: false
    why: 'j forgotten: a real number'
  - id: D-complex-016
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '3,46j - 2'
    accept: true
    why: 'terms in another order'
  - id: D-complex-017
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '4∠120°'
    accept: true
    why: 'polar form, exactly -2 + j2√3; the title does not ask for a + jb'
  - id: D-complex-018
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '4e^{j2π/3}'
    accept: true
    why: 'exponential form, exactly equal'
  - id: D-complex-019
    lang: en
    medium: notebook
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '4*exp(2*pi*1j/3)'
    accept: true
    why: 'exponential form in Python syntax, exact'
  - id: D-complex-020
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "A malha fechada é s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). Qual é o polo de malha fechada com parte imaginária positiva?", "id": "D-complex.dominant"}
    answer: '-2 + 2\sqrt{3}j'
    accept: true
    why: 'LaTeX sqrt typed in Moodle'
  - id: D-complex-021
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-2 + 2*sqrt(3)*I", "points": 1, "title": "The closed loop is s^2 + 4s + 16 (ζ = 1/2, ω_n = 4 rad/s). What is the closed-loop pole with positive imaginary part?", "id": "D-complex.dominant"}
    answer: '-2 + 2sqrt(3)i'
    accept: true
    why: 'exact, i'
  - id: D-complex-022
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '-3+4j'
    accept: true
    why: 'exact'
  - id: D-complex-023
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '−3 + 4i'
    accept: true
    why: 'unicode minus, i'
  - id: D-complex-024
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '-3 + j4'
    accept: true
    why: 'engineering j'
  - id: D-complex-025
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '-3+4j.'
    accept: true
    why: 'trailing full stop'
  - id: D-complex-026
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '5∠126.87°'
    accept: true
    why: 'polar form with 5 significant figures of the angle'
  - id: D-complex-027
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '5∠126,9°'
    accept: true
    why: 'polar, pt decimal comma, within 1e-3 of each part'
  - id: D-complex-028
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '5e^{j2.214}'
    accept: true
    why: 'exponential form, angle in radians to 4 figures'
  - id: D-complex-029
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '-3 - 4j'
    accept: false
    why: 'conjugate'
  - id: D-complex-030
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '3 + 4j'
    accept: false
    why: 'wrong sign of the real part'
  - id: D-complex-031
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '-4 + 3j'
    accept: false
    why: 'parts swapped'
  - id: D-complex-032
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '-3 + 4'
    accept: false
    why: 'j forgotten'
  - id: D-complex-033
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '- 3 + 4 j'
    accept: true
    why: 'spaces everywhere'
  - id: D-complex-034
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '-3+4*j'
    accept: true
    why: 'explicit product'
  - id: D-complex-035
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: '-3+4I'
    accept: true
    why: 'SymPy''s I'
  - id: D-complex-036
    lang: en
    medium: notebook
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "The dominant closed-loop poles are the roots of s^2 + 6s + 25. Give the dominant pole in the upper half plane (any exact or 3-figure form).", "id": "D-complex.pole-34"}
    answer: 'complex(-3, 4)'
    accept: true
    why: 'Python''s complex(-3, 4) is exactly -3 + 4j'
  - id: D-complex-037
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '5∠53,13°'
    accept: false
    why: 'angle measured from the negative real axis: that is 3 + 4j'
  - id: D-complex-038
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-3 + 4*I", "points": 1, "title": "Os polos dominantes de malha fechada são as raízes de s^2 + 6s + 25. Dê o polo dominante do semiplano superior (qualquer forma exata ou com 3 algarismos).", "id": "D-complex.pole-34"}
    answer: '-3,0 + 4,0i'
    accept: true
    why: 'decimals equal to the exact value'
  - id: D-complex-039
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: 'j√5'
    accept: true
    why: 'exact'
  - id: D-complex-040
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '√5 j'
    accept: true
    why: 'exact'
  - id: D-complex-041
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '2.24j'
    accept: true
    why: '3 significant figures'
  - id: D-complex-042
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: '2,24j'
    accept: true
    why: 'pt decimal comma'
  - id: D-complex-043
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: 'j2.236'
    accept: true
    why: '4 significant figures'
  - id: D-complex-044
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: '0 + 2,24j'
    accept: true
    why: 'zero real part written'
  - id: D-complex-045
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '√5'
    accept: false
    why: 'j forgotten: this is the frequency, not the root'
  - id: D-complex-046
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: '±j√5'
    accept: false
    why: 'two roots given where the one on the positive axis is asked'
  - id: D-complex-047
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '2.2j'
    accept: false
    why: '2 significant figures'
  - id: D-complex-048
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: '-j√5'
    accept: false
    why: 'the root on the negative imaginary axis'
  - id: D-complex-049
    lang: en
    medium: notebook
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '1j*sqrt(5)'
    accept: true
    why: 'Python-style product'
  - id: D-complex-050
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: 's = j2,236'
    accept: true
    why: 's = before; pt decimal comma'
  - id: D-complex-051
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "At the critical gain the auxiliary polynomial is 2s^2 + 10. Which closed-loop root lies on the positive imaginary axis?", "id": "D-complex.axis"}
    answer: '5j'
    accept: false
    why: 'forgot the square root'
  - id: D-complex-052
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "sqrt(5)*I", "points": 1, "title": "No ganho crítico o polinômio auxiliar é 2s^2 + 10. Qual raiz de malha fechada está sobre o semieixo imaginário positivo?", "id": "D-complex.axis"}
    answer: 'i*sqrt(5)'
    accept: true
    why: 'exact, i'
  - id: D-complex-053
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '(-1 + j√3)/2'
    accept: true
    why: 'exact'
  - id: D-complex-054
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '-0.5 + 0.866j'
    accept: true
    why: '3 significant figures'
  - id: D-complex-055
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: '-0,5 + 0,866j'
    accept: true
    why: 'pt decimal comma'
  - id: D-complex-056
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: '-1/2 + j√3/2'
    accept: true
    why: 'exact'
  - id: D-complex-057
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '-0.5+0.87j'
    accept: false
    why: 'imaginary part with 2 significant figures'
  - id: D-complex-058
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: '-1/2 + (√3/2)j'
    accept: true
    why: 'exact with parentheses'
  - id: D-complex-059
    lang: en
    medium: paper
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '1∠120°'
    accept: true
    why: 'polar, exact'
  - id: D-complex-060
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: 'e^{j2π/3}'
    accept: true
    why: 'exponential form, exact'
  - id: D-complex-061
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '-1/2 + √3/2j'
    accept: false
    why: 'two readings: (√3/2)j or √3/(2j) = -j√3/2 (the conjugate)'
  - id: D-complex-062
    lang: pt
    medium: paper
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: '−½ + j√3/2'
    accept: true
    why: 'vulgar fraction ½ typed with a unicode keyboard'
  - id: D-complex-063
    lang: en
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A root of s^2 + s + 1 = 0 with positive imaginary part is?", "id": "D-complex.unit"}
    answer: '-0.5 - 0.866j'
    accept: false
    why: 'conjugate'
  - id: D-complex-064
    lang: pt
    medium: moodle
    spec: {"type": "complex", "expected": "-1/2 + sqrt(3)*I/2", "points": 1, "title": "A raiz de s^2 + s + 1 = 0 com parte imaginária positiva é?", "id": "D-complex.unit"}
    answer: '-1/2 + j3/2'
    accept: false
    why: 'square root lost'
