"""The batch's user error: a missing file, an unusable key or CSV."""

from __future__ import annotations

__all__ = ["GradeInputError"]


class GradeInputError(Exception):
    """A user error (missing file, unusable key or CSV): one line, exit code 2."""
