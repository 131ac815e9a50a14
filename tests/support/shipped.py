"""The shipped banks the suite validates once, and how many Variants the kinds' tests reuse."""

from __future__ import annotations

from repo_paths import BANKS

SHIPPED = tuple(p.stem for p in sorted(BANKS.glob("*.yaml")))  # every bank of banks/: a new one is validated too
VALIDATE_SAMPLES = 500
KEPT = 200  # Variants per exercise handed to the kinds' tests


def kept_variants(report) -> dict:
    """exercise id -> the Variants of the first KEPT samples, in sample order."""
    return {e.exercise: list(e.variants) for e in report.exercises}
