"""Benchmark: a drillstring map (speed x pull-out speed) against a plain ``solve_ivp`` loop (issue 16).

Both integrate the same BHA model (docs/drillstring.md, eqs. B3-B8, rigid drill pipe: the surface speed and
the pull-out speed prescribed) at every point of a ``--speeds`` x ``--pulls`` grid (default 20 x 10 = 200
points) of the example rig with ten times its unbalance (stabilizer impacts near the critical):

* coleman: :func:`coleman.drillstring.simulate_batch` (Dormand-Prince 5(4) with a step size per run), both
  engines: the numba-compiled kernel (the ``fast`` extra; its compile time, or the load from numba's cache,
  is measured on a one-point warm-up and printed apart, not in the map's time) and the numpy path (all points
  together, vectorised over the runs);
* the peer a capable user would write: a loop over the points, each ``scipy.integrate.solve_ivp`` (``RK45``,
  the same Dormand-Prince pair, the same ``rtol``/``atol``) with a right-hand side in plain Python
  (``math``), written here from the equations with no coleman code, the squared acceleration integrated as an
  extra state over the window (two legs, so that the window starts exactly).

Same process, one after the other; printed: the times, the ratios against the loop (goal >= 20), and the
largest relative differences of the RMS accelerations (all at ``rtol``; a reference at ``rtol / 1000`` on a
few points shows each one's own error).  ``python benchmarks/bench_drillstring.py [--speeds 20 --pulls 10]``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# The rig (coleman/examples/drillstring_backreaming.toml, rigid pipe) with ten times its unbalance (stabilizer
# impacts near the critical, no wall contact), SI units.
RIG = dict(length=0.73, outer_diameter=0.012, stabilizer_diameter=0.019, borehole_diameter=0.021,
           eccentricity=0.2e-3, youngs_modulus=2.1e11, density=7850.0, wall_stiffness=2.7e5, wall_damping=5.0,
           wall_friction=0.2, stabilizer_friction=0.13, fluid_density=1070.0, drag=3.0, linear_damping=4.0,
           support_stiffness=2.68e4)
TRANSIENT, WINDOW = 100.0, 100.0


def groups(p: dict, speed: float, pull: float) -> tuple:
    """The nondimensional groups, computed here from the physical values (no coleman code)."""
    area = math.pi * p["outer_diameter"] ** 2 / 4
    m = 0.5 * p["density"] * area * p["length"]
    k = math.pi**4 * p["youngs_modulus"] * math.pi * p["outer_diameter"] ** 4 / 64 / (2 * p["length"] ** 3)
    dh, dc = p["borehole_diameter"], p["outer_diameter"]
    mf = 0.5 * p["fluid_density"] * area * p["length"] * (dh**2 + dc**2) / (dh**2 - dc**2)
    M = m + mf
    w = math.sqrt(k / M)
    c = 0.5 * (dh - dc)
    return (speed / w, m * p["eccentricity"] / (M * c), 0.5 * (dh - p["stabilizer_diameter"]) / c,
            p["support_stiffness"] / k, p["wall_stiffness"] / k, p["wall_damping"] / (M * w), p["drag"] * c / M,
            p["linear_damping"] / (M * w), p["stabilizer_friction"],
            p["wall_friction"], 0.5 * p["stabilizer_diameter"] / c, 0.5 * dc / c, pull / (w * c))


def peer_rhs(t, y, eta, eps, zs, k0, nu, cw, xi, z2, mus, muc, rs, rc, v):
    """Plain-Python right-hand side: rigid pipe, state y1, y2, u1, u2, int a1^2."""
    y1, y2, u1, u2, _ = y
    phi = eta * t
    d = math.hypot(y1, y2)
    cross = y1 * u2 - y2 * u1
    dd = (y1 * u1 + y2 * u2) / d
    ns = d - zs if d > zs else 0.0
    sts = zs * cross / (d * d) + rs * eta
    gs = mus * ns / math.sqrt(sts * sts + v * v + 1e-6)
    p = d - 1.0
    nw = max(nu * p + cw * dd * min(p / 1e-3, 1.0), 0.0) if p > 0 else 0.0
    stw = cross / d + rc * eta
    gw = muc * nw / math.sqrt(stw * stw + v * v + 1e-6)
    damp = z2 + xi * math.hypot(u1, u2)
    ft = -gs * sts * zs / d - gw * stw
    nr = ns + nw + k0 * d
    a1 = -damp * u1 - nr * y1 / d - ft * y2 / d + eps * eta * eta * math.cos(phi)
    a2 = -damp * u2 - nr * y2 / d + ft * y1 / d + eps * eta * eta * math.sin(phi)
    return [u1, u2, a1, a2, a1 * a1]


def peer_map(points, rtol, atol) -> np.ndarray:
    out = []
    for speed, pull in points:
        g = groups(RIG, speed, pull)
        eta, eps = g[0], g[1]
        z = eps * eta**2 / (g[3] - eta**2 + 1j * (g[7] + 0.05) * eta)
        z *= min(1.0, 0.9 / abs(z))
        y0 = [z.real, z.imag, -eta * z.imag, eta * z.real, 0.0]
        a = solve_ivp(peer_rhs, (0.0, TRANSIENT), y0, method="RK45", rtol=rtol, atol=atol, args=g,
                      first_step=0.02 / max(1.0, eta))
        y1 = list(a.y[:, -1])
        y1[4] = 0.0
        b = solve_ivp(peer_rhs, (TRANSIENT, TRANSIENT + WINDOW), y1, method="RK45", rtol=rtol, atol=atol, args=g)
        out.append(math.sqrt(b.y[4, -1] / WINDOW))
    return np.array(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=20)
    ap.add_argument("--pulls", type=int, default=10)
    ap.add_argument("--rtol", type=float, default=1e-7)
    ap.add_argument("--atol", type=float, default=1e-9)
    a = ap.parse_args()
    from coleman.drillstring import Drillstring, Settings, simulate_batch
    from coleman.drillstring.simulation import resolve_engine

    model = Drillstring(**RIG)
    rpm = np.linspace(600.0, 3200.0, a.speeds)
    pull = np.linspace(0.0, 0.5, a.pulls)
    R, V = np.meshgrid(rpm * math.pi / 30, pull, indexing="ij")
    points = list(zip(R.ravel(), V.ravel()))
    s = Settings(transient=TRANSIENT, window=WINDOW, rtol=a.rtol, atol=a.atol)
    fast = resolve_engine("auto") == "numba"
    if fast:
        t0 = time.perf_counter()
        simulate_batch(model, R.ravel()[:1], V.ravel()[:1], settings=s, engine="numba")
        t_compile = time.perf_counter() - t0
        t0 = time.perf_counter()
        ours_nb = simulate_batch(model, R.ravel(), V.ravel(), settings=s, engine="numba")
        t_nb = time.perf_counter() - t0
    t0 = time.perf_counter()
    ours = simulate_batch(model, R.ravel(), V.ravel(), settings=s, engine="numpy")
    t_ours = time.perf_counter() - t0
    t0 = time.perf_counter()
    theirs = peer_map(points, a.rtol, a.atol)
    t_peer = time.perf_counter() - t0
    rel = np.abs(ours.acceleration_rms - theirs) / np.abs(theirs)
    few = slice(None, None, max(1, len(points) // 5))
    ref = simulate_batch(model, R.ravel()[few], V.ravel()[few],
                         settings=Settings(transient=TRANSIENT, window=WINDOW, rtol=a.rtol / 1000, atol=a.atol / 1000))
    err_ours = np.max(np.abs(ours.acceleration_rms[few] - ref.acceleration_rms) / ref.acceleration_rms)
    err_peer = np.max(np.abs(theirs[few] - ref.acceleration_rms) / ref.acceleration_rms)
    classes = {c: int(n) for c, n in zip(*np.unique(ours.whirl, return_counts=True))}
    print(f"drillstring map: {len(points)} points ({a.speeds} speeds {rpm[0]:g}..{rpm[-1]:g} rpm x {a.pulls} pull-out "
          f"speeds {pull[0]:g}..{pull[-1]:g} m/s), tau {TRANSIENT:g} + {WINDOW:g}, rtol {a.rtol:g}, atol {a.atol:g}")
    print(f"  whirl classes: {classes}")
    if fast:
        print(f"  coleman simulate_batch, numba kernel:  {t_nb:8.2f} s  ({int(ours_nb.steps.sum())} steps; "
              f"compile or cache load {t_compile:.2f} s, not counted)")
    else:
        print("  coleman simulate_batch, numba kernel:  not run (numba is not installed: pip install 'coleman[fast]')")
    print(f"  coleman simulate_batch, numpy:         {t_ours:8.2f} s  ({int(ours.steps.sum())} steps)")
    print(f"  solve_ivp loop, plain Python RHS:       {t_peer:8.2f} s")
    if fast:
        print(f"  ratio numba kernel: {t_peer / t_nb:.1f}x (goal >= 20x)")
    print(f"  ratio numpy path:   {t_peer / t_ours:.1f}x")
    print(f"  RMS acceleration, largest relative difference numpy vs loop: {rel.max():.2e} "
          f"(median {np.median(rel):.1e})")
    if fast:
        rel_nb = np.abs(ours_nb.acceleration_rms - theirs) / np.abs(theirs)
        rel_nn = np.abs(ours_nb.acceleration_rms - ours.acceleration_rms) / np.abs(ours.acceleration_rms)
        same = ours_nb.steps == ours.steps
        print(f"  RMS acceleration, numba vs loop: {rel_nb.max():.2e}; numba vs numpy: {rel_nn.max():.2e} "
              f"({int(same.sum())} of {same.size} runs with the same steps: {rel_nn[same].max():.1e})")
    print(f"  against rtol/1000 on {ref.speed.size} points: coleman {err_ours:.1e}, loop {err_peer:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
