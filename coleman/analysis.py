"""Stability analysis of one rotor over a speed range."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .critical import (
    growth_rate,
    growth_tolerance,
    maximise_growth,
    point_e_speeds,
    refine_boundary,
    shaft_critical_speeds,
    verdict_growth,
)
from .errors import ParameterError
from .polynomial import CharacteristicPolynomial
from .results import SELF_EXCITED, SHAFT_CRITICAL, StabilityResult, UnstableRange, WhirlSpeeds
from .rotor import Rotor
from .subgrid import subgrid_speeds
from .tracking import track_roots

__all__ = ["stability", "whirl_speeds", "critical_speeds", "unstable_ranges_on_grid", "check_speed_range",
           "MAX_POINTS"]

MAX_POINTS = 100_000
"""Largest speed grid a caller may request (bounds the work of one call)."""


def check_speed_range(omega_min: float, omega_max: float, points: int, *, min_points: int = 10,
                      max_points: int = MAX_POINTS) -> None:
    """Validate a speed range and grid size, raising a :class:`ParameterError` that names the argument.

    Parameters
    ----------
    omega_min, omega_max : float
        Speeds in units of ``w_r``, finite, ``0 <= omega_min < omega_max``.
    points : int
        Grid size, ``min_points <= points <= max_points``.
    min_points, max_points : int
        Bounds on ``points`` (the work one call may ask for).
    """
    for name, v in (("omega_min", omega_min), ("omega_max", omega_max)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(name, v, "must be a finite number >= 0")
    if omega_max <= omega_min:
        raise ParameterError("omega_max", omega_max, f"must be > omega_min = {omega_min:g}")
    if isinstance(points, bool) or not isinstance(points, int) or not min_points <= points <= max_points:
        raise ParameterError("points", points, f"must be an integer in [{min_points}, {max_points}]")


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
    poly = CharacteristicPolynomial(rotor)
    om, roots = track_roots(poly, omega_min, omega_max, points=points, extra=extra,
                            max_points=max(20_000, 4 * points))
    return WhirlSpeeds(om, _to_fixed(poly, roots, om), rotor, growth_tolerance(rotor.damped))


def _touches_zero_root(poly: CharacteristicPolynomial, lo: float, hi: float) -> bool:
    """A branch touching ``w = 0`` inside ``[lo, hi]``, resolved damped elsewhere there.

    True when the constant coefficient (a root ``w = 0``) vanishes somewhere on
    ``[lo, hi]`` and the stretch is short (``<= 0.1 max(1, hi)``): the
    tolerance band around an isolated zero root, not a mode that stays
    neutral over the speeds (a heuristic; see docs/robustness.md).
    """
    from scipy.optimize import minimize_scalar


    c0 = lambda om: abs(poly.reduced_coefficients(np.array([om]))[0, -1])  # noqa: E731
    xs = np.linspace(lo, hi, 17)
    vals = np.array([c0(x) for x in xs])
    k = int(np.argmin(vals))
    x0, best = xs[k], vals[k]
    if best > 0 and hi > lo:
        res = minimize_scalar(c0, bounds=(xs[max(k - 1, 0)], xs[min(k + 1, 16)]), method="bounded",
                              options={"xatol": 1e-14 * max(1.0, hi)})
        if res.fun < best:
            x0, best = float(res.x), float(res.fun)
    if best > 1e-9 * np.max(np.abs(poly.reduced_coefficients(xs))):
        return False
    return bool(hi - lo <= 0.1 * max(1.0, hi))


def unstable_ranges_on_grid(poly: CharacteristicPolynomial, om: np.ndarray, g: np.ndarray | None = None, *,
                            subgrid: bool = True) -> list[UnstableRange]:
    """Unstable ranges bracketed on the speed grid ``om``, each end refined exactly.

    The grid is first completed with the speeds of
    :func:`coleman.subgrid.subgrid_speeds`, so that ranges narrower than its
    spacing are bracketed too.  See :func:`coleman.critical.refine_boundary`
    for the refinement and :func:`coleman.critical.verdict_growth` for the
    verdict (with a damped rotor, speeds whose growth is zero within the
    roots' tolerance belong to a range, flagged ``marginal``).

    Parameters
    ----------
    poly : CharacteristicPolynomial
        The rotor's polynomial (eq. 31, or eqs. 33/38 for ``n <= 2``).
    om : ndarray, shape (N,)
        Increasing rotor speeds (units of ``w_r``).
    g : ndarray, shape (N,), optional
        Largest growth rate ``max(-Im w)`` at each speed of ``om`` (computed
        when not given).
    subgrid : bool
        Add the sub-grid speeds (``False`` only for tests of the grid alone).

    Returns
    -------
    list of UnstableRange
        In order of speed; frequencies in the fixed frame.
    """
    rotor = poly.rotor
    om = np.asarray(om, dtype=float)
    g = growth_rate(poly, om) if g is None else np.asarray(g, dtype=float)
    if subgrid:
        extra = np.setdiff1d(subgrid_speeds(poly, om), om)
        if extra.size:
            om_all = np.concatenate([om, extra])
            order = np.argsort(om_all, kind="stable")
            om, g = om_all[order], np.concatenate([g, growth_rate(poly, extra)])[order]
    unstable = verdict_growth(poly, om) > 0
    ranges = []
    i = 0
    N = len(om)
    while i < N:
        if not unstable[i]:
            i += 1
            continue
        j = i
        while j + 1 < N and unstable[j + 1]:
            j += 1
        start = refine_boundary(poly, om[i - 1], om[i]) if i > 0 else None
        end = refine_boundary(poly, om[j + 1], om[j]) if j + 1 < N else None
        lo = start.omega if start else om[i]
        hi = end.omega if end else om[j]
        seed = om[i + int(np.argmax(g[i:j + 1]))]
        om_w, gmax, root = maximise_growth(poly, lo, hi, seed)
        if gmax <= growth_tolerance(rotor.damped) and _touches_zero_root(poly, lo, hi):
            # only within tolerance, at a zero root: a branch touching w = 0 (point E, or omega = 0
            # without a lag spring), a static configuration whose growth is zero for any damping,
            # negative on both sides -- not a neutral oscillation (see docs/robustness.md)
            i = j + 1
            continue
        w_f = root if poly.frame == "fixed" else root + om_w
        if poly.frame == "rotating":
            start = replace(start, frequency=start.frequency + start.omega) if start else None
            end = replace(end, frequency=end.frequency + end.omega) if end else None
        w_a = w_f - om_w
        kind = SHAFT_CRITICAL if rotor.blades <= 2 and abs(w_a.real) <= 1e-6 * (1 + abs(w_a)) else SELF_EXCITED
        ranges.append(UnstableRange(kind, start, end, float(gmax), float(om_w), float(w_f.real), float(w_a.real)))
        i = j + 1
    return ranges


def critical_speeds(rotor: Rotor, omega_max: float, *, omega_min: float = 0.0,
                    points: int = 401) -> tuple[list[float], list[UnstableRange]]:
    """Shaft-critical speeds and unstable ranges without tracking the branches (fast path).

    The same root-finding as :func:`stability`, bracketed on a uniform speed
    grid of ``points`` (vectorised growth rates) instead of the adaptive
    tracking grid.  Used by the design queries, which call it many times.

    Parameters
    ----------
    rotor : Rotor
        Nondimensional rotor.
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Uniform speed grid for bracketing, in ``[10, MAX_POINTS]``.

    Returns
    -------
    shaft_critical : list of float
        Shaft-critical speeds in ``[omega_min, omega_max]`` (eqs. 38, 39).
    ranges : list of UnstableRange
        As in :attr:`StabilityResult.unstable_ranges`.
    """
    check_speed_range(omega_min, omega_max, points)
    poly = CharacteristicPolynomial(rotor)
    sc = [w for w in shaft_critical_speeds(poly, omega_max) if w >= omega_min]
    om = np.union1d(np.linspace(omega_min, omega_max, points), [w for w in sc if w > omega_min])
    return sc, unstable_ranges_on_grid(poly, om)


def stability(rotor: Rotor, omega_max: float = 3.0, *, omega_min: float = 0.0, points: int = 401) -> StabilityResult:
    """Shaft-critical speeds, point E and unstable ranges of a rotor.

    Parameters
    ----------
    rotor : Rotor
        Nondimensional rotor (eq. 25 parameters and damping ratios).
    omega_max, omega_min : float
        Speed range in units of ``w_r``.
    points : int
        Initial speed grid for bracketing; every reported speed is then found
        by root-finding (see :mod:`coleman.critical`).

    Returns
    -------
    StabilityResult

    Notes
    -----
    For ``n >= 3`` the roots are those of eq. 31 (fixed frame); for ``n <= 2``
    on an isotropic pylon, of the rotating-frame determinant (eqs. 33, 38).
    The lag modes that do not move the blades' common centre of mass
    (``zeta_0`` and, for ``n >= 4``, the differential modes) are not in eq. 31:
    they are damped by the lag damper alone and never unstable.

    Examples
    --------
    >>> from coleman import Rotor, stability
    >>> res = stability(Rotor(A1=0.07, A2=0.22, A3=0.1, s=1.0))
    >>> [round(w**2, 3) for w in res.shaft_critical]
    [0.779]
    """
    check_speed_range(omega_min, omega_max, points)
    poly = CharacteristicPolynomial(rotor)
    sc = [w for w in shaft_critical_speeds(poly, omega_max) if w >= omega_min]
    pe = [w for w in point_e_speeds(poly, omega_max) if w >= omega_min]
    om, roots = track_roots(poly, omega_min, omega_max, points=points, extra=sc + pe,
                            max_points=max(20_000, 4 * points))
    ranges = unstable_ranges_on_grid(poly, om, np.max(-roots.imag, axis=1))
    extra = sc + pe + [b.omega for r in ranges for b in (r.start, r.end) if b is not None]
    whirl = whirl_speeds(rotor, omega_max, omega_min=omega_min, points=points, extra=extra)
    return StabilityResult(rotor, (float(omega_min), float(omega_max)), sc, pe, ranges, whirl)

