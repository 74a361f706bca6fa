"""Benchmark: a full analysis with six airframe modes against the two-mode pylon analysis (issue 14).

Both are :func:`coleman.stability` with the same settings (``omega_max``, ``points``, ``tolerance="exact"``):

* **pylon**: the README's rotor (``coleman/examples/rotor.toml``: four blades on a pylon of
  ``m_x, m_y, K_x, K_y, B_x, B_y``), eq. 31, degree 8;
* **6 modes**: the same blades on an airframe given by six modes (two landing-gear
  translations, roll, pitch, two fuselage bending modes; docs/airframe_modes.md), degree 16,
  whose first two modes are the pylon's.

Two sets of dampers: the README's (the pylon rotor is stable, the six-mode one has a range) and
lighter ones (:data:`LIGHT`: unstable ranges on both sides).  Each rotor runs in this process,
after a warm-up, ``--repeats`` times, alternating; the medians of ``time.perf_counter`` and
their ratio ``6 modes / pylon`` are printed (the issue asks for at most 3).  Run with one BLAS
thread: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_airframe.py``.
The load average is printed: on a shared machine the ratio means more than the times.
Exit status 1 if a ratio exceeds ``--limit`` (default 3).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time

from coleman import stability
from coleman.rotor.airframe import AirframeMode, AirframeRotor
from coleman.rotor.physical import PhysicalRotor

BLADES = dict(blades=4, blade_mass=40.0, hinge_offset=0.3, blade_cg_offset=2.5, blade_radius_of_gyration=1.6,
              lag_damper=4067.5)
PYLON = dict(pylon_mass_x=2500.0, pylon_mass_y=3500.0, stiffness_x=420e3, stiffness_y=900e3, damping_x=1e4,
             damping_y=1.2e4)


#: Lighter dampers (lag damper, pylon/gear dampers): unstable ranges on both sides, so both analyses
#: refine range ends and maxima, not only the branches.
LIGHT = dict(lag_damper=600.0, damping_x=2e3, damping_y=2.4e3)


def rotors(light: bool = False):
    """The pylon rotor and the six-mode rotor, both nondimensional (``light``: the :data:`LIGHT` dampers)."""
    blades, pylon_kw = dict(BLADES), dict(PYLON)
    if light:
        blades["lag_damper"] = LIGHT["lag_damper"]
        pylon_kw.update(damping_x=LIGHT["damping_x"], damping_y=LIGHT["damping_y"])
    pylon = PhysicalRotor(**blades, **pylon_kw)
    bx, by = pylon_kw["damping_x"], pylon_kw["damping_y"]
    modes = (AirframeMode(math.sqrt(420e3 / 2500.0), 2500.0, damping=bx, hub_x=1.0, name="gear, fore-aft"),
             AirframeMode(math.sqrt(900e3 / 3500.0), 3500.0, damping=by, hub_y=1.0, name="gear, lateral"),
             AirframeMode(2 * math.pi * 2.6, 9000.0, damping_ratio=0.04, hub_roll=1.0, hub_height=2.1, name="roll"),
             AirframeMode(2 * math.pi * 3.1, 26000.0, damping_ratio=0.05, hub_pitch=1.0, hub_height=2.3,
                          name="pitch"),
             AirframeMode(2 * math.pi * 4.6, 1400.0, damping_ratio=0.02, hub_x=0.1, hub_y=0.8,
                          name="fuselage, lateral bending"),
             AirframeMode(2 * math.pi * 6.2, 1100.0, damping_ratio=0.02, hub_x=0.7, hub_y=-0.1,
                          name="fuselage, vertical bending (tail)"))
    airframe = AirframeRotor(**blades, modes=modes)
    return pylon.to_rotor(), airframe.to_rotor()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--omega-max", type=float, default=3.0)
    ap.add_argument("--points", type=int, default=401)
    ap.add_argument("--limit", type=float, default=3.0)
    args = ap.parse_args(argv)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"stability(omega_max={args.omega_max:g}, points={args.points}), median of {args.repeats}, "
          f"load average {load:.2f}, OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}")
    worst = 0.0
    for title, light in (("README dampers", False), ("light dampers", True)):
        pylon, six = rotors(light)
        cases = {"pylon (2 modes)": pylon, "6 airframe modes": six}
        results, times = {}, {k: [] for k in cases}
        for k, r in cases.items():  # warm-up
            results[k] = stability(r, args.omega_max, points=args.points)
        for _ in range(args.repeats):
            for k, r in cases.items():
                t = time.perf_counter()
                stability(r, args.omega_max, points=args.points)
                times[k].append(time.perf_counter() - t)
        med = {k: statistics.median(v) for k, v in times.items()}
        print(f"{title}:")
        for k, res in results.items():
            ranges = ", ".join(f"{r.start.omega if r.start else 0:.4f}-{r.end.omega if r.end else math.inf:.4f}"
                               for r in res.unstable_ranges) or "none"
            print(f"  {k:18s} {med[k] * 1e3:8.1f} ms   roots {res.whirl.roots.shape[1]:2d}   "
                  f"shaft-critical {len(res.shaft_critical)}   unstable ranges: {ranges}")
        ratio = med["6 airframe modes"] / med["pylon (2 modes)"]
        worst = max(worst, ratio)
        print(f"  ratio 6 modes / pylon = {ratio:.2f} (limit {args.limit:g})")
    return 0 if worst <= args.limit else 1


if __name__ == "__main__":
    sys.exit(main())
