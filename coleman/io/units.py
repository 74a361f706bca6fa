"""Physical units for rotor files: a lazily built pint registry and a safe parser.

pint is imported, and its registry built, on the first call that needs it
(:func:`registry` or :func:`parse_quantity` with a string); ``import coleman``
and ``import coleman.io.units`` never import pint.

Angular frequencies
-------------------
pint treats the radian as dimensionless, so ``rad/s``, ``1/s``, ``Hz`` and
``rpm`` all share the dimension ``1/[time]``.  Out of the box pint defines
``Hz = 1/s`` (so "1 Hz" would silently become 1 rad/s) and has no ``cpm``.  This
module's *own* registry (pint's application registry is left untouched) fixes
both, so that every rate is read as an angular frequency:

============================  ======================  ==================
written                       meaning                 in rad/s
============================  ======================  ==================
``"1 rad/s"``, ``"1 s^-1"``   radians per second      1
``"1 Hz"`` (``"1 kHz"`` ...)  **cycles** per second   2 pi = 6.2832
``"1 rpm"``                   revolutions per minute  2 pi / 60 = 0.10472
``"1 cpm"``                   cycles per minute       2 pi / 60 = 0.10472
``"1 rps"``                   revolutions per second  2 pi
============================  ======================  ==================

So ``"2.58 Hz"`` is 2 pi x 2.58 = 16.21 rad/s, and 1 cpm equals 1 rpm as an
angular speed (docs/theory.md: w_r = 155 cpm and omega = 0.8826 w_r give 136.8 rpm).
A bare inverse second (``"1 s^-1"``) is taken as rad/s.

Dimensions accepted by :func:`parse_quantity`
---------------------------------------------
=======================  ===============  ==================================
``dimension``            SI unit          typical input
=======================  ===============  ==================================
``"mass"``               kg               ``"40 kg"``, ``"88 lb"``
``"length"``             m                ``"2.5 m"``, ``"8.2 ft"``
``"stiffness"``          N/m              ``"420 kN/m"``, ``"2400 lbf/in"``
``"damping"``            N s/m            ``"10 kN*s/m"``
``"lag_stiffness"``      N m/rad          ``"5e4 N*m/rad"`` (= ``"5e4 N*m"``)
``"lag_damping"``        N m s/rad        ``"3000 ft*lbf*s/rad"``
``"angular_speed"``      rad/s            ``"400 rpm"``, ``"155 cpm"``, ``"2.58 Hz"``
``"inertia"``            kg m^2           ``"350 kg*m^2"``, ``"8300 lb*ft**2"``
``"moment"``             N m              ``"150 N*m"``, ``"110 ft*lbf"``
``"force"``              N                ``"2 kN"``, ``"450 lbf"``
``"angle"``              rad              ``"2 deg"``, ``"0.035 rad"``
``"velocity"``           m/s              ``"0.1 m/s"``, ``"20 ft/min"``
``"drag"``               kg/m             ``"50 kg/m"``, ``"50 N*s^2/m^2"``
=======================  ===============  ==================================

Because the radian is dimensionless, ``"N*m/rad"`` and ``"N*m"`` are the same
lag stiffness.

Parsing is done without ``eval`` and without sympy: a string must be a number
followed by a unit expression (names, ``*``, ``/``, ``^`` or ``**`` with
integer exponents, parentheses); the number is read by :func:`float` and the
unit by pint's own unit-expression parser.  Anything else is rejected.
"""

from __future__ import annotations

import math
import numbers
import re
import threading

from ..errors import ParameterError
from ..rotor.speed import TWO_PI, from_hz, from_rpm, speed_point, to_hz, to_rpm  # noqa: F401 (re-exported)

__all__ = [
    "DIMENSIONS",
    "registry",
    "parse_quantity",
    "to_rpm",
    "to_hz",
    "from_rpm",
    "from_hz",
    "speed_point",
]

#: ``dimension name -> (SI unit understood by pint, human description)``.
DIMENSIONS: dict[str, tuple[str, str]] = {
    "mass": ("kg", "a mass [kg]"),
    "length": ("m", "a length [m]"),
    "stiffness": ("N/m", "a linear stiffness [N/m]"),
    "damping": ("N*s/m", "a linear damping [N s/m]"),
    "lag_stiffness": ("N*m/rad", "a torsional (lag) stiffness [N m/rad]"),
    "lag_damping": ("N*m*s/rad", "a torsional (lag) damping [N m s/rad]"),
    "angular_speed": ("rad/s", "an angular speed [rad/s, rpm, cpm or Hz]"),
    "inertia": ("kg*m^2", "a moment of inertia [kg m^2]"),
    "pressure": ("Pa", "an elastic modulus [Pa]"),
    "density": ("kg/m^3", "a density [kg/m^3]"),
    "unbalance": ("kg*m", "an unbalance, mass times eccentricity [kg m, e.g. g*mm]"),
    "moment": ("N*m", "a moment [N m]"),
    "force": ("N", "a force [N]"),
    "angle": ("rad", "an angle [rad or deg]"),
    "velocity": ("m/s", "a speed [m/s]"),
    "drag": ("kg/m", "a quadratic drag coefficient, force per speed squared [kg/m = N s^2/m^2]"),
}

# Definitions added to (or replacing those of) the private registry.
_DEFINITIONS = (
    # Hz is cycles per second here, so a frequency in Hz is an angular frequency.
    "hertz = cycle / second = Hz",
    "cycles_per_minute = cycle / minute = cpm",
)

_MAX_LEN = 200
_NUMBER = r"[+-]?(?:(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?|(?i:inf(?:inity)?|nan))"
_UNIT = r"(?:[^\W\d]|\()[\w\s*/^()\-]*"
_QUANTITY_RE = re.compile(rf"\s*(?P<num>{_NUMBER})\s*(?P<unit>{_UNIT})?\s*")

_lock = threading.Lock()
_ureg = None


def registry():
    """The package's pint ``UnitRegistry``, created (and pint imported) on first use.

    It is a private registry, not pint's application registry; it differs from
    pint's defaults only in ``Hz`` (= cycle/s = 2 pi rad/s) and the added
    ``cpm`` (= cycle/min), see the module docstring.
    """
    global _ureg
    if _ureg is None:
        with _lock:
            if _ureg is None:
                import pint

                # "ignore" lets the Hz definition above replace pint's 1/s silently.
                ureg = pint.UnitRegistry(on_redefinition="ignore")
                for line in _DEFINITIONS:
                    ureg.define(line)
                _ureg = ureg
    return _ureg


def _dimension(dimension: str) -> tuple[str, str]:
    try:
        return DIMENSIONS[dimension]
    except KeyError:
        raise ValueError(f"unknown dimension {dimension!r}; expected one of {sorted(DIMENSIONS)}") from None


def _plain(name: str, value, allow_inf: bool) -> float:
    v = float(value)
    if math.isnan(v):
        raise ParameterError(name, value, "must not be NaN")
    if math.isinf(v) and not (allow_inf and v > 0):
        raise ParameterError(name, value, "must be finite")
    return v


def parse_quantity(name: str, value, dimension: str, *, allow_inf: bool = False,
                   plain_numbers: bool = True) -> float:
    """Convert a rotor-file value to a float in SI units.

    Parameters
    ----------
    name : str
        The key, used in error messages.
    value : int, float or str
        A plain number is taken to be in SI units already (rad/s for an
        angular speed) and returned as a float.  A string must be a number
        followed by a unit, e.g. ``"42 kg"``, ``"3000 ft*lbf*s/rad"``,
        ``"155 cpm"``; it is converted to the SI unit of ``dimension``.
    dimension : str
        One of :data:`DIMENSIONS` (``"mass"``, ``"length"``, ``"stiffness"``,
        ``"damping"``, ``"lag_stiffness"``, ``"lag_damping"``,
        ``"angular_speed"``, ``"inertia"``, ``"moment"``, ``"force"``, ``"angle"``).
    allow_inf : bool
        Accept ``+inf`` (a float, or the string ``"inf"``, with or without a
        unit of the right dimension); used for a rigid ``stiffness_y``.
    plain_numbers : bool
        Whether the caller accepts a plain (unquoted) number as SI, as a rotor
        file does; only the hint of the "no unit" message depends on it (a
        command-line option is always text, so it needs a unit).

    Raises
    ------
    ParameterError
        Naming ``name``: for a bool or other non-number, NaN, an infinity not
        allowed, a string that is not ``<number> <unit>``, an unknown unit, or
        a unit of the wrong dimension.
    """
    si, description = _dimension(dimension)
    if isinstance(value, bool):
        raise ParameterError(name, value, f"must be {description}, not a boolean")
    if isinstance(value, numbers.Real):
        return _plain(name, value, allow_inf)
    if not isinstance(value, str):
        raise ParameterError(
            name, value, f"must be {description}: a number (SI) or a string such as '1.5 {si}', "
            f"not a {type(value).__name__}"
        )
    if len(value) > _MAX_LEN:
        raise ParameterError(name, value, f"is longer than {_MAX_LEN} characters")
    m = _QUANTITY_RE.fullmatch(value)
    if m is None:
        raise ParameterError(
            name, value, f"must be {description} written as '<number> <unit>', e.g. '1.5 {si}'"
        )
    num_text, unit = m.group("num"), (m.group("unit") or "").strip()
    number = float(num_text)
    if math.isnan(number):
        raise ParameterError(name, value, "must not be NaN")
    if math.isinf(number):
        if not num_text.lstrip("+-").lower().startswith("inf"):
            raise ParameterError(name, value, "is out of the floating-point range")
        if not (allow_inf and number > 0):
            raise ParameterError(name, value, "must be finite")
    if not unit:
        if math.isinf(number):
            return number
        hint = ", or an unquoted number for SI" if plain_numbers else ""
        raise ParameterError(name, value, f"has no unit; write e.g. '{num_text} {si}'{hint}")
    # A minus sign may only start an exponent ("s^-1", "s**-1").
    if "-" in re.sub(r"(\^|\*\*)\s*-", r"\1", unit):
        raise ParameterError(name, value, f"unit {unit!r} is not a unit expression")

    ureg = registry()
    try:
        units = ureg.parse_units(unit)
    except Exception as exc:  # pint raises several types (undefined unit, syntax, ...)
        raise ParameterError(name, value, f"cannot read unit {unit!r}: {exc}") from None
    target = ureg.parse_units(si)
    if units.dimensionality != target.dimensionality:
        got = str(units.dimensionality)
        got = "dimensionless" if got == "dimensionless" or not units.dimensionality else got
        raise ParameterError(name, value, f"must be {description}, but {unit!r} has dimension {got}")
    if math.isinf(number):
        return number
    try:
        result = float(ureg.Quantity(number, units).to(target).magnitude)
    except Exception as exc:  # offset units and the like
        raise ParameterError(name, value, f"cannot convert {unit!r} to {si}: {exc}") from None
    if not math.isfinite(result):
        raise ParameterError(name, value, f"is out of the floating-point range in {si}")
    return result
