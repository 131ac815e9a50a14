"""Access codes: one way from the course seed and the id, the same on every run, compared in
constant time whatever the student typed."""

from exgen.model.access import access_code, access_secret, codes_match


def test_codes_depend_on_the_seed_and_the_id_and_on_nothing_else():
    secret = access_secret("course-2026")
    assert secret == access_secret("course-2026") and "course-2026" not in secret
    code = access_code(secret, "s001")
    assert len(code) == 11 and code[5] == "-" and set(code) <= set("ABCDEFGHIJKLMNOPQRSTUVWXYZ234567-")
    assert code == access_code(access_secret("course-2026"), "s001")
    assert code != access_code(secret, "s002")
    assert code != access_code(access_secret("course-2025"), "s001")


def test_what_a_student_types_is_matched_as_printed():
    secret = access_secret("seed")
    code = access_code(secret, "2023001234")
    assert codes_match(secret, "2023001234", code)
    assert codes_match(secret, "2023001234", " " + code.lower().replace("-", " ") + " ")
    assert not codes_match(secret, "2023001234", code[:-1])
    assert not codes_match(secret, "2023001235", code)
    for typed in ("", "é" * 10, "\x00" * 64, code + "A"):
        assert not codes_match(secret, "2023001234", typed)
