"""Whether the files being loaded are trusted: written by exgen itself from validated banks."""

import contextvars

# True while loading files exgen wrote itself from banks it had validated (a notebook kernel
# reading its assignment's set: see exgen.nbgrader.runtime): the schema and template checks are
# skipped there, as they cost a kernel more than a tenth of a second per submission
TRUSTED = contextvars.ContextVar("exgen_bank_trusted", default=False)
