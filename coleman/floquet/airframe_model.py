"""Individual blades on an airframe given by its modes at the hub.

docs/airframe_modes.md, "The individual-blade model".

:class:`ModalBladedRotor` is :class:`~coleman.floquet.model.BladedRotor` with
the pylon replaced by the airframe modes of
:class:`~coleman.rotor.airframe.AirframeRotor`: the rotor for a helicopter
described by its airframe modes whose blades differ (one lag damper
inoperative, a mistuned lag spring, dissimilar or unequally spaced blades,
an inter-blade damper missing), which the constant-coefficient analysis of
:mod:`coleman.core.airframe` cannot take (it needs polar symmetry).

Generalised coordinates ``q = [q_1, ..., q_N, beta_0, ..., beta_{n-1}]``:
the ``N`` modal coordinates, then the lag angles, in the fixed frame.  The
hub moves by ``[x_h, y_h] = Phi [q_1 .. q_N]``, ``Phi`` the ``2 x N`` matrix
of the modes' hub shapes (:attr:`AirframeMode.hub_shape
<coleman.rotor.airframe.AirframeMode.hub_shape>`).  The blades' generated
matrices on ``[x, y, beta_k]`` (:func:`coleman._generated.blades.fixed_blade`,
the same as for the pylon) and the rotating-shaft damper ``B_a`` (the
``B_a`` terms of the generated ``fixed_pylon``, which acts on the hub's
motion as before) are assembled on ``[x, y, beta_0, ...]`` and carried to
``q`` by the constant change of coordinates

    M_q = P^T M P + diag(m_j, 0),  C_q = P^T C P + diag(c_j, 0),  K_q = P^T K P + diag(m_j w_j^2, 0),

``P = blockdiag(Phi, 1_n)``, exact since the hub constraint is linear and
constant (Lagrange's equations for ``q_j`` get the blade forces on the hub
weighted by the mode shape).  The inter-blade dampers act on the lag block,
unchanged.

The coefficients are periodic; they are constant in the rotating frame only
for an airframe that is the same in every direction at the hub, which the
model does not try to detect (:attr:`ModalBladedRotor.isotropic` is
``False``), so :func:`~coleman.floquet.exponents.floquet_exponents` uses the monodromy
matrix (``"auto"``) or Hill's method.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._generated import blades as gen
from ..errors import ParameterError, check_real
from ..rotor.airframe import AirframeMode, AirframeRotor, _check_modes
from .model import Blade, _assemble_fixed, _check_blades, _check_interblade, _IndividualBlades

__all__ = ["ModalBladedRotor"]


@dataclass(frozen=True)
class ModalBladedRotor(_IndividualBlades):
    """Individual blades on an airframe described by its modes at the hub (any consistent units, SI in the docs).

    Parameters
    ----------
    blades : sequence of Blade
        At least one, each with its own parameters and azimuth.
    modes : sequence of AirframeMode
        1 to :data:`~coleman.rotor.airframe.MAX_MODES` airframe modes,
        blades excluded; at least one moves the hub.  A mode that does not
        move the hub stays in the model, uncoupled.
    shaft_damping : float
        ``B_a`` >= 0, a damper turning with the shaft on the hub's motion (eq. 21).
    interblade_dampers, interblade2_dampers : sequence of float
        As for :class:`~coleman.floquet.model.BladedRotor`: empty, or one
        coefficient per blade, entry ``k`` between blades ``k`` and ``k + 1``
        (``k + 2``) (eq. D1); ``0`` is an inoperative damper.

    Notes
    -----
    Coordinates ``q = [q_1, ..., q_N, beta_0, ..., beta_{n-1}]`` in the
    fixed frame; equations in the module docstring and
    docs/airframe_modes.md, "The individual-blade model".
    """

    blades: tuple[Blade, ...]
    modes: tuple[AirframeMode, ...]
    shaft_damping: float = 0.0
    interblade_dampers: tuple[float, ...] = ()
    interblade2_dampers: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        _check_blades(self)
        object.__setattr__(self, "modes", _check_modes(self.modes))
        object.__setattr__(self, "shaft_damping", check_real("shaft_damping", self.shaft_damping))
        _check_interblade(self)

    # ------------------------------------------------------------ construction
    @classmethod
    def from_airframe(cls, rotor: AirframeRotor) -> "ModalBladedRotor":
        """Equal, equally spaced blades on the airframe modes of an :class:`~coleman.rotor.airframe.AirframeRotor`.

        Blade ``k`` at azimuth ``2 pi k / n``, every blade with the rotor's
        ``m_b, a, b, I, K_beta, B_beta``; the modes and ``B_a`` as given.
        Then :meth:`with_blade` makes the blades differ.

        Parameters
        ----------
        rotor : AirframeRotor

        Returns
        -------
        ModalBladedRotor
        """
        if not isinstance(rotor, AirframeRotor):
            raise ParameterError("rotor", rotor, "must be an AirframeRotor")
        n = rotor.blades
        blades = tuple(Blade(rotor.blade_mass, rotor.hinge_offset, rotor.blade_cg_offset, rotor.inertia,
                             rotor.lag_spring, rotor.lag_damper, 2 * math.pi * k / n) for k in range(n))
        return cls(blades, rotor.modes, rotor.shaft_damping)

    # ------------------------------------------------------------- properties
    @property
    def dof(self) -> int:
        """Degrees of freedom ``N + n`` (modes, then lag angles)."""
        return len(self.modes) + self.n

    @property
    def isotropic(self) -> bool:
        """``False``: constant coefficients in the rotating frame are not assumed (module docstring)."""
        return False

    @property
    def blade_mass_total(self) -> float:
        """``sum m_b`` over the blades."""
        return sum(b.mass for b in self.blades)

    @property
    def hub_shapes(self) -> np.ndarray:
        """``Phi``, ``2 x N``: column ``j`` is mode ``j``'s hub shape ``(phi_x, phi_y)``.

        From :attr:`AirframeMode.hub_shape <coleman.rotor.airframe.AirframeMode.hub_shape>`.
        """
        return np.array([m.hub_shape for m in self.modes], dtype=float).T

    @property
    def reference_frequency(self) -> float:
        """``w_r = sqrt(k_1 / (m_1 + sum m_b |phi_1|^2))``: the first mode that moves the hub, blades at the hub.

        The same as :attr:`AirframeRotor.reference_frequency
        <coleman.rotor.airframe.AirframeRotor.reference_frequency>` for equal blades.
        """
        m = next(m for m in self.modes if m.participation > 0.0)
        return math.sqrt(m.stiffness / (m.modal_mass + self.blade_mass_total * m.participation))

    # --------------------------------------------------------------- matrices
    def mean_mass(self) -> np.ndarray:
        """Period-averaged fixed-frame mass matrix on ``q`` (:mod:`coleman.floquet.branches`).

        ``diag(m_j) + (sum m_b) Phi^T Phi`` on the modes, ``diag(I_k)`` on the
        lag angles (the hub-blade terms average to zero over a revolution).

        Returns
        -------
        ndarray, ``(N + n, N + n)``
        """
        N, Phi = len(self.modes), self.hub_shapes
        out = np.zeros((self.dof, self.dof))
        out[:N, :N] = np.diag([m.modal_mass for m in self.modes]) + self.blade_mass_total * (Phi.T @ Phi)
        out[N:, N:] = np.diag([b.inertia for b in self.blades])
        return out

    def fixed_matrices(self, t, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``M(t), C(t), K(t)`` of ``M q'' + C q' + K q = 0`` on ``q = [q_1 .. q_N, beta_0 ..]``, fixed frame.

        Periodic with period ``2 pi / omega`` (module docstring: ``P^T (.) P``
        of the blades and ``B_a`` on ``[x, y, beta]``, plus the modal matrices).

        Parameters
        ----------
        t : float or array_like
            Times; the matrices are stacked along the leading axes.
        omega : float
            Rotor speed.

        Returns
        -------
        M, C, K : ndarray, ``t.shape + (N + n, N + n)``
        """
        shaft = gen.fixed_pylon(omega, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, self.shaft_damping)
        hub = _assemble_fixed(self, shaft, t, omega)
        N, n = len(self.modes), self.n
        P = np.zeros((2 + n, N + n))
        P[:2, :N] = self.hub_shapes
        P[2:, N:] = np.eye(n)
        own = ([m.modal_mass for m in self.modes], [m.damping_coefficient for m in self.modes],
               [m.stiffness for m in self.modes])
        out = []
        for X, d in zip(hub, own):
            Y = P.T @ X @ P
            Y[..., np.arange(N), np.arange(N)] += d
            out.append(Y)
        return tuple(out)

    def rotating_matrices(self, omega: float):
        """Not available: the rotating frame is not assumed constant-coefficient (:attr:`isotropic`).

        Raises
        ------
        ParameterError
            Always; use ``method="monodromy"`` or ``"hill"``.
        """
        raise ParameterError("method", "rotating", "needs an isotropic pylon; an airframe given by modes is "
                             "analysed by the monodromy matrix or Hill's method")

    def to_dict(self) -> dict:
        """Plain floats: ``blades`` and ``modes`` as lists of dicts, ``shaft_damping`` and the inter-blade dampers.

        ``ModalBladedRotor(blades=[Blade(**b) ...], modes=[AirframeMode(**m) ...], ...)`` rebuilds it.
        """
        from dataclasses import asdict

        return {"blades": [asdict(b) for b in self.blades], "modes": [m.to_dict() for m in self.modes],
                "shaft_damping": self.shaft_damping, "interblade_dampers": list(self.interblade_dampers),
                "interblade2_dampers": list(self.interblade2_dampers)}
