"""The shipped banks the suite validates once, and how many Variants the kinds' tests reuse.

The default run validates every shipped bank with VALIDATE_SAMPLES samples and hands the first
KEPT Variants of each exercise to the kinds' tests; the slow run (`-m slow`) also validates them
with FULL_VALIDATE_SAMPLES, as `exgen validate --samples 500` does.
"""

from __future__ import annotations

from exgen.bank import shipped_banks

SHIPPED = tuple(sorted(p.stem for p in shipped_banks()))  # every bank in banks/, a new one included
VALIDATE_SAMPLES = 60
FULL_VALIDATE_SAMPLES = 500
KEPT = 60  # Variants per exercise handed to the kinds' tests


def kept_variants(report) -> dict:
    """exercise id -> the Variants of the first KEPT samples, in sample order."""
    return {e.exercise: list(e.variants) for e in report.exercises}
