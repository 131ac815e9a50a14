"""The grader's texts, in Portuguese and English: one catalogue mechanism for all of them.

The texts are data: ``grader/texts/<name>.yaml`` maps a key to one ``str.format`` template per
language. ``verdicts.yaml`` holds what every answer type shares (the frame of a verdict, notes
several types give); each answer type has its own file named after it (its example, the
feedback of its notes, the words it is asked with); ``cli.yaml`` and ``notebook.yaml`` hold the
texts of those entry points. A file is read once, when one of its texts is first asked for.

    text("correct", "pt")                       # a shared text
    catalogue("set").text("endpoint-open", "en", value="7.5")   # the set type's, else shared

A key names one message (the machine-readable side lives in ``Verdict.note``; several notes
may share a message). Parameters that are lists (names, row numbers) are joined the way each
language writes a list. Nothing here imports SymPy.
"""

from __future__ import annotations

import functools

from grader.files import LANGS, read_texts

__all__ = ["LANGS", "Catalogue", "catalogue", "text", "has", "pick", "join_list", "norm_lang",
           "format_score"]

SHARED = "verdicts"

_AND = {"en": " and ", "pt": " e "}


class Catalogue:
    """The texts of ``grader/texts/<name>.yaml``, falling back to ``parent``'s for a key the
    file does not have. A key of the file that the parent has too is an error: one key, one
    meaning."""

    def __init__(self, name: str, parent: "Catalogue | None" = None):
        self.name = name
        self.parent = parent

    @functools.cached_property
    def _texts(self) -> dict[str, dict[str, str]]:
        texts = read_texts(self.name)  # read when first needed: `import grader` stays cheap
        for key in texts:
            if self.parent is not None and self.parent.has(key):
                raise ValueError(f"grader/texts/{self.name}.yaml: {key!r} is already a text of "
                                 f"{self.parent.name}.yaml")
        return texts

    def has(self, key: str) -> bool:
        return key in self._texts or (self.parent is not None and self.parent.has(key))

    def template(self, key: str, lang: str) -> str:
        found = self._texts.get(key)
        if found is not None:
            return found[lang]
        if self.parent is None:
            raise KeyError(f"no text {key!r} in {self.name}.yaml")
        return self.parent.template(key, lang)

    def text(self, key: str, lang: str, **params) -> str:
        """The text ``key`` in ``lang`` with ``params`` filled in (lists joined per language)."""
        lang = norm_lang(lang)
        filled = {k: (join_list(v, lang) if isinstance(v, (list, tuple)) else v)
                  for k, v in params.items()}
        return self.template(key, lang).format(**filled)


_SHARED = Catalogue(SHARED)


@functools.cache
def catalogue(name: str) -> Catalogue:
    """The catalogue of ``grader/texts/<name>.yaml`` (the shared texts behind it)."""
    return _SHARED if name == SHARED else Catalogue(name, parent=_SHARED)


def text(key: str, lang: str, **params) -> str:
    """A shared text (``verdicts.yaml``): the message ``key`` in ``lang``, ``params`` filled in."""
    return _SHARED.text(key, lang, **params)


def has(key: str) -> bool:
    return _SHARED.has(key)


def norm_lang(lang: str | None) -> str:
    """``"pt"``, ``"pt-BR"``, ``"pt_BR"`` -> ``"pt"``; ``"en-US"`` -> ``"en"``; else ValueError."""
    if lang is None:
        return "en"
    if not isinstance(lang, str):
        raise ValueError(f"language must be 'pt' or 'en', not {lang!r}")
    base = lang.strip().lower().replace("_", "-").split("-", 1)[0]
    if base not in LANGS:
        raise ValueError(f"language must be 'pt' or 'en', not {lang!r}")
    return base


def join_list(items, lang: str) -> str:
    """``["a", "b", "c"]`` -> ``"a, b and c"`` (``"a, b e c"`` in pt)."""
    items = [str(i) for i in items]
    if not items:
        return ""
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + _AND[lang] + items[-1]


def pick(texts, lang: str, default: str | None = None) -> str | None:
    """A text given in a key: a plain string, or a mapping language -> string (falls back to
    the other language, then to ``default``)."""
    if texts is None:
        return default
    if isinstance(texts, str):
        return texts
    if isinstance(texts, dict):
        for candidate in (lang, "en", "pt"):
            value = texts.get(candidate)
            if isinstance(value, str) and value:
                return value
        for value in texts.values():
            if isinstance(value, str) and value:
                return value
    return default


def format_score(score: float, lang: str) -> str:
    out = f"{score:.2f}"
    return out.replace(".", ",") if lang == "pt" else out
