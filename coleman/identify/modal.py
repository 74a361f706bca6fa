"""Modal mass, frequency and damping of the airframe at the hub from a shake test (issue 14).

A measured hub frequency response (magnitude and phase against frequency) is
fitted by the modal model ``H(w) = sum_j 1 / (m_j (w_j^2 - w^2 + 2 i zeta_j w_j w))``
(:func:`modal_fit`), started from peak picking
(:mod:`coleman.identify.modal_peaks`); the result is a
:class:`~coleman.identify.modal_result.ModalFit` (re-exported), whose
:meth:`~coleman.identify.modal_result.ModalFit.to_toml` writes the rotor
file's ``[[airframe_mode]]`` tables.
"""

from __future__ import annotations

import math
import warnings
from typing import Sequence

import numpy as np
from scipy.optimize import least_squares

from ..errors import ParameterError, SuspiciousInput
from ..rotor.speed import to_hz
from ._common import _confidence, _t_quantile, _vector
from .added_mass import _unit
from .modal_peaks import MIN_BAND_POINTS, pick_peaks
from .modal_result import RESPONSES, ModalFit

__all__ = ["MIN_POINTS_PER_MODE", "ModalFit", "modal_fit"]

MIN_POINTS_PER_MODE = 5
"""The record needs at least this many frequencies per mode fitted (three parameters each)."""


def _check_modes(modes) -> int | None:
    if modes is None:
        return None
    if isinstance(modes, bool) or not isinstance(modes, (int, np.integer)) or modes < 1:
        raise ParameterError("modes", modes, "must be a whole number >= 1 (or None: one mode per peak)")
    return int(modes)


def _model_and_jacobian(theta: np.ndarray, w: np.ndarray, k: int, residuals: bool):
    """Receptance at ``w`` and its derivatives by ``(ln w_j, ln m_j, ln zeta_j, ..., R_u, R_l)``."""
    p = theta[: 3 * k].reshape(k, 3)
    wj, mj, zj = np.exp(p[:, 0]), np.exp(p[:, 1]), np.exp(p[:, 2])
    ww = w[:, None]
    d = wj**2 - ww**2 + 2j * zj * wj * ww          # (N, K)
    hj = 1.0 / (mj * d)
    h = hj.sum(axis=1)
    cols = [-hj * (2.0 * wj**2 + 2j * zj * wj * ww) / d,   # d/d ln w_j
            -hj,                                            # d/d ln m_j
            -hj * (2j * zj * wj * ww) / d]                  # d/d ln zeta_j
    jac = np.stack(cols, axis=2).reshape(w.size, 3 * k)
    if residuals:
        ru, rl = theta[3 * k:]
        h = h + ru - rl / w**2
        jac = np.column_stack([jac, np.ones_like(w), -1.0 / w**2])
    return h, jac


def modal_fit(frequency: Sequence[float] | np.ndarray, magnitude: Sequence[float] | np.ndarray,
              phase: Sequence[float] | np.ndarray, *, modes: int | None = None, frequency_unit: str = "rad/s",
              response: str = "receptance", residuals: bool = False, confidence: float = 0.95) -> ModalFit:
    """Modal masses, frequencies and damping ratios at the hub from a measured frequency response.

    The hub's receptance (displacement per unit force, measured at the hub in
    one direction) is fitted by

    ``H(w) = sum_j 1 / (m_j (w_j^2 - w^2 + 2 i zeta_j w_j w))  [+ R_u - R_l / w^2]``

    (docs/file_formats.md, "Hub frequency response").  The hub's
    participation in each mode is 1 in the measured direction, so ``m_j`` is
    the modal mass seen at the hub: the mass of a single-degree-of-freedom
    system with the mode's frequency and damping that has the same peak.

    Parameters
    ----------
    frequency : array_like, shape (N,)
        Frequencies, ``> 0`` and strictly increasing, in ``frequency_unit``.
    magnitude : array_like, shape (N,)
        ``|H|`` of the measured response, ``> 0``, in SI units (receptance
        m/N, mobility m/(N s), accelerance m/(N s^2)).
    phase : array_like, shape (N,)
        Phase of the response [deg], the displacement lagging the force
        (``e^{i w t}`` convention: a receptance goes from 0 towards -180 deg
        through each resonance).
    modes : int, optional
        Number of modes to fit: the most prominent peaks of ``|H|``.  Default:
        one mode per peak at least 3 dB above its surroundings.
    frequency_unit : {"rad/s", "Hz", "rpm", "cpm"}
        Unit of ``frequency`` (case ignored).
    response : {"receptance", "mobility", "accelerance"}
        What was measured (:data:`~coleman.identify.modal_result.RESPONSES`):
        it is divided by ``(i w)^k``, ``k = 0, 1, 2``, to give the receptance.
    residuals : bool
        Add ``R_u - R_l / w^2``: the static compliance ``R_u`` [m/N] of modes
        above the band and the inverse mass ``R_l`` [1/kg] of modes below it
        (rigid-body motion, a softer mode), both fitted as free real numbers.
        Default ``False``: the modes alone, which is right when the band holds
        every mode with a share of the response.
    confidence : float
        Level of the reported intervals, ``0 < confidence < 1`` (default 0.95).

    Returns
    -------
    ModalFit
        Per mode: frequency, modal mass and damping ratio with standard errors
        and intervals at level ``confidence``; the starting values, the
        residuals and the record.

    Raises
    ------
    ParameterError
        Arrays of different lengths or with non-finite values, non-positive or
        not strictly increasing frequencies, a non-positive magnitude, an
        unknown unit or response, ``modes`` not a whole number ``>= 1`` or
        more than the resolvable peaks, fewer than
        :data:`MIN_POINTS_PER_MODE` points per mode or fewer than
        :data:`~coleman.identify.modal_peaks.MIN_BAND_POINTS` in a fitted
        mode's half-power band ``w_j (1 -+ zeta_j)``, a phase that leads at a resonance (the
        other sign convention), ``confidence`` not in ``(0, 1)``, or a fit
        that diverges (the model overflows: a record that is no frequency
        response, or wrong units).

    Notes
    -----
    *Start.*  Each peak of ``|H|`` at least 3 dB prominent (so that its
    half-power points exist), and, unless ``modes`` is given, six noise
    standard deviations prominent
    (:func:`~coleman.identify.modal_peaks.pick_peaks`), gives ``w_p``,
    ``zeta = (w_2 - w_1) / (2 w_p)`` from the half-power frequencies
    (``ln |H|`` interpolated linearly) and ``m = 1 / (2 zeta w_p^2 |H|_max)``;
    no guess from the user is needed.

    *Fit.*  Nonlinear least squares (:func:`scipy.optimize.least_squares`,
    Levenberg-Marquardt, analytic Jacobian) in ``ln w_j, ln m_j, ln zeta_j``
    (positive by construction) on the complex residual
    ``ln H_model - ln H_measured``, real part and imaginary part as separate
    equations: the log-magnitude error and the phase error [rad].  This is
    the complex residual ``(H_model - H_measured) / H_measured`` to first
    order, i.e. weights ``1 / |H|``, chosen because the random error of a
    measured frequency response is relative: the normalised random error of
    an estimated gain ``|H|`` is ``sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d))``
    (coherence ``gamma^2``, ``n_d`` averages) and the standard deviation of
    its phase in radians is the same number (Bendat and Piersol, *Random
    Data*, 4th ed., sec. 9.2.4).  Equal weights on ``H`` itself would fit
    the largest peak only; the logarithm weighs every mode alike and is the
    same for receptance, mobility and accelerance.

    *Intervals.*  ``s^2 (J^T J)^{-1}`` at the solution, ``s^2`` the residual
    variance on ``dof = 2 N - p`` degrees of freedom, propagated to
    ``w_j, m_j, zeta_j`` (first order); the intervals are
    ``value +- t_{(1 + confidence)/2, dof} stderr``.  They assume independent
    errors of equal size in ``ln |H|`` and phase across the record (constant
    coherence); correlated errors make them too narrow.
    """
    f = _vector("frequency", frequency)
    mag = _vector("magnitude", magnitude)
    ph = _vector("phase", phase)
    for name, v in (("magnitude", mag), ("phase", ph)):
        if v.size != f.size:
            raise ParameterError(name, f"{v.size} values", f"must have as many values as frequency ({f.size})")
    unit, factor = _unit(frequency_unit)
    level = _confidence(confidence)
    k_wanted = _check_modes(modes)
    if response not in RESPONSES:
        raise ParameterError("response", response, f"must be one of {', '.join(RESPONSES)}")
    if not isinstance(residuals, (bool, np.bool_)):
        raise ParameterError("residuals", residuals, "must be True or False")
    if np.any(f <= 0):
        i = int(np.flatnonzero(f <= 0)[0])
        raise ParameterError("frequency", float(f[i]), f"frequencies must be > 0 (index {i})")
    steps = np.diff(f)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise ParameterError("frequency", float(f[i]), f"frequencies must be strictly increasing (index {i})")
    if np.any(mag <= 0):
        i = int(np.flatnonzero(mag <= 0)[0])
        raise ParameterError("magnitude", float(mag[i]), f"magnitudes must be > 0 (linear, not dB; index {i})")
    n_extra = 2 if residuals else 0
    need = MIN_POINTS_PER_MODE * (k_wanted or 1) + n_extra
    if f.size < need:
        raise ParameterError("frequency", f"{f.size} points", f"too few points: need at least {need} "
                             f"({MIN_POINTS_PER_MODE} per mode{' and 2 for the residual terms' if residuals else ''})")

    w = f * factor
    power = RESPONSES[response][0]
    measured = mag * np.exp(1j * np.deg2rad(ph))
    h_meas = measured / (1j * w) ** power

    start = pick_peaks(w, h_meas, k_wanted)
    k = start.shape[0]
    need = MIN_POINTS_PER_MODE * k + n_extra
    if f.size < need:
        raise ParameterError("frequency", f"{f.size} points", f"too few points for {k} modes: need at least {need} "
                             f"({MIN_POINTS_PER_MODE} per mode)")
    for wp in start[:, 0]:
        j = int(np.argmin(np.abs(w - wp)))
        if h_meas[j].imag >= 0:
            raise ParameterError("phase", float(ph[j]), f"at the resonance near {to_hz(wp):.4g} Hz the response "
                                 "leads the force; this fit takes displacement lagging force (receptance phase "
                                 "-90 deg at a resonance, e^{i w t}): with the other convention, negate the phase")

    log_meas = np.log(h_meas)

    def resid(theta):
        h, _ = _model_and_jacobian(theta, w, k, residuals)
        r = np.log(h) - log_meas
        r = r.real + 1j * (np.angle(np.exp(1j * r.imag)))  # phase error in (-pi, pi]
        return np.concatenate([r.real, r.imag])

    def jac(theta):
        h, jh = _model_and_jacobian(theta, w, k, residuals)
        jl = jh / h[:, None]
        return np.vstack([jl.real, jl.imag])

    theta0 = np.concatenate([np.log(start).ravel(), np.zeros(n_extra)])
    diverged = ParameterError("magnitude", f"{w.size} points", f"the least-squares fit of {k} mode(s) diverged "
                              "(the model overflowed); check the record's units and the number of modes")
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        try:
            sol = least_squares(resid, theta0, jac=jac, method="lm", x_scale="jac", xtol=1e-14, ftol=1e-14,
                                gtol=1e-14, max_nfev=50 * theta0.size)  # from the peaks: 5 to 12 needed
        except ValueError:  # a residual or Jacobian that is not finite
            raise diverged from None
        theta = sol.x
        r = resid(theta)
        J = jac(theta)
    if not (np.all(np.isfinite(r)) and np.all(np.isfinite(J)) and np.all(np.abs(theta[: 3 * k]) < 700)):
        raise diverged
    with np.errstate(over="ignore", invalid="ignore"):  # a diverged fit's covariance: inf, not a warning
        dof = 2 * w.size - theta.size
        s2 = float(r @ r) / dof
        jtj = J.T @ J
        if not np.all(np.isfinite(jtj)):
            raise diverged
        cov_theta = s2 * np.linalg.pinv(jtj)

        p = theta[: 3 * k].reshape(k, 3)
        order = np.argsort(p[:, 0], kind="stable")
        values = np.exp(p[order])                       # (K, 3): w, m, zeta
        perm = np.concatenate([(3 * order[:, None] + np.arange(3)).ravel(), np.arange(3 * k, theta.size)])
        scale = np.concatenate([values.ravel(), np.ones(n_extra)])
        cov = cov_theta[np.ix_(perm, perm)] * np.outer(scale, scale)
        se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
        tq = _t_quantile(dof, level)
        se3 = se[: 3 * k].reshape(k, 3)
        ci = np.stack([values - tq * se3, values + tq * se3], axis=-1)  # (K, 3, 2)

    for wj, _, zj in values:
        lo, hi = wj * (1.0 - zj), wj * (1.0 + zj)
        inside = int(np.count_nonzero((w >= lo) & (w <= hi)))
        if inside < MIN_BAND_POINTS and w[0] <= wj <= w[-1]:
            raise ParameterError("frequency", f"{inside} point(s) in the half-power band {to_hz(lo):.4g} .. "
                                 f"{to_hz(hi):.4g} Hz of the mode at {to_hz(wj):.4g} Hz",
                                 f"too few points for this mode: need at least {MIN_BAND_POINTS} "
                                 "(measure more finely around the resonance)")
    _warn_about(values, w, sol)
    res_c = r[: w.size] + 1j * r[w.size:]
    return ModalFit(
        frequency=values[:, 0], frequency_stderr=se3[:, 0], frequency_ci=ci[:, 0],
        modal_mass=values[:, 1], modal_mass_stderr=se3[:, 1], modal_mass_ci=ci[:, 1],
        damping_ratio=values[:, 2], damping_ratio_stderr=se3[:, 2], damping_ratio_ci=ci[:, 2],
        upper_residual=float(theta[3 * k]) if residuals else None,
        upper_residual_stderr=float(se[3 * k]) if residuals else None,
        lower_residual=float(theta[3 * k + 1]) if residuals else None,
        lower_residual_stderr=float(se[3 * k + 1]) if residuals else None,
        initial=start, covariance=cov, w=w, measured=measured, response=response, residuals=-res_c,
        relative_noise=math.sqrt(s2), dof=dof, frequency_unit=unit, confidence=level,
    )


def _warn_about(values: np.ndarray, w: np.ndarray, sol) -> None:
    """Suspicious fits: no convergence, a mode outside the band or overdamped, two modes merged."""
    if not sol.success:
        warnings.warn(f"modal fit: least squares stopped without converging ({sol.message})", SuspiciousInput,
                      stacklevel=3)
    for wj, _, zj in values:
        if not w[0] <= wj <= w[-1]:
            warnings.warn(f"modal fit: a mode at {to_hz(wj):.4g} Hz lies outside the measured band "
                          f"{to_hz(w[0]):.4g} .. {to_hz(w[-1]):.4g} Hz", SuspiciousInput, stacklevel=3)
        if zj >= 1.0:
            warnings.warn(f"modal fit: a mode at {to_hz(wj):.4g} Hz has damping ratio {zj:.3g} >= 1 "
                          "(overdamped: not a resonance)", SuspiciousInput, stacklevel=3)
    if values.shape[0] > 1 and np.any(np.diff(values[:, 0]) < 1e-3 * values[1:, 0]):
        warnings.warn("modal fit: two modes converged to the same frequency; fit fewer modes (--modes)",
                      SuspiciousInput, stacklevel=3)
