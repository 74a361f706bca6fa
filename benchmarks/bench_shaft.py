"""Benchmark: shaft critical speeds by Prohl's transfer matrices against a dense eigensolution (issue 15).

Both solve the same lumped model (massless Euler-Bernoulli sections, section masses at the stations,
discs, flexible bearings): :func:`coleman.shaft.critical_speeds` (transfer-matrix residual, roots
bracketed by the banded Sturm count and found by Brent's method) and the peer a capable user would
write, ``scipy.linalg.eigvals`` of the assembled ``K``, ``M`` (a generalized problem: stations without
a disc carry no rotary inertia, so ``M`` is singular).  A stepped shaft with two discs on two bearings,
``--stations`` 25, 100 and 400 sections by default; every critical speed below 3000 rad/s.

The medians of ``--repeats`` alternating runs are printed with the ratio ``coleman / peer`` and the
largest relative difference of the frequencies; the transfer-matrix cost should grow about linearly with
the stations, the dense solution's like their cube.
Run with one BLAS thread: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_shaft.py``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np
import scipy.linalg as sla

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from coleman.shaft import Bearing, Disc, Section, Shaft, critical_speeds  # noqa: E402
from coleman.shaft.lumped import plane_matrices  # noqa: E402

TOP = 3000.0


def shaft(n: int) -> Shaft:
    L = 1.5
    secs = [Section(L / n, 0.06 if n // 4 <= i < 3 * n // 4 else 0.045, 0.0) for i in range(n)]
    return Shaft(secs, discs=(Disc(n // 3, 25.0, 0.5, 0.3), Disc(2 * n // 3, 30.0, 0.6, 0.35)),
                 bearings=(Bearing(n // 10, 4e7), Bearing(n - n // 10, 4e7)))


def peer(s: Shaft) -> np.ndarray:
    K, M, _ = plane_matrices(s)
    lam = sla.eigvals(K, M)
    lam = lam[np.isfinite(lam)].real
    w = np.sqrt(lam[lam > 0])
    return np.sort(w[w < TOP])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stations", type=int, nargs="+", default=[25, 100, 400])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'stations':>8} {'coleman [ms]':>13} {'peer [ms]':>10} {'ratio':>7} {'roots':>6} {'max rel diff':>13}")
    for n in args.stations:
        s = shaft(n)
        critical_speeds(s, TOP)
        peer(s)
        tc, tp = [], []
        for _ in range(args.repeats):
            t = time.perf_counter()
            a = critical_speeds(s, TOP).speeds
            tc.append(time.perf_counter() - t)
            t = time.perf_counter()
            b = peer(s)
            tp.append(time.perf_counter() - t)
        if a.size != b.size:
            print(f"{n}: coleman found {a.size} roots, the peer {b.size}")
            return 1
        c, p = statistics.median(tc) * 1e3, statistics.median(tp) * 1e3
        print(f"{n + 1:>8} {c:>13.1f} {p:>10.1f} {c / p:>7.2f} {a.size:>6} {np.max(np.abs(a / b - 1)):>13.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
