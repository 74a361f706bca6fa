"""Identification of the physical parameters from tests (report p. 9 [1]_).

Coleman's report, p. 9, "measuring the physical parameters", says how to obtain
the numbers the theory needs from tests on the aircraft:

* effective pylon mass and stiffness: add masses ``dM`` at the hub and measure
  the pylon natural frequency ``w_f`` for each; ``1/w_f^2 = (M_x + dM)/K_x`` is
  a straight line in ``dM`` whose slope and intercept give ``K_x`` and ``M_x``
  (:func:`added_mass_fit`, in :mod:`coleman.identify.added_mass`);
* damping: from the decay of a free vibration in one degree of freedom, whose
  amplitude goes as ``e^{-B t/(2m)}`` (``e^{-B_beta t/(2I)}`` for a blade)
  (:func:`decay_fit`, in :mod:`coleman.identify.decay`; its result
  :class:`DecayFit` in :mod:`coleman.identify.decay_result`, the extrema and
  log decrement in :mod:`coleman.identify.decay_peaks`);
* airframe modes at the hub: modal mass, frequency and damping of each mode
  from a measured hub frequency response (a shake test), fitted by
  :func:`modal_fit` (in :mod:`coleman.identify.modal`; its result
  :class:`ModalFit` and the model :func:`receptance_model` in
  :mod:`coleman.identify.modal_result`, the peak picking that starts it in
  :mod:`coleman.identify.modal_peaks`), ready for a rotor file's
  ``[[airframe_mode]]`` tables (issue 14);
* blade flexibility: an effective blade mass that makes the theory give the
  measured pylon frequency at zero rotor speed (:func:`effective_blade_mass`,
  in :mod:`coleman.identify.blade_mass`).

:func:`read_columns` (:mod:`coleman.identify.columns`) reads the test records
from CSV files.  The fits report their intervals at a chosen ``confidence``
(default 0.95).  The subpackage uses numpy and scipy only; matplotlib is
imported inside the ``.plot()`` methods.

References
----------
.. [1] R. P. Coleman, *Theory of Self-Excited Mechanical Oscillations of Hinged
   Rotor Blades*, NACA ARR 3G29 (1943), p. 9.
"""

from __future__ import annotations

from .added_mass import FREQUENCY_UNITS, AddedMassFit, added_mass_fit
from .blade_mass import effective_blade_mass, pylon_frequency
from .columns import read_columns
from .decay import DecayFit, decay_fit
from .modal import ModalFit, modal_fit
from .modal_result import receptance_model

__all__ = [
    "FREQUENCY_UNITS",
    "AddedMassFit",
    "DecayFit",
    "added_mass_fit",
    "decay_fit",
    "ModalFit",
    "modal_fit",
    "receptance_model",
    "read_columns",
    "pylon_frequency",
    "effective_blade_mass",
]
