"""Independent reference model of equal blades on an airframe given by modes (imports nothing from ``coleman``).

Written from the energies, not from the package's determinant: the hand-derived
individual-blade matrices of :mod:`reference.floquet_model` (coordinates
``[x, y, beta_0, ..., beta_{n-1}]``, fixed frame) for the blades on a massless,
springless hub (``m_x = m_y = K_x = K_y = B_x = B_y = 0``; the shaft damper ``B_a``
kept), then the hub constrained to the airframe modes, ``[x, y] = Phi q``, ``Phi``
the ``2 x N`` matrix of hub displacements per unit modal coordinate:

    T = 1/2 sum_j m_j q_j'^2 + T_blades(Phi q, beta),   V = 1/2 sum_j k_j q_j^2 + V_blades,
    F = 1/2 sum_j c_j q_j'^2 + F_blades(Phi q, beta).

A constant linear substitution into Lagrange's equations gives
``M_q = Phi~^T M Phi~ + diag(m_j, 0)`` (likewise ``C``, ``K``), ``Phi~ = diag(Phi, 1_n)``.
The blades then go to multiblade coordinates (the complete real Fourier basis over the
blades, :func:`reference.multiblade_model._blade_basis`), which for ``n >= 3`` equal blades
gives constant coefficients (checked at a second instant); the collective and differential
lag modes are checked to be uncoupled and dropped.  The eigenvalues ``lambda`` of the
first-order matrix are the exponents; the fixed-frame whirl speeds are ``w = -i lambda``.

Mode shapes: translation ``(hub_x, hub_y)``; a rotation ``theta`` about ``x`` (roll) of
an axis a height ``h`` below the hub moves it by ``(0, -h theta)``, about ``y`` (pitch) by
``(h theta, 0)`` (right-handed axes, ``z`` up; ``delta r = theta e x r``).

Dissimilar blades (:func:`floquet_growth`): the same fixed-frame matrices with a lag spring,
a hub-to-blade lag damper and the inter-blade dampers of each blade given separately
(:class:`reference.floquet_model.BladeRotorSI` takes sequences), no multiblade transform; the
periodic equations are integrated over one revolution with scipy's DOP853 (the monodromy
matrix of all ``2 (N + n)`` columns at once) and the growth rates are ``log |mu| / T``.
"""

from __future__ import annotations

import numpy as np

from . import floquet_model as fm
from .multiblade_model import _blade_basis

__all__ = ["mode_shape", "whirl_speeds", "growth", "floquet_growth"]


def mode_shape(hub_x=0.0, hub_y=0.0, hub_roll=0.0, hub_pitch=0.0, hub_height=0.0) -> np.ndarray:
    """Hub displacement per unit modal coordinate, ``theta e x r`` with ``r = (0, 0, h)`` for rotations."""
    rot = np.cross(np.array([hub_roll, hub_pitch, 0.0]), np.array([0.0, 0.0, hub_height]))
    return np.array([hub_x, hub_y]) + rot[:2]


def _matrices(n, m_b, a, b, r, K_beta, B_beta, B_a, modes, omega, t, C1=0.0, C2=0.0):
    """``M, C, K`` in ``[q_1..q_N, beta_0..beta_{n-1}]`` at time ``t``; ``modes`` = [(m, k, c, shape)].

    ``K_beta``, ``B_beta``, ``C1``, ``C2`` may be length-``n`` sequences (one value per blade).
    """
    blades = fm.BladeRotorSI(n=n, m_x=0.0, m_y=0.0, K_x=0.0, K_y=0.0, B_x=0.0, B_y=0.0, B_a=B_a, m_b=m_b, a=a,
                             b=b, r=r, K_beta=K_beta, B_beta=B_beta, C1=C1, C2=C2)
    M, C, K = fm.system_matrices(blades, omega, t)
    N = len(modes)
    Phi = np.zeros((2 + n, N + n))
    Phi[:2, :N] = np.array([s for (_, _, _, s) in modes]).T
    Phi[2:, N:] = np.eye(n)
    Mq, Cq, Kq = (Phi.T @ X @ Phi for X in (M, C, K))
    for j, (m, k, c, _) in enumerate(modes):
        Mq[j, j] += m
        Kq[j, j] += k
        Cq[j, j] += c
    return Mq, Cq, Kq


def _multiblade(n, N, mats, omega, t):
    Mq, Cq, Kq = mats
    T, T1, T2 = _blade_basis(n, omega * t)
    P, P1, P2 = np.eye(N + n), np.zeros((N + n, N + n)), np.zeros((N + n, N + n))
    P[N:, N:], P1[N:, N:], P2[N:, N:] = T, omega * T1, omega ** 2 * T2
    L = np.linalg.inv(P)
    return L @ Mq @ P, L @ (2.0 * Mq @ P1 + Cq @ P), L @ (Mq @ P2 + Cq @ P1 + Kq @ P)


def _state(Mp, Cp, Kp):
    N = Mp.shape[0]
    A = np.zeros((2 * N, 2 * N))
    A[:N, N:] = np.eye(N)
    A[N:, :N] = -np.linalg.solve(Mp, Kp)
    A[N:, N:] = -np.linalg.solve(Mp, Cp)
    return A


def whirl_speeds(omega, *, n, m_b, a, b, r, K_beta=0.0, B_beta=0.0, B_a=0.0, modes) -> np.ndarray:
    """All ``2 (N + 2)`` fixed-frame whirl speeds ``w = -i lambda`` [rad/s] at rotor speed ``omega`` [rad/s].

    ``modes``: a list of ``(modal mass, modal stiffness, modal damper, hub shape (2,))``, SI.
    Only the modes, ``beta_1c`` and ``beta_1s`` are kept (the other lag modes must be uncoupled).
    """
    N = len(modes)
    args = (n, m_b, a, b, r, K_beta, B_beta, B_a, modes, omega)
    Mp, Cp, Kp = _multiblade(n, N, _matrices(*args, 0.0), omega, 0.0)
    t1 = 0.37 * 2.0 * np.pi / omega
    Mq, Cq, Kq = _multiblade(n, N, _matrices(*args, t1), omega, t1)
    A0, A1 = _state(Mp, Cp, Kp), _state(Mq, Cq, Kq)
    if np.abs(A1 - A0).max() > 1e-10 * np.abs(A0).max():
        raise AssertionError("the multiblade coefficients are not constant")
    keep = list(range(N)) + [N + 1, N + 2]
    drop = [j for j in range(N + n) if j not in keep]
    for X in (Mp, Cp, Kp):
        if drop and np.abs(X[np.ix_(keep, drop)]).max() > 1e-12 * np.abs(X).max():
            raise AssertionError("a dropped lag mode is coupled to the hub")
    Mk, Ck, Kk = (X[np.ix_(keep, keep)] for X in (Mp, Cp, Kp))
    lam = np.linalg.eigvals(_state(Mk, Ck, Kk))
    return -1j * lam


def growth(omega, **kw) -> float:
    """Largest growth rate ``max Re lambda = max -Im w`` [1/s]."""
    return float(np.max(-whirl_speeds(omega, **kw).imag))


def floquet_growth(omega, *, n, m_b, a, b, r, K_beta=0.0, B_beta=0.0, B_a=0.0, C1=0.0, C2=0.0, modes,
                   rtol=1e-11, atol=1e-13) -> np.ndarray:
    """All ``2 (N + n)`` Floquet growth rates ``log |mu_j| / T`` [1/s], descending, of blades on airframe modes.

    Fixed frame, periodic coefficients, no multiblade transform: works for dissimilar blades
    (``K_beta``, ``B_beta``, ``C1``, ``C2`` scalars or one value per blade).  ``modes`` as in
    :func:`whirl_speeds`.
    """
    from scipy.integrate import solve_ivp

    omega = float(omega)
    N = len(modes)
    D = 2 * (N + n)
    T = 2.0 * np.pi / omega
    args = (n, m_b, a, b, r, K_beta, B_beta, B_a, modes, omega)

    def rhs(t, flat):
        Mq, Cq, Kq = _matrices(*args, t, C1=C1, C2=C2)
        return (_state(Mq, Cq, Kq) @ flat.reshape(D, D)).ravel()

    sol = solve_ivp(rhs, (0.0, T), np.eye(D).ravel(), method="DOP853", rtol=rtol, atol=atol, t_eval=[T])
    if not sol.success:  # pragma: no cover - defensive
        raise RuntimeError(f"monodromy integration failed: {sol.message}")
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(D, D))
    return np.sort(np.log(np.abs(mu)) / T)[::-1]
