"""Rewrite one section of bench/README.md in place (the benchmark scripts' `--readme`).

A section is the text between `<!-- NAME:begin -->` and `<!-- NAME:end -->`; a missing
section is appended. The file is replaced atomically, so an interrupted run leaves it whole.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

README = Path(__file__).resolve().parent / "README.md"


def markers(name: str) -> tuple[str, str]:
    return f"<!-- {name}:begin -->", f"<!-- {name}:end -->"


def replace_section(name: str, body: str, path: Path = README) -> None:
    """Put `body` (without the markers) between the markers of section `name`."""
    begin, end = markers(name)
    section = f"{begin}\n{body.strip(chr(10))}\n{end}"
    old = path.read_text(encoding="utf-8") if path.exists() else "# Benchmarks\n"
    if begin in old and end in old:
        new = old[:old.index(begin)] + section + old[old.index(end) + len(end):]
    else:
        new = old.rstrip("\n") + "\n\n" + section + "\n"
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".README.md.", suffix=".tmp")
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        fh.write(new)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def replace_figures(name: str, explanation: str, figures: str) -> None:
    """Section `name`: the explanation, then the figures of this run in a code block, saying
    which command rewrites them (`python bench/NAME.py --readme`)."""
    replace_section(name, f"""{explanation.rstrip()}

Figures of the last run (`python bench/{name}.py --readme` rewrites this section):

```
{figures}
```
""")
