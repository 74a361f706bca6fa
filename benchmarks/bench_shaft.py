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

Where ROSS (``ross-rotordynamics``, the ``peer`` extra) is importable, the same 100-station shaft is also
built there (Euler-Bernoulli elements without shear, rotary inertia or the sections' gyroscopic matrix,
as ours; consistent masses) and timed once, in the same process: ``Rotor.run_critical_speed`` (its
Newton iteration on ``run_modal``, ``rtol=1e-8`` for digits comparable to ours) for the critical speeds
below 3000 rad/s, and one ``run_modal`` at rest for scale, against ours for both whirls
(forward and backward); the largest relative difference of each of our critical speeds from the
nearest of ROSS's is printed with them.  ``--no-ross`` skips it (it takes minutes: ROSS computes every
mode shape at each step).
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
    ap.add_argument("--no-ross", action="store_true", help="do not time ROSS even where it is installed")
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
    if not args.no_ross:
        return against_ross(args.repeats)
    return 0


def ross_rotor(rs, s: Shaft):
    """The same shaft in ROSS: matched physics (module docstring)."""
    mat = rs.Material(name="bench_steel", rho=s.sections[0].density, E=s.sections[0].youngs_modulus, Poisson=0.3)
    elements = [rs.ShaftElement(L=x.length, idl=x.inner_diameter, odl=x.outer_diameter, material=mat,
                                shear_effects=False, rotary_inertia=False, gyroscopic=False) for x in s.sections]
    disks = [rs.DiskElement(n=d.station, m=d.mass, Id=d.diametral_inertia, Ip=d.polar_inertia) for d in s.discs]
    bearings = [rs.BearingElement(n=b.station, kxx=b.kxx, kyy=b.kyy, cxx=0.0) for b in s.bearings]
    return rs.Rotor(elements, disks, bearings)


def against_ross(repeats: int, n: int = 100) -> int:
    """Critical speeds of the ``n``-section shaft: ours (both whirls) against ROSS's ``run_critical_speed``."""
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import ross as rs
    except ImportError:
        print("ROSS is not installed (pip install -e '.[peer]'): no ROSS timing")
        return 0
    s = shaft(n)
    rotor = ross_rotor(rs, s)
    ev = np.linalg.eigvals(rotor.A(0.0))
    k = int(np.count_nonzero((ev.imag > 1e-6) & (ev.imag <= TOP)))    # every mode below TOP, lateral or not
    ours = lambda: np.concatenate([critical_speeds(s, TOP, whirl=w).speeds for w in ("forward", "backward")])  # noqa: E731
    tc = []
    for _ in range(repeats):
        t = time.perf_counter()
        a = ours()
        tc.append(time.perf_counter() - t)
    t = time.perf_counter()
    rotor.run_modal(0.0, num_modes=2 * k, sparse=False)
    t_modal = time.perf_counter() - t
    t = time.perf_counter()
    res = rotor.run_critical_speed(num_modes=2 * k, rtol=1e-8)
    t_ross = time.perf_counter() - t
    theirs = np.asarray(res.wd())
    diff = max(float(np.min(np.abs(theirs / w - 1))) for w in a)
    c = statistics.median(tc) * 1e3
    print(f"ROSS {rs.__version__}, {n + 1} stations ({rotor.ndof} degrees of freedom), critical speeds below {TOP:g} "
          f"rad/s, both whirls:")
    print(f"  coleman (Prohl, forward and backward) {c:10.1f} ms, {a.size} critical speeds")
    print(f"  ROSS run_critical_speed              {t_ross * 1e3:10.1f} ms (one run), ratio coleman / ROSS "
          f"{c / (t_ross * 1e3):.2e}")
    print(f"  ROSS run_modal at rest (one speed)   {t_modal * 1e3:10.1f} ms, ratio {c / (t_modal * 1e3):.2e}")
    print(f"  largest relative difference from the nearest ROSS critical speed {diff:.1e} "
          "(lumped against consistent mass)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
