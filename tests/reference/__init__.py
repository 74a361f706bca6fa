"""Independent reference models for the test suite (no import of ``coleman``).

* :mod:`reference.floquet_model` -- the individual-blade equations of motion in fixed
  coordinates, hand-derived from the energies of docs/theory.md, with a Floquet monodromy.
* :mod:`reference.multiblade_model` -- the same equations turned into constant-coefficient
  real state-space models (multiblade coordinates in the fixed frame for three or more
  equal blades; rotating pylon coordinates for any rotor on an isotropic pylon), whose
  eigenvalues give exact growth rates.
* :mod:`reference.airframe_model` -- the same blades on an airframe given by modes at the hub
  (the hub constrained to ``[x, y] = Phi q``), in multiblade coordinates, for the airframe-mode model.
* :mod:`reference.shaft_model` -- a shaft on bearings (and pedestals) as finite-element matrices, written
  separately from the package's transfer matrices: eigenvalues and the unbalance response.
* :mod:`reference.isotropic_mp` -- the damped isotropic characteristic equation solved
  with mpmath at 40 digits.

Tests import them as ``from reference import floquet_model`` (pytest puts ``tests/`` on
``sys.path``; see ``tests/conftest.py``).
"""
