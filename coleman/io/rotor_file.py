'''Rotor files: TOML in, a validated :class:`RotorConfig` out.

Files are read with :mod:`tomllib` only; nothing in them is evaluated
(no ``eval``, no sympy, no pickle).  Values with units are parsed by
:func:`coleman.io.units.parse_quantity`, which accepts ``<number> <unit>``
strings and nothing else.

Layout
------
All keys are at the **top level** of the file (no ``[rotor]`` table).  The
rotor keys are the fields of :class:`~coleman.rotor.physical.PhysicalRotor`; three
more keys describe the analysis::

    name = "example 4-blade rotor"     # optional, any string
    blades = 4                         # integer >= 1 (required)
    blade_mass = "40 kg"               # m_b (required)
    hinge_offset = "0.3 m"             # a (required)
    blade_cg_offset = "2.5 m"          # b, hinge to blade c.m. (required)
    blade_radius_of_gyration = "1.6 m" # r about the blade c.m. ...
    # blade_inertia = "352.4 kg*m^2"   # ... OR I about the hinge (exactly one)
    lag_spring = "0 N*m/rad"           # K_beta (default 0)
    lag_damper = "3000 ft*lbf*s/rad"   # B_beta (default 0)
    pylon_mass_x = "2500 kg"           # m_x, blades excluded (required)
    pylon_mass_y = "3500 kg"           # m_y (default pylon_mass_x)
    stiffness_x = "420 kN/m"           # K_x (required, > 0)
    stiffness_y = "900 kN/m"           # K_y (default stiffness_x; 0 or "inf" allowed)
    damping_x = "10 kN*s/m"            # B_x (default 0)
    damping_y = "12 kN*s/m"            # B_y (default 0, not damping_x)
    shaft_damping = 0                  # B_a (default 0)
    interblade_damper = 0              # C_1, blade k to blade k+1 [N m s/rad] (default 0, n >= 3)
    interblade2_damper = 0             # C_2, blade k to blade k+2 [N m s/rad] (default 0, n >= 5)
    range = ["0 rpm", "400 rpm"]       # optional rotor-speed range to analyse
    points = 801                       # optional, 10 <= points <= 100000

Inter-blade lag dampers
-----------------------
``interblade_damper`` and ``interblade2_damper`` are rotational coefficients
on the relative lag rate of blades ``k`` and ``k + 1`` (``k + 2``), every
``k`` (docs/theory.md, "Lag damper attachments").  Either may instead be given
in its geometric form, a linear damper and its attachment radius from the
rotor axis, the same on both blades::

    interblade_damper = { linear = "12 kN*s/m", radius = "0.55 m" }

which is read as ``c (R - a)^2 cos^2(pi j / n)`` N m s/rad (eq. D3).  On
equal blades the constant-coefficient analysis uses the equivalent hub damper
``lag_damper + 4 sin^2(pi/n) C_1 + 4 sin^2(2 pi/n) C_2`` (eq. D2).

Nonlinear lag damper
--------------------
An optional ``[lag_damper_law]`` table (``kind = "linear" | "friction" |
"relief-valve" | "elastomeric"`` and its parameters) describes a nonlinear lag
damper at every hinge, in parallel with ``lag_damper``; its keys are those of
:mod:`coleman.io.damper_law_file` (:attr:`RotorConfig.lag_damper_law`).  Only
the limit-cycle analysis uses it (``coleman limit-cycle``).

Per-blade overrides
-------------------
A rotor whose blades differ (one lag damper inoperative, a mistuned lag
spring, dissimilar or unequally spaced blades) repeats a ``[[blade]]`` table
for each blade that differs from the top-level values::

    [[blade]]
    index = 0                          # 0 .. blades-1; blade k sits at azimuth 2 pi k / n
    lag_damper = 0                     # this blade's damper is inoperative

Allowed keys: ``index`` (required, each index at most once), ``blade_mass``,
``hinge_offset``, ``blade_cg_offset``, ``blade_radius_of_gyration`` or
``blade_inertia`` (at most one), ``lag_spring``, ``lag_damper``,
``interblade_damper`` and ``interblade2_damper`` (the damper between blade
``index`` and blade ``index + 1`` or ``index + 2``; ``0`` removes it), in the
same units and forms as at the top level, and ``azimuth`` (the blade's azimuth at ``t = 0``: a
number in rad, or a string in ``deg`` or ``rad``, e.g. ``"95 deg"``).  A blade
that changes its mass or c.g. offset keeps the top-level radius of gyration
``r`` (so ``I = m_b (b^2 + r^2)`` is recomputed) when the file gives ``r``,
and keeps ``blade_inertia`` when the file gives that.  Such a rotor has no
polar symmetry, so only the Floquet tools read it:
``load_rotor(path, per_blade=True)`` and :meth:`RotorConfig.bladed_rotor`
(``coleman floquet``, ``coleman simulate``); the other readers refuse it with
a :class:`~coleman.errors.ConfigError` rather than ignore the overrides.
``[[blade]]`` tables next to ``[[airframe_mode]]`` tables are read by
``load_rotor(path, per_blade=True, airframe=True)`` (``coleman floquet``):
the individual blades on the airframe modes
(:class:`~coleman.floquet.airframe_model.ModalBladedRotor`).

A plain number is in SI units (kg, m, N/m, N s/m, N m/rad, N m s/rad, rad/s,
kg m^2).  A string carries its own unit; angular speeds accept ``rad/s``,
``rpm``, ``cpm`` and ``Hz`` (Hz = cycles per second, see
:mod:`coleman.io.units`).  ``stiffness_y = inf`` (the TOML float) or ``"inf"``
means rigid in y.

Airframe modes
--------------
``[[airframe_mode]]`` tables may replace the pylon keys (the airframe at the
hub by its modes, docs/airframe_modes.md); such a file is read by
:mod:`coleman.io.airframe_file` into :attr:`RotorConfig.airframe`.

Errors
------
* unreadable file, not UTF-8, invalid TOML (with the line), empty file
  ("no rotor parameters"), unknown keys (with a "did you mean" suggestion),
  missing required keys: :class:`~coleman.errors.ConfigError`;
* a value of the wrong type (bool, table, list, ...), the wrong dimension,
  NaN, an infinity, or out of range: :class:`~coleman.errors.ParameterError`
  naming the key.
'''

from __future__ import annotations

import difflib
import math
import os
import re
import warnings
from dataclasses import dataclass, fields
from pathlib import Path

from ..errors import ConfigError, ParameterError, SuspiciousInput, short_repr
from ..rotor.airframe import AirframeRotor
from ..rotor.lag_dampers import INTERBLADE_STEPS, rotational_coefficient
from ..rotor.physical import PhysicalRotor
from ..rotor.speed import to_rpm
from .files import parse_toml, read_text_file
from .rotor_example import dumps_example
from .units import parse_quantity

__all__ = ["RotorConfig", "load_rotor", "loads_rotor", "dumps_example", "ROTOR_KEYS", "KEY_DIMENSIONS",
           "BLADE_KEYS", "parse_range", "warn_implausible", "check_keys"]

#: Dimension (see :data:`coleman.io.units.DIMENSIONS`) of every dimensional rotor key.
KEY_DIMENSIONS: dict[str, str] = {
    "blade_mass": "mass",
    "hinge_offset": "length",
    "blade_cg_offset": "length",
    "blade_radius_of_gyration": "length",
    "blade_inertia": "inertia",
    "lag_spring": "lag_stiffness",
    "lag_damper": "lag_damping",
    "pylon_mass_x": "mass",
    "pylon_mass_y": "mass",
    "stiffness_x": "stiffness",
    "stiffness_y": "stiffness",
    "damping_x": "damping",
    "damping_y": "damping",
    "shaft_damping": "damping",
    "interblade_damper": "lag_damping",
    "interblade2_damper": "lag_damping",
}

#: Keys that set :class:`PhysicalRotor` fields.
ROTOR_KEYS: tuple[str, ...] = tuple(f.name for f in fields(PhysicalRotor))
_REQUIRED = ("blades", "blade_mass", "hinge_offset", "blade_cg_offset", "pylon_mass_x", "stiffness_x")
_ANALYSIS_KEYS = ("range", "points", "name")
_ALL_KEYS = ROTOR_KEYS + _ANALYSIS_KEYS + ("blade", "airframe_mode", "lag_damper_law")
#: Keys of a ``[[blade]]`` table.
BLADE_KEYS: tuple[str, ...] = ("index", "blade_mass", "hinge_offset", "blade_cg_offset", "blade_radius_of_gyration",
                               "blade_inertia", "lag_spring", "lag_damper", "interblade_damper",
                               "interblade2_damper", "azimuth")
_MIN_POINTS, _MAX_POINTS = 10, 100_000

assert set(KEY_DIMENSIONS) | {"blades"} == set(ROTOR_KEYS)


@dataclass(frozen=True)
class RotorConfig:
    """A loaded rotor file.

    Attributes
    ----------
    rotor : PhysicalRotor
        The rotor, in SI units.
    speed_range : (float, float) or None
        Rotor-speed range ``(lo, hi)`` in rad/s, ``0 <= lo < hi``, from ``range``.
    points : int or None
        Number of speeds to analyse, from ``points``.
    name : str or None
        From ``name``.
    blade_overrides : tuple of dict
        One dict per ``[[blade]]`` table, SI floats keyed like the file
        (``index`` an int); empty without overrides.
    airframe : AirframeRotor or None
        The rotor of a file with ``[[airframe_mode]]`` tables
        (:mod:`coleman.io.airframe_file`); ``rotor`` is then ``None``.
    lag_damper_law : DamperLaw or None
        From the ``[lag_damper_law]`` table (:mod:`coleman.io.damper_law_file`), in
        parallel with ``rotor.lag_damper``; ``None`` without one.
    """

    rotor: PhysicalRotor | None
    speed_range: tuple[float, float] | None = None
    points: int | None = None
    name: str | None = None
    blade_overrides: tuple[dict, ...] = ()
    airframe: AirframeRotor | None = None
    lag_damper_law: object = None

    def bladed_rotor(self):
        """The individual-blade rotor with the ``[[blade]]`` overrides applied.

        A :class:`~coleman.floquet.model.BladedRotor` on the pylon, or for a file with
        ``[[airframe_mode]]`` tables a :class:`~coleman.floquet.airframe_model.ModalBladedRotor` on
        the airframe modes (docs/airframe_modes.md, "The individual-blade model");
        the overrides are applied by :func:`_apply_overrides` in both cases.
        """
        from ..floquet.airframe_model import ModalBladedRotor
        from ..floquet.model import BladedRotor

        if self.airframe is not None:
            return _apply_overrides(ModalBladedRotor.from_airframe(self.airframe),
                                    self.airframe.blade_radius_of_gyration, self.blade_overrides)
        return _apply_overrides(BladedRotor.from_physical(self.rotor), self.rotor.blade_radius_of_gyration,
                                self.blade_overrides)


def _apply_overrides(base, r_top: float | None, overrides):
    """``base`` (equal blades, a BladedRotor or ModalBladedRotor) with the ``[[blade]]`` overrides applied.

    A blade that changes its mass or c.g. offset keeps the top-level radius of
    gyration ``r_top`` (``I = m_b (b^2 + r^2)`` recomputed) when the file
    gives one, else its inertia (module docstring, "Per-blade overrides").
    """
    from dataclasses import replace

    from ..floquet.model import Blade

    blades = list(base.blades)
    n = len(blades)
    dampers = {name: list(getattr(base, name + "s") or (0.0,) * n) for name in INTERBLADE_STEPS}
    for o in overrides:
        for name in INTERBLADE_STEPS:
            if name in o:
                dampers[name][o["index"]] = o[name]
        k = o["index"]
        b0 = blades[k]
        mass = o.get("blade_mass", b0.mass)
        cg = o.get("blade_cg_offset", b0.cg_offset)
        if "blade_inertia" in o:
            inertia = o["blade_inertia"]
        elif "blade_radius_of_gyration" in o:
            inertia = mass * (cg**2 + o["blade_radius_of_gyration"] ** 2)
        elif r_top is not None:
            inertia = mass * (cg**2 + r_top**2)
        else:
            inertia = b0.inertia
        try:
            blades[k] = Blade(mass, o.get("hinge_offset", b0.hinge_offset), cg, inertia,
                              o.get("lag_spring", b0.lag_spring), o.get("lag_damper", b0.lag_damper),
                              o.get("azimuth", b0.azimuth))
        except ParameterError as err:
            key = {"mass": "blade_mass", "cg_offset": "blade_cg_offset",
                   "inertia": "blade_inertia"}.get(err.name, err.name)
            raise ParameterError(f"blade[{k}].{key}", err.value, err.reason) from err
    ib = {name + "s": tuple(v) if any(v) else () for name, v in dampers.items()}
    try:
        return replace(base, blades=tuple(blades), **ib)
    except ParameterError as err:  # too few blades for an inter-blade damper given in [[blade]] only
        key = err.name.removesuffix("s")
        raise ParameterError(key, err.value, err.reason) from err


def check_keys(table: dict, allowed, context: str) -> None:
    """Refuse keys of ``table`` not in ``allowed``: one :class:`ConfigError` naming each, with a "did you mean".

    Parameters
    ----------
    table : dict
        A TOML table.
    allowed : sequence of str
        Its keys.
    context : str
        Where the table is, e.g. ``"rotor.toml: [[blade]] #2"``.
    """
    unknown = [k for k in table if k not in allowed]
    if unknown:
        parts = []
        for k in unknown:
            close = difflib.get_close_matches(k, allowed, n=1, cutoff=0.6)
            parts.append(f"unknown key {k!r}" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise ConfigError(f"{context}: " + "; ".join(parts) + f"; allowed: {', '.join(allowed)}")


def _suggest(key: str) -> str:
    close = difflib.get_close_matches(key, _ALL_KEYS, n=1, cutoff=0.6)
    if not close:
        close = [k for k in _ALL_KEYS if k.lower() == key.lower()]
    return f" (did you mean {close[0]!r}?)" if close else ""


def _tagged(err: ParameterError, source: str) -> ParameterError:
    return ParameterError(err.name, err.value, f"{err.reason} [{source}]")


def parse_range(value, source: str = "<string>") -> tuple[float, float]:
    """A ``range`` value (two angular speeds) in rad/s, ``0 <= lo < hi``; a :class:`ParameterError` otherwise.

    A nonzero plain number is read as rad/s (plain numbers are SI) with a
    :class:`~coleman.errors.SuspiciousInput` warning, since ``[0, 400]`` is
    more often meant in rpm.

    Parameters
    ----------
    value : list
        Two speeds, each a plain number (rad/s) or a string with its unit.
    source : str
        Names the file in the warning.
    """
    if not isinstance(value, list) or len(value) != 2:
        raise ParameterError("range", value, 'must be a list of two angular speeds, e.g. ["0 rpm", "400 rpm"]')
    lo, hi = (parse_quantity(f"range[{i}]", v, "angular_speed") for i, v in enumerate(value))
    if lo < 0:
        raise ParameterError("range", value, "the lower speed must be >= 0")
    if not lo < hi:
        raise ParameterError("range", value, "the lower speed must be below the upper speed")
    if any(isinstance(v, (int, float)) and v != 0 for v in value):
        warnings.warn(f"{source}: range = {short_repr(value)} has plain numbers, read as rad/s "
                      f"({to_rpm(lo):.4g} .. {to_rpm(hi):.4g} rpm); give units, e.g. "
                      f'["{value[0]} rpm", "{value[1]} rpm"], to say which you mean', SuspiciousInput, stacklevel=2)
    return (lo, hi)


#: ``w_r`` (rad/s) and ``s`` outside these bounds are read, with a :class:`~coleman.errors.SuspiciousInput` warning.
PLAUSIBLE_W_R = (0.5, 500.0)
PLAUSIBLE_S = (1e-3, 1e3)


def warn_implausible(rotor: PhysicalRotor, source: str = "<string>") -> None:
    """Warn (:class:`~coleman.errors.SuspiciousInput`) when ``w_r`` or ``s`` is physically implausible.

    ``w_r = sqrt(K_x / M_x)`` outside :data:`PLAUSIBLE_W_R` rad/s, or
    ``s = K_y / K_x`` outside :data:`PLAUSIBLE_S` (``0`` and ``inf``, a pylon
    free or rigid in y, are taken as meant) usually mean a plain number in the
    wrong unit (``stiffness_x = 420`` is 420 N/m).

    Parameters
    ----------
    rotor : PhysicalRotor
        The rotor read.
    source : str
        Names the file in the warning.
    """
    wr = rotor.reference_frequency
    if not PLAUSIBLE_W_R[0] <= wr <= PLAUSIBLE_W_R[1]:
        warnings.warn(f"{source}: w_r = sqrt(stiffness_x / M_x) = {wr:.4g} rad/s ({to_rpm(wr):.4g} rpm) is outside "
                      f"the plausible {PLAUSIBLE_W_R[0]:g} .. {PLAUSIBLE_W_R[1]:g} rad/s; plain numbers are SI "
                      f"(stiffness_x = {rotor.stiffness_x:g} N/m, M_x = {rotor.total_mass_x:g} kg): check the units",
                      SuspiciousInput, stacklevel=2)
    s = rotor.stiffness_y / rotor.stiffness_x
    if 0.0 < s < math.inf and not PLAUSIBLE_S[0] <= s <= PLAUSIBLE_S[1]:
        warnings.warn(f"{source}: s = stiffness_y / stiffness_x = {s:.4g} is outside the plausible "
                      f"{PLAUSIBLE_S[0]:g} .. {PLAUSIBLE_S[1]:g} (stiffness_x = {rotor.stiffness_x:g} N/m, "
                      f"stiffness_y = {rotor.stiffness_y:g} N/m): check the units", SuspiciousInput, stacklevel=2)


def _parse_points(value) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ParameterError("points", value, "must be an integer")
    if not _MIN_POINTS <= value <= _MAX_POINTS:
        raise ParameterError("points", value, f"must be between {_MIN_POINTS} and {_MAX_POINTS}")
    return value


def _parse_blades(value):
    # Integer-valued floats (4.0) are accepted by PhysicalRotor; everything
    # else that is not a number is refused here with a clear message.
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError("blades", value, "must be an integer")
    return value


_ANGLE = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(deg|degree|degrees|rad|radian|radians)\s*$")


def _parse_azimuth(name: str, value) -> float:
    if isinstance(value, str):
        m = _ANGLE.match(value)
        if not m:
            raise ParameterError(name, value, 'must be an angle: a number (rad) or e.g. "90 deg", "1.57 rad"')
        v = float(m.group(1))
        v = v * math.pi / 180 if m.group(2).startswith("deg") else v
    elif isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(name, value, 'must be an angle: a number (rad) or e.g. "90 deg"')
    else:
        v = float(value)
    if not math.isfinite(v):
        raise ParameterError(name, value, "must be finite")
    return v


_GEOMETRIC_KEYS = ("linear", "radius")


def _parse_damper(name: str, key: str, value, blades, hinge_offset) -> float:
    """An inter-blade damper: a rotational coefficient, or ``{linear, radius}`` (eq. D3)."""
    if not isinstance(value, dict):
        return parse_quantity(name, value, "lag_damping")
    unknown = [k for k in value if k not in _GEOMETRIC_KEYS]
    missing = [k for k in _GEOMETRIC_KEYS if k not in value]
    if unknown or missing:
        what = "; ".join([f"unknown key {k!r}" for k in unknown] + [f"missing key {k!r}" for k in missing])
        raise ParameterError(name, value, f"{what}: give a rotational coefficient [N*m*s/rad] or "
                             '{ linear = "<c> N*s/m", radius = "<R> m" }')
    c = parse_quantity(f"{name}.linear", value["linear"], "damping")
    if c < 0:
        raise ParameterError(f"{name}.linear", value["linear"], "must be >= 0")
    radius = parse_quantity(f"{name}.radius", value["radius"], "length")
    if isinstance(blades, bool) or not isinstance(blades, (int, float)) or blades < 1:
        raise ParameterError("blades", blades, "must be an integer >= 1")
    if isinstance(hinge_offset, dict):
        raise ParameterError("hinge_offset", hinge_offset, "must be a length")
    a = parse_quantity("hinge_offset", hinge_offset, "length")
    return rotational_coefficient(c, radius, a, int(blades), INTERBLADE_STEPS[key], name)


def _parse_blade_overrides(tables, n: int, source: str, hinge_offset: float) -> tuple[dict, ...]:
    if not isinstance(tables, list) or not all(isinstance(t, dict) for t in tables):
        raise ParameterError("blade", tables, "must be [[blade]] tables (an array of tables, each with an index)")
    out, seen = [], {}
    for i, t in enumerate(tables):
        where = f"[[blade]] #{i + 1}"
        check_keys(t, BLADE_KEYS, f"{source}: {where}")
        if "index" not in t:
            raise ConfigError(f"{source}: {where}: missing required key: index (0 .. {n - 1})")
        k = t["index"]
        if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < n:
            raise ParameterError("index", k, f"must be an integer 0 .. {n - 1} (blades = {n}; {where})")
        if k in seen:
            raise ConfigError(f"{source}: {where}: duplicate index = {k} (also in [[blade]] #{seen[k] + 1})")
        seen[k] = i
        if "blade_radius_of_gyration" in t and "blade_inertia" in t:
            raise ParameterError(f"blade[{k}].blade_inertia", t["blade_inertia"],
                                 "give blade_radius_of_gyration or blade_inertia, not both")
        d = {"index": k}
        for key, v in t.items():
            if key == "azimuth":
                d[key] = _parse_azimuth(f"blade[{k}].azimuth", v)
            elif key in INTERBLADE_STEPS:
                d[key] = _parse_damper(f"blade[{k}].{key}", key, v, n, hinge_offset)
            elif key != "index":
                d[key] = parse_quantity(f"blade[{k}].{key}", v, KEY_DIMENSIONS[key])
        out.append(d)
    return tuple(sorted(out, key=lambda d: d["index"]))


def _from_document(doc: dict, source: str, per_blade: bool = False, airframe: bool = False) -> RotorConfig:
    if not doc:
        raise ConfigError(f"{source}: no rotor parameters (the file is empty)")

    unknown = [k for k in doc if k not in _ALL_KEYS]
    if unknown:
        parts = []
        for k in unknown:
            hint = _suggest(k)
            if not hint and isinstance(doc[k], dict):
                hint = " (tables are not used: put the rotor keys at the top level of the file)"
            parts.append(f"unknown key {k!r}{hint}")
        raise ConfigError(f"{source}: " + "; ".join(parts))

    if "airframe_mode" in doc:  # the airframe at the hub by its modes (coleman.io.airframe_file)
        from .airframe_file import airframe_config

        if not airframe:
            raise ConfigError(f"{source}: [[airframe_mode]] tables: airframe modes are analysed by "
                              "coleman stability and coleman floquet (coleman.stability, "
                              "coleman.floquet.ModalBladedRotor); this reader needs the pylon keys")
        return airframe_config(doc, source, per_blade=per_blade)

    if "blade" in doc and not per_blade:
        raise ConfigError(f"{source}: [[blade]] overrides make the blades differ (no polar symmetry); "
                          "this analysis needs equal blades: use coleman floquet or coleman simulate")

    if not any(k in doc for k in ROTOR_KEYS):
        raise ConfigError(f"{source}: no rotor parameters (expected keys such as {', '.join(_REQUIRED)})")

    missing = [k for k in _REQUIRED if k not in doc]
    if "blade_radius_of_gyration" not in doc and "blade_inertia" not in doc:
        missing.append("blade_radius_of_gyration (or blade_inertia)")
    if missing:
        raise ConfigError(f"{source}: missing required key{'s' if len(missing) > 1 else ''}: {', '.join(missing)}")

    try:
        kwargs = {}
        for key in ROTOR_KEYS:
            if key not in doc:
                continue
            if key == "blades":
                kwargs[key] = _parse_blades(doc[key])
            elif key in INTERBLADE_STEPS:
                kwargs[key] = _parse_damper(key, key, doc[key], doc["blades"], doc["hinge_offset"])
            else:
                kwargs[key] = parse_quantity(key, doc[key], KEY_DIMENSIONS[key], allow_inf=(key == "stiffness_y"))
        rotor = PhysicalRotor(**kwargs)
        warn_implausible(rotor, source)
        speed_range = parse_range(doc["range"], source) if "range" in doc else None
        points = _parse_points(doc["points"]) if "points" in doc else None
        name = doc.get("name")
        if name is not None and not isinstance(name, str):
            raise ParameterError("name", name, "must be a string")
        overrides = _parse_blade_overrides(doc["blade"], rotor.blades, source, rotor.hinge_offset) \
            if "blade" in doc else ()
        cfg = RotorConfig(rotor=rotor, speed_range=speed_range, points=points, name=name, blade_overrides=overrides)
        if "lag_damper_law" in doc:
            from dataclasses import replace as _replace

            from .damper_law_file import parse_damper_law

            cfg = _replace(cfg, lag_damper_law=parse_damper_law(doc["lag_damper_law"]))
        if "blade" in doc:
            cfg.bladed_rotor()  # validate the blades now (I >= m_b b^2, finite stiffness_y), naming the file
    except ParameterError as err:
        raise _tagged(err, source) from err
    return cfg


def loads_rotor(text: str, *, source: str = "<string>", per_blade: bool = False,
                airframe: bool = False) -> RotorConfig:
    """Parse rotor-file text (TOML); ``source`` names it in error messages.

    Parameters
    ----------
    text : str
        TOML text (layout in the module docstring).
    source : str
        Name used in error messages.
    per_blade : bool
        Accept ``[[blade]]`` overrides (refused with a ConfigError otherwise).
    airframe : bool
        Accept ``[[airframe_mode]]`` tables (:mod:`coleman.io.airframe_file`;
        refused with a ConfigError otherwise).

    Returns
    -------
    RotorConfig
    """
    doc = parse_toml(text, source)
    return _from_document(doc, source, per_blade, airframe)


def load_rotor(path: str | os.PathLike, *, per_blade: bool = False, airframe: bool = False) -> RotorConfig:
    """Read and validate a rotor file (layout in the module docstring).

    Parameters
    ----------
    path : str or PathLike
        The rotor file.
    per_blade : bool
        Accept ``[[blade]]`` overrides (refused with a ConfigError otherwise).
    airframe : bool
        Accept ``[[airframe_mode]]`` tables (refused with a ConfigError otherwise).

    Returns
    -------
    RotorConfig
    """
    p = Path(path)
    text = read_text_file(p, "rotor file")
    return loads_rotor(text, source=str(p), per_blade=per_blade, airframe=airframe)
