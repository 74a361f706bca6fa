"""Least damping that keeps a rotor stable over its operating range (report Fig. 10, Deutsch's criterion).

:func:`min_damping` finds the least lag (or pylon) damping by Brent's method
on the largest growth rate over the range, beside the report's approximate
criterion (Fig. 10) and Deutsch's product criterion (:func:`deutsch_damping`).
See ``docs/theory.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParameterError
from ..rotor.nondimensional import MAX_PARAMETER, Rotor
from .margin import _check_range

__all__ = ["MinimumDamping", "min_damping", "damping_tradeoff", "deutsch_damping"]


_FREE = {"lag": ("lambda_beta",), "pylon": ("lambda_x", "lambda_y")}


def _with_damping(rotor: Rotor, free: str, lam: float, ratio: float) -> Rotor:
    if free == "lag":
        return rotor.replace(lambda_beta=lam)
    return rotor.replace(lambda_x=lam, lambda_y=lam * ratio)


def deutsch_damping(rotor: Rotor, free: str) -> float:
    """Deutsch's product criterion for the least damping of ``free`` (isotropic pylon).

    Near the coalescence speed ``omega_c`` (where ``omega - nu = 1``) and for
    small damping, eq. 32 reduces to two coupled oscillators; no detuning is
    unstable if ``lambda_x lambda_beta >= A3 / nu_c``.  Returns the value of
    the ``free`` damping ratio it requires, or ``nan`` when it does not apply
    (anisotropic pylon, no coalescence for ``A1 >= 1``, or the other damper zero).

    Parameters
    ----------
    rotor : Rotor
        ``n >= 3`` blades; holds the other damper's value.
    free : {"lag", "pylon"}
        The damper to size: ``lambda_beta`` (lag) or ``lambda_x`` (pylon).

    Returns
    -------
    float
    """
    from scipy.optimize import brentq

    if not rotor.isotropic or rotor.A1 >= 1 or rotor.blades < 3:
        return math.nan
    om_c = brentq(lambda om: om - math.sqrt(rotor.A2 + rotor.A1 * om**2) - 1.0, 1.0, 1e4)
    nu_c = math.sqrt(rotor.A2 + rotor.A1 * om_c**2)
    other = rotor.lambda_x if free == "lag" else rotor.lambda_beta
    return rotor.A3 / (nu_c * other) if other > 0 else math.nan


@dataclass(frozen=True)
class MinimumDamping:
    """Least damping of one damper that keeps the rotor stable over the operating range.

    Attributes
    ----------
    free : {"lag", "pylon"}
    value : float
        Least ``lambda_beta`` (lag) or ``lambda_x`` (pylon; ``lambda_y`` keeps
        its ratio to ``lambda_x``); ``nan`` if none up to the search limit.
    approximate : float
        The report's criterion (Fig. 10): real equation through ``w_f = 1``.
    deutsch : float
        Deutsch's product criterion (isotropic pylon), ``nan`` elsewhere.
    physical : dict or None
        The same in SI (``B_beta`` N m s/rad or ``B_x``, ``B_y`` N s/m) for a physical rotor.
    """

    free: str
    value: float
    approximate: float
    deutsch: float
    rotor: Rotor
    operating_range: tuple[float, float]
    physical: dict | None = None

    @property
    def deutsch_note(self) -> str | None:
        """Why Deutsch's criterion does not apply (:func:`deutsch_damping`); ``None`` when it does."""
        if math.isfinite(self.deutsch):
            return None
        r = self.rotor
        return ("anisotropic pylon (s != 1 or mu != 1)" if not r.isotropic
                else "A1 >= 1: no coalescence of the lag and pylon modes" if r.A1 >= 1
                else "fewer than 3 blades" if r.blades < 3
                else f"the other damper ({'lambda_x' if self.free == 'lag' else 'lambda_beta'}) is zero")

    def to_dict(self) -> dict:
        """JSON-ready fields (the vocabulary of :mod:`coleman.io.text`).

        ``value``, ``report_criterion`` and ``deutsch_criterion`` are damping
        ratios (``None`` where missing, with ``deutsch_note`` saying why
        Deutsch's criterion does not apply); ``operating_range`` is two speed
        points; ``physical`` maps each SI damper to ``{"value", "unit"}``.
        """
        from ..core.results import speed_record

        nan = lambda x: None if x is None or not math.isfinite(x) else x  # noqa: E731
        from ..io.rotor_file import KEY_DIMENSIONS
        from ..io.units import DIMENSIONS

        phys = None if self.physical is None else {
            k: {"value": float(v), "unit": DIMENSIONS[KEY_DIMENSIONS[k]][0]} for k, v in self.physical.items()}
        r = self.rotor
        return dict(free=self.free, value=nan(self.value), report_criterion=nan(self.approximate),
                    deutsch_criterion=nan(self.deutsch), deutsch_note=self.deutsch_note,
                    operating_range=[speed_record(w, r.w_r) for w in self.operating_range],
                    parameters=r.to_dict(), physical=phys)


def min_damping(rotor, free: str = "lag", operating_range=(0.0, 3.0), *, limit: float = 5.0) -> MinimumDamping:
    """Least lag (or pylon) damping for stability at every speed of the operating range.

    Parameters
    ----------
    rotor : Rotor or PhysicalRotor
        Holds the other damper's value.
    free : {"lag", "pylon"}
        The damper to size.
    operating_range : (lo, hi)
        Units of ``w_r`` (nondimensional rotor) or rad/s (physical rotor).
    limit : float
        Largest damping ratio searched, in ``(0, 1e12]`` (scanned in 200
        steps, then Brent's method on the first stabilising crossing).

    Notes
    -----
    The largest growth rate over the range is continuous in the damping; its
    zero is found by Brent's method, so at 0.99 times the result an unstable
    range remains and at 1.01 times none does.
    """
    from ..theory.damping import approximate_required_damping, least_stabilising_damping

    if free not in _FREE:
        raise ParameterError("free", free, "must be 'lag' or 'pylon'")
    if isinstance(limit, bool) or not isinstance(limit, (int, float)) or not 0 < limit <= MAX_PARAMETER:
        raise ParameterError("limit", limit, f"must be a number in (0, {MAX_PARAMETER:g}]")
    phys = None
    if hasattr(rotor, "to_rotor"):
        phys, rotor = rotor, rotor.to_rotor()
        lo, hi = (x / rotor.w_r for x in _check_range(operating_range))
    else:
        lo, hi = _check_range(operating_range)
    ratio = rotor.lambda_y / rotor.lambda_x if rotor.lambda_x > 0 else (1.0 if rotor.isotropic else 0.0)
    value = least_stabilising_damping(lambda lam: _with_damping(rotor, free, lam, ratio), hi,
                                      omega_min=max(lo, 1e-6), limit=limit)
    base = _with_damping(rotor, free, 0.0, ratio)
    pattern = {"lambda_beta": 1.0} if free == "lag" else {"lambda_x": 1.0, "lambda_y": ratio}
    approx = approximate_required_damping(base, pattern, lam_max=limit)
    deutsch = deutsch_damping(rotor, free)
    si = None
    if phys is not None and math.isfinite(value):
        if free == "lag":
            si = {"lag_damper": value * phys.inertia * rotor.w_r}
        else:
            si = {"damping_x": value * phys.total_mass_x * rotor.w_r,
                  "damping_y": value * ratio * phys.total_mass_y * rotor.w_r}
    return MinimumDamping(free, value, approx, deutsch, _with_damping(rotor, free, value if math.isfinite(value)
                                                                      else 0.0, ratio), (lo, hi), si)


def damping_tradeoff(rotor: Rotor, pylon_values, operating_range=(0.0, 3.0)) -> dict:
    """Least lag damping for each pylon damping (``lambda_x = lambda_y``), with Deutsch's curve.

    Returns ``{"lambda_x": [...], "lambda_beta": [...], "deutsch": [...]}``.

    Parameters
    ----------
    rotor : Rotor
        The other parameters; its pylon damping is replaced by each value.
    pylon_values : sequence of float
        Pylon damping ratios ``lambda_x = lambda_y``.
    operating_range : (lo, hi)
        Rotor speeds to keep stable (units of ``w_r``).

    Returns
    -------
    dict
        Lists keyed ``lambda_x``, ``lambda_beta`` (:func:`min_damping`),
        ``deutsch`` (:func:`deutsch_damping`) and ``report_criterion`` (Fig. 10).
    """
    xs = [float(v) for v in pylon_values]
    lag = [min_damping(rotor.replace(lambda_x=v, lambda_y=v), "lag", operating_range) for v in xs]
    return {"lambda_x": xs, "lambda_beta": [r.value for r in lag], "deutsch": [r.deutsch for r in lag],
            "report_criterion": [r.approximate for r in lag]}
