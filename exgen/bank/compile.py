"""Compile an exercise of a bank: its expressions, parameters, constraints, setup and templates.

Every expression in a bank is parsed with ``grader.parse`` (never eval/sympify).
"""

from __future__ import annotations

import re
from dataclasses import replace

from exgen.bank.marks import BankError, Doc, did_you_mean, format_path
from exgen.bank.model import Constraint, Exercise, ParamSpec
from exgen.bank.schema import RESERVED_NAMES, check_schema, describe_value
from exgen.bank.templates import check_template
from exgen.model.exact import exact_number

PARAM_KINDS = ("int", "rational", "choice", "value")
GENERIC_FILTERS = ("max_denominator", "max_abs", "positive", "integer")


def _parser():
    from grader import parse

    return parse


def parse_error_text(exc) -> str:
    msg = getattr(exc, "message", None) or str(exc)
    return str(msg).splitlines()[0] if msg else "cannot parse"


def _error_offset(exc) -> int | None:
    pos = getattr(exc, "position", None)
    if isinstance(pos, bool):
        return None
    if isinstance(pos, int):
        return pos
    if isinstance(pos, (tuple, list)) and pos and isinstance(pos[0], int):
        return pos[0]
    return None


def compile_expr(doc: Doc, path: tuple, raw, names, what: str = "expression"):
    """Parse a bank value (number or grader-syntax text) into an exact SymPy expression."""
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        return exact_number(raw)
    if not isinstance(raw, str):
        raise doc.error(path, f"expected a number or an expression in grader syntax, got {describe_value(raw)}")
    parse = _parser()
    names = sorted(set(names))
    try:
        return parse.parse_expr(raw, names=names, imaginary=False)
    except parse.ParseError as exc:
        raise doc.error(path, _parse_problem(exc, names, what), offset=_error_offset(exc)) from None


RELATION_OPS = ("<", "<=", ">", ">=", "=", "!=")


def compile_relation(doc: Doc, path: tuple, raw: str, names):
    """A constraint: one comparison (grader.parse.parse_relation) -> a Relation(lhs, op, rhs)."""
    parse = _parser()
    names = sorted(set(names))
    try:
        rel = parse.parse_relation(raw, names=names, imaginary=False)
    except parse.ParseError as exc:
        raise doc.error(path, _parse_problem(exc, names, "constraint"), offset=_error_offset(exc)) from None
    if getattr(rel, "op", None) not in RELATION_OPS:  # pragma: no cover - the parser's contract
        raise doc.error(path, "expected a relation such as 'a != b' or 'a*b < 12'")
    return rel


def decide_relation(rel, subs: dict):
    """True/False for a Relation once the parameters are substituted; None if undecidable."""
    d = (rel.lhs - rel.rhs).xreplace(subs) if subs else rel.lhs - rel.rhs
    if d.free_symbols:
        return None
    op = rel.op
    if op in ("=", "!="):
        zero = d.is_zero
        if zero is None:
            return None
        return zero if op == "=" else not zero
    sign = {"<": d.is_negative, "<=": d.is_nonpositive, ">": d.is_positive, ">=": d.is_nonnegative}[op]
    return sign


_CHAR_SUFFIX = re.compile(r"\s*\(character \d+\)\s*$")


def _parse_problem(exc, names, what) -> str:
    note = getattr(exc, "note", "")
    msg = _CHAR_SUFFIX.sub("", parse_error_text(exc))  # the column is in the location already
    if note == "unknown-name":
        if " (allowed" in msg:
            head, tail = msg.split(" (allowed", 1)
            return f"{head} in the {what} (allowed{tail}"
        allowed = ", ".join(names) if names else "none"
        return f"{msg} in the {what} (allowed: {allowed})"
    return f"cannot parse {what}: {msg}"


# ----------------------------------------------------------------------------- exercises


def _kind_module(doc: Doc, path: tuple, name: str):
    from exgen.kinds import registry

    try:
        return registry.get_kind(name)
    except KeyError:
        known = sorted(registry.kinds())
        raise doc.error(
            path, f"unknown kind '{name}' (expected one of: {', '.join(known)}){did_you_mean(name, known)}"
        ) from None


def _setup_expressions(kind, setup: dict):
    """(key, variables) of the setup values that are expressions, from the kind's schema.

    A top-level string is an expression unless its schema has ``enum``/``const`` or
    ``"x-expr": false``; its free variables are ``x-variables`` (default: the kind's
    ``SETUP_VARIABLES``, else ``("s",)``), besides the parameters.
    """
    schema = getattr(kind, "SETUP_SCHEMA", None) or {}
    props = schema.get("properties", {}) if isinstance(schema, dict) else {}
    default_vars = tuple(getattr(kind, "SETUP_VARIABLES", ("s",)))
    for key, value in setup.items():
        if not isinstance(value, str):
            continue
        prop = props.get(key, {}) if isinstance(props.get(key), dict) else {}
        if prop.get("x-expr") is False or "enum" in prop or "const" in prop:
            continue
        yield key, tuple(prop.get("x-variables", default_vars))


def _count_candidates(ps: ParamSpec) -> int | None:
    """Number of values a parameter can take, when its range does not depend on others."""
    import sympy

    if ps.kind == "value":
        return 1
    if any(e.free_symbols for e in ps.exclude):
        return None
    if ps.kind == "choice":
        if any(c.free_symbols for c in ps.choices):
            return None
        values = [c for c in ps.choices if not any(sympy.simplify(c - x) == 0 for x in ps.exclude)]
        return len({sympy.srepr(v) for v in values})
    if ps.lo.free_symbols or ps.hi.free_symbols or ps.step.free_symbols:
        return None
    n = int(sympy.floor((ps.hi - ps.lo) / ps.step)) + 1
    if n <= 0:
        return 0
    excluded = set()
    for x in ps.exclude:
        k = (x - ps.lo) / ps.step
        if k.is_integer and 0 <= k < n:
            excluded.add(int(k))
    return n - len(excluded)


def _compile_params(doc: Doc, base: tuple, raw_params: dict) -> tuple[ParamSpec, ...]:
    out: list[ParamSpec] = []
    names: list[str] = []
    try:
        _compile_params_into(doc, base, raw_params, out, names)
    except BankError as exc:
        # "unknown name 'c'" for a parameter declared further down: say why
        m = re.search(r"unknown name '([^']+)'", exc.message)
        if m and m.group(1) in raw_params and m.group(1) not in names:
            later, current = m.group(1), next(n for n in raw_params if n not in names)
            head = exc.message.split(": ", 1)[0]
            raise BankError(
                f"{head}: '{later}' is declared below '{current}'; a parameter may use only the parameters above it",
                exc.where,
            ) from None
        raise
    return tuple(out)


def _compile_params_into(doc: Doc, base: tuple, raw_params: dict, out: list, names: list) -> None:
    import sympy

    for name, raw in raw_params.items():
        path = base + (name,)
        if name in RESERVED_NAMES:
            raise doc.error(path, f"'{name}' is a reserved name (a variable, constant or function of the grader's syntax)", key=True)
        where = doc.where(path, key=True)
        if not isinstance(raw, dict):
            value = compile_expr(doc, path, raw, names, "expression")
            ps = ParamSpec(name, "value", value=value, where=where, count=1)
            out.append(ps)
            names.append(name)
            continue
        kinds_given = [k for k in PARAM_KINDS if k in raw]
        if len(kinds_given) != 1:
            got = f"got {', '.join(kinds_given)}" if kinds_given else "got none"
            raise doc.error(path, f"expected exactly one of int, rational, choice, value ({got})")
        kind = kinds_given[0]
        if "step" in raw and kind not in ("int", "rational"):
            raise doc.error(path + ("step",), f"'step' goes with int or rational ranges, not with {kind}", key=True)
        if "exclude" in raw and kind == "value":
            raise doc.error(path + ("exclude",), "'exclude' goes with int, rational or choice, not with value", key=True)
        exclude = tuple(
            compile_expr(doc, path + ("exclude", i), x, names, "value") for i, x in enumerate(raw.get("exclude", []))
        )
        if kind == "value":
            value = compile_expr(doc, path + ("value",), raw["value"], names, "expression")
            ps = ParamSpec(name, "value", value=value, where=where)
        elif kind == "choice":
            choices = tuple(
                compile_expr(doc, path + ("choice", i), x, names, "value") for i, x in enumerate(raw["choice"])
            )
            for i, c in enumerate(choices):
                if not c.free_symbols and c.is_real is False:
                    raise doc.error(path + ("choice", i), "expected a real value")
            ps = ParamSpec(name, "choice", choices=choices, exclude=exclude, where=where)
        else:
            lo = compile_expr(doc, path + (kind, 0), raw[kind][0], names, "bound")
            hi = compile_expr(doc, path + (kind, 1), raw[kind][1], names, "bound")
            if kind == "int":
                step = compile_expr(doc, path + ("step",), raw["step"], names, "step") if "step" in raw else sympy.Integer(1)
                for p, e, label in ((path + (kind, 0), lo, "low bound"), (path + (kind, 1), hi, "high bound"), (path + ("step",), step, "step")):
                    if not e.free_symbols and not e.is_integer:
                        raise doc.error(p, f"expected an integer {label}, got {e}")
            else:
                if "step" not in raw:
                    raise doc.error(path, "a rational range needs a step, e.g. step: 1/2")
                step = compile_expr(doc, path + ("step",), raw["step"], names, "step")
                for p, e, label in ((path + (kind, 0), lo, "low bound"), (path + (kind, 1), hi, "high bound"), (path + ("step",), step, "step")):
                    if not e.free_symbols and not e.is_Rational:
                        raise doc.error(p, f"expected a rational {label} (like 3/2 or 0.25), got {e}")
            if not step.free_symbols and not step.is_positive:
                raise doc.error(path + ("step",), f"expected a positive step, got {step}")
            if not lo.free_symbols and not hi.free_symbols and bool(lo > hi):
                raise doc.error(path + (kind,), f"expected low <= high, got [{lo}, {hi}]")
            ps = ParamSpec(name, kind, lo=lo, hi=hi, step=step, exclude=exclude, where=where)
        ps = replace(ps, count=_count_candidates(ps))
        if ps.count == 0:
            raise doc.error(path, "no value left to draw (every value is excluded)")
        out.append(ps)
        names.append(name)


def compile_exercise(doc: Doc, bank_id: str, langs, index: int, raw: dict, shown: str) -> Exercise:
    from exgen.kinds import ExerciseSpec

    base = ("exercises", index)
    kind = _kind_module(doc, base + ("kind",), raw["kind"])
    params = _compile_params(doc, base + ("params",), raw.get("params", {}) or {})
    names = [p.name for p in params]

    constraints = []
    for i, text in enumerate(raw.get("constraints", []) or []):
        path = base + ("constraints", i)
        rel = compile_relation(doc, path, text, names)
        constraints.append(Constraint(text=text, relation=rel, where=doc.where(path)))

    setup = raw.get("setup", {}) or {}
    setup_schema = getattr(kind, "SETUP_SCHEMA", None)
    if setup_schema:
        check_schema(doc, setup, setup_schema, base + ("setup",))
    for key, variables in _setup_expressions(kind, setup):
        clash = sorted(set(variables) & set(names))
        if clash:
            raise doc.error(base + ("params", clash[0]), f"'{clash[0]}' is a variable of kind {raw['kind']}'s setup; use another parameter name", key=True)
        compile_expr(doc, base + ("setup", key), setup[key], names + list(variables), "expression")

    questions_raw = raw["questions"]
    kind_questions = getattr(kind, "QUESTIONS", None)
    questions: dict[str, dict] = {}
    for qid, q in questions_raw.items():
        qpath = base + ("questions", qid)
        if kind_questions is not None and qid not in kind_questions:
            known = sorted(kind_questions)
            raise doc.error(
                qpath,
                f"kind {raw['kind']} has no question '{qid}' (expected one of: {', '.join(known)}){did_you_mean(qid, known)}",
                key=True,
            )
        if isinstance(q, dict):
            entry = {"points": float(q.get("points", 1))}
            if "prompt" in q:
                entry["prompt"] = {lang: q["prompt"][lang] for lang in langs}
            if q.get("same_for_all"):
                entry["same_for_all"] = True  # the answer is the same for everyone by design
        else:
            entry = {"points": float(q)}
        questions[qid] = entry

    filters = raw.get("filters", {}) or {}
    generic = {k: filters[k] for k in GENERIC_FILTERS if k in filters}
    specific = {k: v for k, v in filters.items() if k not in GENERIC_FILTERS}
    for key in ("positive", "integer"):
        for i, qid in enumerate(generic.get(key, [])):
            if qid not in questions:
                raise doc.error(
                    base + ("filters", key, i),
                    f"'{qid}' is not a question of this exercise (expected one of: {', '.join(questions)})",
                )
    if "max_abs" in generic:
        bound = compile_expr(doc, base + ("filters", "max_abs"), generic["max_abs"], [], "number")
        if not bound.is_positive:
            raise doc.error(base + ("filters", "max_abs"), f"expected a positive number, got {bound}")
        generic["max_abs"] = bound
    filter_schema = getattr(kind, "FILTERS_SCHEMA", None)
    if filter_schema:
        check_schema(doc, specific, filter_schema, base + ("filters",))

    context = getattr(kind, "CONTEXT", None)
    context = dict(context) if context is not None else None
    for lang in langs:
        check_template(doc, base + ("statement", lang), raw["statement"][lang], context, names)
    for qid, q in questions.items():
        for lang, text in (q.get("prompt") or {}).items():
            check_template(doc, base + ("questions", qid, "prompt", lang), text, context, names)

    locations = {}
    prefix_len = len(base)
    for path in doc.nodes:
        if path[:prefix_len] == base:
            locations[format_path(path[prefix_len:])] = doc.where(path)
    spec = ExerciseSpec(
        bank=bank_id,
        id=raw["id"],
        kind=raw["kind"],
        title={lang: raw["title"][lang] for lang in langs},
        params={name: raw.get("params", {})[name] for name in names},
        constraints=tuple(c.text for c in constraints),
        setup=setup,
        filters=specific,
        questions=questions,
        statement={lang: raw["statement"][lang] for lang in langs},
        languages=tuple(langs),
        source=shown,
        locations=locations,
    )
    max_variants = 1
    for p in params:
        if p.count is None:
            max_variants = None
            break
        max_variants *= p.count
    return Exercise(
        spec=spec,
        params=params,
        constraints=tuple(constraints),
        generic_filters=generic,
        where=doc.where(base),
        path=format_path(base),
        max_variants=max_variants,
    )
