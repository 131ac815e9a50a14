"""``grader``: check one answer, or grade a class.

    grader check --type set --expected "(15/2, oo)" --variable K "K > 7.5" [--lang pt] [--json]
    grader check --key key.json --student s001 --question ex1.range "]7,5; +∞[" [--json]
    grader grade key.json responses.csv [--out DIR]

Exit codes: 0 when the answer (or the class) was graded, right or wrong; 2 for a user error
(a bad spec, an unknown student or question, a missing file), reported in one line on stderr.
An answer that starts with "-" and has no spaces (``-2+3j``) may need ``--`` before it.
"""

from __future__ import annotations

import argparse
import json
import sys

from grader import key as answer_key
from grader import messages as M
from grader.answers import TYPES
from grader.compare import SpecError, check

_TEXTS = M.catalogue("cli")


class _UserError(Exception):
    pass


def _build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="grader", description="Check math answers safely: typed answers, feedback, "
                                   "partial credit.")
    sub = parser.add_subparsers(dest="command", metavar="{check,grade}")
    sub.required = True

    c = sub.add_parser("check", help="check one answer against a value or an answer key",
                       description="Check one answer. Either --type and --expected, or --key, "
                                   "--student and --question.")
    c.add_argument("answer", nargs="?", metavar="ANSWER", help="the answer as a student types it")
    c.add_argument("--type", choices=tuple(TYPES), help="answer type")
    c.add_argument("--expected", metavar="VALUE", help="the right answer, in the grader's syntax")
    c.add_argument("--key", metavar="KEY.json", help="an answer key written by exgen")
    c.add_argument("--student", metavar="ID", help="student id in the key")
    c.add_argument("--question", metavar="Q", help="question id in the key (e.g. ex1.range)")
    c.add_argument("--lang", choices=M.LANGS, help="language of input and feedback "
                                                   "(default: en, or the key's first language)")
    c.add_argument("--variable", help="the variable (set: K; tf, polynomial: s)")
    c.add_argument("--rtol", type=float, help="relative tolerance (default 1e-3)")
    c.add_argument("--atol", type=float, help="absolute tolerance (default 1e-9)")
    c.add_argument("--names", help="comma-separated names a student may use")
    c.add_argument("--alias", action="append", default=[], metavar="ALIAS=NAME",
                   help="a name alias, e.g. Kp=K_P (repeatable)")
    c.add_argument("--option", action="append", default=[], metavar="ID=LABEL",
                   help="a choice option (repeatable)")
    c.add_argument("--exact", action="store_true", help="accept exact values only")
    c.add_argument("--up-to-constant", action="store_true",
                   help="polynomial: accept a constant multiple")
    c.add_argument("--compare", choices=("rows", "signs"), help="table: how to compare")
    c.add_argument("--cancellation", choices=("allow", "forbid"),
                   help="tf: pole-zero cancellation policy")
    c.add_argument("--timeout", type=float, default=2.0, help="seconds (default 2)")
    c.add_argument("--json", action="store_true", help="print the verdict as JSON")

    g = sub.add_parser("grade", help="grade a CSV of responses against a key",
                       description="Grade a class: long (student, question, answer) or wide CSV.")
    g.add_argument("key", metavar="KEY.json")
    g.add_argument("responses", metavar="RESPONSES.csv")
    g.add_argument("--out", metavar="DIR", help="output folder")
    g.add_argument("--lang", choices=M.LANGS, help="language of the feedback")
    g.add_argument("--jobs", type=int, help="worker processes")
    g.add_argument("--timeout", type=float, help="seconds per answer")
    g.add_argument("--roster", metavar="ROSTER.csv",
                   help="Moodle report: the course's users (email, ID number or username)")
    g.add_argument("--grade-max", type=float, metavar="X",
                   help="Moodle report: the maximum of the quiz's grade item")
    return parser


# options whose value may start with "-" (``--expected -2+3*I``, ``--expected "-1, -2"``)
_VALUE_OPTIONS = {"--expected", "--variable", "--names", "--alias", "--option"}


def _join_values(argv: list) -> list:
    out, i = [], 0
    while i < len(argv):
        arg = argv[i]
        if arg == "--":
            out.extend(argv[i:])
            break
        if arg in _VALUE_OPTIONS and i + 1 < len(argv):
            out.append(f"{arg}={argv[i + 1]}")
            i += 2
            continue
        out.append(arg)
        i += 1
    return out


def main(argv=None) -> int:
    parser = _build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args, extra = parser.parse_known_args(_join_values(argv))
    if extra:
        # an answer such as "-2+3j" looks like an option to argparse: take it as the answer
        if args.command == "check" and args.answer is None and len(extra) == 1:
            args.answer = extra[0]
        else:
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
    try:
        if args.command == "grade":
            from grader.batch import grade_command

            return grade_command(args)
        return _check(args)
    except (_UserError, SpecError) as exc:
        print(f"grader: error: {exc}", file=sys.stderr)
        return 2


def _pairs(items: list, what: str) -> dict:
    out = {}
    for item in items:
        left, sep, right = item.partition("=")
        if not sep or not left.strip() or not right.strip():
            raise _UserError(f"{what} {item!r} must look like NAME=VALUE")
        out[left.strip()] = right.strip()
    return out


def _spec_from_args(args) -> dict:
    if args.expected is None:
        raise _UserError("give --expected VALUE with --type (or --key, --student, --question)")
    spec = {"type": args.type, "expected": args.expected}
    if args.variable:
        spec["variable"] = args.variable
    if args.rtol is not None:
        spec["rtol"] = args.rtol
    if args.atol is not None:
        spec["atol"] = args.atol
    if args.names:
        spec["names"] = [n.strip() for n in args.names.split(",") if n.strip()]
    if args.alias:
        spec["aliases"] = _pairs(args.alias, "--alias")
    if args.exact:
        spec["exact"] = True
    if args.up_to_constant:
        spec["up_to_constant"] = True
    if args.compare:
        spec["compare"] = args.compare
    if args.cancellation:
        spec["cancellation"] = args.cancellation
    if args.option:
        spec["options"] = [{"id": k, "label": v} for k, v in _pairs(args.option,
                                                                    "--option").items()]
    return spec


def _spec_from_key(args) -> tuple[dict, str]:
    if not args.student or not args.question:
        raise _UserError("--key needs --student ID and --question Q")
    for flag in ("type", "expected", "variable", "rtol", "atol", "names"):
        if getattr(args, flag) is not None:
            raise _UserError(f"--{flag} cannot be used with --key (the key has it)")
    try:
        key = answer_key.read(args.key)
    except answer_key.KeyFileError as exc:
        raise _UserError(str(exc)) from None
    entry = key.entry(args.student)
    if entry is None:
        raise _UserError(f"{args.key}: unknown student {args.student!r}")
    spec = entry.answers.get(args.question)
    if spec is None:
        known = ", ".join(sorted(entry.answers))
        raise _UserError(f"{args.key}: student {args.student!r} has no question "
                         f"{args.question!r}" + (f" (questions: {known})" if known else ""))
    lang = args.lang
    if lang is None:
        langs = [x for x in key.languages if x in M.LANGS]
        lang = langs[0] if langs else "en"
    return spec, lang


def _check(args) -> int:
    if args.answer is None:
        raise _UserError("give the ANSWER to check")
    if args.key:
        spec, lang = _spec_from_key(args)
    elif args.type:
        spec, lang = _spec_from_args(args), args.lang or "en"
    else:
        raise _UserError("give --type TYPE --expected VALUE, or --key KEY --student ID "
                         "--question Q")
    if args.timeout is not None and args.timeout <= 0:
        raise _UserError("--timeout must be positive")
    verdict = check(spec, args.answer, lang=lang, timeout=args.timeout)
    if args.json:
        print(json.dumps(verdict.to_json(), ensure_ascii=False))
        return 0
    print(_friendly(verdict, lang))
    return 0


def _friendly(verdict, lang: str) -> str:
    lines = []
    if verdict.understood:
        lines.append(verdict.understood)
    if verdict.note in ("unparsable", "ambiguous", "timeout", "worker-error", "internal-error"):
        lines.append(_TEXTS.text("cli-result-ungraded", lang))
    else:
        key = "cli-result-correct" if verdict.correct else "cli-result-wrong"
        lines.append(_TEXTS.text(key, lang, score=M.format_score(verdict.score, lang)))
    lines.append(verdict.feedback)
    if verdict.note not in ("correct", "wrong"):
        lines.append(_TEXTS.text("cli-note", lang, note=verdict.note))
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
