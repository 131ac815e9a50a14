"""The kinds' shared helpers, one module per concept; a kind imports from the module itself.

- ``text``: the kinds' texts in every language (a catalogue per kind, read once);
- ``notation``: exact values written in the grader's syntax and in LaTeX;
- ``numeric``: floats of exact values, for comparisons, oracles and figures only;
- ``mistakes``: known wrong answers a grader can tell apart, and answer specs it can read;
- ``figures``: response and pole-zero figures (simulated with numpy);
- ``tables``: Routh tables as variant Tables and as expected answers;
- ``setup``: reading the bank's setup and filters, and its errors.
"""
