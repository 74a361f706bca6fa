"""Independent individual-blade reference model for ground resonance (Floquet).

This module is deliberately independent of the ``coleman`` package: it imports
nothing from it, uses no complex coordinates and no multiblade transform.  It
writes the linearised equations of motion of the pylon and of every blade
separately, in FIXED (non-rotating) coordinates, where they have periodic
coefficients, and obtains stability from the monodromy matrix over one rotor
revolution (Floquet theory).  The test suite uses it to check the project's
complex-coordinate characteristic determinant.

Model (see docs/theory.md)
----------------------------------
Generalised coordinates ``q = [x, y, beta_0, ..., beta_{n-1}]``; blade ``k`` is
at azimuth ``psi_k = omega t + 2 pi k / n``.  In real form the centre of mass
of blade ``k`` (``Z_k = z_f + (a + b e^{i beta_k}) e^{i psi_k}``) is

    X_k = x + a cos psi_k + b cos(psi_k + beta_k)
    Y_k = y + a sin psi_k + b sin(psi_k + beta_k)

    T = 1/2 (m_x x'^2 + m_y y'^2)
        + sum_k [ 1/2 m_b (X_k'^2 + Y_k'^2) + 1/2 m_b r^2 (omega + beta_k')^2 ]
    V = 1/2 (K_x x^2 + K_y y^2) + sum_k 1/2 K_beta beta_k^2
    F = 1/2 [ B_x x'^2 + B_y y'^2 + B_a ((x' + omega y)^2 + (y' - omega x)^2)
              + sum_k B_beta beta_k'^2
              + sum_k C1_k (beta_{k+1}' - beta_k')^2 + sum_k C2_k (beta_{k+2}' - beta_k')^2 ]

(the C terms are dampers between neighbouring blades and between blade k and
blade k+2, indices mod n: dF/dbeta_k' gets C1_k (beta_k' - beta_{k+1}') from
the damper on the pair (k, k+1) and C1_{k-1} (beta_k' - beta_{k-1}') from the
pair (k-1, k).)

(the B_a term is 1/2 B_a |z' - i omega z|^2 written out in x, y).

Derivation (Lagrange, d/dt dT/dq' - dT/dq + dV/dq + dF/dq' = 0)
---------------------------------------------------------------
With ``I = m_b (b^2 + r^2)``, ``M_x = m_x + n m_b``, ``M_y = m_y + n m_b``:

* Blade k.  dT/dbeta_k' = I (omega + beta_k') + m_b a b omega cos beta_k
  + m_b b (-x' sin(psi_k+beta_k) + y' cos(psi_k+beta_k)).  Differentiating and
  subtracting dT/dbeta_k, the terms in x', y' cancel exactly and

      I beta_k'' + m_b a b omega^2 sin beta_k
          + m_b b (-x'' sin(psi_k+beta_k) + y'' cos(psi_k+beta_k))
          + K_beta beta_k + B_beta beta_k' = 0.

  Linearised:  I beta_k'' + B_beta beta_k' + (K_beta + m_b a b omega^2) beta_k
               - m_b b sin psi_k x'' + m_b b cos psi_k y'' = 0.

* Pylon x.  dT/dx' = M_x x' - sum_k m_b [a omega sin psi_k
  + b (omega + beta_k') sin(psi_k + beta_k)];  dT/dx = 0.  Differentiating,
  linearising (sin(psi+beta) ~ sin psi + beta cos psi, (omega+beta')^2 ~
  omega^2 + 2 omega beta') and dropping the zeroth-order centrifugal term
  -m_b (a + b) omega^2 sum_k cos psi_k, which vanishes for n >= 2:

      M_x x'' + (B_x + B_a) x' + K_x x + B_a omega y
        + m_b b sum_k [ -sin psi_k beta_k'' - 2 omega cos psi_k beta_k'
                        + omega^2 sin psi_k beta_k ] = 0.

* Pylon y.  Likewise

      M_y y'' + (B_y + B_a) y' + K_y y - B_a omega x
        + m_b b sum_k [ cos psi_k beta_k'' - 2 omega sin psi_k beta_k'
                        - omega^2 cos psi_k beta_k ] = 0.

Hence M(t) is symmetric (x-beta_k entry -m_b b sin psi_k, y-beta_k entry
m_b b cos psi_k, diagonal M_x, M_y, I); C(t) and K(t) are not symmetric.  The
hand derivation was checked symbolically with sympy (full nonlinear
Lagrangian for n = 3, Jacobians at q = q' = q'' = 0, zeroth-order terms
identically zero), and ``tests/floquet/test_reference_floquet.py`` repeats that check.

Floquet analysis
----------------
State ``X = [q, q']``, ``X' = A(t) X`` with
``A = [[0, 1], [-M^{-1} K, -M^{-1} C]]``, period ``T = 2 pi / omega``.  The
monodromy matrix ``Phi(T)`` is obtained by integrating ``Phi' = A Phi``,
``Phi(0) = 1`` (all 2N columns at once, flattened) with DOP853.  Floquet
multipliers ``mu_j`` are its eigenvalues; growth rates are
``log|mu_j| / T`` (1/s).  A solution ``e^{i w t}`` of the constant-coefficient
complex theory has growth ``-Im w``.

Timing (2 CPU cores, rtol=1e-11, atol=1e-13, w_r = 1, worked-example rotor
A1=0.07, A2=0.22, A3=0.1 with light damping, omega = 1.0 and 1.5): one
``max_growth`` call takes about 30-40 ms for n = 3, 35-40 ms for n = 4 and
40-45 ms for n = 6 (median of 5).  The cost grows roughly like 1/omega (more
oscillations per revolution): about 0.1 s at omega = 0.3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

__all__ = [
    "BladeRotorSI",
    "system_matrices",
    "first_order_matrix",
    "monodromy",
    "floquet_multipliers",
    "floquet_growth_rates",
    "max_growth",
    "from_nondimensional",
]


@dataclass(frozen=True)
class BladeRotorSI:
    """Physical rotor on a pylon, SI units.

    n : number of equal, equally spaced blades (>= 2; the steady centrifugal
        forces on the hub are dropped, which needs n >= 2)
    m_x, m_y : pylon effective masses, blades EXCLUDED [kg]
    K_x, K_y : pylon stiffnesses [N/m]
    B_x, B_y : pylon dampers, fixed frame [N s/m]
    B_a : damper in the rotating shaft, on hub velocity relative to the
          rotating frame [N s/m]
    m_b : blade mass [kg]
    a : hinge offset from shaft [m]
    b : hinge to blade centre of mass [m]
    r : blade radius of gyration about its own centre of mass [m]
    K_beta : lag-hinge spring [N m/rad]
    B_beta : lag-hinge damper [N m s/rad]
    (K_beta and B_beta may also be length-n sequences, one value per blade:
    dissimilar blades, such as one damper inoperative)
    C1, C2 : dampers between blades k and k+1 / k+2 on their relative lag rate
          [N m s/rad]: a scalar (all equal) or a length-n sequence, entry k
          the damper of the pair (k, k+1) or (k, k+2); default none
    """

    n: int
    m_x: float
    m_y: float
    K_x: float
    K_y: float
    B_x: float
    B_y: float
    B_a: float
    m_b: float
    a: float
    b: float
    r: float
    K_beta: float
    B_beta: float
    C1: float = 0.0
    C2: float = 0.0

    def __post_init__(self):
        if int(self.n) != self.n or self.n < 2:
            raise ValueError(f"n must be an integer >= 2, got {self.n!r}")
        for name in ("m_x", "m_y", "K_x", "K_y", "B_x", "B_y", "B_a", "m_b",
                     "a", "b", "r", "K_beta", "B_beta", "C1", "C2"):
            if not np.all(np.isfinite(getattr(self, name))):
                raise ValueError(f"{name} must be finite")
        if self.m_b <= 0:
            raise ValueError("m_b must be > 0")
        if self.m_x + self.n * self.m_b <= 0 or self.m_y + self.n * self.m_b <= 0:
            raise ValueError("total pylon masses must be > 0")
        if self.b ** 2 + self.r ** 2 <= 0:
            raise ValueError("blade inertia about hinge must be > 0")

    @property
    def I(self) -> float:
        """Blade moment of inertia about the lag hinge, m_b (b^2 + r^2)."""
        return self.m_b * (self.b ** 2 + self.r ** 2)

    @property
    def M_x(self) -> float:
        return self.m_x + self.n * self.m_b

    @property
    def M_y(self) -> float:
        return self.m_y + self.n * self.m_b


def _check_omega(omega: float) -> float:
    omega = float(omega)
    if not (math.isfinite(omega) and omega > 0):
        raise ValueError(f"omega must be finite and > 0, got {omega!r}")
    return omega


def system_matrices(rotor: BladeRotorSI, omega: float, t: float):
    """Linearised M(t), C(t), K(t) in fixed coordinates, q = [x, y, beta_0..].

    M q'' + C q' + K q = 0; see the module docstring for the derivation.
    """
    n = rotor.n
    N = n + 2
    psi = omega * t + 2.0 * np.pi * np.arange(n) / n
    s, c = np.sin(psi), np.cos(psi)
    mbb = rotor.m_b * rotor.b
    I = rotor.I

    M = np.zeros((N, N))
    M[0, 0] = rotor.M_x
    M[1, 1] = rotor.M_y
    M[0, 2:] = M[2:, 0] = -mbb * s
    M[1, 2:] = M[2:, 1] = mbb * c
    M[2:, 2:] = I * np.eye(n)

    C = np.zeros((N, N))
    C[0, 0] = rotor.B_x + rotor.B_a
    C[1, 1] = rotor.B_y + rotor.B_a
    C[0, 2:] = -2.0 * mbb * omega * c
    C[1, 2:] = -2.0 * mbb * omega * s
    C[2:, 2:] = np.diag(np.broadcast_to(np.asarray(rotor.B_beta, float), (n,)))
    for step, coeffs in ((1, rotor.C1), (2, rotor.C2)):
        coeffs = np.broadcast_to(np.asarray(coeffs, float), (n,))
        for k in range(n):
            j = (k + step) % n
            C[2 + k, 2 + k] += coeffs[k]
            C[2 + j, 2 + j] += coeffs[k]
            C[2 + k, 2 + j] -= coeffs[k]
            C[2 + j, 2 + k] -= coeffs[k]

    K = np.zeros((N, N))
    K[0, 0] = rotor.K_x
    K[1, 1] = rotor.K_y
    K[0, 1] = rotor.B_a * omega
    K[1, 0] = -rotor.B_a * omega
    K[0, 2:] = mbb * omega ** 2 * s
    K[1, 2:] = -mbb * omega ** 2 * c
    K[2:, 2:] = np.diag(np.broadcast_to(rotor.K_beta + rotor.m_b * rotor.a * rotor.b * omega ** 2, (n,)))
    return M, C, K


def first_order_matrix(rotor: BladeRotorSI, omega: float, t: float) -> np.ndarray:
    """A(t) of the first-order system X' = A X, X = [q, q']."""
    M, C, K = system_matrices(rotor, omega, t)
    N = M.shape[0]
    MinvKC = np.linalg.solve(M, np.hstack((K, C)))
    A = np.zeros((2 * N, 2 * N))
    A[:N, N:] = np.eye(N)
    A[N:, :N] = -MinvKC[:, :N]
    A[N:, N:] = -MinvKC[:, N:]
    return A


def monodromy(rotor: BladeRotorSI, omega: float, rtol: float = 1e-11,
              atol: float = 1e-13) -> np.ndarray:
    """Monodromy matrix Phi(T), T = 2 pi / omega, of X' = A(t) X.

    All 2N columns are integrated together as one flattened matrix ODE with
    scipy's DOP853.
    """
    omega = _check_omega(omega)
    N = rotor.n + 2
    D = 2 * N
    T = 2.0 * np.pi / omega

    def rhs(t, phi_flat):
        return (first_order_matrix(rotor, omega, t) @ phi_flat.reshape(D, D)).ravel()

    sol = solve_ivp(rhs, (0.0, T), np.eye(D).ravel(), method="DOP853",
                    rtol=rtol, atol=atol, t_eval=[T])
    if not sol.success:  # pragma: no cover - defensive
        raise RuntimeError(f"monodromy integration failed: {sol.message}")
    return sol.y[:, -1].reshape(D, D)


def floquet_multipliers(rotor: BladeRotorSI, omega: float, **tol) -> np.ndarray:
    """Eigenvalues of the monodromy matrix (unsorted)."""
    return np.linalg.eigvals(monodromy(rotor, omega, **tol))


def floquet_growth_rates(rotor: BladeRotorSI, omega: float, **tol) -> np.ndarray:
    """Real parts of the Floquet exponents, log|mu_j| / T [1/s], descending.

    Positive means unstable.  ``tol`` (rtol, atol) is passed to monodromy().
    """
    omega = _check_omega(omega)
    T = 2.0 * np.pi / omega
    mu = floquet_multipliers(rotor, omega, **tol)
    return np.sort(np.log(np.abs(mu)) / T)[::-1]


def max_growth(rotor: BladeRotorSI, omega: float, **tol) -> float:
    """Largest Floquet growth rate [1/s] (> 0: unstable)."""
    return float(floquet_growth_rates(rotor, omega, **tol)[0])


def from_nondimensional(A1, A2, A3, s=1.0, mu=1.0, lambda_x=0.0, lambda_y=0.0,
                        lambda_beta=0.0, lambda_a=0.0, n=4, w_r=1.0) -> BladeRotorSI:
    """One concrete physical rotor with the given nondimensional parameters.

    Definitions (docs/theory.md): w_r = sqrt(K_x/M_x), M_x = m_x + n m_b,
    M_y = m_y + n m_b = mu M_x, I = m_b (b^2 + r^2), A1 = m_b a b / I,
    A2 = K_beta / (I w_r^2), A3 = n m_b^2 b^2 / (2 M_x I), s = K_y/K_x,
    lambda_x = B_x/(M_x w_r), lambda_y = B_y/(M_y w_r),
    lambda_beta = B_beta/(I w_r), lambda_a = B_a/(M_x w_r).

    Choice: m_b = 1, b = 1.  Then A3 = c / (1 + r^2) with c = n/(2 M_x).
    Feasibility (m_x > 0, m_y > 0, r^2 >= 0) needs A3 <= c < min(1, mu)/2;
    we take c midway between A3 and min(1, mu)/2, so M_x = n / (2 c) and
    r^2 = c / A3 - 1.  A3 = 0 is realised with b = 0, r = 1 (needs A1 = 0).
    Raises ValueError for infeasible input: A3 < 0 or A3 >= min(1, mu)/2,
    A1 < 0 (negative hinge offset), A2 < 0 (negative spring), s < 0,
    mu <= 0, w_r <= 0, non-finite values, n < 2.
    """
    vals = dict(A1=A1, A2=A2, A3=A3, s=s, mu=mu, lambda_x=lambda_x,
                lambda_y=lambda_y, lambda_beta=lambda_beta, lambda_a=lambda_a,
                w_r=w_r)
    for k, v in vals.items():
        if not math.isfinite(float(v)):
            raise ValueError(f"{k} must be finite, got {v!r}")
    if int(n) != n or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    n = int(n)
    if w_r <= 0:
        raise ValueError("w_r must be > 0")
    if mu <= 0:
        raise ValueError("mu must be > 0")
    if s < 0:
        raise ValueError("s must be >= 0")
    if A1 < 0:
        raise ValueError("A1 < 0 would need a negative hinge offset")
    if A2 < 0:
        raise ValueError("A2 < 0 would need a negative lag spring")
    cmax = 0.5 * min(1.0, mu)
    if A3 < 0 or A3 >= cmax:
        raise ValueError(
            f"A3 = {A3} infeasible: need 0 <= A3 < min(1, mu)/2 = {cmax} "
            "for r^2 >= 0 and positive pylon masses m_x, m_y")

    m_b = 1.0
    if A3 == 0:
        if A1 != 0:
            raise ValueError("A3 = 0 (b = 0) requires A1 = 0")
        b, r = 0.0, 1.0
        c = cmax / 2
    else:
        b = 1.0
        c = 0.5 * (A3 + cmax)
        r = math.sqrt(max(c / A3 - 1.0, 0.0))
    M_x = n * m_b / (2.0 * c)
    M_y = mu * M_x
    I = m_b * (b ** 2 + r ** 2)
    a = A1 * I / (m_b * b) if b != 0 else 0.0
    K_x = w_r ** 2 * M_x
    return BladeRotorSI(
        n=n,
        m_x=M_x - n * m_b,
        m_y=M_y - n * m_b,
        K_x=K_x,
        K_y=s * K_x,
        B_x=lambda_x * M_x * w_r,
        B_y=lambda_y * M_y * w_r,
        B_a=lambda_a * M_x * w_r,
        m_b=m_b,
        a=a,
        b=b,
        r=r,
        K_beta=A2 * I * w_r ** 2,
        B_beta=lambda_beta * I * w_r,
    )
