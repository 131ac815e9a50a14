"""Safe, bounded parsing of the math that students and instructors type.

Nothing here evaluates text: no ``eval``/``exec``, no ``sympify`` or SymPy's own string parser,
no ``lambdify``. Every parse runs the same stages in order, each a module of its own:

1. :mod:`~grader.parse.normalize`: refuse NUL, bidi and control characters; superscripts,
   subscripts, pasted symbols and full-width forms become plain text;
2. :mod:`~grader.parse.tokens`: a strict tokenizer (length, token count, bracket depth and
   literal size checked), then a tuple of small token steps for what is parsed
   (``EXPRESSION``, ``LINES``, ``LIST``), applied in order;
3. :mod:`~grader.parse.grammar`: recursive descent into a small tree of tuples of our own,
   with limits on depth and size;
4. :mod:`~grader.parse.bounds`: exponents, degrees, digits of numeric powers and roots of that
   tree, before any SymPy object exists;
5. :mod:`~grader.parse.build`: the tree -> SymPy through an allow-list of node kinds.

:mod:`~grader.parse.sets` (the set grammar -> :class:`RealSet`), :mod:`~grader.parse.lists`
and :mod:`~grader.parse.tables` compose the same stages for sets, lists, assignments and
tables; :mod:`~grader.parse.errors` holds :class:`ParseError` (its messages, in English and
Portuguese, are grader/texts/parse.yaml), :mod:`~grader.parse.limits` the bounds,
:mod:`~grader.parse.vocabulary` the allowed words.
Numbers are made exact from their digit strings (``7.5`` -> ``Rational(15, 2)``).
"""

from grader.parse.errors import ParseError
from grader.parse.expressions import Relation, parse_expr, parse_relation
from grader.parse.limits import DEFAULT_LIMITS, Limits
from grader.parse.lists import parse_assignments, parse_list
from grader.parse.realset import RealSet, Span
from grader.parse.sets import parse_set
from grader.parse.tables import parse_table
from grader.parse.vocabulary import FUNCTIONS, RESERVED_NAMES, is_valid_name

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
