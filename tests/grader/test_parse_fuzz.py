"""Fuzzing grader.parse: no exception but ParseError escapes, and no call runs long.

10,000 inputs in the default run, split over four strategies: random text (4,000),
grammar-shaped expressions (3,000), grammar-shaped sets (1,200), mutated valid inputs (1,800). Deterministic (derandomize=True, no
example database), so CI sees the same inputs every time.
"""

import random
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
    t0 = time.process_time()  # CPU time: a loaded machine must not fail the bound
    try:
        value = PARSERS[parser](text, **kw)
    except ParseError as err:
        value = err
        assert err.note in {"unparsable", "too-long", "too-deep", "too-large",
                            "exponent-too-large", "literal-too-large", "unknown-name",
                            "unknown-function", "empty", "ambiguous"}
        assert "\n" not in err.message and "\n" not in err.message_in("pt")
    elapsed = time.process_time() - t0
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
# Generated from a seed that hypothesis draws: a strategy built from st.recursive costs several
# milliseconds per example, a seeded generator a few microseconds (and is just as deterministic).

NUMBERS = ["0", "00", ".5", "2.", "9" * 41, "1e200", "1e-3", "2.5E+2", "7,5", "7.5", "15",
           "123456", "3", "10"]
NAMES = ["s", "K", "Kp", "K_P", "K_D", "Kd", "zeta", "ζ", "ω_n", "ωn", "ε", "j", "i", "I", "e",
         "E", "pi", "π", "oo", "∞", "inf", "x", "Ks", "Kps", "lambda", "eval", "__x", "T"]
FUNCTIONS = ["sqrt", "exp", "log", "ln", "sin", "cos", "tan", "atan", "abs", "Abs", "asin",
             "factorial", "foo"]
BINOPS = ["+", "-", "*", "/", "^", "**", "·", "×", "÷", " ", "", "−", "±"]


def gen_number(rng):
    r = rng.random()
    if r < 0.3:
        return str(rng.randint(0, 10**6))
    if r < 0.6:
        return f"{rng.randint(0, 999)}{rng.choice('.,')}{rng.randint(0, 999)}"
    if r < 0.75:
        return f"{rng.randint(1, 99)}e{rng.randint(-12, 12)}"
    return rng.choice(NUMBERS)


def _binary(sub, rng):
    return f"{sub()}{rng.choice(BINOPS)}{sub()}"


# the forms of a compound expression, drawn uniformly (a binary operation twice as often);
# each gets `sub`, which draws a subexpression, and the random generator
FORMS = [
    _binary,
    _binary,
    lambda sub, rng: f"-{sub()}",
    lambda sub, rng: f"({sub()})",
    lambda sub, rng: f"[{sub()}]",
    lambda sub, rng: f"{rng.choice(FUNCTIONS)}({sub()})",
    lambda sub, rng: f"({sub()})^({sub()})",
    lambda sub, rng: f"{sub()}{rng.choice('²³⁻¹')}",
    lambda sub, rng: f"CRootOf({sub()}, {rng.randint(-3, 3)})",
]


def gen_expr(rng, depth=0):
    if depth >= 4 or rng.random() < 0.3:
        return gen_number(rng) if rng.random() < 0.5 else rng.choice(NAMES)
    form = FORMS[rng.randrange(len(FORMS))]
    return form(lambda: gen_expr(rng, depth + 1), rng)


seeds = st.integers(0, 2**64 - 1)


@settings(COMMON, max_examples=3000)
@given(seeds, options, st.sampled_from(["expr", "expr", "list", "table", "relation"]))
def test_fuzz_grammar_expressions(seed, kw, parser):
    text = gen_expr(random.Random(seed))
    value = check(parser, text, kw)
    check_type(parser, value)
    if parser == "expr" and not isinstance(value, ParseError):
        # whatever parses prints back in the grader's syntax and parses to the same value
        try:
            printed = format_value(value)
        except ValueError:
            return
        again = check("expr", printed, {"lang": kw["lang"]})
        if isinstance(again, ParseError):
            # exotic values (hundreds of digits under a root, as SymPy writes some fractional
            # powers) may print beyond the default limits; anything else is a real mismatch
            assert again.note in LIMIT_NOTES, (text, printed, again)
            return
        assert again == value or _numerically_equal(again, value), (text, printed)


LIMIT_NOTES = {"too-long", "too-large", "exponent-too-large", "literal-too-large"}


def _numerically_equal(a, b) -> bool:
    """SymPy sometimes builds non-canonical products (a Mul inside a Mul) that print and parse
    back to the flattened, equal value; compare those at a point instead."""
    d = a - b
    point = {x: sympy.Rational(7, 10) + sympy.Rational(k, 13)
             for k, x in enumerate(sorted(d.free_symbols, key=str))}
    v = complex(d.subs(point).evalf(30))
    return abs(v) < 1e-20


# 3. grammar-shaped sets -------------------------------------------------------------------------

ENDS = ["-oo", "oo", "+∞", "-∞", "sqrt(2)", "pi", "1/3", "K", "j", "2^64", "9^9^9"]
CONNECTIVES = [" U ", " ∪ ", " or ", " ou ", " | ", " and ", " e ", " & ", ", ", " \\ ", " ", ""]
NAMED_SETS = ["R", "ℝ", "{}", "∅", "empty", "{3}", "{1, 2}", "{K | K > 0}"]


def gen_end(rng):
    return gen_number(rng) if rng.random() < 0.6 else rng.choice(ENDS)


def gen_set(rng, depth=0):
    r = rng.random()
    if depth >= 3 or r < 0.35:
        k = rng.randrange(4)
        if k == 0:
            return (f"{rng.choice('([]')}{gen_end(rng)}{rng.choice([', ', '; ', ','])}"
                    f"{gen_end(rng)}{rng.choice(')][')}")
        if k == 1:
            return (f"{rng.choice(['K', 'k', 'x', '2K', '-K'])} "
                    f"{rng.choice(['<', '<=', '>', '>=', '≤', '≥', '=', '!=', '≠'])} {gen_end(rng)}")
        if k == 2:
            return (f"{gen_end(rng)} {rng.choice(['<', '<=', '>'])} K "
                    f"{rng.choice(['<', '<=', '>'])} {gen_end(rng)}")
        return rng.choice(NAMED_SETS)
    if r < 0.85:
        return f"{gen_set(rng, depth + 1)}{rng.choice(CONNECTIVES)}{gen_set(rng, depth + 1)}"
    return f"({gen_set(rng, depth + 1)})"


@settings(COMMON, max_examples=1200)
@given(seeds, options, st.sampled_from(["set", "set-free"]))
def test_fuzz_grammar_sets(seed, kw, parser):
    text = gen_set(random.Random(seed))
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


def mutate(rng) -> str:
    text = rng.choice(VALID)
    for _ in range(rng.randint(1, 4)):
        kind = rng.randrange(5)
        n = len(text)
        i = rng.randint(0, n)
        if kind == 0:  # insert
            text = text[:i] + "".join(rng.choice(ALPHABET) for _ in range(rng.randint(1, 3))) + text[i:]
        elif kind == 1 and n:  # delete
            j = rng.randint(i, min(n, i + 3))
            text = text[:i] + text[j:]
        elif kind == 2 and n:  # duplicate a slice
            j = rng.randint(i, min(n, i + 8))
            text = text[:i] + text[i:j] * rng.randint(2, 30) + text[i:]
        elif kind == 3 and n > 1:  # swap two characters
            j = rng.randint(0, n - 1)
            i = min(i, n - 1)
            chars = list(text)
            chars[i], chars[j] = chars[j], chars[i]
            text = "".join(chars)
        elif n:  # replace one character
            i = min(i, n - 1)
            text = text[:i] + rng.choice(ALPHABET) + text[i + 1:]
    return text


@settings(COMMON, max_examples=1800)
@given(seeds, st.sampled_from(sorted(PARSERS)), options)
def test_fuzz_mutated_valid_inputs(seed, parser, kw):
    text = mutate(random.Random(seed))
    check_type(parser, check(parser, text, kw))


# --------------------------------------------------------------------------------------------
# grading never raises on student text (issue 11): every answer type, through grader.evaluate
# --------------------------------------------------------------------------------------------

import pytest  # noqa: E402

from grader import evaluate  # noqa: E402

EVAL_SPECS = [
    {"type": "number", "expected": "15/2"},
    {"type": "integer", "expected": "2"},
    {"type": "complex", "expected": "-1 + 2*I"},
    {"type": "list", "expected": "-1, -2 + 3*I, -2 - 3*I"},
    {"type": "expression", "expected": "K*(s + 1)/(s^2 + 2*s + K)", "names": ["K", "s"]},
    {"type": "tf", "expected": "1/(s^2 + 2*s + 1)"},
    {"type": "polynomial", "expected": "s^3 + 5*s^2 + (K - 6)*s + K", "names": ["K", "s"]},
    {"type": "set", "expected": "(15/2, oo)"},
    {"type": "assignments", "expected": {"K_P": "9", "K_D": "2"}},
    {"type": "choice", "expected": "b",
     "options": [{"id": "a", "label": {"pt": "estável", "en": "stable"}},
                 {"id": "b", "label": {"pt": "marginalmente estável", "en": "marginally stable"}},
                 {"id": "c", "label": {"pt": "instável", "en": "unstable"}}]},
    {"type": "yesno", "expected": True},
    {"type": "table", "expected": [["1", "K - 6"], ["5", "K"], ["(4*K - 30)/5"], ["K"]],
     "names": ["K"]},
    {"type": "table", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]],
     "compare": "signs"},
    {"type": "pair", "expected": "55/4, sqrt(5)"},
]
SEEDS_OF_TEXT = ["CRootOf(s^2+s+1, 0)", "j - oo", "K < sin(oo)", "K < sin(oo) U (0, 1)",
                 "log(2j)^(-oo)", "sqrt(5)*exp(j*2.0344)", "1, K-6; 5, K; (4K-30)/5; K",
                 "s^3: 1, -3; s^2: ε, 2", "K_P = 9, K_D = 2", "]7,5; +∞[", "(0,5)",
                 "sim e não", "caso II", "marginalmente estável", "-1 ± j2", "0/0", "oo - oo",
                 "zoo", "nan", "1/(s - s)", "exp(10^10*t)", "CRootOf(x^5 - x - 1, 4)",
                 "Abs(j)^oo", "atan(oo*j)", "log(0)", "sin(oo)*0", "(-1)^(1/3)", "s^s"]


def _eval_text(rng: random.Random) -> str:
    r = rng.random()
    if r < 0.3:
        return gen_expr(rng)
    if r < 0.5:
        return "".join(rng.choice(ALPHABET) for _ in range(rng.randrange(0, 40)))
    base = rng.choice(SEEDS_OF_TEXT)
    for _ in range(rng.randrange(0, 4)):  # a few mutations
        k = rng.randrange(len(base) + 1)
        op = rng.random()
        if op < 0.4:
            base = base[:k] + rng.choice(ALPHABET) + base[k:]
        elif op < 0.7:
            base = base[:k] + base[k + 1:]
        else:
            base = base[:k] + rng.choice(SEEDS_OF_TEXT) + base[k:]
    return base


def _fuzz_grading(n: int, seed: int) -> None:
    rng = random.Random(seed)
    for i in range(n):
        spec = EVAL_SPECS[i % len(EVAL_SPECS)]
        text = _eval_text(rng)
        lang = "pt" if rng.random() < 0.5 else "en"
        t0 = time.process_time()
        v = evaluate(spec, text, lang=lang)  # must never raise
        elapsed = time.process_time() - t0
        assert elapsed < 4 * BOUND, f"{spec['type']} took {elapsed:.2f} s on {text!r}"
        assert 0.0 <= v.score <= 1.0 and v.feedback.strip(), (spec, text, v)
        assert "\n" not in v.feedback, (spec, text, v)


def test_fuzz_grading_never_raises():
    """3,000 inputs over every answer type: grader.evaluate returns a verdict for each."""
    _fuzz_grading(3000, 11)


@pytest.mark.slow
def test_fuzz_grading_never_raises_50000():
    """The 50,000-input run of the same fuzz (issue 11)."""
    _fuzz_grading(50000, 1111)
