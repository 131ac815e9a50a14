"""What a format needs from `exgen generate`: each renderer module declares it as ``NEEDS``.

The pipeline reads these declarations instead of knowing the formats by name: a new format is
its module and one line in ``exgen.render.RENDERERS``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable


@dataclass(frozen=True)
class Needs:
    # one file for the whole set: never split across workers by students
    whole_set: bool = False
    # shows figures: with --jobs they are drawn first (exgen.render.plots), each picture once
    figures: bool = False
    # renders pre-generated variants (pseudo-students v001.., --variants) instead of the roster
    variants: bool = False
    # write(pset, out_dir, variants=...) is also given the pre-generated variants when a format
    # that renders them is asked for too (the key of a Moodle export)
    with_variants: bool = False
    # write(pset, out_dir, jobs=N) works in parallel itself
    jobs: bool = False
    # called before anything is drawn or written; raises UserError when the format cannot be made
    preflight: Callable[[], object] | None = None
