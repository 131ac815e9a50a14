"""An exercise's setup and filters: their JSON schemas, reading them, and the bank errors they
raise (one line, located).

A structural option of a setup (the controller, the input) is either written as it is
(``controller: PI``) or drawn: ``{by: c, cases: [P, PI, PD, PID]}`` takes case number ``c`` (an
integer parameter, counted from 0), so that the structure varies from student to student and
counts in the variant's key like any other parameter (``option_schema``, ``option``)."""

from __future__ import annotations

import sympy

from exgen.engine import controllers
from exgen.model.errors import UserError


def where(ctx, key: str) -> str | None:
    """The bank location of a key of the exercise (``setup.G``), else of the exercise."""
    return ctx.exercise.locations.get(key) or ctx.exercise.locations.get("") or None


def bank_error(ctx, key: str, message: str) -> UserError:
    return UserError(f"exercise '{ctx.exercise.id}' {key}: {message}", where(ctx, key))


def setup_number(ctx, key: str, variables=()) -> sympy.Expr | None:
    """ctx.expr(key) when the setup has the key, else None."""
    if key not in ctx.exercise.setup:
        return None
    return sympy.sympify(ctx.expr(key, variables=tuple(variables) or ("s",)))


def exact_filter_value(raw) -> sympy.Expr:
    """A filter's bound (a YAML number or an expression) as an exact value."""
    if isinstance(raw, bool):
        raise TypeError("boolean")
    if isinstance(raw, (int, float)):
        from exgen.model.exact import exact_number

        return exact_number(raw)
    from grader import parse

    return parse.parse_expr(str(raw), names=(), imaginary=False)


def check_asked(ctx, available, mode_label: str) -> None:
    """A question the kind cannot ask in this setup is the bank's error (one line)."""
    for qid in ctx.exercise.questions:
        if qid not in available:
            raise UserError(
                f"exercise '{ctx.exercise.id}': question '{qid}' cannot be asked when {mode_label} "
                f"(available: {', '.join(sorted(available))})",
                ctx.exercise.locations.get(f"questions.{qid}"),
            )


# ---------------------------------------------------------------------- schemas


RTOL = {"type": "number", "exclusiveMinimum": 0, "maximum": 0.2}  # a kind's answer tolerance
STABLE_NOMINAL = {"stable_nominal": {"type": "boolean"}}  # the filter "the closed loop is stable"


def setup_schema(required, properties: dict, **more) -> dict:
    """The JSON schema of a kind's setup: an object with these properties and no others."""
    return {"type": "object", "required": list(required), "properties": properties,
            "additionalProperties": False, **more}


def filters_schema(properties: dict) -> dict:
    """The JSON schema of a kind's own filters."""
    return {"type": "object", "properties": properties, "additionalProperties": False}


def option_schema(values, expected: str) -> dict:
    """The schema of a structural option: one of `values`, or ``{by: PARAM, cases: [...]}``."""
    return {"x-expr": False, "x-expected": f"{expected}, or {{by: PARAM, cases: [...]}} to draw it",
            "anyOf": [{"enum": list(values)},
                      {"type": "object", "required": ["by", "cases"], "additionalProperties": False,
                       "properties": {"by": {"type": "string"},
                                      "cases": {"type": "array", "minItems": 1, "items": {"enum": list(values)}}}}]}


def drawn(ctx, key: str) -> bool:
    """Whether the setup's option `key` is drawn (``{by, cases}``) rather than written."""
    return isinstance(ctx.exercise.setup.get(key), dict)


def option(ctx, key: str, default=None):
    """The value of the structural option `key` for this draw: as written, or the case its
    parameter picks (a parameter that is missing, not an integer or out of range is the bank's
    error)."""
    raw = ctx.exercise.setup.get(key, default)
    if not isinstance(raw, dict):
        return raw
    name, cases = raw["by"], raw["cases"]
    if name not in ctx.params:
        raise bank_error(ctx, f"setup.{key}.by", f"'{name}' is not a parameter of the exercise")
    index = sympy.sympify(ctx.params[name])
    if not (index.is_Integer and 0 <= int(index) < len(cases)):
        raise bank_error(ctx, f"setup.{key}.by", f"parameter '{name}' = {index} picks no case "
                                                 f"(expected an integer from 0 to {len(cases) - 1})")
    return cases[int(index)]


def controller_schema(plant: dict, gain: dict, **more: dict) -> dict:
    """The setup of a kind on a controller and a plant: ``controller`` (P, PI, PD or PID),
    ``plant``, the gains ``KP``, ``KI``, ``KD`` (schema `gain`), the properties `more`, ``rtol``."""
    return setup_schema(["controller", "plant"], {
        "controller": option_schema(controllers.CONTROLLERS, "P, PI, PD or PID"), "plant": plant,
        "KP": dict(gain), "KI": dict(gain), "KD": dict(gain), **more, "rtol": RTOL,
    })


def controller_setup(ctx, plant_variables) -> tuple[str, float, sympy.Expr]:
    """(controller, tolerance, plant) of a setup on ``controller_schema``; a gain the controller
    has not is the bank's error when the controller is written (a drawn one uses the gains of
    its case and leaves the others)."""
    setup = ctx.exercise.setup
    kind = option(ctx, "controller")
    rtol = float(setup.get("rtol", 1e-3))
    for key in ("KP", "KI", "KD"):
        if key in setup and key not in controllers.GAINS[kind] and not drawn(ctx, "controller"):
            raise bank_error(ctx, f"setup.{key}", f"a {kind} controller has no {key}")
    return kind, rtol, sympy.sympify(ctx.expr("plant", variables=tuple(plant_variables)))
