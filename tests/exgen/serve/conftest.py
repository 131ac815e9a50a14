"""An OUT folder that `exgen generate` wrote (the ess bank, two students, pt and en), made
once per session; each test gets a copy of its own (the page writes its database there)."""

from __future__ import annotations

import shutil

import pytest
from repo_paths import BANKS

from exgen.cli import main as exgen_main


@pytest.fixture(scope="session")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("serve-set") / "out"
    code = exgen_main(["generate", str(BANKS / "ess.yaml"), "--count", "2", "--seed", "serve-test",
                       "--lang", "pt,en", "--format", "md,json", "--out", str(out)])
    assert code == 0
    return out


@pytest.fixture
def out(generated, tmp_path):
    copy = tmp_path / "out"
    shutil.copytree(generated, copy)
    return copy
