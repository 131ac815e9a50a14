"""A CSV file as spreadsheets and LMSs export it: bytes -> text (its encoding), the
delimiter, and records that keep their line number and raw text (nothing is dropped)."""

from __future__ import annotations

import csv
import dataclasses
import io
import re

__all__ = ["Record", "decode", "detect_delimiter", "split_records", "strip_cell", "shorten",
           "is_blank", "sep_line"]


@dataclasses.dataclass
class Record:
    """One CSV record."""

    line: int               # first physical line of the record (1-based)
    fields: list
    raw: str                # the physical text of the record
    error: str = ""         # csv module error, if any


def decode(data: bytes) -> tuple[str, str]:
    """(text, encoding): a BOM decides (UTF-8, UTF-16), else UTF-16 without a BOM when every
    other byte of the text is zero, else strict UTF-8, else Windows-1252
    (what Excel writes), else Latin-1."""
    if data.startswith(b"\xef\xbb\xbf"):
        try:
            return data[3:].decode("utf-8"), "utf-8-sig"
        except UnicodeDecodeError:
            pass
    elif data.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return data.decode("utf-16"), "utf-16"
        except UnicodeDecodeError:
            pass
    bare = _utf16_without_bom(data)
    if bare:
        return data.decode(bare), bare
    try:
        return data.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        pass
    try:
        return data.decode("cp1252"), "windows-1252"
    except UnicodeDecodeError:
        return data.decode("latin-1"), "latin-1"


def _utf16_without_bom(data: bytes) -> str:
    """``utf-16-le`` or ``utf-16-be`` when the bytes look like it (most characters ASCII, so
    one byte of each pair zero, and the whole decodes), else ``""``."""
    head = data[:4096]
    pairs = len(head) // 2
    if pairs < 2 or len(data) % 2:
        return ""
    low_zero = sum(1 for i in range(1, 2 * pairs, 2) if head[i] == 0)    # LE: "a\0"
    high_zero = sum(1 for i in range(0, 2 * pairs, 2) if head[i] == 0)   # BE: "\0a"
    for zeros, other, name in ((low_zero, high_zero, "utf-16-le"),
                               (high_zero, low_zero, "utf-16-be")):
        if zeros >= 0.6 * pairs and other <= 0.05 * pairs:
            try:
                data.decode(name)
            except UnicodeDecodeError:
                return ""
            return name
    return ""


_SEP_LINE = re.compile(r"\A\ufeff?[ \t]*sep=(.)[ \t]*(?=\r\n|\r|\n|\Z)", re.IGNORECASE)


def sep_line(text: str) -> tuple[str, str]:
    """(text, delimiter) for Excel's ``sep=;`` first line: the delimiter it names, and the
    text with that line left blank (line numbers stay those of the file); else (text, "")."""
    m = _SEP_LINE.match(text)
    if not m or m.group(1) in "\"\r\n":
        return text, ""
    return text[m.end():], m.group(1)


def detect_delimiter(text: str) -> str:
    """``,``, ``;`` or tab: the one that splits the header, and the rows after it, the same
    way; ``csv.Sniffer`` breaks ties."""
    sample = text[:65536]
    cut = sample.rfind("\n")
    if 0 < cut < len(sample) - 1 and len(text) > len(sample):
        sample = sample[:cut + 1]
    scores = {}
    for delim in (",", ";", "\t"):
        rows = []
        try:
            for row in csv.reader(io.StringIO(sample, newline=""), delimiter=delim):
                if row:
                    rows.append(len(row))
                if len(rows) >= 50:
                    break
        except csv.Error:
            pass
        if not rows or rows[0] < 2:
            scores[delim] = 0.0
            continue
        rest = rows[1:]
        consistent = (sum(1 for n in rest if n == rows[0]) / len(rest)) if rest else 1.0
        scores[delim] = rows[0] * consistent
    best = max(scores.values())
    if best <= 0:
        return ","
    tied = [d for d in (",", ";", "\t") if scores[d] == best]
    if len(tied) == 1:
        return tied[0]
    try:
        sniffed = csv.Sniffer().sniff(sample, delimiters="".join(tied)).delimiter
        if sniffed in tied:
            return sniffed
    except csv.Error:
        pass
    return tied[0]


class _Lines:
    """The physical lines of a text (with their endings), read one at a time by csv.reader;
    ``pos`` is how many were read."""

    def __init__(self, lines):
        self.lines, self.pos = lines, 0

    def __iter__(self):
        return self

    def __next__(self):
        if self.pos >= len(self.lines):
            raise StopIteration
        self.pos += 1
        return self.lines[self.pos - 1]


UNCLOSED = "unclosed quote"


def _unclosed(fields: list, raw: str, width: int, min_width: int) -> bool:
    """A record over several lines that an unclosed quote made: the quote never closes (an
    odd number of quote characters), or the lines it swallowed do not fit the header."""
    if raw.count('"') % 2:
        return True
    if not width:
        return False
    n = len(fields)
    return not (min_width <= n <= width
                or (n > width and not any(f.strip() for f in fields[width:])))


def split_records(text: str, delimiter: str) -> list[Record]:
    """Every record of the text, an unreadable one with its csv error. A quote left open
    (``s001,"K > 7,5,1``) would swallow every later line into one record: such a record is
    reported alone (its own line, read without quotes, with the error ``unclosed quote``) and
    reading starts again at the next line."""
    lines = re.findall(r"[^\r\n]*(?:\r\n|\r|\n)|[^\r\n]+$", text)
    source = _Lines(lines)
    records = []
    width = min_width = 0
    # the csv module refuses fields over 128 KB and does not recover cleanly after that error;
    # a huge answer is the parser's to refuse (with its own message), so lift the limit while
    # this file is read
    old_limit = csv.field_size_limit()
    csv.field_size_limit(max(old_limit, len(text) + 1))
    try:
        reader = csv.reader(source, delimiter=delimiter)
        while True:
            begin = source.pos
            try:
                fields = next(reader)
                error = ""
            except StopIteration:
                break
            except csv.Error as exc:
                fields, error = [], str(exc)
            end = source.pos
            raw = "".join(lines[begin:end])
            if end - begin > 1 and not error and _unclosed(fields, raw, width, min_width):
                raw = lines[begin]
                fields = next(csv.reader([raw], delimiter=delimiter, quoting=csv.QUOTE_NONE),
                              [])
                error = UNCLOSED + ": the quote opened in this line is never closed; the " \
                    "line is read alone and the next line as the next record"
                end = source.pos = begin + 1
                reader = csv.reader(source, delimiter=delimiter)
            raw = re.sub(r"(\r\n|\r|\n)$", "", raw)
            raw = re.sub(r"\r\n|\r", "\n", raw)
            records.append(Record(begin + 1, fields, raw, error))
            if not width and not error and any(f.strip() for f in fields):
                width = len(fields)
                min_width = max((i + 1 for i, f in enumerate(fields) if f.strip()), default=0)
    finally:
        csv.field_size_limit(old_limit)
    return records


def strip_cell(value: str) -> str:
    return value.strip().strip("\ufeff")


# what LMSs write in a cell left unanswered (Moodle: "-")
NO_RESPONSE = ("", "-", "\u2013", "\u2014")


def is_blank(value: str) -> bool:
    """An unanswered cell: empty, or Moodle's "no response" dash."""
    return strip_cell(value) in NO_RESPONSE


def shorten(text: str, limit: int = 300) -> str:
    """Text of a record as a message or a report shows it."""
    if len(text) <= limit:
        return text
    return text[:limit] + f"… ({len(text)} characters)"
