"""The words of the grader's syntax: allowed functions and constants, Greek letters, the names
that are never symbols, the words of sets and the comparison operators."""

from __future__ import annotations

import keyword
import re

__all__ = ["FUNCTIONS", "CONSTANTS", "IMAGINARY", "GREEK", "GREEK_NAMES", "FUNCTION_WORDS",
           "BANNED", "RESERVED_NAMES", "UNION_WORDS", "AND_WORDS", "REALS_WORDS", "EMPTY_WORDS",
           "SET_WORDS", "RELOPS", "FLIP", "is_valid_name", "declared"]

#: Allowed functions and their arity.
FUNCTIONS: dict[str, int] = {
    "sqrt": 1, "exp": 1, "log": 1, "ln": 1, "sin": 1, "cos": 1, "tan": 1, "atan": 1,
    "abs": 1, "Abs": 1, "CRootOf": 2,
}

#: Names of constants -> the constant ("pi", "E" or "oo").
CONSTANTS = {
    "pi": "pi", "E": "E", "e": "E",
    "oo": "oo", "inf": "oo", "Inf": "oo", "infinity": "oo", "Infinity": "oo", "infinito": "oo",
}
#: Names of the imaginary unit (when they are not declared names).
IMAGINARY = ("i", "j", "I")

#: Greek letters -> their names.
GREEK: dict[str, str] = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "epsilon", "ϵ": "epsilon",
    "ζ": "zeta", "η": "eta", "θ": "theta", "ϑ": "theta", "ι": "iota", "κ": "kappa",
    "λ": "lambda", "μ": "mu", "ν": "nu", "ξ": "xi", "ο": "omicron", "π": "pi", "ρ": "rho",
    "σ": "sigma", "ς": "sigma", "τ": "tau", "υ": "upsilon", "φ": "phi", "ϕ": "phi", "χ": "chi",
    "ψ": "psi", "ω": "omega",
    "Γ": "Gamma", "Δ": "Delta", "Θ": "Theta", "Λ": "Lambda", "Ξ": "Xi", "Π": "Pi",
    "Σ": "Sigma", "Φ": "Phi", "Ψ": "Psi", "Ω": "Omega",
}
GREEK_NAMES = frozenset(GREEK.values())

#: Function names of SymPy, Python and calculators that are not allowed: refused when called.
FUNCTION_WORDS = frozenset("""
    factorial factorial2 subfactorial binomial asin acos acot asec acsc arcsin arccos arctan
    arccot atan2 sinh cosh tanh coth asinh acosh atanh sec csc cot floor ceil ceiling frac
    round int float complex max min sum prod pow re im arg sign sgn conjugate erf erfc li Li
    Integral integrate diff Derivative limit Limit Sum Product Matrix Function Symbol
    symbols Lambda evalf simplify expand factor cancel apart together solve nsimplify
    sympify lambdify Piecewise Heaviside DiracDelta log10 log2 exp2 cbrt root real_root
    Mod mod gcd lcm isprime nextprime prime totient fibonacci lucas tf TransferFunction
    Rational Integer Float Poly RootOf rootof Pow Add Mul Eq Ne Lt Gt Le Ge
""".split()) - GREEK_NAMES

#: Never names, whatever `names` says: Python keywords and builtins that only appear in code.
BANNED = (frozenset(keyword.kwlist) | frozenset("""
    eval exec compile open input print getattr setattr delattr hasattr globals locals vars
    dir help breakpoint memoryview bytearray bytes object type super classmethod staticmethod
    property exit quit license copyright credits os sys subprocess system popen builtins
    importlib ctypes socket shutil pickle marshal
""".split())) - {"lambda"}

#: Words with a meaning of their own in the grader's syntax (not usable as symbol names).
RESERVED_NAMES = frozenset(FUNCTIONS) | frozenset(CONSTANTS) | frozenset(IMAGINARY) | BANNED

# In sets: connectives and named sets (these never start a juxtaposed factor there).
UNION_WORDS = frozenset({"U", "or", "ou"})
AND_WORDS = frozenset({"and", "e"})
REALS_WORDS = frozenset({"R", "reals", "Reals"})
EMPTY_WORDS = frozenset({"empty", "vazio", "EmptySet"})
SET_WORDS = UNION_WORDS | AND_WORDS | REALS_WORDS | EMPTY_WORDS | {"in"}

#: Comparison operators (normalized), and each one with its sides swapped.
RELOPS = frozenset({"<", "<=", ">", ">=", "=", "!="})
FLIP = {"<": ">", "<=": ">=", ">": "<", ">=": "<=", "=": "=", "!=": "!="}

_NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")


def is_valid_name(name: str) -> bool:
    """Whether ``name`` can be written as a symbol in the grader's syntax."""
    return (isinstance(name, str) and bool(_NAME_RE.match(name)) and "__" not in name
            and not name.endswith("_"))


def declared(name) -> str:
    """A name or alias as the caller declared it, its leading Greek letter spelled out."""
    if not isinstance(name, str):
        raise TypeError(f"names and aliases must be strings, not {name!r}")
    if name and name[0] in GREEK:
        name = GREEK[name[0]] + name[1:]
    return name
