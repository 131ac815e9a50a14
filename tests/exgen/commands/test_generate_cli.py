"""The main job, as the README runs it: `exgen generate` on the shipped default weekly set."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from moodle_check import check_moodle_xml


def _generate(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "exgen.cli", "generate", *args],
                          cwd=cwd, capture_output=True, text=True, timeout=900,
                          env={**os.environ, "PYTHONHASHSEED": "random"})


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_default_set_is_deterministic_and_seeded(tmp_path):
    first = _generate(tmp_path, "--count", "3", "--out", "a", "--seed", "course-1")
    assert first.returncode == 0, first.stderr
    second = _generate(tmp_path, "--count", "3", "--out", "b", "--seed", "course-1")
    assert second.returncode == 0, second.stderr
    a, b = _tree(tmp_path / "a"), _tree(tmp_path / "b")
    assert {"key.json", "pt/problems/s001.md", "pt/solutions/s001.md", "en/problems/s003.md"} <= a.keys()
    assert a == b  # same seed, same bytes (hash randomization on in both runs)

    key = json.loads(a["key.json"])
    assert key["format"] == "exgen-key" and len(key["students"]) == 3
    questions = key["questions"]
    assert len(questions) >= 6 and len({q["exercise"] for q in questions}) == 6

    other = _generate(tmp_path, "--count", "3", "--out", "c", "--seed", "course-2")
    assert other.returncode == 0, other.stderr
    other_key = json.loads((tmp_path / "c" / "key.json").read_bytes())
    variants = lambda k: {sid: s["variants"] for sid, s in k["students"].items()}  # noqa: E731
    assert variants(other_key) != variants(key)  # another seed, other variants


def test_moodle_export_of_the_default_set(tmp_path):
    proc = _generate(tmp_path, "--format", "moodle", "--variants", "20", "--count", "1", "--out", "m")
    assert proc.returncode == 0, proc.stderr
    for lang in ("pt", "en"):
        counts = check_moodle_xml((tmp_path / "m" / "moodle" / f"{lang}.xml").read_bytes())
        assert len(counts) == 6 and set(counts.values()) == {20}


def test_bad_format_is_one_line_exit_2(tmp_path):
    proc = _generate(tmp_path, "--format", "docx")
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1 and "docx" in proc.stderr
