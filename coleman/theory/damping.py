"""Damping that removes the self-excited range (report p. 31, Fig. 10).

* Exact: the least damping at which the largest growth rate, taken over all
  rotor speeds, just reaches zero (Brent's method on that maximum).
* The report's approximate criterion: the real equation must pass through
  ``w_f = 1`` at the speed where the uncoupled lag line ``w_f = omega - nu``
  meets the pylon line ``w_f = 1``.

Damping enters as one scale ``lam`` applied to a fixed pattern of damping
ratios (for example ``lambda_x = lambda_beta = lam``).
"""

from __future__ import annotations

import math

import numpy as np

from ..core.range_ends import maximise_growth
from ..core.verdict import growth_rate
from ..core.polynomial import CharacteristicPolynomial
from ..core.search import least_zero
from ..rotor.nondimensional import Rotor

__all__ = ["max_growth_over_speed", "least_stabilising_damping", "exact_required_damping",
           "approximate_required_damping"]


def _scaled(rotor: Rotor, pattern: dict, lam: float) -> Rotor:
    return rotor.replace(**{k: v * lam for k, v in pattern.items()})


def _grid(omega_max: float, points: int, omega_min: float | None) -> np.ndarray:
    return np.linspace(omega_max / points if omega_min is None else omega_min, omega_max, points)


def _profile(rotor: Rotor, om: np.ndarray) -> tuple[float, np.ndarray]:
    """:func:`max_growth_over_speed` on the grid ``om``, and the growth rates sampled there."""
    poly = CharacteristicPolynomial(rotor)
    g = growth_rate(poly, om)
    k = int(np.argmax(g))
    lo, hi = om[max(k - 1, 0)], om[min(k + 1, len(om) - 1)]
    return max(float(g[k]), maximise_growth(poly, lo, hi, float(om[k]))[1]), g


def max_growth_over_speed(rotor: Rotor, omega_max: float = 4.0, points: int = 401, *,
                          omega_min: float | None = None) -> float:
    """Largest growth rate over ``omega_min <= omega <= omega_max`` (grid, then Brent on the peak).

    ``omega_min`` defaults to ``omega_max / points``, just above zero.

    Parameters
    ----------
    rotor : Rotor
        Nondimensional rotor, damping included.
    omega_max : float
        Highest speed (units of ``w_r``).
    points : int
        Uniform speed grid that brackets the peak.
    omega_min : float or None
        Lowest speed.

    Returns
    -------
    float
        Largest ``-Im w`` per ``w_r``; positive when some speed is unstable.
    """
    return _profile(rotor, _grid(omega_max, points, omega_min))[0]


_WINDOWS = 2  # local growth maxima followed by Brent's iterations


def least_stabilising_damping(rotor_at, omega_max: float, *, omega_min: float | None = None, limit: float = 2.0,
                              steps: int = 200) -> float:
    """Least damping scale ``lam`` in ``[0, limit]`` with ``G(lam) <= 0``, ``G`` = :func:`max_growth_over_speed`.

    ``G`` need not be monotone: a very stiff lag damper acts like
    rotating-shaft damping and can destabilise again (eqs. 1-10), so the
    first stabilising crossing is bracketed on a scan of ``steps`` intervals,
    then found by Brent's method (:func:`coleman.core.search.crossing`,
    ``xtol = 1e-12``, ``rtol = 1e-10``), with work saved where it cannot
    change the answer:

    1. At each scan value the growth is first sampled at five speeds around
       the last known peak (two grid steps either side).  A sample bounds the
       maximum below, so a sample above ten times the damped tolerance
       (:data:`coleman.core.verdict.DAMPED_GROWTH_TOL`) makes the value
       unstable; otherwise the full ``G`` decides, and the first value ``b``
       with ``G(b) <= 0`` ends the scan.
    2. Brent's method between the previous value ``a`` and ``b`` runs on
       ``G_local``: the growth maximised (bounded Brent) between the grid
       neighbours of the two largest local maxima of ``G(b)``'s speed grid.
    3. The result is accepted when the full ``G`` there equals ``G_local``
       (the largest growth is where it was followed); otherwise Brent's
       method runs on the full ``G`` between ``a`` and ``b``.

    Parameters
    ----------
    rotor_at : callable
        ``rotor_at(lam) -> Rotor``, damping scale to rotor.
    omega_max, omega_min : float
        Speeds considered, as for :func:`max_growth_over_speed`.
    limit : float
        Largest scale searched.
    steps : int
        Intervals of the bracketing scan.

    Returns
    -------
    float
        ``0`` when ``G(0) <= 0``; ``nan`` when no scale up to ``limit`` stabilises.
    """
    from ..core.range_ends import _growth_scalar
    from ..core.search import crossing, local_maxima, polish_maximum
    from ..core.verdict import DAMPED_GROWTH_TOL

    om = _grid(omega_max, 401, omega_min)
    h = om[1] - om[0]
    G = lambda lam: _profile(rotor_at(lam), om)[0]  # noqa: E731
    g0, g = _profile(rotor_at(0.0), om)
    if g0 <= 0:
        return 0.0
    xs = np.linspace(0.0, limit, steps + 1)
    peak = float(om[np.argmax(g)])
    for i in range(1, steps + 1):
        probe = np.clip(peak + h * np.arange(-2, 3), om[0], om[-1])
        gp = growth_rate(CharacteristicPolynomial(rotor_at(xs[i])), probe)
        if gp.max() > 10.0 * DAMPED_GROWTH_TOL:
            peak = float(probe[np.argmax(gp)])
            continue
        gb, g = _profile(rotor_at(xs[i]), om)
        peak = float(om[np.argmax(g)])
        if gb > 0:
            continue
        a, b = xs[i - 1], xs[i]
        windows = [om[max(j - 1, 0): j + 2] for j in local_maxima(g, _WINDOWS)]
        memo: dict[float, float] = {}

        def local(lam: float) -> float:
            if lam not in memo:
                poly = CharacteristicPolynomial(rotor_at(lam))
                memo[lam] = max(polish_maximum(lambda o: _growth_scalar(poly, o), w, growth_rate(poly, w),
                                               peaks=1)[1] for w in windows)
            return memo[lam]

        tol = dict(xtol=1e-12, rtol=1e-10)
        lam = crossing(local, a, b, **tol) if local(a) > 0 >= local(b) else math.nan
        if math.isfinite(lam) and abs(G(lam) - local(lam)) <= 1e-12 * (1.0 + abs(local(lam))):
            return lam
        return crossing(G, a, b, **tol)
    return math.nan


def exact_required_damping(rotor: Rotor, pattern: dict | None = None, *, omega_max: float = 4.0,
                           lam_max: float = 2.0) -> float:
    """Least damping scale for which no speed up to ``omega_max`` is unstable (Fig. 10, exact).

    Parameters
    ----------
    rotor : Rotor
        Undamped parameters (its damping ratios are replaced).
    pattern : dict
        Damping ratios at scale 1, default ``{"lambda_x": 1, "lambda_beta": 1}``.
    omega_max : float
        Speeds considered, ``0 < omega <= omega_max`` (units of ``w_r``).
    lam_max : float
        Upper end of the search; ``nan`` if no scale up to it stabilises.
    """
    pattern = pattern or {"lambda_x": 1.0, "lambda_beta": 1.0}
    return least_stabilising_damping(lambda lam: _scaled(rotor, pattern, lam), omega_max, limit=lam_max)


def approximate_required_damping(rotor: Rotor, pattern: dict | None = None, *, lam_max: float = 2.0) -> float:
    """The report's approximate criterion (p. 31) for the damping scale.

    The speed is where ``omega - sqrt(A2 + A1 omega^2) = 1``; the damping is the
    least scale at which the real part of the characteristic equation
    vanishes at ``w_f = 1`` there.  ``nan`` when no such scale exists below
    ``lam_max``.

    Parameters
    ----------
    rotor : Rotor
        Undamped parameters (the ratios named in ``pattern`` are replaced).
    pattern : dict
        Damping ratios at scale 1, default ``{"lambda_x": 1, "lambda_beta": 1}``.
    lam_max : float
        Upper end of the search (400-step scan, then Brent's method).

    Returns
    -------
    float
        The damping scale; ``nan`` also for ``A1 >= 1`` (no coalescence speed).
    """
    from scipy.optimize import brentq

    pattern = pattern or {"lambda_x": 1.0, "lambda_beta": 1.0}
    f = lambda om: om - math.sqrt(rotor.A2 + rotor.A1 * om**2) - 1.0  # noqa: E731
    if rotor.A1 >= 1:
        return math.nan
    om_c = brentq(f, 1.0, 1e3)

    def real_part(lam: float) -> float:
        poly = CharacteristicPolynomial(_scaled(rotor, pattern, lam))
        return float(poly.evaluate(1.0, om_c).real)

    sign = -1.0 if real_part(0.0) < 0 else 1.0   # the first sign change of the real part
    return least_zero(lambda lam: sign * real_part(lam), lam_max, steps=400, xtol=1e-12)
