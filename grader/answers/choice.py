"""choice: one option among the spec's ``options`` (ids with labels in pt/en), answered by its
id (``b``, ``(b)``, ``opção b``) or its label in any language. An unknown option is unreadable,
not wrong. Asked in Moodle as a MULTICHOICE field.
"""

from __future__ import annotations

import re
import unicodedata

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


_HEDGES = frozenset({"talvez", "depende", "depends", "depend", "maybe", "perhaps", "acho",
                     "provavelmente", "probably", "possivelmente", "possibly", "sei", "know",
                     "idea", "ideia", "sure", "certeza", "unsure", "guess"})
_NEGATIONS = frozenset({"nao", "not", "isnt", "nem", "nunca", "never", "neither", "nor"})
_OR = frozenset({"ou", "or"})
_AND = frozenset({"e", "and"})
#: words that carry nothing in an answer ("O sistema é marginalmente estável")
_FILLERS = frozenset({"o", "a", "os", "as", "the", "is", "it", "its", "é", "sistema", "system",
                      "malha", "fechada", "closed", "loop", "resposta", "answer", "um", "uma",
                      "an", "ele", "ela", "this", "este", "esta", "isso", "that", "sao", "are",
                      "final", "logo", "portanto", "so", "hence", "therefore"})
_NONE_WORDS = frozenset({"nenhum", "nenhuma", "none", "no", "sem", "nothing", "nada"})
#: spelled-out names of the controllers
_PHRASES = (
    (("proporcional", "integral", "derivativo"), "pid"),
    (("proportional", "integral", "derivative"), "pid"),
    (("proporcional", "derivativo"), "pd"), (("proportional", "derivative"), "pd"),
    (("proporcional", "integral"), "pi"), (("proportional", "integral"), "pi"),
)
_ROMAN = {"1": "i", "2": "ii", "3": "iii", "4": "iv"}
_ID_PREFIX = re.compile(r"(?:(?:opcao|option|alternativa|alternative|letra|letter|item|"
                        r"resposta|answer)\s*)?[(\[]?\s*([^\s()\[\]]+?)\s*[)\].:]?")


def _strip_latex(text: str) -> str:
    """``\\text{caso II}`` -> ``caso II`` (a label typed in a LaTeX field)."""
    text = re.sub(r"\\(?:text|mathrm|textrm|textbf|mbox|operatorname)\s*\{([^{}]*)\}", r"\1", text)
    return text.replace("\\,", " ").replace("\\ ", " ")


def _tokens(text: str) -> list[str]:
    """The words of an answer: case-folded, accents off except on "é" (a verb, not "e", and),
    underscores off (``d_u`` is ``du``), Roman numerals after caso/case (``caso 2`` is
    ``caso ii``), controllers spelled out as their letters."""
    text = unicodedata.normalize("NFKC", text).casefold()
    text = text.replace("é", "\x01")
    text = "".join(c for c in unicodedata.normalize("NFD", text) if not unicodedata.combining(c))
    text = text.replace("\x01", "é").replace("_", "").replace("'", "")
    text = re.sub(r";(?=\s*\S)", " / ", text)  # "dy; du_dy" names two options, as "dy/du_dy"
    toks = re.findall(r"[a-z0-9é]+|/", text)
    out: list[str] = []
    for t in toks:
        if t.isdigit() and t in _ROMAN and out and out[-1] in ("caso", "case", "especial",
                                                               "special"):
            t = _ROMAN[t]
        out.append(t)
    for words_, letters in _PHRASES:
        n = len(words_)
        k = 0
        while k + n <= len(out):
            if tuple(out[k:k + n]) == words_:
                out[k:k + n] = [letters]
            k += 1
    return out


def _content(toks) -> frozenset:
    return frozenset(t for t in toks if t not in _FILLERS and t != "/")


class Choice(AnswerType):
    name = "choice"
    schema = Schema(keys={"options": None}, check=_check_options)

    def setup(self, p):
        options = p.spec["options"]
        items = list(options.items()) if isinstance(options, dict) else \
            [(o["id"], o.get("label")) for o in options]
        p.opts["options"] = [(oid, label) for oid, label in items]
        table: dict[str, set] = {}
        forms: dict[str, list] = {}
        for oid, label in items:
            texts = {oid}
            labels = [label] if isinstance(label, str) else list((label or {}).values())
            texts |= set(labels)
            for form in texts:
                w = words(form)
                if w:
                    table.setdefault(w, set()).add(oid)
                toks = _tokens(form)
                if toks:
                    table.setdefault(" ".join(toks), set()).add(oid)
                    # an id is named alone or first ("(b) …"), never inside; a label is
                    # found inside a sentence, also one that is its option's id ("unstable")
                    is_label = form != oid or form in labels
                    if is_label:
                        forms.setdefault(oid, []).append(_content(toks))
                    # "caso especial II (linha de zeros)": its parts are forms too
                    for part in re.split(r"[()]", form) if is_label else ():
                        pt = _content(_tokens(part))
                        if pt and pt not in forms[oid]:
                            forms[oid].append(pt)
        p.opts["table"] = table
        p.opts["forms"] = forms
        p.opts["ids"] = {oid.casefold(): oid for oid, _ in items}

    def expected_value(self, raw, p):
        return raw

    def _exact(self, text, p):
        """The options an answer names as a whole (an id, a label, ``(b)``, ``opção b``)."""
        table = p.opts["table"]
        w = words(text)
        found = table.get(w)
        if found is None:
            toks = _tokens(text)
            found = table.get(" ".join(toks)) if toks else None
        if found is None:
            m = _ID_PREFIX.fullmatch(w)
            if m:
                found = table.get(m.group(1))
        return found

    def _fragment(self, toks, p):
        """Options whose label holds every word of the answer (``caso II``, ``linha de
        zeros``), or whose label the answer holds whole (``O sistema é marginalmente
        estável``), the longest such label winning."""
        content = _content(toks)
        if not content:
            return set()
        forms = p.opts["forms"]
        whole = {oid for oid, fs in forms.items() if content in fs}
        if len(whole) == 1:  # "the system is stable": the label "stable", not "marginally stable"
            return whole
        inside = {oid for oid, fs in forms.items()
                  if any(content <= f for f in fs)}
        if inside:
            return inside
        best, size = set(), 0
        for oid, fs in forms.items():
            for f in fs:
                if f and f <= content:
                    if len(f) > size:
                        best, size = {oid}, len(f)
                    elif len(f) == size:
                        best.add(oid)
        # a label held whole must not be a part of a longer one held too ("estável" in
        # "marginalmente estável" is the marginal option)
        return best

    def read(self, text, p, lang):
        if len(text) > MAX_WORDS:
            raise Unreadable("too-long")
        text = _strip_latex(text)
        w = words(text)
        if not w:
            raise Unreadable("empty")
        options = self._options_text(p, lang)
        if "?" in text:
            raise Unreadable("choice-ambiguous", options=options)
        found = self._exact(text, p)
        if found is not None and len(found) == 1:
            return next(iter(found))
        toks = _tokens(text)
        if any(t in _HEDGES for t in toks):
            raise Unreadable("choice-ambiguous", options=options)
        # two options joined by "ou", "e", "/", ","
        parts = [[]]
        for t in toks:
            if t in _OR or t in _AND or t == "/":
                parts.append([])
            else:
                parts[-1].append(t)
        if len(parts) > 1:
            named = []
            for part in parts:
                hit = self._exact(" ".join(part), p) or self._fragment(part, p)
                if hit and len(hit) == 1:
                    named.append(next(iter(hit)))
            if len(set(named)) > 1 or (any(t in _OR for t in toks) and named):
                raise Unreadable("choice-ambiguous", options=options)
        if any(t in _NEGATIONS for t in toks) and not found:
            raise Unreadable("choice-ambiguous", options=options)
        # "(b) unstable", "b - unstable", "c) caso especial II: ...": an id, then words
        m = re.match(r"\s*[(\[]?\s*([A-Za-z0-9_]+)\s*[)\]:.\-–]\s*(.+)", text, re.S)
        if m and m.group(1).casefold() in p.opts["ids"]:
            oid = p.opts["ids"][m.group(1).casefold()]
            rest = self._exact(m.group(2), p) or self._fragment(_tokens(m.group(2)), p) \
                or self._fragment(_tokens(re.split(r"[(:;,]", m.group(2))[0]), p)
            if rest and oid not in rest:
                raise Unreadable("choice-ambiguous", options=options)
            return oid
        hit = self._fragment(toks, p)
        if len(hit) != 1:
            first = text.split("(")[0]  # "Case II (row of zeros at s^1)"
            hit = self._exact(first, p) or self._fragment(_tokens(first), p)
        if (not hit or len(hit) != 1) and toks and toks[0] in _NONE_WORDS:
            nones = {oid for oid, fs in p.opts["forms"].items()
                     if any(f and f <= _NONE_WORDS for f in fs)}
            if len(nones) == 1:
                hit = nones
        if not hit or len(hit) != 1:
            raise Unreadable("choice-unknown", options=options)
        return next(iter(hit))

    def _options_text(self, p, lang) -> str:
        """The options as the student was shown them, in their language: ``a (estável), b
        (marginalmente estável) …``."""
        shown = []
        for oid, label in p.opts["options"]:
            text = M.pick(label, lang) if label else None
            shown.append(f"{oid} ({text})" if text and words(text) != words(oid) else oid)
        return "; ".join(shown)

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
        return asking.Asked((asking.choice_field(options, lang),), True)
