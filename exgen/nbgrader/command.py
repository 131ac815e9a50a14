"""`exgen nbgrader [SET] --course DIR --assignment NAME`: the nbgrader source assignment.

The files are written to a staging folder first. There, for a sample of student ids, the
variants a notebook kernel draws from those files (exgen.nbgrader.runtime, no python-control) are
compared with the generator's (every oracle, python-control included), and each solution
cell's answer must grade as right. Only then are the files copied into place: a failure is an
error and leaves the course folder as it was.

The notebook draws with a seed derived one way from the course seed and the assignment name
(the release has to carry it): the variants are not those `exgen generate` or the Moodle export
make with the same course seed, and the release reveals nothing about those.
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
import tempfile
from pathlib import Path

from exgen.model.errors import UserError
from exgen.render.common import atomic_write_text

CHECK_IDS = 12  # student ids drawn before writing (see the module docstring)
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")


def _sample_ids(n: int) -> list[str]:
    return [f"exgen-check-{i:03d}" for i in range(1, n + 1)]


def first_draws(recipe, seed: str, sid: str) -> dict:
    """One student's variants as the generator draws them (every oracle)."""
    from exgen.sampling import draw_variant

    return {e.exercise.spec.id: draw_variant(e.exercise, course_seed=seed, set_id=recipe.id, student_id=sid).variant
            for e in recipe.entries}


def verify(recipe, seed: str, folder: Path, ids: list[str]) -> None:
    """For each id: the kernel's variants, read from the written files (exgen.nbgrader.runtime), are the
    generator's, and every solution cell's answer grades as right."""
    from exgen.bank import load_set
    from exgen.nbgrader.assignment import Assignment
    from exgen.nbgrader.interface import DATA_FILE
    from exgen.nbgrader.solutions import answer_value
    from grader.compare import evaluate
    from grader.notebook import answer_text

    # the kernel loads these files without the schema checks: check them here, once
    load_set(folder / json.loads((folder / DATA_FILE).read_text(encoding="utf-8"))["set_file"])
    for sid in ids:
        hw = Assignment.of_student(sid, folder)
        for eid, full in first_draws(recipe, seed, sid).items():
            mine = hw.variant(eid)
            if mine.key != full.key or mine.questions != full.questions:
                raise UserError(f"exercise {eid}: the notebook kernel's draw for {sid} differs from the "
                                "generator's (a bug: the kernel skips only the python-control checks)")
        for qid in hw.questions:
            spec = hw.answer_spec(qid)
            verdict = evaluate(spec, answer_text(answer_value(hw, qid), hw.lang, kind=spec.get("type")), hw.lang)
            if not verdict.correct or verdict.score < 1:
                raise UserError(f"question {qid}: the right answer's literal for {sid} does not grade as "
                                f"right ({verdict.note}: {verdict.feedback})")


def assignment_seed(course_seed: str, assignment: str) -> str:
    """The seed the notebook draws with: derived one way from the course seed, so that the
    release (which must carry it) gives away neither the course seed nor the variants of
    `exgen generate` and Moodle made with it."""
    digest = hashlib.sha256(f"exgen-nbgrader\x1f{course_seed}\x1f{assignment}".encode()).hexdigest()
    return digest[:32]


# settings of nbgrader_config.py an assignment relies on: (text to look for, the line to add)
REQUIRED_SETTINGS = (
    ("add_missing_cells", "c.OverwriteCells.add_missing_cells = True"),
    ("IgnorePattern.enabled", "c.IgnorePattern.enabled = True"),
    ("CourseDirectory.ignore", "c.CourseDirectory.ignore = [...]  # see `exgen nbgrader` on a new folder"),
    ("sanitize_preprocessors", "c.Autograde.sanitize_preprocessors = [...]  # see `exgen nbgrader` on a new folder"),
)


def nbgrader_command(args) -> int:
    from exgen.commands.generate import DEFAULT_SEED, resolve_recipe
    from exgen.nbgrader import notebook as nbr

    name = args.assignment
    if not _NAME.match(name or "") or len(name) > 40:
        raise UserError(f"--assignment {name!r}: use up to 40 letters, digits, '_' and '-' (nbgrader's ids)")
    course = Path(args.course)
    if course.exists() and not course.is_dir():
        raise UserError(f"--course {course}: not a folder")
    target = course / "source" / name
    for folder in (course / "source", target):
        if folder.exists() and not folder.is_dir():
            raise UserError(f"{folder}: exists and is not a folder")
    recipe = resolve_recipe(args.paths)
    lang = args.lang or recipe.languages[0]
    if lang not in recipe.languages:
        raise UserError(f"--lang {lang}: the set has {', '.join(recipe.languages)}")
    course_seed = args.seed if args.seed not in (None, "") else recipe.seed
    if course_seed in (None, ""):
        course_seed = DEFAULT_SEED
        print("note: no course seed given (--seed or the set's seed:): anyone can reproduce these variants",
              file=sys.stderr)
    seed = assignment_seed(str(course_seed), name)
    course_id = args.course_id or re.sub(r"[^A-Za-z0-9_-]+", "-", course.resolve().name).strip("-") or "course"
    ids = _sample_ids(max(1, args.check_ids))
    roster, id_format = [], None
    if args.students:
        from exgen.commands.generate import read_roster
        from exgen.nbgrader.idformat import learn

        roster = read_roster(args.students)
        shape = learn([s.id for s in roster])
        id_format = {"pattern": shape.pattern, "example": shape.example}
    questions = nbr.questions_of(recipe, first_draws(recipe, seed, ids[0]))
    # everything is written to a staging folder and checked there, through the runtime a kernel
    # uses; only then copied into place: a failure leaves the course as it was
    with tempfile.TemporaryDirectory(prefix="exgen-nbgrader-") as stage:
        staged = nbr.write_files(Path(stage), name, recipe, seed=seed, lang=lang, questions=questions,
                                 id_format=id_format)
        verify(recipe, seed, Path(stage), ids)
        try:
            written = nbr.install(staged, target)
            if roster:
                written.append(atomic_write_text(course / STUDENTS_CSV, nbgrader_students_csv(roster)))
            config = course / "nbgrader_config.py"
            if not config.exists():
                written.insert(0, atomic_write_text(config, nbr.config_text(course_id)))
                missing = []
            else:
                text = config.read_text(encoding="utf-8", errors="replace")
                missing = [line for key, line in REQUIRED_SETTINGS if key not in text]
        except OSError as exc:
            raise UserError(f"cannot write the assignment in {target}: {exc.strerror or exc}") from None
    total = sum(q.points for q in questions)
    print(f"assignment {name}: {len(recipe.entries)} exercises, {len(questions)} questions, {total:g} points "
          f"({lang}); {max(1, args.check_ids)} sample students verified")
    for path in written:
        print(f"  {path}")
    for line in missing:
        print(f"note: {course / 'nbgrader_config.py'} exists and lacks a setting these notebooks rely on: {line}",
              file=sys.stderr)
    if id_format:
        print(f"student ids of the roster look like {id_format['example']} ({id_format['pattern']}): the notebook "
              "warns on an id of another shape")
    if roster:
        print(f"next: cd {course} && nbgrader db student import {STUDENTS_CSV} && nbgrader generate_assignment {name}")
    else:
        print(f"next: cd {course} && nbgrader generate_assignment {name}")
    return 0


STUDENTS_CSV = "nbgrader_students.csv"


def nbgrader_students_csv(roster) -> str:
    """The CSV `nbgrader db student import` reads (id, first_name, last_name, email), so that
    `nbgrader export` carries names. The roster has one name: its last word is the last name."""
    import csv
    import io

    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["id", "first_name", "last_name", "email"])
    for student in roster:
        first, _, last = student.name.strip().rpartition(" ")
        if not first:
            first, last = last, ""
        writer.writerow([student.id, first, last, student.email])
    return out.getvalue()



def step_command(step: str, args) -> int:
    """`exgen nbgrader autograde` or `exgen nbgrader solutions` (parsed by exgen.cli)."""
    if step == "autograde":
        from exgen.nbgrader.autograde import autograde_command

        args.nbgrader_args = [a for a in args.nbgrader_args if a != "--"]
        return autograde_command(args)
    from exgen.nbgrader.solutions import solutions_command

    return solutions_command(args)
