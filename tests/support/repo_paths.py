"""Where the repository and the test data are, for tests in any folder below tests/."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
BANKS = ROOT / "banks"
