"""Reading helpers the answer types share: a key's value through ``grader.parse`` (memoized),
the names a student may use, ``K = 7.5`` and the words of a choice, and values shown back.
Nothing here evaluates text.
"""

from __future__ import annotations

import functools
import re
import unicodedata

import sympy as sp

from grader import parse as P
from grader import text as T
from grader.answers.base import Prepared

__all__ = ["parse_trusted", "exact_number", "spec_names", "symbols_of", "allow_names_from_values",
           "split_lhs", "words", "semicolon_list", "human", "usual_aliases"]


@functools.lru_cache(maxsize=4096)
def parse_trusted(text: str, names, aliases, imaginary: bool):
    """``P.parse_expr`` of an instructor's value (English, default limits), memoized: a spec's
    expected value and mistakes are read again whenever a spec that contains them is prepared.
    `names` is a frozenset or None, `aliases` a sorted tuple of pairs or None."""
    return P.parse_expr(text, names=None if names is None else set(names),
                        aliases=None if aliases is None else dict(aliases), lang="en",
                        imaginary=imaginary)


def exact_number(value, imaginary: bool = False):
    """A number of a key, exactly: a JSON number, or a string read with any name allowed."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return sp.nsimplify(value) if isinstance(value, float) else sp.Integer(value)
    return P.parse_expr(str(value), names=None, imaginary=imaginary)


def spec_names(p: Prepared):
    names = p.spec.get("names")
    return None if names is None else set(names) | ({p.variable} if p.variable else set())


def symbols_of(values) -> set[str]:
    out = set()
    for v in values:
        if isinstance(v, sp.Basic):
            out |= {s.name for s in v.free_symbols}
        elif isinstance(v, dict):
            out |= set(v) | symbols_of(v.values())
        elif isinstance(v, (list, tuple)):
            out |= symbols_of(v)
    return out


def allow_names_from_values(p: Prepared, values) -> None:
    """Names a student may use: the spec's ``names`` if given, else every name in the expected
    value and the mistakes, plus the variable."""
    if p.spec.get("names") is not None:
        p.names = frozenset(spec_names(p) | symbols_of(values))
    else:
        p.names = frozenset(symbols_of(values) | ({p.variable} if p.variable else set()))


# a name, maybe of a function of one argument (K, G(s)); a left side is one, or several
# multiplied or divided (Y(s)/R(s), G(s)H(s), E/R)
# (a name is never split in two: possessive, and names side by side need a space between
# them or a ")" before the next, else backtracking over a long word is exponential)
_NAME = r"[^\W\d]\w*+(?:\s*\(\s*[^\W\d]\w*+\s*\))?"
_LHS = re.compile(r"\s*(" + _NAME + r"(?:(?:\s*[/*·]\s*|\s+|(?<=\)))" + _NAME + r")*)"
                  r"\s*(?:=|≈)(?![=<>])")


def split_lhs(text: str) -> tuple[str | None, str]:
    """``"G(s) = 1/(s+1)"`` -> ``("G(s)", "1/(s+1)")``; ``"K = 7.5"`` -> ``("K", "7.5")``;
    ``"Y(s)/R(s) = 10/(s^2+3s+10)"`` and ``"F(s) = H(s) = ..."`` alike.

    Only left sides made of names are taken off (the rest must contain no other ``=``); the
    rest is read by grader.parse as usual."""
    sides, rest = [], text
    while True:
        match = _LHS.match(rest[:200])
        if not match:
            break
        side = re.sub(r"\s+", " ", match.group(1)).strip()
        sides.append(re.sub(r"\s*([()/*·])\s*", r"\1", side))
        rest = rest[match.end():]
    if not sides or "=" in rest or "≈" in rest:
        return None, text
    return " = ".join(sides), rest


def words(text: str) -> str:
    """Normalized words of a choice or yes/no answer: NFKC, case-folded, accents off, spaces
    collapsed, surrounding punctuation off."""
    text = unicodedata.normalize("NFKC", text).casefold()
    text = "".join(c for c in unicodedata.normalize("NFD", text)
                   if not unicodedata.combining(c))
    text = re.sub(r"\s+", " ", text).strip()
    return text.strip(" \t\"'`.,;:!?()[]{}<>«»“”‘’")


def semicolon_list(spec: dict, lang: str) -> str | None:
    """A key's list written with commas, as a student types it in Portuguese: with ``;``
    (there the comma is decimal). None when there is nothing to rewrite."""
    expected = spec.get("expected")
    if isinstance(expected, str) and lang == "pt" and "," in expected:
        return "; ".join(str(x) for x in P.parse_list(expected, lang="en"))
    return None


def human(value, lang: str, **kw) -> str:
    """A value as a person reads it, in ``lang`` (grader.text)."""
    return T.format_human(value, lang=lang, **kw)


# --- the usual spellings of the course's symbols (issue 11) ---------------------------------

#: Other spellings of a name's first part: ``w`` for ``omega`` (``wn``), ``xi`` for ``zeta``
#: (Brazilian books write ζ as ξ).
_BASE_SPELLINGS = {"omega": ("w", "W", "Omega"), "zeta": ("xi", "Xi", "csi"),
                   "epsilon": ("eps",)}
_SYSTEM_WORDS = None


def _system_words() -> frozenset:
    global _SYSTEM_WORDS
    if _SYSTEM_WORDS is None:
        from grader.parse import vocabulary as V
        _SYSTEM_WORDS = frozenset(V.RESERVED_NAMES | V.FUNCTION_WORDS | V.SET_WORDS)
    return _SYSTEM_WORDS


def _spellings(name: str) -> set[str]:
    """The usual ways a student writes ``name``: ``K_P`` -> ``Kp``, ``kp``, ``K_p``, ``KP``,
    ``k_p``...; ``omega_n`` -> ``wn``, ``w_n``, ``omegan``; ``K`` -> ``k``."""
    base, sep, sub = name.partition("_")
    bases = {base, base.lower(), base.upper(), base[:1].upper() + base[1:]}
    for b in list(bases):
        bases |= set(_BASE_SPELLINGS.get(b, ()))
    if not sep:
        return bases - {name}
    subs = {sub, sub.lower(), sub.upper()}
    out = {b + j + s for b in bases for s in subs for j in ("_", "")}
    return out - {name}


def usual_aliases(names, declared_aliases: dict, case_sensitive: bool) -> dict:
    """Aliases for the usual spellings of ``names`` (the names a student may use), unless the
    spec is ``case_sensitive``: none for a name another name of the spec differs from only in
    case, none that is a name, a declared alias, a word of the syntax or the spelling of two
    names."""
    if case_sensitive or not names:
        return {}
    names = set(names)
    folded: dict[str, int] = {}
    for n in names:
        folded[n.casefold()] = folded.get(n.casefold(), 0) + 1
    taken = names | set(declared_aliases) | _system_words()
    found: dict[str, set] = {}
    for n in names:
        if folded[n.casefold()] > 1 or not n:
            continue
        for alias in _spellings(n):
            if alias and alias not in taken and alias.casefold() not in \
                    {m.casefold() for m in names if m != n}:
                found.setdefault(alias, set()).add(n)
    return {a: next(iter(c)) for a, c in found.items() if len(c) == 1}
