"""``coleman report``: the ground-resonance compliance report of one rotor (14 CFR 27.663 / 29.663).

Writes ``report.json`` (every number), ``report.html`` (self-contained: figures
embedded, no network needed) and with ``--format html,pdf`` also ``report.pdf``,
each atomically, in ``--out DIR`` (:mod:`coleman.report`).
"""

from __future__ import annotations

import sys

from ..errors import ColemanError
from .commands import HELP
from .options import add_example_option, integer, resolve_example

__all__ = ["add_report_parser"]


def add_report_parser(sub) -> None:
    """Register ``coleman report`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    from ..report.analysis import DEFAULT_FLOQUET_POINTS

    rp = sub.add_parser(
        "report", help=HELP["report"],
        description="Ground-resonance compliance report (14 CFR 27.663 / 29.663) of a rotor file with equal blades: "
        "rotor data, whirl-speed diagram and growth rate with the margins of the operating range, one lag damper "
        "inoperative (Floquet), each landing-gear damper inoperative, the critical damper effectiveness, the least "
        "lag and pylon damping, with --uncertainty the worst case and the Monte Carlo probability of instability, "
        "and a verdict table.  Writes report.json and report.html (and report.pdf) in --out, each atomically.")
    rp.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml", help="physical rotor file (equal blades)")
    add_example_option(rp)
    rp.add_argument("--uncertainty", metavar="UNC.toml", help="tolerance box and distributions (as coleman sweep)")
    rp.add_argument("--operating", nargs=2, metavar=("LO", "HI"),
                    help="operating range with units, e.g. '240 rpm' '265 rpm' (default: the uncertainty file's "
                    "range, else the rotor file's); must lie in the analysed speeds (the rotor file's range)")
    rp.add_argument("--rated", metavar="SPEED", help="rated rotor speed with a unit (default: top of the operating "
                    "range)")
    rp.add_argument("--out", default=".", metavar="DIR", help="output folder (created if needed; default .)")
    rp.add_argument("--format", default="html", metavar="LIST",
                    help="documents besides report.json: html, pdf or html,pdf (default html)")
    rp.add_argument("--floquet-points", dest="floquet_points", type=integer("floquet-points", at_least=3),
                    default=DEFAULT_FLOQUET_POINTS,
                    help=f"speeds of the Floquet sweep over the analysed range (default {DEFAULT_FLOQUET_POINTS})")
    rp.add_argument("--samples", type=integer("samples", at_least=0),
                    help="Monte Carlo samples (default: the uncertainty file's; 0 = worst case only)")
    rp.add_argument("--seed", type=integer("seed", at_least=0), help="root seed (default: the uncertainty file's)")
    rp.add_argument("--workers", type=integer("workers", at_least=1), default=1,
                    help="Monte Carlo processes (default 1: serial)")
    rp.add_argument("--no-progress", dest="progress", action="store_false",
                    help="no progress bar (none is shown when stderr is not a terminal)")
    rp.add_argument("--json", action="store_true", help="print report.json to stdout")
    rp.set_defaults(func=_report)


def _formats(text: str) -> tuple[str, ...]:
    from ..report import FORMATS

    fs = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    bad = [f for f in fs if f not in FORMATS]
    if not fs or bad:
        raise ColemanError(f"format = {text!r}: give a comma-separated list of {', '.join(FORMATS)}")
    return fs


def _report(args) -> int:
    from pathlib import Path

    from ..io.files import ensure_dir
    from ..io.rotor_file import load_rotor
    from ..io.units import parse_quantity
    from ..report import compliance_analysis, write_report
    from ..report.text import report_lines

    resolve_example(args, required=True)
    formats = _formats(args.format)
    operating = None
    if args.operating is not None:
        operating = tuple(parse_quantity("operating", v, "angular_speed", plain_numbers=False) for v in args.operating)
    rated = None if args.rated is None else parse_quantity("rated", args.rated, "angular_speed", plain_numbers=False)
    out = ensure_dir(Path(args.out))
    cfg = load_rotor(args.rotor_file, per_blade=True)
    from ..io.damper_law_file import warn_law_unused

    warn_law_unused(cfg, args.rotor_file)
    spec = None
    if args.uncertainty is not None:
        from ..io.uncertainty_file import load_uncertainty

        spec = load_uncertainty(args.uncertainty, cfg)
    rep = compliance_analysis(cfg, args.rotor_file, operating=operating, rated=rated, spec=spec,
                              uncertainty_file=args.uncertainty, floquet_points=args.floquet_points,
                              samples=args.samples, seed=args.seed, workers=args.workers,
                              progress=args.progress and sys.stderr.isatty())
    files = write_report(rep, out, formats)
    if args.json:
        print((out / "report.json").read_text(), end="")
        return 0
    print("\n".join(report_lines(rep.data)))
    print(f"Files: {', '.join(str(f) for f in files)}")
    return 0
