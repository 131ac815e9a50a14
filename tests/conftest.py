"""Shared fixtures.

`validated(bank)`: `exgen validate --samples 500` of the shipped banks (run once per session),
the part about one bank.
tests/test_validate_banks.py asserts its report (the issue's acceptance: every shipped bank
passes 500 samples); the kinds' tests grade the Variants of its first 200 samples instead of
drawing their own, so the suite samples each exercise once.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from repo_paths import BANKS

from shipped import KEPT, SHIPPED, VALIDATE_SAMPLES


@pytest.fixture(scope="session")
def validated():
    """bank name -> the part of one validation of every shipped bank that is about that bank."""
    from exgen.commands.validate import Report, validate

    runs = {}

    def run(bank: str) -> Report:
        if not runs:
            # all banks in one call: their exercises keep both workers busy (the report does
            # not depend on jobs: tests/test_generate_pipeline.py)
            runs["all"] = validate([BANKS / f"{name}.yaml" for name in SHIPPED], samples=VALIDATE_SAMPLES,
                                   jobs=min(2, os.cpu_count() or 1), progress=False, keep=KEPT)
        full = runs["all"]
        return Report(exercises=[e for e in full.exercises if Path(e.source).name == f"{bank}.yaml"],
                      samples=full.samples, seed=full.seed)

    return run

