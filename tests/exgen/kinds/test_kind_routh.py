"""Kind `routh` and banks/routh.yaml: every exercise over many seeds, graded by the grader; the
notes' examples as fixed cases; the oracle is never silent."""

from __future__ import annotations

import pytest
import sympy
from kindcheck import (
    answer,
    check_rich_texts,
    distinct,
    drawn_twice,
    exercise_ids,
    exercise_yaml,
    grade,
    graded_mistakes,
    one_variant,
)
from repo_paths import ROOT
from shipped import KEPT

from exgen import bank
from exgen.kinds import BuildContext, OracleDisagreement, Reject
from exgen.kinds.base import BUILDS
from exgen.kinds.routh import KIND as kind
from exgen.model.errors import UserError
from exgen.model.variant import ProblemSet, Student, StudentSheet
from exgen.render import latex as latex_render
from exgen.render import markdown
from exgen.sampling import ContextHelpers, GenerationError, draw_variant

BANK = ROOT / "banks" / "routh.yaml"
SEEDS = KEPT
LANGS = ("pt", "en")


def expected_text(value) -> str:
    if isinstance(value, list):
        return "\n".join(", ".join(str(c) for c in row) for row in value)
    return str(value)


@pytest.fixture(scope="module")
def routh_bank():
    return bank.load_bank(BANK)


drawn = distinct("routh")


def build_with(routh_bank, exercise_id, **params):
    """Build one variant of a bank exercise with the given parameter values (no cache)."""
    ex = routh_bank.exercise(exercise_id)
    ctx = BuildContext(exercise=ex.spec, params={k: sympy.sympify(v) for k, v in params.items()},
                       languages=ex.spec.languages, helpers=ContextHelpers(ex))
    return kind.compose(ctx)


# ------------------------------------------------------------------------------ the bank


def test_bank_covers_what_the_issue_asks(routh_bank):
    ids = {ex.id for ex in routh_bank.exercises}
    assert len(ids) >= 8
    filters = {ex.id: ex.spec.filters for ex in routh_bank.exercises}
    # the special case is drawn (test_filters_hold_and_structures_vary), not fixed by a filter,
    # wherever it is asked
    assert all("special_case" not in filters[ex.id] for ex in routh_bank.exercises if "special_case" in ex.spec.questions)
    assert "union" in {f.get("range_shape") for f in filters.values()}
    assert any(f.get("critical_gain") for f in filters.values())
    asked = set().union(*(ex.spec.questions for ex in routh_bank.exercises))
    assert asked == set(kind.QUESTIONS)
    assert routh_bank.exercise("routh_loop").spec.setup["G"] == "(s + a)/(s (s + sigma b) (s + c))"


@pytest.mark.parametrize("exercise_id", exercise_ids("routh"))
def test_every_answer_is_graded_right_and_every_mistake_as_itself(drawn, exercise_id):
    ex, variants = drawn[exercise_id]
    assert len(variants) >= 10, "too few distinct variants"
    notes_seen = set()
    for m, verdict in graded_mistakes(ex, variants, expected_text, LANGS):
        assert m["note"].startswith("mistake:")
        assert verdict.feedback == m["feedback"]["pt"]
        notes_seen.add(m["note"])
    if exercise_id in ("routh_loop", "routh_sensor_bounded", "routh_three_poles", "routh_union"):
        assert "mistake:positive-coefficients" in notes_seen
    if exercise_id == "routh_isolated":
        assert "mistake:isolated-point" in notes_seen
    if exercise_id == "routh_zero_row":
        assert {"mistake:zero-row-stable", "mistake:zero-row-as-epsilon", "mistake:axis-as-rhp"} <= notes_seen
    if exercise_id == "routh_case_I":
        assert {"mistake:epsilon-sign-ignored", "mistake:zero-row-stable", "mistake:zero-element-as-zero-row"} <= notes_seen
    if exercise_id == "routh_case_I_cubic":
        assert {"mistake:zero-means-axis", "mistake:zero-row-as-epsilon"} <= notes_seen


@pytest.mark.parametrize("exercise_id", exercise_ids("routh"))
def test_oracle_ran_and_texts_exist_in_both_languages(drawn, exercise_id):
    ex, variants = drawn[exercise_id]
    numeric = "poly" in ex.spec.setup and "K" not in ex.spec.setup["poly"]
    for v in variants:
        names = {c.name for c in v.checks}
        assert names >= ({"roots", "special-case"} if numeric else {"stability-set", "routh-table"})
        if "critical_gain" in ex.spec.questions:
            assert "critical-gain" in names
        check_rich_texts(v, LANGS)
        # every figure is shown at a step of the solution (none leaks onto the problem sheet)
        step_figures = {s.figure for s in v.steps if s.figure}
        assert step_figures == {f.name for f in v.figures}
        for f in v.figures:
            assert f.kind == "pole-zero"
            assert all(isinstance(x, float) for p in f.data["poles"] for x in p)
        assert any(s.table is not None for s in v.steps)
        if "table" in ex.spec.questions:
            assert len(v.tables) == 1 and len(v.tables[0].rows) == len(answer(v, "table")["expected"])


def test_filters_hold_and_structures_vary(drawn):
    # the numeric exercises draw the special case, the root counts and the verdict
    for name in ("routh_case_I", "routh_case_I_cubic", "routh_zero_row"):
        vs = drawn[name][1]
        assert {answer(v, "special_case")["expected"] for v in vs} == {"none", "I", "II"}, name
        assert {answer(v, "rhp")["expected"] for v in vs} >= {"0", "1", "2"}, name
    for name in ("routh_case_I", "routh_zero_row"):
        assert {answer(v, "verdict")["expected"] for v in drawn[name][1]} == {"stable", "marginal", "unstable"}
    assert {answer(v, "jw")["expected"] for v in drawn["routh_zero_row"][1]} == {"0", "2"}
    vs = drawn["routh_zero_row_unstable"][1]
    assert {answer(v, "verdict")["expected"] for v in vs} == {"marginal", "unstable"}
    assert {answer(v, "jw")["expected"] for v in vs} == {"0", "2", "4"}
    assert {answer(v, "verdict")["expected"] for v in drawn["routh_table"][1]} == {"stable", "unstable"}
    for v in drawn["routh_union"][1] + drawn["routh_isolated"][1]:
        assert " U " in answer(v, "range")["expected"]
    for v in drawn["routh_three_poles"][1] + drawn["routh_sensor_bounded"][1]:
        text = answer(v, "range")["expected"]
        assert " U " not in text and "oo" not in text
    # the loop: an unstable pole (K above K*) or a zero left of the poles (0 < K < K*)
    shapes = {answer(v, "range")["expected"].endswith(", oo)") for v in drawn["routh_loop"][1]}
    assert shapes == {True, False}
    for v in drawn["routh_loop"][1]:
        text = answer(v, "range")["expected"]
        assert text.endswith(", oo)") or text.startswith("(0, ")


def test_the_whole_bank_renders_in_both_languages(drawn):
    sheets = []
    for i in range(3):
        variants = tuple(vs[i % len(vs)] for _ex, vs in drawn.values())
        sheets.append(StudentSheet(Student(f"s{i}", f"Aluno {i}"), variants))
    pset = ProblemSet(id="t", title={"pt": "Lista", "en": "Set"}, languages=LANGS, sheets=tuple(sheets))
    for lang in LANGS:
        for sheet in pset.sheets:
            problems = markdown.render_problems(pset, sheet, lang)
            solutions = markdown.render_solutions(pset, sheet, lang)
            assert "Routh" in problems and solutions.count("$$") % 2 == 0
            latex_render.render(pset, sheet, lang, "problems")
            latex_render.render(pset, sheet, lang, "solutions")


def test_figures_draw(drawn, tmp_path):
    from exgen.render import plots

    variants = tuple(vs[0] for _ex, vs in drawn.values())
    pset = ProblemSet(id="t", title={"pt": "T", "en": "T"}, languages=LANGS,
                      sheets=(StudentSheet(Student("s1"), variants),))
    written = plots.write(pset, tmp_path)
    assert len(written) == sum(len(v.figures) for v in variants)


def test_same_draw_same_variant(routh_bank):
    a, b = drawn_twice(routh_bank.exercise("routh_union"))
    assert a == b
    params = {"a": 2, "d": 1, "b": 3, "e": 1, "c0": 5, "z": 0, "g": 0, "h": 0, "w": 0, "C": 5}
    assert build_with(routh_bank, "routh_case_I", **params) == build_with(routh_bank, "routh_case_I", **params)


# ------------------------------------------------------------------------------ the notes' examples

# K(s + 1)/(s (s - 1)(s + 6)): the unstable-pole structure (u = 0) with c - a - b = x = 4
NOTES_LOOP = {"u": 0, "b": 1, "x": 4, "z0": 1, "p0": 1, "a": 1, "c": 6, "sigma": -1}
# s^3 + 2s^2 + s + 2 = (s + 2)(s^2 + 1): the row-of-zeros structure (m = 0)
NOTES_ZERO_ROW = {"a": 2, "b": 1, "c": 1, "q": 1, "v": 2, "m": 0}


def test_notes_loop_K_over_s_s_minus_1_s_plus_6(routh_bank):
    v = build_with(routh_bank, "routh_loop", **NOTES_LOOP)
    assert "s^{3} + 5 s^{2} + \\left(K - 6\\right) s + K" in v.steps[0].body["pt"]
    assert answer(v, "range")["expected"] == "(15/2, oo)"
    for text, lang in (("K > 7,5", "pt"), ("K > 7.5", "en"), ("]7,5; +∞[", "pt"), ("(15/2, oo)", "en")):
        assert grade(v, "range", text, lang).correct, text
    assert grade(v, "range", "K > 6").note == "mistake:positive-coefficients"
    assert grade(v, "range", "K > 0").note == "mistake:one-row-only"
    assert grade(v, "range", "K >= 7.5").note == "endpoint-closed"
    assert answer(v, "critical_gain")["expected"] == "15/2"
    assert answer(v, "omega")["expected"] == "sqrt(6)/2"
    assert grade(v, "omega", "sqrt(3/2)").correct and grade(v, "omega", "1.2247").correct
    assert grade(v, "omega", "3/2").note == "mistake:omega-squared"
    assert grade(v, "omega", "0.1949").note == "mistake:hertz"
    assert grade(v, "char_poly", "s^3 + 5s^2 + (K-6)s + K").correct
    assert grade(v, "char_poly", "2s^3 + 10s^2 + 2(K-6)s + 2K").correct
    assert grade(v, "char_poly", "s^3 + 5s^2 - (K+6)s - K").note == "mistake:positive-feedback"
    assert grade(v, "table", "1, K-6; 5, K; (4K-30)/5; K").correct
    assert grade(v, "table", "1, K-6; 5, K; 4K-30; K").correct  # a row times a positive constant
    assert not grade(v, "table", "1, K-6; 5, K; 30-4K; K").correct
    # the auxiliary polynomial at the critical gain, as in a worked solution
    crit = next(s for s in v.steps if s.figure == "pz_critical")
    assert "A(s) = 5 s^{2} + \\frac{15}{2}" in crit.body["en"]


def test_notes_row_of_zeros_s3_2s2_s_2_is_marginal(routh_bank):
    v = build_with(routh_bank, "routh_zero_row", **NOTES_ZERO_ROW)
    assert "s^{3} + 2 s^{2} + s + 2" in v.statement["pt"]
    assert answer(v, "verdict")["expected"] == "marginal"
    assert grade(v, "verdict", "marginalmente estável", "pt").correct
    for text, lang in (("stable", "en"), ("estável", "pt")):
        verdict = grade(v, "verdict", text, lang)
        assert verdict.note == "mistake:zero-row-stable" and "eixo imaginário" in grade(v, "verdict", "estável", "pt").feedback
    assert answer(v, "special_case")["expected"] == "II"
    assert grade(v, "special_case", "I").note == "mistake:zero-row-as-epsilon"
    assert answer(v, "jw")["expected"] == "2" and answer(v, "rhp")["expected"] == "0"
    assert grade(v, "rhp", "2").note == "mistake:axis-as-rhp"
    assert grade(v, "table", "1, 1; 2, 2; 4; 2").correct
    assert grade(v, "table", "1, 1; 2, 2; eps; 2").note == "mistake:zero-row-as-epsilon"


def test_notes_case_I_s3_minus_3s_plus_2(routh_bank):
    v = build_with(routh_bank, "routh_case_I_cubic", z=0, b0=-3, b1=1, c0=2, q=1, e=1, b=-3, w=-3, c=2, m=0)
    assert answer(v, "rhp")["expected"] == "2"
    assert answer(v, "jw")["expected"] == "0"
    assert grade(v, "jw", "2").note == "mistake:zero-means-axis"
    assert answer(v, "special_case")["expected"] == "I"
    assert grade(v, "table", "1, -3; eps, 2; -3 - 2/eps; 2").correct
    assert grade(v, "table", "1, -3\nε, 2\n(-3ε - 2)/ε\n2").correct
    # the other way: (s + 1) p(s) has the symmetric roots ±1 (a row of zeros); (s + 2) p(s) =
    # s^4 + 2s^3 - 3s^2 - 4s + 4 has the regular first column 1, 2, -1, 4, 4: two sign changes
    table_step = next(s for s in v.steps if s.table is not None)
    assert "(s + 2)" in table_step.body["en"] and "$1,\\ 2,\\ -1,\\ 4,\\ 4$ and 2 sign" in table_step.body["en"]


def test_notes_case_II_fifth_degree(routh_bank):
    # s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = (s + 2)(s^2 + 25)(s^2 - 1)
    v = build_with(routh_bank, "routh_zero_row_unstable", a=2, b=25, c=1, v=2, w=25, y=-1)
    assert "s^{5} + 2 s^{4} + 24 s^{3} + 48 s^{2} - 25 s - 50" in v.statement["en"]
    assert [answer(v, q)["expected"] for q in ("rhp", "jw", "lhp")] == ["1", "2", "2"]
    assert grade(v, "rhp", "3").note == "mistake:axis-as-rhp"
    assert grade(v, "verdict", "marginal").note == "mistake:rhp-ignored"
    spec = answer(v, "table")
    assert spec["compare"] == "signs"
    assert spec["expected"][2] == ["8", "96"]  # dA/ds of A(s) = 2s^4 + 48s^2 - 50
    assert grade(v, "table", "1, 2, 8, 24, 112.7, -50").correct  # the first column of the notes
    assert not grade(v, "table", "1, 2, 8, 24, 112.7, 50").correct
    table_step = next(s for s in v.steps if s.table is not None)
    assert "2 s^{4} + 48 s^{2} - 50" in table_step.body["pt"]


# ------------------------------------------------------------------------------ never silent


def test_an_oracle_disagreement_raises_and_stops_generation(routh_bank, monkeypatch):
    from exgen import oracle

    def wrong(*a, **k):
        return oracle.StabilityCheck(ok=False, problems=["K = 8 is in the set but not stable"], points=1,
                                     inconclusive=[])

    monkeypatch.setattr(oracle, "check_stability_set", wrong)
    with pytest.raises(OracleDisagreement):
        build_with(routh_bank, "routh_loop", **NOTES_LOOP)
    BUILDS.clear()
    with pytest.raises(GenerationError, match="oracle disagrees"):
        draw_variant(routh_bank.exercise("routh_loop"), course_seed="o", set_id="s", student_id="x")
    BUILDS.clear()


def test_a_wrong_numeric_root_count_raises(routh_bank, monkeypatch):
    from exgen import oracle

    real = oracle.count_roots_numeric

    def off_by_one(coeffs, **kw):
        c = real(coeffs, **kw)
        return oracle.NumericCounts(c.rhp + 1, c.jw, c.lhp - 1, c.jw_simple, c.method)

    monkeypatch.setattr(oracle, "count_roots_numeric", off_by_one)
    with pytest.raises(OracleDisagreement):
        build_with(routh_bank, "routh_zero_row", **NOTES_ZERO_ROW)
    BUILDS.clear()


def test_filters_reject_and_misused_questions_are_user_errors(routh_bank, tmp_path):
    # two crossing gains: no single critical gain
    with pytest.raises(Reject) as info:
        ex = routh_bank.exercise("routh_union")
        spec = ex.spec
        from dataclasses import replace

        spec = replace(spec, filters={"critical_gain": True})
        ctx = BuildContext(exercise=spec, params={"a": sympy.Integer(2), "c": sympy.Integer(3), "r": sympy.Integer(2),
                                                  "q": sympy.Integer(3)}, languages=LANGS, helpers=ContextHelpers(ex))
        kind.compose(ctx)
    assert info.value.filter_name == "critical_gain"
    with pytest.raises(UserError, match="numeric polynomial"):
        one_variant(tmp_path, exercise_yaml("routh", '{G: "1/(s (s + 1) (s + 2))"}', "{rhp: 1}",
                                            statement='{pt: "$G = {{ G }}$", en: "$G = {{ G }}$"}'))


def test_setup_needs_G_or_poly(tmp_path):
    with pytest.raises(UserError, match="exactly one of G"):
        one_variant(tmp_path, exercise_yaml("routh", '{G: "1/(s+1)", poly: "s + 1"}', "{range: 1}"))


def test_a_wrong_special_case_raises(routh_bank, monkeypatch):
    from exgen import oracle

    monkeypatch.setattr(oracle, "routh_first_event", lambda coeffs: "I")
    with pytest.raises(OracleDisagreement, match="special case II"):
        build_with(routh_bank, "routh_zero_row", **NOTES_ZERO_ROW)
    BUILDS.clear()


# ------------------------------------------------------------------------------ degree drops


def test_a_degree_drop_is_in_the_range_and_explained(tmp_path):
    # K s^3 + s^2 + s + 1: for K > 0 Routh gives K < 1 (first column K, 1, 1 - K, 1); at K = 0
    # the polynomial is s^2 + s + 1, whose roots -1/2 ± j sqrt(3)/2 are stable: [0, 1)
    v = one_variant(tmp_path, exercise_yaml("routh", '{poly: "K s^3 + s^2 + s + 1"}', "{range: 1}"))
    assert answer(v, "range")["expected"] == "[0, 1)"
    assert grade(v, "range", "0 <= K < 1").correct
    verdict = grade(v, "range", "(0, 1)")
    assert verdict.note == "mistake:degree-drop" and "grau" in grade(v, "range", "(0, 1)", "pt").feedback
    drop = next(s for s in v.steps if s.title["en"] == "A degree drop")
    assert "s^{2} + s + 1" in drop.body["en"] and "belongs to the set" in drop.body["en"]
    assert "pertence ao conjunto" in drop.body["pt"]
    assert "\\left[0, 1\\right)" in v.steps[-1].body["en"] or any("\\left[0, 1\\right)" in s.body["en"] for s in v.steps)


def test_a_degree_drop_alone_is_the_whole_set(tmp_path):
    # -K^2 s^3 + s^2 + s + 1: the leading coefficient is negative for every K != 0, so only K = 0
    v = one_variant(tmp_path, exercise_yaml("routh", '{poly: "-K^2 s^3 + s^2 + s + 1"}', "{range: 1}"))
    assert answer(v, "range")["expected"] == "{0}"
    conclusion = next(s for s in v.steps if s.title["en"] == "Conclusion")
    assert "\\left\\{0\\right\\}" in conclusion.body["en"] and "excluded" not in conclusion.body["en"]


def test_an_unstable_degree_drop_is_left_out(tmp_path):
    # (K - 1) s^2 - s + 1: at K = 1 the polynomial is -s + 1 (a root at s = 1): not in the set;
    # for K != 1 the coefficients K - 1, -1, 1 never share one sign: the set is empty
    v = one_variant(tmp_path, exercise_yaml("routh", '{poly: "(K - 1) s^2 - s + 1"}', "{range: 1}"))
    assert answer(v, "range")["expected"] in ("EmptySet", "{}", "empty")
    drop = next(s for s in v.steps if s.title["en"] == "A degree drop")
    assert "is not in the set" in drop.body["en"]


# ------------------------------------------------------------------------------ nothing given away


def test_no_statement_gives_away_an_answer(drawn):
    """The titles name no special case or verdict that a question asks, and where the
    characteristic polynomial is asked the table to complete shows none of its coefficients."""
    from exgen.kinds.kit.text import Catalogue

    texts = Catalogue.beside(ROOT / "exgen" / "kinds" / "routh.py")
    for name, (ex, variants) in drawn.items():
        for lang in LANGS:
            title = ex.spec.title[lang].lower()
            for section, qid in (("case_options", "special_case"), ("verdict_options", "verdict")):
                if qid in ex.spec.questions:
                    for oid in texts.section(section):
                        if oid != "none":
                            assert texts.text(f"{section}.{oid}", (lang,))[lang].lower() not in title, (name, oid)
        if "char_poly" in ex.spec.questions and "table" in ex.spec.questions:
            for v in variants:
                assert all(cell == "" for row in v.tables[0].rows for cell in row.cells), name
