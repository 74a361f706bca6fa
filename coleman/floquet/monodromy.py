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

# steps per period: h (rho + omega) <= _H_RHO, rho the largest |eigenvalue| of A
# (growth-rate error about 1e-12 w_r on the reference rotors, the accuracy of
# solve_ivp RK45 at rtol 1e-10; see benchmarks/bench_floquet.py)
_H_RHO = 0.12
_MIN_STEPS = 32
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
    A[..., N:, :] = -np.linalg.solve(M, np.concatenate([K, C], axis=-1))
    return A


def default_steps(rotor: BladedRotor, omega: float) -> int:
    """Magnus steps per period for ``rotor`` at ``omega``: ``h (rho + omega) <= 0.12``.

    ``rho`` is the largest ``|eig A(t)|``.

    ``rho`` is sampled at 4 azimuths.  Raises :class:`ParameterError` if more
    than :data:`MAX_STEPS` steps would be needed (``omega`` too small for a
    periodic analysis; use ``omega = 0``, which is constant-coefficient).
    """
    T = 2 * math.pi / omega
    A = state_matrix(rotor, np.linspace(0, T, 4, endpoint=False), omega)
    rho = float(np.max(np.abs(np.linalg.eigvals(A))))
    steps = max(_MIN_STEPS, int(math.ceil(T * (rho + omega) / _H_RHO)))
    if steps > MAX_STEPS:
        raise ParameterError("omega", omega, f"is too small for a Floquet analysis ({steps} steps per period "
                             f"needed, limit {MAX_STEPS}); the rotor is constant-coefficient at omega = 0")
    return steps


_PADE7 = (17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0)
_THETA7 = 0.95       # 1-norm bound for Pade (7, 7) at unit roundoff (Higham, SIMAX 26, 2005, Table 2.3)


def expm_batched(A: np.ndarray) -> np.ndarray:
    """``exp`` of a stack of matrices: Pade (7, 7) with one common scaling and squaring.

    The Magnus steps have ``||Omega||_1`` of about ``h rho <= 0.25``, so no
    scaling is normally needed; the whole stack is then two batched matrix
    products and one batched solve (scipy's ``expm`` loops over the stack).
    """
    norm = float(np.max(np.abs(A).sum(axis=-2))) if A.size else 0.0
    sq = max(0, int(math.ceil(math.log2(norm / _THETA7)))) if norm > _THETA7 else 0
    A = A / 2.0**sq
    b = _PADE7
    eye = np.eye(A.shape[-1])
    A2 = A @ A
    A4 = A2 @ A2
    A6 = A4 @ A2
    U = A @ (b[7] * A6 + b[5] * A4 + b[3] * A2 + b[1] * eye)
    V = b[6] * A6 + b[4] * A4 + b[2] * A2 + b[0] * eye
    E = np.linalg.solve(V - U, V + U)
    for _ in range(sq):
        E = E @ E
    return E


def _comm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a @ b - b @ a


def step_maps(rotor: BladedRotor, omega: float, steps: int) -> np.ndarray:
    """The one-step propagators ``exp(Omega_j)`` over one period, stacked.

    Parameters
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed > 0.
    steps : int
        Steps per period.
    """
    T = 2 * math.pi / omega
    h = T / steps
    t0 = np.arange(steps) * h
    A1, A2, A3 = state_matrix(rotor, t0[None, :] + np.array(_GAUSS)[:, None] * h, omega)
    a1 = h * A2
    a2 = math.sqrt(15) * h / 3 * (A3 - A1)
    a3 = 10 * h / 3 * (A3 - 2 * A2 + A1)
    C1 = _comm(a1, a2)
    C2 = -_comm(a1, 2 * a3 + C1) / 60
    Om = a1 + a3 / 12 + _comm(-20 * a1 - a3 + C1, a2 + C2) / 240
    return expm_batched(Om)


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
