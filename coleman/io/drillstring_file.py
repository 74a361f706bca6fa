'''Drillstring files: TOML in, a validated :class:`~coleman.drillstring.model.Drillstring` out (docs/drillstring.md).

Read with :mod:`tomllib` only; values with units through :func:`coleman.io.units.parse_quantity` (a plain
number is SI)::

    name = "backreaming test rig"

    [bha]                              # the collar between the stabilizers
    length = "0.73 m"
    outer_diameter = "12 mm"
    eccentricity = "0.02 mm"

    [stabilizer]
    diameter = "19 mm"
    friction = 0.13

    [borehole]
    diameter = "21 mm"
    wall_stiffness = "270 kN/m"

    [operation]                        # the command line's --rpm / --pull-speed override these
    speed = "1800 rpm"
    pull_speed = "0.1 m/s"

Every key is listed in :data:`DRILLSTRING_KEYS` with its dimension, meaning and default.  Unknown keys get
a "did you mean" hint; a value of the wrong dimension, a negative friction or a stabilizer larger than
the borehole raises :class:`~coleman.errors.ParameterError` naming ``table.key``.
'''

from __future__ import annotations

import math
import os
from pathlib import Path

from ..drillstring.model import Drillstring
from ..drillstring.simulation import Settings
from ..errors import ConfigError, ParameterError
from .files import parse_toml, read_text_file
from .rotor_file import check_keys
from .units import parse_quantity

__all__ = ["DrillstringConfig", "load_drillstring", "loads_drillstring", "DRILLSTRING_KEYS"]

#: ``table -> key -> (dimension or None, meaning, default, Drillstring field or None)``.
DRILLSTRING_KEYS: dict[str, dict[str, tuple]] = {
    "": {"name": (None, "any string, shown in outputs", "none", "name")},
    "bha": {"length": ("length", "distance between the stabilizers L", "required", "length"),
            "outer_diameter": ("length", "collar diameter D_c", "required", "outer_diameter"),
            "inner_diameter": ("length", "collar bore", "0", "inner_diameter"),
            "youngs_modulus": ("pressure", "Young's modulus of the collar", "210 GPa", "youngs_modulus"),
            "density": ("density", "density of the collar", "7850 kg/m^3", "density"),
            "eccentricity": ("length", "unbalance: eccentricity e of the centre of mass", "0", "eccentricity"),
            "linear_damping": ("damping", "linear (structural) damping c of the lateral motion", "0",
                               "linear_damping"),
            "support_stiffness": ("stiffness", "lateral stiffness k_0 of the pipe and supports above the BHA, "
                                  "at every deflection (0: the seed's dead band)", "0", "support_stiffness")},
    "stabilizer": {"diameter": ("length", "stabilizer diameter D_s, D_c < D_s <= D_h", "required",
                                "stabilizer_diameter"),
                   "friction": (None, "stabilizer-borehole friction coefficient mu_s >= 0", "0.13",
                                "stabilizer_friction")},
    "borehole": {"diameter": ("length", "borehole diameter D_h", "required", "borehole_diameter"),
                 "wall_stiffness": ("stiffness", "wall contact stiffness k_w", "270 kN/m", "wall_stiffness"),
                 "wall_damping": ("damping", "wall contact damping c_w", "0", "wall_damping"),
                 "friction": (None, "collar-wall friction coefficient mu_c >= 0", "0.2", "wall_friction")},
    "fluid": {"density": ("density", "mud density rho_f (for the added mass)", "0", "fluid_density"),
              "drag": ("drag", "quadratic drag coefficient c_f (eq. B6)", "0", "drag"),
              "added_mass": ("mass", "added mass m_f", "the confined-annulus value (assumption 6)", "added_mass")},
    "torsion": {"stiffness": ("lag_stiffness", "drill-pipe torsional stiffness k_t, or \"rigid\"", "rigid",
                              "torsional_stiffness"),
                "damping": ("lag_damping", "torsional damping c_t", "0", "torsional_damping"),
                "inertia": ("inertia", "polar inertia J of the rotating parts below the pipe",
                            "the collar's own plus m e^2", "polar_inertia")},
    "axial": {"stiffness": ("stiffness", "drill-pipe axial stiffness k_a, or \"rigid\"", "rigid", "axial_stiffness"),
              "damping": ("damping", "axial damping c_a", "0", "axial_damping"),
              "mass": ("mass", "axial mass m_a", "the collar's mass", "axial_mass")},
    "operation": {"speed": ("angular_speed", "surface speed Omega", "required by simulate (or --rpm)", None),
                  "pull_speed": ("velocity", "pull-out speed V", "0", None)},
    "simulation": {"transient": (None, "nondimensional time omega t discarded before the window", "150", "transient"),
                   "window": (None, "length of the measuring window in omega t", "150", "window"),
                   "rtol": (None, "relative tolerance of the integrator", "1e-7", "rtol"),
                   "atol": (None, "absolute tolerance of the integrator", "1e-9", "atol"),
                   "slip": (None, "friction regularisation s_eps / (omega c_o) (eq. B5)", "1e-3", "slip"),
                   "ramp": (None, "contact-damping ramp p_eps / c_o (eq. B4)", "1e-3", "ramp"),
                   "initial": (None, "\"synchronous\" (the linear orbit, eq. B9) or \"rest\"", "synchronous",
                               "initial")},
}
_TABLES = tuple(k for k in DRILLSTRING_KEYS if k)


class DrillstringConfig:
    """A loaded drillstring file.

    Attributes
    ----------
    model : Drillstring
    settings : Settings
    speed : float or None
        ``[operation] speed`` [rad/s].
    pull_speed : float
        ``[operation] pull_speed`` [m/s] (default 0).
    """

    def __init__(self, model: Drillstring, settings: Settings, speed: float | None, pull_speed: float):
        self.model = model
        self.settings = settings
        self.speed = speed
        self.pull_speed = pull_speed


def _value(table: str, key: str, raw):
    dim = DRILLSTRING_KEYS[table][key][0]
    name = f"{table}.{key}" if table else key
    if dim is None:
        if key in ("name", "initial"):
            if not isinstance(raw, str):
                raise ParameterError(name, raw, "must be a string")
            return raw
        if isinstance(raw, bool) or not isinstance(raw, (int, float)):
            raise ParameterError(name, raw, "must be a plain number")
        v = float(raw)
        if not math.isfinite(v) or v < 0:
            raise ParameterError(name, raw, "must be a finite number >= 0")
        return v
    if key == "stiffness" and table in ("torsion", "axial") and raw == "rigid":
        return math.inf
    v = parse_quantity(name, raw, dim)
    if v < 0:
        raise ParameterError(name, raw, "must be >= 0")
    return v


def _from_document(doc: dict, source: str) -> DrillstringConfig:
    if not doc:
        raise ConfigError(f"{source}: no drillstring (the file is empty)")
    check_keys(doc, ("name",) + _TABLES, f"{source}: top level")
    fields: dict = {}
    settings: dict = {}
    op = {}
    if "name" in doc:
        fields["name"] = _value("", "name", doc["name"])
    for table in _TABLES:
        t = doc.get(table, {})
        if not isinstance(t, dict):
            raise ParameterError(table, t, f"must be a [{table}] table")
        check_keys(t, tuple(DRILLSTRING_KEYS[table]), f"{source}: [{table}]")
        for key, raw in t.items():
            v = _value(table, key, raw)
            target = DRILLSTRING_KEYS[table][key][3]
            if table == "operation":
                op[key] = v
            elif table == "simulation":
                settings[target] = v
            else:
                fields[target] = v
    for table, key in (("bha", "length"), ("bha", "outer_diameter"), ("stabilizer", "diameter"),
                       ("borehole", "diameter")):
        if key not in doc.get(table, {}):
            raise ParameterError(f"{table}.{key}", None, f"is required [{source}]")
    names = {f: f"{t}.{k}" for t, keys in DRILLSTRING_KEYS.items() for k, (_, _, _, f) in keys.items() if f}
    try:
        model = Drillstring(**fields)
        sets = Settings(**settings)
    except ParameterError as err:
        raise ParameterError(names.get(err.name, err.name), err.value, f"{err.reason} [{source}]") from None
    return DrillstringConfig(model, sets, op.get("speed"), op.get("pull_speed", 0.0))


def loads_drillstring(text: str, *, source: str = "<string>") -> DrillstringConfig:
    """Parse drillstring-file text (layout in the module docstring).

    Parameters
    ----------
    text : str
        TOML text.
    source : str
        Names the file in error messages.

    Returns
    -------
    DrillstringConfig
    """
    doc = parse_toml(text, source)
    return _from_document(doc, source)


def load_drillstring(path: str | os.PathLike) -> DrillstringConfig:
    """Read and validate a drillstring file (layout in the module docstring).

    Parameters
    ----------
    path : str or PathLike

    Returns
    -------
    DrillstringConfig
    """
    p = Path(path)
    return loads_drillstring(read_text_file(p, "drillstring file"), source=str(p))
