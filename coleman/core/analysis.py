"""Stability analysis of one rotor over a speed range."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..rotor.nondimensional import Rotor
from ..rotor.airframe import ModalRotor
from .airframe import ModalPolynomial
from .critical import point_e_speeds, shaft_critical_speeds
from .polynomial import CharacteristicPolynomial
from .ranges import FAST_XTOL, check_tolerance, unstable_ranges_on_grid
from .results import StabilityResult, UnstableRange, WhirlSpeeds
from .tracking import _match, track_roots
from .verdict import growth_tolerance

__all__ = ["stability", "whirl_speeds", "critical_speeds", "characteristic_polynomial", "unstable_ranges_on_grid",
           "check_speed_range",
           "MAX_POINTS", "MAX_OMEGA"]

MAX_POINTS = 100_000
"""Largest speed grid a caller may request (bounds the work of one call)."""

MAX_OMEGA = 1000.0
"""Largest speed accepted, in units of ``w_r`` (bounds the work and the rounding of one call).

Rotors run at a few ``w_r``; eq. 31's coefficients grow like ``omega^8``, and
far beyond this their rounding is reported as spurious instability (and at
``1e77`` they overflow)."""


def check_speed_range(omega_min: float, omega_max: float, points: int, *, min_points: int = 10,
                      max_points: int = MAX_POINTS) -> None:
    """Validate a speed range and grid size, raising a :class:`ParameterError` that names the argument.

    Parameters
    ----------
    omega_min, omega_max : float
        Speeds in units of ``w_r``, ``0 <= omega_min < omega_max <= MAX_OMEGA``.
    points : int
        Grid size, ``min_points <= points <= max_points``.
    min_points, max_points : int
        Bounds on ``points`` (the work one call may ask for).
    """
    for name, v in (("omega_min", omega_min), ("omega_max", omega_max)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(name, v, "must be a finite number >= 0")
        if v > MAX_OMEGA:
            raise ParameterError(name, v, f"must be <= {MAX_OMEGA:g} (speeds in units of w_r)")
    if omega_max <= omega_min:
        raise ParameterError("omega_max", omega_max, f"must be > omega_min = {omega_min:g}")
    if isinstance(points, bool) or not isinstance(points, int) or not min_points <= points <= max_points:
        raise ParameterError("points", points, f"must be an integer in [{min_points}, {max_points}]")


def characteristic_polynomial(rotor: Rotor | ModalRotor) -> CharacteristicPolynomial | ModalPolynomial:
    """The characteristic polynomial of a rotor: eq. 31 (or eqs. 33, 38) for a :class:`Rotor`,
    the airframe-mode determinant (docs/airframe_modes.md) for a :class:`~coleman.rotor.airframe.ModalRotor`.

    Parameters
    ----------
    rotor : Rotor or ModalRotor
        The nondimensional rotor.

    Returns
    -------
    CharacteristicPolynomial or ModalPolynomial
    """
    return ModalPolynomial(rotor) if isinstance(rotor, ModalRotor) else CharacteristicPolynomial(rotor)


def _to_fixed(poly: CharacteristicPolynomial, roots: np.ndarray, omega: np.ndarray) -> np.ndarray:
    return roots if poly.frame == "fixed" else roots + omega[:, None]


def whirl_speeds(rotor: Rotor, omega_max: float = 3.0, *, omega_min: float = 0.0, points: int = 401,
                 extra=None) -> WhirlSpeeds:
    """Whirl-speed branches ``w_f(omega)`` (report Figs. 2 and 3).

    Parameters
    ----------
    rotor : Rotor
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Initial grid; refined adaptively where branches move fast.
    extra : sequence of float, optional
        Speeds to include exactly.

    Returns
    -------
    WhirlSpeeds
        Branches in the fixed frame; ``.in_frame("rotating")`` gives eq. 33's ``w_a``.
    """
    check_speed_range(omega_min, omega_max, points)
    poly = characteristic_polynomial(rotor)
    om, roots = track_roots(poly, omega_min, omega_max, points=points, extra=extra,
                            max_points=max(20_000, 4 * points))
    return WhirlSpeeds(om, _to_fixed(poly, roots, om), rotor, growth_tolerance(rotor.damped))


def critical_speeds(rotor: Rotor, omega_max: float, *, omega_min: float = 0.0, points: int = 401,
                    tolerance: str = "exact") -> tuple[list[float], list[UnstableRange]]:
    """Shaft-critical speeds and unstable ranges: :func:`stability`'s, without its result object.

    Used by the design margin (:func:`coleman.design.margin.margin`), which needs nothing else
    (the branches are never tracked either way).

    Parameters
    ----------
    rotor : Rotor
        Nondimensional rotor.
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Uniform speed grid for bracketing, in ``[10, MAX_POINTS]``.
    tolerance : {"exact", "fast"}
        As for :func:`stability`.

    Returns
    -------
    shaft_critical : list of float
        Shaft-critical speeds in ``[omega_min, omega_max]`` (eqs. 38, 39).
    ranges : list of UnstableRange
        As in :attr:`StabilityResult.unstable_ranges`.
    """
    res = stability(rotor, omega_max, omega_min=omega_min, points=points, tolerance=tolerance)
    return res.shaft_critical, res.unstable_ranges


def _insert_speeds(poly: CharacteristicPolynomial, om: np.ndarray, roots: np.ndarray,
                   speeds) -> tuple[np.ndarray, np.ndarray]:
    """Tracked branches with ``speeds`` (inside the grid) inserted, each matched to its neighbours' interpolation."""
    new = np.setdiff1d(np.asarray(speeds, dtype=float), om)
    new = new[(new > om[0]) & (new < om[-1])]
    if not new.size:
        return om, roots
    idx = np.searchsorted(om, new)
    t = ((new - om[idx - 1]) / (om[idx] - om[idx - 1]))[:, None]
    pred = roots[idx - 1] + (roots[idx] - roots[idx - 1]) * t
    raw = poly.roots(new)
    matched = np.array([_match(roots[k - 1], pred[n], raw[n])[0] for n, k in enumerate(idx)])
    return np.insert(om, idx, new), np.insert(roots, idx, matched, axis=0)


def stability(rotor: Rotor, omega_max: float = 3.0, *, omega_min: float = 0.0, points: int = 401,
              tolerance: str = "exact", xtol: float = FAST_XTOL) -> StabilityResult:
    """Shaft-critical speeds, point E and unstable ranges of a rotor.

    Parameters
    ----------
    rotor : Rotor or ModalRotor
        Nondimensional rotor (eq. 25 parameters and damping ratios), or
        blades on an airframe given by modes (docs/airframe_modes.md).
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Initial speed grid for bracketing; every reported speed is then found
        by root-finding (see :mod:`coleman.core.ranges`).
    tolerance : {"exact", "fast"}
        ``"exact"`` (default): every range end and largest growth to rounding
        (:mod:`coleman.core.range_ends`).  ``"fast"``, for sliders and
        sampling: the same verdict, but each end is bisected to ``xtol``
        (``Boundary.method`` ``"quick-bisection"``), the largest growth is a
        sampled maximum, and the branches are refined to at most
        about ``2 * points`` speeds.  Shaft-critical speeds and point E are
        exact either way.
    xtol : float
        Width of the fast mode's end brackets, in ``w_r``.

    Returns
    -------
    StabilityResult

    Notes
    -----
    For ``n >= 3`` the roots are those of eq. 31 (fixed frame); for ``n <= 2``
    on an isotropic pylon, of the rotating-frame determinant (eqs. 33, 38).
    The lag modes that do not move the blades' common centre of mass
    (``zeta_0`` and, for ``n >= 4``, the differential modes) are not in eq. 31:
    they are damped by the lag damper alone and never unstable.  The ranges
    are found on the uniform grid with the shaft-critical speeds and point E
    in it (:func:`~coleman.core.ranges.unstable_ranges_on_grid`); the branches
    (``result.whirl``) are tracked from the same roots when first asked for,
    and the range ends are inserted into them.

    Examples
    --------
    >>> from coleman import Rotor, stability
    >>> res = stability(Rotor(A1=0.07, A2=0.22, A3=0.1, s=1.0))
    >>> [round(w**2, 3) for w in res.shaft_critical]
    [0.779]
    """
    check_speed_range(omega_min, omega_max, points)
    check_tolerance(tolerance)
    poly = characteristic_polynomial(rotor)
    sc = [w for w in shaft_critical_speeds(poly, omega_max) if w >= omega_min]
    pe = [w for w in point_e_speeds(poly, omega_max) if w >= omega_min]
    # the ranges from the uniform grid with the critical speeds in it (the sub-grid search brackets what
    # lies between its speeds); the branches, tracked on the same grid's roots, only when asked for
    om = np.union1d(np.linspace(omega_min, omega_max, points), sc + pe)
    own = poly.own_roots(om)
    ranges = unstable_ranges_on_grid(poly, om, np.max(-own.imag, axis=1), own=own, tolerance=tolerance, xtol=xtol)
    most = max(20_000, 4 * points) if tolerance == "exact" else 2 * points + len(sc) + len(pe)
    ends = [b.omega for r in ranges for b in (r.start, r.end) if b is not None]
    whirl = _TrackedBranches(poly, float(omega_min), float(omega_max), points, sc + pe, most, poly.with_mirrors(own),
                             ends)
    return StabilityResult(rotor, (float(omega_min), float(omega_max)), sc, pe, ranges, whirl)


@dataclass(frozen=True)
class _TrackedBranches:
    """The branches of :func:`stability`'s result, tracked when first asked for (a picklable recipe)."""

    poly: CharacteristicPolynomial | ModalPolynomial
    omega_min: float
    omega_max: float
    points: int
    extra: list[float]
    max_points: int
    roots: np.ndarray  # all the roots at the uniform grid with ``extra`` in it
    ends: list[float]  # the range ends, inserted into the branches

    def __call__(self) -> WhirlSpeeds:
        om, roots = track_roots(self.poly, self.omega_min, self.omega_max, points=self.points, extra=self.extra,
                                max_points=self.max_points, roots=self.roots)
        om, roots = _insert_speeds(self.poly, om, roots, self.ends)
        rotor = self.poly.rotor
        return WhirlSpeeds(om, _to_fixed(self.poly, roots, om), rotor, growth_tolerance(rotor.damped))
