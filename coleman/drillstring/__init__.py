"""Drillstring bottom-hole-assembly whirl during backreaming (docs/drillstring.md).

The BHA between two stabilizers in the borehole, after Jansen's two-degree-of-freedom model with
torsion and axial pull-out: :mod:`coleman.drillstring.model` (parameters, eq. B7),
:mod:`coleman.drillstring.contact` (contact laws, B3-B5), :mod:`coleman.drillstring.rhs` (the vectorised
equations, B8), :mod:`coleman.drillstring.integrate` (Dormand-Prince with a step per run),
:mod:`coleman.drillstring.simulation` (runs and their measures, B10-B11), :mod:`coleman.drillstring.whirl`
(classification, B12) and :mod:`coleman.drillstring.map` (maps over speed, pull-out speed and friction).
"""

from .model import Drillstring
from .simulation import Measures, Settings, Simulation, simulate, simulate_batch
from .whirl import WHIRL_CLASSES, classify

__all__ = ["Drillstring", "Settings", "Measures", "Simulation", "simulate", "simulate_batch", "WHIRL_CLASSES",
           "classify"]
