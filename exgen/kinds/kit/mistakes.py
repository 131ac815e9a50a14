"""Known wrong answers, kept only when a grader can tell them apart, and answer specs it can read.

Two ways of keeping mistakes: ``distinct_mistakes`` compares candidate values numerically (with
3x the answer's tolerance: pd, actions, disturbance), ``finalize_mistakes`` asks the grader's own
decision (grader.answers.classify: routh, ess). ``readable`` drops a mistake the grader cannot
read and rejects a draw whose expected value it cannot read.
"""

from __future__ import annotations

import re
from typing import Callable

import sympy
from sympy import I, Rational, Symbol, oo

from exgen.kinds.context import Reject
from exgen.kinds.kit.notation import fmt
from exgen.kinds.kit.numeric import close, cnum, fnum

S = Symbol("s")


def mistake(mid: str, expected, feedback: dict, score: float = 0.0) -> dict:
    """A known wrong answer of an answer spec: graded with note ``mistake:<mid>``."""
    return {"expected": expected, "note": f"mistake:{mid}", "score": float(score), "feedback": feedback}


# ---------------------------------------------------------------------- numeric comparisons


def _bad(value) -> bool:
    try:
        v = sympy.sympify(value)
    except (sympy.SympifyError, TypeError):
        return True
    if isinstance(v, dict):
        return False
    return bool(v.has(sympy.zoo, sympy.nan))


def same_number(rtol: float, atol: float = 1e-9) -> Callable:
    """Two exact numbers a grader with this tolerance could confuse (3x the tolerance)."""

    def same(a, b) -> bool:
        a, b = sympy.sympify(a), sympy.sympify(b)
        if a in (oo, -oo) or b in (oo, -oo):
            return a == b
        try:
            return close(cnum(a), cnum(b), 3 * rtol, 3 * atol)
        except ValueError:
            return True  # undefined: drop it

    return same


_PROBE = (Rational(37, 100) + Rational(11, 10) * I, Rational(-13, 10) + Rational(7, 10) * I,
          Rational(21, 10) - Rational(3, 5) * I)
_PROBE_REAL = (Rational(7, 10), Rational(13, 10), Rational(23, 10), Rational(17, 20))


def same_expr(rtol: float = 1e-3) -> Callable:
    """Two expressions a grader could confuse: close at a few probe points (then, for rational
    functions, equal exactly; other expressions count as the same when close everywhere)."""

    def same(a, b) -> bool:
        a, b = sympy.sympify(a), sympy.sympify(b)
        syms = sorted(a.free_symbols | b.free_symbols, key=lambda x: x.name)
        for k in range(3):
            env = {}
            for i, x in enumerate(syms):
                env[x] = complex(fnum(_PROBE[(k + i) % 3])) if x == S else \
                    float(_PROBE_REAL[(k + i) % 4]) + i / 7
            try:
                za, zb = cnum(a, env), cnum(b, env)
            except ValueError:
                continue
            if not close(za, zb, 3 * rtol):
                return False
        return True

    return same


def same_assign(rtol: float) -> Callable:
    """Two assignments {name: value} a grader could confuse, name by name."""
    num, ex = same_number(rtol), same_expr(rtol)

    def same(a: dict, b: dict) -> bool:
        if set(a) != set(b):
            return False
        for k in a:
            va, vb = sympy.sympify(a[k]), sympy.sympify(b[k])
            f = ex if (va.free_symbols or vb.free_symbols) else num
            if not f(va, vb):
                return False
        return True

    return same


def same_list(rtol: float) -> Callable:
    """Two lists of numbers a grader could confuse, in any order."""
    def same(a, b) -> bool:
        if len(a) != len(b):
            return False
        rest = [cnum(x) for x in b]
        for x in a:
            zx = cnum(x)
            for i, y in enumerate(rest):
                if close(zx, y, 3 * rtol, 1e-9):
                    del rest[i]
                    break
            else:
                return False
        return True

    return same


def same_plain(a, b) -> bool:
    return a == b


def distinct_mistakes(expected, candidates, same: Callable) -> list:
    """Keep the candidate mistakes (dicts with 'value') that differ from the expected value and
    from every mistake kept before them (a grader could not tell them apart otherwise)."""
    kept = []
    for c in candidates:
        v = c["value"]
        if v is None:
            continue
        if not isinstance(v, (dict, list, tuple, bool, str)) and _bad(v):
            continue
        try:
            if same(v, expected) or any(same(v, k["value"]) for k in kept):
                continue
        except (ValueError, TypeError, ZeroDivisionError):
            continue
        kept.append(c)
    return kept


# ---------------------------------------------------------------------- the grader's decisions


def finalize_mistakes(spec: dict) -> dict:
    """Keep the known wrong answers the grader tells apart: a mistake graded as correct, or as
    a mistake listed before it, is dropped (it could never be reported as itself)."""
    from grader.answers import classify  # grader.evaluate's verdict, without its texts

    kept: list = []
    for m in spec.get("mistakes", []):
        trial = dict(spec)
        trial["mistakes"] = kept
        correct, note = classify(trial, m["expected"] if isinstance(m["expected"], str) else _table_text(m["expected"]))
        if correct or note in {k["note"] for k in kept}:
            continue
        kept.append(m)
    out = dict(spec)
    if kept:
        out["mistakes"] = kept
    else:
        out.pop("mistakes", None)
    return out


def _table_text(rows) -> str:
    return "\n".join(", ".join(str(c) for c in row) for row in rows)


def readable(answer: dict) -> dict:
    """The answer spec as the grader reads it: every value must round-trip through
    grader.parse. A mistake the grader cannot read is dropped; an expected value it cannot
    read rejects the draw (filter ``key_unreadable``): a key nobody can grade is never shown."""
    from grader.answers import prepare
    from grader.compare import SpecError

    answer = dict(answer)
    for _ in range(len(answer.get("mistakes", [])) + 1):
        try:
            prepare(answer)
            return answer
        except SpecError as exc:
            m = re.search(r"mistakes\[(\d+)\]", str(exc))
            if m is None:
                raise Reject("key_unreadable", f"{answer.get('id', '')}: {exc}") from None
            mistakes = list(answer["mistakes"])
            del mistakes[int(m.group(1))]
            answer["mistakes"] = mistakes
    raise Reject("key_unreadable", str(answer.get("id", "")))  # pragma: no cover


# ---------------------------------------------------------------------- answer values


def assign_text(values: dict, names: tuple) -> dict:
    return {n: fmt(values[n]) for n in names}


def gain_aliases(*names: str) -> dict:
    """Aliases students write for K_P, K_I, K_D (never case-folded by the grader itself)."""
    out = {}
    for n in names:
        letter = n[-1]
        for alias in (f"K{letter}", f"K{letter.lower()}", f"K_{letter.lower()}", f"k{letter.lower()}",
                      f"k_{letter.lower()}", f"k{letter}", f"k_{letter}"):
            if alias != n:
                out[alias] = n
    return out


# ---------------------------------------------------------------------- a question's candidates


def mistake_specs(kept: list, to_text: Callable) -> list:
    """The answer spec's mistakes from kept candidates (their values written with `to_text`)."""
    return [mistake(c["id"], to_text(c["value"]), c["feedback"], c["score"]) for c in kept]


class Candidates:
    """The candidate mistakes of one question, in the order listed, with their feedback from the
    kind's texts: ``ask.<question>.mistakes.<id>`` (or the key given)."""

    def __init__(self, texts, qid: str):
        self.texts = texts
        self.prefix = f"ask.{qid}.mistakes."
        self.items: list[dict] = []

    def add(self, mid: str, value, score: float = 0.0, text: str | None = None, **values) -> None:
        feedback = self.texts(text or self.prefix + mid, **values)
        self.items.append({"id": mid, "value": value, "feedback": feedback, "score": score})

    def specs(self, expected, same: Callable, to_text: Callable) -> list:
        """The mistakes a grader can tell apart (``distinct_mistakes``), as answer-spec entries."""
        return mistake_specs(distinct_mistakes(expected, self.items, same), to_text)
