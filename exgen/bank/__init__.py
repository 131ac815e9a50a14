"""Banks (``banks/*.yaml``) and set recipes (``banks/sets/*.yaml``): load, validate, compile.

Every error a person can make in a bank is reported as ONE line::

    banks/routh.yaml:12:7: exercises[0].params.a.int: expected a range [low, high]

The YAML loader below keeps the position of every mapping key and value, so errors from the
schema (jsonschema, Draft 2020-12) and from the semantic checks (unknown kind, unknown name in
an expression, template errors, duplicate ids, missing banks) all point at the offending text;
inside a one-line string (or a ``|`` block) the column is that of the offending character.

Why jsonschema and not pydantic: a kind declares its ``setup`` as a JSON schema
(``SETUP_SCHEMA``), so one validator handles the bank's own structure and every kind's part;
its errors carry the instance path, which maps directly onto the recorded YAML marks.

Every expression in a bank is parsed with ``grader.parse`` (never eval/sympify).
"""

from __future__ import annotations

import contextvars
import difflib
import math
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from exgen.model.errors import UserError
from exgen.model.exact import exact_number

LANGUAGES = ("pt", "en")  # every language a bank may provide
DEFAULT_LANGUAGES = ("pt", "en")

# Names a parameter may not take: the Laplace/time variables, constants and functions of
# the grader's syntax, and words the parser gives a meaning.
RESERVED_NAMES = frozenset(
    "s t pi E oo inf infinito sqrt exp log ln sin cos tan atan abs CRootOf and or ou".split()
)
PARAM_KINDS = ("int", "rational", "choice", "value")
GENERIC_FILTERS = ("max_denominator", "max_abs", "positive", "integer")
MAX_NODES = 100_000  # a bank is small; this stops alias bombs


# ----------------------------------------------------------------------------- errors


class BankError(UserError):
    """A bank or set error: ``file:line:column: key.path: what was expected``."""

    def __reduce__(self):  # picklable across worker processes
        return (self.__class__, (self.message, self.where))


def format_path(path: tuple) -> str:
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _did_you_mean(word: str, options) -> str:
    close = difflib.get_close_matches(str(word), sorted(str(o) for o in options), n=1, cutoff=0.6)
    return f"; did you mean '{close[0]}'?" if close else ""


# ----------------------------------------------------------------------------- YAML with marks


@dataclass
class Doc:
    """A YAML document as plain data, with the position of every key and value."""

    file: str  # as shown in messages
    text: str
    data: Any
    nodes: dict[tuple, yaml.Node] = field(default_factory=dict)
    key_nodes: dict[tuple, yaml.Node] = field(default_factory=dict)

    # -- positions
    def _mark(self, path: tuple, key: bool):
        if key and path in self.key_nodes:
            return self.key_nodes[path].start_mark
        p = path
        while True:
            if p in self.nodes:
                return self.nodes[p].start_mark
            if not p:
                return None
            p = p[:-1]

    def where(self, path: tuple = (), key: bool = False, offset: int | None = None) -> str:
        if offset is not None and path in self.nodes:
            pos = _offset_position(self.nodes[path], offset)
            if pos is not None:
                return f"{self.file}:{pos[0]}:{pos[1]}"
        mark = self._mark(path, key)
        if mark is None:
            return f"{self.file}:1:1"
        return f"{self.file}:{mark.line + 1}:{mark.column + 1}"

    def error(self, path: tuple, what: str, key: bool = False, offset: int | None = None) -> BankError:
        shown = format_path(path) or "top level"
        return BankError(f"{shown}: {what}", self.where(path, key=key, offset=offset))

    def line_of(self, path: tuple) -> int:
        mark = self._mark(path, False)
        return mark.line + 1 if mark else 1


def _offset_position(node: yaml.Node, offset: int) -> tuple[int, int] | None:
    """(line, column), 1-based, of character `offset` of a scalar's value in the source.

    The value differs from its source text only in whitespace (indentation, folding) and the
    quotes around it, so non-blank characters are matched one by one; escapes (``\\n``,
    ``''``) make the match fail and the caller falls back to the start of the value.
    """
    if not isinstance(node, yaml.ScalarNode) or not isinstance(node.value, str):
        return None
    buf = node.start_mark.buffer
    if buf is None:
        return None
    value = node.value
    if offset < 0 or offset > len(value):
        return None
    j = node.start_mark.index
    end = node.end_mark.index
    if node.style in ("|", ">"):
        nl = buf.find("\n", j, end)
        if nl < 0:
            return None
        j = nl + 1
    elif node.style in ("'", '"'):
        j += 1
    # position of the first non-blank char at or after `offset`
    target = offset
    while target < len(value) and value[target].isspace():
        target += 1
    for i, ch in enumerate(value):
        if ch.isspace():
            continue
        while j < end and buf[j].isspace():
            j += 1
        if j >= end or buf[j] != ch:
            return None
        if i == target:
            break
        j += 1
    else:
        if target < len(value):
            return None
        # offset at the end of the value: just after its last character
        while j > node.start_mark.index and j - 1 < len(buf) and buf[j - 1].isspace():
            j -= 1
    line = buf.count("\n", 0, j)
    col = j - (buf.rfind("\n", 0, j) + 1)
    return line + 1, col + 1


def load_yaml(path: str | os.PathLike, shown: str | None = None) -> Doc:
    """Read a YAML file into a Doc; every YAML problem is a one-line BankError."""
    shown = shown or display_path(path)
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise UserError(f"{shown}: no such file") from None
    except IsADirectoryError:
        raise UserError(f"{shown}: is a folder, expected a YAML file") from None
    except OSError as exc:
        raise UserError(f"{shown}: cannot read ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise UserError(f"{shown}:{line}:1: the file is not UTF-8 text") from None
    return parse_yaml(text, shown)


def parse_yaml(text: str, shown: str) -> Doc:
    loader = yaml.SafeLoader(text)
    try:
        try:
            root = loader.get_single_node()
        except yaml.MarkedYAMLError as exc:
            mark = exc.problem_mark or exc.context_mark
            problem = exc.problem or exc.context or "invalid YAML"
            where = f"{shown}:{mark.line + 1}:{mark.column + 1}" if mark else f"{shown}:1:1"
            quote = _unclosed_quote(text, mark.line if mark else 0)
            if quote is not None:
                line, col = quote
                raise BankError(
                    f"YAML syntax error: this quote is not closed on its line (YAML then fails at line {mark.line + 1})",
                    f"{shown}:{line}:{col}",
                ) from None
            raise BankError(f"YAML syntax error: {_yaml_problem(problem, exc.context)}", where) from None
        except yaml.reader.ReaderError as exc:
            line = text.count("\n", 0, exc.position) + 1
            col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
            raise BankError(
                f"YAML syntax error: character {exc.character!r} is not allowed", f"{shown}:{line}:{col}"
            ) from None
        except yaml.YAMLError as exc:  # pragma: no cover - other YAML errors carry no mark
            raise BankError(f"YAML syntax error: {str(exc).splitlines()[0]}", f"{shown}:1:1") from None
    finally:
        loader.dispose()
    doc = Doc(file=shown, text=text, data=None)
    if root is None:
        return doc
    builder = _Builder(doc)
    doc.data = builder.build(root, ())
    return doc


_QUOTED_START = re.compile(r"""^(\s*(?:-\s+)*(?:[^\s#"'][^#"']*?:\s+)?)(["'])""")


def _unclosed_quote(text: str, upto: int) -> tuple[int, int] | None:
    """(line, column) of a quoted value opened but not closed on its line, before line `upto`.

    Quoted values spanning lines are valid YAML but never needed in a bank, and an unclosed
    quote otherwise shows up as a baffling error several lines further down."""
    for n, line in enumerate(text.split("\n")[: upto + 1]):
        m = _QUOTED_START.match(line)
        if not m:
            continue
        q = m.group(2)
        rest = line[m.end():]
        if q == '"':
            rest = rest.replace("\\\\", "").replace('\\"', "")
            closed = '"' in rest
        else:
            closed = "'" in rest.replace("''", "")
        if not closed:
            return n + 1, m.end()
    return None


def _yaml_problem(problem: str, context: str | None) -> str:
    """PyYAML's message, with the usual causes said in plain words first."""
    raw = f"{problem} ({context})" if context and problem != context else problem
    if problem.startswith("expected <block end>") and "<block" in problem.split("found", 1)[-1]:
        return f"bad indentation: this line does not line up with the lines above ({problem})"
    if "cannot start any token" in problem and ("'\\t'" in problem or "\t" in problem):
        return "a tab character: indent with spaces"
    if problem == "mapping values are not allowed here":
        return "unexpected ':' (put text that contains ': ' in quotes)"
    if problem.startswith("found duplicate anchor"):
        return problem
    return raw


class _Builder:
    def __init__(self, doc: Doc):
        self.doc = doc
        self.constructor = yaml.constructor.SafeConstructor()
        self.stack: set[int] = set()
        self.count = 0

    def err(self, node: yaml.Node, what: str) -> BankError:
        m = node.start_mark
        return BankError(what, f"{self.doc.file}:{m.line + 1}:{m.column + 1}")

    def build(self, node: yaml.Node, path: tuple):
        self.count += 1
        if self.count > MAX_NODES:
            raise self.err(node, f"YAML: the document is too large (more than {MAX_NODES} values)")
        self.doc.nodes[path] = node
        if isinstance(node, yaml.ScalarNode):
            try:
                value = self.constructor.construct_object(node)
            except yaml.MarkedYAMLError as exc:
                raise self.err(node, f"YAML: {exc.problem or 'cannot read this value'}") from None
            if isinstance(value, float) and not math.isfinite(value):
                return node.value
            if not isinstance(value, (str, int, float, bool, type(None))):
                return node.value  # timestamps, binary: keep the text as written
            return value
        if id(node) in self.stack:
            raise self.err(node, "YAML: an alias refers to itself (recursive structure)")
        self.stack.add(id(node))
        try:
            if isinstance(node, yaml.SequenceNode):
                return [self.build(child, path + (i,)) for i, child in enumerate(node.value)]
            if isinstance(node, yaml.MappingNode):
                return self.build_mapping(node, path)
            raise self.err(node, "YAML: unsupported node")  # pragma: no cover
        finally:
            self.stack.discard(id(node))

    def build_mapping(self, node: yaml.MappingNode, path: tuple) -> dict:
        explicit: list[tuple[yaml.Node, yaml.Node]] = []
        merged: list[tuple[yaml.Node, yaml.Node]] = []
        for knode, vnode in node.value:
            if knode.tag == "tag:yaml.org,2002:merge":
                sources = vnode.value if isinstance(vnode, yaml.SequenceNode) else [vnode]
                for src in sources:
                    if not isinstance(src, yaml.MappingNode):
                        raise self.err(src, "YAML: a merge key (<<) expects a mapping or a list of mappings")
                    merged.extend(src.value)
                continue
            if not isinstance(knode, yaml.ScalarNode):
                raise self.err(knode, "YAML: expected a plain key (text), got a list or mapping as a key")
            explicit.append((knode, vnode))
        result: dict[str, Any] = {}
        seen: dict[str, yaml.Node] = {}
        for knode, vnode in explicit:
            key = str(knode.value)
            if key in seen:
                first = seen[key].start_mark.line + 1
                raise BankError(
                    f"{format_path(path + (key,))}: duplicate key '{key}' (first at line {first})",
                    f"{self.doc.file}:{knode.start_mark.line + 1}:{knode.start_mark.column + 1}",
                )
            seen[key] = knode
        for knode, vnode in merged:
            key = str(knode.value)
            if key in seen or key in result:
                continue
            self.doc.key_nodes[path + (key,)] = knode
            result[key] = self.build(vnode, path + (key,))
        for knode, vnode in explicit:
            key = str(knode.value)
            self.doc.key_nodes[path + (key,)] = knode
            result[key] = self.build(vnode, path + (key,))
        return result


def display_path(path: str | os.PathLike) -> str:
    """A path as shown in messages: relative to the working folder when below it."""
    p = os.path.normpath(os.path.abspath(path))
    try:
        rel = os.path.relpath(p)
    except ValueError:  # another drive (Windows)
        return p
    return p if rel.startswith("..") else rel


# ----------------------------------------------------------------------------- schemas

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
        "x-expected-type": "points (a number) or a mapping {points: ..., prompt: ...}",
        "properties": {"points": {"type": "number", "minimum": 0}, "prompt": text},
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


def _describe_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "nothing (an empty value)"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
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
            what = f"unknown key '{extra}' (expected one of: {', '.join(sorted(allowed))}){_did_you_mean(extra, allowed)}"
        else:
            what = f"unknown key '{extra}'"
    elif v == "required" and isinstance(inst, dict):
        missing = [r for r in error.validator_value if r not in inst]
        what = f"missing required key '{missing[0] if missing else '?'}'"
    elif v == "type":
        expected = schema.get("x-expected-type") or schema.get("x-expected") or _type_phrase(error.validator_value)
        what = f"expected {expected}, got {_describe_value(inst)}"
    elif v == "enum":
        options = ", ".join(str(o) for o in error.validator_value)
        what = f"expected one of: {options}; got {_describe_value(inst)}{_did_you_mean(inst, error.validator_value)}"
    elif v in ("minItems", "maxItems", "pattern", "oneOf", "anyOf", "format") and schema.get("x-expected"):
        what = f"expected {schema['x-expected']}, got {_describe_value(inst)}"
    elif v == "minItems":
        what = f"expected at least {error.validator_value} item(s)"
    elif v == "maxItems":
        what = f"expected at most {error.validator_value} item(s)"
    elif v == "minProperties":
        what = f"expected at least {error.validator_value} entr{'y' if error.validator_value == 1 else 'ies'}"
    elif v == "minimum":
        what = f"expected a number >= {error.validator_value}, got {_describe_value(inst)}"
    elif v == "exclusiveMinimum":
        what = f"expected a number > {error.validator_value}, got {_describe_value(inst)}"
    elif v == "maximum":
        what = f"expected a number <= {error.validator_value}, got {_describe_value(inst)}"
    elif v == "exclusiveMaximum":
        what = f"expected a number < {error.validator_value}, got {_describe_value(inst)}"
    elif v == "uniqueItems" and isinstance(inst, list):
        seen = []
        for i, item in enumerate(inst):
            if item in seen:
                path = path + (i,)
                break
            seen.append(item)
        what = f"expected distinct items; {_describe_value(inst[path[-1]] if path and isinstance(path[-1], int) else inst)} is repeated"
    elif v == "const":
        what = f"expected {error.validator_value!r}, got {_describe_value(inst)}"
    elif v == "pattern":
        what = f"expected text matching {error.validator_value}, got {_describe_value(inst)}"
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


# True while loading files exgen wrote itself from banks it had validated (a notebook kernel
# reading its assignment's set: see exgen.nbgrader.runtime): the schema and template checks are
# skipped there, as they cost a kernel more than a tenth of a second per submission
_TRUSTED = contextvars.ContextVar("exgen_bank_trusted", default=False)


def check_schema(doc: Doc, instance, schema: dict, base: tuple = ()) -> None:
    """Raise the first (in document order) schema error as a one-line BankError."""
    if _TRUSTED.get():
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


# ----------------------------------------------------------------------------- expressions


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
        raise doc.error(path, f"expected a number or an expression in grader syntax, got {_describe_value(raw)}")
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


# ----------------------------------------------------------------------------- templates

_ENV = None


def jinja_env():
    """The one Jinja2 environment of banks: sandboxed, strict undefined, no autoescape."""
    global _ENV
    if _ENV is None:
        import jinja2
        from jinja2.sandbox import SandboxedEnvironment

        _ENV = SandboxedEnvironment(
            undefined=jinja2.StrictUndefined,
            autoescape=False,
            keep_trailing_newline=True,
        )
    return _ENV


_TEMPLATE_CACHE: dict[str, Any] = {}


def compile_template(text: str):
    tmpl = _TEMPLATE_CACHE.get(text)
    if tmpl is None:
        tmpl = jinja_env().from_string(text)
        if len(_TEMPLATE_CACHE) < 4096:
            _TEMPLATE_CACHE[text] = tmpl
    return tmpl


class _Dummy:
    """A stand-in for a kind's template value at validation time: tolerates any use."""

    def __str__(self):
        return "x"

    def __repr__(self):
        return "x"

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return _Dummy()

    def __getitem__(self, key):
        return _Dummy()

    def __call__(self, *a, **k):
        return _Dummy()

    def __iter__(self):
        return iter(())

    def __len__(self):
        return 1

    def __bool__(self):
        return True

    def __eq__(self, other):
        return False

    def __hash__(self):
        return 0

    def __lt__(self, other):
        return False

    __le__ = __gt__ = __ge__ = __lt__

    def _op(self, *a):
        return _Dummy()

    __add__ = __radd__ = __sub__ = __rsub__ = __mul__ = __rmul__ = _op
    __truediv__ = __rtruediv__ = __floordiv__ = __mod__ = __pow__ = __neg__ = _op

    def __float__(self):
        return 1.0

    def __int__(self):
        return 1


_BLOCK = re.compile(r"\{\{.*?\}\}|\{%.*?%\}", re.S)


def _name_offset(text: str, name: str, attribute: bool = False) -> int | None:
    pat = re.compile((r"\.\s*" if attribute else r"(?<![\w.])") + re.escape(name) + r"\b")
    for block in _BLOCK.finditer(text):
        m = pat.search(block.group(0))
        if m:
            start = block.start() + m.start()
            if attribute:
                start = block.start() + m.end() - len(name)
            return start
    return None


def _line_offset(text: str, lineno: int) -> int:
    lines = text.split("\n")
    off = sum(len(line) + 1 for line in lines[: max(0, lineno - 1)])
    if 0 < lineno <= len(lines):
        off += len(lines[lineno - 1]) - len(lines[lineno - 1].lstrip())
    return min(off, len(text))


def check_template(doc: Doc, path: tuple, text: str, context: dict | None, params) -> None:
    """Syntax, then names: every variable a template uses must exist (static, all branches)."""
    if _TRUSTED.get():
        return
    import jinja2
    from jinja2 import meta, nodes

    env = jinja_env()
    try:
        ast = env.parse(text)
        compile_template(text)
    except jinja2.TemplateSyntaxError as exc:
        raise doc.error(path, f"template syntax error: {exc.message}", offset=_line_offset(text, exc.lineno or 1)) from None
    params = list(params)
    for node in ast.find_all((nodes.Getattr, nodes.Getitem)):
        if isinstance(node.node, nodes.Name) and node.node.name == "params":
            attr = node.attr if isinstance(node, nodes.Getattr) else None
            if attr is None and isinstance(node.arg, nodes.Const) and isinstance(node.arg.value, str):
                attr = node.arg.value
            if attr is not None and attr not in params:
                known = ", ".join(params) or "none"
                raise doc.error(
                    path,
                    f"unknown parameter 'params.{attr}' in template (parameters: {known}){_did_you_mean(attr, params)}",
                    offset=_name_offset(text, attr, attribute=True),
                )
    if context is None:  # the kind does not say what it passes: only the syntax is checked
        return
    allowed = set(context) | {"params", "lang"}
    for name in sorted(meta.find_undeclared_variables(ast), key=lambda n: (_name_offset(text, n) or 0, n)):
        if name not in allowed:
            hint = _did_you_mean(name, allowed)
            if name in params:
                hint = f"; parameters are written params.{name}"
            raise doc.error(
                path,
                f"undefined template variable '{name}' (expected one of: {', '.join(sorted(allowed))}){hint}",
                offset=_name_offset(text, name),
            )
    values = {name: _Dummy() for name in context}
    values["params"] = {p: "1" for p in params}
    values["lang"] = "en"
    try:
        compile_template(text).render(values)
    except jinja2.UndefinedError as exc:
        raise doc.error(path, f"template: {exc.message}") from None
    except jinja2.exceptions.SecurityError as exc:
        raise doc.error(path, f"template not allowed: {exc}") from None
    except Exception:  # dummy values cannot do everything real ones can; the names are checked
        pass


# ----------------------------------------------------------------------------- compiled banks


@dataclass(frozen=True)
class ParamSpec:
    """One randomized parameter, compiled. Bounds and values are exact SymPy expressions that
    may use the parameters declared above it."""

    name: str
    kind: str  # int | rational | choice | value
    lo: Any = None
    hi: Any = None
    step: Any = None
    choices: tuple = ()
    value: Any = None
    exclude: tuple = ()
    where: str = ""
    count: int | None = None  # number of candidate values when it does not depend on others


@dataclass(frozen=True)
class Constraint:
    text: str
    relation: Any
    where: str


@dataclass(frozen=True)
class Exercise:
    """An exercise ready to sample: the kind's view (`spec`) plus what the sampler needs."""

    spec: Any  # exgen.kinds.ExerciseSpec
    params: tuple[ParamSpec, ...]
    constraints: tuple[Constraint, ...]
    generic_filters: dict
    where: str  # location of the exercise in its bank
    path: str  # key path, e.g. "exercises[2]"
    max_variants: int | None = None  # product of candidate counts, when known

    @property
    def id(self) -> str:
        return self.spec.id

    @property
    def kind(self) -> str:
        return self.spec.kind


@dataclass(frozen=True)
class Bank:
    id: str
    path: str  # as shown
    file: Path  # resolved
    title: dict
    description: dict
    languages: tuple[str, ...]
    exercises: tuple[Exercise, ...]

    def exercise(self, exercise_id: str) -> Exercise:
        for ex in self.exercises:
            if ex.id == exercise_id:
                return ex
        raise KeyError(exercise_id)


@dataclass(frozen=True)
class SetEntry:
    exercise: Exercise  # with the set's id and points applied
    bank: Bank
    where: str


@dataclass(frozen=True)
class SetRecipe:
    id: str
    title: dict
    languages: tuple[str, ...]
    seed: str | None
    entries: tuple[SetEntry, ...]
    path: str = ""  # "" when made from banks


def _languages(doc: Doc, data: dict) -> tuple[str, ...]:
    langs = data.get("languages") if isinstance(data, dict) else None
    if isinstance(langs, list) and langs and all(isinstance(x, str) and x in LANGUAGES for x in langs):
        return tuple(dict.fromkeys(langs))
    return DEFAULT_LANGUAGES


def _kind_module(doc: Doc, path: tuple, name: str):
    from exgen.kinds import registry

    try:
        return registry.get_kind(name)
    except KeyError:
        known = sorted(registry.kinds())
        raise doc.error(
            path, f"unknown kind '{name}' (expected one of: {', '.join(known)}){_did_you_mean(name, known)}"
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


def _compile_exercise(doc: Doc, bank_id: str, langs, index: int, raw: dict, shown: str) -> Exercise:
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
                f"kind {raw['kind']} has no question '{qid}' (expected one of: {', '.join(known)}){_did_you_mean(qid, known)}",
                key=True,
            )
        if isinstance(q, dict):
            entry = {"points": float(q.get("points", 1))}
            if "prompt" in q:
                entry["prompt"] = {lang: q["prompt"][lang] for lang in langs}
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


def _bank_from_doc(doc: Doc, file: Path) -> Bank:
    data = doc.data
    if not isinstance(data, dict):
        raise doc.error((), f"expected a bank (a mapping with keys bank, exercises), got {_describe_value(data)}")
    langs = _languages(doc, data)
    check_schema(doc, data, bank_schema(langs))
    bank_id = data["bank"]
    seen: dict[str, int] = {}
    exercises = []
    for i, raw in enumerate(data["exercises"]):
        eid = raw["id"]
        if eid in seen:
            raise doc.error(
                ("exercises", i, "id"), f"duplicate exercise id '{eid}' (first at line {doc.line_of(('exercises', seen[eid], 'id'))})"
            )
        seen[eid] = i
        exercises.append(_compile_exercise(doc, bank_id, langs, i, raw, doc.file))
    return Bank(
        id=bank_id,
        path=doc.file,
        file=file,
        title=data.get("title") or {lang: bank_id for lang in langs},
        description=data.get("description") or {},
        languages=langs,
        exercises=tuple(exercises),
    )


_BANK_CACHE: dict[tuple, Bank] = {}


def load_bank(path: str | os.PathLike) -> Bank:
    """Load and validate one bank; every problem is a one-line BankError/UserError."""
    doc = load_yaml(path)
    if isinstance(doc.data, dict) and "set" in doc.data and "bank" not in doc.data:
        raise doc.error((), "this is a set recipe (key 'set'), expected a bank (key 'bank')", key=True)
    return _bank_from_doc(doc, Path(path).resolve())


def _load_bank_cached(path: Path) -> Bank:
    try:
        st = path.stat()
        key = (str(path.resolve()), st.st_mtime_ns, st.st_size, _TRUSTED.get())
    except OSError:
        return load_bank(path)
    bank = _BANK_CACHE.get(key)
    if bank is None:
        bank = load_bank(path)
        _BANK_CACHE[key] = bank
    return bank


def _resolve_bank_file(base_dir: Path, name: str) -> Path | None:
    cands = [base_dir / name]
    if not name.endswith((".yaml", ".yml")):
        cands += [base_dir / (name + ".yaml"), base_dir / (name + ".yml")]
    for c in cands:
        if c.is_file():
            return c
    return None


def _set_from_doc(doc: Doc, file: Path) -> SetRecipe:
    data = doc.data
    if not isinstance(data, dict):
        raise doc.error((), f"expected a set recipe (a mapping with keys set, title, exercises), got {_describe_value(data)}")
    langs = _languages(doc, data)
    check_schema(doc, data, set_schema(langs))
    entries = []
    ids: dict[str, int] = {}
    for i, raw in enumerate(data["exercises"]):
        base = ("exercises", i)
        bank_file = _resolve_bank_file(file.parent, raw["bank"])
        if bank_file is None:
            raise doc.error(base + ("bank",), f"no bank file '{raw['bank']}' (a path relative to this set's folder)")
        bank = _load_bank_cached(bank_file)
        try:
            ex = bank.exercise(raw["exercise"])
        except KeyError:
            known = [e.id for e in bank.exercises]
            raise doc.error(
                base + ("exercise",),
                f"bank {bank.id} has no exercise '{raw['exercise']}' (expected one of: {', '.join(known)}){_did_you_mean(raw['exercise'], known)}",
            ) from None
        missing = [lang for lang in langs if lang not in bank.languages]
        if missing:
            raise doc.error(base + ("bank",), f"bank {bank.id} has no '{missing[0]}' text (its languages: {', '.join(bank.languages)})")
        eid = raw.get("id", ex.id)
        if eid in ids:
            raise doc.error(
                base + ("id" if "id" in raw else "exercise",),
                f"exercise id '{eid}' is already used at line {doc.line_of(('exercises', ids[eid]))}; give this one an 'id:'",
            )
        ids[eid] = i
        questions = {q: dict(v) for q, v in ex.spec.questions.items()}
        for qid, pts in (raw.get("points") or {}).items():
            if qid not in questions:
                raise doc.error(
                    base + ("points", qid),
                    f"exercise {ex.id} has no question '{qid}' (expected one of: {', '.join(questions)})",
                    key=True,
                )
            questions[qid]["points"] = float(pts)
        spec = replace(ex.spec, id=eid, questions=questions, languages=tuple(langs),
                       title={lang: ex.spec.title[lang] for lang in langs},
                       statement={lang: ex.spec.statement[lang] for lang in langs})
        entries.append(SetEntry(exercise=replace(ex, spec=spec), bank=bank, where=doc.where(base)))
    seed = data.get("seed")
    return SetRecipe(
        id=data["set"],
        title={lang: data["title"][lang] for lang in langs},
        languages=tuple(langs),
        seed=None if seed is None else str(seed),
        entries=tuple(entries),
        path=doc.file,
    )


def load_set(path: str | os.PathLike, trusted: bool = False) -> SetRecipe:
    """Load and validate a set recipe and its banks; ``trusted`` skips the schema and template
    checks (for files exgen wrote from validated banks: see ``_TRUSTED``)."""
    if trusted:
        token = _TRUSTED.set(True)
        try:
            return load_set(path)
        finally:
            _TRUSTED.reset(token)
    doc = load_yaml(path)
    if isinstance(doc.data, dict) and "bank" in doc.data and "set" not in doc.data:
        raise doc.error((), "this is a bank (key 'bank'), expected a set recipe (key 'set')")
    return _set_from_doc(doc, Path(path).resolve())


def load_any(path: str | os.PathLike) -> Bank | SetRecipe:
    """A bank or a set recipe, told apart by the top-level key ``bank`` or ``set``."""
    doc = load_yaml(path)
    data = doc.data
    if isinstance(data, dict) and "set" in data and "bank" not in data:
        return _set_from_doc(doc, Path(path).resolve())
    if isinstance(data, dict) and "bank" in data:
        return _bank_from_doc(doc, Path(path).resolve())
    raise doc.error(
        (),
        "expected a bank (a mapping with key 'bank') or a set recipe (a mapping with key 'set'), "
        f"got {_describe_value(data) if not isinstance(data, dict) else 'neither key'}",
    )


def recipe_from_banks(banks: list[Bank], languages=None) -> SetRecipe:
    """A set of every exercise of the given banks (``exgen generate banks/routh.yaml``)."""
    if not banks:
        raise UserError("no bank given")
    langs = tuple(languages) if languages else tuple(
        lang for lang in banks[0].languages if all(lang in b.languages for b in banks)
    )
    if not langs:
        raise UserError("these banks share no language")
    entries = []
    ids: dict[str, str] = {}
    for bank in banks:
        for ex in bank.exercises:
            eid = ex.id if len(banks) == 1 else f"{bank.id}.{ex.id}"
            if eid in ids:
                raise UserError(f"exercise id '{eid}' appears in {ids[eid]} and {bank.path}", bank.path)
            ids[eid] = bank.path
            spec = replace(ex.spec, id=eid, languages=langs,
                           title={lang: ex.spec.title[lang] for lang in langs},
                           statement={lang: ex.spec.statement[lang] for lang in langs})
            entries.append(SetEntry(exercise=replace(ex, spec=spec), bank=bank, where=ex.where))
    set_id = "+".join(b.id for b in banks)
    title = {lang: " + ".join(b.title.get(lang, b.id) for b in banks) for lang in langs}
    return SetRecipe(id=set_id, title=title, languages=langs, seed=None, entries=tuple(entries))


# ----------------------------------------------------------------------------- shipped banks


def default_banks_dir() -> Path:
    """Where the shipped banks are, in this order:

    1. ``$EXGEN_BANKS`` when set;
    2. ``exgen/data/banks`` inside the installed package (normal installs: the build copies
       the repository's ``banks/`` there as package data);
    3. ``banks/`` next to the package folder (a source checkout or an editable install).
    """
    env = os.environ.get("EXGEN_BANKS")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[1]  # the exgen package folder
    packaged = here / "data" / "banks"
    if (packaged / "sets").is_dir():
        return packaged
    repo = here.parent / "banks"
    if repo.is_dir():
        return repo
    return packaged


def default_set_path() -> Path:
    return default_banks_dir() / "sets" / "default.yaml"


def shipped_banks(directory: Path | None = None) -> list[Path]:
    d = directory or default_banks_dir()
    return sorted(p for p in d.glob("*.yaml") if p.is_file())


def shipped_sets(directory: Path | None = None) -> list[Path]:
    d = directory or default_banks_dir()
    return sorted(p for p in (d / "sets").glob("*.yaml") if p.is_file())
