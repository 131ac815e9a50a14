"""The JSON answer key the grader reads (`DIR/key.json`), per docs/contracts.md.

`{"format": "exgen-key", "version": 1, "set", "languages", "questions": [...],
"students": {id: {"name", "variants": {exercise: key}, "answers": {qid: spec}}}}` with every
answer spec of every student (their mistakes carry feedback in every language of the bank).
Sorted keys, indent 1, UTF-8 (ensure_ascii=False), trailing newline: same set, same bytes.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

from exgen.render.common import atomic_write_text, json_number, languages, pick, question_id
from exgen.render.needs import Needs
from exgen.model.variant import ProblemSet

FORMAT = "exgen-key"
VERSION = 1
NEEDS = Needs(whole_set=True)


def build(pset: ProblemSet) -> dict[str, Any]:
    """The key as a plain dict."""
    langs = list(languages(pset))
    questions: list[dict[str, Any]] = []
    seen: set[str] = set()
    students: dict[str, Any] = {}
    for sheet in pset.sheets:
        answers: dict[str, Any] = {}
        for variant in sheet.variants:
            for q in variant.questions:
                qid = question_id(variant, q)
                spec = copy.deepcopy(dict(q.answer))
                spec["id"] = qid
                spec["points"] = json_number(q.points)
                answers[qid] = spec
                if qid not in seen:
                    seen.add(qid)
                    questions.append({
                        "id": qid,
                        "exercise": variant.exercise,
                        "points": json_number(q.points),
                        "type": spec.get("type", ""),
                        "title": {lang: pick(variant.title, lang) for lang in langs},
                    })
        students[sheet.student.id] = {
            "name": sheet.student.name,
            "variants": {v.exercise: v.key for v in sheet.variants},
            "answers": answers,
        }
    return {
        "format": FORMAT,
        "version": VERSION,
        "set": pset.id,
        "languages": langs,
        "questions": questions,
        "students": students,
    }


def dumps(pset: ProblemSet) -> str:
    key = build(pset)
    try:
        text = json.dumps(key, sort_keys=True, indent=1, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as err:
        raise ValueError(f"answer key is not plain JSON ({err}); "
                         "answer specs must hold strings, numbers, lists and dicts") from None
    return text + "\n"


def write(pset: ProblemSet, out_dir: Path) -> list[Path]:
    return [atomic_write_text(Path(out_dir) / "key.json", dumps(pset))]
