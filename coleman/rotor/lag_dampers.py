"""Lag dampers between blades: the equivalent hub-to-blade damper and the geometric form.

docs/theory.md, "Lag damper attachments".  A damper of rotational coefficient
``C_j`` between blades ``k`` and ``k + j`` (``j = 1``: ``interblade_damper``,
``j = 2``: ``interblade2_damper``) acts on the cyclic lag modes of ``n`` equal,
equally spaced blades as a hub-to-blade damper ``4 sin^2(pi j / n) C_j``
(eq. D2) and does not damp the collective mode; a linear damper ``c``
[N s/m] attached at radius ``R`` on both blades has
``C_j = c (R - a)^2 cos^2(pi j / n)`` (eq. D3, from the generated code of
:mod:`coleman.symbolic.dampers`).
"""

from __future__ import annotations

import math

import numpy as np

from .._generated import blades as gen
from ..errors import ParameterError

__all__ = ["INTERBLADE_STEPS", "MIN_BLADES", "cyclic_factor", "equivalent_lag_damper", "harmonic_damping",
           "check_interblade", "rotational_coefficient"]

#: Rotor field of each inter-blade damper and the blade step ``j`` it spans.
INTERBLADE_STEPS = {"interblade_damper": 1, "interblade2_damper": 2}

#: Fewest blades for each step (``n > 2 j``: with fewer, two dampers would join the same pair).
MIN_BLADES = {1: 3, 2: 5}


def cyclic_factor(blades: int, step: int) -> float:
    """``4 sin^2(pi step / n)``, the inter-blade damper's weight on the cyclic lag modes (eq. D2).

    Parameters
    ----------
    blades : int
        ``n``.
    step : int
        ``j``: the damper joins blades ``k`` and ``k + j``.
    """
    return 4.0 * math.sin(math.pi * step / blades) ** 2


def equivalent_lag_damper(f, blades: int):
    """``B_beta + 4 sin^2(pi/n) C_1 + 4 sin^2(2 pi/n) C_2`` (eq. D2), for floats or numpy arrays.

    Parameters
    ----------
    f : mapping
        ``lag_damper`` and, when present, ``interblade_damper`` and
        ``interblade2_damper`` [N m s/rad].
    blades : int
        ``n``.
    """
    out = f["lag_damper"]
    for name, step in INTERBLADE_STEPS.items():
        c = f.get(name)
        if c is not None and blades >= MIN_BLADES[step]:
            out = out + cyclic_factor(blades, step) * c
    return out


def harmonic_damping(f, blades: int, harmonic: int) -> float:
    """Damping of the blade harmonic ``m`` (lag shape ``e^{i m 2 pi k / n}``) by all the lag dampers [N m s/rad].

    ``B_beta + 4 sin^2(pi m / n) C_1 + 4 sin^2(2 pi m / n) C_2``: the eigenvalue
    of the circulant lag damping matrix of eq. D1 on that harmonic (``m = 1``
    gives eq. D2, ``m = 0`` the collective mode's ``B_beta``).

    Parameters
    ----------
    f : mapping
        ``lag_damper``, ``interblade_damper``, ``interblade2_damper`` [N m s/rad].
    blades, harmonic : int
        ``n`` and ``m``.
    """
    out = f["lag_damper"]
    for name, step in INTERBLADE_STEPS.items():
        c = f.get(name)
        if c and blades >= MIN_BLADES[step]:
            out += cyclic_factor(blades, step * harmonic) * c
    return out


def check_interblade(name: str, value: float, blades: int) -> None:
    """Refuse a nonzero inter-blade damper on too few blades (a :class:`ParameterError` naming it).

    Parameters
    ----------
    name : str
        ``interblade_damper`` or ``interblade2_damper``.
    value : float
        Its coefficient.
    blades : int
        ``n``.
    """
    step = INTERBLADE_STEPS[name]
    if value > 0 and blades < MIN_BLADES[step]:
        raise ParameterError(name, value, f"needs blades >= {MIN_BLADES[step]} (a damper between blades k and "
                             f"k+{step} of {blades} blades would join a pair twice or a blade to itself)")


def rotational_coefficient(linear: float, radius: float, hinge_offset: float, blades: int, step: int,
                           name: str = "interblade_damper") -> float:
    """Rotational coefficient [N m s/rad] of a linear damper between blades ``k`` and ``k + step`` (eq. D3).

    Parameters
    ----------
    linear : float
        ``c`` [N s/m], >= 0.
    radius : float
        Attachment radius ``R`` [m] from the rotor axis, the same on both
        blades; ``R > a``.
    hinge_offset : float
        ``a`` [m].
    blades, step : int
        ``n`` and ``j``; ``theta = 2 pi j / n``.
    name : str
        The rotor-file key, for error messages.

    Returns
    -------
    float
        ``c (R - a)^2 cos^2(pi j / n)``.
    """
    if not radius > hinge_offset:
        raise ParameterError(f"{name}.radius", radius,
                             f"must be > hinge_offset = {hinge_offset:g} m (the damper is attached outboard of "
                             "the lag hinge)")
    theta = 2.0 * math.pi * step / blades
    return float(np.asarray(gen.interblade_coefficient(linear, radius, hinge_offset, theta)[0])[..., 0])
