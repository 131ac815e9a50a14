"""The `exgen` command line: solve, generate, validate, nbgrader, list.

Every user error is one line on stderr and exit code 2; heavy modules are imported only by
the subcommand that needs them.
"""

from __future__ import annotations

import argparse
import sys

from exgen.model.errors import UserError


class _OneLineParser(argparse.ArgumentParser):
    """argparse prints a usage block on errors; we print one line and exit 2."""

    def error(self, message: str):
        raise UserError(f"{self.prog}: {message} (see --help)")

    def _parse_optional(self, arg_string):
        # every option of exgen is long (--name) but -h: a value that starts with one minus sign
        # ("-s^3 - 2s + 4", "-K/(s+1)") is a value, not an unknown option
        if arg_string[:1] == "-" and arg_string[:2] != "--" and arg_string not in self._option_string_actions:
            return None
        return super()._parse_optional(arg_string)


def _add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON object (the contract of DESIGN.md)")
    p.add_argument("--lang", choices=("pt", "en"), default="en", help="language of the text report")


def build_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(prog="exgen", description="Randomized control-systems exercises, solved exactly.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_OneLineParser)

    solve = sub.add_parser("solve", help="solve one problem exactly and explain it")
    solve_sub = solve.add_subparsers(dest="problem", required=True, parser_class=_OneLineParser)

    routh = solve_sub.add_parser("routh", help="Routh table, root counts, stability (range in a parameter)")
    routh.add_argument("poly", metavar="POLY", help='characteristic polynomial in s, e.g. "s^3+5s^2+(K-6)s+K"')
    routh.add_argument("--param", metavar="K", help="the free parameter: also compute the stability range in it")
    routh.add_argument("--var", default="s", help="the polynomial's variable (default s)")
    _add_common(routh)

    ess = solve_sub.add_parser("ess", help="system type, error constants and steady-state errors")
    ess.add_argument("--G", required=True, help="plant / forward path G(s)")
    ess.add_argument("--H", help="sensor H(s) (default 1)")
    ess.add_argument("--F", help="prefilter F(s), R = F R-hat (default 1)")
    ess.add_argument("--input", required=True, choices=("step", "ramp", "parabola"))
    _add_common(ess)

    pd = solve_sub.add_parser("pd", help="PD gains from zeta and wn, or zeta and wn from gains")
    pd.add_argument("--plant", required=True, help="b/(s^2 + a1 s + a0), e.g. 1/(s^2+s)")
    pd.add_argument("--zeta")
    pd.add_argument("--wn")
    pd.add_argument("--KP")
    pd.add_argument("--KD")
    _add_common(pd)

    dist = solve_sub.add_parser("disturbance", help="output under reference and disturbances, steady state")
    dist.add_argument("--plant", required=True, help="P(s), e.g. K0/(T s + 1)")
    dist.add_argument("--controller", required=True, help="K(s), e.g. K_P + K_I/s")
    for name in ("r", "du", "dy", "dn"):
        dist.add_argument(f"--{name}", help=f"step amplitude of {name} (symbolic when omitted)")
    _add_common(dist)

    gen = sub.add_parser("generate", help="write problem sets, solutions and the answer key")
    gen.add_argument("paths", nargs="*", metavar="SET_OR_BANK", help="set recipes or banks (default: the weekly set)")
    who = gen.add_mutually_exclusive_group()
    who.add_argument("--students", metavar="ROSTER.csv", help="roster exported from Moodle (id, name, email)")
    who.add_argument("--count", type=int, help="number of anonymous students s001..sNNN")
    gen.add_argument("--seed", help="course seed (default: the set's)")
    gen.add_argument("--lang", help="comma-separated languages (default: the set's)")
    gen.add_argument("--format", default="md,json", help="comma-separated: md,tex,pdf,ipynb,json,moodle")
    gen.add_argument("--out", default="out", help="output folder (default ./out)")
    gen.add_argument("--jobs", type=int, default=1, help="worker processes")
    gen.add_argument("--variants", type=int, default=20, help="variants per exercise for --format moodle")

    val = sub.add_parser("validate", help="stress-test banks: sample, solve, verify with the oracles")
    val.add_argument("banks", nargs="*", metavar="BANK", help="bank or set files (default: every shipped bank)")
    val.add_argument("--samples", type=int, default=200)
    val.add_argument("--seed", default="validate")
    val.add_argument("--jobs", type=int, default=1, help="worker processes (the report does not depend on it)")

    nbg = sub.add_parser("nbgrader", help="an nbgrader assignment where every student gets their own variant")
    nbg.add_argument("paths", nargs="*", metavar="SET", help="set recipe or banks (default: the weekly set)")
    nbg.add_argument("--course", required=True, metavar="DIR", help="the nbgrader course folder")
    nbg.add_argument("--assignment", required=True, metavar="NAME", help="assignment name, e.g. week05")
    nbg.add_argument("--seed", help="course seed (default: the set's)")
    nbg.add_argument("--lang", choices=("pt", "en"), help="language of the notebook (default: the set's first)")
    nbg.add_argument("--course-id", help="nbgrader course id for a new config (default: the folder's name)")
    nbg.add_argument("--check-ids", type=int, default=12, help="sample students verified before writing")
    nbg.add_argument("--students", metavar="ROSTER.csv",
                     help="roster: the notebook learns its id format; writes nbgrader_students.csv")
    nbg.epilog = "also: exgen nbgrader autograde --help, exgen nbgrader solutions --help"

    srv = sub.add_parser("serve", help="a self-check page for the students of a generated set")
    srv.add_argument("out", metavar="OUT", help="the folder `exgen generate --format md,json` wrote")
    srv.add_argument("--host", help="address to listen on (default 127.0.0.1)")
    srv.add_argument("--port", type=int, help="port (default 8000)")
    srv.add_argument("--token", help="the instructor's token (default: the config's, else a new one, printed)")
    srv.add_argument("--config", metavar="FILE", help="TOML file: token, host, port, workers, processes")
    srv.add_argument("--workers", type=int, help="grading worker processes per server process (default 2)")
    srv.add_argument("--processes", type=int, help="server processes on the port, sharing OUT's database (default 1)")
    srv.add_argument("--no-rate-limit", action="store_true", help="no per-student limit on checks (benchmarks)")

    lst = sub.add_parser("list", help="banks, exercises and kinds")
    lst.add_argument("banks", nargs="*", metavar="BANK")
    return parser


def nbgrader_step_parser(step: str) -> argparse.ArgumentParser:
    """`exgen nbgrader autograde` / `exgen nbgrader solutions` (the steps after `exgen nbgrader`)."""
    p = _OneLineParser(prog=f"exgen nbgrader {step}", description=(
        "grade submissions from their text, then run nbgrader autograde for feedback" if step == "autograde"
        else "each student's worked solutions for their nbgrader variant, and answers.json"))
    p.add_argument("--course", required=True, metavar="DIR", help="the nbgrader course folder")
    p.add_argument("--assignment", required=True, metavar="NAME")
    if step == "autograde":
        p.add_argument("--student", help="only this student")
        p.add_argument("--force", action="store_true", help="passed to nbgrader autograde")
        p.add_argument("nbgrader_args", nargs=argparse.REMAINDER, metavar="-- NBGRADER_ARGS",
                       help="more arguments for nbgrader autograde, after --")
    else:
        p.add_argument("--students", metavar="ROSTER.csv", help="the roster (default: the students who submitted)")
        p.add_argument("--no-pdf", action="store_true", help="Markdown only")
    return p


def _run(args: argparse.Namespace) -> int:
    if args.command == "solve":
        from exgen.commands import solve

        return solve.solve_command(args)
    if args.command == "generate":
        from exgen.commands.generate import generate_command

        return generate_command(args)
    if args.command == "validate":
        from exgen.commands.validate import validate_command

        return validate_command(args)
    if args.command == "nbgrader":
        from exgen.nbgrader.command import nbgrader_command

        return nbgrader_command(args)
    if args.command == "serve":
        try:
            from exgen.serve.command import serve_command
        except ImportError as exc:
            raise UserError(f"exgen serve needs {exc.name}: pip install 'exgen[serve]'") from None

        return serve_command(args)
    if args.command == "list":
        from exgen.commands.generate import list_command

        return list_command(args)
    raise UserError(f"unknown command {args.command!r}")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        if argv[:1] == ["nbgrader"] and argv[1:2] and argv[1] in ("autograde", "solutions"):
            from exgen.nbgrader.command import step_command

            return step_command(argv[1], nbgrader_step_parser(argv[1]).parse_args(argv[2:]))
        args = build_parser().parse_args(argv)
        return _run(args)
    except UserError as exc:
        print(f"exgen: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("exgen: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
