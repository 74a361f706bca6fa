"""Benchmark: Floquet exponents, project path against ``solve_ivp`` (RK45) on the monodromy matrix.

Project path: :func:`coleman.floquet.floquet_exponents` with ``method="auto"``
-- the rotating-frame eigenproblem on an isotropic pylon, otherwise the
sixth-order Magnus monodromy matrix (batched Pade exponentials), each with
the energy-based branch resolution included in the time.

Baseline: ``scipy.integrate.solve_ivp(method="RK45", rtol=1e-10, atol=1e-12)``
integrating ``Phi' = A(t) Phi`` (all columns at once, flattened) over one
period, then the eigenvalues of ``Phi(T)``, ``lambda = log(mu) / T``.

Accuracy: both are compared with a reference (DOP853, ``rtol = 1e-13``) on the
largest growth rate; the table prints both errors so that "equal accuracy" can
be checked, and the project path's error is required to be no worse than the
baseline's.

Run: ``python benchmarks/bench_floquet.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import replace

import numpy as np
from scipy.integrate import solve_ivp

from coleman.floquet import floquet_exponents
from coleman.floquet.monodromy import state_matrix
from coleman.models import hammond_1974, one_damper_inoperative, two_blade_anisotropic


def cases():
    return [
        ("Hammond, one damper inop., 26 rad/s", hammond_1974(0), 26.0),
        ("Hammond, one damper inop., 12 rad/s", hammond_1974(0), 12.0),
        ("3 blades, one damper inop., 28 rad/s", one_damper_inoperative(3), 28.0),
        ("5 blades, one damper inop., 28 rad/s", one_damper_inoperative(5), 28.0),
        ("2 blades, anisotropic (s=2), omega=1.6", two_blade_anisotropic(lambda_beta=0.02, lambda_x=0.02), 1.6),
        ("Hammond on an isotropic pylon, one inop.", replace(hammond_1974(0), pylon_mass_y=8026.6,
                                                             damping_y=51_078.7), 26.0),
    ]


def ivp_growth(rotor, omega: float, method: str, rtol: float, atol: float) -> float:
    T = 2 * math.pi / omega
    D = 2 * rotor.dof
    sol = solve_ivp(lambda t, y: (state_matrix(rotor, t, omega) @ y.reshape(D, D)).ravel(), (0.0, T),
                    np.eye(D).ravel(), method=method, rtol=rtol, atol=atol)
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(D, D))
    return float(np.max(np.log(np.abs(mu)) / T))


def best_time(f, repeat: int) -> tuple[float, float]:
    times, value = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        value = f()
        times.append(time.perf_counter() - t0)
    return min(times), value


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3, help="timing repeats (best is kept)")
    args = ap.parse_args(argv)
    floquet_exponents(hammond_1974(0), 20.0)          # warm up imports
    print(f"{'case':42s} {'project':>10s} {'RK45':>10s} {'ratio':>7s} {'err project':>12s} {'err RK45':>10s}")
    ratios = []
    ok = True
    for name, rotor, om in cases():
        ref = ivp_growth(rotor, om, "DOP853", 1e-13, 1e-15)
        scale = rotor.reference_frequency
        tp, gp = best_time(lambda: floquet_exponents(rotor, om).max_growth, args.repeat)
        tb, gb = best_time(lambda: ivp_growth(rotor, om, "RK45", 1e-10, 1e-12), 1)
        ep, eb = abs(gp - ref) / scale, abs(gb - ref) / scale
        ok &= ep <= max(eb, 1e-11)
        ratios.append(tb / tp)
        print(f"{name:42s} {tp * 1e3:8.1f}ms {tb * 1e3:8.0f}ms {tb / tp:7.0f} {ep:12.1e} {eb:10.1e}")
    print(f"ratio RK45 / project: min {min(ratios):.0f}, geometric mean {math.exp(np.mean(np.log(ratios))):.0f} "
          f"(errors are |growth - reference| / w_r; reference DOP853 rtol 1e-13)")
    print("project error <= RK45 error on every case:", ok)
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
