"""The few behaviours of PHP's standard library that Moodle's rules depend on, in Python.

These are PHP semantics, not Moodle code: ``trim`` (only " \\t\\n\\r\\0\\x0B"),
``html_entity_decode`` with the default HTML 4.01 entity table (so ``&apos;`` is *not* decoded
and every entity needs its ``;``), ``strip_tags``, and string truthiness (``''`` and ``'0'`` are
false).
"""

from __future__ import annotations

import re
from html.entities import name2codepoint  # exactly the 252 entities of HTML 4.01

_PHP_WHITESPACE = " \t\n\r\0\x0b"


def trim(text: str) -> str:
    """PHP ``trim()`` with its default character list."""
    return text.strip(_PHP_WHITESPACE)


def ltrim(text: str) -> str:
    return text.lstrip(_PHP_WHITESPACE)


def truthy(value) -> bool:
    """PHP's boolean conversion of a scalar (``'0'``, ``''``, ``0``, ``None`` are false)."""
    if value is None:
        return False
    if isinstance(value, str):
        return value not in ("", "0")
    return bool(value)


_ENTITY = re.compile(r"&(#[0-9]+|#[xX][0-9a-fA-F]+|[A-Za-z][A-Za-z0-9]*);")


def _allowed_codepoint(cp: int) -> bool:
    # PHP only decodes numeric entities that are valid characters for the document type.
    return (cp in (0x9, 0xA, 0xD) or 0x20 <= cp <= 0x7E or 0xA0 <= cp <= 0xD7FF
            or (0xE000 <= cp <= 0x10FFFF and cp not in (0xFFFE, 0xFFFF)))


def html_entity_decode(text: str, quotes: str = "both") -> str:
    """PHP ``html_entity_decode($text, ENT_QUOTES, 'UTF-8')`` (``quotes="both"``) or with
    ``ENT_COMPAT`` (``quotes="double"``: ``&#039;`` stays), HTML 4.01 entity table."""

    def repl(m: re.Match) -> str:
        body = m.group(1)
        if body[0] == "#":
            cp = int(body[2:], 16) if body[1] in "xX" else int(body[1:])
            if cp == 0x27 and quotes != "both":
                return m.group(0)
            return chr(cp) if _allowed_codepoint(cp) else m.group(0)
        if body == "quot" and quotes == "none":
            return m.group(0)
        cp = name2codepoint.get(body)
        return chr(cp) if cp is not None else m.group(0)

    return _ENTITY.sub(repl, text)


def strip_tags(text: str) -> str:
    """PHP ``strip_tags()`` without allowed tags: drops ``<...>`` tags and ``<!-- -->`` comments;
    a ``<`` followed by white space is kept, as PHP does."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c != "<":
            out.append(c)
            i += 1
            continue
        if i + 1 < n and text[i + 1] in " \t\n\r\x0b\x0c":
            out.append(c)
            i += 1
            continue
        if text.startswith("<!--", i):
            end = text.find("-->", i + 4)
            i = n if end < 0 else end + 3
            continue
        # a tag: skip to the matching '>', honouring quoted attribute values
        j, quote = i + 1, None
        while j < n:
            ch = text[j]
            if quote:
                if ch == quote:
                    quote = None
            elif ch in "\"'":
                quote = ch
            elif ch == ">":
                break
            j += 1
        i = j + 1
    return "".join(out)


def is_numeric(text: str) -> bool:
    """PHP 8 ``is_numeric()`` of a string: optional leading white space, sign, digits with an
    optional '.', optional exponent, optional trailing white space."""
    return re.fullmatch(r"[ \t\n\r\x0b\x0c]*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?[ \t\n\r\x0b\x0c]*",
                        text) is not None


__all__ = ["trim", "ltrim", "truthy", "html_entity_decode", "strip_tags", "is_numeric"]
