"""Rotor descriptions: the nondimensional rotor of the report and the physical rotor it is reduced from.

* :mod:`coleman.rotor.nondimensional` -- :class:`Rotor`, Coleman's parameters and damping ratios;
* :mod:`coleman.rotor.physical` -- :class:`PhysicalRotor`, SI values and the reduction to :class:`Rotor`;
* :mod:`coleman.rotor.airframe` -- :class:`AirframeRotor`: equal blades on an airframe given by its modes
  at the hub (docs/airframe_modes.md), and its nondimensional :class:`~coleman.rotor.airframe.ModalRotor`;
* :mod:`coleman.rotor.reduction` -- that reduction, for floats and elementwise for numpy arrays;
* :mod:`coleman.rotor.lag_dampers` -- inter-blade lag dampers: the equivalent hub damper, the geometric form;
* :mod:`coleman.rotor.pylon` -- the pylon fields, shared with :class:`~coleman.floquet.model.BladedRotor`;
* :mod:`coleman.rotor.speed` -- rad/s, rpm and Hz conversions (no pint).

The definitions are those of ``docs/theory.md``.
"""

from .nondimensional import Rotor
from .airframe import AirframeMode, AirframeRotor
from .physical import PhysicalRotor

__all__ = ["Rotor", "PhysicalRotor", "AirframeRotor", "AirframeMode"]
