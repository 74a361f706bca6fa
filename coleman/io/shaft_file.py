'''Shaft files: TOML in, a validated :class:`~coleman.shaft.model.Shaft` out (docs/shafts.md).

Read with :mod:`tomllib` only; values with units through
:func:`coleman.io.units.parse_quantity` (a plain number is SI)::

    name = "compressor rotor"
    youngs_modulus = "211 GPa"         # default of every section (default 211 GPa)
    density = "7850 kg/m^3"            # default of every section (default 7850 kg/m^3)
    range = ["0 rpm", "30000 rpm"]     # speeds to search (required by the commands)
    shear = true                       # optional: Timoshenko sections (default false: Euler-Bernoulli)
    poissons_ratio = 0.3               # optional, with shear (default 0.3); or shear_modulus = "81 GPa"

    [[section]]                        # section i joins stations i and i + 1, in file order
    length = "0.1 m"
    outer_diameter = "60 mm"
    inner_diameter = "0 mm"            # optional, default 0 (solid)
    repeat = 4                         # optional: this section 4 times in a row (stations in between)
    # shear, poissons_ratio, shear_modulus: optional, as at the top level (this section's own)

    [[disc]]
    station = 3
    mass = "25 kg"
    polar_inertia = "0.4 kg*m^2"       # optional, default 0
    diametral_inertia = "0.22 kg*m^2"  # optional, default 0

    [[bearing]]
    station = 0
    kxx = "50 MN/m"                    # kyy defaults to kxx; kxy, kyx default 0
    # rigid = true                     # a pinned support instead (no stiffness keys)

    [[bearing]]                        # coefficients tabulated against speed (linear in between)
    station = 12
    speeds = ["1000 rpm", "5000 rpm", "9000 rpm"]
    kxx = ["40 MN/m", "45 MN/m", "52 MN/m"]   # a list per tabulated coefficient, one value per speed
    kxy = ["2 MN/m", "9 MN/m", "17 MN/m"]
    kyx = ["-2 MN/m", "-9 MN/m", "-17 MN/m"]
    cxx = "30 kN*s/m"                  # a plain value holds at every speed
    pedestal_mass = "80 kg"            # optional support mass between bearing and ground
    pedestal_kxx = "200 MN/m"          # its stiffness to the ground (pedestal_kyy defaults to it)
    pedestal_cxx = "20 kN*s/m"         # its damping to the ground (pedestal_cyy defaults to it)

    [[unbalance]]                      # for coleman shaft unbalance
    station = 3
    magnitude = "50 g*mm"              # mass times eccentricity
    angle = "90 deg"                   # optional, default 0 (from x, in the sense of rotation)

Unknown keys get a "did you mean" hint; a value of the wrong dimension, a
negative value or a station that does not exist raises
:class:`~coleman.errors.ParameterError` naming the table and key.
'''

from __future__ import annotations

import os
from pathlib import Path

from ..errors import ConfigError, ParameterError
from ..shaft.model import Bearing, Disc, Section, Shaft
from ..shaft.unbalance import Unbalance
from .files import parse_toml, read_text_file
from .rotor_file import check_keys, parse_range
from .units import parse_quantity

__all__ = ["ShaftConfig", "load_shaft", "loads_shaft", "SHAFT_KEYS"]

#: Keys of each table, with their dimension (``None``: not a quantity).
SHAFT_KEYS: dict[str, dict[str, str | None]] = {
    "": {"name": None, "youngs_modulus": "pressure", "density": "density", "range": None,
         "shear": None, "poissons_ratio": None, "shear_modulus": "pressure",
         "section": None, "disc": None, "bearing": None, "unbalance": None},
    "section": {"length": "length", "outer_diameter": "length", "inner_diameter": "length",
                "youngs_modulus": "pressure", "density": "density", "shear": None, "poissons_ratio": None,
                "shear_modulus": "pressure", "repeat": None},
    "disc": {"station": None, "mass": "mass", "polar_inertia": "inertia", "diametral_inertia": "inertia"},
    "unbalance": {"station": None, "magnitude": "unbalance", "angle": "angle"},
    "bearing": {"station": None, "kxx": "stiffness", "kyy": "stiffness", "kxy": "stiffness", "kyx": "stiffness",
                "cxx": "damping", "cyy": "damping", "cxy": "damping", "cyx": "damping", "rigid": None,
                "speeds": "angular_speed", "pedestal_mass": "mass", "pedestal_kxx": "stiffness",
                "pedestal_kyy": "stiffness", "pedestal_cxx": "damping", "pedestal_cyy": "damping"},
}
_MAX_REPEAT = 10_000


class ShaftConfig:
    """A loaded shaft file.

    Attributes
    ----------
    shaft : Shaft
    speed_range : (float, float) or None
        The speeds to search [rad/s], from ``range``.
    unbalances : tuple of Unbalance
        From the ``[[unbalance]]`` tables (:class:`~coleman.shaft.unbalance.Unbalance`).
    """

    def __init__(self, shaft: Shaft, speed_range: tuple[float, float] | None, unbalances: tuple = ()):
        self.shaft = shaft
        self.speed_range = speed_range
        self.unbalances = unbalances


def _tables(doc: dict, kind: str, source: str) -> list[dict]:
    t = doc.get(kind, [])
    if not isinstance(t, list) or not all(isinstance(x, dict) for x in t):
        raise ParameterError(kind, t, f"must be [[{kind}]] tables")
    for i, x in enumerate(t):
        check_keys(x, tuple(SHAFT_KEYS[kind]), f"{source}: [[{kind}]] #{i + 1}")
    return t


def _int(name: str, value, lo: int = 0, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < lo or (hi is not None and value > hi):
        raise ParameterError(name, value, f"must be an integer >= {lo}" + (f" and <= {hi}" if hi is not None else ""))
    return value


def _value(name: str, value, dimension: str):
    """A quantity, or a list of quantities (a coefficient tabulated against speed) as a tuple."""
    if isinstance(value, list):
        if not value:
            raise ParameterError(name, value, "must hold at least one value")
        return tuple(parse_quantity(f"{name}[{i}]", v, dimension) for i, v in enumerate(value))
    return parse_quantity(name, value, dimension)


def _q(name: str, table: dict, key: str, kind: str, default=None):
    if key not in table:
        if default is None:
            raise ParameterError(name, None, "is required")
        return default
    return parse_quantity(name, table[key], SHAFT_KEYS[kind][key])


def _shear(table: dict, kind: str, prefix: str) -> dict:
    """The ``shear``, ``poissons_ratio`` and ``shear_modulus`` keys of a table, as Section keywords."""
    out = {}
    if "shear" in table:
        if not isinstance(table["shear"], bool):
            raise ParameterError(f"{prefix}shear", table["shear"], "must be true or false")
        out["shear"] = table["shear"]
    if "poissons_ratio" in table:
        nu = table["poissons_ratio"]
        if isinstance(nu, bool) or not isinstance(nu, (int, float)):
            raise ParameterError(f"{prefix}poissons_ratio", nu, "must be a plain number in (-1, 0.5)")
        out["poissons_ratio"] = float(nu)
    if "shear_modulus" in table:
        out["shear_modulus"] = _q(f"{prefix}shear_modulus", table, "shear_modulus", kind)
    if "poissons_ratio" in out and "shear_modulus" in out:
        raise ParameterError(f"{prefix}shear_modulus", table["shear_modulus"],
                             "give poissons_ratio or shear_modulus, not both")
    return out


def _from_document(doc: dict, source: str) -> ShaftConfig:
    if not doc:
        raise ConfigError(f"{source}: no shaft (the file is empty)")
    check_keys(doc, tuple(SHAFT_KEYS[""]), f"{source}: top level")
    sections_t = _tables(doc, "section", source)
    if not sections_t:
        raise ConfigError(f"{source}: missing [[section]] tables (a shaft needs at least one section)")
    E = _q("youngs_modulus", doc, "youngs_modulus", "", 2.11e11)
    rho = _q("density", doc, "density", "", 7850.0)
    shear_top = _shear(doc, "", "")
    sections = []
    for i, t in enumerate(sections_t):
        w = f"section[{i}]"
        try:
            own = _shear(t, "section", f"{w}.")
            shear = {"shear": own.get("shear", shear_top.get("shear", False))}
            given = {k: v for k, v in own.items() if k != "shear"}
            shear.update(given or {k: v for k, v in shear_top.items() if k != "shear"})
            sec = Section(_q(f"{w}.length", t, "length", "section"), _q(f"{w}.outer_diameter", t, "outer_diameter",
                                                                        "section"),
                          _q(f"{w}.inner_diameter", t, "inner_diameter", "section", 0.0),
                          _q(f"{w}.youngs_modulus", t, "youngs_modulus", "section", E),
                          _q(f"{w}.density", t, "density", "section", rho), **shear)
        except ParameterError as err:
            raise ParameterError(err.name if err.name.startswith("section[") else f"{w}.{err.name}", err.value,
                                 err.reason) from None
        sections += [sec] * _int(f"{w}.repeat", t.get("repeat", 1), 1, _MAX_REPEAT)
    last = len(sections)
    discs = []
    for i, t in enumerate(_tables(doc, "disc", source)):
        w = f"disc[{i}]"
        st = _int(f"{w}.station", t.get("station"), 0, last)
        try:
            discs.append(Disc(st, _q(f"{w}.mass", t, "mass", "disc"),
                              _q(f"{w}.polar_inertia", t, "polar_inertia", "disc", 0.0),
                              _q(f"{w}.diametral_inertia", t, "diametral_inertia", "disc", 0.0)))
        except ParameterError as err:
            raise ParameterError(err.name if err.name.startswith("disc[") else f"{w}.{err.name}", err.value,
                                 err.reason) from None
    bearings = []
    for i, t in enumerate(_tables(doc, "bearing", source)):
        w = f"bearing[{i}]"
        st = _int(f"{w}.station", t.get("station"), 0, last)
        rigid = t.get("rigid", False)
        if not isinstance(rigid, bool):
            raise ParameterError(f"{w}.rigid", rigid, "must be true or false")
        given = [k for k in t if k not in ("station", "rigid")]
        if rigid and given:
            raise ParameterError(f"{w}.{given[0]}", t[given[0]], "a rigid bearing takes no stiffness or damping")
        if not rigid and "kxx" not in t:
            raise ParameterError(f"{w}.kxx", None, "is required (or rigid = true)")
        kw = {k: _value(f"{w}.{k}", t[k], SHAFT_KEYS["bearing"][k]) for k in given}
        if "speeds" in kw and not isinstance(kw["speeds"], tuple):
            raise ParameterError(f"{w}.speeds", t["speeds"], 'must be a list of speeds, e.g. ["1000 rpm", "5000 rpm"]')
        lists = [k for k in given if k != "speeds" and isinstance(kw[k], tuple)]
        if lists and "speeds" not in kw:
            raise ParameterError(f"{w}.{lists[0]}", t[lists[0]], "a list of values needs speeds = [...] in the "
                                 "same [[bearing]] table")
        for k in lists:
            if k.startswith("pedestal_"):
                raise ParameterError(f"{w}.{k}", t[k], "pedestal coefficients are constant (one value)")
            if len(kw[k]) != len(kw["speeds"]):
                raise ParameterError(f"{w}.{k}", t[k], f"has {len(kw[k])} values; speeds has {len(kw['speeds'])} "
                                     "(one value per speed)")
        try:
            bearings.append(Bearing(st, rigid=rigid, **kw))
        except ParameterError as err:
            raise ParameterError(f"{w}.{err.name}", err.value, err.reason) from None
    name = doc.get("name")
    if name is not None and not isinstance(name, str):
        raise ParameterError("name", name, "must be a string")
    try:
        shaft = Shaft(tuple(sections), tuple(discs), tuple(bearings), name=name)
    except ParameterError as err:
        raise ParameterError(err.name, err.value, f"{err.reason} [{source}]") from None
    rng = parse_range(doc["range"], source) if "range" in doc else None
    unbalances = []
    for i, t in enumerate(_tables(doc, "unbalance", source)):
        w = f"unbalance[{i}]"
        st = _int(f"{w}.station", t.get("station"), 0, last)
        mag = _q(f"{w}.magnitude", t, "magnitude", "unbalance")
        ang = _q(f"{w}.angle", t, "angle", "unbalance", 0.0)
        try:
            unbalances.append(Unbalance(st, mag, ang))
        except ParameterError as err:
            raise ParameterError(f"{w}.{err.name}", err.value, err.reason) from None
    return ShaftConfig(shaft, rng, tuple(unbalances))


def loads_shaft(text: str, *, source: str = "<string>") -> ShaftConfig:
    """Parse shaft-file text (layout in the module docstring).

    Parameters
    ----------
    text : str
        TOML text.
    source : str
        Names the file in error messages.

    Returns
    -------
    ShaftConfig
    """
    doc = parse_toml(text, source)
    return _from_document(doc, source)


def load_shaft(path: str | os.PathLike) -> ShaftConfig:
    """Read and validate a shaft file (layout in the module docstring).

    Parameters
    ----------
    path : str or PathLike

    Returns
    -------
    ShaftConfig
    """
    p = Path(path)
    return loads_shaft(read_text_file(p, "shaft file"), source=str(p))
