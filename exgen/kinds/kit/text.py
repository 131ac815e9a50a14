"""The kinds' texts in every language: one catalogue per kind, read once, on first use.

A catalogue is a nested mapping whose leaves are texts per language, ``{pt: ..., en: ...}``.
A shipped kind keeps its catalogue in a YAML file beside its module
(``Catalogue.beside(__file__)``: ``pd.py`` reads ``pd.yaml``); a small kind may write it in
its module (``Catalogue.from_yaml(text)`` or ``Catalogue({...})``). A text names values as
``{{name}}`` and nothing else (no expressions, no filters: the kind computes its values); a
value is a string, a number, or a Text (language -> string) picked per language, as in a
bank's templates.

The top-level sections ``description``, ``questions`` and ``context`` are the kind's
DESCRIPTION, QUESTIONS and CONTEXT (what ``exgen list`` shows and a bank may use).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from exgen.model.variant import Text

_PLACEHOLDER = re.compile(r"\{\{\s*(\w+)\s*\}\}")


class Catalogue:
    """``catalogue.text(key, languages, **values)``: the text at a dotted key, per language."""

    def __init__(self, entries: Mapping[str, Any] | None = None, path: Path | None = None,
                 yaml_text: str | None = None):
        self._entries = dict(entries) if entries is not None else None
        self._path = path
        self._yaml_text = yaml_text
        self._templates: dict[str, dict[str, list[str]]] = {}

    @classmethod
    def beside(cls, module_file: str) -> "Catalogue":
        """The catalogue in the YAML file of the same name beside a module."""
        return cls(path=Path(module_file).with_suffix(".yaml"))

    @classmethod
    def from_yaml(cls, text: str) -> "Catalogue":
        """The catalogue written as YAML in a kind's module."""
        return cls(yaml_text=text)

    @property
    def entries(self) -> dict[str, Any]:
        if self._entries is None:  # read on first use: a kernel that never builds a kind never parses it
            import yaml

            loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
            if self._yaml_text is not None:
                self._entries = yaml.load(self._yaml_text, Loader=loader)
            else:
                with open(self._path, encoding="utf-8") as f:
                    self._entries = yaml.load(f, Loader=loader)
        return self._entries

    def section(self, key: str) -> Any:
        """The entries at a dotted key, as they are (e.g. ``questions``: question id -> Text)."""
        node: Any = self.entries
        for part in key.split("."):
            try:
                node = node[part]
            except (KeyError, TypeError):
                raise KeyError(f"{self._path or 'catalogue'}: no text '{key}'") from None
        return node

    def _split(self, key: str) -> dict[str, list[str]]:
        # each language's template split once: literal, name, literal, name, ..., literal
        hit = self._templates.get(key)
        if hit is None:
            hit = self._templates[key] = {lang: _PLACEHOLDER.split(template)
                                          for lang, template in self.section(key).items()}
        return hit

    def text(self, key: str, languages: Iterable[str], **values: Any) -> Text:
        templates = self._split(key)
        out = {}
        for lang in languages:
            parts = templates[lang]
            if len(parts) == 1:
                out[lang] = parts[0]
                continue
            pieces = []
            for i, part in enumerate(parts):
                if i % 2 == 0:
                    pieces.append(part)
                    continue
                try:
                    value = values[part]
                except KeyError:
                    raise KeyError(f"{self._path or 'catalogue'}: text '{key}' needs a value for {{{{{part}}}}}") from None
                pieces.append(str(value[lang] if isinstance(value, dict) else value))
            out[lang] = "".join(pieces)
        return out


class Texts:
    """A catalogue for the languages of one build: ``t(key, **values) -> Text``."""

    def __init__(self, catalogue: Catalogue, languages: Iterable[str]):
        self.catalogue = catalogue
        self.langs = tuple(languages)

    def __call__(self, key: str, **values: Any) -> Text:
        return self.catalogue.text(key, self.langs, **values)

    def same(self, text: str) -> Text:
        """The same text in every language (math, a name)."""
        return {lang: text for lang in self.langs}

    def each(self, fn: Callable[[str], str]) -> Text:
        """A text computed per language (decimals: 0{,}5 in Portuguese)."""
        return {lang: fn(lang) for lang in self.langs}
