"""PDF: the LaTeX sheets of `exgen.render.latex` compiled with pdflatex.

Files: `DIR/<lang>/tex/<student>-problems.pdf` and `-solutions.pdf` next to their .tex.

Each file is compiled in a temporary folder (`-output-directory`, inside the tex folder so the
result is moved into place with os.replace), from the tex folder so the relative figure paths
resolve; a second run happens only when the log asks for one. Reproducible: SOURCE_DATE_EPOCH=0,
FORCE_SOURCE_DATE=1, and the .tex sets `\\pdftrailerid{}` and omits dates, so the same .tex and
figures give the same PDF bytes with the same TeX installation.

Without pdflatex, `--format pdf` is a UserError saying how to get one. A failed compilation is
one UserError line with the file, the TeX error and its line; the full log is kept next to the
.tex.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from exgen.model.errors import UserError
from exgen.render import latex
from exgen.render.needs import Needs
from exgen.model.variant import ProblemSet

ENGINE = "pdflatex"
APT_PACKAGES = "texlive-latex-base lmodern"
TIMEOUT_S = 180
MAX_RUNS = 3

_RERUN = re.compile(r"Rerun to get|Label\(s\) may have changed|There were undefined references")
_FILE_LINE_ERROR = re.compile(r"^(?:\./)?(?P<file>[^\s:][^:]*):(?P<line>\d+): (?P<msg>.+)$")


def find_engine() -> str:
    """The pdflatex executable, or a UserError telling how to install one."""
    exe = shutil.which(ENGINE)
    if exe is None:
        raise UserError(
            "--format pdf needs pdflatex, which is not installed: install a TeX engine "
            f"(Debian/Ubuntu: `apt-get install {APT_PACKAGES}`; elsewhere TeX Live or MiKTeX), "
            "or use --format tex and compile the .tex files yourself"
        )
    return exe


NEEDS = Needs(whole_set=True, figures=True, jobs=True, preflight=find_engine)


def _tex_error(log: str, output: str) -> str:
    """`file:line: message (l.N context)` from a pdflatex log (or its terminal output)."""
    lines = (log or output).splitlines()
    for k, line in enumerate(lines):
        match = _FILE_LINE_ERROR.match(line)
        if match or line.startswith("! "):
            message = match.group("msg") if match else line[2:]
            where = f"line {match.group('line')}" if match else ""
            context = ""
            for follow in lines[k + 1 : k + 30]:
                if re.match(r"^l\.\d+ ", follow):
                    context = follow.strip()
                    if not where:
                        where = "line " + follow.split()[0][2:]
                    break
            text = f"{where}: {message.strip()}" if where else message.strip()
            if context:
                text += f" [{context}]"
            return text
    for line in reversed(lines):
        if line.strip():
            return line.strip()
    return "no log written"


def compile_tex(tex: Path, exe: str | None = None, timeout: float = TIMEOUT_S) -> Path:
    """Compile one .tex into the .pdf next to it; UserError (one line) when TeX fails."""
    exe = exe or find_engine()
    tex = Path(tex)
    folder = tex.parent.resolve()
    pdf = tex.with_suffix(".pdf")
    kept_log = tex.with_suffix(".log")
    env = dict(os.environ)
    env.update(SOURCE_DATE_EPOCH="0", FORCE_SOURCE_DATE="1", max_print_line="1000")
    tmp = Path(tempfile.mkdtemp(prefix=".pdflatex-", dir=folder))
    try:
        cmd = [
            exe,
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-file-line-error",
            "-no-shell-escape",
            f"-output-directory={tmp}",
            tex.name,
        ]
        for _run in range(MAX_RUNS):
            try:
                proc = subprocess.run(
                    cmd,
                    cwd=folder,
                    env=env,
                    stdin=subprocess.DEVNULL,
                    stdout=subprocess.PIPE,
                    stderr=subprocess.STDOUT,
                    timeout=timeout,
                )
            except subprocess.TimeoutExpired:
                raise UserError(f"pdflatex took more than {timeout:g} s on {tex}; gave up") from None
            log_path = tmp / (tex.stem + ".log")
            log = log_path.read_text("utf-8", errors="replace") if log_path.exists() else ""
            built = tmp / (tex.stem + ".pdf")
            if proc.returncode != 0 or not built.exists():
                output = proc.stdout.decode("utf-8", errors="replace")
                if log_path.exists():
                    shutil.copyfile(log_path, kept_log)
                raise UserError(
                    f"pdflatex failed on {tex}: {_tex_error(log, output)} (log: {kept_log})"
                )
            if not _RERUN.search(log):
                break
        os.replace(built, pdf)
        if kept_log.exists():
            kept_log.unlink()  # a log left by an earlier failure is stale now
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return pdf


def write(pset: ProblemSet, out_dir: Path, jobs: int = 1) -> list[Path]:
    """Write the .tex sheets (and figures), then compile each; `jobs` > 1 compiles in parallel."""
    exe = find_engine()
    written = latex.write(pset, out_dir)
    sources = [p for p in written if p.suffix == ".tex"]
    if jobs > 1 and len(sources) > 1:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            futures = [pool.submit(compile_tex, tex, exe) for tex in sources]
            pdfs = [f.result() for f in futures]  # the first failure in file order is raised
    else:
        pdfs = [compile_tex(tex, exe) for tex in sources]
    return written + pdfs
