"""Damped critical speeds: where a damped natural frequency crosses the 1x line (docs/shafts.md, eq. S15).

On a Campbell diagram (Lund's damped modes against spin, :func:`coleman.shaft.lund.campbell`) a damped
critical speed is a spin ``Omega`` at which a mode's damped frequency equals the spin,
``omega_d(Omega) = Omega``: there an unbalance, which turns with the shaft, drives the mode at its own
frequency.  The grid brackets each crossing: a mode whose frequency lies within twice the grid step of
the 1x line at an end of an interval is followed across it (:func:`coleman.shaft.tracking.follow`) and
the zero of ``omega_d - Omega`` is found by Brent's method on the followed root.  Modes with a damping
ratio above 0.5 at the interval's upper end are not followed (no critical speed in API 684's sense,
whose amplification factor is then far below 2.5; such modes also meet on the real axis, where they
cannot be followed).  The mode shape at the
crossing (:func:`coleman.shaft.lund.damped_mode_shape`) says whether it whirls forward (with the spin,
the whirl an unbalance excites) or backward.  A mode whose frequency changes faster than the spin (slope
of its branch above 1) could cross between grid points without being near the line at either end.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..rotor.speed import speed_point
from .lund import Campbell, campbell, damped_mode_shape
from .model import Shaft
from .threshold import _check_range
from .tracking import LostMode, boundary, follow

_OVERDAMPED = 0.5   # damping ratio above which a mode is not followed (no critical speed: API 684's AF < 2.5)

__all__ = ["DampedCriticalSpeed", "damped_critical_speeds"]


@dataclass(frozen=True)
class DampedCriticalSpeed:
    """A crossing of a damped natural frequency with the 1x line.

    Attributes
    ----------
    speed : float
        ``Omega = omega_d`` [rad/s].
    eigenvalue : complex
        The mode there, ``sigma + i Omega``.
    forward_fraction : float
        The forward-whirling share of the mode, ``sum |X + i Y|^2 / sum (|X + i Y|^2 + |X - i Y|^2)`` over the
        stations (1: circular forward whirl, 0: backward).
    """

    speed: float
    eigenvalue: complex
    forward_fraction: float

    @property
    def whirl(self) -> str:
        """``"forward"`` when the forward share exceeds one half, else ``"backward"``."""
        return "forward" if self.forward_fraction > 0.5 else "backward"

    @property
    def log_decrement(self) -> float:
        """``-2 pi sigma / omega_d`` of the mode at the crossing."""
        return -2 * math.pi * self.eigenvalue.real / self.eigenvalue.imag

    def to_dict(self) -> dict:
        """JSON form: the speed point, the whirl direction, its forward share and the log decrement."""
        return {"speed": speed_point(self.speed), "whirl": self.whirl, "forward_fraction": self.forward_fraction,
                "log_decrement": self.log_decrement, "growth_rate_per_s": float(self.eigenvalue.real)}


def damped_critical_speeds(shaft: Shaft, speed_range, omega_max: float | None = None, *, points: int = 25,
                           grid: Campbell | None = None, whirl: str | None = None,
                           progress: bool = False) -> list[DampedCriticalSpeed]:
    """Every crossing of a damped frequency with the 1x line in ``speed_range`` (module docstring; eq. S15).

    Parameters
    ----------
    shaft : Shaft
    speed_range : (float, float)
        Lowest and highest spin [rad/s].
    omega_max : float, optional
        Highest damped frequency searched [rad/s] (default: the highest spin; it must reach the range's top).
    points : int
        Speeds of the bracketing grid, when ``grid`` is not given.
    grid : Campbell, optional
        Damped modes already computed over ``speed_range``.
    whirl : {"forward", "backward"} or None
        Keep only crossings of this whirl direction (``None``: all).
    progress : bool
        A progress bar over the grid.

    Returns
    -------
    list of DampedCriticalSpeed
        Ascending in speed.
    """
    from ..errors import ParameterError

    lo, hi = _check_range(speed_range)
    omega_max = hi if omega_max is None else omega_max
    if omega_max < hi:
        raise ParameterError("omega_max", omega_max, f"must reach the top of the speed range, {hi:g} rad/s")
    if whirl not in (None, "forward", "backward"):
        raise ParameterError("whirl", whirl, "must be forward, backward or None")
    if grid is None:
        if isinstance(points, bool) or not isinstance(points, int) or not 2 <= points <= 400:
            raise ParameterError("points", points, "must be an integer 2 .. 400")
        grid = campbell(shaft, np.linspace(lo, hi, points), omega_max, progress=progress)
    found: list[tuple[float, complex]] = []
    modes = grid.modes
    for a, b in zip(modes[:-1], modes[1:]):
        step = b.spin - a.spin
        for z in b.eigenvalues:
            near_b = abs(z.imag - b.spin) <= 2 * step
            za = a.eigenvalues[np.argmin(np.abs(a.eigenvalues - z))] if a.eigenvalues.size else None
            near_a = za is not None and abs(za.imag - a.spin) <= 2 * step
            if not (near_b or near_a) or z.imag > omega_max or -z.real > _OVERDAMPED * abs(z):
                continue
            try:
                path = follow(shaft, b.spin, z, a.spin, omega_max)[::-1]
            except LostMode as err:
                warnings.warn(f"damped critical speeds: {err}; no crossing of that mode between {a.spin:g} and "
                              f"{b.spin:g} rad/s is reported", RuntimeWarning, stacklevel=2)
                continue
            hit = boundary(shaft, path, lambda w, s: s.imag - w, omega_max)
            if hit is not None and abs(hit[1].imag - hit[0]) > 1e-9 * hit[0]:   # a jump, not a crossing
                hit = None
            if hit is not None and not any(abs(hit[0] - w) <= 1e-9 * w and abs(hit[1] - s) <= 1e-7 * abs(s)
                                           for w, s in found):
                found.append(hit)
    out = []
    for w, s in sorted(found, key=lambda h: h[0]):
        X, Y = damped_mode_shape(shaft, s, w)
        f, bk = np.sum(np.abs(X + 1j * Y) ** 2), np.sum(np.abs(X - 1j * Y) ** 2)
        c = DampedCriticalSpeed(float(w), complex(s), float(f / (f + bk)))
        if whirl is None or c.whirl == whirl:
            out.append(c)
    return out
