"""Rejection sampling: the tries of one student's draw, building them, and the draw accepted.

Each try draws every parameter in the order the bank declares them (a parameter may use the
ones above it), checks the constraints, then asks the kind to build the variant (the kind
raises ``Reject`` for its own filters) and checks the generic filters on the answers. At most
``MAX_TRIES`` tries; when none is accepted the error names the constraint or filter that
rejected the most draws."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, replace
from typing import Any

from exgen.bank import BankError, Exercise
from exgen.model.errors import UserError
from exgen.sampling.context import ContextHelpers
from exgen.sampling.filters import failed_filter
from exgen.sampling.params import Rejected, draw_values, failed_constraint, params_text, to_sympy
from exgen.sampling.seeds import canonical, derive_seed, make_rng, value_text, variant_key

MAX_TRIES = 2000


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
                raw = draw_values(self.ex, self._rng)
            except Rejected as r:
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
    values = {n: to_sympy(v) for n, v in raw.items()}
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

    values = {n: to_sympy(v) for n, v in raw.items()}
    if isinstance(error, OracleDisagreement):
        raise GenerationError(
            f"{ex.path}: the oracle disagrees with the exact solution of exercise '{ex.id}' "
            f"(kind {ex.kind}) for {params_text(values)}: {str(error).splitlines()[0] if str(error) else 'no detail'}; "
            "this is a bug, never a key (`exgen validate` shows how often)",
            ex.where,
        ) from None
    error.add_note(f"while building exercise '{ex.id}' ({ex.where}) with {params_text(values)}")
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
        params={k: value_text(to_sympy(v)) for k, v in item.raw.items()},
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
                        values = {n: to_sympy(v) for n, v in item.raw.items()}
                        local.oracle_examples.append(f"{params_text(values)}: {exc}")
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
