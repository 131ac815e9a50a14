r"""How a variant is asked in Moodle's Cloze syntax: the shared piece of the Moodle XML
(exgen.render.moodle) and of the key's variant entries (exgen.render.key).

- The fields: each question's answer type says how it is asked (``grader.answers``' ``moodle``:
  texts, math and NUMERICAL, SHORTANSWER or MULTICHOICE fields, each with the spec that
  regrades its response); :func:`answer_fields` writes them in Cloze syntax.
- Weights (:func:`weights`): whole numbers, one factor for the whole exercise, so that each key
  question's fields weigh in proportion to its points.
- Escaping, as Moodle's parser reads it (question/type/multianswer/questiontype.php): an answer
  or feedback ends at an unescaped ``~``, ``#`` or ``}``; after ``html_entity_decode`` only
  ``\}`` and ``\#`` lose their backslash, so those two are escaped, every other character is
  written as HTML entities decode it back, and ``~`` (which cannot be escaped) as ``∼``. Math
  is written for Moodle's MathJax filter, ``\( ... \)`` inline and ``\[ ... \]`` display.
- Ids: a variant is ``<exercise>-<key>`` (its question's idnumber, and the key's entry id); the
  marker ``[exgen <id>]`` opens its question text, so that the quiz Responses report carries it
  back in its question summary. :func:`regrade_fields` gives what the key keeps of the fields.
"""

from __future__ import annotations

import html
import re
from fractions import Fraction

from exgen.model.variant import Variant
from exgen.render.richtext import Node, parse_blocks, parse_inline
from grader.answers import answer_type, asking

# the factor of an exercise's weights is looked for up to this (points are small fractions)
MAX_FACTOR = 1000


def html_nodes(nodes: tuple[Node, ...]) -> str:
    """Inline rich-text nodes as HTML, math in ``\\( \\)`` and ``\\[ \\]``."""
    out = []
    for node in nodes:
        if node.kind == "text":
            out.append(html.escape(node.value, quote=False))
        elif node.kind == "math":
            out.append(f"\\({html.escape(node.value, quote=False)}\\)")
        elif node.kind == "display":
            out.append(f"\\[{html.escape(node.value, quote=False)}\\]")
        elif node.kind == "bold":
            out.append(f"<strong>{html_nodes(node.children)}</strong>")
    return "".join(out)


def inline_html(text: str) -> str:
    """A rich text as one line of HTML (its paragraphs joined)."""
    return " ".join(html_nodes(parse_inline(v if isinstance(v, str) else " ".join(v)))
                    for _, v in parse_blocks(text))


def variant_id(variant: Variant) -> str:
    """The id of a variant in the key and in Moodle (its question's idnumber)."""
    return f"{variant.exercise}-{variant.key}"


def variant_marker(variant: Variant) -> str:
    """The text that opens a variant's question, read back from the Responses report."""
    return f"[exgen {variant_id(variant)}]"


def _cloze_escape(text: str) -> str:
    r"""Text inside a Cloze answer or feedback: HTML entities for what the HTML editor and
    ``html_entity_decode`` read, ``\}`` and ``\#`` for the two escapes Moodle undoes, and
    ``~`` (an unescapable separator) as ``∼``."""
    text = html.escape(text.replace("~", "∼"), quote=False)
    return text.replace("}", "\\}").replace("#", "\\#")


def _feedback(text: str) -> str:
    r"""A field's feedback: the key's rich text as HTML (math in ``\( \)``), written so that
    Moodle's decoding gives that HTML back."""
    return _cloze_escape(inline_html(text)) if text else ""


def _num(x: float) -> str:
    return repr(round(x, 12)) if x != int(x) or abs(x) > 1e15 else str(int(x))


def _alternatives(field) -> list[str]:
    if isinstance(field, asking.Numerical):
        alts = [f"%100%{_num(field.value)}:{_num(field.tolerance)}"]
        return alts + [f"%0%{_num(w)}:{_num(tol)}#{_feedback(fb)}" for w, tol, fb in field.wrong]
    if isinstance(field, asking.ShortAnswer):
        alts = [f"%100%{_cloze_escape(r)}" for r in field.right]
        return alts + [f"%0%{_cloze_escape(w)}#{_feedback(fb)}" for w, fb in field.wrong]
    return [("%100%" if right else "%0%") + _cloze_escape(inline_html(text))
            + (f"#{_feedback(fb)}" if fb else "") for text, right, fb in field.options]


def cloze_field(field, weight: int) -> str:
    """One answer field in Cloze syntax, worth ``weight``."""
    if isinstance(field, asking.Numerical):
        kind = "NUMERICAL"
    elif isinstance(field, asking.ShortAnswer):
        kind = "SHORTANSWER"
    else:
        kind = "MULTICHOICE_V" if field.vertical else "MULTICHOICE"
    return "{" + f"{weight}:{kind}:" + "~".join(_alternatives(field)) + "}"


def weights(points, field_counts) -> list[list[int]]:
    """Whole-number weights for the fields of an exercise's questions: question q (worth
    ``points[q]``, with ``field_counts[q]`` fields) gets ``F·points[q]`` in all, split as evenly
    as whole numbers allow, with the smallest factor F that makes every total whole and at
    least one per field."""
    exact = [Fraction(p).limit_denominator(1000) for p in points]
    if any(p <= 0 for p in exact):
        raise ValueError("a question worth no points cannot be weighted in Moodle")
    for factor in range(1, MAX_FACTOR + 1):
        totals = [factor * p for p in exact]
        if all(t.denominator == 1 and t >= n for t, n in zip(totals, field_counts)):
            out = []
            for t, n in zip(totals, field_counts):
                base, extra = divmod(int(t), n)
                out.append([base + (1 if i < extra else 0) for i in range(n)])
            return out
    raise ValueError(f"no whole weights up to a factor of {MAX_FACTOR} for points {points}")


def asked_questions(variant: Variant, lang: str) -> list[tuple[object, asking.Asked, list[int]]]:
    """Each question of the variant with how it is asked in ``lang`` and its fields' weights."""
    asked = [answer_type(q.answer.get("type")).moodle(q.answer, lang) for q in variant.questions]
    w = weights([q.points for q in variant.questions], [len(a.fields) for a in asked])
    return list(zip(variant.questions, asked, w))


def shown_text(text: str) -> str:
    """The plain text Moodle reports for a choice whose text is ``text`` (the option's HTML
    through html_to_text: tags dropped, entities decoded, math left in ``\\( \\)``)."""
    return html.unescape(re.sub(r"<[^>]*>", "", inline_html(text))).strip()


def regrade_fields(variant: Variant, langs) -> dict[str, list[dict]]:
    """Question id -> its Moodle fields, in order: the weight and the spec that regrades the
    field's response; a choice's options carry the text Moodle reports in each language."""
    out: dict[str, list[dict]] = {}
    per_lang = {lang: asked_questions(variant, lang) for lang in langs}
    first = per_lang[langs[0]]
    for index, (q, asked, field_weights) in enumerate(first):
        items = []
        for k, (fld, weight) in enumerate(zip(asked.fields, field_weights)):
            spec = dict(fld.regrade)
            if isinstance(fld, asking.MultiChoice) and spec.get("type") == "choice" \
                    and all("label" in o for o in spec["options"]):
                spec["options"] = [
                    {"id": o["id"], "label": {lang: shown_text(per_lang[lang][index][1].fields[k].options[i][0])
                                              for lang in langs}}
                    for i, o in enumerate(spec["options"])]
            items.append({"weight": weight, "spec": spec})
        for lang in langs[1:]:
            if len(per_lang[lang][index][1].fields) != len(items):
                raise ValueError(f"{variant_id(variant)}: question {q.id} has a different number "
                                 f"of Moodle fields in {lang} and in {langs[0]}")
        out[q.id] = items
    return out


def _part(part) -> str:
    if isinstance(part, str):
        return html.escape(part, quote=False)
    return f"\\({html.escape(part.tex, quote=False)}\\)"


def answer_fields(asked: asking.Asked, field_weights: list[int]) -> str:
    """The Cloze text of one answer: its texts and math, and its fields with their weights."""
    weights_left = iter(field_weights)
    return "".join(cloze_field(p, next(weights_left))
                   if isinstance(p, (asking.Numerical, asking.ShortAnswer, asking.MultiChoice))
                   else _part(p) for p in asked.parts)


__all__ = [
    "answer_fields",
    "asked_questions",
    "cloze_field",
    "html_nodes",
    "inline_html",
    "regrade_fields",
    "shown_text",
    "variant_id",
    "variant_marker",
    "weights",
]
