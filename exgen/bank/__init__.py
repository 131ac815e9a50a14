"""Banks (``banks/*.yaml``) and set recipes (``banks/sets/*.yaml``): load, validate, compile.

Every error a person can make in a bank is one line naming file:line:column (`marks`). The
package's modules, from the bottom up:

- ``marks``: YAML read with the position of every key and value; BankError;
- ``schema``: the JSON schemas of banks and sets, and their errors in plain words;
- ``templates``: the sandboxed Jinja2 environment and the checks of a template's names;
- ``model``: a compiled bank as plain data (ParamSpec, Constraint, Exercise, Bank, SetRecipe);
- ``compile``: an exercise's expressions, parameters, constraints, setup and templates;
- ``load``: banks and set recipes from their files; ``shipped``: where exgen's own are.
"""

from exgen.bank.compile import compile_expr, compile_relation, decide_relation, parse_error_text
from exgen.bank.load import load_any, load_bank, load_set, recipe_from_banks
from exgen.bank.marks import BankError, Doc, display_path, format_path, load_yaml, parse_yaml
from exgen.bank.model import Bank, Constraint, Exercise, ParamSpec, SetEntry, SetRecipe
from exgen.bank.schema import LANGUAGES, bank_schema, check_schema, set_schema
from exgen.bank.shipped import default_banks_dir, default_set_path, shipped_banks, shipped_sets
from exgen.bank.templates import check_template, compile_template, jinja_env

__all__ = [
    "LANGUAGES",
    "Bank",
    "BankError",
    "Constraint",
    "Doc",
    "Exercise",
    "ParamSpec",
    "SetEntry",
    "SetRecipe",
    "bank_schema",
    "check_schema",
    "check_template",
    "compile_expr",
    "compile_relation",
    "compile_template",
    "decide_relation",
    "default_banks_dir",
    "default_set_path",
    "display_path",
    "format_path",
    "jinja_env",
    "load_any",
    "load_bank",
    "load_set",
    "load_yaml",
    "parse_error_text",
    "parse_yaml",
    "recipe_from_banks",
    "set_schema",
    "shipped_banks",
    "shipped_sets",
]
