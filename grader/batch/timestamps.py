"""Timestamps of the responses (Google Forms' "Carimbo de data/hora", Moodle's "Completed"),
read well enough to order a student's attempts."""

from __future__ import annotations

import re

from grader.batch.layout import norm

__all__ = ["timestamp", "is_dayfirst"]

_MONTHS = {}
for _n, _names in enumerate([
        "jan january janeiro", "feb fev february fevereiro", "mar march marco",
        "apr abr april abril", "may mai maio", "jun june junho", "jul july julho",
        "aug ago august agosto", "sep sept set september setembro", "oct out october outubro",
        "nov november novembro", "dec dez december dezembro"], start=1):
    for _name in _names.split():
        _MONTHS[_name] = _n

_ISO = re.compile(r"(\d{4})[-/.](\d{1,2})[-/.](\d{1,2})")
_DMY = re.compile(r"(\d{1,2})[-/.](\d{1,2})[-/.](\d{2,4})")
_D_MONTH_Y = re.compile(r"(\d{1,2})(?:\s+de)?\s+([a-z]+)\.?(?:\s+de)?,?\s+(\d{4})")
_MONTH_D_Y = re.compile(r"([a-z]+)\.?\s+(\d{1,2}),?\s+(\d{4})")
_TIME = re.compile(r"(\d{1,2}):(\d{2})(?::(\d{2}))?\s*(am|pm|a\.m\.|p\.m\.)?")


def timestamp(text: str, dayfirst: bool):
    """(year, month, day, hour, minute, second) of a timestamp as spreadsheets and LMSs write
    it (ISO, day/month/year or month/day/year, month names in English or Portuguese, a.m./p.m.),
    or None when it does not read."""
    t = norm(text)
    date, rest = None, t
    m = _ISO.search(t)
    if m:
        date = (int(m.group(1)), int(m.group(2)), int(m.group(3)))
    else:
        m = _DMY.search(t)
        if m:
            a, b, y = int(m.group(1)), int(m.group(2)), int(m.group(3))
            y += 2000 if y < 100 else 0
            date = (y, b, a) if dayfirst else (y, a, b)
        else:
            m = _D_MONTH_Y.search(t)
            if m and m.group(2) in _MONTHS:
                date = (int(m.group(3)), _MONTHS[m.group(2)], int(m.group(1)))
            else:
                m = _MONTH_D_Y.search(t)
                if m and m.group(1) in _MONTHS:
                    date = (int(m.group(3)), _MONTHS[m.group(1)], int(m.group(2)))
    if date is None:
        return None
    y, mo, d = date
    if not (1 <= mo <= 12 and 1 <= d <= 31):
        return None
    rest = t[m.end():]
    hh = mm = ss = 0
    tm = _TIME.search(rest)
    if tm:
        hh, mm, ss = int(tm.group(1)), int(tm.group(2)), int(tm.group(3) or 0)
        ampm = tm.group(4)
        if ampm:
            if not 1 <= hh <= 12:
                return None
            hh = hh % 12 + (12 if ampm.startswith("p") else 0)
        if hh > 23 or mm > 59 or ss > 60:
            return None
    return (y, mo, d, hh, mm, ss)


def is_dayfirst(values: list, lang: str) -> bool:
    """Whether the dates of a column are day/month/year: a day above 12 decides, else the
    language."""
    for v in values:
        m = _DMY.search(norm(v))
        if m and not _ISO.search(norm(v)):
            if int(m.group(1)) > 12:
                return True
            if int(m.group(2)) > 12:
                return False
    return lang == "pt"
