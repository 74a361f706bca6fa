"""``coleman limit-cycle``: limit cycles of a rotor with a nonlinear lag damper (docs/limit_cycles.md).

Reads a rotor file with a ``[lag_damper_law]`` table
(:mod:`coleman.io.damper_law_file`), maps the growth rate over rotor speed and
lag amplitude by equivalent linearisation
(:func:`coleman.theory.limit_cycle.limit_cycle_map`), and reports at each
speed the limit cycles (stable or unstable) and the threshold amplitude above
which a disturbance diverges.  Work is bounded: at most :data:`MAX_SPEEDS`
speeds and :data:`MAX_AMPLITUDES` amplitudes.
"""

from __future__ import annotations

import math
import sys

from ..errors import ColemanError
from ..io.files import plot_path as _plot_path
from .commands import HELP
from .options import (add_example_option, add_speed_grid_options, integer, number, resolve_example,
                      speed_grid_options, write_then_print)

__all__ = ["add_limit_cycle_parser", "DEFAULT_SPEEDS", "MAX_SPEEDS", "MAX_AMPLITUDES"]

DEFAULT_SPEEDS = 33
"""Speeds of the map when neither ``--points`` nor the file's ``points`` says."""
MAX_SPEEDS = 400
MAX_AMPLITUDES = 400
_DEFAULT_SPEED_MAX = 3.0  # in w_r, as ``coleman stability``


def _speeds(args, cfg, w_r: float):
    import numpy as np

    lo, hi, points = speed_grid_options(args, cfg, _DEFAULT_SPEED_MAX * w_r, DEFAULT_SPEEDS, (1, MAX_SPEEDS),
                                        " (speeds of the map)")
    if points == 1:
        return np.array([hi])
    if lo == 0.0:  # the map starts one step above rest (no lag motion at zero speed without a lag spring)
        return np.linspace(hi / points, hi, points)
    return np.linspace(lo, hi, points)


def _text(cfg, d: dict) -> str:
    from ..io.text import columns, sig

    law = d["law"]
    params = ", ".join(f"{k} = {sig(v['value'])} {v['unit']}" for k, v in law.items()
                       if isinstance(v, dict) and "unit" in v and not isinstance(v["value"], list))
    lines = [f"Limit cycles{' of ' + cfg.name if cfg.name else ''}: {law['kind']} lag damper"
             + (f" ({params})" if params else "")
             + (f", in parallel with lag_damper = {sig(cfg.rotor.lag_damper)} N*m*s/rad"
                if cfg.rotor.lag_damper else ""),
             f"  {len(d['speeds'])} speeds {sig(d['speeds'][0]['rpm'])} .. {sig(d['speeds'][-1]['rpm'])} rpm, "
             f"{len(d['amplitudes']['deg'])} amplitudes {sig(d['amplitudes']['deg'][0], 3)} .. "
             f"{sig(d['amplitudes']['deg'][-1], 3)} deg (log-spaced); cycles by root-finding"]
    rows = [["rpm", "status", "threshold [deg]", "limit cycles [deg] (s: stable, u: unstable)"]]
    by_speed: dict[float, list] = {}
    for c in d["limit_cycles"]:
        by_speed.setdefault(c["speed"]["rad_s"], []).append(c)
    for t in d["thresholds"]:
        cyc = by_speed.get(t["speed"]["rad_s"], [])
        rows.append([sig(t["speed"]["rpm"]), t["status"],
                     "-" if t["amplitude"] is None else sig(t["amplitude"]["deg"], 4),
                     " ".join(f"{sig(c['amplitude']['deg'], 4)}{c['stability'][0]}" for c in cyc) or "-"])
    lines += columns(rows)
    thr = [t for t in d["thresholds"] if t["amplitude"] is not None]
    if thr:
        low = min(thr, key=lambda t: t["amplitude"]["rad"])
        lines.append(f"Smallest threshold: {sig(low['amplitude']['deg'], 4)} deg at {sig(low['speed']['rpm'])} rpm "
                     "(disturbances above it diverge)")
    else:
        lines.append("No unstable limit cycle in the range: no threshold amplitude")
    for status in sorted({t["status"] for t in d["thresholds"]}):
        lines.append(f"  {status}: {d['status_meaning'][status]}")
    return "\n".join(lines)


def _limit_cycle(args) -> int:
    from ..io.rotor_file import load_rotor
    from ..theory.limit_cycle import limit_cycle_map

    plot_path = None if args.plot is None else _plot_path(args.plot)
    resolve_example(args, required=True)
    cfg = load_rotor(args.rotor_file)
    if cfg.lag_damper_law is None:
        raise ColemanError(f"{args.rotor_file}: no [lag_damper_law] table (a nonlinear lag damper to analyse); "
                           "see docs/file_formats.md")
    w_r = cfg.rotor.reference_frequency
    speeds = _speeds(args, cfg, w_r)
    amp_range = None
    if args.amplitude_min is not None or args.amplitude_max is not None:
        from ..theory.limit_cycle import DEFAULT_AMPLITUDE_RANGE

        law_amp = getattr(cfg.lag_damper_law, "amplitude", None)
        lo, hi = (law_amp[0], law_amp[-1]) if cfg.lag_damper_law.kind == "elastomeric" else DEFAULT_AMPLITUDE_RANGE
        lo = lo if args.amplitude_min is None else math.radians(args.amplitude_min)
        hi = hi if args.amplitude_max is None else math.radians(args.amplitude_max)
        if not lo < hi:
            raise ColemanError(f"amplitude range {math.degrees(lo):g} .. {math.degrees(hi):g} deg: the smallest "
                               "amplitude must be below the largest")
        amp_range = (lo, hi)
    if not 2 <= args.amplitudes <= MAX_AMPLITUDES:
        raise ColemanError(f"amplitudes = {args.amplitudes}: must be between 2 and {MAX_AMPLITUDES}")
    result = limit_cycle_map(cfg.rotor, cfg.lag_damper_law, speeds, amplitude_range=amp_range,
                             amplitude_points=args.amplitudes,
                             progress=not args.no_progress and sys.stderr.isatty())
    d = {"name": cfg.name, "rotor_file": args.rotor_file, "blades": cfg.rotor.blades,
         "linear_lag_damper": {"value": cfg.rotor.lag_damper, "unit": "N*m*s/rad"}}
    d.update(result.to_dict())

    def draw(fig):
        result.plot(fig.subplots(), title=f"limit cycles{': ' + cfg.name if cfg.name else ''} "
                    f"({cfg.lag_damper_law.kind} lag damper)")

    return write_then_print(d, args.json, lambda: print(_text(cfg, d)), figures=[(plot_path, (8, 5.5), draw)])


def add_limit_cycle_parser(sub) -> None:
    """Register ``coleman limit-cycle`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    from ..theory.limit_cycle import DEFAULT_AMPLITUDE_POINTS

    lc = sub.add_parser("limit-cycle", help=HELP["limit-cycle"],
                        description="Limit cycles of a rotor with a nonlinear lag damper ([lag_damper_law] table: "
                        "linear, friction, relief-valve or elastomeric) by equivalent linearisation (describing "
                        "functions): the growth rate over rotor speed and lag amplitude, the lag amplitudes at which "
                        "it is zero (by root-finding; stable or unstable limit cycles) and, at each speed, the "
                        "threshold amplitude above which a disturbance diverges.  Speeds from "
                        "--rpm-min/--rpm-max/--points (each overrides the file), else the file's range/points, else "
                        f"0 .. {_DEFAULT_SPEED_MAX:g} w_r with {DEFAULT_SPEEDS} speeds; amplitudes 0.01 .. 20 deg "
                        "(an elastomeric law: its table's range), log-spaced.")
    lc.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml", help="rotor file with a [lag_damper_law] table")
    add_example_option(lc)
    add_speed_grid_options(lc, f"number of speeds (1 .. {MAX_SPEEDS})")
    lc.add_argument("--amplitude-min", dest="amplitude_min", type=number("amplitude-min", above=0),
                    help="smallest lag amplitude [deg]")
    lc.add_argument("--amplitude-max", dest="amplitude_max", type=number("amplitude-max", above=0),
                    help="largest lag amplitude [deg]")
    lc.add_argument("--amplitudes", type=integer("amplitudes"), default=DEFAULT_AMPLITUDE_POINTS,
                    help=f"log-spaced amplitudes bracketing the limit cycles (2 .. {MAX_AMPLITUDES}, "
                    f"default {DEFAULT_AMPLITUDE_POINTS})")
    lc.add_argument("--plot", metavar="FILE", help="write the growth-rate map and the limit-cycle branches "
                    "(.png/.svg/.pdf)")
    lc.add_argument("--json", action="store_true", help="print one JSON object")
    lc.add_argument("--no-progress", dest="no_progress", action="store_true",
                    help="no progress bar (none is shown when stderr is not a terminal)")
    lc.set_defaults(func=_limit_cycle)
