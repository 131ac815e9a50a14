"""Renderers: one module per output format, none knowing any kind.

`RENDERERS[name].write(pset: ProblemSet, out_dir: Path) -> list[Path]` writes the files of
that format (atomically, deterministically) and returns their paths; `RENDERERS[name].NEEDS`
(`exgen.render.needs.Needs`) says what the format needs from the pipeline: the whole set at
once, figures drawn first, pre-generated variants, its own `jobs=N`, a check before anything
is drawn (`pdf.find_engine()` raises UserError when no TeX engine is installed). Heavy
libraries (matplotlib, nbformat) are imported only when a renderer runs.

Formats: md (problem and solution sheets), tex (LaTeX sources), pdf (the .tex compiled with
pdflatex), ipynb (a notebook per student), json (the answer key), moodle (Moodle XML: a
category per exercise, one Cloze question per pre-generated variant). md, tex and pdf also draw
the PNG figures they show (`exgen.render.plots`, each figure drawn once).
"""

from __future__ import annotations

from exgen.render import key, latex, markdown, moodle, notebook, pdf, plots  # noqa: F401
from exgen.render.needs import Needs

RENDERERS = {
    "md": markdown,
    "tex": latex,
    "pdf": pdf,
    "ipynb": notebook,
    "json": key,
    "moodle": moodle,
}
FORMATS = tuple(RENDERERS)

__all__ = ["FORMATS", "RENDERERS", "Needs"]
