"""``coleman response``: the imbalance response of a rotor on its pylon (docs/theory.md, "Imbalance response").

A command of its own, not an option of ``stability`` or ``floquet``: it needs a physical rotor (an
imbalance is a mass times a length), it reads the rotor files that ``coleman floquet`` reads
(``[[blade]]`` overrides included: unequal blades make their own imbalance), and its answer is a forced
response (amplitudes, phases, peaks), not eigenvalues.  It reports every shaft-critical speed of
``coleman stability`` (of the file's equal-blade rotor) with the response it brings, every resonance
peak with its amplification factor, and the self-excited ranges, where there is no steady response.
"""

from __future__ import annotations

import math
import re
import sys

from ..errors import ColemanError, ParameterError
from ..io.files import plot_path as _plot_path
from ..rotor.speed import RAD_S_PER_RPM as _RPM
from .commands import HELP
from .options import add_example_option, add_speed_grid_options, resolve_example, write_then_print

__all__ = ["add_response_parser", "parse_blade_mass"]

_BLADE_MASS = re.compile(r"^\s*(\d+)\s*:\s*([^@]+?)\s*(?:@\s*(.+?)\s*)?$")


def parse_blade_mass(text: str, blades: int) -> tuple[int, float, float | None]:
    """``--blade-mass K:MASS[@RADIUS]``: blade index, mass [kg] and radius from the lag hinge [m] (or ``None``).

    Parameters
    ----------
    text : str
        For example ``"0:0.5 kg"`` or ``"2:300 g@4.2 m"``.
    blades : int
        The rotor's number of blades (for the index check).

    Returns
    -------
    (int, float, float or None)
    """
    from ..io.units import parse_quantity

    m = _BLADE_MASS.match(text)
    if m is None:
        raise ParameterError("blade-mass", text, "must be K:MASS or K:MASS@RADIUS, e.g. '0:0.5 kg' or "
                             "'0:0.5 kg@4 m' (blade K, a point mass at RADIUS from its lag hinge)")
    k = int(m.group(1))
    if not 0 <= k < blades:
        raise ParameterError("blade-mass", text, f"names blade {k}; the rotor has blades 0 .. {blades - 1}")
    mass = parse_quantity("blade-mass", m.group(2), "mass", plain_numbers=False)
    if not mass > 0:
        raise ParameterError("blade-mass", text, "the mass must be > 0")
    radius = None
    if m.group(3) is not None:
        radius = parse_quantity("blade-mass radius", m.group(3), "length", plain_numbers=False)
        if not radius > 0:
            raise ParameterError("blade-mass radius", m.group(3), "must be > 0 (outwards from the lag hinge)")
    return k, mass, radius


def _um(value) -> str:
    return "n/a" if value is None else f"{value * 1e3:.4g} mm"


def _response(args) -> int:
    from ..floquet.imbalance import HubImbalance, add_blade_mass, rotor_imbalance
    from ..floquet.response_sweep import imbalance_response
    from ..io.text import range_text, speed_point_text
    from ..io.units import parse_quantity
    from .floquet import _load, _speeds

    plot = None if args.plot is None else _plot_path(args.plot)
    resolve_example(args, required=True)
    from ..io.rotor_file import load_rotor

    if load_rotor(args.rotor_file, per_blade=True, airframe=True).airframe is not None:
        raise ColemanError(f"{args.rotor_file}: [[airframe_mode]] tables: the imbalance response needs a rotor "
                           "on a pylon (x, y at the hub)")
    cfg, rotor = _load(args.rotor_file)
    hub = None
    if args.hub_imbalance is not None:
        U = parse_quantity("hub-imbalance", args.hub_imbalance, "unbalance", plain_numbers=False)
        if U < 0:
            raise ParameterError("hub-imbalance", args.hub_imbalance, "must be >= 0")
        angle = 0.0 if args.hub_angle is None else parse_quantity("hub-angle", args.hub_angle, "angle",
                                                                   plain_numbers=False)
        hub = HubImbalance(U, angle)
    elif args.hub_angle is not None:
        raise ColemanError("--hub-angle needs --hub-imbalance")
    added = []
    for text in args.blade_mass or ():
        k, mass, radius = parse_blade_mass(text, rotor.n)
        rotor = add_blade_mass(rotor, k, mass, radius)
        added.append({"blade": k, "mass": {"value": mass, "unit": "kg"},
                      "radius": None if radius is None else {"value": radius, "unit": "m"},
                      "note": "a point mass on the blade's axis, at its centre of mass unless a radius from the "
                              "lag hinge is given (eq. R5)"})
    if (hub is None or hub.magnitude == 0) and rotor_imbalance(rotor) == 0:
        raise ColemanError("no imbalance: give --hub-imbalance or --blade-mass (equal blades make none)")
    speeds = _speeds(args, cfg, rotor)
    speeds = speeds[speeds > 0]
    if speeds.size < 3:
        raise ColemanError("the speed range needs at least 3 speeds > 0")
    res = imbalance_response(rotor, speeds, hub, nominal=cfg.rotor, method=args.method,
                             progress=not args.no_progress and sys.stderr.isatty())
    d = {"name": cfg.name, "rotor_file": args.rotor_file, "blades": rotor.n,
         "overrides": [dict(o) for o in cfg.blade_overrides], "blade_masses": added, **res.to_dict("m")}

    def draw(fig):
        res.plot(fig.subplots(2, 1, sharex=True), speed_scale=1 / _RPM, amplitude_scale=1e3,
                 speed_label="rotor speed [rpm]", amplitude_label="hub amplitude, 1/rev semi-major axis [mm]")

    def text():
        imb = d["imbalance"]
        parts = []
        if hub is not None:
            parts.append(f"hub {hub.magnitude:.4g} kg*m at {math.degrees(hub.angle):.4g} deg")
        if imb["blades"]["magnitude"]["value"]:
            parts.append(f"blades {imb['blades']['magnitude']['value']:.4g} kg*m at "
                         f"{imb['blades']['angle']['value']:.4g} deg")
        print(f"Imbalance response{' of ' + cfg.name if cfg.name else ''}: {rotor.n} blades, {', '.join(parts)}")
        print(f"  speeds {res.speeds[0] / _RPM:g} .. {res.speeds[-1] / _RPM:g} rpm, {res.speeds.size} points, "
              f"method {res.method}; stability from {res.stability_source}")
        print("Shaft-critical speeds (eq. 39) and their response (hub 1/rev semi-major axis):")
        if not res.critical:
            print("  none in the range"
                  + ("" if cfg.rotor is not None else " (no equal-blade rotor to take them from)"))
        for c, cd in zip(res.critical, d["shaft_critical"]):
            if c.unstable:
                print(f"  {speed_point_text(cd['speed'])}: inside a self-excited range, no steady response")
                continue
            line = (f"  {speed_point_text(cd['speed'])}: {_um(c.amplitude)} ({100 * c.relative:.3g} % of the largest), "
                    f"phase x {c.response.phase('x'):.1f}, y {c.response.phase('y'):.1f} deg")
            if c.peak is None:
                line += ", no peak of its own"
            else:
                af = "n/a" if c.peak.amplification_factor is None else f"{c.peak.amplification_factor:.4g}"
                line += (f"; peak {_um(c.peak.amplitude)} at {c.peak.speed / _RPM:.2f} rpm, "
                         f"amplification factor {af}")
            print(line)
        periodic = [(c.speed, c.response) for c in res.critical if c.response is not None and c.response.order > 2]
        if periodic:
            print("Harmonic content of the hub at the shaft-critical speeds (periodic coefficients):")
            for w, r in periodic:
                h = r.hub_harmonics
                cells = ", ".join(f"{m}/rev {_um(float(v))}" for m, v in enumerate(h) if v > 1e-9 * h.max())
                print(f"  {w / _RPM:.2f} rpm: {cells}")
        paired = {id(c.peak) for c in res.critical if c.peak is not None}
        others = [p for p in res.peaks if id(p) not in paired]
        if others:
            print("Other resonance peaks:")
            for p in others:
                af = "n/a" if p.amplification_factor is None else f"{p.amplification_factor:.4g}"
                print(f"  {_um(p.amplitude)} at {p.speed / _RPM:.2f} rpm, amplification factor {af}")
        print("No steady response (self-excited):")
        if not res.unstable_ranges:
            print("  none: stable over the speed range")
        for r in res.unstable_ranges:
            print("  " + range_text(r))

    return write_then_print(d, args.json, text, figures=[(plot, (8, 6.5), draw)])


def add_response_parser(sub) -> None:
    """Register ``coleman response`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    from ..floquet.response import RESPONSE_METHODS
    from .floquet import DEFAULT_POINTS, DEFAULT_SPEED_MAX, MAX_POINTS

    p = sub.add_parser("response", help=HELP["response"],
                       description="The steady response of the rotor on its pylon to a hub imbalance and to unequal "
                       "or heavier blades (docs/theory.md, 'Imbalance response'): the hub's 1/rev ellipse (amplitude, "
                       "phase), its harmonic content and the cyclic lag, against rotor speed.  Every shaft-critical "
                       "speed of 'coleman stability' comes with its response amplitude and peak (refined by "
                       "root-finding, with its amplification factor); self-excited ranges, where there is no steady "
                       "response, are reported as such.  Speeds from --rpm-min/--rpm-max/--points, else the file's "
                       f"range/points, else 0 .. {DEFAULT_SPEED_MAX:g} w_r with {DEFAULT_POINTS} points.")
    p.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml",
                   help="rotor file (a pylon; [[blade]] overrides allowed)")
    add_example_option(p)
    p.add_argument("--hub-imbalance", dest="hub_imbalance", metavar="U",
                   help="hub imbalance, mass times eccentricity, e.g. '0.2 kg*m', '500 g*mm'")
    p.add_argument("--hub-angle", dest="hub_angle", metavar="ANGLE",
                   help="its azimuth at t = 0 from the x axis (blade 0's), in the sense of rotation, e.g. '30 deg' "
                        "(default 0)")
    p.add_argument("--blade-mass", dest="blade_mass", action="append", metavar="K:MASS[@RADIUS]",
                   help="a point mass on blade K, at its centre of mass or at RADIUS from its lag hinge, e.g. "
                        "'0:0.5 kg' or '0:0.5 kg@4 m' (repeatable)")
    add_speed_grid_options(p, f"speed grid (3 .. {MAX_POINTS}, default {DEFAULT_POINTS})")
    p.add_argument("--method", choices=RESPONSE_METHODS, default="auto",
                   help="steady-response method: auto (rotating frame on an isotropic pylon, multiblade for equal "
                        "blades, else harmonic balance), rotating, multiblade, hill, monodromy (default auto)")
    p.add_argument("--plot", metavar="FILE", help="write the Bode plot (amplitude and phase vs rpm) (.png/.svg/.pdf)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-progress", dest="no_progress", action="store_true",
                   help="no progress bar (none is shown when stderr is not a terminal)")
    p.set_defaults(func=_response)
