"""Safe, bounded parsing of the math that students and instructors type.

Nothing here evaluates text: no ``eval``/``exec``, no ``sympify`` or SymPy's own string parser,
no ``lambdify``. The text goes through four stages:

1. normalization: NUL, bidi and control characters are refused; superscripts become powers
   (``s²`` -> ``s^(2)``), subscripts become ``_`` (``K₁`` -> ``K_1``); pasted symbols are mapped
   (``−`` ``·`` ``×`` ``÷`` ``≤`` ``≥`` ``≠`` ...); the rest goes through NFKC (full-width forms,
   non-breaking spaces);
2. a strict regular-expression tokenizer (ASCII digits and letters, Greek letters, a fixed set of
   operators), which also checks the length, the token count, bracket depth and literal size;
3. a recursive-descent parser building a small tree of tuples of our own, with limits on depth
   and size;
4. a bound analysis of that tree (exponents, degrees, digits of numeric powers and roots), and
   only then a conversion to SymPy through an allow-list of node kinds.

Numbers are made exact from their digit strings (``7.5`` -> ``Rational(15, 2)``).

Grammar of one expression (highest binding last)::

    sum      := ['±'] term (('+' | '-' | '±') term)*
    term     := unary (('*' | '/') unary)*
    unary    := ('+' | '-') unary | implicit
    implicit := power power*                 juxtaposition: 2s, 2 s, s(s+1), (s+1)(s+2)
    power    := postfix [('^' | '**') exponent]      right-associative
    exponent := ('+' | '-') exponent | power
    postfix  := atom '%'*
    atom     := number | name | function '(' args ')' | '(' sum ')' | '[' sum ']' | '√' atom | '∞'

Juxtaposition binds tighter than ``*`` and ``/``, as in handwriting: ``1/2s`` is ``1/(2s)`` and
``K/s(s+1)`` is ``K/(s(s+1))``. A number cannot be the right factor of a juxtaposition
(``2 3``, ``s 2`` and ``(s+1)2`` are refused rather than guessed).
"""

from __future__ import annotations

import functools
import keyword
import math
import re
import unicodedata
from dataclasses import dataclass
from fractions import Fraction
from typing import Iterable, Mapping

import sympy
from sympy import S

__all__ = [
    "ParseError",
    "Limits",
    "DEFAULT_LIMITS",
    "Relation",
    "Span",
    "RealSet",
    "parse_expr",
    "parse_relation",
    "parse_set",
    "parse_list",
    "parse_assignments",
    "parse_table",
    "FUNCTIONS",
    "RESERVED_NAMES",
    "is_valid_name",
]


# --------------------------------------------------------------------------------------------
# Limits and errors
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Limits:
    """Bounds checked on the text, the tokens and the tree before SymPy builds anything."""

    max_length: int = 2000  # characters of the raw text
    max_tokens: int = 1000  # tokens of the whole text
    max_depth: int = 60  # nesting: brackets, unary signs, exponents, calls
    max_nodes: int = 600  # tree nodes of one expression (one item of a list or table)
    max_literal_digits: int = 40  # significant digits of one number literal
    max_literal_exponent: int = 100  # |n| in a literal such as 1e-3 or 2.5E+n
    max_exponent: int = 64  # |n| in b^n when b contains a variable
    max_degree: int = 256  # polynomial degree after products and powers
    max_power_digits: int = 1000  # digits of a numeric power such as 2^300 (also exp(x))
    max_root_digits: int = 100  # digits under all the roots (sqrt(n), n^(1/3)) of an expression
    max_rootof_degree: int = 16  # degree of the polynomial in CRootOf(poly, k)
    max_items: int = 200  # items of a list, points of a set, cells of a table, assignments


DEFAULT_LIMITS = Limits()


class ParseError(ValueError):
    """Input that cannot be read. ``message`` is one line in English, ``note`` a stable code:
    ``unparsable``, ``too-long``, ``too-deep``, ``too-large``, ``exponent-too-large``,
    ``literal-too-large``, ``unknown-name``, ``unknown-function`` or ``empty``; ``position`` is
    the 0-based index of the offending character in the original text (or None)."""

    def __init__(self, message: str, note: str = "unparsable", position: int | None = None,
                 message_pt: str | None = None):
        super().__init__(message)
        self.message = message
        self.note = note
        self.position = position
        self.message_pt = message_pt

    def message_in(self, lang: str) -> str:
        """The message in Portuguese (``"pt"``) or English (anything else)."""
        if str(lang).lower().startswith("pt") and self.message_pt:
            return self.message_pt
        return self.message

    def __reduce__(self):  # keep note/position across process boundaries (sandbox workers)
        return (ParseError, (self.message, self.note, self.position, self.message_pt))

    def __repr__(self) -> str:
        return f"ParseError({self.message!r}, note={self.note!r}, position={self.position!r})"


# key -> (note, English, Portuguese)
_MESSAGES: dict[str, tuple[str, str, str]] = {
    "empty": ("empty", "the answer is empty", "a resposta está vazia"),
    "too_long": ("too-long", "the answer is too long ({n} characters; at most {max})",
                 "a resposta é longa demais ({n} caracteres; no máximo {max})"),
    "too_many_tokens": ("too-long", "the answer has too many symbols (more than {max})",
                        "a resposta tem símbolos demais (mais de {max})"),
    "too_deep": ("too-deep", "the expression is nested too deeply (more than {max} levels)",
                 "a expressão está aninhada demais (mais de {max} níveis)"),
    "too_large": ("too-large", "the expression is too large (more than {max} parts)",
                  "a expressão é grande demais (mais de {max} partes)"),
    "degree_too_large": ("too-large", "the degree of the expression is too large (above {max})",
                         "o grau da expressão é grande demais (acima de {max})"),
    "too_many_items": ("too-large", "too many items (at most {max})",
                       "itens demais (no máximo {max})"),
    "exp_too_large": ("exponent-too-large",
                      "the exponent is too large (at most {max} on an expression with variables)",
                      "o expoente é grande demais (no máximo {max} numa expressão com variáveis)"),
    "power_too_large": ("exponent-too-large",
                        "this power is too large (its value would have more than {max} digits)",
                        "esta potência é grande demais (o valor teria mais de {max} dígitos)"),
    "root_too_large": ("too-large",
                       "the numbers under roots are too large (more than {max} digits in all)",
                       "os números sob raízes são grandes demais (mais de {max} dígitos no total)"),
    "literal_too_large": ("literal-too-large",
                          "the number '{text}' has too many digits (at most {max})",
                          "o número '{text}' tem dígitos demais (no máximo {max})"),
    "literal_exp_too_large": ("literal-too-large",
                              "the power of ten in '{text}' is too large (at most {max})",
                              "a potência de dez em '{text}' é grande demais (no máximo {max})"),
    "nul": ("unparsable", "the answer contains a NUL character",
            "a resposta contém um caractere NUL"),
    "bidi": ("unparsable",
             "the answer contains an invisible text-direction control character (U+{code})",
             "a resposta contém um caractere invisível de controle de direção do texto (U+{code})"),
    "control": ("unparsable", "the answer contains a control character (U+{code})",
                "a resposta contém um caractere de controle (U+{code})"),
    "bad_char": ("unparsable", "unexpected character '{ch}'", "caractere inesperado '{ch}'"),
    "quote": ("unparsable", "quotes are not allowed: write the math without them",
              "aspas não são permitidas: escreva a expressão sem elas"),
    "factorial": ("unparsable", "'!' is not allowed (factorials are not accepted)",
                  "'!' não é permitido (fatoriais não são aceitos)"),
    "dot": ("unparsable", "unexpected '.' (a decimal point needs digits on both sides)",
            "'.' inesperado (um ponto decimal precisa de dígitos dos dois lados)"),
    "vulgar_fraction": ("unparsable", "write fractions with '/', e.g. 1/2 instead of '{ch}'",
                        "escreva frações com '/', por exemplo 1/2 em vez de '{ch}'"),
    "underscore_start": ("unparsable", "a name must start with a letter",
                         "um nome deve começar com uma letra"),
    "dunder": ("unparsable", "names cannot contain '__' ('{name}')",
               "nomes não podem conter '__' ('{name}')"),
    "trailing_underscore": ("unparsable", "the name '{name}' ends with '_'",
                            "o nome '{name}' termina com '_'"),
    "unexpected": ("unparsable", "unexpected '{tok}'", "'{tok}' inesperado"),
    "incomplete": ("unparsable", "the expression ends too early", "a expressão termina cedo demais"),
    "missing_close": ("unparsable", "missing '{close}' to close the '{open}' at character {at}",
                      "falta '{close}' para fechar o '{open}' do caractere {at}"),
    "indexing": ("unparsable", "'[' right after a name looks like indexing: use '*' or '('",
                 "'[' logo após um nome parece indexação: use '*' ou '('"),
    "empty_parens": ("unparsable", "empty brackets", "parênteses vazios"),
    "adjacent_number": ("unparsable", "missing operator before the number '{tok}'",
                        "falta um operador antes do número '{tok}'"),
    "unknown_name": ("unknown-name", "unknown name '{name}'{allowed}",
                     "nome desconhecido '{name}'{allowed_pt}"),
    "forbidden_name": ("unknown-name", "'{name}' is not allowed in an answer",
                       "'{name}' não é permitido numa resposta"),
    "ambiguous_name": ("unknown-name",
                       "the name '{name}' can be read as {a} or as {b}: write the product with '*'",
                       "o nome '{name}' pode ser lido como {a} ou como {b}: escreva o produto com '*'"),
    "unknown_function": ("unknown-function", "unknown function '{name}'",
                         "função desconhecida '{name}'"),
    "needs_parens": ("unparsable", "'{name}' needs parentheses, e.g. {name}(2)",
                     "'{name}' precisa de parênteses, por exemplo {name}(2)"),
    "arity": ("unparsable", "'{name}' takes {n} argument{s}", "'{name}' recebe {n} argumento{s}"),
    "div_zero": ("unparsable", "division by zero", "divisão por zero"),
    "undefined": ("unparsable", "the expression is undefined (such as 0/0, oo - oo or log(0))",
                  "a expressão é indefinida (como 0/0, oo - oo ou log(0))"),
    "not_evaluable": ("unparsable", "the expression could not be evaluated: try a simpler form",
                      "não foi possível calcular a expressão: tente uma forma mais simples"),
    "rootof_poly": ("unparsable",
                    "the first argument of CRootOf must be a polynomial in one variable "
                    "with rational coefficients",
                    "o primeiro argumento de CRootOf deve ser um polinômio numa variável "
                    "com coeficientes racionais"),
    "rootof_index": ("unparsable", "the index of CRootOf must be an integer from {lo} to {hi}",
                     "o índice de CRootOf deve ser um inteiro de {lo} a {hi}"),
    "rootof_degree": ("too-large", "the polynomial in CRootOf has too high a degree (at most {max})",
                      "o polinômio em CRootOf tem grau alto demais (no máximo {max})"),
    "rootof_coefficients": ("too-large",
                            "the coefficients in CRootOf are too large (more than {max} digits)",
                            "os coeficientes em CRootOf são grandes demais (mais de {max} dígitos)"),
    "pm_not_here": ("unparsable", "'±' gives two values: it is only allowed in a list",
                    "'±' dá dois valores: só é permitido numa lista"),
    "pm_twice": ("unparsable", "only one '±' per item", "apenas um '±' por item"),
    "pt_commas": ("unparsable",
                  "ambiguous commas in '{text}': in Portuguese the comma is the decimal "
                  "separator, so separate items with ';'",
                  "vírgulas ambíguas em '{text}': em português a vírgula é o separador decimal, "
                  "então separe os itens com ';'"),
    "list_spacing": ("unparsable",
                     "ambiguous '{tok}': separate the items with '{sep}', or write '{tok}' "
                     "with spaces on both sides",
                     "'{tok}' ambíguo: separe os itens com '{sep}', ou escreva '{tok}' "
                     "com espaços dos dois lados"),
    "expected_relation": ("unparsable", "expected a comparison such as K > 0",
                          "esperava uma comparação como K > 0"),
    "one_relation": ("unparsable", "write a single comparison", "escreva uma única comparação"),
    "chain_direction": ("unparsable",
                        "a chain of comparisons must go one way, such as 0 < K < 5",
                        "uma cadeia de comparações deve ir num só sentido, como 0 < K < 5"),
    "chain_too_long": ("unparsable", "too many comparisons in one chain (at most two)",
                       "comparações demais numa cadeia (no máximo duas)"),
    "no_variable": ("unparsable", "this condition does not involve {var}",
                    "esta condição não envolve {var}"),
    "two_variables": ("unknown-name", "a condition must involve a single variable ({a} and {b} found)",
                      "uma condição deve envolver uma única variável ({a} e {b} encontradas)"),
    "wrong_variable": ("unknown-name",
                       "the condition is about '{name}', but the question asks about '{var}'",
                       "a condição é sobre '{name}', mas a questão pede '{var}'"),
    "nonlinear": ("unparsable", "write the condition as {var} > number, {var} < number, ...",
                  "escreva a condição como {var} > número, {var} < número, ..."),
    "not_real": ("unparsable", "the end of an interval must be a real number",
                 "o extremo de um intervalo deve ser um número real"),
    "point_not_finite": ("unparsable", "a point of a set must be a finite real number",
                         "um ponto de um conjunto deve ser um número real finito"),
    "infinite_closed": ("unparsable", "an infinite end must be open: use '(' or ')' next to oo",
                        "um extremo infinito deve ser aberto: use '(' ou ')' junto ao ∞"),
    "reversed": ("unparsable", "the lower end of the interval is above its upper end",
                 "o extremo inferior do intervalo é maior que o superior"),
    "expected_sep": ("unparsable", "expected '{sep}' between the ends of the interval",
                     "esperava '{sep}' entre os extremos do intervalo"),
    "expected_sep_pt": ("unparsable",
                        "expected ';' between the ends of the interval (in Portuguese "
                        "'{text}' is one decimal number)",
                        "esperava ';' entre os extremos do intervalo (em português '{text}' é "
                        "um único número decimal)"),
    "expected_close": ("unparsable", "expected ')' or ']' to close the interval",
                       "esperava ')' ou ']' para fechar o intervalo"),
    "comma_between_sets": ("unparsable", "between intervals or sets use U (union) or 'and', not '{tok}'",
                           "entre intervalos ou conjuntos use U (união) ou 'e', não '{tok}'"),
    "expected_set": ("unparsable", "expected an interval, a set or a condition such as K > 0",
                     "esperava um intervalo, um conjunto ou uma condição como K > 0"),
    "expected_assignment": ("unparsable", "expected 'name = value'", "esperava 'nome = valor'"),
    "duplicate_assignment": ("unparsable", "'{name}' is given more than once",
                             "'{name}' aparece mais de uma vez"),
    "not_assignable": ("unparsable", "'{name}' is a constant or a function, not a name to assign",
                       "'{name}' é uma constante ou função, não um nome para atribuir"),
    "missing_item": ("unparsable", "missing item before '{tok}'", "falta um item antes de '{tok}'"),
}


def _error(key: str, pos: int | None = None, **kw) -> ParseError:
    note, en, pt = _MESSAGES[key]
    en = en.format(**kw)
    pt = pt.format(**kw)
    if pos is not None:
        en += f" (character {pos + 1})"
        pt += f" (caractere {pos + 1})"
    return ParseError(en, note, pos, pt)


def _show(text: str, limit: int = 24) -> str:
    """Student text quoted inside a one-line message."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


# --------------------------------------------------------------------------------------------
# Vocabulary
# --------------------------------------------------------------------------------------------

#: Allowed functions and their arity.
FUNCTIONS: dict[str, int] = {
    "sqrt": 1, "exp": 1, "log": 1, "ln": 1, "sin": 1, "cos": 1, "tan": 1, "atan": 1,
    "abs": 1, "Abs": 1, "CRootOf": 2,
}

_CONSTANTS = {
    "pi": "pi", "E": "E", "e": "E",
    "oo": "oo", "inf": "oo", "Inf": "oo", "infinity": "oo", "Infinity": "oo", "infinito": "oo",
}
_IMAGINARY = ("i", "j", "I")

GREEK: dict[str, str] = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "epsilon", "ϵ": "epsilon",
    "ζ": "zeta", "η": "eta", "θ": "theta", "ϑ": "theta", "ι": "iota", "κ": "kappa",
    "λ": "lambda", "μ": "mu", "ν": "nu", "ξ": "xi", "ο": "omicron", "π": "pi", "ρ": "rho",
    "σ": "sigma", "ς": "sigma", "τ": "tau", "υ": "upsilon", "φ": "phi", "ϕ": "phi", "χ": "chi",
    "ψ": "psi", "ω": "omega",
    "Γ": "Gamma", "Δ": "Delta", "Θ": "Theta", "Λ": "Lambda", "Ξ": "Xi", "Π": "Pi",
    "Σ": "Sigma", "Φ": "Phi", "Ψ": "Psi", "Ω": "Omega",
}
GREEK_NAMES = frozenset(GREEK.values())

# Function names of SymPy, Python and calculators that are not allowed: refused when called.
_FUNCTION_WORDS = frozenset("""
    factorial factorial2 subfactorial binomial asin acos acot asec acsc arcsin arccos arctan
    arccot atan2 sinh cosh tanh coth asinh acosh atanh sec csc cot floor ceil ceiling frac
    round int float complex max min sum prod pow re im arg sign sgn conjugate erf erfc li Li
    Integral integrate diff Derivative limit Limit Sum Product Matrix Function Symbol
    symbols Lambda evalf simplify expand factor cancel apart together solve nsimplify
    sympify lambdify Piecewise Heaviside DiracDelta log10 log2 exp2 cbrt root real_root
    Mod mod gcd lcm isprime nextprime prime totient fibonacci lucas tf TransferFunction
    Rational Integer Float Poly RootOf rootof Pow Add Mul Eq Ne Lt Gt Le Ge
""".split()) - GREEK_NAMES

# Never names, whatever `names` says: Python keywords and builtins that only appear in code.
_BANNED = (frozenset(keyword.kwlist) | frozenset("""
    eval exec compile open input print getattr setattr delattr hasattr globals locals vars
    dir help breakpoint memoryview bytearray bytes object type super classmethod staticmethod
    property exit quit license copyright credits os sys subprocess system popen builtins
    importlib ctypes socket shutil pickle marshal
""".split())) - {"lambda"}

#: Words with a meaning of their own in the grader's syntax (not usable as symbol names).
RESERVED_NAMES = frozenset(FUNCTIONS) | frozenset(_CONSTANTS) | frozenset(_IMAGINARY) | _BANNED

# In sets: connectives and named sets (these never start a juxtaposed factor there).
_UNION_WORDS = frozenset({"U", "or", "ou"})
_AND_WORDS = frozenset({"and", "e"})
_REALS_WORDS = frozenset({"R", "reals", "Reals"})
_EMPTY_WORDS = frozenset({"empty", "vazio", "EmptySet"})
_SET_WORDS = _UNION_WORDS | _AND_WORDS | _REALS_WORDS | _EMPTY_WORDS | {"in"}

_RELOPS = frozenset({"<", "<=", ">", ">=", "=", "!="})
_FLIP = {"<": ">", "<=": ">=", ">": "<", ">=": "<=", "=": "=", "!=": "!="}

_NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")


def is_valid_name(name: str) -> bool:
    """Whether ``name`` can be written as a symbol in the grader's syntax."""
    return (isinstance(name, str) and bool(_NAME_RE.match(name)) and "__" not in name
            and not name.endswith("_"))


# --------------------------------------------------------------------------------------------
# Normalization
# --------------------------------------------------------------------------------------------

_BIDI = frozenset("\u061c\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069")
_ASCII_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")

_SUPERSCRIPTS = {
    "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8",
    "⁹": "9", "⁺": "+", "⁻": "-", "⁽": "(", "⁾": ")", "ⁿ": "n", "ⁱ": "i", "ˢ": "s", "ᵗ": "t",
    "ˣ": "x", "ᵏ": "k", "ᵀ": "T", "ᴷ": "K",
}
_SUBSCRIPTS = {
    "₀": "0", "₁": "1", "₂": "2", "₃": "3", "₄": "4", "₅": "5", "₆": "6", "₇": "7", "₈": "8",
    "₉": "9", "ₐ": "a", "ₑ": "e", "ₒ": "o", "ₓ": "x", "ₕ": "h", "ₖ": "k", "ₗ": "l", "ₘ": "m",
    "ₙ": "n", "ₚ": "p", "ₛ": "s", "ₜ": "t", "ᵢ": "i", "ⱼ": "j", "ᵣ": "r", "ᵤ": "u", "ᵥ": "v",
}
_CHARMAP = {
    # minus signs and dashes
    "\u2212": "-", "\u2010": "-", "\u2011": "-", "\u2012": "-", "\u2013": "-", "\u2014": "-",
    "\ufe63": "-", "\uff0d": "-",
    # multiplication and division
    "\u00b7": "*", "\u00d7": "*", "\u22c5": "*", "\u2219": "*", "\u2022": "*", "\u2217": "*",
    "\u00f7": "/", "\u2215": "/",
    # comparisons
    "\u2264": "<=", "\u2265": ">=", "\u2260": "!=", "\u2a7d": "<=", "\u2a7e": ">=",
    # spaces and invisible characters
    "\u00a0": " ", "\u2009": " ", "\u200a": " ", "\u202f": " ", "\u2007": " ", "\u3000": " ",
    "\u200b": "", "\u200c": "", "\u200d": "", "\u2060": "", "\ufeff": "", "\u00ad": "",
    # Greek capitals that look like Latin letters
    "Α": "A", "Β": "B", "Ε": "E", "Ζ": "Z", "Η": "H", "Ι": "I", "Κ": "K", "Μ": "M",
    "Ν": "N", "Ο": "O", "Ρ": "P", "Τ": "T", "Υ": "Y", "Χ": "X",
    # kept as they are (NFKC would change ℝ into R)
    "ℝ": "ℝ", "∞": "∞", "√": "√", "±": "±", "∓": "±",
    # quotes are refused by the tokenizer with a clear message
    "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"',
}


def _normalize(text: str) -> tuple[str, list[int] | None]:
    """The text the tokenizer reads, and a map from its indices to the original ones."""
    if text.isascii():
        m = _ASCII_CONTROL.search(text)
        if m:
            _raise_control(m.group(), m.start())
        return text, None
    out: list[str] = []
    pmap: list[int] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch < "\x80":
            if ch < " " and ch not in "\t\n\r" or ch == "\x7f":
                _raise_control(ch, i)
            out.append(ch)
            pmap.append(i)
            i += 1
            continue
        if ch in _BIDI:
            raise _error("bidi", i, code=f"{ord(ch):04X}")
        for table, prefix, suffix in ((_SUPERSCRIPTS, "^(", ")"), (_SUBSCRIPTS, "_", "")):
            if ch in table:
                j = i
                while j < n and text[j] in table:
                    j += 1
                rep = prefix + "".join(table[c] for c in text[i:j]) + suffix
                out.append(rep)
                pmap.extend([i] * len(rep))
                i = j
                break
        else:
            rep = _CHARMAP.get(ch)
            if rep is None:
                if ch in GREEK:
                    rep = ch
                else:
                    cat = unicodedata.category(ch)
                    if cat == "Cc" or cat == "Cs":
                        _raise_control(ch, i)
                    if cat == "Cf":
                        rep = ""
                    else:
                        rep = unicodedata.normalize("NFKC", ch)
                        if "\u2044" in rep:  # vulgar fractions such as ½
                            raise _error("vulgar_fraction", i, ch=ch)
                        rep = "".join(_CHARMAP.get(c, c) for c in rep)
            out.append(rep)
            pmap.extend([i] * len(rep))
            i += 1
    return "".join(out), pmap


def _raise_control(ch: str, pos: int):
    if ch == "\x00":
        raise _error("nul", pos)
    raise _error("control", pos, code=f"{ord(ch):04X}")


# --------------------------------------------------------------------------------------------
# Tokens
# --------------------------------------------------------------------------------------------

_GREEK_CLASS = "".join(sorted(GREEK))
_OPS = (r"\*\*|\+/-|<=|>=|!=|==|=<|=>|<>|&&|\|\|"
        r"|[-+*/^()\[\]{},;:=<>|&%\\±√∞∈∪∩∧∨∅ℝ∖]")
_TOKEN_TEMPLATE = (r"(?P<ws>[ \t\f\v]+)|(?P<nl>\r\n|\r|\n)|(?P<num>NUMBER)"
                   r"|(?P<name>[A-Za-z" + _GREEK_CLASS + r"][A-Za-z0-9_]*)"
                   r"|(?P<op>" + _OPS + r")|(?P<bad>.)")
_NUM_EN = r"(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_NUM_PT = r"(?:[0-9]+(?:[.,][0-9]+)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_TOKEN_RE = {
    "en": re.compile(_TOKEN_TEMPLATE.replace("NUMBER", _NUM_EN), re.S),
    "pt": re.compile(_TOKEN_TEMPLATE.replace("NUMBER", _NUM_PT), re.S),
}
_NUM_PARTS = re.compile(r"([0-9]*)(?:[.,]([0-9]+))?(?:[eE]([+-]?[0-9]+))?\Z")
_OPMAP = {
    "**": "^", "+/-": "±", "==": "=", "=<": "<=", "=>": ">=", "<>": "!=", "&&": "&", "||": "|",
    "∪": "U", "∩": "&", "∧": "&", "∨": "|", "∖": "\\", "∈": "in", "∞": "oo", "∅": "empty",
    "ℝ": "reals",
}
_OPEN_CLOSE = {"(": ")", "[": "]", "{": "}"}

# A token is a tuple (kind, value, start, end, spaced): kind is "num" (value: Fraction),
# "name" (value: the name, Greek letters spelled out), "op" (value: the normalized operator),
# "nl" or "end"; start/end index the normalized text; spaced says whitespace came before.


def _tokenize(text: str, lang: str, limits: Limits, pos=lambda i: i) -> list[tuple]:
    """Tokens of the normalized text; ``pos`` maps its indices to the original text."""
    toks: list[tuple] = []
    spaced = False
    depth = 0
    max_tokens = limits.max_tokens
    for m in _TOKEN_RE[lang].finditer(text):
        kind = m.lastgroup
        if kind == "ws":
            spaced = True
            continue
        start, end = m.span()
        raw = m.group()
        if kind == "num":
            value = _number(raw, pos(start), limits)
            if lang == "pt" and "," in raw and text.startswith(",", end) \
                    and end + 1 < len(text) and text[end + 1].isdigit():
                j = end + 1
                while j < len(text) and (text[j].isdigit() or text[j] == ","):
                    j += 1
                raise _error("pt_commas", pos(start), text=_show(text[start:j]))
        elif kind == "name":
            value = _name(raw, pos(start))
        elif kind == "op":
            value = _OPMAP.get(raw, raw)
            if value in ("(", "{"):
                depth += 1
                if depth > limits.max_depth:
                    raise _error("too_deep", pos(start), max=limits.max_depth)
            elif value in (")", "}"):
                depth -= 1
        elif kind == "nl":
            value = "\n"
        else:
            _bad_char(raw, pos(start), text)
        toks.append((kind, value, start, end, spaced))
        spaced = False
        if len(toks) > max_tokens:
            raise _error("too_many_tokens", None, max=max_tokens)
    toks.append(("end", None, len(text), len(text), spaced))
    return toks


def _bad_char(ch: str, pos: int, text: str):
    if ch in "'\"`":
        raise _error("quote", pos)
    if ch == "!":
        raise _error("factorial", pos)
    if ch == ".":
        raise _error("dot", pos)
    if ch == "_":
        raise _error("underscore_start", pos)
    shown = ch if ch.isprintable() and not ch.isspace() else f"U+{ord(ch):04X}"
    raise _error("bad_char", pos, ch=shown)


def _number(raw: str, pos: int, limits: Limits) -> Fraction:
    if raw.isdigit():  # the common case: a plain integer
        if len(raw.lstrip("0")) > limits.max_literal_digits:
            raise _error("literal_too_large", pos, text=_show(raw), max=limits.max_literal_digits)
        return Fraction(int(raw))
    m = _NUM_PARTS.match(raw)
    int_part, frac, exp = m.group(1), m.group(2) or "", m.group(3)
    digits = (int_part + frac).lstrip("0")
    if len(digits) > limits.max_literal_digits:
        raise _error("literal_too_large", pos, text=_show(raw), max=limits.max_literal_digits)
    e = 0
    if exp is not None:
        if len(exp.lstrip("+-").lstrip("0")) > 6 or abs(int(exp)) > limits.max_literal_exponent:
            raise _error("literal_exp_too_large", pos, text=_show(raw),
                         max=limits.max_literal_exponent)
        e = int(exp)
    mantissa = int(digits) if digits else 0
    scale = e - len(frac)
    if scale >= 0:
        return Fraction(mantissa * 10 ** scale)
    return Fraction(mantissa, 10 ** -scale)


def _name(raw: str, pos: int) -> str:
    if "__" in raw:
        raise _error("dunder", pos, name=_show(raw))
    if raw.endswith("_"):
        raise _error("trailing_underscore", pos, name=_show(raw))
    first = raw[0]
    if first in GREEK:
        return GREEK[first] + raw[1:]
    return raw


def _drop_newlines(toks: list[tuple]) -> list[tuple]:
    out = []
    pending = False
    for t in toks:
        if t[0] == "nl":
            pending = True
            continue
        if pending:
            t = (t[0], t[1], t[2], t[3], True)
            pending = False
        out.append(t)
    return out


def _tok_text(tok: tuple) -> str:
    kind, value = tok[0], tok[1]
    if kind == "num":
        return _show(str(value) if value.denominator == 1 else f"{float(value):g}")
    if kind == "nl":
        return "line break"
    if kind == "end":
        return "end"
    return _show(str(value))


# --------------------------------------------------------------------------------------------
# Context of one call
# --------------------------------------------------------------------------------------------


class _Ctx:
    __slots__ = ("names", "aliases", "lang", "limits", "imaginary", "text", "pmap", "_pieces")

    def __init__(self, names, aliases, lang, limits, imaginary):
        lang_s = str(lang).lower()
        if lang_s.startswith("pt"):
            self.lang = "pt"
        elif lang_s.startswith("en"):
            self.lang = "en"
        else:
            raise ValueError(f"lang must be 'en' or 'pt', not {lang!r}")
        self.limits = limits if limits is not None else DEFAULT_LIMITS
        if not isinstance(self.limits, Limits):
            raise TypeError("limits must be a grader.parse.Limits instance")
        self.names = None if names is None else frozenset(_declared(n) for n in names)
        self.aliases = {}
        for alias, canon in (aliases or {}).items():
            self.aliases[_declared(alias)] = _declared(canon)
        self.imaginary = bool(imaginary)
        self.text = ""
        self.pmap = None
        self._pieces = None

    def pos(self, tok_or_index) -> int | None:
        """Original index of a token (or a normalized index)."""
        if tok_or_index is None:
            return None
        i = tok_or_index if isinstance(tok_or_index, int) else tok_or_index[2]
        if self.pmap is None:
            return i
        if i < len(self.pmap):
            return self.pmap[i]
        return (self.pmap[-1] + 1) if self.pmap else 0

    def pieces(self) -> tuple[str, ...]:
        """Words an unknown identifier may be split into (declared names, aliases, pi, j)."""
        if self._pieces is None:
            words = set(self.names or ()) | set(self.aliases) | {"pi"}
            if self.imaginary:
                words |= {w for w in _IMAGINARY if w not in (self.names or ())}
            self._pieces = tuple(sorted(w for w in words if w))
        return self._pieces


def _declared(name) -> str:
    if not isinstance(name, str):
        raise TypeError(f"names and aliases must be strings, not {name!r}")
    if name and name[0] in GREEK:
        name = GREEK[name[0]] + name[1:]
    return name


def _prepare(text, ctx: _Ctx, keep_newlines: bool = False) -> list[tuple]:
    if not isinstance(text, str):
        raise TypeError(f"the text to parse must be a str, not {type(text).__name__}")
    limits = ctx.limits
    if len(text) > limits.max_length:
        raise _error("too_long", None, n=len(text), max=limits.max_length)
    norm, pmap = _normalize(text)
    ctx.text = norm
    ctx.pmap = pmap
    toks = _tokenize(norm, ctx.lang, limits, ctx.pos)
    if not keep_newlines:
        toks = _drop_newlines(toks)
    if all(t[0] in ("nl", "end") for t in toks):
        raise _error("empty")
    return toks


# --------------------------------------------------------------------------------------------
# The parser: tokens -> tree of tuples
# --------------------------------------------------------------------------------------------
#
# ("n", Fraction)            number            ("s", name)           symbol
# ("c", "pi"|"E"|"I"|"oo")   constant          ("+", [terms])        sum
# ("*", [factors])           product           ("/", a, b, pos)      quotient
# ("neg", a)                 negation          ("^", b, e, pos)      power
# ("f", name, [args], pos)   function call     ("pm", a)             ±a inside a sum

_CONST_H = {"pi": 1.0, "E": 1.0, "I": 0.0, "oo": 0.0}
_CONST_F = {"pi": math.pi, "E": math.e}
_FUNC_F = {"sqrt": math.sqrt, "exp": math.exp, "log": math.log, "ln": math.log, "sin": math.sin,
           "cos": math.cos, "tan": math.tan, "atan": math.atan, "abs": abs}


def _float_value(node) -> float | None:
    """The value of a symbol-free node of our own (already bounded) tree in floating point, or
    None when it is not a finite real; an overflow gives inf. Only used to bound sizes."""
    try:
        kind = node[0]
        if kind == "n":
            return float(node[1])
        if kind == "c":
            return _CONST_F.get(node[1])
        if kind in ("neg", "pm"):
            x = _float_value(node[1])
            return None if x is None else -x
        if kind in ("+", "*"):
            acc = 0.0 if kind == "+" else 1.0
            for term in node[1]:
                x = _float_value(term)
                if x is None:
                    return None
                acc = acc + x if kind == "+" else acc * x
            return acc
        if kind == "/":
            a, b = _float_value(node[1]), _float_value(node[2])
            return None if a is None or not b else a / b
        if kind == "^":
            a, b = _float_value(node[1]), _float_value(node[2])
            if a is None or b is None or (a < 0 and b != int(b)) or (a == 0 and b < 0):
                return None
            return math.pow(a, b)
        if kind == "f" and node[1] in _FUNC_F and len(node[2]) == 1:
            x = _float_value(node[2][0])
            return None if x is None else float(_FUNC_F[node[1]](x))
    except OverflowError:
        return math.inf
    except (ValueError, ZeroDivisionError, TypeError):
        return None
    return None
_VAL_H = 300.0  # fold exact values only while they stay this small (log10 of the height)
_BINOPS = frozenset({"+", "-", "*", "/", "^", "±"})


class _Parser:
    def __init__(self, toks: list[tuple], ctx: _Ctx, mode: str = "expr"):
        self.toks = toks
        self.i = 0
        self.ctx = ctx
        self.limits = ctx.limits
        self.mode = mode  # "expr", "list" or "set"
        self.depth = 0
        self.nodes = 0
        self.pm = []  # positions of the ± of the current item
        self.rootof_free = False
        self.root_digits = 0.0
        self.setvar = None  # sympy.Symbol of a set's variable

    # -- helpers ------------------------------------------------------------------------------
    def peek(self, k: int = 0) -> tuple:
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else self.toks[-1]

    def advance(self) -> tuple:
        t = self.toks[self.i]
        if t[0] != "end":
            self.i += 1
        return t

    def is_op(self, tok, *values) -> bool:
        return tok[0] == "op" and tok[1] in values

    def err(self, key, at=None, /, **kw) -> ParseError:
        return _error(key, self.ctx.pos(at), **kw)

    def unexpected(self, tok) -> ParseError:
        if tok[0] == "end":
            return self.err("incomplete", tok)
        return self.err("unexpected", tok, tok=_tok_text(tok))

    def enter(self, tok):
        self.depth += 1
        if self.depth > self.limits.max_depth:
            raise self.err("too_deep", tok, max=self.limits.max_depth)

    def leave(self):
        self.depth -= 1

    def mk(self, *node):
        self.nodes += 1
        if self.nodes > self.limits.max_nodes:
            raise _error("too_large", None, max=self.limits.max_nodes)
        return node

    def new_item(self):
        self.nodes = 0
        self.pm = []

    # -- expressions --------------------------------------------------------------------------
    def sum_(self):
        tok = self.peek()
        if self.is_op(tok, "±"):
            self.advance()
            self.pm.append(tok)
            terms = [self.mk("pm", self.term())]
        else:
            terms = [self.term()]
        while True:
            tok = self.peek()
            if tok[0] != "op" or tok[1] not in ("+", "-", "±"):
                break
            if self.mode == "list" and tok[4] and tok[1] != "±" and not self.peek(1)[4]:
                sep = ";" if self.ctx.lang == "pt" else ","
                raise self.err("list_spacing", tok, tok=tok[1], sep=sep)
            self.advance()
            t = self.term()
            if tok[1] == "-":
                t = self.mk("neg", t)
            elif tok[1] == "±":
                self.pm.append(tok)
                t = self.mk("pm", t)
            terms.append(t)
        return terms[0] if len(terms) == 1 else self.mk("+", terms)

    def term(self):
        node = self.unary()
        while True:
            tok = self.peek()
            if self.is_op(tok, "*"):
                self.advance()
                rhs = self.unary()
                if node[0] == "*":
                    node[1].append(rhs)
                else:
                    node = self.mk("*", [node, rhs])
            elif self.is_op(tok, "/"):
                self.advance()
                node = self.mk("/", node, self.unary(), tok[2])
            else:
                return node

    def unary(self):
        tok = self.peek()
        if self.is_op(tok, "-", "+"):
            self.advance()
            self.enter(tok)
            x = self.unary()
            self.leave()
            return self.mk("neg", x) if tok[1] == "-" else x
        return self.implicit()

    def starts_factor(self, tok) -> bool:
        kind = tok[0]
        if kind == "name":
            if self.mode == "assign" and self.assign_separator(0):
                return False
            return not (self.mode == "set" and tok[1] in _SET_WORDS)
        if kind == "num":
            return True
        if kind == "op":
            v = tok[1]
            return v in ("(", "√", "oo") or (v == "[" and self.mode != "set")
        return False

    def implicit(self):
        node = self.power()
        factors = None
        while self.starts_factor(self.peek()):
            tok = self.peek()
            if tok[0] == "num":
                raise self.err("adjacent_number", tok, tok=_tok_text(tok))
            if tok[1] == "[" and self.toks[self.i - 1][0] == "name":
                raise self.err("indexing", tok)
            f = self.power()
            if factors is None:
                factors = [node]
            factors.append(f)
        return node if factors is None else self.mk("*", factors)

    def power(self):
        base = self.postfix()
        tok = self.peek()
        if self.is_op(tok, "^"):
            self.advance()
            self.enter(tok)
            e = self.exponent()
            self.leave()
            return self.mk("^", base, e, tok[2])
        return base

    def exponent(self):
        tok = self.peek()
        if self.is_op(tok, "-", "+"):
            self.advance()
            self.enter(tok)
            x = self.exponent()
            self.leave()
            return self.mk("neg", x) if tok[1] == "-" else x
        return self.power()

    def postfix(self):
        node = self.atom()
        while self.is_op(self.peek(), "%"):
            tok = self.advance()
            node = self.mk("/", node, self.mk("n", Fraction(100)), tok[2])
        return node

    def atom(self):
        tok = self.advance()
        kind, value = tok[0], tok[1]
        if kind == "num":
            return self.mk("n", value)
        if kind == "name":
            if value in FUNCTIONS and not self.rootof_free or value == "CRootOf":
                if self.is_op(self.peek(), "("):
                    return self.call(tok)
                raise self.err("needs_parens", tok, name=value)
            return self.resolve(tok, self.is_op(self.peek(), "("))
        if kind == "op":
            if value == "(" or (value == "[" and self.mode != "set"):
                close = _OPEN_CLOSE[value]
                self.enter(tok)
                if self.is_op(self.peek(), close):
                    raise self.err("empty_parens", tok)
                x = self.sum_()
                end = self.advance()
                if not self.is_op(end, close):
                    if end[0] == "end":
                        raise self.err("missing_close", end, close=close, open=value,
                                       at=self.ctx.pos(tok) + 1)
                    raise self.unexpected(end)
                self.leave()
                return x
            if value == "√":
                self.enter(tok)
                x = self.postfix()
                self.leave()
                return self.mk("f", "sqrt", [x], tok[2])
            if value == "oo":
                return self.mk("c", "oo")
        raise self.unexpected(tok)

    def call(self, name_tok):
        name = name_tok[1]
        open_tok = self.advance()
        self.enter(open_tok)
        args = []
        while True:
            if self.is_op(self.peek(), ")") and not args:
                break
            if name == "CRootOf" and not args:
                if self.rootof_free:
                    raise self.err("unexpected", name_tok, tok=name)
                self.rootof_free = True
                try:
                    args.append(self.sum_())
                finally:
                    self.rootof_free = False
            else:
                args.append(self.sum_())
            if self.is_op(self.peek(), ",", ";"):
                self.advance()
                continue
            break
        end = self.advance()
        if not self.is_op(end, ")"):
            if end[0] == "end":
                raise self.err("missing_close", end, close=")", open="(",
                               at=self.ctx.pos(open_tok) + 1)
            raise self.unexpected(end)
        self.leave()
        n = FUNCTIONS[name]
        if len(args) != n:
            raise self.err("arity", name_tok, name=name, n=n, s="" if n == 1 else "s")
        if name == "ln":
            name = "log"
        elif name == "Abs":
            name = "abs"
        return self.mk("f", name, args, name_tok[2])

    def assign_separator(self, k: int) -> bool:
        """``e``/``and`` followed by ``name =``: a separator between assignments."""
        t0, t1, t2 = self.peek(k), self.peek(k + 1), self.peek(k + 2)
        return (t0[0] == "name" and t0[1] in _AND_WORDS and t1[0] == "name"
                and t2[0] == "op" and t2[1] == "=")

    # -- names --------------------------------------------------------------------------------
    def resolve(self, tok, paren_follows: bool):
        name = tok[1]
        ctx = self.ctx
        if self.rootof_free:  # the variable of CRootOf's polynomial: any name
            c = _CONSTANTS.get(name)
            if c is not None:
                return self.mk("c", c)
            if name in _BANNED or name in _FUNCTION_WORDS:
                raise self.err("forbidden_name", tok, name=_show(name))
            return self.mk("s", name)
        canon = ctx.aliases.get(name)
        if canon is not None:
            return self.mk("s", canon)
        if ctx.names is not None and name in ctx.names:
            return self.mk("s", name)
        c = _CONSTANTS.get(name)
        if c is not None:
            return self.mk("c", c)
        if ctx.imaginary and name in _IMAGINARY:
            return self.mk("c", "I")
        if name in _BANNED:
            raise self.err("forbidden_name", tok, name=_show(name))
        if paren_follows and name in _FUNCTION_WORDS:
            raise self.err("unknown_function", tok, name=_show(name))
        if ctx.names is None:
            if not is_valid_name(name):
                raise self.err("unknown_name", tok, name=_show(name), allowed="", allowed_pt="")
            return self.mk("s", name)
        raw = ctx.text[tok[2]:tok[3]]
        if raw[0] in GREEK and len(raw) > 1 and raw[1] != "_":
            cand = GREEK[raw[0]] + "_" + raw[1:]  # ωn -> omega_n
            if cand in ctx.names:
                return self.mk("s", cand)
            if cand in ctx.aliases:
                return self.mk("s", ctx.aliases[cand])
        parts = self.split(name, tok)
        if parts is not None:
            return self.mk("*", [self.piece(p) for p in parts])
        if paren_follows and len(name) > 1:
            raise self.err("unknown_function", tok, name=_show(name))
        allowed = sorted(ctx.names | set(ctx.aliases))
        shown = ", ".join(allowed[:8]) + (", …" if len(allowed) > 8 else "")
        raise self.err("unknown_name", tok, name=_show(name),
                       allowed=f" (allowed: {shown})" if allowed else "",
                       allowed_pt=f" (permitidos: {shown})" if allowed else "")

    def piece(self, word: str):
        ctx = self.ctx
        if word in ctx.aliases:
            return self.mk("s", ctx.aliases[word])
        if ctx.names is not None and word in ctx.names:
            return self.mk("s", word)
        if word == "pi":
            return self.mk("c", "pi")
        return self.mk("c", "I")

    def split(self, name: str, tok) -> list[str] | None:
        """The unique way to read ``name`` as a product of known words, or None."""
        n = len(name)
        if n > 64:
            return None
        pieces = self.ctx.pieces()
        # readings[i]: up to two readings of name[i:], each (piece, next index, reading there)
        readings: list[list] = [[] for _ in range(n + 1)]
        readings[n] = [None]
        for i in range(n - 1, -1, -1):
            out = readings[i]
            for p in pieces:
                j = i + len(p)
                if name.startswith(p, i):
                    for r in range(len(readings[j])):
                        out.append((p, j, r))
                        if len(out) == 2:
                            break
                if len(out) == 2:
                    break

        def walk(r: int) -> list[str]:
            words, i = [], 0
            while i < n:
                p, i, r = readings[i][r]
                words.append(p)
            return words

        if not readings[0]:
            return None
        if len(readings[0]) > 1:
            raise self.err("ambiguous_name", tok, name=_show(name), a="*".join(walk(0)),
                           b="*".join(walk(1)))
        return walk(0)

    # -- finishing an expression: bounds, then SymPy ------------------------------------------
    def finish(self, node, allow_pm: bool = False) -> list:
        """SymPy values of a parsed expression (two when it holds a ±)."""
        if self.pm:
            if not allow_pm:
                raise self.err("pm_not_here", self.pm[0])
            if len(self.pm) > 1:
                raise self.err("pm_twice", self.pm[1])
        self.root_digits = 0.0
        self.measure(node)
        signs = (1, -1) if self.pm else (1,)
        out = []
        for sign in signs:
            try:
                value = self.build(node, sign)
            except ParseError:
                raise
            except RecursionError:
                raise _error("too_deep", None, max=self.limits.max_depth) from None
            except Exception:  # SymPy's own evaluation failed (it has a few internal bugs)
                raise _error("not_evaluable", None) from None
            if not value.is_Number or value is S.NaN or value is S.ComplexInfinity:
                if value.has(S.NaN, S.ComplexInfinity):
                    raise _error("undefined", None)
            out.append(value)
        return out

    def one(self, node):
        return self.finish(node)[0]

    def measure(self, node):
        """(h, deg, sym, val): log10 bound of the height of numbers SymPy may form, degree
        bound, whether a symbol occurs, the exact value when the node is a small rational."""
        L = self.limits
        kind = node[0]
        if kind == "n":
            v = node[1]
            return math.log10(max(abs(v.numerator), v.denominator)), 0.0, False, v
        if kind == "s":
            return 0.0, 1.0, True, None
        if kind == "c":
            return _CONST_H[node[1]], 0.0, False, None
        if kind == "+":
            h = math.log10(len(node[1]))
            deg, sym, val = 0.0, False, Fraction(0)
            for t in node[1]:
                th, td, ts, tv = self.measure(t)
                h += th
                deg = max(deg, td)
                sym = sym or ts
                val = val + tv if (val is not None and tv is not None) else None
            return h, deg, sym, (val if h <= _VAL_H else None)
        if kind == "pm":
            h, d, s, _ = self.measure(node[1])
            return h, d, s, None
        if kind == "neg":
            h, d, s, v = self.measure(node[1])
            return h, d, s, (-v if v is not None else None)
        if kind == "*":
            h, deg, sym, val = 0.0, 0.0, False, Fraction(1)
            for t in node[1]:
                th, td, ts, tv = self.measure(t)
                h += th
                deg += td
                sym = sym or ts
                val = val * tv if (val is not None and tv is not None) else None
            if deg > L.max_degree:
                raise _error("degree_too_large", None, max=L.max_degree)
            return h, deg, sym, (val if h <= _VAL_H else None)
        if kind == "/":
            ha, da, sa, va = self.measure(node[1])
            hb, db, sb, vb = self.measure(node[2])
            if vb == 0:
                raise _error("div_zero", self.ctx.pos(node[3]))
            deg = da + db
            if deg > L.max_degree:
                raise _error("degree_too_large", None, max=L.max_degree)
            h = ha + hb
            val = va / vb if (va is not None and vb is not None and h <= _VAL_H) else None
            return h, deg, sa or sb, val
        if kind == "^":
            return self.measure_pow(self.measure(node[1]), self.measure(node[2]), node[3])
        if kind == "f":
            return self.measure_call(node)
        raise AssertionError(kind)  # pragma: no cover

    def measure_pow(self, mb, me, pos):
        L = self.limits
        hb, db, sb, vb = mb
        he, de, se, ve = me
        if ve is not None:
            mag = float(abs(ve)) if he < 300 else math.inf
        else:
            mag = 10.0 ** he if he < 300 else math.inf
        integral = ve is not None and ve.denominator == 1
        if sb:
            if mag > L.max_exponent:
                raise _error("exp_too_large", self.ctx.pos(pos), max=L.max_exponent)
            deg = db * mag
            if deg > L.max_degree:
                raise _error("degree_too_large", self.ctx.pos(pos), max=L.max_degree)
            return hb * max(1.0, mag) + he, deg, True, None
        if ve is not None and not integral:
            # SymPy writes b^(p/q) with b^p under a q-th root: the numerator sets the size
            mag = float(abs(ve.numerator)) if he < 300 else math.inf
        hres = hb * max(1.0, mag)
        if hres > L.max_power_digits:
            raise _error("power_too_large", self.ctx.pos(pos), max=L.max_power_digits)
        if not integral and hb > 0:
            # SymPy factors numbers under roots, and merges roots in a product: one budget
            # for the digits under all the roots of the expression
            self.root_digits += hb
            if self.root_digits > L.max_root_digits:
                raise _error("root_too_large", self.ctx.pos(pos), max=L.max_root_digits)
        val = None
        if vb is not None and integral:
            if vb == 0 and ve < 0:
                raise _error("div_zero", self.ctx.pos(pos))
            if hres <= _VAL_H:
                val = vb ** int(ve)
        return hres, (1.0 if se else 0.0), se, val

    def measure_call(self, node):
        name, args, pos = node[1], node[2], node[3]
        if name == "CRootOf":
            return self.measure_rootof(node)
        h, d, s, v = self.measure(args[0])
        if name == "sqrt":
            return self.measure_pow((h, d, s, v), (0.301, 0.0, False, Fraction(1, 2)), pos)
        if name == "exp":
            if not s and v is None:
                # the height of the argument bounds its numerator and denominator, not its size
                # (13*pi/407 is small): use its magnitude, from a float walk of our own tree
                x = _float_value(args[0])
                if x is not None:
                    h = math.log10(abs(x)) if abs(x) > 1.0 else 0.0
            return self.measure_pow((1.0, 0.0, False, None), (h, d, s, v), pos)
        if name == "log":
            return h + 1.0, (1.0 if s else 0.0), s, None
        return h, (max(d, 1.0) if s else 0.0), s, None  # sin cos tan atan abs

    def measure_rootof(self, node):
        L = self.limits
        poly, index, pos = node[2][0], node[2][1], node[3]
        names: set[str] = set()
        if not self.polynomial_shape(poly, names) or len(names) != 1:
            raise _error("rootof_poly", self.ctx.pos(pos))
        h, d, _, _ = self.measure(poly)
        if d > L.max_rootof_degree:
            raise _error("rootof_degree", self.ctx.pos(pos), max=L.max_rootof_degree)
        if h > 4 * L.max_literal_digits:
            raise _error("rootof_coefficients", self.ctx.pos(pos), max=4 * L.max_literal_digits)
        k = index[1] if index[0] == "neg" else index
        if k[0] != "n" or k[1].denominator != 1:
            raise _error("rootof_index", self.ctx.pos(pos), lo=-L.max_rootof_degree,
                         hi=L.max_rootof_degree - 1)
        return h, 0.0, False, None

    def polynomial_shape(self, node, names: set) -> bool:
        kind = node[0]
        if kind == "n":
            return True
        if kind == "s":
            names.add(node[1])
            return True
        if kind in ("+", "*"):
            return all(self.polynomial_shape(t, names) for t in node[1])
        if kind == "neg":
            return self.polynomial_shape(node[1], names)
        if kind == "/":
            return self.polynomial_shape(node[1], names) and self.constant_rational(node[2])
        if kind == "^":
            e = node[2]
            return (self.polynomial_shape(node[1], names) and e[0] == "n"
                    and e[1].denominator == 1 and e[1] >= 0)
        return False

    def constant_rational(self, node) -> bool:
        kind = node[0]
        if kind == "n":
            return True
        if kind in ("+", "*"):
            return all(self.constant_rational(t) for t in node[1])
        if kind == "neg":
            return self.constant_rational(node[1])
        if kind == "/":
            return self.constant_rational(node[1]) and self.constant_rational(node[2])
        return False

    def build(self, node, sign: int):
        kind = node[0]
        if kind == "n":
            v = node[1]
            if v.denominator == 1:
                return sympy.Integer(v.numerator)
            return sympy.Rational(v.numerator, v.denominator)
        if kind == "s":
            return sympy.Symbol(node[1])
        if kind == "c":
            return _CONST_VALUE[node[1]]
        if kind == "+":
            return sympy.Add(*[self.build(t, sign) for t in node[1]])
        if kind == "pm":
            x = self.build(node[1], sign)
            return x if sign == 1 else -x
        if kind == "neg":
            return -self.build(node[1], sign)
        if kind == "*":
            return sympy.Mul(*[self.build(t, sign) for t in node[1]])
        if kind == "/":
            return sympy.Mul(self.build(node[1], sign),
                             sympy.Pow(self.build(node[2], sign), S.NegativeOne))
        if kind == "^":
            return sympy.Pow(self.build(node[1], sign), self.build(node[2], sign))
        if kind == "f":
            name = node[1]
            if name == "CRootOf":
                return self.build_rootof(node, sign)
            return _FUNC_VALUE[name](self.build(node[2][0], sign))
        raise AssertionError(kind)  # pragma: no cover

    def build_rootof(self, node, sign):
        L = self.limits
        expr = self.build(node[2][0], sign)
        k_node = node[2][1]
        k = -k_node[1][1].numerator if k_node[0] == "neg" else k_node[1].numerator
        pos = self.ctx.pos(node[3])
        syms = expr.free_symbols
        if len(syms) != 1:
            raise _error("rootof_poly", pos)
        x = next(iter(syms))
        try:
            poly = sympy.Poly(expr, x)
        except sympy.PolynomialError:
            raise _error("rootof_poly", pos) from None
        if not (poly.domain.is_ZZ or poly.domain.is_QQ):
            raise _error("rootof_poly", pos)
        deg = poly.degree()
        if deg < 1:
            raise _error("rootof_poly", pos)
        if deg > L.max_rootof_degree:
            raise _error("rootof_degree", pos, max=L.max_rootof_degree)
        if not -deg <= k < deg:
            raise _error("rootof_index", pos, lo=-deg, hi=deg - 1)
        return sympy.CRootOf(expr, k)

    # -- sets ---------------------------------------------------------------------------------
    def set_union(self):
        left, kind = self.set_inter()
        parts = [left]  # a chain of unions is made canonical once
        while True:
            tok = self.peek()
            if (self.is_op(tok, "U", "|") or (tok[0] == "name" and tok[1] in _UNION_WORDS)):
                self.advance()
                right, _ = self.set_inter()
                parts.append(right)
                kind = "set"
            elif self.is_op(tok, "\\") or (self.is_op(tok, "-") and kind == "set"):
                self.advance()
                right, _ = self.set_inter()
                left = _union_all(parts) if len(parts) > 1 else parts[0]
                parts = [left.difference(right)]
                kind = "set"
            else:
                return (_union_all(parts) if len(parts) > 1 else parts[0]), kind

    def set_inter(self):
        left, kind = self.set_primary()
        while True:
            tok = self.peek()
            if self.is_op(tok, "&") or (tok[0] == "name" and tok[1] in _AND_WORDS):
                self.advance()
                right, _ = self.set_primary()
                left = left.intersection(right)
                kind = "set"
            elif self.is_op(tok, ",", ";"):
                if kind != "rel":
                    raise self.err("comma_between_sets", tok, tok=tok[1])
                self.advance()
                right, rkind = self.set_primary()
                if rkind != "rel":
                    raise self.err("comma_between_sets", tok, tok=tok[1])
                left = left.intersection(right)
            else:
                return left, kind

    def set_primary(self):
        tok = self.peek()
        kind, value = tok[0], tok[1]
        if kind == "op":
            if value in ("[", "]"):
                return self.interval(), "set"
            if value == "(":
                shape = self.classify_paren()
                if shape == "interval":
                    return self.interval(), "set"
                if shape == "group":
                    self.advance()
                    self.enter(tok)
                    inner, _ = self.set_union()
                    end = self.advance()
                    if not self.is_op(end, ")"):
                        raise self.unexpected(end)
                    self.leave()
                    return inner, "set"
            elif value == "{":
                return self.braces(), "set"
            elif value == "empty":
                self.advance()
                return RealSet(), "set"
            elif value == "reals":
                self.advance()
                return RealSet.reals(), "set"
        elif kind == "name":
            nxt = self.peek(1)
            if value in _REALS_WORDS and not (nxt[0] == "op" and nxt[1] in _RELOPS):
                self.advance()
                return RealSet.reals(), "set"
            if value in _EMPTY_WORDS and not (nxt[0] == "op" and nxt[1] in _RELOPS):
                self.advance()
                return RealSet(), "set"
            if self.is_op(nxt, "in") or (nxt[0] == "name" and nxt[1] == "in"):
                self.check_variable_token(tok)
                self.advance()
                self.advance()
                inner, _ = self.set_primary()
                return inner, "set"
        if kind == "end":
            raise self.err("incomplete", tok)
        return self.relation_chain(), "rel"

    def classify_paren(self) -> str:
        """At '(': 'interval' ((a, b), (a, b]), 'group' (a parenthesized set or condition) or
        'expr' (an expression that starts a comparison, such as (K+1)/2 > 3)."""
        depth = 0
        has_sep = has_setop = False
        for j in range(self.i, len(self.toks)):
            kind, value = self.toks[j][0], self.toks[j][1]
            if kind == "name":
                if depth == 1 and value in _SET_WORDS:
                    has_setop = True
                continue
            if kind != "op":
                if kind == "end":
                    break
                continue
            if value in ("(", "{"):
                depth += 1
            elif value in (")", "}"):
                depth -= 1
                if depth == 0:
                    nxt = self.toks[j + 1] if j + 1 < len(self.toks) else self.toks[-1]
                    if (not has_sep and not has_setop and self.ctx.lang == "pt"
                            and not (nxt[0] == "op" and nxt[1] in _RELOPS)
                            and self.pt_pair(self.i + 1, j) is not None):
                        return "interval"  # "(0,5)" in a set: the interval (0; 5)
                    break
            elif depth == 1:
                if value in (",", ";"):
                    has_sep = True
                elif value in ("]", "["):
                    # after the separator it closes this interval, (0, 1]; before it, it can
                    # only open an inner interval (no expression holds brackets in a set)
                    return "interval" if has_sep and not has_setop else "group"
                elif value in _RELOPS or value in ("U", "|", "&", "\\", "in", "empty", "reals"):
                    has_setop = True
        if has_setop:
            return "group"
        return "interval" if has_sep else "expr"

    def interval(self):
        lang_pt = self.ctx.lang == "pt"
        open_tok = self.advance()
        self.enter(open_tok)
        lo_closed = open_tok[1] == "["
        lo_first = self.peek()
        start = self.i
        lo = self.endpoint()
        sep = self.advance()
        if lang_pt and self.is_op(sep, ")", "]", "["):
            pair = self.pt_pair(start, self.i - 1)
            if pair is not None:  # "(0,5)" in a set can only be the interval (0; 5)
                self.leave()
                return self.make_interval(open_tok, pair[0], pair[1], lo_closed, sep)
        if not self.is_op(sep, ",", ";"):
            if lang_pt and lo_first[0] == "num" and "," in self.ctx.text[lo_first[2]:lo_first[3]]:
                raise self.err("expected_sep_pt", sep,
                               text=self.ctx.text[lo_first[2]:lo_first[3]])
            if sep[0] == "end":
                raise self.err("incomplete", sep)
            raise self.err("expected_sep", sep, sep=";" if lang_pt else ",")
        hi = self.endpoint()
        close = self.advance()
        if not self.is_op(close, ")", "]", "["):
            if close[0] == "end":
                raise self.err("expected_close", close)
            raise self.unexpected(close)
        self.leave()
        return self.make_interval(open_tok, lo, hi, lo_closed, close)

    def make_interval(self, open_tok, lo, hi, lo_closed, close):
        hi_closed = close[1] == "]"
        if (lo_closed and lo.is_infinite) or (hi_closed and hi.is_infinite):
            raise self.err("infinite_closed", open_tok if lo_closed and lo.is_infinite else close)
        c = _cmp(lo, hi)
        if c > 0:
            raise self.err("reversed", open_tok)
        return RealSet([Span(lo, hi, lo_closed, hi_closed)])

    def pt_pair(self, start: int, stop: int):
        """The two integers of a lone "a,b" (optionally signed) between interval brackets."""
        toks = self.toks[start:stop]
        sign = 1
        if len(toks) == 2 and self.is_op(toks[0], "-", "+"):
            sign = -1 if toks[0][1] == "-" else 1
            toks = toks[1:]
        if len(toks) != 1 or toks[0][0] != "num":
            return None
        raw = self.ctx.text[toks[0][2]:toks[0][3]]
        m = re.fullmatch(r"([0-9]+),([0-9]+)", raw)
        if not m:
            return None
        return sympy.Integer(sign * int(m.group(1))), sympy.Integer(int(m.group(2)))

    def endpoint(self):
        tok = self.peek()
        value = self.one(self.sum_())
        self.check_constant(value, tok)
        return value

    def check_constant(self, value, tok, finite=False):
        if value.free_symbols or value.is_extended_real is not True:
            raise self.err("not_real", tok)
        if finite and value.is_infinite:
            raise self.err("point_not_finite", tok)

    def braces(self):
        open_tok = self.advance()
        self.enter(open_tok)
        if self.is_op(self.peek(), "}"):
            self.advance()
            self.leave()
            return RealSet()
        # set-builder notation: {K | K > 0}, {K : K > 0}, {K ∈ R | K > 0}
        t0, t1, t2, t3 = self.peek(), self.peek(1), self.peek(2), self.peek(3)
        builder = None
        if t0[0] == "name":
            if self.is_op(t1, "|", ":"):
                builder = 2
            elif ((self.is_op(t1, "in") or (t1[0] == "name" and t1[1] == "in"))
                  and ((t2[0] == "name" and t2[1] in _REALS_WORDS) or self.is_op(t2, "reals"))
                  and self.is_op(t3, "|", ":")):
                builder = 4
        if builder is not None:
            self.check_variable_token(t0)
            for _ in range(builder):
                self.advance()
            inner, _ = self.set_union()
            end = self.advance()
            if not self.is_op(end, "}"):
                raise self.unexpected(end)
            self.leave()
            return inner
        spans = []
        while True:
            tok = self.peek()
            value = self.one(self.sum_())
            self.check_constant(value, tok, finite=True)
            spans.append(Span(value, value, True, True))
            if len(spans) > self.limits.max_items:
                raise self.err("too_many_items", tok, max=self.limits.max_items)
            sep = self.advance()
            if self.is_op(sep, ",", ";"):
                continue
            if self.is_op(sep, "}"):
                break
            raise self.unexpected(sep)
        self.leave()
        return RealSet(spans)

    def check_variable_token(self, tok):
        node = self.resolve(tok, False)
        if node[0] != "s":
            raise self.err("expected_set", tok)
        self.use_variable(sympy.Symbol(node[1]), tok)

    def use_variable(self, sym, tok):
        if self.setvar is None:
            self.setvar = sym
        elif sym != self.setvar:
            raise self.err("wrong_variable", tok, name=str(sym), var=str(self.setvar))

    def relation_chain(self):
        first = self.peek()
        self.new_item()
        terms = [self.sum_()]
        toks = [first]
        ops = []
        while True:
            tok = self.peek()
            if tok[0] == "op" and tok[1] in _RELOPS:
                self.advance()
                ops.append((tok[1], tok))
                toks.append(self.peek())
                terms.append(self.sum_())
            else:
                break
        if not ops:
            raise self.err("expected_set", first)
        if len(ops) > 2:
            raise self.err("chain_too_long", ops[2][1])
        if len(ops) == 2:
            a, b = ops[0][0], ops[1][0]
            if not ((a in ("<", "<=") and b in ("<", "<=")) or (a in (">", ">=") and b in (">", ">="))):
                raise self.err("chain_direction", ops[1][1])
        values = [self.one(t) for t in terms]
        result = RealSet.reals()
        for k, (op, tok) in enumerate(ops):
            result = result.intersection(self.condition(values[k], op, values[k + 1], toks[k], tok))
        return result

    def condition(self, a, op, b, tok, op_tok) -> "RealSet":
        syms = a.free_symbols | b.free_symbols
        var = self.setvar
        if not syms:
            raise self.err("no_variable", op_tok, var=str(var) if var is not None else "a variable")
        if var is None:
            if len(syms) > 1:
                two = sorted(str(s) for s in syms)[:2]
                raise self.err("two_variables", op_tok, a=two[0], b=two[1])
            var = next(iter(syms))
            self.setvar = var
        elif syms != {var}:
            other = sorted(str(s) for s in syms if s != var)[0]
            raise self.err("wrong_variable", tok, name=other, var=str(var))
        if a == var and var not in b.free_symbols:
            c, rel = b, op
        elif b == var and var not in a.free_symbols:
            c, rel = a, _FLIP[op]
        else:
            try:
                f = sympy.expand(a - b)
                k1 = f.coeff(var, 1)
                k0 = f.coeff(var, 0)
                linear = (not k1.has(var) and not k0.has(var)
                          and sympy.expand(f - k1 * var - k0) == 0 and k1 != 0)
            except ParseError:
                raise
            except Exception:
                linear = False
            if not linear or k1.is_extended_real is not True:
                raise self.err("nonlinear", op_tok, var=str(var))
            s = _cmp(k1, S.Zero)
            c = -k0 / k1
            rel = op if s > 0 else _FLIP[op]
        if c.has(S.NaN, S.ComplexInfinity) or c.is_extended_real is not True:
            raise self.err("not_real", tok)
        return _relation_set(rel, c)

    # -- top level helpers --------------------------------------------------------------------
    def expect_end(self):
        tok = self.peek()
        if tok[0] != "end":
            raise self.unexpected(tok)


_CONST_VALUE = {"pi": S.Pi, "E": S.Exp1, "I": S.ImaginaryUnit, "oo": S.Infinity}
_FUNC_VALUE = {
    "sqrt": sympy.sqrt, "exp": sympy.exp, "log": sympy.log, "sin": sympy.sin,
    "cos": sympy.cos, "tan": sympy.tan, "atan": sympy.atan, "abs": sympy.Abs,
}


# --------------------------------------------------------------------------------------------
# Real sets
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Span:
    """One interval of the real line with exact endpoints (``-oo``/``oo`` allowed, always open)."""

    lo: sympy.Expr
    hi: sympy.Expr
    lo_closed: bool = False
    hi_closed: bool = False

    @property
    def is_point(self) -> bool:
        return self.lo_closed and self.hi_closed and self.lo == self.hi


def _cmp(a, b) -> int:
    """Order of two exact real values (-1, 0, 1); equal when they differ by less than 1e-40."""
    if a == b:
        return 0
    if a is S.Infinity or b is S.NegativeInfinity:
        return 1
    if a is S.NegativeInfinity or b is S.Infinity:
        return -1
    if a.is_Rational and b.is_Rational:
        return -1 if a < b else 1
    fa, fb = _approx(a), _approx(b)
    if fa is not None and fb is not None:
        scale = max(abs(fa), abs(fb), 1.0)
        if abs(fa - fb) > 1e-9 * scale:
            return 1 if fa > fb else -1
    d = a - b
    if d.is_Rational:
        return 0 if d == 0 else (1 if d > 0 else -1)
    v = sympy.re(d.evalf(50))
    if not v.is_Number:
        raise ValueError(f"cannot order {a} and {b}")
    if abs(v) < _CMP_EQUAL:
        return 0
    return 1 if v > 0 else -1


_CMP_EQUAL = sympy.Float("1e-40")


@functools.lru_cache(maxsize=4096)
def _approx(x) -> float | None:
    """A float close to a finite real value (for a quick ordering), or None."""
    try:
        v = complex(x.evalf(20))
    except (TypeError, ValueError, OverflowError):
        return None
    if v.imag or not math.isfinite(v.real):
        return None
    return v.real


def _as_endpoint(x):
    if isinstance(x, bool):
        raise TypeError("a set endpoint must be an exact number, not a bool")
    if isinstance(x, int):
        return sympy.Integer(x)
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    if isinstance(x, sympy.Basic):
        if isinstance(x, sympy.Float):
            raise TypeError("set endpoints must be exact (got a Float)")
        return x
    raise TypeError(f"a set endpoint must be an exact SymPy number, not {type(x).__name__}")


def _canonical(spans) -> list[Span]:
    items = []
    for s in spans:
        if not isinstance(s, Span):
            raise TypeError(f"a RealSet holds Span objects, not {type(s).__name__}")
        lo, hi = _as_endpoint(s.lo), _as_endpoint(s.hi)
        c = _cmp(lo, hi)
        if c > 0 or (c == 0 and not (s.lo_closed and s.hi_closed)):
            continue  # empty
        if (s.lo_closed and lo.is_infinite) or (s.hi_closed and hi.is_infinite):
            raise ValueError("an infinite endpoint of a Span must be open")
        items.append(Span(lo, hi, bool(s.lo_closed), bool(s.hi_closed)))
    if len(items) <= 1:
        return items

    def order(p: Span, q: Span) -> int:
        c = _cmp(p.lo, q.lo)
        if c:
            return c
        return (0 if p.lo_closed == q.lo_closed else (-1 if p.lo_closed else 1))

    items.sort(key=functools.cmp_to_key(order))
    out = [items[0]]
    for s in items[1:]:
        cur = out[-1]
        c = _cmp(s.lo, cur.hi)
        if c < 0 or (c == 0 and (cur.hi_closed or s.lo_closed)):
            d = _cmp(s.hi, cur.hi)
            if d > 0:
                out[-1] = Span(cur.lo, s.hi, cur.lo_closed, s.hi_closed)
            elif d == 0 and s.hi_closed and not cur.hi_closed:
                out[-1] = Span(cur.lo, cur.hi, cur.lo_closed, True)
        else:
            out.append(s)
    return out


class RealSet(tuple):
    """A subset of the real line: a tuple of disjoint, sorted ``Span`` objects (canonical:
    touching spans merge unless the shared endpoint is excluded on both sides)."""

    __slots__ = ()

    def __new__(cls, spans: Iterable[Span] = ()):
        return tuple.__new__(cls, _canonical(spans))

    @classmethod
    def reals(cls) -> "RealSet":
        return cls([Span(S.NegativeInfinity, S.Infinity, False, False)])

    @classmethod
    def point(cls, x) -> "RealSet":
        x = _as_endpoint(x)
        return cls([Span(x, x, True, True)])

    @property
    def is_empty(self) -> bool:
        return len(self) == 0

    def union(self, other: "RealSet") -> "RealSet":
        return RealSet(tuple(self) + tuple(other))

    def intersection(self, other: "RealSet") -> "RealSet":
        a, b = tuple(self), tuple(RealSet(other))
        out = []
        i = j = 0
        while i < len(a) and j < len(b):  # both sorted and disjoint: one sweep
            p, q = a[i], b[j]
            c = _cmp(p.lo, q.lo)
            if c > 0:
                lo, lc = p.lo, p.lo_closed
            elif c < 0:
                lo, lc = q.lo, q.lo_closed
            else:
                lo, lc = p.lo, p.lo_closed and q.lo_closed
            c = _cmp(p.hi, q.hi)
            if c < 0:
                hi, hc = p.hi, p.hi_closed
                i += 1
            elif c > 0:
                hi, hc = q.hi, q.hi_closed
                j += 1
            else:
                hi, hc = p.hi, p.hi_closed and q.hi_closed
                i += 1
                j += 1
            out.append(Span(lo, hi, lc, hc))
        return RealSet(out)

    def complement(self) -> "RealSet":
        out = []
        lo, lc = S.NegativeInfinity, False
        for s in self:
            out.append(Span(lo, s.lo, lc, not s.lo_closed))
            lo, lc = s.hi, not s.hi_closed
        out.append(Span(lo, S.Infinity, lc, False))
        return RealSet(out)

    def difference(self, other: "RealSet") -> "RealSet":
        return self.intersection(RealSet(other).complement())

    def contains(self, x) -> bool:
        x = _as_endpoint(x)
        for s in self:
            c_lo, c_hi = _cmp(x, s.lo), _cmp(x, s.hi)
            if (c_lo > 0 or (c_lo == 0 and s.lo_closed)) and (c_hi < 0 or (c_hi == 0 and s.hi_closed)):
                return True
        return False

    def __repr__(self) -> str:
        return f"RealSet({list(self)!r})"


def _union_all(parts) -> RealSet:
    return RealSet([span for part in parts for span in part])


def _relation_set(rel: str, c) -> RealSet:
    finite = not c.is_infinite
    if rel == ">":
        return RealSet([Span(c, S.Infinity, False, False)])
    if rel == ">=":
        return RealSet([Span(c, S.Infinity, finite, False)])
    if rel == "<":
        return RealSet([Span(S.NegativeInfinity, c, False, False)])
    if rel == "<=":
        return RealSet([Span(S.NegativeInfinity, c, False, finite)])
    if rel == "=":
        return RealSet.point(c) if finite else RealSet()
    # "!="
    return RealSet.point(c).complement() if finite else RealSet.reals()


# --------------------------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Relation:
    """A single comparison ``lhs op rhs``; ``op`` is one of ``<  <=  >  >=  =  !=``."""

    lhs: sympy.Expr
    op: str
    rhs: sympy.Expr


_Names = Iterable[str] | None
_Aliases = Mapping[str, str] | None


def parse_expr(text: str, *, names: _Names = None, aliases: _Aliases = None, lang: str = "en",
               limits: Limits | None = None, imaginary: bool = True) -> sympy.Expr:
    """One expression -> an exact SymPy expression (``"7.5"`` -> ``Rational(15, 2)``)."""
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    p = _Parser(_prepare(text, ctx), ctx)
    node = p.sum_()
    p.expect_end()
    return p.one(node)


def parse_relation(text: str, *, names: _Names = None, aliases: _Aliases = None,
                   lang: str = "en", limits: Limits | None = None,
                   imaginary: bool = True) -> Relation:
    """One comparison ``a < b``, ``a <= b``, ``a > b``, ``a >= b``, ``a = b`` or ``a != b``."""
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    p = _Parser(_prepare(text, ctx), ctx)
    lhs = p.sum_()
    tok = p.peek()
    if not (tok[0] == "op" and tok[1] in _RELOPS):
        if tok[0] == "end":
            raise p.err("expected_relation", tok)
        raise p.unexpected(tok)
    op = tok[1]
    p.advance()
    rhs = p.sum_()
    tok = p.peek()
    if tok[0] == "op" and tok[1] in _RELOPS:
        raise p.err("one_relation", tok)
    p.expect_end()
    a = p.one(lhs)
    b = p.one(rhs)
    return Relation(a, op, b)


def parse_set(text: str, *, variable: str | None = None, names: _Names = None,
              aliases: _Aliases = None, lang: str = "en", limits: Limits | None = None,
              imaginary: bool = True) -> RealSet:
    """A subset of the real line: intervals ``(a, b]``, ``]a, b[``, ``[a, b)``, inequalities
    ``K > 7.5``, ``7.5 < K < 20``, ``K > 0 and K != 1``, points ``{3}``, ``R``, ``{}``, combined
    with unions (``U ∪ or ou |``), intersections (``and e & ∧ ∩``, a comma between
    inequalities) and differences (``\\``). Endpoints must be real constants."""
    if variable is not None:
        variable = _declared(variable)
        if names is not None:
            names = set(names) | {variable}
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    p = _Parser(_prepare(text, ctx), ctx, mode="set")
    if variable is not None:
        p.setvar = sympy.Symbol(ctx.aliases.get(variable, variable))
    result, _ = p.set_union()
    p.expect_end()
    return result


def _strip_outer(toks: list[tuple], seps: tuple[str, ...]) -> list[tuple]:
    """Drop brackets around a whole list, ``[1, 2]``, ``{1, 2}`` or ``(1, 2)``."""
    body = [t for t in toks if t[0] != "nl"]
    if len(body) < 3 or body[0][0] != "op" or body[0][1] not in _OPEN_CLOSE:
        return toks
    open_, close = body[0][1], _OPEN_CLOSE[body[0][1]]
    depth = 0
    has_sep = False
    for k, t in enumerate(body[:-1]):
        if t[0] == "op":
            if t[1] in _OPEN_CLOSE:
                depth += 1
            elif t[1] in (")", "]", "}"):
                depth -= 1
                if depth == 0 and k < len(body) - 2:
                    return toks  # the first bracket closes before the end
            elif depth == 1 and t[1] in seps:
                has_sep = True
    last = body[-2]
    if not (last[0] == "op" and last[1] == close):
        return toks
    if open_ == "(" and not has_sep:
        return toks
    first_i = toks.index(body[0])
    last_i = toks.index(last)
    inner = toks[first_i + 1:last_i] + toks[last_i + 1:]
    return inner


def parse_list(text: str, *, names: _Names = None, aliases: _Aliases = None, lang: str = "en",
               limits: Limits | None = None, imaginary: bool = True) -> list[sympy.Expr]:
    """Items separated by ``,`` or ``;`` (under ``pt`` a comma between digits is decimal) or
    line breaks, optionally in brackets; ``a ± b`` gives the two items ``a + b`` and ``a - b``.
    A sign with a space before it and none after (``-1 -2``) is refused as ambiguous."""
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    toks = _prepare(text, ctx, keep_newlines=True)
    toks = _strip_outer(toks, (",", ";"))
    p = _Parser(toks, ctx, mode="list")
    out: list[sympy.Expr] = []
    _skip_newlines(p)
    while p.peek()[0] != "end":
        tok = p.peek()
        if p.is_op(tok, ",", ";"):
            raise p.err("missing_item", tok, tok=tok[1])
        p.new_item()
        out.extend(p.finish(p.sum_(), allow_pm=True))
        if len(out) > ctx.limits.max_items:
            raise p.err("too_many_items", tok, max=ctx.limits.max_items)
        sep = p.peek()
        if p.is_op(sep, ",", ";") or sep[0] == "nl":
            p.advance()
            _skip_newlines(p)
        elif sep[0] != "end":
            raise p.unexpected(sep)
    return out


def _skip_newlines(p: _Parser):
    while p.peek()[0] == "nl":
        p.advance()


def parse_assignments(text: str, *, names: _Names = None, aliases: _Aliases = None,
                      lang: str = "en", limits: Limits | None = None,
                      imaginary: bool = True) -> dict[str, sympy.Expr]:
    """``K_P = 9, K_D = 2`` (also ``;``, line breaks, ``e``/``and``) -> ``{"K_P": 9, "K_D": 2}``
    with canonical names (aliases applied), in the order written; a name given twice is an
    error."""
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    p = _Parser(_prepare(text, ctx, keep_newlines=True), ctx, mode="assign")
    out: dict[str, sympy.Expr] = {}
    _skip_newlines(p)
    while p.peek()[0] != "end":
        tok = p.advance()
        if tok[0] != "name" or not p.is_op(p.peek(), "="):
            raise p.err("expected_assignment", tok)
        name = _assigned_name(p, tok)
        p.advance()  # '='
        p.new_item()
        if name in out:
            raise p.err("duplicate_assignment", tok, name=name)
        out[name] = p.one(p.sum_())
        if len(out) > ctx.limits.max_items:
            raise p.err("too_many_items", tok, max=ctx.limits.max_items)
        sep = p.peek()
        if p.is_op(sep, ",", ";") or sep[0] == "nl" or p.assign_separator(0):
            p.advance()
            _skip_newlines(p)
        elif sep[0] != "end":
            raise p.unexpected(sep)
    return out


def _assigned_name(p: _Parser, tok) -> str:
    ctx = p.ctx
    name = tok[1]
    if name in ctx.aliases:
        return ctx.aliases[name]
    if ctx.names is not None:
        if name in ctx.names:
            return name
        raw = ctx.text[tok[2]:tok[3]]
        if raw[0] in GREEK and len(raw) > 1 and raw[1] != "_":
            cand = GREEK[raw[0]] + "_" + raw[1:]
            if cand in ctx.names:
                return cand
        allowed = sorted(ctx.names | set(ctx.aliases))
        shown = ", ".join(allowed[:8]) + (", …" if len(allowed) > 8 else "")
        raise p.err("unknown_name", tok, name=_show(name),
                    allowed=f" (allowed: {shown})" if allowed else "",
                    allowed_pt=f" (permitidos: {shown})" if allowed else "")
    if name in _BANNED:
        raise p.err("forbidden_name", tok, name=_show(name))
    if name in RESERVED_NAMES or name in _FUNCTION_WORDS or not is_valid_name(name):
        raise p.err("not_assignable", tok, name=_show(name))
    return name


def parse_table(text: str, *, names: _Names = None, aliases: _Aliases = None, lang: str = "en",
                limits: Limits | None = None, imaginary: bool = True) -> list[list[sympy.Expr]]:
    """A table (such as a Routh array) -> list of rows, each a list of values.

    Rows are separated by line breaks, and also by ``;`` or ``|`` in English, by ``|`` in
    Portuguese. Entries are separated by ``,`` (and ``;`` in Portuguese); when a row has no such
    separator, by spaces: ``1 -3 2`` has three entries, while a lone operator joins its
    neighbours (``2ε + 1  3`` has two). A row label ending in ``:`` (``s^3: 1 2``) is dropped, and
    blank rows are skipped. The nested form ``[[1, 2], [3, 4]]`` is accepted too."""
    ctx = _Ctx(names, aliases, lang, limits, imaginary)
    toks = _prepare(text, ctx, keep_newlines=True)
    row_seps = ("|",) if ctx.lang == "pt" else (";", "|")
    entry_seps = (";", ",") if ctx.lang == "pt" else (",",)
    body = toks[:-1]
    rows_toks = _nested_rows(body)
    if rows_toks is None:
        rows_toks = _split_top(body, lambda t: t[0] == "nl" or (t[0] == "op" and t[1] in row_seps))
    p = _Parser(toks, ctx)
    table: list[list[sympy.Expr]] = []
    cells = 0
    for row in rows_toks:
        row = _drop_label(row, ctx.text)
        if not row:
            continue
        if any(_depth0(row, lambda t: t[0] == "op" and t[1] in entry_seps)):
            entries = _split_top(row, lambda t: t[0] == "op" and t[1] in entry_seps)
            for e in entries:
                if not e:
                    raise p.err("missing_item", row[0], tok=",")
        else:
            entries = _space_chunks(row)
        values = []
        for e in entries:
            values.append(_parse_chunk(e, ctx))
            cells += 1
            if cells > ctx.limits.max_items:
                raise p.err("too_many_items", e[0], max=ctx.limits.max_items)
        table.append(values)
    if not table:
        raise _error("empty")
    return table


def _depth0(toks, pred):
    depth = 0
    for t in toks:
        if t[0] == "op":
            if t[1] in ("(", "[", "{"):
                depth += 1
            elif t[1] in (")", "]", "}"):
                depth -= 1
        yield depth == 0 and pred(t)


def _split_top(toks, pred) -> list[list[tuple]]:
    out: list[list[tuple]] = [[]]
    for t, is_sep in zip(toks, _depth0(toks, pred)):
        if is_sep:
            out.append([])
        else:
            out[-1].append(t)
    return out


def _nested_rows(body):
    """Rows of ``[[1, 2], [3, 4]]``, or None when the text is not in that form."""
    b = [t for t in body if t[0] != "nl"]
    if len(b) < 4 or not (b[0][0] == "op" and b[0][1] == "[" and b[1][0] == "op" and b[1][1] == "["):
        return None
    if not (b[-1][0] == "op" and b[-1][1] == "]"):
        return None
    inner = b[1:-1]
    rows = []
    for part in _split_top(inner, lambda t: t[0] == "op" and t[1] in (",", ";")):
        if len(part) < 2 or not (part[0][1] == "[" and part[-1][1] == "]"):
            return None
        rows.append(part[1:-1])
    return rows


_LABEL_RE = re.compile(r"[A-Za-z][0-9]*(\^\(?[0-9]+\)?)?\Z")


def _drop_label(row, text):
    """Drop a Routh-style row label: ``s^3:``, ``s3:``, ``s³:``, ``s:``."""
    for k, t in enumerate(row):
        if t[0] == "op" and t[1] == ":":
            label = text[row[0][2]:row[k - 1][3]].replace(" ", "") if k else ""
            if _LABEL_RE.match(label):
                return row[k + 1:]
            return row
    return row


def _space_chunks(row) -> list[list[tuple]]:
    chunks: list[list[tuple]] = []
    depth = 0
    for t in row:
        if t[0] == "nl":
            continue
        if (not chunks) or (t[4] and depth == 0):
            chunks.append([t])
        else:
            chunks[-1].append(t)
        if t[0] == "op":
            if t[1] in ("(", "[", "{"):
                depth += 1
            elif t[1] in (")", "]", "}"):
                depth -= 1
    out: list[list[tuple]] = []
    glue_next = False
    for ch in chunks:
        only_ops = all(t[0] == "op" and t[1] in _BINOPS for t in ch)
        starts_binary = ch[0][0] == "op" and ch[0][1] in ("*", "/", "^")
        if out and (glue_next or only_ops or starts_binary):
            out[-1].extend(ch)
        else:
            out.append(list(ch))
        glue_next = ch[-1][0] == "op" and ch[-1][1] in _BINOPS
    return out


def _parse_chunk(chunk, ctx: _Ctx):
    end = chunk[-1]
    toks = [t for t in chunk if t[0] != "nl"] + [("end", None, end[3], end[3], False)]
    p = _Parser(toks, ctx)
    node = p.sum_()
    p.expect_end()
    return p.one(node)
