"""coleman: ground-resonance stability of hinged-blade rotors (Coleman, NACA ARR 3G29, 1943).

Importing the package is light: no sympy, matplotlib or pint.  Layers:

* :mod:`coleman.symbolic` -- sympy derivation and code generation (not imported here);
* numeric -- :mod:`coleman.polynomial`, :mod:`coleman.tracking`, :mod:`coleman.critical`,
  :mod:`coleman.analysis`;
* plotting -- :mod:`coleman.plotting` (matplotlib, imported on first ``.plot()``);
* I/O and units -- :mod:`coleman.physical`, :mod:`coleman.config`, :mod:`coleman.units` (pint);
* command line -- :mod:`coleman.cli`.
"""

from .analysis import stability, whirl_speeds
from .errors import ColemanError, ConfigError, FloquetRequired, ParameterError
from .polynomial import CharacteristicPolynomial
from .results import StabilityResult, UnstableRange, WhirlSpeeds
from .rotor import Rotor

__all__ = [
    "Rotor",
    "stability",
    "whirl_speeds",
    "CharacteristicPolynomial",
    "StabilityResult",
    "UnstableRange",
    "WhirlSpeeds",
    "ColemanError",
    "ConfigError",
    "FloquetRequired",
    "ParameterError",
]

__version__ = "0.1.0"
