"""The JSON schemas of banks and set recipes, and their errors said as one line at the right place.

Why jsonschema and not pydantic: a kind declares its ``setup`` as a JSON schema
(``SETUP_SCHEMA``), so one validator handles the bank's own structure and every kind's part;
its errors carry the instance path, which maps directly onto the recorded YAML marks.
"""

from __future__ import annotations

from exgen.bank.marks import BankError, Doc, did_you_mean
from exgen.bank.trust import TRUSTED

LANGUAGES = ("pt", "en")  # every language a bank may provide
DEFAULT_LANGUAGES = ("pt", "en")

# Names a parameter may not take: the Laplace/time variables, constants and functions of
# the grader's syntax, and words the parser gives a meaning.
RESERVED_NAMES = frozenset(
    "s t pi E oo inf infinito sqrt exp log ln sin cos tan atan abs CRootOf and or ou".split()
)


_EXPR = {
    "type": ["string", "integer", "number"],
    "x-expected": "a number or an expression in grader syntax",
}
_ID = {
    "type": "string",
    "pattern": r"^[A-Za-z0-9][A-Za-z0-9_.-]*$",
    "x-expected": "an id (letters, digits, '_', '-', '.'; starting with a letter or digit)",
}
_NAME = {
    "type": "string",
    "pattern": r"^[A-Za-z][A-Za-z0-9_]*$",
    "x-expected": "a parameter name (a letter, then letters, digits or '_')",
}
_QID = {
    "type": "string",
    "pattern": r"^[A-Za-z][A-Za-z0-9_-]*$",
    "x-expected": "a question id (a letter, then letters, digits, '_' or '-')",
}
_RANGE = {
    "type": "array",
    "minItems": 2,
    "maxItems": 2,
    "items": _EXPR,
    "x-expected": "a range [low, high]",
}
_LANGS = {
    "type": "array",
    "minItems": 1,
    "uniqueItems": True,
    "items": {"enum": list(LANGUAGES)},
    "x-expected": "a list of languages, e.g. [pt, en]",
}


def _text(langs) -> dict:
    return {
        "type": "object",
        "required": list(langs),
        "properties": {lang: {"type": "string"} for lang in LANGUAGES},
        "additionalProperties": False,
        "x-expected-type": "a mapping language -> text, e.g. {pt: ..., en: ...}",
    }


def bank_schema(langs) -> dict:
    text = _text(langs)
    param = {
        "type": ["object", "string", "integer", "number"],
        "x-expected-type": "a mapping such as {int: [1, 9]} or a constant",
        "properties": {
            "int": _RANGE,
            "rational": _RANGE,
            "choice": {"type": "array", "minItems": 1, "items": _EXPR, "x-expected": "a non-empty list of values"},
            "value": _EXPR,
            "step": _EXPR,
            "exclude": {"type": "array", "items": _EXPR, "x-expected": "a list of values"},
        },
        "additionalProperties": False,
    }
    question = {
        "type": ["object", "number"],
        "x-expected-type": "points (a number) or a mapping {points: ..., prompt: ..., same_for_all: ...}",
        "properties": {"points": {"type": "number", "minimum": 0}, "prompt": text,
                       "same_for_all": {"type": "boolean", "x-expected": "true or false"}},
        "additionalProperties": False,
    }
    qids = {"type": "array", "items": _QID, "x-expected": "a list of question ids"}
    filters = {
        "type": "object",
        "properties": {
            "max_denominator": {"type": "integer", "minimum": 1},
            "max_abs": {"type": ["number", "string"], "x-expected": "a positive number"},
            "positive": qids,
            "integer": qids,
        },
    }
    exercise = {
        "type": "object",
        "required": ["id", "kind", "title", "questions", "statement"],
        "properties": {
            "id": _ID,
            "kind": {"type": "string", "x-expected": "a kind name, e.g. routh"},
            "title": text,
            "description": text,
            "params": {"type": "object", "propertyNames": _NAME, "additionalProperties": param},
            "constraints": {
                "type": "array",
                "items": {"type": "string", "x-expected": "a relation in grader syntax, e.g. 'a != b'"},
            },
            "setup": {"type": "object"},
            "filters": filters,
            "questions": {
                "type": "object",
                "minProperties": 1,
                "propertyNames": _QID,
                "additionalProperties": question,
            },
            "statement": text,
        },
        "additionalProperties": False,
    }
    return {
        "type": "object",
        "required": ["bank", "exercises"],
        "properties": {
            "bank": _ID,
            "title": text,
            "description": text,
            "languages": _LANGS,
            "exercises": {"type": "array", "minItems": 1, "items": exercise},
        },
        "additionalProperties": False,
    }


def set_schema(langs) -> dict:
    text = _text(langs)
    entry = {
        "type": "object",
        "required": ["bank", "exercise"],
        "properties": {
            "bank": {"type": "string", "x-expected": "a bank file, relative to this file, e.g. ../routh.yaml"},
            "exercise": _ID,
            "id": _ID,
            "points": {
                "type": "object",
                "propertyNames": _QID,
                "additionalProperties": {"type": "number", "minimum": 0},
                "x-expected-type": "a mapping question id -> points",
            },
        },
        "additionalProperties": False,
    }
    return {
        "type": "object",
        "required": ["set", "title", "exercises"],
        "properties": {
            "set": _ID,
            "title": text,
            "description": text,
            "languages": _LANGS,
            "seed": {"type": ["string", "integer"], "x-expected": "a course seed (text or integer)"},
            "exercises": {"type": "array", "minItems": 1, "items": entry},
        },
        "additionalProperties": False,
    }


# ----------------------------------------------------------------------------- schema errors

_TYPE_WORDS = {
    "object": "a mapping",
    "array": "a list",
    "string": "text",
    "integer": "an integer",
    "number": "a number",
    "boolean": "true or false",
    "null": "nothing",
}


# the bounds of jsonschema's numeric and count keywords, as a message says them
_BOUND_WORDS = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
_COUNT_WORDS = {  # (bound, (plural, singular))
    "minItems": ("at least", ("item(s)", "item(s)")),
    "maxItems": ("at most", ("item(s)", "item(s)")),
    "minProperties": ("at least", ("entries", "entry")),
}
_CONTAINER_WORDS = {type(None): "nothing (an empty value)", dict: "a mapping", list: "a list"}


def describe_value(value) -> str:
    """A YAML value as a message names it: true, 'text', a mapping, 3/2..."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if type(value) in _CONTAINER_WORDS:
        return _CONTAINER_WORDS[type(value)]
    if isinstance(value, str):
        return f"'{value}'" if len(value) <= 40 else "text"
    return str(value)


def _type_phrase(types) -> str:
    types = [types] if isinstance(types, str) else list(types)
    if "integer" in types and "number" in types:
        types.remove("integer")
    words = [_TYPE_WORDS.get(t, t) for t in types]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def _schema_error(doc: Doc, error, base: tuple = ()) -> tuple[tuple, BankError]:
    """Map one jsonschema error to (sort key, BankError) at the right place."""
    path = base + tuple(error.absolute_path)
    schema = error.schema if isinstance(error.schema, dict) else {}
    v = error.validator
    inst = error.instance
    key_located = False
    offset = None
    if "propertyNames" in error.absolute_schema_path:
        path = path + (str(inst),)
        key_located = True
        expected = schema.get("x-expected") or f"expected text matching {schema.get('pattern', '')}"
        what = f"'{inst}' is not {expected}" if schema.get("x-expected") else f"'{inst}': {expected}"
        if isinstance(inst, str) and inst in RESERVED_NAMES:
            what = f"'{inst}' is a reserved name"
    elif v == "additionalProperties" and isinstance(inst, dict):
        allowed = set(schema.get("properties", {}))
        extras = [k for k in inst if k not in allowed]
        extra = extras[0] if extras else "?"
        path = path + (extra,)
        key_located = True
        if allowed:
            what = f"unknown key '{extra}' (expected one of: {', '.join(sorted(allowed))}){did_you_mean(extra, allowed)}"
        else:
            what = f"unknown key '{extra}'"
    elif v == "required" and isinstance(inst, dict):
        missing = [r for r in error.validator_value if r not in inst]
        what = f"missing required key '{missing[0] if missing else '?'}'"
    elif v == "type":
        expected = schema.get("x-expected-type") or schema.get("x-expected") or _type_phrase(error.validator_value)
        what = f"expected {expected}, got {describe_value(inst)}"
    elif v == "enum":
        options = ", ".join(str(o) for o in error.validator_value)
        what = f"expected one of: {options}; got {describe_value(inst)}{did_you_mean(inst, error.validator_value)}"
    elif v in ("minItems", "maxItems", "pattern", "oneOf", "anyOf", "format") and schema.get("x-expected"):
        what = f"expected {schema['x-expected']}, got {describe_value(inst)}"
    elif v in _COUNT_WORDS:
        bound, noun = _COUNT_WORDS[v]
        what = f"expected {bound} {error.validator_value} {noun[error.validator_value == 1]}"
    elif v in _BOUND_WORDS:
        what = f"expected a number {_BOUND_WORDS[v]} {error.validator_value}, got {describe_value(inst)}"
    elif v == "uniqueItems" and isinstance(inst, list):
        seen = []
        for i, item in enumerate(inst):
            if item in seen:
                path = path + (i,)
                break
            seen.append(item)
        what = f"expected distinct items; {describe_value(inst[path[-1]] if path and isinstance(path[-1], int) else inst)} is repeated"
    elif v == "const":
        what = f"expected {error.validator_value!r}, got {describe_value(inst)}"
    elif v == "pattern":
        what = f"expected text matching {error.validator_value}, got {describe_value(inst)}"
    else:
        what = error.message.splitlines()[0]
    err = doc.error(path, what, key=key_located, offset=offset)
    mark = doc._mark(path, key_located)
    sort = (mark.line if mark else 0, mark.column if mark else 0, -len(path), what)
    return sort, err


def _jsonschema():
    """jsonschema, imported without the optional `rfc3987_syntax` format helper.

    When that package is installed, jsonschema imports it, and it compiles grammars at import
    time (about 2 s, paid by every `exgen` command). Banks use no `format` keyword, so the
    import is blocked while jsonschema loads (and unblocked right after)."""
    import sys

    if "jsonschema" not in sys.modules and "rfc3987_syntax" not in sys.modules:
        sys.modules["rfc3987_syntax"] = None  # type: ignore[assignment]  # makes its import fail
        try:
            import jsonschema
        finally:
            if "rfc3987_syntax" in sys.modules and sys.modules["rfc3987_syntax"] is None:
                del sys.modules["rfc3987_syntax"]
    import jsonschema

    return jsonschema


def check_schema(doc: Doc, instance, schema: dict, base: tuple = ()) -> None:
    """Raise the first (in document order) schema error as a one-line BankError."""
    if TRUSTED.get():
        return
    jsonschema = _jsonschema()
    validator = jsonschema.Draft202012Validator(schema)
    errors = list(validator.iter_errors(instance))
    # An unknown key is usually a misspelt required one: report it, not the missing key.
    unknown_at = {tuple(e.absolute_path) for e in errors if e.validator == "additionalProperties"}
    errors = [e for e in errors if not (e.validator == "required" and tuple(e.absolute_path) in unknown_at)]
    found = [_schema_error(doc, e, base) for e in errors]
    if found:
        found.sort(key=lambda pair: pair[0])
        raise found[0][1]
