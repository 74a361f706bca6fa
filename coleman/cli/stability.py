"""``coleman stability``: critical speeds and unstable ranges of one rotor (docs/theory.md, eqs. 31-39)."""

from __future__ import annotations

from ..errors import ColemanError
from ..io.files import plot_path as _plot_path
from .commands import HELP
from .options import add_rotor_options, integer, number, rotor_from_options, write_then_print

__all__ = ["add_stability_parser", "DEFAULT_OMEGA_MAX", "DEFAULT_POINTS"]

DEFAULT_OMEGA_MAX = 3.0
DEFAULT_POINTS = 401


def _stability(args) -> int:
    from ..core.analysis import stability
    from ..io.text import stability_text

    plot_path = None if args.plot is None else _plot_path(args.plot)
    rotor, cfg = rotor_from_options(args, airframe=True)
    omega_min = 0.0
    omega_max = DEFAULT_OMEGA_MAX if args.omega_max is None else args.omega_max
    points = DEFAULT_POINTS if args.points is None else args.points
    if cfg is not None:
        if cfg.speed_range is not None:
            if args.omega_max is not None:
                raise ColemanError(f"--omega-max conflicts with range in {args.rotor_file}")
            omega_min, omega_max = (w / rotor.w_r for w in cfg.speed_range)
        if cfg.points is not None and args.points is not None:
            raise ColemanError(f"--points conflicts with points in {args.rotor_file}")
        points = next((p for p in (cfg.points, args.points) if p is not None), DEFAULT_POINTS)
    res = stability(rotor, omega_max, omega_min=omega_min, points=points)
    d = res.to_dict()
    if cfg is not None and cfg.rotor is not None and (cfg.rotor.interblade_damper or cfg.rotor.interblade2_damper):
        from ..io.text import quantity

        p = cfg.rotor
        d["lag_dampers"] = {**{k: quantity(getattr(p, k), "N*m*s/rad") for k in
                               ("lag_damper", "interblade_damper", "interblade2_damper", "equivalent_lag_damper")},
                            "note": "lambda_beta = equivalent_lag_damper / (I w_r): the hub damper that acts on the "
                                    "whirling lag modes as all the lag dampers do (docs/theory.md, eq. D2)"}
    return write_then_print(d, args.json, lambda: print(stability_text(d)),
                            figures=[(plot_path, (7.5, 5.5), lambda fig: res.plot(ax=fig.subplots()))])


def add_stability_parser(sub) -> None:
    """Register ``coleman stability`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``)."""
    st = sub.add_parser("stability", help=HELP["stability"],
                        description="Shaft-critical speeds, point E and unstable (ground-resonance) ranges. "
                        "Give either ROTOR.toml (physical units; a pylon or [[airframe_mode]] tables) or the "
                        "nondimensional parameters.")
    add_rotor_options(st)
    st.add_argument("--omega-max", dest="omega_max", type=number("omega-max"),
                    help="largest speed omega/w_r (default 3)")
    st.add_argument("--points", type=integer("points"), help="initial speed grid (default 401, max 100000)")
    st.add_argument("--json", action="store_true", help="print one JSON object")
    st.add_argument("--plot", metavar="FILE", help="write the whirl-speed diagram (Fig. 2; every branch, every "
                    "airframe mode) to FILE (.png/.svg/.pdf)")
    st.set_defaults(func=_stability)
