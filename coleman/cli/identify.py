"""Command line: ``coleman identify added-mass``, ``decay`` (report p. 9) and ``modal`` (issue 14).

``add_identify_parser(subparsers)`` adds the ``identify`` command to the
``coleman`` parser.  Input files are CSV with a header row (``#`` comment
lines and blank lines are skipped):

* ``added-mass FILE.csv``: columns ``added_mass`` [kg] and ``frequency``
  (unit from ``--unit``, default rad/s);
* ``decay FILE.csv``: columns ``time`` [s] and ``displacement`` (any unit);
* ``modal FRF.csv``: columns ``frequency`` (unit from ``--unit``), ``magnitude``
  (SI: m/N for a receptance) and ``phase`` [deg] of the hub's frequency
  response; ``--toml`` prints the modes as a rotor file's ``[[airframe_mode]]`` tables.

Output is a readable table or, with ``--json``, one JSON object;
``--plot OUT.png`` (or ``.svg``, ``.pdf``) also writes the figure, atomically.
Bad input raises :class:`~coleman.errors.ColemanError`, which ``coleman``'s
``main`` prints as one line on stderr with exit status 2.
"""

from __future__ import annotations

import argparse
import math

from ..errors import ColemanError, ConfigError
from ..io.files import plot_path
from .commands import HELP
from .options import integer, number, write_then_print

__all__ = ["add_identify_parser", "format_added_mass", "format_decay", "format_modal"]

ADDED_MASS_COLUMNS = ("added_mass", "frequency")
DECAY_COLUMNS = ("time", "displacement")
MODAL_COLUMNS = ("frequency", "magnitude", "phase")
_UNITS = ("rad/s", "Hz", "rpm", "cpm")


def _unit(text: str) -> str:
    for u in _UNITS:
        if text.strip().lower() == u.lower():
            return u
    raise argparse.ArgumentTypeError(f"unit = {text!r}: choose one of {', '.join(_UNITS)}")


def _fmt(v, spec: str = ".6g") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a" if v is None or math.isnan(v) else ("inf" if v > 0 else "-inf")
    return format(v, spec)


def _percent(confidence: float) -> str:
    return f"{100.0 * confidence:.10g}%"


def _interval(ci) -> str:
    return f"{_fmt(ci[0])} .. {_fmt(ci[1])}"


def _pylon_mass(fit, blade_mass: float | None, blades: int | None) -> dict | None:
    """``pylon_mass_x = M_x - n m_b`` (what a rotor file wants) with its interval, or ``None``."""
    if blade_mass is None:
        return None
    n = 4 if blades is None else blades
    blade_total = n * blade_mass
    return {"value": fit.mass - blade_total, "unit": "kg", "blades": n, "blade_mass": blade_mass,
            "interval": [fit.mass_ci[0] - blade_total, fit.mass_ci[1] - blade_total]}


def format_added_mass(fit, pylon: dict | None = None) -> str:
    """Readable text form of an :class:`~coleman.identify.AddedMassFit` (``pylon``: from :func:`_pylon_mass`)."""
    lines = [
        "Added-mass test (Coleman, NACA ARR 3G29, p. 9): 1/w^2 = (M_x + dM)/K_x",
        f"  points: {fit.n_points}, weighting: {fit.weighting}, frequencies read in {fit.frequency_unit}",
        f"  stiffness K_x = {_fmt(fit.stiffness)} N/m   std. error {_fmt(fit.stiffness_stderr, '.3g')}   "
        f"{_percent(fit.confidence)} interval {_interval(fit.stiffness_ci)}",
        f"  mass      M_x = {_fmt(fit.mass)} kg    std. error {_fmt(fit.mass_stderr, '.3g')}   "
        f"{_percent(fit.confidence)} interval {_interval(fit.mass_ci)}",
        f"  line: 1/w^2 = {_fmt(fit.intercept)} + {_fmt(fit.slope)} dM  [s^2/rad^2]",
        f"  rms residual of 1/w^2: {_fmt(fit.rms_residual, '.3g')} s^2/rad^2",
    ]
    if pylon is None:
        lines.append("  M_x includes the blades; a rotor file's pylon_mass_x excludes them: give --blade-mass "
                     "(and --blades) for pylon_mass_x = M_x - n m_b")
    else:
        lines.append(f"  pylon_mass_x = M_x - {pylon['blades']} x {_fmt(pylon['blade_mass'])} kg = "
                     f"{_fmt(pylon['value'])} kg (blades excluded, as in a rotor file)   "
                     f"{_percent(fit.confidence)} interval {_interval(pylon['interval'])}")
    if fit.dof == 0:
        lines.append("  (two points: the line fits exactly, no error estimate)")
    lines.append("      dM [kg]   w [rad/s]   1/w^2 [s^2/rad^2]     residual")
    for (dm, y), w, r in zip(fit.points, fit.frequency, fit.residuals):
        lines.append(f"  {dm:11.6g} {w:11.6g} {y:19.6g} {r:12.3g}")
    return "\n".join(lines)


def format_decay(fit) -> str:
    """Readable text form of a :class:`~coleman.identify.DecayFit`."""
    lines = [
        "Free-decay test (Coleman, NACA ARR 3G29, p. 9): x ~ A exp(-sigma t) cos(w_d t + phi) + c",
        f"  method: {fit.method}, samples: {len(fit.t)}, cycles: {fit.cycles:.3g}, "
        f"peaks used: {len(fit.peaks)}",
        f"  decay rate        sigma = {_fmt(fit.sigma)} 1/s   std. error {_fmt(fit.sigma_stderr, '.3g')}   "
        f"{_percent(fit.confidence)} interval {_interval(fit.sigma_ci)}",
        f"  damped frequency  w_d   = {_fmt(fit.damped_frequency)} rad/s   "
        f"std. error {_fmt(fit.damped_frequency_stderr, '.3g')}",
        f"  natural frequency w_n   = {_fmt(fit.natural_frequency)} rad/s   "
        f"std. error {_fmt(fit.natural_frequency_stderr, '.3g')}",
        f"  damping ratio     zeta  = {_fmt(fit.damping_ratio)}   std. error {_fmt(fit.damping_ratio_stderr, '.3g')}",
        f"  log decrement (peaks)   = {_fmt(fit.log_decrement)} per cycle   "
        f"(the fit gives {_fmt(2 * math.pi * fit.sigma / fit.damped_frequency)})",
    ]
    if fit.damping_coefficient is not None:
        sym, what = ("B", f"2 m sigma, m = {_fmt(fit.mass)} kg") if fit.mass is not None \
            else ("B_beta", f"2 I sigma, I = {_fmt(fit.inertia)} kg m^2")
        lines.append(f"  damping {sym} = {what}: {_fmt(fit.damping_coefficient)} {fit.damping_unit}   "
                     f"std. error {_fmt(fit.damping_coefficient_stderr, '.3g')}   "
                     f"{_percent(fit.confidence)} interval {_interval(fit.damping_coefficient_ci)}")
    lines.append(f"  amplitude {_fmt(fit.amplitude)}, phase {_fmt(fit.phase, '.4f')} rad, offset {_fmt(fit.offset)}, "
                 f"rms residual {_fmt(fit.rms_residual, '.3g')}")
    return "\n".join(lines)


def format_modal(fit) -> str:
    """Readable text form of a :class:`~coleman.identify.ModalFit`."""
    pct = _percent(fit.confidence)
    hz = 1.0 / (2 * math.pi)
    lines = [
        "Hub frequency response (shake test): H = sum_j 1/(m_j (w_j^2 - w^2 + 2 i zeta_j w_j w))"
        + (" + R_u - R_l/w^2" if fit.upper_residual is not None else ""),
        f"  response: {fit.response} [{fit.unit}], points: {fit.w.size} ({_fmt(fit.w[0] * hz, '.4g')} .. "
        f"{_fmt(fit.w[-1] * hz, '.4g')} Hz), frequencies read in {fit.frequency_unit}, modes: {fit.n_modes}, "
        f"dof: {fit.dof}",
        f"  relative noise (sd of ln|H| and of the phase in rad): {_fmt(fit.relative_noise, '.3g')}",
    ]
    for j in range(fit.n_modes):
        w, se, ci = fit.frequency[j], fit.frequency_stderr[j], fit.frequency_ci[j]
        n = j + 1
        lines += [
            f"  mode {n}: frequency     w_{n} = {_fmt(w * hz)} Hz   std. error {_fmt(se * hz, '.3g')} Hz   "
            f"{pct} interval {_fmt(ci[0] * hz)} .. {_fmt(ci[1] * hz)} Hz",
            f"                        = {_fmt(w)} rad/s   std. error {_fmt(se, '.3g')} rad/s   "
            f"{pct} interval {_interval(ci)} rad/s",
            f"          modal mass    m_{n} = {_fmt(fit.modal_mass[j])} kg   std. error "
            f"{_fmt(fit.modal_mass_stderr[j], '.3g')} kg   {pct} interval {_interval(fit.modal_mass_ci[j])} kg",
            f"          damping ratio zeta_{n} = {_fmt(fit.damping_ratio[j])}   std. error "
            f"{_fmt(fit.damping_ratio_stderr[j], '.3g')}   {pct} interval {_interval(fit.damping_ratio_ci[j])}",
            f"          (start, half-power: {_fmt(fit.initial[j, 0] * hz, '.4g')} Hz, "
            f"{_fmt(fit.initial[j, 1], '.4g')} kg, {_fmt(fit.initial[j, 2], '.3g')})",
        ]
    if fit.upper_residual is not None:
        lines.append(f"  residual terms: R_u = {_fmt(fit.upper_residual)} m/N (std. error "
                     f"{_fmt(fit.upper_residual_stderr, '.3g')}), R_l = {_fmt(fit.lower_residual)} 1/kg "
                     f"(std. error {_fmt(fit.lower_residual_stderr, '.3g')})")
    lines.append("  m_j: the modal mass at the hub (participation 1 in the measured direction); "
                 "--toml: [[airframe_mode]] tables")
    return "\n".join(lines)


def _emit(fit, args, as_json: bool, text, extra: dict | None = None, panels: int = 1) -> int:
    """The plot (written silently: not in the JSON), then the fit as JSON or ``text``."""
    def draw(fig):
        fit.plot(ax=fig.subplots() if panels == 1 else fig.subplots(panels, 1, sharex=True))
        fig.tight_layout()

    plot = None if args.plot is None else plot_path(args.plot)
    return write_then_print({**fit.to_dict(), **(extra or {})}, as_json, text, plot_key=None, layout=None, dpi=150,
                            figures=[(plot, (7, 5) if panels == 1 else (7, 6.5), draw)])


def _added_mass(args) -> int:
    from ..identify import added_mass_fit, read_columns

    cols = read_columns(args.file, ADDED_MASS_COLUMNS)
    fit = _with_file(args.file, added_mass_fit, cols["added_mass"], cols["frequency"], frequency_unit=args.unit,
                     weighting=args.weighting, confidence=args.confidence)
    pylon = _pylon_mass(fit, args.blade_mass, args.blades)
    return _emit(fit, args, args.json, format_added_mass(fit, pylon), {"pylon_mass_x": pylon})


def _decay(args) -> int:
    from ..identify import decay_fit, read_columns

    cols = read_columns(args.file, DECAY_COLUMNS)
    fit = _with_file(args.file, decay_fit, cols["time"], cols["displacement"], mass=args.mass,
                     inertia=args.inertia, method=args.method, confidence=args.confidence)
    return _emit(fit, args, args.json, format_decay(fit))


def _modal(args) -> int:
    from ..identify import modal_fit, read_columns

    cols = read_columns(args.file, MODAL_COLUMNS)
    fit = _with_file(args.file, modal_fit, cols["frequency"], cols["magnitude"], cols["phase"], modes=args.modes,
                     frequency_unit=args.unit, response=args.response, residuals=args.residuals,
                     confidence=args.confidence)
    if args.toml:  # --toml wins over --json
        return _emit(fit, args, False, lambda: print(fit.to_toml(source=args.file), end=""), panels=2)
    return _emit(fit, args, args.json, lambda: print(format_modal(fit)), panels=2)


def _with_file(path: str, fn, *a, **kw):
    """Call ``fn``; an error in the data becomes a :class:`ConfigError` that names the file."""
    try:
        return fn(*a, **kw)
    except ColemanError as e:
        raise ConfigError(f"{path}: {e}") from None


def add_identify_parser(subparsers) -> argparse.ArgumentParser:
    """Add ``identify`` (with ``added-mass`` and ``decay``) to ``coleman``'s subcommands.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The object ``ArgumentParser.add_subparsers`` returned; its parser class
        is used for the new parsers.

    Returns
    -------
    argparse.ArgumentParser
        The ``identify`` parser.
    """
    ip = subparsers.add_parser(
        "identify", help=HELP["identify"],
        description="Identify the physical parameters from tests (Coleman, NACA ARR 3G29, p. 9): the pylon's "
        "effective mass and stiffness from an added-mass test, damping from a free decay; airframe modes at the "
        "hub from a shake test's frequency response.")
    isub = ip.add_subparsers(dest="identify_command", required=True, metavar="{added-mass,decay,modal}",
                             parser_class=type(ip))

    am = isub.add_parser(
        "added-mass", help="K_x and M_x from frequencies measured with added masses",
        description="Fit the straight line 1/w^2 = (M_x + dM)/K_x to pylon natural frequencies w measured "
        "with added hub masses dM.  FILE.csv has a header row with columns added_mass (kg) and frequency.")
    am.add_argument("file", metavar="FILE.csv", help="CSV with columns added_mass,frequency")
    am.add_argument("--unit", type=_unit, default="rad/s",
                    help="unit of the frequency column: rad/s (default), Hz, rpm or cpm")
    am.add_argument("--weighting", choices=("relative", "absolute", "none"), default="relative",
                    help="assumed frequency error: constant relative (default), constant absolute, "
                    "or none (ordinary least squares on 1/w^2)")
    am.add_argument("--confidence", type=number("confidence", above=0, below=1), default=0.95, metavar="LEVEL",
                    help="confidence level of the reported intervals, 0 < LEVEL < 1 (default 0.95)")
    am.add_argument("--blade-mass", dest="blade_mass", type=number("blade-mass", above=0), metavar="KG",
                    help="mass of one blade m_b: also report pylon_mass_x = M_x - n m_b (blades excluded)")
    am.add_argument("--blades", type=integer("blades", at_least=1), help="number of blades n (default 4)")
    am.add_argument("--json", action="store_true", help="print one JSON object")
    am.add_argument("--plot", metavar="OUT.png", help="also write the plot (.png, .svg or .pdf)")
    am.set_defaults(func=_added_mass)

    de = isub.add_parser(
        "decay", help="decay rate, frequency and damping from a free-decay record",
        description="Fit x = A exp(-sigma t) cos(w_d t + phi) + c to a free-decay record.  FILE.csv has a "
        "header row with columns time (s) and displacement.  With --mass, B = 2 m sigma; with --inertia, "
        "B_beta = 2 I sigma.")
    de.add_argument("file", metavar="FILE.csv", help="CSV with columns time,displacement")
    group = de.add_mutually_exclusive_group()
    group.add_argument("--mass", type=number("mass", above=0), metavar="KG",
                       help="oscillating mass m: report B = 2 m sigma")
    group.add_argument("--inertia", type=number("inertia", above=0), metavar="KGM2",
                       help="blade inertia about the hinge I: report B_beta = 2 I sigma")
    de.add_argument("--method", choices=("envelope", "log-decrement"), default="envelope",
                    help="envelope: least-squares fit of the whole record (default); "
                    "log-decrement: straight line through the logarithms of the peaks")
    de.add_argument("--confidence", type=number("confidence", above=0, below=1), default=0.95, metavar="LEVEL",
                    help="confidence level of the intervals of sigma and B, 0 < LEVEL < 1 (default 0.95)")
    de.add_argument("--json", action="store_true", help="print one JSON object")
    de.add_argument("--plot", metavar="OUT.png", help="also write the plot (.png, .svg or .pdf)")
    de.set_defaults(func=_decay)

    mo = isub.add_parser(
        "modal", help="modal mass, frequency and damping per mode from a hub frequency response",
        description="Fit H(w) = sum_j 1/(m_j (w_j^2 - w^2 + 2 i zeta_j w_j w)) to a frequency response measured "
        "at the hub in one direction (a shake test), started from peak picking (half-power bandwidth).  "
        "FRF.csv has a header row with columns frequency, magnitude (SI: m/N for a receptance) and phase "
        "(deg, displacement lagging force).  m_j is the modal mass seen at the hub; --toml prints the "
        "modes as a rotor file's [[airframe_mode]] tables.")
    mo.add_argument("file", metavar="FRF.csv", help="CSV with columns frequency,magnitude,phase")
    mo.add_argument("--modes", type=integer("modes", at_least=1), metavar="N",
                    help="number of modes to fit: the N most prominent peaks (default: every peak 3 dB or more "
                    "above its surroundings)")
    mo.add_argument("--unit", type=_unit, default="rad/s",
                    help="unit of the frequency column: rad/s (default), Hz, rpm or cpm")
    mo.add_argument("--response", choices=("receptance", "mobility", "accelerance"), default="receptance",
                    help="what magnitude and phase measure: receptance x/F [m/N] (default), mobility v/F "
                    "[m/(N s)] or accelerance a/F [m/(N s^2)]")
    mo.add_argument("--residuals", action="store_true",
                    help="add residual terms R_u - R_l/w^2 for modes outside the band")
    mo.add_argument("--confidence", type=number("confidence", above=0, below=1), default=0.95, metavar="LEVEL",
                    help="confidence level of the reported intervals, 0 < LEVEL < 1 (default 0.95)")
    out = mo.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="print one JSON object")
    out.add_argument("--toml", action="store_true",
                     help="print the modes as [[airframe_mode]] tables for a rotor file")
    mo.add_argument("--plot", metavar="OUT.png", help="also write the Bode plot (.png, .svg or .pdf)")
    mo.set_defaults(func=_modal)
    return ip
