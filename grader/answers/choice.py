"""choice: one option among the spec's ``options`` (ids with labels in pt/en), answered by its
id (``b``, ``(b)``, ``opção b``) or its label in any language. An unknown option is unreadable,
not wrong. Asked in Moodle as a MULTICHOICE field.
"""

from __future__ import annotations

import re

from grader import messages as M
from grader.answers import asking
from grader.answers.base import MAX_WORDS, AnswerType, Unreadable, ok, wrong
from grader.answers.reading import words
from grader.spec import Schema, fail

__all__ = ["Choice"]


def _check_options(spec) -> None:
    options = spec.get("options")
    if isinstance(options, dict):
        items = list(options.items())
    elif isinstance(options, list):
        items = []
        for opt in options:
            if not isinstance(opt, dict) or "id" not in opt:
                fail(spec, "each option must be an object with an 'id' (and a 'label')")
            items.append((opt["id"], opt.get("label")))
    else:
        fail(spec, "'options' is missing (a list of {id, label} or an object id -> label)")
    if not items:
        fail(spec, "'options' is empty")
    ids = set()
    for oid, label in items:
        if not isinstance(oid, str) or not oid.strip():
            fail(spec, f"option id {oid!r} must be a non-empty string")
        if oid in ids:
            fail(spec, f"option id {oid!r} appears twice")
        ids.add(oid)
        if label is not None and not isinstance(label, str) and not (
                isinstance(label, dict) and all(isinstance(v, str) for v in label.values())):
            fail(spec, f"option {oid!r}: 'label' must be a string or an object language -> text")
    for label, value in [("expected", spec.get("expected"))] + [
            (f"mistakes[{i}].expected", m.get("expected"))
            for i, m in enumerate(spec.get("mistakes", []) or []) if isinstance(m, dict)]:
        if isinstance(value, str) and value not in ids:
            fail(spec, f"{label} {value!r} is not an option id ({', '.join(sorted(ids))})")


class Choice(AnswerType):
    name = "choice"
    schema = Schema(keys={"options": None}, check=_check_options)

    def setup(self, p):
        options = p.spec["options"]
        items = list(options.items()) if isinstance(options, dict) else \
            [(o["id"], o.get("label")) for o in options]
        p.opts["options"] = [(oid, label) for oid, label in items]
        table: dict[str, set] = {}
        for oid, label in items:
            forms = {oid}
            labels = [label] if isinstance(label, str) else list((label or {}).values())
            forms |= set(labels)
            for form in forms:
                w = words(form)
                if w:
                    table.setdefault(w, set()).add(oid)
        p.opts["table"] = table

    def expected_value(self, raw, p):
        return raw

    def read(self, text, p, lang):
        if len(text) > MAX_WORDS:
            raise Unreadable("too-long")
        w = words(text)
        if not w:
            raise Unreadable("empty")
        found = p.opts["table"].get(w)
        if found is None:
            m = re.fullmatch(r"(?:(?:opcao|option|alternativa|letra|item|resposta|answer)\s*)?"
                             r"[(\[]?\s*([^\s()\[\]]+?)\s*[)\].:]?", w)
            if m:
                found = p.opts["table"].get(m.group(1))
        if found is None:  # "(b) unstable", "b - unstable": an id and its label, agreeing
            m = re.fullmatch(r"[(\[]?\s*([^\s()\[\]]+?)\s*[)\].:\-–]\s*(.+)", w)
            if m:
                ids, labels = p.opts["table"].get(m.group(1)), p.opts["table"].get(m.group(2))
                if ids and labels:
                    found = ids & labels
        if not found or len(found) != 1:
            ids = [oid for oid, _ in p.opts["options"]]
            raise Unreadable("choice-unknown", options=ids)
        return next(iter(found))

    def judge(self, value, target, p):
        return ok() if value == target else wrong()

    def show(self, value, p, lang):
        label = dict(p.opts["options"]).get(value)
        text = M.pick(label, lang)
        return f"({value}) {text}" if text and text != value else value

    def example(self, lang, options=()):
        return self.texts.text("example", lang, options='" | "'.join(options) if options else "...")

    def moodle(self, spec, lang):
        options = []
        for opt in spec.get("options", []):
            oid = opt.get("id") if isinstance(opt, dict) else str(opt)
            label = opt.get("label") if isinstance(opt, dict) else None
            text = M.pick(label, lang) if label else oid
            options.append((text, oid == spec.get("expected"), ""))
        if not options:
            return asking.as_text(spec, lang)
        return asking.Asked((asking.MultiChoice(tuple(options)),), True)
