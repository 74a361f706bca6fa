"""Benchmark: press-to-redraw latency of the notebook explorer in a real browser (issue 18).

JupyterLab (127.0.0.1, temporary token and directories) and headless Chromium
(``/usr/bin/chromium`` through playwright; no browser download) open
``notebooks/02_interactive_explorer.ipynb`` and run all cells, as a user would
(:mod:`tests.browser.lab`).  Then:

* **moves**: ``--moves`` single key presses (default 18), cycling over the
  sliders ``A2``, ``A3`` and ``lambda_x`` (right, then back left), each after
  the previous redraw has settled.  The latency of a move is the time from the
  ``keydown`` event in the page to the ``load`` of the new picture in the
  explorer's output (both ``performance.now()`` in the page).  Printed: the
  median, the quartiles, the range.
* **burst**: five presses of the right arrow on ``A2``, 60 ms apart.  Printed:
  how many pictures were drawn, whether the readout ends on the slider's last
  value, and when the last picture loaded after the last press.

Acceptance (issue 18): median under 150 ms; the burst ends on the last value
within 300 ms of the last press.  ``--screenshot PATH`` saves a PNG of the
explorer after the moves; ``--root`` measures another checkout (e.g. ``git worktree add /tmp/before
HEAD~3``) with this harness.  The load average is printed: on a shared machine the
times move with it.  Run ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_explorer_browser.py``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.browser.lab import NOTEBOOK, ROOT, Explorer, chromium, ends_on, jupyterlab, missing  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=18, help="single key presses timed (default 18, at least 16)")
    ap.add_argument("--root", type=Path, default=ROOT,
                    help="checkout whose coleman and explorer notebook are measured (default this one; e.g. a "
                         "git worktree of an older commit, to measure before and after on the same machine)")
    ap.add_argument("--screenshot", type=Path, help="save a PNG of the explorer cell here")
    args = ap.parse_args()
    why = missing()
    if why:
        sys.exit(f"cannot run: {why}")
    notebook = args.root / NOTEBOOK.relative_to(ROOT)
    with jupyterlab(notebook, root=args.root) as (url, _), chromium() as page:
        t0 = time.perf_counter()
        ex = Explorer(page, url)
        ran = ex.run_all()
        print(f"JupyterLab open {time.perf_counter() - t0 - ran:.1f} s, run all cells {ran:.1f} s; "
              f"errors: {ex.errors() or 'none'}")
        ex.observe()
        ex.settle()
        names = ["A2", "A3", "lambda_x"]
        lat, lost = [], 0
        for i in range(args.moves):
            name = names[i % 3]
            key = "ArrowRight" if (i // 3) % 2 == 0 else "ArrowLeft"
            ms = ex.press(name, key)
            ex.settle()
            if ms is None:
                lost += 1
            else:
                lat.append(ms)
        if args.screenshot:
            args.screenshot.parent.mkdir(parents=True, exist_ok=True)
            ex.screenshot(args.screenshot)
        b = ex.burst("A2")
        load = " ".join(f"{x:.2f}" for x in os.getloadavg())
        print(f"load average {load}")
        if lat:
            q = statistics.quantiles(lat, n=4) if len(lat) > 1 else [lat[0]] * 3
            print(f"moves: {len(lat)} redrawn, {lost} without a redraw in 10 s; press-to-redraw median "
                  f"{statistics.median(lat):.0f} ms (quartiles {q[0]:.0f} / {q[2]:.0f}, range {min(lat):.0f} "
                  f"- {max(lat):.0f} ms)")
            print("  each (ms): " + " ".join(f"{x:.0f}" for x in lat))
        else:
            print(f"moves: none redrawn ({lost} presses)")
        after = "nothing after it" if b["after_last_ms"] is None else f"{b['after_last_ms']:.0f} ms after it"
        print(f"burst: {b['presses']} presses 60 ms apart, {b['redraws']} pictures drawn, last picture {after}; "
              f"slider ends at A2 = {b['value']}, readout ends on it: {ends_on(b['text'], 'A2', b['value'])}")
    timing = [line for line in b["text"].splitlines() if line.startswith("update:")]
    if timing:
        print(f"last update, as the notebook reports it: {timing[-1][len('update: '):]}")


if __name__ == "__main__":
    main()
