"""The rules of Moodle's grade import from CSV (grade/import/csv/), as a checker.

Ported from moodle/moodle:

- ``public/lib/csvlib.class.php`` @f747c15c, ``csv_import_reader::load_csv_content``: the file is
  converted to UTF-8, a UTF-8 BOM is removed, ``\\r\\n``/``\\r`` become ``\\n``, the whole
  content is ``trim``med, rows are read with ``fgetcsv`` (delimiter from the form: comma,
  semicolon, colon, tab; enclosure ``"``; escape ``\\``); blank lines are skipped; no header
  row -> ``csvemptyfile``; **any row with a different number of fields than the header aborts**
  (``csvweirdcolumns``).
- ``public/grade/import/csv/classes/load_data.php`` @ead32c15 (the 5.x version; the stored
  root versions are pre-4.x): ``trim_headers``, ``prepare_import_grade_data``,
  ``map_user_data_with_value``, ``check_user_exists``, ``update_grade_item``,
  ``insert_grade_record``, ``import_new_grade_item``. The older root version @162f42f0 differs
  where said below; which of the two 4.5.15 has in ``insert_grade_record`` could not be read —
  ``legacy=True`` gives the older behaviour.

The rules (``check_import`` raises ``GradeImportError`` for what aborts Moodle's whole import;
nothing is imported then):

- Mapping: the teacher picks one column (``map_from``) that identifies users and the user field
  it holds (``map_to``: ``userid`` / ``username`` / ``useridnumber`` / ``useremail``), and for
  each other column an existing grade item id, ``new``, ``feedback_<itemid>`` or 0 (ignore).
  Two columns mapped to the same item -> ``cannotmapfield``.
- Every data row must identify exactly one existing user: no user -> ``usermappingerror`` (one
  unknown user aborts all), several -> ``usermappingerrormultipleusersfound``; email and
  username match case-insensitively, idnumber and id exactly; an ``id`` that is not numeric is
  an error. (Legacy: a blank identifier was skipped, leaving the previous row's user.) A row
  left without a user -> ``usermappingerrorusernotfound``.
- A grade: ``''`` or ``-`` is "no grade"; else it is read with ``unformat_float($value, true)``:
  spaces removed, the *importing user's* decimal separator turned into ``.``, then it must be a
  PHP numeric string — so on an en site ``7,5`` aborts (``badgrade``), on a pt_br site ``7,5``
  and ``7.5`` both read 7.5; a thousands separator is never accepted. (``unformat_float`` is
  lib/moodlelib.php; not re-read in this session.)
- Range: a grade above the item's ``grademax`` -> ``gradevaluetoobig``, below ``grademin`` ->
  ``gradevaluetoosmall`` (unless the site allows unlimited grades). Legacy: only a grade above
  100 (or ``gradepointmax``) aborted; the gradebook then clamps to the item's range.
- A locked grade item (``gradeitemlocked``) aborts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import php
from .langs import get_string

DELIMITERS = {"comma": ",", "semicolon": ";", "colon": ":", "tab": "\t"}


class GradeImportError(Exception):
    """Moodle refuses the whole import: ``key`` is the language string Moodle shows."""

    def __init__(self, key: str, a=None, component: str = "grades"):
        self.key, self.a, self.component = key, a, component
        super().__init__(f"{component}:{key} {a!r}" if a is not None else f"{component}:{key}")


def parse_csv_rows(content: str, delimiter: str = ",", enclosure: str = '"', escape: str = "\\") -> list[list[str] | None]:
    """Rows as PHP's ``fgetcsv`` reads them (None for a blank line): white space before a field
    is skipped, a quoted field may span lines, ``""`` is one quote, an escape character before a
    quote keeps both and does not close the field, text after a closing quote is kept."""
    rows: list[list[str] | None] = []
    i, n = 0, len(content)
    while i < n:
        if content[i] == "\n":
            rows.append(None)
            i += 1
            continue
        row: list[str] = []
        while True:
            while i < n and content[i] in " \t\x0b\x0c\r" and content[i] != delimiter:
                i += 1
            buf = []
            if i < n and content[i] == enclosure:
                i += 1
                while i < n:
                    c = content[i]
                    if escape and c == escape and i + 1 < n and content[i + 1] == enclosure:
                        buf.append(c + enclosure)
                        i += 2
                        continue
                    if c == enclosure:
                        if i + 1 < n and content[i + 1] == enclosure:
                            buf.append(enclosure)
                            i += 2
                            continue
                        i += 1
                        break
                    buf.append(c)
                    i += 1
                while i < n and content[i] not in (delimiter, "\n"):
                    buf.append(content[i])
                    i += 1
            else:
                while i < n and content[i] not in (delimiter, "\n"):
                    buf.append(content[i])
                    i += 1
            row.append("".join(buf))
            if i < n and content[i] == delimiter:
                i += 1
                continue
            if i < n and content[i] == "\n":
                i += 1
            break
        rows.append(row)
    return rows


def load_csv_content(text: str | bytes, separator: str = "comma", encoding: str = "utf-8") -> list[list[str]]:
    """csv_import_reader::load_csv_content: header first; raises for csvemptyfile / csvweirdcolumns."""
    if isinstance(text, bytes):
        text = text.decode(encoding)
    if text.startswith("\ufeff"):
        text = text[1:]
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    delimiter = DELIMITERS.get(separator, ",")
    text = text.strip(" \n\r\0\x0b") if separator == "tab" else php.trim(text)
    rows = [r for r in parse_csv_rows(text, delimiter) if r is not None]
    if not rows:
        raise GradeImportError("csvemptyfile", component="error")
    width = len(rows[0])
    if any(len(r) != width for r in rows):
        raise GradeImportError("csvweirdcolumns", component="error")
    return rows


def unformat_float(value: str, strict: bool = False, lang: str = "en"):
    """lib/moodlelib.php unformat_float (as recalled): None for '', False if strict and not numeric."""
    value = php.trim(str(value))
    if value == "":
        return None
    value = value.replace(" ", "")
    value = value.replace(get_string("decsep", "langconfig", lang=lang), ".")
    if strict and not php.is_numeric(value):
        return False
    try:
        return float(value)
    except ValueError:
        return 0.0


@dataclass
class ImportResult:
    headers: list[str]
    grades: list[tuple[int, int, float | None]] = field(default_factory=list)  # (userid, itemid, grade)
    feedback: list[tuple[int, int, str]] = field(default_factory=list)
    new_items: list[tuple[int, str, object]] = field(default_factory=list)    # (userid, header, value)

    def grade_of(self, userid: int, itemid: int):
        return next((g for u, i, g in self.grades if u == userid and i == itemid), None)


_USER_FIELDS = {"userid": ("id", "id"), "useridnumber": ("idnumber", "idnumber"),
                "useremail": ("email", "email address"), "username": ("username", "username")}


def _find_user(value: str, mapto: str, users: list[dict], legacy: bool) -> int:
    fieldname, label = _USER_FIELDS[mapto]
    if fieldname == "id" and not php.is_numeric(value):
        raise GradeImportError("usermappingerror", {"field": label, "value": value})
    if fieldname in ("email", "username") and not legacy:
        found = [u for u in users if str(u.get(fieldname, "")).lower() == value.lower()]
    else:
        found = [u for u in users if str(u.get(fieldname, "")) == value]
    if not found:
        raise GradeImportError("usermappingerror", {"field": label, "value": value})
    if len(found) > 1:
        if legacy:
            return found[0]["id"]
        raise GradeImportError("usermappingerrormultipleusersfound", {"field": label, "value": value})
    return found[0]["id"]


def check_import(csv_text: str | bytes, users: list[dict], grade_items: dict[int, dict], map_from, map_to: str,
                 mapping: dict | None = None, separator: str = "comma", lang: str = "en",
                 unlimitedgrades: bool = False, legacy: bool = False) -> ImportResult:
    """Run a grade-import CSV through Moodle's rules.

    ``users``: the site's users, dicts with ``id`` and any of ``username``, ``email``,
    ``idnumber``. ``grade_items``: {itemid: {'grademin': 0, 'grademax': 100, 'locked': False}}.
    ``map_from``: the identifying column (index or header). ``map_to``: userid / username /
    useridnumber / useremail. ``mapping``: {column index or header: itemid | 'new' |
    'feedback_<itemid>' | 0}. ``lang``: the importing user's language. Raises
    GradeImportError where Moodle aborts the whole import."""
    rows = load_csv_content(csv_text, separator)
    headers = [php.trim(h) for h in rows[0]]

    def index(col) -> int:
        if isinstance(col, int):
            return col
        if col in headers:
            return headers.index(col)
        raise KeyError(f"no column {col!r} in {headers}")

    if map_to not in _USER_FIELDS:
        raise ValueError(f"map_to must be one of {sorted(_USER_FIELDS)}")
    colmap: dict[int, object] = {index(k): v for k, v in (mapping or {}).items()}
    colmap[index(map_from)] = map_to
    seen = set()
    for value in colmap.values():
        if value in (0, "0", "new"):
            continue
        if value in seen:
            raise GradeImportError("cannotmapfield", value, component="error")
        seen.add(value)

    result = ImportResult(headers=headers)
    studentid = None
    linenumber = 1
    for line in rows[1:]:
        if len(line) <= 1:
            continue
        linenumber += 1
        newgrades: list[tuple[int, float | None]] = []
        feedback: list[tuple[int, str]] = []
        new_items: list[tuple[str, object]] = []
        for key, raw in enumerate(line):
            value = php.trim(raw)
            target = colmap.get(key)
            ident = str(target).split("_")[0] if target is not None else ""
            if ident in _USER_FIELDS:
                if legacy and value == "":
                    continue
                studentid = _find_user(value, ident, users, legacy)
            elif ident == "new":
                new_items.append((headers[key], None if value in ("", "-") else value))
            elif ident == "feedback":
                itemid = int(str(target).split("_")[1])
                if itemid not in grade_items:
                    raise GradeImportError("importfailed")
                feedback.append((itemid, value))
            elif php.truthy(target):
                itemid = int(target)
                item = grade_items.get(itemid)
                if item is None:
                    raise GradeImportError("importfailed")
                if item.get("locked"):
                    raise GradeImportError("gradeitemlocked")
                if value in ("", "-"):
                    grade = None
                else:
                    grade = unformat_float(value, True, lang)
                    if grade is False:
                        if legacy:
                            raise GradeImportError("badgrade")
                        raise GradeImportError("badgrade", {"badgrade": value, "linenumber": linenumber},
                                               component="gradeimport_csv")
                newgrades.append((itemid, grade))
        if studentid is None:
            raise GradeImportError("usermappingerrorusernotfound")
        for itemid, grade in newgrades:
            item = grade_items[itemid]
            if grade is not None and not unlimitedgrades:
                if legacy:
                    if grade > 100:
                        raise GradeImportError("gradevaluetoobig", 100)
                elif grade > item.get("grademax", 100):
                    raise GradeImportError("gradevaluetoobig", item.get("grademax", 100))
                elif grade < item.get("grademin", 0):
                    raise GradeImportError("gradevaluetoosmall", item.get("grademin", 0))
            result.grades.append((studentid, itemid, grade))
        result.feedback += [(studentid, i, v) for i, v in feedback]
        result.new_items += [(studentid, h, v) for h, v in new_items]
    return result


__all__ = ["check_import", "load_csv_content", "parse_csv_rows", "unformat_float", "GradeImportError",
           "ImportResult", "DELIMITERS"]
