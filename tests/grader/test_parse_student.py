"""Issue 11: what students really write (LaTeX, words, notation), in both languages.

Each case is graded through ``grader.evaluate`` (the stage-0 rewrite
``grader.parse.student.prepare`` runs before the answer type reads the text)."""

import pytest

from grader import evaluate
from grader.parse import ParseError
from grader.parse.student import latex, prepare

KCR = {"type": "number", "expected": "15/2"}
W = {"type": "number", "expected": "sqrt(11)/2"}
INF = {"type": "number", "expected": "oo"}
TWO = {"type": "integer", "expected": "2"}
ZERO = {"type": "integer", "expected": "0"}
ONE = {"type": "integer", "expected": "1"}
ABOVE = {"type": "set", "expected": "K > 15/2", "variable": "K"}
BETWEEN = {"type": "set", "expected": "0 < K < 20", "variable": "K"}
ALL = {"type": "set", "expected": "reals", "variable": "K"}
PAIR = {"type": "list", "expected": "-1+2j, -1-2j"}
THREE = {"type": "list", "expected": "-1, -2, -3"}
NONE = {"type": "list", "expected": "[]"}
Z = {"type": "complex", "expected": "-1+2j"}
TF = {"type": "tf", "expected": "10/(s^2+2*s+10)", "variable": "s"}
EXPR = {"type": "expression", "expected": "exp(-t)-exp(-2*t)", "names": ["t"]}
POLY = {"type": "polynomial", "expected": "s^3+5*s^2+(K-6)*s+K", "variable": "s", "names": ["K"]}
PD = {"type": "assignments", "expected": {"K_P": "16", "K_D": "3"}}
NOK = {"type": "set", "expected": "EmptySet", "variable": "K"}
VERDICT = {"type": "choice", "expected": "unstable", "options": [
    {"id": "stable", "label": {"en": "stable", "pt": "estável"}},
    {"id": "marginal", "label": {"en": "marginally stable", "pt": "marginalmente estável"}},
    {"id": "unstable", "label": {"en": "unstable", "pt": "instável"}}]}
KV = {"type": "number", "expected": "5/4"}
NOT_REJECTED = {"type": "yesno", "expected": False}
POLAR = {"type": "complex", "expected": "-3 + 4j"}

ACCEPTED = [
    # 2. LaTeX
    (KCR, r"\frac{15}{2}", "pt"), (KCR, r"$K_{cr} = \dfrac{15}{2}$", "pt"),
    (KCR, r"\tfrac{15}{2}", "en"), (KCR, r"\(K^* = 7.5\)", "en"), (KCR, r"\frac{15}2", "en"),
    (KCR, r"\frac{15}{2} = 7{,}5", "pt"), (KCR, "7{.}5", "en"),
    (W, r"\frac{\sqrt{11}}{2}", "en"), (W, r"\sqrt{\frac{11}{4}}", "pt"),
    (W, r"\frac{1}{2}\sqrt{11}", "en"), (W, r"\sqrt[2]{11} \cdot 0.5", "en"),
    (W, r"0.5 \times \sqrt{11}", "pt"),
    (INF, r"\infty", "en"), (INF, r"e_{ss} \to \infty", "pt"),
    (ABOVE, r"K \in (7.5, \infty)", "en"), (ABOVE, r"K \in \left(\frac{15}{2}, +\infty\right)", "pt"),
    (ABOVE, r"K > \frac{15}{2}", "pt"), (ABOVE, r"\{K \in \mathbb{R} \mid K > 7{,}5\}", "pt"),
    (BETWEEN, r"$0 < K < 20$", "pt"), (BETWEEN, r"\left(0,\, 20\right)", "en"),
    (TF, r"\frac{10}{s^{2}+2s+10}", "en"), (TF, r"T(s) = \dfrac{10}{s^{2} + 2 s + 10}", "pt"),
    (EXPR, r"e^{-t} - e^{-2t}", "pt"), (EXPR, r"\exp(-t) - \exp(-2t)", "en"),
    (POLY, r"s^{3} + 5s^{2} + \left(K-6\right)s + K = 0", "pt"),
    (PD, r"K_{P}=16,\ K_{D}=3", "pt"), (PD, r"K_P = 16,\; K_D = 3", "en"),
    (PD, r"K_P = 4^2 = 16;\quad K_D = 3", "pt"),
    (PAIR, r"-1 \pm 2j", "en"), (TWO, "$2$", "en"), (ONE, "$1$", "pt"),
    # 4. words
    (TWO, "duas", "pt"), (TWO, "dois", "pt"), (TWO, "two", "en"), (TWO, "Two roots in the RHP", "en"),
    (TWO, "2 raízes", "pt"), (TWO, "Duas raízes no semiplano direito", "pt"), (TWO, "type 2", "en"),
    (TWO, "tipo 2", "pt"), (TWO, "type two", "en"), (TWO, "2 (±j)", "en"), (TWO, "duas: ±j", "pt"),
    (ONE, "sistema do tipo um", "pt"), (ONE, "tipo 1", "pt"),
    (ZERO, "nenhuma", "pt"), (ZERO, "nenhum", "pt"), (ZERO, "zero", "en"), (ZERO, "none", "en"),
    (ZERO, "não há raízes no SPD", "pt"), (ZERO, "no roots", "en"), (ZERO, "0 (two on the jw axis)", "en"),
    (NONE, "não há zeros", "pt"), (NONE, "nenhum", "pt"), (NONE, "none", "en"), (NONE, "no zeros", "en"),
    (INF, "Infinito", "pt"), (INF, "infinita", "pt"), (INF, "INFINITO", "pt"), (INF, "infinite", "en"),
    (INF, "tende a infinito", "pt"), (INF, "o erro tende ao infinito", "pt"),
    (INF, "tends to infinity", "en"), (INF, "goes to infinity", "en"), (INF, "+∞", "en"), (INF, "inf", "en"),
    (ALL, "todo K", "pt"), (ALL, "qualquer K", "pt"), (ALL, "para todo K", "pt"), (ALL, "all K", "en"),
    (ALL, "for every real K", "en"), (ALL, "any K", "en"),
    (BETWEEN, "K entre 0 e 20", "pt"), (BETWEEN, "K between 0 and 20", "en"),
    (BETWEEN, "K positivo e menor que 20", "pt"), (BETWEEN, "K positive and less than 20", "en"),
    (BETWEEN, "K maior que zero e menor que vinte", "pt"),
    (ABOVE, "K maior que 7,5", "pt"), (ABOVE, "K greater than 7.5", "en"),
    (ABOVE, "K > 7,5 (acima do ganho crítico)", "pt"),
    (KCR, "7,5 (ganho crítico)", "pt"), (KCR, "7.5 (critical gain)", "en"),
    (KCR, "sete e meio", "pt"), (KCR, "seven and a half", "en"),
    # 5. notation
    (PAIR, "-1 ± j2", "en"), (PAIR, "-1 ± j2", "pt"), (PAIR, "-1 +- 2j", "pt"), (PAIR, "-1+-2j", "en"),
    (PAIR, "s = -1 ± 2j", "pt"), (PAIR, "s1 = -1 + 2j, s2 = -1 - 2j", "en"),
    (PAIR, "s1 = -1 + 2j; s2 = -1 - 2j", "pt"), (PAIR, r"s_{1,2} = -1 \pm j2", "en"),
    (THREE, "-1, -2 e -3", "pt"), (THREE, "-1; -2 e -3", "pt"), (THREE, "-1, -2 and -3", "en"),
    (THREE, "s = -1, -2, -3", "en"),
    (Z, "-1 + j2", "en"), (Z, "-1 + j2", "pt"), (Z, "complex(-1, 2)", "en"),
    (POLY, "s^3 + 5s^2 + (K-6)s + K = 0", "en"),
    (KCR, "K ≈ 7,5", "pt"), (KCR, "K = 7,5", "pt"), (KCR, "Kcr = 7,5", "pt"), (KCR, "≈ 7.5", "en"),
    (KCR, "15/2 = 7.5", "en"), (W, "ω = 1,658", "pt"), (W, "w = 1.658", "en"),
    (PD, "K_P = 16 K_D = 3", "en"), (PD, "K_P = 16 K_D = 3", "pt"), (PD, "K_P: 16, K_D: 3", "en"),
    (PD, "K_P: 16; K_D: 3", "pt"), (PD, "K_P = 16 e K_D = 3", "pt"), (PD, "K_P = 16 and K_D = 3", "en"),
    (PD, "{'K_P': 16, 'K_D': 3}", "en"),
    (TWO, "há duas raízes no SPD", "pt"), (ONE, "uma raiz", "pt"), (ONE, "one root", "en"),
    (ABOVE, "o sistema é estável para K > 7,5", "pt"), (ABOVE, "stable for K > 7.5", "en"),
    (ABOVE, "K deve ser maior que 7,5", "pt"), (ABOVE, "K must be greater than 7.5", "en"),
    (KCR, "aproximadamente 7,5", "pt"), (KCR, "approx. 7.5", "en"), (KCR, "K vale 7,5", "pt"),
    (KCR, "K* is 7.5", "en"), (POLY, "0 = s^3 + 5s^2 + (K-6)s + K", "pt"),
    # 6. found by corpus C: a sentence's full stop, empty-set words, a bound given twice or
    # after a name, left sides of a transfer function, a label that is also an id, s⁻¹
    (KCR, "7,5.", "pt"), (ABOVE, "K > 7.5.", "en"), (TF, "10/(s^2+2s+10).", "en"),
    (PD, "K_P = 16; K_D = 3.", "pt"),
    (NOK, "no K", "en"), (NOK, "nenhum valor de K", "pt"), (NOK, "não existe K", "pt"),
    (NOK, "none", "en"), (NOK, "there is no K", "en"),
    (ABOVE, "K > K_cr = 7,5", "pt"), (ABOVE, "K > 15/2 = 7.5", "en"),
    (TF, "Y(s)/R(s) = 10/(s^2+2s+10)", "en"), (TF, "C(s)/R(s) = 10/(s^2+2s+10)", "pt"),
    (TF, "T(s) = Y(s)/R(s) = 10/(s^2+2s+10)", "en"), (TF, "G(s)H(s) = 10/(s^2+2s+10)", "en"),
    (VERDICT, "it's unstable.", "en"), (VERDICT, "the system is unstable", "en"),
    (KV, "1.25 s⁻¹", "en"), (KV, "1,25 s^-1", "pt"),
    # 7. found by corpus D: numpy's printing, a count then its reason, Tipo I, hedges in a
    # parenthesized reason, gains without "=", a chain with a decimal comma, e^(2.214j)
    (THREE, "array([-1.+0.j, -2.+0.j, -3.+0.j])", "en"), (THREE, "[-1., -2., -3.]", "en"),
    (THREE, "array([-3., -2., -1.])", "pt"), (ONE, "Tipo I", "pt"), (ONE, "type I", "en"),
    (TWO, "2, since there are two sign changes", "en"), (TWO, "2 trocas de sinal, logo 2 raízes", "pt"),
    (ONE, "one root in the right half-plane", "en"),
    (NOT_REJECTED, "Não; só atenua (y_ss depende de d_u)", "pt"),
    (PD, "K_P 16 K_D 3", "en"), (PD, "K_P = 32/2 = 16; K_D = 3,0", "pt"),
    (POLAR, r"5e^{j2.214}", "en"),
]


@pytest.mark.parametrize("spec,text,lang", ACCEPTED, ids=[f"{c[2]}:{c[1]}" for c in ACCEPTED])
def test_accepted(spec, text, lang):
    v = evaluate(spec, text, lang=lang)
    assert v.correct, (text, v.note, v.feedback)


REFUSED = [
    (KCR, r"\frac{2}{15}", "pt"), (W, r"\sqrt{11/2}", "pt"), (TWO, "três", "pt"), (TWO, "one", "en"),
    (ABOVE, "K menor que 7,5", "pt"), (ABOVE, "K less than 7.5", "en"), (INF, "menos infinito", "pt"),
    (INF, "minus infinity", "en"), (ALL, "K positivo", "pt"), (NONE, "-1", "en"),
    (PD, "K_P = 4^2 = 17; K_D = 3", "pt"), (TWO, "2 ou 3", "pt"), (TWO, "2 or 3", "en"),
    (TWO, "não sei, 2?", "pt"), (ABOVE, "instável para K > 7,5", "pt"),
    (ABOVE, "unstable for K > 7.5", "en"), (KCR, "15/2 = 7.6", "en"),
    (NOK, "no K > 0", "en"), (NOK, "K > 0", "en"), (ABOVE, "K > K_cr", "pt"),
    (ABOVE, "K > 15/2 = 7.6", "en"), (VERDICT, "the system is stable", "en"),
    (VERDICT, "stable or unstable", "en"), (KV, "1.25/s", "en"),
    (VERDICT, "stable; unstable", "en"), (VERDICT, "unstable; marginal", "en"),
    (TWO, "~2", "en"), (TWO, "cerca de 2", "pt"), (TWO, "2 2", "en"),
]


@pytest.mark.parametrize("spec,text,lang", REFUSED, ids=[f"{c[2]}:{c[1]}" for c in REFUSED])
def test_refused(spec, text, lang):
    v = evaluate(spec, text, lang=lang)
    assert not v.correct, (text, v.note, v.feedback)


AMBIGUOUS = [
    (W, r"\sqrt11/2", "pt", "chaves"), (W, r"\sqrt11/2", "en", "braces"),
    (EXPR, "e^-t - e^-2t", "en", "parentheses"), (EXPR, "e^-t - e^-2t", "pt", "parênteses"),
    (TF, "1/2s", "en", "parentheses"), (TF, "1/2s", "pt", "parênteses"),
    (TF, "(9s+6)/s(s^2+3s+9)", "en", "parentheses"), (EXPR, "e^2t", "pt", "parênteses"),
    (KCR, "15/2 = 7.6", "en", "one value"), (KCR, "15/2 = 7,6", "pt", "um só valor"),
]


@pytest.mark.parametrize("spec,text,lang,hint", AMBIGUOUS, ids=[f"{c[2]}:{c[1]}" for c in AMBIGUOUS])
def test_ambiguous_is_asked_not_guessed(spec, text, lang, hint):
    v = evaluate(spec, text, lang=lang)
    assert not v.correct and v.note == "ambiguous", (text, v.note, v.feedback)
    assert hint in v.feedback, v.feedback


def test_remark_is_shown_as_ignored():
    v = evaluate(KCR, "7,5 (ganho crítico)", lang="pt")
    assert v.correct and "ignorado" in v.understood and "ganho crítico" in v.understood
    v = evaluate(KCR, "7.5 (critical gain)", lang="en")
    assert v.correct and "ignored" in v.understood and "critical gain" in v.understood


def test_parenthesized_math_is_not_a_remark():
    assert prepare("sqrt(Kp)", "en", "expression")[0] == "sqrt(Kp)"
    assert prepare("(3s + 16)/(s² + 4s + 16)", "en", "tf")[1] == []
    assert prepare("2 (s+1)", "en", "expression")[1] == []


def test_latex_conversion():
    assert latex(r"\frac{a}{b}") == "((a)/(b))"
    assert latex(r"e^{-2t}") == "e^(-2t)"
    assert latex(r"\sqrt[3]{8}") == "(8)^(1/(3))"
    assert latex("s^2 + 1") == "s^2 + 1"  # no LaTeX: unchanged
    with pytest.raises(ParseError) as info:
        latex(r"\sqrt11")
    assert info.value.note == "ambiguous"


def test_echo_shows_numbers_as_typed():
    assert "-1 + 2j" in evaluate(Z, "-1 + j2", lang="en").understood


def test_echo_shows_decimal_imaginary_parts_as_typed():
    spec = {"type": "complex", "expected": "-1/2 - sqrt(3)/2*j"}
    assert evaluate(spec, "-0.5 - 0.866j", lang="en").understood.endswith("-0.5 - 0.866j")
    assert evaluate(spec, "-0,5 - 0,866j", lang="pt").understood.endswith("-0,5 - 0,866j")
