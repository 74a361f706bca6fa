"""``coleman drillstring simulate|map``: BHA whirl during backreaming (docs/drillstring.md).

``simulate`` integrates one operating point and writes into ``--out DIR`` ``summary.json`` (the run's
measures, eqs. B10-B12) and, unless ``--no-plots``, ``orbit.png`` and ``history.png``.  ``map`` runs a grid
of speed x pull-out speed x stabilizer friction through the project's sweep machinery
(:func:`coleman.uncertainty.executors.run_chunks`: a local process pool, serially with ``--workers 1`` or
on a dask cluster with ``--scheduler``; finished chunks are kept in ``results.npz`` and a rerun with the same
inputs skips them) and writes ``summary.json`` and ``acceleration.png``, ``impulse.png``, ``whirl.png``.
Every file is written to a temporary name and renamed.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

from ..errors import ColemanError, ParameterError
from .commands import HELP
from .options import write_then_print

__all__ = ["add_drillstring_parser", "parse_grid"]


def parse_grid(name: str, text: str, *, positive: bool = False) -> list[float]:
    """A grid from ``START:STOP:STEP`` (both ends included when on the step) or ``A,B,C``.

    Parameters
    ----------
    name : str
        The option, for messages.
    text : str
    positive : bool
        Require values > 0 (else >= 0).

    Returns
    -------
    list of float

    Raises
    ------
    ParameterError
        Naming ``name`` for text that is not a grid, a grid without points, a negative value.
    """
    try:
        if ":" in text:
            parts = [float(x) for x in text.split(":")]
            if len(parts) != 3:
                raise ValueError
            a, b, s = parts
            if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(s)) or s <= 0:
                raise ParameterError(name, text, "START:STOP:STEP needs a finite STEP > 0")
            n = math.floor((b - a) / s + 1e-9) + 1
            if n > 20_000:
                raise ParameterError(name, text, "more than 20000 points")
            vals = [a + i * s for i in range(max(n, 0))]
        else:
            vals = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ParameterError(name, text, "must be START:STOP:STEP or comma-separated numbers") from None
    if not vals:
        raise ParameterError(name, text, "the grid has no points (STOP below START?)")
    bad = [v for v in vals if not math.isfinite(v) or (v <= 0 if positive else v < 0)]
    if bad:
        raise ParameterError(name, text, f"values must be {'> 0' if positive else '>= 0'} (got {bad[0]:g})")
    return vals


def _load(args):
    from ..io.drillstring_file import load_drillstring
    from ..io.files import ensure_dir

    cfg = load_drillstring(args.case)
    settings = cfg.settings
    over = {k: getattr(args, k) for k in ("transient", "window") if getattr(args, k, None) is not None}
    if over:
        settings = replace(settings, **over)
    return cfg, settings, ensure_dir(Path(args.out))


def _simulate(args) -> int:
    from ..drillstring import simulate
    from ..rotor.speed import RAD_S_PER_RPM

    cfg, settings, out = _load(args)
    speed = args.rpm * RAD_S_PER_RPM if args.rpm is not None else cfg.speed
    if speed is None:
        raise ColemanError(f"{args.case}: no speed: give [operation] speed in the file or --rpm")
    pull = args.pull_speed if args.pull_speed is not None else cfg.pull_speed
    friction = args.friction
    if friction is not None and friction < 0:
        raise ParameterError("friction", friction, "must be >= 0")
    sim = simulate(cfg.model, speed, pull, friction, settings=settings)

    def draw_history(fig):
        from ..plotting.drillstring import plot_history

        plot_history(sim, fig.subplots(2, 1, sharex=True))

    figures = [(out / "orbit.png", (5.5, 5.5), lambda fig: sim.plot(fig.subplots())),
               (out / "history.png", (7.5, 5), draw_history)] if args.plots else []
    files = [f[0].name for f in figures] + ["summary.json"]
    d = {"case": str(args.case), **sim.to_dict(), "out": str(out), "files": files,
         "method": "Dormand-Prince 5(4), a step per run, error control on the dynamics and the energy integrals "
                   "(docs/drillstring.md)"}

    def text():
        r = d["run"]
        print(f"Drillstring{' ' + cfg.model.name if cfg.model.name else ''}: {r['speed']['rpm']:.1f} rpm "
              f"(speed ratio {r['speed_ratio']:.4g} of the natural frequency "
              f"{cfg.model.natural_frequency / RAD_S_PER_RPM:.1f} rpm), pull-out {pull:g} m/s, "
              f"stabilizer friction {r['stabilizer_friction']:g}")
        print(f"  whirl: {r['whirl']}; wall contact {100 * r['wall_contact_fraction']:.1f} % of the window, "
              f"stabilizers {100 * r['stabilizer_contact_fraction']:.1f} %")
        print(f"  RMS acceleration {r['acceleration_rms']['value']:.4g} omega^2 c_o, "
              f"impulse {r['impulse']['value']:.4g}, largest deflection {r['max_radius']['value']:.4g} c_o")
        e = r["energy"]
        print(f"  energy: input {e['input']:.6g} k c_o^2, closure {e['closure']:.2e}")
        print(f"Files in {out}: {', '.join(files)}")

    return write_then_print(d, args.json, text, figures=figures, plot_key=None, summary=out / "summary.json")


def _map(args) -> int:
    import numpy as np

    from ..drillstring.map import assemble, map_chunk, map_points
    from ..rotor.speed import RAD_S_PER_RPM
    from ..uncertainty.executors import ResultsFile, fingerprint, run_chunks

    rpm = parse_grid("rpm", args.rpm, positive=True)
    pull = parse_grid("pull-speed", args.pull_speed)
    cfg, settings, out = _load(args)
    fr = parse_grid("friction", args.friction) if args.friction is not None else [cfg.model.stabilizer_friction]
    speeds = np.array(rpm) * RAD_S_PER_RPM
    pts = map_points(speeds, pull, fr)
    cs = args.chunk_size
    chunks = [pts[i:i + cs] for i in range(0, len(pts), cs)]
    fp = fingerprint({"model": cfg.model.to_dict(), "settings": settings.to_dict(), "rpm": rpm, "pull": pull,
                      "friction": fr, "chunk": cs, "kind": "drillstring map"})
    store = ResultsFile(out / "results.npz", fp)
    task_args = [(cfg.model, c, settings) for c in chunks]
    kw = dict(store=store, sizes=[len(c) for c in chunks], progress=args.progress, desc="drillstring map")
    if args.scheduler:
        from ..uncertainty.executors import dask_executor

        with dask_executor(args.scheduler) as ex:
            res = run_chunks(map_chunk, task_args, executor=ex, **kw)
    else:
        res = run_chunks(map_chunk, task_args, executor="serial" if args.workers == 1 else None,
                         workers=args.workers, **kw)
    m = assemble(res, (len(rpm), len(pull), len(fr)), speeds, pull, fr, cfg.model, settings)
    figures = [(out / name, (7.5, 4.8), lambda fig, q=q: m.plot(q, fig.subplots()))
               for q, name in (("acceleration_rms", "acceleration.png"), ("impulse", "impulse.png"),
                               ("whirl", "whirl.png"))] if args.plots else []
    files = ["results.npz", *(f[0].name for f in figures), "summary.json"]
    d = {"case": str(args.case), "model": cfg.model.to_dict(), **m.to_dict(), "out": str(out), "files": files}

    def text():
        a = m.grid("acceleration_rms")
        i = np.unravel_index(int(np.argmax(a)), a.shape)
        print(f"Drillstring map{' of ' + cfg.model.name if cfg.model.name else ''}: {len(rpm)} speeds "
              f"{rpm[0]:g}..{rpm[-1]:g} rpm x {len(pull)} pull-out speeds {pull[0]:g}..{pull[-1]:g} m/s x "
              f"{len(fr)} stabilizer frictions = {len(pts)} runs; critical speed "
              f"{cfg.model.critical_speed / RAD_S_PER_RPM:.1f} rpm")
        print("  whirl: " + ", ".join(f"{k} {v}" for k, v in d["whirl_counts"].items() if v))
        print(f"  largest RMS acceleration {a[i]:.4g} omega^2 c_o at {rpm[i[0]]:g} rpm, {pull[i[1]]:g} m/s, "
              f"friction {fr[i[2]]:g}")
        print(f"  largest impulse {np.max(m.grid('impulse')):.4g}; energy closure at most "
              f"{d['energy_closure_max']:.1e}")
        print(f"Files in {out}: {', '.join(files)}")

    return write_then_print(d, args.json, text, figures=figures, plot_key=None, summary=out / "summary.json")


def add_drillstring_parser(sub) -> None:
    """Register ``coleman drillstring`` on the subparsers ``sub`` (from ``ArgumentParser.add_subparsers``).

    Parameters
    ----------
    sub : argparse subparsers action
    """
    from .options import integer, number

    dp = sub.add_parser("drillstring", help=HELP["drillstring"], description=HELP["drillstring"]
                        + " (docs/drillstring.md).")
    ds = dp.add_subparsers(dest="drillstring_command", required=True, metavar="{simulate,map}")

    def common(p):
        p.add_argument("case", metavar="CASE.toml", help="drillstring file (coleman/examples/"
                       "drillstring_backreaming.toml)")
        p.add_argument("--out", required=True, metavar="DIR", help="output folder (created if needed)")
        p.add_argument("--transient", type=number("transient", at_least=0.0),
                       help="omega t discarded before the window (default: the file's, else 150)")
        p.add_argument("--window", type=number("window", above=0.0),
                       help="measuring window in omega t (default: the file's, else 150)")
        p.add_argument("--no-plots", dest="plots", action="store_false", help="write no figures")
        p.add_argument("--json", action="store_true", help="print summary.json to stdout")

    sm = ds.add_parser("simulate", help="one operating point: orbit, whirl class, acceleration, impulse, energy",
                       description="Integrate the BHA's lateral, torsional and axial equations (B8) at one speed "
                                   "and pull-out speed; classify the whirl (B12) and measure the RMS acceleration "
                                   "and the impulse (B11) over the window; the energy bookkeeping (B10) closes to "
                                   "the integrator's tolerance.")
    common(sm)
    sm.add_argument("--rpm", type=number("rpm", above=0.0), help="surface speed [rpm] (default: the file's)")
    sm.add_argument("--pull-speed", dest="pull_speed", type=number("pull-speed", at_least=0.0),
                    help="pull-out speed [m/s] (default: the file's, else 0)")
    sm.add_argument("--friction", type=number("friction"), help="stabilizer friction (default: the file's)")
    sm.set_defaults(func=_simulate)
    mp = ds.add_parser("map", help="maps over speed x pull-out speed x stabilizer friction",
                       description="Run every point of the grid (chunks integrated together, on a local process "
                                   "pool, serially with --workers 1 or on a dask cluster with --scheduler; "
                                   "results.npz keeps finished chunks, so an interrupted map resumes) and map "
                                   "the RMS acceleration, the impulse and the whirl class.")
    common(mp)
    mp.add_argument("--rpm", required=True, metavar="GRID", help="speeds [rpm]: START:STOP:STEP or A,B,C")
    mp.add_argument("--pull-speed", dest="pull_speed", default="0", metavar="GRID",
                    help="pull-out speeds [m/s], START:STOP:STEP or A,B,C (default 0)")
    mp.add_argument("--friction", metavar="GRID", help="stabilizer friction coefficients (default: the file's)")
    g = mp.add_mutually_exclusive_group()
    g.add_argument("--workers", type=integer("workers", at_least=1),
                   help="local processes (default: all cores; 1 = serial, in this process)")
    g.add_argument("--scheduler", metavar="ADDRESS", help="dask.distributed scheduler, e.g. tcp://10.0.0.5:8786")
    mp.add_argument("--chunk-size", dest="chunk_size", type=integer("chunk-size", at_least=1), default=50,
                    help="points per chunk: integrated together, the unit of work and of resuming (default 50)")
    mp.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    mp.set_defaults(func=_map)
