"""Safe grading of math answers: typed answers, verdicts with feedback, bounded execution.

    import grader
    v = grader.check({"type": "set", "expected": "(15/2, oo)", "variable": "K"}, "K > 7.5")
    v.correct, v.score, v.note, v.feedback, v.understood

``check`` runs in a bounded worker process; ``evaluate`` runs in this process. Importing
``grader`` is cheap: SymPy is loaded when something is graded, python-control never.
"""

from grader.compare import SpecError, Verdict, check, evaluate, validate_spec

__all__ = ["check", "evaluate", "Verdict", "SpecError", "validate_spec"]
