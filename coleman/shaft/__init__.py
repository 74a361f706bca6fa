"""Flexible shafts on bearings: critical speeds by transfer matrices (docs/shafts.md).

The rotor-bearing system of the shafting chapter (Prohl's undamped method):
:mod:`coleman.shaft.model` (sections, discs, bearings), :mod:`coleman.shaft.lumped` (the same lumped
model as matrices, with the exact count of natural frequencies below a trial frequency) and
:mod:`coleman.shaft.prohl` (transfer matrices and the critical speeds).
"""

from .model import Bearing, Disc, Section, Shaft
from .lund import Campbell, DampedModes, campbell, damped_modes
from .prohl import CriticalSpeeds, critical_speeds
from .speed_map import SpeedMap, critical_speed_map
from .unbalance import Unbalance, UnbalanceResponse, unbalance_response

__all__ = ["Section", "Disc", "Bearing", "Shaft", "CriticalSpeeds", "critical_speeds", "DampedModes",
           "damped_modes", "Campbell", "campbell", "SpeedMap", "critical_speed_map", "Unbalance",
           "UnbalanceResponse", "unbalance_response"]
