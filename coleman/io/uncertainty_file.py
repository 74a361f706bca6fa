'''Uncertainty files: TOML in, a validated :class:`~coleman.uncertainty.spec.UncertaintySpec` out.

An uncertainty file (TOML, read with :mod:`tomllib`; nothing in it is
evaluated) names rotor-file keys (:data:`coleman.io.rotor_file.KEY_DIMENSIONS`) and
gives each an interval, a distribution, or both::

    seed = 1                                   # Monte Carlo seed (default 0)
    samples = 400                              # Monte Carlo samples (default 1000)
    range = ["150 rpm", "300 rpm"]             # operating range (default: the rotor file's range)
    points = 61                                # speeds per sample for bracketing (default 101)

    [parameters]
    lag_damper = ["2400 N*m*s/rad", "3600 N*m*s/rad"]   # interval [lo, hi]; MC: uniform on it
    stiffness_x = "±15 %"                                # about the rotor file's value ("+-15 %" too)
    damping_y = "±2 kN*s/m"                              # absolute half-width, with units
    damping_x = [8000, 12000]                            # plain numbers: SI, as in rotor files
    pylon_mass_x = { distribution = "normal", std = "4 %" }            # mean: rotor file's value
    lag_spring = { distribution = "lognormal", median = "2e4 N*m/rad", sigma = 0.1 }

Intervals are the worst-case box.  Distributions (for Monte Carlo):

* ``uniform`` (the default): uniform on the interval;
* ``normal``: ``mean`` (default: the rotor file's value) and ``std`` (a
  quantity, or ``"x %"`` of the mean); truncated to the interval, which
  defaults to ``mean +- 3 std``;
* ``lognormal``: ``median`` (default: the rotor file's value) and ``sigma``
  (the standard deviation of ``log x``, a plain number); truncated to the
  interval, default ``median * exp(+-3 sigma)``.

Truncation keeps every sample inside the box, so the worst case over the box
bounds every Monte Carlo sample, and no sample is unphysical.  Each sample
draws one uniform number per parameter (in file order) and maps it through
the inverse distribution function.

``stiffness_y`` left out of the rotor file equals ``stiffness_x`` when the file
is read; varying ``stiffness_x`` alone then makes the pylon anisotropic.  List
both to vary them separately.
'''

from __future__ import annotations

import math
import os
import re
from pathlib import Path

from ..errors import ConfigError, ParameterError
from ..rotor.physical import PhysicalRotor
from ..uncertainty.spec import DISTRIBUTIONS, Uncertain, UncertaintySpec
from .files import parse_toml, read_text_file
from .rotor_file import KEY_DIMENSIONS, RotorConfig, parse_range
from .units import parse_quantity

__all__ = ["loads_uncertainty", "load_uncertainty", "TOP_KEYS"]

#: Top-level keys of an uncertainty file.
TOP_KEYS = ("seed", "samples", "range", "points", "parameters")
_TABLE_KEYS = ("interval", "distribution", "mean", "std", "median", "sigma")
_PLUSMINUS = re.compile(r"\s*(?:±|\+-|\+/-)\s*(?P<rest>.+?)\s*")
_PERCENT = re.compile(r"(?P<num>(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*%")


def _pm(name: str, text: str, nominal: float, dim: str) -> tuple[float, float] | None:
    m = _PLUSMINUS.fullmatch(text)
    if m is None:
        return None
    rest = m.group("rest")
    pct = _PERCENT.fullmatch(rest)
    if pct:
        half = abs(nominal) * float(pct.group("num")) / 100.0
    else:
        half = parse_quantity(name, rest, dim)
        if half < 0:
            raise ParameterError(name, text, "the half-width must be >= 0")
    return nominal - half, nominal + half


def _interval(name: str, value, nominal: float, dim: str) -> tuple[float, float]:
    if isinstance(value, str):
        iv = _pm(name, value, nominal, dim)
        if iv is None:
            raise ParameterError(name, value, "an interval is '±x %', '±<quantity>' or a list [lo, hi]")
        lo, hi = iv
    elif isinstance(value, list) and len(value) == 2:
        lo, hi = (parse_quantity(f"{name}[{i}]", v, dim) for i, v in enumerate(value))
    else:
        raise ParameterError(name, value, "an interval is '±x %', '±<quantity>' or a list of two values [lo, hi]")
    if not lo <= hi:
        raise ParameterError(name, value, "the interval's lower end must not exceed its upper end")
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ParameterError(name, value, "the interval must be finite")
    return lo, hi


def _spread(name: str, value, centre: float, dim: str) -> float:
    if isinstance(value, str):
        pct = _PERCENT.fullmatch(value.strip())
        if pct:
            return abs(centre) * float(pct.group("num")) / 100.0
    return parse_quantity(name, value, dim)


def _parameter(name: str, value, rotor: PhysicalRotor) -> Uncertain:
    if name not in KEY_DIMENSIONS:
        import difflib

        close = difflib.get_close_matches(name, KEY_DIMENSIONS, n=1)
        raise ConfigError(f"unknown parameter {name!r}" + (f" (did you mean {close[0]!r}?)" if close else "")
                          + f"; expected one of {', '.join(KEY_DIMENSIONS)}")
    nominal = getattr(rotor, name)
    if nominal is None:
        other = "blade_inertia" if name == "blade_radius_of_gyration" else "blade_radius_of_gyration"
        raise ParameterError(name, value, f"the rotor file gives {other}, not {name}; vary that one")
    if math.isinf(nominal):
        raise ParameterError(name, value, "cannot vary an infinite stiffness")
    dim = KEY_DIMENSIONS[name]
    if not isinstance(value, dict):
        lo, hi = _interval(name, value, nominal, dim)
        return _checked(Uncertain(name, nominal, lo, hi))
    unknown = [k for k in value if k not in _TABLE_KEYS]
    if unknown:
        raise ConfigError(f"{name}: unknown key {unknown[0]!r}; expected {', '.join(_TABLE_KEYS)}")
    dist = value.get("distribution", "uniform")
    if dist not in DISTRIBUTIONS:
        raise ParameterError(f"{name}.distribution", dist, f"must be one of {', '.join(DISTRIBUTIONS)}")
    if dist == "uniform":
        if "interval" not in value:
            raise ParameterError(f"{name}.interval", None, "a uniform distribution needs an interval")
        extra = [k for k in ("mean", "std", "median", "sigma") if k in value]
        if extra:
            raise ParameterError(f"{name}.{extra[0]}", value[extra[0]], "is not used by a uniform distribution")
        lo, hi = _interval(name, value["interval"], nominal, dim)
        return _checked(Uncertain(name, nominal, lo, hi))
    if dist == "normal":
        mean = parse_quantity(f"{name}.mean", value["mean"], dim) if "mean" in value else nominal
        if "std" not in value:
            raise ParameterError(f"{name}.std", None, "a normal distribution needs std")
        std = _spread(f"{name}.std", value["std"], mean, dim)
        if not std > 0:
            raise ParameterError(f"{name}.std", value["std"], "must be > 0")
        lo, hi = (_interval(name, value["interval"], nominal, dim) if "interval" in value
                  else (mean - 3 * std, mean + 3 * std))
        return _checked(Uncertain(name, nominal, lo, hi, "normal", mean, std))
    median = parse_quantity(f"{name}.median", value["median"], dim) if "median" in value else nominal
    if not median > 0:
        raise ParameterError(f"{name}.median", median, "must be > 0 for a lognormal distribution")
    sigma = value.get("sigma")
    if isinstance(sigma, bool) or not isinstance(sigma, (int, float)) or not (math.isfinite(sigma) and sigma > 0):
        raise ParameterError(f"{name}.sigma", sigma, "a lognormal distribution needs sigma, a number > 0 "
                             "(the standard deviation of log x)")
    lo, hi = (_interval(name, value["interval"], nominal, dim) if "interval" in value
              else (median * math.exp(-3 * sigma), median * math.exp(3 * sigma)))
    if lo <= 0:
        raise ParameterError(f"{name}.interval", [lo, hi], "must be > 0 for a lognormal distribution")
    return _checked(Uncertain(name, nominal, lo, hi, "lognormal", math.log(median), float(sigma)))


_POSITIVE = ("blade_mass", "blade_cg_offset", "pylon_mass_x", "pylon_mass_y", "stiffness_x", "blade_inertia")


def _checked(p: Uncertain) -> Uncertain:
    if p.lo < 0 or (p.name in _POSITIVE and p.lo <= 0):
        bound = "> 0" if p.name in _POSITIVE else ">= 0"
        raise ParameterError(p.name, [p.lo, p.hi], f"the interval must lie in {bound} (SI)")
    return p


def _int(name: str, value, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
        raise ParameterError(name, value, f"must be an integer in [{lo}, {hi}]")
    return value


def loads_uncertainty(text: str, rotor: RotorConfig | PhysicalRotor, *, source: str = "<string>") -> UncertaintySpec:
    """Parse uncertainty-file text (layout in the module docstring).

    Parameters
    ----------
    text : str
        TOML text.
    rotor : RotorConfig or PhysicalRotor
        The nominal rotor; ``"±x %"`` intervals and default means are taken from it.
    source : str
        Names the file in error messages.

    Returns
    -------
    UncertaintySpec

    Raises
    ------
    ConfigError
        Invalid TOML, unknown keys, no parameters.
    ParameterError
        A bad value, naming the key (tagged with ``source``).
    """
    phys = rotor.rotor if isinstance(rotor, RotorConfig) else rotor
    doc = parse_toml(text, source)
    unknown = [k for k in doc if k not in TOP_KEYS]
    if unknown:
        hint = " (put parameters in the [parameters] table)" if unknown[0] in KEY_DIMENSIONS else ""
        raise ConfigError(f"{source}: unknown key {unknown[0]!r}{hint}; expected {', '.join(TOP_KEYS)}")
    params = doc.get("parameters")
    if not isinstance(params, dict) or not params:
        raise ConfigError(f"{source}: no uncertain parameters (add a [parameters] table)")
    try:
        items = tuple(_parameter(k, v, phys) for k, v in params.items())
        seed = _int("seed", doc.get("seed", 0), 0, 2**63 - 1)
        samples = _int("samples", doc.get("samples", 1000), 0, 10**8)
        points = _int("points", doc.get("points", 101), 3, 100_000)
        speed_range = None
        if "range" in doc:
            speed_range = parse_range(doc["range"], source)
    except ParameterError as err:
        raise ParameterError(err.name, err.value, f"{err.reason} [{source}]") from err
    except ConfigError as err:
        raise ConfigError(f"{source}: {err}") from None
    return UncertaintySpec(items, seed, samples, speed_range, points)


def load_uncertainty(path: str | os.PathLike, rotor: RotorConfig | PhysicalRotor) -> UncertaintySpec:
    """Read an uncertainty file (see :func:`loads_uncertainty`).

    Parameters
    ----------
    path : str or path-like
        The TOML file.
    rotor : RotorConfig or PhysicalRotor
        The nominal rotor.
    """
    text = read_text_file(path, "uncertainty file")
    return loads_uncertainty(text, rotor, source=str(Path(path)))
