"""Sampling: seeds, draws, constraints, filters, rejection, distinct variants, context helpers."""

from __future__ import annotations

import hashlib
import pickle
import random
import textwrap
from collections import Counter

import pytest
import sympy

import toykind
from exgen import bank, sampling
from exgen.model.errors import UserError
from exgen.kinds import BuildContext, registry
from repo_paths import ROOT, DATA



@pytest.fixture
def toy():
    with registry.installed({"toy": toykind.KIND}):
        yield


@pytest.fixture
def toybank(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    return bank.load_bank("toy.yaml")


def one_exercise(tmp_path, body: str, name="b.yaml"):
    text = textwrap.dedent("""\
        bank: t
        exercises:
          - id: e
            kind: toy
            title: {pt: T, en: T}
        """) + textwrap.indent(textwrap.dedent(body), "    ")
    if "statement:" not in body:
        text += "    statement: {pt: '{{ p }}', en: '{{ p }}'}\n"
    if "questions:" not in body:
        text += "    questions: {root: 1}\n"
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return bank.load_bank(p).exercises[0]


def draw(ex, student="s001", **kw):
    kw.setdefault("course_seed", "seed")
    kw.setdefault("set_id", "set")
    return sampling.draw_variant(ex, student_id=student, **kw)


# ----------------------------------------------------------------------------- seeds and keys


def test_seed_is_the_documented_sha256():
    digest = sampling.derive_seed("c", "week", "ex1", "s001", 0)
    assert digest == hashlib.sha256("c\x1fweek\x1fex1\x1fs001\x1f0".encode()).digest()
    assert sampling.derive_seed("c", "week", "ex1", "s001", 1) != digest
    rng = sampling.make_rng(digest)
    assert rng.randrange(10**6) == random.Random(int.from_bytes(digest, "big")).randrange(10**6)


def test_draws_are_pinned(toybank):
    """Golden values: a change here changes every student's variant (say so in the changelog)."""
    ex = toybank.exercise("linear")
    keys = [draw(ex, s, course_seed="x", set_id="t").key for s in ("s001", "s002", "s003")]
    assert keys == ["e93ae569", "79c5049d", "fbe2acb9"]
    d = draw(ex, "s001", course_seed="x", set_id="t")
    assert d.variant.params == {"a": "7", "b": "2", "c": "2", "d": "1", "e": "9", "f": "7"}
    assert d.seed == sampling.derive_seed("x", "t", "linear", "s001").hex()


def test_same_inputs_same_draw_and_other_seed_other_draw(toybank):
    ex = toybank.exercise("linear")
    a = draw(ex, "s007")
    assert draw(ex, "s007") == a
    others = {draw(ex, "s007", course_seed=f"other{i}").key for i in range(10)}
    assert len(others) > 5


def test_variant_key_depends_on_exercise_and_exact_values_only():
    k = sampling.variant_key("ex", {"a": sympy.Integer(2), "z": sympy.Rational(1, 2)})
    assert k == sampling.variant_key("ex", {"z": sympy.Rational(2, 4), "a": sympy.Integer(2)})
    assert k != sampling.variant_key("ex2", {"a": sympy.Integer(2), "z": sympy.Rational(1, 2)})
    assert k != sampling.variant_key("ex", {"a": sympy.Integer(2), "z": sympy.Rational(1, 3)})
    assert len(k) == sampling.KEY_LENGTH


# ----------------------------------------------------------------------------- parameters


def test_every_draw_respects_ranges_steps_exclusions_and_constraints(toybank):
    ex = toybank.exercise("linear")
    rng = random.Random(5)
    seen = {name: set() for name in "abcd"}
    for _ in range(400):
        values = sampling.sample_params(ex, rng)
        if sampling.failed_constraint(ex, values) is not None:
            assert values["a"] == values["b"] or values["a"] * values["b"] >= 40
            continue
        assert values["a"] != values["b"] and values["a"] * values["b"] < 40
        for name in "abcd":
            seen[name].add(values[name])
        assert values["e"] == values["a"] + values["b"] and values["f"] == 7
    assert seen["a"] == set(range(1, 10))
    assert seen["b"] == {2, 6}  # 4 is excluded
    assert seen["c"] == {sympy.Rational(k, 2) for k in range(1, 7)}
    assert seen["d"] == {1, 3, sympy.Rational(5, 2)}


def test_dependent_ranges_and_exclusions_are_uniform(toy, tmp_path):
    ex = one_exercise(tmp_path, """\
        params:
          a: {int: [1, 3]}
          b: {int: [a + 1, a + 5], exclude: [a + 2, 100]}
        setup: {p: "b*s + a"}
        """)
    rng = random.Random(1)
    counts = Counter()
    for _ in range(3000):
        v = sampling.sample_params(ex, rng)
        d = v["b"] - v["a"]
        assert d in (1, 3, 4, 5)
        counts[d] += 1
    assert all(600 < n < 900 for n in counts.values()), counts


def test_an_empty_dependent_range_is_a_rejection(toy, tmp_path):
    ex = one_exercise(tmp_path, """\
        params:
          a: {int: [1, 2]}
          b: {int: [a + 5, 4]}
        setup: {p: "b*s + a"}
        """)
    with pytest.raises(sampling.Unsatisfiable) as info:
        draw(ex, max_tries=50)
    assert str(info.value).endswith("most were rejected by parameter b: empty range (50 of 50)")


# ----------------------------------------------------------------------------- rejection


def test_unsatisfiable_names_the_constraint(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    ex = bank.load_bank("flaky.yaml").exercise("impossible")
    with pytest.raises(sampling.Unsatisfiable) as info:
        draw(ex)
    assert str(info.value) == (
        "flaky.yaml:30:5: exercises[2]: no acceptable draw of exercise 'impossible' in 2000 tries; "
        "most were rejected by constraint 'a + b > 20' (2000 of 2000)"
    )
    assert info.value.reasons == {"constraint 'a + b > 20'": 2000}


def test_unsatisfiable_names_the_kind_filter(toy, tmp_path):
    ex = one_exercise(tmp_path, """\
        params:
          k: {int: [1, 10], step: 1}
        constraints: ["k > 0"]
        setup: {p: "s + 2 k"}
        filters: {odd_root: true}
        """)
    with pytest.raises(sampling.Unsatisfiable) as info:
        draw(ex, max_tries=100)
    assert str(info.value).endswith("most were rejected by filter odd_root (100 of 100)")


@pytest.mark.parametrize(
    "filters, reason",
    [
        ("max_denominator: 2", "filter max_denominator"),
        ("positive: [root]", "filter positive"),
        ("integer: [root]", "filter integer"),
        ("max_abs: 1/10", "filter max_abs"),
    ],
)
def test_generic_filters_reject(toy, tmp_path, filters, reason):
    ex = one_exercise(tmp_path, f"""\
        params:
          a: {{int: [1, 2]}}
        setup: {{p: "3 s + a"}}
        filters: {{{filters}}}
        """)  # root = -a/3: denominator 3, negative, not an integer, |root| > 1/10
    with pytest.raises(sampling.Unsatisfiable) as info:
        draw(ex, max_tries=20)
    assert info.value.reasons == {reason: 20}


def test_generic_filters_accept(toy, tmp_path):
    ex = one_exercise(tmp_path, """\
        params:
          a: {int: [1, 4]}
        setup: {p: "s - 2 a"}
        filters: {max_denominator: 1, positive: [root, total], integer: [root], max_abs: 8}
        questions: {root: 1, total: 1}
        """)
    d = draw(ex)
    assert int(d.variant.questions[0].answer["expected"]) == 2 * int(d.variant.params["a"])


def test_a_positivity_filter_on_a_symbolic_answer_is_a_user_error(toy, tmp_path):
    ex = one_exercise(tmp_path, """\
        params:
          a: {int: [1, 4]}
        setup: {p: "s + a"}
        filters: {positive: [poly]}
        questions: {poly: 1}
        """)
    with pytest.raises(UserError, match="question 'poly' has a expression answer; expected a numeric question"):
        draw(ex)


def test_oracle_disagreement_is_an_error_never_a_key(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    ex = bank.load_bank("flaky.yaml").exercise("flaky")
    students = [f"s{i:03d}" for i in range(40)]
    with pytest.raises(sampling.GenerationError) as info:
        for s in students:
            draw(ex, s)
    msg = str(info.value)
    assert msg.startswith("flaky.yaml:4:5: exercises[0]: the oracle disagrees with the exact solution of exercise 'flaky'")
    assert "k = 3" in msg and "\n" not in msg
    # validation counts them and keeps going
    stats = sampling.DrawStats()
    for s in students:
        draw(ex, s, stats=stats, tolerate=True)
    assert stats.oracle_failures > 0 and stats.accepted == 40
    assert stats.reasons["oracle disagreement"] == stats.oracle_failures


def test_a_bug_in_a_kind_keeps_its_traceback_with_a_note(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    ex = bank.load_bank("flaky.yaml").exercise("broken")
    with pytest.raises(ZeroDivisionError) as info:
        for i in range(60):
            draw(ex, f"s{i:03d}")
    assert any("while building exercise 'broken'" in n for n in info.value.__notes__)
    stats = sampling.DrawStats()
    for i in range(30):
        draw(ex, f"s{i:03d}", stats=stats, tolerate=True)
    assert stats.errors == Counter({"ZeroDivisionError: division by zero in the toy kind": stats.reasons["error in the kind"]})


def test_errors_pickle_with_their_details():
    u = sampling.Unsatisfiable("m", "f.yaml:1:2", reasons={"x": 3}, tries=3)
    back = pickle.loads(pickle.dumps(u))
    assert (str(back), back.reasons, back.tries) == (str(u), {"x": 3}, 3)
    g = pickle.loads(pickle.dumps(sampling.GenerationError("m", "f.yaml:1:2")))
    assert str(g) == "f.yaml:1:2: m"


# ----------------------------------------------------------------------------- distinct variants


def _first_and_redraw(ex):
    first = {}

    def make(ids):
        for s in ids:
            if s not in first:
                first[s] = draw(ex, s)
        return first

    def redraw(sid, avoid):
        return draw(ex, sid, attempt=1, avoid=avoid)

    return make, redraw


def test_no_two_students_share_a_variant_while_there_are_enough(toybank):
    ex = toybank.exercise("odd")  # 15 acceptable variants (odd roots)
    make, redraw = _first_and_redraw(ex)
    ids = [f"s{i:03d}" for i in range(1, 13)]
    first = make(ids)
    replaced, report = sampling.assign_distinct(ex, ids, first, redraw)
    assigned = {**first, **replaced}
    assert len({d.key for d in assigned.values()}) == 12
    assert report.distinct == 12 and not report.exhausted and report.message() is None
    assert report.redrawn >= 1  # 12 students over 15 variants: collisions happen (birthday)


def test_too_few_variants_is_reported(toybank):
    ex = toybank.exercise("small")  # k in {1, 2, 3}
    make, redraw = _first_and_redraw(ex)
    ids = [f"s{i:03d}" for i in range(1, 8)]
    _, report = sampling.assign_distinct(ex, ids, make(ids), redraw)
    assert report.distinct == 3 and report.exhausted and report.duplicates == 4
    assert report.message() == (
        "exercise 'small': only 3 distinct variants for 7 students (it has at most 3); "
        "4 students share a variant with another"
    )


def test_a_new_student_changes_only_students_colliding_with_them(toybank):
    ex = toybank.exercise("linear")
    make, redraw = _first_and_redraw(ex)
    ids = [f"s{i:03d}" for i in range(1, 41)]
    replaced, _ = sampling.assign_distinct(ex, ids, make(ids), redraw)
    before = {**make(ids), **replaced}
    ids2 = sorted(ids + ["s0205"])
    replaced, _ = sampling.assign_distinct(ex, ids2, make(ids2), redraw)
    after = {**{s: make(ids2)[s] for s in ids2}, **replaced}
    changed = [s for s in ids if before[s].key != after[s].key]
    # only students involved in a collision (redrawn before or after) can change
    assert all(before[s].attempt == 1 or after[s].attempt == 1 for s in changed)
    assert len(changed) <= 3
    unique_first = [s for s in ids if before[s].attempt == 0 and after[s].attempt == 0]
    assert len(unique_first) >= 35 and all(before[s] == after[s] for s in unique_first)


# ----------------------------------------------------------------------------- context helpers


def test_expr_parses_with_grader_parse_and_substitutes_exact_values(toybank):
    ex = toybank.exercise("linear")
    values = {p.name: v for p, v in zip(ex.params, [sympy.Integer(3), sympy.Integer(2), sympy.Rational(1, 2),
                                                     sympy.Integer(1), sympy.Integer(5), sympy.Integer(7)])}
    ctx = BuildContext(exercise=ex.spec, params=values, languages=("pt", "en"), helpers=sampling.ContextHelpers(ex))
    assert ctx.expr("p") == 2 * sympy.Symbol("s") + 3
    assert ctx.expr("p", variables=("s", "b")) == sympy.Symbol("b") * sympy.Symbol("s") + 3  # b stays free


def test_render_gives_params_latex_lang_and_per_language_values(toybank):
    ex = toybank.exercise("linear")
    values = {"a": sympy.Integer(3), "b": sympy.Integer(2), "c": sympy.Rational(1, 2), "d": sympy.Integer(1),
              "e": sympy.Integer(5), "f": sympy.Integer(7)}
    ctx = BuildContext(exercise=ex.spec, params=values, languages=("pt", "en"), helpers=sampling.ContextHelpers(ex))
    out = ctx.render({"pt": "{{ params.c }} {{ lang }} {{ w }} {{ p }}", "en": "{{ params.c }} {{ lang }} {{ w }} {{ p }}"},
                     w={"pt": "raiz", "en": "root"}, p="2 s + 3")
    assert out == {"pt": "\\frac{1}{2} pt raiz 2 s + 3", "en": "\\frac{1}{2} en root 2 s + 3"}


def test_a_statement_variable_the_kind_did_not_pass_is_located(toybank):
    ex = toybank.exercise("odd")
    values = {"k": sympy.Integer(3)}
    ctx = BuildContext(exercise=ex.spec, params=values, languages=("pt", "en"), helpers=sampling.ContextHelpers(ex))
    with pytest.raises(UserError) as info:
        ctx.render(ex.spec.statement)  # the toy kind would pass p
    assert str(info.value).startswith("toy.yaml:48:11: exercises[1].statement.pt: 'p' is undefined (kind toy gives: nothing)")


@pytest.mark.parametrize("bank_name, exercise", [("actions", "p-numeric"), ("ess", "ess_sensor_ramp")])
def test_a_draw_built_without_the_control_oracles_is_never_served_to_one_that_wants_them(bank_name, exercise):
    # the kinds memoize their builds: the key must tell the two apart (a notebook kernel draws
    # without python-control; the generator, in the same process in tests, with it)
    ex = bank.load_bank(ROOT / "banks" / f"{bank_name}.yaml").exercise(exercise)
    args = dict(course_seed="memo", set_id="tests", student_id="s1")
    without = sampling.draw_variant(ex, control_oracles=False, **args)
    with_ = sampling.draw_variant(ex, **args)
    assert without.key == with_.key and without.variant.questions == with_.variant.questions
    assert not any("python-control" in c.detail for c in without.variant.checks)
    assert any("python-control" in c.detail for c in with_.variant.checks)


# ----------------------------------------------------------------------------- rounds (DistinctDraws)


def _sequential(ex, ids, course_seed, set_id="set"):
    """The reference: draw_variant for everyone, then assign_distinct with attempt-1 redraws."""
    first = {s: draw(ex, s, course_seed=course_seed, set_id=set_id) for s in ids}

    def redraw(sid, avoid):
        return draw(ex, sid, course_seed=course_seed, set_id=set_id, attempt=1, avoid=avoid)

    replaced, report = sampling.assign_distinct(ex, ids, first, redraw)
    return {**first, **replaced}, report


def _in_rounds(ex, ids, course_seed, rng):
    """DistinctDraws driven as exgen.commands.generate does, but with each round's builds handed back in
    a random order and some rounds only partly built (a replay must not depend on either)."""
    dd = sampling.DistinctDraws(ex, course_seed=course_seed, set_id="set", student_ids=ids)
    rounds = 0
    while True:
        needs = list(dd.needs().items())
        if not needs:
            break
        rounds += 1
        rng.shuffle(needs)
        if len(needs) > 1 and rng.random() < 0.3:
            needs = needs[: len(needs) // 2]
        for ident, raw in needs:
            dd.record(ident, sampling.build_try(ex, raw), fresh=rng.random() < 0.5)
    assert dd.done and rounds <= 50
    return dd.draws, dd.report


def _outcome(fn):
    try:
        return "ok", fn()
    except Exception as exc:  # the same error, with the same message, is part of the contract
        return "raised", (type(exc).__name__, str(exc).splitlines()[0])


@pytest.mark.parametrize("exercise, students", [("linear", 40), ("odd", 12), ("odd", 30), ("small", 7)])
def test_rounds_give_exactly_the_sequential_draws(toybank, exercise, students):
    ex = toybank.exercise(exercise)
    rng = random.Random(7)
    for seed in ("a", "b", "c"):
        ids = [f"s{i:03d}" for i in rng.sample(range(1, 500), students)]
        want_draws, want_report = _sequential(ex, ids, seed)
        got_draws, got_report = _in_rounds(ex, ids, seed, rng)
        assert got_report == want_report
        assert got_draws == want_draws


@pytest.mark.parametrize("exercise", ["flaky", "broken", "impossible"])
def test_rounds_raise_the_error_the_sequential_draws_raise(toy, monkeypatch, exercise):
    monkeypatch.chdir(DATA / "banks")
    ex = bank.load_bank("flaky.yaml").exercise(exercise)
    rng = random.Random(3)
    for seed in ("a", "b", "c", "d"):
        ids = [f"s{i:03d}" for i in range(1, 9)]
        want = _outcome(lambda: _sequential(ex, ids, seed))
        got = _outcome(lambda: _in_rounds(ex, ids, seed, rng))
        assert got == want and want[0] == "raised"


def test_draw_all_in_parallel_gives_the_sequential_draws(toybank):
    from exgen.commands import generate as gen
    from exgen.model.variant import Student

    recipe = bank.recipe_from_banks([toybank])
    students = [Student(id=f"s{i:03d}") for i in range(1, 26)]
    ids = sorted(s.id for s in students)
    expected = {}
    for e, entry in enumerate(recipe.entries):
        draws, report = _sequential(entry.exercise, ids, "par", set_id=recipe.id)
        expected[e] = (draws, report)
    for jobs in (1, 2):
        draws, reports = gen.draw_all(recipe, students, "par", jobs=jobs)
        for e in expected:
            assert reports[e] == expected[e][1]
            assert {sid: draws[(e, sid)] for sid in ids} == expected[e][0]
