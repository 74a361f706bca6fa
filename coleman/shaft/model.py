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
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import ParameterError, SuspiciousInput, check_real
from .field import cowper_shear_coefficient

__all__ = ["COEFFICIENTS", "Section", "Disc", "Bearing", "Shaft"]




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


#: The bearing coefficients that may be tabulated against speed, in the order of :meth:`Bearing.at`.
COEFFICIENTS = ("kxx", "kyy", "kxy", "kyx", "cxx", "cyy", "cxy", "cyx")
_SIGNED = ("kxy", "kyx", "cxy", "cyx")


@dataclass(frozen=True)
class Bearing:
    """A bearing (or support) at a station: stiffness and damping to the ground, or to a pedestal.

    Parameters
    ----------
    station : int
        ``0 .. N``.
    kxx, kyy : float or sequence of float
        Direct stiffness [N/m], >= 0.
    kxy, kyx : float or sequence of float
        Cross-coupled stiffness [N/m], any sign (an oil film, a seal).
    cxx, cyy, cxy, cyx : float or sequence of float
        Damping [N s/m]; ``cxx, cyy >= 0``.
    rigid : bool
        A pinned support: zero deflection in both planes, free slope (the stiffnesses are then unused).
    speeds : sequence of float or None
        Spin speeds [rad/s], increasing, at which the coefficients given as sequences are tabulated (each
        such sequence as long as ``speeds``; a plain number holds at every speed).  Between two speeds a
        coefficient is interpolated linearly; outside the table it is held at the nearest end, with a
        :class:`~coleman.errors.SuspiciousInput` warning (docs/shafts.md, eq. S11).
    pedestal_mass : float or None
        A support mass ``m_p`` > 0 [kg] between the bearing and the ground (``None``: the bearing acts on
        the ground).  The bearing joins the shaft to the pedestal, the pedestal springs and dashpots join it
        to the ground (eq. S12).
    pedestal_kxx, pedestal_kyy : float
        The pedestal's stiffness to the ground [N/m], >= 0 (``pedestal_kyy`` defaults to ``pedestal_kxx``).
    pedestal_cxx, pedestal_cyy : float
        The pedestal's damping to the ground [N s/m], >= 0 (``pedestal_cyy`` defaults to ``pedestal_cxx``).
    """

    station: int
    kxx: float | tuple = 0.0
    kyy: float | tuple | None = None
    kxy: float | tuple = 0.0
    kyx: float | tuple = 0.0
    cxx: float | tuple = 0.0
    cyy: float | tuple | None = None
    cxy: float | tuple = 0.0
    cyx: float | tuple = 0.0
    rigid: bool = False
    speeds: tuple | None = None
    pedestal_mass: float | None = None
    pedestal_kxx: float = 0.0
    pedestal_kyy: float | None = None
    pedestal_cxx: float = 0.0
    pedestal_cyy: float | None = None

    def __post_init__(self) -> None:
        if self.kyy is None:
            object.__setattr__(self, "kyy", self.kxx)
        if self.cyy is None:
            object.__setattr__(self, "cyy", self.cxx)
        if self.speeds is not None:
            sp = self.speeds
            if isinstance(sp, (str, bytes)) or not hasattr(sp, "__len__") or len(sp) < 2:
                raise ParameterError("speeds", sp, "must be a list of at least two speeds [rad/s]")
            sp = tuple(check_real(f"speeds[{i}]", v) for i, v in enumerate(sp))
            for i in range(1, len(sp)):
                if not sp[i] > sp[i - 1]:
                    raise ParameterError("speeds", list(sp), f"must increase (speeds[{i}] = {sp[i]:g} rad/s is not "
                                         f"above speeds[{i - 1}] = {sp[i - 1]:g} rad/s)")
            object.__setattr__(self, "speeds", sp)
        for f in COEFFICIENTS:
            v = getattr(self, f)
            if isinstance(v, numbers.Real) and not isinstance(v, bool):
                object.__setattr__(self, f, check_real(f, v, signed=f in _SIGNED))
                continue
            if self.speeds is None:
                raise ParameterError(f, v, "a list of values needs speeds = [...] to tabulate it against")
            if isinstance(v, (str, bytes)) or not hasattr(v, "__len__") or len(v) != len(self.speeds):
                n = len(v) if hasattr(v, "__len__") else 1
                raise ParameterError(f, v, f"has {n} values; speeds has {len(self.speeds)} (one value per speed)")
            object.__setattr__(self, f, tuple(check_real(f"{f}[{i}]", x, signed=f in _SIGNED) for i, x in enumerate(v)))
        if self.speeds is not None and not self.speed_dependent:
            raise ParameterError("speeds", list(self.speeds), "tabulates no coefficient (give one as a list)")
        if not isinstance(self.rigid, bool):
            raise ParameterError("rigid", self.rigid, "must be true or false")
        if self.pedestal_kyy is None:
            object.__setattr__(self, "pedestal_kyy", self.pedestal_kxx)
        if self.pedestal_cyy is None:
            object.__setattr__(self, "pedestal_cyy", self.pedestal_cxx)
        for f in ("pedestal_kxx", "pedestal_kyy", "pedestal_cxx", "pedestal_cyy"):
            object.__setattr__(self, f, check_real(f, getattr(self, f)))
        if self.pedestal_mass is None:
            given = [f for f in ("pedestal_kxx", "pedestal_kyy", "pedestal_cxx", "pedestal_cyy") if getattr(self, f)]
            if given:
                raise ParameterError(given[0], getattr(self, given[0]), "needs pedestal_mass (the support mass)")
        else:
            object.__setattr__(self, "pedestal_mass", check_real("pedestal_mass", self.pedestal_mass, positive=True))
            if self.rigid:
                raise ParameterError("pedestal_mass", self.pedestal_mass, "a pinned (rigid) bearing takes no "
                                     "pedestal (give the bearing's stiffness)")

    @property
    def speed_dependent(self) -> bool:
        """Some coefficient is tabulated against ``speeds``."""
        return any(isinstance(getattr(self, f), tuple) for f in COEFFICIENTS)

    @property
    def has_pedestal(self) -> bool:
        """A support mass sits between the bearing and the ground."""
        return self.pedestal_mass is not None

    def at(self, spin: float) -> Bearing:
        """The bearing with its coefficients at the spin speed ``spin`` [rad/s] (eq. S11).

        Linear interpolation between the tabulated speeds; outside the table the nearest end's value,
        with a :class:`~coleman.errors.SuspiciousInput` warning.  A bearing without a table is returned as it is.

        Parameters
        ----------
        spin : float
            [rad/s].

        Returns
        -------
        Bearing
            With plain-number coefficients.
        """
        if not self.speed_dependent:
            return self
        sp = self.speeds
        if spin < sp[0] or spin > sp[-1]:
            # one text per bearing (not per speed), so that a sweep warns once
            warnings.warn(f"bearing at station {self.station}: a spin outside its table {sp[0]:g} .. {sp[-1]:g} "
                          "rad/s; its coefficients are held at the table's ends there", SuspiciousInput, stacklevel=2)
        kw = {f: (float(np.interp(spin, sp, getattr(self, f))) if isinstance(getattr(self, f), tuple)
                  else getattr(self, f)) for f in COEFFICIENTS}
        return replace(self, speeds=None, **kw)

    def dynamic_stiffness(self, s):
        """``Z(s)``: the force on the shaft is ``-Z(s) [x, y]`` (eq. S12), at complex ``s`` (array_like).

        Without a pedestal ``Z = K + s C``; with one, the bearing ``Z_b = K + s C`` in series with the
        pedestal ``P = Z_b + diag(k_px + s c_px, k_py + s c_py) + m_p s^2``:
        ``Z = Z_b - Z_b P^{-1} Z_b``, exact at every ``s``.  Constant coefficients only (:meth:`at` first).

        Parameters
        ----------
        s : complex or array_like

        Returns
        -------
        zxx, zxy, zyx, zyy : ndarray of complex
        """
        if self.speed_dependent:
            raise ParameterError("bearing", self, "evaluate a tabulated bearing at a spin speed first (Bearing.at)")
        s = np.asarray(s, dtype=complex)
        b = [self.kxx + s * self.cxx, self.kxy + s * self.cxy, self.kyx + s * self.cyx, self.kyy + s * self.cyy]
        if self.pedestal_mass is None:
            return tuple(b)
        p = self.pedestal_mass * s * s
        pxx, pxy, pyx, pyy = (b[0] + self.pedestal_kxx + s * self.pedestal_cxx + p, b[1], b[2],
                              b[3] + self.pedestal_kyy + s * self.pedestal_cyy + p)
        det = pxx * pyy - pxy * pyx
        ixx, ixy, iyx, iyy = pyy / det, -pxy / det, -pyx / det, pxx / det   # P^-1
        # Z_b P^-1 Z_b
        t = [b[0] * ixx + b[1] * iyx, b[0] * ixy + b[1] * iyy, b[2] * ixx + b[3] * iyx, b[2] * ixy + b[3] * iyy]
        q = [t[0] * b[0] + t[1] * b[2], t[0] * b[1] + t[1] * b[3], t[2] * b[0] + t[3] * b[2], t[2] * b[1] + t[3] * b[3]]
        return tuple(bi - qi for bi, qi in zip(b, q))

    def pedestal_determinant(self, s):
        """``det P(s)``, scaled by the positive ``(k_xx + k_pxx + 1) (k_yy + k_pyy + 1)`` (1 without a pedestal).

        Its zeros are the poles of :meth:`dynamic_stiffness`; it multiplies the transfer-matrix determinant
        so that the product stays entire (eq. S12).  Constant coefficients only.

        Parameters
        ----------
        s : complex or array_like
        """
        s = np.asarray(s, dtype=complex)
        if self.pedestal_mass is None:
            return np.ones(s.shape, dtype=complex)
        p = self.pedestal_mass * s * s
        pxx = self.kxx + s * self.cxx + self.pedestal_kxx + s * self.pedestal_cxx + p
        pyy = self.kyy + s * self.cyy + self.pedestal_kyy + s * self.pedestal_cyy + p
        det = pxx * pyy - (self.kxy + s * self.cxy) * (self.kyx + s * self.cyx)
        return det / ((self.kxx + self.pedestal_kxx + 1.0) * (self.kyy + self.pedestal_kyy + 1.0))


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
        """Every bearing has ``kxx == kyy`` and no cross-coupled stiffness (and its pedestal
        ``pedestal_kxx == pedestal_kyy``): the two planes are the same."""
        return all(b.rigid or (b.kxx == b.kyy and not np.any(b.kxy) and not np.any(b.kyx)
                               and b.pedestal_kxx == b.pedestal_kyy) for b in self.bearings)

    @property
    def speed_dependent(self) -> bool:
        """Some bearing's coefficients are tabulated against speed."""
        return any(b.speed_dependent for b in self.bearings)

    def at(self, spin: float) -> Shaft:
        """The shaft with every bearing's coefficients at the spin speed ``spin`` [rad/s] (:meth:`Bearing.at`).

        Parameters
        ----------
        spin : float
            [rad/s].
        """
        if not self.speed_dependent:
            return self
        return replace(self, bearings=tuple(b.at(spin) for b in self.bearings))
