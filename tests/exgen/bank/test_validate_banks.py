"""Every shipped bank passes `exgen validate --samples 500` (issue 3's acceptance): every
exercise accepts all 500 samples, with 0 oracle disagreements and 0 errors in its kind."""

from __future__ import annotations

import pytest

from shipped import SHIPPED, VALIDATE_SAMPLES


@pytest.mark.parametrize("bank", SHIPPED)
def test_shipped_bank_passes_validate_with_500_samples(validated, bank):
    report = validated(bank)
    assert report.samples == VALIDATE_SAMPLES and report.exercises
    for e in report.exercises:
        detail = f"{e.bank}/{e.exercise}: {e.problems} {e.errors} {e.oracle_examples} {e.unsatisfied}"
        assert e.oracle_failures == 0, detail
        assert not e.errors, detail
        assert not e.unsatisfied and e.accepted == VALIDATE_SAMPLES, detail
    assert report.ok, report.text()


def test_the_shipped_banks_are_the_ones_validated():
    from exgen.bank import shipped_banks

    assert sorted(p.stem for p in shipped_banks()) == sorted(SHIPPED)
