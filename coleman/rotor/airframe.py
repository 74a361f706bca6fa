"""A rotor on an airframe described by its modes at the hub (docs/airframe_modes.md).

Instead of one effective pylon mass and spring in each of ``x`` and ``y``
(:class:`~coleman.rotor.physical.PhysicalRotor`), the airframe is given by
``N`` normal modes (1 to :data:`MAX_MODES`), each with a natural frequency
``w_j``, a modal mass ``m_j`` and damping, all **without the blades**, and
the hub's displacement per unit modal coordinate:

* a translation mode: ``hub_x``, ``hub_y`` (dimensionless, metres of hub
  motion per metre of modal coordinate); its modal mass is in kg, its
  damping coefficient in N s/m;
* a rotation mode: ``hub_roll`` and/or ``hub_pitch`` (rad per unit modal
  coordinate) with ``hub_height`` [m], the height of the hub above the
  mode's axis of rotation; its modal mass is an inertia [kg m^2], its damping
  coefficient in N m s/rad.

Axes: ``x``, ``y`` horizontal and ``z`` up along the shaft, right-handed
(the rotor turns in the positive sense about ``z``, as ``psi = omega t``
does, docs/theory.md).  A right-handed rotation ``theta`` about ``x`` (roll)
moves a point at height ``h`` by ``-h theta`` in ``y``; a rotation about
``y`` (pitch) moves it by ``+h theta`` in ``x``.  So the hub moves by

    phi_x = hub_x + hub_height * hub_pitch,    phi_y = hub_y - hub_height * hub_roll

per unit modal coordinate (:attr:`AirframeMode.hub_shape`).

The blades see only the hub, so their equations are those of the pylon
model with ``x, y`` replaced by ``x_h = sum_j phi_xj q_j``,
``y_h = sum_j phi_yj q_j``; the modal equations get the blade forces
weighted by ``phi``.  :meth:`AirframeRotor.to_rotor` reduces the rotor to the
nondimensional :class:`ModalRotor` whose characteristic polynomial
(:class:`coleman.core.airframe.ModalPolynomial`) the analysis uses.
:func:`blades_off_modes` converts modes measured with the blades on (a
shake test) to the blades-off form.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import ParameterError, check_real
from .nondimensional import MAX_PARAMETER, MAX_W_R

__all__ = ["AirframeMode", "AirframeRotor", "ModalMode", "ModalRotor", "blades_off_modes", "MAX_MODES"]

MAX_MODES = 12
"""Largest number of airframe modes accepted (the determinant has degree ``2 N + 4``)."""

#: Relative tolerance under which two modes count as the same (frequency and hub direction).
_SAME = 1e-9




@dataclass(frozen=True)
class AirframeMode:
    """One normal mode of the airframe without the blades, and the hub's motion in it (SI units).

    Parameters
    ----------
    frequency : float
        Natural frequency ``w_j`` > 0 [rad/s], blades excluded.
    modal_mass : float
        ``m_j`` > 0: kg for a translation mode, kg m^2 for a rotation mode.
    damping_ratio : float, optional
        ``zeta_j >= 0``; the modal damper is ``c_j = 2 zeta_j m_j w_j``.
    damping : float, optional
        ``c_j >= 0`` directly (N s/m, or N m s/rad for a rotation mode); give at
        most one of ``damping_ratio`` and ``damping`` (neither: undamped).
    hub_x, hub_y : float
        Hub displacement per unit modal coordinate (translation mode).
    hub_roll, hub_pitch : float
        Rotation about ``x`` and ``y`` per unit modal coordinate [rad] (rotation mode).
    hub_height : float, optional
        Height of the hub above the rotation axis [m]; required with ``hub_roll``/``hub_pitch``.
    name : str, optional
        A label.

    Notes
    -----
    Sign conventions and the hub shape ``(phi_x, phi_y)`` are in the module
    docstring.  A mode is either a translation or a rotation mode, not both.
    """

    frequency: float
    modal_mass: float
    damping_ratio: float | None = None
    damping: float | None = None
    hub_x: float = 0.0
    hub_y: float = 0.0
    hub_roll: float = 0.0
    hub_pitch: float = 0.0
    hub_height: float | None = None
    name: str | None = None

    def __post_init__(self) -> None:
        setf = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        setf("frequency", check_real("frequency", self.frequency, positive=True))
        setf("modal_mass", check_real("modal_mass", self.modal_mass, positive=True))
        if self.damping_ratio is not None and self.damping is not None:
            raise ParameterError("damping", self.damping, "give damping_ratio or damping, not both")
        if self.damping_ratio is not None:
            setf("damping_ratio", check_real("damping_ratio", self.damping_ratio))
        if self.damping is not None:
            setf("damping", check_real("damping", self.damping))
        for k in ("hub_x", "hub_y", "hub_roll", "hub_pitch"):
            setf(k, check_real(k, getattr(self, k), signed=True))
        rotation = self.hub_roll != 0.0 or self.hub_pitch != 0.0
        if rotation:
            if self.hub_x != 0.0 or self.hub_y != 0.0:
                raise ParameterError("hub_roll" if self.hub_roll else "hub_pitch",
                                     self.hub_roll or self.hub_pitch,
                                     "a mode is a translation (hub_x, hub_y) or a rotation (hub_roll, hub_pitch "
                                     "with hub_height), not both")
            if self.hub_height is None:
                raise ParameterError("hub_height", None, "is required with hub_roll or hub_pitch "
                                     "(height of the hub above the mode's axis of rotation, m)")
        if self.hub_height is not None:
            setf("hub_height", check_real("hub_height", self.hub_height, signed=True))
            if not rotation:
                raise ParameterError("hub_height", self.hub_height, "is used only with hub_roll or hub_pitch")
        if self.name is not None and not isinstance(self.name, str):
            raise ParameterError("name", self.name, "must be a string")

    @property
    def rotation(self) -> bool:
        """``True`` for a rotation mode (``hub_roll``/``hub_pitch`` with ``hub_height``)."""
        return self.hub_roll != 0.0 or self.hub_pitch != 0.0

    @property
    def hub_shape(self) -> tuple[float, float]:
        """``(phi_x, phi_y)``: hub displacement [m] per unit modal coordinate (module docstring)."""
        if self.rotation:
            return (self.hub_height * self.hub_pitch, -self.hub_height * self.hub_roll)
        return (self.hub_x, self.hub_y)

    @property
    def participation(self) -> float:
        """``phi_x^2 + phi_y^2``: squared hub displacement per unit modal coordinate."""
        px, py = self.hub_shape
        return px * px + py * py

    @property
    def stiffness(self) -> float:
        """Modal stiffness ``k_j = m_j w_j^2``."""
        return self.modal_mass * self.frequency**2

    @property
    def damping_coefficient(self) -> float:
        """Modal damper ``c_j``: ``damping``, or ``2 zeta_j m_j w_j``, or 0."""
        if self.damping is not None:
            return self.damping
        if self.damping_ratio is not None:
            return 2.0 * self.damping_ratio * self.modal_mass * self.frequency
        return 0.0

    def to_dict(self) -> dict:
        """The fields that were given (``None`` left out), SI floats."""
        return {k: v for k, v in self.__dict__.items() if v is not None and not (k.startswith("hub_") and v == 0.0
                                                                                 and k != "hub_height")}


def _check_modes(modes) -> tuple[AirframeMode, ...]:
    if isinstance(modes, AirframeMode) or not hasattr(modes, "__iter__"):
        raise ParameterError("modes", modes, "must be a sequence of AirframeMode")
    modes = tuple(modes)
    if not 1 <= len(modes) <= MAX_MODES:
        raise ParameterError("modes", len(modes), f"must have 1 to {MAX_MODES} airframe modes")
    for j, m in enumerate(modes):
        if not isinstance(m, AirframeMode):
            raise ParameterError(f"modes[{j}]", m, "must be an AirframeMode")
    if all(m.participation == 0.0 for m in modes):
        raise ParameterError("hub_x", 0.0, "no airframe mode moves the hub (every hub_x, hub_y, hub_roll, hub_pitch "
                             "is 0): the rotor would be on a rigid support")
    for j, m in enumerate(modes):
        if m.participation == 0.0:
            continue
        pj = np.array(m.hub_shape) / math.sqrt(m.participation)
        for k in range(j):
            o = modes[k]
            if o.participation == 0.0:
                continue
            pk = np.array(o.hub_shape) / math.sqrt(o.participation)
            same_f = abs(m.frequency - o.frequency) <= _SAME * max(m.frequency, o.frequency)
            parallel = abs(pj[0] * pk[1] - pj[1] * pk[0]) <= _SAME
            if same_f and parallel:
                raise ParameterError(f"modes[{j}].frequency", m.frequency,
                                     f"duplicates modes[{k}] (same frequency and hub direction: "
                                     "the same mode given twice)")
    return modes


@dataclass(frozen=True)
class ModalMode:
    """One airframe mode in nondimensional form, normalised to unit hub displacement.

    Attributes
    ----------
    mass : float
        ``mu_j = m_j / (|phi_j|^2 M_ref)``: the mode's effective mass at the hub, blades excluded.
    frequency : float
        ``Omega_j = w_j / w_r``.
    damping : float
        ``lambda_j = c_j / (|phi_j|^2 M_ref w_r)`` (twice the damping ratio times ``mu_j Omega_j``).
    direction : float
        Angle of the hub's motion from ``x`` [rad]: ``phi_j / |phi_j| = (cos, sin)``.
    """

    mass: float
    frequency: float
    damping: float
    direction: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", check_real("mass", self.mass, positive=True))
        object.__setattr__(self, "frequency", check_real("frequency", self.frequency, positive=True))
        object.__setattr__(self, "damping", check_real("damping", self.damping))
        object.__setattr__(self, "direction", check_real("direction", self.direction, signed=True))
        for k in ("mass", "frequency", "damping"):
            if getattr(self, k) > MAX_PARAMETER:
                raise ParameterError(k, getattr(self, k), f"must be <= {MAX_PARAMETER:g}")
        for k in ("mass", "frequency"):
            if getattr(self, k) < 1.0 / MAX_PARAMETER:
                raise ParameterError(k, getattr(self, k), f"must be >= {1.0 / MAX_PARAMETER:g} (relative to the "
                                     "reference mode: beyond that the determinant loses the digits of its roots)")

    @property
    def hub(self) -> complex:
        """``phi / |phi|`` as the complex number ``cos + i sin`` (hub motion ``x + i y``)."""
        return complex(math.cos(self.direction), math.sin(self.direction))


@dataclass(frozen=True)
class ModalRotor:
    """Equal hinged blades (``n >= 3``) on an airframe given by modes, nondimensional.

    Speeds and whirl speeds are in units of ``w_r``; masses in units of
    ``M_ref``, the reference mode's effective hub mass with the blades as
    rigid masses (docs/airframe_modes.md).

    Parameters
    ----------
    A1, A2 : float
        As for :class:`~coleman.rotor.nondimensional.Rotor` (with this ``w_r``).
    A3 : float
        ``n m_b^2 b^2 / (2 M_ref I)``, ``0 <= A3 <= blade_mass_ratio / 2``.
    blade_mass_ratio : float
        ``e = n m_b / M_ref``, ``0 < e < 1``.
    modes : tuple of ModalMode
        The airframe modes that move the hub (1 to :data:`MAX_MODES`).
    lambda_beta : float
        ``B_beta / (I w_r)``.
    lambda_a : float
        ``B_a / (M_ref w_r)``, rotating-shaft damping on the hub's motion.
    blades : int
        ``n >= 3``.
    w_r : float or None
        Reference frequency [rad/s], for speeds in rpm, rad/s and Hz.
    """

    A1: float
    A2: float
    A3: float
    blade_mass_ratio: float
    modes: tuple[ModalMode, ...]
    lambda_beta: float = 0.0
    lambda_a: float = 0.0
    blades: int = 4
    w_r: float | None = None

    def __post_init__(self) -> None:
        setf = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731
        for k in ("A1", "A2", "A3", "lambda_beta", "lambda_a"):
            v = check_real(k, getattr(self, k))
            if v > MAX_PARAMETER:
                raise ParameterError(k, v, f"must be <= {MAX_PARAMETER:g}")
            setf(k, v)
        e = check_real("blade_mass_ratio", self.blade_mass_ratio, positive=True)
        if e < 1.0 / MAX_PARAMETER:
            raise ParameterError("blade_mass_ratio", e, f"must be >= {1.0 / MAX_PARAMETER:g} (n m_b / M_ref)")
        if e >= 1.0:
            raise ParameterError("blade_mass_ratio", e, "must be < 1 (n m_b / M_ref, M_ref includes the blades)")
        setf("blade_mass_ratio", e)
        if self.A3 > 0.5 * e * (1.0 + 1e-12):
            raise ParameterError("A3", self.A3, f"must be <= blade_mass_ratio / 2 = {0.5 * e:g} (m_b b^2 <= I)")
        modes = tuple(self.modes)
        if not 1 <= len(modes) <= MAX_MODES or not all(isinstance(m, ModalMode) for m in modes):
            raise ParameterError("modes", self.modes, f"must be 1 to {MAX_MODES} ModalMode")
        setf("modes", modes)
        n = self.blades
        if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 3:
            raise ParameterError("blades", n, "must be an integer >= 3 (airframe modes: constant coefficients "
                                 "in the fixed frame need three or more equal blades)")
        setf("blades", int(n))
        if self.w_r is not None:
            w = check_real("w_r", self.w_r, positive=True)
            if w > MAX_W_R:
                raise ParameterError("w_r", w, f"must be <= {MAX_W_R:g}")
            setf("w_r", w)

    @property
    def damped(self) -> bool:
        """``True`` when any damper acts (a mode's, the lag damper, the shaft damper)."""
        return self.lambda_beta > 0 or self.lambda_a > 0 or any(m.damping > 0 for m in self.modes)

    def nu2(self, omega):
        """Rotating lag natural frequency squared, ``A2 + A1 omega^2``."""
        return self.A2 + self.A1 * omega**2

    def undamped(self) -> "ModalRotor":
        """The same rotor with every damper removed."""
        return replace(self, lambda_beta=0.0, lambda_a=0.0,
                       modes=tuple(replace(m, damping=0.0) for m in self.modes))

    def to_dict(self) -> dict:
        """Plain-dict form (JSON-ready): the parameters and ``modes`` as a list of dicts."""
        return {"A1": self.A1, "A2": self.A2, "A3": self.A3, "blade_mass_ratio": self.blade_mass_ratio,
                "lambda_beta": self.lambda_beta, "lambda_a": self.lambda_a, "blades": self.blades,
                "w_r": self.w_r,
                "modes": [{"mass": m.mass, "frequency": m.frequency, "damping": m.damping,
                           "direction_deg": math.degrees(m.direction)} for m in self.modes]}


@dataclass(frozen=True)
class AirframeRotor:
    """Equal hinged blades on an airframe described by its modes at the hub (SI units).

    Parameters
    ----------
    blades : int
        ``n >= 3`` equal, equally spaced blades.
    blade_mass, hinge_offset, blade_cg_offset : float
        ``m_b`` [kg] > 0, ``a`` [m] >= 0, ``b`` [m] > 0, as for
        :class:`~coleman.rotor.physical.PhysicalRotor`.
    modes : tuple of AirframeMode
        1 to :data:`MAX_MODES` modes, blades excluded; at least one moves the hub.
    blade_radius_of_gyration, blade_inertia : float, optional
        ``r`` [m] or ``I`` [kg m^2], exactly one.
    lag_spring, lag_damper : float
        ``K_beta`` [N m/rad], ``B_beta`` [N m s/rad].
    shaft_damping : float
        ``B_a`` [N s/m], a damper turning with the shaft on the hub's motion.

    Notes
    -----
    The reference frequency is that of the first mode that moves the hub,
    with the blades as rigid masses at the hub:
    ``w_r^2 = k_1 / (m_1 + n m_b |phi_1|^2)``; ``M_ref = m_1/|phi_1|^2 + n m_b``
    (for one mode ``hub_x = 1`` this is the pylon's ``w_r`` and ``M_x``).
    """

    blades: int
    blade_mass: float
    hinge_offset: float
    blade_cg_offset: float
    modes: tuple[AirframeMode, ...] = field(default=())
    blade_radius_of_gyration: float | None = None
    blade_inertia: float | None = None
    lag_spring: float = 0.0
    lag_damper: float = 0.0
    shaft_damping: float = 0.0

    def __post_init__(self) -> None:
        setf = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731
        n = self.blades
        if isinstance(n, bool) or not isinstance(n, numbers.Real) or not float(n).is_integer():
            raise ParameterError("blades", n, "must be an integer")
        if n < 3:
            raise ParameterError("blades", n, "must be >= 3 with airframe modes (constant coefficients in the "
                                 "fixed frame need three or more equal blades)")
        setf("blades", int(n))
        for k in ("blade_mass", "blade_cg_offset"):
            setf(k, check_real(k, getattr(self, k), positive=True))
        for k in ("hinge_offset", "lag_spring", "lag_damper", "shaft_damping"):
            setf(k, check_real(k, getattr(self, k)))
        r, inertia = self.blade_radius_of_gyration, self.blade_inertia
        if (r is None) == (inertia is None):
            raise ParameterError("blade_radius_of_gyration", r, "give exactly one of blade_radius_of_gyration "
                                 "and blade_inertia")
        if r is not None:
            setf("blade_radius_of_gyration", check_real("blade_radius_of_gyration", r))
        else:
            i = check_real("blade_inertia", inertia, positive=True)
            if i < self.blade_mass * self.blade_cg_offset**2 * (1 - 1e-12):
                raise ParameterError("blade_inertia", inertia, "must be >= blade_mass * blade_cg_offset^2")
            setf("blade_inertia", i)
        setf("modes", _check_modes(self.modes))

    @property
    def inertia(self) -> float:
        """Blade inertia about the lag hinge, ``I = m_b (b^2 + r^2)`` [kg m^2]."""
        if self.blade_inertia is not None:
            return self.blade_inertia
        return self.blade_mass * (self.blade_cg_offset**2 + self.blade_radius_of_gyration**2)

    @property
    def reference_mode(self) -> int:
        """Index of the mode that sets ``w_r`` and ``M_ref``: the first that moves the hub."""
        return next(j for j, m in enumerate(self.modes) if m.participation > 0.0)

    @property
    def reference_mass(self) -> float:
        """``M_ref = m_1 / |phi_1|^2 + n m_b`` [kg] (class notes)."""
        m = self.modes[self.reference_mode]
        return m.modal_mass / m.participation + self.blades * self.blade_mass

    @property
    def reference_frequency(self) -> float:
        """``w_r = sqrt(k_1 / (m_1 + n m_b |phi_1|^2))`` [rad/s] (class notes)."""
        m = self.modes[self.reference_mode]
        return math.sqrt(m.stiffness / (m.modal_mass + self.blades * self.blade_mass * m.participation))

    def to_rotor(self) -> ModalRotor:
        """The nondimensional :class:`ModalRotor` (docs/airframe_modes.md, "Nondimensional form").

        ``A1 = m_b a b / I``, ``A2 = K_beta / (I w_r^2)``,
        ``A3 = n m_b^2 b^2 / (2 M_ref I)``, ``e = n m_b / M_ref``,
        ``lambda_beta = B_beta / (I w_r)``, ``lambda_a = B_a / (M_ref w_r)``;
        each mode ``mu_j = m_j / (|phi_j|^2 M_ref)``, ``Omega_j = w_j / w_r``,
        ``lambda_j = c_j / (|phi_j|^2 M_ref w_r)``.  Modes that do not move the
        hub are left out: they do not couple with the rotor.
        """
        wr, M = self.reference_frequency, self.reference_mass
        if not 0.0 < wr <= MAX_W_R or not math.isfinite(M):
            raise ParameterError("frequency", self.modes[self.reference_mode].frequency,
                                 f"gives w_r = {wr:.3g} rad/s, out of (0, {MAX_W_R:g}]")
        mb, b, I = self.blade_mass, self.blade_cg_offset, self.inertia
        physical = {"mass": "modal_mass", "frequency": "frequency", "damping": "damping", "direction": "hub_x"}
        modes = []
        for j, m in enumerate(self.modes):
            p2 = m.participation
            if p2 == 0.0:
                continue
            px, py = m.hub_shape
            try:
                modes.append(ModalMode(mass=m.modal_mass / (p2 * M), frequency=m.frequency / wr,
                                       damping=m.damping_coefficient / (p2 * M * wr),
                                       direction=math.atan2(py, px) + 0.0))
            except ParameterError as err:  # name the field of this rotor, with what it gave
                key = physical[err.name]
                if key == "damping" and m.damping is None:
                    key = "damping_ratio"
                raise ParameterError(f"modes[{j}].{key}", getattr(m, key), f"gives the nondimensional "
                                     f"{err.name} = {err.value!r}, which {err.reason}") from None
        ref = f"modes[{self.reference_mode}].modal_mass"
        blame = {"A1": "hinge_offset", "A2": "lag_spring", "lambda_beta": "lag_damper", "lambda_a": "shaft_damping",
                 "A3": ref, "blade_mass_ratio": ref}
        try:
            return ModalRotor(A1=mb * self.hinge_offset * b / I, A2=self.lag_spring / (I * wr * wr),
                              A3=self.blades * mb * mb * b * b / (2.0 * M * I), blade_mass_ratio=self.blades * mb / M,
                              modes=tuple(modes), lambda_beta=self.lag_damper / (I * wr),
                              lambda_a=self.shaft_damping / (M * wr), blades=self.blades, w_r=wr)
        except ParameterError as err:
            key = blame.get(err.name)
            if key is None:
                raise
            value = self.modes[self.reference_mode].modal_mass if key == ref else getattr(self, key)
            raise ParameterError(key, value, f"gives {err.name} = {err.value!r}, which {err.reason}") from None

    def to_dict(self) -> dict:
        """SI floats keyed by field name, ``modes`` as a list of :meth:`AirframeMode.to_dict`."""
        d = {k: v for k, v in self.__dict__.items() if v is not None and k != "modes"}
        d["modes"] = [m.to_dict() for m in self.modes]
        return d


def blades_off_modes(modes_on, blades: int, blade_mass: float) -> tuple[AirframeMode, ...]:
    """Airframe modes measured with the blades on (a shake test) in the blades-off form the model wants.

    In a shake test the blades ride on the hub as rigid masses, so the
    measured modes (frequency ``W_j``, modal mass ``M_j``, hub shape
    ``psi_j``, modal damper ``C_j``) are those of the airframe plus ``n m_b``
    at the hub.  In those modal coordinates the airframe without the blades
    has stiffness ``K = diag(M_j W_j^2)``, damping ``C = diag(C_j)`` and mass

        M_off = diag(M_j) - n m_b (psi_x psi_x^T + psi_y psi_y^T)

    (docs/airframe_modes.md, "Modes measured with the blades on").  Its
    normal modes (``K v = w^2 M_off v``) are returned, scaled so that each
    keeps the hub displacement per unit coordinate of the measured mode it
    comes from (largest component of ``v``), with modal mass ``v^T M_off v``,
    the same kind (translation or rotation) and ``damping = v^T C v`` (the
    off-diagonal part of the transformed damping, which modal damping cannot
    hold, is dropped; it is zero for one mode, and for damping proportional
    to mass and stiffness).  For one mode this is
    ``m_off = m_on - n m_b |psi|^2`` with the stiffness kept, so
    ``w_off = W sqrt(m_on / m_off)``.

    Parameters
    ----------
    modes_on : sequence of AirframeMode
        The measured modes (blades on), translation or rotation modes.
    blades : int
        Number of blades ``n``.
    blade_mass : float
        ``m_b`` [kg].

    Returns
    -------
    tuple of AirframeMode
        The blades-off modes, in increasing frequency.

    Raises
    ------
    ParameterError
        When the blade mass is not smaller than what a mode carries at the hub
        (``M_off`` not positive definite).
    """
    modes_on = _check_modes(modes_on)
    n = check_real("blades", blades, positive=True)
    mb = check_real("blade_mass", blade_mass, positive=True)
    shapes = np.array([m.hub_shape for m in modes_on])          # (N, 2)
    Mon = np.diag([m.modal_mass for m in modes_on])
    K = np.diag([m.stiffness for m in modes_on])
    C = np.diag([m.damping_coefficient for m in modes_on])
    Moff = Mon - n * mb * shapes @ shapes.T
    try:
        Lc = np.linalg.cholesky(Moff)
    except np.linalg.LinAlgError:
        j = int(np.argmin(np.diag(Moff)))
        raise ParameterError(f"modes[{j}].modal_mass", modes_on[j].modal_mass,
                             f"must exceed the blades' share at the hub, n m_b |phi|^2 = "
                             f"{n * mb * float(shapes[j] @ shapes[j]):.6g} (blades-on modal mass)") from None
    Li = np.linalg.inv(Lc)
    w2, U = np.linalg.eigh(Li @ K @ Li.T)
    V = Li.T @ U                                                  # K V = M_off V diag(w2)
    out = []
    for k in np.argsort(w2):
        v = V[:, k]
        j = int(np.argmax(np.abs(v)))
        v = v / v[j]                                              # unit weight on the measured mode j
        src = modes_on[j]
        mass = float(v @ Moff @ v)
        freq = math.sqrt(max(float(w2[k]), 0.0))
        c = float(v @ C @ v)
        phi = v @ shapes                                          # hub displacement per unit coordinate
        if src.rotation and np.any(phi != 0.0):
            h = src.hub_height
            kw = dict(hub_pitch=float(phi[0] / h), hub_roll=float(-phi[1] / h), hub_height=h)
        else:
            kw = dict(hub_x=float(phi[0]), hub_y=float(phi[1]))
        out.append(AirframeMode(frequency=freq, modal_mass=mass, damping=c if c > 0 else None,
                                name=None if src.name is None else f"{src.name} (blades off)", **kw))
    return tuple(out)
