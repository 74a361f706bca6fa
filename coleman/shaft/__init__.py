"""Flexible shafts on bearings: critical speeds by transfer matrices (docs/shafts.md).

The rotor-bearing system of the shafting chapter (Prohl's undamped method):
:mod:`coleman.shaft.model` (sections, discs, bearings), :mod:`coleman.shaft.lumped` (the same lumped
model as matrices, with the exact count of natural frequencies below a trial frequency) and
:mod:`coleman.shaft.prohl` (transfer matrices and the critical speeds); Lund's damped method
(:mod:`coleman.shaft.lund`), the threshold speed (:mod:`coleman.shaft.threshold`), the damped critical
speeds (:mod:`coleman.shaft.damped_critical`), both by root-finding on modes followed across speed
(:mod:`coleman.shaft.tracking`), the unbalance response and the critical speed map.
"""

from .model import Bearing, Disc, Section, Shaft
from .damped_critical import DampedCriticalSpeed, damped_critical_speeds
from .lund import Campbell, DampedModes, campbell, damped_modes
from .prohl import CriticalSpeeds, critical_speeds
from .speed_map import SpeedMap, critical_speed_map
from .threshold import ThresholdSpeed, threshold_speed
from .unbalance import Unbalance, UnbalanceResponse, unbalance_response

__all__ = ["Section", "Disc", "Bearing", "Shaft", "CriticalSpeeds", "critical_speeds", "DampedModes",
           "damped_modes", "Campbell", "campbell", "SpeedMap", "critical_speed_map", "Unbalance",
           "UnbalanceResponse", "unbalance_response", "ThresholdSpeed", "threshold_speed", "DampedCriticalSpeed",
           "damped_critical_speeds"]
