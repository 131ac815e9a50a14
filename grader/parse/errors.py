"""What a parse error says: ``ParseError``, the note of each message, and the way from a
message of grader/texts/parse.yaml (English and Portuguese) to the error."""

from __future__ import annotations

from grader.files import read_texts

__all__ = ["ParseError", "error", "show"]


class ParseError(ValueError):
    """Input that cannot be read. ``message`` is one line in English, ``note`` a stable code:
    ``unparsable``, ``too-long``, ``too-deep``, ``too-large``, ``exponent-too-large``,
    ``literal-too-large``, ``unknown-name``, ``unknown-function`` or ``empty``; ``position`` is
    the 0-based index of the offending character in the original text (or None)."""

    def __init__(self, message: str, note: str = "unparsable", position: int | None = None,
                 message_pt: str | None = None):
        super().__init__(message)
        self.message = message
        self.note = note
        self.position = position
        self.message_pt = message_pt

    def message_in(self, lang: str) -> str:
        """The message in Portuguese (``"pt"``) or English (anything else)."""
        if str(lang).lower().startswith("pt") and self.message_pt:
            return self.message_pt
        return self.message

    def __reduce__(self):  # keep note/position across process boundaries (sandbox workers)
        return (ParseError, (self.message, self.note, self.position, self.message_pt))

    def __repr__(self) -> str:
        return f"ParseError({self.message!r}, note={self.note!r}, position={self.position!r})"


#: The note of each message that is not "unparsable" (the texts: grader/texts/parse.yaml).
_NOTES = {
    "empty": ("empty_answer",),
    "too-long": ("too_long", "too_many_tokens"),
    "too-deep": ("too_deep",),
    "too-large": ("too_large", "degree_too_large", "too_many_items", "root_too_large",
                  "rootof_degree", "rootof_coefficients"),
    "exponent-too-large": ("exp_too_large", "power_too_large"),
    "literal-too-large": ("literal_too_large", "literal_exp_too_large"),
    "unknown-name": ("unknown_name", "forbidden_name", "ambiguous_name", "two_variables",
                     "wrong_variable"),
    "unknown-function": ("unknown_function",),
    "ambiguous": ("ambiguous_denominator", "ambiguous_exponent", "latex_ambiguous",
                  "ambiguous_chain"),
}
_NOTE_OF = {key: note for note, keys in _NOTES.items() for key in keys}


def error(key: str, pos: int | None = None, **kw) -> ParseError:
    """The ParseError of message ``key`` of grader/texts/parse.yaml, its templates filled with
    ``kw``; a position (0-based, in the original text) is appended as "(character N)"."""
    texts = read_texts("parse")[key]
    en = texts["en"].format(**kw)
    pt = texts["pt"].format(**kw)
    note = _NOTE_OF.get(key, "unparsable")
    if pos is not None:
        en += f" (character {pos + 1})"
        pt += f" (caractere {pos + 1})"
    return ParseError(en, note, pos, pt)


def show(text: str, limit: int = 24) -> str:
    """Student text quoted inside a one-line message."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"
