"""Contact laws of the BHA in the borehole, nondimensional and vectorised (docs/drillstring.md, eqs. B3-B5).

Every function takes numpy arrays of the same shape (one entry per run, or per time sample) and
returns arrays; forces are in units of ``k c_o`` and speeds of ``omega c_o`` (eq. B7).
"""

from __future__ import annotations

import numpy as np

__all__ = ["stabilizer_force", "wall_force", "friction_factor"]


def stabilizer_force(delta, zeta_s):
    """Radial bending force of the BHA on the stabilizers, ``(delta - zeta_s)_+`` (eq. B3).

    Parameters
    ----------
    delta : ndarray
        Radial deflection ``delta / c_o``.
    zeta_s : ndarray
        Stabilizer clearance ``S / c_o``.

    Returns
    -------
    ndarray
        ``F_k,rad / (k c_o)``, 0 inside the dead band.
    """
    return np.maximum(delta - zeta_s, 0.0)


def wall_force(delta, ddelta, nu, cw, pe):
    """Normal force of the borehole wall on the collar (eq. B4) and the penetration.

    Parameters
    ----------
    delta, ddelta : ndarray
        Radial deflection and its rate ``d delta / d tau`` (in units of ``c_o``).
    nu : ndarray
        ``k_w / k``.
    cw : ndarray
        ``c_w / ((m + m_f) omega)``.
    pe : ndarray
        Ramp penetration ``p_eps / c_o`` of the damping term.

    Returns
    -------
    force, penetration : ndarray
        ``F_w,rad / (k c_o) >= 0`` and ``(delta - 1)_+``.
    """
    p = np.maximum(delta - 1.0, 0.0)
    f = np.maximum(nu * p + cw * ddelta * np.minimum(p / pe, 1.0), 0.0)
    return f, p


def friction_factor(normal, mu, s_t, s_a, s_eps, extra=0.0):
    """``g = mu N / sqrt(|s|^2 + s_eps^2)``: the regularised Coulomb force is ``-g s`` (eq. B5).

    Parameters
    ----------
    normal : ndarray
        Normal force ``N`` (units of ``k c_o``).
    mu : ndarray
        Friction coefficient.
    s_t, s_a : ndarray
        Tangential and axial slip speeds of the contact point.
    s_eps : ndarray
        Regularising slip speed.
    extra : ndarray or float
        Added to ``|s|^2 + s_eps^2`` (a caller that has ``s_a^2 + s_eps^2`` already passes it here with
        ``s_a = s_eps = 0``).

    Returns
    -------
    ndarray
        ``g``; the friction force is ``(-g s_t, -g s_a)`` and dissipates ``g |s|^2``.
    """
    return mu * normal / np.sqrt(s_t * s_t + s_a * s_a + s_eps * s_eps + extra)
