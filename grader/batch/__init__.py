"""Batch grading: an answer key and a CSV of responses in, grades and feedback out.

``grader grade KEY.json RESPONSES.csv [--out DIR] [--lang pt|en] [--jobs N] [--timeout S]``
calls :func:`grade_command`; Python code calls :func:`grade_file`.

Input
-----
- The key is read by :mod:`grader.key` (docs/contracts.md, "Answer key file"); a key that
  cannot be used is one line (``file:line:column`` for bad JSON) and exit code 2.
- The CSV comes from Moodle, Google Forms or a hand-made sheet:
  *long* (one answer a row: a student column, a question column, an answer column) or *wide*
  (one student a row: a student column and a column per question), detected from the header.
  Student columns: ``id``, ``student``, ``aluno``, ``matrícula``, ``RA``, ``username``, ``email``,
  ``Endereço de email``, ``ID number``…; when several are present, the one whose values match
  most students of the key wins. A question column is the question id itself, a header that
  starts with it (``ex1.range: Faixa de K``) or holds it in brackets, a question title of the
  key, or Moodle's ``Response N`` (the N-th question of the key).
- Delimiter: the one Excel's ``sep=;`` first line names (that line is then left blank);
  else ``,``, ``;`` or tab, the one that splits the header (and the rows after it)
  consistently; ``csv.Sniffer`` breaks ties. Encoding: a BOM decides (UTF-8, UTF-16), else
  UTF-16 LE or BE without a BOM when every other byte is zero, else strict UTF-8, else
  Windows-1252 (the superset of Latin-1 that Excel writes), else Latin-1.
- A quote left open (``s001,"K > 7,5,1``) swallows no later line: the record is its own line,
  reported as malformed (``unclosed quote``), and reading starts again at the next line.
- A cell holding only ``-`` (Moodle's "no response") is a missing answer, like an empty one.
  Moodle's own columns (names, e-mail, state, dates, time taken, ``Grade/34.00``,
  ``Avaliar/34,00``) are ignored, not unknown questions.
- What the reports echo of a student's text is cut to 2,000 characters, with a note.
- Language (decimal comma, feedback): ``--lang`` when given; otherwise Portuguese when the file
  looks Brazilian (``;`` delimiter, a Latin-1 file, or Portuguese headers) and the key has
  Portuguese; otherwise the key's first language.
- Duplicates (the same student twice in wide, the same student and question twice in long):
  the latest wins, by the timestamp column when there is one and every timestamp of the group
  reads (``Timestamp``, ``Carimbo de data/hora``, ``Completed``…), else by row order. The others
  are reported as superseded.
- Nothing is dropped: every CSV record gets a status in ``report.json`` (``graded``,
  ``superseded``, ``malformed``, ``unknown-student``, ``unknown-question``, ``repeated-header``,
  ``blank``) with its line number and its fields, and every record that is not plainly graded is
  listed, with its contents, at the end of ``summary.md``.

Output (in ``--out DIR``; default: ``<csv name>-grades/`` next to the CSV)
------------------------------------------------------------------------
``grades.csv``, ``feedback/<student>.md``, ``summary.md`` and ``report.json``
(:mod:`grader.batch.reports`). Every file is written whole or not at all: the files that
changed are written into a new folder inside ``DIR`` (no fsync each), synced once, then renamed
into place, report.json and the manifest last; a rerun
gives byte-identical files (the one exception: an answer whose grading time sits right at the
deadline may time out on one run and not on another). ``manifest.json`` lists the files a run
wrote; a rerun removes only the files the earlier manifest lists that it did not write (a
student gone from the CSV), never another file; a folder of ``--out`` that is a link leaving
it (``feedback`` linked to a notes folder) is refused, nothing is written or removed through
it.

Grading runs ``grader.evaluate(spec, answer, lang=...)`` in a persistent
:class:`grader.sandbox.Pool` (``--jobs`` workers, ``--timeout`` seconds per answer); a timeout
or a dead worker is "could not grade", counted apart from wrong answers.

The stages, one module each: :mod:`.csvfile` (bytes -> records), :mod:`.layout` (the header),
:mod:`.timestamps`, :mod:`.plan` (what every record became), :mod:`.responses` (those four
in order), :mod:`.run` (the pool), :mod:`.reports` and :mod:`.command` (all of it in order).
"""

from grader.batch.command import (DEFAULT_JOBS, DEFAULT_TIMEOUT, Summary, grade_command,
                                  grade_file)
from grader.batch.errors import GradeInputError
from grader.batch.responses import Responses, read_responses
from grader.batch.run import warm_up

__all__ = ["GradeInputError", "Summary", "grade_file", "grade_command", "read_responses",
           "Responses", "warm_up", "DEFAULT_JOBS", "DEFAULT_TIMEOUT"]
