"""The words of the self-check page, in Portuguese and English, read from ``texts.yaml``
beside this module (key -> one ``str.format`` template per language)."""

from __future__ import annotations

import functools
from pathlib import Path

import yaml

__all__ = ["LANGS", "catalogue", "text"]

LANGS = ("pt", "en")


@functools.cache
def catalogue() -> dict[str, dict[str, str]]:
    with open(Path(__file__).with_suffix(".yaml"), encoding="utf-8") as fh:
        texts = yaml.safe_load(fh)
    for key, by_lang in texts.items():
        if not isinstance(by_lang, dict) or set(by_lang) != set(LANGS):
            raise ValueError(f"exgen/serve/texts.yaml: {key!r} must give one text per language")
    return texts


def text(key: str, lang: str, **params) -> str:
    template = catalogue()[key][lang]
    return template.format(**params) if params else template
