"""list: an unordered list (a multiset) of real or complex numbers: poles, zeros, roots.

``±`` gives two items; ``none``, ``nenhum``, ``∅`` is the empty list. Compared by a maximum
matching within the tolerance; partial credit for the items matched. Asked in Moodle as one
text field.
"""

from __future__ import annotations

import sympy as sp

from grader import parse as P
from grader.answers.base import ok, wrong
import grader.answers.rounding as R
from grader.answers.number import Num, NumbersOnly, number_text, num_equal, num_exact, num_match, to_num
from grader.answers.reading import exact_number, semicolon_list, words
from grader.spec import NUMERIC_KEYS, Schema

__all__ = ["List"]

_EMPTY_WORDS = {"none", "nenhum", "nenhuma", "empty", "vazio", "vazia", "{}", "[]", "()", "∅",
                "no one", "nada"}


def _max_matching(left: list, right: list, same) -> list[tuple[int, int]]:
    """A maximum matching between two lists (Kuhn's augmenting paths): pairs (i, j)."""
    adj = [[j for j, r in enumerate(right) if same(x, r)] for x in left]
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


def _one(key: str, count: int) -> str:
    """The text of ``key`` for ``count``: its singular (``<key>-one``) for 1."""
    return f"{key}-one" if count == 1 else key


class List(NumbersOnly):
    name = "list"
    schema = Schema(keys=NUMERIC_KEYS, partial={"items": 0.5, "approximate": 0.0})
    notes = ("missing-items", "extra-items", "missing-conjugate", "wrong-sign", "wrong-items",
             "not-exact", "too-few-digits")
    spread = True
    what = "a list of numbers"

    def numbers_in(self, text, names, aliases, lang):
        if words(text) in _EMPTY_WORDS:
            return []
        items = P.parse_list(text, names=names, aliases=aliases, lang=lang, imaginary=True)
        shown = R.shown_digits(text, lang)
        out = []
        for e in items:
            d = R.digits_of_value(e)
            if d is not None and shown is not None:
                d = max(d, shown)  # "-1.50": 3 figures, as typed
            out.append(to_num(e, digits=d))
        return out

    def judge(self, value, target, p):
        same = lambda a, b: num_equal(a, b, p)  # noqa: E731
        pairs = _max_matching(value, target, same)
        m, k, n = len(pairs), len(value), len(target)
        if m == k == n:
            if all(num_exact(value[i], target[j]) for i, j in pairs):
                return ok()
            if p.exact:
                return wrong("not-exact", "not-exact", p.weight("approximate"))
            return ok("correct-exact", exact="{exact}")
        if k == 0:
            return wrong()
        if k == n and len(_max_matching(value, target,
                                        lambda a, b: num_match(a, b, p) is not None)) == n:
            return wrong("too-few-digits", "too-few-digits", digits=R.precision_of(p))
        weight = p.weight("items")
        score = weight * m / max(k, n) if max(k, n) else 0.0
        if m == n and k > n:
            return wrong("extra-items", _one("extra-items", k - n), score, count=k - n)
        if m == k and k < n:
            return wrong("missing-items", _one("missing-items", n - k), score, count=n - k)
        # a complex value without its conjugate, when the expected values come in pairs
        if self._pairs_closed(target, p) and not self._pairs_closed(value, p):
            return wrong("missing-conjugate", "missing-conjugate", score)
        if k == n and n and len(_max_matching(
                [Num(-v.expr, -v.z if v.z is not None else None, -v.inf, None, v.digits)
                 for v in value],
                target, same)) == n:
            return wrong("wrong-sign", "wrong-sign")
        if m == 0:
            return wrong("wrong-items", "wrong-items-none")
        return wrong("wrong-items", _one("wrong-items", m), score, right=m, total=n)

    def _pairs_closed(self, items, p) -> bool:
        def conj(v):
            return Num(sp.conjugate(v.expr), v.z.conjugate() if v.z is not None else None,
                       v.inf, None, v.digits)
        same = lambda a, b: num_equal(a, b, p)  # noqa: E731
        return len(_max_matching([conj(v) for v in items], items, same)) == len(items)

    def show(self, value, p, lang):
        if not value:
            return "∅"
        sep = "; " if lang == "pt" else ", "
        return sep.join(number_text(v.expr, lang) for v in value)

    def numbers(self, spec):
        expected = spec.get("expected")
        if isinstance(expected, list):
            return [exact_number(x) for x in expected]
        return list(P.parse_list(str(expected), names=None))

    def typed_text(self, spec, lang):
        return semicolon_list(spec, lang) or super().typed_text(spec, lang)
