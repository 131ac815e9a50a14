"""One `exgen nbgrader` course for the nbgrader tests that do not run nbgrader itself (writing
it costs seconds: it verifies a sample of students)."""

from __future__ import annotations

from pathlib import Path

import pytest

from exgen.cli import main

ROSTER = str(Path(__file__).resolve().parents[2] / "data" / "nbgrader" / "roster.csv")
ARGS = ["--assignment", "week01", "--seed", "s3cret", "--course-id", "em707", "--check-ids", "2",
        "--students", ROSTER]


@pytest.fixture
def course_args():
    return list(ARGS)


@pytest.fixture(scope="session")
def course(tmp_path_factory):
    root = tmp_path_factory.mktemp("assign")
    assert main(["nbgrader", "--course", str(root / "c1"), *ARGS]) == 0
    return root / "c1"
