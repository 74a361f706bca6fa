"""Rotors without polar symmetry: individual-blade model and Floquet analysis.

Coleman's constant-coefficient theory needs polar symmetry in the rotor or
in the pylon; without it (one lag damper inoperative, dissimilar blades, two
blades on an anisotropic pylon) the equations have periodic coefficients
(the report: "would lead to Mathieu functions").  This package treats them
with Floquet theory.
"""

from .airframe_model import ModalBladedRotor
from .exponents import METHODS, FloquetExponents, floquet_exponents
from .model import Blade, BladedRotor
from .simulate import simulate
from .simulation import Simulation
from .sweep import FloquetRange, FloquetSweep, floquet_sweep, max_growth

__all__ = ["Blade", "BladedRotor", "ModalBladedRotor",
           "FloquetExponents", "floquet_exponents", "METHODS", "FloquetRange",
           "FloquetSweep", "floquet_sweep", "max_growth", "Simulation", "simulate"]
