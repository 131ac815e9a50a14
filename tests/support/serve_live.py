"""A real `exgen serve` process for the slow tests (bench/serve.py starts and stops it)."""

from __future__ import annotations

import importlib.util

from repo_paths import ROOT

_spec = importlib.util.spec_from_file_location("bench_serve", ROOT / "bench" / "serve.py")
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)
