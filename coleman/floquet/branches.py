"""Resolve the frequency of a Floquet exponent to its physical branch.

A Floquet solution is ``X(t) = e^{lambda t} p(t)`` with ``p`` periodic of
period ``T = 2 pi / omega``, so ``lambda`` is defined only up to
``i k omega`` (``e^{lambda T}`` is what the monodromy matrix gives).  Writing
``p(t) = sum_k c_k e^{i k omega t}``, harmonic ``k`` of the solution
oscillates at ``Im lambda + k omega``.  We give the exponent the frequency of
the harmonic that carries the most **kinetic energy**::

    E_k = |lambda + i k omega|^2  c_k^H  M_bar  c_k ,

where ``c_k`` holds the displacement amplitudes ``[x, y, beta_0, ...]`` of
harmonic ``k`` and ``M_bar`` is the period-averaged mass matrix of the fixed
frame (``diag(M_x, M_y, I_0, ...)``: the blade-hub coupling terms average to
zero).  Hence a hub-dominated mode is reported at the whirl frequency seen in
the fixed frame (Coleman's ``w_f``), and a blade-dominated mode at the lag
frequency seen on the blade (``w_f - omega`` for the cyclic modes, eq. 33).
:attr:`FloquetExponents.energy_fraction` reports the share of the chosen
harmonic, so an ambiguous assignment (two harmonics of similar energy) is
visible.
"""

from __future__ import annotations

import numpy as np

from .model import BladedRotor

__all__ = ["mean_mass", "resolve"]


def mean_mass(rotor: BladedRotor) -> np.ndarray:
    """Period-averaged fixed-frame mass matrix ``diag(M_x, M_y, I_0, ..., I_{n-1})``.

    A rotor whose hub coordinates are not ``x, y`` (airframe modes,
    :class:`~coleman.floquet.airframe_model.ModalBladedRotor`) provides its own
    as ``rotor.mean_mass()``.
    """
    if hasattr(rotor, "mean_mass"):
        return rotor.mean_mass()
    return np.diag([rotor.total_mass_x, rotor.total_mass_y, *(b.inertia for b in rotor.blades)])


def resolve(lam: np.ndarray, coeffs: np.ndarray, ks: np.ndarray, omega: float,
            mbar: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pick the most energetic harmonic of each mode.

    Parameters
    ----------
    lam : ndarray (m,)
        Exponents on any branch.
    coeffs : ndarray (m, H, N)
        Displacement amplitudes ``c_k`` of each mode's periodic part, for the
        harmonics ``ks``.
    ks : ndarray (H,)
        Harmonic indices.
    omega : float
    mbar : ndarray (N, N)

    Returns
    -------
    exponents : ndarray (m,)
        ``lam + i k* omega``.
    harmonic : ndarray (m,) of int
        ``k*``.
    fraction : ndarray (m,)
        ``E_{k*} / sum_k E_k`` (1 for an unambiguous mode; ``nan`` for a mode
        so heavily damped that its periodic part overflows, left on the
        principal branch).
    """
    s = lam[:, None] + 1j * ks[None, :] * omega
    with np.errstate(over="ignore", invalid="ignore"):
        quad = np.einsum("mki,ij,mkj->mk", coeffs.conj(), mbar, coeffs).real
        energy = np.abs(s) ** 2 * np.maximum(quad, 0.0)
        total = energy.sum(axis=1)
    # nothing moves (lambda = 0, only k = 0), or the periodic part overflowed
    # (a mode damped by more than ~e^-700 per period): keep the principal branch
    unresolved = ~np.isfinite(total) | (total <= 0)
    zero = int(np.argmin(np.abs(ks)))
    best = np.where(unresolved, zero, np.argmax(np.where(np.isfinite(energy), energy, -1.0), axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(unresolved, np.where(total <= 0, 1.0, np.nan),
                        energy[np.arange(len(lam)), best] / np.where(unresolved, 1.0, total))
    k = ks[best]
    return lam + 1j * k * omega, k.astype(int), frac
