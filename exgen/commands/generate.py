"""The pipeline behind `exgen generate` (and the data behind `exgen list`).

    set recipe (or banks) -> students (roster CSV or --count) -> every student's variants
    (sampling, in worker processes with --jobs) -> ProblemSet -> renderers -> summary

Everything is drawn before anything is written, so a bank that cannot be satisfied or an
oracle disagreement leaves the output folder untouched. The result does not depend on
--jobs: each draw is a pure function of (course seed, set, exercise, student, attempt), and
the distinct-variant pass runs in the parent in sorted student order.
"""

from __future__ import annotations

import csv
import io
import math
import os
import re
import sys
import time
import unicodedata
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from grader.files import atomic_write
from exgen.bank import (
    Bank,
    SetRecipe,
    default_banks_dir,
    default_set_path,
    display_path,
    load_any,
    recipe_from_banks,
    shipped_banks,
    shipped_sets,
)
from exgen.model.access import access_secret
from exgen.model.errors import UserError
from exgen.sampling import Built, ContextHelpers, Distinctness, DistinctDraws, Draw, build_try, seed_fingerprint
from exgen.sampling.diversity import AnswerDiversity, answer_fingerprint, tally
from exgen.model.variant import ProblemSet, Student, StudentSheet

DEFAULT_FORMATS = ("md", "json")
DEFAULT_COUNT = 5  # students when neither --students nor --count is given
DEFAULT_SEED = "0"  # used (with a note) when neither --seed nor the set gives one
DEFAULT_OUT = "out"
MAX_STUDENTS = 100_000


# ----------------------------------------------------------------------------- inputs


def resolve_recipe(paths: Sequence[str | os.PathLike] = ()) -> SetRecipe:
    """One set recipe from the command line's paths: one set, or any number of banks, or
    (nothing given) the shipped default set."""
    if not paths:
        default = default_set_path()
        if not default.is_file():
            raise UserError(
                f"no set given and the default set is missing ({default}); "
                "name a set or a bank, or set EXGEN_BANKS to the folder of the banks"
            )
        paths = [default]
    loaded = [load_any(p) for p in paths]
    sets = [x for x in loaded if isinstance(x, SetRecipe)]
    if sets:
        if len(loaded) > 1:
            raise UserError("give one set recipe, or any number of banks, not both or several sets")
        return sets[0]
    return recipe_from_banks([x for x in loaded if isinstance(x, Bank)])


def _norm_header(text: str) -> str:
    text = unicodedata.normalize("NFKD", text)
    text = "".join(ch for ch in text if not unicodedata.combining(ch))
    text = re.sub(r"[^a-z0-9]+", " ", text.lower()).strip()
    return text


# Columns of a Moodle export (en and pt-BR) and of common hand-made rosters, by priority.
_ID_COLUMNS = ("id number", "idnumber", "numero de identificacao", "id", "student id", "matricula", "ra",
               "username", "nome de usuario", "usuario", "email address", "endereco de email",
               "email", "e mail", "endereco de e mail")
_FIRST_COLUMNS = ("first name", "firstname", "given name", "nome", "primeiro nome", "prenome")
_LAST_COLUMNS = ("surname", "last name", "lastname", "family name", "sobrenome", "ultimo nome")
_FULL_COLUMNS = ("full name", "fullname", "name", "nome completo", "student", "aluno")
_EMAIL_COLUMNS = ("email address", "endereco de email", "email", "e mail", "endereco de e mail")


def read_roster(path: str | os.PathLike) -> list[Student]:
    """Students from a roster CSV (as exported by Moodle, en or pt; `,`, `;` or tab).

    The id is the first of these columns that is filled in for every row: ID number /
    Número de identificação, id, matrícula, username / nome de usuário, email. The name is
    First name + Surname (Nome + Sobrenome) or a single name column; the email is Email
    address / Endereço de email.
    """
    shown = display_path(path)
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise UserError(f"{shown}: no such file") from None
    except OSError as exc:
        raise UserError(f"{shown}: cannot read ({exc.strerror})") from None
    for enc in ("utf-8-sig", "cp1252"):
        try:
            text = raw.decode(enc)
            break
        except UnicodeDecodeError:
            continue
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise UserError(f"{shown}:1: expected a header line with the column names (ID number, First name, ...)")
    header_line = lines[0]
    delimiter = max((",", ";", "\t"), key=lambda d: (header_line.count(d), d == ","))
    reader = csv.reader(io.StringIO(text), delimiter=delimiter)
    rows = list(reader)
    header = [_norm_header(h) for h in rows[0]]

    def col(options) -> int | None:
        for name in options:
            if name in header:
                return header.index(name)
        return None

    body = [(i + 2, r) for i, r in enumerate(rows[1:]) if any(cell.strip() for cell in r)]

    def cell(row, idx):
        return row[idx].strip() if idx is not None and idx < len(row) else ""

    id_col = None
    for name in _ID_COLUMNS:
        if name in header:
            idx = header.index(name)
            if all(cell(r, idx) for _, r in body):
                id_col = idx
                break
            if name in ("id number", "idnumber", "numero de identificacao", "id", "student id", "matricula", "ra"):
                filled = [ln for ln, r in body if cell(r, idx)]
                if filled:  # partly filled: a mistake worth stopping for
                    line = next(ln for ln, r in body if not cell(r, idx))
                    raise UserError(f"{shown}:{line}: empty '{rows[0][idx].strip()}' (it is filled in on other rows)")
    if id_col is None:
        found = ", ".join(h.strip() for h in rows[0] if h.strip()) or "none"
        raise UserError(
            f"{shown}:1: no student id column (expected one of: ID number, Número de identificação, id, "
            f"username, Email address; found: {found})"
        )
    first, last, full, email = col(_FIRST_COLUMNS), col(_LAST_COLUMNS), col(_FULL_COLUMNS), col(_EMAIL_COLUMNS)
    if first is not None and last is None and header[first] == "nome" and full is None:
        full, first = first, None  # a lone "Nome" column is the full name
    students: dict[str, Student] = {}
    lines_of: dict[str, int] = {}
    for line, row in body:
        sid = cell(row, id_col)
        if any(ch in sid for ch in "\r\n\x00"):
            raise UserError(f"{shown}:{line}: the id {sid!r} has control characters")
        if sid in students:
            raise UserError(f"{shown}:{line}: duplicate student id '{sid}' (first at line {lines_of[sid]})")
        if first is not None or last is not None:
            name = " ".join(x for x in (cell(row, first), cell(row, last)) if x)
        else:
            name = cell(row, full)
        students[sid] = Student(id=sid, name=name, email=cell(row, email))
        lines_of[sid] = line
    if not students:
        raise UserError(f"{shown}: no students (only a header line)")
    if len(students) > MAX_STUDENTS:
        raise UserError(f"{shown}: more than {MAX_STUDENTS} students")
    return sorted(students.values(), key=lambda s: s.id)


def anonymous_students(count: int) -> list[Student]:
    if not isinstance(count, int) or count < 1:
        raise UserError(f"--count: expected a positive number of students, got {count}")
    if count > MAX_STUDENTS:
        raise UserError(f"--count: at most {MAX_STUDENTS} students")
    width = max(3, len(str(count)))
    return [Student(id=f"s{i:0{width}d}") for i in range(1, count + 1)]


def _split_list(value) -> list[str]:
    if value is None:
        return []
    items = value if isinstance(value, (list, tuple)) else str(value).split(",")
    out: list[str] = []
    for item in items:
        for part in str(item).split(","):
            part = part.strip()
            if part and part not in out:
                out.append(part)
    return out


# ----------------------------------------------------------------------------- drawing

_WORKER: dict[str, Any] = {}


def _init_worker(recipe: SetRecipe, kinds: dict) -> None:
    from exgen.kinds import registry

    registry.install(kinds)
    _WORKER["recipe"] = recipe
    _WORKER["helpers"] = {}


def _build_chunk(recipe: SetRecipe, helpers: dict, chunk: list[tuple[int, dict]]) -> list[Built]:
    out = []
    for entry, raw in chunk:
        ex = recipe.entries[entry].exercise
        if entry not in helpers:
            helpers[entry] = ContextHelpers(ex)
        out.append(build_try(ex, raw, helpers[entry]))
    return out


def _worker_build(chunk: list[tuple[int, dict]]) -> list[Built]:
    import pickle

    built = _build_chunk(_WORKER["recipe"], _WORKER["helpers"], chunk)
    for i, b in enumerate(built):
        if b.error is not None:
            try:
                pickle.dumps(b.error)
            except Exception:  # sent back as text: the parent raises it as the sampler would
                built[i] = Built(error=RuntimeError(f"{type(b.error).__name__}: {b.error}"))
    return built


def _progress(total: int, desc: str, enabled: bool | None):
    from tqdm import tqdm

    if enabled is None:
        enabled = sys.stderr.isatty() and total >= 20
    return tqdm(total=total, desc=desc, unit="variant", file=sys.stderr, disable=not enabled, leave=False)


class _Builder:
    """Builds tries in this process (jobs=1) or in a pool of workers; results in task order."""

    def __init__(self, recipe: SetRecipe, jobs: int):
        from exgen.kinds import registry

        self.recipe = recipe
        self.jobs = jobs
        self.helpers: dict = {}
        self.pool = None
        if jobs > 1:
            self.pool = ProcessPoolExecutor(
                max_workers=jobs, initializer=_init_worker, initargs=(recipe, registry.kinds())
            )

    def build(self, tasks: list[tuple[int, dict]], done=None) -> tuple[list[Built], bool]:
        """What each task (exercise entry, drawn values) gives, and whether the variants are
        fresh objects (unpickled from a worker) rather than ones a kind's memo also holds."""
        # with a pool every build runs in a worker, even a lone one: the workers have already
        # paid for the imports a first build makes (python-control)
        if self.pool is None:
            results = []
            for task in tasks:
                results += _build_chunk(self.recipe, self.helpers, [task])
                if done:
                    done(1)
            return results, False
        # small chunks: builds cost 5-50 ms depending on the kind, the pool balances them and
        # a round ends with little idle time
        size = max(1, math.ceil(len(tasks) / (self.jobs * 32)))
        chunks = [tasks[i : i + size] for i in range(0, len(tasks), size)]
        futures = [self.pool.submit(_worker_build, chunk) for chunk in chunks]
        results = []
        for fut, chunk in zip(futures, chunks):
            results += fut.result()
            if done:
                done(len(chunk))
        return results, True

    def close(self, cancel: bool = False) -> None:
        if self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=cancel)
            self.pool = None


def draw_all(
    recipe: SetRecipe,
    students: Sequence[Student],
    course_seed: str,
    jobs: int = 1,
    progress: bool | None = None,
) -> tuple[dict[tuple[int, str], Draw], list[Distinctness]]:
    """Every student's draw of every exercise of the recipe, kept distinct per exercise.

    The draws are those of `draw_variant` per student and then `assign_distinct` (see
    exgen.sampling), computed by `DistinctDraws` in rounds: each round replays the procedure
    with the builds known so far and builds what it is missing, every exercise at once, each
    distinct set of parameters once, in parallel with --jobs. The result does not depend on
    --jobs."""
    ids = sorted(s.id for s in students)
    jobs = max(1, int(jobs or 1))
    exercises = [
        DistinctDraws(entry.exercise, course_seed=course_seed, set_id=recipe.id, student_ids=ids)
        for entry in recipe.entries
    ]
    bar = _progress(len(recipe.entries) * len(ids), "drawing", progress)
    builder = _Builder(recipe, jobs)
    try:
        while True:
            tasks, owners = [], []
            for e, draws in enumerate(exercises):
                for ident, raw in draws.needs().items():
                    tasks.append((e, raw))
                    owners.append((e, ident))
            if not tasks:
                break
            if bar.total < bar.n + len(tasks):
                bar.total = bar.n + len(tasks)
            built, fresh = builder.build(tasks, done=bar.update)
            for (e, ident), one in zip(owners, built):
                exercises[e].record(ident, one, fresh=fresh)
    except BaseException:
        builder.close(cancel=True)
        raise
    finally:
        bar.close()
    builder.close()
    draws: dict[tuple[int, str], Draw] = {}
    for e, ex_draws in enumerate(exercises):
        for sid in ids:
            draws[(e, sid)] = ex_draws.draws[sid]
    return draws, [ex_draws.report for ex_draws in exercises]


def build_problem_set(
    recipe: SetRecipe,
    students: Sequence[Student],
    course_seed: str,
    languages: Sequence[str] | None = None,
    jobs: int = 1,
    progress: bool | None = None,
) -> tuple[ProblemSet, list[Distinctness]]:
    """Draw everything and assemble the ProblemSet (nothing is written)."""
    langs = tuple(languages or recipe.languages)
    if langs != recipe.languages:
        recipe = _with_languages(recipe, langs)
    draws, reports = draw_all(recipe, students, course_seed, jobs=jobs, progress=progress)
    sheets = []
    for student in sorted(students, key=lambda s: s.id):
        variants = tuple(draws[(e, student.id)].variant for e in range(len(recipe.entries)))
        sheets.append(StudentSheet(student=student, variants=variants))
    pset = ProblemSet(
        id=recipe.id,
        title={lang: recipe.title[lang] for lang in langs},
        languages=langs,
        sheets=tuple(sheets),
        course_seed_fingerprint=seed_fingerprint(course_seed),
        access_secret=access_secret(course_seed),
    )
    return pset, reports


def _with_languages(recipe: SetRecipe, langs: tuple[str, ...]) -> SetRecipe:
    from dataclasses import replace

    bad = [lang for lang in langs if lang not in recipe.languages]
    if bad:
        raise UserError(f"--lang: the set has no '{bad[0]}' text (its languages: {', '.join(recipe.languages)})")
    entries = []
    for entry in recipe.entries:
        spec = entry.exercise.spec
        spec = replace(
            spec,
            languages=langs,
            title={lang: spec.title[lang] for lang in langs},
            statement={lang: spec.statement[lang] for lang in langs},
            questions={
                q: ({**v, "prompt": {lang: v["prompt"][lang] for lang in langs}} if v.get("prompt") else dict(v))
                for q, v in spec.questions.items()
            },
        )
        entries.append(replace(entry, exercise=replace(entry.exercise, spec=spec)))
    return replace(recipe, languages=langs, entries=tuple(entries))


# ----------------------------------------------------------------------------- generate


@dataclass
class Summary:
    """What `exgen generate` did; `text()` is printed and written to DIR/summary.txt."""

    set_id: str
    title: dict
    out_dir: Path
    students: int
    exercises: list[str]
    questions: int
    languages: tuple[str, ...]
    formats: tuple[str, ...]
    files: dict[str, list[Path]] = field(default_factory=dict)  # format -> paths
    distinct: list[Distinctness] = field(default_factory=list)
    answers: list[AnswerDiversity] = field(default_factory=list)  # per question, set order
    notes: list[str] = field(default_factory=list)
    fingerprint: str = ""
    student_ids: frozenset = frozenset()
    timings: dict[str, float] = field(default_factory=dict)  # seconds per phase; never written to a file

    @property
    def all_files(self) -> list[Path]:
        return [p for fmt in self.formats for p in self.files.get(fmt, [])]

    def text(self, relative: bool = False) -> str:
        """`relative`: paths relative to the output folder (summary.txt: same bytes wherever
        the folder is); otherwise as the user would type them."""
        lang = self.languages[0] if self.languages else "en"
        title = self.title.get(lang) or self.set_id
        lines = [
            f"set {self.set_id} ({title}): {self.students} student{'s' if self.students != 1 else ''}, "
            f"{len(self.exercises)} exercise{'s' if len(self.exercises) != 1 else ''} "
            f"({self.questions} question{'s' if self.questions != 1 else ''}), "
            f"languages {', '.join(self.languages)}, course seed fingerprint {self.fingerprint}",
        ]
        out = Path(self.out_dir)
        seen: set[str] = set()
        for fmt in self.formats:
            paths = [p for p in self.files.get(fmt, []) if str(p) not in seen]
            seen.update(str(p) for p in paths)
            if not self.files.get(fmt):
                lines.append(f"  {fmt:<6} (nothing written)")
                continue
            # one line per folder; per-student folders (figures/<student>/) as one line
            groups: dict[str, list[Path]] = {}
            for p in paths:
                parent = Path(p).parent
                label = self._show(parent, out, relative)
                if parent.name in self.student_ids:
                    label = self._show(parent.parent, out, relative).rstrip("/") + "/*"
                groups.setdefault(label, []).append(Path(p))
            for label in sorted(groups):
                members = groups[label]
                if len(members) == 1 and not label.endswith("*"):
                    shown = self._show(members[0], out, relative)
                else:
                    shown = f"{label}/ ({len(members)} files)"
                lines.append(f"  {fmt:<6} {shown}")
        dupes = [d.message() for d in self.distinct if d.message()]
        if dupes:
            lines += [f"warning: {m}" for m in dupes]
        else:
            lines.append("variants: no two students share a variant of any exercise")
        if self.answers:
            lines.append(f"answers over the {self.students} students (distinct, share of the most common):")
            lines += [f"  {d.text()}" for d in self.answers]
            lines += [f"warning: {d.warning()}" for d in self.answers if d.warning()]
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines) + "\n"

    @staticmethod
    def _show(path: Path, out: Path, relative: bool) -> str:
        if relative:
            try:
                return Path(path).resolve().relative_to(out.resolve()).as_posix() or "."
            except ValueError:
                return Path(path).as_posix()
        return display_path(path)


def answer_diversity(recipe: SetRecipe, pset: ProblemSet) -> list[AnswerDiversity]:
    """Each question's distinct expected answers over the students drawn (issue 12)."""
    out = []
    for i, entry in enumerate(recipe.entries):
        answers = [{q.id: answer_fingerprint(q.answer) for q in sheet.variants[i].questions}
                   for sheet in pset.sheets]
        out += tally(entry.exercise.spec, answers)
    return out


def _renderers(formats: Sequence[str]):
    try:
        from exgen.render import RENDERERS
    except ImportError as exc:  # pragma: no cover - part of the package
        raise UserError(f"the renderers are not available ({exc})") from None
    bad = [f for f in formats if f not in RENDERERS]
    if bad:
        raise UserError(f"--format: unknown format '{bad[0]}' (expected one of: {', '.join(RENDERERS)})")
    return RENDERERS


def generate(
    paths: Sequence[str | os.PathLike] = (),
    *,
    students: str | os.PathLike | Sequence[Student] | None = None,
    count: int | None = None,
    seed: str | int | None = None,
    languages: Sequence[str] | str | None = None,
    formats: Sequence[str] | str = DEFAULT_FORMATS,
    out_dir: str | os.PathLike = DEFAULT_OUT,
    jobs: int = 1,
    progress: bool | None = None,
    variants: int = 20,
) -> Summary:
    """Draw every student's variants of a set and write them in every format asked for.

    ``paths``: one set recipe, or banks (every exercise of them), or nothing (the shipped
    default set). ``students``: a roster CSV path or Student objects; else ``count``
    anonymous students s001..; else DEFAULT_COUNT. ``seed``: the course seed (default: the
    set's ``seed``, else "0" with a note). Raises UserError for any user error.
    """
    recipe = resolve_recipe(list(paths))
    fmts = tuple(_split_list(formats)) or DEFAULT_FORMATS
    renderers = _renderers(fmts)
    langs = tuple(_split_list(languages)) or recipe.languages
    needs = {fmt: renderers[fmt].NEEDS for fmt in fmts}
    for fmt in fmts:
        if needs[fmt].preflight is not None:
            needs[fmt].preflight()  # before anything is drawn or written
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out: {display_path(out)} is a file, expected a folder")
    notes = []
    if seed is not None and str(seed) != "":
        course_seed = str(seed)
    elif recipe.seed is not None:
        course_seed = recipe.seed
    else:
        course_seed = DEFAULT_SEED
        notes.append("no course seed given (--seed or the set's seed:): anyone can reproduce these variants")
    if students is not None and count is not None:
        raise UserError("give --students or --count, not both")
    if isinstance(students, (str, os.PathLike)):
        roster = read_roster(students)
    elif students is not None:
        roster = sorted(students, key=lambda s: s.id)
        if len({s.id for s in roster}) != len(roster):
            raise UserError("duplicate student ids")
    else:
        roster = anonymous_students(count if count is not None else DEFAULT_COUNT)

    started = time.perf_counter()
    pset, reports = build_problem_set(recipe, roster, course_seed, languages=langs, jobs=jobs, progress=progress)
    timings = {"draw": time.perf_counter() - started}
    variants_pset = None
    if any(n.variants for n in needs.values()):
        # N pre-generated variants per exercise (pseudo-students v001..), as R/exams does for
        # Moodle; students then draw one at random inside it.
        if not isinstance(variants, int) or variants < 1:
            raise UserError(f"--variants: expected a positive number, got {variants}")
        width = max(3, len(str(variants)))
        pool_ids = [Student(id=f"v{i:0{width}d}") for i in range(1, variants + 1)]
        variants_pset, _ = build_problem_set(recipe, pool_ids, course_seed, languages=langs, jobs=jobs,
                                           progress=progress)

    summary = Summary(
        set_id=recipe.id,
        title=dict(recipe.title),
        out_dir=out,
        students=len(roster),
        exercises=[e.exercise.id for e in recipe.entries],
        questions=sum(len(e.exercise.spec.questions) for e in recipe.entries),
        languages=pset.languages,
        formats=fmts,
        distinct=reports,
        answers=answer_diversity(recipe, pset),
        notes=notes,
        fingerprint=pset.course_seed_fingerprint,
        student_ids=frozenset(s.id for s in roster),
        timings=timings,
    )
    out.mkdir(parents=True, exist_ok=True)
    jobs = max(1, int(jobs or 1))
    pool = None

    def write_format(fmt: str) -> None:
        nonlocal pool
        module = renderers[fmt]
        started = time.perf_counter()
        if needs[fmt].variants:
            written = module.write(variants_pset, out)
        elif needs[fmt].with_variants and variants_pset is not None:
            written = module.write(pset, out, variants=variants_pset)
        elif needs[fmt].jobs and jobs > 1:
            written = module.write(pset, out, jobs=jobs)
        elif jobs > 1 and not needs[fmt].whole_set and len(pset.sheets) > 1:
            if pool is None:
                pool = _render_pool(pset, [], jobs)
            written = _render_in_chunks(pool, fmt, module, pset, out, jobs)
        else:
            written = module.write(pset, out)
        summary.files[fmt] = sorted((Path(p) for p in written), key=lambda p: str(p))
        timings[f"render {fmt}"] = time.perf_counter() - started

    try:
        done: set[str] = set()
        if jobs > 1 and any(n.figures for n in needs.values()) and len(pset.sheets) > 1:
            # the figures of md, tex and pdf first, each distinct picture once, split across
            # the workers; the renderers then find them on disk (fingerprints match)
            from exgen.render import plots

            started = time.perf_counter()
            groups = plots.plan(pset, out)
            pool = _render_pool(pset, groups, jobs)
            futures = [pool.submit(_draw_figures, k, jobs) for k in range(jobs)]
            # meanwhile, here: the formats written whole that show no figure (the key)
            for fmt in fmts:
                if needs[fmt].whole_set and not needs[fmt].figures and not needs[fmt].variants:
                    write_format(fmt)
                    done.add(fmt)
            for fut in futures:
                fut.result()
            timings["figures"] = time.perf_counter() - started
        for fmt in fmts:
            if fmt not in done:
                write_format(fmt)
    finally:
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)
    atomic_write(out / "summary.txt", summary.text(relative=True), sync=False)
    return summary


# A format not written for the whole set (its NEEDS) writes one file per student (and per
# student's figure), so it renders in parallel on chunks of students, byte for byte as one
# call would.
_RENDER: dict[str, Any] = {}


def _init_render(pset: ProblemSet, groups: list) -> None:
    # given to the workers once (inherited, not pickled, when they are forked): tasks name
    # only slices of it
    _RENDER["pset"] = pset
    _RENDER["groups"] = groups


def _render_pool(pset: ProblemSet, groups: list, jobs: int) -> ProcessPoolExecutor:
    return ProcessPoolExecutor(max_workers=jobs, initializer=_init_render, initargs=(pset, groups))


def _draw_figures(part: int, parts: int) -> None:
    from exgen.render import plots

    plots.draw(plots.split(_RENDER["groups"], parts)[part])


def _render_chunk(fmt: str, start: int, stop: int, out: Path) -> list[Path]:
    from dataclasses import replace

    from exgen.render import RENDERERS

    pset = _RENDER["pset"]
    return list(RENDERERS[fmt].write(replace(pset, sheets=pset.sheets[start:stop]), out))


def _render_in_chunks(pool, fmt: str, module, pset: ProblemSet, out: Path, jobs: int) -> list[Path]:
    n = len(pset.sheets)
    size = max(1, math.ceil(n / jobs))  # one chunk per worker: a renderer's setup is not free
    futures = [pool.submit(_render_chunk, fmt, i, min(i + size, n), out) for i in range(0, n, size)]
    written: list[Path] = []
    for fut in futures:
        written += fut.result()
    names = [str(p) for p in written]
    if len(set(names)) != len(names):
        # a file common to all students (an index?): the chunks overwrote each other's; one
        # call for the whole set writes it right (and the per-student files identically)
        written = list(module.write(pset, out))
    return written


def generate_command(args) -> int:
    """`exgen generate`. Attributes of `args`: paths (list), students (roster path or None),
    count (int or None), seed (str or None), lang (comma-separated or None), format
    (comma-separated), out (folder), jobs (int)."""
    summary = generate(
        list(getattr(args, "paths", None) or []),
        students=getattr(args, "students", None),
        count=getattr(args, "count", None),
        seed=getattr(args, "seed", None),
        languages=getattr(args, "lang", None),
        formats=getattr(args, "format", None) or DEFAULT_FORMATS,
        out_dir=getattr(args, "out", None) or DEFAULT_OUT,
        jobs=getattr(args, "jobs", None) or 1,
        variants=getattr(args, "variants", None) or 20,
    )
    text = summary.text()
    sys.stdout.write(text)
    sys.stdout.write(f"summary: {display_path(Path(summary.out_dir) / 'summary.txt')}\n")
    return 0


# ----------------------------------------------------------------------------- list


def list_data(paths: Sequence[str | os.PathLike] = ()) -> dict:
    """Kinds (with descriptions), banks with their exercises, and sets.

    ``paths``: banks or sets to list (default: every shipped bank and set)."""
    from exgen.kinds import registry

    kind_rows = []
    for name, module in sorted(registry.kinds().items()):
        kind_rows.append({
            "name": name,
            "description": dict(getattr(module, "DESCRIPTION", {}) or {}),
            "questions": sorted(getattr(module, "QUESTIONS", {}) or {}),
        })
    if paths:
        files = [Path(p) for p in paths]
    else:
        files = shipped_banks() + shipped_sets()
    banks, sets = [], []
    for f in files:
        item = load_any(f)
        if isinstance(item, SetRecipe):
            sets.append({
                "path": display_path(f),
                "id": item.id,
                "title": dict(item.title),
                "languages": list(item.languages),
                "seed": item.seed is not None,
                "exercises": [
                    {"id": e.exercise.id, "bank": e.bank.id, "exercise": e.exercise.spec.id,
                     "kind": e.exercise.kind,
                     "points": sum(q["points"] for q in e.exercise.spec.questions.values())}
                    for e in item.entries
                ],
            })
        else:
            banks.append({
                "path": display_path(f),
                "id": item.id,
                "title": dict(item.title),
                "languages": list(item.languages),
                "exercises": [
                    {"id": e.id, "kind": e.kind, "title": dict(e.spec.title),
                     "questions": list(e.spec.questions), "max_variants": e.max_variants}
                    for e in item.exercises
                ],
            })
    return {"kinds": kind_rows, "banks": banks, "sets": sets, "banks_dir": display_path(default_banks_dir())}


def _pick(text: dict, lang: str) -> str:
    if not text:
        return ""
    return text.get(lang) or text.get("en") or text[sorted(text)[0]]


def list_text(data: dict, lang: str = "en") -> str:
    lines = ["kinds:"]
    for k in data["kinds"]:
        lines.append(f"  {k['name']:<12} {_pick(k['description'], lang)}")
        if k["questions"]:
            lines.append(f"  {'':<12} questions: {', '.join(k['questions'])}")
    lines.append("banks:" if data["banks"] else "banks: none")
    for b in data["banks"]:
        lines.append(f"  {b['path']}  (bank {b['id']}: {_pick(b['title'], lang)}; {', '.join(b['languages'])})")
        width = max((len(e["id"]) for e in b["exercises"]), default=0)
        for e in b["exercises"]:
            mv = e["max_variants"]
            nv = f", {mv} variant{'s' if mv != 1 else ''} at most" if mv is not None else ""
            lines.append(f"    {e['id']:<{width}}  {e['kind']:<11} {_pick(e['title'], lang)}"
                         f" [{', '.join(e['questions'])}{nv}]")
    if data["sets"]:
        lines.append("sets:")
    for s in data["sets"]:
        seed = "" if s["seed"] else "; no seed"
        lines.append(f"  {s['path']}  (set {s['id']}: {_pick(s['title'], lang)}; {', '.join(s['languages'])}{seed})")
        for e in s["exercises"]:
            pts = e["points"]
            pts = int(pts) if float(pts).is_integer() else pts
            lines.append(f"    {e['id']}  <- {e['bank']}/{e['exercise']} ({e['kind']}, {pts} pt)")
    return "\n".join(lines) + "\n"


def list_command(args) -> int:
    """`exgen list`. Attributes: banks (list of bank/set files; empty: the shipped ones),
    optionally lang."""
    lang = getattr(args, "lang", None) or "en"
    data = list_data(list(getattr(args, "banks", None) or []))
    sys.stdout.write(list_text(data, lang))
    return 0


__all__ = [
    "generate",
    "generate_command",
    "list_command",
    "list_data",
    "read_roster",
    "anonymous_students",
    "build_problem_set",
    "draw_all",
    "resolve_recipe",
    "Summary",
]
