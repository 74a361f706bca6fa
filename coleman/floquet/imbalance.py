"""Imbalance of a hinged-blade rotor: a hub imbalance, heavier blades, and the 1/rev force they make.

docs/theory.md, "Imbalance response", eqs. R1-R4.  Two sources, one force:

* a **hub imbalance** :class:`HubImbalance`, ``U = m e`` at an angle ``theta`` on the hub (turning
  with it), whose mass is part of the pylon masses ``m_x``, ``m_y``; it adds the force
  ``U omega^2 e^{i (omega t + theta)}`` on the hub (eq. R2);
* **unequal blades**: the steady centrifugal forces of the undeflected blades sum to
  ``omega^2 S e^{i omega t}`` with ``S = sum_k m_k (a_k + b_k) e^{i phi_k}`` (eq. R3,
  :func:`rotor_imbalance`), zero for equal, equally spaced blades.  A blade made heavier by a point
  mass is :func:`add_blade_mass`.

Both force the hub in the fixed frame once per revolution: ``(Q_x + i Q_y) = F e^{i omega t}``,
``F = omega^2 (U e^{i theta} + S)`` (eq. R4, :func:`imbalance_force`).  Any consistent units (SI in
the docs: ``U`` in kg m).
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, replace

from ..errors import ParameterError, check_real
from .model import Blade, BladedRotor

__all__ = ["HubImbalance", "rotor_imbalance", "imbalance_force", "add_blade_mass"]


@dataclass(frozen=True)
class HubImbalance:
    """An imbalance on the hub: mass times eccentricity ``U = m e`` at angle ``theta`` (eq. R1).

    Parameters
    ----------
    magnitude : float
        ``U`` >= 0 [kg m].
    angle : float
        ``theta`` [rad]: the imbalance's azimuth at ``t = 0``, from the fixed ``x`` axis (where blade 0
        is at ``t = 0`` unless its azimuth is offset), in the sense of rotation.
    """

    magnitude: float
    angle: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "magnitude", check_real("magnitude", self.magnitude))
        object.__setattr__(self, "angle", check_real("angle", self.angle, signed=True))

    @property
    def vector(self) -> complex:
        """``U e^{i theta}`` [kg m]."""
        return self.magnitude * cmath.exp(1j * self.angle)


def rotor_imbalance(rotor: BladedRotor) -> complex:
    """The blades' mass imbalance ``S = sum_k m_k (a_k + b_k) e^{i phi_k}`` [kg m] (eq. R3).

    Parameters
    ----------
    rotor : BladedRotor

    Returns
    -------
    complex
        Exactly zero where the sum is below ``1e-13`` of ``sum_k m_k (a_k + b_k)`` (equal, equally
        spaced blades, whose sum is zero but for rounding).
    """
    moments = [b.mass * (b.hinge_offset + b.cg_offset) for b in rotor.blades]
    S = complex(sum(u * cmath.exp(1j * b.azimuth) for u, b in zip(moments, rotor.blades)))
    return 0j if abs(S) <= 1e-13 * sum(moments) else S


def imbalance_force(rotor: BladedRotor, omega: float, hub: HubImbalance | None = None) -> complex:
    """``F`` of the hub force ``Q_x + i Q_y = F e^{i omega t}``: ``omega^2 (U e^{i theta} + S)`` (eq. R4).

    Parameters
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed [rad per time unit].
    hub : HubImbalance, optional
        The hub imbalance (none by default).

    Returns
    -------
    complex
    """
    u = 0.0 if hub is None else hub.vector
    return omega * omega * (u + rotor_imbalance(rotor))


def add_blade_mass(rotor: BladedRotor, index: int, mass: float, radius: float | None = None) -> BladedRotor:
    """``rotor`` with a point mass ``mass`` on blade ``index``, at ``radius`` from its lag hinge (eq. R5).

    The blade becomes ``m' = m + dm``, ``b' = (m b + dm rho) / m'`` and ``I' = I + dm rho^2`` about
    the hinge (the point mass on the blade's axis, which passes through the hinge and the blade's
    centre of mass).  ``radius=None`` puts it at the blade's centre of mass (``rho = b``: ``b``
    unchanged); a ``rho`` other than ``b`` also moves the centre of mass (a mass-moment offset).

    Parameters
    ----------
    rotor : BladedRotor
    index : int
        Blade ``0 .. n-1``.
    mass : float
        ``dm`` > 0.
    radius : float, optional
        ``rho`` > 0 from the lag hinge, outwards along the blade.

    Returns
    -------
    BladedRotor
    """
    if not isinstance(rotor, BladedRotor):
        raise ParameterError("rotor", rotor, "must be a BladedRotor")
    if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < rotor.n:
        raise ParameterError("index", index, f"must be a blade index 0 .. {rotor.n - 1}")
    dm = check_real("blade mass", mass, positive=True)
    bl: Blade = rotor.blades[index]
    rho = bl.cg_offset if radius is None else check_real("blade mass radius", radius, positive=True)
    m = bl.mass + dm
    b = (bl.mass * bl.cg_offset + dm * rho) / m
    inertia = bl.inertia + dm * rho * rho
    if not math.isfinite(inertia):
        raise ParameterError("blade mass", mass, "gives a blade inertia out of the floating-point range")
    blades = list(rotor.blades)
    blades[index] = replace(bl, mass=m, cg_offset=b, inertia=max(inertia, m * b * b))
    return replace(rotor, blades=tuple(blades))
