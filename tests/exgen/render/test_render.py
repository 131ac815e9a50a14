"""Renderers: every format writes its files, deterministically, from Variants built by hand."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
from pathlib import Path

import pytest

from exgen.model.errors import UserError
from exgen.render import RENDERERS, key, latex, markdown, pdf, plots, richtext
from exgen.model.variant import (
    Figure,
    ProblemSet,
    Question,
    Student,
    StudentSheet,
    Variant,
)

# ---------------------------------------------------------------------------- fixtures

from render_fixtures import _ess, _pd, make_pset  # noqa: E402


@pytest.fixture(scope="module")
def pset() -> ProblemSet:
    return make_pset()


@pytest.fixture(scope="module")
def rendered(tmp_path_factory, pset):
    """md, json, ipynb and tex written once into one folder."""
    out = tmp_path_factory.mktemp("out")
    files = {}
    for fmt in ("md", "json", "ipynb", "tex"):
        files[fmt] = RENDERERS[fmt].write(pset, out)
    return out, files


needs_tex = pytest.mark.skipif(
    shutil.which("pdflatex") is None or shutil.which("pdftotext") is None,
    reason="pdflatex/pdftotext not installed (CI installs texlive-latex-base, lmodern, "
    "poppler-utils)",
)


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file()}


# ---------------------------------------------------------------------------- files


def test_registry_has_every_format():
    assert set(RENDERERS) == {"md", "tex", "pdf", "ipynb", "json", "moodle"}
    for module in RENDERERS.values():
        assert callable(module.write)


def test_each_format_writes_the_expected_files(rendered):
    out, files = rendered
    rel = lambda paths: {p.relative_to(out).as_posix() for p in paths}  # noqa: E731
    figures = {"figures/s001/ex2-step.png", "figures/s001/ex3-pz.png",
               "figures/s002/ex2-step.png", "figures/s002/ex3-pz.png"}
    assert rel(files["md"]) == figures | {
        f"{lang}/{kind}/{sid}.md" for lang in ("pt", "en") for kind in ("problems", "solutions")
        for sid in ("s001", "s002")}
    assert rel(files["json"]) == {"key.json"}
    assert rel(files["ipynb"]) == {f"{lang}/notebooks/{sid}.ipynb" for lang in ("pt", "en")
                                   for sid in ("s001", "s002")}
    assert rel(files["tex"]) == figures | {
        f"{lang}/tex/{sid}-{which}.tex" for lang in ("pt", "en") for sid in ("s001", "s002")
        for which in ("problems", "solutions")}
    leftovers = [p for p in out.rglob("*") if p.name.startswith(".")]
    assert leftovers == []  # no temporary files left behind


def test_same_problem_set_gives_the_same_bytes(tmp_path, pset):
    first, second = tmp_path / "a", tmp_path / "b"
    for out in (first, second):
        for fmt in ("md", "json", "ipynb", "tex"):
            RENDERERS[fmt].write(make_pset(), out)
    assert _tree(first) == _tree(second)
    # rerunning into the same folder (figures found up to date) changes nothing either
    before = _tree(first)
    for fmt in ("md", "tex"):
        RENDERERS[fmt].write(pset, first)
    assert _tree(first) == before


# ---------------------------------------------------------------------------- Markdown


def test_markdown_problem_sheet_has_statement_table_and_questions(rendered):
    out, _ = rendered
    text = (out / "pt/problems/s001.md").read_text("utf-8")
    assert text.startswith("# Lista 5 — Controle & Estabilidade — Problemas\n")
    assert "**Aluno(a):** João Conceição (s001)" in text
    assert "ex1 `a3f9c1`" in text
    assert "equação característica $s^4 + 2s^3 + 3s^2 + 6s + K = 0$" in text
    assert "100% das raízes & o **ganho crítico**" in text
    assert "| $s^4$ | $1$ | $3$ | $K$ |" in text
    assert "**(a)** Para que valores de $K$ o sistema é estável? *(2 pontos · `ex1.range`)*" in text
    assert "*(1,5 pontos · `ex1.rhp`)*" in text
    assert "- use a tabela de Routh\n- trate os casos especiais" in text
    assert "Nenhum" not in text  # no solutions on the problem sheet
    assert "../../figures" not in text  # figures of the steps belong to the solutions


def test_markdown_solutions_show_steps_tables_figures_and_checks(rendered):
    out, _ = rendered
    text = (out / "en/solutions/s002.md").read_text("utf-8")
    assert "# Set 5 — Control & Stability — Solutions" in text
    assert "*Answer:* None: $K \\in \\emptyset$." in text
    assert "#### Routh table" in text
    assert "| $s^2$ | $\\varepsilon$ | $K$ |  | zero in the first column replaced by ε |" in text
    assert "*Routh table with $\\varepsilon$*" in text
    assert "row of zeros: derivative of $A(s) = 2s^2 + 8$" in text
    assert "$$A(s) = 2s^2 + 8, \\quad \\frac{dA}{ds} = 4s$$" in text
    assert "](../../figures/s002/ex2-step.png)" in text
    assert (out / "en/solutions" / "../../figures/s002/ex2-step.png").resolve().is_file()
    assert "*Figure:* Step response; the steady-state error is marked." in text
    assert "*Verified by:* roots (numpy.roots at K = 1: 2 in the RHP); stability-set" in text


# ---------------------------------------------------------------------------- key


def test_key_is_json_with_every_students_answers(rendered, pset):
    out, _ = rendered
    raw = (out / "key.json").read_text("utf-8")
    data = json.loads(raw)
    assert raw.endswith("}\n")
    assert raw == json.dumps(data, sort_keys=True, indent=1, ensure_ascii=False) + "\n"
    assert data["format"] == "exgen-key" and data["version"] == 2
    assert data["set"] == "week-05" and data["languages"] == ["pt", "en"]
    assert [q["id"] for q in data["questions"]] == ["ex1.range", "ex1.rhp", "ex2.ess", "ex3.gains"]
    assert data["questions"][0] == {"id": "ex1.range", "exercise": "ex1", "points": 2,
                                    "type": "set",
                                    "title": {"pt": "Estabilidade por Routh–Hurwitz",
                                              "en": "Routh–Hurwitz stability"}}
    assert set(data["students"]) == {"s001", "s002"}
    s2 = data["students"]["s002"]
    assert s2["name"] == "Ana O'Hara"
    assert s2["variants"] == {"ex1": "a3f9c2", "ex2": "b81d04", "ex3": "c0ffe2"}
    assert set(s2["answers"]) == {"ex1.range", "ex1.rhp", "ex2.ess", "ex3.gains"}
    ess = s2["answers"]["ex2.ess"]
    assert ess["expected"] == "1/5" and ess["id"] == "ex2.ess" and ess["points"] == 1
    assert ess["mistakes"][0]["feedback"] == {"pt": "É 1/(1+Kp), não 1/Kp.",
                                              "en": "It is 1/(1+Kp), not 1/Kp."}
    assert s2["answers"]["ex1.rhp"]["points"] == 1.5
    assert s2["answers"]["ex3.gains"]["expected"] == {"K_P": "16", "K_D": "2"}
    assert "É 1/(1+Kp)" in raw  # UTF-8, not \u escapes
    # the variant's own answer dict is left untouched
    assert "id" not in pset.sheets[1].variants[1].questions[0].answer


def test_key_refuses_values_that_are_not_plain_json():
    import sympy

    bad = make_pset()
    q = bad.sheets[0].variants[1].questions[0]
    q.answer["expected"] = sympy.Rational(1, 4)
    with pytest.raises(ValueError, match="not plain JSON"):
        key.dumps(bad)


# ---------------------------------------------------------------------------- notebook


def test_notebook_validates_and_has_a_cell_per_answer(rendered):
    import nbformat

    out, _ = rendered
    nb = nbformat.read(out / "pt/notebooks/s001.ipynb", as_version=4)
    nbformat.validate(nb)
    assert nb.metadata["kernelspec"]["name"] == "python3"
    code = [c.source for c in nb.cells if c.cell_type == "code"]
    assert "SelfCheck(" in code[0] and code[-1] == "sheet.save(answers)"
    assert [c.split("=")[0].strip() for c in code[1:-1]] == [
        'answers["ex1.range"]', 'answers["ex1.rhp"]', 'answers["ex2.ess"]', 'answers["ex3.gains"]']
    md = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    assert "equação característica" in md
    assert "| $s^4$ | $1$ | $3$ | $K$ |" in md
    assert "key.json" not in md + "\n".join(code)
    ids = [c.id for c in nb.cells]
    assert len(ids) == len(set(ids))


def test_a_students_notebook_self_checks_without_a_key_and_hands_in_what_grader_grade_reads(
        rendered, tmp_path, monkeypatch, capsys):
    """Only its own student's data (no other id, no seed); the cells run as they are; the CSV
    they write is graded by `grader grade` with the whole key."""
    import json

    import nbformat

    from grader.cli import main as grader_main

    out, _ = rendered
    key = json.loads((out / "key.json").read_text("utf-8"))
    students = sorted(key["students"])
    assert len(students) > 1
    nb = nbformat.read(out / "pt/notebooks/s001.ipynb", as_version=4)
    text = nbformat.writes(nb)
    for other in students:
        assert other == "s001" or other not in text
    namespace: dict = {}
    monkeypatch.chdir(tmp_path)
    for cell in nb.cells:
        if cell.cell_type == "code":
            exec(cell.source, namespace)
    sheet = namespace["sheet"]
    assert set(sheet.specs) == {"ex1.range", "ex1.rhp", "ex2.ess", "ex3.gains"}
    assert capsys.readouterr().out.count("✘") == 4  # every answer cell checked: all blank
    # right answers, typed the way a student would
    from grader.answers import answer_type

    answers = {qid: answer_type(spec["type"]).typed_text(spec, "pt") for qid, spec in sheet.specs.items()}
    sheet.check("ex1.range", answers)
    assert "✔" in capsys.readouterr().out
    sheet.check("ex1.range", {"ex1.range": "]0; 1["})
    assert "✘" in capsys.readouterr().out
    csv_path = sheet.save(answers)
    assert csv_path.name == "answers-s001.csv"
    assert grader_main(["grade", str(out / "key.json"), str(csv_path), "--out", str(tmp_path / "report")]) == 0
    report = json.loads((tmp_path / "report" / "report.json").read_text("utf-8"))
    assert "s001" in json.dumps(report) and '"score"' in json.dumps(report)


# ---------------------------------------------------------------------------- figures


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    return struct.unpack(">II", data[16:24])


def test_pngs_have_fixed_size_and_no_software_or_time_metadata(rendered):
    out, _ = rendered
    for path in sorted((out / "figures").rglob("*.png")):
        data = path.read_bytes()
        assert _png_size(path) == (500, 320)
        assert b"Software" not in data and b"matplotlib" not in data.lower()
        assert b"tIME" not in data


def test_language_dependent_labels_give_one_png_per_language(tmp_path):
    base = _ess(3)
    fig = base.figures[0]
    data = dict(fig.data)
    data["series"] = [dict(data["series"][1], label={"pt": "saída", "en": "output"})]
    worded = Figure(fig.name, fig.kind, data, fig.caption)
    variant = Variant(**{**base.__dict__, "figures": (worded,)})
    ps = ProblemSet("w", {"pt": "t", "en": "t"}, ("pt", "en"),
                    (StudentSheet(Student("s9"), (variant,)),))
    written = markdown.write(ps, tmp_path)
    names = sorted(p.relative_to(tmp_path).as_posix() for p in written if p.suffix == ".png")
    assert names == ["figures/s9/ex2-step.en.png", "figures/s9/ex2-step.pt.png"]
    assert "ex2-step.pt.png" in (tmp_path / "pt/solutions/s9.md").read_text("utf-8")
    assert "ex2-step.en.png" in (tmp_path / "en/solutions/s9.md").read_text("utf-8")


def test_stale_figure_is_redrawn(tmp_path, pset):
    plots.write(pset, tmp_path)
    target = tmp_path / "figures/s001/ex2-step.png"
    good = target.read_bytes()
    other = tmp_path / "figures/s001/ex3-pz.png"
    target.write_bytes(other.read_bytes())  # e.g. left by a run with another seed
    plots.write(pset, tmp_path)
    assert target.read_bytes() == good


# ---------------------------------------------------------------------------- rich text


def test_latex_escapes_prose_and_keeps_math():
    text = "Ganho_1 com 50% & #2 {x} ~ ^ $a_1 + b^2 \\% ε$ e **negrito $K$**, ε → ∞\n\n- um\n- dois"
    tex = richtext.to_latex(text)
    assert tex.startswith(r"Ganho\_1 com 50\% \& \#2 \{x\} \textasciitilde{} \textasciicircum{} ")
    assert r"$a_1 + b^2 \% \varepsilon $" in tex
    assert r"\textbf{negrito $K$}" in tex
    assert r"\ensuremath{\varepsilon} \ensuremath{\to} \ensuremath{\infty}" in tex
    assert "\\begin{itemize}\n\\item um\n\\item dois\n\\end{itemize}" in tex
    assert richtext.to_latex("$$x^2$$") == r"\[ x^2 \]"
    assert richtext.to_latex("preço: \\$5") == r"preço: \$5"


def test_markdown_keeps_rich_text():
    text = "A & B_1: $x_1$  \n\n\n**forte** e $$y$$ fim\n- a\n  b\n- c"
    assert richtext.to_markdown(text) == "A & B_1: $x_1$\n\n**forte** e\n$$y$$\nfim\n\n- a\n  b\n- c"
    assert richtext.markdown_cell("$|x|$ a|b") == "$\\|x\\|$ a\\|b"


def test_unclosed_math_is_one_line_user_error(tmp_path):
    with pytest.raises(UserError) as err:
        richtext.to_latex("ganho $K > 0 e mais texto")
    assert "unclosed '$'" in str(err.value) and "\n" not in str(err.value)
    base = _pd(1)
    broken = Variant(**{**base.__dict__, "statement": {"pt": "$$x", "en": "$$x"}})
    ps = ProblemSet("w", {"pt": "t", "en": "t"}, ("pt", "en"),
                    (StudentSheet(Student("s1"), (broken,)),))
    with pytest.raises(UserError) as err:
        latex.write(ps, tmp_path)
    assert str(err.value).startswith("exercise ex3 (pt): unclosed '$$'")


def test_odd_student_ids_get_safe_distinct_file_names(tmp_path):
    ps = ProblemSet("w", {"en": "t"}, ("en",),
                    (StudentSheet(Student("a/b c"), (_pd(1),)),
                     StudentSheet(Student("a b/c"), (_pd(2),))))
    written = [p for p in markdown.write(ps, tmp_path) if p.suffix == ".md"]
    assert len(written) == 4 and len({p.name for p in written}) == 2
    assert all(p.parent.parent.parent == tmp_path for p in written)


# ---------------------------------------------------------------------------- LaTeX / PDF


def test_tex_has_escaped_prose_and_routh_tabular(rendered):
    out, _ = rendered
    tex = (out / "pt/tex/s001-solutions.tex").read_text("utf-8")
    assert r"\pdftrailerid{}" in tex
    assert r"100\% das raízes \& o \textbf{ganho crítico}" in tex
    assert r"ganho\_1 ajustável" in tex
    assert r"\begin{tabular}{r|ccc>{\raggedright\arraybackslash\footnotesize}p{5.2cm}}" in tex
    assert r"$s^2$ & $\varepsilon$ & $K$ &  & zero na 1ª coluna substituído por \ensuremath{\varepsilon} \\" in tex
    assert r"\exgenfig{{../../figures/s001/ex2-step}.png}" in tex
    problems = (out / "pt/tex/s001-problems.tex").read_text("utf-8")
    assert "Nenhum" not in problems and r"\subsection*{Resolução}" not in problems


def test_pdf_without_tex_engine_says_how_to_get_one(monkeypatch, tmp_path, pset):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(UserError) as err:
        pdf.write(pset, tmp_path)
    message = str(err.value)
    assert "pdflatex" in message and "apt-get install texlive-latex-base" in message
    assert "\n" not in message
    assert not any(tmp_path.iterdir())  # nothing written before failing


def _pdftotext(path: Path) -> str:
    return subprocess.run(["pdftotext", "-enc", "UTF-8", str(path), "-"], check=True,
                          capture_output=True).stdout.decode("utf-8")


@needs_tex
def test_pdf_compiles_with_text_and_is_reproducible(tmp_path):
    small = ProblemSet("w5", make_pset().title, ("pt", "en"), make_pset().sheets[:1])
    first = pdf.write(small, tmp_path / "a", jobs=2)
    pdfs = sorted(p for p in first if p.suffix == ".pdf")
    assert [p.relative_to(tmp_path / "a").as_posix() for p in pdfs] == [
        "en/tex/s001-problems.pdf", "en/tex/s001-solutions.pdf",
        "pt/tex/s001-problems.pdf", "pt/tex/s001-solutions.pdf"]
    problems = _pdftotext(tmp_path / "a/pt/tex/s001-problems.pdf")
    assert "equação característica" in problems
    assert "João Conceição" in problems
    assert "100% das raízes & o ganho crítico" in problems
    solutions = _pdftotext(tmp_path / "a/pt/tex/s001-solutions.pdf")
    assert "Polinômio auxiliar" in solutions and "Verificado por" in solutions
    assert "Routh table" in _pdftotext(tmp_path / "a/en/tex/s001-solutions.pdf")
    pdf.write(small, tmp_path / "b")
    for p in pdfs:
        other = tmp_path / "b" / p.relative_to(tmp_path / "a")
        assert other.read_bytes() == p.read_bytes(), p.name
    assert not [p for p in (tmp_path / "a").rglob("*") if p.name.startswith(".")]


@needs_tex
def test_tex_error_is_one_line_with_the_tex_message(tmp_path):
    base = _pd(1)
    broken = Variant(**{**base.__dict__, "statement": {"en": "Bad $\\nosuchmacro{x}$ here."}})
    ps = ProblemSet("w", {"en": "t"}, ("en",), (StudentSheet(Student("s1"), (broken,)),))
    with pytest.raises(UserError) as err:
        pdf.write(ps, tmp_path)
    message = str(err.value)
    assert "\n" not in message
    assert "s1-problems.tex" in message and "Undefined control sequence" in message
    assert "nosuchmacro" in message  # the TeX context line
    assert (tmp_path / "en/tex/s1-problems.log").is_file()


def test_a_figure_does_not_depend_on_the_figures_drawn_before_it(tmp_path, pset):
    plots.write(pset, tmp_path / "all")
    alone = ProblemSet(pset.id, pset.title, pset.languages, pset.sheets[1:])
    plots.write(alone, tmp_path / "alone")
    for name in ("ex2-step.png", "ex3-pz.png"):
        assert (tmp_path / "alone/figures/s002" / name).read_bytes() == \
            (tmp_path / "all/figures/s002" / name).read_bytes()


def test_a_picture_does_not_depend_on_the_pictures_drawn_before_it_in_the_same_canvas():
    # the canvas reuses one Axes per kind of figure: limits, aspect, colours and labels of
    # one picture must not leak into the next
    figures = [_ess(3).figures[0], _pd(1).figures[0], _ess(7).figures[0], _pd(4).figures[0]]
    canvas = plots.Canvas()
    try:
        in_a_row = [canvas.png(f, "en", "fp") for f in figures]
        backwards = [canvas.png(f, "en", "fp") for f in reversed(figures)][::-1]
    finally:
        canvas.close()
    alone = []
    for f in figures:
        fresh = plots.Canvas()
        try:
            alone.append(fresh.png(f, "en", "fp"))
        finally:
            fresh.close()
    assert in_a_row == backwards == alone
    assert len(set(in_a_row)) == len(figures)


def test_students_with_the_same_figure_share_one_drawing(tmp_path):
    same = (_ess(3), _pd(1))
    sheets = (StudentSheet(Student("a1"), same), StudentSheet(Student("b2"), same),
              StudentSheet(Student("c3"), (_ess(4), _pd(1))))
    ps = ProblemSet("w", {"pt": "t", "en": "t"}, ("pt", "en"), sheets)
    groups = plots.plan(ps, tmp_path)
    paths = {fp: sorted(p.relative_to(tmp_path).as_posix() for p in group) for fp, _, _, group in groups}
    assert sorted(paths.values()) == [
        ["figures/a1/ex2-step.png", "figures/b2/ex2-step.png"],
        ["figures/a1/ex3-pz.png", "figures/b2/ex3-pz.png", "figures/c3/ex3-pz.png"],
        ["figures/c3/ex2-step.png"],
    ]
    written = plots.write(ps, tmp_path)
    assert len(written) == 6 and all(p.is_file() for p in written)
    assert (tmp_path / "figures/a1/ex2-step.png").read_bytes() == (tmp_path / "figures/b2/ex2-step.png").read_bytes()
    assert (tmp_path / "figures/a1/ex2-step.png").read_bytes() != (tmp_path / "figures/c3/ex2-step.png").read_bytes()
    # every student still gets their own file, as the sheets link it
    assert "](../../figures/b2/ex2-step.png)" in markdown.render_solutions(ps, sheets[1], "en")


def test_a_figure_no_step_names_belongs_to_the_statement(tmp_path):
    import nbformat

    base = _ess(3)
    plain = Variant(**{**base.__dict__, "steps": base.steps[:1]})  # no step shows "step"
    ps = ProblemSet("w", {"pt": "t", "en": "t"}, ("pt", "en"),
                    (StudentSheet(Student("s7"), (plain,)),))
    markdown.write(ps, tmp_path)
    assert "](../../figures/s7/ex2-step.png)" in (tmp_path / "pt/problems/s7.md").read_text("utf-8")
    RENDERERS["ipynb"].write(ps, tmp_path)
    nb = nbformat.read(tmp_path / "en/notebooks/s7.ipynb", as_version=4)
    statement = next(c for c in nb.cells if c.id == "ex2-statement")
    assert "![step](attachment:ex2-step.png)" in statement.source
    assert set(statement.attachments["ex2-step.png"]) == {"image/png"}


def test_a_step_naming_a_missing_figure_is_a_bug_not_a_silent_gap(tmp_path):
    base = _ess(3)
    broken = Variant(**{**base.__dict__, "figures": ()})
    ps = ProblemSet("w", {"en": "t"}, ("en",), (StudentSheet(Student("s7"), (broken,)),))
    with pytest.raises(ValueError, match="figure 'step'"):
        markdown.write(ps, tmp_path)


def test_layout_is_round_limits_around_the_data_and_shared_by_similar_pictures():
    ess3, ess4 = _ess(3).figures[0], _ess(4).figures[0]
    lay = plots.layout(ess3, "en")
    assert lay == plots.layout(ess3, "en")  # a pure function of the data
    assert lay.kind == "response" and lay.xlim == (0.0, 10.0)  # the window is [min t, max t]
    ys = [v for s in ess3.data["series"] for v in s["y"]]
    assert lay.ylim[0] < min(ys) and max(ys) < lay.ylim[1]  # a margin: no line on a spine
    assert lay.yticks[0] >= lay.ylim[0] and lay.yticks[-1] <= lay.ylim[1]
    assert set(lay.xticks) == {float(k) for k in range(11)}
    assert plots.layout(ess4, "en") == lay  # another gain, the same background
    pz = plots.layout(_pd(1).figures[0], "en")
    (x0, x1), (y0, y1) = pz.xlim, pz.ylim
    box = ((plots._RIGHT - plots._LEFT) * plots.WIDTH_IN) / ((plots._TOP - plots._BOTTOM) * plots.HEIGHT_IN)
    assert (x1 - x0) / (y1 - y0) == pytest.approx(box)  # equal aspect, filling the axes box
    for re_, im_ in _pd(1).figures[0].data["poles"] + _pd(1).figures[0].data["zeros"]:
        assert x0 < re_ < x1 and y0 < im_ < y1
    (step,) = {round(b - a, 9) for a, b in zip(pz.xticks, pz.xticks[1:])}
    assert x0 / step == round(x0 / step) and x1 / step == round(x1 / step)  # on the ticks
    flat = Figure("f", "response", {"t": [0.0, 1.0], "series": [{"y": [2.0, 2.0]}]}, {})
    low, high = plots.layout(flat, "en").ylim
    assert low < 2.0 < high


def test_split_keeps_each_background_in_one_part_and_the_pictures_do_not_change(tmp_path):
    sheets = tuple(StudentSheet(Student(f"s{k:02}"), (_ess(k % 5 + 2), _pd(k % 3)))
                   for k in range(12))
    ps = ProblemSet("w", {"en": "t"}, ("en",), sheets)
    groups = plots.plan(ps, tmp_path / "parts")
    parts = plots.split(groups, 3)
    assert plots.split(groups, 3) == parts  # deterministic
    assert sorted(g[0] for part in parts for g in part) == sorted(g[0] for g in groups)
    homes: dict = {}
    for i, part in enumerate(parts):
        for group in part:
            homes.setdefault(plots.layout(group[1], group[2]), set()).add(i)
    assert all(len(h) == 1 for h in homes.values())
    assert sum(1 for part in parts if part) > 1  # the work is shared
    for part in parts:  # each part in its own canvas, as the --jobs workers do
        plots.draw(part)
    plots.write(ps, tmp_path / "one")
    assert _tree(tmp_path / "parts") == _tree(tmp_path / "one")


def test_png_is_an_rgb_png_with_its_fingerprint_and_density():
    from io import BytesIO

    from PIL import Image

    canvas = plots.Canvas()
    try:
        data = canvas.png(_ess(3).figures[0], "en", "f" * 64)
    finally:
        canvas.close()
    image = Image.open(BytesIO(data))
    image.load()
    assert image.mode == "RGB" and image.size == (500, 320)
    assert image.info[plots.FINGERPRINT_KEY] == "f" * 64
    assert image.info["dpi"] == pytest.approx((100, 100), abs=0.01)
    assert image.getpixel((2, 2)) == (255, 255, 255)  # the opaque white figure


def test_a_label_mathtext_cannot_read_is_drawn_as_plain_text_and_leaks_into_nothing():
    good = _ess(3).figures[0]
    data = dict(good.data)
    data["series"] = [dict(data["series"][1], label="$\\frac{a$")]
    bad = Figure(good.name, good.kind, data, good.caption)
    assert plots.layout(bad, "en", safe=True).xlabel == "t (s)"  # every label, plain
    canvas = plots.Canvas()
    try:
        in_a_row = [canvas.png(f, "en", "fp") for f in (good, bad, good, bad)]
    finally:
        canvas.close()
    assert in_a_row[0] == in_a_row[2] != in_a_row[1] == in_a_row[3]
    fresh = plots.Canvas()
    try:
        assert fresh.png(bad, "en", "fp") == in_a_row[1]
    finally:
        fresh.close()


def test_a_background_drawn_again_is_the_same_pixels():
    figures = [_ess(3).figures[0], _pd(1).figures[0], _ess(9).figures[0], _pd(2).figures[0]]
    many, one = plots.Canvas(), plots.Canvas()
    one.KEEP = 1  # every background is drawn again when it comes back
    try:
        kept = [many.png(f, "en", "fp") for f in figures + figures]
        redrawn = [one.png(f, "en", "fp") for f in figures + figures]
    finally:
        many.close()
        one.close()
    assert kept == redrawn and kept[:4] == kept[4:]


def test_numeric_prompts_state_the_precision_they_want():
    """Issue 11: every prompt of an answer typed as decimals says how many significant figures
    it wants (3 by default, or the spec's own); counts, choices and specs with their own rtol
    say nothing."""
    from exgen.render.common import prompt_of
    from exgen.render.markdown import question_markdown

    def question(answer):
        return Question(id="q", prompt={"pt": "Quanto vale $K^*$?", "en": "What is $K^*$?"},
                        answer=answer, points=1, solution={"pt": "", "en": ""})

    number = question({"type": "number", "expected": "15/2"})
    assert prompt_of(number, "en") == "What is $K^*$? (give 3 significant figures)"
    assert question_markdown(number, 0, "pt") == (
        "**(a)** Quanto vale $K^*$? (dê 3 algarismos significativos)")
    four = question({"type": "set", "expected": "(0, 15/2)", "variable": "K", "precision": 4})
    assert prompt_of(four, "en").endswith("(give 4 significant figures)")
    for answer in ({"type": "integer", "expected": "2"},
                   {"type": "choice", "expected": "a", "options": {"a": "A", "b": "B"}},
                   {"type": "number", "expected": "15/2", "rtol": 1e-3}):
        assert prompt_of(question(answer), "en") == "What is $K^*$?"
