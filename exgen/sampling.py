"""Sampling: seeds, parameter draws, constraints, filters, rejection sampling, distinct variants.

Seeds. A draw is determined by (course seed, set id, exercise id, student id, attempt)::

    digest = sha256(f"{course_seed}\\x1f{set_id}\\x1f{exercise_id}\\x1f{student_id}\\x1f{attempt}")
    rng = random.Random(int.from_bytes(digest, "big"))

and only integer operations of ``random.Random`` are used (``randrange``), whose results are
the same on every Python version and machine. Without the course seed a draw cannot be
guessed (the seed never appears in any output; a ProblemSet carries only a fingerprint).

Rejection sampling. Each try draws every parameter in the order the bank declares them (a
parameter may use the ones above it), checks the constraints, then asks the kind to build the
variant (the kind raises ``Reject`` for its own filters) and checks the generic filters on the
answers. At most ``MAX_TRIES`` tries; when none is accepted the error names the constraint or
filter that rejected the most draws.

Distinct variants. For one exercise, students are processed in sorted id order. Each student
first gets the draw of attempt 0. When that variant's key was already given to an earlier
student, the student draws again with attempt 1, skipping every key already given. When no new
variant turns up within ``MAX_TRIES`` tries the bank has too few distinct variants for this
many students: from then on duplicates are accepted (the first draw is kept) and it is reported.
Consequence for a new student: everyone whose attempt-0 variant is unique keeps it; only a
later (in id order) student whose first draw collides with the newcomer's variant can change.
"""

from __future__ import annotations

import hashlib
import random
from collections import Counter
from fractions import Fraction
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Iterable

import sympy

from exgen.bank import BankError, Exercise, compile_template, decide_relation, parse_error_text
from exgen.errors import UserError

MAX_TRIES = 2000
KEY_LENGTH = 8  # hex digits of a variant key


# ----------------------------------------------------------------------------- seeds and keys


def derive_seed(course_seed: str, set_id: str, exercise_id: str, student_id: str, attempt: int = 0) -> bytes:
    text = f"{course_seed}\x1f{set_id}\x1f{exercise_id}\x1f{student_id}\x1f{attempt}"
    return hashlib.sha256(text.encode("utf-8")).digest()


def make_rng(digest: bytes) -> random.Random:
    return random.Random(int.from_bytes(digest, "big"))


def seed_fingerprint(course_seed: str) -> str:
    """A short hash of the course seed: tells two runs apart without revealing the seed."""
    return hashlib.sha256(f"exgen-fingerprint\x1f{course_seed}".encode("utf-8")).hexdigest()[:12]


def canonical(value) -> str:
    """An exact value as stable text (for keys): integers and p/q exactly, else SymPy's str."""
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
    if isinstance(value, sympy.Integer):
        return str(int(value))
    if isinstance(value, sympy.Rational):
        return f"{value.p}/{value.q}"
    return str(value)


def value_text(value) -> str:
    """An exact value in the grader's syntax (grader.text when present)."""
    try:
        from grader.text import format_value
    except ImportError:  # pragma: no cover - grader.text is part of the package
        return canonical(value)
    return format_value(value)


def variant_key(exercise_id: str, params: dict) -> str:
    """Short stable id of a draw: a hash of the exercise id and the exact parameter values."""
    text = exercise_id + "".join(f"\x1f{name}={canonical(params[name])}" for name in sorted(params))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:KEY_LENGTH]


# ----------------------------------------------------------------------------- parameters


class _Rejected(Exception):
    def __init__(self, reason: str):
        self.reason = reason


# Exact arithmetic on rationals with fractions.Fraction (about 20x faster than SymPy for the
# bounds, steps and constraints of a draw); anything else (sqrt(2), pi) goes through SymPy.
# Both give the same exact values, so the draws do not depend on which path was taken.

_FAST: dict[Any, Any] = {}
_NOT_FAST = object()


def _compile_fast(expr):
    """A function env -> Fraction for a rational expression in symbols, or None."""
    if expr.is_Integer:
        value = Fraction(int(expr))
        return lambda env: value
    if expr.is_Rational:
        value = Fraction(int(expr.p), int(expr.q))
        return lambda env: value
    if expr.is_Symbol:
        name = expr.name
        return lambda env: env[name]
    if expr.is_Add or expr.is_Mul:
        parts = [_compile_fast(a) for a in expr.args]
        if any(p is None for p in parts):
            return None
        if expr.is_Add:
            def add(env, parts=parts):
                total = parts[0](env)
                for q in parts[1:]:
                    total = total + q(env)
                return total
            return add

        def mul(env, parts=parts):
            total = parts[0](env)
            for q in parts[1:]:
                total = total * q(env)
            return total
        return mul
    if expr.is_Pow and expr.exp.is_Integer and abs(int(expr.exp)) <= 64:
        base = _compile_fast(expr.base)
        if base is None:
            return None
        k = int(expr.exp)
        return lambda env: base(env) ** k
    return None


def _fast(expr):
    f = _FAST.get(expr, None)
    if f is None:
        f = _compile_fast(expr) or _NOT_FAST
        if len(_FAST) < 50000:
            _FAST[expr] = f
    return None if f is _NOT_FAST else f


def _to_sympy(v):
    if isinstance(v, Fraction):
        return sympy.Integer(v.numerator) if v.denominator == 1 else sympy.Rational(v.numerator, v.denominator)
    return v


def _evaluate(expr, values: dict):
    """The exact value of `expr` for the parameter values drawn so far (Fraction or SymPy)."""
    f = _fast(expr)
    if f is not None:
        try:
            out = f(values)
            if isinstance(out, Fraction):
                return out
        except (KeyError, ZeroDivisionError, TypeError):
            pass
    if not expr.free_symbols:
        return expr
    subs = {sympy.Symbol(n): _to_sympy(v) for n, v in values.items()}
    return expr.xreplace(subs)


def _is_int(x) -> bool:
    return x.denominator == 1 if isinstance(x, Fraction) else bool(x.is_integer)


def _is_rational(x) -> bool:
    return isinstance(x, Fraction) or bool(x.is_Rational)


def _same(a, b) -> bool:
    if isinstance(a, Fraction) and isinstance(b, Fraction):
        return a == b
    a, b = _to_sympy(a), _to_sympy(b)
    if a == b:
        return True
    if a.is_Rational and b.is_Rational:
        return False
    return bool((a - b).is_zero)


def _draw_values(ex: Exercise, rng: random.Random) -> dict[str, Any]:
    """One draw of every parameter (values as Fraction where rational, else SymPy)."""
    values: dict[str, Any] = {}
    for p in ex.params:
        if p.kind == "value":
            v = _evaluate(p.value, values)
        elif p.kind == "choice":
            cands = [_evaluate(c, values) for c in p.choices]
            if p.exclude:
                excl = [_evaluate(x, values) for x in p.exclude]
                cands = [c for c in cands if not any(_same(c, x) for x in excl)]
            if not cands:
                raise _Rejected(f"parameter {p.name}: every choice is excluded")
            v = cands[rng.randrange(len(cands))]
        else:
            lo, hi, step = (_evaluate(e, values) for e in (p.lo, p.hi, p.step))
            if p.kind == "int" and not (_is_int(lo) and _is_int(hi) and _is_int(step)):
                raise _Rejected(f"parameter {p.name}: bounds or step not integers")
            if p.kind == "rational" and not (_is_rational(lo) and _is_rational(hi) and _is_rational(step)):
                raise _Rejected(f"parameter {p.name}: bounds or step not rational")
            lo, hi, step = (_to_fraction(x) for x in (lo, hi, step))
            if not step > 0:
                raise _Rejected(f"parameter {p.name}: step not positive")
            n = int((hi - lo) // step) + 1 if hi >= lo else 0
            excluded = set()
            for x in p.exclude:
                xv = _evaluate(x, values)
                if not _is_rational(xv):
                    continue
                k = (_to_fraction(xv) - lo) / step
                if k.denominator == 1 and 0 <= k < n:
                    excluded.add(int(k))
            m = n - len(excluded)
            if m <= 0:
                raise _Rejected(f"parameter {p.name}: empty range")
            k = rng.randrange(m)
            for e in sorted(excluded):
                if e <= k:
                    k += 1
                else:
                    break
            v = lo + k * step
        values[p.name] = v
    return values


def _to_fraction(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    return Fraction(int(x.p), int(x.q))


def sample_params(ex: Exercise, rng: random.Random) -> dict[str, Any]:
    """One draw of every parameter, in the bank's order, as exact SymPy values.
    Raises _Rejected for an empty range."""
    return {n: _to_sympy(v) for n, v in _draw_values(ex, rng).items()}


_FAST_REL: dict[Any, Any] = {}


def _decide(rel, values: dict):
    f = _FAST_REL.get(rel, _NOT_FAST)
    if f is _NOT_FAST:
        f = _fast(rel.lhs - rel.rhs)
        if len(_FAST_REL) < 10000:
            _FAST_REL[rel] = f
    if f is not None:
        try:
            d = f(values)
        except (KeyError, ZeroDivisionError, TypeError):
            d = None
        if isinstance(d, Fraction):
            return {"<": d < 0, "<=": d <= 0, ">": d > 0, ">=": d >= 0, "=": d == 0, "!=": d != 0}[rel.op]
    subs = {sympy.Symbol(n): _to_sympy(v) for n, v in values.items()}
    return decide_relation(rel, subs)


def failed_constraint(ex: Exercise, values: dict) -> str | None:
    """The text of the first constraint the values violate, or None."""
    for c in ex.constraints:
        truth = _decide(c.relation, values)
        if truth is None:
            raise UserError(
                f"{ex.path}: constraint '{c.text}' cannot be decided for {_params_text(values)}", c.where
            )
        if not truth:
            return c.text
    return None


# ----------------------------------------------------------------------------- generic filters


def _numbers(answer: dict) -> list:
    """The exact numbers in an answer spec's `expected` (for the generic filters)."""
    from grader import parse

    typ = answer.get("type")
    expected = answer.get("expected")
    names = None  # only the numbers matter here: any identifier may appear

    def one(text, imaginary=False):
        if isinstance(text, (int, float)) and not isinstance(text, bool):
            return sympy.nsimplify(text) if isinstance(text, float) else sympy.Integer(text)
        return parse.parse_expr(str(text), names=names, imaginary=imaginary)

    if typ in ("number", "integer"):
        return [one(expected)]
    if typ == "complex":
        z = one(expected, imaginary=True)
        return [sympy.re(z), sympy.im(z)]
    if typ == "list":
        if isinstance(expected, list):
            return [one(x) for x in expected]
        return list(parse.parse_list(str(expected), names=names))
    if typ == "assignments" and isinstance(expected, dict):
        return [one(v) for _, v in sorted(expected.items())]
    if typ == "table" and isinstance(expected, list):
        return [one(x) for row in expected for x in row]
    if typ == "set":
        rs = parse.parse_set(str(expected), variable=answer.get("variable", "K"), names=names)
        spans = getattr(rs, "spans", rs)
        out = []
        for span in spans:
            for end in (span.lo, span.hi):
                if end.is_finite:
                    out.append(end)
        return out
    return []


def _symbolic_numbers(answer: dict) -> list:
    """The rational numbers appearing in a symbolic answer (coefficients of a tf, ...)."""
    from grader import parse

    if answer.get("type") not in ("expression", "tf", "polynomial"):
        return []
    expr = parse.parse_expr(str(answer.get("expected")), names=None)
    return sorted(expr.atoms(sympy.Rational), key=canonical)


def failed_filter(ex: Exercise, variant) -> tuple[str, str] | None:
    """(filter name, detail) of the first generic filter the variant's answers fail, or None."""
    f = ex.generic_filters
    if not f:
        return None
    by_id = {q.id: q for q in variant.questions}
    cache: dict[str, list] = {}

    def nums(q):
        if q.id not in cache:
            cache[q.id] = _numbers(q.answer)
        return cache[q.id]

    for name in ("positive", "integer"):
        for qid in f.get(name, []):
            q = by_id.get(qid)
            if q is None:
                continue
            values = nums(q)
            if not values:
                raise UserError(
                    f"{ex.path}.filters.{name}: question '{qid}' has a {q.answer.get('type')} answer; "
                    "expected a numeric question", ex.spec.locations.get(f"filters.{name}", ex.where))
            for v in values:
                ok = v.is_positive if name == "positive" else v.is_integer
                if not ok:
                    return name, f"{qid} = {canonical(v)}"
    if "max_denominator" in f or "max_abs" in f:
        qmax = f.get("max_denominator")
        amax = f.get("max_abs")
        for q in variant.questions:
            values = nums(q)
            for v in values:
                if amax is not None and v.is_finite and bool(sympy.Abs(v) > amax):
                    return "max_abs", f"{q.id} = {canonical(v)}"
                if qmax is not None:
                    for r in (v.atoms(sympy.Rational) if not v.is_Rational else {v}):
                        if r.q > qmax:
                            return "max_denominator", f"{q.id} = {canonical(v)}"
            if qmax is not None:
                for r in _symbolic_numbers(q.answer):
                    if r.q > qmax:
                        return "max_denominator", f"{q.id} has {canonical(r)}"
    return None


# ----------------------------------------------------------------------------- context helpers

_EXPR_CACHE: dict[tuple, Any] = {}


def _per_language(value, lang: str, languages):
    if isinstance(value, dict) and value and lang in value and all(isinstance(k, str) for k in value):
        if set(languages) <= set(value) and set(value) <= {"pt", "en"}:
            return value[lang]
    return value


class ContextHelpers:
    """The helpers behind BuildContext.expr and BuildContext.render, for one exercise."""

    def __init__(self, exercise: Exercise):
        self.exercise = exercise
        self._latex: tuple[tuple, dict] | None = None

    def _where(self, rel: str) -> str:
        spec = self.exercise.spec
        return spec.locations.get(rel) or self.exercise.where

    def expr(self, ctx, key: str, variables=("s",)) -> sympy.Expr:
        """Parse ``setup[key]`` with grader.parse (names: parameters and `variables`), then
        substitute the drawn parameter values (exact)."""
        from grader import parse

        setup = ctx.exercise.setup
        value = setup
        for part in key.split("."):
            if not isinstance(value, dict) or part not in value:
                raise UserError(f"{self.exercise.path}.setup: missing key '{key}'", self.exercise.where)
            value = value[part]
        names = tuple(sorted(set(ctx.params) | set(variables)))
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise UserError(f"{self.exercise.path}.setup.{key}: expected an expression", self._where(f"setup.{key}"))
        cache_key = (value, names) if isinstance(value, str) else (repr(value), ())
        parsed = _EXPR_CACHE.get(cache_key)
        if parsed is None:
            if isinstance(value, str):
                try:
                    parsed = parse.parse_expr(value, names=names, imaginary=False)
                except parse.ParseError as exc:
                    where = self._where(f"setup.{key}")
                    raise BankError(f"{self.exercise.path}.setup.{key}: {parse_error_text(exc)}", where) from None
            else:
                from exgen.bank import exact_number

                parsed = exact_number(value)
            if len(_EXPR_CACHE) < 20000:
                _EXPR_CACHE[cache_key] = parsed
        subs = {sympy.Symbol(n): v for n, v in ctx.params.items() if n not in variables}
        return parsed.xreplace(subs) if subs else parsed

    def latex_params(self, ctx) -> dict[str, str]:
        """Parameter name -> LaTeX of its value (computed once per draw)."""
        ident = tuple((n, canonical(v)) for n, v in ctx.params.items())
        if self._latex is None or self._latex[0] != ident:
            self._latex = (ident, {n: sympy.latex(v) for n, v in ctx.params.items()})
        return dict(self._latex[1])

    def _template_location(self, ctx, templates, lang) -> str | None:
        spec = ctx.exercise
        if templates is spec.statement or templates == spec.statement:
            return f"statement.{lang}"
        for qid, q in spec.questions.items():
            if q.get("prompt") is not None and templates == q.get("prompt"):
                return f"questions.{qid}.prompt.{lang}"
        return None

    def render(self, ctx, templates, values: dict) -> dict[str, str]:
        """Render one template per language: Jinja2, StrictUndefined, no autoescape.

        Templates see the kind's values (a value given as {pt: ..., en: ...} is picked per
        language), ``params`` (parameter name -> LaTeX of its value) and ``lang``."""
        import jinja2

        latex = self.latex_params(ctx)
        out = {}
        for lang in ctx.languages:
            if lang not in templates:
                raise KeyError(f"template has no '{lang}' text")
            env = {"params": latex, "lang": lang}
            env.update({k: _per_language(v, lang, ctx.languages) for k, v in values.items()})
            try:
                out[lang] = compile_template(templates[lang]).render(env)
            except jinja2.UndefinedError as exc:
                rel = self._template_location(ctx, templates, lang)
                if rel is None:
                    raise
                raise UserError(
                    f"{self.exercise.path}.{rel}: {exc.message} (kind {ctx.exercise.kind} gives: {', '.join(sorted(values)) or 'nothing'})",
                    self._where(rel),
                ) from None
        return out


# ----------------------------------------------------------------------------- drawing


class Unsatisfiable(BankError):
    """No draw of an exercise was accepted within the bound on tries."""

    def __init__(self, message: str, where: str | None = None, reasons: dict | None = None, tries: int = 0):
        super().__init__(message, where)
        self.reasons = dict(reasons or {})
        self.tries = tries

    def __reduce__(self):
        return (self.__class__, (self.message, self.where, self.reasons, self.tries))


class GenerationError(UserError):
    """An oracle disagreed with the exact solution while generating (never a silent key)."""

    def __reduce__(self):
        return (self.__class__, (self.message, self.where))


@dataclass
class DrawStats:
    """What happened over many tries (for `exgen validate`)."""

    tries: int = 0
    accepted: int = 0
    reasons: Counter = field(default_factory=Counter)
    oracle_failures: int = 0
    oracle_examples: list = field(default_factory=list)
    errors: Counter = field(default_factory=Counter)
    unsatisfied: int = 0

    def merge(self, other: "DrawStats") -> None:
        self.tries += other.tries
        self.accepted += other.accepted
        self.reasons.update(other.reasons)
        self.oracle_failures += other.oracle_failures
        for ex in other.oracle_examples:
            if len(self.oracle_examples) < 3:
                self.oracle_examples.append(ex)
        self.errors.update(other.errors)
        self.unsatisfied += other.unsatisfied


@dataclass(frozen=True)
class Draw:
    variant: Any  # exgen.variant.Variant, with key, seed and params filled in
    key: str
    seed: str  # hex digest of the attempt's seed
    attempt: int
    tries: int


def _params_text(values: dict) -> str:
    return ", ".join(f"{k} = {canonical(v)}" for k, v in values.items())


def unsatisfiable_error(ex: Exercise, reasons: Counter, tries: int) -> Unsatisfiable:
    if reasons:
        top, count = sorted(reasons.items(), key=lambda kv: (-kv[1], kv[0]))[0]
        detail = f"; most were rejected by {top} ({count} of {tries})"
    else:
        detail = ""
    return Unsatisfiable(
        f"{ex.path}: no acceptable draw of exercise '{ex.id}' in {tries} tries{detail}",
        ex.where,
        reasons=dict(reasons),
        tries=tries,
    )


def draw_variant(
    ex: Exercise,
    *,
    course_seed: str,
    set_id: str,
    student_id: str,
    attempt: int = 0,
    avoid: frozenset | set = frozenset(),
    max_tries: int = MAX_TRIES,
    stats: DrawStats | None = None,
    tolerate: bool = False,
    control_oracles: bool = True,
) -> Draw:
    """Draw one accepted variant of `ex` for a student.

    ``avoid``: variant keys to skip without building (already given to other students).
    ``tolerate``: count oracle disagreements and kind errors in `stats` and keep trying
    (validation) instead of raising (generation).
    ``control_oracles``: False skips the python-control checks (a notebook kernel; see
    BuildContext.control_oracles): the same draw is accepted either way.
    """
    from exgen.kinds import BuildContext, OracleDisagreement, Reject, get_kind
    from exgen.variant import Variant

    kind = get_kind(ex.kind)
    digest = derive_seed(course_seed, set_id, ex.id, student_id, attempt)
    seed_hex = digest.hex()
    rng = make_rng(digest)
    helpers = ContextHelpers(ex)
    reasons: Counter = Counter()
    local = DrawStats()
    try:
        for t in range(1, max_tries + 1):
            local.tries += 1
            try:
                raw = _draw_values(ex, rng)
            except _Rejected as r:
                reasons[r.reason] += 1
                continue
            key = variant_key(ex.id, raw)
            if key in avoid:
                reasons["a variant already given to another student"] += 1
                continue
            bad = failed_constraint(ex, raw)
            if bad is not None:
                reasons[f"constraint '{bad}'"] += 1
                continue
            values = {n: _to_sympy(v) for n, v in raw.items()}
            ctx = BuildContext(exercise=ex.spec, params=dict(values), languages=ex.spec.languages, helpers=helpers,
                               control_oracles=control_oracles)
            try:
                variant = kind.build(ctx)
            except Reject as r:
                reasons[f"filter {r.filter_name}"] += 1
                continue
            except OracleDisagreement as exc:
                if tolerate:
                    local.oracle_failures += 1
                    if len(local.oracle_examples) < 3:
                        local.oracle_examples.append(f"{_params_text(values)}: {exc}")
                    reasons["oracle disagreement"] += 1
                    continue
                raise GenerationError(
                    f"{ex.path}: the oracle disagrees with the exact solution of exercise '{ex.id}' "
                    f"(kind {ex.kind}) for {_params_text(values)}: {str(exc).splitlines()[0] if str(exc) else 'no detail'}; "
                    "this is a bug, never a key (`exgen validate` shows how often)",
                    ex.where,
                ) from None
            except UserError:
                raise
            except Exception as exc:
                if tolerate:
                    msg = str(exc).splitlines()[0] if str(exc) else ""
                    local.errors[f"{type(exc).__name__}: {msg}"[:160]] += 1
                    reasons["error in the kind"] += 1
                    continue
                exc.add_note(f"while building exercise '{ex.id}' ({ex.where}) with {_params_text(values)}")
                raise
            if not isinstance(variant, Variant):
                raise TypeError(f"kind {ex.kind}: build() returned {type(variant).__name__}, expected a Variant")
            bad_filter = failed_filter(ex, variant)
            if bad_filter is not None:
                reasons[f"filter {bad_filter[0]}"] += 1
                continue
            variant = replace(
                variant,
                exercise=ex.id,
                kind=ex.kind,
                key=key,
                seed=seed_hex,
                params={k: value_text(v) for k, v in values.items()},
            )
            local.accepted += 1
            return Draw(variant=variant, key=key, seed=seed_hex, attempt=attempt, tries=t)
        local.unsatisfied += 1
        raise unsatisfiable_error(ex, reasons, max_tries)
    finally:
        local.reasons.update(reasons)
        if stats is not None:
            stats.merge(local)


@dataclass
class Distinctness:
    """How well one exercise's variants were kept apart across students."""

    exercise: str
    students: int
    distinct: int
    redrawn: int = 0
    exhausted: bool = False  # a redraw found no new variant: duplicates were accepted
    max_variants: int | None = None

    @property
    def duplicates(self) -> int:
        return self.students - self.distinct

    def message(self) -> str | None:
        if not self.duplicates:
            return None
        bound = f" (it has at most {self.max_variants})" if self.max_variants is not None else ""
        return (
            f"exercise '{self.exercise}': only {self.distinct} distinct variants for {self.students} students"
            f"{bound}; {self.duplicates} students share a variant with another"
        )


def assign_distinct(
    ex: Exercise,
    student_ids: Iterable[str],
    first: dict[str, Any],
    redraw: Callable[[str, frozenset], Draw],
) -> tuple[dict[str, Draw], Distinctness]:
    """Keep variants distinct across students (see the module docstring).

    ``first``: each student's attempt-0 draw (a Draw, or just its key);
    ``redraw(student_id, avoid)``: the attempt-1 draw skipping the keys in `avoid` (raises
    Unsatisfiable when none is found). Returns the draws that replace a first draw, and the
    report.
    """
    used: dict[str, str] = {}
    replaced: dict[str, Draw] = {}
    ids = sorted(student_ids)
    report = Distinctness(exercise=ex.id, students=len(ids), distinct=0, max_variants=ex.max_variants)
    for sid in ids:
        key = getattr(first[sid], "key", first[sid])
        if key in used and not report.exhausted:
            if ex.max_variants is not None and len(used) >= ex.max_variants:
                report.exhausted = True
            else:
                try:
                    d = redraw(sid, frozenset(used))
                except Unsatisfiable:
                    report.exhausted = True
                else:
                    replaced[sid] = d
                    report.redrawn += 1
                    key = d.key
        used.setdefault(key, sid)
    report.distinct = len(used)
    return replaced, report


__all__ = [
    "MAX_TRIES",
    "derive_seed",
    "make_rng",
    "seed_fingerprint",
    "variant_key",
    "sample_params",
    "failed_constraint",
    "failed_filter",
    "ContextHelpers",
    "Draw",
    "DrawStats",
    "Distinctness",
    "Unsatisfiable",
    "GenerationError",
    "draw_variant",
    "assign_distinct",
]
