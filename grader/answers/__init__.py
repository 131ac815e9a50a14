"""Typed answer values: how each answer type reads a student's text, compares it with the
key's value, and says what is wrong.

Types (``spec["type"]``): number, integer, complex, list, expression, tf, polynomial, set,
assignments, choice, yesno, table. Every text, the student's and the key's, is read by
``grader.parse``; nothing here evaluates text. Values are compared by type:

- numbers: relative plus absolute tolerance (``rtol`` 1e-3, ``atol`` 1e-9 by default), infinities
  exactly, optionally exact only (``exact: true``: a decimal approximation is ``not-exact``);
- rational functions (expression, tf, polynomial): decided exactly by
  ``cancel(together(a - b)) == 0`` once a numeric comparison at deterministic pseudo-random
  points did not already tell them apart; other expressions numerically at those points;
- sets: canonical disjoint intervals, endpoints with tolerance, endpoint types exactly;
- tables: rows up to a positive factor, or the signs of the first column.

A numeric point is drawn from a SHA-256 of the spec's expected value, the symbol and the point
number: the same spec gives the same points on every run and machine.

``grade(spec, text, lang)`` is the whole verdict (see grader.compare for the order of the steps).
"""

from __future__ import annotations

import cmath
import functools
import hashlib
import json
import math
import re
import unicodedata
from dataclasses import dataclass, field

import sympy as sp
from sympy.polys.fields import sfield
from sympy.polys.rings import sring

from grader import messages as M
from grader import parse as P
from grader import text as T
from grader.compare import PARTIAL_DEFAULTS, SpecError, Verdict, validate_spec

__all__ = ["grade", "prepare", "Prepared", "TYPES_BY_NAME"]

DEFAULT_RTOL = 1e-3
DEFAULT_ATOL = 1e-9
_MAX_WORDS = 500  # choice / yes-no answers longer than this are not read

# ------------------------------------------------------------------------------------------
# small helpers


class Unreadable(Exception):
    """A student's text that parsed but is not a value of the asked type (say, a set where a
    number was asked). Reported like a parse error: "could not read", not "wrong"."""

    def __init__(self, key: str, **params):
        super().__init__(key)
        self.key = key
        self.params = params

    def message_in(self, lang: str) -> str:
        return M.text(self.key, lang, **self.params)


@dataclass
class Outcome:
    correct: bool
    score: float
    note: str
    message: list  # [(message key, params), ...] joined with spaces


def _ok(message="correct", note="correct", **params) -> Outcome:
    return Outcome(True, 1.0, note, [(message, params)])


def _wrong(note="wrong", message="wrong", score=0.0, **params) -> Outcome:
    return Outcome(False, float(score), note, [(message, params)])


class _NotFinite(Exception):
    pass


def _num(e, env: dict) -> complex:
    """Complex value of a SymPy expression at ``env`` (Symbol -> complex), in floating point.

    A tree walk over the node kinds ``grader.parse`` builds; anything else goes through
    ``evalf``. Raises _NotFinite for a pole, an overflow or an undefined value."""
    try:
        value = _walk(e, env)
    except (OverflowError, ZeroDivisionError, ValueError):
        raise _NotFinite from None
    if not (math.isfinite(value.real) and math.isfinite(value.imag)):
        raise _NotFinite
    return value


_UNARY = {sp.exp: cmath.exp, sp.log: cmath.log, sp.sin: cmath.sin, sp.cos: cmath.cos,
          sp.tan: cmath.tan, sp.atan: cmath.atan, sp.Abs: lambda z: complex(abs(z)),
          sp.sinh: cmath.sinh, sp.cosh: cmath.cosh, sp.tanh: cmath.tanh,
          sp.asin: cmath.asin, sp.acos: cmath.acos,
          sp.re: lambda z: complex(z.real), sp.im: lambda z: complex(z.imag),
          sp.conjugate: lambda z: z.conjugate()}


def _walk(e, env) -> complex:
    if e.is_Symbol:
        return env[e]
    if e.is_Rational:
        return complex(int(e.p) / int(e.q))
    if e.is_Float:
        return complex(float(e))
    if e is sp.S.ImaginaryUnit:
        return 1j
    if e is sp.S.Pi:
        return complex(math.pi)
    if e is sp.S.Exp1:
        return complex(math.e)
    if e.is_Add:
        total = 0j
        for arg in e.args:
            total += _walk(arg, env)
        return total
    if e.is_Mul:
        prod = 1 + 0j
        for arg in e.args:
            prod *= _walk(arg, env)
        return prod
    if e.is_Pow:
        base, expo = e.args
        zb = _walk(base, env)
        if expo is sp.S.Half:
            return cmath.sqrt(zb)
        if expo.is_Integer:
            n = int(expo)
            if abs(n) > 100000:
                raise OverflowError
            if zb == 0 and n < 0:
                raise ZeroDivisionError
            return zb ** n
        zx = _walk(expo, env)
        if zb == 0:
            if zx.real > 0:
                return 0j
            raise ZeroDivisionError
        return cmath.exp(zx * cmath.log(zb))
    func = _UNARY.get(e.func)
    if func is not None and len(e.args) == 1:
        return complex(func(_walk(e.args[0], env)))
    if e.is_infinite or e is sp.S.NaN or e is sp.S.ComplexInfinity:
        raise _NotFinite
    # anything else (CRootOf, a function SymPy kept unevaluated): evalf at the point
    sub = {s: sp.Float(v.real, 17) + sp.I * sp.Float(v.imag, 17) for s, v in env.items()}
    value = e.xreplace(sub).evalf(20) if sub else e.evalf(20)
    try:
        return complex(value)
    except (TypeError, ValueError):
        raise _NotFinite from None


def _close(a: complex, b: complex, rtol: float, atol: float) -> bool:
    return abs(a - b) <= atol + rtol * abs(b)


def _unit(seed: str, *parts) -> float:
    digest = hashlib.sha256("|".join([seed, *map(str, parts)]).encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") / 2.0 ** 64


def _human(value, lang: str, **kw) -> str:
    return T.format_human(value, lang=lang, **kw)


def _plain_rational(e) -> bool:
    """Only symbols, rational numbers, + * and integer powers (no sqrt(2), no pi)."""
    for node in sp.preorder_traversal(e):
        if node.is_Symbol or node.is_Rational or node.is_Add or node.is_Mul:
            continue
        if node.is_Pow and node.exp.is_Integer:
            continue
        return False
    return True


def _same_rational(a, b) -> bool:
    """``cancel(together(a - b)) == 0`` for two rational functions, decided in a field of
    rational functions (SymPy's ``sfield``: both reduced to lowest terms, then compared), which
    is several times faster; with algebraic numbers in the coefficients a "different" is
    confirmed by ``cancel(together(a - b))``."""
    if a == b:
        return True
    try:
        _field, (fa, fb) = sfield([a, b])
        if fa == fb:
            return True
        if _plain_rational(a) and _plain_rational(b):
            return False
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
            TypeError, NotImplementedError):
        pass
    return sp.cancel(sp.together(a - b)) == 0


def _exact_zero(e) -> bool:
    """``e == 0`` decided for rational functions (cancel), else with 40 significant digits."""
    if e == 0:
        return True
    syms = sorted(e.free_symbols, key=str)
    if not syms:
        value = e.evalf(45)
        try:
            return abs(complex(value)) < 1e-38
        except (TypeError, ValueError):
            return False
    if e.is_rational_function(*syms):
        return sp.cancel(sp.together(e)) == 0
    return False


_LHS = re.compile(r"\s*([^\W\d]\w*)\s*(?:\(\s*([^\W\d]\w*)\s*\))?\s*=(?![=<>])")


def _split_lhs(text: str) -> tuple[str | None, str]:
    """``"G(s) = 1/(s+1)"`` -> ``("G(s)", "1/(s+1)")``; ``"K = 7.5"`` -> ``("K", "7.5")``.

    Only a single leading ``name =`` or ``name(arg) =`` is taken off (the rest must contain no
    other ``=``); the rest is read by grader.parse as usual."""
    match = _LHS.match(text[:200])
    if not match:
        return None, text
    rest = text[match.end():]
    if "=" in rest:
        return None, text
    lhs = match.group(1) + (f"({match.group(2)})" if match.group(2) else "")
    return lhs, rest


def _words(text: str) -> str:
    """Normalized words of a choice or yes/no answer: NFKC, case-folded, accents off, spaces
    collapsed, surrounding punctuation off."""
    text = unicodedata.normalize("NFKC", text).casefold()
    text = "".join(c for c in unicodedata.normalize("NFD", text)
                   if not unicodedata.combining(c))
    text = re.sub(r"\s+", " ", text).strip()
    return text.strip(" \t\"'`.,;:!?()[]{}<>«»“”‘’")


# ------------------------------------------------------------------------------------------
# prepared specs


@dataclass
class Mistake:
    value: object
    note: str
    score: float
    feedback: object  # str or {lang: str} or None


@dataclass
class Prepared:
    spec: dict
    kind: "AnswerType"
    id: str
    rtol: float
    atol: float
    exact: bool
    variable: str | None
    names: frozenset | None  # names a student may use (None: any)
    aliases: dict
    partial: dict
    seed: str
    expected: object = None
    mistakes: list = field(default_factory=list)
    opts: dict = field(default_factory=dict)

    def weight(self, key: str) -> float:
        return float(self.partial.get(key, 0.0))

    def point(self, sym, i: int, kind: str) -> complex:
        """The i-th sample value of ``sym``: "complex" (a transfer function's variable),
        "real" (a positive parameter) or "eps" (a small positive epsilon)."""
        u = _unit(self.seed, sym.name, i, "u")
        if kind == "complex":
            v = _unit(self.seed, sym.name, i, "v")
            im = 0.4 + 2.6 * v
            if _unit(self.seed, sym.name, i, "w") < 0.5:
                im = -im
            return complex(-2.5 + 5.0 * u, im)
        if kind == "eps":
            return complex(0.02 + 0.4 * u)
        return complex(0.35 + 2.9 * u)


def prepare(spec: dict) -> Prepared:
    """Validate a spec and read its values (cached by the spec's canonical JSON)."""
    validate_spec(spec)
    try:
        key = json.dumps(spec, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise SpecError(f"answer spec is not plain JSON data: {exc}") from None
    return _prepare_cached(key)


@functools.lru_cache(maxsize=2048)
def _prepare_cached(key: str) -> Prepared:
    spec = json.loads(key)
    kind = TYPES_BY_NAME[spec["type"]]
    partial = dict(PARTIAL_DEFAULTS[spec["type"]])
    given = spec.get("partial", True)
    if given is False:
        partial = {k: 0.0 for k in partial}
    elif isinstance(given, dict):
        partial.update({k: float(v) for k, v in given.items()})
    p = Prepared(
        spec=spec, kind=kind, id=str(spec.get("id", "")),
        rtol=float(spec.get("rtol", DEFAULT_RTOL)), atol=float(spec.get("atol", DEFAULT_ATOL)),
        exact=bool(spec.get("exact", False)),
        variable=spec.get("variable", kind.default_variable),
        names=None, aliases=dict(spec.get("aliases", {})), partial=partial,
        seed=hashlib.sha256(json.dumps([spec["type"], spec["expected"]], sort_keys=True,
                                       ensure_ascii=False).encode("utf-8")).hexdigest()[:16])
    kind.setup(p)
    p.expected = _instructor(kind, spec["expected"], p, "expected")
    for i, m in enumerate(spec.get("mistakes", [])):
        note = m.get("note") or f"mistake:{m['id']}"
        if not note.startswith("mistake:"):
            note = "mistake:" + note
        value = _instructor(kind, m["expected"], p, f"mistakes[{i}].expected")
        p.mistakes.append(Mistake(value, note, float(m.get("score", 0.0)), m.get("feedback")))
    kind.finish(p)
    return p


def _instructor(kind, raw, p, label):
    try:
        return kind.expected_value(raw, p)
    except P.ParseError as exc:
        where = f"answer spec {p.id!r}: " if p.id else "answer spec: "
        raise SpecError(f"{where}{label} {raw!r} cannot be read: {exc}") from None
    except (Unreadable, _SpecValue) as exc:
        where = f"answer spec {p.id!r}: " if p.id else "answer spec: "
        detail = exc.message_in("en") if isinstance(exc, Unreadable) else str(exc)
        raise SpecError(f"{where}{label} {raw!r}: {detail}") from None


class _SpecValue(Exception):
    """An instructor's value that parses but is not of the spec's type."""


@functools.lru_cache(maxsize=4096)
def _parse_trusted(text: str, names, aliases, imaginary: bool):
    """``P.parse_expr`` of an instructor's value (English, default limits), memoized: a spec's
    expected value and mistakes are read again whenever a spec that contains them is prepared.
    `names` is a frozenset or None, `aliases` a sorted tuple of pairs or None."""
    return P.parse_expr(text, names=None if names is None else set(names),
                        aliases=None if aliases is None else dict(aliases), lang="en",
                        imaginary=imaginary)


def _spec_names(p: Prepared):
    names = p.spec.get("names")
    return None if names is None else set(names) | ({p.variable} if p.variable else set())


def _symbols_of(values) -> set[str]:
    out = set()
    for v in values:
        if isinstance(v, sp.Basic):
            out |= {s.name for s in v.free_symbols}
        elif isinstance(v, dict):
            out |= set(v) | _symbols_of(v.values())
        elif isinstance(v, (list, tuple)):
            out |= _symbols_of(v)
    return out


def _allow_names_from_values(p: Prepared, values) -> None:
    """Names a student may use: the spec's ``names`` if given, else every name in the expected
    value and the mistakes, plus the variable."""
    if p.spec.get("names") is not None:
        p.names = frozenset(_spec_names(p) | _symbols_of(values))
    else:
        p.names = frozenset(_symbols_of(values) | ({p.variable} if p.variable else set()))


# ------------------------------------------------------------------------------------------
# answer types


class AnswerType:
    name = ""
    default_variable: str | None = None

    def setup(self, p: Prepared) -> None:
        """Type-specific options (before the values are read)."""

    def finish(self, p: Prepared) -> None:
        """After the expected value and the mistakes are read (say, fix the allowed names)."""

    def expected_value(self, raw, p: Prepared):
        raise NotImplementedError

    def read(self, text: str, p: Prepared, lang: str):
        raise NotImplementedError

    def judge(self, value, target, p: Prepared) -> Outcome:
        raise NotImplementedError

    def show(self, value, p: Prepared, lang: str) -> str:
        raise NotImplementedError



# --- numbers ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Num:
    expr: object  # exact SymPy number
    z: complex | None  # None for an infinity
    inf: int = 0  # +1 for oo, -1 for -oo
    lhs: str | None = None  # "K" in "K = 7.5"


def _to_num(expr, lhs=None) -> Num:
    if expr.free_symbols:
        raise Unreadable("not-number")
    if expr is sp.S.Infinity:
        return Num(expr, None, 1, lhs)
    if expr is sp.S.NegativeInfinity:
        return Num(expr, None, -1, lhs)
    try:
        z = _num(expr, {})
    except _NotFinite:
        value = expr.evalf(30)
        if value is sp.S.Infinity or value is sp.S.NegativeInfinity:
            return Num(expr, None, 1 if value is sp.S.Infinity else -1, lhs)
        raise Unreadable("not-number") from None
    return Num(expr, z, 0, lhs)


def _num_equal(a: Num, b: Num, p: Prepared) -> bool:
    if a.inf or b.inf:
        return a.inf == b.inf
    return _close(a.z, b.z, p.rtol, p.atol)


def _num_exact(a: Num, b: Num) -> bool:
    if a.inf or b.inf:
        return a.inf == b.inf
    return a.expr == b.expr or _exact_zero(a.expr - b.expr)


class NumberType(AnswerType):
    name = "number"
    imaginary = False

    def expected_value(self, raw, p):
        expr = _parse_trusted(str(raw), None, None, self.imaginary)
        if expr.free_symbols:
            raise _SpecValue(f"not a number (names {sorted(s.name for s in expr.free_symbols)})")
        try:
            value = _to_num(expr)
        except Unreadable:
            raise _SpecValue("not a number") from None
        try:
            return self._check(value, p)
        except Unreadable:
            raise _SpecValue("not a real number (use the type 'complex')") from None

    def _check(self, value: Num, p) -> Num:
        if value.z is not None and abs(value.z.imag) > p.atol + p.rtol * abs(value.z):
            raise Unreadable("not-real")
        return value

    def read(self, text, p, lang):
        lhs, rest = _split_lhs(text)
        expr = P.parse_expr(rest, names=set(), aliases=p.aliases, lang=lang,
                            imaginary=self.imaginary)
        return _to_num(expr, lhs)

    def judge(self, value, target, p):
        if _num_equal(value, target, p):
            if _num_exact(value, target):
                return _ok()
            if p.exact:
                return _wrong("not-exact", "not-exact", p.weight("approximate"))
            return _ok("correct-exact", exact="{exact}")
        if value.z is not None and target.z is not None and abs(target.z) > p.atol and \
                _close(-value.z, target.z, p.rtol, p.atol):
            return _wrong("wrong-sign", "wrong-sign")
        return _wrong()

    def show(self, value, p, lang):
        text = _human(value.expr, lang or "en")
        return f"{value.lhs} = {text}" if value.lhs else text


class IntegerType(NumberType):
    name = "integer"

    def expected_value(self, raw, p):
        value = super().expected_value(raw, p)
        if value.inf or not value.expr.is_Integer:
            raise _SpecValue("not an integer")
        return value

    def judge(self, value, target, p):
        if value.inf or not value.expr.is_Integer:
            if value.z is not None and target.z is not None and \
                    _close(value.z, target.z, 1e-12, 0.0):
                return _ok()  # an integer written another way (sqrt(9))
            return _wrong("not-integer", "not-integer")
        if value.expr == target.expr:
            return _ok()
        if value.expr == -target.expr:
            return _wrong("wrong-sign", "wrong-sign")
        return _wrong()


class ComplexType(NumberType):
    name = "complex"
    imaginary = True

    def _check(self, value, p):
        return value

    def judge(self, value, target, p):
        outcome = super().judge(value, target, p)
        if outcome.correct or outcome.note != "wrong":
            return outcome
        if value.z is not None and target.z is not None and \
                abs(target.z.imag) > p.atol + p.rtol * abs(target.z) and \
                _close(value.z.conjugate(), target.z, p.rtol, p.atol):
            return _wrong("conjugate", "conjugate")
        return outcome


# --- lists --------------------------------------------------------------------------------

_EMPTY_WORDS = {"none", "nenhum", "nenhuma", "empty", "vazio", "vazia", "{}", "[]", "()", "∅",
                "no one", "nada"}


def _max_matching(left: list, right: list, same) -> list[tuple[int, int]]:
    """A maximum matching between two lists (Kuhn's augmenting paths): pairs (i, j)."""
    adj = [[j for j, r in enumerate(right) if same(l, r)] for l in left]
    owner = [-1] * len(right)

    def augment(i, seen):
        for j in adj[i]:
            if j in seen:
                continue
            seen.add(j)
            if owner[j] == -1 or augment(owner[j], seen):
                owner[j] = i
                return True
        return False

    for i in range(len(left)):
        augment(i, set())
    return sorted((i, j) for j, i in enumerate(owner) if i != -1)


class ListType(AnswerType):
    """An unordered list (multiset) of real or complex numbers: poles, zeros, roots."""
    name = "list"

    def _read_list(self, text, names, aliases, lang):
        if _words(text) in _EMPTY_WORDS:
            return []
        items = P.parse_list(text, names=names, aliases=aliases, lang=lang, imaginary=True)
        return [_to_num(e) for e in items]

    def expected_value(self, raw, p):
        try:
            return self._read_list(str(raw), None, None, "en")
        except Unreadable:
            raise _SpecValue("not a list of numbers") from None

    def read(self, text, p, lang):
        return self._read_list(text, set(), p.aliases, lang)

    def judge(self, value, target, p):
        same = lambda a, b: _num_equal(a, b, p)  # noqa: E731
        pairs = _max_matching(value, target, same)
        m, k, n = len(pairs), len(value), len(target)
        if m == k == n:
            if all(_num_exact(value[i], target[j]) for i, j in pairs):
                return _ok()
            if p.exact:
                return _wrong("not-exact", "not-exact", p.weight("approximate"))
            return _ok("correct-exact", exact="{exact}")
        if k == 0:
            return _wrong()
        weight = p.weight("items")
        score = weight * m / max(k, n) if max(k, n) else 0.0
        if m == n and k > n:
            return _wrong("extra-items", "extra-items", score, count=k - n)
        if m == k and k < n:
            return _wrong("missing-items", "missing-items", score, count=n - k)
        # a complex value without its conjugate, when the expected values come in pairs
        if self._pairs_closed(target, p) and not self._pairs_closed(value, p):
            return _wrong("missing-conjugate", "missing-conjugate", score)
        if k == n and n and len(_max_matching(
                [Num(-v.expr, -v.z if v.z is not None else None, -v.inf) for v in value],
                target, same)) == n:
            return _wrong("wrong-sign", "wrong-sign")
        if m == 0:
            return _wrong("wrong-items", "wrong-items-none")
        return _wrong("wrong-items", "wrong-items", score, right=m, total=n)

    def _pairs_closed(self, items, p) -> bool:
        def conj(v):
            return Num(v.expr, v.z.conjugate() if v.z is not None else None, v.inf)
        same = lambda a, b: _num_equal(a, b, p)  # noqa: E731
        return len(_max_matching([conj(v) for v in items], items, same)) == len(items)

    def show(self, value, p, lang):
        if not value:
            return "∅"
        sep = "; " if lang == "pt" else ", "
        return sep.join(_human(v.expr, lang) for v in value)


# --- expressions, transfer functions, polynomials ------------------------------------------


@dataclass(frozen=True)
class Expr:
    expr: object
    lhs: str | None = None


class _Compared:
    """How two expressions compare: ``equal`` (within the tolerance), ``exact`` (identical as
    functions), and ``ratio`` (a constant ratio a/b at every point, when there is one)."""

    def __init__(self, equal: bool, exact: bool, ratio: complex | None = None):
        self.equal, self.exact, self.ratio = equal, exact, ratio


_POINTS = 6
_TRIES = 24


def _ratio_at(a, b, env):
    """a/b at a point where floating point overflows (exp(K^10)): with SymPy's arbitrary
    range floats. None where either is undefined or b is 0."""
    sub = {s: sp.Float(v.real, 20) + sp.I * sp.Float(v.imag, 20) for s, v in env.items()}
    try:
        va, vb = a.xreplace(sub).evalf(25), b.xreplace(sub).evalf(25)
        if vb == 0 or not (va.is_number and vb.is_number) or va.has(sp.zoo, sp.nan, sp.oo) \
                or vb.has(sp.zoo, sp.nan, sp.oo):
            return None
        r = complex((va / vb).evalf(25))
    except (TypeError, ValueError, OverflowError, ZeroDivisionError):
        return None
    return r if math.isfinite(r.real) and math.isfinite(r.imag) else None


def _compare_functions(a, b, p: Prepared, complex_syms=frozenset()) -> _Compared:
    if a == b:
        return _Compared(True, True, 1)
    syms = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    rational = a.is_rational_function(*syms) and b.is_rational_function(*syms)
    values = []
    for i in range(_TRIES):
        env = {s: p.point(s, i, "complex" if s.name in complex_syms else "real") for s in syms}
        try:
            values.append((_num(a, env), _num(b, env)))
        except _NotFinite:
            ratio = _ratio_at(a, b, env)
            if ratio is None:
                continue
            values.append((ratio, 1 + 0j))
        if len(values) == _POINTS or not syms:
            break
    if len(values) < min(3, _POINTS) and syms or not values:
        # too few points where both are defined: decide exactly if possible, else "different"
        if rational:
            exact = _same_rational(a, b)
            return _Compared(exact, exact)
        return _Compared(False, False)
    numeric_equal = all(_close(va, vb, p.rtol, p.atol) for va, vb in values)
    if not numeric_equal:
        ratio = None
        ratios = [va / vb for va, vb in values if abs(vb) > 1e-300]
        if syms and len(ratios) == len(values) and ratios[0] != 0 and all(
                _close(r, ratios[0], p.rtol, 0.0) for r in ratios):
            ratio = ratios[0]
        elif not syms and values[0][1] != 0:
            ratio = values[0][0] / values[0][1]
        return _Compared(False, False, ratio)
    if rational:
        return _Compared(True, _same_rational(a, b), 1)
    return _Compared(True, _same_to_40_digits(a, b, p, syms, complex_syms), 1)


def _same_to_40_digits(a, b, p: Prepared, syms, complex_syms) -> bool:
    """Not rational, equal within the tolerance: identical as functions if they agree to 40
    digits at two exact rational points (a decimal approximation does not)."""
    for i in range(2):
        sub = {}
        for s in syms:
            z = p.point(s, i, "complex" if s.name in complex_syms else "real")
            sub[s] = sp.Rational(round(z.real * 10 ** 6), 10 ** 6) + \
                sp.I * sp.Rational(round(z.imag * 10 ** 6), 10 ** 6)
        try:
            vb = b.xreplace(sub).evalf(45)
            d = (a - b).xreplace(sub).evalf(45)
            rel = abs(complex((d / vb if abs(vb) > 1 else d).evalf(20)))
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            return False
        if not rel < 1e-35:
            return False
    return True


def _ratio_outcome(cmp: _Compared, p: Prepared) -> Outcome:
    if cmp.ratio is not None:
        if _close(cmp.ratio, -1, p.rtol, 0.0):
            return _wrong("wrong-sign", "wrong-sign")
        return _wrong("constant-factor", "constant-factor")
    return _wrong()


class ExpressionType(AnswerType):
    name = "expression"
    complex_variable = False

    def expected_value(self, raw, p):
        names = _spec_names(p)
        expr = _parse_trusted(str(raw), None if names is None else frozenset(names),
                              tuple(sorted(p.aliases.items())) if p.aliases else None, True)
        return Expr(expr)

    def finish(self, p):
        _allow_names_from_values(p, [p.expected.expr] + [m.value.expr for m in p.mistakes])

    def read(self, text, p, lang):
        lhs, rest = _split_lhs(text)
        return Expr(P.parse_expr(rest, names=p.names, aliases=p.aliases, lang=lang), lhs)

    def _complex_syms(self, p):
        return frozenset({p.variable}) if self.complex_variable and p.variable else frozenset()

    def judge(self, value, target, p):
        cmp = _compare_functions(value.expr, target.expr, p, self._complex_syms(p))
        if cmp.equal:
            return self._accept(value, target, p, cmp)
        return _ratio_outcome(cmp, p)

    def _accept(self, value, target, p, cmp) -> Outcome:
        if cmp.exact:
            return _ok()
        if p.exact:
            return _wrong("not-exact", "not-exact", p.weight("approximate"))
        return _ok("approximate", exact="{exact}")

    def show(self, value, p, lang):
        text = _human(value.expr, lang)
        return f"{value.lhs} = {text}" if value.lhs else text


def _common_factor(expr, var):
    """The common factor (in ``var``) of the numerator and denominator of ``expr`` as written
    (over the least common denominator, as ``together`` writes it): (degree in var, factor) or
    (0, None). ``as_numer_denom`` first, which is faster and has every common factor
    ``together`` has (and maybe more): when it finds none, there is none."""
    for split in (lambda e: e.as_numer_denom(), lambda e: sp.fraction(sp.together(e))):
        num, den = split(expr)
        if not (num.is_polynomial(var) and den.is_polynomial(var)) or not den.has(var):
            return 0, None
        try:
            _ring, (pn, pd) = sring([num, den])
            g = pn.gcd(pd).as_expr()
        except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
                TypeError, NotImplementedError):
            g = sp.gcd(num, den)
        if not g.has(var):
            return 0, None
    return sp.degree(g, var), g


_VECTORS: dict = {}


def _reduced_vectors(e, var):
    """(numerator, denominator) coefficients of ``e`` in lowest terms, scaled to a unit leading
    denominator coefficient, as complex numbers; None when there is none. Memoized for exact
    expressions (no Float): the expected value of a spec is compared again and again."""
    exact = not e.has(sp.Float)
    if exact:
        key = (e, var)
        hit = _VECTORS.get(key)
        if hit is not None:
            return hit[0]
    try:
        field, element = sfield(e)
        if tuple(field.symbols) != (var,):
            raise ValueError("not a field over one symbol")
        num, den = element.numer.as_expr(), element.denom.as_expr()
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
            TypeError, NotImplementedError):
        num, den = sp.fraction(sp.cancel(sp.together(e)))
    pn, pd = sp.Poly(num, var), sp.Poly(den, var)
    lead = pd.LC()
    out = None
    if lead != 0:
        try:
            out = (tuple(_num(c / lead, {}) for c in pn.all_coeffs()),
                   tuple(_num(c / lead, {}) for c in pd.all_coeffs()))
        except _NotFinite:
            out = None
    if exact:
        if len(_VECTORS) >= 2048:
            _VECTORS.clear()
        _VECTORS[key] = (out,)
    return out


def _coefficients_close(a, b, var, p: Prepared) -> bool:
    """Two rational functions of ``var`` with numeric coefficients whose reduced forms,
    scaled to the same leading denominator coefficient, agree coefficient by coefficient within
    the tolerance (``1/(s^2 + 3s + 2.001)`` for ``1/(s^2 + 3s + 2)``: the values differ most
    near the poles, the coefficients do not)."""
    if (a.free_symbols | b.free_symbols) - {var}:
        return False
    if not (a.is_rational_function(var) and b.is_rational_function(var)):
        return False
    vectors = []
    for e in (a, b):
        v = _reduced_vectors(e, var)
        if v is None:
            return False
        vectors.append(v)
    (na, da), (nb, db) = vectors
    if len(na) != len(nb) or len(da) != len(db):
        return False
    return PolynomialType._vec_close(na, nb, p) and PolynomialType._vec_close(da, db, p)


class TFType(ExpressionType):
    """A transfer function: a rational function of ``variable`` (default s)."""
    name = "tf"
    default_variable = "s"
    complex_variable = True

    def setup(self, p):
        p.opts["cancellation"] = p.spec.get("cancellation", "allow")

    def judge(self, value, target, p):
        var = sp.Symbol(p.variable)
        cmp = _compare_functions(value.expr, target.expr, p, self._complex_syms(p))
        if not cmp.equal:
            if target.expr.is_rational_function(var) and \
                    not value.expr.is_rational_function(var):
                return _wrong("not-rational", "not-rational", var=p.variable)
            if cmp.ratio is None and _coefficients_close(value.expr, target.expr, var, p):
                cmp = _Compared(True, False)
            else:
                return _ratio_outcome(cmp, p)
        deg_v, factor_v = _common_factor(value.expr, var)
        deg_t, _factor_t = _common_factor(target.expr, var)
        forbid = p.opts["cancellation"] == "forbid"
        if deg_v > deg_t:
            factor = ("value", sp.factor(factor_v))
            if forbid:
                return _wrong("cancelled-pole-zero", "cancelled-pole-zero-forbidden",
                              p.weight("cancellation"), factor=factor)
            outcome = self._accept(value, target, p, cmp)
            if outcome.correct:
                return Outcome(True, 1.0, "cancelled-pole-zero",
                               [("cancelled-pole-zero", {"factor": factor})])
            return outcome
        if deg_v < deg_t and forbid:
            return _wrong("missing-pole-zero", "missing-pole-zero", p.weight("cancellation"))
        return self._accept(value, target, p, cmp)


@functools.lru_cache(maxsize=512)
def _poly(expr, var):
    """A key's polynomial (the same few for every student's answer)."""
    return sp.Poly(expr, var)


class PolynomialType(ExpressionType):
    """A polynomial in ``variable`` (default s), compared by its coefficients;
    ``up_to_constant: true`` accepts any nonzero constant multiple."""
    name = "polynomial"
    default_variable = "s"
    complex_variable = True

    def setup(self, p):
        p.opts["up_to_constant"] = bool(p.spec.get("up_to_constant", False))

    def expected_value(self, raw, p):
        value = super().expected_value(raw, p)
        var = sp.Symbol(p.variable)
        expr = value.expr
        if not expr.is_polynomial(var):
            expr = sp.cancel(expr)
            if not expr.is_polynomial(var):
                raise _SpecValue(f"not a polynomial in {p.variable}")
        if expr == 0:
            raise _SpecValue("the zero polynomial")
        return Expr(expr)

    def judge(self, value, target, p):
        var = sp.Symbol(p.variable)
        expr = value.expr
        if not expr.is_polynomial(var):
            expr = sp.cancel(sp.together(expr))
            if not expr.is_polynomial(var):
                return _wrong("not-polynomial", "not-polynomial", var=p.variable)
        if expr == 0:
            return _wrong()
        pa, pb = sp.Poly(expr, var), _poly(target.expr, var)
        if pa.degree() != pb.degree():
            return _wrong("wrong-degree", "wrong-degree")
        if pa == pb:
            return _ok()
        ca, cb = pa.all_coeffs(), pb.all_coeffs()
        numeric = not any(c.free_symbols for c in ca + cb)
        if numeric:
            va, vb = [_num(c, {}) for c in ca], [_num(c, {}) for c in cb]
            equal = self._vec_close(va, vb, p)
            exact = equal and all(_exact_zero(x - y) for x, y in zip(ca, cb))
            ratio = va[0] / vb[0]
            proportional = self._vec_close(va, [ratio * y for y in vb], p)
        else:
            cmps = [_compare_functions(x, y, p) for x, y in zip(ca, cb)]
            equal = all(c.equal for c in cmps)
            exact = all(c.exact for c in cmps)
            ratio = None
            q = sp.cancel(ca[0] / cb[0])
            proportional = not q.free_symbols and q != 0 and pa * cb[0] == pb * ca[0]
            if proportional:
                ratio = _num(q, {})
        if equal:
            return self._accept(value, target, p, _Compared(True, exact))
        if proportional:
            if p.opts["up_to_constant"]:
                if numeric and p.exact:
                    lc_a, lc_b = ca[0], cb[0]
                    if not all(_exact_zero(x * lc_b - y * lc_a) for x, y in zip(ca, cb)):
                        return _wrong("not-exact", "not-exact", p.weight("approximate"))
                return _ok()
            if ratio is not None and _close(ratio, -1, p.rtol, 0.0):
                return _wrong("wrong-sign", "wrong-sign", p.weight("constant"))
            return _wrong("constant-factor", "constant-factor", p.weight("constant"))
        return _wrong()

    @staticmethod
    def _vec_close(a, b, p) -> bool:
        scale = max(abs(x) for x in b)
        return all(abs(x - y) <= p.atol + p.rtol * max(abs(y), 1e-3 * scale)
                   for x, y in zip(a, b))


# --- real sets ----------------------------------------------------------------------------


@dataclass(frozen=True)
class End:
    expr: object
    x: float  # math.inf / -math.inf for the infinities
    closed: bool


@dataclass(frozen=True)
class SetValue:
    raw: object  # the RealSet from grader.parse (for display)
    spans: tuple  # ((End lo, End hi), ...)


def _end(expr, closed) -> End:
    if expr is sp.S.Infinity:
        return End(expr, math.inf, False)
    if expr is sp.S.NegativeInfinity:
        return End(expr, -math.inf, False)
    z = _num(expr, {})
    return End(expr, z.real, bool(closed))


def _to_set(realset) -> SetValue:
    spans = []
    for span in realset:
        spans.append((_end(span.lo, span.lo_closed), _end(span.hi, span.hi_closed)))
    return SetValue(realset, tuple(spans))


class SetType(AnswerType):
    """A subset of the real line in one variable (default K): the stability-range type."""
    name = "set"
    default_variable = "K"

    def expected_value(self, raw, p):
        names = _spec_names(p) or {p.variable}
        return _to_set(P.parse_set(str(raw), variable=p.variable, names=names,
                                   aliases=p.aliases or None, lang="en"))

    def finish(self, p):
        p.names = frozenset(_spec_names(p) or {p.variable})

    def read(self, text, p, lang):
        return _to_set(P.parse_set(text, variable=p.variable, names=p.names,
                                   aliases=p.aliases, lang=lang))

    def _same_x(self, a: End, b: End, p) -> bool:
        if math.isinf(a.x) or math.isinf(b.x):
            return a.x == b.x
        return abs(a.x - b.x) <= p.atol + p.rtol * abs(b.x)

    def _same_end(self, a: End, b: End, p) -> bool:
        return self._same_x(a, b, p) and a.closed == b.closed

    def _same_span(self, s, e, p, types=True) -> bool:
        same = self._same_end if types else self._same_x
        return same(s[0], e[0], p) and same(s[1], e[1], p)

    def judge(self, value, target, p):
        S, E = value.spans, target.spans
        if not E or not S:
            return _ok() if not E and not S else _wrong()
        if all(self._is_point(s) for s in S) and not all(self._is_point(e) for e in E):
            return _wrong("not-a-range", "not-a-range")
        if len(S) == len(E) and all(self._same_span(s, e, p, types=False) for s, e in zip(S, E)):
            for s, e in zip(S, E):
                for a, b in ((s[0], e[0]), (s[1], e[1])):
                    if a.closed != b.closed:
                        key = "endpoint-closed" if a.closed else "endpoint-open"
                        return _wrong(key, key, p.weight("endpoints"),
                                      value=self._show_x(a, p))
            exact = all(a.expr == b.expr or (not math.isinf(a.x) and _exact_zero(a.expr - b.expr))
                        for s, e in zip(S, E) for a, b in zip(s, e))
            if exact:
                return _ok()
            if p.exact:
                return _wrong("not-exact", "not-exact")
            return _ok("correct-exact", exact="{exact}")
        merged_e = self._merge_points(E)
        merged_s = self._merge_points(S)
        if len(merged_e) < len(E) and len(S) == len(merged_e) and all(
                self._same_span(s, e, p) for s, e in zip(S, merged_e)):
            return _wrong("missing-excluded-point", "missing-excluded-point",
                          p.weight("excluded"))
        if len(merged_s) < len(S) and len(merged_s) == len(E) and all(
                self._same_span(s, e, p) for s, e in zip(merged_s, E)):
            return _wrong("extra-excluded-point", "extra-excluded-point")
        matched_s = [any(self._same_span(s, e, p) for e in E) for s in S]
        matched_e = [any(self._same_span(s, e, p) for s in S) for e in E]
        if all(matched_s) and len(S) < len(E):
            return _wrong("union-missing-part", "union-missing-part",
                          p.weight("parts") * len(S) / len(E))
        if all(matched_e) and len(S) > len(E):
            return _wrong("extra-part", "extra-part")
        if len(S) == len(E):
            differing = [(s, e) for s, e in zip(S, E) if not self._same_span(s, e, p)]
            if len(differing) == 1:
                return self._bounds(*differing[0], p)
        return _wrong()

    @staticmethod
    def _is_point(span) -> bool:
        return span[0].closed and span[1].closed and span[0].x == span[1].x

    @staticmethod
    def _merge_points(spans):
        """Join parts that touch at one excluded point: (0, 1) U (1, oo) -> (0, oo)."""
        out = []
        for lo, hi in spans:
            if out and out[-1][1].x == lo.x and not math.isinf(lo.x):
                out[-1] = (out[-1][0], hi)
            else:
                out.append((lo, hi))
        return tuple(out)

    def _bounds(self, s, e, p) -> Outcome:
        """One interval against one: which bound is right, which is missing or wrong."""
        lo_ok, hi_ok = self._same_x(s[0], e[0], p), self._same_x(s[1], e[1], p)
        if lo_ok == hi_ok:  # both wrong (both right is handled by the caller)
            return _wrong()
        right, wrong_side = (0, 1) if lo_ok else (1, 0)
        good = s[right]
        good_is_finite = not math.isinf(good.x)
        score = p.weight("bounds") if good_is_finite and good.closed == e[right].closed else 0.0
        mine, theirs = s[wrong_side], e[wrong_side]
        side_key = "upper" if wrong_side == 1 else "lower"
        if math.isinf(mine.x) and not math.isinf(theirs.x):
            key = f"missing-{side_key}-bound"
            if not good_is_finite:  # "R" for (7.5, oo): no bound of it is right
                return _wrong(key, f"{key}-only")
            return _wrong(key, key, score)
        if not math.isinf(mine.x) and math.isinf(theirs.x):
            return _wrong("extra-bound", "extra-bound", score, value=self._show_x(mine, p))
        if good_is_finite:
            return _wrong("wrong-endpoint", "wrong-endpoint", score,
                          side=("side", "lower" if right == 0 else "upper"),
                          other=("side", side_key))
        return _wrong("wrong-endpoint", "wrong")

    def _show_x(self, end: End, p):
        return ("value", end.expr)

    def show(self, value, p, lang):
        return _human(value.raw, lang, variable=p.variable)


# --- assignments --------------------------------------------------------------------------


@dataclass(frozen=True)
class Assign:
    values: dict  # name -> SymPy expr, in the order given


class AssignmentsType(AnswerType):
    """Named values: ``K_P = 9, K_D = 2``. Each name is compared as a number (with the
    tolerance) or, when the expected value has names in it, as an expression."""
    name = "assignments"

    def expected_value(self, raw, p):
        if isinstance(raw, str):
            values = P.parse_assignments(raw, names=_spec_names(p), aliases=p.aliases or None,
                                         lang="en")
        else:
            values = {k: P.parse_expr(str(v), names=_spec_names(p), aliases=p.aliases or None,
                                      lang="en") for k, v in raw.items()}
        if not values:
            raise _SpecValue("no names")
        return Assign(dict(values))

    def finish(self, p):
        values = [p.expected.values] + [m.value.values for m in p.mistakes]
        names = _symbols_of(values)
        if p.spec.get("names") is not None:
            names |= _spec_names(p)
        p.names = frozenset(names)

    def read(self, text, p, lang):
        try:
            values = P.parse_assignments(text, names=p.names, aliases=p.aliases, lang=lang)
        except P.ParseError:
            if len(p.expected.values) != 1 or "=" in text:
                raise
            (only,) = p.expected.values
            values = {only: P.parse_expr(text, names=p.names, aliases=p.aliases, lang=lang)}
        return Assign(dict(values))

    def _same(self, a, b, p) -> bool:
        if not a.free_symbols and not b.free_symbols:
            try:
                return _num_equal(_to_num(a), _to_num(b), p)
            except Unreadable:
                return False
        return _compare_functions(a, b, p).equal

    def judge(self, value, target, p):
        got, want = value.values, target.values
        right = [n for n in want if n in got and self._same(got[n], want[n], p)]
        wrong = [n for n in want if n in got and n not in right]
        missing = [n for n in want if n not in got]
        extra = [n for n in got if n not in want]
        if not wrong and not missing and not extra:
            exact = all(_exact_zero(got[n] - want[n]) for n in want)
            if exact or not p.exact:
                return _ok()
            return _wrong("not-exact", "not-exact")
        score = p.weight("each") * len(right) / (len(want) + len(extra))
        note = "wrong-value" if wrong else ("missing-value" if missing else "extra-value")
        message = [("wrong", {})]
        if right:
            message.append(("assign-right", {"names": right}))
        if wrong:
            message.append(("assign-wrong", {"names": wrong}))
        if missing:
            message.append(("assign-missing", {"names": missing}))
        if extra:
            message.append(("assign-extra", {"names": extra}))
        return Outcome(False, score, note, message)

    def show(self, value, p, lang):
        sep = "; " if lang == "pt" else ", "
        return sep.join(f"{n} = {_human(v, lang)}" for n, v in value.values.items())


# --- choice and yes/no --------------------------------------------------------------------


class ChoiceType(AnswerType):
    """One option among ``options`` (ids with labels in pt/en); the id or the label text."""
    name = "choice"

    def setup(self, p):
        options = p.spec["options"]
        items = list(options.items()) if isinstance(options, dict) else \
            [(o["id"], o.get("label")) for o in options]
        p.opts["options"] = [(oid, label) for oid, label in items]
        table: dict[str, set] = {}
        for oid, label in items:
            forms = {oid}
            labels = [label] if isinstance(label, str) else list((label or {}).values())
            forms |= set(labels)
            for form in forms:
                w = _words(form)
                if w:
                    table.setdefault(w, set()).add(oid)
        p.opts["table"] = table

    def expected_value(self, raw, p):
        return raw

    def read(self, text, p, lang):
        if len(text) > _MAX_WORDS:
            raise Unreadable("too-long")
        w = _words(text)
        if not w:
            raise Unreadable("empty")
        found = p.opts["table"].get(w)
        if found is None:
            m = re.fullmatch(r"(?:(?:opcao|option|alternativa|letra|item|resposta|answer)\s*)?"
                             r"[(\[]?\s*([^\s()\[\]]+?)\s*[)\].:]?", w)
            if m:
                found = p.opts["table"].get(m.group(1))
        if found is None:  # "(b) unstable", "b - unstable": an id and its label, agreeing
            m = re.fullmatch(r"[(\[]?\s*([^\s()\[\]]+?)\s*[)\].:\-–]\s*(.+)", w)
            if m:
                ids, labels = p.opts["table"].get(m.group(1)), p.opts["table"].get(m.group(2))
                if ids and labels:
                    found = ids & labels
        if not found or len(found) != 1:
            ids = [oid for oid, _ in p.opts["options"]]
            raise Unreadable("choice-unknown", options=ids)
        return next(iter(found))

    def judge(self, value, target, p):
        return _ok() if value == target else _wrong()

    def show(self, value, p, lang):
        label = dict(p.opts["options"]).get(value)
        text = M.pick(label, lang)
        return f"({value}) {text}" if text and text != value else value


_YES = {"yes", "y", "sim", "s", "true", "t", "verdadeiro", "v", "certo"}
_NO = {"no", "n", "nao", "false", "f", "falso", "errado"}


def _yesno(text: str):
    w = _words(text)
    if w in _YES:
        return True
    if w in _NO:
        return False
    m = re.match(r"([a-z]+)(?:[\s,;:.!—–-]|$)", w)
    if m and m.group(1) in _YES | _NO and m.group(1) not in {"s", "n", "t", "f", "v", "y"}:
        return m.group(1) in _YES
    return None


class YesNoType(AnswerType):
    name = "yesno"

    def expected_value(self, raw, p):
        if isinstance(raw, bool):
            return raw
        value = _yesno(raw)
        if value is None:
            raise _SpecValue("not yes or no")
        return value

    def read(self, text, p, lang):
        if len(text) > _MAX_WORDS:
            raise Unreadable("too-long")
        if not text.strip():
            raise Unreadable("empty")
        value = _yesno(text)
        if value is None:
            raise Unreadable("yesno-unknown")
        return value

    def judge(self, value, target, p):
        return _ok() if value == target else _wrong()

    def show(self, value, p, lang):
        return M.text("yes" if value else "no", lang)


# --- tables -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Table:
    rows: tuple  # tuple of tuples of SymPy expressions


def _strip_zeros(row):
    row = list(row)
    while len(row) > 1 and row[-1] == 0:
        row.pop()
    return row


class TableType(AnswerType):
    """A table (a Routh array) with ε written ``epsilon``, ``eps`` or ``ε``. ``compare: rows``
    (default): each row up to a positive factor; ``compare: signs``: the sign pattern of the
    first column as ε -> 0+ (a student may give the first column alone)."""
    name = "table"

    def setup(self, p):
        p.opts["compare"] = p.spec.get("compare", "rows")
        p.aliases = {"eps": "epsilon", **p.aliases}

    def _names(self, p):
        names = _spec_names(p)
        return None if names is None else names | {"epsilon"}

    def expected_value(self, raw, p):
        if isinstance(raw, str):
            rows = P.parse_table(raw, names=self._names(p), aliases=p.aliases, lang="en")
        else:
            rows = [[P.parse_expr(str(c), names=self._names(p), aliases=p.aliases, lang="en")
                     for c in row] for row in raw]
        if not rows:
            raise _SpecValue("empty table")
        table = Table(tuple(tuple(r) for r in rows))
        if p.opts["compare"] == "signs":
            extra = _symbols_of(table.rows) - {"epsilon"}
            if extra:
                raise _SpecValue(f"compare 'signs' needs a numeric table (names {sorted(extra)})")
            self._signs(table, p)
        return table

    def finish(self, p):
        names = _symbols_of([p.expected.rows] + [m.value.rows for m in p.mistakes]) | {"epsilon"}
        if p.spec.get("names") is not None:
            names |= _spec_names(p)
        p.names = frozenset(names)

    def read(self, text, p, lang):
        rows = P.parse_table(text, names=p.names, aliases=p.aliases, lang=lang)
        if not rows:
            raise Unreadable("empty")
        return Table(tuple(tuple(r) for r in rows))

    # first column, signs as epsilon -> 0+
    def _first_column(self, table: Table, n_expected: int):
        rows = table.rows
        if len(rows) == 1 and len(rows[0]) == n_expected > 1:
            return list(rows[0])
        return [r[0] for r in rows]

    def _signs(self, table_or_column, p):
        column = table_or_column if isinstance(table_or_column, list) else \
            [r[0] for r in table_or_column.rows]
        eps = sp.Symbol("epsilon")
        signs = []
        for entry in column:
            if entry.free_symbols - {eps}:
                raise Unreadable("not-number")
            found = None
            for small in (sp.Rational(1, 10 ** 9), sp.Rational(1, 10 ** 12)):
                value = entry.xreplace({eps: small})
                try:
                    z = complex(value.evalf(30))
                except (TypeError, ValueError):
                    z = None
                if z is None or not math.isfinite(z.real):
                    continue
                s = 0 if value == 0 else (1 if z.real > 0 else -1 if z.real < 0 else 0)
                found = s
            signs.append(found)
        return signs

    def judge(self, value, target, p):
        n = len(target.rows)
        if p.opts["compare"] == "signs":
            try:
                got = self._signs(self._first_column(value, n), p)
            except Unreadable:
                return _wrong("wrong-signs", "wrong-signs")
            want = self._signs(target, p)
            if len(got) != len(want):
                return _wrong("wrong-row-count", "wrong-row-count", count=len(got), total=n)
            return _ok() if got == want else _wrong("wrong-signs", "wrong-signs")
        if len(value.rows) != n:
            return _wrong("wrong-row-count", "wrong-row-count", count=len(value.rows), total=n)
        right = [i for i in range(n) if self._row_same(value.rows[i], target.rows[i], p)]
        if len(right) == n:
            return _ok()
        wrong = [i + 1 for i in range(n) if i not in right]
        return _wrong("wrong-rows", "wrong-rows", p.weight("rows") * len(right) / n,
                      rows=wrong, total=n)

    def _row_same(self, u, v, p) -> bool:
        """u equals c*v for a positive c (c may depend on epsilon and the parameters)."""
        u, v = _strip_zeros(u), _strip_zeros(v)
        if len(u) != len(v):
            return False
        if all(a == b for a, b in zip(u, v)):
            return True
        syms = sorted(set().union(*(e.free_symbols for e in u + v)), key=lambda s: s.name)
        eps = sp.Symbol("epsilon")
        # the factor may depend on epsilon only where the expected row does (-3 - 2/ε may be
        # written -3ε - 2); elsewhere it is a positive constant (so ε is not a multiple of 4)
        constant_factor = not any(e.has(eps) for e in v)
        if constant_factor and any(e.has(eps) for e in u):
            return False
        factors = []
        good = 0
        for i in range(_TRIES):
            env = {s: p.point(s, i, "eps" if s.name == "epsilon" else "real") for s in syms}
            try:
                U = [_num(e, env) for e in u]
                V = [_num(e, env) for e in v]
            except _NotFinite:
                continue
            j = max(range(len(V)), key=lambda k: abs(V[k]))
            if abs(V[j]) == 0:
                if any(abs(x) > p.atol for x in U):
                    return False
            else:
                c = U[j] / V[j]
                if not (c.real > 0 and abs(c.imag) <= 1e-9 * abs(c)):
                    return False
                if not all(abs(x - c * y) <= p.atol + 2 * p.rtol * max(abs(c * y), abs(x))
                           for x, y in zip(U, V)):
                    return False
                if constant_factor and factors and not _close(c, factors[0], 2 * p.rtol, 0.0):
                    return False
                factors.append(c)
            good += 1
            if good == _POINTS or not syms:
                break
        return good > 0

    def show(self, value, p, lang):
        sep = "; " if lang == "pt" else ", "
        return " | ".join(sep.join(_human(e, lang) for e in row) for row in value.rows)


TYPES_BY_NAME: dict[str, AnswerType] = {t.name: t for t in (
    NumberType(), IntegerType(), ComplexType(), ListType(), ExpressionType(), TFType(),
    PolynomialType(), SetType(), AssignmentsType(), ChoiceType(), YesNoType(), TableType())}


# ------------------------------------------------------------------------------------------
# the verdict


def _render(message: list, lang: str, p: Prepared) -> str:
    parts = []
    for key, params in message:
        filled = {}
        for name, value in params.items():
            if isinstance(value, tuple) and len(value) == 2 and value[0] == "side":
                filled[name] = M.text(f"side-{value[1]}", lang)
            elif isinstance(value, tuple) and len(value) == 2 and value[0] == "value":
                filled[name] = _human(value[1], lang)
            elif value == "{exact}":
                filled[name] = _exact_for(p, lang)
            else:
                filled[name] = value
        parts.append(M.text(key, lang, **filled))
    return " ".join(parts)


def _exact_for(p: Prepared, lang: str) -> str:
    target = p.expected
    if isinstance(target, Num):
        return _human(target.expr, lang)
    if isinstance(target, Expr):
        return _human(target.expr, lang)
    if isinstance(target, SetValue):
        return _human(target.raw, lang, variable=p.variable)
    return p.kind.show(target, p, lang)


def _decide(p: Prepared, text: str, lang: str):
    """What `grade` decides, without its texts: (error, value, outcome, mistake). `error` is
    the ParseError or Unreadable of a text that cannot be read (the rest None); `mistake` the
    known mistake the answer matches when it is not correct (else None)."""
    kind = p.kind
    try:
        value = kind.read(text, p, lang)
    except (P.ParseError, Unreadable) as exc:
        return exc, None, None, None
    outcome = kind.judge(value, p.expected, p)
    if not outcome.correct:
        for mistake in p.mistakes:
            if kind.judge(value, mistake.value, p).correct:
                return None, value, outcome, mistake
    return None, value, outcome, None


def grade(spec: dict, text: str, lang: str) -> Verdict:
    p = prepare(spec)
    error, value, outcome, mistake = _decide(p, text, lang)
    if error is not None:
        return Verdict(False, 0.0, M.text("unparsable", lang, detail=error.message_in(lang)),
                       "unparsable", "")
    understood = M.text("understood", lang, value=p.kind.show(value, p, lang))
    if mistake is not None:
        feedback = M.pick(mistake.feedback, lang) or M.text("mistake", lang)
        return Verdict(False, _clip(mistake.score), feedback, mistake.note, understood)
    return Verdict(bool(outcome.correct), _clip(outcome.score), _render(outcome.message, lang, p),
                   outcome.note, understood)


def classify(spec: dict, text: str, lang: str = "en") -> tuple[bool, str]:
    """(correct, note) of ``grade(spec, text, lang)``, without building its feedback texts
    (for a caller that only sorts answers: which known mistakes the grader tells apart)."""
    error, _value, outcome, mistake = _decide(prepare(spec), text, lang)
    if error is not None:
        return False, "unparsable"
    if mistake is not None:
        return False, mistake.note
    return bool(outcome.correct), outcome.note


def _clip(score: float) -> float:
    return round(min(1.0, max(0.0, float(score))), 4)
