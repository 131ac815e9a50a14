"""Stage 0 for answers: what students really write -> the grader's syntax, as text.

Applied to a student's answer (never to a key's value) before the answer type reads it. Only
text is rewritten here; nothing is evaluated. In order:

1. LaTeX (``$…$``, ``\\(…\\)``, ``\\frac{a}{b}``, ``\\dfrac``, ``\\tfrac``, ``\\sqrt{x}``,
   ``\\sqrt[n]{x}``, ``\\cdot``, ``\\times``, ``\\pi``, ``\\infty``, Greek letters, ``\\left(``,
   ``e^{-t}``, ``K_{P}``, ``7{,}5``, ``\\text{…}``). A braced form has one reading; ``\\sqrt11``
   (TeX reads ``\\sqrt{1}1``) is refused as ambiguous.
2. Notation: ``≈`` and ``→`` as ``=``; ``+-`` as ``±`` in lists; engineering ``j2`` as
   ``j*2``; ``np.exp``/``np.inf``; a trailing ``= 0`` of a polynomial.
3. Words (Portuguese and English), by answer type: numbers in words, none/all, infinity,
   ``tipo 1``, ``2 raízes``, ``K entre 0 e 20``, ``K maior que 7,5``, ``K positivo``; a remark
   in parentheses after a value (``7.5 (ganho crítico)``) is dropped and returned, so that the
   echo can show it as ignored.

:func:`prepare` returns the rewritten text and the remarks it dropped.
"""

from __future__ import annotations

import re
import unicodedata

from grader.parse.errors import error, show
from grader.parse.limits import DEFAULT_LIMITS
from grader.parse.vocabulary import CONSTANTS, FUNCTIONS, GREEK

__all__ = ["prepare", "latex"]

# --------------------------------------------------------------------------------------------
# 1. LaTeX

_GREEK_NAMES = {name for name in GREEK.values()} | {"varepsilon", "vartheta", "varphi"}
_LATEX_WORDS = {
    "cdot": "*", "times": "*", "ast": "*", "div": "/", "pm": "±", "mp": "±",
    "infty": "∞", "infinity": "∞", "le": "<=", "leq": "<=", "leqslant": "<=", "ge": ">=",
    "geq": ">=", "geqslant": ">=", "lt": "<", "gt": ">", "ne": "!=", "neq": "!=",
    "approx": "≈", "simeq": "≈", "cong": "≈", "sim": "≈", "equiv": "=", "to": "→",
    "rightarrow": "→", "longrightarrow": "→", "in": "∈", "cup": "∪", "cap": "∩",
    "setminus": "\\", "emptyset": "∅", "varnothing": "∅", "mid": "|", "vert": "|",
    "wedge": "∧", "land": "∧", "vee": "∨", "lor": "∨", "infin": "∞",
    "quad": " ", "qquad": " ", "displaystyle": "", "textstyle": "", "limits": "",
    "left": "", "right": "", "bigl": "", "bigr": "", "Bigl": "", "Bigr": "", "big": "",
    "Big": "", "middle": "",
    "exp": "exp", "sin": "sin", "cos": "cos", "tan": "tan", "ln": "ln", "log": "log",
    "arctan": "atan",
    "varepsilon": "epsilon", "vartheta": "theta", "varphi": "phi",
}
_TEXT_COMMANDS = {"text", "mathrm", "textrm", "mathit", "textit", "mathbf", "textbf", "operatorname",
                  "mbox", "rm", "mathsf", "boldsymbol", "bm"}
_LATEX_SIGNS = re.compile(r"\\[a-zA-Z,;:! {}]|\$|\\\(|\\\[|[\^_]\{|\{[,.]\}")
_FRAC = {"frac", "dfrac", "tfrac", "cfrac"}


def _looks_latex(text: str) -> bool:
    return bool(_LATEX_SIGNS.search(text))


def latex(text: str) -> str:
    """LaTeX math -> the grader's syntax (the text unchanged when it shows no LaTeX)."""
    if "\\" not in text and "$" not in text and "{" not in text:
        return text
    if not _looks_latex(text):
        return text
    t = text.strip()
    # delimiters
    for a, b in (("$$", "$$"), ("$", "$"), ("\\(", "\\)"), ("\\[", "\\]")):
        if t.startswith(a) and t.endswith(b) and len(t) >= len(a) + len(b):
            t = t[len(a):len(t) - len(b)]
            break
    t = t.replace("$", " ")
    t = t.replace("{,}", ",").replace("{.}", ".")
    out, _ = _tex(t, 0, None)
    return out


def _group(t: str, i: int, depth: int = 0) -> tuple[str, int]:
    """The argument at ``t[i:]``: a braced group (converted) or one token; and the index
    after it."""
    n = len(t)
    while i < n and t[i] == " ":
        i += 1
    if i >= n:
        raise error("incomplete", None)
    if t[i] == "{":
        inner, j = _tex(t, i + 1, "}", depth + 1)
        return inner, j
    if t[i] == "\\":
        m = re.compile(r"\\([a-zA-Z]+)").match(t, i)
        if m:
            word = m.group(1)
            rep = _command(word)
            return (rep if rep is not None else word), m.end()
        return t[i + 1:i + 2], i + 2
    return t[i], i + 1


def _command(word: str) -> str | None:
    if word in _LATEX_WORDS:
        return _LATEX_WORDS[word]
    if word in _GREEK_NAMES or word in ("Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi",
                                        "Sigma", "Phi", "Psi", "Omega"):
        return " " + word
    return None


def _tex(t: str, i: int, close: str | None, depth: int = 0) -> tuple[str, int]:
    if depth > DEFAULT_LIMITS.max_depth:
        raise error("too_deep", None, max=DEFAULT_LIMITS.max_depth)
    out: list[str] = []
    n = len(t)
    while i < n:
        c = t[i]
        if close is not None and c == close:
            return "".join(out), i + 1
        if c == "{":
            inner, i = _tex(t, i + 1, "}", depth + 1)
            out.append("(" + inner + ")")
            continue
        if c in "^_" and i + 1 < n:
            j = i + 1
            while j < n and t[j] == " ":
                j += 1
            if j < n and t[j] == "{":
                inner, i = _tex(t, j + 1, "}", depth + 1)
                if c == "^":
                    out.append("^(" + inner + ")")
                else:
                    out.append("_" + re.sub(r"[\s{}()]", "", inner))
                continue
            out.append(c)
            i += 1
            continue
        if c == "\\":
            m = re.compile(r"\\([a-zA-Z]+)\*?").match(t, i)
            if not m:
                nxt = t[i + 1:i + 2]
                if nxt in (" ", ",", ";", ":", "!", ">"):
                    out.append(" ")
                    i += 2
                elif nxt in ("{", "}"):
                    out.append("{" if nxt == "{" else "}")
                    i += 2
                elif nxt == "\\":
                    out.append("\n")
                    i += 2
                elif nxt == "%":
                    out.append("%")
                    i += 2
                else:
                    out.append(c)
                    i += 1
                continue
            word = m.group(1)
            i = m.end()
            if word in _FRAC:
                a, i = _group(t, i, depth + 1)
                b, i = _group(t, i, depth + 1)
                out.append("((" + a + ")/(" + b + "))")
            elif word == "sqrt":
                j = i
                while j < n and t[j] == " ":
                    j += 1
                index = None
                if j < n and t[j] == "[":
                    k = t.find("]", j)
                    if k < 0:
                        raise error("incomplete", None)
                    index, _ = _tex(t[j + 1:k], 0, None, depth + 1)
                    j = k + 1
                    while j < n and t[j] == " ":
                        j += 1
                if j < n and t[j] not in "{\\" and (j + 1 < n and t[j + 1].isalnum()
                                                      and t[j].isalnum()):
                    end = j
                    while end < n and t[end].isalnum():
                        end += 1
                    raise error("latex_ambiguous", None, text=show(t[i - 5:end]))
                arg, i = _group(t, j, depth + 1)
                if index is None:
                    out.append("sqrt(" + arg + ")")
                else:
                    out.append("(" + arg + ")^(1/(" + index + "))")
            elif word in _TEXT_COMMANDS:
                arg, i = _group(t, i, depth + 1)
                out.append(" " + arg + " ")
            elif word == "mathbb":
                arg, i = _group(t, i, depth + 1)
                out.append(" reals " if arg.strip() == "R" else " " + arg + " ")
            elif word in ("begin", "end"):
                _, i = _group(t, i, depth + 1)
                if word == "begin" and i < n and t[i] == "{":  # array column spec
                    _, i = _group(t, i, depth + 1)
                out.append("\n" if word == "end" else "")
            elif word in ("hline",):
                continue
            else:
                rep = _command(word)
                out.append(rep if rep is not None else "\\" + word)
                if rep and rep[-1].isalnum() and i < n and (t[i].isalnum() or t[i] == "\\"):
                    out.append(" ")
            continue
        out.append(c)
        i += 1
    if close is not None:
        raise error("missing_close", None, close="}", open="{", at=i)
    return "".join(out), i


# --------------------------------------------------------------------------------------------
# 2-3. notation and words

_NUM_WORDS = {
    "zero": 0, "nenhum": 0, "nenhuma": 0, "none": 0, "no": 0, "um": 1, "uma": 1, "one": 1,
    "dois": 2, "duas": 2, "two": 2, "tres": 3, "three": 3, "quatro": 4, "four": 4,
    "cinco": 5, "five": 5, "seis": 6, "six": 6, "sete": 7, "seven": 7, "oito": 8,
    "eight": 8, "nove": 9, "nine": 9, "dez": 10, "ten": 10, "onze": 11, "eleven": 11,
    "doze": 12, "twelve": 12, "vinte": 20, "twenty": 20,
}
_ORDINALS = {
    "primeira": 1, "primeiro": 1, "segunda": 2, "segundo": 2, "terceira": 3, "terceiro": 3,
    "quarta": 4, "quarto": 4, "quinta": 5, "quinto": 5, "first": 1, "second": 2, "third": 3,
    "fourth": 4, "fifth": 5,
}
_INF_WORDS = ("infinito", "infinita", "infinite", "infinity", "inf", "oo", "∞", "+∞",
              "unbounded", "ilimitado", "ilimitada")
_NONE_PHRASES = re.compile(
    r"(?:nenhum|nenhuma|none|no|zero|nao ha|nao tem|nao existem?|there are no|there is no"
    r"|there are none|there is none)"
    r"(?:\s+(?:zeros?|raizes|raiz|roots?|polos?|poles?))?(?:\s.*)?\Z")
_ALL_PHRASES = re.compile(
    r"(?:para\s+)?(?:todo|toda|todos|qualquer|all|any|every|for\s+all|for\s+every|for\s+any)"
    r"(?:\s+(?:o|os|real|reais|valor|valores|value|values|de|of))*\s+([A-Za-z_][A-Za-z0-9_]*)"
    r"(?:\s+(?:real|reais|reals?))?\s*(.*)\Z")
_REMARK = re.compile(r"^(.*\S)\s+\(([^()]*)\)\s*\Z", re.S)
_FULL_STOP = re.compile(r"(?:(?<=[^\W_])|(?<=[)\]}%∞²³]))\s*\.\s*\Z")
# numpy's printing of an array or a float (notebooks): array([-2.+0.j, -3.]) is -2, -3
_NUMPY_ARRAY = re.compile(r"\A\s*(?:np\.|numpy\.)?array\(\s*(\[.*\])\s*(?:,\s*dtype\s*=\s*\w+\s*)?\)\s*\Z",
                          re.S)
_BARE_POINT = re.compile(r"(?<=\d)\.(?![\d.])")


def _plain(text: str) -> str:
    """Lower case, accents off, spaces collapsed."""
    text = unicodedata.normalize("NFKC", text).casefold()
    text = "".join(c for c in unicodedata.normalize("NFD", text) if not unicodedata.combining(c))
    return re.sub(r"\s+", " ", text).strip()


def _is_remark(inner: str) -> bool:
    """A parenthesized text made of words (``ganho crítico``), not math."""
    words = ["".join(c for c in w if c.isalpha()) for w in re.findall(r"[^\W\d_]+", inner)]
    words = [w for w in words if w]
    if not words:
        return False
    if any(not w.isascii() for w in words):
        return True
    long = [w for w in words if len(w) >= 3 and w not in FUNCTIONS and w not in CONSTANTS
            and w not in ("pi", "oo", "inf")]
    return bool(long)


_CMP_WORDS = [
    (r"maior\s+(?:ou\s+igual\s+)?(?:que|a|do\s+que)", None),
    (r"menor\s+(?:ou\s+igual\s+)?(?:que|a|do\s+que)", None),
    (r"greater\s+than\s+or\s+equal\s+to", ">="), (r"less\s+than\s+or\s+equal\s+to", "<="),
    (r"greater\s+than", ">"), (r"less\s+than", "<"), (r"bigger\s+than", ">"),
    (r"smaller\s+than", "<"), (r"above", ">"), (r"below", "<"),
]


def _compare_words(t: str) -> str:
    def maior(m):
        return ">=" if "igual" in m.group() else ">"

    def menor(m):
        return "<=" if "igual" in m.group() else "<"
    t = re.sub(r"\bmaior\s+(?:ou\s+igual\s+)?(?:que|a|do\s+que)\b", maior, t, flags=re.I)
    t = re.sub(r"\bmenor\s+(?:ou\s+igual\s+)?(?:que|a|do\s+que)\b", menor, t, flags=re.I)
    for pat, op in _CMP_WORDS[2:]:
        t = re.sub(r"\b" + pat + r"\b", op, t, flags=re.I)
    return t


def _number_words(t: str) -> str:
    """Numbers in words inside a text (``zero``, ``vinte``, ``sete e meio``)."""
    def half(m):
        v = _NUM_WORDS.get(_plain(m.group(1)))
        return f"{v}.5" if v is not None else m.group()
    t = re.sub(r"\b([^\W\d_]+)\s+(?:e\s+meio|e\s+meia|and\s+a\s+half)\b", half, t, flags=re.I)

    def one(m):
        v = _NUM_WORDS.get(_plain(m.group()))
        if v is None or _plain(m.group()) in ("no", "none", "nenhum", "nenhuma", "um", "uma",
                                              "one"):
            return m.group()
        return str(v)
    return re.sub(r"(?<![\w\\])[^\W\d_]+(?![\w(])", one, t)


def _strip_names(parts: list[str]) -> list[str]:
    """Drop leading parts that are a bare name (``K``, ``K_cr``, ``ω``, ``s1``)."""
    while len(parts) > 1 and re.fullmatch(r"\s*[^\W\d][\w]*(?:\s*\(\s*[^\W\d]\w*\s*\))?\s*",
                                          parts[0]):
        parts = parts[1:]
    return parts


def prepare(text: str, lang: str, kind: str, variable: str | None = None
            ) -> tuple[str, list[str]]:
    """``text`` as the answer type ``kind`` reads it, and the remarks dropped from it."""
    if not isinstance(text, str) or len(text) > DEFAULT_LIMITS.max_length:
        return text, []  # the parser refuses it as too long
    t, remarks = _prepare(text, lang, kind, variable)
    return (t.strip() if t.strip() else text if t == text else t), remarks


def _prepare(text: str, lang: str, kind: str, variable: str | None
             ) -> tuple[str, list[str]]:
    remarks: list[str] = []
    t = latex(text)
    # Python's complex(a, b)
    t = re.sub(r"\bcomplex\(\s*([^(),;]+?)\s*[,;]\s*([^(),;]+?)\s*\)", r"(\1 + (\2)j)", t) \
        if "complex(" in t else t
    # numpy spellings
    if kind in ("list", "complex", "number") and "array" in t:
        t = _NUMPY_ARRAY.sub(r"\1", t)
    if kind in ("list", "complex", "number"):
        t = _BARE_POINT.sub("", t)  # -6. and 8.j as numpy prints them
    t = re.sub(r"\b(?:np|numpy|math|cmath|sympy|sp)\.(?=[A-Za-z])", "", t)
    t = t.replace("≃", "≈").replace("≅", "≈").replace("~=", "≈").replace("->", "→")
    # the full stop of a sentence (``K > 6.``, ``10/(s^2+3s+10).``): nothing follows it, so it
    # is no decimal point; ``7.`` is 7 either way
    t = _FULL_STOP.sub("", t)
    if kind in ("choice", "yesno", "table", "pair"):
        return t, remarks
    # a remark in parentheses after the value
    m = _REMARK.match(t)
    if m and kind == "integer" and re.fullmatch(r"\s*[+-]?[0-9]+\s*:?", m.group(1)):
        remarks.insert(0, m.group(2).strip())  # 2 (±j): a count, then what it counts
        t = m.group(1).rstrip(": ")
        m = None
    while m and _is_remark(m.group(2)):
        remarks.insert(0, m.group(2).strip())
        t = m.group(1)
        m = _REMARK.match(t)
    plain = _plain(t)
    if kind in ("number", "integer", "complex"):
        if kind == "integer":
            t = _integer_words(t, plain)
        elif kind == "number":
            if plain.rstrip(".") in _INF_WORDS or re.fullmatch(
                    r"(?:tende|tends|goes|vai|cresce|grows)\s+(?:a|ao|to|para|pro|para o)?\s*"
                    r"(?:o\s+)?(?:\+\s*)?(?:infinito|infinity|∞|oo|inf)", plain) or \
                    re.fullmatch(r"(?:.*\s)?(?:cresce|grows|increases)\s+(?:sem\s+limites?|"
                                 r"without\s+(?:a\s+)?(?:limit|bound))", plain):
                return "oo", remarks
            if plain.startswith("+") and plain[1:].strip() in _INF_WORDS:
                return "oo", remarks
            inf = _infinity_words(plain)
            if inf:
                return inf, remarks
            t = _number_words(t)
        if kind != "integer":  # a count is exact: "~2 raízes" hedges
            t = re.sub(r"^\s*(?:aproximadamente|aprox\.?|approximately|approx\.?|cerca\s+de|"
                       r"about|around|roughly|~)\s*", "", t, flags=re.I)
        t = re.sub(r"^(\s*[^\W\d]\w*\*?\s+)(?:vale|é|e igual a|é igual a|is|equals|is equal to)\s+",
                   r"\1= ", t, flags=re.I)
        t = re.sub(r"^\s*(?:é|vale|is|equals)\s+", "", t, flags=re.I)
        t = _engineering_j(t)
        t = _chain(t, lang, kind)
        return t, remarks
    if kind == "list":
        if _NONE_PHRASES.match(plain) or plain in ("vazio", "empty", "∅", "{}", "[]"):
            return "∅", remarks
        t = _engineering_j(t)
        t = re.sub(r"\+\s*-(?!\s*-)", "±", t)
        sep = "; " if lang == "pt" and (";" in t or not re.search(r",\s", t)) else ", "
        t = re.sub(r"\s+(?:e|and)\s+(?=[-+(0-9j√])", sep, t)
        # a name before each item: s = -2/3, s1 = -1, s_{1,2} = ...
        t = re.sub(r"(^|[,;\n])\s*[^\W\d][\w]*(?:,[0-9]+)*\s*(?:=|≈)(?![=<>])", r"\1", t)
        t = t.replace("≈", "=") if "≈" in t else t
        return t, remarks
    if kind == "polynomial":
        t = re.sub(r"=\s*0\s*\Z", "", t)
        t = re.sub(r"^\s*0\s*=", "", t)
        t = _engineering_j(t)
        return t, remarks
    if kind in ("tf", "expression"):
        return _engineering_j(t) if kind == "tf" else t, remarks
    if kind == "set":
        return _set_words(t, plain, lang, variable), remarks
    if kind == "assignments":
        if re.fullmatch(r"\s*\{.*\}\s*", t, flags=re.S):  # a Python dict
            t = re.sub(r"['\"]([^\W\d]\w*)['\"]\s*(?=:)", r"\1", t.strip()[1:-1])
        t = re.sub(r"(?<![\w<>!=])([^\W\d][\w]*)\s*:(?!=)", r"\1 =", t)

        # "Kp 12 Ki 8 Kd 3": each name followed by its value, nothing else
        pair = r"[^\W\d]\w*\s+[-+]?\d[\d.,]*"
        if re.fullmatch(r"\s*" + pair + r"(?:\s*[,;]?\s+" + pair + r")+\s*", t):
            t = re.sub(r"([^\W\d]\w*)\s+(?=[-+]?\d)", r"\1 = ", t)
        # Kp = 16 Kd = 3, Kp = 4 e Kd = 1,4: a separator before the next "name ="
        sep = "; " if lang == "pt" else ", "
        t = re.sub(r"\s+(?:e|and)\s+(?=[^\W\d]\w*\s*=(?!=))", sep, t)
        t = re.sub(r"(?<=[\w)])\s+(?=[^\W\d]\w*\s*=(?!=))", sep, t)
        # K_P = 4^2 = 16: a chain of values that agree
        c = r"(?:[^=;,\n]|(?<=\d),(?=\d))"
        t = re.sub(r"=(" + c + r"+?(?:=" + c + r"+?)+)(?=[;\n]|,(?!\d)|\Z)",
                   lambda mm: "= " + _agree(re.split(r"(?<![<>!])=", mm.group(1)), lang), t)
        return t, remarks
    return t, remarks


_INF_FILLER = {"o", "a", "ao", "para", "pro", "pra", "the", "to", "erro", "error", "e", "ess",
               "e_ss", "tende", "tends", "goes", "vai", "cresce", "grows", "it", "is", "it's",
               "positivo", "positive", "mais", "plus", "+", "=", "em", "regime", "vale", "igual",
               "equals", "de", "do", "da", "estado", "estacionario", "steady", "state",
               "value", "valor", "infinitamente", "towards", "toward", "rumo", "ate"}
_INF_CORE = {"infinito", "infinita", "infinite", "infinity", "inf", "oo", "∞", "+∞"}
_INF_NEG = {"menos", "minus", "negativo", "negative", "-", "-∞", "-oo", "-inf", "-infinito",
            "-infinity"}


def _infinity_words(plain: str) -> str | None:
    """``o erro tende ao infinito``, ``infinito positivo``, ``menos infinito``: ``oo`` or
    ``-oo`` when the words say nothing else; else None."""
    words = re.findall(r"[+-]?[^\s:;,.!]+", plain)
    if not any(w.lstrip("+-") in _INF_CORE for w in words):
        return None
    neg = any(w in _INF_NEG for w in words)
    rest = [w for w in words if w not in _INF_FILLER and w.lstrip("+-") not in _INF_CORE
            and w not in _INF_NEG]
    if rest:
        return None
    return "-oo" if neg else "oo"


def _engineering_j(t: str) -> str:
    """``j2`` -> ``j*2`` (the engineers' way of writing 2j)."""
    return re.sub(r"(?<![\w.])([jiJ])(?=\s?[0-9√(])", r"\1*", t) if re.search(
        r"(?<![\w.])[jiJ]\s?[0-9√]", t) else t


def _integer_words(t: str, plain: str) -> str:
    """A count, a type or an order written with words: ``duas raízes``, ``tipo 1``,
    ``3ª ordem``, ``third order``, ``não há raízes no SPD``."""
    if _NONE_PHRASES.match(plain) or re.match(r"nao (?:ha|tem|existe|existem)\b", plain) or \
            re.match(r"(?:there are|there is) no\b", plain):
        return "0"
    if re.search(r"\b(?:ou|or|nem|nor|talvez|maybe|perhaps|sei|know|ate|to|a)\b", plain) and \
            len(re.findall(r"[0-9]+|\b(?:" + "|".join(_NUM_WORDS) + r")\b", plain)) > 1:
        return t  # "2 ou 3", "de 1 a 2": more than one count
    if re.search(r"\b(?:ou|or|talvez|maybe|perhaps|sei|know|aprox\w*|approx\w*|about|around|"
                 r"roughly|cerca)\b|[~≈]", plain):
        return t  # a count is exact: "~2", "cerca de 2" hedge
    words = plain.split(" ")
    drop = {"tipo", "type", "sistema", "system", "do", "de", "of", "a", "o", "um", "uma",
            "order", "ordem", "is", "e", "it", "its", "são", "sao", "ha", "há"}
    # a leading number (in digits or words) followed by words
    m = re.match(r"\s*([+-]?[0-9]+(?:[.,]0+)?)\s*(?:ª|º|a|o|st|nd|rd|th)?(?:\s+[^\W\d].*|\s*:.*)?\Z",
                 plain)
    if m and not re.fullmatch(r"\s*[+-]?[0-9]+(?:[.,][0-9]+)?\s*", plain) and \
            len(re.findall(r"[0-9]+", plain)) == 1:
        return m.group(1)
    first = re.split(r"[\s:]", plain, 1)[0]
    if first in _NUM_WORDS and len(words) > 1 and first not in ("no", "one", "um", "uma"):
        return str(_NUM_WORDS[first])
    if first in _NUM_WORDS and len(words) == 1:
        return str(_NUM_WORDS[first])
    if first in _ORDINALS:
        return str(_ORDINALS[first])
    # one count among words: "há duas raízes no SPD", "são 2", "one root", "uma raiz"
    if not re.search(r"\b(?:nao|not|nem|nor|ou|or)\b", plain):
        tokens = re.findall(r"[0-9]+(?:[.,][0-9]+)?|[^\W\d_]+", plain)
        found = [tok for tok in tokens if tok[0].isdigit() or
                 (tok in _NUM_WORDS and tok not in ("no", "none", "um", "uma", "one"))
                 or tok in _ORDINALS]
        if not found:
            found = [tok for tok in tokens if tok in ("um", "uma", "one")][:1]
        vals = {str(_NUM_WORDS.get(tok, _ORDINALS.get(tok, tok))) for tok in found}
        # one value, however often it is said ("2 trocas de sinal, logo 2 raízes"); no math
        # (a hyphen inside a word, "half-plane", is none)
        digits = [tok for tok in found if tok[0].isdigit()]
        if len(vals) == 1 and (len(digits) <= 1 or re.search(r"[^\W\d_]{2}", plain)) and \
                not re.search(r"[+*/^=<>√()]|(?<![^\W\d])-|-(?![^\W\d])", plain):
            return vals.pop()
    # a count, then its justification: "3, since the PID adds a pole at s = 0"
    lead = re.match(r"\s*([+-]?[0-9]+)\s*[,;:–—]\s+(?=[^\W\d])", plain)
    if lead:
        return lead.group(1)
    roman = re.fullmatch(r"(?:(?:o\s+)?sistema\s+(?:e\s+)?(?:do\s+|de\s+)?|(?:the\s+)?system\s+(?:is\s+)?(?:of\s+)?)?"
                         r"(?:tipo|type)\s+(i{1,3})", plain)
    if roman:
        return str(len(roman.group(1)))
    # "tipo 1", "type two", "sistema do tipo um"
    rest = [w for w in words if w not in drop or w in ("um", "uma")]
    kw = {"tipo", "type", "ordem", "order"}
    if any(w in kw for w in words) and rest:
        for w in reversed(words):
            if re.fullmatch(r"[0-9]+", w):
                return w
            if w in _NUM_WORDS and w not in ("no", "none"):
                return str(_NUM_WORDS[w])
            if w in _ORDINALS:
                return str(_ORDINALS[w])
    return t


def _chain(t: str, lang: str, kind: str) -> str:
    """``K = 7,5``, ``K ≈ 7,5``, ``≈ 1,66``, ``\\frac{15}{2} = 7,5``: the name dropped; of a
    chain of values, the first (they are checked to agree by the caller's reading)."""
    if not any(c in t for c in "=≈→"):
        return t
    parts = re.split(r"(?<![<>!=])(?:=|≈|→)(?![=<>])", t)
    parts = [x for x in parts]
    if parts and not parts[0].strip():
        parts = parts[1:]
    parts = _strip_names(parts)
    parts = [x for x in parts if x.strip()]
    if not parts:
        return t
    if len(parts) == 1:
        return parts[0]
    return _agree(parts, lang)


def _agree(parts: list[str], lang: str) -> str:
    """The first of values that agree (exact ones exactly, decimals to their digits); else
    the ``ambiguous_chain`` error."""
    if len(parts) > 6:
        raise error("ambiguous_chain", None, text=show(" = ".join(p.strip() for p in parts), 40))
    from grader.parse.expressions import parse_expr  # the safe parser; no eval
    import sympy
    values = []
    for x in parts:
        try:
            v = parse_expr(x, names=set(), lang=lang)
            z = complex(sympy.N(v, 15))
        except Exception:
            # words before a value ("ganho crítico = 7,5"): the value; a value then words that
            # end in "= 0" ("3, since ... at s = 0"): not a chain of values
            if len(values) == 0 and not re.search(r"\d", parts[0]):
                return parts[-1]
            return parts[0]
        values.append((x, z))
    first = values[0][1]
    for x, z in values[1:]:
        digits = re.findall(r"[0-9]+(?:[.,]([0-9]+))?", x)
        dec = max((len(d) for d in digits if d), default=0)
        tol = max(0.5 * 10 ** -dec * 1.0001, 1e-9 * abs(first)) if dec else 1e-9 * max(1, abs(first))
        sig = abs(z - first)
        if sig > tol and sig > 1e-3 * abs(first):
            raise error("ambiguous_chain", None, text=show(" = ".join(p.strip() for p in parts), 40))
    return values[0][0]


_SET_FILLER = {"estavel", "stable", "para", "for", "when", "quando", "se", "if", "o", "sistema",
               "e", "the", "system", "is", "it", "malha", "fechada", "closed", "loop",
               "closed-loop", "em", "in", "com", "with", "only", "somente", "apenas", "so", "so:"}


def _set_words(t: str, plain: str, lang: str, variable: str | None) -> str:
    """Sets in words: ``todo K`` / ``all K`` (every real), ``K positivo``, ``K entre 0 e 20``,
    ``K maior que 7,5``, ``para todo K > 0``."""
    var = variable or "K"
    if _no_value(plain, var):
        return "∅"
    m = _ALL_PHRASES.match(plain)
    if m and m.group(1).lower() == var.lower():
        rest = m.group(2).strip()
        if not rest:
            return "reals"
        # keep the condition as typed (from the variable on)
        k = re.search(r"\b" + re.escape(m.group(1)) + r"\b", t, flags=re.I)
        if k:
            t = t[k.start():]
            t = re.sub(r"^\s*" + re.escape(m.group(1)) + r"(?:\s+(?:real|reais|reals?))?\b",
                       var, t, flags=re.I)
    if re.fullmatch(r"(?:todos os|all|any|qualquer|todo|every|for all|para todo)"
                    r"(?: (?:valores|numeros|reais|values|real|numbers|real numbers))*", plain):
        return "reals"
    if re.fullmatch(re.escape(var.lower()) + r"\s+(?:qualquer|arbitrario|any|arbitrary|real)",
                    plain):
        return "reals"
    t = re.sub(r"^\s*(?:entre|between)\b", var + " entre", t, flags=re.I)
    # words before the condition: "estável para K > 7,5", "K deve ser maior que 7,5"
    k = re.search(r"(?<![\w])" + re.escape(var) + r"(?![\w])", t)
    if k and k.start() > 0 and set(_plain(t[:k.start()]).replace(",", " ").split()) <= _SET_FILLER:
        t = t[k.start():]
    t = re.sub(r"^(\s*" + re.escape(var) + r"\s+)(?:deve\s+ser|tem\s+que\s+ser|precisa\s+ser|"
               r"must\s+be|should\s+be|has\s+to\s+be|é|is)\s+", r"\1", t, flags=re.I)
    t = _compare_words(t)
    t = re.sub(r"\b(?:positivo|positiva|positive)\b", "> 0", t, flags=re.I)
    t = re.sub(r"\b(?:negativo|negativa|negative)\b", "< 0", t, flags=re.I)
    t = re.sub(r"\b(?:nao negativo|não negativo|non-negative|nonnegative)\b", ">= 0", t, flags=re.I)
    t = _number_words(t)
    # K entre a e b / K between a and b
    t = re.sub(r"\b([^\W\d]\w*)\s+(?:entre|between|from)\s+(.+?)\s+(?:e|and|to|a)\s+(.+)\Z",
               lambda mm: f"{mm.group(2)} < {mm.group(1)} < {mm.group(3)}", t, flags=re.S)
    # "K > 0 e < 20": the variable again after e/and
    t = re.sub(r"(\b(?:e|and|ou|or)\s+)(?=(?:<=|>=|<|>)\s*)", r"\1" + var + " ", t)
    # a bound given twice, "0 < K < 15/2 = 7,5": one value when the two agree
    if "=" in t or "≈" in t:
        # and "K > K_cr = 7,5": a bound's name before its value
        t = re.sub(r"(?<![\w])(?!" + re.escape(var) + r"(?![\w]))[^\W\d]\w*\s*(?:=|≈)\s*(?="
                   + _NUMBER + r")", "", t)
        t = _BOUND_CHAIN.sub(lambda mm: _agree([mm.group(1), mm.group(2)], lang), t)
    return t


_NO_VALUE = re.compile(
    r"(?:nenhum|nenhuma|none|no|nao (?:ha|existe|tem)|there (?:is|are) no|conjunto vazio"
    r"|empty set)(?:\s+(?:valor|valores|value|values)(?:\s+(?:de|of))?)?(?:\s+(\S+))?"
    r"(?:\s[^\d<>=≤≥]*)?\Z")


def _no_value(plain: str, var: str) -> bool:
    """``no K``, ``nenhum valor de K``, ``não existe K``, ``none``: the empty set (words only;
    the variable, when named, is the question's)."""
    m = _NO_VALUE.match(plain)
    return bool(m) and (m.group(1) is None or m.group(1).strip(".,;:") == var.lower())


# two numbers joined by "=" or "≈" (no name, no comparison between them)
_NUMBER = r"[0-9(√][0-9.,/*()√ ^]*?[0-9)]|[0-9]"
_BOUND_CHAIN = re.compile(r"(" + _NUMBER + r")\s*(?:=|≈)\s*(" + _NUMBER + r")(?=\s*(?:[<>≤≥)\]]|\Z))")
