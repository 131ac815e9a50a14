"""The port of Moodle's rules (tests/support/moodle_rules, pinned to Moodle 4.5.15, commit
215f44380bdc3ccf852a3a22e34f8423ff64033a) checked against Moodle's own expectations.

Cases are Moodle's PHPUnit (and one behat) cases, ported as data, from moodle/moodle:

- question/type/multianswer/tests/question_type_test.php @4929d6c3 (4.4+):
  test_questiontext_extraction_of_multiplechoice_subquestions_variants;
- question/type/multianswer/tests/helper.php (twosubq form data, fourmc, numericalzero) with
  question/type/multianswer/tests/question_test.php @3536435e: test_grading,
  test_get_correct_response, test_summarise_response, test_get_num_parts_right(_fourmc);
- question/type/numerical/tests/answerprocessor_test.php @58299c8f: parse_response_provider,
  apply_units_provider(_with_units), euro_provider, percent_provider, currency_provider;
- question/type/numerical/tests/answer_test.php @58299c8f: all within_tolerance tests;
- question/type/numerical/tests/question_test.php @76811d0b with tests/helper.php @2c709bbb:
  test_grading, test_grading_with_units(_graded), test_grading_unit, test_grading_currency,
  test_get_correct_response*, test_summarise_response*, test_is_complete/gradable_response;
- question/type/shortanswer/tests/question_test.php @2d003286: test_compare_string_with_wildcard,
  test_compare_0_with_wildcard, test_compare_string_with_wildcard_many_stars, test_grading,
  test_get_correct_response(_escapedwildcards), test_summarise_response, test_is_*_response;
- grade/import/csv/tests/load_data_test.php @a4e65787: test_load_csv_content,
  test_check_user_exists, test_update_grade_item (bad grade);
- mod/quiz/report/responses/tests/behat/basic.feature: the Responses report's columns;
- question/format/xml/tests/fixtures/multianswer.xml @f747c15c: a Cloze file Moodle imports.

A few cases at the end are marked "from the source": they pin behaviours read in Moodle's code
that no Moodle test covers (Cloze escaping, validation refusals, decimal separators, CSV layout).
"""

from __future__ import annotations

import datetime as dt

import pytest

from moodle_rules import MOODLE_COMMIT, MOODLE_RELEASE, cloze, grade_import, responses_report, shortanswer, xml_format
from moodle_rules.multichoice import LAYOUT_DROPDOWN, LAYOUT_HORIZONTAL, LAYOUT_VERTICAL
from moodle_rules.numerical import (GRADEDPARTIAL, GRADEDRIGHT, GRADEDWRONG, UNITGRADED, UNITGRADEDOUTOFMARK,
                                    UNITGRADEDOUTOFMAX, UNITINPUT, UNITOPTIONAL, UNITSELECT, AnswerProcessor,
                                    NumericalAnswer, NumericalQuestion)


def test_pinned_release():
    assert MOODLE_RELEASE == "4.5.15 (Build: 20261005)"
    assert MOODLE_COMMIT == "215f44380bdc3ccf852a3a22e34f8423ff64033a"


# ------------------------------------------------------------------ multianswer (Cloze)
MC_VARIANTS = """<p>Match the following cities with the correct state:</p>
            <ul>
            <li>1 San Francisco:{1:MULTICHOICE:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>2 Tucson:{1:MC:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            <li>3 Los Angeles:{1:MULTICHOICE_S:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>4 Phoenix:{1:MCS:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            <li>5 San Francisco:{1:MULTICHOICE_H:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>6 Tucson:{1:MCH:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            <li>7 Los Angeles:{1:MULTICHOICE_HS:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>8 Phoenix:{1:MCHS:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            <li>9 San Francisco:{1:MULTICHOICE_V:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>10 Tucson:{1:MCV:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            <li>11 Los Angeles:{1:MULTICHOICE_VS:=California#OK~%33.33333%Ohio#Not really~Arizona#Wrong}</li>
            <li>12 Phoenix:{1:MCVS:%0%California#Wrong~%33,33333%Ohio#Not really~=Arizona#OK}</li>
            </ul>"""


def test_questiontext_extraction_of_multiplechoice_subquestions_variants():
    q = cloze.qtype_multianswer_extract_question(MC_VARIANTS)
    assert sorted(q.fields) == list(range(1, 13))
    for key, sub in q.fields.items():
        assert sub.qtype == "multichoice"
        assert sub.shuffleanswers == (0 if key in (1, 2, 5, 6, 9, 10) else 1)
        expected_layout = LAYOUT_DROPDOWN if key <= 4 else LAYOUT_HORIZONTAL if key <= 8 else LAYOUT_VERTICAL
        assert sub.layout == expected_layout
        for ans in sub.answers:
            if ans.feedback == "OK":
                assert ans.fraction == 1
            elif ans.feedback == "Wrong":
                assert ans.fraction == 0
            else:
                assert ans.feedback == "Not really"
                assert ans.fraction == pytest.approx(0.3333333)


TWOSUBQ = ('Complete this opening line of verse: "The '
           '{1:SHORTANSWER:Dog#Wrong, silly!~=Owl#Well done!~*#Wrong answer} '
           'and the {1:MULTICHOICE:Bow-wow#You seem to have a dog obsessions!'
           '~Wiggly worm#Now you are just being ridiculous!~=Pussy-cat#Well done!}'
           ' went to sea".')


def test_extract_twosubq_matches_the_helper_question_data():
    q = cloze.qtype_multianswer_extract_question(TWOSUBQ)
    assert q.questiontext == 'Complete this opening line of verse: "The {#1} and the {#2} went to sea".'
    assert q.defaultmark == 2.0
    sa, mc = q.fields[1], q.fields[2]
    assert (sa.qtype, sa.usecase) == ("shortanswer", False)
    assert [(a.text, a.fraction, a.feedback) for a in sa.answers] == [
        ("Dog", 0, "Wrong, silly!"), ("Owl", 1, "Well done!"), ("*", 0, "Wrong answer")]
    assert (mc.qtype, mc.layout, mc.single) == ("multichoice", LAYOUT_DROPDOWN, 1)
    assert [(a.text, a.fraction, a.feedback) for a in mc.answers] == [
        ("Bow-wow", 0, "You seem to have a dog obsessions!"),
        ("Wiggly worm", 0, "Now you are just being ridiculous!"), ("Pussy-cat", 1, "Well done!")]
    assert cloze.qtype_multianswer_validate_question(q) == {}


@pytest.fixture
def twosubq():
    q = cloze.qtype_multianswer_extract_question(TWOSUBQ)
    attempt = cloze.ClozeAttempt.from_question(q)
    attempt.subquestions[2].shuffleanswers = True  # the helper's question shuffles
    attempt.subquestions[2].start_attempt()
    right = attempt.subquestions[2].get_correct_response()["answer"]
    return attempt, right


def test_grading(twosubq):
    q, right = twosubq
    assert q.grade_response({"sub1_answer": "Owl", "sub2_answer": right}) == (1, GRADEDRIGHT)
    assert q.grade_response({"sub1_answer": "Owl"}) == (0.5, GRADEDPARTIAL)
    assert q.grade_response({"sub1_answer": "Goat", "sub2_answer": right}) == (0.5, GRADEDPARTIAL)
    assert q.grade_response({"sub1_answer": "Dog"}) == (0, GRADEDWRONG)


def test_get_correct_response(twosubq):
    q, right = twosubq
    assert q.get_correct_response() == {"sub1_answer": "Owl", "sub2_answer": right}


def test_summarise_response(twosubq):
    q, right = twosubq
    assert q.summarise_response({"sub1_answer": "Owl", "sub2_answer": right}) == "part 1: Owl; part 2: Pussy-cat"


def test_get_num_parts_right(twosubq):
    q, right = twosubq
    cases = [({"sub1_answer": "Frog", "sub2_answer": right}, 1), ({"sub1_answer": "Owl", "sub2_answer": right}, 2),
             ({"sub1_answer": "Dog", "sub2_answer": 3}, 0), ({"sub1_answer": "Owl"}, 1),
             ({"sub1_answer": "Dog"}, 0), ({"sub2_answer": right}, 1)]
    for response, n in cases:
        assert q.get_num_parts_right(response) == (n, 2)


def test_get_num_parts_right_fourmc():
    text = ("{1:MULTICHOICE:=California#OK~Arizona#Wrong}{1:MULTICHOICE:%0%California#Wrong~=Arizona#OK}"
            "{1:MULTICHOICE:=California#OK~Arizona#Wrong}{1:MULTICHOICE:%0%California#Wrong~=Arizona#OK}")
    q = cloze.ClozeAttempt.from_question(cloze.qtype_multianswer_extract_question(text))
    response = {f"sub{i}_answer": "1" for i in range(1, 5)}
    assert q.get_num_parts_right(response)[0] == 2


def test_numericalzero_mdl_35370():
    q = cloze.ClozeAttempt.from_question(cloze.qtype_multianswer_extract_question("Enter zero: {1:NUMERICAL:=0:0}."))
    assert q.grade_response({"sub1_answer": "0"}) == (1, GRADEDRIGHT)


# ------------------------------------------------------------------ numerical: answer processor
PARSE_RESPONSE = [
    (["3", "142", "", ""], "3.142"), (["", "2", "", ""], ".2"), (["1", "", "", ""], "1."),
    (["1", "0", "", ""], "1.0"), (["-1", "", "", ""], "-1."), (["+1", "0", "", ""], "+1.0"),
    (["1", "", "4", ""], "1e4"), (["3", "142", "-4", ""], "3.142E-4"), (["", "2", "+2", ""], ".2e+2"),
    (["1", "", "-1", ""], "1.e-1"), (["1", "0", "0", ""], "1.0e0"),
    (["3", "", "8", ""], "3x10^8"), (["3", "", "8", ""], "3×10^8"), (["3", "0", "8", ""], "3.0*10^8"),
    (["3", "00", "-8", ""], "3.00x10**-8"), (["0", "001", "7", ""], "0.001×10**7"),
    (["1", "", "", "m"], "1m"), (["3", "142", "", "m"], "3.142 m"), (["", "2", "", "m"], ".2m"),
    (["1", "", "", "cm"], "1.cm"), (["1", "0", "", "cm"], "1.0   cm"), (["-1", "", "", "m"], "-1.m"),
    (["+1", "0", "", "cm"], "+1.0cm"),
    (["1", "", "4", "m"], "1e4 m"), (["3", "142", "-4", "cm"], "3.142E-4  cm"), (["", "2", "+2", "m"], ".2e+2m"),
    (["1", "", "-1", "m"], "1.e-1 m"), (["1", "0", "0", "cm"], "1.0e0cm"),
    (["1000000", "", "", ""], "1,000,000"), (["1000", "00", "", "m"], "1,000.00 m"),
    ([None] * 4, "frog"), (["3", "", "", "frogs"], "3 frogs"), ([None] * 4, ". m"), ([None] * 4, ".e8 m"),
    ([None] * 4, ","),
]


@pytest.mark.parametrize("expected,text", PARSE_RESPONSE)
def test_parse_response(expected, text):
    ap = AnswerProcessor({"m": 1, "cm": 100}, False, ".", ",")
    assert ap.parse_response(text) == expected


def _check_units(result, value, unit, multiplier):
    got_value, got_unit, got_mult = result
    if value is None:
        assert got_value is None
    else:
        assert got_value == pytest.approx(value, abs=0.0001)
    assert got_unit == unit
    if multiplier is None:
        assert got_mult is None
    else:
        assert got_mult == pytest.approx(multiplier, abs=0.0001)


SPEED_UNITS = {"m/s": 1, "c": 3.3356409519815E-9, "mph": 2.2369362920544}


@pytest.mark.parametrize("value,unit,multiplier,text", [
    (3e8, "m/s", 1, "3x10^8 m/s"), (3e8, "", None, "3x10^8"), (1, "c", 299792458, "1c"),
    (1, "mph", 0.44704, "0001.000 mph"), (1, "frogs", None, "1 frogs"), (None, None, None, ". m/s"),
    (None, None, None, None), (None, None, None, ""), (None, None, None, "    "),
])
def test_apply_units(value, unit, multiplier, text):
    _check_units(AnswerProcessor(SPEED_UNITS, False, ".", ",").apply_units(text), value, unit, multiplier)


@pytest.mark.parametrize("value,unit,multiplier,text,separate", [
    (3e8, "m/s", 1, "3x10^8", "m/s"), (3e8, "", None, "3x10^8", ""), (1, "c", 299792458, "1", "c"),
    (1, "mph", 0.44704, "0001.000", "mph"), (1, "frogs", None, "1", "frogs"), (None, None, None, ".", "m/s"),
])
def test_apply_units_with_unit(value, unit, multiplier, text, separate):
    _check_units(AnswerProcessor(SPEED_UNITS, False, ".", ",").apply_units(text, separate), value, unit, multiplier)


@pytest.mark.parametrize("expected,text", [((-1000, "", None), "-1 000"), ((3.14159, "", None), "3,14159")])
def test_euro_style(expected, text):
    assert AnswerProcessor({}, False, ",", " ").apply_units(text) == pytest.approx(expected) or \
        AnswerProcessor({}, False, ",", " ").apply_units(text) == expected


@pytest.mark.parametrize("expected,text", [((3, "%", 0.01), "3%"), ((1e-6, "%", 0.01), "1e-6 %"), ((100, "", None), "100")])
def test_percent(expected, text):
    value, unit, mult = AnswerProcessor({"%": 100}, False, ".", ",").apply_units(text)
    assert (value, unit) == (pytest.approx(expected[0]), expected[1])
    assert mult == (None if expected[2] is None else pytest.approx(expected[2]))


@pytest.mark.parametrize("expected,text", [
    ((1234.56, "£", 1), "£1,234.56"), ((100, "$", 1), "$100"), ((100, "$", 1), "$100."),
    ((100.00, "$", 1), "$100.00"), ((100, "", None), "100"), ((100, "frog", None), "frog 100"),
])
def test_currency(expected, text):
    value, unit, mult = AnswerProcessor({"$": 1, "£": 1}, True, ".", ",").apply_units(text)
    assert (value, unit, mult) == (pytest.approx(expected[0]), expected[1], expected[2])


# ------------------------------------------------------------------ numerical: tolerance
def _ans(answer, tol, kind=2):
    return NumericalAnswer(answer=str(answer), fraction=1.0, tolerance=tol, tolerancetype=kind)


WITHIN_TOLERANCE = [
    # nominal
    (7.0, 1.0, 2, [(5.99, False), (6, True), (7, True), (8, True), (8.01, False)]),
    # nominal, zero
    (1e-20, 0.0, 2, [(0.9999999e-20, False), (1e-20, True), (1.0000001e-20, False)]),
    (0.0, 1e-24, 2, [(-2e-24, False), (-1e-24, True), (0, True), (1e-24, True), (2e-24, False)]),
    (0.0, 1e-24, 2, [(-1e-20, False), (-1e-35, True), (0, True), (1e-35, True), (1e-20, False)]),
    (1e-20, 1e-24, 2, [(1.0002e-20, False), (1.0001e-20, True), (1e-20, True), (1.0001e-20, True), (1.0002e-20, False)]),
    # blank tolerance
    (1234, "", 2, [(1234, True), (1234.000001, False), (0, False)]),
    # relative
    (7.0, 0.1, 1, [(6.29, False), (6.3, True), (7, True), (7.7, True), (7.71, False)]),
    # geometric, positive and negative answer
    (7.0, 1.0, 3, [(3.49, False), (3.5, True), (7, True), (14, True), (14.01, False)]),
    (-7.0, 1.0, 3, [(-3.49, False), (-3.5, True), (-7, True), (-14, True), (-14.01, False)]),
]


@pytest.mark.parametrize("answer,tol,kind,cases", WITHIN_TOLERANCE)
def test_within_tolerance(answer, tol, kind, cases):
    a = _ans(repr(answer) if isinstance(answer, float) else answer, tol, kind)
    for value, inside in cases:
        assert a.within_tolerance(value) is inside, (answer, tol, kind, value)


# ------------------------------------------------------------------ numerical: question
def _pi(**kw):
    answers = [NumericalAnswer("3.14", 1.0, 0, id=13), NumericalAnswer("3.142", 0.0, 0.005, id=14),
               NumericalAnswer("3.1", 0.0, 0.05, id=15), NumericalAnswer("3", 0.0, 0.5, id=16),
               NumericalAnswer("*", 0.0, 0, id=17)]
    q = NumericalQuestion(answers, unitdisplay=UNITOPTIONAL, unitgradingtype=0, unitpenalty=0.2, ap=AnswerProcessor({}))
    for k, v in kw.items():
        setattr(q, k, v)
    return q


def _unit():
    answers = [NumericalAnswer("1.25", 1.0, 0, id=13), NumericalAnswer("1.25", 0.5, 0.05, id=14),
               NumericalAnswer("*", 0.0, 0, id=17)]
    return NumericalQuestion(answers, unitdisplay=UNITSELECT, unitgradingtype=UNITGRADEDOUTOFMARK, unitpenalty=0.5,
                             ap=AnswerProcessor({"m": 1, "cm": 100}))


def _currency():
    answers = [NumericalAnswer("1332", 1.0, 0, id=13), NumericalAnswer("*", 0.0, 0, id=14)]
    return NumericalQuestion(answers, unitdisplay=UNITINPUT, unitgradingtype=UNITGRADEDOUTOFMAX, unitpenalty=0.2,
                             ap=AnswerProcessor({"$": 1}, True))


def _grade(q, response):
    fraction, state = q.grade_response(response)
    return (pytest.approx(fraction), state)


def test_numerical_is_complete_and_gradable():
    q = _pi()
    assert not q.is_complete_response({})
    assert q.is_complete_response({"answer": "0"}) and q.is_complete_response({"answer": 0})
    assert not q.is_complete_response({"answer": "test"})
    assert not q.is_gradable_response({})
    assert q.is_gradable_response({"answer": "0"}) and q.is_gradable_response({"answer": 0})
    assert q.is_gradable_response({"answer": "test"})


def test_numerical_grading():
    q = _pi()
    assert _grade(q, {"answer": "1.0"}) == (0, GRADEDWRONG)
    assert _grade(q, {"answer": "3.14"}) == (1, GRADEDRIGHT)


@pytest.mark.parametrize("gradingtype,cases", [
    (UNITOPTIONAL, [("3.14 frogs", 1, GRADEDRIGHT), ("3.14", 1, GRADEDRIGHT), ("3.14 m", 1, GRADEDRIGHT),
                    ("314cm", 1, GRADEDRIGHT), ("314000000x10^-8m", 1, GRADEDRIGHT)]),
    (UNITGRADED, [("3.14 frogs", 0.8, GRADEDPARTIAL), ("3.14", 0.8, GRADEDPARTIAL), ("3.14 m", 1, GRADEDRIGHT),
                  ("314cm", 1, GRADEDRIGHT), ("314000000x10^-8m", 1, GRADEDRIGHT), ("3.14 cm", 0.8, GRADEDPARTIAL),
                  ("314 m", 0, GRADEDWRONG)]),
])
def test_numerical_grading_with_units(gradingtype, cases):
    q = _pi(unitgradingtype=gradingtype, ap=AnswerProcessor({"m": 1, "cm": 100}, False, ".", ","))
    for text, fraction, state in cases:
        assert _grade(q, {"answer": text}) == (fraction, state), text


def test_numerical_grading_unit():
    q = _unit()
    cases = [("2", "m", 0, GRADEDWRONG), ("2", "cm", 0, GRADEDWRONG), ("2", "", 0, GRADEDWRONG),
             ("1.25", "m", 1, GRADEDRIGHT), ("125", "cm", 1, GRADEDRIGHT), ("1.25", "", 0.5, GRADEDPARTIAL),
             ("1.23", "m", 0.5, GRADEDPARTIAL), ("123", "cm", 0.5, GRADEDPARTIAL), ("1.23", "", 0.25, GRADEDPARTIAL)]
    for answer, unit, fraction, state in cases:
        assert _grade(q, {"answer": answer, "unit": unit}) == (fraction, state), (answer, unit)


def test_numerical_grading_currency():
    q = _currency()
    cases = [("$1332", 1, GRADEDRIGHT), ("$ 1332", 1, GRADEDRIGHT), ("frog 1332", 0.8, GRADEDPARTIAL),
             ("1332", 0.8, GRADEDPARTIAL), (" 1332", 0.8, GRADEDPARTIAL), ("1332 $", 0, GRADEDWRONG),
             ("1332 frogs", 0, GRADEDWRONG), ("$1", 0, GRADEDWRONG)]
    for answer, fraction, state in cases:
        assert _grade(q, {"answer": answer}) == (fraction, state), answer


def test_numerical_correct_response_and_summary():
    assert _pi().get_correct_response() == {"answer": "3.14"}
    assert _unit().get_correct_response() == {"answer": "1.25", "unit": "m"}
    assert _currency().get_correct_response() == {"answer": "$ 1332"}
    assert _pi().summarise_response({"answer": "3.1"}) == "3.1"
    assert _pi().summarise_response({"answer": "0"}) == "0"
    for text in ("3.1", "3.1m", "3.1 cm"):
        assert _unit().summarise_response({"answer": text}) == text
    for text in ("100", "$100", "$ 100", "100 frogs"):
        assert _currency().summarise_response({"answer": text}) == text


# ------------------------------------------------------------------ shortanswer
WILDCARD_CASES = [
    ("Frog", "Frog", False, True), ("Frog", "frog", False, False), ("   Frog   ", "Frog", False, True),
    ("Frogs", "Frog", False, False),
    ("Frog", "frog", True, True), ("   FROG   ", "Frog", True, True), ("Frogs", "Frog", True, False),
    ("Frog", "F*og", False, True), ("Fog", "F*og", False, True), ("   Fat dog   ", "F*og", False, True),
    ("Frogs", "F*og", False, False), ("Fg", "F*og", False, False), ("frog", "F*og", False, False),
    ("   fat dog   ", "F*og", False, False),
    ("Frog", "F*og", True, True), ("Fog", "F*og", True, True), ("   Fat dog   ", "F*og", True, True),
    ("Frogs", "F*og", True, False), ("Fg", "F*og", True, False), ("frog", "F*og", True, True),
    ("   fat dog   ", "F*og", True, True),
    ("   *   ", "\\*", False, True), ("*", "\\*", False, True), ("Frog*toad", "Frog\\*toad", False, True),
    ("a", "[a-z]", False, False), ("[a-z]", "[a-z]", False, True), ("\\{}/", "\\{}/", True, True),
    ("ITÁLIE", "Itálie", True, True),
    ("départ", "DÉPART", True, True), ("départ", "DÉPART", False, False),
    ("d\u00e9part", "de\u0301part", False, True), ("d\u00e9part", "DE\u0301PART", True, True),
    # test_compare_0_with_wildcard
    ("0", "0", False, True), ("0", "0*", False, True), ("0", "*0", False, True), ("0", "*0*", False, True),
    # test_compare_string_with_wildcard_many_stars
    ("<em></em>", "*" * 35 + "<em>" + "*" * 35 + "</em>", False, True),
]


@pytest.mark.parametrize("string,pattern,ignorecase,expected", WILDCARD_CASES)
def test_compare_string_with_wildcard(string, pattern, ignorecase, expected):
    assert shortanswer.compare_string_with_wildcard(string, pattern, ignorecase) is expected


def _frogtoad():
    return shortanswer.ShortanswerQuestion([shortanswer.ShortAnswer("frog", 1.0), shortanswer.ShortAnswer("toad", 0.8),
                                            shortanswer.ShortAnswer("*", 0.0)])


def test_shortanswer_grading_and_responses():
    q = _frogtoad()
    assert q.grade_response({"answer": "x"}) == (0, GRADEDWRONG)
    assert q.grade_response({"answer": "frog"}) == (1, GRADEDRIGHT)
    assert q.grade_response({"answer": "toad"}) == (0.8, GRADEDPARTIAL)
    assert q.get_correct_response() == {"answer": "frog"}
    esc = shortanswer.ShortanswerQuestion([shortanswer.ShortAnswer("x\\*y", 1.0)])
    assert esc.get_correct_response() == {"answer": "x*y"}
    assert q.summarise_response({"answer": "dog"}) == "dog"
    for resp, complete in (({}, False), ({"answer": ""}, False), ({"answer": "0"}, True),
                           ({"answer": "0.0"}, True), ({"answer": "x"}, True)):
        assert q.is_complete_response(resp) is complete
        assert q.is_gradable_response(resp) is complete


# ------------------------------------------------------------------ grade import
OKTEXT = ('"First name",Surname,"ID number",Institution,Department,"Email address","Assignment: Assignment for grape group", '
          '"Feedback: Assignment for grape group","Assignment: Second new grade item","Course total"\n'
          'Anne,Able,,"Moodle HQ","Rock on!",student7@mail.com,56.00,"We welcome feedback",44.0,56.00\n'
          'Bobby,Bunce,,"Moodle HQ","Rock on!",student5@mail.com,75.00,,45.0,75.00')
BADTEXT = ('"First name",Surname,"ID number",Institution,Department,"Email address","Assignment: Assignment for grape group","Course total"\n'
           'Anne,Able,,"Moodle HQ","Rock on!",student7@mail.com,56.00,56.00,78.00\n'
           'Bobby,Bunce,,"Moodle HQ","Rock on!",student5@mail.com,75.00,75.00')


def test_load_csv_content():
    rows = grade_import.load_csv_content(OKTEXT)
    assert [h.strip() for h in rows[0]] == [
        "First name", "Surname", "ID number", "Institution", "Department", "Email address",
        "Assignment: Assignment for grape group", "Feedback: Assignment for grape group",
        "Assignment: Second new grade item", "Course total"]
    assert rows[1] == ["Anne", "Able", "", "Moodle HQ", "Rock on!", "student7@mail.com", "56.00", "We welcome feedback", "44.0", "56.00"]
    assert rows[2] == ["Bobby", "Bunce", "", "Moodle HQ", "Rock on!", "student5@mail.com", "75.00", "", "45.0", "75.00"]
    with pytest.raises(grade_import.GradeImportError) as e:
        grade_import.load_csv_content(BADTEXT)
    assert e.value.key == "csvweirdcolumns"


def test_check_user_exists_and_bad_grade():
    users = [{"id": 7, "firstname": "Anne", "lastname": "Able", "email": "student7@mail.com"}]
    items = {1: {"grademin": 0, "grademax": 100}}
    # Anne exists, Bobby does not: the whole import is refused on Bobby's row
    with pytest.raises(grade_import.GradeImportError) as e:
        grade_import.check_import(OKTEXT, users, items, map_from="Email address", map_to="useremail", mapping={6: 1})
    assert e.value.key == "usermappingerror" and e.value.a == {"field": "email address", "value": "student5@mail.com"}
    # mapping the first name to the user id: 'Anne' is not an id
    with pytest.raises(grade_import.GradeImportError) as e:
        grade_import.check_import(OKTEXT, users, items, map_from=0, map_to="userid")
    assert e.value.key == "usermappingerror" and e.value.a["value"] == "Anne"
    # a grade 'A' is not a number: badgrade
    text = '"Email address",Assignment\nstudent7@mail.com,A'
    with pytest.raises(grade_import.GradeImportError) as e:
        grade_import.check_import(text, users, items, map_from=0, map_to="useremail", mapping={1: 1})
    assert e.value.key == "badgrade"
    ok = grade_import.check_import('"Email address",Assignment\nstudent7@mail.com,56.00', users, items,
                                   map_from=0, map_to="useremail", mapping={1: 1})
    assert ok.grade_of(7, 1) == 56.0


# ------------------------------------------------------------------ responses report (behat basic.feature)
def test_responses_report_columns_and_cells():
    opts = responses_report.ReportOptions(slots=[responses_report.Slot(1, "1")], quiz_grade=100, quiz_sumgrades=3.0)
    head = responses_report.headers(opts, "en")
    assert head[:2] == ["Last name", "First name"] and "Status" in head
    assert "Grade/100.00" in head and head[-1] == "Response 1"
    one = responses_report.Attempt("One", "Student", {"email": "s1@x"}, "finished",
                                   dt.datetime(2026, 3, 5, 14, 5), dt.datetime(2026, 3, 5, 14, 20), 1.0,
                                   {1: responses_report.SlotData(responsesummary="3.14")})
    two = responses_report.Attempt("Two", "Student", {"email": "s2@x"}, None)
    r1, r2 = responses_report.row(one, opts, "en"), responses_report.row(two, opts, "en")
    assert r1[head.index("Status")] == "Finished"
    assert r1[head.index("Grade/100.00")] == "33.33"
    assert r1[head.index("Response 1")] == "3.14"
    assert r2[head.index("Status")] == "-" and r2[head.index("Response 1")] == "-"


# ------------------------------------------------------------------ XML import (Moodle's fixture)
MULTIANSWER_XML = b"""<?xml version="1.0" encoding="UTF-8"?>
<quiz>
  <question type="category"><category><text>$module$/Default for Test images in backup</text></category></question>
  <question type="cloze">
    <name><text>cloze with images</text></name>
    <questiontext format="html"><text><![CDATA[<p>Match the following cities with the correct state,</p>
<p>California <img src="@@PLUGINFILE@@/california-state-flag.png" alt="California flag" width="50" height="50" /> or Arizona <img src="@@PLUGINFILE@@/arizona_2.png" alt="Arizona flag" width="50" height="50" /><br />* San Francisco: {1:MULTICHOICE:=California#OK~Arizona#Wrong}<br />* Tucson: {1:MULTICHOICE:California#Wrong~%100%Arizona#OK}<br />* Los Angeles: {1:MULTICHOICE:=California#OK~Arizona#Wrong}<br />* Phoenix: {1:MULTICHOICE:%0%California#Wrong~=Arizona#OK}<br />The capital of France is {1:SHORTANSWER:%100%Paris#Congratulations!<br />~%50%Marseille#No, that is the second largest city in France (after<br />Paris).~*#Wrong answer. The capital of France is Paris, of course.}.</p>]]></text>
<file name="arizona_2.png" encoding="base64">iVBORw0KGgo=</file><file name="california-state-flag.png" encoding="base64">iVBORw0KGgo=</file></questiontext>
    <generalfeedback format="html"><text><![CDATA[<p>This is a Moodle question <img src="@@PLUGINFILE@@/moodle.png" alt="Moodle logo" width="16" height="16" /></p>]]></text>
<file name="moodle.png" encoding="base64">iVBORw0KGgo=</file></generalfeedback>
    <penalty>0.3333333</penalty>
    <hidden>0</hidden>
  </question>
</quiz>"""


def test_moodle_fixture_multianswer_imports():
    report = xml_format.check_xml(MULTIANSWER_XML)
    assert report.ok, [q.errors for q in report.questions]
    q = report.questions[1].cloze
    assert [f.qtype for f in q.subquestions] == ["multichoice"] * 4 + ["shortanswer"]
    sa = q.fields[5]
    assert [(a.text, a.fraction) for a in sa.answers] == [("Paris", 1.0), ("Marseille", 0.5), ("*", 0.0)]
    assert sa.answers[0].feedback == "Congratulations!<br />"
    assert not report.questions[1].warnings


# ------------------------------------------------------------------ from the source (no Moodle test covers these)
def test_escapes_only_brace_and_hash_are_undone():
    q = cloze.qtype_multianswer_extract_question(r"{1:SA:=a\/b\~c\}d\#e &lt;f&gt; &apos;#fb \} \# \~ x}")
    a = q.fields[1].answers[0]
    assert a.text == r"a\/b\~c}d#e <f> &apos;"  # \/ and \~ keep their backslash; &apos; is not HTML 4.01
    assert a.feedback == r"fb } # \~ x"


def test_hash_after_ampersand_does_not_end_an_answer():
    q = cloze.qtype_multianswer_extract_question("{1:SA:=caf&#233;#ok}")
    assert (q.fields[1].answers[0].text, q.fields[1].answers[0].feedback) == ("café", "ok")


@pytest.mark.parametrize("text,errors", [
    ("no fields here", {"questiontext"}),
    ("{1:SA:%50%a~%50%b}", {"sub_1_fraction[0]"}),
    ("{1:MC:=only}", {"sub_1_answer[0]"}),
    ("{1:NM:=15/2}", {"sub_1_answer[0]"}),
    ("{1:NM:=*}", set()),
    ("{1:NM:=2.5:0.1~%0%abc}", {"sub_1_answer[1]"}),
])
def test_validation_refusals(text, errors):
    assert set(cloze.qtype_multianswer_validate_question(cloze.qtype_multianswer_extract_question(text))) == errors


def test_decimal_separator_by_site_language():
    q = cloze.qtype_multianswer_extract_question("{1:NUMERICAL:=2.5:0.01}")
    en = cloze.ClozeAttempt.from_question(q, "en")
    pt = cloze.ClozeAttempt.from_question(q, "pt_br")
    assert en.grade_response({"sub1_answer": "2.5"})[0] == 1 and en.grade_response({"sub1_answer": "2,5"})[0] == 0
    assert pt.grade_response({"sub1_answer": "2,5"})[0] == 1 and pt.grade_response({"sub1_answer": "2.5"})[0] == 1
    assert en.grade_response({"sub1_answer": "5/2"})[0] == 0  # read as 5 with unit "/2"


def test_csv_layout_bom_quotes_and_formula_escape():
    opts = responses_report.ReportOptions(slots=[responses_report.Slot(1, 1)], quiz_grade=10, quiz_sumgrades=10)
    a = responses_report.Attempt("Silva", "Ana", {"email": "a@x"}, "finished", dt.datetime(2026, 3, 5, 9, 0),
                                 dt.datetime(2026, 3, 5, 9, 30), 7.5,
                                 {1: responses_report.SlotData(responsesummary="parte 1: -3; parte 2: ")})
    data = responses_report.write_csv([a], opts, "pt_br")
    assert data.startswith(b"\xef\xbb\xbf")
    lines = data.decode("utf-8")[1:].split("\n")
    assert lines[0].startswith('Sobrenome,Nome,"Endere')
    assert lines[1] == ('Silva,Ana,a@x,Finalizada,"5 março 2026  09:00 AM","5 março 2026  09:30 AM",'
                        '"30 minutos","7,50","parte 1: -3; parte 2:"')  # trimmed; comma/space -> quoted
    b = responses_report.Attempt("X", "Y", {"email": "y@x"}, "finished", dt.datetime(2026, 3, 5, 9, 0),
                                 dt.datetime(2026, 3, 5, 9, 1), 1, {1: responses_report.SlotData(responsesummary="-3")})
    assert "'-3" in responses_report.write_csv([b], opts, "en").decode("utf-8")
