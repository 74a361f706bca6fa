"""Floquet exponents of an individual-blade rotor at one rotor speed.

Three methods give the same exponents (the tests check it):

``"rotating"``
    An isotropic pylon makes every coefficient constant in the frame rotating
    with the shaft, whatever the blades: a plain eigenproblem of the
    rotating-frame state matrix.  Chosen by ``"auto"`` when it applies.
``"monodromy"``
    Eigenvalues ``mu`` of the monodromy matrix (:mod:`coleman.floquet.monodromy`),
    ``lambda = log(mu) / T``.  Chosen by ``"auto"`` otherwise.
``"hill"``
    Hill's truncated infinite eigenproblem (:mod:`coleman.floquet.hill`).

At ``omega = 0`` the equations are constant in both frames and the
eigenvalues of the state matrix are returned.  Every method resolves the
frequency to the physical branch as described in
:mod:`coleman.floquet.branches`.

Conventions: a solution grows like ``e^{lambda t}``; ``Re lambda`` is the
growth rate, the same as ``-Im w`` of Coleman's ``e^{i w t}``
(eqs. 25-31), and ``Im lambda`` the frequency (``Re w``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .airframe_model import ModalBladedRotor
from .branches import mean_mass, resolve
from .model import BladedRotor

__all__ = ["FloquetExponents", "floquet_exponents", "METHODS"]

METHODS = ("auto", "rotating", "monodromy", "hill")


@dataclass(frozen=True)
class FloquetExponents:
    """Floquet exponents at one rotor speed.

    Attributes
    ----------
    omega : float
        Rotor speed [rad per time unit].
    exponents : ndarray of complex, (2N,)
        ``lambda_j`` on the physical branch, sorted by frequency.
    harmonic : ndarray of int
        Harmonic ``k*`` that carries most kinetic energy (relative to the
        principal value for the monodromy method, to the rotating frame for
        the rotating method: ``+-1`` is hub whirl seen in the fixed frame).
    energy_fraction : ndarray
        Share of the mode's kinetic energy in harmonic ``k*``.
    method : str
    """

    omega: float
    exponents: np.ndarray
    harmonic: np.ndarray
    energy_fraction: np.ndarray
    method: str

    @property
    def growth_rates(self) -> np.ndarray:
        """``Re lambda`` (= ``-Im w``); positive means unstable."""
        return self.exponents.real

    @property
    def frequencies(self) -> np.ndarray:
        """``Im lambda`` on the physical branch (= ``Re w``)."""
        return self.exponents.imag

    @property
    def damping_ratios(self) -> np.ndarray:
        """``zeta = -Re lambda / |lambda|`` (``nan`` for ``lambda = 0``)."""
        mag = np.abs(self.exponents)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(mag > 0, -self.exponents.real / mag, np.nan)

    @property
    def multipliers(self) -> np.ndarray:
        """Floquet multipliers ``exp(lambda T)``, ``T = 2 pi / omega`` (``nan`` at ``omega = 0``)."""
        if self.omega == 0:
            return np.full(self.exponents.shape, np.nan + 0j)
        return np.exp(self.exponents * 2 * math.pi / self.omega)

    @property
    def max_growth(self) -> float:
        """Largest growth rate."""
        return float(self.growth_rates.max())

    def to_dict(self) -> dict:
        """JSON-ready: speed, method and per-mode growth, frequency, damping ratio, harmonic, share."""
        return {
            "omega": self.omega,
            "method": self.method,
            "max_growth": self.max_growth,
            "modes": [
                {"growth": float(g), "frequency": float(f), "damping_ratio": None if math.isnan(z) else float(z),
                 "harmonic": int(k), "energy_fraction": None if math.isnan(e) else float(e)}
                for g, f, z, k, e in zip(self.growth_rates, self.frequencies, self.damping_ratios,
                                         self.harmonic, self.energy_fraction)
            ],
        }


def _first_order(M, C, K) -> np.ndarray:
    N = M.shape[-1]
    A = np.zeros((2 * N, 2 * N))
    A[:N, N:] = np.eye(N)
    A[N:, :N] = -np.linalg.solve(M, K)
    A[N:, N:] = -np.linalg.solve(M, C)
    return A


def _rotating(rotor: BladedRotor, omega: float):
    lam, vec = np.linalg.eig(_first_order(*rotor.rotating_matrices(omega)))
    N = rotor.dof
    q = vec[:N].T                                     # (2N modes, N)
    # fixed-frame harmonics: hub at k = +1 (X + iY) and k = -1 (X - iY), blades at k = 0
    c = np.zeros((len(lam), 3, N), dtype=complex)
    fwd = (q[:, 0] + 1j * q[:, 1]) / 2
    bwd = (q[:, 0] - 1j * q[:, 1]) / 2
    c[:, 2, 0], c[:, 2, 1] = fwd, -1j * fwd
    c[:, 0, 0], c[:, 0, 1] = bwd, 1j * bwd
    c[:, 1, 2:] = q[:, 2:]
    return resolve(lam, c, np.array([-1, 0, 1]), omega, mean_mass(rotor))


def _monodromy(rotor: BladedRotor, omega: float, steps: int | None):
    from .monodromy import monodromy

    P, hist = monodromy(rotor, omega, steps, history=True)
    mu, vec = np.linalg.eig(P)
    T = 2 * math.pi / omega
    # a mode that decays by more than 1e-300 per period underflows to mu = 0:
    # report the bound log(1e-300) / T for it (it is at least that damped)
    mu = mu.astype(complex)
    tiny = np.abs(mu) < 1e-300
    mu[tiny] = 1e-300
    lam = np.log(mu) / T
    n_t = hist.shape[0]
    tj = np.arange(n_t) * T / n_t
    N = rotor.dof
    X = np.moveaxis((hist[:, :N, :] @ vec), -1, 0)              # (modes, times, N)
    with np.errstate(over="ignore", invalid="ignore"):
        p = X * np.exp(-lam[:, None, None] * tj[None, :, None])
    c = np.fft.fft(p, axis=1) / n_t
    ks = np.fft.fftfreq(n_t, 1 / n_t)
    return resolve(lam, c, ks, omega, mean_mass(rotor))


def floquet_exponents(rotor: BladedRotor, omega: float, method: str = "auto", *,
                      steps: int | None = None, harmonics: int | None = None) -> FloquetExponents:
    """Floquet exponents of ``rotor`` at rotor speed ``omega``.

    Parameters
    ----------
    rotor : BladedRotor or ModalBladedRotor
        Blades on a pylon, or on an airframe given by its modes
        (:class:`~coleman.floquet.airframe_model.ModalBladedRotor`).
    omega : float
        Rotor speed >= 0 [rad per time unit of the rotor's parameters].
    method : {"auto", "rotating", "monodromy", "hill"}
        See the module docstring; ``"rotating"`` needs an isotropic pylon.
    steps : int, optional
        Magnus steps per period for ``"monodromy"``.
    harmonics : int, optional
        Truncation for ``"hill"``.

    Returns
    -------
    FloquetExponents
    """
    if not isinstance(rotor, (BladedRotor, ModalBladedRotor)):
        raise ParameterError("rotor", rotor, "must be a BladedRotor or a ModalBladedRotor")
    if method not in METHODS:
        raise ParameterError("method", method, f"must be one of {', '.join(METHODS)}")
    if isinstance(omega, bool) or not isinstance(omega, (int, float, np.integer, np.floating)) \
            or not math.isfinite(omega) or omega < 0:
        raise ParameterError("omega", omega, "must be a finite rotor speed >= 0")
    omega = float(omega)
    if method == "auto":
        method = "rotating" if rotor.isotropic else "monodromy"
    if omega == 0:
        lam = np.linalg.eigvals(_first_order(*(m[0] for m in rotor.fixed_matrices(np.zeros(1), 0.0))))
        exps, k, frac = lam, np.zeros(len(lam), int), np.ones(len(lam))
        method = "constant"
    elif method == "rotating":
        exps, k, frac = _rotating(rotor, omega)
    elif method == "monodromy":
        exps, k, frac = _monodromy(rotor, omega, steps)
    else:
        from .hill import DEFAULT_HARMONICS, hill_exponents

        exps, k, frac = hill_exponents(rotor, omega, DEFAULT_HARMONICS if harmonics is None else harmonics)
    order = np.lexsort((exps.real, exps.imag))
    return FloquetExponents(omega, exps[order], np.asarray(k)[order], np.asarray(frac)[order], method)
