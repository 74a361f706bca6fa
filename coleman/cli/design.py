"""``coleman design``: keep-out and minimum-damping queries on the command line (report p. 29)."""

from __future__ import annotations

from ..errors import ColemanError
from .commands import HELP
from .options import add_rotor_options, integer, number, rotor_from_options, write_then_print

__all__ = ["add_design_parser"]


def _rotor_from(args):
    """The rotor to query (physical when a file is given) and its file, or ``None``."""
    rotor, cfg = rotor_from_options(args)
    return (rotor, None) if cfg is None else (cfg.rotor, cfg)


def _range(args, physical: bool) -> tuple[float, float]:
    if physical:
        from ..io.units import parse_quantity

        return tuple(parse_quantity("range", v, "angular_speed", plain_numbers=False) for v in args.range)
    try:
        return tuple(float(v) for v in args.range)
    except ValueError:
        raise ColemanError(f"range = {args.range!r}: give two numbers (units of w_r) for a nondimensional "
                           "rotor") from None


def _keep_out(args) -> int:
    from ..design.queries import keep_out

    rotor, cfg = _rotor_from(args)
    res = keep_out(rotor, args.parameter, args.bounds, _range(args, cfg is not None), samples=args.samples,
                   shaft_critical=not args.ignore_shaft_critical)
    d = res.to_dict()

    def text():
        from ..io.text import speed_point_text, with_unit

        num = lambda v: with_unit(v, digits=10) if isinstance(v, dict) else f"{v:.10g}"  # noqa: E731
        lo, hi = d["operating_range"]
        print(f"Keep-out query: {d['parameter']} in [{num(d['bounds'][0])}, {num(d['bounds'][1])}], operating range "
              f"{speed_point_text(lo)} .. {speed_point_text(hi)}"
              + ("" if d["shaft_critical_counted"] else " (shaft-critical speeds not counted)"))
        if not d["feasible"]:
            print("  no feasible value in the bounds")
        for i in d["feasible"]:
            a = num(i["lo"]) + ("" if i["lo_is_edge"] else " (bound)")
            b = num(i["hi"]) + ("" if i["hi_is_edge"] else " (bound)")
            m = with_unit(i["margin"], digits=4) if isinstance(i["margin"], dict) else f"{i['margin']:.4g} (per w_r)"
            print(f"  feasible {a} .. {b}; largest margin {m} at {num(i['best'])}")

    return write_then_print(d, args.json, text)


def _file_unit(path: str, key: str) -> str | None:
    """The unit ``key`` is written in in the rotor file ``path`` (``None`` for a plain number or no key)."""
    import re
    import tomllib

    try:
        with open(path, "rb") as f:
            raw = tomllib.load(f).get(key)
    except (OSError, tomllib.TOMLDecodeError):
        return None
    m = re.fullmatch(r"\s*[-+.\deE]+\s*(.+?)\s*", raw) if isinstance(raw, str) else None
    return m.group(1) if m else None


def _min_damping_text(d: dict, args, cfg) -> str:
    from ..io.text import columns, sig, speed_point_text, with_unit
    from ..io.rotor_file import KEY_DIMENSIONS
    from ..io.units import parse_quantity

    sym = "lambda_beta" if args.free == "lag" else "lambda_x (lambda_y/lambda_x kept)"
    lo, hi = d["operating_range"]
    lines = [f"Least {args.free} damping for stability from {speed_point_text(lo)} to {speed_point_text(hi)}:"]
    rows = [["", sym, "note"],
            ["exact (root-finding)", sig(d["value"]), "" if d["value"] is not None else "none found below --limit"],
            ["report's criterion (Fig. 10)", sig(d["report_criterion"]), ""],
            ["Deutsch's product criterion", sig(d["deutsch_criterion"]), d["deutsch_note"] or ""]]
    lines += columns(rows)
    if d["physical"]:
        lines.append("Physical value (exact):")
        rows = []
        for k, q in d["physical"].items():
            unit = _file_unit(args.rotor_file, k)
            in_file = ""
            if unit is not None and unit != q["unit"]:
                per = parse_quantity(k, f"1 {unit}", KEY_DIMENSIONS[k])
                in_file = f"{with_unit(q['value'] / per, unit)} (file's unit)"
            rows.append([k, with_unit(q), in_file])
        lines += columns(rows, align="lrl")
    return "\n".join(lines)


def _min_damping(args) -> int:
    from ..design.queries import min_damping

    rotor, cfg = _rotor_from(args)
    d = min_damping(rotor, args.free, _range(args, cfg is not None), limit=args.limit).to_dict()
    return write_then_print(d, args.json, lambda: print(_min_damping_text(d, args, cfg)))


def _common(p) -> None:
    add_rotor_options(p)
    p.add_argument("--range", nargs=2, required=True, metavar=("LO", "HI"),
                   help="operating range: units of w_r, or speeds with units ('0 rpm' '400 rpm') for ROTOR.toml")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def add_design_parser(sub) -> None:
    """Add ``coleman design keep-out`` and ``coleman design min-damping`` to the subparsers ``sub``."""
    de = sub.add_parser("design", help=HELP["design"],
                        description="Design queries (report p. 29): which parameter values keep the instabilities "
                        "out of an operating range; least damping for stability.")
    dsub = de.add_subparsers(dest="design_command", required=True, parser_class=type(de))
    ko = dsub.add_parser("keep-out", help="feasible values of one free parameter",
                         description="Intervals of one free parameter for which no shaft-critical speed and no "
                         "self-excited range lies in the operating range; edges found by root-finding.")
    _common(ko)
    ko.add_argument("--parameter", required=True,
                    help="A2, A1, s, ... (nondimensional) or a ROTOR.toml field: lag_spring, hinge_offset, "
                    "stiffness_x, stiffness_y, ...")
    ko.add_argument("--bounds", nargs=2, type=number("bounds"), required=True, metavar=("LO", "HI"),
                    help="search interval of the parameter (SI for ROTOR.toml fields)")
    ko.add_argument("--samples", type=integer("samples"), default=61, help="bracketing scan (default 61)")
    ko.add_argument("--ignore-shaft-critical", action="store_true",
                    help="keep only self-excited ranges out (spin-up passes the shaft-critical resonance)")
    ko.set_defaults(func=_keep_out)
    md = dsub.add_parser("min-damping", help="least lag or pylon damping for stability over the range",
                         description="Least damping of one damper (the other as given) for stability at every "
                         "speed in the range, with the report's approximate criterion and Deutsch's criterion.")
    _common(md)
    md.add_argument("--free", choices=("lag", "pylon"), default="lag", help="damper to size (default lag)")
    md.add_argument("--limit", type=number("limit"), default=5.0, help="largest damping ratio searched (default 5)")
    md.set_defaults(func=_min_damping)
