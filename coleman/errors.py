"""Exception hierarchy.

Every error the package raises on bad input derives from :class:`ColemanError`
and names the offending parameter, so the command line can print it as one
line.
"""

from __future__ import annotations

__all__ = ["ColemanError", "ParameterError", "ConfigError", "FloquetRequired"]


class ColemanError(Exception):
    """Base class of the package's errors."""


class ParameterError(ColemanError, ValueError):
    """A parameter value is invalid.  ``str(err)`` starts with the parameter's name."""

    def __init__(self, name: str, value: object, reason: str):
        self.name, self.value, self.reason = name, value, reason
        super().__init__(f"{name} = {value!r}: {reason}")


class ConfigError(ColemanError, ValueError):
    """A rotor file is unreadable, incomplete or has unknown keys."""


class FloquetRequired(ColemanError, NotImplementedError):
    """The rotor has neither polar symmetry in the rotor nor in the pylon.

    One or two blades on an anisotropic pylon give periodic coefficients
    (Mathieu-type equations); a constant-coefficient determinant does not
    exist and Floquet analysis is needed.
    """
