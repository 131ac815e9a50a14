"""Banks and set recipes: the format, its validation, and one-line errors at file:line:column.

The malformed-bank corpus lives in tests/data/bad_banks/: each file's first line is
``# expect: <the exact one-line message>`` (paths relative to that folder).
"""

from __future__ import annotations

import argparse
import pickle
import subprocess
import sys
import textwrap
import types
from pathlib import Path

import pytest
import sympy

import toykind
from exgen import bank
from exgen.kinds import registry
from exgen.model.errors import UserError
from repo_paths import DATA, ROOT

TESTS = ROOT / "tests"
BAD = DATA / "bad_banks"
REPO = ROOT
BAD_FILES = sorted(BAD.glob("*.yaml"))


@pytest.fixture
def toy():
    """Only the test kind is registered: messages listing kinds stay stable."""
    with registry.installed({"toy": toykind.KIND}) as registered:
        yield registered


@pytest.fixture
def fake_kind():
    """``fake_kind(name, **attributes)``: the only kind registered is a module holding just
    these attributes (SETUP_SCHEMA, QUESTIONS, CONTEXT...); the shipped kinds come back after
    the test."""

    restore: list[dict] = []

    def register(name: str, **attributes) -> types.ModuleType:
        module = types.ModuleType(f"fake_kind_{name}")
        for key, value in attributes.items():
            setattr(module, key, value)
        restore.append(registry.install({name: module}))
        return module

    yield register
    if restore:
        registry.install(restore[0])


def expected_message(path: Path) -> str:
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    assert first.startswith("# expect: "), f"{path.name}: first line must be '# expect: <message>'"
    return first[len("# expect: "):]


def write_bank(tmp_path: Path, text: str, name: str = "b.yaml") -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return p


# ----------------------------------------------------------------------------- the corpus


def test_corpus_has_at_least_twenty_banks():
    assert len(BAD_FILES) >= 20
    messages = [expected_message(p) for p in BAD_FILES]
    assert len(set(messages)) == len(messages), "every malformed bank shows a different mistake"


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.stem for p in BAD_FILES])
def test_malformed_bank_gives_its_one_line_message(path, toy, monkeypatch):
    monkeypatch.chdir(BAD)
    expected = expected_message(path)
    with pytest.raises(UserError) as info:
        bank.load_any(path.name)
    message = str(info.value)
    assert message == expected
    assert "\n" not in message
    # file:line:column: key.path: what was expected (YAML syntax errors have no key path)
    file, line, col, rest = message.split(":", 3)
    assert file == path.name and line.isdigit() and col.isdigit() and rest.strip()


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.stem for p in BAD_FILES])
def test_validate_command_reports_the_same_line(path, toy, monkeypatch):
    from exgen.commands.validate import validate_command

    monkeypatch.chdir(BAD)
    with pytest.raises(UserError) as info:
        validate_command(argparse.Namespace(banks=[path.name], samples=3, seed=None))
    assert str(info.value) == expected_message(path)


def test_cli_main_prints_one_line_and_exits_2(toy, monkeypatch, capsys):
    from exgen import cli

    monkeypatch.chdir(BAD)
    for path in BAD_FILES:
        code = cli.main(["validate", path.name])
        captured = capsys.readouterr()
        assert code == 2, path.name
        assert captured.err == f"exgen: error: {expected_message(path)}\n", path.name
        assert captured.out == ""


# the real interpreter: `python -m exgen.cli validate FILE` (kind-independent cases), and the
# same entry point with the test kind registered (kind-dependent ones)
SUBPROCESS_PLAIN = ["yaml-syntax", "yaml-tab", "duplicate-key", "misspelt-top-key", "empty-file"]
SUBPROCESS_TOY = ["setup-unknown-name", "template-undefined", "set-missing-exercise", "unknown-kind"]


@pytest.mark.parametrize("stem", SUBPROCESS_PLAIN)
def test_python_m_exgen_cli_validate(stem):
    proc = subprocess.run(
        [sys.executable, "-m", "exgen.cli", "validate", f"{stem}.yaml"],
        cwd=BAD, capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr == f"exgen: error: {expected_message(BAD / f'{stem}.yaml')}\n"


def test_cli_entry_point_with_the_test_kind():
    code = (
        "import sys; sys.path.insert(0, sys.argv[1]);"
        "import toykind; from exgen.kinds import registry; registry.install({'toy': toykind.KIND});"
        "from exgen.cli import main; sys.exit(main(['validate', sys.argv[2]]))"
    )
    for stem in SUBPROCESS_TOY:
        proc = subprocess.run(
            [sys.executable, "-c", code, str(TESTS / "support"), f"{stem}.yaml"],
            cwd=BAD, capture_output=True, text=True, timeout=120,
        )
        assert proc.returncode == 2, stem
        assert "Traceback" not in proc.stderr
        assert proc.stderr == f"exgen: error: {expected_message(BAD / f'{stem}.yaml')}\n"


# ----------------------------------------------------------------------------- a good bank


def test_toy_bank_compiles_every_feature(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    b = bank.load_bank("toy.yaml")
    assert b.id == "toy" and b.languages == ("pt", "en")
    linear = b.exercise("linear")
    kinds_of = {p.name: p.kind for p in linear.params}
    assert kinds_of == {"a": "int", "b": "int", "c": "rational", "d": "choice", "e": "value", "f": "value"}
    counts = {p.name: p.count for p in linear.params}
    # b: 2, 4, 6 without 4; c: 1/2 .. 3 by 1/2
    assert counts == {"a": 9, "b": 2, "c": 6, "d": 3, "e": 1, "f": 1}
    assert linear.max_variants == 9 * 2 * 6 * 3
    assert [c.text for c in linear.constraints] == ["a != b", "a*b < 40"]
    assert linear.generic_filters == {"max_denominator": 6, "positive": ["total"]}
    spec = linear.spec
    assert spec.questions == {
        "root": {"points": 2.0},
        "total": {"points": 1.0, "prompt": {"pt": "Some os parâmetros de ${{ p }}$.",
                                             "en": "Add up the parameters of ${{ p }}$."}},
    }
    assert spec.filters == {}  # generic filters are not the kind's business
    assert b.exercise("odd").spec.filters == {"odd_root": True}
    assert spec.locations["setup.p"] == "toy.yaml:21:10"
    assert spec.source == "toy.yaml"
    assert linear.where == "toy.yaml:7:5"


def test_numbers_are_exact_even_when_written_as_decimals(toy, tmp_path):
    p = write_bank(tmp_path, """\
        bank: dec
        exercises:
          - id: e
            kind: toy
            title: {pt: T, en: T}
            params:
              z: {rational: [0.1, 0.5], step: 0.1}
              w: {choice: [0.25, "3/4", 1e-3]}
            setup: {p: "s + z"}
            questions: {root: 1}
            statement: {pt: x, en: x}
        """)
    ex = bank.load_bank(p).exercises[0]
    z, w = ex.params
    assert (z.lo, z.hi, z.step, z.count) == (sympy.Rational(1, 10), sympy.Rational(1, 2), sympy.Rational(1, 10), 5)
    assert w.choices == (sympy.Rational(1, 4), sympy.Rational(3, 4), sympy.Rational(1, 1000))


def test_anchors_and_merge_keys(toy, tmp_path):
    p = write_bank(tmp_path, """\
        bank: merge
        exercises:
          - &base
            id: one
            kind: toy
            title: &t {pt: T, en: T}
            params: {k: {int: [1, 5]}}
            setup: {p: "s + k"}
            questions: {root: 1}
            statement: {pt: "{{ p }}", en: "{{ p }}"}
          - <<: *base
            id: two
            title: *t
        """)
    b = bank.load_bank(p)
    assert [e.id for e in b.exercises] == ["one", "two"]
    assert b.exercises[1].params[0].count == 5


def test_dependent_ranges_and_exclusions_compile(toy, tmp_path):
    p = write_bank(tmp_path, """\
        bank: dep
        exercises:
          - id: e
            kind: toy
            title: {pt: T, en: T}
            params:
              a: {int: [1, 5]}
              b: {int: [a + 1, 2*a + 3], exclude: [a + 2]}
            setup: {p: "b*s + a"}
            questions: {root: 1}
            statement: {pt: x, en: x}
        """)
    ex = bank.load_bank(p).exercises[0]
    assert ex.params[1].count is None  # depends on a
    assert ex.max_variants is None


def test_unknown_kind_lists_the_registered_ones(toy, monkeypatch, tmp_path):
    write_bank(tmp_path, """\
        bank: k
        exercises:
          - id: e
            kind: routh
            title: {pt: T, en: T}
            questions: {root: 1}
            statement: {pt: x, en: x}
        """)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UserError) as info:
        bank.load_bank("b.yaml")
    assert str(info.value) == (
        "b.yaml:4:11: exercises[0].kind: unknown kind 'routh' (expected one of: toy)"
    )


def test_kind_without_context_gets_only_a_syntax_check(fake_kind, tmp_path):
    fake_kind("ctxless", SETUP_SCHEMA={"type": "object"})
    p = write_bank(tmp_path, """\
        bank: k
        exercises:
          - id: e
            kind: ctxless
            title: {pt: T, en: T}
            questions: {anything: 1}
            statement: {pt: "{{ whatever }}", en: "{{ whatever }}"}
        """)
    assert bank.load_bank(p).exercises[0].spec.questions == {"anything": {"points": 1.0}}


def test_template_loops_and_sandbox(toy, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    ok = """\
        bank: t
        exercises:
          - id: e
            kind: toy
            title: {pt: T, en: T}
            params: {k: {int: [1, 3]}}
            setup: {p: "s + k"}
            questions: {root: 1}
            statement:
              pt: "{% for x in [1, 2] %}{{ x }}{% endfor %} {{ params.k }} {{ lang }} {{ p|upper }}"
              en: "{% set y = 3 %}{{ y }} {{ params['k'] }}"
        """
    write_bank(tmp_path, ok)
    bank.load_bank("b.yaml")
    write_bank(tmp_path, ok.replace("{{ y }} {{ params['k'] }}", "{{ ''.__class__.__mro__ }}"))
    with pytest.raises(UserError) as info:
        bank.load_bank("b.yaml")
    assert str(info.value).startswith("b.yaml:11:11: exercises[0].statement.en: template not allowed:")


def test_column_inside_single_quoted_and_block_strings(toy, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    base = """\
        bank: c
        exercises:
          - id: e
            kind: toy
            title: {pt: T, en: T}
            params: {a: {int: [1, 3]}}
            setup:
              p: SETUP
            questions: {root: 1}
            statement: {pt: x, en: x}
        """
    cases = {
        "'s + a + q'": "b.yaml:8:19:",  # inside single quotes
        "s + a + q": "b.yaml:8:18:",  # plain
        "|\n                s + a\n                  + q": "b.yaml:10:13:",  # block scalar, second line
        '"s + a\\t+ q"': "b.yaml:8:10:",  # an escape: falls back to the start of the value
    }
    for value, where in cases.items():
        write_bank(tmp_path, base.replace("SETUP", value))
        with pytest.raises(UserError) as info:
            bank.load_bank("b.yaml")
        assert str(info.value).startswith(where + " exercises[0].setup.p: unknown name 'q'"), (value, str(info.value))


def test_kind_setup_variables_and_expression_opt_out(fake_kind, tmp_path):
    fake_kind(
        "var",
        SETUP_SCHEMA={
            "type": "object",
            "properties": {
                "poly": {"type": "string", "x-variables": ["s", "K"]},
                "label": {"type": "string", "x-expr": False},
                "input": {"enum": ["step", "ramp"]},
            },
        },
        QUESTIONS={"range": {}},
        CONTEXT={},
    )
    p = write_bank(tmp_path, """\
        bank: v
        exercises:
          - id: e
            kind: var
            title: {pt: T, en: T}
            params: {a: {int: [1, 3]}}
            setup: {poly: "s^3 + a s^2 + K", label: "not an expression (!)", input: ramp}
            questions: {range: 1}
            statement: {pt: x, en: x}
        """)
    bank.load_bank(p)
    p.write_text(p.read_text().replace("params: {a: {int: [1, 3]}}", "params: {K: {int: [1, 3]}}")
                 .replace("a s^2", "2 s^2"))
    with pytest.raises(UserError, match="'K' is a variable of kind var's setup"):
        bank.load_bank(p)


# ----------------------------------------------------------------------------- sets


def test_set_recipe_draws_from_banks(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    recipe = bank.load_set("sets/toyset.yaml")
    assert recipe.id == "toy-week" and recipe.seed == "course-secret"
    assert recipe.title == {"pt": "Semana de teste", "en": "Test week"}
    assert [e.exercise.id for e in recipe.entries] == ["linear", "odd", "linear-again"]
    first, _, again = recipe.entries
    assert first.exercise.spec.questions["root"]["points"] == 3.0  # the set's override
    assert again.exercise.spec.questions["root"]["points"] == 2.0  # the bank's
    assert again.exercise.spec.id == "linear-again"
    assert first.bank.id == "toy"


def test_set_languages_must_be_in_the_bank(toy, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_bank(tmp_path, """\
        bank: onlypt
        languages: [pt]
        exercises:
          - id: e
            kind: toy
            title: {pt: T}
            params: {k: {int: [1, 3]}}
            setup: {p: "s + k"}
            questions: {root: 1}
            statement: {pt: x}
        """, "onlypt.yaml")
    write_bank(tmp_path, """\
        set: w
        title: {pt: S, en: W}
        exercises:
          - {bank: onlypt, exercise: e}
        """, "set.yaml")
    with pytest.raises(UserError) as info:
        bank.load_set("set.yaml")
    assert str(info.value) == "set.yaml:4:12: exercises[0].bank: bank onlypt has no 'en' text (its languages: pt)"


def test_load_any_tells_banks_from_sets(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    assert isinstance(bank.load_any("toy.yaml"), bank.Bank)
    assert isinstance(bank.load_any("sets/toyset.yaml"), bank.SetRecipe)
    with pytest.raises(UserError, match="this is a set recipe"):
        bank.load_bank("sets/toyset.yaml")
    with pytest.raises(UserError, match="this is a bank"):
        bank.load_set("toy.yaml")


def test_recipe_from_banks_prefixes_ids_when_several(toy, monkeypatch):
    monkeypatch.chdir(DATA / "banks")
    one = bank.recipe_from_banks([bank.load_bank("toy.yaml")])
    assert one.id == "toy" and [e.exercise.id for e in one.entries] == ["linear", "odd", "small"]
    two = bank.recipe_from_banks([bank.load_bank("toy.yaml"), bank.load_bank("flaky.yaml")])
    assert two.id == "toy+flaky"
    assert [e.exercise.id for e in two.entries][:2] == ["toy.linear", "toy.odd"]


def test_missing_file_and_non_utf8(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UserError) as info:
        bank.load_any("nope.yaml")
    assert str(info.value) == "nope.yaml: no such file"
    (tmp_path / "latin1.yaml").write_bytes("bank: x\n# ol\xe1\n".encode("latin-1"))
    with pytest.raises(UserError) as info:
        bank.load_any("latin1.yaml")
    assert str(info.value) == "latin1.yaml:2:1: the file is not UTF-8 text"


def test_alias_bomb_is_stopped(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 8):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    (tmp_path / "bomb.yaml").write_text("\n".join(lines) + "\n")
    with pytest.raises(UserError, match="the document is too large"):
        bank.load_any("bomb.yaml")


def test_errors_survive_pickling():
    err = bank.BankError("exercises[0].kind: unknown kind 'x'", "b.yaml:3:9")
    back = pickle.loads(pickle.dumps(err))
    assert str(back) == str(err) and back.where == "b.yaml:3:9"


# ----------------------------------------------------------------------------- shipped banks


def test_default_banks_dir(monkeypatch, tmp_path):
    monkeypatch.setenv("EXGEN_BANKS", str(tmp_path))
    assert bank.default_banks_dir() == tmp_path
    assert bank.default_set_path() == tmp_path / "sets" / "default.yaml"
    monkeypatch.delenv("EXGEN_BANKS")
    found = bank.default_banks_dir()
    assert found in (REPO / "banks", Path(bank.__file__).resolve().parents[1] / "data" / "banks")


def _readme_blocks() -> list[str]:
    text = (REPO / "banks" / "README.md").read_text(encoding="utf-8")
    return [chunk.split("```", 1)[0] for chunk in text.split("```yaml\n")[1:]]


def test_readme_whole_banks_load_and_pass_validation(tmp_path):
    """Every ```yaml block of banks/README.md that starts with `bank:` loads with the real kinds
    and passes a short `exgen validate`."""
    from exgen.commands.validate import validate

    blocks = [b for b in _readme_blocks() if b.startswith("bank:")]
    assert blocks, "the README shows at least one whole bank"
    for i, body in enumerate(blocks):
        p = tmp_path / f"readme{i}.yaml"
        p.write_text(body, encoding="utf-8")
        bank.load_bank(p)
        report = validate([p], samples=20)
        assert report.ok, report.text()


def test_readme_parameter_and_constraint_examples(toy, tmp_path):
    """The README's `params:` and `constraints:` examples compile and draw (on the test kind)."""
    from exgen import sampling

    blocks = _readme_blocks()
    params = next(b for b in blocks if b.startswith("params:"))
    constraints = next(b for b in blocks if b.startswith("constraints:"))
    exercise = (
        "bank: readme\nexercises:\n  - id: e\n    kind: toy\n    title: {pt: T, en: T}\n"
        + textwrap.indent(params, "    ")
        + textwrap.indent(constraints, "    ")
        + '    setup: {p: "s + a"}\n    questions: {root: 1}\n    statement: {pt: x, en: x}\n'
    )
    p = tmp_path / "readme.yaml"
    p.write_text(exercise, encoding="utf-8")
    ex = bank.load_bank(p).exercises[0]
    assert [q.name for q in ex.params] == ["a", "b", "c", "d", "z", "w", "p", "q", "K0", "T"]
    for i in range(20):
        d = sampling.draw_variant(ex, course_seed="readme", set_id="r", student_id=f"s{i}")
        v = {k: sympy.Rational(x) if "sqrt" not in x else x for k, x in d.variant.params.items()}
        assert v["a"] + 1 <= v["c"] <= 2 * v["a"] + 4 and v["d"] not in (5, v["a"]) and v["q"] != v["a"]
        assert v["a"] != v["b"] and v["a"] * v["b"] < 12


# ----------------------------------------------------------------------------- any typo


def test_any_small_typo_loads_or_gives_one_located_line(toy, tmp_path_factory):
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    source = (DATA / "banks" / "toy.yaml").read_text(encoding="utf-8")
    folder = tmp_path_factory.mktemp("typo")
    chars = st.sampled_from(list(" \n:-[]{}'\"#*&!|>%@,0123456789abcsKxyz/+()^$\t.\\") + ["{{", "}}", "{%", "params."])

    @settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(st.lists(st.tuples(st.integers(0, len(source) - 1), st.integers(0, 2), chars), min_size=1, max_size=3))
    def check(edits):
        text = source
        for pos, op, ch in edits:
            pos = min(pos, len(text) - 1)
            text = (text[:pos] + text[pos + 1:], text[:pos] + ch + text[pos:], text[:pos] + ch + text[pos + 1:])[op]
        path = folder / "typo.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            bank.load_any(path)
        except UserError as exc:
            message = str(exc)
            assert "\n" not in message
            where = message.split(": ", 1)[0]
            file, line, col = where.rsplit(":", 2)
            assert file.endswith("typo.yaml") and line.isdigit() and col.isdigit()

    check()
