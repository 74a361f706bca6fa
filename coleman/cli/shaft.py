"""``coleman shaft critical-speeds|campbell|threshold|unbalance|map``: critical speeds (Prohl), damped frequencies
(Lund) with the damped critical speeds, the stability threshold speed, the unbalance response and the critical
speed map of a shaft on bearings (docs/shafts.md)."""

from __future__ import annotations

import sys

from ..errors import ColemanError
from ..io.files import plot_path as _plot_path
from .commands import HELP
from .options import write_then_print

__all__ = ["add_shaft_parser"]


def _speed_range(args, cfg):
    """The speed range [rad/s] from the file's ``range`` and ``--rpm-min/--rpm-max``."""
    from ..rotor.speed import RAD_S_PER_RPM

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
    return lo, hi


def _load(args):
    """The ``--plot`` target (checked before any work) and the shaft file of ``args``."""
    from ..io.shaft_file import load_shaft

    return None if args.plot is None else _plot_path(args.plot), load_shaft(args.shaft_file)


def _critical_speeds(args) -> int:
    from ..io.text import speed_point_text
    from ..rotor.speed import RAD_S_PER_RPM
    from ..shaft import critical_speeds

    plot, cfg = _load(args)
    lo, hi = _speed_range(args, cfg)
    shaft = cfg.shaft
    planes = ("x",) if shaft.isotropic else ("x", "y")
    whirls = ("forward", "backward") if args.whirl == "both" else (args.whirl,)
    results = [critical_speeds(shaft, hi, omega_min=lo, plane=p, whirl=w) for p in planes for w in whirls]
    d = {"name": shaft.name, "stations": shaft.stations, "total_mass": {"value": shaft.total_mass, "unit": "kg"},
         "isotropic": shaft.isotropic, "cases": [r.to_dict() for r in results]}

    def draw(fig):
        for ax, r in zip(fig.subplots(len(results), 1, sharex=True, squeeze=False)[:, 0], results):
            r.plot(ax)

    def text():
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

    return write_then_print(d, args.json, text, figures=[(plot, (8, 2.2 + 1.6 * len(results)), draw)])


def _campbell(args) -> int:
    import numpy as np

    from ..io.text import speed_point_text
    from ..rotor.speed import RAD_S_PER_RPM
    from ..shaft import campbell, damped_critical_speeds, threshold_speed

    plot, cfg = _load(args)
    lo, hi = _speed_range(args, cfg)
    result = campbell(cfg.shaft, np.linspace(lo, hi, args.points), hi,
                      progress=not args.no_progress and sys.stderr.isatty())
    critical = damped_critical_speeds(cfg.shaft, (lo, hi), hi, grid=result) if args.points >= 2 else []
    onset = threshold_speed(cfg.shaft, (lo, hi), hi, grid=result) if args.points >= 2 else None
    d = {"name": cfg.shaft.name, "stations": cfg.shaft.stations, **result.to_dict()}
    d["damped_critical_speeds"] = [c.to_dict() for c in critical]
    if onset is not None:
        d["stability"] = onset.to_dict()
    d["method"] = result.modes[0].method

    def draw(fig):
        result.plot(fig.subplots(2, 1, sharex=True), critical, onset)

    def text():
        name = cfg.shaft.name
        print(f"Damped natural frequencies{' of ' + name if name else ''} (Lund's transfer matrices), "
              f"frequencies up to {hi / RAD_S_PER_RPM:g} cpm")
        for m in result.modes:
            cells = ", ".join(f"{z.imag / RAD_S_PER_RPM:.1f} cpm (log dec {ld if abs(ld) > 2e-8 else 0.0:.4g})"
                              for z, ld in zip(m.eigenvalues, m.log_decrements)) or "none"
            print(f"  {m.spin / RAD_S_PER_RPM:8.1f} rpm: {cells}")
        if args.points >= 2:
            print("Damped critical speeds (damped frequency = spin, by Brent's method):"
                  + ("" if critical else " none in the range"))
            for c, row in zip(critical, d["damped_critical_speeds"]):
                ld = c.log_decrement if abs(c.log_decrement) > 2e-8 else 0.0   # rounding of an undamped mode
                print(f"  {speed_point_text(row['speed'])}, {c.whirl} whirl, log dec {ld:.4g}")
            _threshold_text(onset)

    return write_then_print(d, args.json, text, figures=[(plot, (8, 6.5), draw)])


def _threshold_text(onset) -> None:
    from ..io.text import speed_point_text

    d = onset.to_dict()
    if onset.unstable_at_lowest_speed:
        print("Stability: a mode already grows at the lowest speed (the threshold speed lies below the range)")
    elif onset.speed is None:
        print("Stability: no mode grows in the speed range (no threshold speed)")
    else:
        t = d["threshold"]
        print(f"Stability threshold speed: {speed_point_text(t['speed'])}; whirl at onset "
              f"{speed_point_text(t['whirl_frequency'])}, whirl ratio {onset.whirl_ratio:.4f}")


def _threshold(args) -> int:
    import numpy as np

    from ..rotor.speed import RAD_S_PER_RPM, speed_point
    from ..shaft import campbell, threshold_speed

    plot, cfg = _load(args)
    lo, hi = _speed_range(args, cfg)
    top = hi if args.cpm_max is None else args.cpm_max * RAD_S_PER_RPM
    grid = campbell(cfg.shaft, np.linspace(lo, hi, args.points), top,
                    progress=not args.no_progress and sys.stderr.isatty())
    onset = threshold_speed(cfg.shaft, (lo, hi), top, grid=grid)
    d = {"name": cfg.shaft.name, "stations": cfg.shaft.stations, **onset.to_dict(),
         "frequency_range": [speed_point(0.0), speed_point(top)], "points": args.points}

    def draw(fig):
        grid.plot(fig.subplots(2, 1, sharex=True), (), onset)

    def text():
        name = cfg.shaft.name
        print(f"Stability threshold{' of ' + name if name else ''}: Lund's damped modes at {args.points} speeds "
              f"{lo / RAD_S_PER_RPM:g} .. {hi / RAD_S_PER_RPM:g} rpm bracket the onset; Brent's method on the "
              "growth rate")
        _threshold_text(onset)

    return write_then_print(d, args.json, text, figures=[(plot, (8, 6.5), draw)])


def _unbalance(args) -> int:
    import numpy as np

    from ..io.text import speed_point_text
    from ..rotor.speed import RAD_S_PER_RPM
    from ..shaft.unbalance import response_peaks, unbalance_response

    plot, cfg = _load(args)
    if not cfg.unbalances:
        raise ColemanError(f"{args.shaft_file}: no [[unbalance]] tables: the response needs an unbalance")
    lo, hi = _speed_range(args, cfg)
    st = cfg.shaft.stations
    station = args.station if args.station is not None else cfg.unbalances[0].station
    if not 0 <= station < st:
        raise ColemanError(f"station = {station}: must be a station 0 .. {st - 1}")
    speeds = np.linspace(max(lo, 1e-3 * hi), hi, args.points)
    resp = unbalance_response(cfg.shaft, cfg.unbalances, speeds)
    peaks = response_peaks(cfg.shaft, cfg.unbalances, speeds, station)
    operating = None if args.operating is None else tuple(r * RAD_S_PER_RPM for r in args.operating)
    rows = []
    for p in peaks:
        row = p.to_dict()
        if operating is not None:
            a, b = operating
            above = p.speed > b
            margin = (p.speed - b) / b if above else (a - p.speed) / a if p.speed < a else -0.0
            row["separation_margin"] = {"value": margin, "required": p.required_margin(above), "unit": "fraction",
                                        "inside_operating_range": a <= p.speed <= b}
        rows.append(row)
    d = {"name": cfg.shaft.name, "unbalances": [{"station": u.station, "magnitude": {"value": u.magnitude,
                                                                                       "unit": "kg*m"},
                                                  "angle": {"value": u.angle, "unit": "rad"}}
                                                 for u in cfg.unbalances],
         "response": resp.to_dict(station), "peaks": rows,
         "method": "transfer matrices at s = i Omega with the unbalance forces (docs/shafts.md, eq. S6); peaks by "
                   "Brent's method, half-power speeds by brentq (API 684 amplification factor)"}

    def draw(fig):
        from ..plotting.shaft import _unbalance_axes

        resp.plot(station, _unbalance_axes(fig), peaks)

    def text():
        print(f"Unbalance response{' of ' + cfg.shaft.name if cfg.shaft.name else ''} at station {station}, "
              f"{len(speeds)} speeds {speeds[0] / RAD_S_PER_RPM:g} .. {hi / RAD_S_PER_RPM:g} rpm")
        if not peaks:
            print("  no peak inside the speed range")
        for p, row in zip(peaks, rows):
            af = "n/a (no half-power points in the range)" if p.amplification_factor is None \
                else f"{p.amplification_factor:.4g}"
            line = f"  peak at {speed_point_text(row['speed'])}: {p.amplitude * 1e6:.4g} um, amplification factor {af}"
            if "separation_margin" in row:
                sm = row["separation_margin"]
                need = "n/a" if sm["required"] is None else f"{100 * sm['required']:.1f} %"
                line += (" (inside the operating range)" if sm["inside_operating_range"] else
                         f", separation margin {100 * sm['value']:.1f} % (API 684 asks {need})")
            print(line)

    return write_then_print(d, args.json, text, figures=[(plot, (11, 6), draw)])


def _map(args) -> int:
    import numpy as np

    from ..rotor.speed import RAD_S_PER_RPM
    from ..shaft import critical_speed_map

    plot, cfg = _load(args)
    _, hi = _speed_range(args, cfg)
    if not args.k_min < args.k_max:
        raise ColemanError(f"--k-min {args.k_min:g} N/m must be below --k-max {args.k_max:g} N/m")
    k = np.logspace(np.log10(args.k_min), np.log10(args.k_max), args.points)
    m = critical_speed_map(cfg.shaft, k, hi, modes=args.modes)
    d = {"name": cfg.shaft.name, **m.to_dict(),
         "method": "Prohl's transfer matrices at each bearing stiffness (every bearing the same, both planes)"}

    def text():
        rpm = lambda v: ", ".join(f"{w / RAD_S_PER_RPM:.1f}" for w in v) or "none"  # noqa: E731
        print(f"Critical speed map{' of ' + cfg.shaft.name if cfg.shaft.name else ''}: {args.points} bearing "
              f"stiffnesses {args.k_min:g} .. {args.k_max:g} N/m, critical speeds up to {hi / RAD_S_PER_RPM:g} rpm")
        print(f"  free-free asymptotes [rpm]: {rpm(m.free_free)}")
        print(f"  rigid-bearing asymptotes [rpm]: {rpm(m.rigid)}")
        for ki, row in zip(m.stiffness, m.speeds):
            print(f"  k = {ki:10.4g} N/m: {rpm(row[np.isfinite(row)])} rpm")

    return write_then_print(d, args.json, text, figures=[(plot, (7.5, 5.5), lambda fig: m.plot(fig.subplots()))])


def _common(p, file_help: str, plot_help: str, *, rpm_max: str = "highest speed [rpm] (default: the file's)",
            rpm_min: bool = True) -> None:
    """The arguments every ``coleman shaft`` command takes: the file, the speed range, ``--plot``, ``--json``."""
    from .options import number

    p.add_argument("shaft_file", metavar="SHAFT.toml", help=file_help)
    if rpm_min:
        p.add_argument("--rpm-min", type=number("rpm-min", at_least=0.0),
                       help="lowest speed [rpm] (default: the file's)")
    p.add_argument("--rpm-max", type=number("rpm-max", above=0.0), help=rpm_max)
    p.add_argument("--plot", metavar="FILE", help=f"write {plot_help} (.png/.svg/.pdf)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def add_shaft_parser(sub) -> None:
    """Register ``coleman shaft`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    from .options import integer, number

    sp = sub.add_parser("shaft", help=HELP["shaft"], description=HELP["shaft"] + " (docs/shafts.md).")
    ss = sp.add_subparsers(dest="shaft_command", required=True,
                           metavar="{critical-speeds,campbell,threshold,unbalance,map}")
    cs = ss.add_parser("critical-speeds", help="undamped critical speeds by Prohl's transfer-matrix method",
                       description="Every undamped critical speed (synchronous whirl) of the shaft in the speed "
                                   "range, by Prohl's transfer matrices: roots of the boundary residual, "
                                   "bracketed by the exact count of natural frequencies below a trial speed "
                                   "(Sylvester's inertia of the lumped model) and found by Brent's method. "
                                   "Forward and backward whirl differ by the discs' gyroscopic moments; "
                                   "anisotropic bearings give the x and y planes separately.")
    _common(cs, "shaft file (sections, discs, bearings)", "the mode shapes")
    cs.add_argument("--whirl", choices=("forward", "backward", "both"), default="both",
                    help="synchronous whirl direction (default both)")
    cs.set_defaults(func=_critical_speeds)
    cp = ss.add_parser("campbell", help="damped natural frequencies and log decrements against speed (Lund)",
                       description="Damped natural frequencies and logarithmic decrements at each speed of a grid "
                                   "by Lund's transfer matrices with complex frequency (both planes together: "
                                   "bearing damping and cross-coupled stiffness, the discs' gyroscopic couples), "
                                   "every root with damped frequency up to the top of the speed range and a "
                                   "damping ratio below 0.707 counted by the argument principle; bearing "
                                   "coefficients at each speed. The damped critical speeds (a damped frequency equal "
                                   "to the spin, forward or backward whirl) and the stability threshold speed are "
                                   "found by root-finding on the followed modes, the grid only bracketing them.")
    _common(cp, "shaft file (sections, discs, bearings)", "the Campbell diagram",
            rpm_max="highest speed and frequency [rpm, cpm] (default: the file's)")
    cp.add_argument("--points", type=integer("points", at_least=1), default=9, help="speeds (default 9)")
    cp.add_argument("--no-progress", action="store_true", help="no progress bar")
    cp.set_defaults(func=_campbell)
    th = ss.add_parser("threshold", help="stability threshold speed: onset of self-excited whirl (Lund)",
                       description="The lowest speed at which a damped mode starts to grow (cross-coupled "
                                   "stiffness of an oil film or a seal against the damping), with the whirl "
                                   "frequency and the whirl ratio at onset. Lund's damped modes on a speed grid "
                                   "bracket the onset; the growing mode is followed by continuation and the zero "
                                   "of its growth rate found by Brent's method.")
    _common(th, "shaft file (sections, discs, bearings)", "the Campbell diagram with the threshold")
    th.add_argument("--points", type=integer("points", at_least=2), default=25,
                    help="speeds of the bracketing grid (default 25)")
    th.add_argument("--cpm-max", type=number("cpm-max", above=0.0),
                    help="highest damped frequency searched [cpm] (default: the highest speed)")
    th.add_argument("--no-progress", action="store_true", help="no progress bar")
    th.set_defaults(func=_threshold)
    ub = ss.add_parser("unbalance", help="unbalance response against speed, peaks and amplification factors",
                       description="Amplitude and phase at a station against speed for the file's [[unbalance]] "
                                   "tables, by transfer matrices with the unbalance forces (both planes, bearing "
                                   "damping and cross-coupling, gyroscopic couples); each peak refined by Brent's "
                                   "method, its half-power speeds and API 684 amplification factor, and with "
                                   "--operating the separation margin beside API 684's requirement. --plot draws the "
                                   "Bode plot (amplitude and phase lag against speed) and the polar plot.")
    _common(ub, "shaft file with [[unbalance]] tables", "the Bode and polar plots")
    ub.add_argument("--station", type=integer("station", at_least=0),
                    help="station to report (default: the first unbalance's)")
    ub.add_argument("--points", type=integer("points", at_least=3), default=200, help="speeds (default 200)")
    ub.add_argument("--operating", nargs=2, type=number("operating", above=0.0), metavar=("LO", "HI"),
                    help="operating speed range [rpm] for the separation margins")
    ub.set_defaults(func=_unbalance)
    mp = ss.add_parser("map", help="critical speed map: critical speeds against bearing stiffness",
                       description="The lowest critical speeds (Prohl, forward whirl) with every bearing given the "
                                   "same stiffness, for log-spaced stiffnesses, with the free-free and "
                                   "rigid-bearing asymptotes; --plot draws the log-log map.")
    _common(mp, "shaft file (its bearing stations are used)", "the map", rpm_min=False)
    mp.add_argument("--k-min", type=number("k-min", above=0.0), default=1e6, help="lowest stiffness [N/m] (1e6)")
    mp.add_argument("--k-max", type=number("k-max", above=0.0), default=1e10, help="highest stiffness [N/m] (1e10)")
    mp.add_argument("--points", type=integer("points", at_least=2), default=25, help="stiffnesses (default 25)")
    mp.add_argument("--modes", type=integer("modes", at_least=1), default=4, help="branches (default 4)")
    mp.set_defaults(func=_map, rpm_min=None)
