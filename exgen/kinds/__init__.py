"""Exercise kinds: one module per family of the course.

- ``context``: what a build gets and may raise (ExerciseSpec, BuildContext, Reject,
  OracleDisagreement);
- ``base``: the Kind base, its build in phases and the build cache;
- ``kit``: the helpers the kinds share (texts, notation, numeric, mistakes, figures, tables);
- ``routh``, ``ess``, ``pd``, ``actions``, ``disturbance``: the kinds, each its module with
  its texts beside it (``pd.yaml``); they never import one another;
- ``registry``: the kinds a bank may name (``get_kind``).

A kind module defines a ``Kind`` subclass and its instance ``KIND``, with:

- ``NAME``: the kind's name as written in a bank (``kind: routh``);
- ``DESCRIPTION``: Text (pt/en), shown by ``exgen list``;
- ``SETUP_SCHEMA``: a JSON schema (dict) for the exercise's ``setup`` mapping;
- ``QUESTIONS``: dict question id -> Text describing it (what a bank may ask for);
- ``CONTEXT``: dict template variable -> Text describing it (what statements may use);
- ``build(ctx: BuildContext) -> Variant``: solve exactly, verify with the oracle, and build
  the Variant; raise ``Reject`` when the draw fails a filter (the sampler draws again) and
  ``OracleDisagreement`` when the oracle disagrees with the exact solution (never silent).

Optional, read by the bank loader (exgen.bank; see banks/README.md "For kind authors"):

- in ``SETUP_SCHEMA``, a top-level string property is an expression in grader syntax (checked
  when the bank loads: parse errors and unknown names at their line and column) unless it has
  ``enum``/``const`` or ``"x-expr": false``; ``"x-variables": ["s", "K"]`` lists its free
  variables besides the parameters (default: ``SETUP_VARIABLES``, ``("s",)``);
  ``"x-expected": "..."`` words the "expected ..." of a schema error;
- ``FILTERS_SCHEMA``: a JSON schema for the kind's own filters (``ctx.exercise.filters`` holds
  only those; the generic ``max_denominator``, ``max_abs``, ``positive``, ``integer`` are
  applied by the sampler on the built Variant's answers).

Bank prompts (``ctx.prompt``) are templates like the statement: render them with ``ctx.render``
and the same values. In ``ctx.render``, a value given as ``{"pt": ..., "en": ...}`` is picked
per language; templates also see ``params`` (name -> LaTeX of the value) and ``lang``. The
sampler fills in ``Variant.key``, ``seed``, ``params`` and ``exercise`` after ``build``.

Kinds never render a format and never read files other than their own texts.
"""

from exgen.kinds.context import BuildContext, ExerciseSpec, OracleDisagreement, Reject

__all__ = ["BuildContext", "ExerciseSpec", "OracleDisagreement", "Reject"]
