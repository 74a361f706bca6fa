"""A flexible shaft on bearings, lumped as Prohl's method lumps it (docs/shafts.md, "The lumped model").

Stations ``0 .. N`` are joined by ``N`` massless Euler-Bernoulli sections (or
Timoshenko ones, ``shear = True``: shear flexibility, eqs. S7-S8); each section's
mass ``rho A l`` is split in halves to its two end stations, and a Timoshenko
section's rotary inertia too (diametral ``rho I l``, polar ``2 rho I l``).  Discs
(mass, polar and diametral moments of inertia) and bearings (springs and
dashpots to the ground, direct and cross-coupled) sit at stations.  All values
are SI floats; a bearing's ``rigid = True`` pins its station (zero deflection,
free slope) in both planes.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

from ..errors import ParameterError, check_real
from .field import cowper_shear_coefficient

__all__ = ["Section", "Disc", "Bearing", "Shaft"]




@dataclass(frozen=True)
class Section:
    """A uniform tubular shaft section between two neighbouring stations.

    Parameters
    ----------
    length : float
        ``l`` > 0 [m].
    outer_diameter : float
        ``D`` > 0 [m].
    inner_diameter : float
        ``d``, ``0 <= d < D`` [m] (0: solid).
    youngs_modulus : float
        ``E`` > 0 [Pa].
    density : float
        ``rho`` >= 0 [kg/m^3] (0: a massless section).
    shear : bool
        A Timoshenko section: the shear flexibility ``l / (kappa G A)`` (docs/shafts.md, eqs. S7-S8) and
        the section's rotary inertia (diametral ``rho I l``, polar ``2 rho I l``, halves lumped to its end
        stations).  ``False`` (default): Euler-Bernoulli, no rotary inertia.
    poissons_ratio : float or None
        ``nu`` in ``(-1, 0.5)``, for the shear modulus ``G = E / (2 (1 + nu))`` and Cowper's ``kappa``;
        ``None``: 0.3, or from ``shear_modulus`` when that is given.  Used only with ``shear``.
    shear_modulus : float or None
        ``G`` > 0 [Pa] instead of ``poissons_ratio`` (then ``nu = E / (2 G) - 1``, which must lie in
        ``(-1, 0.5)``).  Give one of the two, not both.
    """

    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    youngs_modulus: float = 2.1e11
    density: float = 7850.0
    shear: bool = False
    poissons_ratio: float | None = None
    shear_modulus: float | None = None

    def __post_init__(self) -> None:
        for f, pos in (("length", True), ("outer_diameter", True), ("inner_diameter", False),
                       ("youngs_modulus", True), ("density", False)):
            object.__setattr__(self, f, check_real(f, getattr(self, f), positive=pos))
        if self.inner_diameter >= self.outer_diameter:
            raise ParameterError("inner_diameter", self.inner_diameter,
                                 f"must be < outer_diameter = {self.outer_diameter:g} m")
        if not isinstance(self.shear, bool):
            raise ParameterError("shear", self.shear, "must be true or false")
        if self.poissons_ratio is not None and self.shear_modulus is not None:
            raise ParameterError("shear_modulus", self.shear_modulus, "give poissons_ratio or shear_modulus, not both")
        if self.poissons_ratio is not None:
            nu = check_real("poissons_ratio", self.poissons_ratio, signed=True)
            if not -1.0 < nu < 0.5:
                raise ParameterError("poissons_ratio", nu, "must lie in (-1, 0.5)")
            object.__setattr__(self, "poissons_ratio", nu)
        if self.shear_modulus is not None:
            g = check_real("shear_modulus", self.shear_modulus, positive=True)
            nu = self.youngs_modulus / (2.0 * g) - 1.0
            if not -1.0 < nu < 0.5:
                raise ParameterError("shear_modulus", g, f"gives Poisson's ratio E / (2 G) - 1 = {nu:.4g} with "
                                     f"E = {self.youngs_modulus:g} Pa; it must lie in (-1, 0.5)")
            object.__setattr__(self, "shear_modulus", g)

    def _nu_g(self) -> tuple[float, float]:
        if self.shear_modulus is not None:
            return self.youngs_modulus / (2.0 * self.shear_modulus) - 1.0, self.shear_modulus
        nu = 0.3 if self.poissons_ratio is None else self.poissons_ratio
        return nu, self.youngs_modulus / (2.0 * (1.0 + nu))

    @property
    def shear_coefficient(self) -> float:
        """Cowper's ``kappa`` of the tube (eq. S7; :func:`coleman.shaft.field.cowper_shear_coefficient`)."""
        return cowper_shear_coefficient(self.outer_diameter, self.inner_diameter, self._nu_g()[0])

    @property
    def shear_stiffness(self) -> float:
        """``kappa G A`` [N] (eq. S8)."""
        return self.shear_coefficient * self._nu_g()[1] * self.area

    @property
    def rotary_inertia(self) -> float:
        """Diametral rotary inertia ``rho I l`` [kg m^2] (lumped to the stations only for a ``shear`` section)."""
        return self.density * self.second_moment * self.length

    @property
    def area(self) -> float:
        """Cross-section ``A = pi (D^2 - d^2) / 4`` [m^2]."""
        return math.pi * (self.outer_diameter**2 - self.inner_diameter**2) / 4.0

    @property
    def second_moment(self) -> float:
        """Second moment of area ``pi (D^4 - d^4) / 64`` [m^4]."""
        return math.pi * (self.outer_diameter**4 - self.inner_diameter**4) / 64.0

    @property
    def bending_stiffness(self) -> float:
        """``E I`` [N m^2]."""
        return self.youngs_modulus * self.second_moment

    @property
    def mass(self) -> float:
        """``rho A l`` [kg]."""
        return self.density * self.area * self.length


@dataclass(frozen=True)
class Disc:
    """A rigid disc at a station.

    Parameters
    ----------
    station : int
        ``0 .. N``.
    mass : float
        [kg], >= 0.
    polar_inertia, diametral_inertia : float
        ``I_p``, ``I_d`` [kg m^2], >= 0.
    """

    station: int
    mass: float
    polar_inertia: float = 0.0
    diametral_inertia: float = 0.0

    def __post_init__(self) -> None:
        for f in ("mass", "polar_inertia", "diametral_inertia"):
            object.__setattr__(self, f, check_real(f, getattr(self, f)))


@dataclass(frozen=True)
class Bearing:
    """A bearing (or support) at a station: stiffness and damping to the ground.

    Parameters
    ----------
    station : int
        ``0 .. N``.
    kxx, kyy : float
        Direct stiffness [N/m], >= 0.
    kxy, kyx : float
        Cross-coupled stiffness [N/m], any sign (an oil film, a seal).
    cxx, cyy, cxy, cyx : float
        Damping [N s/m]; ``cxx, cyy >= 0``.
    rigid : bool
        A pinned support: zero deflection in both planes, free slope (the stiffnesses are then unused).
    """

    station: int
    kxx: float = 0.0
    kyy: float | None = None
    kxy: float = 0.0
    kyx: float = 0.0
    cxx: float = 0.0
    cyy: float | None = None
    cxy: float = 0.0
    cyx: float = 0.0
    rigid: bool = False

    def __post_init__(self) -> None:
        if self.kyy is None:
            object.__setattr__(self, "kyy", self.kxx)
        if self.cyy is None:
            object.__setattr__(self, "cyy", self.cxx)
        for f in ("kxx", "kyy", "cxx", "cyy"):
            object.__setattr__(self, f, check_real(f, getattr(self, f)))
        for f in ("kxy", "kyx", "cxy", "cyx"):
            object.__setattr__(self, f, check_real(f, getattr(self, f), signed=True))
        if not isinstance(self.rigid, bool):
            raise ParameterError("rigid", self.rigid, "must be true or false")


@dataclass(frozen=True)
class Shaft:
    """Sections, discs and bearings (module docstring).

    Parameters
    ----------
    sections : sequence of Section
        At least one; section ``i`` joins stations ``i`` and ``i + 1``.
    discs, bearings : sequence of Disc, Bearing
        At stations ``0 .. len(sections)``; at most one bearing per station.
    name : str or None
    """

    sections: tuple[Section, ...]
    discs: tuple[Disc, ...] = ()
    bearings: tuple[Bearing, ...] = ()
    name: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        for attr, cls in (("sections", Section), ("discs", Disc), ("bearings", Bearing)):
            items = tuple(getattr(self, attr))
            if not all(isinstance(x, cls) for x in items):
                raise ParameterError(attr, getattr(self, attr), f"must be a sequence of {cls.__name__}")
            object.__setattr__(self, attr, items)
        if not self.sections:
            raise ParameterError("sections", self.sections, "must hold at least one section")
        last = len(self.sections)
        for attr in ("discs", "bearings"):
            for k, x in enumerate(getattr(self, attr)):
                st = x.station
                if isinstance(st, bool) or not isinstance(st, numbers.Integral) or not 0 <= st <= last:
                    raise ParameterError(f"{attr[:-1]}[{k}].station", st,
                                         f"must be a station 0 .. {last} (the shaft has {last} sections)")
        seen = {}
        for k, b in enumerate(self.bearings):
            if b.station in seen:
                raise ParameterError(f"bearing[{k}].station", b.station,
                                     f"already has bearing[{seen[b.station]}] (one bearing per station)")
            seen[b.station] = k

    @property
    def stations(self) -> int:
        """Number of stations, ``len(sections) + 1``."""
        return len(self.sections) + 1

    @property
    def positions(self) -> list[float]:
        """Axial position of every station from station 0 [m]."""
        out = [0.0]
        for s in self.sections:
            out.append(out[-1] + s.length)
        return out

    def station_masses(self) -> list[float]:
        """Lumped mass at each station [kg]: half of each adjoining section plus the discs."""
        m = [0.0] * self.stations
        for i, s in enumerate(self.sections):
            m[i] += 0.5 * s.mass
            m[i + 1] += 0.5 * s.mass
        for d in self.discs:
            m[d.station] += d.mass
        return m

    def station_inertias(self) -> tuple[list[float], list[float]]:
        """Polar and diametral inertia at each station [kg m^2]: the discs, and half of each adjoining
        Timoshenko section's (``shear``; diametral ``rho I l``, polar ``2 rho I l``); Euler-Bernoulli
        sections lump no rotary inertia."""
        ip, idm = [0.0] * self.stations, [0.0] * self.stations
        for i, s in enumerate(self.sections):
            if s.shear:
                for j in (i, i + 1):
                    idm[j] += 0.5 * s.rotary_inertia
                    ip[j] += s.rotary_inertia
        for d in self.discs:
            ip[d.station] += d.polar_inertia
            idm[d.station] += d.diametral_inertia
        return ip, idm

    @property
    def total_mass(self) -> float:
        """Sections plus discs [kg]."""
        return sum(self.station_masses())

    def bearing_at(self, station: int) -> Bearing | None:
        """The bearing at ``station``, or ``None``."""
        return next((b for b in self.bearings if b.station == station), None)

    @property
    def isotropic(self) -> bool:
        """Every bearing has ``kxx == kyy`` and no cross-coupled stiffness: the two planes are the same."""
        return all(b.rigid or (b.kxx == b.kyy and b.kxy == 0 and b.kyx == 0) for b in self.bearings)
