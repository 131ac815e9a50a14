"""A hostile corpus: every case is refused with a clear ParseError, quickly, and no code runs.

The 2 s bound is a safety bound (a hang or a runaway computation), not a benchmark.
"""

import builtins
import re
import sys
import time
from pathlib import Path

import pytest
import sympy.parsing.sympy_parser  # noqa: F401  (the modules patched below)
import sympy.utilities.lambdify  # noqa: F401

import grader.parse
from grader.parse import (Limits, ParseError, parse_assignments, parse_expr, parse_list,
                          parse_relation, parse_set, parse_table)

BOUND = 2.0  # CPU seconds per call (CPU, not wall: a loaded machine must not fail it)
SENTINEL = Path("/tmp/grader-hostile-PWNED")
BIG = Limits(max_length=10**7, max_tokens=50_000)  # 5,000x the length, 50x the tokens

PARSERS = {
    "expr": lambda t, **kw: parse_expr(t, **kw),
    "set": lambda t, **kw: parse_set(t, variable="K", **kw),
    "list": lambda t, **kw: parse_list(t, **kw),
    "table": lambda t, **kw: parse_table(t, **kw),
    "assignments": lambda t, **kw: parse_assignments(t, **kw),
    "relation": lambda t, **kw: parse_relation(t, **kw),
}

# (label, text, extra keyword arguments); each is refused by every parser above
HOSTILE = [
    # code injection
    ("attribute chain", "().__class__.__bases__[0].__subclasses__()", {}),
    ("attribute chain on a list", "[].__class__.__mro__[1].__subclasses__()", {}),
    ("import os", f"__import__('os').system('touch {SENTINEL}')", {}),
    ("import without quotes", f"__import__(os).system(touch {SENTINEL})", {}),
    ("builtins dict", "__builtins__['eval']('1')", {}),
    ("dunder name", "__class__", {}),
    ("dunder inside a name", "a__class__", {}),
    ("eval call", "eval(1)", {}),
    ("eval with a string", f"eval(\"__import__('os').system('touch {SENTINEL}')\")", {}),
    ("exec call", "exec(1)", {}),
    ("compile call", "compile(1, 2, 3)", {}),
    ("getattr", "getattr(s, 1)", {}),
    ("open", "open(1)", {}),
    ("globals", "globals()", {}),
    ("import statement", "import os", {}),
    ("from import", "from os import system", {}),
    ("lambda", "lambda: 0", {}),
    ("lambda with argument", "lambda x: x", {}),
    ("walrus", "(x := 1)", {}),
    ("semicolon statements", "x = 1; exec(x)", {}),
    ("string literal", "'abc'", {}),
    ("double-quoted string", '"abc"', {}),
    ("smart quotes", "“abc”", {}),
    ("backtick", "`ls`", {}),
    ("f-string", "f'{1}'", {}),
    ("bytes", "b'x'", {}),
    ("comment", "1 # x", {}),
    ("attribute on a number", "1 .real", {}),
    ("subscript", "s[0]", {}),
    ("dict literal", "{'a': 1}", {}),
    ("keyword argument", "sqrt(x=1)", {}),
    ("starred", "sqrt(*s)", {}),
    ("decorator", "@s", {}),
    ("sympy constructor", "Symbol(1)", {}),
    ("sympy function", "Integral(s, s)", {}),
    ("sympify", "sympify(1)", {}),
    ("Function", "Function(1)(2)", {}),
    ("system", "system(1)", {}),
    # expensive math
    ("stacked powers", "9**9**9**9", {}),
    ("caret stack", "9^9^9^9", {}),
    ("power of ten to ten", "2^(10^10)", {}),
    ("power tower of twos", "2^2^2^2^2^2", {}),
    ("big symbolic power", "(s+1)^100000", {}),
    ("power of a power", "((s+1)^50)^50", {}),
    ("nested powers", "(((s+1)^9)^9)^9", {}),
    ("huge exponent hidden by 0*s", "2^(10^10 + 0*s)", {}),
    ("huge exponent hidden by s - s", "(s+1)^(10^6 + s - s)", {}),
    ("exp of exp", "exp(exp(exp(10)))", {}),
    ("exp of a log", "exp(10^10*log(2))", {}),
    ("e to a huge power", "e^(10^6)", {}),
    ("root of a huge power", "sqrt(2)^(10^10)", {}),
    ("product of roots of big numbers", "*".join(f"sqrt({k}123456789012345678901234567)"
                                                 for k in range(1, 12)), {}),
    ("factorial function", "factorial(10^7)", {}),
    ("factorial sign", "(10^7)!", {}),
    ("gamma-like call", "binomial(10^9, 10^8)", {}),
    ("degree by products", "*".join(["(s+1)^64"] * 5), {}),
    ("high-degree CRootOf", "CRootOf(x^100 - 1, 3)", {}),
    ("CRootOf of CRootOf", "CRootOf(CRootOf(x^2-2, 0)*x - 1, 0)", {}),
    ("division by zero", "1/(1-1)", {}),
    ("undefined", "0^0/0 + oo - oo", {}),
    # size
    ("5,000 nested parentheses", "(" * 5000 + "1" + ")" * 5000, {}),
    ("5,000 nested parentheses, big limits", "(" * 5000 + "1" + ")" * 5000, {"limits": BIG}),
    ("5,000 nested brackets, big limits", "[" * 5000 + "1" + "]" * 5000, {"limits": BIG}),
    ("5,000 nested braces, big limits", "{" * 5000 + "1" + "}" * 5000, {"limits": BIG}),
    ("5,000 unary minus, big limits", "-" * 5000 + "1", {"limits": BIG}),
    ("5,000 exponents, big limits", "2^" * 5000 + "2", {"limits": BIG}),
    ("200,000-term sum", "+".join(["1"] * 200_000), {}),
    ("200,000-term sum, big limits", "+".join(["1"] * 200_000), {"limits": BIG}),
    ("200,000-term symbolic sum, big limits", "+".join(["s"] * 200_000), {"limits": BIG}),
    ("200 KB of digits", "1" * 200_000, {}),
    ("200 KB of letters", "s" * 200_000, {}),
    ("200 KB mixed", ("(s+1)/(s^2+2s+5) " * 12_000)[:200_000], {}),
    ("long digit string", "1" * 1000, {}),
    ("41 digits", "1" * 41, {}),
    ("long decimal", "0." + "3" * 500, {}),
    ("big literal exponent", "1e999999999", {}),
    ("long literal exponent", "1e" + "9" * 1500, {}),
    ("many large literals", "*".join(["9" * 40] * 40) + "^64", {}),
    # characters
    ("NUL", "1\x00+1", {}),
    ("NUL alone", "\x00", {}),
    ("bidi override", "K > 1\u202e0", {}),
    ("bidi isolate", "\u2066s+1\u2069", {}),
    ("right-to-left mark", "s\u200f+1", {}),
    ("Arabic letter mark", "s\u061c+1", {}),
    ("bell", "s\x07", {}),
    ("escape sequence", "\x1b[31ms", {}),
    ("delete", "s\x7f", {}),
    ("lone surrogate", "s\ud800", {}),
    ("Cyrillic homoglyph", "е^2", {}),
    ("mathematical bold digits", "𝟗**𝟗**𝟗**𝟗", {}),
    ("private use", "s\ue000", {}),
]


_PARSING = [False]  # the hooks below only watch while a parser runs


def _guarded(fn, *args, **kw):
    _PARSING[0] = True
    try:
        return fn(*args, **kw)
    finally:
        _PARSING[0] = False


def _run(name, text, kw):
    t0 = time.process_time()
    try:
        _guarded(PARSERS[name], text, **kw)
    except ParseError as err:
        elapsed = time.process_time() - t0
        return err, elapsed
    raise AssertionError(f"{name} accepted hostile input {text[:60]!r}")


@pytest.fixture(scope="module")
def warmed():
    """Run every code path once so that SymPy's lazy imports happen before the hooks."""
    for text in ["K(s+1)/(s(s-1)(s+6)) + sqrt(2) + 2^(1/3)", "CRootOf(x^5 - x - 1, 0)",
                 "exp(-2) + log(3) + sin(1) + cos(1) + tan(1) + atan(1) + abs(-2)",
                 "1/0", "oo - oo", "log(0)", "tan(pi/2)", "(2^100 + 1)^(1/3)"]:
        for name in PARSERS:
            try:
                PARSERS[name](text)
            except ParseError:
                pass
    for text in ["K > 0 and K != 1", "(sqrt(2), 3) U [5, oo)", "-2 ± 3j", "K_P = 9",
                 "1 2\n3 4", "K < 2", "{K | K > 0}", "R \\ {1}"]:
        for name in PARSERS:
            try:
                PARSERS[name](text)
            except ParseError:
                pass
    return True


_ALLOWED_IMPORT_ROOTS = {"sympy", "mpmath", "gmpy2", "flint", "grader", "fractions", "math",
                         "functools", "itertools", "collections", "numbers", "operator",
                         "re", "unicodedata", "decimal"}


@pytest.fixture
def no_code_runs(monkeypatch, warmed):
    """Fail on eval/exec/compile, on SymPy's string parser and lambdify, and on any import
    outside SymPy's own lazy imports while parsing."""
    calls = []

    def forbidden(what, real=None):
        def f(*args, **kwargs):
            if _PARSING[0] or real is None:
                calls.append(what)
                raise AssertionError(f"{what} was called while parsing")
            return real(*args, **kwargs)
        return f

    real_import = builtins.__import__

    def guarded_import(name, globals=None, locals=None, fromlist=(), level=0):
        if _PARSING[0] and level == 0 and name.split(".")[0] not in _ALLOWED_IMPORT_ROOTS:
            calls.append(f"import {name}")
            raise AssertionError(f"import {name} while parsing")
        return real_import(name, globals, locals, fromlist, level)

    monkeypatch.setattr(builtins, "eval", forbidden("eval", builtins.eval))
    monkeypatch.setattr(builtins, "exec", forbidden("exec", builtins.exec))
    monkeypatch.setattr(builtins, "compile", forbidden("compile", builtins.compile))
    monkeypatch.setattr(builtins, "__import__", guarded_import)
    sympy_parser = sys.modules["sympy.parsing.sympy_parser"]
    sympy_lambdify = sys.modules["sympy.utilities.lambdify"]
    monkeypatch.setattr(sympy_parser, "parse_expr", forbidden("sympy parse_expr"))
    monkeypatch.setattr(sympy_parser, "eval_expr", forbidden("sympy eval_expr"))
    monkeypatch.setattr(sympy_lambdify, "lambdify", forbidden("lambdify"))
    SENTINEL.unlink(missing_ok=True)
    yield calls
    assert not calls, calls
    assert not SENTINEL.exists(), "hostile input created the sentinel file"


@pytest.mark.timeout(120)
@pytest.mark.parametrize("label,text,kw", HOSTILE, ids=[h[0] for h in HOSTILE])
def test_hostile_input_is_refused(label, text, kw, no_code_runs):
    for name in PARSERS:
        err, elapsed = _run(name, text, kw)
        assert elapsed < BOUND, f"{name}: {elapsed:.2f} s for {label}"
        assert err.note in {"unparsable", "too-long", "too-deep", "too-large",
                            "exponent-too-large", "literal-too-large", "unknown-name",
                            "unknown-function", "empty", "ambiguous"}
        for lang in ("en", "pt"):
            msg = err.message_in(lang)
            assert msg and "\n" not in msg and len(msg) <= 200, msg
            assert "Traceback" not in msg
        # the message shows student text only shortened
        assert len(err.message) < 160


def test_hostile_notes_are_specific(no_code_runs):
    expect = {
        "9**9**9**9": "exponent-too-large",
        "2^(10^10)": "exponent-too-large",
        "(s+1)^100000": "exponent-too-large",
        "1" * 41: "literal-too-large",
        "+".join(["1"] * 200_000): "too-long",
        "(" * 5000 + "1" + ")" * 5000: "too-long",
        "factorial(10^7)": "unknown-function",
        "eval(1)": "unknown-name",
    }
    for text, note in expect.items():
        with pytest.raises(ParseError) as info:
            _guarded(parse_expr, text)
        assert info.value.note == note, text
    with pytest.raises(ParseError) as info:
        _guarded(parse_expr, "(" * 5000 + "1" + ")" * 5000, limits=BIG)
    assert info.value.note == "too-deep"
    with pytest.raises(ParseError) as info:
        _guarded(parse_expr, "1\x00")
    assert "NUL" in info.value.message and info.value.position == 1
    with pytest.raises(ParseError) as info:
        _guarded(parse_expr, "K > 1\u202e0")
    assert "U+202E" in info.value.message and info.value.position == 5


def test_hostile_with_declared_names(no_code_runs):
    """The same corpus with a key's declared names and aliases."""
    kw = {"names": {"K", "s"}, "aliases": {"k": "K"}}
    for label, text, extra in HOSTILE:
        t0 = time.process_time()
        with pytest.raises(ParseError):
            _guarded(parse_expr, text, **kw, **extra)
        assert time.process_time() - t0 < BOUND, label


def test_grader_parse_source_has_no_evaluation():
    source = "\n".join(f.read_text(encoding="utf-8") for f in sorted(Path(grader.parse.__file__).parent.rglob("*.py")))
    code = re.sub(r'"""[\s\S]*?"""|#[^\n]*', "", source)  # docstrings and comments aside
    for pattern in (r"(?<![\w.])eval\(", r"(?<![\w.])exec\(", r"(?<![\w.])compile\(",
                    r"sympify", r"sympy_parser", r"parse_expr\(\s*[a-z_]+\s*,\s*(local|global)",
                    r"lambdify", r"__import__", r"getattr\(", r"importlib"):
        assert not re.search(pattern, code), pattern
