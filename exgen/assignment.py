"""`exgen nbgrader [SET] --course DIR --assignment NAME`: the nbgrader source assignment.

Before writing anything it draws the variants of a sample of student ids twice — as the
generator does (every oracle, python-control included) and as a notebook kernel does
(exgen.nbruntime, no python-control) — and checks that both give the same variant and that
each solution cell's answer grades as right. A failure is an error, and nothing is written.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from exgen.errors import UserError

CHECK_IDS = 12  # student ids drawn before writing (see the module docstring)
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")


def _sample_ids(n: int) -> list[str]:
    return [f"exgen-check-{i:03d}" for i in range(1, n + 1)]


def verify(recipe, seed: str, lang: str, ids: list[str]) -> dict:
    """Draw each id's variants both ways; return the first id's variants (for the layout)."""
    from grader.compare import evaluate

    from exgen.nbruntime import expected_text
    from exgen.render.common import question_id
    from exgen.sampling import draw_variant

    first: dict = {}
    for sid in ids:
        for entry in recipe.entries:
            ex = entry.exercise
            full = draw_variant(ex, course_seed=seed, set_id=recipe.id, student_id=sid)
            kernel = draw_variant(ex, course_seed=seed, set_id=recipe.id, student_id=sid, control_oracles=False)
            if full.key != kernel.key or full.variant.questions != kernel.variant.questions:
                raise UserError(f"exercise {ex.id}: the notebook kernel's draw for {sid} differs from the "
                                "generator's (a kind's python-control check changes the draw: a bug)")
            for q in full.variant.questions:
                qid = question_id(full.variant, q)
                spec = dict(q.answer, id=qid)
                verdict = evaluate(spec, expected_text(spec, lang), lang)
                if not verdict.correct or verdict.score < 1:
                    raise UserError(f"question {qid}: the solution cell's answer for {sid} does not grade as "
                                    f"right ({verdict.note}: {verdict.feedback})")
            if sid == ids[0]:
                first[ex.spec.id] = full.variant
    return first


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
    sample = verify(recipe, str(seed), lang, _sample_ids(max(1, args.check_ids)))
    questions = nbr.questions_of(recipe, sample)
    written = nbr.write_assignment(course, name, recipe, seed=str(seed), lang=lang, course_id=course_id,
                                   questions=questions)
    total = sum(q.points for q in questions)
    print(f"assignment {name}: {len(recipe.entries)} exercises, {len(questions)} questions, {total:g} points "
          f"({lang}); {max(1, args.check_ids)} sample students verified")
    for path in written:
        print(f"  {path}")
    print(f"next: cd {course} && nbgrader generate_assignment {name}")
    return 0
