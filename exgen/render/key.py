"""The answer key of a problem set (`DIR/key.json`): a `grader.key.Key` with an entry per
student, written by `grader.key` (the one writer of the format, docs/contracts.md). When the
Moodle export is made too (``--format moodle,json``), the key also holds an entry per
pre-generated variant (``exgen.render.cloze``: its id, its fields and their weights), so that
``grader grade`` can regrade the quiz's Responses report.

Every answer spec of every student is there (their mistakes carry feedback in every language
of the bank), with its question id and points; the same set, the same bytes.
"""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path

from exgen.model.variant import ProblemSet
from exgen.render import cloze
from exgen.render.common import languages, pick, question_id
from exgen.render.needs import Needs
from grader import key as answer_key
from grader.files import atomic_write

NEEDS = Needs(whole_set=True, with_variants=True)


def _answers(variant, langs, questions: dict) -> dict:
    answers = {}
    for q in variant.questions:
        qid = question_id(variant, q)
        spec = copy.deepcopy(dict(q.answer))
        spec["id"] = qid
        spec["points"] = answer_key.json_number(q.points)
        answers[qid] = spec
        if qid not in questions:
            questions[qid] = answer_key.Question(
                id=qid, points=float(q.points), exercise=variant.exercise,
                type=spec.get("type", ""),
                title={lang: pick(variant.title, lang) for lang in langs})
    return answers


def build(pset: ProblemSet, variants: ProblemSet | None = None) -> answer_key.Key:
    """The key of the set: the questions table, one student entry per sheet and, given the
    Moodle export's ``variants``, one variant entry per pre-generated variant."""
    langs = tuple(languages(pset))
    questions: dict[str, answer_key.Question] = {}
    entries: dict[str, answer_key.Entry] = {}
    for sheet in pset.sheets:
        answers = {}
        for variant in sheet.variants:
            answers.update(_answers(variant, langs, questions))
        entries[sheet.student.id] = answer_key.Entry(
            id=sheet.student.id, answers=answers, name=sheet.student.name,
            variants={v.exercise: v.key for v in sheet.variants})
    for sheet in variants.sheets if variants is not None else ():
        for variant in sheet.variants:
            vid = cloze.variant_id(variant)
            if vid in entries:  # the same draw for two pseudo-students
                continue
            fields = {question_id(variant, q): f
                      for q, f in zip(variant.questions, cloze.regrade_fields(variant, langs).values())}
            entries[vid] = answer_key.Entry(id=vid, answers=_answers(variant, langs, questions),
                                            kind="variant", exercise=variant.exercise,
                                            fields=fields)
    return answer_key.Key(set=pset.id, languages=langs, questions=tuple(questions.values()),
                          entries=entries)


def dumps(pset: ProblemSet, variants: ProblemSet | None = None) -> str:
    return answer_key.dumps(build(pset, variants))


ACCESS_FILE = "access.json"


def write(pset: ProblemSet, out_dir: Path, variants: ProblemSet | None = None) -> list[Path]:
    """key.json, and beside it access.json: the secret `exgen serve` checks the sheets' access
    codes with (one way from the course seed; like the key, a file for the instructor only)."""
    written = [answer_key.write(build(pset, variants), Path(out_dir) / "key.json")]
    if pset.access_secret:
        access = {"format": "exgen-access", "version": 1, "secret": pset.access_secret}
        path = Path(out_dir) / ACCESS_FILE
        atomic_write(path, json.dumps(access, indent=1, sort_keys=True) + "\n", if_changed=True)
        os.chmod(path, 0o600)
        written.append(path)
    return written
