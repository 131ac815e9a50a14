"""What `exgen generate` wrote to OUT, as the page reads it: the answer key (``key.json``),
the access secret (``access.json``), the Markdown sheets (``<lang>/problems|solutions/<id>.md``)
and the figures (``figures/<id>/<name>.png``). Read once at start; nothing here is written."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from exgen.model.errors import UserError
from exgen.render.common import safe_stem
from grader import key as answer_key

__all__ = ["FIGURE_NAME", "Course", "load_course"]

# a figure file name as exgen.render.plots writes it; anything else is never opened
FIGURE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,120}\.png")


@dataclass(frozen=True)
class Course:
    out: Path
    key: answer_key.Key
    secret: str

    @property
    def languages(self) -> tuple[str, ...]:
        return tuple(lang for lang in self.key.languages if lang in ("pt", "en")) or ("en",)

    def lang_or_default(self, lang: str | None) -> str:
        return lang if lang in self.languages else self.languages[0]

    def sheet_text(self, student_id: str, lang: str, which: str) -> str:
        """The Markdown of a student's ``problems`` or ``solutions`` sheet ("" if absent)."""
        path = self.out / lang / which / f"{safe_stem(student_id)}.md"
        try:
            return path.read_text(encoding="utf-8")
        except OSError:
            return ""

    def figure(self, student_id: str, name: str) -> Path | None:
        """The path of one of the student's own figures, or None."""
        if not FIGURE_NAME.fullmatch(name):
            return None
        path = self.out / "figures" / safe_stem(student_id) / name
        return path if path.is_file() else None


def load_course(out) -> Course:
    """Read OUT; UserError (one line) when it is not a folder that `exgen generate` wrote with
    the key and the Markdown sheets."""
    out = Path(out)
    if not out.is_dir():
        raise UserError(f"{out}: no such folder (the OUT folder of `exgen generate`)")
    try:
        key = answer_key.read(out / "key.json")
    except answer_key.KeyFileError as exc:
        raise UserError(f"{exc} (run `exgen generate --format md,json --out {out}`)") from None
    try:
        access = json.loads((out / "access.json").read_text(encoding="utf-8"))
        secret = access["secret"]
        if access.get("format") != "exgen-access" or not re.fullmatch(r"[0-9a-f]{64}", secret):
            raise ValueError
    except (OSError, ValueError, KeyError, TypeError):
        raise UserError(f"{out / 'access.json'}: missing or not an exgen access file "
                        f"(written by `exgen generate` with the key)") from None
    course = Course(out=out, key=key, secret=secret)
    first = min(key.entries) if key.entries else None
    if first is None or not any(course.sheet_text(first, lang, "problems")
                                for lang in course.languages):
        raise UserError(f"{out}: no Markdown sheets (run `exgen generate --format md,json`)")
    return course
