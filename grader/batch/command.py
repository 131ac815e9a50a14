"""``grader grade``: the batch's stages in order, key and responses in, the reports out.

read the key (:mod:`grader.key`) -> read and plan the responses (:mod:`.responses`) -> grade
in the sandbox pool (:mod:`.run`) -> build the reports (:mod:`.reports`) -> write them
into a new folder, synced once and renamed into place, with a manifest of them, removing only the files an earlier
run's manifest lists that this run did not write.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from grader import key as answer_key
from grader.batch import moodle, reports
from grader.batch.errors import GradeInputError
from grader.batch.plan import grading_tasks
from grader.batch.responses import read_responses
from grader.batch.run import run_grading, warm_up, warm_up_specs

__all__ = ["DEFAULT_JOBS", "DEFAULT_TIMEOUT", "Summary", "grade_file", "grade_command"]

DEFAULT_JOBS = 2
DEFAULT_TIMEOUT = 2.0


@dataclasses.dataclass
class Summary:
    """What :func:`grade_file` did (the same figures are in ``report.json``)."""

    out_dir: str
    layout: str
    delimiter: str
    encoding: str
    lang: str
    records: int            # CSV records after the header, each accounted for in report.json
    students: int           # rows of grades.csv
    unknown_students: int
    answers_graded: int     # answers sent to the grader
    could_not_grade: int    # timeouts and dead workers among them
    reported: int           # records listed as reported in summary.md
    files: list = dataclasses.field(repr=False)  # written, relative to out_dir, sorted


def _default_evaluate():
    from grader.compare import evaluate

    return evaluate


def _validate_specs(key: answer_key.Key) -> None:
    """The structure of every spec, through grader.compare.validate_spec (no SymPy)."""
    from grader.compare import validate_spec

    for sid in sorted(key.entries):
        entry = key.entries[sid]
        specs = [(qid, spec) for qid, spec in entry.answers.items()]
        specs += [(qid, f["spec"]) for qid, fields in entry.fields.items() for f in fields]
        for qid, spec in specs:
            try:
                validate_spec(spec)
            except Exception as exc:  # SpecError, one line
                text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                raise GradeInputError(f"{key.source}: student {sid!r}, question {qid!r}: "
                                      f"{text}") from None


def grade_file(key_path, csv_path, out_dir=None, lang=None, jobs: int = DEFAULT_JOBS,
               timeout: float = DEFAULT_TIMEOUT, *, evaluate=None, pool=None, roster=None,
               grade_max: float | None = None) -> Summary:
    """Grade a CSV of responses against a key; write the output files; return a Summary.

    ``evaluate(spec, answer, lang=...)`` defaults to ``grader.evaluate`` (pass another module
    level function to test); ``pool`` lets a caller reuse a :class:`grader.sandbox.Pool`.
    A key with variant entries (a Moodle export's) reads the CSV as Moodle's quiz Responses
    report (:mod:`.moodle`: ``roster`` matches its users, ``grade_max`` is the maximum of the
    quiz's grade item) and also writes the file for Moodle's grade import.
    """
    if jobs is None or int(jobs) < 1:
        raise GradeInputError("--jobs must be at least 1")
    if timeout is None or not (float(timeout) > 0):
        raise GradeInputError("--timeout must be a positive number of seconds")
    try:
        key = answer_key.read(key_path)
    except answer_key.KeyFileError as exc:
        raise GradeInputError(str(exc)) from None
    preload = ()
    if evaluate is None:
        evaluate = _default_evaluate()
        _validate_specs(key)
        preload = ("grader.answers",)  # SymPy imported once here, not in every worker
    csv_path = Path(csv_path)
    quiz = None
    if key.of_kind("variant"):
        quiz = moodle.read_report(csv_path, key, roster, lang, grade_max)
        key, responses, cells, tasks = quiz.key, quiz.responses, quiz.cells, quiz.tasks
    else:
        responses = read_responses(csv_path, key, lang)
        cells, tasks = grading_tasks(key, responses.plan)
    out = Path(out_dir) if out_dir else csv_path.parent / f"{csv_path.stem}-grades"
    if out.exists() and not out.is_dir():
        raise GradeInputError(f"{out}: exists and is not a directory")

    if preload and tasks and pool is None:
        warm_up(warm_up_specs(key), evaluate)  # the key's text is in the grader's (en) syntax
    results = run_grading(tasks, evaluate, responses.lang, int(jobs), float(timeout), pool,
                          preload)
    if quiz is not None:
        quiz.fold(results)
    else:
        for (sid, qid, _spec, _answer), result in zip(tasks, results):
            cells[(sid, qid)]["result"] = result
    files, report = reports.build(key, responses, cells, len(tasks), timeout, csv_path.name)
    if quiz is not None:
        files.update(quiz.outputs(report))
    files[MANIFEST] = _manifest(files)
    _write(out, files)
    totals = report["totals"]
    return Summary(out_dir=str(out), layout=responses.layout.kind,
                   delimiter=responses.delimiter, encoding=responses.encoding,
                   lang=responses.lang, records=report["input"]["records"],
                   students=totals["students"], unknown_students=totals["unknown_students"],
                   answers_graded=totals["answers_graded"],
                   could_not_grade=totals["could_not_grade"], reported=totals["reported_rows"],
                   files=sorted(files))


MANIFEST = "manifest.json"
_MANIFEST_FORMAT = "grader-grade-manifest"


def _manifest(files: dict[str, bytes]) -> bytes:
    """The list of the files a run wrote (itself included): what the next run may remove."""
    names = sorted(set(files) | {MANIFEST})
    return (json.dumps({"format": _MANIFEST_FORMAT, "version": 1, "files": names},
                       ensure_ascii=False, indent=1) + "\n").encode("utf-8")


def _earlier_files(out: Path) -> list[str]:
    """The files an earlier run's manifest lists (none when there is no readable manifest)."""
    path = out / MANIFEST
    try:
        if path.is_symlink() or not path.is_file():
            return []
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return []
    if not isinstance(data, dict) or data.get("format") != _MANIFEST_FORMAT:
        return []
    names = data.get("files")
    return [n for n in names if isinstance(n, str)] if isinstance(names, list) else []


def _inside(real_out: Path, path: Path) -> bool:
    """Whether ``path`` (followed through any link) stays inside the real ``--out`` folder."""
    try:
        return path.resolve().is_relative_to(real_out)
    except (OSError, RuntimeError):
        return False


def _check_no_link_out(out: Path, files) -> None:
    """Refuse to write when a folder the run writes into is a link leaving ``--out`` (a notes
    folder linked as ``feedback``): nothing is written or removed through it."""
    real_out = out.resolve()
    folders = sorted({Path(f).parent for f in files} - {Path(".")})
    for folder in folders:
        path = out / folder
        if os.path.lexists(path) and not _inside(real_out, path):
            raise GradeInputError(f"{path}: a link to a folder outside {out}; nothing is "
                                  "written through it: remove the link or choose another --out")


STAGING_PREFIX = ".grader-run-"


def _same_bytes(path: Path, data: bytes) -> bool:
    try:
        return not path.is_symlink() and path.is_file() and path.stat().st_size == len(data) \
            and path.read_bytes() == data
    except OSError:
        return False


def _in_folder(path: Path, made: set) -> Path:
    """``path``, its folder made first unless ``made`` (the folders made so far) has it."""
    if path.parent not in made:
        path.parent.mkdir(parents=True, exist_ok=True)
        made.add(path.parent)
    return path


def _write(out: Path, files: dict[str, bytes]) -> None:
    """The run's files, each whole or not at all: those that changed are written into a new
    folder inside ``out`` without an fsync each, synced once, then renamed into place (the
    feedback files first, then grades.csv, summary.md, report.json and the manifest: a reader
    that sees the report sees everything it names). Then the files an earlier run's manifest
    lists that this run did not write are removed (never another file, and never through a
    link leaving ``out``)."""
    stage = None
    try:
        out.mkdir(parents=True, exist_ok=True)
        _check_no_link_out(out, files)
        for left in out.glob(STAGING_PREFIX + "*"):   # a run killed while writing
            if left.is_dir() and not left.is_symlink():
                shutil.rmtree(left, ignore_errors=True)
        earlier = _earlier_files(out)
        order = sorted(f for f in files if f.startswith("feedback/")) + \
            ["grades.csv", "summary.md", "report.json"]
        order += sorted(set(files) - set(order) - {MANIFEST}) + [MANIFEST]
        changed = [name for name in order if not _same_bytes(out / name, files[name])]
        if changed:
            stage = Path(tempfile.mkdtemp(dir=out, prefix=STAGING_PREFIX))
            staged: set = set()
            for name in changed:
                target = _in_folder(stage / name, staged)
                with open(target, "wb") as fh:
                    fh.write(files[name])
                os.chmod(target, 0o644)
            os.sync()   # once for the whole run, before any file is renamed into place
            made: set = set()
            for name in changed:
                os.replace(stage / name, _in_folder(out / name, made))
        real_out = out.resolve()
        for name in sorted(set(earlier) - set(files)):
            parts = Path(name).parts
            if not parts or Path(name).is_absolute() or ".." in parts or name.startswith("."):
                continue
            stale = out / name
            if not os.path.lexists(stale) or not _inside(real_out, stale.parent):
                continue
            if stale.is_symlink() or stale.is_file():
                stale.unlink()
    except OSError as exc:
        raise GradeInputError(f"{out}: cannot write: {exc.strerror or exc}") from None
    finally:
        if stage is not None:
            shutil.rmtree(stage, ignore_errors=True)


def grade_command(args) -> int:
    """``grader grade``: 0 when graded (even with reported rows), 2 on a user error."""
    try:
        summary = grade_file(args.key, args.responses, getattr(args, "out", None),
                             lang=getattr(args, "lang", None),
                             jobs=getattr(args, "jobs", None) or DEFAULT_JOBS,
                             timeout=getattr(args, "timeout", None) or DEFAULT_TIMEOUT,
                             roster=getattr(args, "roster", None),
                             grade_max=getattr(args, "grade_max", None))
    except GradeInputError as exc:
        print(f"grader: error: {exc}", file=sys.stderr)
        return 2
    print(f"graded {summary.students} students ({summary.answers_graded} answers, "
          f"{summary.could_not_grade} could not be graded, {summary.reported} rows reported) "
          f"-> {summary.out_dir}")
    return 0
