"""YAML with marks: every key and value of a bank keeps its position (file:line:column).

Every error a person can make in a bank is reported as ONE line::

    banks/routh.yaml:12:7: exercises[0].params.a.int: expected a range [low, high]

The loader below keeps the position of every mapping key and value, so that the schema and
the semantic checks can point at the offending text; inside a one-line string (or a ``|``
block) the column is that of the offending character.
"""

from __future__ import annotations

import difflib
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from exgen.model.errors import UserError

MAX_NODES = 100_000  # a bank is small; this stops alias bombs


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


def did_you_mean(word: str, options) -> str:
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


_READ_PROBLEMS = {FileNotFoundError: "no such file", IsADirectoryError: "is a folder, expected a YAML file"}


def load_yaml(path: str | os.PathLike, shown: str | None = None) -> Doc:
    """Read a YAML file into a Doc; every YAML problem is a one-line BankError."""
    shown = shown or display_path(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        problem = _READ_PROBLEMS.get(type(exc)) or f"cannot read ({exc.strerror})"
        raise UserError(f"{shown}: {problem}") from None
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
