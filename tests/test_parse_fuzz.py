"""Fuzzing grader.parse: no exception but ParseError escapes, and no call runs long.

10,000 inputs in the default run, split over four strategies: random text (4,000),
grammar-shaped expressions (3,000), grammar-shaped sets (1,200), mutated valid inputs (1,800). Deterministic (derandomize=True, no
example database), so CI sees the same inputs every time.
"""

import time

import sympy
from hypothesis import HealthCheck, given, settings, strategies as st

from grader.parse import (ParseError, RealSet, Relation, parse_assignments, parse_expr,
                          parse_list, parse_relation, parse_set, parse_table)
from grader.text import format_value

BOUND = 2.0  # seconds per call: a safety bound against hangs, not a benchmark

PARSERS = {
    "expr": parse_expr,
    "set": lambda t, **kw: parse_set(t, variable="K", **kw),
    "set-free": parse_set,
    "list": parse_list,
    "table": parse_table,
    "assignments": parse_assignments,
    "relation": parse_relation,
}
NAME_SETS = [None, {"K", "s"}, {"K_P", "K_D", "s", "zeta", "omega_n", "epsilon"}]
ALIASES = {"Kp": "K_P", "Kd": "K_D", "k": "K"}

ALPHABET = ("0123456789.,;:+-*/^()[]{}<>=!|&%\\ \n\t_"
            "sKkepijIEoxyabcdfnRU"
            "−·×÷²³⁻¹∞≤≥≠ζωεπ√±∈∪∩∅ℝ\u00a0\u202e\u0000½（）")

COMMON = settings(deadline=None, database=None, derandomize=True,
                  suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                         HealthCheck.filter_too_much])

options = st.fixed_dictionaries({
    "lang": st.sampled_from(["en", "pt"]),
    "names": st.sampled_from(NAME_SETS),
    "aliases": st.sampled_from([None, ALIASES]),
})


def check(parser: str, text: str, kw: dict):
    """Parse; only ParseError may escape; the call stays under the bound."""
    t0 = time.perf_counter()
    try:
        value = PARSERS[parser](text, **kw)
    except ParseError as err:
        value = err
        assert err.note in {"unparsable", "too-long", "too-deep", "too-large",
                            "exponent-too-large", "literal-too-large", "unknown-name",
                            "unknown-function", "empty"}
        assert "\n" not in err.message and "\n" not in err.message_in("pt")
    elapsed = time.perf_counter() - t0
    assert elapsed < BOUND, f"{parser} took {elapsed:.2f} s on {text!r}"
    return value


def check_type(parser, value):
    if isinstance(value, ParseError):
        return
    if parser == "expr":
        assert isinstance(value, sympy.Expr)
    elif parser.startswith("set"):
        assert isinstance(value, RealSet)
    elif parser == "relation":
        assert isinstance(value, Relation)
    elif parser == "assignments":
        assert isinstance(value, dict)
    else:
        assert isinstance(value, list)


# 1. random text from a relevant alphabet ------------------------------------------------------

@settings(COMMON, max_examples=4000)
@given(st.text(alphabet=ALPHABET, max_size=40), st.sampled_from(sorted(PARSERS)), options)
def test_fuzz_random_text(text, parser, kw):
    check_type(parser, check(parser, text, kw))


# 2. grammar-shaped expressions ------------------------------------------------------------------

numbers = st.one_of(
    st.integers(0, 10**6).map(str),
    st.builds(lambda a, b, sep: f"{a}{sep}{b}", st.integers(0, 999), st.integers(0, 999),
              st.sampled_from([".", ","])),
    st.builds(lambda a, e: f"{a}e{e}", st.integers(1, 99), st.integers(-12, 12)),
    st.sampled_from(["9" * 41, "1e200", "0", "00", ".5", "2."]),
)
names = st.sampled_from(["s", "K", "Kp", "K_P", "K_D", "Kd", "zeta", "ζ", "ω_n", "ωn", "ε",
                         "j", "i", "I", "e", "E", "pi", "π", "oo", "∞", "inf", "x", "Ks",
                         "Kps", "lambda", "eval", "__x", "T"])
functions = st.sampled_from(["sqrt", "exp", "log", "ln", "sin", "cos", "tan", "atan", "abs",
                             "Abs", "asin", "factorial", "foo"])
binops = st.sampled_from(["+", "-", "*", "/", "^", "**", "·", "×", "÷", " ", "", "−", "±"])


def _compose(children):
    return st.one_of(
        st.builds(lambda a, op, b: f"{a}{op}{b}", children, binops, children),
        st.builds(lambda a: f"-{a}", children),
        st.builds(lambda a: f"({a})", children),
        st.builds(lambda a: f"[{a}]", children),
        st.builds(lambda f, a: f"{f}({a})", functions, children),
        st.builds(lambda a, b: f"({a})^({b})", children, children),
        st.builds(lambda a: f"{a}²", children),
        st.builds(lambda a, b: f"CRootOf({a}, {b})", children, st.integers(-3, 3)),
    )


expressions = st.recursive(st.one_of(numbers, names), _compose, max_leaves=12)


@settings(COMMON, max_examples=3000)
@given(expressions, options, st.sampled_from(["expr", "expr", "list", "table", "relation"]))
def test_fuzz_grammar_expressions(text, kw, parser):
    value = check(parser, text, kw)
    check_type(parser, value)
    if parser == "expr" and not isinstance(value, ParseError):
        # whatever parses prints back in the grader's syntax and parses to the same value
        try:
            printed = format_value(value)
        except ValueError:
            return
        again = check("expr", printed, {"lang": kw["lang"]})
        assert not isinstance(again, ParseError), (text, printed, again)
        assert again == value, (text, printed)


# 3. grammar-shaped sets -------------------------------------------------------------------------

ends = st.one_of(numbers, st.sampled_from(["-oo", "oo", "+∞", "-∞", "sqrt(2)", "pi", "1/3",
                                           "K", "j", "2^64", "9^9^9"]))
intervals = st.builds(lambda o, a, sep, b, c: f"{o}{a}{sep}{b}{c}",
                      st.sampled_from(["(", "[", "]"]), ends, st.sampled_from([", ", "; ", ","]),
                      ends, st.sampled_from([")", "]", "["]))
inequalities = st.one_of(
    st.builds(lambda v, op, a: f"{v} {op} {a}", st.sampled_from(["K", "k", "x", "2K", "-K"]),
              st.sampled_from(["<", "<=", ">", ">=", "≤", "≥", "=", "!=", "≠"]), ends),
    st.builds(lambda a, op1, op2, b: f"{a} {op1} K {op2} {b}", ends,
              st.sampled_from(["<", "<=", ">"]), st.sampled_from(["<", "<=", ">"]), ends),
)
atoms = st.one_of(intervals, inequalities,
                  st.sampled_from(["R", "ℝ", "{}", "∅", "empty", "{3}", "{1, 2}", "{K | K > 0}"]))
connectives = st.sampled_from([" U ", " ∪ ", " or ", " ou ", " | ", " and ", " e ", " & ", ", ",
                               " \\ ", " ", ""])


def _set_compose(children):
    return st.one_of(
        st.builds(lambda a, c, b: f"{a}{c}{b}", children, connectives, children),
        st.builds(lambda a: f"({a})", children),
    )


set_texts = st.recursive(atoms, _set_compose, max_leaves=6)


@settings(COMMON, max_examples=1200)
@given(set_texts, options, st.sampled_from(["set", "set-free"]))
def test_fuzz_grammar_sets(text, kw, parser):
    check_type(parser, check(parser, text, kw))


# 4. mutated valid inputs ------------------------------------------------------------------------

VALID = [
    "K(s+1)/(s(s-1)(s+6))", "(s+1)/(s^2+2s+5)", "7,5", "15/2", "K > 7.5", "]7,5; +∞[",
    "7.5 < K < 20", "K > 0 and K != 1", "(0, 1) U (1, oo)", "-1, -2 + 3j, -2 - 3j", "-2 ± 3j",
    "K_P = 9, K_D = 2", "1 -3 2\n2ε + 1  3", "s^3: 1 2\ns^2: 3 4", "sqrt(5)/2 + 3/2",
    "CRootOf(x**5 - x - 1, 0)", "2ζω_n", "s² + 2s + 5", "exp(-T s)", "Kp s + Kd", "1e-3",
    "{K | K > 0}", "R \\ {1}", "[[1, 2], [3, 4]]", "K ∈ (7,5; ∞)", "(−1 ± j√3)/2",
    "3sqrt(2)", "K/s(s+1)", "[0, 1) ∪ {5}", "K ≥ 0 e K ≠ 1",
]


@st.composite
def mutated(draw):
    text = draw(st.sampled_from(VALID))
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.integers(0, 4))
        n = len(text)
        i = draw(st.integers(0, n))
        if kind == 0:  # insert
            text = text[:i] + draw(st.text(alphabet=ALPHABET, min_size=1, max_size=3)) + text[i:]
        elif kind == 1 and n:  # delete
            j = draw(st.integers(i, min(n, i + 3)))
            text = text[:i] + text[j:]
        elif kind == 2 and n:  # duplicate a slice
            j = draw(st.integers(i, min(n, i + 8)))
            text = text[:i] + text[i:j] * draw(st.integers(2, 30)) + text[i:]
        elif kind == 3 and n > 1:  # swap two characters
            j = draw(st.integers(0, n - 1))
            i = min(i, n - 1)
            chars = list(text)
            chars[i], chars[j] = chars[j], chars[i]
            text = "".join(chars)
        elif n:  # replace one character
            i = min(i, n - 1)
            text = text[:i] + draw(st.sampled_from(ALPHABET)) + text[i + 1:]
    return text


@settings(COMMON, max_examples=1800)
@given(mutated(), st.sampled_from(sorted(PARSERS)), options)
def test_fuzz_mutated_valid_inputs(text, parser, kw):
    check_type(parser, check(parser, text, kw))
