"""The field matrix of a massless shaft section, written once (docs/shafts.md, eqs. S1, S7, S8).

Prohl's transfer matrices (:mod:`coleman.shaft.prohl`), Lund's (:mod:`coleman.shaft.lund`), the
unbalance response (:mod:`coleman.shaft.unbalance`) and the lumped stiffness matrix
(:mod:`coleman.shaft.lumped`) all take a section from here: an Euler-Bernoulli section (eq. S1), or a
Timoshenko one whose shear flexibility ``l / (kappa G A)`` adds to the deflection under the shear force
(eq. S8), with the shear coefficient ``kappa`` of a tube after Cowper (1966) (eq. S7).
"""

from __future__ import annotations

import numpy as np

__all__ = ["cowper_shear_coefficient", "balanced_fields", "carry", "section_stiffness"]


def cowper_shear_coefficient(outer_diameter: float, inner_diameter: float, poissons_ratio: float) -> float:
    """Cowper's shear coefficient of a circular tube (docs/shafts.md, eq. S7).

    ``kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2)``, ``m = d / D``
    (Cowper 1966, Table 1; ``6 (1 + nu) / (7 + 6 nu)`` for a solid shaft, ``2 (1 + nu) / (4 + 3 nu)`` for a
    thin-walled tube).

    Parameters
    ----------
    outer_diameter, inner_diameter : float
        ``D > d >= 0`` [m].
    poissons_ratio : float
        ``nu``.

    Returns
    -------
    float
    """
    m2 = (inner_diameter / outer_diameter) ** 2
    p = (1.0 + m2) ** 2
    nu = poissons_ratio
    return 6.0 * (1.0 + nu) * p / ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m2)


def balanced_fields(sections, ell: float, ei0: float) -> list[tuple[float, float, float]]:
    """Each section's field data in the balanced units of the transfer matrices (eqs. S1, S8).

    The state is carried as ``(y / ell, theta, M ell / EI0, V ell^2 / EI0)``; a section of length ``l``,
    bending stiffness ``EI`` and shear stiffness ``kappa G A`` becomes ``(l / ell, EI0 / EI,
    EI0 / (kappa G A ell^2))`` (the last 0 for an Euler-Bernoulli section).

    Parameters
    ----------
    sections : sequence of Section
    ell : float
        Balancing length [m].
    ei0 : float
        Balancing bending stiffness [N m^2].

    Returns
    -------
    list of (L, f, h)
    """
    out = []
    for s in sections:
        h = ei0 / (s.shear_stiffness * ell * ell) if s.shear else 0.0
        out.append((s.length / ell, ei0 / s.bending_stiffness, h))
    return out


def carry(y, t, M, V, L: float, f: float, h: float):
    """The field matrix (eq. S1 with the shear term of eq. S8) applied to a state in balanced units.

    ``y' = y + L t + f (L^2 M / 2 + L^3 V / 6) - h L V``, ``t' = t + f (L M + L^2 V / 2)``,
    ``M' = M + L V``; ``V`` is unchanged.  Works on floats and on numpy arrays alike.

    Parameters
    ----------
    y, t, M, V : float or ndarray
        Deflection, slope (the section's rotation), bending moment and shear, balanced.
    L, f, h : float
        From :func:`balanced_fields`.

    Returns
    -------
    y, t, M : float or ndarray
        The state at the section's far end (``V`` is unchanged).
    """
    return (y + L * t + f * (L * L / 2 * M + L**3 / 6 * V) - h * L * V,
            t + f * (L * M + L * L / 2 * V),
            M + L * V)


def section_stiffness(section) -> np.ndarray:
    """The exact stiffness matrix of a massless section on ``(y_i, theta_i, y_j, theta_j)`` (eq. S8).

    Euler-Bernoulli: the cubic Hermite matrix.  Timoshenko (``section.shear``): with
    ``Phi = 12 EI / (kappa G A l^2)``, ``EI / (l^3 (1 + Phi))`` times
    ``[[12, 6l, -12, 6l], [6l, (4 + Phi) l^2, -6l, (2 - Phi) l^2], ...]``, the inverse of the field
    matrix's flexibility (``theta`` the rotation of the cross-section).

    Parameters
    ----------
    section : Section

    Returns
    -------
    ndarray (4, 4)
    """
    l, ei = section.length, section.bending_stiffness
    phi = 12.0 * ei / (section.shear_stiffness * l * l) if section.shear else 0.0
    a, b = (4.0 + phi) * l * l, (2.0 - phi) * l * l
    return ei / (l**3 * (1.0 + phi)) * np.array([[12, 6 * l, -12, 6 * l], [6 * l, a, -6 * l, b],
                                                 [-12, -6 * l, 12, -6 * l], [6 * l, b, -6 * l, a]])
