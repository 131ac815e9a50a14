"""Feedback texts of the grader, in Portuguese and English.

Each message has an id (the machine-readable side lives in ``Verdict.note``; several notes may
share a message) and a ``str.format`` template per language. Parameters that are lists (names,
row numbers) are joined the way each language writes a list. Nothing here imports SymPy.
"""

from __future__ import annotations

LANGS = ("en", "pt")

_TEXTS: dict[str, dict[str, str]] = {
    # --- general -----------------------------------------------------------------------------
    "understood": {"en": "Understood: {value}", "pt": "Entendi: {value}"},
    "correct": {"en": "Correct.", "pt": "Correto."},
    "correct-exact": {"en": "Correct. Exact value: {exact}.",
                      "pt": "Correto. Valor exato: {exact}."},
    "approximate": {"en": "Correct (within the tolerance). Exact value: {exact}.",
                    "pt": "Correto (dentro da tolerância). Valor exato: {exact}."},
    "wrong": {"en": "Not correct.", "pt": "Incorreto."},
    "unparsable": {"en": "Could not read the answer: {detail}",
                   "pt": "Não foi possível ler a resposta: {detail}"},
    "timeout": {"en": "Could not grade — try a simpler form.",
                "pt": "Não foi possível corrigir — tente uma forma mais simples."},
    "worker-error": {"en": "Could not grade — try a simpler form.",
                     "pt": "Não foi possível corrigir — tente uma forma mais simples."},
    "mistake": {"en": "Not correct: this is a known mistake.",
                "pt": "Incorreto: este é um erro conhecido."},
    # --- numbers -----------------------------------------------------------------------------
    "not-exact": {"en": "Close, but an exact value is asked for (a fraction, a root…), "
                        "not a decimal approximation.",
                  "pt": "Perto, mas é pedido o valor exato (uma fração, uma raiz…), "
                        "não uma aproximação decimal."},
    "not-integer": {"en": "Not correct: the answer is an integer.",
                    "pt": "Incorreto: a resposta é um número inteiro."},
    "not-real": {"en": "Not correct: the answer is a real number.",
                 "pt": "Incorreto: a resposta é um número real."},
    "not-number": {"en": "a number was expected.", "pt": "era esperado um número."},
    "wrong-sign": {"en": "Not correct: the sign is wrong.",
                   "pt": "Incorreto: o sinal está errado."},
    "conjugate": {"en": "Not correct: that is the complex conjugate.",
                  "pt": "Incorreto: esse é o conjugado complexo."},
    "constant-factor": {"en": "Not correct: off by a constant factor.",
                        "pt": "Incorreto: difere por um fator constante."},
    "infinite": {"en": "Not correct: the value is not infinite.",
                 "pt": "Incorreto: o valor não é infinito."},
    "finite": {"en": "Not correct: the value is not finite.",
               "pt": "Incorreto: o valor não é finito."},
    # --- lists -------------------------------------------------------------------------------
    "extra-items": {"en": "Not correct: every expected value is there, plus {count} more.",
                    "pt": "Incorreto: todos os valores esperados estão lá, e mais {count}."},
    "missing-items": {"en": "The values given are right, but {count} missing.",
                      "pt": "Os valores dados estão certos, mas falta(m) {count}."},
    "missing-conjugate": {"en": "Not correct: a complex value appears without its conjugate.",
                          "pt": "Incorreto: um valor complexo aparece sem o seu conjugado."},
    "wrong-items": {"en": "Not correct: {right} of the {total} values are right.",
                    "pt": "Incorreto: {right} dos {total} valores estão certos."},
    "wrong-items-none": {"en": "Not correct: none of the values is right.",
                         "pt": "Incorreto: nenhum dos valores está certo."},
    # --- expressions, transfer functions, polynomials ----------------------------------------
    "cancelled-pole-zero": {
        "en": "Correct. Note: your form has a pole-zero pair that cancels ({factor}).",
        "pt": "Correto. Observação: a sua forma tem um par polo-zero que se cancela ({factor})."},
    "cancelled-pole-zero-forbidden": {
        "en": "Not correct as a system: your form has a pole-zero cancellation ({factor}) "
              "that the system does not have.",
        "pt": "Incorreto como sistema: a sua forma tem um cancelamento polo-zero ({factor}) "
              "que o sistema não tem."},
    "missing-pole-zero": {
        "en": "Equal after cancellation, but the system keeps a pole-zero pair that your form "
              "cancelled; do not cancel it.",
        "pt": "Igual depois de cancelar, mas o sistema mantém um par polo-zero que a sua forma "
              "cancelou; não o cancele."},
    "not-polynomial": {"en": "Not correct: a polynomial in {var} was expected.",
                       "pt": "Incorreto: era esperado um polinômio em {var}."},
    "not-rational": {"en": "Not correct: a rational function of {var} was expected.",
                     "pt": "Incorreto: era esperada uma função racional de {var}."},
    "wrong-degree": {"en": "Not correct: the degree is wrong.",
                     "pt": "Incorreto: o grau está errado."},
    # --- sets --------------------------------------------------------------------------------
    "endpoint-closed": {"en": "Almost: the bounds are right, but {value} must not be included "
                              "(open endpoint).",
                        "pt": "Quase: os limites estão certos, mas {value} não deve ser "
                              "incluído (extremo aberto)."},
    "endpoint-open": {"en": "Almost: the bounds are right, but {value} must be included "
                            "(closed endpoint).",
                      "pt": "Quase: os limites estão certos, mas {value} deve ser incluído "
                            "(extremo fechado)."},
    "missing-lower-bound": {"en": "The upper bound is right, but a lower bound is missing.",
                            "pt": "O limite superior está certo, mas falta um limite inferior."},
    "missing-upper-bound": {"en": "The lower bound is right, but an upper bound is missing.",
                            "pt": "O limite inferior está certo, mas falta um limite superior."},
    "missing-lower-bound-only": {"en": "Not correct: a lower bound is missing.",
                                 "pt": "Incorreto: falta um limite inferior."},
    "missing-upper-bound-only": {"en": "Not correct: an upper bound is missing.",
                                 "pt": "Incorreto: falta um limite superior."},
    "extra-bound": {"en": "Not correct: the set has a bound at {value} where it should go on "
                          "without bound.",
                    "pt": "Incorreto: o conjunto tem um limite em {value} onde deveria ser "
                          "ilimitado."},
    "wrong-endpoint": {"en": "The {side} bound is right, but the {other} bound is wrong.",
                       "pt": "O limite {side} está certo, mas o limite {other} está errado."},
    "missing-excluded-point": {"en": "Almost: a point where the condition fails must be "
                                     "excluded from the set.",
                               "pt": "Quase: é preciso excluir do conjunto um ponto em que a "
                                     "condição falha."},
    "union-missing-part": {"en": "Each interval given is right, but part of the set is missing.",
                           "pt": "Cada intervalo dado está certo, mas falta uma parte do "
                                 "conjunto."},
    "extra-excluded-point": {"en": "Not correct: the set leaves out a point it should "
                                   "include.",
                             "pt": "Incorreto: o conjunto deixa de fora um ponto que deveria "
                                   "incluir."},
    "extra-part": {"en": "Not correct: the set has a part it should not have.",
                   "pt": "Incorreto: o conjunto tem uma parte que não deveria ter."},
    "not-a-range": {"en": "Not correct: that is a single value; the answer is a set of values "
                          "(an interval, or a union of intervals).",
                    "pt": "Incorreto: isso é um só valor; a resposta é um conjunto de valores "
                          "(um intervalo, ou uma união de intervalos)."},
    "empty-set": {"en": "Not correct: the set is not empty.",
                  "pt": "Incorreto: o conjunto não é vazio."},
    "not-empty-set": {"en": "Not correct: the set is empty.",
                      "pt": "Incorreto: o conjunto é vazio."},
    "side-lower": {"en": "lower", "pt": "inferior"},
    "side-upper": {"en": "upper", "pt": "superior"},
    # --- assignments -------------------------------------------------------------------------
    "assign-right": {"en": "Right: {names}.", "pt": "Certo: {names}."},
    "assign-wrong": {"en": "Wrong: {names}.", "pt": "Errado: {names}."},
    "assign-missing": {"en": "Missing: {names}.", "pt": "Faltando: {names}."},
    "assign-extra": {"en": "Not asked for: {names}.", "pt": "Não pedido: {names}."},
    # --- choice, yes/no ----------------------------------------------------------------------
    "choice-unknown": {"en": "answer with one of the options {options}.",
                       "pt": "responda com uma das opções {options}."},
    "yesno-unknown": {"en": "answer yes or no.", "pt": "responda sim ou não."},
    "yes": {"en": "yes", "pt": "sim"},
    "no": {"en": "no", "pt": "não"},
    "too-long": {"en": "the answer is too long.", "pt": "a resposta é longa demais."},
    "empty": {"en": "the answer is empty.", "pt": "a resposta está vazia."},
    # --- tables ------------------------------------------------------------------------------
    "wrong-rows": {"en": "Not correct: wrong rows: {rows} (of {total}).",
                   "pt": "Incorreto: linhas erradas: {rows} (de {total})."},
    "wrong-row-count": {"en": "Not correct: the table has {count} rows; {total} were expected.",
                        "pt": "Incorreto: a tabela tem {count} linhas; eram esperadas {total}."},
    "wrong-signs": {"en": "Not correct: the signs of the first column are not right.",
                    "pt": "Incorreto: os sinais da primeira coluna não estão certos."},
    # --- CLI ---------------------------------------------------------------------------------
    "cli-result-correct": {"en": "Result: correct (score {score})",
                           "pt": "Resultado: correto (nota {score})"},
    "cli-result-wrong": {"en": "Result: not correct (score {score})",
                         "pt": "Resultado: incorreto (nota {score})"},
    "cli-result-ungraded": {"en": "Result: not graded", "pt": "Resultado: não corrigido"},
    "cli-note": {"en": "Note: {note}", "pt": "Nota técnica: {note}"},
}

_AND = {"en": " and ", "pt": " e "}


def norm_lang(lang: str | None) -> str:
    """``"pt"``, ``"pt-BR"``, ``"pt_BR"`` -> ``"pt"``; ``"en-US"`` -> ``"en"``; else ValueError."""
    if lang is None:
        return "en"
    if not isinstance(lang, str):
        raise ValueError(f"language must be 'pt' or 'en', not {lang!r}")
    base = lang.strip().lower().replace("_", "-").split("-", 1)[0]
    if base not in LANGS:
        raise ValueError(f"language must be 'pt' or 'en', not {lang!r}")
    return base


def join_list(items, lang: str) -> str:
    """``["a", "b", "c"]`` -> ``"a, b and c"`` (``"a, b e c"`` in pt)."""
    items = [str(i) for i in items]
    if not items:
        return ""
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + _AND[lang] + items[-1]


def text(key: str, lang: str, **params) -> str:
    """The message ``key`` in ``lang`` with ``params`` filled in (lists joined per language)."""
    template = _TEXTS[key][lang]
    filled = {k: (join_list(v, lang) if isinstance(v, (list, tuple)) else v)
              for k, v in params.items()}
    return template.format(**filled)


def has(key: str) -> bool:
    return key in _TEXTS


def pick(texts, lang: str, default: str | None = None) -> str | None:
    """A text given in a key: a plain string, or a mapping language -> string (falls back to
    the other language, then to ``default``)."""
    if texts is None:
        return default
    if isinstance(texts, str):
        return texts
    if isinstance(texts, dict):
        for candidate in (lang, "en", "pt"):
            value = texts.get(candidate)
            if isinstance(value, str) and value:
                return value
        for value in texts.values():
            if isinstance(value, str) and value:
                return value
    return default


def format_score(score: float, lang: str) -> str:
    out = f"{score:.2f}"
    return out.replace(".", ",") if lang == "pt" else out
