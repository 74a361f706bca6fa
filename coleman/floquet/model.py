"""Individual-blade rotor model: every blade with its own parameters and azimuth.

This is the model for rotors without polar symmetry (docs/theory.md, "Where the
theory stops"): one lag damper inoperative or degraded, a mistuned lag spring,
dissimilar or unequally spaced blades, and one or two blades on an anisotropic
pylon.  Its equations (fixed frame: periodic coefficients; rotating frame on
an isotropic pylon: constant coefficients) come from
:mod:`coleman.symbolic.blades` through the generated
``coleman/_generated/blades.py``.

Any consistent set of units may be used (SI throughout the docs); speeds are
then in rad per unit time.  :meth:`BladedRotor.from_rotor` builds a rotor in
the report's nondimensional units (``w_r = 1``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from .._generated import blades as gen
from ..errors import ParameterError, check_real
from ..rotor.lag_dampers import INTERBLADE_STEPS, MIN_BLADES
from ..rotor.physical import PhysicalRotor
from ..rotor.nondimensional import Rotor
from ..rotor.pylon import PylonRest, PylonX

__all__ = ["Blade", "BladedRotor"]




@dataclass(frozen=True)
class Blade:
    """One hinged blade (docs/theory.md symbols; any consistent units).

    Parameters
    ----------
    mass : float
        ``m_b`` > 0.
    hinge_offset : float
        ``a`` >= 0, lag-hinge radius.
    cg_offset : float
        ``b`` > 0, hinge to blade centre of mass.
    inertia : float
        ``I`` about the hinge, ``>= m_b b^2`` (eq. 18: ``I = m_b (b^2 + r^2)``).
    lag_spring, lag_damper : float
        ``K_beta``, ``B_beta`` >= 0.
    azimuth : float
        Azimuth offset ``phi_k`` [rad] of the blade at ``t = 0``.
    """

    mass: float
    hinge_offset: float
    cg_offset: float
    inertia: float
    lag_spring: float = 0.0
    lag_damper: float = 0.0
    azimuth: float = 0.0

    def __post_init__(self) -> None:
        for f, pos in (("mass", True), ("hinge_offset", False), ("cg_offset", True), ("inertia", True),
                       ("lag_spring", False), ("lag_damper", False)):
            object.__setattr__(self, f, check_real(f, getattr(self, f), positive=pos))
        if isinstance(self.azimuth, bool) or not isinstance(self.azimuth, (int, float, np.integer, np.floating)) \
                or not math.isfinite(float(self.azimuth)):
            raise ParameterError("azimuth", self.azimuth, "must be a finite angle in radians")
        object.__setattr__(self, "azimuth", float(self.azimuth))
        if self.inertia < self.mass * self.cg_offset**2 * (1 - 1e-12):
            raise ParameterError("inertia", self.inertia,
                                 f"must be >= m_b b^2 = {self.mass * self.cg_offset**2:.6g} (I = m_b (b^2 + r^2))")

    @property
    def args(self) -> tuple[float, ...]:
        """``(m_b, a, b, I, K_beta, B_beta)`` in the order of the generated code."""
        return self.mass, self.hinge_offset, self.cg_offset, self.inertia, self.lag_spring, self.lag_damper


@dataclass(frozen=True)
class _BladeTuple:
    blades: tuple[Blade, ...]


@dataclass(frozen=True)
class _InterbladeTuples:
    interblade_dampers: tuple[float, ...] = ()
    interblade2_dampers: tuple[float, ...] = ()


#: The :class:`BladedRotor` field of each inter-blade damper and the blade step it spans.
_TUPLES = {"interblade_dampers": 1, "interblade2_dampers": 2}


class _IndividualBlades:
    """What every individual-blade rotor does with its ``blades`` and inter-blade dampers
    (:class:`BladedRotor` on a pylon, :class:`~coleman.floquet.airframe_model.ModalBladedRotor` on airframe modes)."""

    def with_blade(self, index: int, **changes):
        """A copy with blade ``index`` changed, e.g. ``with_blade(0, lag_damper=0)``.

        Parameters
        ----------
        index : int
            Blade index ``0 .. n-1``.
        **changes
            :class:`Blade` fields.
        """
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or not 0 <= index < len(self.blades):
            raise ParameterError("index", index, f"must be a blade index 0 .. {len(self.blades) - 1}")
        blades = list(self.blades)
        blades[index] = replace(blades[index], **changes)
        return replace(self, blades=tuple(blades))

    @property
    def n(self) -> int:
        """Number of blades."""
        return len(self.blades)

    def lag_coupling(self) -> np.ndarray:
        """The inter-blade dampers' ``n x n`` block of the damping matrix on the lag rates (eq. D1).

        Each damper ``C`` between blades ``k`` and ``j`` adds the generated
        ``interblade_pair(C)``, ``C [[1, -1], [-1, 1]]``, on ``(k, j)``; the
        hub-to-blade dampers ``B_beta`` are not included.  The same in the
        fixed and the rotating frame (lag angles are relative to the blades).
        """
        return _lag_coupling(self)


@dataclass(frozen=True)
class BladedRotor(_IndividualBlades, _InterbladeTuples, PylonRest, PylonX, _BladeTuple):
    """A rotor of individual blades on a pylon (eqs. 15-21 without polar symmetry).

    Parameters
    ----------
    blades : sequence of Blade
        At least one.
    pylon_mass_x, pylon_mass_y : float
        ``m_x``, ``m_y`` > 0, the pylon's effective masses **without** the blades.
    stiffness_x, stiffness_y : float
        ``K_x``, ``K_y`` >= 0 (finite).
    damping_x, damping_y, shaft_damping : float
        ``B_x``, ``B_y``, ``B_a`` >= 0; ``B_a`` acts in the rotating shaft (eq. 21).
    interblade_dampers, interblade2_dampers : sequence of float
        Empty (none) or one rotational coefficient [N m s/rad] per blade:
        entry ``k`` is the damper between blades ``k`` and ``k + 1`` (or
        ``k + 2``), indices mod ``n``, on their relative lag rate
        (docs/theory.md, "Lag damper attachments", eq. D1); ``0`` is an
        inoperative damper.  They need ``n >= 3`` (``n >= 5``).

    Notes
    -----
    Generalised coordinates are ``q = [x, y, beta_0, ..., beta_{n-1}]`` in the
    fixed frame, or ``[X, Y, beta_0, ...]`` in the frame rotating with the
    shaft.
    """

    def __post_init__(self) -> None:
        _check_blades(self)
        self._pylon_y_defaults()
        for f, pos in (("pylon_mass_x", True), ("pylon_mass_y", True), ("stiffness_x", False),
                       ("stiffness_y", False), ("damping_x", False), ("damping_y", False),
                       ("shaft_damping", False)):
            object.__setattr__(self, f, check_real(f, getattr(self, f), positive=pos))
        _check_interblade(self)

    # ------------------------------------------------------------ construction
    @classmethod
    def from_physical(cls, rotor: PhysicalRotor) -> "BladedRotor":
        """Equal, equally spaced blades from a :class:`~coleman.rotor.physical.PhysicalRotor` (SI)."""
        if not isinstance(rotor, PhysicalRotor):
            raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
        if math.isinf(rotor.stiffness_y):
            raise ParameterError("stiffness_y", rotor.stiffness_y,
                                 "must be finite for the individual-blade model (use a large value)")
        n = rotor.blades
        blades = tuple(Blade(rotor.blade_mass, rotor.hinge_offset, rotor.blade_cg_offset, rotor.inertia,
                             rotor.lag_spring, rotor.lag_damper, 2 * math.pi * k / n) for k in range(n))
        ib = {f: (getattr(rotor, name),) * n if getattr(rotor, name) > 0 else ()
              for f, name in zip(_TUPLES, INTERBLADE_STEPS)}
        return cls(blades, rotor.pylon_mass_x, rotor.stiffness_x, rotor.pylon_mass_y, rotor.stiffness_y,
                   rotor.damping_x, rotor.damping_y, rotor.shaft_damping, **ib)

    @classmethod
    def from_rotor(cls, rotor: Rotor) -> "BladedRotor":
        """A realisation of a nondimensional :class:`~coleman.rotor.Rotor`; see :meth:`nondimensional`."""
        if not isinstance(rotor, Rotor):
            raise ParameterError("rotor", rotor, "must be a Rotor")
        return cls.nondimensional(rotor.A1, rotor.A2, rotor.A3, s=rotor.s, mu=rotor.mu, lambda_x=rotor.lambda_x,
                                  lambda_y=rotor.lambda_y, lambda_beta=rotor.lambda_beta, lambda_a=rotor.lambda_a,
                                  blades=rotor.blades)

    @classmethod
    def nondimensional(cls, A1: float, A2: float, A3: float, *, s: float = 1.0, mu: float = 1.0,
                       lambda_x: float = 0.0, lambda_y: float = 0.0, lambda_beta: float = 0.0,
                       lambda_a: float = 0.0, blades: int = 4) -> "BladedRotor":
        """Equal, equally spaced blades with the report's parameters (eq. 25), in units with ``w_r = 1``.

        Unlike :class:`~coleman.rotor.nondimensional.Rotor` this accepts one or two blades on
        an anisotropic pylon.  The realisation: ``M_x = 1``, ``K_x = 1``,
        ``I = 1`` and point-mass blades (``r = 0``), so ``m_b b = sqrt(2 A3 / n)``
        from ``A3 = n m_b^2 b^2 / (2 M_x I)``, ``m_b = 2 A3 / n``,
        ``b = 1 / (m_b b)``, ``a = A1 / (m_b b)``, ``K_beta = A2``; the pylon
        masses ``m_x = 1 - 2 A3`` and ``m_y = mu - 2 A3`` must be > 0
        (physically ``A3 <= 1/2``).  Speeds are then the report's ``omega``
        and growth rates ``-Im w`` in units of ``w_r``.
        """
        vals = dict(A1=A1, A2=A2, A3=A3, s=s, mu=mu, lambda_x=lambda_x, lambda_y=lambda_y,
                    lambda_beta=lambda_beta, lambda_a=lambda_a)
        for k, v in vals.items():
            vals[k] = check_real(k, v, positive=k in ("A3", "mu"))
        if isinstance(blades, bool) or not isinstance(blades, (int, np.integer)) or not 1 <= blades <= 64:
            raise ParameterError("blades", blades, "must be an integer 1 .. 64")
        n = int(blades)
        S = math.sqrt(2 * vals["A3"] / n)
        mb = S * S
        for name, m in (("A3", 1 - 2 * vals["A3"]), ("mu", vals["mu"] - 2 * vals["A3"])):
            if m <= 0:
                raise ParameterError(name, vals[name], "leaves no pylon mass (need A3 < 1/2 and mu > 2 A3)")
        blade_list = tuple(Blade(mb, vals["A1"] / S, 1 / S, 1.0, vals["A2"], vals["lambda_beta"], 2 * math.pi * k / n)
                           for k in range(n))
        return cls(blade_list, 1 - 2 * vals["A3"], 1.0, vals["mu"] - 2 * vals["A3"], vals["s"], vals["lambda_x"],
                   vals["lambda_y"] * vals["mu"], vals["lambda_a"])

    # ------------------------------------------------------------- properties
    @property
    def dof(self) -> int:
        """Degrees of freedom ``2 + n``."""
        return 2 + self.n

    @property
    def isotropic(self) -> bool:
        """Equal pylon mass, stiffness and damping in x and y: constant coefficients in the rotating frame."""
        return (self.pylon_mass_x == self.pylon_mass_y and self.stiffness_x == self.stiffness_y
                and self.damping_x == self.damping_y)

    @property
    def blade_mass_total(self) -> float:
        """``sum m_b`` over the blades; ``M_x = m_x + sum m_b`` (:attr:`total_mass_x`)."""
        return sum(b.mass for b in self.blades)

    # --------------------------------------------------------------- matrices
    def _pylon(self, omega):
        return gen.fixed_pylon(omega, self.pylon_mass_x, self.pylon_mass_y, self.stiffness_x, self.stiffness_y,
                               self.damping_x, self.damping_y, self.shaft_damping)

    def _blade_arrays(self) -> tuple[np.ndarray, ...]:
        """Per-blade parameters as arrays ``(m_b, a, b, I, K_beta, B_beta)`` and azimuths."""
        return _blade_arrays(self.blades)

    def fixed_matrices(self, t, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``M(t), C(t), K(t)`` of ``M q'' + C q' + K q = 0`` in the fixed frame.

        Periodic with period ``2 pi / omega``.  ``t`` may be an array; the
        matrices are then stacked along the leading axes.  All blades are
        evaluated in one broadcast call of the generated code.
        """
        return _assemble_fixed(self, self._pylon(omega), t, omega)

    def rotating_matrices(self, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Constant ``M, C, K`` in the frame rotating with the shaft (isotropic pylon only)."""
        if not self.isotropic:
            raise ParameterError("pylon", "anisotropic",
                                 "the rotating frame has constant coefficients only on an isotropic pylon")
        N = self.dof
        out = [np.zeros((N, N)) for _ in range(3)]
        for mat, p in zip(out, gen.rotating_pylon(omega, self.pylon_mass_x, self.stiffness_x, self.damping_x,
                                                  self.shaft_damping)):
            mat[:2, :2] = p
        for k, bl in enumerate(self.blades):
            idx = np.ix_([0, 1, 2 + k], [0, 1, 2 + k])
            for mat, p in zip(out, gen.rotating_blade(bl.azimuth, omega, *bl.args)):
                mat[idx] += p
        out[1][2:, 2:] += self.lag_coupling()
        return tuple(out)

    def to_dict(self) -> dict:
        """Plain floats; ``BladedRotor(**d)`` with ``blades=[Blade(**b) ...]`` rebuilds it."""
        d = asdict(self)
        d["blades"] = [asdict(b) for b in self.blades]
        for f in _TUPLES:
            d[f] = list(d[f])
        return d


def _check_blades(rotor) -> None:
    """Validate ``rotor.blades`` (a non-empty sequence of :class:`Blade`) and store it as a tuple."""
    blades = tuple(rotor.blades)
    if not blades or not all(isinstance(b, Blade) for b in blades):
        raise ParameterError("blades", rotor.blades, "must be a non-empty sequence of Blade")
    object.__setattr__(rotor, "blades", blades)


def _check_interblade(rotor) -> None:
    """Validate the inter-blade damper tuples of ``rotor`` (one coefficient per blade, or none)."""
    n = len(rotor.blades)
    for f, step in _TUPLES.items():
        raw = getattr(rotor, f)
        if isinstance(raw, (str, bytes)) or not hasattr(raw, "__len__"):
            raise ParameterError(f, raw, f"must be a sequence of {n} coefficients (or empty)")
        vals = tuple(check_real(f"{f}[{k}]", v) for k, v in enumerate(raw))
        if vals and len(vals) != n:
            raise ParameterError(f, raw, f"must have one coefficient per blade ({n}) or none")
        if any(vals) and n < MIN_BLADES[step]:
            raise ParameterError(f, raw, f"needs at least {MIN_BLADES[step]} blades")
        object.__setattr__(rotor, f, vals)


def _lag_coupling(rotor) -> np.ndarray:
    """The ``n x n`` inter-blade damping block of ``rotor`` (:meth:`BladedRotor.lag_coupling`)."""
    n = len(rotor.blades)
    D = np.zeros((n, n))
    for f, step in _TUPLES.items():
        for k, c in enumerate(getattr(rotor, f)):
            j = (k + step) % n
            D[np.ix_([k, j], [k, j])] += gen.interblade_pair(c)[0]
    return D


def _blade_arrays(blades) -> tuple[np.ndarray, ...]:
    """Per-blade parameters as arrays ``(m_b, a, b, I, K_beta, B_beta)`` and azimuths."""
    cols = np.array([bl.args for bl in blades]).T
    return (*cols, np.array([bl.azimuth for bl in blades]))


def _assemble_fixed(rotor, pylon, t, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``M(t), C(t), K(t)`` on ``[x, y, beta_0, ...]``: the hub matrices ``pylon`` plus every blade.

    ``pylon`` is ``(M, C, K)`` on ``[x, y]`` (2 x 2 each); the blades are
    evaluated in one broadcast call of the generated ``fixed_blade``, and the
    inter-blade dampers (:func:`_lag_coupling`) are added to the lag block.
    """
    t = np.asarray(t, dtype=float)
    N = 2 + len(rotor.blades)
    *params, azimuth = _blade_arrays(rotor.blades)
    psi = omega * t[..., None] + azimuth
    diag = np.arange(2, N)
    out = []
    for p, blade in zip(pylon, gen.fixed_blade(psi, omega, *params)):
        mat = np.zeros(t.shape + (N, N))
        mat[..., :2, :2] = p + blade[..., :2, :2].sum(axis=-3)
        mat[..., :2, 2:] = np.swapaxes(blade[..., :2, 2], -1, -2)
        mat[..., 2:, :2] = blade[..., 2, :2]
        mat[..., diag, diag] = blade[..., 2, 2]
        out.append(mat)
    out[1][..., 2:, 2:] += _lag_coupling(rotor)
    return tuple(out)
