"""Bounded memo tables for pure functions of exact inputs (the engine, its oracles, the kinds).

Keys are exact values (a Poly as its generators, domain and coefficients; Fractions; text),
never floats, and values are never mutated by callers. A full table is emptied rather than
pruned: a run's working set is small, and emptying costs no bookkeeping on every hit.
"""

from __future__ import annotations

from typing import Any, Callable, Hashable

_MISSING = object()


class Memo:
    """``memo.get(key, compute)``: the value stored for `key`, else ``compute()`` stored."""

    def __init__(self, size: int):
        self.size = size
        self._table: dict[Hashable, Any] = {}

    def get(self, key: Hashable, compute: Callable[[], Any]) -> Any:
        hit = self._table.get(key, _MISSING)
        if hit is _MISSING:
            if len(self._table) >= self.size:
                self._table.clear()
            hit = self._table[key] = compute()
        return hit

    def __len__(self) -> int:
        return len(self._table)
