"""The critical speed map: critical speeds against bearing stiffness (docs/shafts.md, "The critical speed map").

Every bearing of the shaft gets the same direct stiffness ``k`` (both planes, no damping, no
cross-coupling) and Prohl's method gives the lowest critical speeds at each ``k`` of a log-spaced list.
The map's two asymptotes are computed, not sketched: for soft bearings the shaft's **free-free**
frequencies (the limit of bearings 1e-12 times the shaft's stiffness scale; the two rigid-body modes,
which go as ``sqrt(k)``, are the map's rising branches), for stiff ones the **rigid-bearing** critical
speeds (every bearing a pinned support).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import speed_point
from .model import Bearing, Shaft
from .prohl import critical_speeds

__all__ = ["SpeedMap", "critical_speed_map"]


@dataclass(frozen=True)
class SpeedMap:
    """Critical speeds against bearing stiffness, with the free-free and rigid-bearing asymptotes.

    Attributes
    ----------
    stiffness : ndarray (K,)
        Bearing stiffness [N/m].
    speeds : ndarray (K, modes)
        The lowest ``modes`` forward critical speeds [rad/s] at each stiffness (``nan`` above the range).
    free_free, rigid : ndarray
        The asymptotes [rad/s]: free-free frequencies (rigid-body modes excluded) and rigid-bearing
        critical speeds.
    whirl : str
    """

    stiffness: np.ndarray
    speeds: np.ndarray
    free_free: np.ndarray
    rigid: np.ndarray
    whirl: str

    def to_dict(self) -> dict:
        """JSON form: stiffness [N/m], the branches as speed points, the asymptotes."""
        def pts(v):
            return [None if not np.isfinite(w) else speed_point(float(w)) for w in v]

        return {"whirl": self.whirl, "stiffness_n_per_m": self.stiffness.tolist(),
                "branches": [pts(self.speeds[:, j]) for j in range(self.speeds.shape[1])],
                "free_free": pts(self.free_free), "rigid_bearings": pts(self.rigid)}

    def plot(self, ax=None):
        """Log-log map: critical speed [rpm] against bearing stiffness [N/m], with both asymptotes.

        Parameters
        ----------
        ax : matplotlib Axes, optional

        Returns
        -------
        Axes
        """
        from ..plotting.shaft import plot_speed_map

        return plot_speed_map(self, ax)


def critical_speed_map(shaft: Shaft, stiffness, omega_max: float, *, modes: int = 4,
                       whirl: str = "forward") -> SpeedMap:
    """Critical speeds of ``shaft`` with every bearing's stiffness set to each of ``stiffness`` (module docstring).

    Parameters
    ----------
    shaft : Shaft
        At least one bearing (their stations are kept; their coefficients replaced).
    stiffness : array_like
        Bearing stiffnesses [N/m], > 0, at most 400.
    omega_max : float
        Highest speed searched [rad/s].
    modes : int
        Branches kept (the lowest critical speeds), 1 .. 12.
    whirl : {"forward", "backward"}

    Returns
    -------
    SpeedMap
    """
    if not shaft.bearings:
        raise ParameterError("bearings", shaft.bearings, "the map varies the bearings: the shaft has none")
    k = np.atleast_1d(np.asarray(stiffness, dtype=float))
    if k.size == 0 or k.size > 400 or not np.all(np.isfinite(k)) or np.any(k <= 0):
        raise ParameterError("stiffness", k.size, "must be 1 .. 400 finite stiffnesses > 0 [N/m]")
    if isinstance(modes, bool) or not isinstance(modes, int) or not 1 <= modes <= 12:
        raise ParameterError("modes", modes, "must be an integer 1 .. 12")
    stations = [b.station for b in shaft.bearings]
    out = np.full((k.size, modes), np.nan)
    for i, ki in enumerate(k):
        s = replace(shaft, bearings=tuple(Bearing(st, float(ki)) for st in stations))
        w = critical_speeds(s, omega_max, whirl=whirl).speeds[:modes]
        out[i, :w.size] = w
    # the free-free limit: bearings 1e-12 times the shaft's own stiffness scale (counting the roots needs a
    # held shaft when the discs' effective inertia is negative); the rigid-body modes fall below 1e-6 omega_max
    length = sum(sec.length for sec in shaft.sections)
    soft = 1e-12 * min(sec.bending_stiffness for sec in shaft.sections) / length**3
    free = critical_speeds(replace(shaft, bearings=tuple(Bearing(st, soft) for st in stations)), omega_max,
                           omega_min=1e-6 * omega_max, whirl=whirl).speeds
    rigid = critical_speeds(replace(shaft, bearings=tuple(Bearing(st, rigid=True) for st in stations)), omega_max,
                            whirl=whirl).speeds
    return SpeedMap(k, out, free[:modes], rigid[:modes], whirl)
