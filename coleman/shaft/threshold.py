"""The stability threshold speed: the lowest spin at which a damped mode starts to grow (docs/shafts.md, eq. S14).

Self-excited whirl, in the seed's classification: cross-coupled stiffness (an oil film, a seal) feeds a
forward mode energy as the shaft turns, and above some speed the bearings' damping no longer takes it
out.  Lund's damped modes (:func:`coleman.shaft.lund.damped_modes`) on a grid of speeds, with the bearing
coefficients at each speed (eq. S11), bracket the onset: the first grid interval at whose lower end no
mode grows and at whose upper end one does.  Each mode growing at the upper end is followed back to the
lower end (:func:`coleman.shaft.tracking.follow`) and the speed where its growth rate ``Re s`` is zero
is found by Brent's method on the followed root; the lowest of those is the threshold.  The grid only
brackets: a mode that grows and decays again between two grid speeds is not seen.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import speed_point
from .lund import ROUNDING, Campbell, campbell
from .model import Shaft
from .tracking import boundary, follow

__all__ = ["ThresholdSpeed", "threshold_speed"]


@dataclass(frozen=True)
class ThresholdSpeed:
    """The stability threshold speed of a shaft over a speed range.

    Attributes
    ----------
    speed : float or None
        The lowest spin [rad/s] at which a mode's growth rate crosses zero (``None``: no onset in the range).
    eigenvalue : complex or None
        The mode's eigenvalue there, ``i omega_d`` (its real part zero to the root-finding's tolerance).
    speed_range : (float, float)
        The searched speeds [rad/s].
    unstable_at_lowest_speed : bool
        A mode already grows at the lowest speed of the range (the threshold lies below it).
    method : str
    """

    speed: float | None
    eigenvalue: complex | None
    speed_range: tuple[float, float]
    unstable_at_lowest_speed: bool = False
    method: str = ("Lund's damped modes on a speed grid bracket the onset; the growing mode is followed by "
                   "continuation and its growth rate's zero found by Brent's method")

    @property
    def stable(self) -> bool:
        """No mode grows anywhere in the range."""
        return self.speed is None and not self.unstable_at_lowest_speed

    @property
    def whirl_frequency(self) -> float | None:
        """The whirl frequency at onset, ``omega_d`` [rad/s]."""
        return None if self.eigenvalue is None else float(self.eigenvalue.imag)

    @property
    def whirl_ratio(self) -> float | None:
        """``omega_d / Omega`` at onset (about 0.5 for oil whirl of a rigid rotor in plain journal bearings)."""
        return None if self.speed is None else self.whirl_frequency / self.speed

    def to_dict(self) -> dict:
        """JSON form: ``stable``, the threshold as a speed point, the whirl frequency and ratio at onset."""
        onset = None if self.speed is None else {
            "kind": "self-excited", "speed": speed_point(self.speed),
            "whirl_frequency": speed_point(self.whirl_frequency), "whirl_ratio": self.whirl_ratio,
            "growth_rate_per_s": float(self.eigenvalue.real)}
        return {"stable": self.stable, "speed_range": [speed_point(w) for w in self.speed_range],
                "threshold": onset, "unstable_at_lowest_speed": self.unstable_at_lowest_speed,
                "method": self.method}


def _growing(modes) -> np.ndarray:
    return modes.eigenvalues.real > ROUNDING * np.abs(modes.eigenvalues)


def threshold_speed(shaft: Shaft, speed_range, omega_max: float | None = None, *, points: int = 25,
                    grid: Campbell | None = None, progress: bool = False) -> ThresholdSpeed:
    """The stability threshold speed in ``speed_range`` (module docstring; eq. S14).

    Parameters
    ----------
    shaft : Shaft
    speed_range : (float, float)
        Lowest and highest spin [rad/s], ``0 <= lo < hi``.
    omega_max : float, optional
        Highest damped frequency searched [rad/s] (default: the highest spin).
    points : int
        Speeds of the bracketing grid (2 .. 400), when ``grid`` is not given.
    grid : Campbell, optional
        Damped modes already computed on a grid over ``speed_range`` (:func:`coleman.shaft.lund.campbell`),
        used as the bracketing grid.
    progress : bool
        A progress bar over the grid (on stderr).

    Returns
    -------
    ThresholdSpeed
    """
    lo, hi = _check_range(speed_range)
    omega_max = hi if omega_max is None else omega_max
    if grid is None:
        if isinstance(points, bool) or not isinstance(points, int) or not 2 <= points <= 400:
            raise ParameterError("points", points, "must be an integer 2 .. 400")
        grid = campbell(shaft, np.linspace(lo, hi, points), omega_max, progress=progress)
    modes = grid.modes
    if _growing(modes[0]).any():
        return ThresholdSpeed(None, None, (lo, hi), unstable_at_lowest_speed=True)
    for a, b in zip(modes[:-1], modes[1:]):
        grow = _growing(b)
        if not grow.any():
            continue
        found = []
        for z in b.eigenvalues[grow]:
            path = follow(shaft, b.spin, z, a.spin, omega_max)[::-1]
            hit = boundary(shaft, path, lambda w, s: s.real, omega_max)
            if hit is not None and abs(hit[1].real) <= 1e-9 * abs(hit[1]):   # not a jump between two modes
                found.append(hit)
        if found:
            w, z = min(found, key=lambda h: h[0])
            return ThresholdSpeed(w, complex(z), (lo, hi))
    return ThresholdSpeed(None, None, (lo, hi))


def _check_range(speed_range) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in speed_range)
    except (TypeError, ValueError):
        raise ParameterError("speed_range", speed_range, "must be two speeds [rad/s]") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo < hi):
        raise ParameterError("speed_range", speed_range, "must be two finite speeds 0 <= lo < hi [rad/s]")
    return lo, hi
