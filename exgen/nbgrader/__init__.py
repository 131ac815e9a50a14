"""nbgrader: the `exgen nbgrader` command, the notebook it writes, the kernel runtime and the cell preprocessors.

Kept empty: a notebook kernel imports `exgen.nbgrader.runtime` alone."""
