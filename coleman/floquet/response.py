"""The steady (periodic) response of a hinged-blade rotor to its imbalance at one rotor speed.

docs/theory.md, "Imbalance response", eqs. R4-R9.  The forced linear equations (eq. R4)

    M(t) q'' + C(t) q' + K(t) q = Re(f e^{i omega t}),   f = [F, -i F, 0, ..., 0],

``q = [x, y, beta_0, ..., beta_{n-1}]``, ``F`` of :func:`~coleman.floquet.imbalance.imbalance_force`,
have one ``T``-periodic solution (``T = 2 pi / omega``) wherever the rotor is stable.  Four methods
give it, each as the Fourier coefficients ``c_m`` of ``q(t) = sum_m c_m e^{i m omega t}``:

``"rotating"`` (isotropic pylon, any blades; eq. R6)
    In the frame turning with the shaft the coefficients are constant and the force is the
    constant ``F``: the response is a static deflection there, one real linear solve, exact.
``"multiblade"`` (equal, equally spaced blades, ``n >= 3``, any pylon; eq. R7)
    The hub and the cyclic lag coordinates ``beta_1c, beta_1s`` obey time-invariant equations in
    the fixed frame, taken from :meth:`BladedRotor.fixed_matrices` by the multiblade projection;
    one complex ``4 x 4`` solve at ``e^{i omega t}``, exact.  The hub moves at 1/rev only (an
    ellipse), the blades at 0 and 2/rev.
``"hill"`` (any rotor; eq. R8)
    Harmonic balance on the Fourier coefficients of ``M, C, K`` (which hold harmonics 0 and +-1
    only), truncated at ``|m| <= H``; ``H`` is doubled from 4 until two truncations agree to
    :data:`HILL_RTOL` relative to the largest coefficient (the estimate is kept as
    ``truncation``).  Exact to that tolerance.
``"monodromy"`` (any rotor; eq. R9)
    The forcing is the output of the oscillator ``c' = -omega s``, ``s' = omega c``; with it the
    forced equations are a homogeneous linear system of ``2 N + 2`` states, whose monodromy matrix
    (the sixth-order Magnus integrator of :mod:`coleman.floquet.monodromy`) holds
    ``[[Phi, p], [0, 1]]``.  The periodic state is ``(1 - Phi) X_0 = p``; its samples at the
    integrator's steps give the harmonics by the FFT.  Exact to the integrator (~1e-12).

``"auto"`` takes ``"rotating"`` on an isotropic pylon, ``"multiblade"`` for equal blades, and
``"hill"`` otherwise.  The tests check every pair that applies to the same rotor, and all of them
against a long time simulation of the independent model in ``tests/reference/``.

Any consistent units (SI in the docs); speeds in rad per time unit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ColemanError, ParameterError, check_real
from .imbalance import HubImbalance, imbalance_force
from .model import BladedRotor

__all__ = ["SteadyResponse", "steady_response", "multiblade_matrices", "equal_blades", "choose_method",
           "RESPONSE_METHODS",
           "HILL_RTOL", "MAX_HARMONICS"]

RESPONSE_METHODS = ("auto", "rotating", "multiblade", "hill", "monodromy")
"""The methods of :func:`steady_response` (module docstring)."""
HILL_RTOL = 1e-12
"""Agreement of two harmonic-balance truncations (relative to the largest coefficient) that ends the doubling."""
MAX_HARMONICS = 64
"""Largest harmonic-balance truncation ``H``."""
_KEEP = 12          # harmonics kept from the monodromy method's FFT (the rest are below rounding)


@dataclass(frozen=True)
class SteadyResponse:
    """The periodic response to the imbalance at one rotor speed (docs/theory.md, eqs. R4-R10).

    Attributes
    ----------
    rotor : BladedRotor
    omega : float
        Rotor speed [rad per time unit].
    force : complex
        ``F`` of the hub force ``Q_x + i Q_y = F e^{i omega t}`` (eq. R4).
    harmonics : ndarray of complex, shape (2 H + 1, 2 + n)
        ``c_m`` for ``m = -H .. H`` (row ``m + H``) of ``q(t) = sum_m c_m e^{i m omega t}``,
        ``q = [x, y, beta_0, ...]``; ``c_{-m} = conj(c_m)``.
    method : str
    truncation : float or None
        The harmonic-balance estimate of the relative truncation error (``"hill"`` only).
    """

    rotor: BladedRotor
    omega: float
    force: complex
    harmonics: np.ndarray
    method: str
    truncation: float | None = None

    @property
    def order(self) -> int:
        """The highest harmonic held, ``H``."""
        return (self.harmonics.shape[0] - 1) // 2

    def coefficient(self, m: int) -> np.ndarray:
        """``c_m`` (zeros beyond ``H``).

        Parameters
        ----------
        m : int
            Harmonic.
        """
        H = self.order
        return self.harmonics[m + H] if abs(m) <= H else np.zeros(self.harmonics.shape[1], dtype=complex)

    # ------------------------------------------------------------------ hub
    @property
    def hub_whirl(self) -> tuple[complex, complex]:
        """``(z_+, z_-)``: the hub's 1/rev motion ``x + i y = z_+ e^{i omega t} + z_- e^{-i omega t}``
        (forward and backward circular whirls, eq. R10)."""
        c1, cm1 = self.coefficient(1), self.coefficient(-1)
        return complex(c1[0] + 1j * c1[1]), complex(cm1[0] + 1j * cm1[1])

    @property
    def amplitude(self) -> float:
        """Semi-major axis ``|z_+| + |z_-|`` of the hub's 1/rev ellipse (eq. R10)."""
        zp, zm = self.hub_whirl
        return abs(zp) + abs(zm)

    @property
    def semi_minor(self) -> float:
        """Semi-minor axis ``||z_+| - |z_-||`` of the hub's 1/rev ellipse."""
        zp, zm = self.hub_whirl
        return abs(abs(zp) - abs(zm))

    def phase(self, direction: str = "x") -> float:
        """Phase lag [deg, in ``[0, 360)``] of the hub's 1/rev ``direction`` motion behind the force's component.

        ``x = Re(X e^{i omega t})`` behind ``Q_x = Re(F e^{i omega t})``, or ``y`` behind
        ``Q_y = Re(-i F e^{i omega t})``; 90 deg at the resonance of a rigid rotor on an isotropic
        pylon.

        Parameters
        ----------
        direction : {"x", "y"}
        """
        if direction not in ("x", "y"):
            raise ParameterError("direction", direction, "must be 'x' or 'y'")
        j = 0 if direction == "x" else 1
        f = self.force if j == 0 else -1j * self.force
        return float(np.mod(np.degrees(np.angle(f) - np.angle(self.coefficient(1)[j])), 360.0))

    @property
    def hub_harmonics(self) -> np.ndarray:
        """Semi-major axis of the hub's orbit at each harmonic ``m = 0 .. H`` (``m = 0``: a static offset)."""
        z = self.harmonics[:, 0] + 1j * self.harmonics[:, 1]
        H = self.order
        out = np.abs(z[H:]) + np.abs(z[H::-1])
        out[0] = abs(z[H])
        return out

    @property
    def hub_max(self) -> float:
        """``max_t |x + i y|``: the largest hub displacement over the period, all harmonics (Brent-polished)."""
        return _trig_max(self.harmonics[:, 0] + 1j * self.harmonics[:, 1])

    # ---------------------------------------------------------------- blades
    @property
    def cyclic_lag(self) -> tuple[complex, complex]:
        """``(B_1c, B_1s)``: the 1/rev cyclic lag ``beta_1c = Re(B_1c e^{i omega t})``, likewise ``beta_1s``.

        ``beta_1c = (2/n) sum_k beta_k cos psi_k``, ``beta_1s = (2/n) sum_k beta_k sin psi_k``
        (the blades' actual azimuths ``psi_k``), as :attr:`Simulation.multiblade
        <coleman.floquet.simulation.Simulation.multiblade>`.
        """
        n = self.rotor.n
        phi = np.array([b.azimuth for b in self.rotor.blades])
        e = np.exp(1j * phi)
        c0, c2 = self.coefficient(0)[2:], self.coefficient(2)[2:]
        # harmonic 1 of beta_k cos psi_k and beta_k sin psi_k
        cos1 = np.sum(c0 * e + c2 / e) / 2
        sin1 = np.sum(c0 * e - c2 / e) / 2j
        return complex(2 * (2 / n) * cos1), complex(2 * (2 / n) * sin1)

    @property
    def cyclic_lag_amplitude(self) -> float:
        """Semi-major axis [rad] of the 1/rev ellipse of ``(beta_1c, beta_1s)``."""
        c, s = self.cyclic_lag
        return abs(c + 1j * s) / 2 + abs(np.conj(c) + 1j * np.conj(s)) / 2

    @property
    def lag_max(self) -> np.ndarray:
        """``max_t |beta_k(t)|`` [rad] of each blade, all harmonics (Brent-polished)."""
        return np.array([_trig_max(self.harmonics[:, 2 + k]) for k in range(self.rotor.n)])

    @property
    def lag_harmonics(self) -> np.ndarray:
        """Amplitude of each blade's lag at harmonic ``m = 0 .. H`` [rad], shape ``(H + 1, n)``
        (``|c_0|``, then ``2 |c_m|``)."""
        H = self.order
        out = 2 * np.abs(self.harmonics[H:, 2:])
        out[0] /= 2
        return out

    def q(self, t) -> np.ndarray:
        """``q(t)`` (real), shape ``t.shape + (2 + n,)``.

        Parameters
        ----------
        t : array_like
            Times.
        """
        t = np.asarray(t, dtype=float)
        m = np.arange(-self.order, self.order + 1)
        e = np.exp(1j * self.omega * t[..., None] * m)
        return (e @ self.harmonics).real

    def state(self, t: float = 0.0) -> np.ndarray:
        """The state ``[q, q']`` at time ``t`` (an initial state of :func:`~coleman.floquet.simulate.simulate`).

        Parameters
        ----------
        t : float
            Time.
        """
        m = np.arange(-self.order, self.order + 1)
        e = np.exp(1j * self.omega * t * m)
        return np.concatenate([(e @ self.harmonics).real, ((1j * m * self.omega * e) @ self.harmonics).real])

    def to_dict(self, w_r: float | None = None, length_unit: str = "m") -> dict:
        """JSON form: the speed point, the hub ellipse, phases, harmonic content and lag angles.

        Parameters
        ----------
        w_r : float, optional
            Reference frequency for the speed point (default the rotor's).
        length_unit : str
            The unit of the rotor's lengths, written with them.
        """
        from ..core.results import speed_record

        w_r = self.rotor.reference_frequency if w_r is None else w_r
        zp, zm = self.hub_whirl
        hh = self.hub_harmonics
        top = max(float(hh.max()), 1e-300)
        return {"speed": speed_record(self.omega / w_r, w_r), "method": self.method,
                "amplitude": {"value": self.amplitude, "unit": length_unit},
                "semi_minor": {"value": self.semi_minor, "unit": length_unit},
                "forward_whirl": {"value": abs(zp), "unit": length_unit},
                "backward_whirl": {"value": abs(zm), "unit": length_unit},
                "phase_x": {"value": self.phase("x"), "unit": "deg"},
                "phase_y": {"value": self.phase("y"), "unit": "deg"},
                "hub_max": {"value": self.hub_max, "unit": length_unit},
                "hub_harmonics": [{"harmonic": m, "value": float(v), "unit": length_unit}
                                  for m, v in enumerate(hh) if v > 1e-12 * top],
                "cyclic_lag": {"value": math.degrees(self.cyclic_lag_amplitude), "unit": "deg"},
                "lag_max": [{"blade": k, "value": math.degrees(v), "unit": "deg"}
                            for k, v in enumerate(self.lag_max)],
                "truncation": self.truncation}


def _trig_max(c: np.ndarray) -> float:
    """``max_theta |sum_m c_m e^{i m theta}|`` (rows ``m = -H .. H``): the best of ``32 (H + 1)`` samples
    polished by bounded Brent maximisation between its neighbours."""
    from scipy.optimize import minimize_scalar

    H = (len(c) - 1) // 2
    m = np.arange(-H, H + 1)
    f = lambda th: float(abs(np.exp(1j * m * th) @ c))  # noqa: E731
    K = 32 * (H + 1)
    th = 2 * math.pi * np.arange(K) / K
    vals = np.abs(np.exp(1j * np.outer(th, m)) @ c)
    j = int(np.argmax(vals))
    h = 2 * math.pi / K
    res = minimize_scalar(lambda x: -f(x), bounds=(th[j] - h, th[j] + h), method="bounded",
                          options={"xatol": 1e-12})
    return max(float(vals[j]), -float(res.fun))


# ---------------------------------------------------------------- methods
def equal_blades(rotor: BladedRotor) -> bool:
    """Blades equal and equally spaced, equal inter-blade dampers: the multiblade equations are time-invariant.

    Parameters
    ----------
    rotor : BladedRotor
    """
    b0 = rotor.blades[0]
    n = rotor.n
    same = all(b.args == b0.args for b in rotor.blades)
    spaced = all(abs(math.remainder(b.azimuth - b0.azimuth - 2 * math.pi * k / n, 2 * math.pi)) < 1e-12
                 for k, b in enumerate(rotor.blades))
    dampers = all(len(set(getattr(rotor, f))) <= 1 for f in ("interblade_dampers", "interblade2_dampers"))
    return same and spaced and dampers


def choose_method(rotor: BladedRotor, method: str = "auto") -> str:
    """The method ``"auto"`` stands for, or ``method`` itself if it applies to ``rotor`` (module docstring).

    Parameters
    ----------
    rotor : BladedRotor
    method : str
        One of :data:`RESPONSE_METHODS`.

    Raises
    ------
    ParameterError
        Naming ``method`` when it is unknown or does not apply.
    """
    if method not in RESPONSE_METHODS:
        raise ParameterError("method", method, f"must be one of {', '.join(RESPONSE_METHODS)}")
    equal = rotor.n >= 3 and equal_blades(rotor)
    if method == "auto":
        return "rotating" if rotor.isotropic else "multiblade" if equal else "hill"
    if method == "rotating" and not rotor.isotropic:
        raise ParameterError("method", method, "needs an isotropic pylon (equal mass, stiffness and damping in x, y)")
    if method == "multiblade" and not equal:
        raise ParameterError("method", method, "needs three or more equal, equally spaced blades")
    return method


def _force_vector(rotor: BladedRotor, F: complex) -> np.ndarray:
    f = np.zeros(rotor.dof, dtype=complex)
    f[0], f[1] = F, -1j * F
    return f


def _hub_harmonics(N: int, Z: complex, H: int = 2) -> np.ndarray:
    """Harmonics of a forward circular hub whirl ``x + i y = Z e^{i omega t}`` (zeros elsewhere)."""
    c = np.zeros((2 * H + 1, N), dtype=complex)
    c[H + 1, 0], c[H - 1, 0] = Z / 2, np.conj(Z) / 2
    c[H + 1, 1], c[H - 1, 1] = -1j * Z / 2, 1j * np.conj(Z) / 2
    return c


def _rotating(rotor: BladedRotor, omega: float, F: complex) -> np.ndarray:
    """Eq. R6: ``K_rot p = [Re F, Im F, 0, ...]`` in the rotating frame; ``p`` is static there."""
    _, _, K = rotor.rotating_matrices(omega)
    rhs = np.zeros(rotor.dof)
    rhs[0], rhs[1] = F.real, F.imag
    p = np.linalg.solve(K, rhs)
    c = _hub_harmonics(rotor.dof, complex(p[0] + 1j * p[1]))
    c[2, 2:] = p[2:]
    return c


def multiblade_matrices(rotor: BladedRotor, omega: float, t: float = 0.0) -> tuple[np.ndarray, ...]:
    """Eq. R7: ``M, C, K`` (4 x 4) of the hub and cyclic lag ``[x, y, beta_1c, beta_1s]``, fixed frame.

    The multiblade projection of :meth:`BladedRotor.fixed_matrices` at time ``t``: with
    ``beta_k = beta_1c cos psi_k + beta_1s sin psi_k`` (``q = T p``) and the rows summed by
    ``L = [1, 1, (2/n) cos psi_k, (2/n) sin psi_k]``, ``M~ = L M T``, ``C~ = L (2 M T' + C T)`` and
    ``K~ = L (M T'' + C T' + K T)``; constant for equal blades, ``n >= 3``.

    Parameters
    ----------
    rotor : BladedRotor
        Equal, equally spaced blades, ``n >= 3``.
    omega : float
        Rotor speed.
    t : float
        The time at which the projection is taken (any: the result does not depend on it).
    """
    n, N = rotor.n, rotor.dof
    M, C, K = rotor.fixed_matrices(t, omega)
    psi = omega * t + np.array([b.azimuth for b in rotor.blades])
    cs, sn = np.cos(psi), np.sin(psi)
    T0, T1, T2 = (np.zeros((N, 4)) for _ in range(3))
    T0[0, 0] = T0[1, 1] = 1.0
    T0[2:, 2], T0[2:, 3] = cs, sn
    T1[2:, 2], T1[2:, 3] = -omega * sn, omega * cs
    T2[2:, 2], T2[2:, 3] = -omega**2 * cs, -omega**2 * sn
    L = np.zeros((4, N))
    L[0, 0] = L[1, 1] = 1.0
    L[2, 2:], L[3, 2:] = 2 / n * cs, 2 / n * sn
    return L @ M @ T0, L @ (2 * M @ T1 + C @ T0), L @ (M @ T2 + C @ T1 + K @ T0)


def _multiblade(rotor: BladedRotor, omega: float, F: complex) -> np.ndarray:
    """Eq. R7: one complex solve ``(-omega^2 M~ + i omega C~ + K~) P = [F, -i F, 0, 0]``."""
    Mt, Ct, Kt = multiblade_matrices(rotor, omega)
    P = np.linalg.solve(-omega**2 * Mt + 1j * omega * Ct + Kt, np.array([F, -1j * F, 0, 0]))
    N, H = rotor.dof, 2
    c = np.zeros((2 * H + 1, N), dtype=complex)
    c[H + 1, :2], c[H - 1, :2] = P[:2] / 2, np.conj(P[:2]) / 2
    # beta_k = Re(B_c e^{i w t}) cos psi_k + Re(B_s e^{i w t}) sin psi_k, psi_k = w t + phi_k
    e = np.exp(1j * np.array([b.azimuth for b in rotor.blades]))
    Bc, Bs = P[2], P[3]
    c[H + 2, 2:] = (Bc / 2 + Bs / 2j) * e / 2
    c[H, 2:] = ((np.conj(Bc) / 2 + np.conj(Bs) / 2j) * e + (Bc / 2 - Bs / 2j) / e) / 2
    c[H, 2:] = c[H, 2:].real  # real signal: the static part is real (its imaginary part is rounding)
    c[H - 2, 2:] = np.conj(c[H + 2, 2:])
    return c


def _fourier(rotor: BladedRotor, omega: float) -> tuple[np.ndarray, ...]:
    """``(M_k, C_k, K_k)`` for ``k = -1, 0, 1`` (stacked on the first axis): the coefficients hold only these."""
    from .simulate import _harmonic_matrices

    X0, X1, X2 = _harmonic_matrices(rotor, omega)
    return tuple(np.stack([(X1[i] + 1j * X2[i]) / 2, X0[i].astype(complex), (X1[i] - 1j * X2[i]) / 2])
                 for i in range(3))


def _hill_solve(Mk, Ck, Kk, omega: float, f: np.ndarray, H: int) -> np.ndarray:
    """Eq. R8 truncated at ``|m| <= H``: ``sum_m (-m^2 w^2 M_{j-m} + i m w C_{j-m} + K_{j-m}) c_m = f_j``."""
    N = f.size
    size = N * (2 * H + 1)
    A = np.zeros((size, size), dtype=complex)
    ms = np.arange(-H, H + 1)
    for j, nj in enumerate(ms):
        for d in (-1, 0, 1):
            i = j - d          # column of harmonic m = n - d
            if 0 <= i < ms.size:
                m = ms[i]
                A[j * N:(j + 1) * N, i * N:(i + 1) * N] = (-(m * omega) ** 2 * Mk[d + 1] + 1j * m * omega * Ck[d + 1]
                                                           + Kk[d + 1])
    rhs = np.zeros(size, dtype=complex)
    rhs[(H + 1) * N:(H + 2) * N] = f / 2
    rhs[(H - 1) * N:H * N] = np.conj(f) / 2
    # block tridiagonal: a banded LU with partial pivoting (LAPACK gbsv), O(H N^3) and unthreaded
    from scipy.linalg import solve_banded

    band = 2 * N - 1
    i, j = np.nonzero(np.abs(np.subtract.outer(np.arange(size), np.arange(size))) <= band)
    ab = np.zeros((2 * band + 1, size), dtype=complex)
    ab[band + i - j, j] = A[i, j]
    return solve_banded((band, band), ab, rhs).reshape(2 * H + 1, N)


def _hill(rotor: BladedRotor, omega: float, F: complex) -> tuple[np.ndarray, float]:
    Mk, Ck, Kk = _fourier(rotor, omega)
    f = _force_vector(rotor, F)
    H = 4
    prev = _hill_solve(Mk, Ck, Kk, omega, f, H)
    while True:
        H2 = 2 * H
        c = _hill_solve(Mk, Ck, Kk, omega, f, H2)
        scale = max(float(np.abs(c).max()), 1e-300)
        err = float(np.abs(c[H2 - H:H2 + H + 1] - prev).max()) / scale
        if err <= HILL_RTOL or H2 >= MAX_HARMONICS:
            if err > 1e3 * HILL_RTOL:
                raise ColemanError(f"harmonic balance did not converge at omega = {omega:.6g} (truncation "
                                   f"H = {H2}: change {err:.2g}); use method='monodromy'")
            return c, err
        H, prev = H2, c


def _monodromy(rotor: BladedRotor, omega: float, F: complex) -> np.ndarray:
    """Eq. R9: the augmented system's monodromy, ``(1 - Phi) X_0 = p``, the period sampled and FFT'd."""
    from .monodromy import _solve_mass, default_steps, state_matrix, step_maps

    N = rotor.dof
    f = _force_vector(rotor, F)
    Fm = np.stack([f.real, -f.imag], axis=-1)            # f(t) = Re(f) cos(w t) - Im(f) sin(w t)

    def state(t):
        A = state_matrix(rotor, t, omega)
        M = rotor.fixed_matrices(t, omega)[0]
        out = np.zeros(A.shape[:-2] + (2 * N + 2, 2 * N + 2))
        out[..., :2 * N, :2 * N] = A
        out[..., N:2 * N, 2 * N:] = _solve_mass(M, np.broadcast_to(Fm, M.shape[:-2] + (N, 2)), 2)
        out[..., 2 * N, 2 * N + 1] = -omega
        out[..., 2 * N + 1, 2 * N] = omega
        return out

    steps = max(default_steps(rotor, omega), 4 * _KEEP + 4)
    E = step_maps(rotor, omega, steps, state=state)
    P = np.eye(2 * N + 2)
    hist = np.empty_like(E)
    for j, Ej in enumerate(E):
        hist[j] = P
        P = Ej @ P
    Phi, p = P[:2 * N, :2 * N], P[:2 * N, 2 * N]
    X0 = np.linalg.solve(np.eye(2 * N) - Phi, p)
    Y = hist[:, :2 * N, :2 * N] @ X0 + hist[:, :2 * N, 2 * N]          # states at t_j = j T / steps
    ck = np.fft.fft(Y[:, :N], axis=0) / steps
    H = _KEEP
    return np.concatenate([ck[-H:], ck[:H + 1]])


def steady_response(rotor: BladedRotor, omega: float, hub: HubImbalance | None = None,
                    method: str = "auto") -> SteadyResponse:
    """The periodic response of ``rotor`` at ``omega`` to its imbalance (eqs. R4-R9).

    Parameters
    ----------
    rotor : BladedRotor
        On a pylon; unequal blades make their own imbalance (eq. R3).
    omega : float
        Rotor speed > 0 [rad per time unit].  The rotor must be stable there (a self-excited rotor
        has no steady response: the caller checks, see
        :func:`~coleman.floquet.response_sweep.imbalance_response`).
    hub : HubImbalance, optional
        A hub imbalance (eq. R1).
    method : {"auto", "rotating", "multiblade", "hill", "monodromy"}
        See the module docstring.

    Returns
    -------
    SteadyResponse

    Examples
    --------
    >>> from coleman.floquet import BladedRotor
    >>> from coleman.floquet.imbalance import HubImbalance
    >>> r = BladedRotor.nondimensional(0.07, 0.22, 0.1, lambda_x=0.1, lambda_y=0.1, lambda_beta=0.1)
    >>> round(steady_response(r, 0.5, HubImbalance(1e-3)).amplitude, 6)
    0.000345
    """
    if not isinstance(rotor, BladedRotor):
        raise ParameterError("rotor", rotor, "must be a BladedRotor (a rotor on a pylon)")
    omega = check_real("omega", omega, positive=True)
    if hub is not None and not isinstance(hub, HubImbalance):
        raise ParameterError("hub", hub, "must be a HubImbalance or None")
    method = choose_method(rotor, method)
    F = imbalance_force(rotor, omega, hub)
    if F == 0:
        raise ParameterError("hub", hub, "no imbalance: give a hub imbalance or make the blades unequal")
    truncation = None
    if method == "rotating":
        c = _rotating(rotor, omega, F)
    elif method == "multiblade":
        c = _multiblade(rotor, omega, F)
    elif method == "hill":
        c, truncation = _hill(rotor, omega, F)
    else:
        c = _monodromy(rotor, omega, F)
    if not np.all(np.isfinite(c)):
        raise ColemanError(f"no steady response at omega = {omega:.6g}: the forced equations are singular there")
    return SteadyResponse(rotor, omega, complex(F), c, method, truncation)
