"""The answers of a submitted notebook, read from its source with `ast`, never executed.

An answer cell holds a literal: ``routh_loop_range = "K > 55/4"``, ``order = 2``,
``gains = {"K_P": 9, "K_D": 2}``. The value of a variable is the right-hand side of the last
top-level plain assignment to it in the notebook's code cells (in order, as a kernel that runs
every cell would leave it), when `ast.literal_eval` accepts that expression. Anything else is
not guessed:

- no assignment at all (the released stub ``raise NotImplementedError()``, an emptied cell,
  ``... = ...`` in the instructor's copy): ``blank``, which scores 0;
- an expression that is not a literal (``K = 55/4``, a call, a name): ``computed``, "could not
  grade: write the value", flagged for the instructor;
- a cell that assigns the variable in a form `ast` cannot read (a syntax error in a cell that
  names the variable, an augmented assignment, ``del``, a ``for`` target...): ``unreadable``,
  flagged the same way.

Nothing here imports nbformat or SymPy: a notebook is a dict as JSON gives it.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from typing import Any

MAX_CELL = 200_000  # characters of one cell that are read (a literal answer is far shorter)
_MAGIC = re.compile(r"^\s*[%!].*$", re.MULTILINE)  # IPython magics and shell lines: not Python, never answers


@dataclass(frozen=True)
class Reading:
    """What a notebook says one answer variable holds: ``status`` is ``"value"`` (``value`` is
    the literal), ``"blank"``, ``"computed"`` or ``"unreadable"``; ``source`` the expression's text."""

    status: str
    value: Any = None
    source: str = ""


BLANK = Reading("blank")


def cell_source(cell: dict) -> str:
    source = cell.get("source", "")
    if isinstance(source, list):
        source = "".join(s for s in source if isinstance(s, str))
    return source[:MAX_CELL] if isinstance(source, str) else ""


def _names(target) -> set[str]:
    """Every name a binding target binds (``a``, ``a, b``, ``[a, *b]``)."""
    if isinstance(target, ast.Name):
        return {target.id}
    if isinstance(target, (ast.Tuple, ast.List)):
        return set().union(*(_names(t) for t in target.elts))
    if isinstance(target, ast.Starred):
        return _names(target.value)
    return set()


def _cell_readings(tree: ast.Module, text: str, wanted: set[str]) -> dict[str, Reading]:
    """The readings a cell leaves for the variables it binds at top level (last one wins)."""
    out: dict[str, Reading] = {}
    for stmt in tree.body:
        if isinstance(stmt, ast.Assign) or (isinstance(stmt, ast.AnnAssign) and stmt.value is not None):
            targets = stmt.targets if isinstance(stmt, ast.Assign) else [stmt.target]
            for target in targets:
                if isinstance(target, ast.Name) and target.id in wanted:
                    source = ast.get_source_segment(text, stmt.value) or ""
                    try:
                        value = ast.literal_eval(stmt.value)
                    except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
                        out[target.id] = Reading("computed", None, source)
                        continue
                    # `x = None` / `x = ...` (the instructor's copy) say nothing
                    out[target.id] = BLANK if value is None or value is Ellipsis else Reading("value", value, source)
                else:
                    for name in _names(target) & wanted:  # `a, b = ...`: not one literal per name
                        out[name] = Reading("unreadable", None, ast.get_source_segment(text, stmt) or "")
        else:
            # any other statement that binds or unbinds a wanted name at top level
            bound: set[str] = set()
            if isinstance(stmt, (ast.AugAssign, ast.AnnAssign)):
                bound = _names(stmt.target)
            elif isinstance(stmt, ast.Delete):
                bound = set().union(*(_names(t) for t in stmt.targets))
            elif isinstance(stmt, (ast.For, ast.AsyncFor)):
                bound = _names(stmt.target)
            elif isinstance(stmt, (ast.With, ast.AsyncWith)):
                bound = set().union(*(_names(i.optional_vars) for i in stmt.items if i.optional_vars))
            elif isinstance(stmt, (ast.Import, ast.ImportFrom)):
                bound = {(a.asname or a.name).split(".")[0] for a in stmt.names}
            elif isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                bound = {stmt.name}
            for name in bound & wanted:
                out[name] = Reading("unreadable", None, ast.get_source_segment(text, stmt) or "")
    return out


def read_answers(notebook: dict, variables: list[str]) -> dict[str, Reading]:
    """Each variable's reading over the notebook's code cells, in order."""
    wanted = set(variables)
    found: dict[str, Reading] = {}
    cells = notebook.get("cells", []) if isinstance(notebook, dict) else []
    for cell in cells if isinstance(cells, list) else []:
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        text = cell_source(cell)
        try:
            tree = ast.parse(_MAGIC.sub("", text))
        except (SyntaxError, ValueError, MemoryError, RecursionError):
            # a cell that does not parse never runs: it assigns nothing, but if it names an
            # answer the student meant to answer there
            for name in wanted:
                if re.search(rf"(?<![\w.]){re.escape(name)}\s*=", text):
                    found[name] = Reading("unreadable", None, "")
            continue
        found.update(_cell_readings(tree, _MAGIC.sub("", text), wanted))
    return {name: found.get(name, BLANK) for name in variables}
