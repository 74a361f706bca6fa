"""Nonlinear lag-damper laws and their describing functions (docs/limit_cycles.md).

A lag damper acts between the hub and the blade on the lag rate
``betadot`` (rad/s): it applies the moment ``M(betadot)`` (N m) about the lag
hinge, in parallel with the rotor's linear damper ``B_beta betadot``
(``PhysicalRotor.lag_damper``, docs/theory.md eq. 21).  Every law here is
SI-valued and numeric (numpy only).

Each law has

* :meth:`~DamperLaw.moment` -- the moment at given lag rates (vectorised),
  for the time simulation (:func:`coleman.floquet.simulate.simulate`); the
  elastomeric law, defined by its response to harmonic motion only, has none;
* :meth:`~DamperLaw.equivalent` -- the describing function of a harmonic
  lag motion ``beta = A sin(nu t)``: the equivalent viscous damping
  ``B_eq = a_1 / (A nu)`` [N m s/rad] and stiffness ``K_eq = b_1 / A``
  [N m/rad], where ``a_1 cos(nu t) + b_1 sin(nu t)`` is the first harmonic of
  the moment (docs/limit_cycles.md, "Describing functions").

=================  =========================================  ==========================================
law                moment ``M(v)``, ``v = betadot``           ``(B_eq, K_eq)`` at amplitude ``A``, ``V = A nu``
=================  =========================================  ==========================================
``linear``         ``B v``                                    ``(B, 0)``
``friction``       ``M_f tanh(v / eps)``                      ``(4 M_f / (pi V), 0)`` (Coulomb limit)
``relief-valve``   ``C_1 v`` up to ``|M| = M_r``, then slope  ``(C_2 + (C_1 - C_2) N(v_r / V), 0)``,
                   ``C_2``                                    ``v_r = M_r / C_1``
``elastomeric``    none (frequency-domain table)              ``(K''(A) / nu, K'(A))``
=================  =========================================  ==========================================

with the saturation function ``N(r) = (2/pi) (asin r + r sqrt(1 - r^2))`` for
``r < 1`` and ``1`` for ``r >= 1``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, check_real

__all__ = ["DamperLaw", "LinearLaw", "FrictionLaw", "ReliefValveLaw", "ElastomericLaw", "LAW_KINDS",
           "saturation_describing_function"]

#: The law kinds, as a rotor file names them (``[lag_damper_law] kind = ...``).
LAW_KINDS = ("linear", "friction", "relief-valve", "elastomeric")




def _harmonic_args(amplitude, frequency) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(amplitude, dtype=float)
    f = np.asarray(frequency, dtype=float)
    if np.any(~np.isfinite(a)) or np.any(a <= 0):
        raise ParameterError("amplitude", amplitude, "lag amplitudes must be finite and > 0 [rad]")
    if np.any(~np.isfinite(f)) or np.any(f <= 0):
        raise ParameterError("frequency", frequency, "lag frequencies must be finite and > 0 [rad/s]")
    return np.broadcast_arrays(a, f)


def saturation_describing_function(r) -> np.ndarray:
    """First-harmonic gain of the unit saturation ``clip(V cos t, -v_r, v_r)`` for ``r = v_r / V``.

    ``N(r) = (2/pi) (asin r + r sqrt(1 - r^2))`` for ``0 <= r < 1`` and ``1``
    for ``r >= 1`` (docs/limit_cycles.md, "Relief valve").

    Parameters
    ----------
    r : float or array_like
        Ratio of the saturation level to the input amplitude, ``>= 0``.

    Returns
    -------
    ndarray
        ``N(r)`` in ``[0, 1]``, the shape of ``r``.
    """
    r = np.minimum(np.asarray(r, dtype=float), 1.0)
    return np.where(r >= 1.0, 1.0, (2.0 / math.pi) * (np.arcsin(r) + r * np.sqrt(np.maximum(0.0, 1.0 - r * r))))


class DamperLaw:
    """A lag-damper law: the moment at a lag rate and its describing function (module docstring).

    Subclasses set :attr:`kind` and implement :meth:`moment` (unless
    :attr:`time_domain` is false), :meth:`equivalent` and :meth:`to_dict`.
    """

    kind: str = ""
    #: Whether :meth:`moment` exists (a law given as a function of the lag rate).
    time_domain: bool = True

    def moment(self, rate):
        """Damper moment [N m] at the lag rates ``rate`` [rad/s] (vectorised), opposing the motion.

        Parameters
        ----------
        rate : float or array_like
            Lag rates ``betadot`` [rad/s].

        Returns
        -------
        ndarray
            Moments, the shape of ``rate``.
        """
        raise NotImplementedError

    def equivalent(self, amplitude, frequency) -> tuple[np.ndarray, np.ndarray]:
        """Describing function of the harmonic lag motion ``beta = A sin(nu t)``.

        Parameters
        ----------
        amplitude : float or array_like
            Lag amplitude ``A`` > 0 [rad].
        frequency : float or array_like
            Lag frequency ``nu`` > 0 [rad/s] (broadcast with ``amplitude``).

        Returns
        -------
        damping : ndarray
            Equivalent viscous damping ``B_eq`` [N m s/rad].
        stiffness : ndarray
            Equivalent stiffness ``K_eq`` [N m/rad].
        """
        raise NotImplementedError

    def to_dict(self) -> dict:
        """``{"kind": ..., <parameter>: {"value": ..., "unit": ...}, ...}`` (the JSON vocabulary, SI)."""
        raise NotImplementedError


def _q(value: float, unit: str) -> dict:
    return {"value": float(value), "unit": unit}


@dataclass(frozen=True)
class LinearLaw(DamperLaw):
    """A linear (viscous) lag damper, ``M = B betadot``: the describing function is ``(B, 0)`` exactly.

    Parameters
    ----------
    damping : float
        ``B`` >= 0 [N m s/rad].
    """

    damping: float
    kind = "linear"

    def __post_init__(self) -> None:
        object.__setattr__(self, "damping", check_real("damping", self.damping))

    def moment(self, rate):
        """``B betadot`` [N m] (see :meth:`DamperLaw.moment`)."""
        return self.damping * np.asarray(rate, dtype=float)

    def equivalent(self, amplitude, frequency):
        """``(B, 0)`` at every amplitude and frequency (see :meth:`DamperLaw.equivalent`)."""
        a, _ = _harmonic_args(amplitude, frequency)
        return np.full(a.shape, self.damping), np.zeros(a.shape)

    def to_dict(self) -> dict:
        """Kind and ``damping`` (see :meth:`DamperLaw.to_dict`)."""
        return {"kind": self.kind, "damping": _q(self.damping, "N*m*s/rad")}


@dataclass(frozen=True)
class FrictionLaw(DamperLaw):
    """A friction (Coulomb) lag damper, regularised for the time simulation.

    ``M = M_f tanh(betadot / eps)``.  Its describing function is that of the
    Coulomb law ``M_f sign(betadot)``, ``B_eq = 4 M_f / (pi A nu)``,
    ``K_eq = 0``; the regularised law's differs from it by
    ``pi^2 eps^2 / (24 (A nu)^2)`` relatively, for ``A nu >> eps``
    (docs/limit_cycles.md, "Friction").

    Parameters
    ----------
    friction_moment : float
        ``M_f`` > 0 [N m], the slipping moment.
    regularisation : float
        ``eps`` > 0 [rad/s], the lag rate over which the moment changes sign.
    """

    friction_moment: float
    regularisation: float
    kind = "friction"

    def __post_init__(self) -> None:
        object.__setattr__(self, "friction_moment", check_real("friction_moment", self.friction_moment, positive=True))
        object.__setattr__(self, "regularisation", check_real("regularisation", self.regularisation, positive=True))

    def moment(self, rate):
        """``M_f tanh(betadot / eps)`` [N m] (see :meth:`DamperLaw.moment`)."""
        return self.friction_moment * np.tanh(np.asarray(rate, dtype=float) / self.regularisation)

    def equivalent(self, amplitude, frequency):
        """``(4 M_f / (pi A nu), 0)`` for ``amplitude`` ``A`` [rad] and ``frequency`` ``nu`` [rad/s].

        See :meth:`DamperLaw.equivalent` and the class notes.
        """
        a, f = _harmonic_args(amplitude, frequency)
        return 4.0 * self.friction_moment / (math.pi * a * f), np.zeros(a.shape)

    def to_dict(self) -> dict:
        """Kind, ``friction_moment`` and ``regularisation`` (see :meth:`DamperLaw.to_dict`)."""
        return {"kind": self.kind, "friction_moment": _q(self.friction_moment, "N*m"),
                "regularisation": _q(self.regularisation, "rad/s")}


@dataclass(frozen=True)
class ReliefValveLaw(DamperLaw):
    """A bilinear (relief-valve) lag damper.

    ``M = C_1 betadot`` while ``|M| <= M_r``; beyond the relief rate
    ``v_r = M_r / C_1`` the slope is ``C_2``:
    ``M = sign(v) (M_r + C_2 (|v| - v_r))``.  Equivalently
    ``M = C_2 v + (C_1 - C_2) clip(v, -v_r, v_r)``, whose describing function
    is ``B_eq = C_2 + (C_1 - C_2) N(v_r / (A nu))``, ``K_eq = 0``
    (:func:`saturation_describing_function`).  A relief valve has
    ``C_2 < C_1``; ``C_2 > C_1`` (a progressive damper) is accepted too.

    Parameters
    ----------
    slope : float
        ``C_1`` > 0 [N m s/rad], below the relief moment.
    relief_slope : float
        ``C_2`` >= 0 [N m s/rad], above it.
    relief_moment : float
        ``M_r`` > 0 [N m] (a relief force ``F_r`` on an arm ``r`` is ``M_r = F_r r``,
        :meth:`from_force`).
    """

    slope: float
    relief_slope: float
    relief_moment: float
    kind = "relief-valve"

    def __post_init__(self) -> None:
        object.__setattr__(self, "slope", check_real("slope", self.slope, positive=True))
        object.__setattr__(self, "relief_slope", check_real("relief_slope", self.relief_slope))
        object.__setattr__(self, "relief_moment", check_real("relief_moment", self.relief_moment, positive=True))

    @classmethod
    def from_force(cls, slope: float, relief_slope: float, relief_force: float, arm: float) -> "ReliefValveLaw":
        """The law with ``M_r = relief_force * arm``.

        Parameters
        ----------
        slope, relief_slope : float
            ``C_1`` > 0 and ``C_2`` >= 0 [N m s/rad].
        relief_force : float
            ``F_r`` > 0 [N], the damper force at which the valve opens.
        arm : float
            ``r`` > 0 [m], the damper's moment arm about the lag hinge.
        """
        f = check_real("relief_force", relief_force, positive=True)
        r = check_real("arm", arm, positive=True)
        return cls(slope, relief_slope, f * r)

    @property
    def relief_rate(self) -> float:
        """``v_r = M_r / C_1`` [rad/s], the lag rate at which the valve opens."""
        return self.relief_moment / self.slope

    def moment(self, rate):
        """``C_2 v + (C_1 - C_2) clip(v, -v_r, v_r)`` [N m] (see :meth:`DamperLaw.moment`)."""
        v = np.asarray(rate, dtype=float)
        vr = self.relief_rate
        return self.relief_slope * v + (self.slope - self.relief_slope) * np.clip(v, -vr, vr)

    def equivalent(self, amplitude, frequency):
        """``(C_2 + (C_1 - C_2) N(v_r / (A nu)), 0)`` for ``amplitude`` ``A`` [rad] and ``frequency`` ``nu`` [rad/s].

        See :meth:`DamperLaw.equivalent`.
        """
        a, f = _harmonic_args(amplitude, frequency)
        n = saturation_describing_function(self.relief_rate / (a * f))
        return self.relief_slope + (self.slope - self.relief_slope) * n, np.zeros(a.shape)

    def to_dict(self) -> dict:
        """Kind, the two slopes and ``relief_moment`` (see :meth:`DamperLaw.to_dict`)."""
        return {"kind": self.kind, "slope": _q(self.slope, "N*m*s/rad"),
                "relief_slope": _q(self.relief_slope, "N*m*s/rad"), "relief_moment": _q(self.relief_moment, "N*m")}


@dataclass(frozen=True)
class ElastomericLaw(DamperLaw):
    """An elastomeric lag damper given by its complex stiffness ``K' + i K''`` against lag amplitude.

    The table gives, at each lag amplitude ``A_j``, the storage stiffness
    ``K'`` and the loss stiffness ``K''`` [N m/rad] measured in harmonic
    motion; between the amplitudes they are interpolated linearly, beyond
    the table's ends they are held at the end values.  The describing function
    is ``K_eq = K'(A)``, ``B_eq = K''(A) / nu`` (the loss moment ``K'' A`` is in
    phase with the rate ``A nu``).  The table's frequency dependence is not
    modelled: it stands for measurements near the lag frequency.  The law has
    no time-domain form (:attr:`time_domain` is false).

    Parameters
    ----------
    amplitude : sequence of float
        ``A_j`` > 0 [rad], strictly increasing, at least two.
    storage_stiffness : sequence of float
        ``K'(A_j)`` >= 0 [N m/rad].
    loss_stiffness : sequence of float
        ``K''(A_j)`` >= 0 [N m/rad].
    """

    amplitude: tuple[float, ...]
    storage_stiffness: tuple[float, ...]
    loss_stiffness: tuple[float, ...]
    kind = "elastomeric"
    time_domain = False

    def __post_init__(self) -> None:
        cols = {}
        for name in ("amplitude", "storage_stiffness", "loss_stiffness"):
            vals = getattr(self, name)
            if isinstance(vals, (str, bytes)) or not hasattr(vals, "__len__"):
                raise ParameterError(name, vals, "must be a sequence of numbers (one per table row)")
            cols[name] = tuple(check_real(f"{name}[{j}]", v, positive=(name == "amplitude"))
                               for j, v in enumerate(vals))
            object.__setattr__(self, name, cols[name])
        m = len(cols["amplitude"])
        if m < 2:
            raise ParameterError("amplitude", self.amplitude, "needs at least two table rows")
        for name in ("storage_stiffness", "loss_stiffness"):
            if len(cols[name]) != m:
                raise ParameterError(name, getattr(self, name), f"has {len(cols[name])} entries; amplitude has {m}")
        a = cols["amplitude"]
        for j in range(1, m):
            if not a[j] > a[j - 1]:
                raise ParameterError(f"amplitude[{j}]", a[j], f"must be > amplitude[{j - 1}] = {a[j - 1]:g} "
                                     "(the table must be sorted by increasing amplitude)")

    def moment(self, rate):
        """Not defined: the law is a frequency-domain description (raises :class:`ParameterError`)."""
        raise ParameterError("lag_damper_law", self.kind, "has no time-domain form (a table of the response to "
                             "harmonic motion); simulate a linear, friction or relief-valve law")

    def equivalent(self, amplitude, frequency):
        """``(K''(A) / nu, K'(A))`` for ``amplitude`` ``A`` [rad] and ``frequency`` ``nu`` [rad/s], from the table.

        See :meth:`DamperLaw.equivalent`.
        """
        a, f = _harmonic_args(amplitude, frequency)
        amp = np.array(self.amplitude)
        k1 = np.interp(a, amp, np.array(self.storage_stiffness))
        k2 = np.interp(a, amp, np.array(self.loss_stiffness))
        return k2 / f, k1

    def to_dict(self) -> dict:
        """Kind and the table: ``amplitude`` in rad and deg, stiffnesses in N m/rad (see :meth:`DamperLaw.to_dict`)."""
        return {"kind": self.kind,
                "amplitude": {"rad": list(self.amplitude), "deg": [math.degrees(v) for v in self.amplitude]},
                "storage_stiffness": {"value": list(self.storage_stiffness), "unit": "N*m/rad"},
                "loss_stiffness": {"value": list(self.loss_stiffness), "unit": "N*m/rad"}}
