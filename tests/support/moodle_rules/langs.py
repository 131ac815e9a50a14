"""The language strings the ports need, for the site languages ``en`` and ``pt_br``.

``get_string(key, component, a, lang)`` substitutes ``{$a}`` and ``{$a->name}`` as Moodle's
``get_string`` does. Every string carries where it was read:

- en, from moodle/moodle: ``question/type/multianswer/lang/en/qtype_multianswer.php``
  (subqresponse, questionsmissing), ``mod/quiz/report/responses/lang/en/quiz_responses.php``
  (responsex, rightanswerx, responsesfilename), ``public/mod/quiz/lang/en/quiz.php`` @b1b5f263
  (attemptstate "Status", startedon "Started", timecompleted "Completed", attemptduration
  "Duration", state*), the same values as the 4.5.6 snapshot paulkennethsq1/hrsq1 @331a074e
  (which also shows ``quiz:grade`` deprecated since 4.4, hence ``gradenoun``; and no
  ``statesubmitted``/``statenotstarted`` yet, so they are 5.x and left out),
  ``public/lang/en/moodle.php`` @2bffcbfc (firstname, lastname, idnumber, username, gradenoun,
  hour(s), min(s), now), ``lang/en/langconfig.php`` @001b299e (decsep, thousandssep,
  strftimedatetime).
- pt_br: not in moodle/moodle. Read from copies of Moodle's pt_br pack: Gui5002/moodle_atualizado
  (pack "version 3.11": langconfig, qtype_multianswer, quiz_responses, quiz, moodle) and
  sistemas-internos/moodledata (pack MOODLE_35_STABLE: langconfig, same decsep/thousandssep).
  The 3.11 pack translates the 4.0-era English ("State", "Time taken"); a 4.5 pack may have
  re-translated "Status"/"Duration". Entries marked ``inferred`` or ``recalled`` were not read
  in the source but deduced (e.g. pt_br lastname from ``missinglastname``) or known; tests
  should not lean on them.
"""

from __future__ import annotations

import re

# (lang, component, key) -> (text, provenance)
_S: dict[tuple[str, str, str], tuple[str, str]] = {
    # --- en
    ("en", "qtype_multianswer", "subqresponse"): ("part {$a->i}: {$a->response}", "read"),
    ("en", "qtype_multianswer", "questionsmissing"): ("The question text must include at least one embedded answer.", "read"),
    ("en", "quiz_responses", "responsex"): ("Response {$a}", "read"),
    ("en", "quiz_responses", "rightanswerx"): ("Right answer {$a}", "read"),
    ("en", "quiz_responses", "responsesfilename"): ("responses", "read"),
    ("en", "question", "questionx"): ("Question {$a}", "recalled"),
    ("en", "quiz", "attemptstate"): ("Status", "read"),
    ("en", "quiz", "startedon"): ("Started", "read"),
    ("en", "quiz", "timecompleted"): ("Completed", "read"),
    ("en", "quiz", "attemptduration"): ("Duration", "read"),
    ("en", "quiz", "feedback"): ("Feedback", "recalled"),
    ("en", "quiz", "statefinished"): ("Finished", "read"),
    ("en", "quiz", "stateinprogress"): ("In progress", "read"),
    ("en", "quiz", "stateoverdue"): ("Overdue", "read"),
    ("en", "quiz", "stateabandoned"): ("Never submitted", "read"),
    ("en", "moodle", "firstname"): ("First name", "read"),
    ("en", "moodle", "lastname"): ("Last name", "read"),
    ("en", "moodle", "email"): ("Email address", "recalled"),
    ("en", "moodle", "idnumber"): ("ID number", "read"),
    ("en", "moodle", "username"): ("Username", "read"),
    ("en", "moodle", "gradenoun"): ("Grade", "read"),
    ("en", "moodle", "day"): ("day", "recalled"),
    ("en", "moodle", "days"): ("days", "recalled"),
    ("en", "moodle", "hour"): ("hour", "read"),
    ("en", "moodle", "hours"): ("hours", "read"),
    ("en", "moodle", "min"): ("min", "read"),
    ("en", "moodle", "mins"): ("mins", "read"),
    ("en", "moodle", "sec"): ("sec", "recalled"),
    ("en", "moodle", "secs"): ("secs", "recalled"),
    ("en", "moodle", "now"): ("now", "read"),
    ("en", "langconfig", "decsep"): (".", "read"),
    ("en", "langconfig", "thousandssep"): (",", "read"),
    ("en", "langconfig", "strftimedatetime"): ("%d %B %Y, %I:%M %p", "read"),
    # --- pt_br (pack 3.11 / 3.5 copies, see above)
    ("pt_br", "qtype_multianswer", "subqresponse"): ("parte {$a->i}: {$a->response}", "read"),
    ("pt_br", "qtype_multianswer", "questionsmissing"): ("O texto da questão precisa incluir pelo menos uma resposta incorporada.", "read"),
    ("pt_br", "qtype_multianswer", "invalidmultianswerquestion"): ("Questão de respostas embutidas (Cloze) inválida ({$a}).", "read"),
    ("pt_br", "quiz_responses", "responsex"): ("Resposta {$a}", "read"),
    ("pt_br", "quiz_responses", "rightanswerx"): ("Resposta correta {$a}", "read"),
    ("pt_br", "quiz_responses", "responsesfilename"): ("respostas", "read"),
    ("pt_br", "question", "questionx"): ("Questão {$a}", "recalled"),
    ("pt_br", "quiz", "attemptstate"): ("Estado", "read"),
    ("pt_br", "quiz", "startedon"): ("Iniciado em", "read"),
    ("pt_br", "quiz", "timecompleted"): ("Completo", "read"),
    ("pt_br", "quiz", "attemptduration"): ("Tempo utilizado", "read"),
    ("pt_br", "quiz", "feedback"): ("Feedback", "recalled"),
    ("pt_br", "quiz", "statefinished"): ("Finalizada", "read"),
    ("pt_br", "quiz", "stateinprogress"): ("Em progresso", "read"),
    ("pt_br", "quiz", "stateoverdue"): ("Vencidas", "read"),
    ("pt_br", "quiz", "stateabandoned"): ("Nunca enviadas", "read"),
    ("pt_br", "moodle", "firstname"): ("Nome", "read"),
    ("pt_br", "moodle", "lastname"): ("Sobrenome", "inferred"),
    ("pt_br", "moodle", "email"): ("Endereço de email", "inferred"),
    ("pt_br", "moodle", "idnumber"): ("Número de identificação", "read"),
    ("pt_br", "moodle", "username"): ("Identificação de usuário", "inferred"),
    ("pt_br", "moodle", "gradenoun"): ("Nota", "read"),
    ("pt_br", "moodle", "day"): ("dia", "recalled"),
    ("pt_br", "moodle", "days"): ("dias", "recalled"),
    ("pt_br", "moodle", "hour"): ("hora", "read"),
    ("pt_br", "moodle", "hours"): ("horas", "read"),
    ("pt_br", "moodle", "min"): ("minuto", "read"),
    ("pt_br", "moodle", "mins"): ("minutos", "read"),
    ("pt_br", "moodle", "sec"): ("segundo", "recalled"),
    ("pt_br", "moodle", "secs"): ("segundos", "recalled"),
    ("pt_br", "moodle", "now"): ("agora", "recalled"),
    ("pt_br", "langconfig", "decsep"): (",", "read"),
    ("pt_br", "langconfig", "thousandssep"): (".", "read"),
    ("pt_br", "langconfig", "strftimedatetime"): ("%d %B %Y, %H:%M %p", "read"),
}

MONTHS = {
    "en": ["January", "February", "March", "April", "May", "June", "July", "August", "September",
           "October", "November", "December"],
    # pt_BR full month names as ICU formats them (lower case)
    "pt_br": ["janeiro", "fevereiro", "março", "abril", "maio", "junho", "julho", "agosto", "setembro",
              "outubro", "novembro", "dezembro"],
}

LANGS = ("en", "pt_br")


def normalise_lang(lang: str) -> str:
    """'pt', 'pt_br', 'pt-BR' -> 'pt_br'; 'en*' -> 'en'."""
    low = lang.lower().replace("-", "_")
    if low.startswith("pt"):
        return "pt_br"
    if low.startswith("en"):
        return "en"
    raise KeyError(f"no strings for language {lang!r}")


def provenance(key: str, component: str, lang: str) -> str:
    return _S[(normalise_lang(lang), component, key)][1]


def get_string(key: str, component: str = "moodle", a=None, lang: str = "en") -> str:
    """Moodle ``get_string()``: ``{$a}`` is replaced by ``a``; ``{$a->x}`` by ``a['x']`` (a
    missing or None value gives '')."""
    text = _S[(normalise_lang(lang), component, key)][0]
    if a is None:
        return text
    if isinstance(a, dict):
        def repl(m):
            v = a.get(m.group(1))
            return "" if v is None else str(v)
        return re.sub(r"\{\$a->(\w+)\}", repl, text)
    return text.replace("{$a}", str(a))


__all__ = ["get_string", "provenance", "normalise_lang", "MONTHS", "LANGS"]
