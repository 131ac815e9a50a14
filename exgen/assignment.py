"""`exgen nbgrader [SET] --course DIR --assignment NAME`: the nbgrader source assignment.

The files are written to a staging folder first. There, for a sample of student ids, the
variants a notebook kernel draws from those files (exgen.nbruntime, no python-control) are
compared with the generator's (every oracle, python-control included), and each solution
cell's answer must grade as right. Only then are the files moved into place: a failure is an
error and leaves the course folder as it was.
"""

from __future__ import annotations

import re
import sys
import tempfile
from pathlib import Path

from exgen.errors import UserError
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
    """For each id: the kernel's variants, read from the written files (exgen.nbruntime), are the
    generator's, and every solution cell's answer grades as right."""
    from grader.compare import evaluate

    from exgen.nbruntime import Assignment

    for sid in ids:
        hw = Assignment.load(sid, folder=folder, environ={})
        for eid, full in first_draws(recipe, seed, sid).items():
            mine = hw.variant(eid)
            if mine.key != full.key or mine.questions != full.questions:
                raise UserError(f"exercise {eid}: the notebook kernel's draw for {sid} differs from the "
                                "generator's (a bug: the kernel skips only the python-control checks)")
        for qid in hw.questions:
            spec = hw.spec(qid)
            verdict = evaluate(spec, hw.solution(qid), hw.lang)
            if not verdict.correct or verdict.score < 1:
                raise UserError(f"question {qid}: the solution cell's answer for {sid} does not grade as "
                                f"right ({verdict.note}: {verdict.feedback})")


def nbgrader_command(args) -> int:
    from exgen.generate import DEFAULT_SEED, resolve_recipe
    from exgen.render import nbgrader as nbr

    name = args.assignment
    if not _NAME.match(name or ""):
        raise UserError(f"--assignment {name!r}: use letters, digits, '_' and '-' (nbgrader's ids)")
    course = Path(args.course)
    if course.exists() and not course.is_dir():
        raise UserError(f"--course {course}: not a folder")
    recipe = resolve_recipe(args.paths)
    lang = args.lang or recipe.languages[0]
    if lang not in recipe.languages:
        raise UserError(f"--lang {lang}: the set has {', '.join(recipe.languages)}")
    seed = args.seed if args.seed is not None else recipe.seed
    if seed is None:
        seed = DEFAULT_SEED
        print("note: no course seed given (--seed or the set's seed:): anyone can reproduce these variants",
              file=sys.stderr)
    course_id = args.course_id or re.sub(r"[^A-Za-z0-9_-]+", "-", course.resolve().name).strip("-") or "course"
    ids = _sample_ids(max(1, args.check_ids))
    questions = nbr.questions_of(recipe, first_draws(recipe, str(seed), ids[0]))
    # everything is written to a staging folder and checked there, through the runtime a kernel
    # uses; only then moved into place: a failure leaves the course as it was
    source = course / "source"
    source.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=f".{name}.", dir=source) as stage:
        staged = nbr.write_files(Path(stage), name, recipe, seed=str(seed), lang=lang, questions=questions)
        verify(recipe, str(seed), Path(stage), ids)
        written = []
        config = course / "nbgrader_config.py"
        if not config.exists():
            written.append(atomic_write_text(config, nbr.config_text(course_id)))
        written += nbr.install(staged, source / name)
    total = sum(q.points for q in questions)
    print(f"assignment {name}: {len(recipe.entries)} exercises, {len(questions)} questions, {total:g} points "
          f"({lang}); {max(1, args.check_ids)} sample students verified")
    for path in written:
        print(f"  {path}")
    print(f"next: cd {course} && nbgrader generate_assignment {name}")
    return 0
