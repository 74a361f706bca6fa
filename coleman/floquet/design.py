"""Least lag damper for a rotor without polar symmetry (e.g. one damper inoperative).

The certification case (14 CFR 27.663) asks that the failure of any one means
of preventing ground resonance does not cause it.  With one damper removed,
:func:`least_lag_damper` finds the least lag damper ``B_beta`` on the working
blades for which the largest Floquet growth rate stays below zero at every
speed of the operating range.  The constant-coefficient estimate spreads the
remaining damping over all blades, ``B_spread = B (n - n_off) / n``
(:func:`spread_damper_rotor`); the tests compare the two.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import ParameterError
from .model import BladedRotor
from .sweep import _speeds, max_growth

__all__ = ["LeastDamper", "least_lag_damper", "worst_growth", "spread_damper_rotor"]


def worst_growth(rotor: BladedRotor, speeds, method: str = "auto") -> tuple[float, float]:
    """``max over omega`` of the largest growth rate: grid, then a bounded search around the grid peak.

    Returns ``(growth, omega)``.
    """
    from scipy.optimize import minimize_scalar

    s = _speeds(speeds)
    g = max_growth(rotor, s, method)
    i = int(np.argmax(g))
    best = (float(g[i]), float(s[i]))
    if len(s) > 2:
        lo, hi = s[max(i - 1, 0)], s[min(i + 1, len(s) - 1)]
        res = minimize_scalar(lambda w: -max_growth(rotor, [w], method)[0], bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-9 * max(hi, 1.0)})
        if -res.fun > best[0]:
            best = (float(-res.fun), float(res.x))
    return best


def _with_damper(rotor: BladedRotor, value: float, working: tuple[int, ...]) -> BladedRotor:
    blades = list(rotor.blades)
    for k in working:
        blades[k] = replace(blades[k], lag_damper=value)
    return replace(rotor, blades=tuple(blades))


def spread_damper_rotor(rotor: BladedRotor) -> BladedRotor:
    """The same rotor with every blade given the mean lag damper (the constant-coefficient estimate)."""
    mean = float(np.mean([b.lag_damper for b in rotor.blades]))
    return _with_damper(rotor, mean, tuple(range(rotor.n)))


@dataclass(frozen=True)
class LeastDamper:
    """Result of :func:`least_lag_damper`.

    ``lag_damper`` is the least value on the ``working`` blades; at it the
    worst growth over the speeds is zero, reached at ``omega``.
    """

    lag_damper: float
    omega: float
    working: tuple[int, ...]

    def to_dict(self) -> dict:
        return {"lag_damper": self.lag_damper, "omega": self.omega, "working": list(self.working)}


def least_lag_damper(rotor: BladedRotor, speeds, *, working: tuple[int, ...] | None = None,
                     upper: float | None = None, method: str = "auto", rtol: float = 1e-6) -> LeastDamper:
    """Least lag damper on the ``working`` blades that keeps the rotor stable at every speed.

    Parameters
    ----------
    rotor : BladedRotor
        Its other parameters (and the dampers of the non-working blades) are kept.
    speeds : array_like
        Grid over the operating range; the worst speed is refined between grid points.
    working : tuple of int, optional
        Blades whose damper is varied (default: those with a nonzero damper).
    upper : float, optional
        Start of the search for a stable value (default ``4 x`` the largest damper present);
        doubled up to 20 times.
    rtol : float
        Relative tolerance of the result (Brent's method on the worst growth).

    Returns
    -------
    LeastDamper
    """
    from scipy.optimize import brentq

    if working is None:
        working = tuple(k for k, b in enumerate(rotor.blades) if b.lag_damper > 0)
    if not working or any(not 0 <= k < rotor.n for k in working):
        raise ParameterError("working", working, f"must list blade indices 0 .. {rotor.n - 1}")
    s = _speeds(speeds)
    worst = lambda B: worst_growth(_with_damper(rotor, B, working), s, method)[0]  # noqa: E731
    hi = upper if upper is not None else 4 * max(max(b.lag_damper for b in rotor.blades), 1e-12)
    for _ in range(20):
        if worst(hi) < 0:
            break
        hi *= 2
    else:
        raise ParameterError("upper", hi, "no lag damper up to this value stabilises the rotor")
    lo = 0.0
    if worst(lo) < 0:
        return LeastDamper(0.0, float("nan"), tuple(working))
    B = brentq(worst, lo, hi, rtol=rtol, xtol=1e-12 * hi)
    return LeastDamper(float(B), worst_growth(_with_damper(rotor, B, working), s, method)[1], tuple(working))
