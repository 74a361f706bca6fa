"""``coleman sweep``: worst case over a tolerance box and Monte Carlo, on a process pool or a dask cluster.

Outputs in ``--out DIR`` (each written atomically): ``summary.json`` (the
worst case and the Monte Carlo summary), ``results.npz`` (finished chunks; a
rerun with the same inputs skips them), and unless ``--no-plots``
``histograms.png``, ``chart.png`` and ``worst_case.png``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..errors import ColemanError
from .commands import HELP
from .options import add_example_option, integer, resolve_example

__all__ = ["add_sweep_parser"]


def add_sweep_parser(sub) -> None:
    """Register ``coleman sweep`` on the subparsers ``sub``.

    Parameters
    ----------
    sub : argparse subparsers action
        From ``ArgumentParser.add_subparsers``.
    """
    sw = sub.add_parser(
        "sweep", help=HELP["sweep"],
        description="Worst case over the tolerance box and Monte Carlo probability of instability in the "
        "operating range, for a rotor file and an uncertainty file (see coleman/examples/uncertainty.toml). "
        "Runs on a local process pool (--workers), serially (--workers 1) or on a dask.distributed "
        "cluster (--scheduler tcp://HOST:8786).")
    sw.add_argument("rotor_file", nargs="?", metavar="ROTOR.toml", help="physical rotor file")
    add_example_option(sw)
    sw.add_argument("--uncertainty", required=True, metavar="UNC.toml", help="intervals and distributions")
    sw.add_argument("--samples", type=integer("samples", at_least=0), help="Monte Carlo samples (default: the "
                    "uncertainty file's, else 1000; 0 = worst case only)")
    sw.add_argument("--seed", type=integer("seed", at_least=0),
                    help="root seed (default: the uncertainty file's, else 0)")
    g = sw.add_mutually_exclusive_group()
    g.add_argument("--workers", type=integer("workers", at_least=1),
                   help="local processes (default: all cores; 1 = serial, in this process)")
    g.add_argument("--scheduler", metavar="ADDRESS", help="dask.distributed scheduler, e.g. tcp://10.0.0.5:8786")
    sw.add_argument("--chunk-size", dest="chunk_size", type=integer("chunk-size", at_least=1), default=100,
                    help="samples per chunk: the unit of work, seeding and resuming (default 100)")
    sw.add_argument("--out", required=True, metavar="DIR", help="output folder (created if needed)")
    sw.add_argument("--no-worst-case", dest="worst_case", action="store_false", help="skip the worst-case search")
    sw.add_argument("--no-plots", dest="plots", action="store_false", help="write no figures")
    sw.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    sw.add_argument("--json", action="store_true", help="print summary.json to stdout")
    sw.set_defaults(func=_sweep)


def _summary_text(d: dict) -> str:
    from ..io.text import columns, sig, with_unit

    lines = [f"Coleman sweep: {d['rotor_file']} with {d['uncertainty_file']}"]
    lo, hi = (p["rpm"] for p in d["speed_range"])
    lines.append(f"  operating range {lo:.1f} .. {hi:.1f} rpm; parameters: {', '.join(d['parameters'])}")
    wc = d.get("worst_case")
    if wc:
        verdict = "UNSTABLE somewhere in the box" if wc["unstable"] else "no unstable point found in the box"
        lines.append(f"Worst case: {verdict}")
        lines.append(f"  growth rate {wc['growth_per_s']:.6g} 1/s (margin {wc['margin_per_s']:.6g} 1/s) at "
                     f"{wc['speed']['rpm']:.2f} rpm")
        rows = [[n, "=", with_unit(p), f"in [{sig(p['interval'][0], 6)}, {sig(p['interval'][1], 6)}]",
                 f"({p['at_bound']} end)" if p["at_bound"] else ""] for n, p in wc["parameters"].items()]
        lines += columns(rows, align="llrll")
    mc = d.get("monte_carlo")
    if mc and mc["samples"]:
        ci = mc["confidence_95"]["wilson"]
        lines.append(f"Monte Carlo: {mc['unstable']} of {mc['samples']} samples unstable, P = {mc['probability']:.4g} "
                     f"(95 % Wilson {ci[0]:.4g} .. {ci[1]:.4g}), seed {mc['seed']}")
        if mc["onset_rpm"]:
            o = mc["onset_rpm"]
            lines.append(f"  onset speed: median {o['median']:.2f} rpm, 5-95 % {o['p05']:.2f} .. {o['p95']:.2f} rpm")
        m = mc["margin_per_s"]
        lines.append(f"  margin: median {m['median']:.4g} 1/s, 5-95 % {m['p05']:.4g} .. {m['p95']:.4g} 1/s")
    lines.append(f"Files in {d['out']}: {', '.join(d['files'])}")
    return "\n".join(lines)


def _sweep(args) -> int:
    from ..io.rotor_file import load_rotor
    from ..io.files import atomic_write, ensure_dir, write_figure
    from ..uncertainty.probability import monte_carlo
    from ..io.uncertainty_file import load_uncertainty
    from ..rotor.speed import speed_point
    from ..uncertainty.tolerance_box import worst_case

    resolve_example(args, required=True)
    cfg = load_rotor(args.rotor_file)
    from ..io.damper_law_file import warn_law_unused

    warn_law_unused(cfg, args.rotor_file)
    spec = load_uncertainty(args.uncertainty, cfg)
    speed_range = spec.speed_range or cfg.speed_range
    if speed_range is None:
        raise ColemanError(f"no operating range: add range = [\"lo rpm\", \"hi rpm\"] to {args.uncertainty} "
                           f"or {args.rotor_file}")
    out = ensure_dir(Path(args.out))
    samples = spec.samples if args.samples is None else args.samples
    seed = spec.seed if args.seed is None else args.seed
    files = []
    summary = {"rotor_file": str(args.rotor_file), "uncertainty_file": str(args.uncertainty), "out": str(out),
               "speed_range": [speed_point(w) for w in speed_range], "parameters": list(spec.names)}
    wc = worst_case(cfg.rotor, spec, speed_range, seed=seed) if args.worst_case else None
    if wc is not None:
        summary["worst_case"] = wc.to_dict()
        for n, p in summary["worst_case"]["parameters"].items():
            p["unit"] = _unit(n)
    mc = None
    if samples:
        kw = dict(samples=samples, seed=seed, speed_range=speed_range, chunk_size=args.chunk_size,
                  results_file=out / "results.npz", progress=args.progress)
        if args.scheduler:
            from ..uncertainty.executors import dask_executor

            with dask_executor(args.scheduler) as ex:
                mc = monte_carlo(cfg.rotor, spec, executor=ex, **kw)
        else:
            mc = monte_carlo(cfg.rotor, spec, executor="serial" if args.workers == 1 else None,
                             workers=args.workers, **kw)
        summary["monte_carlo"] = mc.to_dict()
        for p in summary["monte_carlo"]["parameters"]:
            p["unit"] = _unit(p["name"])
        files.append("results.npz")
    if args.plots:
        from matplotlib.figure import Figure   # bare figures: no pyplot, no global backend change

        figs = []
        if mc is not None:
            fig = Figure(figsize=(11, 4.2))
            mc.plot("histograms", ax=fig.subplots(1, 2))
            figs.append(("histograms.png", fig))
            fig = Figure(figsize=(6.5, 5))
            mc.plot("chart", ax=fig.subplots())
            figs.append(("chart.png", fig))
        if wc is not None:
            fig = Figure(figsize=(7, 0.6 * len(wc.names) + 1.6))
            wc.plot(ax=fig.subplots())
            figs.append(("worst_case.png", fig))
        for name, fig in figs:
            write_figure(fig, out / name, dpi=120, bbox_inches="tight")
            files.append(name)
    files.append("summary.json")
    summary["files"] = files
    text = json.dumps(summary, indent=2, allow_nan=False, default=_finite)
    atomic_write(out / "summary.json", text + "\n")
    print(text if args.json else _summary_text(summary))
    return 0


def _unit(key: str) -> str:
    """SI unit of a rotor-file key's values (``{"value", "unit"}`` style, see :mod:`coleman.io.text`)."""
    from ..io.rotor_file import KEY_DIMENSIONS
    from ..io.units import DIMENSIONS

    return DIMENSIONS[KEY_DIMENSIONS[key]][0]


def _finite(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")
