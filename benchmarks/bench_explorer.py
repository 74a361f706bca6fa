"""Benchmark: the notebook explorer's slider update, :func:`coleman.plotting.explorer.update` (issue 13).

One dashboard figure is made once (:func:`~coleman.plotting.explorer.dashboard`,
bare ``Figure``, Agg canvas), then each timed step moves one slider and calls
``update(fig, rotor)`` on that figure, as the notebook's interactive explorer
does: the analysis of one rotor, the whirl-speed panel, the growth-rate panel
and the rotor's line and marker on the (cached) stability chart.  The sliders
move in a cycle over ``A2`` (``0.16 .. 0.28``) and the damping ``lambda_x =
lambda_y`` (``0 .. 0.04``) of ``worked_example(blades=3)``; ``s`` stays at
``--s`` (default 1), so the chart comes from the cache after the warm-up (a
change of ``s`` to another chart computes it once).

Printed: the median wall time (``time.perf_counter``) of ``update`` alone (what
the slider waits for before the widget redraws), of ``update`` plus rendering
the figure's picture as the explorer sends it (``render_image(fig, "jpeg")``:
the cached background of the static artists with the moving ones drawn on it,
issue 18), of ``update`` plus a full ``fig.canvas.draw()`` on Agg, and
the median of each part ``update`` reports in ``Snapshot.seconds``
(``analysis``, ``chart``, ``draw``), for the default quick analysis and for
``exact=True``.  The load average is printed: on a shared machine the times
move with it.  Run ``MPLBACKEND=Agg OPENBLAS_NUM_THREADS=1 python
benchmarks/bench_explorer.py``.
"""

from __future__ import annotations

import argparse
import itertools
import math
import os
import statistics
import time

from matplotlib.backends.backend_agg import FigureCanvasAgg

from coleman.models import worked_example
from coleman.plotting.explorer import dashboard, render_image, update


def sliders(s: float):
    """An endless cycle of rotors, one slider moved per step."""
    a2 = [0.16 + 0.01 * k for k in range(13)]
    lam = [0.0, 0.01, 0.02, 0.04]
    for A2, lx in itertools.cycle(itertools.product(a2, lam)):
        yield worked_example(blades=3, A2=A2, s=s, lambda_x=lx, lambda_y=lx)


def run(fig, rotors, steps: int, *, exact: bool, render: str) -> dict:
    wall, parts = [], {"analysis": [], "chart": [], "draw": []}
    for _ in range(steps):
        rotor = next(rotors)
        t0 = time.perf_counter()
        snap = update(fig, rotor, exact=exact)
        if render == "draw":
            fig.canvas.draw()
        elif render == "picture":
            render_image(fig, "jpeg")
        wall.append(time.perf_counter() - t0)
        for k in parts:
            parts[k].append(snap.seconds[k])
    return {"wall": statistics.median(wall), **{k: statistics.median(v) for k, v in parts.items()}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=30, help="timed slider steps per mode (default 30)")
    ap.add_argument("--s", type=float, default=1.0, help="stiffness ratio, kept fixed (default 1; 'inf' allowed)")
    args = ap.parse_args()
    snap = dashboard(worked_example(blades=3, s=args.s))
    fig = snap.figure
    FigureCanvasAgg(fig)
    rotors = sliders(args.s)
    for exact in (False, True):  # warm-up: imports, the chart cache, font caches, the picture's background
        update(fig, next(rotors), exact=exact)
        fig.canvas.draw()
        render_image(fig, "jpeg")
    sname = "inf" if math.isinf(args.s) else f"{args.s:g}"
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; worked_example(blades=3, s={sname}); "
          f"medians of {args.steps} slider steps (perf_counter), ms")
    print(f"{'mode':26s} {'wall':>7s} {'analysis':>9s} {'chart':>7s} {'draw':>7s}")
    for exact in (False, True):
        for render in ("", "picture", "draw"):
            r = run(fig, rotors, args.steps, exact=exact, render=render)
            mode = f"{'exact' if exact else 'quick'} update{' + ' + render if render else ''}"
            print(f"{mode:26s} {r['wall'] * 1e3:7.1f} {r['analysis'] * 1e3:9.1f} {r['chart'] * 1e3:7.1f}"
                  f" {r['draw'] * 1e3:7.1f}")
    print("wall: update(), plus render_image(fig, 'jpeg') with '+ picture' (cached background, what the explorer "
          "sends) or a full fig.canvas.draw() with '+ draw'; analysis, chart, draw: update()'s own "
          "Snapshot.seconds (chart includes the line intersections; draw: creating the artists)")


if __name__ == "__main__":
    main()
