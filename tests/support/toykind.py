"""A tiny exercise kind for the tests of banks, sampling and the pipeline (not shipped).

Setup ``p``: a first-degree polynomial in s using the parameters, e.g. ``"b*s + a"``.
Questions: ``root`` (the root of p), ``total`` (the sum of the parameters), ``poly`` (p itself).
Filter ``odd_root: true``: only odd integer roots. Setup ``mode``: ``flaky`` makes the "oracle"
disagree when the root is -3; ``broken`` raises ZeroDivisionError when the root is -2.
Registered from the tests with ``exgen.kinds.registry.installed({"toy": toykind.KIND})``.
"""

from dataclasses import dataclass

import sympy

from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.text import Catalogue
from exgen.model.variant import OracleCheck, Step

S = sympy.Symbol("s")


def _text(pt, en):
    return {"pt": pt, "en": en}


@dataclass(frozen=True)
class Solution:
    p: sympy.Expr
    root: sympy.Expr
    total: sympy.Expr


class Toy(Kind):
    NAME = "toy"
    TEXTS = Catalogue({
        "description": _text("Tipo de teste: raiz de um polinômio de grau 1", "Test kind: root of a first-degree polynomial"),
        "questions": {
            "root": _text("a raiz de p", "the root of p"),
            "total": _text("a soma dos parâmetros", "the sum of the parameters"),
            "poly": _text("o polinômio", "the polynomial"),
        },
        "context": {
            "p": _text("o polinômio (LaTeX)", "the polynomial (LaTeX)"),
            "root": _text("a raiz (LaTeX)", "the root (LaTeX)"),
            "word": _text("uma palavra por língua", "a word per language"),
        },
        "prompts": {
            "root": _text("Qual é a raiz de $p(s)$?", "What is the root of $p(s)$?"),
            "total": _text("Quanto vale a soma dos parâmetros?", "What is the sum of the parameters?"),
            "poly": _text("Escreva $p(s)$.", "Write $p(s)$."),
        },
        "word": _text("raiz", "root"),
    })
    SETUP_SCHEMA = {
        "type": "object",
        "required": ["p"],
        "properties": {
            "p": {"type": "string"},
            "mode": {"enum": ["plain", "flaky", "broken"]},
        },
        "additionalProperties": False,
    }
    FILTERS_SCHEMA = {
        "type": "object",
        "properties": {"odd_root": {"type": "boolean"}},
        "additionalProperties": False,
    }

    def solve(self, ctx) -> Solution:
        p = sympy.expand(ctx.expr("p"))
        poly = sympy.Poly(p, S)
        if poly.degree() != 1:
            raise Reject("degree", f"p has degree {poly.degree()}")
        a1, a0 = poly.all_coeffs()
        root = -a0 / a1
        if ctx.exercise.filters.get("odd_root") and not (root.is_integer and root % 2 == 1):
            raise Reject("odd_root", f"root {root}")
        if ctx.exercise.setup.get("mode") == "broken" and root == -2:
            raise ZeroDivisionError("division by zero in the toy kind")
        return Solution(p=p, root=root, total=sum(ctx.params.values(), sympy.Integer(0)))

    def verify(self, ctx, sol: Solution) -> list:
        if ctx.exercise.setup.get("mode") == "flaky" and sol.root == -3:
            raise OracleDisagreement(f"numeric root -2.9 != {sol.root}")
        return [OracleCheck(name="roots", detail="toy")]

    def values(self, ctx, sol: Solution) -> dict:
        return {"p": sympy.latex(sol.p), "root": sympy.latex(sol.root), "word": self.texts(ctx)("word")}

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t = self.texts(ctx)
        answers = {
            "root": {"type": "number", "expected": str(sol.root),
                     "mistakes": [{"expected": str(-sol.root), "note": "mistake:sign", "score": 0,
                                   "feedback": t.same("sign")}]},
            "total": {"type": "number", "expected": str(sol.total)},
            "poly": {"type": "expression", "expected": str(sol.p), "names": ["s"]},
        }
        return [self.question(ctx, qid, answer, t(f"prompts.{qid}"), t.same(f"${answer['expected']}$"), values)
                for qid, answer in answers.items() if ctx.asked(qid)]

    def final_answer(self, qid: str, answer: dict) -> dict:
        return answer  # the specs are written whole above

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        return [Step(title=t.same("root"), body=t.same(f"$s = {sympy.latex(sol.root)}$"))]


KIND = Toy()
