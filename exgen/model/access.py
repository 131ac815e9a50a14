"""Access codes of `exgen serve`: a secret derived one way from the course seed, and a code per
student derived from the secret and the student's id (printed on the student's sheets).

    secret = access_secret(course_seed)       # HMAC-SHA256 of a fixed label under the seed
    code = access_code(secret, "s001")        # "MAN4H-FR3FL"
    codes_match(secret, "s001", typed)        # constant-time comparison of what was typed

Without the course seed (or the secret that `exgen generate` writes beside the key) no code
can be derived; the secret reveals neither the seed nor any draw.
"""

from __future__ import annotations

import base64
import hashlib
import hmac

__all__ = ["ACCESS_CODE_LENGTH", "access_code", "access_secret", "codes_match", "normalize_code"]

ACCESS_CODE_LENGTH = 10  # base32 characters (A-Z, 2-7): 50 bits


def access_secret(course_seed: str) -> str:
    """The secret of a course's access codes, as hex."""
    return hmac.new(course_seed.encode("utf-8"), b"exgen-access-codes", hashlib.sha256).hexdigest()


def access_code(secret: str, student_id: str) -> str:
    """A student's access code, ``XXXXX-XXXXX``."""
    digest = hmac.new(secret.encode("ascii"), student_id.encode("utf-8"), hashlib.sha256).digest()
    text = base64.b32encode(digest).decode("ascii")[:ACCESS_CODE_LENGTH]
    half = ACCESS_CODE_LENGTH // 2
    return f"{text[:half]}-{text[half:]}"


def normalize_code(typed: str) -> str:
    """A code as typed, in the printed form: spaces and dashes dropped, upper case, regrouped."""
    text = "".join(ch for ch in typed if ch not in " -\t").upper()
    half = ACCESS_CODE_LENGTH // 2
    return f"{text[:half]}-{text[half:]}"


def codes_match(secret: str, student_id: str, typed: str) -> bool:
    """Whether ``typed`` is the student's code; the comparison takes the same time whatever
    the text."""
    expected = access_code(secret, student_id).encode("ascii")
    return hmac.compare_digest(expected, normalize_code(typed).encode("utf-8", "replace"))
