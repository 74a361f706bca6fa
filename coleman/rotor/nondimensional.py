"""The nondimensional rotor: Coleman's parameters plus damping ratios.

Definitions (docs/theory.md; ``I = m_b (b^2 + r^2)``, ``M_x = m_x + n m_b``,
``w_r = sqrt(K_x / M_x)``):

=============== ====================================  ==========================
``A1``          ``m_b a b / I``                       centrifugal lag stiffening
``A2``          ``K_beta / (I w_r^2)``                lag spring
``A3``          ``n m_b^2 b^2 / (2 M_x I)``           pylon-blade coupling
``s``           ``K_y / K_x``                         stiffness ratio, may be inf
``mu``          ``M_y / M_x``                         mass ratio (1 in the report)
``lambda_x``    ``B_x / (M_x w_r)``                   pylon damping, x
``lambda_y``    ``B_y / (M_y w_r)``                   pylon damping, y
``lambda_beta`` ``B_beta / (I w_r)``                  lag damping
``lambda_a``    ``B_a / (M_x w_r)``                   rotating-shaft damping
=============== ====================================  ==========================

Speeds and whirl frequencies are measured in ``w_r``; ``nu^2 = A2 + A1 omega^2``
is the rotating lag frequency squared.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

from ..errors import FloquetRequired, ParameterError

__all__ = ["Rotor", "MAX_PARAMETER", "MAX_W_R"]

MAX_PARAMETER = 1e12
"""Largest ``A1``, ``A2``, ``mu``, damping ratio and finite ``s`` accepted (documented bound).

Eq. 31's coefficients are products of up to four of them, so beyond this they
lose the digits the roots need and, near ``1e77``, overflow; ``s = inf`` is
the exact rigid limit."""

MAX_W_R = 1e150
"""Largest reference frequency ``w_r`` [rad/s] accepted: speeds in rpm stay finite."""


def _finite(name: str, value: float, *, lo: float = 0.0, allow_inf: bool = False, strict: bool = False,
            hi: float = MAX_PARAMETER) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(name, value, "must be a real number")
    try:
        v = float(value)
    except OverflowError:  # an int beyond the float range
        raise ParameterError(name, value, "is out of the floating-point range") from None
    if math.isnan(v):
        raise ParameterError(name, value, "must not be NaN")
    if math.isinf(v) and not (allow_inf and v > 0):
        raise ParameterError(name, value, "must be finite")
    if v < lo or (strict and v == lo):
        raise ParameterError(name, value, f"must be {'>' if strict else '>='} {lo:g}")
    if hi < v < math.inf:
        raise ParameterError(name, value, f"must be <= {hi:g}" + (" (or inf)" if allow_inf else ""))
    return v


@dataclass(frozen=True)
class Rotor:
    """A hinged-blade rotor on a pylon, in Coleman's nondimensional form.

    Parameters
    ----------
    A1, A2, A3 : float
        The report's parameters (eq. 25 notation, definitions in the module
        docstring).  ``0 <= A3 < min(1, mu) / 2`` is required physically
        (the blades cannot outweigh the pylon's total mass).
    s : float
        Stiffness ratio ``K_y / K_x``; ``math.inf`` (rigid in y) and ``0`` are
        exact limits.
    mu : float
        ``M_y / M_x``; the report's charts use 1.
    lambda_x, lambda_y, lambda_beta, lambda_a : float
        Damping ratios, nonnegative.
    blades : int
        Number of blades ``n >= 1``.  ``n >= 3`` uses the fixed-frame
        determinant (eq. 31); ``n = 1, 2`` need an isotropic pylon and use the
        rotating frame (eq. 33, 38).
    w_r : float or None
        Reference frequency ``sqrt(K_x / M_x)`` in rad/s, when known; used only
        to report speeds in rad/s, Hz and rpm.  At most :data:`MAX_W_R`.

    Notes
    -----
    ``A1``, ``A2``, ``mu``, the damping ratios and a finite ``s`` are at most
    :data:`MAX_PARAMETER` (``1e12``); larger values raise
    :class:`~coleman.errors.ParameterError` naming the parameter.
    """

    A1: float
    A2: float
    A3: float
    s: float = 1.0
    mu: float = 1.0
    lambda_x: float = 0.0
    lambda_y: float = 0.0
    lambda_beta: float = 0.0
    lambda_a: float = 0.0
    blades: int = 4
    w_r: float | None = None

    def __post_init__(self) -> None:
        for name in ("A1", "A2", "lambda_x", "lambda_y", "lambda_beta", "lambda_a"):
            object.__setattr__(self, name, _finite(name, getattr(self, name)))
        object.__setattr__(self, "s", _finite("s", self.s, allow_inf=True))
        object.__setattr__(self, "mu", _finite("mu", self.mu, strict=True))
        a3 = _finite("A3", self.A3)
        if a3 >= 0.5 * min(1.0, self.mu):
            raise ParameterError("A3", self.A3, f"must be < min(1, mu)/2 = {0.5 * min(1.0, self.mu):g} "
                                 "(blade mass cannot exceed the total pylon mass)")
        object.__setattr__(self, "A3", a3)
        n = self.blades
        if isinstance(n, bool) or not isinstance(n, int):
            if isinstance(n, float) and n.is_integer():
                n = int(n)
            else:
                raise ParameterError("blades", self.blades, "must be an integer")
        if n < 1:
            raise ParameterError("blades", self.blades, "must be >= 1")
        object.__setattr__(self, "blades", n)
        if self.w_r is not None:
            object.__setattr__(self, "w_r", _finite("w_r", self.w_r, strict=True, hi=MAX_W_R))
        if n < 3 and not self.isotropic:
            raise FloquetRequired(
                f"blades = {n} on an anisotropic pylon (s={self.s:g}, mu={self.mu:g}, "
                f"lambda_x={self.lambda_x:g}, lambda_y={self.lambda_y:g}) has periodic coefficients; "
                "Floquet analysis is needed"
            )

    @property
    def isotropic(self) -> bool:
        """``True`` when the pylon has polar symmetry (``s = mu = 1``, ``lambda_x = lambda_y``)."""
        return self.s == 1.0 and self.mu == 1.0 and self.lambda_x == self.lambda_y

    @property
    def damped(self) -> bool:
        """``True`` when any damping ratio is positive."""
        return any(v > 0 for v in (self.lambda_x, self.lambda_y, self.lambda_beta, self.lambda_a))

    def nu2(self, omega):
        """Rotating lag natural frequency squared, ``A2 + A1 omega^2``."""
        return self.A2 + self.A1 * omega**2

    def replace(self, **changes) -> "Rotor":
        """A copy with some parameters changed (validated again)."""
        return replace(self, **changes)

    def undamped(self) -> "Rotor":
        """The same rotor with every damping ratio set to zero."""
        return self.replace(lambda_x=0.0, lambda_y=0.0, lambda_beta=0.0, lambda_a=0.0)

    def to_dict(self) -> dict:
        """Plain-dict form; ``s = inf`` is written as the string ``"inf"`` for JSON."""
        d = asdict(self)
        if math.isinf(d["s"]):
            d["s"] = "inf"
        return d
