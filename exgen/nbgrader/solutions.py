"""`exgen nbgrader solutions --course DIR --assignment NAME [--students roster.csv]`: each
student's worked solutions for their own nbgrader variant, to hand out after the deadline.

Writes ``DIR/solutions/NAME/<student>/`` with the student's problems and worked solutions as
Markdown (``<lang>/problems|solutions/<student>.md``) and the solutions as PDF
(``<lang>/tex/<student>-solutions.pdf``), the figures beside them: the renderers of `exgen
generate`, given the variants the notebook drew for that student (exgen.nbgrader.assignment,
from the instructor's ``source/NAME/`` files). And ``DIR/solutions/NAME/answers.json``: for
each student, each answer variable of the notebook and the value a student would write there
as its right answer (``{"s001": {"routh_loop_range": "K > 55/4"}}``).

The students: the roster's, else those with a folder in ``submitted/<student>/NAME/``.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

from exgen.model.errors import UserError
from exgen.render.common import atomic_write_text


def answer_value(hw, qid: str):
    """The value a student writes in the answer cell of ``qid`` to be right: the Python
    literal the answer type gives (``"K > 55/4"``, ``16``, ``True``), as a value."""
    from grader.answers import answer_type

    spec = hw.answer_spec(qid)
    return ast.literal_eval(answer_type(spec.get("type")).literal(spec, hw.lang))


def answers_of(hw) -> dict:
    return {info["variable"]: answer_value(hw, qid) for qid, info in hw.questions.items()}


def problem_set(hws: list):
    """The ProblemSet of these students' nbgrader variants (one language: the notebook's)."""
    from exgen.model.variant import ProblemSet, Student, StudentSheet
    from exgen.sampling.seeds import seed_fingerprint

    first = hws[0]
    lang = first.lang
    return ProblemSet(
        id=first.recipe.id,
        title={lang: first.recipe.title[lang]},
        languages=(lang,),
        sheets=tuple(StudentSheet(student=Student(id=hw.student_id), variants=tuple(hw.variants()))
                     for hw in sorted(hws, key=lambda h: h.student_id)),
        course_seed_fingerprint=seed_fingerprint(str(first.data["seed"])),
    )


def write_student(hw, out: Path, pdf: bool = True) -> list[Path]:
    """One student's folder: problems and solutions in Markdown, the solutions in PDF."""
    from exgen.render import latex, markdown
    from exgen.render.pdf import compile_tex

    pset = problem_set([hw])
    written = markdown.write(pset, out)
    if pdf:
        for tex in latex.write(pset, out):
            if tex.name.endswith("-solutions.tex"):
                written.append(compile_tex(tex))
            elif tex.suffix == ".tex":
                tex.unlink()  # the problems are in Markdown: only the solutions are compiled
    return written


def solutions_command(args) -> int:
    from exgen.commands.generate import read_roster
    from exgen.nbgrader.assignment import Assignment, AssignmentError, read_data

    course, name = Path(args.course), args.assignment
    source = course / "source" / name
    try:
        read_data(source)
    except AssignmentError as exc:
        raise UserError(f"{source}: {exc} (run `exgen nbgrader` first)") from None
    if args.students:
        ids = [s.id for s in read_roster(args.students)]
    else:
        ids = sorted(p.parent.name for p in (course / "submitted").glob(f"*/{name}") if p.is_dir())
        if not ids:
            raise UserError(f"no submissions of {name} in {course / 'submitted'}: give the roster (--students)")
    out = course / "solutions" / name
    answers, hw = {}, None
    for sid in ids:
        hw = Assignment.of_student(sid, source, like=hw)
        write_student(hw, out / sid, pdf=not args.no_pdf)
        answers[sid] = answers_of(hw)
        print(f"  {sid}: variant {hw.fingerprint()} -> {out / sid}")
    path = atomic_write_text(out / "answers.json",
                             json.dumps(answers, indent=1, sort_keys=True, ensure_ascii=False) + "\n")
    print(f"{name}: worked solutions of {len(ids)} students; {path}")
    print("hand out each student's folder yourself: nbgrader release_feedback carries only the feedback HTML")
    return 0
