"""Result objects: plain data plus ``.plot()``, ``.to_dict()`` and ``.to_json()``."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .range_ends import Boundary
from ..rotor.nondimensional import Rotor
from ..rotor.speed import to_hz, to_rpm

__all__ = ["speed_record", "WhirlSpeeds", "UnstableRange", "StabilityResult"]

ORDINARY, SELF_EXCITED, SHAFT_CRITICAL = "ordinary", "self-excited", "shaft-critical"
MARGINAL_GROWTH = 1e-6
"""Growth rate (per ``w_r``) below which an unstable range is flagged marginal."""


def speed_record(omega: float, w_r: float | None) -> dict:
    """A speed as JSON: ``omega`` (per ``w_r``), ``omega_squared`` and, if ``w_r`` is known, rad/s, Hz, rpm."""
    d = {"omega": float(omega), "omega_squared": float(omega) ** 2}
    if w_r is not None:
        rad_s = float(omega) * w_r
        d.update(rad_s=rad_s, hz=to_hz(rad_s), rpm=to_rpm(rad_s))
    return d


@dataclass(frozen=True)
class WhirlSpeeds:
    """Whirl-speed branches ``w(omega)`` (Fig. 2, 3).

    Attributes
    ----------
    omega : ndarray, shape (N,)
        Rotor speeds (per ``w_r``).
    roots : ndarray, shape (N, d), complex
        Tracked branches in the fixed frame, ``w_f``.
    rotor : Rotor
    growth_tol : float
        Growth rate above which a point counts as self-excited.
    """

    omega: np.ndarray
    roots: np.ndarray
    rotor: Rotor
    growth_tol: float

    def in_frame(self, frame: str = "fixed") -> np.ndarray:
        """Branches in the ``"fixed"`` frame (``w_f``) or ``"rotating"`` frame (``w_a = w_f - omega``, eq. 33)."""
        if frame == "fixed":
            return self.roots
        if frame == "rotating":
            return self.roots - self.omega[:, None]
        raise ValueError(f"frame = {frame!r}: must be 'fixed' or 'rotating'")

    @property
    def classification(self) -> np.ndarray:
        """Per point and branch: ``"ordinary"``, ``"self-excited"`` (``Im w_f < 0``) or
        ``"shaft-critical"`` (``w_f = omega``)."""
        cls = np.full(self.roots.shape, ORDINARY, dtype=object)
        cls[-self.roots.imag > self.growth_tol] = SELF_EXCITED
        sc = np.abs(self.roots - self.omega[:, None]) <= 1e-9 * (1 + self.omega[:, None])
        cls[sc] = SHAFT_CRITICAL
        return cls

    def to_dict(self) -> dict:
        """The branches as JSON-ready lists: ``omega``, ``real`` and ``imag`` (``(N, d)``), ``frame = "fixed"``."""
        return {
            "omega": self.omega.tolist(),
            "real": self.roots.real.tolist(),
            "imag": self.roots.imag.tolist(),
            "frame": "fixed",
        }

    def plot(self, ax=None, frame: str = "fixed", **kwargs):
        """Real whirl speeds against rotor speed; see :func:`coleman.plotting.whirl.plot_whirl`.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Axes to draw on; a new figure when ``None``.
        frame : {"fixed", "rotating"}
            Draw ``w_f`` or ``w_a = w_f - omega`` (eq. 33).
        **kwargs
            Passed to :func:`~coleman.plotting.whirl.plot_whirl` (``show_complex``,
            ``color``, ``ls``, ``label``).

        Returns
        -------
        list
            The matplotlib artists drawn.
        """
        from ..plotting.whirl import plot_whirl

        return plot_whirl(self, ax=ax, frame=frame, **kwargs)


@dataclass(frozen=True)
class UnstableRange:
    """A speed range with a growing mode.

    Attributes
    ----------
    kind : {"self-excited", "shaft-critical"}
        ``"shaft-critical"`` when the growing mode is stationary in the rotating
        frame (divergence; one- and two-blade rotors, eq. 38).
    start, end : Boundary or None
        ``None`` when the range extends beyond the analysed speeds.
    max_growth : float
        Largest ``-Im w`` in the range, per ``w_r``.
    omega_max_growth : float
        Speed of the largest growth.
    frequency_fixed, frequency_rotating : float
        Real part of the worst mode's whirl speed there, in each frame.

    A range whose ``max_growth`` is below :data:`MARGINAL_GROWTH` is flagged
    ``marginal``: its growth is at the level of rounding in a multiple root
    (for example a lag mode that no damper reaches), and it is reported,
    never dropped, because a marginal case must not be called stable.
    """

    kind: str
    start: Boundary | None
    end: Boundary | None
    max_growth: float
    omega_max_growth: float
    frequency_fixed: float
    frequency_rotating: float

    @property
    def marginal(self) -> bool:
        """``True`` when the growth is too small to tell from rounding (see class notes)."""
        return self.max_growth < MARGINAL_GROWTH

    def to_dict(self, w_r: float | None) -> dict:
        """The range as JSON-ready data (see :func:`speed_record` for each speed).

        Parameters
        ----------
        w_r : float or None
            Reference frequency in rad/s; when given, speeds are also reported
            in rad/s, Hz and rpm and the growth rate per second.

        Returns
        -------
        dict
            ``kind``, ``start``, ``end``, ``max_growth``, ``marginal`` and ``worst_mode``.
        """

        def end(b: Boundary | None):
            if b is None:
                return None
            d = speed_record(b.omega, w_r)
            d.update(frequency_fixed=b.frequency, method=b.method)
            if b.omega_growth is not None:
                d["omega_from_growth_rate"] = b.omega_growth
            return d

        d = {
            "kind": self.kind,
            "start": end(self.start),
            "end": end(self.end),
            "max_growth": self.max_growth,
            "marginal": self.marginal,
            "worst_mode": {
                **speed_record(self.omega_max_growth, w_r),
                "frequency_fixed": self.frequency_fixed,
                "frequency_rotating": self.frequency_rotating,
            },
        }
        if w_r is not None:
            d["max_growth_per_s"] = self.max_growth * w_r
        return d



@dataclass(frozen=True)
class StabilityResult:
    """Critical speeds and unstable ranges of one rotor over a speed range.

    Attributes
    ----------
    rotor : Rotor
    omega_range : tuple of float
    shaft_critical : list of float
        Shaft-critical speeds (eq. 39; for ``n <= 2`` the roots of eq. 38).
    point_e : list of float
        Speeds at which ``w_f = 0`` is a root (Fig. 2, point E).
    unstable_ranges : list of UnstableRange
    whirl : WhirlSpeeds
        The tracked branches with the range ends in them (Figs. 2, 3).  They
        may be given as a function that computes them: they are then
        computed on first use (the critical speeds and ranges do not need
        them) and kept.
    """

    rotor: Rotor
    omega_range: tuple[float, float]
    shaft_critical: list[float]
    point_e: list[float]
    unstable_ranges: list[UnstableRange]
    _whirl: WhirlSpeeds | Callable[[], WhirlSpeeds] = field(repr=False, compare=False)

    @property
    def whirl(self) -> WhirlSpeeds:
        """The whirl-speed branches (computed on first use when given as a function)."""
        w = self._whirl
        if not isinstance(w, WhirlSpeeds):
            w = w()
            object.__setattr__(self, "_whirl", w)  # frozen: the one value it stands for, kept
        return w

    @property
    def stable(self) -> bool:
        """``True`` when no unstable range meets the analysed speeds."""
        return not self.unstable_ranges

    def to_dict(self, include_whirl: bool = False) -> dict:
        """The result as JSON-ready data: parameters, speed range, critical speeds and unstable ranges.

        Parameters
        ----------
        include_whirl : bool
            Add the whirl-speed branches (:meth:`WhirlSpeeds.to_dict`) as ``"whirl"``.

        Returns
        -------
        dict
        """
        w_r = self.rotor.w_r
        d = {
            "parameters": self.rotor.to_dict(),
            "speed_range": [speed_record(w, w_r) for w in self.omega_range],
            "shaft_critical": [speed_record(w, w_r) for w in self.shaft_critical],
            "point_e": [speed_record(w, w_r) for w in self.point_e],
            "unstable_ranges": [r.to_dict(w_r) for r in self.unstable_ranges],
            "stable": self.stable,
        }
        if include_whirl:
            d["whirl"] = self.whirl.to_dict()
        return d

    def to_json(self, include_whirl: bool = False, **kwargs) -> str:
        """:meth:`to_dict` as a JSON string (non-finite numbers raise ``ValueError``).

        Parameters
        ----------
        include_whirl : bool
            Include the whirl-speed branches.
        **kwargs
            Passed to :func:`json.dumps` (for example ``indent``).

        Returns
        -------
        str
        """
        return json.dumps(self.to_dict(include_whirl), allow_nan=False, **kwargs)

    def plot(self, ax=None, **kwargs):
        """Whirl-speed diagram with the critical speeds marked (Fig. 2)."""
        from ..plotting.whirl import plot_stability

        return plot_stability(self, ax=ax, **kwargs)
