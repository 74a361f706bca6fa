"""The ``coleman`` command: the root parser and the dispatch to one module per subcommand.

``coleman`` alone prints the help (on stdout) and a one-line error on stderr,
exit status 2 (argparse's status for a missing command); ``coleman --help``
and ``coleman --version`` exit 0.  Bad input prints one line on stderr and
exits with status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import sys
import warnings

from ..errors import ColemanError
from ..io.text import stability_text as format_table  # the name before the split into modules
from .commands import COMMANDS, HELP

__all__ = ["main", "build_parser", "format_table"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, status 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The ``coleman`` parser.

    Parameters
    ----------
    command : str, optional
        Register this command in full and the others by name and one-line
        help only (enough for ``coleman --help`` and for argparse's choice
        check), so that only that command's module is imported.  Default:
        every command in full.
    """
    from .. import __version__

    ap = _Parser(prog="coleman", description="Ground-resonance stability of hinged-blade rotors "
                 "(Coleman, NACA ARR 3G29, 1943).")
    ap.add_argument("--version", action="version", version=f"coleman {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    full = {m for n, m in COMMANDS if command is None or n == command}
    done = set()
    for name, module in COMMANDS:
        if module not in full:
            sub.add_parser(name, help=HELP[name])
        elif module not in done:  # one module may register several commands
            _registrar(module)(sub)
            done.add(module)
    return ap


def _registrar(module: str):
    """The function of ``coleman.cli.<module>`` that registers its command(s), imported now."""
    match module:
        case "stability":
            from .stability import add_stability_parser as add
        case "charts":
            from .charts import add_charts_parser as add
        case "design":
            from .design import add_design_parser as add
        case "identify":
            from .identify import add_identify_parser as add
        case "sweep":
            from .sweep import add_sweep_parser as add
        case "floquet":
            from .floquet import add_floquet_parsers as add
        case "report":
            from .report import add_report_parser as add
        case "shaft":
            from .shaft import add_shaft_parser as add
        case "response":
            from .response import add_response_parser as add
        case "limit_cycle":
            from .limit_cycle import add_limit_cycle_parser as add
        case "drillstring":
            from .drillstring import add_drillstring_parser as add
    return add


def _command(argv: list[str]) -> str:
    """The command named in ``argv``: its first word not starting with ``-`` (``""`` when there is none)."""
    return next((a for a in argv if not a.startswith("-")), "")


def main(argv: list[str] | None = None) -> int:
    """Run ``coleman`` with ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    ap = build_parser(_command(argv))
    args = ap.parse_args(argv)
    if args.command is None:
        ap.print_help()
        print("coleman: error: give a command, e.g. 'coleman stability --help'", file=sys.stderr)
        return 2
    def one_line(message, category, filename, lineno, file=None, line=None):
        print(f"coleman {args.command}: warning: {message}", file=sys.stderr)

    try:
        with warnings.catch_warnings():
            warnings.showwarning = one_line  # suspicious input: one line on stderr, no source echo
            return args.func(args)
    except (ColemanError, ValueError) as e:  # ValueError: numeric input a library call rejects
        print(f"coleman {args.command}: error: {e}", file=sys.stderr)
        return 2
    except (ArithmeticError, RecursionError) as e:  # overflow or nesting too deep: one line, not a traceback
        print(f"coleman {args.command}: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        name = e.filename2 or e.filename or ""  # os.replace(tmp, target): name the target
        print(f"coleman {args.command}: error: {e.strerror or e}: {name}".rstrip(": "), file=sys.stderr)
        return 2
