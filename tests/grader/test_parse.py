"""grader.parse and grader.text: labelled inputs and what they must mean."""

from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings, strategies as st
from sympy import (Abs, CRootOf, E, I, Integer, Rational as R, S, Symbol, atan, cos, exp, log, oo,
                   pi, sin, sqrt, tan)

from grader.parse import (Limits, ParseError, RealSet, Relation, Span, parse_assignments,
                          parse_expr, parse_list, parse_relation, parse_set, parse_table)
from grader.text import format_human, format_set, format_value

s, K, T, x = Symbol("s"), Symbol("K"), Symbol("T"), Symbol("x")
K_P, K_D, K_1 = Symbol("K_P"), Symbol("K_D"), Symbol("K_1")
zeta, omega_n, omega, epsilon, tau = (Symbol("zeta"), Symbol("omega_n"), Symbol("omega"),
                                      Symbol("epsilon"), Symbol("tau"))

PT = {"lang": "pt"}
SK = {"names": {"s", "K"}}
GAINS = {"names": {"K_P", "K_D", "s"}, "aliases": {"Kp": "K_P", "K_p": "K_P", "KP": "K_P",
                                                    "Kd": "K_D", "K_d": "K_D", "KD": "K_D"}}

EXPR_CASES = [
    # numbers: exact, from the digits
    ("integer", "42", {}, Integer(42)),
    ("decimal", "7.5", {}, R(15, 2)),
    ("leading point", ".25", {}, R(1, 4)),
    ("leading zeros", "007", {}, Integer(7)),
    ("scientific", "1e-3", {}, R(1, 1000)),
    ("scientific E+", "2.5E+2", {}, Integer(250)),
    ("scientific big", "6.02e23", {}, Integer(602) * 10**21),
    ("pt decimal comma", "7,5", PT, R(15, 2)),
    ("pt decimal point too", "7.5", PT, R(15, 2)),
    ("pt comma in an expression", "0,5s + 1", {**PT, "names": {"s"}}, s / 2 + 1),
    ("percent", "16.3%", {}, R(163, 1000)),
    ("negative", "-3", {}, Integer(-3)),
    ("double negative", "--3", {}, Integer(3)),
    ("unary plus", "+3", {}, Integer(3)),
    # operators
    ("caret", "s^2", SK, s**2),
    ("star star", "s**2", SK, s**2),
    ("power is right-associative", "2^3^2", {}, Integer(512)),
    ("minus binds looser than power", "-s^2", SK, -s**2),
    ("negative exponent", "2^-1", {}, R(1, 2)),
    ("exponent with sign and parens", "s^(-2)", SK, s**-2),
    ("nested powers multiply", "((s+1)^2)^3", SK, (s + 1)**6),
    ("root as a power", "2^(1/2)", {}, sqrt(2)),
    ("symbolic exponent", "s^K", SK, s**K),
    ("subtraction", "5 - 3 - 1", {}, Integer(1)),
    ("division left-assoc", "8/4/2", {}, Integer(1)),
    ("mixed", "(s+1)/(s^2+2s+5)", SK, (s + 1) / (s**2 + 2 * s + 5)),
    ("contract example", "K(s+1)/(s(s-1)(s+6))", SK, K * (s + 1) / (s * (s - 1) * (s + 6))),
    # implicit multiplication
    ("2s", "2s", SK, 2 * s),
    ("2 s", "2 s", SK, 2 * s),
    ("Kp s", "Kp s", {"names": {"s"}, "aliases": {"Kp": "K_P"}}, K_P * s),
    ("s(s+1)", "s(s+1)", SK, s * (s + 1)),
    ("(s+1)(s+2)", "(s+1)(s+2)", SK, (s + 1) * (s + 2)),
    ("2(s+1)", "2(s+1)", SK, 2 * (s + 1)),
    ("3sqrt(2)", "3sqrt(2)", {}, 3 * sqrt(2)),
    ("2pi", "2pi", {}, 2 * pi),
    ("a parenthesized denominator", "1/(2s)", SK, 1 / (2 * s)),
    ("K/(s(s+1))", "K/(s(s+1))", SK, K / (s * (s + 1))),
    ("explicit * keeps left-to-right", "1/2*s", SK, s / 2),
    ("square brackets group", "[s+1][s+2]", SK, (s + 1) * (s + 2)),
    ("mixed brackets", "2[s+(s+1)]", SK, 2 * (2 * s + 1)),
    ("exp(-T s)", "exp(-T s)", {"names": {"s", "T"}}, exp(-T * s)),
    # functions
    ("sqrt", "sqrt(4)", {}, Integer(2)),
    ("sqrt symbol", "sqrt(s)", SK, sqrt(s)),
    ("√ prefix", "√2", {}, sqrt(2)),
    ("√ with parens", "√(s+1)", SK, sqrt(s + 1)),
    ("2√3", "2√3", {}, 2 * sqrt(3)),
    ("exp", "exp(1)", {}, E),
    ("log", "log(2)", {}, log(2)),
    ("ln is log", "ln(2)", {}, log(2)),
    ("sin", "sin(pi/6)", {}, R(1, 2)),
    ("cos", "cos(s)", SK, cos(s)),
    ("tan", "tan(1)", {}, tan(1)),
    ("atan", "atan(1)", {}, pi / 4),
    ("abs", "abs(-3)", {}, Integer(3)),
    ("Abs", "Abs(s)", SK, Abs(s)),
    ("CRootOf", "CRootOf(x**5 - x - 1, 0)", {}, CRootOf(x**5 - x - 1, 0)),
    ("CRootOf variable needs no declaration", "CRootOf(x^5 - x - 1, 1)", SK,
     CRootOf(x**5 - x - 1, 1)),
    ("CRootOf negative index", "CRootOf(x^3 - 2, -1)", {}, CRootOf(x**3 - 2, -1)),
    # constants
    ("pi", "pi", {}, pi),
    ("π", "π", {}, pi),
    ("E", "E", {}, E),
    ("e is E when not declared", "e", SK, E),
    ("e declared is a symbol", "e", {"names": {"e"}}, Symbol("e")),
    ("e^x", "e^s", SK, exp(s)),
    ("oo", "oo", {}, oo),
    ("inf", "inf", {}, oo),
    ("infinity", "infinity", {}, oo),
    ("infinito", "infinito", PT, oo),
    ("∞", "∞", {}, oo),
    ("+∞", "+∞", {}, oo),
    ("-∞", "-∞", {}, -oo),
    # imaginary unit
    ("3j", "3j", {}, 3 * I),
    ("-2+3i", "-2+3i", {}, -2 + 3 * I),
    ("I", "I", {}, I),
    ("j with names", "-1 + 2j", SK, -1 + 2 * I),
    ("j declared is a symbol", "j", {"names": {"j"}}, Symbol("j")),
    ("imaginary off", "j", {"imaginary": False}, Symbol("j")),
    ("jw splits", "jw", {"names": {"w"}}, I * Symbol("w")),
    # Unicode a student pastes
    ("unicode minus", "−3", {}, Integer(-3)),
    ("en dash", "5 – 3", {}, Integer(2)),
    ("middle dot", "2·s", SK, 2 * s),
    ("times sign", "2×3", {}, Integer(6)),
    ("division sign", "6÷4", {}, R(3, 2)),
    ("superscript two", "s²", SK, s**2),
    ("superscript three", "s³ + 2s² + 1", SK, s**3 + 2 * s**2 + 1),
    ("superscript negative", "10⁻³", {}, R(1, 1000)),
    ("superscript then factor", "s²(s+1)", SK, s**2 * (s + 1)),
    ("non-breaking space", "2\u00a0s", SK, 2 * s),
    ("narrow no-break space", "2\u202fs", SK, 2 * s),
    ("full-width", "（s＋1）", SK, s + 1),
    ("full-width digits", "７,５", PT, R(15, 2)),
    ("zero-width space dropped", "s\u200b+1", SK, s + 1),
    ("Greek zeta", "ζ", {}, zeta),
    ("Greek omega_n", "ω_n", {}, omega_n),
    ("ωn means ω_n when ω_n is declared", "ωn", {"names": {"omega_n"}}, omega_n),
    ("2ζω_n", "2ζω_n", {"names": {"zeta", "omega_n"}}, 2 * zeta * omega_n),
    ("Greek letters are separate factors", "ζω", {}, zeta * omega),
    ("Greek epsilon", "ε", {}, epsilon),
    ("lunate epsilon", "ϵ", {}, epsilon),
    ("τs+1", "τs+1", {"names": {"tau", "s"}}, tau * s + 1),
    ("spelled Greek", "omega_n^2", {}, omega_n**2),
    ("Greek capital kappa looks like K", "Κ", {"names": {"K"}}, K),
    ("micro sign is mu", "µ", {}, Symbol("mu")),
    ("subscript digit", "K₁", {}, K_1),
    ("subscript letter", "ωₙ", {}, omega_n),
    # names: aliases, no case folding, splitting
    ("alias Kp", "Kp", GAINS, K_P),
    ("alias K_p", "K_p", GAINS, K_P),
    ("alias KP", "KP", GAINS, K_P),
    ("canonical", "K_P", GAINS, K_P),
    ("never case-folds", "k_p", {"names": {"K_P", "k_p"}}, Symbol("k_p")),
    ("Ks splits into K*s", "Ks", SK, K * s),
    ("Kps splits with an alias", "Kps", GAINS, K_P * s),
    ("K_P s + K_D", "KP s + KD", GAINS, K_P * s + K_D),
    ("any name when names is None", "foo_bar2", {}, Symbol("foo_bar2")),
    ("Greek alias target", "k", {"names": {"ζ"}, "aliases": {"k": "ζ"}}, zeta),
    ("lambda is a Greek name", "λ + 1", {}, Symbol("lambda") + 1),
    # whitespace
    ("spaces everywhere", "  ( s + 1 ) * 2  ", SK, 2 * s + 2),
    ("line break is a space", "s +\n1", SK, s + 1),
    ("tabs", "s\t+\t1", SK, s + 1),
]


@pytest.mark.parametrize("label,text,kw,expected", EXPR_CASES, ids=[c[0] for c in EXPR_CASES])
def test_expressions(label, text, kw, expected):
    value = parse_expr(text, **kw)
    assert value == expected, (text, value)


def test_decimals_are_rationals_not_floats():
    v = parse_expr("0.1")
    assert v == R(1, 10) and isinstance(v, sympy.Rational)
    assert not parse_expr("3.25 s + 0.5", names={"s"}).atoms(sympy.Float)


EXPR_ERRORS = [
    ("empty", "", {}, "empty"),
    ("blank", "   ", {}, "empty"),
    ("blank lines", "\n\n", {}, "empty"),
    ("dangling operator", "s +", SK, "unparsable"),
    # issue 11: a reading that may differ from what the student meant is asked, not guessed
    ("juxtaposed denominator", "1/2s", SK, "ambiguous"),
    ("juxtaposed denominator with a call", "K/s(s+1)", SK, "ambiguous"),
    ("exponent without parentheses", "e^-2t", {"names": {"t"}}, "ambiguous"),
    ("exponent then a factor", "e^2t", {"names": {"t"}}, "ambiguous"),
    ("unclosed parenthesis", "(s+1", SK, "unparsable"),
    ("stray closing", "s)", SK, "unparsable"),
    ("empty parentheses", "()", {}, "unparsable"),
    ("mismatched brackets", "(s+1]", SK, "unparsable"),
    ("two numbers side by side", "2 3", {}, "unparsable"),
    ("number after a factor", "s 2", SK, "unparsable"),
    ("number after parentheses", "(s+1)2", SK, "unparsable"),
    ("comma in English", "7,5", {}, "unparsable"),
    ("pt ambiguous commas", "1,2,3", PT, "unparsable"),
    ("unknown name", "x", SK, "unknown-name"),
    ("unknown name that does not split", "Kx", SK, "unknown-name"),
    ("ambiguous split", "abb", {"names": {"a", "b", "ab"}}, "unknown-name"),
    ("unknown function with names", "foo(2)", SK, "unknown-function"),
    ("known but not allowed function", "asin(1)", {}, "unknown-function"),
    ("factorial function", "factorial(5)", {}, "unknown-function"),
    ("sqrt without parentheses", "sqrt 2", {}, "unparsable"),
    ("function as a power", "sin^2(s)", SK, "unparsable"),
    ("wrong arity", "sqrt(1, 2)", {}, "unparsable"),
    ("no arguments", "exp()", {}, "unparsable"),
    ("division by zero", "1/0", {}, "unparsable"),
    ("division by a zero expression", "1/(2-2)", {}, "unparsable"),
    ("zero to a negative power", "0^-1", {}, "unparsable"),
    ("undefined oo - oo", "oo - oo", {}, "unparsable"),
    ("undefined log(0)", "log(0)", {}, "unparsable"),
    ("trailing underscore", "K_", {}, "unparsable"),
    ("double underscore", "a__b", {}, "unparsable"),
    ("leading underscore", "_x", {}, "unparsable"),
    ("quotes", "'s'", {}, "unparsable"),
    ("factorial sign", "5!", {}, "unparsable"),
    ("lone dot", "2.", {}, "unparsable"),
    ("± outside a list", "2 ± 3", {}, "unparsable"),
    ("relation in an expression", "s < 2", SK, "unparsable"),
    ("equals in an expression", "s = 2", SK, "unparsable"),
    ("Python keyword", "not s", {}, "unknown-name"),
    ("builtin", "print(1)", {}, "unknown-name"),
    ("vulgar fraction", "½", {}, "unparsable"),
    ("Arabic-Indic digits", "٣", {}, "unparsable"),
    ("control character", "s\x07", {}, "unparsable"),
    ("CRootOf of two variables", "CRootOf(x*y - 1, 0)", {}, "unparsable"),
    ("CRootOf index out of range", "CRootOf(x^2 - 2, 2)", {}, "unparsable"),
    ("CRootOf fractional index", "CRootOf(x^2 - 2, 1/2)", {}, "unparsable"),
    ("CRootOf of a non-polynomial", "CRootOf(sin(x), 0)", {}, "unparsable"),
    ("CRootOf degree too high", "CRootOf(x^17 - 2, 0)", {}, "too-large"),
    ("too long", "s+" * 1001 + "s", {}, "too-long"),
    ("too many tokens", "s+" * 600, {"limits": Limits(max_length=10_000)}, "too-long"),
    ("too deep parentheses", "(" * 61 + "s" + ")" * 61, {}, "too-deep"),
    ("too deep signs", "-" * 70 + "s", {}, "too-deep"),
    ("too many nodes", "+".join(["Ks"] * 200), SK, "too-large"),
    ("too many nodes (small limit)", "s+s+s+s+s+s", {"limits": Limits(max_nodes=5)}, "too-large"),
    ("degree too large", "s^60 * s^60 * s^60 * s^60 * s^60", SK, "too-large"),
    ("exponent too large", "s^65", SK, "exponent-too-large"),
    ("stacked exponents", "9**9**9**9", {}, "exponent-too-large"),
    ("huge numeric power", "2^(10^10)", {}, "exponent-too-large"),
    ("huge symbolic power", "(s+1)^100000", SK, "exponent-too-large"),
    ("power of a power", "((s+1)^50)^50", SK, "too-large"),
    ("literal too long", "1" * 41, {}, "literal-too-large"),
    ("literal exponent too large", "1e101", {}, "literal-too-large"),
]


@pytest.mark.parametrize("label,text,kw,note", EXPR_ERRORS, ids=[c[0] for c in EXPR_ERRORS])
def test_expression_errors(label, text, kw, note):
    with pytest.raises(ParseError) as info:
        parse_expr(text, **kw)
    err = info.value
    assert err.note == note, (text, err.note, err.message)
    for lang in ("en", "pt"):
        msg = err.message_in(lang)
        assert msg and "\n" not in msg and len(msg) < 200


def test_limits_at_the_edge_are_accepted():
    assert parse_expr("s^64", names={"s"}) == s**64
    assert parse_expr("1" * 40) == Integer("1" * 40)
    assert parse_expr("1e100") == Integer(10)**100
    assert parse_expr("(" * 59 + "s" + ")" * 59, names={"s"}) == s
    assert parse_expr("2^3000") == Integer(2)**3000


def test_error_message_and_position():
    with pytest.raises(ParseError) as info:
        parse_expr("2*s + x", names={"s"})
    err = info.value
    assert err.note == "unknown-name"
    assert err.position == 6
    assert "'x'" in err.message and "allowed: s" in err.message
    assert err.message_in("pt").startswith("nome desconhecido 'x'")
    assert err.message_in("en") == err.message == str(err)


def test_position_maps_back_to_the_original_text():
    # the superscript expands into four characters; the position must still be the original one
    with pytest.raises(ParseError) as info:
        parse_expr("s² + ζ + ?", names={"s", "zeta"})
    assert info.value.position == 9


def test_parse_error_survives_pickling():
    import pickle
    with pytest.raises(ParseError) as info:
        parse_expr("s^100", names={"s"})
    back = pickle.loads(pickle.dumps(info.value))
    assert (back.note, back.position, back.message, back.message_in("pt")) == (
        info.value.note, info.value.position, info.value.message, info.value.message_in("pt"))


def test_bad_arguments_are_programming_errors():
    with pytest.raises(ValueError):
        parse_expr("1", lang="fr")
    with pytest.raises(TypeError):
        parse_expr(None)  # type: ignore[arg-type]


def test_determinism():
    calls = [lambda: parse_expr("Ks + 7,5", names={"K", "s"}, lang="pt"),
             lambda: parse_set("K > 0 e K ≠ 1", variable="K", lang="pt"),
             lambda: parse_list("-2 ± 3j"),
             lambda: parse_table("s^2: 1 3\ns^1: 2 0", names={"s"})]
    for call in calls:
        outs = {repr(call()) for _ in range(3)}
        assert len(outs) == 1, outs


# --------------------------------------------------------------------------------------------
# relations
# --------------------------------------------------------------------------------------------

RELATIONS = [
    ("K > 7.5", Relation(K, ">", R(15, 2))),
    ("K ≥ 0", Relation(K, ">=", Integer(0))),
    ("2 <= s", Relation(Integer(2), "<=", s)),
    ("s = -1", Relation(s, "=", Integer(-1))),
    ("s == -1", Relation(s, "=", Integer(-1))),
    ("K ≠ 1", Relation(K, "!=", Integer(1))),
    ("K <> 1", Relation(K, "!=", Integer(1))),
    ("K(s+1) < s^2", Relation(K * (s + 1), "<", s**2)),
]


@pytest.mark.parametrize("text,expected", RELATIONS)
def test_relations(text, expected):
    assert parse_relation(text, names={"K", "s"}) == expected


@pytest.mark.parametrize("text", ["K", "0 < K < 1", "K >", "< 2"])
def test_relation_errors(text):
    with pytest.raises(ParseError) as info:
        parse_relation(text, names={"K"})
    assert info.value.note == "unparsable"


# --------------------------------------------------------------------------------------------
# sets
# --------------------------------------------------------------------------------------------


def sp(lo, hi, lc=False, hc=False):
    return Span(sympy.sympify(lo) if not isinstance(lo, sympy.Basic) else lo,
                sympy.sympify(hi) if not isinstance(hi, sympy.Basic) else hi, lc, hc)


def rs(*spans):
    return RealSet(spans)


HALF15 = R(15, 2)
SET_CASES = [
    ("open interval", "(0, 1)", {}, rs(sp(0, 1))),
    ("half-open (a, b]", "(0, 1]", {}, rs(sp(0, 1, False, True))),
    ("half-open [a, b)", "[0, 1)", {}, rs(sp(0, 1, True, False))),
    ("closed", "[2, 3]", {}, rs(sp(2, 3, True, True))),
    ("French open ]a, b[", "]0, 1[", {}, rs(sp(0, 1))),
    ("French ]a, b]", "]0, 1]", {}, rs(sp(0, 1, False, True))),
    ("French [a, b[", "[0, 1[", {}, rs(sp(0, 1, True, False))),
    ("pt ]7,5; +∞[", "]7,5; +∞[", PT, rs(sp(HALF15, oo))),
    ("pt (0, 1) with spaces", "(0, 1)", PT, rs(sp(0, 1))),
    ("pt (0; 1,5)", "(0; 1,5)", PT, rs(sp(0, R(3, 2)))),
    ("pt lone a,b is an interval", "(0,5)", PT, rs(sp(0, 5))),
    ("pt [0,1]", "[0,1]", PT, rs(sp(0, 1, True, True))),
    ("pt ]-1,5[", "]-1,5[", PT, rs(sp(-1, 5))),
    ("infinite ends", "(-oo, oo)", {}, RealSet.reals()),
    ("∞ end", "(-∞, 7.5)", {}, rs(sp(-oo, HALF15))),
    ("radical end", "(sqrt(2), 3)", {}, rs(sp(sqrt(2), 3))),
    ("expression ends", "(1/2 + 1, 2^3)", {}, rs(sp(R(3, 2), 8))),
    ("K > 7.5", "K > 7.5", {"variable": "K"}, rs(sp(HALF15, oo))),
    ("K > 15/2", "K > 15/2", {"variable": "K"}, rs(sp(HALF15, oo))),
    ("K >= 7.5", "K >= 7.5", {"variable": "K"}, rs(sp(HALF15, oo, True))),
    ("K ≥ 7,5 pt", "K ≥ 7,5", {"variable": "K", **PT}, rs(sp(HALF15, oo, True))),
    ("K < 2", "K < 2", {"variable": "K"}, rs(sp(-oo, 2))),
    ("K ≤ 2", "K ≤ 2", {"variable": "K"}, rs(sp(-oo, 2, False, True))),
    ("number first", "7.5 < K", {"variable": "K"}, rs(sp(HALF15, oo))),
    ("chain", "7.5 < K < 20", {"variable": "K"}, rs(sp(HALF15, 20))),
    ("chain with <=", "0 <= K < 20", {"variable": "K"}, rs(sp(0, 20, True, False))),
    ("descending chain", "20 > K > 7.5", {"variable": "K"}, rs(sp(HALF15, 20))),
    ("empty chain", "5 < K < 2", {"variable": "K"}, RealSet()),
    ("linear condition", "2K > 15", {"variable": "K"}, rs(sp(HALF15, oo))),
    ("negative coefficient", "-K > 2", {"variable": "K"}, rs(sp(-oo, -2))),
    ("linear both sides", "3K + 1 < K + 5", {"variable": "K"}, rs(sp(-oo, 2))),
    ("equality", "K = 3", {"variable": "K"}, rs(sp(3, 3, True, True))),
    ("not equal", "K != 1", {"variable": "K"}, rs(sp(-oo, 1), sp(1, oo))),
    ("K > 0 and K != 1", "K > 0 and K != 1", {"variable": "K"}, rs(sp(0, 1), sp(1, oo))),
    ("K > 0 e K ≠ 1 pt", "K > 0 e K ≠ 1", {"variable": "K", **PT}, rs(sp(0, 1), sp(1, oo))),
    ("K > 0, K != 1", "K > 0, K != 1", {"variable": "K"}, rs(sp(0, 1), sp(1, oo))),
    ("K > 0; K != 1", "K > 0; K != 1", {"variable": "K", **PT}, rs(sp(0, 1), sp(1, oo))),
    ("& and ∧", "K > 0 & K < 2 ∧ K ≠ 1", {"variable": "K"}, rs(sp(0, 1), sp(1, 2))),
    ("&&", "K > 0 && K < 2", {"variable": "K"}, rs(sp(0, 2))),
    ("union U", "(0, 1) U (1, oo)", {}, rs(sp(0, 1), sp(1, oo))),
    ("union ∪", "(0, 1) ∪ (2, 3)", {}, rs(sp(0, 1), sp(2, 3))),
    ("union or", "K < 0 or K > 1", {"variable": "K"}, rs(sp(-oo, 0), sp(1, oo))),
    ("union ou", "K < 0 ou K > 1", {"variable": "K", **PT}, rs(sp(-oo, 0), sp(1, oo))),
    ("union |", "K < 0 | K > 1", {"variable": "K"}, rs(sp(-oo, 0), sp(1, oo))),
    ("and binds tighter than or", "K > 0 and K < 1 or K > 2", {"variable": "K"},
     rs(sp(0, 1), sp(2, oo))),
    ("parenthesized conditions", "(K > 0 and K < 1) or (K > 2)", {"variable": "K"},
     rs(sp(0, 1), sp(2, oo))),
    ("expression on the left", "(K+1)/2 > 3", {"variable": "K"}, rs(sp(5, oo))),
    ("R", "R", {}, RealSet.reals()),
    ("ℝ", "ℝ", {}, RealSet.reals()),
    ("reals", "reals", {}, RealSet.reals()),
    ("{}", "{}", {}, RealSet()),
    ("∅", "∅", {}, RealSet()),
    ("empty", "empty", {}, RealSet()),
    ("vazio", "vazio", PT, RealSet()),
    ("EmptySet", "EmptySet", {}, RealSet()),
    ("single point", "{3}", {}, rs(sp(3, 3, True, True))),
    ("points", "{2, 1}", {}, rs(sp(1, 1, True, True), sp(2, 2, True, True))),
    ("points pt", "{1; 2,5}", PT, rs(sp(1, 1, True, True), sp(R(5, 2), R(5, 2), True, True))),
    ("membership", "K ∈ (0, 1)", {"variable": "K"}, rs(sp(0, 1))),
    ("membership with in", "K in [0, 1]", {"variable": "K"}, rs(sp(0, 1, True, True))),
    ("set-builder", "{K | K > 0}", {"variable": "K"}, rs(sp(0, oo))),
    ("set-builder with ∈ ℝ", "{K ∈ ℝ : K > 0}", {"variable": "K"}, rs(sp(0, oo))),
    ("difference", "R \\ {1}", {}, rs(sp(-oo, 1), sp(1, oo))),
    ("difference with minus", "ℝ - {1}", {}, rs(sp(-oo, 1), sp(1, oo))),
    ("alias of the variable", "k > 2", {"variable": "K", "aliases": {"k": "K"}}, rs(sp(2, oo))),
    ("variable inferred", "x > 2", {}, rs(sp(2, oo))),
    ("sqrt bound", "K > sqrt(2)", {"variable": "K"}, rs(sp(sqrt(2), oo))),
    ("K < oo", "K < oo", {"variable": "K"}, RealSet.reals()),
    ("K > oo", "K > oo", {"variable": "K"}, RealSet()),
    # canonical form
    ("excluded shared endpoint stays separate", "(0, 1) U (1, 2)", {}, rs(sp(0, 1), sp(1, 2))),
    ("closed shared endpoint merges", "(0, 1] U (1, 2)", {}, rs(sp(0, 2))),
    ("closed shared endpoint merges (right)", "(0, 1) U [1, 2)", {}, rs(sp(0, 2))),
    ("overlap merges", "[0, 1] U [0.5, 3]", {}, rs(sp(0, 3, True, True))),
    ("contained", "(0, 5) U [1, 2]", {}, rs(sp(0, 5))),
    ("sorted", "(5, 6) U (0, 1)", {}, rs(sp(0, 1), sp(5, 6))),
    ("point fills a hole", "(0, 1) U {1} U (1, 2)", {}, rs(sp(0, 2))),
    ("point at an end", "(0, 1) U {1}", {}, rs(sp(0, 1, False, True))),
    ("equal radicals merge", "(0, sqrt(8)) U [2sqrt(2), 3)", {}, rs(sp(0, 3))),
    ("empty interval", "(3, 3)", {}, RealSet()),
    ("degenerate closed interval", "[3, 3]", {}, rs(sp(3, 3, True, True))),
    ("intersection of intervals", "(0, 2) and [1, 3]", {}, rs(sp(1, 2, True, False))),
]


@pytest.mark.parametrize("label,text,kw,expected", SET_CASES, ids=[c[0] for c in SET_CASES])
def test_sets(label, text, kw, expected):
    value = parse_set(text, **kw)
    assert isinstance(value, RealSet)
    assert value == expected, (text, value)


SET_ERRORS = [
    ("unclosed interval", "(0, 1", {}, "unparsable"),
    ("closed infinite end", "[0, oo]", {}, "unparsable"),
    ("closed -oo", "[-oo, 0)", {}, "unparsable"),
    ("reversed interval", "(2, 1)", {}, "unparsable"),
    ("bound with a symbol", "K > x", {"variable": "K"}, "unknown-name"),
    ("wrong variable", "x > 2", {"variable": "K"}, "unknown-name"),
    ("undeclared variable", "x > 2", {"variable": "K", "names": {"K"}}, "unknown-name"),
    ("two variables", "K > x", {}, "unknown-name"),
    ("complex bound", "K > I", {"variable": "K"}, "unparsable"),
    ("complex endpoint", "(0, 1 + I)", {}, "unparsable"),
    ("nonlinear", "K^2 > 4", {"variable": "K"}, "unparsable"),
    ("no variable", "1 < 2", {"variable": "K"}, "unparsable"),
    ("comma between intervals", "(0, 1), (2, 3)", {}, "unparsable"),
    ("mixed chain", "0 < K > 1", {"variable": "K"}, "unparsable"),
    ("chain too long", "0 < K < 1 < 2", {"variable": "K"}, "unparsable"),
    ("equality in a chain", "0 = K < 1", {"variable": "K"}, "unparsable"),
    ("bare variable", "K", {"variable": "K"}, "unparsable"),
    ("pt decimal comma where ; is needed", "]0,5 2[", PT, "unparsable"),
    ("pt reversed lone pair", "(5,1)", PT, "unparsable"),
    ("infinite point", "{oo}", {}, "unparsable"),
    ("dangling union", "(0, 1) U", {}, "unparsable"),
    ("empty", "", {}, "empty"),
    ("huge bound", "K > 9^9^9", {"variable": "K"}, "exponent-too-large"),
]


@pytest.mark.parametrize("label,text,kw,note", SET_ERRORS, ids=[c[0] for c in SET_ERRORS])
def test_set_errors(label, text, kw, note):
    with pytest.raises(ParseError) as info:
        parse_set(text, **kw)
    assert info.value.note == note, (text, info.value.note, info.value.message)
    assert "\n" not in info.value.message_in("pt")


def test_realset_operations():
    a = parse_set("(0, 2]")
    b = parse_set("[1, 3)")
    assert a.union(b) == parse_set("(0, 3)")
    assert a.intersection(b) == parse_set("[1, 2]")
    assert a.complement() == parse_set("(-oo, 0] U (2, oo)")
    assert a.difference(b) == parse_set("(0, 1)")
    assert a.contains(2) and not a.contains(0) and a.contains(R(1, 2))
    assert RealSet().is_empty and not a.is_empty
    assert RealSet([Span(0, 1)]) == RealSet([Span(Integer(0), Integer(1))])
    with pytest.raises(ValueError):
        RealSet([Span(Integer(0), oo, False, True)])


# --------------------------------------------------------------------------------------------
# lists, assignments, tables
# --------------------------------------------------------------------------------------------

LIST_CASES = [
    ("poles", "-1, -2 + 3j, -2 - 3j", {}, [-1, -2 + 3 * I, -2 - 3 * I]),
    ("±", "-2 ± 3j", {}, [-2 + 3 * I, -2 - 3 * I]),
    ("+/-", "-2 +/- 3j", {}, [-2 + 3 * I, -2 - 3 * I]),
    ("± in a fraction", "(-1 ± j√3)/2", {}, [(-1 + sqrt(3) * I) / 2, (-1 - sqrt(3) * I) / 2]),
    ("leading ±", "±2", {}, [2, -2]),
    ("pt ;", "-1; -2,5", PT, [-1, R(-5, 2)]),
    ("pt , with spaces", "-1, -2", PT, [-1, -2]),
    ("semicolon in English", "1; 2", {}, [1, 2]),
    ("brackets", "[1, 2, 3]", {}, [1, 2, 3]),
    ("braces", "{1, 2}", {}, [1, 2]),
    ("parentheses", "(1, 2)", {}, [1, 2]),
    ("one item in parentheses", "(1 + 2)", {}, [3]),
    ("line breaks", "1\n2\n\n3", {}, [1, 2, 3]),
    ("trailing separator", "1, 2,", {}, [1, 2]),
    ("spaced minus is subtraction", "5 - 2, 1", {}, [3, 1]),
    ("empty brackets", "[]", {}, []),
]


@pytest.mark.parametrize("label,text,kw,expected", LIST_CASES, ids=[c[0] for c in LIST_CASES])
def test_lists(label, text, kw, expected):
    assert parse_list(text, **kw) == [sympy.sympify(v) for v in expected]


@pytest.mark.parametrize("text,kw", [
    ("-1 -2", {}),  # ambiguous: a list without commas or a subtraction?
    ("1,,2", {}),
    ("1 ± 2 ± 3", {}),
    ("1, x", {"names": {"s"}}),
    ("1,2,3", PT),
])
def test_list_errors(text, kw):
    with pytest.raises(ParseError):
        parse_list(text, **kw)


ASSIGNMENTS = [
    ("commas", "K_P = 9, K_D = 2", {}, {"K_P": 9, "K_D": 2}),
    ("semicolons", "K_P = 9; K_D = 2", {}, {"K_P": 9, "K_D": 2}),
    ("line breaks", "K_P = 9\nK_D = 2\n", {}, {"K_P": 9, "K_D": 2}),
    ("aliases", "Kp = 9, Kd = 2", GAINS, {"K_P": 9, "K_D": 2}),
    ("pt decimals", "K_P = 7,5; K_D = 0,5", PT, {"K_P": R(15, 2), "K_D": R(1, 2)}),
    ("expressions", "K_P = 3^2, K_D = 2*1 - 1/2", {}, {"K_P": 9, "K_D": R(3, 2)}),
    ("Greek", "ζ = 0.5, ωn = 2", {"names": {"zeta", "omega_n"}}, {"zeta": R(1, 2), "omega_n": 2}),
    ("pt 'e' between", "Kp = 9 e Kd = 2,5", {**GAINS, **PT}, {"K_P": 9, "K_D": R(5, 2)}),
    ("'and' between", "K_P = 9 and K_D = 2", {}, {"K_P": 9, "K_D": 2}),
    ("e as a value", "K_P = e, K_D = 2e", {}, {"K_P": E, "K_D": 2 * E}),
]


@pytest.mark.parametrize("label,text,kw,expected", ASSIGNMENTS, ids=[c[0] for c in ASSIGNMENTS])
def test_assignments(label, text, kw, expected):
    got = parse_assignments(text, **kw)
    assert got == {k: sympy.sympify(v) for k, v in expected.items()}
    assert list(got) == list(expected)  # order as written


@pytest.mark.parametrize("text,kw,note", [
    ("K_P = 9, K_P = 2", {}, "unparsable"),
    ("Kp = 9, Kd = 2, KP = 1", GAINS, "unparsable"),
    ("9 = K_P", {}, "unparsable"),
    ("K_P 9", {}, "unparsable"),
    ("K_I = 1", GAINS, "unknown-name"),
    ("pi = 3", {}, "unparsable"),
    ("", {}, "empty"),
])
def test_assignment_errors(text, kw, note):
    with pytest.raises(ParseError) as info:
        parse_assignments(text, **kw)
    assert info.value.note == note


EPS = {"names": {"epsilon"}}
TABLES = [
    ("spaces and line breaks", "1 3\n2 4", {}, [[1, 3], [2, 4]]),
    ("English , and ;", "1, 3; 2, 4", {}, [[1, 3], [2, 4]]),
    ("| between entries", "1 | 3; 2 | 4", {}, [[1, 3], [2, 4]]),
    ("pt: the same syntax", "1, 3; 2, 4", PT, [[1, 3], [2, 4]]),
    ("pt | and a decimal comma", "1 | 3; 2,5 | 4", PT, [[1, 3], [R(5, 2), 4]]),
    ("pt line breaks, decimal point", "1, 3\n2.5, 4", PT, [[1, 3], [R(5, 2), 4]]),
    ("pt tabs and a decimal comma", "1\t3\n2,5\t4", PT, [[1, 3], [R(5, 2), 4]]),
    ("en: a comma between digits separates", "1,5; 2", {}, [[1, 5], [2]]),
    ("bare labels before |", "s3 | 1 | -3\ns2 | 2 | 4", {}, [[1, -3], [2, 4]]),
    ("a zero row and its replacement", "s^3: 1 1\ns^2: 2 2\ns^1: 0\ns^1: 4\ns^0: 2", {},
     [[1, 1], [2, 2], [4], [2]]),
    ("matrix brackets", "[1, 2; 3, 4]", {}, [[1, 2], [3, 4]]),
    ("row labels", "s^3: 1 -3\ns^2: 2 4\ns^1: -5\ns^0: 4", {"names": {"s"}},
     [[1, -3], [2, 4], [-5], [4]]),
    ("signs without commas", "1 -3 2", {}, [[1, -3, 2]]),
    ("a lone operator joins", "1 - 3  2", {}, [[-2, 2]]),
    ("epsilon row", "ε 2\n(2ε + 1)/ε 0", EPS, [[epsilon, 2], [(2 * epsilon + 1) / epsilon, 0]]),
    ("spaces inside parentheses", "(ε + 1) 2", EPS, [[epsilon + 1, 2]]),
    ("nested lists", "[[1, 2], [3, 4]]", {}, [[1, 2], [3, 4]]),
    ("blank rows skipped", "1 2\n\n3 4\n", {}, [[1, 2], [3, 4]]),
    ("unicode row", "s³: 1  −3", {"names": {"s"}}, [[1, -3]]),
]


@pytest.mark.parametrize("label,text,kw,expected", TABLES, ids=[c[0] for c in TABLES])
def test_tables(label, text, kw, expected):
    got = parse_table(text, **kw)
    assert got == [[sympy.sympify(v) for v in row] for row in expected]


@pytest.mark.parametrize("text", ["", "1, , 2", "1 2 +", "x 1"])
def test_table_errors(text):
    with pytest.raises(ParseError):
        parse_table(text, names={"s"})


@pytest.mark.parametrize("text", ["1,5, 2; 3", "1,1;2,2;4;2", "1, (0,5); 2", "1 5 4; 3,5 4",
                                  "0,8K - 6; 1"])
def test_table_decimal_comma_is_ambiguous_in_pt(text):
    """A comma between two digits in a Portuguese table whose entries are not separated by
    '|' or tabs has two readings: refused with a hint, never guessed."""
    with pytest.raises(ParseError) as info:
        parse_table(text, names={"K"}, lang="pt")
    assert "two readings" in info.value.message
    assert "duas leituras" in info.value.message_in("pt")


# --------------------------------------------------------------------------------------------
# text: printing, round trips, what a student sees
# --------------------------------------------------------------------------------------------

FORMAT_CASES = [
    (R(15, 2), "15/2"),
    (sqrt(5) / 2 + R(3, 2), "sqrt(5)/2 + 3/2"),
    (oo, "oo"),
    (-oo, "-oo"),
    (I, "I"),
    (3 + 2 * I, "3 + 2*I"),
    (CRootOf(x**5 - x - 1, 0), "CRootOf(x**5 - x - 1, 0)"),
    (Integer(-4), "-4"),
    (K * (s + 1) / (s * (s - 1) * (s + 6)), None),
    (exp(-2 * s), None),
    (Abs(K) + atan(2) + log(3) + sin(1) + cos(2) + tan(3) + pi + E, None),
    (omega_n**2 + 2 * zeta * omega_n * s, None),
    (2**R(1, 3) - (-1)**R(1, 3), None),
    (s**R(-1, 2), None),
    # longer than the 40-digit literal limit: written as exact sums of powers of ten
    (Integer(66)**22, "(10714*10**36 + 368571740915734427767689504050118656)"),
    (R(3**100, 7**60), None),
    (Integer(2)**3000, None),
    (CRootOf(x**3 - 10**45 * x - 1, 0), None),
]


@pytest.mark.parametrize("value,text", FORMAT_CASES)
def test_format_value_round_trip(value, text):
    printed = format_value(value)
    if text is not None:
        assert printed == text
    assert parse_expr(printed) == value
    assert parse_expr(printed, lang="pt") == value


def test_format_value_refuses_what_cannot_round_trip():
    for bad in (sympy.Float(1.5), S.NaN, sympy.zoo, sympy.Dummy("x"), Symbol("e"),
                Symbol("sqrt"), sympy.asin(x), True, "15/2", 1.5):
        with pytest.raises(ValueError):
            format_value(bad)
    assert format_value(3) == "3" and format_value(Fraction(3, 4)) == "3/4"


FORMAT_SETS = [
    (rs(sp(0, 1), sp(1, oo)), "(0, 1) U (1, oo)"),
    (RealSet(), "EmptySet"),
    (RealSet.reals(), "(-oo, oo)"),
    (rs(sp(2, 3, True, True)), "[2, 3]"),
    (rs(sp(3, 3, True, True)), "{3}"),
    (rs(sp(-oo, R(1, 2), False, True), sp(sqrt(2), 5, True, False)), "(-oo, 1/2] U [sqrt(2), 5)"),
]


@pytest.mark.parametrize("value,text", FORMAT_SETS)
def test_format_set_round_trip(value, text):
    assert format_set(value) == text
    assert parse_set(text) == value
    assert parse_set(text, lang="pt") == value


HUMAN = [
    (parse_set("K > 7.5"), "pt", "K", "K ∈ (7,5; ∞)"),
    (parse_set("K > 7.5"), "en", "K", "K ∈ (7.5, ∞)"),
    (parse_set("(0, 1) U (1, oo)"), "en", None, "(0, 1) ∪ (1, ∞)"),
    (RealSet(), "pt", None, "∅"),
    (RealSet.reals(), "en", "K", "K ∈ ℝ"),
    (R(15, 2), "pt", None, "7,5"),
    (R(15, 2), "en", None, "7.5"),
    (R(1, 3), "en", None, "1/3"),
    (-2 + 3 * I, "en", None, "-2 + 3j"),
    (sqrt(2), "en", None, "√(2)"),
    (Symbol("zeta") * Symbol("omega_n"), "en", None, "ω_n·ζ"),
    ([Integer(-1), R(-5, 2)], "pt", None, "-1; -2,5"),
    ({"K_P": Integer(9), "K_D": Integer(2)}, "en", None, "K_P = 9, K_D = 2"),
    (True, "pt", None, "sim"),
    (False, "en", None, "no"),
    ([[Integer(1), Integer(3)], [Integer(2)]], "en", None, "1, 3; 2"),
    ([[Integer(1), R(1, 2)], [Integer(2)]], "pt", None, "1 | 0,5; 2"),
    (Relation(K, ">=", R(1, 2)), "pt", None, "K ≥ 0,5"),
]


@pytest.mark.parametrize("value,lang,variable,text", HUMAN)
def test_format_human(value, lang, variable, text):
    assert format_human(value, lang, variable) == text


def test_human_text_of_a_set_parses_back():
    for text, lang in (("K > 7.5", "pt"), ("K > 0 and K != 1", "en"), ("K <= 2 ou K > 3", "pt")):
        value = parse_set(text, variable="K", lang=lang)
        human = format_human(value, lang, "K")
        assert parse_set(human, variable="K", lang=lang) == value, human


# hypothesis round trips ---------------------------------------------------------------------

small = st.integers(-10**6, 10**6)
rationals = st.builds(lambda p, q: R(p, q), st.integers(-10**12, 10**12), st.integers(1, 10**9))
radicals = st.builds(lambda a, b, c: a + b * sqrt(c), rationals, rationals,
                     st.integers(2, 500))
complexes = st.builds(lambda a, b: a + b * I, rationals, rationals)
values = st.one_of(rationals, radicals, complexes,
                   st.builds(lambda a, b: a / (b * pi + 1), small, st.integers(1, 100)))


@settings(max_examples=300, deadline=None, database=None, derandomize=True)
@given(values, st.sampled_from(["en", "pt"]))
def test_round_trip_values(value, lang):
    assert parse_expr(format_value(value), lang=lang) == value


endpoint = st.one_of(rationals, st.builds(lambda a, c: a + sqrt(c), rationals,
                                          st.integers(2, 50)))


@st.composite
def realsets(draw):
    n = draw(st.integers(0, 4))
    spans = []
    for _ in range(n):
        a, b = draw(endpoint), draw(endpoint)
        if a.evalf() > b.evalf():
            a, b = b, a
        lc, hc = draw(st.booleans()), draw(st.booleans())
        if draw(st.integers(0, 5)) == 0:
            a, lc = -oo, False
        if draw(st.integers(0, 5)) == 0:
            b, hc = oo, False
        spans.append(Span(a, b, lc, hc))
    return RealSet(spans)


@settings(max_examples=200, deadline=None, database=None, derandomize=True)
@given(realsets(), st.sampled_from(["en", "pt"]))
def test_round_trip_sets(value, lang):
    text = format_set(value)
    assert parse_set(text, lang=lang) == value, text
    human = format_human(value, lang, "K")
    assert parse_set(human, variable="K", lang=lang) == value, human


@settings(max_examples=200, deadline=None, database=None, derandomize=True)
@given(st.lists(rationals, max_size=6), st.sampled_from(["en", "pt"]))
def test_round_trip_lists(items, lang):
    sep = "; " if lang == "pt" else ", "
    assert parse_list(sep.join(format_value(v) for v in items) or "[]", lang=lang) == items


def test_exp_of_a_small_irrational_argument_is_read():
    # the overshoot exp(-zeta*pi/sqrt(1 - zeta^2)) for a drawn zeta: small, though its parts
    # have large numerators and denominators
    assert parse_expr("exp(-13*pi/407)") == sympy.exp(-13 * sympy.pi / 407)
    assert parse_expr("exp(-13*sqrt(407)*pi/407)") == sympy.exp(-13 * sympy.sqrt(407) * sympy.pi / 407)
    with pytest.raises(ParseError):
        parse_expr("exp(10^5)")
