"""The regrade round trip of a Moodle quiz, against the port of Moodle 4.5.15's rules
(tests/support/moodle_rules): the export's questions as Moodle imports them; attempts answered
right, wrong, partly and not at all; the quiz Responses report (pt_br and en) laid out as Moodle
downloads it; ``grader grade`` with a roster; its grade-import CSV through Moodle's grade
import rules, with the expected grade for every student. A report that matches nothing exits 2.
"""

from __future__ import annotations

import csv
import datetime as dt
import json

import pytest
from moodle_export import (
    SITE,
    SLOW_VARIANTS,
    hand_built_export,
    questions,
    report_slot,
    shipped_export,
)
from moodle_rules import MOODLE_RELEASE, grade_import, responses_report

from grader import key as answer_key
from grader.batch import grade_file
from grader.batch.moodle import split_parts
from grader.cli import main as grader_main

GRADE_MAX = 10.0
PLAN = {"ana": "right", "bruno": "wrong", "carla": "blank", "davi": "first"}  # how each answers
ROSTER = [("Ana", "Lima", "ana@example.org", "1001"), ("Bruno", "Sá", "bruno@example.org", "1002"),
          ("Carla", "Dias", "carla@example.org", "1003"), ("Davi", "Reis", "davi@example.org", "1004"),
          ("Eva", "Luz", "eva@example.org", "1005")]  # Eva made no attempt


def _roster(path):
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["First name", "Last name", "Email address", "ID number"])
        w.writerows(ROSTER)
    return path


def _report(variants, lang, path):
    """A Responses report: one slot per exercise; student k draws variant k of each (cycling);
    plus an attempt by a user who is not in the roster. Returns the expected share of the
    points of each roster student."""
    by_exercise = {}
    for v in variants:
        by_exercise.setdefault(v.entry.exercise, []).append(v)
    exercises = sorted(by_exercise)
    slots = [responses_report.Slot(n, n) for n in range(1, len(exercises) + 1)]
    attempts, expected, sumgrades = [], {}, 0.0
    people = [(r, PLAN[r[0].lower()]) for r in ROSTER if r[0].lower() in PLAN] + \
        [(("Zé", "Fora", "ze@example.org", "9999"), "right")]
    for k, ((first, last, email, idnumber), how) in enumerate(people):
        data, earned, total, marks, mark_max = {}, 0.0, 0.0, 0.0, 0.0
        for n, ex in enumerate(exercises, 1):
            v = by_exercise[ex][k % len(by_exercise[ex])]
            slot_how = how if how != "first" else ("right" if n == 1 else "blank")
            qsum, rsum, fraction = report_slot(v, lang, slot_how)
            data[n] = responses_report.SlotData(questionsummary=qsum, responsesummary=rsum)
            points = sum(float(s["points"]) for s in v.entry.answers.values())
            total += points
            earned += points if slot_how == "right" else 0.0
            marks += fraction * v.question.defaultmark
            mark_max += v.question.defaultmark
        sumgrades = max(sumgrades, mark_max)
        expected[idnumber] = (earned / total, marks / mark_max)
        attempts.append(responses_report.Attempt(
            last, first, {"email": email, "idnumber": idnumber}, "finished",
            dt.datetime(2026, 3, 5, 9, 0), dt.datetime(2026, 3, 5, 9, 40), marks, data))
    options = responses_report.ReportOptions(slots=slots, quiz_grade=GRADE_MAX, quiz_sumgrades=sumgrades,
                                             identity_fields=("email", "idnumber"), showqtext=True)
    path.write_bytes(responses_report.write_csv(attempts, options, SITE[lang]))
    return expected


def round_trip(out, key_path, key, lang, tmp_path):
    assert MOODLE_RELEASE.startswith("4.5.15")
    _xml, variants = questions(out, key, lang)
    report = tmp_path / f"responses-{lang}.csv"
    expected = _report(variants, lang, report)
    summary = grade_file(key_path, report, tmp_path / f"grades-{lang}", roster=_roster(tmp_path / "roster.csv"),
                         grade_max=GRADE_MAX, jobs=1)
    with open(tmp_path / f"grades-{lang}" / "grades.csv", encoding="utf-8") as fh:
        grades = {r["student"]: r for r in csv.DictReader(fh)}
    for idnumber, (share, moodle_share) in expected.items():
        if idnumber == "9999":
            continue
        row = grades[idnumber]
        assert float(row["total"]) / float(row["max"]) == pytest.approx(share, abs=1e-9), (idnumber, row)
        if share in (0.0, 1.0):  # Moodle's own grading of these fields is the grader's
            assert moodle_share == pytest.approx(share, abs=1e-9), idnumber
    assert summary.unknown_students == 1  # the user who is not in the roster
    # Moodle's grade import takes the file whole, with the expected grades
    users = [{"id": i, "email": r[2], "idnumber": r[3], "username": r[0].lower()} for i, r in enumerate(ROSTER, 1)]
    data = (tmp_path / f"grades-{lang}" / "moodle-grade-import.csv").read_bytes()
    result = grade_import.check_import(data, users, {7: {"grademin": 0, "grademax": GRADE_MAX}},
                                       map_from="ID number", map_to="useridnumber", mapping={"grade": 7},
                                       lang=SITE[lang])
    got = {users[uid - 1]["idnumber"]: grade for uid, _item, grade in result.grades}
    assert got == pytest.approx({i: s * GRADE_MAX for i, (s, _m) in expected.items() if i != "9999"}, abs=1e-4)
    return summary


@pytest.fixture(scope="module")
def hand_built(tmp_path_factory):
    out = tmp_path_factory.mktemp("moodle-hand")
    return (out, *hand_built_export(out))


@pytest.mark.parametrize("lang", ["pt", "en"])
def test_round_trip_of_a_quiz(hand_built, lang, tmp_path):
    out, path, key = hand_built
    round_trip(out, path, key, lang, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["pt", "en"])
def test_round_trip_of_the_shipped_banks(tmp_path_factory, lang, tmp_path):
    out, key = shipped_export(tmp_path_factory, SLOW_VARIANTS)
    round_trip(out, out / "key.json", key, lang, tmp_path)


def test_a_report_that_matches_nothing_exits_2(hand_built, tmp_path, capsys):
    _out, path, _key = hand_built
    report = tmp_path / "other.csv"
    report.write_text("Last name,First name,Email address,Status,Grade/10.00,Question 1,Response 1\n"
                      "Lima,Ana,ana@example.org,Finished,5.00,What is 2+2?,part 1: 4\n", encoding="utf-8")
    assert grader_main(["grade", str(path), str(report), "--out", str(tmp_path / "g")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no response matches a variant" in err and "'Response 1'" in err
    assert not (tmp_path / "g").exists()


def test_a_report_whose_users_are_not_in_the_roster_exits_2(hand_built, tmp_path, capsys):
    out, path, key = hand_built
    _xml, variants = questions(out, key, "en")
    report = tmp_path / "report.csv"
    _report(variants, "en", report)
    stranger = tmp_path / "roster.csv"
    stranger.write_text("First name,Last name,Email address\nX,Y,x@elsewhere.org\n", encoding="utf-8")
    assert grader_main(["grade", str(path), str(report), "--roster", str(stranger),
                        "--out", str(tmp_path / "g")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no student of the report is in the roster" in err


# ------------------------------------------------------------------ the key's variant entries
V1 = {"format": "exgen-key", "version": 1, "set": "s", "languages": ["en"],
      "questions": [{"id": "ex.q", "points": 2}],
      "students": {"s1": {"answers": {"ex.q": {"type": "number", "expected": "2"}}}}}
VARIANT = {"exercise": "ex", "answers": {"ex.q": {"type": "number", "expected": "2"}},
           "fields": {"ex.q": [{"weight": 2, "spec": {"type": "number", "expected": "2"}}]}}


def test_key_version_2_keeps_variant_entries_and_reads_version_1():
    v1 = answer_key.loads(json.dumps(V1))
    assert v1.version == 1 and list(v1.of_kind("student")) == ["s1"] and not v1.of_kind("variant")
    v2 = answer_key.loads(json.dumps(dict(V1, version=2, variants={"ex-abc": VARIANT})))
    (entry,) = v2.of_kind("variant").values()
    assert (entry.id, entry.exercise, entry.fields) == ("ex-abc", "ex", VARIANT["fields"])
    again = answer_key.loads(answer_key.dumps(v2))
    assert json.loads(answer_key.dumps(again)) == json.loads(answer_key.dumps(v2))
    assert json.loads(answer_key.dumps(again))["version"] == 2


@pytest.mark.parametrize("variant,message", [
    (dict(VARIANT, fields={}), '"fields" must list the fields'),
    (dict(VARIANT, fields={"ex.q": [{"weight": 0, "spec": {"type": "number", "expected": "2"}}]}), "whole number >= 1"),
    (dict(VARIANT, fields={"ex.q": [{"weight": 1, "spec": {"type": "number"}}]}), 'needs "type" and "expected"'),
])
def test_bad_variant_entries_are_one_line(variant, message):
    with pytest.raises(answer_key.KeyFileError, match=message):
        answer_key.loads(json.dumps(dict(V1, version=2, variants={"ex-abc": variant})))


def test_cloze_responses_are_split_by_the_known_field_count():
    assert split_parts("part 1: 3,5; part 2: (a; b); part 3:", 3) == ["3,5", "(a; b)", ""]
    assert split_parts("parte 1: x; parte 2: y", 2) == ["x", "y"]
    assert split_parts("part 1: x", 2) is None and split_parts("7", 1) == ["7"]
