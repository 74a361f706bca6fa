"""Benchmark: :func:`coleman.core.batch.stability` (the default Bairstow path) and :func:`coleman.core.batch.verdicts`
(Routh-Hurwitz, no roots) against (a) the single-rotor API in a loop over points and (b) batched
``numpy.linalg.eigvals`` on the first-order state matrices; also the old companion-eigenvalue path
(``method="eigvals"``).

Cases (random rotors, ``R`` rotors x ``S`` speeds):

* ``aniso-damped``: ``n = 4``, anisotropic pylon, damped (eq. 31, degree 8);
* ``aniso-undamped``: the same without damping;
* ``iso-damped``: isotropic pylon (eq. 32, degree 4 complex; degree 8 real with its conjugate).

(a) calls :func:`coleman.core.critical.growth_rate` once per rotor-speed point (a
subset of points, the rate extrapolated).  (b) builds the 8x8 real state
matrix of the multiblade equations ``[x, y, S, C]`` for every point
(vectorised) and takes ``max Re(lambda)``; it also serves as an accuracy check
(``max |difference|`` printed, damped cases).  Times are CPU seconds of this
process (``time.process_time``), so run with one BLAS thread:
``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_batch.py``.  The load average
is printed: on a shared machine the ratios (same process, same moment) are
more meaningful than the absolute rates.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from coleman import CharacteristicPolynomial, Rotor
from coleman.core.batch import as_batch, stability, verdicts
from coleman.core.engine import ENGINES, resolve_engine
from coleman.core.verdict import growth_rate


def rotors(case: str, R: int, rng) -> dict:
    p = {"A1": rng.uniform(0.0, 0.3, R), "A2": rng.uniform(0.0, 1.0, R), "A3": rng.uniform(0.01, 0.2, R),
         "blades": np.full(R, 4)}
    if case.startswith("aniso"):
        p.update(s=rng.uniform(0.3, 3.0, R), mu=rng.uniform(0.8, 1.6, R))
    if case.endswith("-damped"):
        lx = rng.uniform(0.0, 0.1, R)
        p.update(lambda_x=lx, lambda_y=lx if case.startswith("iso") else rng.uniform(0.0, 0.1, R),
                 lambda_beta=rng.uniform(0.0, 0.2, R))
    return p


def state_growth(p: dict, om: np.ndarray) -> np.ndarray:
    """Baseline (b): ``max Re`` of the eigenvalues of the 8x8 state matrices, all points at once."""
    b = as_batch(p)
    R, S = len(b), om.size
    w = np.broadcast_to(om, (R, S))
    get = lambda v: np.broadcast_to(v[:, None], (R, S))  # noqa: E731
    A3, mu, s = get(b.A3), get(b.mu), get(b.s)
    nu2 = get(b.A2) + get(b.A1) * w**2
    la, lb = get(b.lambda_a), get(b.lambda_beta)
    M = np.zeros((R, S, 4, 4))
    M[..., 0, 0], M[..., 0, 2], M[..., 1, 1], M[..., 1, 3] = 1, -1, mu, 1
    M[..., 2, 0], M[..., 2, 2], M[..., 3, 1], M[..., 3, 3] = -A3, 1, A3, 1
    C = np.zeros((R, S, 4, 4))
    C[..., 0, 0], C[..., 1, 1] = get(b.lambda_x) + la, mu * get(b.lambda_y) + la
    C[..., 2, 2], C[..., 2, 3], C[..., 3, 2], C[..., 3, 3] = lb, -2 * w, 2 * w, lb
    K = np.zeros((R, S, 4, 4))
    K[..., 0, 0], K[..., 0, 1], K[..., 1, 0], K[..., 1, 1] = 1, la * w, -la * w, s
    K[..., 2, 2], K[..., 2, 3], K[..., 3, 2], K[..., 3, 3] = nu2 - w**2, -lb * w, lb * w, nu2 - w**2
    Mi = np.linalg.inv(M)
    A = np.zeros((R, S, 8, 8))
    A[..., :4, 4:] = np.eye(4)
    A[..., 4:, :4] = -Mi @ K
    A[..., 4:, 4:] = -Mi @ C
    return np.max(np.linalg.eigvals(A).real, axis=-1)


def _time(fn, repeats: int = 1):
    """The result of ``fn()`` and the median CPU time of ``repeats`` calls."""
    times = []
    for _ in range(repeats):
        t = time.process_time()
        out = fn()
        times.append(time.process_time() - t)
    return out, statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotors", type=int, default=2000)
    ap.add_argument("--speeds", type=int, default=50)
    ap.add_argument("--loop-points", type=int, default=2000, help="points timed for baseline (a)")
    ap.add_argument("--repeats", type=int, default=3, help="calls per timing but (a)'s (their median)")
    ap.add_argument("--engine", choices=ENGINES, default="auto",
                    help="who runs the Bairstow march (numba: the 'fast' extra; numpy: the reference)")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    om = np.linspace(0.0, 3.0, args.speeds)
    engine = resolve_engine(args.engine, "COLEMAN_ROOTS_ENGINE")
    for case in ("aniso-damped", "aniso-undamped", "iso-damped"):  # warm-up (numba: loads the compiled code)
        stability(rotors(case, 8, np.random.default_rng(1)), om[:5], engine=engine)
    N = args.rotors * args.speeds
    print(f"{args.rotors} rotors x {args.speeds} speeds = {N} points per case; Bairstow march by {engine}; "
          f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; rates in points per CPU second")
    print(f"{'case':15s} {'bairstow':>9s} {'verdicts':>9s} {'eigvals':>9s} {'(a) loop':>9s} {'(b) state':>9s}"
          f" {'B/(a)':>6s} {'B/(b)':>6s} {'V/(a)':>6s} {'V/(b)':>6s} {'|B-eig|':>8s} {'|B-(b)|':>8s} {'verdict':>7s}"
          f" {'eig %':>6s} {'aberth %':>8s}")
    for case in ("aniso-damped", "aniso-undamped", "iso-damped"):
        p = rotors(case, args.rotors, rng)
        res, t_b = _time(lambda: stability(p, om, engine=engine), args.repeats)
        unst, t_v = _time(lambda: verdicts(p, om), args.repeats)
        old, t_e = _time(lambda: stability(p, om, method="eigvals"), args.repeats)
        b = as_batch(p)
        n_loop = max(1, args.loop_points // args.speeds)
        loop, t_a = _time(lambda: np.array([[growth_rate(CharacteristicPolynomial(Rotor(**b.row(i))), w)[0]
                                             for w in om] for i in range(n_loop)]))
        t_a *= N / (n_loop * args.speeds)
        assert np.max(np.abs(loop - old.growth[:n_loop])[:, om > 0]) <= 1e-12  # same arithmetic, to rounding
        g_state, t_s = _time(lambda: state_growth(p, om), args.repeats)
        err_b = np.max(np.abs(res.growth - old.growth)[:, om > 0])  # omega = 0: double roots, ~1e-11 either way
        err_s = np.max(np.abs(g_state - res.growth)) if case.endswith("-damped") else float("nan")
        same = "same" if np.array_equal(unst, res.unstable) and np.array_equal(unst, old.unstable) else "DIFFER"
        print(f"{case:15s} {N / t_b:9.3g} {N / t_v:9.3g} {N / t_e:9.3g} {N / t_a:9.3g} {N / t_s:9.3g}"
              f" {t_a / t_b:6.0f} {t_s / t_b:6.1f} {t_a / t_v:6.0f} {t_s / t_v:6.1f} {err_b:8.1e} {err_s:8.1e}"
              f" {same:>7s} {100 * res.solved_by['eigenvalues'] / N:6.2f} {100 * res.solved_by['aberth'] / N:8.2f}")
    print("B = stability (Bairstow growth rates), V = verdicts (Routh-Hurwitz); ratios are speed-ups over each "
          "baseline; |B-eig|: largest growth difference from method='eigvals' (omega > 0); |B-(b)|: from the "
          "state matrices (damped cases; undamped double roots are accurate to ~1e-8 in any method); verdict: "
          "stability, verdicts and method='eigvals' agree at every point; eig %: points solved by companion "
          "eigenvalues (the fallbacks; with numpy also each rotor's first speed), aberth %: points solved by the "
          "Aberth-Ehrlich method (after Bairstow's failed; with numba also each rotor's first speed); times: "
          "medians of --repeats calls but (a)'s")


if __name__ == "__main__":
    main()
