"""The shape of a course's student ids, learned from its roster: a regular expression and an
example, so that a notebook can warn at once when a typed id does not look like one.

The release carries only this shape, never the ids (not even hashed: ids are short enough to
try them all). An id is cut into runs of digits, of letters and of single other characters;
when every id has the same sequence of run kinds, the shape is that sequence with each run's
length range (``s001``..``s120`` -> ``s\\d{3}``); a letter run is kept literally only when it is
the same in every id of a roster of at least two (a prefix like ``s`` or ``RA``), digits never.
Ids of mixed shapes give the characters they use and their length range.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_RUN = re.compile(r"\d+|[^\W\d_]+|.", re.DOTALL)


@dataclass(frozen=True)
class IdFormat:
    pattern: str  # a regular expression for re.fullmatch
    example: str  # an id of that shape that is nobody's (digits counted up from 1, letters "x")

    def matches(self, sid: str) -> bool:
        return re.fullmatch(self.pattern, sid) is not None


def _kind(run: str) -> str:
    if run.isdigit():
        return "d"
    if run.isalpha():
        return "a"
    return "=" + run


def _length(lo: int, hi: int) -> str:
    return f"{{{lo}}}" if lo == hi else f"{{{lo},{hi}}}"


def _letters(runs: list[str]) -> str:
    cls = ("a-z" if any(r.islower() for r in runs) else "") + ("A-Z" if any(r.isupper() for r in runs) else "")
    if any(not r.isascii() for r in runs):
        return r"[^\W\d_]"
    return f"[{cls or 'A-Za-z'}]"


def learn(ids: list[str]) -> IdFormat:
    """The shape of ``ids`` (at least one)."""
    if not ids:
        raise ValueError("no ids to learn a format from")
    split = [_RUN.findall(sid) for sid in ids]
    kinds = {tuple(_kind(r) for r in runs) for runs in split}
    if len(kinds) == 1:
        pattern, example = [], []
        taken = set(ids)
        for i, kind in enumerate(next(iter(kinds))):
            runs = [runs[i] for runs in split]
            lo, hi = min(map(len, runs)), max(map(len, runs))
            if kind.startswith("="):
                pattern.append(re.escape(kind[1:]))
                example.append(kind[1:])
            elif kind == "d":
                pattern.append(r"\d" + _length(lo, hi))
                example.append(None)  # filled below with digits no id has there
            elif len(ids) > 1 and len(set(runs)) == 1:
                pattern.append(re.escape(runs[0]))
                example.append(runs[0])
            else:
                pattern.append(_letters(runs) + _length(lo, hi))
                example.append(("X" if all(r.isupper() for r in runs) else "x") * hi)
        for fill in ("1234567890", "0000000000", "9999999999", "9876543210", "5555555555"):
            text = "".join(part if part is not None else (fill * 10)[:max(len(r[i]) for r in split)]
                           for i, part in enumerate(example))
            if text not in taken:
                break
        return IdFormat("".join(pattern), text)
    chars = set("".join(ids))
    lo, hi = min(map(len, ids)), max(map(len, ids))
    if not all(c.isascii() for c in chars):
        return IdFormat(r"\S" + _length(lo, hi), "x" * lo)
    body = "".join(cls for cls, test in (("0-9", str.isdigit), ("a-z", str.islower), ("A-Z", str.isupper))
                   if any(test(c) for c in chars))
    body += "".join(sorted(re.escape(c) for c in chars if not c.isalnum()))
    return IdFormat(f"[{body}]" + _length(lo, hi), "x" * lo)
