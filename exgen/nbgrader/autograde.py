"""`exgen nbgrader autograde --course DIR --assignment NAME`: grades a student's code cannot change.

nbgrader grades in the student's kernel, after the student's code ran in it: whatever a test
cell computes there, that code could have replaced. So the grade is computed here, before any
kernel starts, in this process (no student code runs in it):

1. every submission ``submitted/<student>/<assignment>/<assignment>.ipynb`` is read as JSON and
   each answer is read from the text of its cells with `ast` (exgen.nbgrader.reading), never
   executed; the student is the name of the submission's folder; the expected answers are drawn
   from the instructor's ``source/<assignment>/`` files and graded in bounded workers. A
   notebook handed in under another name (the only exgen notebook of the folder) is graded too,
   and copied to the expected name so that nbgrader runs it;
2. ``nbgrader autograde`` runs as usual: its kernels run the student's code (the exgen cells
   do nothing there at autograde, see exgen.nbgrader.runtime);
3. the gradebook (an SQLite file) is put back as it was before the run, since a kernel could
   have written anything in it; then this run's records are written through nbgrader's
   gradebook API: each submission with the time of its ``timestamp.txt`` (read in step 1),
   ``auto_score`` of each test cell, ``needs_manual_grade`` for an answer that is not a literal
   or could not be graded, manual scores and extra credit as they were before the run, and the
   late penalty nbgrader's ``AssignLatePenalties`` gives these grades (nbgrader's run computed
   it from the kernels' scores, 0 at autograde); in ``autograded/`` each test cell
   shows this grading's verdict, the setup and exercise cells the student's id, fingerprint and
   statements (drawn here), and every traceback is cut to its last line. A submission whose kernel died (nbgrader then deletes its autograded folder and
   records no score) gets its grades all the same, and an autograded notebook built from the
   source and the submitted answer cells, so that ``nbgrader generate_feedback`` covers it.

What is read after nbgrader ran is imported before it runs (the kernel runs as the same user
and could rewrite files a later import would read), and the files of ``source/<assignment>/``
are put back as they were if a kernel changed them.
"""

from __future__ import annotations

import fnmatch
import json
import re
import shutil
import subprocess
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from exgen.model.errors import UserError
from exgen.render.common import atomic_write_bytes, atomic_write_text

MAX_NOTEBOOK = 20_000_000  # bytes of a submitted notebook that are read (answers are tiny)


@dataclass
class QuestionGrade:
    qid: str
    test_id: str  # the test cell's grade id
    points: float
    got: float
    review: bool  # needs an instructor: not a literal, unreadable, or not graded in time
    status: str  # the reading's: value, blank, computed, unreadable
    lines: tuple[str, ...]


@dataclass
class SubmissionGrade:
    student: str
    notebook: str  # the file graded (relative to the submission folder), "" when none
    questions: list[QuestionGrade] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def got(self) -> float:
        return sum(q.got for q in self.questions)


def _load_notebook(path: Path) -> dict | None:
    try:
        if path.stat().st_size > MAX_NOTEBOOK:
            return None
        data = json.loads(path.read_bytes())
    except (OSError, ValueError, RecursionError):
        return None
    return data if isinstance(data, dict) else None


def _is_ours(nb: dict, set_id: str) -> bool:
    meta = nb.get("metadata")
    exgen = meta.get("exgen") if isinstance(meta, dict) else None
    return isinstance(exgen, dict) and exgen.get("set") == set_id


def find_notebook(folder: Path, name: str, set_id: str) -> tuple[Path | None, bool]:
    """The notebook to grade in a submission folder and whether it was renamed: ``name``, else
    the only other notebook there made from this assignment (by its metadata)."""
    expected = folder / name
    if expected.is_file():
        return expected, False
    others = [p for p in sorted(folder.glob("*.ipynb")) if p.is_file()]
    ours = [p for p in others if (nb := _load_notebook(p)) is not None and _is_ours(nb, set_id)]
    if len(ours) == 1:
        return ours[0], True
    return None, False


def grade_notebook(hw, nb: dict | None, lang: str, timeout: float) -> list[QuestionGrade]:
    """Every question of one student, from the notebook's text (None: nothing handed in).
    ``hw.identity`` becomes the one of autograde (the typed id kept, to be pointed out)."""
    from exgen.nbgrader.interface import ID_VARIABLE
    from exgen.nbgrader.notebook import grade_id
    from exgen.nbgrader.reading import BLANK, read_answers
    from exgen.nbgrader.words import words
    from grader import notebook as gnb

    variables = [info["variable"] for info in hw.questions.values()]
    readings = read_answers(nb, [*variables, ID_VARIABLE]) if nb is not None else {v: BLANK for v in variables}
    typed = readings.get(ID_VARIABLE, BLANK).value
    # as a kernel at autograde would see it: the folder's id, and what the student typed
    hw.identity = gnb.Identity(hw.student_id, "autograde", str(typed).strip()[:gnb.MAX_ID] if typed else "")
    notices = tuple(n for n in (hw.identity.notice(lang),) if n)
    out = []
    for qid, info in hw.questions.items():
        spec, points, var = hw.answer_spec(qid), float(info["points"]), info["variable"]
        reading = readings[var]
        if reading.status in ("computed", "unreadable"):
            result = gnb.CellGrade(0.0, True, (*notices, f"[grader] manual ({reading.status})",
                                               words(lang)[reading.status].format(name=var)))
        else:
            value = reading.value if reading.status == "value" else gnb.MISSING
            try:
                result = gnb.grade_answer(spec, value, points=points, lang=lang, name=var, notices=notices,
                                          timeout=timeout)
            except (TypeError, ValueError, OverflowError, RecursionError):  # a literal no answer type reads
                result = gnb.CellGrade(0.0, True, (*notices, "[grader] manual (unreadable)",
                                                   words(lang)["unreadable"].format(name=var)))
        out.append(QuestionGrade(qid, grade_id("test", qid), points, result.got, result.review, reading.status,
                                 result.lines))
    return out


# ------------------------------------------------------------------ the autograded notebooks


def _short_errors(nb, root: Path) -> None:
    """Every error output as its last line, the course folder's path taken out."""
    prefixes = sorted({str(root), str(root.resolve())}, key=len, reverse=True)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                line = f"{out.get('ename', 'Error')}: {out.get('evalue', '')}"
                for prefix in prefixes:
                    line = line.replace(prefix, "…")
                out["traceback"] = [re.sub(r"\x1b\[[0-9;]*m", "", line)]


def shown_outputs(hw) -> dict[str, list]:
    """What the setup and exercise cells show for this student (the kernel shows nothing at
    autograde): the id and fingerprint, each statement and its figures."""
    import base64

    from nbformat import v4

    from exgen.nbgrader.notebook import grade_id

    def markdown(text):
        return v4.new_output("display_data", data={"text/markdown": text, "text/plain": text})

    out = {"setup": [markdown(hw.header_markdown())]}
    for eid in hw.entries:
        pngs = [v4.new_output("display_data", data={"image/png": base64.b64encode(png).decode("ascii"),
                                                    "text/plain": "<Figure>"})
                for png in hw.statement_figures_png(eid)]
        out[grade_id("show", eid)] = [markdown(hw.exercise_markdown(eid)), *pngs]
    return out


def _verdicts(grades: dict[str, QuestionGrade], header: str) -> dict[str, list]:
    from nbformat import v4

    return {gid: [v4.new_output("stream", name="stdout", text="\n".join((header, *q.lines)) + "\n")]
            for gid, q in grades.items()}


def _put_outputs(nb, outputs: dict[str, list]) -> None:
    for cell in nb.cells:
        gid = cell.get("metadata", {}).get("nbgrader", {}).get("grade_id")
        if cell.cell_type == "code" and gid in outputs:
            cell.outputs = outputs[gid]


def _rebuilt(source_nb, submitted: dict | None, note: str):
    """An autograded notebook for a submission nbgrader left without one: the instructor's
    cells, the student's answer cells (by grade id), no outputs, and a note on top."""
    import nbformat
    from nbformat import v4

    nb = nbformat.from_dict(json.loads(json.dumps(source_nb)))
    theirs = {}
    for cell in (submitted or {}).get("cells", []) if isinstance(submitted, dict) else []:
        meta = cell.get("metadata", {}) if isinstance(cell, dict) else {}
        gid = meta.get("nbgrader", {}).get("grade_id") if isinstance(meta.get("nbgrader"), dict) else None
        if gid:
            theirs[gid] = cell
    from exgen.nbgrader.reading import cell_source

    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution"):
            cell.source = cell_source(theirs[meta["grade_id"]]) if meta["grade_id"] in theirs \
                else "# YOUR CODE HERE\nraise NotImplementedError()"
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nb.cells.insert(0, v4.new_markdown_cell(f"> {note}", id="exgen-note"))
    return nb


# ------------------------------------------------------------------------------ the command


def _coursedir(course: Path):
    """The course's nbgrader configuration and its CourseDirectory."""
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config import Config
    from traitlets.config.loader import PyFileConfigLoader

    config_file = course / "nbgrader_config.py"
    config = PyFileConfigLoader(config_file.name, path=str(course)).load_config() if config_file.is_file() else Config()
    coursedir = CourseDirectory(config=config)
    coursedir.root = str(course.resolve())
    return config, coursedir


def _snapshot(folder: Path) -> dict[Path, bytes]:
    return {p: p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _own_path(root: Path, path: Path) -> None:
    """``path`` (a file under the folder ``root``) free to be read and written as itself: a link
    a kernel put at it or at a folder from ``root`` down (writing through it would reach any
    file, the instructor's included) is removed, and so is a folder put at it."""
    parts = path.relative_to(root).parts
    for p in (root.joinpath(*parts[:i]) for i in range(len(parts) + 1)):
        if p.is_symlink():
            p.unlink()
        elif p == path and p.is_dir():
            shutil.rmtree(p)


def _timestamp(folder: Path):
    """The submission's time as nbgrader reads it from ``timestamp.txt`` (None: none there)."""
    from nbgrader.utils import parse_utc

    try:
        text = (folder / "timestamp.txt").read_text(encoding="utf-8").strip()
        return parse_utc(text) if text else None
    except (OSError, ValueError, OverflowError):
        return None


def _put_back(db_path: Path, content: bytes) -> None:
    """The SQLite gradebook as it was, without a journal a kernel left (SQLite would replay it)."""
    for suffix in ("-journal", "-wal", "-shm"):
        db_path.with_name(db_path.name + suffix).unlink(missing_ok=True)
    atomic_write_bytes(db_path, content)


def autograde_command(args) -> int:
    with warnings.catch_warnings():  # nbgrader.api's SQLAlchemy deprecation warnings
        warnings.simplefilter("ignore")
        return _autograde(args)


def _autograde(args) -> int:
    import nbformat
    from nbformat import v4
    from nbgrader.api import Gradebook, MissingEntry
    from nbgrader.preprocessors import AssignLatePenalties

    from exgen.nbgrader.assignment import Assignment, AssignmentError, read_data
    from exgen.nbgrader.runtime import AUTOGRADE_TIMEOUT
    from exgen.nbgrader.words import words

    course, name = Path(args.course), args.assignment
    source = course / "source" / name
    try:
        data = read_data(source)
    except AssignmentError as exc:
        raise UserError(f"{source}: {exc} (run `exgen nbgrader` first)") from None
    lang = data["lang"]
    source_nb = nbformat.read(source / f"{name}.ipynb", as_version=4)
    config, coursedir = _coursedir(course)
    submitted = Path(coursedir.root) / coursedir.submitted_directory
    students = sorted(p.parent.name for p in submitted.glob(f"*/{name}") if p.is_dir())
    if args.student:  # a glob, as nbgrader's --student
        students = [s for s in students if fnmatch.fnmatchcase(s, args.student)]
    if not students:
        raise UserError(f"no submissions of {name} in {submitted} (submitted/<student>/{name}/)")

    # 1. the grades, before any kernel starts
    started = time.perf_counter()
    results: dict[str, SubmissionGrade] = {}
    submitted_nbs: dict[str, dict | None] = {}
    shown: dict[str, dict[str, list]] = {}
    timestamps = {}  # read before a kernel could rewrite them
    hw = None
    for sid in students:
        folder = submitted / sid / name
        path, renamed = find_notebook(folder, f"{name}.ipynb", data["set"])
        nb = _load_notebook(path) if path is not None else None
        result = SubmissionGrade(sid, path.name if path is not None else "")
        target = folder / f"{name}.ipynb"
        if renamed and (target.is_symlink() or target.exists()):
            # a folder (or a broken link) by that name: nothing is written over it
            result.notes.append(f"graded {path.name}; {name}.ipynb there is not a notebook file (nbgrader ran none)")
        elif renamed:
            atomic_write_bytes(target, path.read_bytes())
            result.notes.append(f"graded {path.name} as {name}.ipynb (copied to that name for nbgrader)")
        if path is not None and nb is None:
            result.notes.append(f"{path.name} is not a readable notebook: every answer is blank")
        if path is None:
            result.notes.append(f"no {name}.ipynb: every answer is blank")
        hw = Assignment.of_student(sid, source, like=hw)
        result.questions = grade_notebook(hw, nb, lang, AUTOGRADE_TIMEOUT)
        results[sid] = result
        submitted_nbs[sid] = nb
        shown[sid] = shown_outputs(hw)
        timestamps[sid] = _timestamp(folder)

    static_seconds = time.perf_counter() - started

    # what a kernel could change: the instructor's files, the manual grades and (an SQLite
    # file) the whole gradebook, put back once nbgrader has run as it was before; this run's
    # records are then written again (submissions, grades, late penalties)
    kept_source = _snapshot(source)
    manual: dict[tuple[str, str], tuple] = {}
    db_path = Path(coursedir.db_url.removeprefix("sqlite:///")) if coursedir.db_url.startswith("sqlite:///") else None
    if db_path is None or db_path.exists():
        with Gradebook(coursedir.db_url, coursedir.course_id) as gb:
            for sid, result in results.items():
                for q in result.questions:
                    try:
                        g = gb.find_grade(q.test_id, name, name, sid)
                    except MissingEntry:
                        continue
                    manual[(sid, q.test_id)] = (g.manual_score, g.extra_credit)

    kept_db = db_path.read_bytes() if db_path is not None and db_path.is_file() else None

    # 2. nbgrader's own run: the kernels' feedback
    cmd = [sys.executable, "-m", "nbgrader", "autograde", name, *(["--force"] if args.force else []),
           *([f"--student={args.student}"] if args.student else []), *args.nbgrader_args]
    run = subprocess.run(cmd, cwd=course, check=False)  # a failed submission: graded all the same

    changed = [p for p, content in kept_source.items() if not p.is_file() or p.read_bytes() != content]
    for p in changed:
        atomic_write_bytes(p, kept_source[p])
    for p in sorted(set(_snapshot(source)) - set(kept_source)):
        p.unlink()
    if kept_db is not None:
        _put_back(db_path, kept_db)

    # 3. the grades through the gradebook API, the verdicts in the autograded notebooks
    try:
        gb = Gradebook(coursedir.db_url, coursedir.course_id)
        gb.find_assignment(name)
    except MissingEntry:
        raise UserError(f"assignment {name} is not in the gradebook: run `nbgrader generate_assignment {name}` "
                        "first") from None
    with gb:
        for sid, result in results.items():
            try:
                gb.find_submission(name, sid)
            except MissingEntry:
                gb.update_or_create_student(sid)
            when = {"timestamp": timestamps[sid]} if timestamps[sid] is not None else {}
            gb.update_or_create_submission(name, sid, **when)
            for q in result.questions:
                g = gb.find_grade(q.test_id, name, name, sid)
                g.auto_score = q.got
                g.manual_score, g.extra_credit = manual.get((sid, q.test_id), (None, None))
                g.needs_manual_grade = q.review or g.manual_score is not None
            gb.db.commit()
    # the late penalty as nbgrader's autograde assigns it (its plugin, the course's settings),
    # of these grades: nbgrader's run computed it from the kernels' scores, 0 at autograde
    late = AssignLatePenalties(config=config)
    for sid in results:
        late.preprocess(v4.new_notebook(), {"nbgrader": {"notebook": name, "assignment": name, "student": sid,
                                                         "db_url": coursedir.db_url}})
    with Gradebook(coursedir.db_url, coursedir.course_id) as gb:
        for sid, result in results.items():
            penalty = gb.find_submission(name, sid).late_submission_penalty
            if penalty:
                result.notes.append(f"late: a penalty of {penalty:g} points")
    autograded = Path(coursedir.root) / coursedir.autograded_directory
    labels = words(lang)
    for sid, result in results.items():
        path = autograded / sid / name / f"{name}.ipynb"
        _own_path(autograded, path)
        by_test = {q.test_id: q for q in result.questions}
        try:
            nb = nbformat.read(path, as_version=4)
        except (OSError, ValueError, KeyError, AttributeError):  # none (a dead kernel), or not a notebook
            result.notes.append("nbgrader left no autograded notebook (its kernel died?): rebuilt from the answers")
            nb = _rebuilt(source_nb, submitted_nbs[sid], labels["kernel_stopped"])
            path.parent.mkdir(parents=True, exist_ok=True)
        _put_outputs(nb, shown[sid] | _verdicts(by_test, labels["static"]))
        _short_errors(nb, course)
        atomic_write_text(path, nbformat.writes(nb, version=4))

    total = sum(float(i["points"]) for i in data["questions"].values())
    print(f"{name}: {len(results)} submissions graded from their text in {static_seconds:.1f} s "
          f"(nbgrader autograde exited with {run.returncode})")
    for sid, result in results.items():
        review = [q.qid for q in result.questions if q.review]
        print(f"  {sid}: {result.got:g}/{total:g}" + (f"; to review by hand: {', '.join(review)}" if review else ""))
        for note in result.notes:
            print(f"    {note}")
    for p in changed:
        print(f"warning: {p} was changed while nbgrader ran (by a kernel?): put back as it was", file=sys.stderr)
    return 0
