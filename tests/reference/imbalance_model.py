"""Independent reference model of the imbalance response of a hinged-blade rotor on its pylon.

Deliberately independent of the ``coleman`` package (it imports nothing from it): the linearised
individual-blade equations in FIXED coordinates, written out by hand with every blade's own
parameters, forced by a hub imbalance and by the steady centrifugal forces of unequal blades, and
integrated in time from rest with scipy's DOP853 until the transient has died out.

Model
-----
``q = [x, y, beta_0, ..., beta_{n-1}]``; blade ``k`` (mass ``m_k``, hinge radius ``a_k``, hinge to
centre of mass ``b_k``, inertia about the hinge ``I_k``, lag spring ``Kb_k``, lag damper ``Bb_k``)
at azimuth ``psi_k = omega t + phi_k`` has its centre of mass at

    X_k = x + a_k cos psi_k + b_k cos(psi_k + beta_k),   Y_k = y + a_k sin psi_k + b_k sin(psi_k + beta_k).

Kinetic energy ``T = 1/2 (m_x x'^2 + m_y y'^2) + sum_k [1/2 m_k (X_k'^2 + Y_k'^2) + 1/2 (I_k - m_k b_k^2)
(omega + beta_k')^2] + T_u``, with the hub imbalance (mass ``m_u`` at radius ``e`` on the hub, at
angle ``theta``, counted in ``m_x`` and ``m_y``)

    T_u = m_u omega e (-x' sin(omega t + theta) + y' cos(omega t + theta)) + (terms without x', y').

Lagrange's x equation gets from ``T_u`` the term ``d/dt (-m_u omega e sin(...)) = -U omega^2 cos(...)``
(``U = m_u e``), and from blade k at zeroth order in the motion (``d/dt dT/dx'`` with
``dT/dx' = ... - m_k (a_k + b_k) omega sin psi_k`` at ``beta = 0``) the term
``-m_k (a_k + b_k) omega^2 cos psi_k``; the y equation likewise with ``sin``.  Moved to the right:

    f_x = omega^2 [U cos(omega t + theta) + sum_k m_k (a_k + b_k) cos psi_k]
    f_y = omega^2 [U sin(omega t + theta) + sum_k m_k (a_k + b_k) sin psi_k]

and the lag equations have no zeroth-order term (``beta_k = 0`` is each blade's equilibrium with the
hub centred).  The first-order terms are those of ``reference/floquet_model.py`` with ``m_b b``
replaced by each blade's ``m_k b_k`` (the derivation is per blade):

    M: [0,0] = m_x + sum m_k, [1,1] = m_y + sum m_k, [0,2+k] = [2+k,0] = -m_k b_k sin psi_k,
       [1,2+k] = [2+k,1] = m_k b_k cos psi_k, [2+k,2+k] = I_k
    C: [0,0] = B_x + B_a, [1,1] = B_y + B_a, [0,2+k] = -2 m_k b_k omega cos psi_k,
       [1,2+k] = -2 m_k b_k omega sin psi_k, [2+k,2+k] = Bb_k
    K: [0,0] = K_x, [1,1] = K_y, [0,1] = B_a omega, [1,0] = -B_a omega,
       [0,2+k] = m_k b_k omega^2 sin psi_k, [1,2+k] = -m_k b_k omega^2 cos psi_k,
       [2+k,2+k] = Kb_k + m_k a_k b_k omega^2
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["ImbalancedRotor", "forced_matrices", "simulate_steady"]


@dataclass(frozen=True)
class ImbalancedRotor:
    """A rotor of individual blades on a pylon with a hub imbalance (SI or any consistent units).

    Blade parameters are length-n sequences; ``U`` [kg m] at ``theta`` [rad] is the hub imbalance.
    """

    m_x: float
    m_y: float
    K_x: float
    K_y: float
    B_x: float
    B_y: float
    B_a: float
    m: tuple
    a: tuple
    b: tuple
    I: tuple
    Kb: tuple
    Bb: tuple
    phi: tuple
    U: float = 0.0
    theta: float = 0.0


def forced_matrices(r: ImbalancedRotor, omega: float, t: float):
    """``M, C, K`` and the force ``f`` at time ``t`` (module docstring)."""
    m, a, b, I, Kb, Bb, phi = (np.asarray(v, dtype=float) for v in (r.m, r.a, r.b, r.I, r.Kb, r.Bb, r.phi))
    n = m.size
    N = n + 2
    psi = omega * t + phi
    s, c = np.sin(psi), np.cos(psi)
    mb = m * b
    M = np.zeros((N, N))
    M[0, 0] = r.m_x + m.sum()
    M[1, 1] = r.m_y + m.sum()
    M[0, 2:] = M[2:, 0] = -mb * s
    M[1, 2:] = M[2:, 1] = mb * c
    M[2:, 2:] = np.diag(I)
    C = np.zeros((N, N))
    C[0, 0], C[1, 1] = r.B_x + r.B_a, r.B_y + r.B_a
    C[0, 2:] = -2 * mb * omega * c
    C[1, 2:] = -2 * mb * omega * s
    C[2:, 2:] = np.diag(Bb)
    K = np.zeros((N, N))
    K[0, 0], K[1, 1] = r.K_x, r.K_y
    K[0, 1], K[1, 0] = r.B_a * omega, -r.B_a * omega
    K[0, 2:] = mb * omega**2 * s
    K[1, 2:] = -mb * omega**2 * c
    K[2:, 2:] = np.diag(Kb + m * a * b * omega**2)
    f = np.zeros(N)
    chi = omega * t + r.theta
    f[0] = omega**2 * (r.U * math.cos(chi) + np.sum(m * (a + b) * c))
    f[1] = omega**2 * (r.U * math.sin(chi) + np.sum(m * (a + b) * s))
    return M, C, K, f


def simulate_steady(r: ImbalancedRotor, omega: float, revolutions: int, samples: int = 64,
                    rtol: float = 1e-12, atol: float = 1e-16):
    """Integrate from rest for ``revolutions`` rotor revolutions; return the last one.

    Returns
    -------
    t, q : ndarray
        ``samples`` times ``t_j = (revolutions - 1) T + j T / samples`` and ``q`` there, shape (samples, N).
    """
    N = len(r.m) + 2
    T = 2 * math.pi / omega

    def rhs(t, z):
        M, C, K, f = forced_matrices(r, omega, t)
        return np.concatenate([z[N:], np.linalg.solve(M, f - C @ z[N:] - K @ z[:N])])

    t_eval = (revolutions - 1) * T + np.arange(samples) * T / samples
    sol = solve_ivp(rhs, (0.0, t_eval[-1]), np.zeros(2 * N), method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if not sol.success:  # pragma: no cover
        raise RuntimeError(sol.message)
    return sol.t, sol.y[:N].T
