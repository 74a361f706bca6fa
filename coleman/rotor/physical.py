"""A rotor on its pylon in physical (SI) units, and its reduction to :class:`~coleman.rotor.nondimensional.Rotor`.

Symbols are those of docs/theory.md.  All values are SI floats:

=============================  ===========  =========  ==========================================
field                          symbol       unit       notes
=============================  ===========  =========  ==========================================
``blades``                     ``n``        --         integer >= 1
``blade_mass``                 ``m_b``      kg         > 0
``hinge_offset``               ``a``        m          >= 0, lag hinge radius
``blade_cg_offset``            ``b``        m          > 0, hinge to blade centre of mass
``blade_radius_of_gyration``   ``r``        m          >= 0, about the blade's own c.m.
``blade_inertia``              ``I``        kg m^2     about the hinge, >= m_b b^2
``lag_spring``                 ``K_beta``   N m/rad    >= 0, default 0
``lag_damper``                 ``B_beta``   N m s/rad  >= 0, default 0
``pylon_mass_x``               ``m_x``      kg         > 0, effective, blades excluded
``pylon_mass_y``               ``m_y``      kg         > 0, default ``pylon_mass_x``
``stiffness_x``                ``K_x``      N/m        > 0
``stiffness_y``                ``K_y``      N/m        >= 0 or ``inf`` (rigid); default ``stiffness_x``
``damping_x``                  ``B_x``      N s/m      >= 0, default 0
``damping_y``                  ``B_y``      N s/m      >= 0, default 0 (NOT ``damping_x``)
``shaft_damping``              ``B_a``      N s/m      >= 0, default 0, acts in the rotating shaft
``interblade_damper``          ``C_1``      N m s/rad  >= 0, default 0, blade k to k+1 (n >= 3)
``interblade2_damper``         ``C_2``      N m s/rad  >= 0, default 0, blade k to k+2 (n >= 5)
=============================  ===========  =========  ==========================================

The inter-blade dampers act on the relative lag rate of the two blades they
join (docs/theory.md, "Lag damper attachments"); on equal blades they enter
:meth:`PhysicalRotor.to_rotor` through the equivalent hub damper
:attr:`PhysicalRotor.equivalent_lag_damper` (eq. D2).

Exactly one of ``blade_radius_of_gyration`` and ``blade_inertia`` must be
given (``r = 0`` is a point-mass blade); they are related by
``I = m_b (b^2 + r^2)``.  The one that was given is stored, the other stays
``None``; the properties :attr:`PhysicalRotor.inertia` and
:attr:`PhysicalRotor.radius_of_gyration` always give both.

``pylon_mass_y`` and ``stiffness_y`` left out (``None``) are replaced, at
construction, by the x values, so after construction they are always floats.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields

from ..errors import ParameterError
from .nondimensional import MAX_W_R, Rotor
from .lag_dampers import INTERBLADE_STEPS, check_interblade, equivalent_lag_damper, harmonic_damping
from .pylon import PylonRest, PylonX
from .reduction import reduce

__all__ = ["PhysicalRotor"]

# Relative slack when checking I >= m_b b^2, so that r = 0 survives rounding
# (e.g. after :meth:`PhysicalRotor.scaled`).
_INERTIA_RTOL = 1e-12


def _real(name: str, value, *, positive: bool = False, allow_inf: bool = False) -> float:
    """Validate a nonnegative (or strictly positive) finite real number."""
    if allow_inf and isinstance(value, str) and value.strip().lower() in ("inf", "+inf", "infinity", "+infinity"):
        return math.inf
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(name, value, "must be a real number (SI units)")
    v = float(value)
    if math.isnan(v):
        raise ParameterError(name, value, "must not be NaN")
    if math.isinf(v) and not (allow_inf and v > 0):
        raise ParameterError(name, value, "must be finite" + (" or +inf" if allow_inf else ""))
    if v < 0 or (positive and v == 0):
        raise ParameterError(name, value, "must be > 0" if positive else "must be >= 0")
    return v


# the fields each derived quantity depends on (for naming the culprit of an overflow)
_INERTIA = ("blade_mass", "blade_cg_offset", "blade_radius_of_gyration", "blade_inertia")
_WR = ("stiffness_x", "pylon_mass_x", "blade_mass")
_DEPENDS = {
    "w_r": _WR,
    "A1": ("hinge_offset",) + _INERTIA,
    "A2": ("lag_spring",) + _INERTIA + _WR,
    "A3": ("blades", "pylon_mass_x") + _INERTIA,
    "s": ("stiffness_y", "stiffness_x"),
    "mu": ("pylon_mass_y", "pylon_mass_x", "blade_mass"),
    "lambda_x": ("damping_x",) + _WR,
    "lambda_y": ("damping_y", "pylon_mass_y") + _WR,
    "lambda_beta": ("lag_damper", *INTERBLADE_STEPS) + _INERTIA + _WR,
    "lambda_a": ("shaft_damping",) + _WR,
}


class _named:
    """Context manager: an overflow, underflow or out-of-bounds error while deriving ``quantity`` becomes
    a :class:`ParameterError` naming the field it depends on that is furthest from 1 in magnitude."""

    def __init__(self, rotor: "PhysicalRotor", quantity: str | None):
        self.rotor, self.quantity = rotor, quantity

    def __enter__(self):
        return self

    def __exit__(self, kind, err, tb):
        if kind is None:
            return False
        if isinstance(err, ParameterError):  # from Rotor: a nondimensional parameter out of bounds
            quantity, reason = err.name, f"gives {err.name} = {err.value!r}, which {err.reason}"
        elif isinstance(err, ArithmeticError):
            quantity, reason = self.quantity, str(err)
        else:
            return False
        keys = _DEPENDS.get(quantity, tuple(_DEPENDS["A2"]))

        def extremity(key):
            v = getattr(self.rotor, key)
            return abs(math.log10(abs(v))) if isinstance(v, (int, float)) and 0 < abs(v) < math.inf else -1.0

        key = max(keys, key=extremity)
        raise ParameterError(key, getattr(self.rotor, key), reason) from None


def _scale_factor(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value) or value <= 0:
        raise ParameterError(name, value, "scale factor must be a finite number > 0")
    return float(value)


@dataclass(frozen=True)
class _Blades:
    blades: int
    blade_mass: float
    hinge_offset: float
    blade_cg_offset: float


@dataclass(frozen=True)
class _BladeRest:
    blade_radius_of_gyration: float | None = None
    blade_inertia: float | None = None
    lag_spring: float = 0.0
    lag_damper: float = 0.0


@dataclass(frozen=True)
class _InterbladeDampers:
    interblade_damper: float = 0.0
    interblade2_damper: float = 0.0


@dataclass(frozen=True)
class PhysicalRotor(_InterbladeDampers, PylonRest, _BladeRest, PylonX, _Blades):
    """A hinged-blade rotor on a pylon, in SI units (see the module docstring for the fields).

    The fields, in this order: ``blades, blade_mass, hinge_offset,
    blade_cg_offset`` (:class:`_Blades`), ``pylon_mass_x, stiffness_x``
    (:class:`~coleman.rotor.pylon.PylonX`), ``blade_radius_of_gyration,
    blade_inertia, lag_spring, lag_damper``, then ``pylon_mass_y, stiffness_y,
    damping_x, damping_y, shaft_damping``
    (:class:`~coleman.rotor.pylon.PylonRest`), then ``interblade_damper,
    interblade2_damper``.
    """

    def __post_init__(self) -> None:
        setf = lambda name, v: object.__setattr__(self, name, v)  # noqa: E731 (frozen dataclass)

        n = self.blades
        if isinstance(n, bool) or not isinstance(n, numbers.Real):
            raise ParameterError("blades", n, "must be an integer")
        if not isinstance(n, numbers.Integral):
            if not (math.isfinite(n) and float(n).is_integer()):
                raise ParameterError("blades", n, "must be an integer")
        if n < 1:
            raise ParameterError("blades", n, "must be >= 1")
        setf("blades", int(n))

        for name in ("blade_mass", "blade_cg_offset", "pylon_mass_x", "stiffness_x"):
            setf(name, _real(name, getattr(self, name), positive=True))
        for name in ("hinge_offset", "lag_spring", "lag_damper", "damping_x", "damping_y", "shaft_damping",
                     *INTERBLADE_STEPS):
            setf(name, _real(name, getattr(self, name)))
        for name in INTERBLADE_STEPS:
            check_interblade(name, getattr(self, name), self.blades)
        setf("pylon_mass_y", self.pylon_mass_x if self.pylon_mass_y is None
             else _real("pylon_mass_y", self.pylon_mass_y, positive=True))
        setf("stiffness_y", self.stiffness_x if self.stiffness_y is None
             else _real("stiffness_y", self.stiffness_y, allow_inf=True))

        r, inertia = self.blade_radius_of_gyration, self.blade_inertia
        if (r is None) == (inertia is None):
            raise ParameterError(
                "blade_radius_of_gyration", r,
                "give exactly one of blade_radius_of_gyration (r, about the blade's centre of mass) "
                f"and blade_inertia (I about the hinge); got {'both' if r is not None else 'neither'}",
            )
        if r is not None:
            setf("blade_radius_of_gyration", _real("blade_radius_of_gyration", r))
        else:
            i = _real("blade_inertia", inertia, positive=True)
            i_min = self.blade_mass * (self.blade_cg_offset * self.blade_cg_offset)  # inf, never OverflowError
            if math.isinf(i_min):
                key = "blade_mass" if self.blade_mass >= self.blade_cg_offset else "blade_cg_offset"
                raise ParameterError(key, getattr(self, key), "blade_mass * blade_cg_offset^2 overflows "
                                     "the floating-point range")
            if i < i_min * (1.0 - _INERTIA_RTOL):
                raise ParameterError(
                    "blade_inertia", inertia,
                    f"must be >= blade_mass * blade_cg_offset^2 = {i_min:.6g} kg m^2 "
                    "(the radius of gyration r^2 = I/m_b - b^2 cannot be negative)",
                )
            setf("blade_inertia", i)

    # ------------------------------------------------------------------ derived
    @property
    def inertia(self) -> float:
        """Blade inertia about the lag hinge, ``I = m_b (b^2 + r^2)`` [kg m^2]."""
        if self.blade_inertia is not None:
            return self.blade_inertia
        b, r = self.blade_cg_offset, self.blade_radius_of_gyration
        return self.blade_mass * (b * b + r * r)  # float products: inf on overflow, never OverflowError

    @property
    def radius_of_gyration(self) -> float:
        """Blade radius of gyration about its own centre of mass, ``r`` [m]."""
        if self.blade_radius_of_gyration is not None:
            return self.blade_radius_of_gyration
        b = self.blade_cg_offset
        return math.sqrt(max(0.0, self.blade_inertia / self.blade_mass - b * b))

    @property
    def equivalent_lag_damper(self) -> float:
        """Hub-to-blade damper equivalent to all the lag dampers on the cyclic lag modes [N m s/rad] (eq. D2).

        ``B_beta + 4 sin^2(pi/n) C_1 + 4 sin^2(2 pi/n) C_2`` (docs/theory.md,
        "Lag damper attachments"); ``lag_damper`` when there are no
        inter-blade dampers.
        """
        return equivalent_lag_damper(self._fields(), self.blades)

    def decoupled_lag_growth(self, omega: float) -> float:
        """Largest growth rate [1/s] of the lag modes that do not move the hub, at rotor speed ``omega`` [rad/s].

        For ``n >= 3`` equal blades the lag harmonics ``m != +-1`` (the
        collective mode, and the others) leave the hub at rest and are
        decoupled lag oscillators ``I s^2 + d_m s + K_beta + m_b a b omega^2 = 0``
        in the rotating frame, ``d_m`` the damping of
        :func:`~coleman.rotor.lag_dampers.harmonic_damping`; eq. 31 holds only
        the ``m = 1`` harmonic.  ``-inf`` for ``n < 3``.

        Parameters
        ----------
        omega : float
            Rotor speed [rad/s].
        """
        n, f = self.blades, self._fields()
        stiff = self.lag_spring + self.blade_mass * self.hinge_offset * self.blade_cg_offset * omega * omega
        out = -math.inf
        for m in {*range(n)} - {1, n - 1} if n >= 3 else ():
            d = harmonic_damping(f, n, m) / self.inertia
            k = stiff / self.inertia
            disc = 0.25 * d * d - k
            out = max(out, -0.5 * d + (math.sqrt(disc) if disc > 0 else 0.0))
        return out

    @property
    def blade_mass_total(self) -> float:
        """``n m_b`` [kg]; ``M_x = m_x + n m_b`` (:attr:`total_mass_x`)."""
        return self.blades * self.blade_mass

    # ------------------------------------------------------------- conversions
    def to_rotor(self) -> Rotor:
        """The nondimensional :class:`~coleman.rotor.nondimensional.Rotor` (docs/theory.md definitions).

        ``A1 = m_b a b / I``, ``A2 = K_beta / (I w_r^2)``,
        ``A3 = n m_b^2 b^2 / (2 M_x I)``, ``s = K_y / K_x``, ``mu = M_y / M_x``,
        ``lambda_x = B_x / (M_x w_r)``, ``lambda_y = B_y / (M_y w_r)``,
        ``lambda_beta = B_beta / (I w_r)``, ``lambda_a = B_a / (M_x w_r)``,
        with ``w_r`` carried along in rad/s.

        The ratios are those of :func:`coleman.rotor.reduction.reduce` (the one
        reduction, shared with the vectorised
        :func:`coleman.uncertainty.spec.nondimensional`), formed from
        ``h^2 = I / m_b = b^2 + r^2`` so that no intermediate overflows where
        the result is representable.  Values that
        overflow or underflow anyway (``w_r = 0`` or ``inf``, a parameter beyond
        :data:`coleman.rotor.nondimensional.MAX_PARAMETER`) raise
        :class:`~coleman.errors.ParameterError` naming the field of this rotor
        that is furthest from 1 in magnitude among those the quantity depends on.

        Raises :class:`~coleman.errors.FloquetRequired` (from ``Rotor``) for one
        or two blades on an anisotropic pylon.
        """
        with _named(self, "w_r"):
            wr = self.reference_frequency
            if not 0.0 < wr <= MAX_W_R:
                raise ArithmeticError(f"w_r = sqrt(K_x / M_x) = {wr:.3g} rad/s is out of (0, {MAX_W_R:g}]")
        with _named(self, "A1"):
            h = math.sqrt(self.blade_inertia / self.blade_mass) if self.blade_inertia is not None \
                else math.hypot(self.blade_cg_offset, self.blade_radius_of_gyration)  # h^2 = I / m_b
            if not 0.0 < h < math.inf:
                raise ArithmeticError(f"I / m_b = {h * h:.3g} m^2 is out of the floating-point range")
            params, wr = reduce(self._fields(), self.blades)
        for name, value in params.items():
            with _named(self, name):
                if math.isnan(value) or (math.isinf(value) and name != "s") or \
                        (name == "s" and math.isinf(value) and not math.isinf(self.stiffness_y)):
                    raise ArithmeticError(f"{name} = {value:.3g} is out of the floating-point range")
        with _named(self, None):
            return Rotor(**params, blades=self.blades, w_r=wr)

    def _fields(self) -> dict:
        """Every field but ``blades``, as floats (``None`` for the inertia field not given)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "blades"}

    def to_dict(self) -> dict:
        """SI floats keyed by field name; ``stiffness_y = inf`` is written ``"inf"``.

        Only the blade-inertia field that was given (``blade_radius_of_gyration``
        or ``blade_inertia``) appears, so ``PhysicalRotor(**d)`` rebuilds the rotor.
        """
        d = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if v is None:
                continue
            if isinstance(v, float) and math.isinf(v):
                v = "inf"
            d[f.name] = v
        return d

    def scaled(self, mass: float = 1.0, length: float = 1.0, time: float = 1.0) -> "PhysicalRotor":
        """The SAME physical rotor, with its numbers expressed in other units.

        Each factor is the number of new units in one old unit (so going from
        kg to g is ``mass=1000``; from seconds to minutes ``time=1/60``).  A
        quantity of dimension ``M^p L^q T^k`` has its number multiplied by
        ``mass^p length^q time^k``:

        =========================================  ===========================
        masses ``m_b, m_x, m_y``                   ``mass``
        lengths ``a, b, r``                        ``length``
        ``blade_inertia``                          ``mass * length^2``
        ``stiffness_x, stiffness_y``               ``mass / time^2``
        ``damping_x, damping_y, shaft_damping``    ``mass / time``
        ``lag_spring``                             ``mass * length^2 / time^2``
        ``lag_damper``                             ``mass * length^2 / time``
        =========================================  ===========================

        The nondimensional :meth:`to_rotor` parameters are unchanged, while
        ``reference_frequency`` (and any speed in "rad per time unit")
        is multiplied by ``1 / time``.  The result is no longer in SI units
        unless all three factors are 1; its speeds in rpm must be converted
        with the time unit in mind.
        """
        fm, fl, ft = _scale_factor("mass", mass), _scale_factor("length", length), _scale_factor("time", time)
        stiff, damp = fm / ft**2, fm / ft
        return PhysicalRotor(
            blades=self.blades,
            blade_mass=self.blade_mass * fm,
            hinge_offset=self.hinge_offset * fl,
            blade_cg_offset=self.blade_cg_offset * fl,
            blade_radius_of_gyration=None if self.blade_radius_of_gyration is None
            else self.blade_radius_of_gyration * fl,
            blade_inertia=None if self.blade_inertia is None else self.blade_inertia * fm * fl**2,
            lag_spring=self.lag_spring * fm * fl**2 / ft**2,
            lag_damper=self.lag_damper * fm * fl**2 / ft,
            pylon_mass_x=self.pylon_mass_x * fm,
            pylon_mass_y=self.pylon_mass_y * fm,
            stiffness_x=self.stiffness_x * stiff,
            stiffness_y=self.stiffness_y * stiff,
            damping_x=self.damping_x * damp,
            damping_y=self.damping_y * damp,
            shaft_damping=self.shaft_damping * damp,
            interblade_damper=self.interblade_damper * fm * fl**2 / ft,
            interblade2_damper=self.interblade2_damper * fm * fl**2 / ft,
        )
