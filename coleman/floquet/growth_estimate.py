"""Growth rates from simulated (or measured) signals: a stroboscopic matrix-pencil (Prony) fit.

A solution of the periodic equations is a sum of Floquet modes
``e^{lambda_j t} p_j(t)`` with ``p_j`` of period ``T = 2 pi / omega``.
Sampled once per revolution, ``t_k = t_0 + k T``, the periodic parts are
frozen and every signal becomes a sum of geometric sequences

    y(t_k) = sum_j c_j mu_j^k,   mu_j = e^{lambda_j T}  (the Floquet multipliers),

exactly what Prony's method (and the logarithmic decrement, its one-mode
case: ``delta = ln(y_k / y_{k+1}) = -Re(lambda) T``) fits.  The fit here is
the matrix-pencil form of Prony's method on several channels at once: the
samples of the hub displacement ``x, y`` and of the multiblade lag
coordinates (:attr:`Simulation.multiblade`), each scaled to unit RMS, are
stacked with ``L`` delays into Hankel columns ``z_k``; the truncated SVD of
``[z_0 .. z_{m-1}]`` (singular values below ``rank_tol`` times the largest
dropped: modes that have decayed into the integration error) gives the
reduced shift operator whose eigenvalues estimate ``mu_j``.  Then
``Re lambda_j = ln|mu_j| / T``.  The frequency is known only modulo
``omega`` from once-per-revolution samples (the branch ambiguity of
:mod:`coleman.floquet.branches`), so only growth rates are reported.

Nothing in this fit uses the rotor's matrices: it is independent of the
monodromy and Hill computations it is compared with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["GrowthEstimate", "estimate_growth"]


@dataclass(frozen=True)
class GrowthEstimate:
    """Growth rates fitted to once-per-revolution samples.

    Attributes
    ----------
    multipliers : ndarray of complex
        Estimated Floquet multipliers ``mu_j``, largest modulus first.
    period : float
        ``T``, the sampling interval (one revolution).
    samples : int
        Once-per-revolution samples used.
    rank : int
        Number of modes the signals resolve (SVD rank).
    channels : tuple of str
    residual : float
        Relative RMS misfit of the one-step prediction ``z_{k+1} = A z_k``.
    """

    multipliers: np.ndarray
    period: float
    samples: int
    rank: int
    channels: tuple[str, ...]
    residual: float

    @property
    def growth_rates(self) -> np.ndarray:
        """``ln|mu_j| / T`` (= ``Re lambda_j``), largest first."""
        return np.log(np.abs(self.multipliers)) / self.period

    @property
    def max_growth(self) -> float:
        """Largest growth rate (of the least damped or most unstable mode)."""
        return float(self.growth_rates[0])

    @property
    def log_decrement(self) -> float:
        """Logarithmic decrement per revolution of that mode, ``-max_growth T``."""
        return -self.max_growth * self.period

    def to_dict(self) -> dict:
        """JSON-ready summary."""
        return {"max_growth": self.max_growth, "log_decrement_per_rev": self.log_decrement,
                "growth_rates": self.growth_rates.tolist(), "samples": self.samples, "rank": self.rank,
                "channels": list(self.channels), "residual": self.residual, "period": self.period}


def _channels(sim, names) -> dict[str, np.ndarray]:
    avail = {"x": sim.q[:, 0], "y": sim.q[:, 1], **sim.multiblade}
    avail.update({f"beta{k}": sim.q[:, 2 + k] for k in range(sim.rotor.n)})
    if names == "multiblade":
        names = ["x", "y", *sim.multiblade]
    elif names == "hub":
        names = ["x", "y"]
    elif isinstance(names, str):
        names = [names]
    names = list(names)
    bad = [c for c in names if c not in avail]
    if bad or not names:
        raise ParameterError("channels", bad[0] if bad else names, f"choose from {', '.join(avail)}")
    return {c: avail[c] for c in names}


def estimate_growth(sim, *, skip_revolutions: float = 0.0, channels="multiblade", rank_tol: float = 1e-7,
                    delays: int | None = None) -> GrowthEstimate:
    """Floquet growth rates from a simulation's once-per-revolution samples (matrix pencil).

    Parameters
    ----------
    sim : Simulation
        From :func:`coleman.floquet.simulate.simulate`.
    skip_revolutions : float
        Leave out the start (a transient, or the nonlinear settling).
    channels : "multiblade", "hub", str or sequence of str
        Signals to fit: ``x``, ``y``, the multiblade lag coordinates
        (``beta_0``, ``beta_1c``, ...) or single blades ``beta0`` ...
        ``"multiblade"`` (default) is the hub plus all multiblade coordinates.
    rank_tol : float
        Singular values below ``rank_tol`` times the largest are dropped.
    delays : int, optional
        Hankel depth ``L`` (default: enough that ``L`` times the number of
        channels covers the ``2 (2 + n)`` states, plus one).

    Returns
    -------
    GrowthEstimate
    """
    if not (isinstance(rank_tol, float) and 0 < rank_tol < 1):
        raise ParameterError("rank_tol", rank_tol, "must be a float in (0, 1)")
    idx, _ = sim.stroboscopic(skip_revolutions)
    chans = _channels(sim, channels)
    Y = np.array([v[idx] for v in chans.values()])                       # (C, K)
    rms = np.sqrt(np.mean(Y**2, axis=1))
    if not np.all(rms > 0):
        raise ParameterError("channels", [c for c, r in zip(chans, rms) if r == 0], "signal is identically zero")
    Y = Y / rms[:, None]
    C, K = Y.shape
    states = 2 * sim.rotor.dof
    L = delays if delays is not None else math.ceil(states / C) + 1
    if isinstance(L, bool) or not isinstance(L, (int, np.integer)) or L < 1:
        raise ParameterError("delays", delays, "must be an integer >= 1")
    m = K - L
    if m < min(states, C * L) + 2:
        raise ParameterError("skip_revolutions", skip_revolutions,
                             f"leaves {K} once-per-revolution samples; at least {min(states, C * L) + 2 + L} "
                             "are needed (simulate longer)")
    Z = np.vstack([Y[:, j:j + m + 1] for j in range(L)])                 # (C L, m + 1)
    X0, X1 = Z[:, :-1], Z[:, 1:]
    U, s, Vh = np.linalg.svd(X0, full_matrices=False)
    r = int(np.sum(s > rank_tol * s[0]))
    Ur, sr, Vr = U[:, :r], s[:r], Vh[:r].conj().T
    A = Ur.T @ X1 @ Vr / sr[None, :]
    mu = np.linalg.eigvals(A)
    mu = mu[np.argsort(-np.abs(mu))]
    res = float(np.linalg.norm(X1 - Ur @ A @ (Ur.T @ X0)) / np.linalg.norm(X1))
    return GrowthEstimate(mu, sim.period, int(K), r, tuple(chans), res)
