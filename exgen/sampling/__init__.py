"""Sampling: seeds, parameter draws, constraints, filters, rejection sampling, distinct variants.

The package's modules, from the bottom up:

- ``seeds``: the seed of a draw, its random generator, variant keys, exact values as text;
- ``params``: one draw of every parameter of an exercise, and its constraints;
- ``filters``: the generic filters of a bank on a variant's answers;
- ``context``: the helpers behind a kind's BuildContext (setup expressions, templates);
- ``draws``: rejection sampling of one student's draw (tries, builds, the accepted Draw);
- ``distinct``: variants kept distinct across the students of one exercise.

Same seed, same bytes: nothing here depends on time, dict order or ``hash()``.
"""

from exgen.sampling.context import ContextHelpers
from exgen.sampling.distinct import DistinctDraws, Distinctness, assign_distinct
from exgen.sampling.draws import (
    MAX_TRIES,
    Built,
    Draw,
    DrawStats,
    GenerationError,
    Tries,
    Unsatisfiable,
    build_try,
    draw_variant,
)
from exgen.sampling.filters import failed_filter
from exgen.sampling.params import failed_constraint, sample_params
from exgen.sampling.seeds import (
    KEY_LENGTH,
    canonical,
    derive_seed,
    make_rng,
    seed_fingerprint,
    value_text,
    variant_key,
)

__all__ = [
    "KEY_LENGTH",
    "MAX_TRIES",
    "Built",
    "ContextHelpers",
    "DistinctDraws",
    "Distinctness",
    "Draw",
    "DrawStats",
    "GenerationError",
    "Tries",
    "Unsatisfiable",
    "assign_distinct",
    "build_try",
    "canonical",
    "derive_seed",
    "draw_variant",
    "failed_constraint",
    "failed_filter",
    "make_rng",
    "sample_params",
    "seed_fingerprint",
    "value_text",
    "variant_key",
]
