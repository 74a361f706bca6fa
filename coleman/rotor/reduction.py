"""The one reduction of a physical rotor (SI) to Coleman's nondimensional parameters.

docs/theory.md, "Parameters": with ``M_x = m_x + n m_b``, ``M_y = m_y + n m_b``,
``I = m_b (b^2 + r^2)`` (eq. 18) and ``w_r = sqrt(K_x / M_x)``,

``A1 = m_b a b / I``, ``A2 = K_beta / (I w_r^2)``,
``A3 = n m_b^2 b^2 / (2 M_x I)``, ``s = K_y / K_x``, ``mu = M_y / M_x``,
``lambda_x = B_x / (M_x w_r)``, ``lambda_y = B_y / (M_y w_r)``,
``lambda_beta = B_beta / (I w_r)``, ``lambda_a = B_a / (M_x w_r)``;
with inter-blade dampers ``B_beta`` is the equivalent hub damper of
docs/theory.md, "Lag damper attachments" (eq. D2).

The ratios are formed from ``h = sqrt(I / m_b) = hypot(b, r)`` so that no
intermediate overflows where the result is representable.  :func:`reduce`
evaluates them for floats (:meth:`PhysicalRotor.to_rotor
<coleman.rotor.physical.PhysicalRotor.to_rotor>`) and, with the same
operations in the same order, elementwise for numpy arrays
(:func:`coleman.uncertainty.spec.nondimensional`); :func:`valid` is the
elementwise form of the checks that ``to_rotor`` makes, whose errors name the
offending field.
"""

from __future__ import annotations

import math

import numpy as np

from .lag_dampers import equivalent_lag_damper
from .nondimensional import MAX_PARAMETER, MAX_W_R

__all__ = ["PARAMETERS", "reduce", "valid"]

#: The nondimensional parameters :func:`reduce` returns, in this order.
PARAMETERS = ("A1", "A2", "A3", "s", "mu", "lambda_x", "lambda_y", "lambda_beta", "lambda_a")


def reduce(f, blades: int) -> tuple[dict, object]:
    """Nondimensional parameters and ``w_r`` from physical fields (no validation).

    Parameters
    ----------
    f : mapping
        :class:`~coleman.rotor.physical.PhysicalRotor` field names to SI values,
        all floats or all numpy arrays of one shape; exactly one of
        ``blade_inertia`` and ``blade_radius_of_gyration`` is used (the inertia
        when present and not ``None``).
    blades : int
        ``n``.

    Returns
    -------
    params : dict
        :data:`PARAMETERS` to floats (or arrays).
    w_r : float or ndarray
        ``sqrt(K_x / M_x)`` in rad/s.
    """
    scalar = isinstance(f["blade_mass"], float)
    sqrt, hypot = (math.sqrt, math.hypot) if scalar else (np.sqrt, np.hypot)
    n, mb, a, b = blades, f["blade_mass"], f["hinge_offset"], f["blade_cg_offset"]
    mx, my = f["pylon_mass_x"] + n * mb, f["pylon_mass_y"] + n * mb
    wr = sqrt(f["stiffness_x"] / mx)
    inertia = f.get("blade_inertia")
    h = sqrt(inertia / mb) if inertia is not None else hypot(b, f["blade_radius_of_gyration"])  # h^2 = I / m_b
    bh = b / h
    params = dict(
        A1=(a / h) * bh,
        A2=(f["lag_spring"] / mb) / (h * wr) / (h * wr),
        A3=0.5 * n * (mb / mx) * bh * bh,
        s=f["stiffness_y"] / f["stiffness_x"],
        mu=my / mx,
        lambda_x=f["damping_x"] / mx / wr,
        lambda_y=f["damping_y"] / my / wr,
        lambda_beta=(equivalent_lag_damper(f, n) / mb) / h / (h * wr),
        lambda_a=f["shaft_damping"] / mx / wr,
    )
    return params, wr


def valid(f, params: dict, wr) -> np.ndarray:
    """Elementwise: does :meth:`PhysicalRotor.to_rotor` accept these values?

    ``0 < w_r <= MAX_W_R``, ``I >= m_b b^2`` (to a relative ``1e-12``), every
    parameter finite (``s`` may be ``inf`` for a rigid ``stiffness_y``) and at
    most :data:`~coleman.rotor.nondimensional.MAX_PARAMETER`.

    Parameters
    ----------
    f : mapping
        The fields given to :func:`reduce`.
    params, wr
        Its results.

    Returns
    -------
    ndarray of bool
    """
    with np.errstate(all="ignore"):
        ok = (np.asarray(wr) > 0.0) & (np.asarray(wr) <= MAX_W_R)
        inertia = f.get("blade_inertia")
        if inertia is not None:
            mb, b = np.asarray(f["blade_mass"]), np.asarray(f["blade_cg_offset"])
            ok &= np.asarray(inertia) >= mb * (b * b) * (1.0 - 1e-12)
        for name, v in params.items():
            v = np.asarray(v)
            finite = np.isfinite(v) | ((name == "s") & np.isposinf(v) & np.isposinf(np.asarray(f["stiffness_y"])))
            ok &= finite & (np.isposinf(v) | (v <= MAX_PARAMETER))
    return ok
