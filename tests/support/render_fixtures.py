"""Variants built by hand for the renderer tests (no kind involved): three exercises, two students."""

from __future__ import annotations

import math

from exgen.model.variant import (
    Figure,
    OracleCheck,
    ProblemSet,
    Question,
    Step,
    Student,
    StudentSheet,
    Table,
    TableRow,
    Variant,
)


def _routh(k: int) -> Variant:
    table = Table(
        rows=(
            TableRow("s^4", ("1", "3", "K")),
            TableRow("s^3", ("2", "6")),
            TableRow("s^2", (r"\varepsilon", "K"),
                     note={"pt": "zero na 1ª coluna substituído por ε",
                           "en": "zero in the first column replaced by ε"}),
            TableRow("s^1", (r"\frac{6\varepsilon - 2K}{\varepsilon}",)),
            TableRow("s^0", ("K",)),
        ),
        caption={"pt": "Tabela de Routh com $\\varepsilon$", "en": "Routh table with $\\varepsilon$"},
    )
    aux = Table(
        rows=(
            TableRow("s^3", ("1", "4")),
            TableRow("s^2", ("2", "8")),
            TableRow("s^1", ("4",), note={"pt": "linha de zeros: derivada de $A(s) = 2s^2 + 8$",
                                          "en": "row of zeros: derivative of $A(s) = 2s^2 + 8$"}),
            TableRow("s^0", ("8",)),
        ),
    )
    statement = {
        "pt": (f"Considere o sistema em malha fechada com equação característica "
               f"$s^4 + 2s^3 + 3s^2 + 6s + K = 0$ e ganho_{k} ajustável.\n\n"
               "Atenção: 100% das raízes & o **ganho crítico** importam.\n\n"
               "- use a tabela de Routh\n- trate os casos especiais"),
        "en": (f"Consider the closed loop with characteristic equation "
               f"$s^4 + 2s^3 + 3s^2 + 6s + K = 0$ and adjustable gain_{k}.\n\n"
               "Note: 100% of the roots & the **critical gain** matter.\n\n"
               "- use the Routh table\n- handle the special cases"),
    }
    return Variant(
        exercise="ex1",
        kind="routh",
        key=f"a3f9c{k}",
        title={"pt": "Estabilidade por Routh–Hurwitz", "en": "Routh–Hurwitz stability"},
        params={"K": "K"},
        statement=statement,
        questions=(
            Question(
                id="range",
                prompt={"pt": "Para que valores de $K$ o sistema é estável?",
                        "en": "For which $K$ is the loop stable?"},
                answer={"type": "set", "expected": "EmptySet", "variable": "K", "names": ["K"],
                        "rtol": 1e-3, "mistakes": [
                            {"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                             "score": 0,
                             "feedback": {"pt": "Coeficientes positivos não bastam.",
                                          "en": "Positive coefficients are not enough."}}]},
                points=2,
                solution={"pt": "Nenhum: $K \\in \\emptyset$.", "en": "None: $K \\in \\emptyset$."},
            ),
            Question(
                id="rhp",
                prompt={"pt": "Quantas raízes no semiplano direito para $K = 1$?",
                        "en": "How many right-half-plane roots for $K = 1$?"},
                answer={"type": "integer", "expected": "2"},
                points=1.5,
                solution={"pt": "Duas (duas trocas de sinal).", "en": "Two (two sign changes)."},
            ),
        ),
        steps=(
            Step(title={"pt": "Tabela de Routh", "en": "Routh table"},
                 body={"pt": "O zero na primeira coluna é trocado por $\\varepsilon \\to 0^+$.",
                       "en": "The zero in the first column becomes $\\varepsilon \\to 0^+$."},
                 table=table),
            Step(title={"pt": "Polinômio auxiliar", "en": "Auxiliary polynomial"},
                 body={"pt": "$$A(s) = 2s^2 + 8, \\quad \\frac{dA}{ds} = 4s$$",
                       "en": "$$A(s) = 2s^2 + 8, \\quad \\frac{dA}{ds} = 4s$$"},
                 table=aux),
        ),
        tables=(Table(rows=(TableRow("s^4", ("1", "3", "K")), TableRow("s^3", ("2", "6")),
                            TableRow("s^2", ("", ""))),
                      header=("", "", "", "")),),
        checks=(OracleCheck("roots", "numpy.roots at K = 1: 2 in the RHP"),
                OracleCheck("stability-set", "120 sample gains agree")),
        seed="00ff",
    )


def _ess(k: int) -> Variant:
    t = [i * 0.05 for i in range(201)]
    r = [1.0 for _ in t]
    y = [1.0 - (1.0 / (1 + k)) - math.exp(-x) * math.cos(2 * x) * (k / (1 + k)) for x in t]
    e = 1.0 / (1 + k)
    fig = Figure(
        name="step",
        kind="response",
        data={"t": t,
              "series": [{"label": {"pt": "$r(t)$", "en": "$r(t)$"}, "y": r, "style": "dashed"},
                         {"label": {"pt": "$y(t)$", "en": "$y(t)$"}, "y": y}],
              "mark": {"t": 9.0, "y0": 1.0 - e, "y1": 1.0,
                       "label": {"pt": "$e_{ss}$", "en": "$e_{ss}$"}}},
        caption={"pt": "Resposta ao degrau; o erro em regime está marcado.",
                 "en": "Step response; the steady-state error is marked."},
    )
    return Variant(
        exercise="ex2",
        kind="ess",
        key=f"b81d0{k}",
        title={"pt": "Erro em regime permanente", "en": "Steady-state error"},
        params={"K": str(k)},
        statement={"pt": f"Para $G(s) = \\frac{{{k}}}{{s + 1}}$ com realimentação unitária, "
                         "calcule o erro ao degrau unitário (entrada em #1).",
                   "en": f"For $G(s) = \\frac{{{k}}}{{s + 1}}$ with unity feedback, "
                         "find the error to a unit step (input #1)."},
        questions=(
            Question(id="ess", prompt={"pt": "Quanto vale $e_{ss}$?", "en": "What is $e_{ss}$?"},
                     answer={"type": "number", "expected": f"1/{1 + k}", "rtol": 1e-3,
                             "mistakes": [{"expected": f"1/{k}", "note": "mistake:1/Kp",
                                           "score": 0,
                                           "feedback": {"pt": "É 1/(1+Kp), não 1/Kp.",
                                                        "en": "It is 1/(1+Kp), not 1/Kp."}}]},
                     points=1,
                     solution={"pt": f"$e_{{ss}} = \\frac{{1}}{{1 + K_p}} = \\frac{{1}}{{{1 + k}}}$",
                               "en": f"$e_{{ss}} = \\frac{{1}}{{1 + K_p}} = \\frac{{1}}{{{1 + k}}}$"}),
        ),
        steps=(
            Step(title={"pt": "Constante de posição", "en": "Position constant"},
                 body={"pt": f"$K_p = \\lim_{{s \\to 0}} G(s) = {k}$",
                       "en": f"$K_p = \\lim_{{s \\to 0}} G(s) = {k}$"}),
            Step(title={"pt": "Resposta", "en": "Response"},
                 body={"pt": "A saída não alcança a referência.",
                       "en": "The output does not reach the reference."},
                 figure="step"),
        ),
        figures=(fig,),
        checks=(OracleCheck("dcgain", f"final value {1 - e:.6f}"),),
    )


def _pd(k: int) -> Variant:
    fig = Figure(
        name="pz",
        kind="pole-zero",
        data={"poles": [[-2.0, 2.0 + k], [-2.0, -2.0 - k], [0.0, 0.0], [0.0, 0.0]],
              "zeros": [[-4.5, 0.0]]},
        caption={"pt": "Polos (×) e zeros (○) em malha fechada.",
                 "en": "Closed-loop poles (×) and zeros (○)."},
    )
    return Variant(
        exercise="ex3",
        kind="pd",
        key=f"c0ffe{k}",
        title={"pt": "Projeto PD", "en": "PD design"},
        params={"zeta": "1/2"},
        statement={"pt": "Projete $K_P$ e $K_D$ para $\\zeta = 0{,}5$ e $\\omega_n = 4$ rad/s.",
                   "en": "Design $K_P$ and $K_D$ for $\\zeta = 0.5$ and $\\omega_n = 4$ rad/s."},
        questions=(
            Question(id="gains", prompt={"pt": "Quais os ganhos?", "en": "Which gains?"},
                     answer={"type": "assignments", "expected": {"K_P": "16", "K_D": "2"}},
                     points=3,
                     solution={"pt": "$K_P = 16$, $K_D = 2$", "en": "$K_P = 16$, $K_D = 2$"}),
        ),
        steps=(Step(title={"pt": "Polos", "en": "Poles"}, body={"pt": "Veja o mapa.", "en": "See the map."},
                    figure="pz"),),
        figures=(fig,),
        checks=(OracleCheck("closed-loop-poles", "max distance 1e-12"),),
    )


STUDENTS = (Student("s001", "João Conceição", "joao@example.org"), Student("s002", "Ana O'Hara"))


def make_pset() -> ProblemSet:
    sheets = tuple(
        StudentSheet(student, (_routh(n), _ess(n + 2), _pd(n)))
        for n, student in enumerate(STUDENTS, 1)
    )
    return ProblemSet(
        id="week-05",
        title={"pt": "Lista 5 — Controle & Estabilidade", "en": "Set 5 — Control & Stability"},
        languages=("pt", "en"),
        sheets=sheets,
    )
