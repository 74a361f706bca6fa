"""Exception hierarchy.

Every error the package raises on bad input derives from :class:`ColemanError`
and names the offending parameter, so the command line can print it as one
line.
"""

from __future__ import annotations

import math
import numbers

__all__ = ["ColemanError", "ParameterError", "ConfigError", "FloquetRequired", "short_repr", "MAX_VALUE_REPR",
           "check_count", "check_real", "SuspiciousInput"]


class ColemanError(Exception):
    """Base class of the package's errors."""


MAX_VALUE_REPR = 100
"""Longest echo of an offending value in a :class:`ParameterError` message (characters)."""


def short_repr(value: object, limit: int = MAX_VALUE_REPR) -> str:
    """``repr(value)``, cut to ``limit`` characters with the length noted (one line, bounded).

    >>> short_repr("9" * 10_000).endswith("99... (10002 characters in all)")
    True
    """
    text = repr(value)
    if len(text) <= limit:
        return text
    return f"{text[: limit - 3]}... ({len(text)} characters in all)"


class ParameterError(ColemanError, ValueError):
    """A parameter value is invalid.  ``str(err)`` starts with the parameter's name.

    The value is echoed by :func:`short_repr` (at most about
    :data:`MAX_VALUE_REPR` characters); the full value stays in ``.value``.
    """

    def __init__(self, name: str, value: object, reason: str):
        self.name, self.value, self.reason = name, value, reason
        super().__init__(f"{name} = {short_repr(value)}: {reason}")


class ConfigError(ColemanError, ValueError):
    """A rotor file is unreadable, incomplete or has unknown keys."""


class SuspiciousInput(UserWarning):
    """Input that is valid but probably not what was meant (a plain-number speed range, an implausible ``w_r``).

    The message is one self-contained line naming the file, the key and the
    value read, so the command line can print it as it is.
    """


class FloquetRequired(ColemanError, NotImplementedError):
    """The rotor has neither polar symmetry in the rotor nor in the pylon.

    One or two blades on an anisotropic pylon give periodic coefficients
    (Mathieu-type equations); a constant-coefficient determinant does not
    exist and Floquet analysis is needed.
    """


def check_count(name: str, value, lo: int, hi: int) -> int:
    """Validate an integer count (grid points, samples) before any work is done.

    Raises :class:`ParameterError` naming ``name`` unless ``value`` is an
    integer (not a ``bool``) with ``lo <= value <= hi``.

    >>> check_count("samples", 600, 10, 200_000)
    600
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not lo <= value <= hi:
        raise ParameterError(name, value, f"must be an integer in [{lo}, {hi}]")
    return int(value)


def check_real(name: str, value, *, positive: bool = False, signed: bool = False) -> float:
    """Validate a finite real number (a model parameter in SI units) and return it as a float.

    Raises :class:`ParameterError` naming ``name`` for a ``bool`` or a non-number, NaN, an
    infinity, a negative value (unless ``signed``) or zero (when ``positive``).

    Parameters
    ----------
    name : str
        The parameter, as the error message names it.
    value : object
        The value to check (numpy scalars included).
    positive : bool
        Require ``value > 0``.
    signed : bool
        Accept negative values.

    >>> check_real("kxy", -2.5, signed=True)
    -2.5
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(name, value, "must be a real number (SI units)")
    v = float(value)
    if math.isnan(v):
        raise ParameterError(name, value, "must not be NaN")
    if math.isinf(v):
        raise ParameterError(name, value, "must be finite")
    if not signed and (v < 0 or (positive and v == 0)):
        raise ParameterError(name, value, "must be > 0" if positive else "must be >= 0")
    return v
