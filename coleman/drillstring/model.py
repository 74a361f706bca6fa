"""The bottom-hole assembly between two stabilizers in the borehole (docs/drillstring.md, eqs. B1-B7).

:class:`Drillstring` holds the physical parameters (SI floats) and derives the modal mass and stiffness
of the first bending mode, the fluid's added mass and the nondimensional groups of eq. (B7);
:func:`parameter_matrix` lays those groups out for many runs at once (one column per run), as the
vectorised right-hand side (:mod:`coleman.drillstring.rhs`) reads them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ..errors import ParameterError, check_real

__all__ = ["Drillstring", "PARAMETERS", "parameter_matrix"]

#: Rows of :func:`parameter_matrix`: the nondimensional groups of eq. (B7) and the solver's regularisations.
PARAMETERS = ("eta", "eps", "zeta_s", "k0", "nu", "cw", "pe", "xi", "z2", "mu_s", "mu_c", "r_s", "r_c", "s_eps",
              "j", "kt", "ct", "mua", "ka", "ca", "v", "rigid_t", "rigid_a")


def _positive_or_inf(name: str, value) -> float:
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value == math.inf:
        return math.inf
    return check_real(name, value, positive=True)


@dataclass(frozen=True)
class Drillstring:
    """A BHA between two stabilizers in a borehole, pulled out while rotating (docs/drillstring.md).

    Parameters
    ----------
    length : float
        Distance between the stabilizers ``L`` [m], > 0.
    outer_diameter : float
        Collar (BHA) diameter ``D_c`` [m], > 0.
    stabilizer_diameter : float
        ``D_s`` [m], ``D_c <= D_s <= D_h`` (``D_s = D_h``: full-gauge stabilizers, no dead band).
    borehole_diameter : float
        ``D_h`` [m], ``> D_c``.
    eccentricity : float
        Unbalance ``e`` of the centre of mass [m], >= 0.
    inner_diameter : float
        Bore of the collar [m], ``0 <= d < D_c``.
    youngs_modulus, density : float
        Of the collar [Pa], [kg/m^3], > 0.
    support_stiffness : float
        ``k_0`` [N/m] >= 0: lateral stiffness of the drill pipe and supports above the BHA, acting at every
        deflection (eq. B3; 0: the seed's dead band, nothing restores the BHA inside the stabilizer clearance).
    wall_stiffness, wall_damping : float
        ``k_w`` [N/m] > 0, ``c_w`` [N s/m] >= 0 (eq. B4).
    wall_friction, stabilizer_friction : float
        ``mu_c``, ``mu_s`` >= 0 (eq. B5).
    fluid_density : float
        ``rho_f`` [kg/m^3] >= 0, for the added mass.
    added_mass : float or None
        ``m_f`` [kg]; ``None``: the confined-annulus value of assumption 6.
    drag : float
        ``c_f`` [kg/m] >= 0, quadratic fluid drag (eq. B6).
    linear_damping : float
        ``c`` [N s/m] >= 0.
    torsional_stiffness, torsional_damping : float
        ``k_t`` [N m/rad] (> 0, ``inf``: rigid pipe, ``phi = Omega t``), ``c_t`` [N m s/rad] >= 0.
    polar_inertia : float or None
        ``J`` [kg m^2] about the geometric axis; ``None``: the collar's own plus ``m e^2``.
    axial_stiffness, axial_damping : float
        ``k_a`` [N/m] (> 0, ``inf``: rigid, ``x_3 = V t``), ``c_a`` [N s/m] >= 0.
    axial_mass : float or None
        ``m_a`` [kg]; ``None``: the collar's mass ``rho A L``.
    name : str or None

    Raises
    ------
    ParameterError
        Naming the field: a non-positive size, negative friction or damping, a stabilizer larger than the
        borehole or smaller than the collar, a collar that does not fit the borehole.
    """

    length: float
    outer_diameter: float
    stabilizer_diameter: float
    borehole_diameter: float
    eccentricity: float = 0.0
    inner_diameter: float = 0.0
    youngs_modulus: float = 2.1e11
    density: float = 7850.0
    support_stiffness: float = 0.0
    wall_stiffness: float = 2.7e5
    wall_damping: float = 0.0
    wall_friction: float = 0.2
    stabilizer_friction: float = 0.13
    fluid_density: float = 0.0
    added_mass: float | None = None
    drag: float = 0.0
    linear_damping: float = 0.0
    torsional_stiffness: float = math.inf
    torsional_damping: float = 0.0
    polar_inertia: float | None = None
    axial_stiffness: float = math.inf
    axial_damping: float = 0.0
    axial_mass: float | None = None
    name: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        for f in ("length", "outer_diameter", "stabilizer_diameter", "borehole_diameter", "youngs_modulus",
                  "density", "wall_stiffness"):
            object.__setattr__(self, f, check_real(f, getattr(self, f), positive=True))
        for f in ("eccentricity", "inner_diameter", "wall_damping", "wall_friction", "stabilizer_friction",
                  "fluid_density", "drag", "linear_damping", "support_stiffness", "torsional_damping", "axial_damping"):
            object.__setattr__(self, f, check_real(f, getattr(self, f)))
        for f in ("added_mass", "polar_inertia", "axial_mass"):
            if getattr(self, f) is not None:
                object.__setattr__(self, f, check_real(f, getattr(self, f), positive=f != "added_mass"))
        for f in ("torsional_stiffness", "axial_stiffness"):
            object.__setattr__(self, f, _positive_or_inf(f, getattr(self, f)))
        if self.inner_diameter >= self.outer_diameter:
            raise ParameterError("inner_diameter", self.inner_diameter,
                                 f"must be < outer_diameter = {self.outer_diameter:g} m")
        if self.outer_diameter >= self.borehole_diameter:
            raise ParameterError("outer_diameter", self.outer_diameter,
                                 f"must be < borehole_diameter = {self.borehole_diameter:g} m (the collar must fit)")
        if self.stabilizer_diameter > self.borehole_diameter:
            raise ParameterError("stabilizer_diameter", self.stabilizer_diameter,
                                 f"must be <= borehole_diameter = {self.borehole_diameter:g} m (a stabilizer "
                                 "larger than the borehole: negative clearance)")
        if self.stabilizer_diameter <= self.outer_diameter:
            raise ParameterError("stabilizer_diameter", self.stabilizer_diameter,
                                 f"must be > outer_diameter = {self.outer_diameter:g} m (the stabilizer "
                                 "clearance must be below the collar clearance)")
        if self.name is not None and not isinstance(self.name, str):
            raise ParameterError("name", self.name, "must be a string")
        if self.polar_inertia is not None and self.polar_inertia <= self.mass * self.eccentricity**2:
            raise ParameterError("polar_inertia", self.polar_inertia,
                                 f"must exceed m e^2 = {self.mass * self.eccentricity**2:g} kg m^2")

    # -- derived physical quantities (assumption 1) --------------------------------------------
    @property
    def area(self) -> float:
        """Collar cross-section ``pi (D_c^2 - d^2)/4`` [m^2]."""
        return math.pi * (self.outer_diameter**2 - self.inner_diameter**2) / 4.0

    @property
    def mass(self) -> float:
        """Modal mass of the first mode of the simply supported collar, ``rho A L / 2`` [kg]."""
        return 0.5 * self.density * self.area * self.length

    @property
    def stiffness(self) -> float:
        """Modal stiffness ``pi^4 E I / (2 L^3)`` [N/m] (assumption 1)."""
        second = math.pi * (self.outer_diameter**4 - self.inner_diameter**4) / 64.0
        return math.pi**4 * self.youngs_modulus * second / (2.0 * self.length**3)

    @property
    def fluid_mass(self) -> float:
        """Added mass ``m_f`` [kg]: given, or ``rho_f pi R^2 L (D_h^2 + D_c^2)/(D_h^2 - D_c^2) / 2``."""
        if self.added_mass is not None:
            return self.added_mass
        dh, dc = self.borehole_diameter, self.outer_diameter
        return 0.5 * self.fluid_density * math.pi * dc**2 / 4 * self.length * (dh**2 + dc**2) / (dh**2 - dc**2)

    @property
    def total_mass(self) -> float:
        """``m + m_f`` [kg]."""
        return self.mass + self.fluid_mass

    @property
    def natural_frequency(self) -> float:
        """``omega = sqrt(k / (m + m_f))`` [rad/s] (eq. B7): the first bending critical speed."""
        return math.sqrt(self.stiffness / self.total_mass)

    @property
    def critical_speed(self) -> float:
        """The small-amplitude critical speed [rad/s]: ``sqrt(k_0 / (m + m_f))`` with a support stiffness, else
        the natural frequency with the stabilizers bearing, ``omega`` (eq. B7)."""
        if self.support_stiffness > 0:
            return math.sqrt(self.support_stiffness / self.total_mass)
        return self.natural_frequency

    @property
    def stabilizer_clearance(self) -> float:
        """``S = (D_h - D_s)/2`` [m]."""
        return 0.5 * (self.borehole_diameter - self.stabilizer_diameter)

    @property
    def clearance(self) -> float:
        """Collar clearance ``c_o = (D_h - D_c)/2`` [m], the length scale of eq. (B7)."""
        return 0.5 * (self.borehole_diameter - self.outer_diameter)

    @property
    def inertia(self) -> float:
        """``J`` [kg m^2]: given, or the collar's ``rho pi (D^4 - d^4) L / 32 + m e^2``."""
        if self.polar_inertia is not None:
            return self.polar_inertia
        own = self.density * math.pi * (self.outer_diameter**4 - self.inner_diameter**4) * self.length / 32.0
        return own + self.mass * self.eccentricity**2

    @property
    def axial(self) -> float:
        """``m_a`` [kg]: given, or ``rho A L``."""
        return self.axial_mass if self.axial_mass is not None else self.density * self.area * self.length

    def groups(self, speed: float, pull_speed: float = 0.0, *, stabilizer_friction: float | None = None,
               slip: float = 1e-3, ramp: float = 1e-3) -> dict[str, float]:
        """The nondimensional groups of eq. (B7) at one operating point.

        Parameters
        ----------
        speed : float
            Surface speed ``Omega`` [rad/s], > 0.
        pull_speed : float
            Pull-out speed ``V`` [m/s], >= 0.
        stabilizer_friction : float, optional
            ``mu_s`` instead of the model's (a map's friction axis).
        slip : float
            ``s_eps / (omega c_o)`` of eq. (B5), > 0.
        ramp : float
            ``p_eps / c_o`` of eq. (B4), > 0.

        Returns
        -------
        dict
            The keys of :data:`PARAMETERS`.
        """
        speed = check_real("speed", speed, positive=True)
        pull_speed = check_real("pull_speed", pull_speed)
        mu_s = self.stabilizer_friction if stabilizer_friction is None else check_real("friction",
                                                                                        stabilizer_friction)
        slip = check_real("slip", slip, positive=True)
        ramp = check_real("ramp", ramp, positive=True)
        M, k, c = self.total_mass, self.stiffness, self.clearance
        w = math.sqrt(k / M)
        rigid_t = math.isinf(self.torsional_stiffness)
        rigid_a = math.isinf(self.axial_stiffness)
        return {"eta": speed / w, "eps": self.mass * self.eccentricity / (M * c),
                "zeta_s": self.stabilizer_clearance / c, "k0": self.support_stiffness / k,
                "nu": self.wall_stiffness / k,
                "cw": self.wall_damping / (M * w), "pe": ramp, "xi": self.drag * c / M,
                "z2": self.linear_damping / (M * w), "mu_s": mu_s, "mu_c": self.wall_friction,
                "r_s": 0.5 * self.stabilizer_diameter / c, "r_c": 0.5 * self.outer_diameter / c, "s_eps": slip,
                "j": self.inertia / (M * c * c),
                "kt": 0.0 if rigid_t else self.torsional_stiffness / (k * c * c),
                "ct": self.torsional_damping / (k * c * c) * w,
                "mua": self.axial / M, "ka": 0.0 if rigid_a else self.axial_stiffness / k,
                "ca": self.axial_damping / (M * w), "v": pull_speed / (w * c),
                "rigid_t": float(rigid_t), "rigid_a": float(rigid_a)}

    def to_dict(self) -> dict:
        """JSON form: every field with its SI unit (``{"value", "unit"}``), ``None`` where derived."""
        units = {"length": "m", "outer_diameter": "m", "stabilizer_diameter": "m", "borehole_diameter": "m",
                 "eccentricity": "m", "inner_diameter": "m", "youngs_modulus": "Pa", "density": "kg/m^3",
                 "wall_stiffness": "N/m", "wall_damping": "N*s/m", "wall_friction": "1",
                 "stabilizer_friction": "1", "support_stiffness": "N/m",
                 "fluid_density": "kg/m^3", "added_mass": "kg", "drag": "kg/m",
                 "linear_damping": "N*s/m", "torsional_stiffness": "N*m/rad", "torsional_damping": "N*m*s/rad",
                 "polar_inertia": "kg*m^2", "axial_stiffness": "N/m", "axial_damping": "N*s/m",
                 "axial_mass": "kg"}
        out: dict = {"name": self.name}
        for f in fields(self):
            if f.name == "name":
                continue
            v = getattr(self, f.name)
            out[f.name] = None if v is None else {"value": None if math.isinf(v) else v, "unit": units[f.name],
                                                  **({"rigid": True} if math.isinf(v) else {})}
        out["derived"] = {"modal_mass": {"value": self.mass, "unit": "kg"},
                          "added_mass": {"value": self.fluid_mass, "unit": "kg"},
                          "modal_stiffness": {"value": self.stiffness, "unit": "N/m"},
                          "stabilizer_clearance": {"value": self.stabilizer_clearance, "unit": "m"},
                          "clearance": {"value": self.clearance, "unit": "m"},
                          "critical_speed": {"rad_s": self.critical_speed,
                                             "hz": self.critical_speed / (2 * math.pi),
                                             "rpm": self.critical_speed * 30 / math.pi},
                          "natural_frequency": {"rad_s": self.natural_frequency,
                                                "hz": self.natural_frequency / (2 * math.pi),
                                                "rpm": self.natural_frequency * 30 / math.pi}}
        return out


def parameter_matrix(groups: list[dict[str, float]]) -> np.ndarray:
    """Stack the groups of several runs: rows :data:`PARAMETERS`, one column per run.

    Parameters
    ----------
    groups : list of dict
        From :meth:`Drillstring.groups`.

    Returns
    -------
    ndarray (len(PARAMETERS), runs)
    """
    if not groups:
        raise ParameterError("points", 0, "a map needs at least one point")
    return np.array([[g[p] for g in groups] for p in PARAMETERS], dtype=float)
