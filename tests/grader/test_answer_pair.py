"""The pair answer type (grader/answers/pair.py), added as one module, its texts and a registry
line: every medium picks it up with no other change — the grader, `grader grade` over a CSV,
a Moodle question, a notebook answer cell and an nbgrader test cell."""

from __future__ import annotations

import ast
import json
from types import SimpleNamespace

from exgen.model.variant import ProblemSet, Question, Student, StudentSheet, Variant
from exgen.nbgrader.notebook import QuestionCell, build_notebook
from exgen.render import moodle
from grader import evaluate
from grader import notebook as gnb
from grader.answers import TYPES
from grader.cli import main
from moodle_check import CLOZE_FIELD, check_moodle_xml

SPEC = {"id": "crossing.point", "type": "pair", "expected": "(55/4, sqrt(5))", "points": 2}


def test_graded_by_the_grader():
    v = evaluate(SPEC, "(13,75; 2,236)", lang="pt")
    assert (v.correct, v.note, v.understood) == (True, "correct", "Entendi: (13,75; 2,236)")
    v = evaluate(SPEC, "(2.236, 13.75)")
    assert (v.correct, v.note, v.score) == (False, "swapped", 0.0)
    assert "pair" in TYPES and "swapped" in TYPES["pair"].notes


def test_graded_by_grader_grade_over_a_csv(tmp_path, capsys):
    key = {"format": "exgen-key", "version": 1, "set": "toy", "languages": ["en", "pt"],
           "questions": [{"id": "crossing.point", "points": 2}],
           "students": {sid: {"name": sid, "answers": {"crossing.point": SPEC}}
                        for sid in ("s1", "s2", "s3")}}
    key_path = tmp_path / "key.json"
    key_path.write_text(json.dumps(key), encoding="utf-8")
    csv_path = tmp_path / "responses.csv"
    csv_path.write_text('student,crossing.point\ns1,"(13.75, 2.236)"\ns2,"(13.75, 3)"\n'
                        's3,"(1, 2, 3)"\n', encoding="utf-8")
    out = tmp_path / "out"
    assert main(["grade", str(key_path), str(csv_path), "--out", str(out)]) == 0
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    got = {s["id"]: s["answers"]["crossing.point"] for s in report["students"]}
    assert [got[s]["note"] for s in ("s1", "s2", "s3")] == ["correct", "one-right", "unparsable"]
    assert (got["s2"]["category"], got["s2"]["earned"]) == ("partial", 1.0)  # one number of two


def test_asked_in_a_moodle_question_as_two_numerical_fields(tmp_path):
    variant = Variant(
        exercise="crossing", kind="toy", key="k1", params={},
        title={"en": "Crossing point", "pt": "Ponto de cruzamento"},
        statement={"en": "Where does the locus cross the imaginary axis?",
                   "pt": "Onde o lugar das raízes cruza o eixo imaginário?"},
        questions=(Question(id="point", prompt={"en": "Give $(K, \\omega)$.",
                                                "pt": "Dê $(K, \\omega)$."},
                            answer=SPEC, points=2,
                            solution={"en": "$(55/4, \\sqrt{5})$", "pt": "$(55/4, \\sqrt{5})$"}),),
        steps=())
    pset = ProblemSet(id="toy", title={"en": "Toy", "pt": "Toy"}, languages=("en", "pt"),
                      sheets=(StudentSheet(Student("v001"), (variant,)),))
    xml = moodle.build(pset, "pt", tmp_path)
    assert list(check_moodle_xml(xml.encode("utf-8")).values()) == [1]  # one question
    fields = CLOZE_FIELD.findall(xml)
    assert [kind for _, kind, _ in fields] == ["NUMERICAL", "NUMERICAL"]
    # issue 11: 3 significant figures by default, half a unit of the third (was rtol 1e-3)
    assert "%100%13.75:0.05" in xml and "grader grade" not in xml  # graded by Moodle
    asked = TYPES["pair"].moodle(SPEC, "en")
    assert asked.faithful and len(asked.fields) == 2
    # each response is regraded as the number it is
    first, second = asked.fields
    assert evaluate(first.regrade, "13.75").correct and evaluate(second.regrade, "2.236").correct


def test_asked_in_a_notebook_cell_and_graded_there(capsys):
    recipe = SimpleNamespace(id="toy", title={"en": "Toy"},
                             entries=[SimpleNamespace(exercise=SimpleNamespace(
                                 spec=SimpleNamespace(id="crossing")))])
    cell = QuestionCell(qid="crossing.point", exercise="crossing", variable="crossing_point",
                        points=2.0, type="pair")
    nb = build_notebook(recipe, [cell], "en", {})
    answer = next(c for c in nb.cells if c.get("id") == "answer-crossing_point")
    assert answer.source.startswith('# (a) answer in crossing_point; format, for example: '
                                    '"(13.75, 2.24)" or (13.75, 2.24)')
    # what a student leaves in the cell: a tuple, or the literal of the expected value
    assert gnb.score_cell(SPEC, (13.75, 2.236), points=2) == 2.0
    assert gnb.score_cell(SPEC, ast.literal_eval(TYPES["pair"].literal(SPEC, "en")), points=2) == 2.0
    assert "Understood: (13.75, 2.236)" in capsys.readouterr().out
