'''The ``[lag_damper_law]`` table of a rotor file: a nonlinear lag damper (docs/limit_cycles.md).

The table describes the damper law of :mod:`coleman.rotor.damper_law`; it
acts at every hinge in parallel with the top-level linear ``lag_damper``
(leave that out, or 0, for the law alone).  Only the limit-cycle analysis
(``coleman limit-cycle``, :func:`coleman.theory.limit_cycle.limit_cycle_map`)
and :func:`coleman.floquet.simulate.simulate` with ``lag_damper_law=`` use it;
the linear analyses use the top-level keys alone.

::

    [lag_damper_law]
    kind = "friction"                   # linear | friction | relief-valve | elastomeric
    friction_moment = "60 N*m"          # M_f, the slipping moment
    regularisation = "0.002 rad/s"      # eps: M = M_f tanh(betadot / eps)

Keys of each kind (plain numbers are SI; strings carry units):

================  =====================================================  ===========
kind              keys                                                   dimension
================  =====================================================  ===========
``linear``        ``damping`` (B)                                        N m s/rad
``friction``      ``friction_moment`` (M_f, > 0)                         N m
                  ``regularisation`` (eps, > 0)                          rad/s
``relief-valve``  ``slope`` (C_1, > 0), ``relief_slope`` (C_2, >= 0)     N m s/rad
                  ``relief_moment`` (M_r, > 0), or                       N m
                  ``relief_force`` (F_r, > 0) and ``arm`` (r, > 0)       N, m
``elastomeric``   ``amplitude`` (list, > 0, increasing)                  rad (or deg)
                  ``storage_stiffness`` (list K', >= 0)                  N m/rad
                  ``loss_stiffness`` (list K'', >= 0, same length)       N m/rad
================  =====================================================  ===========

Every key of the kind is required (``relief_moment`` or the pair
``relief_force``, ``arm``).  Errors name the field as
``lag_damper_law.<key>``: an unknown ``kind`` or key, a missing key, a wrong
dimension, a negative value (:class:`~coleman.errors.ParameterError`).
'''

from __future__ import annotations

import difflib
import warnings

from ..errors import ParameterError, SuspiciousInput
from ..rotor.damper_law import (LAW_KINDS, DamperLaw, ElastomericLaw, FrictionLaw, LinearLaw, ReliefValveLaw)
from .units import parse_quantity

__all__ = ["parse_damper_law", "warn_law_unused", "LAW_KEYS", "LAW_KEY_DIMENSIONS"]

#: The keys of each kind (besides ``kind``); ``relief_moment`` or ``relief_force`` with ``arm``.
LAW_KEYS: dict[str, tuple[str, ...]] = {
    "linear": ("damping",),
    "friction": ("friction_moment", "regularisation"),
    "relief-valve": ("slope", "relief_slope", "relief_moment", "relief_force", "arm"),
    "elastomeric": ("amplitude", "storage_stiffness", "loss_stiffness"),
}

#: Dimension (:data:`coleman.io.units.DIMENSIONS`) of every key.
LAW_KEY_DIMENSIONS: dict[str, str] = {
    "damping": "lag_damping",
    "friction_moment": "moment",
    "regularisation": "angular_speed",
    "slope": "lag_damping",
    "relief_slope": "lag_damping",
    "relief_moment": "moment",
    "relief_force": "force",
    "arm": "length",
    "amplitude": "angle",
    "storage_stiffness": "lag_stiffness",
    "loss_stiffness": "lag_stiffness",
}

_PREFIX = "lag_damper_law"


def _name(key: str) -> str:
    return f"{_PREFIX}.{key}"


def _scalar(table: dict, key: str) -> float:
    if key not in table:
        raise ParameterError(_name(key), None, "is missing (required for this kind)")
    v = table[key]
    if isinstance(v, (list, dict)):
        raise ParameterError(_name(key), v, "must be one value, not a list or table")
    x = parse_quantity(_name(key), v, LAW_KEY_DIMENSIONS[key])
    if x < 0:
        raise ParameterError(_name(key), v, "must be >= 0")
    return x


def _column(table: dict, key: str) -> list[float]:
    if key not in table:
        raise ParameterError(_name(key), None, "is missing (required for this kind)")
    v = table[key]
    if not isinstance(v, list):
        raise ParameterError(_name(key), v, "must be a list (one value per table row)")
    out = []
    for j, x in enumerate(v):
        q = parse_quantity(f"{_name(key)}[{j}]", x, LAW_KEY_DIMENSIONS[key])
        if q < 0:
            raise ParameterError(f"{_name(key)}[{j}]", x, "must be >= 0")
        out.append(q)
    return out


def parse_damper_law(table) -> DamperLaw:
    """The damper law a ``[lag_damper_law]`` table describes (keys in the module docstring).

    Parameters
    ----------
    table : dict
        The TOML table.

    Returns
    -------
    DamperLaw
        :class:`~coleman.rotor.damper_law.LinearLaw`, :class:`~coleman.rotor.damper_law.FrictionLaw`,
        :class:`~coleman.rotor.damper_law.ReliefValveLaw` or :class:`~coleman.rotor.damper_law.ElastomericLaw`.

    Raises
    ------
    ParameterError
        Naming ``lag_damper_law.<key>``.
    """
    if not isinstance(table, dict):
        raise ParameterError(_PREFIX, table, "must be a table ([lag_damper_law] with a kind and its parameters)")
    if "kind" not in table:
        raise ParameterError(_name("kind"), None, f"is missing; one of {', '.join(LAW_KINDS)}")
    kind = table["kind"]
    if kind not in LAW_KINDS:
        close = difflib.get_close_matches(str(kind), LAW_KINDS, n=1, cutoff=0.5)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ParameterError(_name("kind"), kind, f"is not a damper law kind; one of {', '.join(LAW_KINDS)}{hint}")
    allowed = LAW_KEYS[kind]
    for key in table:
        if key != "kind" and key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ParameterError(_name(key), table[key], f"is not a key of kind = {kind!r}{hint}; its keys: "
                                 f"{', '.join(allowed)}")
    try:
        if kind == "linear":
            return LinearLaw(_scalar(table, "damping"))
        if kind == "friction":
            return FrictionLaw(_scalar(table, "friction_moment"), _scalar(table, "regularisation"))
        if kind == "relief-valve":
            slope, relief = _scalar(table, "slope"), _scalar(table, "relief_slope")
            if "relief_moment" in table:
                if "relief_force" in table or "arm" in table:
                    raise ParameterError(_name("relief_moment"), table["relief_moment"],
                                         "give relief_moment, or relief_force and arm, not both")
                return ReliefValveLaw(slope, relief, _scalar(table, "relief_moment"))
            if "relief_force" not in table and "arm" not in table:
                raise ParameterError(_name("relief_moment"), None, "is missing (or give relief_force and arm)")
            return ReliefValveLaw.from_force(slope, relief, _scalar(table, "relief_force"), _scalar(table, "arm"))
        return ElastomericLaw(_column(table, "amplitude"), _column(table, "storage_stiffness"),
                              _column(table, "loss_stiffness"))
    except ParameterError as err:
        if err.name.startswith(_PREFIX):
            raise
        raise ParameterError(_name(err.name), err.value, err.reason) from None


def warn_law_unused(cfg, source: str) -> None:
    """Warn (:class:`~coleman.errors.SuspiciousInput`) that an analysis leaves the file's damper law out.

    The linear analyses read a rotor file with a ``[lag_damper_law]`` table but use its linear
    ``lag_damper`` alone; one line says so, so that the law is never ignored silently.

    Parameters
    ----------
    cfg : RotorConfig
        The loaded file (:func:`coleman.io.rotor_file.load_rotor`); nothing is said without a law.
    source : str
        Names the file in the warning.
    """
    law = getattr(cfg, "lag_damper_law", None)
    if law is not None:
        warnings.warn(f"{source}: the [lag_damper_law] table ({law.kind}) is used only by coleman limit-cycle; "
                      f"this analysis has the linear lag_damper = {cfg.rotor.lag_damper:g} N*m*s/rad alone",
                      SuspiciousInput, stacklevel=2)
