"""coleman: ground-resonance stability of hinged-blade rotors (Coleman, NACA ARR 3G29, 1943).

Importing the package is light: no numpy, sympy, matplotlib, pint or scipy.  The
subpackages, in the order data flows through them (README, "Layout"):

* :mod:`coleman.symbolic` -- sympy derivation and code generation (never imported at run time);
* :mod:`coleman.rotor` -- the nondimensional :class:`Rotor`, the :class:`PhysicalRotor` and the
  :class:`AirframeRotor` (blades on an airframe given by its modes);
* :mod:`coleman.core` -- characteristic polynomial, roots, branches, ranges, verdicts, results;
* :mod:`coleman.theory` -- the report's charts and criteria;
* :mod:`coleman.floquet` -- rotors without polar symmetry;
* :mod:`coleman.design`, :mod:`coleman.uncertainty`, :mod:`coleman.identify` -- inverse
  queries, tolerance boxes and Monte Carlo, identification from tests;
* :mod:`coleman.io` -- units, rotor files, atomic writes;
* :mod:`coleman.plotting` -- figures (matplotlib, imported on first ``.plot()``);
* :mod:`coleman.cli` -- the ``coleman`` command.

The main entry point of each subpackage is importable from here, each imported
on first use: ``import coleman`` itself loads no numpy.
"""

from .core.batch_floquet import use_floquet as _use_floquet
from .errors import ColemanError, ConfigError, FloquetRequired, ParameterError

#: Entry points imported on first use (see :func:`__getattr__`), so that ``import coleman`` (and
#: ``coleman --help``) loads no numpy.
_LAZY = (
    "Rotor",
    "PhysicalRotor",
    "AirframeRotor",
    "AirframeMode",
    "stability",
    "whirl_speeds",
    "CharacteristicPolynomial",
    "StabilityResult",
    "UnstableRange",
    "WhirlSpeeds",
    "load_rotor",
    "batch_stability",
    "stability_chart",
    "floquet_sweep",
    "floquet_exponents",
    "simulate",
    "imbalance_response",
    "keep_out",
    "min_damping",
    "check_ground_resonance",
    "worst_case",
    "monte_carlo",
    "added_mass_fit",
    "decay_fit",
    "regenerate_figures",
)


def _floquet_rows(row, omega):
    """Floquet growth rates of a batch row (:func:`coleman.floquet.batch_rows.floquet_growth`, loaded on first use).

    Registered as the batch entry points' default: the package root is the one
    module above every layer, and the core may not import :mod:`coleman.floquet`.
    """
    from .floquet.batch_rows import floquet_growth

    return floquet_growth(row, omega)


_use_floquet(_floquet_rows)

__all__ = [
    "ColemanError",
    "ConfigError",
    "FloquetRequired",
    "ParameterError",
    *_LAZY,
]

__version__ = "0.1.0"


def __getattr__(name: str):
    match name:
        case "Rotor":
            from .rotor.nondimensional import Rotor as value
        case "PhysicalRotor":
            from .rotor.physical import PhysicalRotor as value
        case "AirframeRotor":
            from .rotor.airframe import AirframeRotor as value
        case "AirframeMode":
            from .rotor.airframe import AirframeMode as value
        case "stability":
            from .core.analysis import stability as value
        case "whirl_speeds":
            from .core.analysis import whirl_speeds as value
        case "CharacteristicPolynomial":
            from .core.polynomial import CharacteristicPolynomial as value
        case "StabilityResult":
            from .core.results import StabilityResult as value
        case "UnstableRange":
            from .core.results import UnstableRange as value
        case "WhirlSpeeds":
            from .core.results import WhirlSpeeds as value
        case "load_rotor":
            from .io.rotor_file import load_rotor as value
        case "batch_stability":
            from .core.batch import stability as value
        case "stability_chart":
            from .theory.charts import stability_chart as value
        case "floquet_sweep":
            from .floquet.sweep import floquet_sweep as value
        case "floquet_exponents":
            from .floquet.exponents import floquet_exponents as value
        case "simulate":
            from .floquet.simulate import simulate as value
        case "imbalance_response":
            from .floquet.response_sweep import imbalance_response as value
        case "keep_out":
            from .design.queries import keep_out as value
        case "min_damping":
            from .design.queries import min_damping as value
        case "check_ground_resonance":
            from .design.ground_check import check_ground_resonance as value
        case "worst_case":
            from .uncertainty.tolerance_box import worst_case as value
        case "monte_carlo":
            from .uncertainty.probability import monte_carlo as value
        case "added_mass_fit":
            from .identify import added_mass_fit as value
        case "decay_fit":
            from .identify import decay_fit as value
        case "regenerate_figures":
            from .plotting.figures import regenerate as value
        case _:
            raise AttributeError(f"module 'coleman' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
