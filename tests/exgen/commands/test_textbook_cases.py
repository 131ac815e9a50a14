"""`exgen solve --json` against textbook results: the cases of tests/data/textbook/cases.yaml
(Ogata, Nise, Dorf & Bishop, Franklin/Powell and the EM707 notes), each solved through the
command line and compared, field by field of the DESIGN.md contract, with values derived
independently of exgen (exact where the contract is exact).

The data file is checked too, by numpy alone: its Routh root counts against numpy.roots and its
stable ranges against the roots at sample gains, so that a typo in an expectation cannot pass
for a solver error."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import sympy
import yaml
from sympy.parsing.sympy_parser import (
    convert_xor,
    implicit_multiplication_application,
    standard_transformations,
)
from sympy.parsing.sympy_parser import parse_expr as sympy_parse

from exgen.cli import main
from grader.parse import parse_expr, parse_set

CASES_FILE = Path(__file__).parents[2] / "data" / "textbook" / "cases.yaml"
CASES = yaml.safe_load(CASES_FILE.read_text(encoding="utf-8"))["cases"]

# The expectations are trusted data written for this test, read with SymPy's own parser (the
# solver's output is read with the grader's, the syntax the contract promises).
NAMES = {name: sympy.Symbol(name) for name in
         ("s", "K", "epsilon", "K0", "T", "K_P", "K_I", "K_D", "r", "d_u", "d_y", "d_n")}
TRANSFORMATIONS = standard_transformations + (implicit_multiplication_application, convert_xor)
FLAGS = {
    "routh": ("param",),
    "ess": ("G", "H", "F", "input"),
    "pd": ("plant", "zeta", "wn", "KP", "KD"),
    "disturbance": ("plant", "controller", "r", "du", "dy", "dn"),
}
INFINITIES = (sympy.oo, -sympy.oo, sympy.zoo)


def expected(text: str) -> sympy.Expr:
    return sympy_parse(text, local_dict=dict(NAMES), transformations=TRANSFORMATIONS)


def argv_of(case: dict) -> list[str]:
    args = case["args"]
    argv = [case["family"]]
    if case["family"] == "routh":
        argv.append(args["poly"])
    for flag in FLAGS[case["family"]]:
        if flag in args:
            argv += [f"--{flag}", str(args[flag])]
    return [*argv, "--json"]


def solve(capsys, case: dict) -> dict:
    assert main(["solve", *argv_of(case)]) == 0
    return json.loads(capsys.readouterr().out)


def same_value(got: sympy.Expr, want: sympy.Expr) -> bool:
    """Exact equality: infinities by identity, otherwise a difference that simplifies to 0 (a
    constant difference that SymPy cannot simplify is evaluated to 50 digits)."""
    if got in INFINITIES or want in INFINITIES:
        return got == want
    diff = sympy.simplify(sympy.cancel(sympy.together(got - want)))
    if diff == 0:
        return True
    return not diff.free_symbols and abs(sympy.N(diff, 50)) < 1e-40


def assert_exact(key: str, got, want) -> None:
    if want is None or isinstance(want, bool | int):
        assert got == want, f"{key}: got {got!r}, expected {want!r}"
        return
    assert isinstance(got, str), f"{key}: got {got!r}, expected {want!r}"
    assert same_value(parse_expr(got), expected(want)), f"{key}: got {got!r}, expected {want!r}"


def as_sympy_set(real_set) -> sympy.Set:
    return sympy.Union(*(sympy.Interval(span.lo, span.hi, not span.lo_closed, not span.hi_closed)
                         for span in real_set))


INTERVAL = re.compile(r"\s*([\[(])\s*([^,]+?)\s*,\s*([^,]+?)\s*([\])])\s*$")


def expected_spans(text: str) -> list[tuple[sympy.Expr, sympy.Expr, bool, bool]]:
    """Interval notation with ` U ` between parts, or EmptySet (the contract's form), as
    (lo, hi, lo_closed, hi_closed) spans."""
    if text == "EmptySet":
        return []
    spans = []
    for part in text.split(" U "):
        left, lo, hi, right = INTERVAL.match(part).groups()
        spans.append((expected(lo), expected(hi), left == "[", right == "]"))
    return spans


def expected_set(text: str) -> sympy.Set:
    return sympy.Union(*(sympy.Interval(lo, hi, not lo_closed, not hi_closed)
                         for lo, hi, lo_closed, hi_closed in expected_spans(text)))


def same_roots(got: list[dict], want: list[str]) -> bool:
    """Multisets of roots: each expected root matched once by an equal returned root."""
    pool = [value for entry in got for value in [parse_expr(entry["root"])] * entry["multiplicity"]]
    for root in (expected(w) for w in want):
        match = next((i for i, value in enumerate(pool) if same_value(value, root)), None)
        if match is None:
            return False
        pool.pop(match)
    return not pool


def check_routh(out: dict, want: dict) -> None:
    for key in ("rhp", "jw", "lhp", "stable", "marginal"):
        if key in want:
            assert_exact(key, out[key], want[key])
    if "first_column" in want:
        assert len(out["first_column"]) == len(want["first_column"]), out["first_column"]
        for i, (got, wanted) in enumerate(zip(out["first_column"], want["first_column"])):
            assert_exact(f"first_column[{i}]", got, wanted)
    if "special_cases" in want:
        got_cases, want_cases = out["special_cases"], want["special_cases"]
        assert [(c["kind"], c["power"]) for c in got_cases] == [(c["kind"], c["power"]) for c in want_cases]
        for got, wanted in zip(got_cases, want_cases):
            if "aux" in wanted:
                assert_exact("aux", got["aux"], wanted["aux"])
            if "aux_roots" in wanted:
                assert same_roots(got["roots"], wanted["aux_roots"]), (got["roots"], wanted["aux_roots"])
    if "stable_range" in want:
        got_set = as_sympy_set(parse_set(out["stable_range"], variable="K"))
        assert got_set == expected_set(want["stable_range"]), out["stable_range"]
    if "critical" in want:
        got_critical = {parse_expr(c["K"]): c for c in out["critical"]}
        want_critical = {expected(k): v for k, v in want["critical"].items()}
        assert set(got_critical) == set(want_critical), out["critical"]
        for gain, omegas in want_critical.items():
            if omegas is None:  # a degree drop: no crossing frequency to compare
                continue
            got_omegas = [parse_expr(w) for w in got_critical[gain]["omegas"]]
            want_omegas = [expected(w) for w in omegas]
            assert len(got_omegas) == len(want_omegas), got_critical[gain]
            assert all(any(same_value(g, w) for g in got_omegas) for w in want_omegas), got_critical[gain]
            assert any(same_value(parse_expr(got_critical[gain]["omega"]), w) for w in want_omegas)


def check_fields(out: dict, want: dict) -> None:
    for key, wanted in want.items():
        if key == "rejected":
            assert sorted(out[key]) == sorted(wanted), f"rejected: got {out[key]}, expected {wanted}"
        else:
            assert_exact(key, out[key], wanted)


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_textbook_case(capsys, case):
    out = solve(capsys, case)
    if case["family"] == "routh":
        check_routh(out, case["expect"])
    else:
        check_fields(out, case["expect"])
    for key, (value, tolerance) in case.get("approx", {}).items():
        assert float(parse_expr(out[key])) == pytest.approx(value, abs=tolerance), key


def test_every_case_cites_a_source_and_the_families_are_covered():
    assert len({c["id"] for c in CASES}) == len(CASES)
    assert all(c["source"].strip() for c in CASES)
    counts = {family: sum(c["family"] == family for c in CASES) for family in FLAGS}
    assert counts["routh"] >= 20 and min(counts.values()) >= 5, counts


# ---- the data file against numpy alone ---------------------------------------------------------

def coefficient_polys(poly: str) -> list[np.poly1d]:
    """The coefficients of p(s), highest power first, each a polynomial in K."""
    expr = sympy.expand(expected(poly))
    return [np.poly1d([float(c) for c in sympy.Poly(coeff, NAMES["K"]).all_coeffs()])
            for coeff in sympy.Poly(expr, NAMES["s"]).all_coeffs()]


def numeric_counts(coefficients: list[float], axis: float) -> tuple[int, int, int]:
    """Roots right of, on (|Re| <= axis) and left of the imaginary axis; leading zeros (a degree
    drop) are dropped first."""
    coefficients = np.trim_zeros(np.asarray(coefficients, dtype=float), "f")
    roots = np.roots(coefficients)
    rhp = int(sum(r.real > axis for r in roots))
    jw = int(sum(abs(r.real) <= axis for r in roots))
    return rhp, jw, len(roots) - rhp - jw


FIXED = [c for c in CASES if c["family"] == "routh" and "param" not in c["args"]]
RANGES = [c for c in CASES if c["family"] == "routh" and "param" in c["args"]]


@pytest.mark.parametrize("case", FIXED, ids=[c["id"] for c in FIXED])
def test_data_root_counts_agree_with_numpy(case):
    want = case["expect"]
    coefficients = [float(p(0)) for p in coefficient_polys(case["args"]["poly"])]
    # loose enough for the double pair of (s^2+1)^2, whose numeric roots split by about
    # sqrt(machine epsilon)
    assert numeric_counts(coefficients, axis=1e-6) == (want["rhp"], want["jw"], want["lhp"])


@pytest.mark.parametrize("case", RANGES, ids=[c["id"] for c in RANGES])
def test_data_stable_ranges_agree_with_numpy(case):
    spans = [(float(lo), float(hi), lo_closed, hi_closed)
             for lo, hi, lo_closed, hi_closed in expected_spans(case["expect"]["stable_range"])]

    def in_set(gain: float) -> bool:
        return any((lo < gain or (lo_closed and lo == gain)) and (gain < hi or (hi_closed and hi == gain))
                   for lo, hi, lo_closed, hi_closed in spans)

    critical = [float(expected(k)) for k in case["expect"]["critical"]]
    polys = coefficient_polys(case["args"]["poly"])
    for gain in np.concatenate([np.linspace(-10, 1500, 303), np.linspace(-3, 10, 131)]):
        if any(abs(gain - k) < 1e-3 for k in critical):
            continue  # at a critical gain the numeric verdict is a coin toss
        rhp, jw, lhp = numeric_counts([p(gain) for p in polys], axis=1e-9)
        assert (rhp == jw == 0 and lhp > 0) == in_set(gain), gain
