"""`python -m exgen`: the same as the `exgen` command."""

import sys

from exgen.cli import main

sys.exit(main())
