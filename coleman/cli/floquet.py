"""``coleman floquet`` and ``coleman simulate``: rotors without polar symmetry on the command line.

Both read a rotor file that may carry ``[[blade]]`` overrides
(:mod:`coleman.io.rotor_file`); ``floquet`` also reads one whose airframe is
given by ``[[airframe_mode]]`` tables (:mod:`coleman.io.airframe_file`, the
individual blades on the modes: :class:`~coleman.floquet.airframe_model.ModalBladedRotor`).
Work is bounded: at most :data:`MAX_POINTS` speeds for ``floquet``; for
``simulate`` at most
:data:`coleman.floquet.simulate.MAX_REVOLUTIONS` revolutions and
:data:`coleman.plotting.simulation.MAX_FRAMES` frames.
"""

from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path

from ..errors import ColemanError
from ..io.files import plot_path as _plot_path
from ..io.files import write_figure as _write_figure
from ..rotor.speed import RAD_S_PER_RPM as _RPM
from .commands import HELP
from .options import (add_example_option, add_speed_grid_options, integer, number, resolve_example,
                      speed_grid_options, write_then_print)

__all__ = ["add_floquet_parsers", "MAX_POINTS", "DEFAULT_POINTS"]

MAX_POINTS = 2000
DEFAULT_POINTS = 201
DEFAULT_SPEED_MAX = 3.0          # in units of w_r, as ``coleman stability``


def _load(path: str, airframe: bool = False):
    from ..io.rotor_file import load_rotor

    cfg = load_rotor(path, per_blade=True, airframe=airframe)
    from ..io.damper_law_file import warn_law_unused

    warn_law_unused(cfg, path)
    return cfg, cfg.bladed_rotor()


# ----------------------------------------------------------------- floquet
def _speeds(args, cfg, rotor):
    import numpy as np

    lo, hi, points = speed_grid_options(args, cfg, DEFAULT_SPEED_MAX * rotor.reference_frequency, DEFAULT_POINTS,
                                        (3, MAX_POINTS))
    return np.linspace(lo, hi, points)


def _point(w: float, w_r: float) -> dict:
    """The speed point of ``w`` rad/s."""
    from ..core.results import speed_record

    return speed_record(w / w_r, w_r)


def _mean_damper_estimate(cfg, speeds):
    """Coleman's constant-coefficient analysis of the rotor with each blade's damper and spring averaged."""
    from dataclasses import replace

    import numpy as np

    from ..core.analysis import stability
    from ..errors import FloquetRequired, ParameterError

    others = {k for o in cfg.blade_overrides for k in o} - {"index", "lag_damper", "lag_spring"}
    if not cfg.blade_overrides:
        return None, "equal blades: the Floquet result is the constant-coefficient one"
    if others:
        return None, f"not shown: the blades differ in {', '.join(sorted(others))}, not only in lag damper/spring"
    bl = cfg.bladed_rotor().blades
    base = cfg.rotor if cfg.airframe is None else cfg.airframe   # a pylon, or airframe modes (ModalRotor)
    mean = replace(base, lag_damper=float(np.mean([b.lag_damper for b in bl])),
                   lag_spring=float(np.mean([b.lag_spring for b in bl])))
    try:
        nd = mean.to_rotor()
        w_r = nd.w_r
        res = stability(nd, speeds[-1] / w_r, omega_min=speeds[0] / w_r, points=min(len(speeds) * 2, 4001))
    except (FloquetRequired, ParameterError) as e:
        return None, f"not available: {e}"
    from ..io.text import quantity

    return {"lag_damper": quantity(mean.lag_damper, "N*m*s/rad"), "lag_spring": quantity(mean.lag_spring, "N*m/rad"),
            "unstable_ranges": res.to_dict()["unstable_ranges"],
            "note": "constant-coefficient determinant ("
                    + ("eq. 31" if cfg.airframe is None else "the airframe-mode determinant, docs/airframe_modes.md")
                    + ") of equal blades with the mean lag damper and "
                    "spring; the decoupled collective/differential lag modes are not in it"}, None


def _floquet(args) -> int:
    import numpy as np

    from ..floquet import floquet_sweep
    from ..io.text import range_text, speed_point_text, with_unit

    plot_path = None if args.plot is None else _plot_path(args.plot)
    resolve_example(args, required=True)
    cfg, rotor = _load(args.rotor_file, airframe=True)
    speeds = _speeds(args, cfg, rotor)
    sweep = floquet_sweep(rotor, speeds, method=args.method, progress=not args.no_progress and sys.stderr.isatty())
    g = sweep.max_growth
    k = int(np.argmax(g))
    est, note = _mean_damper_estimate(cfg, speeds)
    w_r = rotor.reference_frequency
    flo = sweep.to_dict()
    d = {
        "name": cfg.name,
        "blades": rotor.n,
        "airframe_modes": None if cfg.airframe is None else len(cfg.airframe.modes),
        "overrides": [dict(o) for o in cfg.blade_overrides],
        "speed_range": [_point(speeds[0], w_r), _point(speeds[-1], w_r)],
        "points": int(len(speeds)),
        "stable": sweep.stable,
        "unstable_ranges": flo["unstable_ranges"],
        "least_stable": {"speed": _point(speeds[k], w_r), "max_growth_per_s": float(g[k]),
                         "note": "largest growth rate Re(lambda) on the speed grid"},
        "mean_damper_estimate": est,
        "mean_damper_note": note,
        "floquet": flo,
    }
    d["floquet"]["speeds_rpm"] = (speeds / _RPM).tolist()

    def draw(fig):
        sweep.plot(fig.subplots(2, 1, sharex=True), speed_scale=1 / _RPM, speed_label="rotor speed [rpm]",
                   frequency_label=r"frequency Im $\lambda / 2\pi$ [cycles/min]",
                   growth_label=r"growth rate Re $\lambda$ [1/s]")

    def text():
        print(f"Floquet analysis{' of ' + cfg.name if cfg.name else ''}: {rotor.n} blades"
              + ("" if cfg.airframe is None else f" on {len(cfg.airframe.modes)} airframe modes")
              + (f", overrides on blade {', '.join(str(o['index']) for o in cfg.blade_overrides)}"
                 if cfg.blade_overrides else ", equal blades"))
        print(f"  speeds {speeds[0] / _RPM:g} .. {speeds[-1] / _RPM:g} rpm, {len(speeds)} points, method "
              f"{', '.join(d['floquet']['method'])}")
        print("Unstable ranges (ends by root-finding):")
        if not sweep.unstable_ranges:
            print("  none: stable over the speed range")
        for r in d["unstable_ranges"]:
            print("  " + range_text(r))
        ls = d["least_stable"]
        print(f"Least stable speed on the grid: {speed_point_text(ls['speed'])}, "
              f"growth {ls['max_growth_per_s']:.4g} 1/s")
        if est is not None:
            print(f"Constant-coefficient estimate, lag damper spread over all blades "
                  f"(mean {with_unit(est['lag_damper'])}):")
            if not est["unstable_ranges"]:
                print("  stable over the speed range")
            for r in est["unstable_ranges"]:
                print("  " + range_text(r))
        elif note and cfg.blade_overrides:
            print(f"Mean-damper estimate {note}")

    return write_then_print(d, args.json, text, figures=[(plot_path, (8, 6.5), draw)])


# ---------------------------------------------------------------- simulate
_DURATION = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(s|ms|min|rev|revs|revolutions)?\s*$")


def _duration(text: str, omega: float) -> float:
    m = _DURATION.match(text)
    if not m:
        raise ColemanError(f"duration = {text!r}: give a number of seconds, or e.g. '30 s', '50 rev'")
    v = float(m.group(1))
    unit = m.group(2) or "s"
    if not math.isfinite(v) or v <= 0:
        raise ColemanError(f"duration = {text!r}: must be > 0")
    if unit.startswith("rev"):
        return v * 2 * math.pi / omega
    return v * {"s": 1.0, "ms": 1e-3, "min": 60.0}[unit]


def _simulate(args) -> int:
    from ..io.files import atomic_write, ensure_dir
    from ..floquet import floquet_exponents
    from ..floquet.simulate import simulate

    resolve_example(args, required=True)
    cfg, rotor = _load(args.rotor_file)
    omega = args.rpm * _RPM
    duration = _duration(args.duration, omega)
    if not 0 <= args.blade < rotor.n:
        raise ColemanError(f"blade = {args.blade}: must be 0 .. {rotor.n - 1}")
    from ..plotting.simulation import MAX_FRAMES

    if not 0 <= args.frames <= MAX_FRAMES:
        raise ColemanError(f"frames = {args.frames}: must be 0 .. {MAX_FRAMES}")
    beta = [0.0] * rotor.n
    beta[args.blade] = math.radians(args.lag)
    initial = {"beta": beta, "x": args.hub_x}
    out = ensure_dir(Path(args.out))
    sim = simulate(rotor, omega, duration, initial=initial, linear=not args.nonlinear,
                   samples_per_rev=args.samples_per_rev)
    written = []

    def write(name: str, data) -> None:
        atomic_write(out / name, data)
        written.append(str(out / name))

    write("simulation.csv", sim.to_csv())
    write("simulation.npz", sim.to_npz())
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 4.5), layout="constrained")
    sim.plot(axes=fig.subplots(1, 2, width_ratios=[1, 1.6]), length_unit="m")
    _write_figure(fig, out / "simulation.png")
    written.append(str(out / "simulation.png"))
    if args.frames:
        for i, png in enumerate(sim.frames(args.frames)):
            write(f"frame_{i:03d}.png", png)
        write("rotor.gif", sim.animate(args.frames))
    from ..errors import ParameterError

    try:
        est = sim.growth_estimate(skip_revolutions=args.skip).to_dict()
        est_note = None
    except ParameterError as e:
        est, est_note = None, f"no estimate: {e}"
    flo = floquet_exponents(rotor, omega).max_growth
    from ..io.text import quantity

    summary = {"rotor_file": args.rotor_file, "speed": _point(omega, rotor.reference_frequency),
               "duration": quantity(duration, "s"),
               "revolutions": float(sim.revolutions[-1]), "linear": sim.linear, "initial": initial,
               "samples": int(len(sim.t)), "evaluations": sim.evaluations,
               "imbalance": quantity(sim.imbalance, "kg*m"),
               "growth_estimate": est, "growth_estimate_note": est_note, "floquet_max_growth_per_s": flo,
               "files": written + [str(out / "summary.json")]}
    write("summary.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
        return 0
    kind = "linear" if sim.linear else "finite lag angles"
    print(f"Simulated {summary['revolutions']:.4g} revolutions at {args.rpm:g} rpm ({kind}), "
          f"{summary['samples']} samples, {sim.evaluations} evaluations")
    if est is not None:
        print(f"  growth rate from the signals: {est['max_growth']:.6g} 1/s "
              f"(log decrement {est['log_decrement_per_rev']:.4g} per revolution)")
    else:
        print(f"  {est_note}")
    print(f"  Floquet exponent (linear): {flo:.6g} 1/s")
    print(f"  wrote {len(summary['files'])} files to {out}")
    return 0


def add_floquet_parsers(sub) -> None:
    """Register ``floquet`` and ``simulate`` on the ``coleman`` subcommand parser ``sub``."""
    from ..plotting.simulation import MAX_FRAMES
    from ..floquet.simulate import MAX_REVOLUTIONS

    fl = sub.add_parser("floquet", help=HELP["floquet"],
                        description="Floquet exponents of the individual-blade equations against rotor speed, the "
                        "unstable ranges (ends by root-finding, in rpm) and, for [[blade]] overrides of the lag "
                        "damper/spring, Coleman's constant-coefficient estimate with the damper spread over all "
                        "blades.  Speeds from --rpm-min/--rpm-max/--points (each overrides the file), else the file's "
                        "range/points, else "
                        f"0 .. {DEFAULT_SPEED_MAX:g} w_r with {DEFAULT_POINTS} points.")
    fl.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml",
                    help="rotor file, may have [[blade]] and [[airframe_mode]] tables")
    add_example_option(fl)
    add_speed_grid_options(fl, f"speed grid (3 .. {MAX_POINTS}, default {DEFAULT_POINTS})")
    fl.add_argument("--method", choices=("auto", "rotating", "monodromy", "hill"), default="auto",
                    help="auto: rotating-frame eigenproblem on an isotropic pylon, else monodromy (default auto)")
    fl.add_argument("--plot", metavar="FILE", help="write growth rates and frequencies vs rpm (.png/.svg/.pdf)")
    fl.add_argument("--json", action="store_true", help="print one JSON object")
    fl.add_argument("--no-progress", dest="no_progress", action="store_true",
                    help="no progress bar (none is shown when stderr is not a terminal)")
    fl.set_defaults(func=_floquet)

    si = sub.add_parser("simulate", help=HELP["simulate"],
                        description="Integrate the individual-blade equations (DOP853) from a disturbance "
                        "(blade lag angle, hub displacement) and write the time history (simulation.csv, "
                        "simulation.npz), its plot (simulation.png), optional rotor frames (frame_NNN.png, "
                        "rotor.gif) and summary.json, each atomically.  Also prints the growth rate fitted to "
                        "the signals beside the Floquet exponent.  At most "
                        f"{MAX_REVOLUTIONS} revolutions and {MAX_FRAMES} frames.")
    si.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml", help="rotor file, may have [[blade]] tables")
    add_example_option(si)
    si.add_argument("--rpm", type=number("rpm", above=0), required=True, help="rotor speed [rpm]")
    si.add_argument("--duration", required=True,
                    help=f"seconds, or with a unit: '30 s', '2 min', '50 rev' (at most {MAX_REVOLUTIONS} rev)")
    si.add_argument("--out", required=True, help="output folder (created; files in it are overwritten)")
    si.add_argument("--nonlinear", action="store_true", help="finite lag angles (default: linearised equations)")
    si.add_argument("--frames", type=integer("frames"), default=0, metavar="K",
                    help=f"also write K frames of the whirling rotor and a GIF (0 .. {MAX_FRAMES}, default 0)")
    si.add_argument("--lag", type=number("lag angle beta"), default=1.0,
                    help="initial lag angle of the disturbed blade [deg] (default 1)")
    si.add_argument("--blade", type=integer("blade"), default=0, help="index of the disturbed blade (default 0)")
    si.add_argument("--hub-x", dest="hub_x", type=number("hub-x"), default=0.0, help="initial hub displacement x [m]")
    si.add_argument("--samples-per-rev", dest="samples_per_rev", type=integer("samples-per-rev"), default=64,
                    help="output samples per revolution (4 .. 1024, default 64)")
    si.add_argument("--skip", type=number("skip", at_least=0), default=0.0,
                    help="revolutions left out of the growth-rate fit (default 0)")
    si.add_argument("--json", action="store_true", help="print the summary as JSON")
    si.set_defaults(func=_simulate)
