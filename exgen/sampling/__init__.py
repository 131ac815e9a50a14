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
from exgen.model.errors import UserError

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
    variant: Any  # exgen.model.variant.Variant, with key, seed and params filled in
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


class Try:
    """One try of a draw: the parameters it drew, or why the draw itself failed.

    What a try draws depends only on the seed of (student, attempt) and the tries before it,
    never on what was built or given to other students: a sequence of tries can be drawn once
    and walked again (`DistinctDraws`)."""

    __slots__ = ("number", "raw", "reason", "key", "ident", "_constraint")
    _UNCHECKED = object()

    def __init__(self, number: int, raw: dict | None, reason: str | None = None):
        self.number = number  # 1-based
        self.raw = raw  # drawn values (Fraction or SymPy); None when the draw was rejected
        self.reason = reason
        self.key = None  # variant_key of the values (set by Tries)
        # the exact values as text: two tries with the same ident build the same variant
        self.ident = None if raw is None else "".join(f"\x1f{n}={canonical(raw[n])}" for n in sorted(raw))
        self._constraint = Try._UNCHECKED

    def skip_reason(self, ex: Exercise, avoid) -> str | None:
        """Why this try gives no variant before anything is built, or None (in the order the
        sampler checks: the draw, a key already given, the constraints)."""
        if self.raw is None:
            return self.reason
        if self.key in avoid:
            return "a variant already given to another student"
        if self._constraint is Try._UNCHECKED:
            self._constraint = failed_constraint(ex, self.raw)
        return None if self._constraint is None else f"constraint '{self._constraint}'"


class Tries:
    """The tries of one (exercise, student, attempt), drawn lazily and remembered."""

    def __init__(self, ex: Exercise, digest: bytes, max_tries: int = MAX_TRIES):
        self.ex = ex
        self.digest = digest
        self.max_tries = max_tries
        self._rng = make_rng(digest)
        self._items: list[Try] = []

    def __getitem__(self, index: int) -> Try:
        while len(self._items) <= index:
            number = len(self._items) + 1
            try:
                raw = _draw_values(self.ex, self._rng)
            except _Rejected as r:
                item = Try(number, None, r.reason)
            else:
                item = Try(number, raw)
                item.key = variant_key(self.ex.id, raw)
            self._items.append(item)
        return self._items[index]

    def __len__(self) -> int:
        return self.max_tries

    def __iter__(self):
        for index in range(self.max_tries):
            yield self[index]


@dataclass(frozen=True)
class Built:
    """What building one try gave: a variant that passed the kind's and the bank's filters, or
    the filter that rejected it, or the error (an oracle disagreement, a bug) it raised. A
    pure function of the exercise and the parameters (`DistinctDraws` builds each once)."""

    variant: Any = None  # exgen.model.variant.Variant without the per-student fields
    reason: str | None = None  # "filter <name>"
    error: BaseException | None = None


def build_try(ex: Exercise, raw: dict, helpers: "ContextHelpers | None" = None,
              control_oracles: bool = True) -> Built:
    """Build the variant of drawn values `raw` and apply the generic filters. A bank error
    (UserError) is raised; every other failure is returned in `Built.error`."""
    from exgen.kinds import BuildContext, OracleDisagreement, Reject
    from exgen.kinds.registry import get_kind
    from exgen.model.variant import Variant

    kind = get_kind(ex.kind)
    values = {n: _to_sympy(v) for n, v in raw.items()}
    ctx = BuildContext(exercise=ex.spec, params=dict(values), languages=ex.spec.languages,
                       helpers=helpers or ContextHelpers(ex), control_oracles=control_oracles)
    try:
        variant = kind.build(ctx)
    except Reject as r:
        return Built(reason=f"filter {r.filter_name}")
    except OracleDisagreement as exc:
        return Built(error=exc)
    except UserError:
        raise
    except Exception as exc:
        return Built(error=exc)
    if not isinstance(variant, Variant):
        raise TypeError(f"kind {ex.kind}: build() returned {type(variant).__name__}, expected a Variant")
    bad_filter = failed_filter(ex, variant)
    if bad_filter is not None:
        return Built(reason=f"filter {bad_filter[0]}")
    return Built(variant=variant)


def raise_build_error(ex: Exercise, raw: dict, error: BaseException):
    """Raise the error a build returned as the sampler reports it: an oracle disagreement is
    a GenerationError (one line), anything else a bug, with the exercise and values noted."""
    from exgen.kinds import OracleDisagreement

    values = {n: _to_sympy(v) for n, v in raw.items()}
    if isinstance(error, OracleDisagreement):
        raise GenerationError(
            f"{ex.path}: the oracle disagrees with the exact solution of exercise '{ex.id}' "
            f"(kind {ex.kind}) for {_params_text(values)}: {str(error).splitlines()[0] if str(error) else 'no detail'}; "
            "this is a bug, never a key (`exgen validate` shows how often)",
            ex.where,
        ) from None
    error.add_note(f"while building exercise '{ex.id}' ({ex.where}) with {_params_text(values)}")
    raise error


def accepted_draw(ex: Exercise, built: Built, item: Try, digest: bytes, attempt: int, own: bool = True) -> Draw:
    """The student's Draw of an accepted try: the built variant with its key, seed and
    parameters. ``own``: answer specs of its own (plain dicts a caller might edit); False
    when the built variant is not handed to anyone else."""
    import copy

    questions = copy.deepcopy(built.variant.questions) if own else built.variant.questions
    variant = replace(
        built.variant,
        exercise=ex.id,
        kind=ex.kind,
        key=item.key,
        seed=digest.hex(),
        params={k: value_text(_to_sympy(v)) for k, v in item.raw.items()},
        questions=questions,
    )
    return Draw(variant=variant, key=item.key, seed=digest.hex(), attempt=attempt, tries=item.number)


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
    from exgen.kinds import OracleDisagreement

    digest = derive_seed(course_seed, set_id, ex.id, student_id, attempt)
    helpers = ContextHelpers(ex)
    reasons: Counter = Counter()
    local = DrawStats()
    try:
        for item in Tries(ex, digest, max_tries):
            local.tries += 1
            why = item.skip_reason(ex, avoid)
            if why is not None:
                reasons[why] += 1
                continue
            built = build_try(ex, item.raw, helpers, control_oracles)
            if built.error is not None:
                if not tolerate:
                    raise_build_error(ex, item.raw, built.error)
                exc = built.error
                if isinstance(exc, OracleDisagreement):
                    local.oracle_failures += 1
                    if len(local.oracle_examples) < 3:
                        values = {n: _to_sympy(v) for n, v in item.raw.items()}
                        local.oracle_examples.append(f"{_params_text(values)}: {exc}")
                    reasons["oracle disagreement"] += 1
                else:
                    msg = str(exc).splitlines()[0] if str(exc) else ""
                    local.errors[f"{type(exc).__name__}: {msg}"[:160]] += 1
                    reasons["error in the kind"] += 1
                continue
            if built.reason is not None:
                reasons[built.reason] += 1
                continue
            local.accepted += 1
            return accepted_draw(ex, built, item, digest, attempt)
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


class _Replay(Exception):
    """A replay of the distinct pass that cannot conclude before the missing builds are known."""


class DistinctDraws:
    """Every student's draw of one exercise, kept distinct: the same draws as `draw_variant`
    (attempt 0) for each student followed by `assign_distinct` with attempt-1 redraws, but
    computed in rounds so that the builds of a round can run in parallel and each distinct
    set of parameters is built once (`exgen.commands.generate.draw_all`).

    The tries depend only on the seeds (`Tries`), and a build only on the parameters
    (`Built`), so the sequential procedure can be replayed cheaply over the tries with the
    builds known so far. `needs()` replays it and returns the builds it is missing; the caller
    builds them (`build_try`), hands them to `record()` and asks again, until nothing is
    missing. For the first draws a missing build stops that student's walk. For the distinct
    pass (sequential: each redraw avoids the keys given before) a missing build, and a first
    draw still waiting for its build, is assumed accepted so that the whole pass is replayed
    at once and its builds join the same round; a rejection found later is replayed in the
    next round. When nothing is missing the replay was done with real builds only, so
    the result, the report and any error are exactly those of the sequential procedure.
    """

    def __init__(self, ex: Exercise, *, course_seed: str, set_id: str, student_ids: Iterable[str],
                 max_tries: int = MAX_TRIES):
        self.ex = ex
        self.ids = sorted(student_ids)
        self._seed = (course_seed, set_id)
        self.max_tries = max_tries
        self.results: dict[str, Built] = {}  # Try.ident -> what building it gave
        self._fresh: set[str] = set()  # idents whose variant nobody has been given yet
        self._tries: dict[tuple[str, int], Tries] = {}
        self._walked: dict[str, int] = {}  # student -> index of the first try not yet ruled out
        self._reasons: dict[str, Counter] = {}
        self.first: dict[str, Draw] = {}
        self.draws: dict[str, Draw] | None = None  # every student's final draw, once done
        self.report: Distinctness | None = None

    def tries(self, sid: str, attempt: int) -> Tries:
        if (sid, attempt) not in self._tries:
            digest = derive_seed(self._seed[0], self._seed[1], self.ex.id, sid, attempt)
            self._tries[(sid, attempt)] = Tries(self.ex, digest, self.max_tries)
        return self._tries[(sid, attempt)]

    def record(self, ident: str, built: Built, fresh: bool = False) -> None:
        """``fresh``: the built variant is this object's alone (unpickled from a worker), so
        the first student to get it needs no copy of its answer specs."""
        self.results[ident] = built
        if fresh:
            self._fresh.add(ident)

    def _accept(self, built: Built, item: Try, digest: bytes, attempt: int) -> Draw:
        own = item.ident not in self._fresh
        self._fresh.discard(item.ident)
        return accepted_draw(self.ex, built, item, digest, attempt, own=own)

    @property
    def done(self) -> bool:
        return self.draws is not None

    def needs(self) -> dict[str, dict]:
        """The builds the procedure is missing ({ident: raw values}); empty once `done`. Raises
        the error the sequential procedure would raise, once it is certain to."""
        if self.draws is not None:
            return {}
        missing, waiting = self._first_draws()
        if len(self.first) + len(waiting) < len(self.ids):
            return missing  # a student's draw waits on an error or exhaustion being confirmed
        # the distinct pass too, with a waiting student's try taken as accepted (speculative
        # while any first draw waits): its builds join this round's
        keys = {sid: self.first[sid].key if sid in self.first else waiting[sid].key for sid in self.ids}
        more = self._distinct_pass(keys, final=not missing)
        return {**missing, **{ident: raw for ident, raw in more.items() if ident not in missing}}

    def _first_draws(self) -> tuple[dict[str, dict], dict[str, Try]]:
        """The builds the first draws are missing, and each waiting student's try."""
        missing: dict[str, dict] = {}
        waiting: dict[str, Try] = {}
        for sid in self.ids:
            if sid in self.first:
                continue
            tries = self.tries(sid, 0)
            reasons = self._reasons.setdefault(sid, Counter())
            index, state = self._walked.get(sid, 0), "unsatisfiable"
            while index < len(tries):
                item = tries[index]
                why = item.skip_reason(self.ex, frozenset())
                if why is None:
                    built = self.results.get(item.ident)
                    if built is None:
                        missing.setdefault(item.ident, item.raw)
                        waiting[sid] = item
                        state = "waiting"
                        break
                    if built.error is not None:
                        state = "error"
                        break
                    if built.variant is not None:
                        self.first[sid] = self._accept(built, item, tries.digest, 0)
                        state = "accepted"
                        break
                    why = built.reason
                reasons[why] += 1
                index += 1
            self._walked[sid] = index
            if state in ("error", "unsatisfiable"):
                if missing:  # raised only once every student before this one has its draw
                    break
                if state == "error":
                    raise_build_error(self.ex, tries[index].raw, self.results[tries[index].ident].error)
                raise unsatisfiable_error(self.ex, reasons, self.max_tries)
        return missing, waiting

    def _redraw(self, sid: str, avoid: frozenset, missing: dict) -> tuple[str, Try | None]:
        """("accepted", try) for the attempt-1 try the student would get (a missing build is
        taken as accepted and added to `missing`), ("error", try) when that try's build
        raised, ("unsatisfiable", None) when no try is left."""
        for item in self.tries(sid, 1):
            if item.skip_reason(self.ex, avoid) is not None:
                continue
            built = self.results.get(item.ident)
            if built is None:
                missing.setdefault(item.ident, item.raw)
                return "accepted", item
            if built.error is not None:
                return "error", item
            if built.variant is not None:
                return "accepted", item
        return "unsatisfiable", None

    def _distinct_pass(self, first: dict[str, str], final: bool) -> dict[str, dict]:
        """The builds the distinct pass over the students' first keys is missing. `final`:
        the first draws are known (else nothing is concluded: no draws, no error). The pass is
        `assign_distinct` itself, with redraws replayed over the tries."""
        ex = self.ex
        missing: dict[str, dict] = {}

        def redraw(sid: str, avoid: frozenset) -> Try:
            state, item = self._redraw(sid, avoid, missing)
            if state == "error":
                if missing or not final:  # the replay may go elsewhere once they are known
                    raise _Replay
                raise_build_error(ex, item.raw, self.results[item.ident].error)
            if state == "unsatisfiable":
                raise Unsatisfiable(f"{ex.path}: no new variant of exercise '{ex.id}' for {sid}", ex.where)
            return item

        try:
            chosen, report = assign_distinct(ex, self.ids, first, redraw)
        except _Replay:
            return missing
        if missing or not final:
            return missing
        draws = dict(self.first)
        for sid, item in chosen.items():
            draws[sid] = self._accept(self.results[item.ident], item, self.tries(sid, 1).digest, 1)
        self.draws, self.report = draws, report
        return {}


__all__ = [
    "Built",
    "DistinctDraws",
    "Tries",
    "build_try",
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
