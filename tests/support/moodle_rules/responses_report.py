"""The quiz Responses report as Moodle downloads it in CSV — a writer, for round-trip tests.

Ported from moodle/moodle:

- ``public/mod/quiz/report/responses/report.php`` @84cf4385 (``quiz_responses_report::display``:
  the columns in order) and ``public/mod/quiz/report/responses/last_responses_table.php``
  @f747c15c (``build_table``, ``col_sumgrades``, ``data_col``, ``field_from_extra_data``);
- ``mod/quiz/classes/local/reports/attempts_report.php`` @f9243742 (``add_user_columns``,
  ``add_state_column``, ``add_time_columns``, ``add_grade_columns``) and
  ``attempts_report_table.php`` @d23c0e0f (``col_state``, ``col_timestart``, ``col_timefinish``,
  ``col_duration``); in 4.4+ the grade header uses core ``gradenoun`` ("Grade", same text);
- ``lib/table/classes/dataformat_export_format.php`` and ``base_export_format.php`` @9094211d
  (headers and cells go through ``format_text``: ``</p>``, ``\\n``, ``\\r`` -> three spaces,
  ``strip_tags``, ``html_entity_decode(ENT_COMPAT)``);
- ``dataformat/csv/classes/writer.php`` @9094211d + ``lib/classes/dataformat/spout_base.php``
  @77474b86 (a 4.5/5.0-branch version: every *record* value goes through
  ``\\core\\dataformat::escape_spreadsheet_formula`` — a cell starting, after leading white
  space, with ``=``, ``+``, ``-`` or ``@`` gets a leading ``'``, except exactly ``-``) +
  ``lib/openspout/src/Writer/CSV/Writer.php`` (a UTF-8 BOM first; ``fputcsv`` with ``,``, ``"``
  and no escape character; ``\\n`` line ends);
- ``question/type/multianswer/question.php`` (``summarise_response``: ``part N: …`` joined by
  ``; ``, a blank part gives ``part N: ``) — the summary Moodle stores in
  ``question_attempts.responsesummary`` when a response is saved; a question never answered has
  none and the report prints ``-``; ``data_col`` trims the summary.

Column order (download): Last name, First name, the identity fields the site shows
(``showuseridentity``, e.g. Email address, ID number), Status, Started, Completed, Duration,
Grade/<max> (if the user may see grades), Feedback (only if the quiz has overall feedback), then
per question slot: "Question N" (if the question text is included), "Response N", "Right answer
N" (if the right answer is included). N is the slot's display number. There is no column with
the question's name or id: the question summary (the question text as plain text) is where a
variant can be recognised.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import dataclass, field

from . import php
from .langs import MONTHS, get_string, normalise_lang

IDENTITY_FIELD_STRINGS = {"email": "email", "idnumber": "idnumber", "username": "username"}
STATE_STRINGS = {"inprogress": "stateinprogress", "overdue": "stateoverdue", "finished": "statefinished",
                 "abandoned": "stateabandoned"}


def format_float(value: float, decimalpoints: int, lang: str) -> str:
    """format_float($value, $decimalpoints) localised: rounded, site decimal separator, no
    thousands separator."""
    text = f"{round(value + 0.0, decimalpoints):.{decimalpoints}f}"
    return text.replace(".", get_string("decsep", "langconfig", lang=lang))


def format_time(totalsecs: float, lang: str = "en") -> str:
    """format_time() (lib/moodlelib.php, as recalled): the two largest units, or 'now'."""
    totalsecs = abs(totalsecs)
    s = lambda k: get_string(k, "moodle", lang=lang)  # noqa: E731
    days, rem = divmod(int(totalsecs), 86400)
    hours, rem = divmod(rem, 3600)
    mins = rem // 60
    secs = round(totalsecs - days * 86400 - hours * 3600 - mins * 60, 2)
    secs = int(secs) if float(secs).is_integer() else secs
    od = f"{days} {s('day') if days == 1 else s('days')}" if days else ""
    oh = f"{hours} {s('hour') if hours == 1 else s('hours')}" if hours else ""
    om = f"{mins} {s('min') if mins == 1 else s('mins')}" if mins else ""
    os_ = f"{secs} {s('sec') if secs == 1 else s('secs')}" if secs else ""
    if days:
        return f"{od} {oh}".strip()
    if hours:
        return f"{oh} {om}".strip()
    if mins:
        return f"{om} {os_}".strip()
    if secs:
        return os_
    return s("now")


def userdate(when: _dt.datetime, fmt: str, lang: str) -> str:
    """userdate($time, $format) with Moodle's fixday/fixhour (no leading zero on %d and %I)."""
    lang = normalise_lang(lang)
    hour12 = when.hour % 12 or 12
    repl = {
        "%d": str(when.day), "%B": MONTHS[lang][when.month - 1], "%Y": f"{when.year:04d}",
        "%I": str(hour12), "%H": f"{when.hour:02d}", "%M": f"{when.minute:02d}",
        "%p": "AM" if when.hour < 12 else "PM",
    }
    return re.sub(r"%[dBYIHMp]", lambda m: repl[m.group(0)], fmt)


def escape_spreadsheet_formula(value):
    """\\core\\dataformat::escape_spreadsheet_formula (lib/classes/dataformat.php)."""
    if not isinstance(value, str) or value == "-":
        return value
    trimmed = php.ltrim(value)
    if trimmed == "":
        return value
    return "'" + value if trimmed[0] in "=+-@" else value


def export_format_text(text) -> str:
    """base_export_format::format_text for a format that does not support HTML."""
    text = str(text)
    for s in ("</p>", "\n", "\r"):
        text = text.replace(s, "   ")
    return php.html_entity_decode(php.strip_tags(text), quotes="double")


def _csv_field(value: str) -> str:
    # PHP fputcsv with escape '': enclose if the field has the delimiter, the enclosure, \n, \r,
    # \t or a space; double the enclosure inside.
    if any(c in value for c in ',"\n\r\t '):
        return '"' + value.replace('"', '""') + '"'
    return value


def csv_line(values) -> str:
    return ",".join(_csv_field("" if v is None else str(v)) for v in values) + "\n"


@dataclass
class Slot:
    slot: int
    displaynumber: str | int


@dataclass
class SlotData:
    questionsummary: str | None = None
    responsesummary: str | None = None
    rightanswer: str | None = None


@dataclass
class Attempt:
    lastname: str
    firstname: str
    identity: dict[str, str] = field(default_factory=dict)
    state: str | None = "finished"          # None: a user without an attempt
    timestart: _dt.datetime | None = None
    timefinish: _dt.datetime | None = None
    sumgrades: float | None = None          # raw marks, out of the quiz's sumgrades
    slots: dict[int, SlotData] = field(default_factory=dict)


@dataclass
class ReportOptions:
    slots: list[Slot]
    quiz_grade: float = 10.0                # "Maximum grade" of the quiz
    quiz_sumgrades: float = 10.0            # total of the question marks
    decimalpoints: int = 2
    identity_fields: tuple[str, ...] = ("email",)
    showqtext: bool = False
    showresponses: bool = True
    showright: bool = False
    usercanseegrades: bool = True
    hasfeedback: bool = False


def headers(options: ReportOptions, lang: str = "en") -> list[str]:
    out = [get_string("lastname", lang=lang), get_string("firstname", lang=lang)]
    out += [get_string(IDENTITY_FIELD_STRINGS[f], lang=lang) for f in options.identity_fields]
    out.append(get_string("attemptstate", "quiz", lang=lang))
    out += [get_string("startedon", "quiz", lang=lang), get_string("timecompleted", "quiz", lang=lang),
            get_string("attemptduration", "quiz", lang=lang)]
    if options.usercanseegrades:
        out.append(get_string("gradenoun", lang=lang) + "/" + format_float(options.quiz_grade, options.decimalpoints, lang))
    if options.hasfeedback:
        out.append(get_string("feedback", "quiz", lang=lang))
    for s in options.slots:
        if options.showqtext:
            out.append(get_string("questionx", "question", s.displaynumber, lang=lang))
        if options.showresponses:
            out.append(get_string("responsex", "quiz_responses", s.displaynumber, lang=lang))
        if options.showright:
            out.append(get_string("rightanswerx", "quiz_responses", s.displaynumber, lang=lang))
    return out


def _data(value) -> str:
    return "-" if value is None else php.trim(value)


def row(attempt: Attempt, options: ReportOptions, lang: str = "en") -> list[str]:
    has = attempt.state is not None
    fmt = get_string("strftimedatetime", "langconfig", lang=lang).replace(",", " ")
    out = [attempt.lastname, attempt.firstname] + [attempt.identity.get(f, "") for f in options.identity_fields]
    out.append(get_string(STATE_STRINGS[attempt.state], "quiz", lang=lang) if has else "-")
    out.append(userdate(attempt.timestart, fmt, lang) if has and attempt.timestart else "-")
    out.append(userdate(attempt.timefinish, fmt, lang) if has and attempt.timefinish else "-")
    if has and attempt.timefinish and attempt.timestart:
        out.append(format_time((attempt.timefinish - attempt.timestart).total_seconds(), lang))
    else:
        out.append("-")
    if options.usercanseegrades:
        if attempt.state != "finished" or attempt.sumgrades is None:
            out.append("-")
        else:
            scaled = (attempt.sumgrades * options.quiz_grade / options.quiz_sumgrades
                      if options.quiz_sumgrades >= 0.000005 else 0)
            out.append(format_float(scaled, options.decimalpoints, lang))
    if options.hasfeedback:
        out.append("-" if attempt.state != "finished" else "")
    for s in options.slots:
        data = attempt.slots.get(s.slot) if has else None
        if options.showqtext:
            out.append(_data(data.questionsummary) if data else "-")
        if options.showresponses:
            out.append(_data(data.responsesummary) if data else "-")
        if options.showright:
            out.append(_data(data.rightanswer) if data else "-")
    return out


def write_csv(attempts: list[Attempt], options: ReportOptions, lang: str = "en") -> bytes:
    """The downloaded file, bytes as Moodle sends them (UTF-8 with BOM)."""
    text = csv_line(export_format_text(h) for h in headers(options, lang))
    for a in attempts:
        text += csv_line(escape_spreadsheet_formula(export_format_text(v)) for v in row(a, options, lang))
    return "\ufeff".encode("utf-8") + text.encode("utf-8")


def cloze_question_summary(questiontext_with_places: str, fields_display: dict[int, str]) -> str:
    """qtype_multianswer_question::get_question_summary, approximately: the question text as
    plain text with ``{#i}`` replaced by ``_____`` (numerical/short answer) or ``{a; b; c}``
    (multiple choice, options in the attempt's order) — pass those in ``fields_display``.
    Moodle's html_to_text is only approximated (tags dropped, entities decoded)."""
    text = php.html_entity_decode(php.strip_tags(re.sub(r"<br\s*/?>|</p>", "\n", questiontext_with_places)))
    for i, shown in fields_display.items():
        text = text.replace("{#%d}" % i, shown)
    return text.strip()


__all__ = ["headers", "row", "write_csv", "csv_line", "Attempt", "SlotData", "Slot", "ReportOptions",
           "escape_spreadsheet_formula", "export_format_text", "format_float", "format_time", "userdate",
           "cloze_question_summary"]
