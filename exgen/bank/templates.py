"""The Jinja2 templates of banks: one sandboxed environment, and the checks of a template's names."""

from __future__ import annotations

import re
from typing import Any

from exgen.bank.marks import Doc, did_you_mean
from exgen.bank.trust import TRUSTED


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
    if TRUSTED.get():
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
                    f"unknown parameter 'params.{attr}' in template (parameters: {known}){did_you_mean(attr, params)}",
                    offset=_name_offset(text, attr, attribute=True),
                )
    if context is None:  # the kind does not say what it passes: only the syntax is checked
        return
    allowed = set(context) | {"params", "lang"}
    for name in sorted(meta.find_undeclared_variables(ast), key=lambda n: (_name_offset(text, n) or 0, n)):
        if name not in allowed:
            hint = did_you_mean(name, allowed)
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
