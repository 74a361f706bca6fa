"""``coleman shaft critical-speeds``: critical speeds of a shaft on bearings (Prohl; docs/shafts.md)."""

from __future__ import annotations

import json

from ..errors import ColemanError
from ..io.files import plot_path as _plot_path
from ..io.files import write_figure as _write_figure
from .commands import HELP

__all__ = ["add_shaft_parser"]


def _critical_speeds(args) -> int:
    from ..io.shaft_file import load_shaft
    from ..io.text import speed_point_text
    from ..rotor.speed import RAD_S_PER_RPM
    from ..shaft import critical_speeds

    plot = None if args.plot is None else _plot_path(args.plot)
    cfg = load_shaft(args.shaft_file)
    lo, hi = cfg.speed_range or (None, None)
    if args.rpm_max is not None:
        hi = args.rpm_max * RAD_S_PER_RPM
    if args.rpm_min is not None:
        lo = args.rpm_min * RAD_S_PER_RPM
    if hi is None:
        raise ColemanError(f"{args.shaft_file}: no speed range: give range = [lo, hi] in the file or --rpm-max")
    lo = 0.0 if lo is None else lo
    if not lo < hi:
        raise ColemanError(f"speed range {lo / RAD_S_PER_RPM:g} .. {hi / RAD_S_PER_RPM:g} rpm: the lower speed "
                           "must be below the upper")
    shaft = cfg.shaft
    planes = ("x",) if shaft.isotropic else ("x", "y")
    whirls = ("forward", "backward") if args.whirl == "both" else (args.whirl,)
    results = [critical_speeds(shaft, hi, omega_min=lo, plane=p, whirl=w) for p in planes for w in whirls]
    d = {"name": shaft.name, "stations": shaft.stations, "total_mass": {"value": shaft.total_mass, "unit": "kg"},
         "isotropic": shaft.isotropic, "cases": [r.to_dict() for r in results]}
    if plot is not None:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(8, 2.2 + 1.6 * len(results)), layout="constrained")
        axes = fig.subplots(len(results), 1, sharex=True, squeeze=False)[:, 0]
        for ax, r in zip(axes, results):
            r.plot(ax)
        _write_figure(fig, plot)
        d["plot"] = str(plot)
    if args.json:
        print(json.dumps(d, indent=2, allow_nan=False))
        return 0
    print(f"Critical speeds{' of ' + shaft.name if shaft.name else ''}: {shaft.stations} stations, "
          f"total mass {shaft.total_mass:.4g} kg, Prohl's transfer matrices")
    print(f"  speeds {lo / RAD_S_PER_RPM:g} .. {hi / RAD_S_PER_RPM:g} rpm"
          + ("; isotropic bearings: the x and y planes are the same" if shaft.isotropic else ""))
    for r, c in zip(results, d["cases"]):
        print(f"{r.whirl} whirl, plane {r.plane}:" if not shaft.isotropic else f"{r.whirl} whirl:")
        if not c["critical_speeds"]:
            print("  none in the range")
        for k, cs in enumerate(c["critical_speeds"], start=1):
            print(f"  {k}: {speed_point_text(cs['speed'])}")
    if plot is not None:
        print(f"Plot written to {plot}")
    return 0


def add_shaft_parser(sub) -> None:
    """Register ``coleman shaft`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    from .options import number

    sp = sub.add_parser("shaft", help=HELP["shaft"], description=HELP["shaft"] + " (docs/shafts.md).")
    ss = sp.add_subparsers(dest="shaft_command", required=True, metavar="{critical-speeds}")
    cs = ss.add_parser("critical-speeds", help="undamped critical speeds by Prohl's transfer-matrix method",
                       description="Every undamped critical speed (synchronous whirl) of the shaft in the speed "
                                   "range, by Prohl's transfer matrices: roots of the boundary residual, "
                                   "bracketed by the exact count of natural frequencies below a trial speed "
                                   "(Sylvester's inertia of the lumped model) and found by Brent's method. "
                                   "Forward and backward whirl differ by the discs' gyroscopic moments; "
                                   "anisotropic bearings give the x and y planes separately.")
    cs.add_argument("shaft_file", metavar="SHAFT.toml", help="shaft file (sections, discs, bearings)")
    cs.add_argument("--rpm-min", type=number("rpm-min", at_least=0.0), help="lowest speed [rpm] (default: the file's)")
    cs.add_argument("--rpm-max", type=number("rpm-max", above=0.0), help="highest speed [rpm] (default: the file's)")
    cs.add_argument("--whirl", choices=("forward", "backward", "both"), default="both",
                    help="synchronous whirl direction (default both)")
    cs.add_argument("--plot", metavar="FILE", help="write the mode shapes (.png/.svg/.pdf)")
    cs.add_argument("--json", action="store_true", help="print one JSON object")
    cs.set_defaults(func=_critical_speeds)
