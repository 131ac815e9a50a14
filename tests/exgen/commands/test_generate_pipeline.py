"""The generate pipeline: set -> students -> variants -> renderers -> summary; validate; list."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from exgen.commands import generate as gen
import toykind
from exgen.kinds import registry
from exgen.model.errors import UserError
from exgen.commands.validate import validate, validate_command
from repo_paths import DATA as _DATA

BANKS = _DATA / "banks"
TOYSET = BANKS / "sets" / "toyset.yaml"


@pytest.fixture(autouse=True)
def toy():
    with registry.installed({"toy": toykind.KIND}):
        yield


def tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


# ----------------------------------------------------------------------------- generate


def test_generate_writes_sheets_solutions_key_and_summary(tmp_path, capsys):
    out = tmp_path / "out"
    summary = gen.generate([TOYSET], count=4, out_dir=out)
    files = tree(out)
    for lang in ("pt", "en"):
        for which in ("problems", "solutions"):
            assert [f for f in files if f.startswith(f"{lang}/{which}/")] == [
                f"{lang}/{which}/s00{i}.md" for i in range(1, 5)]
    assert "key.json" in files and "summary.txt" in files and "access.json" in files
    key = json.loads(files["key.json"])
    assert sorted(key["students"]) == ["s001", "s002", "s003", "s004"]
    s1 = key["students"]["s001"]
    assert sorted(s1["variants"]) == ["linear", "linear-again", "odd"]
    assert sorted(s1["answers"]) == ["linear-again.root", "linear-again.total", "linear.root", "linear.total",
                                     "odd.poly", "odd.root"]
    points = {q["id"]: q["points"] for q in key["questions"]}
    assert points["linear.root"] == 3 and points["linear-again.root"] == 2  # the set's override
    text = files["summary.txt"].decode()
    assert text.startswith("set toy-week (Semana de teste): 4 students, 3 exercises (6 questions), languages pt, en")
    assert "  md     en/problems/ (4 files)" in text and "  json   ./ (2 files)" in text  # key, access
    assert "variants: no two students share a variant of any exercise" in text
    assert summary.students == 4 and summary.formats == ("md", "json")
    assert capsys.readouterr().err == ""  # no progress bar when stderr is not a terminal


def test_same_seed_same_bytes_other_seed_other_variants(tmp_path):
    gen.generate([TOYSET], count=5, out_dir=tmp_path / "a")
    gen.generate([TOYSET], count=5, out_dir=tmp_path / "b")
    gen.generate([TOYSET], count=5, out_dir=tmp_path / "c", seed="another course")
    a, b, c = tree(tmp_path / "a"), tree(tmp_path / "b"), tree(tmp_path / "c")
    assert a == b
    ka, kc = json.loads(a["key.json"]), json.loads(c["key.json"])
    assert ka["students"]["s001"]["variants"] != kc["students"]["s001"]["variants"]


def test_jobs_do_not_change_a_byte(tmp_path):
    """Drawing and rendering (md, tex, ipynb split by students) in workers: the same bytes."""
    gen.generate([TOYSET], count=9, out_dir=tmp_path / "one", jobs=1, formats="md,tex,ipynb,json")
    gen.generate([TOYSET], count=9, out_dir=tmp_path / "two", jobs=2, formats="md,tex,ipynb,json")
    one, two = tree(tmp_path / "one"), tree(tmp_path / "two")
    assert len(one) == 2 * 9 * (2 + 2 + 1) + 3 and one == two  # + key, access, summary


def test_a_file_common_to_all_students_is_written_whole(tmp_path, monkeypatch):
    """Should a renderer write an index for all students, splitting by students must not
    leave a partial one."""
    from exgen.render import markdown

    real = markdown.write

    def with_index(pset, out_dir):
        paths = real(pset, out_dir)
        index = Path(out_dir) / "index.txt"
        index.write_text("\n".join(s.student.id for s in pset.sheets) + "\n")
        return paths + [index]

    monkeypatch.setattr(markdown, "write", with_index)
    gen.generate([TOYSET], count=9, out_dir=tmp_path, jobs=2, formats="md")
    assert (tmp_path / "index.txt").read_text().split() == [f"s00{i}" for i in range(1, 10)]


def test_banks_instead_of_a_set_and_the_seed_note(tmp_path):
    summary = gen.generate([BANKS / "toy.yaml"], count=2, out_dir=tmp_path, languages="en", formats="json")
    assert summary.set_id == "toy" and summary.languages == ("en",)
    assert summary.notes == ["no course seed given (--seed or the set's seed:): anyone can reproduce these variants"]
    key = json.loads((tmp_path / "key.json").read_text())
    assert key["languages"] == ["en"]
    assert not (tmp_path / "pt").exists()


def test_too_few_variants_is_in_the_summary(tmp_path):
    summary = gen.generate([BANKS / "toy.yaml"], count=5, out_dir=tmp_path, formats="json", seed="s")
    assert ("warning: exercise 'small': only 3 distinct variants for 5 students (it has at most 3); "
            "2 students share a variant with another") in summary.text()


def test_default_set_from_the_banks_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("EXGEN_BANKS", str(BANKS))
    summary = gen.generate([], out_dir=tmp_path, formats="json")
    assert summary.set_id == "toy-default" and summary.students == gen.DEFAULT_COUNT


def test_user_errors_write_nothing(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(UserError, match="--format: unknown format 'docx'"):
        gen.generate([TOYSET], count=2, out_dir=out, formats="md,docx")
    with pytest.raises(UserError, match="--lang: the set has no 'fr' text"):
        gen.generate([TOYSET], count=2, out_dir=out, languages="fr")
    with pytest.raises(UserError, match="no acceptable draw of exercise 'impossible'"):
        gen.generate([BANKS / "flaky.yaml"], count=2, out_dir=out)
    with pytest.raises(UserError, match="give one set recipe, or any number of banks"):
        gen.generate([TOYSET, BANKS / "toy.yaml"], count=2, out_dir=out)
    assert not out.exists()


def test_generate_command_prints_the_summary(tmp_path, capsys):
    args = argparse.Namespace(paths=[str(TOYSET)], students=None, count=3, seed="x", lang=None,
                              format="json", out=str(tmp_path / "o"), jobs=1)
    assert gen.generate_command(args) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("set toy-week (Semana de teste): 3 students")
    assert out.rstrip().endswith("summary.txt")


def test_cli_generate(tmp_path, capsys, monkeypatch):
    from exgen import cli

    monkeypatch.chdir(tmp_path)
    assert cli.main(["generate", str(TOYSET), "--count", "2", "--format", "md,json"]) == 0
    assert (tmp_path / "out" / "key.json").is_file()
    assert cli.main(["generate", str(TOYSET), "--count", "0"]) == 2
    assert capsys.readouterr().err == "exgen: error: --count: expected a positive number of students, got 0\n"


# ----------------------------------------------------------------------------- rosters


def roster(tmp_path, text, encoding="utf-8") -> Path:
    p = tmp_path / "roster.csv"
    p.write_bytes(text.encode(encoding))
    return p


def test_moodle_roster_in_english(tmp_path):
    p = roster(tmp_path, "First name,Surname,ID number,Institution,Department,Email address\n"
                         "Ana,Souza,2023002,U,D,ana@x.br\n"
                         "Bruno,Lima,2023001,U,D,bruno@x.br\n")
    students = gen.read_roster(p)
    assert [(s.id, s.name, s.email) for s in students] == [
        ("2023001", "Bruno Lima", "bruno@x.br"), ("2023002", "Ana Souza", "ana@x.br")]


def test_moodle_roster_in_portuguese_with_semicolons_and_bom(tmp_path):
    p = roster(tmp_path, "\ufeffNome;Sobrenome;Número de identificação;Endereço de email\n"
                         "Cláudia;Reis;RA-7;claudia@x.br\n\n")
    (s,) = gen.read_roster(p)
    assert (s.id, s.name, s.email) == ("RA-7", "Cláudia Reis", "claudia@x.br")


def test_roster_without_id_numbers_falls_back_to_the_email(tmp_path):
    p = roster(tmp_path, "First name,Surname,ID number,Email address\nAna,Souza,,ana@x.br\nBia,Melo,,bia@x.br\n")
    assert [s.id for s in gen.read_roster(p)] == ["ana@x.br", "bia@x.br"]


def test_roster_errors_are_one_line_with_the_line_number(tmp_path):
    p = roster(tmp_path, "First name,Surname,ID number\nAna,Souza,1\nBia,Melo,\n")
    with pytest.raises(UserError) as info:
        gen.read_roster(p)
    assert str(info.value).endswith("roster.csv:3: empty 'ID number' (it is filled in on other rows)")
    p = roster(tmp_path, "First name,ID number\nAna,1\nBia,1\n")
    with pytest.raises(UserError, match=r"roster.csv:3: duplicate student id '1' \(first at line 2\)"):
        gen.read_roster(p)
    p = roster(tmp_path, "Name,Grade\nAna,10\n")
    with pytest.raises(UserError, match=r"roster.csv:1: no student id column .*found: Name, Grade\)"):
        gen.read_roster(p)


def test_generate_with_a_roster(tmp_path):
    p = roster(tmp_path, "Nome completo,Matrícula\nAna Souza,a1\nBruno Lima,b2\n")
    gen.generate([TOYSET], students=p, out_dir=tmp_path / "o", formats="json")
    key = json.loads((tmp_path / "o" / "key.json").read_text())
    assert {sid: v["name"] for sid, v in key["students"].items()} == {"a1": "Ana Souza", "b2": "Bruno Lima"}


# ----------------------------------------------------------------------------- validate and list


def test_validate_passes_a_sound_bank(tmp_path):
    report = validate([BANKS / "toy.yaml"], samples=40)
    assert report.ok
    by_id = {e.exercise: e for e in report.exercises}
    assert by_id["linear"].accepted == 40 and by_id["linear"].distinct > 30
    assert by_id["small"].distinct == 3 and by_id["odd"].distinct <= 15
    assert 0.3 < by_id["odd"].acceptance < 0.7  # about half the roots are odd
    assert by_id["odd"].reasons == {"filter odd_root": by_id["odd"].tries - 40}
    root = next(s for s in by_id["odd"].spreads if s.id == "root")
    assert root.type == "number" and root.low == "-29" and root.high == "-1"
    text = report.text()
    assert text.splitlines()[0].split() == ["exercise", "kind", "accepted", "tries", "accept", "distinct",
                                            "oracle", "errors", "status"]
    assert "all passed" in text.splitlines()[-1]


def test_validate_fails_on_oracle_disagreements_errors_and_impossible_banks(capsys, monkeypatch):
    monkeypatch.chdir(BANKS)
    args = argparse.Namespace(banks=["flaky.yaml"], samples=30, seed=None)
    assert validate_command(args) == 1
    text = capsys.readouterr().out
    rows = {line.split()[0]: line.split() for line in text.splitlines()[2:5]}
    assert rows["flaky/flaky"][-1] == "FAIL" and int(rows["flaky/flaky"][6]) > 0
    assert rows["flaky/broken"][-1] == "FAIL" and int(rows["flaky/broken"][7]) > 0
    assert rows["flaky/impossible"][-1] == "FAIL" and rows["flaky/impossible"][2] == "0/30"
    assert "PROBLEM: no acceptable draw" in text
    assert "error x" in text and "ZeroDivisionError: division by zero in the toy kind" in text
    assert text.rstrip().endswith("3 failed")


def test_validate_report_does_not_depend_on_jobs():
    one = validate([BANKS / "toy.yaml"], samples=30, jobs=1).text()
    two = validate([BANKS / "toy.yaml"], samples=30, jobs=2).text()
    assert one == two


def test_validate_hands_back_the_first_variants_whatever_the_jobs():
    # the kinds' tests grade these (tests/conftest.py)
    one = validate([BANKS / "toy.yaml"], samples=30, jobs=1, keep=12)
    two = validate([BANKS / "toy.yaml"], samples=30, jobs=2, keep=12)
    keys = [[v.key for v in e.variants] for e in one.exercises]
    assert keys == [[v.key for v in e.variants] for e in two.exercises]
    assert max(len(k) for k in keys) == 12 and all(len(k) <= 12 for k in keys)
    assert validate([BANKS / "toy.yaml"], samples=30).exercises[0].variants == []


def test_list_shows_kinds_banks_exercises_and_sets(capsys, monkeypatch):
    monkeypatch.setenv("EXGEN_BANKS", str(BANKS))
    monkeypatch.chdir(BANKS)
    assert gen.list_command(argparse.Namespace(banks=[])) == 0
    out = capsys.readouterr().out
    assert "  toy          Test kind: root of a first-degree polynomial" in out
    assert "  toy.yaml  (bank toy: Test bank; pt, en)" in out
    assert "    linear  toy         Root of a polynomial [root, total, 324 variants at most]" in out
    assert "sets:" in out and "  sets/toyset.yaml  (set toy-week: Test week; pt, en)" in out
    data = gen.list_data([BANKS / "toy.yaml"])
    assert [e["id"] for e in data["banks"][0]["exercises"]] == ["linear", "odd", "small"]
