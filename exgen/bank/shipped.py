"""Where the banks and set recipes shipped with exgen are."""

from __future__ import annotations

import os
from pathlib import Path


def default_banks_dir() -> Path:
    """Where the shipped banks are, in this order:

    1. ``$EXGEN_BANKS`` when set;
    2. ``exgen/data/banks`` inside the installed package (normal installs: the build copies
       the repository's ``banks/`` there as package data);
    3. ``banks/`` next to the package folder (a source checkout or an editable install).
    """
    env = os.environ.get("EXGEN_BANKS")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[1]  # the exgen package folder
    packaged = here / "data" / "banks"
    if (packaged / "sets").is_dir():
        return packaged
    repo = here.parent / "banks"
    if repo.is_dir():
        return repo
    return packaged


def default_set_path() -> Path:
    return default_banks_dir() / "sets" / "default.yaml"


def shipped_banks(directory: Path | None = None) -> list[Path]:
    d = directory or default_banks_dir()
    return sorted(p for p in d.glob("*.yaml") if p.is_file())


def shipped_sets(directory: Path | None = None) -> list[Path]:
    d = directory or default_banks_dir()
    return sorted(p for p in (d / "sets").glob("*.yaml") if p.is_file())
