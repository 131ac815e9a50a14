"""The bounds every parse checks on the text, the tokens and the tree, before SymPy builds
anything: what keeps ``9**9**9**9`` or 5,000 nested brackets from costing hours."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Limits", "DEFAULT_LIMITS"]


@dataclass(frozen=True)
class Limits:
    """Bounds checked on the text, the tokens and the tree before SymPy builds anything."""

    max_length: int = 2000  # characters of the raw text
    max_tokens: int = 1000  # tokens of the whole text
    max_depth: int = 60  # nesting: brackets, unary signs, exponents, calls
    max_nodes: int = 600  # tree nodes of one expression (one item of a list or table)
    max_literal_digits: int = 40  # significant digits of one number literal
    max_literal_exponent: int = 100  # |n| in a literal such as 1e-3 or 2.5E+n
    max_exponent: int = 64  # |n| in b^n when b contains a variable
    max_degree: int = 256  # polynomial degree after products and powers
    max_power_digits: int = 1000  # digits of a numeric power such as 2^300 (also exp(x))
    max_root_digits: int = 100  # digits under all the roots (sqrt(n), n^(1/3)) of an expression
    max_rootof_degree: int = 16  # degree of the polynomial in CRootOf(poly, k)
    max_items: int = 200  # items of a list, points of a set, cells of a table, assignments


DEFAULT_LIMITS = Limits()
