"""Distinct variants: students of one exercise get different variants while the bank has enough.

For one exercise, students are processed in sorted id order. Each student first gets the draw
of attempt 0. When that variant's key was already given to an earlier student, the student
draws again with attempt 1, skipping every key already given. When no new variant turns up
within ``MAX_TRIES`` tries the bank has too few distinct variants for this many students:
from then on duplicates are accepted (the first draw is kept) and it is reported.
Consequence for a new student: everyone whose attempt-0 variant is unique keeps it; only a
later (in id order) student whose first draw collides with the newcomer's variant can change."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any, Callable, Iterable

from exgen.bank import Exercise
from exgen.sampling.draws import (
    MAX_TRIES,
    Built,
    Draw,
    Tries,
    Try,
    Unsatisfiable,
    accepted_draw,
    raise_build_error,
    unsatisfiable_error,
)
from exgen.sampling.seeds import derive_seed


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
