"""Seeds and keys: a draw is determined by (course seed, set, exercise, student, attempt)::

    digest = sha256(f"{course_seed}\\x1f{set_id}\\x1f{exercise_id}\\x1f{student_id}\\x1f{attempt}")
    rng = random.Random(int.from_bytes(digest, "big"))

Seeds are derived with hashlib; only integer operations of ``random.Random`` are used
(``randrange``), whose results are the same on every Python version and machine. Without the
course seed a draw cannot be guessed (a ProblemSet carries only a fingerprint)."""

from __future__ import annotations

import hashlib
import random
from fractions import Fraction

import sympy

KEY_LENGTH = 8  # hex digits of a variant key


def derive_seed(course_seed: str, set_id: str, exercise_id: str, student_id: str, attempt: int = 0) -> bytes:
    text = f"{course_seed}\x1f{set_id}\x1f{exercise_id}\x1f{student_id}\x1f{attempt}"
    return hashlib.sha256(text.encode("utf-8")).digest()


def make_rng(digest: bytes) -> random.Random:
    return random.Random(int.from_bytes(digest, "big"))


def seed_fingerprint(course_seed: str) -> str:
    """A short hash of the course seed: tells two runs apart without revealing the seed."""
    return hashlib.sha256(f"exgen-fingerprint\x1f{course_seed}".encode("utf-8")).hexdigest()[:12]


def canonical(value) -> str:
    """An exact value as stable text (for keys): integers and p/q exactly, else SymPy's str."""
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
    if isinstance(value, sympy.Integer):
        return str(int(value))
    if isinstance(value, sympy.Rational):
        return f"{value.p}/{value.q}"
    return str(value)


def value_text(value) -> str:
    """An exact value in the grader's syntax (grader.text when present)."""
    try:
        from grader.text import format_value
    except ImportError:  # pragma: no cover - grader.text is part of the package
        return canonical(value)
    return format_value(value)


def variant_key(exercise_id: str, params: dict) -> str:
    """Short stable id of a draw: a hash of the exercise id and the exact parameter values."""
    text = exercise_id + "".join(f"\x1f{name}={canonical(params[name])}" for name in sorted(params))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:KEY_LENGTH]
