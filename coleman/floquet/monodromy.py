"""Monodromy matrix of the periodic individual-blade equations (Floquet theory).

The state ``X = [q, q']`` obeys ``X' = A(t) X`` with
``A = [[0, 1], [-M^{-1} K, -M^{-1} C]]`` and period ``T = 2 pi / omega``.
The monodromy matrix ``Phi(T)`` (``Phi' = A Phi``, ``Phi(0) = 1``) is built
with the sixth-order Magnus integrator of Blanes, Casas and Ros (BIT 40,
2000, eq. 4.3): on each step of length ``h`` the matrix is sampled at the
three Gauss-Legendre nodes, a matrix ``Omega`` with error ``O(h^7)`` is
formed from two nested commutators, and ``exp(Omega)`` advances the state.

Why this integrator:

* the equations are linear, so one matrix exponential per step replaces the
  many stages of an explicit Runge-Kutta method, and all steps are independent
  until the final product: sampling, commutators and exponentials are single
  vectorised numpy/scipy calls over all steps, with no Python loop over
  stages or error-control retries;
* sixth order with a fixed, known step gives a predictable error; the
  default step count is chosen from the fastest mode's frequency and checked
  against solve_ivp (DOP853/RK45) in the tests and ``benchmarks/bench_floquet.py``.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from .model import BladedRotor

__all__ = ["state_matrix", "monodromy", "default_steps", "expm_batched", "step_maps"]

_GAUSS = (0.5 - math.sqrt(15) / 10, 0.5, 0.5 + math.sqrt(15) / 10)

# steps per period: at least _MIN_STEPS, and h rho <= _H_RHO with rho the
# largest |eigenvalue| of A.  Measured on the reference rotors (growth-rate
# error against 1200 steps, in units of w_r): the error is set mainly by the
# steps per period (the coefficients' variation), about 1e-12 at 96 steps for
# omega / w_r from 0.5 to 3.3, and by h rho at low speeds -- the accuracy of
# solve_ivp RK45 at rtol 1e-10 (benchmarks/bench_floquet.py).
_H_RHO = 0.25
_MIN_STEPS = 96
MAX_STEPS = 200_000


def state_matrix(rotor: BladedRotor, t, omega: float) -> np.ndarray:
    """``A(t)`` of ``X' = A X`` (fixed frame), stacked over the shape of ``t``.

    Parameters
    ----------
    rotor : BladedRotor
    t : array_like
        Times.
    omega : float
        Rotor speed.
    """
    M, C, K = rotor.fixed_matrices(t, omega)
    N = rotor.dof
    A = np.zeros(M.shape[:-2] + (2 * N, 2 * N))
    A[..., :N, N:] = np.eye(N)
    A[..., N:, :] = -_solve_mass(M, np.concatenate([K, C], axis=-1), N - rotor.n)
    return A


def _solve_mass(M: np.ndarray, R: np.ndarray, hub: int = 2) -> np.ndarray:
    """``M^{-1} R`` for the individual-blade mass matrix, by its Schur complement on the hub.

    ``M = [[H, B], [B^T, D]]`` with ``H`` (``hub x hub``: 2 on a pylon, the
    number of airframe modes for :class:`~coleman.floquet.airframe_model.ModalBladedRotor`)
    the hub block, ``D`` the diagonal blade inertias and ``B`` the hub-blade
    coupling; the Schur complement ``S = H - B D^{-1} B^T`` is inverted in
    closed form for ``hub = 2``, by a batched inverse otherwise.  Several
    times faster than a batched LU for these sizes, and exact in exact
    arithmetic (``S`` is positive definite since ``M`` is).
    """
    H, B, Bt = M[..., :hub, :hub], M[..., :hub, hub:], M[..., hub:, :hub]
    d = np.diagonal(M[..., hub:, hub:], axis1=-2, axis2=-1)          # (..., n)
    BDi = B / d[..., None, :]
    S = H - BDi @ Bt
    if hub == 2:
        det = S[..., 0, 0] * S[..., 1, 1] - S[..., 0, 1] * S[..., 1, 0]
        Si = np.stack([np.stack([S[..., 1, 1], -S[..., 0, 1]], -1), np.stack([-S[..., 1, 0], S[..., 0, 0]], -1)], -2)
        Si /= det[..., None, None]
    else:
        Si = np.linalg.inv(S)
    Rh, Rb = R[..., :hub, :], R[..., hub:, :]
    uh = Si @ (Rh - BDi @ Rb)
    ub = (Rb - Bt @ uh) / d[..., :, None]
    return np.concatenate([uh, ub], axis=-2)


def default_steps(rotor: BladedRotor, omega: float) -> int:
    """Magnus steps per period for ``rotor`` at ``omega``: at least 96, and ``h rho <= 0.25``.

    ``rho`` is the largest ``|eig A(t)|``.

    ``rho`` is sampled at 4 azimuths.  Raises :class:`ParameterError` if more
    than :data:`MAX_STEPS` steps would be needed (``omega`` too small for a
    periodic analysis; use ``omega = 0``, which is constant-coefficient).
    """
    T = 2 * math.pi / omega
    A = state_matrix(rotor, np.linspace(0, T, 4, endpoint=False), omega)
    rho = float(np.max(np.abs(np.linalg.eigvals(A))))
    steps = max(_MIN_STEPS, int(math.ceil(T * rho / _H_RHO)))
    if steps > MAX_STEPS:
        raise ParameterError("omega", omega, f"is too small for a Floquet analysis ({steps} steps per period "
                             f"needed, limit {MAX_STEPS}); the rotor is constant-coefficient at omega = 0")
    return steps


_PADE = {5: (30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0),
         7: (17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0)}
# 1-norm bounds for Pade (m, m) at unit roundoff (Higham, SIAM J. Matrix Anal. Appl. 26, 2005, Table 2.3)
_THETA = {5: 2.539398330063230e-1, 7: 9.504178996162932e-1}


def expm_batched(A: np.ndarray) -> np.ndarray:
    """``exp`` of a stack of matrices: Pade (5, 5) or (7, 7), one common scaling and squaring.

    The degree and the number of squarings follow Higham's bounds on the
    largest 1-norm in the stack.  The balanced Magnus steps have norms of a
    few tenths, so the whole stack is two or three batched matrix products
    and one batched solve (scipy's ``expm`` loops over the stack).
    """
    norm = float(np.max(np.abs(A).sum(axis=-2))) if A.size else 0.0
    m = 5 if norm <= _THETA[5] else 7
    sq = max(0, int(math.ceil(math.log2(norm / _THETA[7])))) if norm > _THETA[7] else 0
    A = A / 2.0**sq
    b = _PADE[m]
    eye = np.eye(A.shape[-1])
    A2 = A @ A
    A4 = A2 @ A2
    if m == 5:
        U = A @ (b[5] * A4 + b[3] * A2 + b[1] * eye)
        V = b[4] * A4 + b[2] * A2 + b[0] * eye
    else:
        A6 = A4 @ A2
        U = A @ (b[7] * A6 + b[5] * A4 + b[3] * A2 + b[1] * eye)
        V = b[6] * A6 + b[4] * A4 + b[2] * A2 + b[0] * eye
    E = np.linalg.solve(V - U, V + U)
    for _ in range(sq):
        E = E @ E
    return E


def _comm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a @ b - b @ a


def step_maps(rotor: BladedRotor, omega: float, steps: int, *, state=None) -> np.ndarray:
    """The one-step propagators ``exp(Omega_j)`` over one period, stacked.

    Parameters
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed > 0.
    steps : int
        Steps per period.
    state : callable, optional
        ``state(t)``: the state matrices at the times ``t`` (any shape), stacked on the last two
        axes; default :func:`state_matrix` of ``rotor``.  The imbalance response passes the state
        matrix of the forced equations augmented by the forcing's oscillator
        (:mod:`coleman.floquet.response`).
    """
    T = 2 * math.pi / omega
    h = T / steps
    t0 = np.arange(steps) * h
    if state is None:
        state = lambda t: state_matrix(rotor, t, omega)  # noqa: E731
    A1, A2, A3 = state(t0[None, :] + np.array(_GAUSS)[:, None] * h)
    # balance once (a diagonal similarity by powers of 2, exact): displacements,
    # velocities and mixed units otherwise inflate the norms the exponential sees
    from scipy.linalg import matrix_balance

    _, (d, _) = matrix_balance(A2.mean(axis=0), permute=False, separate=True)
    scale = d[None, :] / d[:, None]                 # (D^-1 A D)_ij = A_ij d_j / d_i
    a1 = h * A2 * scale
    a2 = math.sqrt(15) * h / 3 * (A3 - A1) * scale
    a3 = 10 * h / 3 * (A3 - 2 * A2 + A1) * scale
    C1 = _comm(a1, a2)
    C2 = -_comm(a1, 2 * a3 + C1) / 60
    Om = a1 + a3 / 12 + _comm(-20 * a1 - a3 + C1, a2 + C2) / 240
    return expm_batched(Om) / scale


def monodromy(rotor: BladedRotor, omega: float, steps: int | None = None,
              *, history: bool = False) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Monodromy matrix ``Phi(T)``, ``T = 2 pi / omega`` (sixth-order Magnus).

    Parameters
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed > 0 [rad per time unit].
    steps : int, optional
        Steps per period (default :func:`default_steps`).
    history : bool
        Also return ``Phi(t_j)`` at ``t_j = j T / steps``, ``j = 0 .. steps-1``
        (for the branch resolution of :mod:`coleman.floquet.branches`).

    Returns
    -------
    Phi : ndarray (2N, 2N)
    Phis : ndarray (steps, 2N, 2N), only with ``history=True``
    """
    if not (isinstance(omega, (int, float, np.floating)) and math.isfinite(omega) and omega > 0):
        raise ParameterError("omega", omega, "must be a finite speed > 0 for the monodromy matrix")
    if steps is None:
        steps = default_steps(rotor, omega)
    elif isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or not 1 <= steps <= MAX_STEPS:
        raise ParameterError("steps", steps, f"must be an integer 1 .. {MAX_STEPS}")
    E = step_maps(rotor, float(omega), int(steps))
    P = np.eye(E.shape[-1])
    if not history:
        for Ej in E:
            P = Ej @ P
        return P
    hist = np.empty_like(E)
    for j, Ej in enumerate(E):
        hist[j] = P
        P = Ej @ P
    return P, hist
