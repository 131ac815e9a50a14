"""The context of one parse (declared names, aliases, language, limits) and the first stages
in order: text -> normalized text -> tokens -> the token steps of what is parsed."""

from __future__ import annotations

from typing import Callable, Iterable, Mapping, Sequence

from grader.parse.errors import error, show
from grader.parse.limits import DEFAULT_LIMITS, Limits
from grader.parse.normalize import normalize
from grader.parse.tokens import Token, tokenize
from grader.parse.vocabulary import GREEK, IMAGINARY, declared

__all__ = ["Context", "read"]


class Context:
    """What one call was given, and the text it is reading (for positions and quotes)."""

    __slots__ = ("names", "aliases", "lang", "limits", "imaginary", "text", "pmap", "_pieces")

    def __init__(self, names: Iterable[str] | None, aliases: Mapping[str, str] | None,
                 lang: str, limits: Limits | None, imaginary: bool):
        lang_s = str(lang).lower()
        if lang_s.startswith("pt"):
            self.lang = "pt"
        elif lang_s.startswith("en"):
            self.lang = "en"
        else:
            raise ValueError(f"lang must be 'en' or 'pt', not {lang!r}")
        self.limits = limits if limits is not None else DEFAULT_LIMITS
        if not isinstance(self.limits, Limits):
            raise TypeError("limits must be a grader.parse.Limits instance")
        self.names = None if names is None else frozenset(declared(n) for n in names)
        self.aliases = {}
        for alias, canon in (aliases or {}).items():
            self.aliases[declared(alias)] = declared(canon)
        self.imaginary = bool(imaginary)
        self.text = ""
        self.pmap = None
        self._pieces = None

    def pos(self, tok_or_index: Token | int | None) -> int | None:
        """Original index of a token (or of a normalized index)."""
        if tok_or_index is None:
            return None
        i = tok_or_index if isinstance(tok_or_index, int) else tok_or_index.start
        if self.pmap is None:
            return i
        if i < len(self.pmap):
            return self.pmap[i]
        return (self.pmap[-1] + 1) if self.pmap else 0

    def raw(self, tok: Token) -> str:
        """The normalized text of a token, as typed (``7,5``, ``ωn``)."""
        return self.text[tok.start:tok.end]

    def pieces(self) -> tuple[str, ...]:
        """Words an unknown identifier may be split into (declared names, aliases, pi, j)."""
        if self._pieces is None:
            words = set(self.names or ()) | set(self.aliases) | {"pi"}
            if self.imaginary:
                words |= {w for w in IMAGINARY if w not in (self.names or ())}
            self._pieces = tuple(sorted(w for w in words if w))
        return self._pieces

    def greek_subscript(self, tok: Token) -> str | None:
        """The name ``ωn`` may stand for, ``omega_n`` (a Greek letter then more letters without
        ``_``), or None."""
        raw = self.raw(tok)
        if raw[0] in GREEK and len(raw) > 1 and raw[1] != "_":
            return GREEK[raw[0]] + "_" + raw[1:]
        return None

    def unknown_name(self, tok: Token):
        """The ``unknown_name`` error for a name token, listing the declared names (``names``
        was given)."""
        # the names themselves (their aliases, the usual spellings included, would only crowd
        # the list: issue 11)
        allowed = sorted(self.names) or sorted(self.aliases)
        shown = ", ".join(allowed[:8]) + (", …" if len(allowed) > 8 else "")
        return error("unknown_name", self.pos(tok), name=show(tok.value),
                     allowed=f" (allowed: {shown})" if allowed else "",
                     allowed_pt=f" (permitidos: {shown})" if allowed else "")


def read(text, ctx: Context, steps: Sequence[Callable[[list[Token]], list[Token]]]
         ) -> list[Token]:
    """The tokens of ``text``: its length checked, normalized, tokenized, then each of
    ``steps`` applied in order."""
    if not isinstance(text, str):
        raise TypeError(f"the text to parse must be a str, not {type(text).__name__}")
    limits = ctx.limits
    if len(text) > limits.max_length:
        raise error("too_long", None, n=len(text), max=limits.max_length)
    ctx.text, ctx.pmap = normalize(text)
    toks = tokenize(ctx.text, ctx.lang, limits, ctx.pos)
    for step in steps:
        toks = step(toks)
    return toks
