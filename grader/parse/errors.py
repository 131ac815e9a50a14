"""What a parse error says: ``ParseError`` and the catalogue of its messages (English and
Portuguese, each with a stable note)."""

from __future__ import annotations

__all__ = ["ParseError", "MESSAGES", "error", "show"]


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


#: key -> (note, English, Portuguese); the texts are ``str.format`` templates
MESSAGES: dict[str, tuple[str, str, str]] = {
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


def error(key: str, pos: int | None = None, **kw) -> ParseError:
    """The ParseError of catalogue entry ``key``, its templates filled with ``kw``; a position
    (0-based, in the original text) is appended as "(character N)"."""
    note, en, pt = MESSAGES[key]
    en = en.format(**kw)
    pt = pt.format(**kw)
    if pos is not None:
        en += f" (character {pos + 1})"
        pt += f" (caractere {pos + 1})"
    return ParseError(en, note, pos, pt)


def show(text: str, limit: int = 24) -> str:
    """Student text quoted inside a one-line message."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"
