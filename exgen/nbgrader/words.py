"""The words of exgen's nbgrader notebooks and of `exgen nbgrader autograde` (words.yaml)."""

from __future__ import annotations

import functools
from pathlib import Path

import yaml


@functools.cache
def words(lang: str) -> dict:
    with open(Path(__file__).with_suffix(".yaml"), encoding="utf-8") as f:
        return yaml.safe_load(f)[lang]
