"""Option validators and the rotor-from-options builder shared by every ``coleman`` command.

One rule for numbers (:func:`number`): the text must be a decimal number;
NaN is refused, so is an infinity unless the option allows ``+inf``; an
option may also declare bounds, checked here.  Values whose limits belong to
the physics (``A3 < 1/2``, ``omega_max > 0``, ...) are passed on unchecked, so
that the command line reports the API's own message.  Integers follow the
same rule (:func:`integer`).

One ending for every command (:func:`write_then_print`): its figures written
atomically, then one JSON object (``--json``) or the readable text.
"""

from __future__ import annotations

import argparse
import json
import math

from ..errors import ColemanError

__all__ = ["number", "integer", "add_rotor_options", "add_example_option", "resolve_example", "rotor_from_options",
           "add_speed_grid_options", "speed_grid_options", "write_then_print", "ROTOR_DEFAULTS", "NONDIMENSIONAL"]

#: Defaults of the nondimensional rotor options (``A1``-``A3`` have none).
ROTOR_DEFAULTS = dict(s=1.0, mu=1.0, lambda_x=0.0, lambda_y=0.0, lambda_beta=0.0, lambda_a=0.0, blades=4)
#: Option destinations that describe a nondimensional rotor.
NONDIMENSIONAL = ("A1", "A2", "A3", *ROTOR_DEFAULTS, "wr")


def _bounds(name: str, above, at_least, below) -> str:
    lo = f"{above:g} < " if above is not None else f"{at_least:g} <= " if at_least is not None else ""
    if below is not None:
        return f"must satisfy {lo}{name} < {below:g}"
    if above is not None:
        return f"must be a finite number > {above:g}"
    if at_least is not None:
        return f"must be a finite number >= {at_least:g}"
    return "must be a finite number"


def number(name: str, *, above: float | None = None, at_least: float | None = None,
           below: float | None = None, allow_inf: bool = False):
    """An argparse ``type`` for a real number, under the one rule of this module.

    Parameters
    ----------
    name : str
        Option name used in messages (``"A1"``, ``"rpm-max"``).
    above, at_least, below : float, optional
        Bounds: ``value > above``, ``value >= at_least``, ``value < below``.
    allow_inf : bool
        Accept ``+inf`` (``"inf"``), e.g. a rigid ``s = K_y/K_x``.

    Returns
    -------
    callable
        ``str -> float``; raises ``argparse.ArgumentTypeError`` with one line
        ``"{name} = '{text}': ..."``.
    """
    rule = _bounds(name, above, at_least, below)

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: not a number") from None
        if math.isinf(v) and v > 0 and allow_inf and below is None:
            return v
        ok = math.isfinite(v) and (above is None or v > above) and (at_least is None or v >= at_least) \
            and (below is None or v < below)
        if not ok:
            extra = " (or inf)" if allow_inf else ""
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: {rule}{extra}")
        return v

    return parse


def integer(name: str, *, at_least: int | None = None):
    """An argparse ``type`` for an integer, optionally ``>= at_least``; messages as :func:`number`."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: not an integer") from None
        if at_least is not None and v < at_least:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: must be an integer >= {at_least}")
        return v

    return parse


def add_rotor_options(p: argparse.ArgumentParser) -> None:
    """Add ``ROTOR.toml`` and the nondimensional rotor options (docs/theory.md, eqs. 26-31) to ``p``.

    Every option defaults to ``None`` so that :func:`rotor_from_options` can
    tell a given option from a default (:data:`ROTOR_DEFAULTS`).
    """
    p.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml", help="physical rotor file (units via pint)")
    add_example_option(p)
    p.add_argument("--A1", type=number("A1"), help="m_b a b / I")
    p.add_argument("--A2", type=number("A2"), help="K_beta / (I w_r^2)")
    p.add_argument("--A3", type=number("A3"), help="n m_b^2 b^2 / (2 M_x I)")
    p.add_argument("--s", type=number("s", allow_inf=True), help="K_y/K_x; 'inf' allowed (default 1)")
    p.add_argument("--mu", type=number("mu"), help="M_y/M_x (default 1)")
    p.add_argument("--lambda-x", dest="lambda_x", type=number("lambda-x"), help="B_x/(M_x w_r) (default 0)")
    p.add_argument("--lambda-y", dest="lambda_y", type=number("lambda-y"), help="B_y/(M_y w_r) (default 0)")
    p.add_argument("--lambda-beta", dest="lambda_beta", type=number("lambda-beta"),
                   help="B_beta/(I w_r) (default 0)")
    p.add_argument("--lambda-a", dest="lambda_a", type=number("lambda-a"),
                   help="B_a/(M_x w_r), rotating-shaft damping (default 0)")
    p.add_argument("--blades", type=integer("blades"), help="number of blades n (default 4)")
    p.add_argument("--wr", help="reference frequency w_r with a unit, e.g. '155 cpm', '2.58 Hz', '16.2 rad/s' "
                   "(for speeds in rpm, rad/s and Hz)")


def add_example_option(p: argparse.ArgumentParser) -> None:
    """Add ``--example NAME``: a rotor file shipped with the package (:data:`coleman.models.EXAMPLE_FILES`)."""
    from ..models import EXAMPLE_FILES

    p.add_argument("--example", choices=EXAMPLE_FILES, metavar="NAME",
                   help=f"a rotor file shipped with the package instead of ROTOR.toml: {', '.join(EXAMPLE_FILES)}")


def add_speed_grid_options(p: argparse.ArgumentParser, points_help: str) -> None:
    """Add ``--rpm-min``, ``--rpm-max`` and ``--points``: a rotor-speed grid that overrides the file's.

    Parameters
    ----------
    p : argparse.ArgumentParser
    points_help : str
        The help of ``--points`` (its range and default).
    """
    p.add_argument("--rpm-min", dest="rpm_min", type=number("rpm-min", at_least=0), help="lowest rotor speed [rpm]")
    p.add_argument("--rpm-max", dest="rpm_max", type=number("rpm-max", above=0), help="highest rotor speed [rpm]")
    p.add_argument("--points", type=integer("points"), help=points_help)


def speed_grid_options(args, cfg, default_max: float, default_points: int, points_range: tuple[int, int],
                       what: str = "") -> tuple[float, float, int]:
    """The speed range [rad/s] and number of speeds of :func:`add_speed_grid_options`.

    Each option overrides the rotor file's ``range`` / ``points``, which override the defaults.

    Parameters
    ----------
    args : argparse.Namespace
    cfg : RotorConfig
        The loaded file (``speed_range``, ``points``).
    default_max : float
        Highest speed [rad/s] when neither ``--rpm-max`` nor the file gives one (the lowest is then 0).
    default_points : int
    points_range : (int, int)
        Smallest and largest number of speeds allowed.
    what : str
        Appended to the message of a bad ``points`` (``" (speeds of the map)"``).

    Returns
    -------
    lo, hi : float
        [rad/s], ``lo < hi``.
    points : int

    Raises
    ------
    ColemanError
        For ``lo >= hi`` or a number of speeds outside ``points_range``.
    """
    from ..rotor.speed import RAD_S_PER_RPM

    lo, hi = cfg.speed_range if cfg.speed_range is not None else (0.0, default_max)
    if args.rpm_min is not None:
        lo = args.rpm_min * RAD_S_PER_RPM
    if args.rpm_max is not None:
        hi = args.rpm_max * RAD_S_PER_RPM
    if not lo < hi:
        raise ColemanError(f"speed range {lo / RAD_S_PER_RPM:g} .. {hi / RAD_S_PER_RPM:g} rpm: the lower speed must "
                           "be below the upper")
    points = next((p for p in (args.points, cfg.points) if p is not None), default_points)
    if not points_range[0] <= points <= points_range[1]:
        raise ColemanError(f"points = {points}: must be between {points_range[0]} and {points_range[1]}{what}")
    return lo, hi, points


def resolve_example(args, *, required: bool = False) -> None:
    """Put the path of ``--example NAME``'s file in ``args.rotor_file`` (:func:`coleman.models.example_file`).

    Raises
    ------
    ColemanError
        When both ``ROTOR.toml`` and ``--example`` are given, or (``required``) neither.
    """
    from ..models import example_file

    if args.example is None:
        if required and args.rotor_file is None:
            raise ColemanError("give ROTOR.toml or --example NAME")
        return
    if args.rotor_file is not None:
        raise ColemanError(f"give ROTOR.toml or --example, not both (got {args.rotor_file} and --example "
                           f"{args.example})")
    args.rotor_file = str(example_file(args.example))


def rotor_from_options(args, *, airframe: bool = False):
    """The rotor the options describe: ``(Rotor, RotorFile or None)``.

    With ``airframe=True`` a rotor file with ``[[airframe_mode]]`` tables is
    accepted too and gives a :class:`~coleman.rotor.airframe.ModalRotor`
    (docs/airframe_modes.md); otherwise such a file is refused.

    With ``ROTOR.toml`` (or ``--example NAME``) the rotor is the file's, reduced to nondimensional form
    (:meth:`~coleman.rotor.physical.PhysicalRotor.to_rotor`), and the loaded
    file is returned too; giving nondimensional options as well is an error.
    Without it, ``--A1``, ``--A2`` and ``--A3`` are required and the others
    take :data:`ROTOR_DEFAULTS`.

    Raises
    ------
    ColemanError
        For a missing or conflicting option; the rotor's own checks raise
        :class:`~coleman.errors.ParameterError`.
    """
    from ..rotor.nondimensional import Rotor

    resolve_example(args)
    if args.rotor_file is not None:
        from ..io.rotor_file import load_rotor

        given = [n for n in NONDIMENSIONAL if getattr(args, n) is not None]
        if given:
            raise ColemanError(f"give ROTOR.toml or the nondimensional options, not both (got {args.rotor_file} "
                               f"and {', '.join('--' + n.replace('_', '-') for n in given)})")
        cfg = load_rotor(args.rotor_file, airframe=airframe)
        from ..io.damper_law_file import warn_law_unused

        warn_law_unused(cfg, args.rotor_file)
        return (cfg.airframe if cfg.airframe is not None else cfg.rotor).to_rotor(), cfg
    missing = [n for n in ("A1", "A2", "A3") if getattr(args, n) is None]
    if missing:
        raise ColemanError("give ROTOR.toml or all of --A1, --A2, --A3 "
                           f"(missing: {', '.join('--' + m for m in missing)})")
    w_r = None
    if args.wr is not None:
        from ..io.units import parse_quantity

        w_r = parse_quantity("wr", args.wr, "angular_speed", plain_numbers=False)
    given = {k: (getattr(args, k) if getattr(args, k) is not None else v) for k, v in ROTOR_DEFAULTS.items()}
    return Rotor(A1=args.A1, A2=args.A2, A3=args.A3, w_r=w_r, **given), None


def write_then_print(d: dict, as_json: bool, text, *, figures=(), plot_key: str | None = "plot", summary=None,
                     layout: str | None = "constrained", dpi: int = 120) -> int:
    """The ending of a command: its figures written, then ``d`` printed as one JSON object or as text.

    In this order:

    1. each ``(path, figsize, draw)`` of ``figures`` whose ``path`` is not ``None``: a
       :class:`~matplotlib.figure.Figure` of ``figsize`` inches is drawn by ``draw(fig)`` and written to
       ``path`` atomically (:func:`coleman.io.files.write_figure`: a temporary file, renamed), one figure
       after the other;
    2. with ``summary``, the JSON of ``d`` (and a newline) written to that file, atomically;
    3. with ``as_json``, ``d`` printed as one JSON object (indent 2, NaN refused); otherwise ``text``,
       followed by ``Plot written to PATH`` when ``plot_key`` is set and a figure was written.

    A failure at any step raises (the command line prints one line and exits 2); a file
    being written is never left half-written.

    Parameters
    ----------
    d : dict
        The command's result in the project's JSON vocabulary.
    as_json : bool
        ``--json``.
    text : str or callable
        The readable summary, or a function of no arguments that prints it (called only
        without ``--json``).
    figures : sequence of (Path or None, (float, float), callable)
        Target (checked beforehand, e.g. by :func:`coleman.io.files.plot_path`; ``None``: not
        asked for), size in inches and ``draw(fig)``.
    plot_key : str or None
        Record the path of the written figure (one ``--plot`` target) as ``d[plot_key]`` and
        name it after the text; ``None`` for commands that list their files themselves or
        write the plot silently.
    summary : Path, optional
        A file that receives the JSON too (``summary.json`` in an output folder).
    layout : str or None
        The figures' layout engine (``None``: none, e.g. when ``draw`` calls ``tight_layout``).
    dpi : int
        Resolution of raster figures.

    Returns
    -------
    int
        0, the exit status.
    """
    written = None
    for path, figsize, draw in figures:
        if path is None:
            continue
        from matplotlib.figure import Figure

        from ..io.files import write_figure

        fig = Figure(figsize=figsize, layout=layout)
        draw(fig)
        write_figure(fig, path, dpi=dpi)
        written = path
        if plot_key is not None:
            d[plot_key] = str(path)
    dumped = json.dumps(d, indent=2, allow_nan=False) if as_json or summary is not None else None
    if summary is not None:
        from ..io.files import atomic_write

        atomic_write(summary, dumped + "\n")
    if as_json:
        print(dumped)
        return 0
    if callable(text):
        text()
    else:
        print(text)
    if plot_key is not None and written is not None:
        print(f"Plot written to {written}")
    return 0
