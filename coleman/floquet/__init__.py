"""Rotors without polar symmetry: individual-blade model and Floquet analysis.

Coleman's constant-coefficient theory needs polar symmetry in the rotor or
in the pylon; without it (one lag damper inoperative, dissimilar blades, two
blades on an anisotropic pylon) the equations have periodic coefficients
(the report: "would lead to Mathieu functions").  This package treats them
with Floquet theory, and computes the forced response to a hub imbalance or heavier blades
(docs/theory.md, "Imbalance response").
"""

from .airframe_model import ModalBladedRotor
from .exponents import METHODS, FloquetExponents, floquet_exponents
from .imbalance import HubImbalance, add_blade_mass
from .model import Blade, BladedRotor
from .response import SteadyResponse, steady_response
from .response_sweep import ImbalanceResponse, imbalance_response
from .simulate import simulate
from .simulation import Simulation
from .sweep import FloquetRange, FloquetSweep, floquet_sweep, max_growth

__all__ = ["Blade", "BladedRotor", "ModalBladedRotor",
           "FloquetExponents", "floquet_exponents", "METHODS", "FloquetRange",
           "FloquetSweep", "floquet_sweep", "max_growth", "Simulation", "simulate", "HubImbalance", "add_blade_mass",
           "SteadyResponse", "steady_response", "ImbalanceResponse", "imbalance_response"]
