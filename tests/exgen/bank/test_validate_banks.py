"""Every shipped bank passes `exgen validate`: every exercise accepts every sample, with 0 oracle
disagreements and 0 errors in its kind; 120 samples in the default run, 500 (issue 3's
acceptance, `exgen validate --samples 500`) in the slow one."""

from __future__ import annotations

import os

import pytest

from shipped import FULL_VALIDATE_SAMPLES, SHIPPED, VALIDATE_SAMPLES


def _assert_passes(report, samples):
    assert report.samples == samples and report.exercises
    for e in report.exercises:
        detail = f"{e.bank}/{e.exercise}: {e.problems} {e.errors} {e.oracle_examples} {e.unsatisfied}"
        assert e.oracle_failures == 0, detail
        assert not e.errors, detail
        assert not e.unsatisfied and e.accepted == samples, detail
    assert report.ok, report.text()


@pytest.mark.parametrize("bank", SHIPPED)
def test_shipped_bank_passes_validate(validated, bank):
    _assert_passes(validated(bank), VALIDATE_SAMPLES)


@pytest.mark.slow
def test_shipped_banks_pass_validate_with_500_samples():
    from exgen.bank import shipped_banks
    from exgen.commands.validate import validate

    report = validate(shipped_banks(), samples=FULL_VALIDATE_SAMPLES, jobs=min(2, os.cpu_count() or 1),
                      progress=False)
    _assert_passes(report, FULL_VALIDATE_SAMPLES)


@pytest.mark.slow
def test_the_weekly_set_has_500_variants_per_exercise_for_1000_students():
    """Issue 12, acceptance 2: 1,000 students draw at least 500 distinct variants of every
    exercise of the default set (validated like every draw: 0 oracle disagreements). A question
    with two or three outcomes may still have one answer for about half of them (validate
    warns); test_classmate_answers bounds what such chance agreement earns."""
    from exgen.commands.validate import validate
    from repo_paths import BANKS

    report = validate([BANKS / "sets" / "default.yaml"], samples=1000,
                      jobs=min(2, os.cpu_count() or 1), progress=False)
    _assert_passes(report, 1000)
    assert {e.exercise: e.distinct for e in report.exercises if e.distinct < 500} == {}
