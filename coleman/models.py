"""Reference rotors shared by the tests, the command line and the notebooks.

* :func:`worked_example` -- the report's numerical example (p. 28, Fig. 4):
  ``A1 = 0.07, A2 = 0.22, A3 = 0.1, s = 1``, ``w_r = 155`` cycles per minute.
  The report reads 136, 196 and 342 rpm off the chart.
* :func:`example_helicopter` -- a physical-unit four-blade helicopter on its
  landing gear (SI values, illustrative, not a particular aircraft).
* :func:`two_blade_example` -- a two-blade rotor on an isotropic pylon (eq. 38).
"""

from __future__ import annotations

import math

from .rotor import Rotor

__all__ = ["CPM", "worked_example", "two_blade_example", "example_helicopter", "WORKED_EXAMPLE_REPORT_RPM"]

CPM = 2 * math.pi / 60.0
"""One cycle per minute in rad/s."""

WORKED_EXAMPLE_REPORT_RPM = {"shaft_critical": 136.0, "self_excited_start": 196.0, "self_excited_end": 342.0}
"""Speeds the report reads off Fig. 4 (two significant figures in omega^2)."""


def worked_example(**changes) -> Rotor:
    """The report's worked example (p. 28): ``A1=0.07, A2=0.22, A3=0.1, s=1``, ``w_r = 155 cpm``."""
    base = dict(A1=0.07, A2=0.22, A3=0.1, s=1.0, blades=4, w_r=155 * CPM)
    base.update(changes)
    return Rotor(**base)


def two_blade_example(**changes) -> Rotor:
    """Two blades on an isotropic pylon with the worked example's parameters (eq. 38)."""
    return worked_example(blades=2, **changes)


def example_helicopter():
    """A four-blade helicopter on its landing gear, in SI units.

    Returns a :class:`coleman.physical.PhysicalRotor` (imports the units layer lazily).
    """
    from .physical import PhysicalRotor

    return PhysicalRotor(
        blades=4,
        blade_mass=94.9,
        hinge_offset=0.3048,
        blade_cg_offset=289.1 / 94.9,
        blade_inertia=1084.7,
        lag_spring=0.0,
        lag_damper=4067.5,
        pylon_mass_x=8026.6,
        pylon_mass_y=3283.6,
        stiffness_x=1_240_481.8,
        stiffness_y=1_240_481.8,
        damping_x=51_078.7,
        damping_y=25_539.35,
    )
