"""A tiny exercise kind for the tests of banks, sampling and the pipeline (not shipped).

Setup ``p``: a first-degree polynomial in s using the parameters, e.g. ``"b*s + a"``.
Questions: ``root`` (the root of p), ``total`` (the sum of the parameters), ``poly`` (p itself).
Filter ``odd_root: true``: only odd integer roots. Setup ``mode``: ``flaky`` makes the "oracle"
disagree when the root is -3; ``broken`` raises ZeroDivisionError when the root is -2.
Registered from the tests with ``monkeypatch.setitem(exgen.kinds.KIND_MODULES, "toy", "toykind")``.
"""

import sympy

from exgen.kinds import OracleDisagreement, Reject
from exgen.model.variant import OracleCheck, Question, Step, Variant

NAME = "toy"
DESCRIPTION = {"pt": "Tipo de teste: raiz de um polinômio de grau 1", "en": "Test kind: root of a first-degree polynomial"}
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
QUESTIONS = {
    "root": {"pt": "a raiz de p", "en": "the root of p"},
    "total": {"pt": "a soma dos parâmetros", "en": "the sum of the parameters"},
    "poly": {"pt": "o polinômio", "en": "the polynomial"},
}
CONTEXT = {
    "p": {"pt": "o polinômio (LaTeX)", "en": "the polynomial (LaTeX)"},
    "root": {"pt": "a raiz (LaTeX)", "en": "the root (LaTeX)"},
    "word": {"pt": "uma palavra por língua", "en": "a word per language"},
}

S = sympy.Symbol("s")


def build(ctx):
    p = sympy.expand(ctx.expr("p"))
    poly = sympy.Poly(p, S)
    if poly.degree() != 1:
        raise Reject("degree", f"p has degree {poly.degree()}")
    a1, a0 = poly.all_coeffs()
    root = -a0 / a1
    if ctx.exercise.filters.get("odd_root") and not (root.is_integer and root % 2 == 1):
        raise Reject("odd_root", f"root {root}")
    mode = ctx.exercise.setup.get("mode", "plain")
    if mode == "flaky" and root == -3:
        raise OracleDisagreement(f"numeric root -2.9 != {root}")
    if mode == "broken" and root == -2:
        raise ZeroDivisionError("division by zero in the toy kind")
    values = {"p": sympy.latex(p), "root": sympy.latex(root), "word": {"pt": "raiz", "en": "root"}}
    questions = []
    defaults = {
        "root": {"pt": "Qual é a raiz de $p(s)$?", "en": "What is the root of $p(s)$?"},
        "total": {"pt": "Quanto vale a soma dos parâmetros?", "en": "What is the sum of the parameters?"},
        "poly": {"pt": "Escreva $p(s)$.", "en": "Write $p(s)$."},
    }
    answers = {
        "root": {"type": "number", "expected": str(root),
                 "mistakes": [{"expected": str(-root), "note": "mistake:sign", "score": 0,
                               "feedback": {lang: "sign" for lang in ctx.languages}}]},
        "total": {"type": "number", "expected": str(sum(ctx.params.values(), sympy.Integer(0)))},
        "poly": {"type": "expression", "expected": str(p), "names": ["s"]},
    }
    for qid in ("root", "total", "poly"):
        if not ctx.asked(qid):
            continue
        prompt = ctx.render(ctx.prompt(qid, defaults[qid]), **values)
        questions.append(Question(id=qid, prompt=prompt, answer=answers[qid], points=ctx.points(qid),
                                  solution={lang: f"${answers[qid]['expected']}$" for lang in ctx.languages}))
    statement = ctx.render(ctx.exercise.statement, **values)
    return Variant(
        exercise=ctx.exercise.id,
        kind=NAME,
        key="",
        title=dict(ctx.exercise.title),
        params={},
        statement=statement,
        questions=tuple(questions),
        steps=(Step(title={lang: "root" for lang in ctx.languages},
                    body={lang: f"$s = {sympy.latex(root)}$" for lang in ctx.languages}),),
        checks=(OracleCheck(name="roots", detail="toy"),),
    )
