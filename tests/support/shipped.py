"""The shipped banks the suite validates once, and how many Variants the kinds' tests reuse."""

from __future__ import annotations

SHIPPED = ("routh", "ess", "pd", "actions", "disturbance")
VALIDATE_SAMPLES = 500
KEPT = 200  # Variants per exercise handed to the kinds' tests


def kept_variants(report) -> dict:
    """exercise id -> the Variants of the first KEPT samples, in sample order."""
    return {e.exercise: list(e.variants) for e in report.exercises}
