"""Benchmark: one exact analysis, :func:`coleman.stability`, against a plain numpy/scipy peer (issue 13).

The peer is what a numpy-savvy engineer would write, and uses no coleman
code: the first-order state matrices of the multiblade equations in
``[x, y, S, C]`` (docs/theory.md, "The characteristic determinant (eq. 31)";
the ``M``, ``C``, ``K`` of ``benchmarks/bench_batch.py``), for three blades,
built for all 301 speeds of ``omega`` in ``[0, 3]`` at once, batched
``numpy.linalg.eigvals``, the growth rate ``max Re(lambda)`` (per ``w_r``),
then ``scipy.optimize.brentq`` on the growth rate at each sign change of the
grid.  ``s = inf`` (rigid in ``y``) drops ``y``, a 6x6 state matrix.

Cases (the table of issue 13), all ``worked_example(blades=3)`` with
``omega_max = 3``:

* ``s=1``: undamped;
* ``s=0.5 damped``: ``lambda_x = lambda_y = 0.04``, ``lambda_beta = 0.02``;
* ``s=inf damped``: ``lambda_x = lambda_beta = 0.03``;
* ``s=0.5 undamped`` (not timed in the issue): shows a range the peer's grid
  misses, the narrow stable window at ``omega^2 = 2.2113 .. 2.2145``.

Both run in this process, after a warm-up, ``--repeats`` times each,
alternating; the medians of ``time.perf_counter`` are printed with their
ratio ``coleman / peer`` (below 1: coleman is faster).  ``+whirl`` times
``stability(...).whirl`` too: the whirl-speed branches, which a result tracks
on first use (plots, ``--json`` with them), and which the peer does not
compute.  The answers are
compared end by end: where both find a range end (the start or the end of
an unstable range) the two must agree to ``--tol`` (default 1e-8); ends that
only coleman finds are listed as missed by the peer (a missed stable window
is an end and the next start), and ends only the peer finds are an error, as
is a disagreement (exit status 1).
Run with one BLAS thread: ``OPENBLAS_NUM_THREADS=1 python
benchmarks/bench_single.py``.  The load average is printed: on a shared
machine the ratio (same process, same moment) means more than the times.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time

import numpy as np
from scipy.optimize import brentq

from coleman import stability
from coleman.models import worked_example

#: The rotor of the report's worked example (docs/theory.md, "Check values"), typed here for the peer.
WORKED = dict(A1=0.07, A2=0.22, A3=0.1, s=1.0, mu=1.0, lambda_x=0.0, lambda_y=0.0, lambda_beta=0.0,
              lambda_a=0.0)

CASES = {
    "s=1": dict(),
    "s=0.5 damped": dict(s=0.5, lambda_x=0.04, lambda_y=0.04, lambda_beta=0.02),
    "s=inf damped": dict(s=math.inf, lambda_x=0.03, lambda_beta=0.03),
    "s=0.5 undamped": dict(s=0.5),
}

#: Growth rate (per w_r) above which the peer calls a speed unstable: above the eigvals noise of
#: an undamped rotor (~1e-15), far below any growth that matters.
PEER_GROWTH_TOL = 1e-10


def growth(p: dict, om) -> np.ndarray:
    """``max Re(lambda)`` (per ``w_r``) of the 3-blade multiblade state matrices, shape ``(P, S)``.

    Parameters ``p`` are scalars or arrays of shape ``(P,)``, speeds ``om`` of
    shape ``(S,)``.  Coordinates ``[x, y, S, C]`` (hub and the lag's sine and
    cosine multiblade components), ``M q'' + C q' + K q = 0`` (docs/theory.md,
    eq. 31, in the fixed frame); ``s = inf`` (all rows) removes ``y``.
    """
    om = np.atleast_1d(np.asarray(om, dtype=float))
    P = max(np.size(v) for v in p.values())
    get = lambda k: np.broadcast_to(np.asarray(p[k], dtype=float).reshape(-1, 1), (P, om.size))  # noqa: E731
    w = np.broadcast_to(om, (P, om.size))
    A3, mu, s, lx, ly, lb, la = (get(k) for k in ("A3", "mu", "s", "lambda_x", "lambda_y", "lambda_beta",
                                                   "lambda_a"))
    rigid_y = bool(np.all(np.isinf(s)))
    if not rigid_y and np.any(np.isinf(s)):
        raise ValueError("s = inf must hold for all rows or none")
    nu2 = get("A2") + get("A1") * w**2
    shape = (P, om.size, 4, 4)
    M, C, K = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    M[..., 0, 0], M[..., 0, 2], M[..., 1, 1], M[..., 1, 3] = 1, -1, mu, 1
    M[..., 2, 0], M[..., 2, 2], M[..., 3, 1], M[..., 3, 3] = -A3, 1, A3, 1
    C[..., 0, 0], C[..., 1, 1] = lx + la, mu * ly + la
    C[..., 2, 2], C[..., 2, 3], C[..., 3, 2], C[..., 3, 3] = lb, -2 * w, 2 * w, lb
    K[..., 0, 0], K[..., 0, 1], K[..., 1, 0], K[..., 1, 1] = 1, la * w, -la * w, 0.0 if rigid_y else s
    K[..., 2, 2], K[..., 2, 3], K[..., 3, 2], K[..., 3, 3] = nu2 - w**2, -lb * w, lb * w, nu2 - w**2
    if rigid_y:  # y = 0: drop its row and column
        keep = [0, 2, 3]
        M, C, K = (X[..., keep, :][..., keep] for X in (M, C, K))
    d = M.shape[-1]
    Mi = np.linalg.inv(M)
    A = np.zeros((P, om.size, 2 * d, 2 * d))
    A[..., :d, d:] = np.eye(d)
    A[..., d:, :d] = -Mi @ K
    A[..., d:, d:] = -Mi @ C
    return np.max(np.linalg.eigvals(A).real, axis=-1)


def peer_growth(p: dict, om) -> np.ndarray:
    """Growth rate of one rotor at each speed in ``om``."""
    return growth(p, om)[0]


def peer(p: dict, omega_max: float = 3.0, points: int = 301) -> list[tuple[float, float]]:
    """The peer's unstable ranges ``(start, end)``: a grid scan, then brentq at each sign change."""
    om = np.linspace(0.0, omega_max, points)
    f = peer_growth(p, om) - PEER_GROWTH_TOL
    g = lambda w: peer_growth(p, w)[0] - PEER_GROWTH_TOL  # noqa: E731
    ends = [brentq(g, om[i], om[i + 1], xtol=1e-13) for i in np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:]))]
    bounds = ([om[0]] if f[0] > 0 else []) + ends + ([om[-1]] if f[-1] > 0 else [])
    return list(zip(bounds[::2], bounds[1::2]))


def coleman_ranges(rotor) -> list[tuple[float, float]]:
    return [(r.start.omega, r.end.omega) for r in stability(rotor, omega_max=3.0).unstable_ranges]


def compare(ours: list, theirs: list) -> tuple[float, list, list]:
    """Compare range ends one by one: each end of the peer's must be an end of coleman's of the same kind.

    Returns the largest difference over matched ends, coleman's ends the peer
    misses (``("start"|"end", omega)``) and the peer's ends coleman lacks.  A
    peer range spanning two of coleman's has missed the stable window between
    them (its end and the next start).
    """
    mine = [("start", a) for a, _ in ours] + [("end", b) for _, b in ours]
    worst, extra = 0.0, []
    for kind, w in [("start", a) for a, _ in theirs] + [("end", b) for _, b in theirs]:
        match = min((m for m in mine if m[0] == kind), key=lambda m: abs(m[1] - w), default=None)
        if match is None or abs(match[1] - w) > 0.02:
            extra.append((kind, w))
            continue
        mine.remove(match)
        worst = max(worst, abs(match[1] - w))
    return worst, sorted(mine, key=lambda m: m[1]), extra


def medians(fns: list, repeats: int) -> list[float]:
    """Median seconds of each function over ``repeats`` interleaved runs, after one warm-up call each."""
    for fn in fns:  # warm-up: imports, caches
        fn()
    times = [[] for _ in fns]
    for _ in range(repeats):
        for t, fn in zip(times, fns):
            t0 = time.perf_counter()
            fn()
            t.append(time.perf_counter() - t0)
    return [statistics.median(t) for t in times]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15, help="timed runs of each (default 15)")
    ap.add_argument("--tol", type=float, default=1e-8, help="agreement of range ends (default 1e-8)")
    args = ap.parse_args()
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; medians of {args.repeats} runs "
          f"(perf_counter, after a warm-up); peer: 301-point eigvals scan + brentq")
    print(f"{'case':16s} {'coleman':>9s} {'peer':>9s} {'ratio':>6s} {'+whirl':>9s} {'ratio':>6s} "
          f"{'max |d end|':>11s}  ranges")
    bad = False
    for name, changes in CASES.items():
        rotor = worked_example(blades=3, **changes)
        p = {**WORKED, **changes}
        t_c, t_p, t_w = medians([lambda: coleman_ranges(rotor), lambda: peer(p),
                                 lambda: stability(rotor, omega_max=3.0).whirl], args.repeats)
        ours, theirs = coleman_ranges(rotor), peer(p)
        worst, missed, extra = compare(ours, theirs)
        note = f"{len(ours)} coleman, {len(theirs)} peer"
        if missed:
            note += "; peer misses " + ", ".join(f"{k} {w:.6f} (omega^2 {w * w:.4f})" for k, w in missed)
        if extra:
            note += "; ONLY THE PEER has " + ", ".join(f"{k} {w:.6f}" for k, w in extra)
        if extra or worst > args.tol:
            bad = True
            note += " DISAGREE"
        print(f"{name:16s} {t_c * 1e3:7.2f}ms {t_p * 1e3:7.2f}ms {t_c / t_p:6.2f} {t_w * 1e3:7.2f}ms "
              f"{t_w / t_p:6.2f} {worst:11.1e}  {note}")
    print("ratio = coleman / peer (below 1: coleman faster); +whirl: stability() with its whirl-speed branches "
          "(tracked on first use, for plots; the peer has none); max |d end|: largest difference of the range "
          "ends (omega/w_r) over the ends both find")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
