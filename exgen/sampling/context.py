"""The helpers behind a kind's BuildContext: setup expressions and templates, for one exercise."""

from __future__ import annotations

from typing import Any

import sympy

from exgen.bank import BankError, Exercise, compile_template, parse_error_text
from exgen.model.errors import UserError
from exgen.sampling.seeds import canonical


_EXPR_CACHE: dict[tuple, Any] = {}


def _per_language(value, lang: str, languages):
    if isinstance(value, dict) and value and lang in value and all(isinstance(k, str) for k in value):
        if set(languages) <= set(value) and set(value) <= {"pt", "en"}:
            return value[lang]
    return value


class ContextHelpers:
    """The helpers behind BuildContext.expr and BuildContext.render, for one exercise."""

    def __init__(self, exercise: Exercise):
        self.exercise = exercise
        self._latex: tuple[tuple, dict] | None = None

    def _where(self, rel: str) -> str:
        spec = self.exercise.spec
        return spec.locations.get(rel) or self.exercise.where

    def expr(self, ctx, key: str, variables=("s",)) -> sympy.Expr:
        """Parse ``setup[key]`` with grader.parse (names: parameters and `variables`), then
        substitute the drawn parameter values (exact)."""
        from grader import parse

        setup = ctx.exercise.setup
        value = setup
        for part in key.split("."):
            if not isinstance(value, dict) or part not in value:
                raise UserError(f"{self.exercise.path}.setup: missing key '{key}'", self.exercise.where)
            value = value[part]
        names = tuple(sorted(set(ctx.params) | set(variables)))
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise UserError(f"{self.exercise.path}.setup.{key}: expected an expression", self._where(f"setup.{key}"))
        cache_key = (value, names) if isinstance(value, str) else (repr(value), ())
        parsed = _EXPR_CACHE.get(cache_key)
        if parsed is None:
            if isinstance(value, str):
                try:
                    parsed = parse.parse_expr(value, names=names, imaginary=False)
                except parse.ParseError as exc:
                    where = self._where(f"setup.{key}")
                    raise BankError(f"{self.exercise.path}.setup.{key}: {parse_error_text(exc)}", where) from None
            else:
                from exgen.model.exact import exact_number

                parsed = exact_number(value)
            if len(_EXPR_CACHE) < 20000:
                _EXPR_CACHE[cache_key] = parsed
        subs = {sympy.Symbol(n): v for n, v in ctx.params.items() if n not in variables}
        return parsed.xreplace(subs) if subs else parsed

    def latex_params(self, ctx) -> dict[str, str]:
        """Parameter name -> LaTeX of its value (computed once per draw)."""
        ident = tuple((n, canonical(v)) for n, v in ctx.params.items())
        if self._latex is None or self._latex[0] != ident:
            self._latex = (ident, {n: sympy.latex(v) for n, v in ctx.params.items()})
        return dict(self._latex[1])

    def _template_location(self, ctx, templates, lang) -> str | None:
        spec = ctx.exercise
        if templates is spec.statement or templates == spec.statement:
            return f"statement.{lang}"
        for qid, q in spec.questions.items():
            if q.get("prompt") is not None and templates == q.get("prompt"):
                return f"questions.{qid}.prompt.{lang}"
        return None

    def render(self, ctx, templates, values: dict) -> dict[str, str]:
        """Render one template per language: Jinja2, StrictUndefined, no autoescape.

        Templates see the kind's values (a value given as {pt: ..., en: ...} is picked per
        language), ``params`` (parameter name -> LaTeX of its value) and ``lang``."""
        import jinja2

        latex = self.latex_params(ctx)
        out = {}
        for lang in ctx.languages:
            if lang not in templates:
                raise KeyError(f"template has no '{lang}' text")
            env = {"params": latex, "lang": lang}
            env.update({k: _per_language(v, lang, ctx.languages) for k, v in values.items()})
            try:
                out[lang] = compile_template(templates[lang]).render(env)
            except jinja2.UndefinedError as exc:
                rel = self._template_location(ctx, templates, lang)
                if rel is None:
                    raise
                raise UserError(
                    f"{self.exercise.path}.{rel}: {exc.message} (kind {ctx.exercise.kind} gives: {', '.join(sorted(values)) or 'nothing'})",
                    self._where(rel),
                ) from None
        return out
