'''Rotor files with airframe modes: ``[[airframe_mode]]`` tables in place of the pylon keys.

A rotor file (:mod:`coleman.io.rotor_file`) may describe the airframe at the
hub by its modes instead of one effective pylon mass and spring per
direction (docs/airframe_modes.md).  The blade keys, ``shaft_damping``,
``range``, ``points`` and ``name`` are as before; then one table per mode::

    [[airframe_mode]]
    name = "landing gear, lateral"    # optional
    frequency = "2.1 Hz"              # w_j, blades excluded (required, > 0)
    modal_mass = "2400 kg"            # m_j, blades excluded (required, > 0)
    damping_ratio = 0.04              # zeta_j (or damping = "7 kN*s/m"; neither: undamped)
    hub_x = 0.0                       # hub displacement per unit modal coordinate
    hub_y = 1.0

    [[airframe_mode]]
    name = "fuselage roll"
    frequency = "3.0 Hz"
    modal_mass = "9000 kg*m^2"        # a rotation mode: an inertia
    damping = "20 kN*m*s/rad"
    hub_roll = 1.0                    # rad per unit modal coordinate (right-handed about x)
    hub_height = "1.9 m"              # hub above the roll axis

A translation mode (``hub_x``, ``hub_y``: plain numbers) has its modal mass
in kg and ``damping`` in N s/m; a rotation mode (``hub_roll``, ``hub_pitch``,
plain numbers in rad, with ``hub_height``) in kg m^2 and N m s/rad.  1 to
:data:`~coleman.rotor.airframe.MAX_MODES` tables.  Like ``pylon_mass_x``, the
frequencies and modal masses are the airframe's **without the blades**;
:func:`coleman.rotor.airframe.blades_off_modes` converts modes measured with
the blades on.

The pylon keys (``pylon_mass_x``, ``pylon_mass_y``, ``stiffness_x``,
``stiffness_y``, ``damping_x``, ``damping_y``) describe the same support and
are refused next to ``[[airframe_mode]]``; ``shaft_damping`` (a damper in
the rotating shaft) is kept.  ``[[blade]]`` overrides (one lag damper
inoperative, ...; keys as in :mod:`coleman.io.rotor_file`) are read only for
the individual-blade Floquet model (``load_rotor(path, per_blade=True,
airframe=True)``, ``coleman floquet``: :class:`~coleman.floquet.airframe_model.ModalBladedRotor`);
the constant-coefficient analysis (``coleman stability``) refuses them, as it
needs equal blades.  Errors name the field, modes counted from 0:
``airframe_mode[1].modal_mass = -3: must be > 0 [rotor.toml]``.
'''

from __future__ import annotations

import warnings

from ..errors import ConfigError, ParameterError, SuspiciousInput
from ..rotor.airframe import MAX_MODES, AirframeMode, AirframeRotor
from ..rotor.speed import to_rpm
from .units import parse_quantity

__all__ = ["AIRFRAME_MODE_KEYS", "AIRFRAME_ROTOR_KEYS", "PYLON_KEYS", "airframe_config"]

#: Keys of one ``[[airframe_mode]]`` table.
AIRFRAME_MODE_KEYS: tuple[str, ...] = ("name", "frequency", "modal_mass", "damping_ratio", "damping", "hub_x", "hub_y",
                                       "hub_roll", "hub_pitch", "hub_height")
#: Top-level rotor keys read with airframe modes (their units as in :data:`coleman.io.rotor_file.KEY_DIMENSIONS`).
AIRFRAME_ROTOR_KEYS: tuple[str, ...] = ("blades", "blade_mass", "hinge_offset", "blade_cg_offset",
                                        "blade_radius_of_gyration", "blade_inertia", "lag_spring", "lag_damper",
                                        "shaft_damping")
#: Pylon keys that ``[[airframe_mode]]`` replaces (refused next to it).
PYLON_KEYS: tuple[str, ...] = ("pylon_mass_x", "pylon_mass_y", "stiffness_x", "stiffness_y", "damping_x", "damping_y")
_REQUIRED = ("blades", "blade_mass", "hinge_offset", "blade_cg_offset")
_PLAIN = ("damping_ratio", "hub_x", "hub_y", "hub_roll", "hub_pitch")


def _plain_number(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(name, value, "must be a plain number (dimensionless)")
    return float(value)


def _mode(t, i: int, source: str) -> AirframeMode:
    where = f"[[airframe_mode]] #{i + 1}"
    if not isinstance(t, dict):
        raise ConfigError(f"{source}: {where}: must be a table")
    from .rotor_file import check_keys

    check_keys(t, AIRFRAME_MODE_KEYS, f"{source}: {where}")
    missing = [k for k in ("frequency", "modal_mass") if k not in t]
    if missing:
        raise ConfigError(f"{source}: {where}: missing required key{'s' if len(missing) > 1 else ''}: "
                          f"{', '.join(missing)}")
    tag = f"airframe_mode[{i}]"
    rotation = any(k in t and t[k] != 0 for k in ("hub_roll", "hub_pitch"))
    kw = {}
    for k, v in t.items():
        name = f"{tag}.{k}"
        if k == "name":
            if not isinstance(v, str):
                raise ParameterError(name, v, "must be a string")
            kw[k] = v
        elif k in _PLAIN:
            kw[k] = _plain_number(name, v)
        elif k == "frequency":
            kw[k] = parse_quantity(name, v, "angular_speed")
        elif k == "modal_mass":
            kw[k] = parse_quantity(name, v, "inertia" if rotation else "mass")
        elif k == "damping":
            kw[k] = parse_quantity(name, v, "lag_damping" if rotation else "damping")
        elif k == "hub_height":
            kw[k] = parse_quantity(name, v, "length")
    try:
        return AirframeMode(**kw)
    except ParameterError as err:
        raise ParameterError(f"{tag}.{err.name}", err.value, err.reason) from None


def airframe_config(doc: dict, source: str, per_blade: bool = False):
    """The :class:`~coleman.io.rotor_file.RotorConfig` of a rotor file with ``[[airframe_mode]]`` tables.

    Its ``rotor`` is ``None`` and its ``airframe`` the
    :class:`~coleman.rotor.airframe.AirframeRotor` (layout in the module docstring).

    Parameters
    ----------
    doc : dict
        The parsed TOML document (keys already checked against the rotor-file keys).
    source : str
        Names the file in messages.
    per_blade : bool
        Accept ``[[blade]]`` overrides (for the individual-blade Floquet model,
        :meth:`RotorConfig.bladed_rotor <coleman.io.rotor_file.RotorConfig.bladed_rotor>`);
        refused with a ConfigError otherwise.

    Returns
    -------
    RotorConfig
    """
    from .rotor_file import (KEY_DIMENSIONS, RotorConfig, _parse_blade_overrides, _parse_blades, _parse_points, _tagged,
                             parse_range)

    pylon = [k for k in PYLON_KEYS if k in doc]
    if pylon:
        raise ConfigError(f"{source}: {', '.join(pylon)}: the pylon keys describe the hub's support, which "
                          "[[airframe_mode]] tables replace; give one or the other (shaft_damping may stay)")
    ib = [k for k in ("interblade_damper", "interblade2_damper", "lag_damper_law") if k in doc]
    if ib:
        raise ConfigError(f"{source}: {', '.join(ib)}: not read with [[airframe_mode]] tables yet "
                          "(for inter-blade dampers give the equivalent hub damper lag_damper + 4 sin^2(pi/n) C_1 + "
                          "4 sin^2(2 pi/n) C_2, docs/theory.md eq. D2)")
    if "blade" in doc and not per_blade:
        raise ConfigError(f"{source}: [[blade]] overrides make the blades differ (no polar symmetry); the "
                          "constant-coefficient airframe-mode analysis needs equal blades: use coleman floquet")
    tables = doc["airframe_mode"]
    if not isinstance(tables, list) or not tables:
        raise ConfigError(f"{source}: airframe_mode must be [[airframe_mode]] tables (1 to {MAX_MODES})")
    if len(tables) > MAX_MODES:
        raise ConfigError(f"{source}: airframe_mode: {len(tables)} tables, at most {MAX_MODES}")
    missing = [k for k in _REQUIRED if k not in doc]
    if "blade_radius_of_gyration" not in doc and "blade_inertia" not in doc:
        missing.append("blade_radius_of_gyration (or blade_inertia)")
    if missing:
        raise ConfigError(f"{source}: missing required key{'s' if len(missing) > 1 else ''}: {', '.join(missing)}")
    try:
        modes = tuple(_mode(t, i, source) for i, t in enumerate(tables))
        kw = {}
        for key in AIRFRAME_ROTOR_KEYS:
            if key in doc:
                kw[key] = _parse_blades(doc[key]) if key == "blades" else \
                    parse_quantity(key, doc[key], KEY_DIMENSIONS[key])
        try:
            rotor = AirframeRotor(modes=modes, **kw)
            rotor.to_rotor()  # validate the reduction now, naming the file's field
        except ParameterError as err:
            name = err.name.replace("modes[", "airframe_mode[")
            if name == "hub_x":
                name = "airframe_mode.hub_x"
            raise ParameterError(name, err.value, err.reason) from None
        wr = rotor.reference_frequency
        if not 0.5 <= wr <= 500.0:
            warnings.warn(f"{source}: w_r = {wr:.4g} rad/s ({to_rpm(wr):.4g} rpm), from airframe_mode"
                          f"[{rotor.reference_mode}] with the blades at the hub, is outside the plausible 0.5 .. 500 "
                          "rad/s: check the units", SuspiciousInput, stacklevel=2)
        speed_range = parse_range(doc["range"], source) if "range" in doc else None
        points = _parse_points(doc["points"]) if "points" in doc else None
        name = doc.get("name")
        if name is not None and not isinstance(name, str):
            raise ParameterError("name", name, "must be a string")
        overrides = _parse_blade_overrides(doc["blade"], rotor.blades, source, rotor.hinge_offset) \
            if "blade" in doc else ()
        cfg = RotorConfig(rotor=None, speed_range=speed_range, points=points, name=name, blade_overrides=overrides,
                          airframe=rotor)
        if overrides:
            cfg.bladed_rotor()  # validate the blades now (I >= m_b b^2), naming the file
    except ParameterError as err:
        raise _tagged(err, source) from err
    return cfg
