"""Identification of the physical parameters from tests (report p. 9).

Coleman's report, p. 9, "measuring the physical parameters", says how to obtain
the numbers the theory needs from tests on the aircraft:

* effective pylon mass and stiffness: add masses ``dM`` at the hub and measure
  the pylon natural frequency ``w_f`` for each; ``1/w_f^2 = (M_x + dM)/K_x`` is
  a straight line in ``dM`` whose slope and intercept give ``K_x`` and ``M_x``
  (:func:`added_mass_fit`);
* damping: from the decay of a free vibration in one degree of freedom, whose
  amplitude goes as ``e^{-B t/(2m)}`` (``e^{-B_beta t/(2I)}`` for a blade)
  (:func:`decay_fit`);
* blade flexibility: an effective blade mass that makes the theory give the
  measured pylon frequency at zero rotor speed (:func:`effective_blade_mass`).

:func:`read_columns` reads the test records from CSV files.  The module uses
numpy and scipy only; matplotlib is imported inside the ``.plot()`` methods.

References
----------
.. [1] R. P. Coleman, *Theory of Self-Excited Mechanical Oscillations of Hinged
   Rotor Blades*, NACA ARR 3G29 (1943), p. 9.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Sequence

import numpy as np
from scipy.optimize import brentq, least_squares
from scipy.special import stdtrit

from .errors import ConfigError, ParameterError
from .physical import PhysicalRotor
from .polynomial import CharacteristicPolynomial

__all__ = [
    "FREQUENCY_UNITS",
    "AddedMassFit",
    "DecayFit",
    "added_mass_fit",
    "decay_fit",
    "read_columns",
    "pylon_frequency",
    "effective_blade_mass",
]

FREQUENCY_UNITS: dict[str, float] = {
    "rad/s": 1.0,
    "Hz": 2.0 * math.pi,
    "rpm": 2.0 * math.pi / 60.0,
    "cpm": 2.0 * math.pi / 60.0,
}
"""rad/s in one unit of each accepted frequency unit (``Hz`` is cycles per second)."""

_WEIGHTINGS = ("relative", "absolute", "none")
_DECAY_METHODS = ("envelope", "log-decrement")
_MIN_CYCLES = 3.0
_MIN_SAMPLES = 10
# Extrema used for the log decrement must stand this many noise rms above zero,
# so that the logarithm of a noisy peak is not biased.
_PEAK_SNR = 10.0


# --------------------------------------------------------------------------- helpers

def _vector(name: str, value) -> np.ndarray:
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(name, value, "must be a sequence of real numbers") from None
    if v.ndim != 1:
        raise ParameterError(name, f"array of shape {v.shape}", "must be one-dimensional")
    bad = np.flatnonzero(~np.isfinite(v))
    if bad.size:
        raise ParameterError(name, float(v[bad[0]]), f"must be finite (index {bad[0]})")
    return v


def _positive_scalar(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(name, value, "must be a real number")
    v = float(value)
    if not math.isfinite(v) or v <= 0:
        raise ParameterError(name, value, "must be a finite number > 0")
    return v


def _unit(frequency_unit: str) -> tuple[str, float]:
    if isinstance(frequency_unit, str):
        for k, f in FREQUENCY_UNITS.items():
            if frequency_unit.strip().lower() == k.lower():
                return k, f
    raise ParameterError("frequency_unit", frequency_unit, f"must be one of {', '.join(FREQUENCY_UNITS)}")


def _t95(dof: int) -> float:
    """Two-sided 95% Student t quantile; NaN without degrees of freedom."""
    return float(stdtrit(dof, 0.975)) if dof > 0 else math.nan


def _jsonable(v):
    """Plain Python for JSON: non-finite floats become ``None``."""
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [_jsonable(x) for x in v]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if math.isfinite(v) else None
    return v


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 5))
    return ax


# ---------------------------------------------------------------- added-mass test

@dataclass(frozen=True)
class AddedMassFit:
    """Pylon stiffness and mass from an added-mass test (report p. 9).

    The straight line ``1/w^2 = a + b dM`` has ``b = 1/K_x`` and
    ``a = M_x/K_x``, so ``K_x = 1/b`` and ``M_x = a/b``.

    Attributes
    ----------
    stiffness : float
        ``K_x = 1/b`` [N/m].
    mass : float
        ``M_x = a/b`` [kg], the effective pylon mass with the rotor on it.
    stiffness_stderr, mass_stderr : float
        Standard errors (first-order propagation of the covariance of
        ``(a, b)``, including their correlation).  NaN with two points.
    stiffness_ci95, mass_ci95 : tuple of float
        95% confidence intervals.  That of ``K_x`` is the Student-t interval of
        the slope mapped through ``1/b``; that of ``M_x`` is Fieller's interval
        for the ratio ``a/b`` (the line's intercept on the ``dM`` axis is
        ``-M_x``).  Both are exact for a straight line with normal errors of
        the assumed relative size; an end is infinite when the slope is not
        significantly positive, and both are NaN with two points.
    intercept, slope : float
        ``a`` [s^2/rad^2] and ``b`` [s^2/(rad^2 kg)].
    covariance : ndarray, shape (2, 2)
        Covariance of ``(a, b)``.
    points : ndarray, shape (N, 2)
        The line's data: added mass [kg] and ``1/w^2`` [s^2/rad^2].
    frequency : ndarray, shape (N,)
        The measured frequencies in rad/s.
    residuals : ndarray, shape (N,)
        ``1/w^2`` measured minus fitted [s^2/rad^2].
    rms_residual : float
        Root mean square of :attr:`residuals`.
    weighting : {"relative", "absolute", "none"}
        The assumed frequency error (see :func:`added_mass_fit`).
    dof : int
        Degrees of freedom of the residual, ``N - 2``.
    frequency_unit : str
        Unit the frequencies were given in (for display only).
    """

    stiffness: float
    mass: float
    stiffness_stderr: float
    mass_stderr: float
    stiffness_ci95: tuple[float, float]
    mass_ci95: tuple[float, float]
    intercept: float
    slope: float
    covariance: np.ndarray = field(repr=False)
    points: np.ndarray = field(repr=False)
    frequency: np.ndarray = field(repr=False)
    residuals: np.ndarray = field(repr=False)
    rms_residual: float
    weighting: str
    dof: int
    frequency_unit: str = "rad/s"

    @property
    def n_points(self) -> int:
        """Number of measurements."""
        return int(self.points.shape[0])

    def to_dict(self) -> dict:
        """JSON-ready dict (SI units; NaN and infinite values become ``None``)."""
        return _jsonable({
            "method": "added-mass",
            "stiffness": self.stiffness,
            "stiffness_stderr": self.stiffness_stderr,
            "stiffness_ci95": list(self.stiffness_ci95),
            "mass": self.mass,
            "mass_stderr": self.mass_stderr,
            "mass_ci95": list(self.mass_ci95),
            "intercept": self.intercept,
            "slope": self.slope,
            "covariance": self.covariance.tolist(),
            "weighting": self.weighting,
            "dof": self.dof,
            "frequency_unit": self.frequency_unit,
            "added_mass": self.points[:, 0].tolist(),
            "frequency_rad_s": self.frequency.tolist(),
            "inverse_frequency_squared": self.points[:, 1].tolist(),
            "residuals": self.residuals.tolist(),
            "rms_residual": self.rms_residual,
            "units": {"stiffness": "N/m", "mass": "kg", "frequency_rad_s": "rad/s",
                      "inverse_frequency_squared": "s^2/rad^2"},
        })

    def plot(self, ax=None):
        """``1/w^2`` against added mass: the data and the fitted line (report p. 9).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.

        Returns
        -------
        list
            The artists drawn.
        """
        ax = _axes(ax)
        dm, y = self.points[:, 0], self.points[:, 1]
        lo = min(0.0, float(dm.min()))
        span = float(dm.max()) - lo
        xs = np.linspace(lo, float(dm.max()) + 0.05 * span, 50)
        arts = ax.plot(dm, y, "o", color="k", label="measured")
        arts += ax.plot(xs, self.intercept + self.slope * xs, "-", color="C0",
                        label=f"fit: K_x = {self.stiffness:.4g} N/m, M_x = {self.mass:.4g} kg")
        ax.set_xlabel("added mass dM [kg]")
        ax.set_ylabel("1 / w_f^2  [s^2/rad^2]")
        ax.set_title("Added-mass test: 1/w_f^2 = (M_x + dM)/K_x")
        ax.legend(loc="best")
        return arts


def _wls(x: np.ndarray, y: np.ndarray, wts: np.ndarray):
    """Weighted straight-line fit; returns (a, b), the unscaled covariance and residuals."""
    sw = np.sqrt(wts)
    X = np.column_stack([np.ones_like(x), x])
    beta, *_ = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)
    xtwx_inv = np.linalg.inv((X * wts[:, None]).T @ X)
    return beta, xtwx_inv, y - X @ beta


def added_mass_fit(added_mass: Sequence[float] | np.ndarray, frequency: Sequence[float] | np.ndarray, *,
                   frequency_unit: str = "rad/s", weighting: str = "relative") -> AddedMassFit:
    """Effective pylon stiffness ``K_x`` and mass ``M_x`` from an added-mass test.

    The report (p. 9, "measuring the physical parameters") replaces the rotor
    by a rigid mass, adds masses ``dM`` and measures the natural frequency
    ``w_f`` for each: ``1/w_f^2 = (M_x + dM)/K_x`` is a straight line
    ``a + b dM`` in ``dM``, so ``K_x = 1/b`` and ``M_x = a/b``.

    Parameters
    ----------
    added_mass : array_like, shape (N,)
        Added masses ``dM`` [kg], ``>= 0``, at least two different values.
    frequency : array_like, shape (N,)
        Measured pylon natural frequencies, ``> 0``, in ``frequency_unit``.
    frequency_unit : {"rad/s", "Hz", "rpm", "cpm"}
        Unit of ``frequency``; ``Hz`` is cycles per second, ``rpm`` and ``cpm``
        are cycles per minute.  Case is ignored.
    weighting : {"relative", "absolute", "none"}
        The error assumed in the measured frequencies, which sets the weights of
        the least-squares line.  The response ``1/w^2`` is a nonlinear function
        of the measured ``w``: an error ``dw`` becomes ``-2 dw / w^3``, so equal
        errors in ``w`` give unequal errors in ``1/w^2`` and ordinary least
        squares would misstate the uncertainty.

        * ``"relative"`` (default): the frequency error has a constant
          *relative* standard deviation (a fixed fraction of ``w``, typical of
          frequency read-outs); then ``sd(1/w^2)`` is proportional to ``1/w^2``.
        * ``"absolute"``: a constant standard deviation in ``w``; then
          ``sd(1/w^2)`` is proportional to ``(1/w^2)^{3/2}``.
        * ``"none"``: ordinary least squares, for errors that are constant in
          ``1/w^2`` itself.

        Weighted least squares uses the inverse variances, evaluated at the
        *fitted* line and iterated (iteratively reweighted least squares), so
        that the weights do not depend on the noise of each point.  Only the
        shape of the error is assumed; its size is estimated from the
        residuals, and the intervals use the Student t distribution with
        ``N - 2`` degrees of freedom.

    Returns
    -------
    AddedMassFit
        ``stiffness``, ``mass``, their standard errors and 95% intervals, the
        line, residuals and data.

    Raises
    ------
    ParameterError
        Fewer than two points or fewer than two different added masses, arrays
        of different lengths, non-finite or non-positive frequencies, negative
        added masses, an unknown unit or weighting, a fitted ``slope <= 0``
        (added mass must lower the frequency) or a fitted ``M_x <= 0``.

    Notes
    -----
    With exactly two points the line passes through both, nothing is left to
    estimate the error from, and the standard errors and intervals are NaN.

    References
    ----------
    .. [1] R. P. Coleman, NACA ARR 3G29 (1943), p. 9, "measuring the physical
       parameters".

    Examples
    --------
    >>> import numpy as np
    >>> dm = np.array([0.0, 500.0, 1000.0, 1500.0])
    >>> w = np.sqrt(1.0e6 / (8000.0 + dm))
    >>> fit = added_mass_fit(dm, w)
    >>> round(fit.stiffness), round(fit.mass)
    (1000000, 8000)
    """
    dm = _vector("added_mass", added_mass)
    w = _vector("frequency", frequency)
    unit, factor = _unit(frequency_unit)
    if weighting not in _WEIGHTINGS:
        raise ParameterError("weighting", weighting, f"must be one of {', '.join(_WEIGHTINGS)}")
    if w.size != dm.size:
        raise ParameterError("frequency", f"{w.size} values", f"must have as many values as added_mass ({dm.size})")
    if dm.size < 2:
        raise ParameterError("added_mass", f"{dm.size} values", "need at least two points")
    if np.any(dm < 0):
        raise ParameterError("added_mass", float(dm[dm < 0][0]), "added masses must be >= 0")
    if np.any(w <= 0):
        raise ParameterError("frequency", float(w[w <= 0][0]), "frequencies must be > 0")
    if np.unique(dm).size < 2:
        raise ParameterError("added_mass", float(dm[0]), "need at least two different added masses")

    w = w * factor
    y = 1.0 / w**2
    power = {"relative": 2.0, "absolute": 3.0, "none": 0.0}[weighting]  # var(y) ~ y^power
    wts = np.ones_like(y)
    beta, xtwx_inv, res = _wls(dm, y, wts)
    if power:
        ref = y
        for _ in range(50):
            wts = ref ** -power
            wts = wts / wts.mean()
            new, xtwx_inv, res = _wls(dm, y, wts)
            done = np.allclose(new, beta, rtol=1e-11, atol=0.0)
            beta = new
            fitted = y - res
            if done or np.any(fitted <= 0):
                break
            ref = fitted
    a, b = (float(v) for v in beta)
    if not b * np.ptp(dm) > 1e-12 * abs(a):  # a flat line comes out +-1e-20 after rounding
        raise ParameterError("slope", b, "fitted slope of 1/w^2 against added mass must be > 0 "
                             "(mass added must lower the frequency)")
    if not a > 0:
        raise ParameterError("mass", a / b, "fitted effective pylon mass M_x must be > 0 "
                             "(1/w^2 must be positive at zero added mass)")

    dof = dm.size - 2
    s2 = float(np.sum(wts * res**2) / dof) if dof > 0 else math.nan
    cov = s2 * xtwx_inv
    va, vb, cab = cov[0, 0], cov[1, 1], cov[0, 1]
    k, m = 1.0 / b, a / b
    k_se = math.sqrt(vb) / b**2 if dof > 0 else math.nan
    m_var = va / b**2 + a**2 * vb / b**4 - 2.0 * a * cab / b**3
    m_se = math.sqrt(max(m_var, 0.0)) if dof > 0 else math.nan

    t = _t95(dof)
    if dof > 0:
        b_lo, b_hi = b - t * math.sqrt(vb), b + t * math.sqrt(vb)
        k_ci = (1.0 / b_hi, 1.0 / b_lo if b_lo > 0 else math.inf)
        # Fieller: the m with (a - m b)^2 <= t^2 var(a - m b)
        qa, qb, qc = b * b - t * t * vb, -2.0 * (a * b - t * t * cab), a * a - t * t * va
        disc = qb * qb - 4.0 * qa * qc
        if qa > 0 and disc >= 0:
            r = math.sqrt(disc)
            m_ci = ((-qb - r) / (2 * qa), (-qb + r) / (2 * qa))
        else:
            m_ci = (-math.inf, math.inf)
    else:
        k_ci = m_ci = (math.nan, math.nan)

    return AddedMassFit(
        stiffness=k, mass=m, stiffness_stderr=k_se, mass_stderr=m_se,
        stiffness_ci95=(float(k_ci[0]), float(k_ci[1])), mass_ci95=(float(m_ci[0]), float(m_ci[1])),
        intercept=a, slope=b, covariance=cov, points=np.column_stack([dm, y]), frequency=w,
        residuals=res, rms_residual=float(np.sqrt(np.mean(res**2))), weighting=weighting, dof=dof,
        frequency_unit=unit,
    )


# -------------------------------------------------------------------- decay test

@dataclass(frozen=True)
class DecayFit:
    """A free-decay record fitted by ``x = A e^{-sigma t} cos(w_d t + phi) + c`` (report p. 9).

    Times are measured from the record's first sample ``t[0]``.

    Attributes
    ----------
    method : {"envelope", "log-decrement"}
        Which estimate the main attributes hold (see :func:`decay_fit`).
    sigma : float
        Decay rate [1/s]: the amplitude goes as ``e^{-sigma t}``.
    sigma_stderr : float
        Its standard error.
    sigma_ci95 : tuple of float
        95% interval, ``sigma +- t_{0.975, dof} sigma_stderr``.
    damped_frequency, damped_frequency_stderr : float
        ``w_d`` [rad/s] and its standard error.
    natural_frequency, natural_frequency_stderr : float
        ``w_n = sqrt(sigma^2 + w_d^2)`` [rad/s] and its standard error.
    damping_ratio, damping_ratio_stderr : float
        ``zeta = sigma / w_n`` and its standard error.
    log_decrement : float
        ``ln(x_k / x_{k+1})`` per cycle from the successive peaks (always
        computed, as a cross-check of the fit); NaN when fewer than two
        peak-to-peak amplitudes stand clear of the noise.
    log_decrement_stderr : float
        Its standard error (NaN with fewer than three).
    amplitude, phase, offset : float
        ``A``, ``phi`` [rad] and ``c`` of the fitted curve.
    damping_coefficient, damping_coefficient_stderr : float or None
        ``B = 2 m sigma`` [N s/m] when ``mass`` was given, or
        ``B_beta = 2 I sigma`` [N m s/rad] when ``inertia`` was given;
        ``None`` otherwise.
    damping_coefficient_ci95 : tuple of float or None
        ``2 m`` (or ``2 I``) times :attr:`sigma_ci95`.
    damping_unit : str or None
        ``"N s/m"`` or ``"N m s/rad"``.
    mass, inertia : float or None
        As given.
    covariance : ndarray, shape (2, 2)
        Covariance of ``(sigma, w_d)``.
    peaks : ndarray, shape (K, 2)
        Times [s, from ``t[0]``] and values of the extrema used for the log
        decrement.
    t, x : ndarray
        The record.
    residuals : ndarray
        Record minus fitted curve.
    rms_residual : float
        Root mean square of :attr:`residuals` (the noise estimate).
    dof : int
        Degrees of freedom behind the standard errors.
    """

    method: str
    sigma: float
    sigma_stderr: float
    sigma_ci95: tuple[float, float]
    damped_frequency: float
    damped_frequency_stderr: float
    natural_frequency: float
    natural_frequency_stderr: float
    damping_ratio: float
    damping_ratio_stderr: float
    log_decrement: float
    log_decrement_stderr: float
    amplitude: float
    phase: float
    offset: float
    damping_coefficient: float | None
    damping_coefficient_stderr: float | None
    damping_coefficient_ci95: tuple[float, float] | None
    damping_unit: str | None
    mass: float | None
    inertia: float | None
    covariance: np.ndarray = field(repr=False)
    peaks: np.ndarray = field(repr=False)
    t: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    residuals: np.ndarray = field(repr=False)
    rms_residual: float = math.nan
    dof: int = 0

    @property
    def cycles(self) -> float:
        """Number of cycles of ``w_d`` the record spans."""
        return float((self.t[-1] - self.t[0]) * self.damped_frequency / (2 * math.pi))

    def model(self, t) -> np.ndarray:
        """The fitted curve at times ``t`` (same clock as the record)."""
        tau = np.asarray(t, dtype=float) - self.t[0]
        return self.amplitude * np.exp(-self.sigma * tau) * np.cos(self.damped_frequency * tau + self.phase) \
            + self.offset

    def to_dict(self) -> dict:
        """JSON-ready dict of the estimates (SI units; NaN becomes ``None``; the record is left out)."""
        return _jsonable({
            "method": self.method,
            "sigma": self.sigma,
            "sigma_stderr": self.sigma_stderr,
            "sigma_ci95": list(self.sigma_ci95),
            "damped_frequency": self.damped_frequency,
            "damped_frequency_stderr": self.damped_frequency_stderr,
            "natural_frequency": self.natural_frequency,
            "natural_frequency_stderr": self.natural_frequency_stderr,
            "damping_ratio": self.damping_ratio,
            "damping_ratio_stderr": self.damping_ratio_stderr,
            "log_decrement": self.log_decrement,
            "log_decrement_stderr": self.log_decrement_stderr,
            "amplitude": self.amplitude,
            "phase": self.phase,
            "offset": self.offset,
            "damping_coefficient": self.damping_coefficient,
            "damping_coefficient_stderr": self.damping_coefficient_stderr,
            "damping_coefficient_ci95": None if self.damping_coefficient_ci95 is None
            else list(self.damping_coefficient_ci95),
            "damping_unit": self.damping_unit,
            "mass": self.mass,
            "inertia": self.inertia,
            "covariance": self.covariance.tolist(),
            "peaks": len(self.peaks),
            "samples": len(self.t),
            "cycles": self.cycles,
            "rms_residual": self.rms_residual,
            "dof": self.dof,
            "units": {"sigma": "1/s", "damped_frequency": "rad/s", "natural_frequency": "rad/s",
                      "phase": "rad", "damping_coefficient": self.damping_unit},
        })

    def plot(self, ax=None):
        """The record, the fitted curve and its envelope ``c +- A e^{-sigma t}``.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.

        Returns
        -------
        list
            The artists drawn.
        """
        ax = _axes(ax)
        fine = np.linspace(self.t[0], self.t[-1], max(2000, 40 * int(math.ceil(self.cycles))))
        env = abs(self.amplitude) * np.exp(-self.sigma * (fine - self.t[0]))
        arts = ax.plot(self.t, self.x, ".", ms=2, color="0.5", label="record")
        arts += ax.plot(fine, self.model(fine), "-", lw=1, color="C0",
                        label=f"fit: sigma = {self.sigma:.4g} 1/s, w_d = {self.damped_frequency:.4g} rad/s")
        arts += ax.plot(fine, self.offset + env, "--", lw=1, color="C3", label="envelope")
        arts += ax.plot(fine, self.offset - env, "--", lw=1, color="C3")
        if len(self.peaks):
            arts += ax.plot(self.peaks[:, 0] + self.t[0], self.peaks[:, 1], "x", color="C2", label="peaks")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("displacement x")
        ax.set_title("Free decay: x ~ A exp(-sigma t) cos(w_d t + phi) + c")
        ax.legend(loc="best")
        return arts


def _basis(tau: np.ndarray, sigma: float, w: float) -> np.ndarray:
    e = np.exp(-sigma * tau)
    return np.column_stack([e * np.cos(w * tau), e * np.sin(w * tau), np.ones_like(tau)])


def _linear(tau, x, sigma, w):
    """Best ``(p, q, c)`` for given ``(sigma, w)``, and the residual sum of squares."""
    B = _basis(tau, sigma, w)
    coef, *_ = np.linalg.lstsq(B, x, rcond=None)
    r = x - B @ coef
    return coef, float(r @ r)


def _grid_best(tau, x, sigmas, ws):
    """The ``(sigma, w)`` pair of the grid with the smallest residual, linear parameters solved exactly."""
    s, w = np.broadcast_arrays(np.asarray(sigmas, float), np.asarray(ws, float))
    e = np.exp(-s[:, None] * tau)
    B = np.stack([e * np.cos(w[:, None] * tau), e * np.sin(w[:, None] * tau), np.ones_like(e)], axis=-1)
    G = np.einsum("gni,gnj->gij", B, B)
    G += 1e-12 * np.trace(G, axis1=1, axis2=2)[:, None, None] * np.eye(3)
    rhs = np.einsum("gni,n->gi", B, x)
    coef = np.linalg.solve(G, rhs[..., None])[..., 0]
    rss = x @ x - np.einsum("gi,gi->g", coef, rhs)
    k = int(np.argmin(rss))
    return float(s[k]), float(w[k])


def _fft_frequency(tau: np.ndarray, x: np.ndarray) -> float:
    """Frequency [rad/s] of the largest spectral peak (uniform resampling, zero padding)."""
    n = tau.size
    grid = np.linspace(0.0, tau[-1], n)
    y = np.interp(grid, tau, x)
    y = y - y.mean()
    dt = grid[1] - grid[0]
    nfft = 8 * (1 << int(math.ceil(math.log2(n))))
    spec = np.abs(np.fft.rfft(y, nfft))
    k = int(np.argmax(spec[1:])) + 1
    shift = 0.0
    if 1 <= k < spec.size - 1 and spec[k - 1] > 0 and spec[k + 1] > 0:
        la, lb, lc = np.log(spec[k - 1:k + 2])
        den = la - 2 * lb + lc
        if den < 0:
            shift = 0.5 * (la - lc) / den
    return 2 * math.pi * (k + shift) / (nfft * dt)


def _extrema(tau, x, sigma, w, amp, phase, noise):
    """Extremum times and values near the fitted curve's extrema, by local quadratic fits.

    The windows are centred where the fitted curve has its extrema,
    ``w tau + phi = k pi - atan(sigma/w)``, and span a quarter of a half period
    either side; the peak value is the vertex of a least-squares parabola
    through the samples in the window, so no single noisy sample is picked.
    """
    half = math.pi / w
    lead = (math.atan2(sigma, w) + phase) / w
    k0 = int(math.ceil((0.25 * half + lead) / half))
    k1 = int(math.floor((tau[-1] - 0.25 * half + lead) / half))
    out = []
    for k in range(k0, k1 + 1):
        tk = k * half - lead
        if abs(amp) * math.exp(-sigma * tk) < _PEAK_SNR * noise:
            break
        sel = np.abs(tau - tk) <= 0.25 * half
        if np.count_nonzero(sel) < 3:
            continue
        u = (tau[sel] - tk) / half
        c2, c1, c0 = np.polyfit(u, x[sel], 2)
        if c2 != 0 and abs(c1 / (2 * c2)) <= 0.25:
            uv = -c1 / (2 * c2)
            out.append((k, tk + uv * half, c0 - c1 * c1 / (4 * c2)))
        else:
            out.append((k, tk, c0))
    return out


def _log_decrement(ext, offset: float):
    """Decay rate and half period from the extrema.

    The peak-to-peak amplitudes ``h_k = |x_k - x_{k+1}|`` of successive
    extrema do not depend on the offset and decay exactly as
    ``e^{-sigma t_k}``; ``ln h_k`` is fitted by a straight line in the time of
    the first extremum of each pair, by generalised least squares (successive
    ``h_k`` share an extremum, so their errors are correlated).
    Returns ``(sigma, sigma_se, half_period, half_period_se, dof)`` or ``None``.
    """
    ks = np.array([e[0] for e in ext], dtype=float)
    te = np.array([e[1] for e in ext])
    ve = np.array([e[2] for e in ext])
    pair = np.flatnonzero(np.diff(ks) == 1)
    if pair.size < 2:
        return None
    h = np.abs(ve[pair] - ve[pair + 1])
    if np.any(h <= 0):
        return None
    tp = te[pair]
    # cov(h) ~ 2 on the diagonal, 1 between pairs that share an extremum
    shared = (pair[1:] - pair[:-1]) == 1
    C = np.diag(np.full(pair.size, 2.0)) + np.diag(shared.astype(float), 1) + np.diag(shared.astype(float), -1)
    V = C / np.outer(h, h)
    L = np.linalg.cholesky(V)
    X = np.column_stack([np.ones_like(tp), tp])
    Xw, yw = np.linalg.solve(L, X), np.linalg.solve(L, np.log(h))
    beta, *_ = np.linalg.lstsq(Xw, yw, rcond=None)
    dof = pair.size - 2
    r = yw - Xw @ beta
    inv = np.linalg.inv(Xw.T @ Xw)
    s_se = math.sqrt(float(r @ r) / dof * inv[1, 1]) if dof > 0 else math.nan
    # half period from the extremum times, t_k = t_0 + k T/2; a vertex's time error goes as
    # noise / amplitude, so the line is weighted by the amplitude squared
    amp = np.abs(ve - offset)
    sw = amp / amp.max()
    A = np.column_stack([np.ones_like(ks), ks])
    g, *_ = np.linalg.lstsq(A * sw[:, None], te * sw, rcond=None)
    rt = (te - A @ g) * sw
    dof_t = ks.size - 2
    h_se = math.sqrt(float(rt @ rt) / dof_t * np.linalg.inv((A * sw[:, None]).T @ (A * sw[:, None]))[1, 1]) \
        if dof_t > 0 else math.nan
    return -float(beta[1]), s_se, float(g[1]), h_se, dof, np.column_stack([te, ve])


def _derived(sigma, w, cov):
    wn = math.hypot(sigma, w)
    zeta = sigma / wn
    g_wn = np.array([sigma / wn, w / wn])
    g_z = np.array([w * w / wn**3, -sigma * w / wn**3])
    se = lambda g: math.sqrt(max(float(g @ cov @ g), 0.0))  # noqa: E731
    return wn, se(g_wn), zeta, se(g_z)


def decay_fit(t: Sequence[float] | np.ndarray, x: Sequence[float] | np.ndarray, *, mass: float | None = None,
              inertia: float | None = None, method: str = "envelope") -> DecayFit:
    """Decay rate, frequency and damping from a free-decay record (report p. 9).

    The report (p. 9) obtains damping "from the decay of free vibration in one
    degree of freedom": the amplitude goes as ``e^{-B t/(2m)}`` (or
    ``e^{-B_beta t/(2I)}`` for a blade about its hinge).  The record is fitted by

    ``x(t) = A e^{-sigma (t - t0)} cos(w_d (t - t0) + phi) + c``,

    so ``sigma = B/(2m)`` (``B_beta/(2I)``), ``w_n^2 = sigma^2 + w_d^2`` and
    ``zeta = sigma / w_n``.

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times [s], strictly increasing; need not be uniform.
    x : array_like, shape (N,)
        Displacement (any unit), at least ten samples and three cycles.
    mass : float, optional
        The oscillating mass ``m`` [kg]: gives ``B = 2 m sigma`` [N s/m].
    inertia : float, optional
        The blade's inertia about its hinge ``I`` [kg m^2]: gives
        ``B_beta = 2 I sigma`` [N m s/rad].  At most one of ``mass`` and
        ``inertia``.
    method : {"envelope", "log-decrement"}
        ``"envelope"`` (default): nonlinear least squares of the whole record
        by the decaying sinusoid (:func:`scipy.optimize.least_squares`,
        Levenberg-Marquardt), started from the FFT peak frequency and the best
        decay rate on a coarse grid.  Standard errors are
        ``s^2 (J^T J)^{-1}`` at the solution with ``s^2`` the residual variance
        on ``N - 5`` degrees of freedom; they assume independent, equal errors
        in the samples (white noise); correlated noise makes them too small.
        ``"log-decrement"``: the classical method; ``sigma`` is minus the slope
        of a straight-line fit of the logarithm of the peak-to-peak
        amplitudes of successive extrema against time (offset-free), and
        ``w_d = pi / (half period)`` from a straight line through the extremum
        times; only extrema at least ten noise rms above zero are used.  Its
        ``sigma`` and ``w_d`` are treated as uncorrelated.  Either way the
        other method's log decrement is in :attr:`DecayFit.log_decrement`.

    Returns
    -------
    DecayFit
        ``sigma``, ``damped_frequency``, ``natural_frequency``,
        ``damping_ratio`` with standard errors, the 95% interval of ``sigma``,
        ``log_decrement``, and ``B`` or ``B_beta`` when a mass or inertia is
        given.

    Raises
    ------
    ParameterError
        Arrays of different lengths or with non-finite values, times not
        strictly increasing, fewer than ten samples or three cycles, a
        constant record, both ``mass`` and ``inertia``, a non-positive mass or
        inertia, an unknown ``method``, too few peaks for the log decrement
        (``method="log-decrement"``), or a record that does not decay
        (fitted ``sigma <= 0``).

    References
    ----------
    .. [1] R. P. Coleman, NACA ARR 3G29 (1943), p. 9, "measuring the physical
       parameters".
    """
    tv = _vector("t", t)
    xv = _vector("x", x)
    if xv.size != tv.size:
        raise ParameterError("x", f"{xv.size} values", f"must have as many values as t ({tv.size})")
    if method not in _DECAY_METHODS:
        raise ParameterError("method", method, f"must be one of {', '.join(_DECAY_METHODS)}")
    if mass is not None and inertia is not None:
        raise ParameterError("inertia", inertia, "give mass (for B) or inertia (for B_beta), not both")
    m = None if mass is None else _positive_scalar("mass", mass)
    inert = None if inertia is None else _positive_scalar("inertia", inertia)
    if tv.size < _MIN_SAMPLES:
        raise ParameterError("t", f"{tv.size} samples", f"need at least {_MIN_SAMPLES}")
    steps = np.diff(tv)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0])
        raise ParameterError("t", float(tv[i + 1]), f"times must be strictly increasing (index {i + 1})")
    if np.ptp(xv) == 0:
        raise ParameterError("x", float(xv[0]), "record is constant: nothing oscillates")

    tau = tv - tv[0]
    span = float(tau[-1])
    w0 = _fft_frequency(tau, xv)
    if span * w0 / (2 * math.pi) < _MIN_CYCLES:
        raise ParameterError("t", f"{span:g} s", f"record spans about {span * w0 / (2 * math.pi):.2g} cycles "
                             f"of its main frequency; need at least {_MIN_CYCLES:g}")

    # starting decay rate: the best of a coarse grid (linear parameters solved exactly)
    s0, _ = _grid_best(tau, xv, w0 * np.concatenate([[0.0], np.geomspace(1e-4, 1.0, 41)]), w0)
    _, w0 = _grid_best(tau, xv, s0, w0 * np.linspace(0.97, 1.03, 25))
    (p0, q0, c0), _ = _linear(tau, xv, s0, w0)

    def resid(th):
        s, w, p, q, c = th
        e = np.exp(-s * tau)
        return e * (p * np.cos(w * tau) + q * np.sin(w * tau)) + c - xv

    def jac(th):
        s, w, p, q, c = th
        e, co, si = np.exp(-s * tau), np.cos(w * tau), np.sin(w * tau)
        g = p * co + q * si
        return np.column_stack([-tau * e * g, tau * e * (q * co - p * si), e * co, e * si, np.ones_like(tau)])

    sol = least_squares(resid, [s0, w0, p0, q0, c0], jac=jac, method="lm", x_scale="jac",
                        xtol=1e-12, ftol=1e-12, gtol=1e-12)
    sig, wd, p, q, c = (float(v) for v in sol.x)
    if wd < 0:  # the same curve with the sign of w flipped
        wd, q = -wd, -q
    res = -resid([sig, wd, p, q, c])
    dof = tv.size - 5
    s2 = float(res @ res) / dof
    J = jac([sig, wd, p, q, c])
    cov5 = s2 * np.linalg.pinv(J.T @ J)
    cov = cov5[:2, :2]
    amp, phase = math.hypot(p, q), math.atan2(-q, p)
    noise = math.sqrt(s2)

    if span * wd / (2 * math.pi) < _MIN_CYCLES:
        raise ParameterError("t", f"{span:g} s", f"record spans {span * wd / (2 * math.pi):.2g} cycles of the "
                             f"fitted frequency; need at least {_MIN_CYCLES:g}")

    ld = _log_decrement(_extrema(tau, xv, max(sig, 0.0), wd, amp, phase, noise), c) if sig > 0 else None
    if ld is None:
        log_dec = log_dec_se = math.nan
        peaks = np.zeros((0, 2))
    else:
        s_p, s_p_se, half, half_se, dof_p, peaks = ld
        log_dec = 2.0 * half * s_p
        # first order, sigma and half period independent
        log_dec_se = 2.0 * math.hypot(half * s_p_se, s_p * half_se)

    if method == "log-decrement":
        if ld is None:
            raise ParameterError("x", f"{len(peaks)} peaks", "too few peaks stand clear of the noise for the "
                                 "log decrement (need at least three extrema in succession)")
        sig = s_p
        wd = math.pi / half
        cov = np.diag([s_p_se**2, (math.pi * half_se / half**2) ** 2])
        dof = dof_p
        p, q, c = (float(v) for v in _linear(tau, xv, sig, wd)[0])
        amp, phase = math.hypot(p, q), math.atan2(-q, p)
        res = xv - _basis(tau, sig, wd) @ np.array([p, q, c])

    if not sig > 0:
        raise ParameterError("x", f"sigma = {sig:.4g} 1/s", "record does not decay: the fitted decay rate "
                             "must be > 0")

    sig_se = math.sqrt(cov[0, 0])
    wd_se = math.sqrt(cov[1, 1])
    tq = _t95(dof)
    ci = (sig - tq * sig_se, sig + tq * sig_se)
    wn, wn_se, zeta, zeta_se = _derived(sig, wd, cov)

    factor, unit = (2.0 * m, "N s/m") if m is not None else (2.0 * inert, "N m s/rad") if inert is not None \
        else (None, None)
    return DecayFit(
        method=method, sigma=sig, sigma_stderr=sig_se, sigma_ci95=ci,
        damped_frequency=wd, damped_frequency_stderr=wd_se,
        natural_frequency=wn, natural_frequency_stderr=wn_se,
        damping_ratio=zeta, damping_ratio_stderr=zeta_se,
        log_decrement=log_dec, log_decrement_stderr=log_dec_se,
        amplitude=amp, phase=phase, offset=c,
        damping_coefficient=None if factor is None else factor * sig,
        damping_coefficient_stderr=None if factor is None else factor * sig_se,
        damping_coefficient_ci95=None if factor is None else (factor * ci[0], factor * ci[1]),
        damping_unit=unit, mass=m, inertia=inert, covariance=cov, peaks=peaks,
        t=tv, x=xv, residuals=res, rms_residual=float(np.sqrt(np.mean(res**2))), dof=dof,
    )


# ---------------------------------------------------------------------- CSV input

def read_columns(path: str | Path, names: Sequence[str]) -> dict[str, np.ndarray]:
    """Numeric columns of a CSV file with a header row.

    The first line that is neither blank nor a comment (``#`` first) is the
    header; it must name every column in ``names`` (case and surrounding
    spaces ignored; other columns are allowed and not read).  Every later
    line that is not blank or a comment is a data row with as many fields as
    the header, and each requested field must be a finite number (parsed by
    ``float``; nothing is evaluated).

    Parameters
    ----------
    path : str or Path
        The file (UTF-8; a byte-order mark is accepted).
    names : sequence of str
        The columns to return, e.g. ``("added_mass", "frequency")``.

    Returns
    -------
    dict of str to ndarray
        One float array per requested name, in file order.

    Raises
    ------
    ConfigError
        The file cannot be read, has no header or no data rows, lacks a
        column, or has a bad row; the message names the file and the line
        number, e.g. ``tests.csv line 7: 'abc' is not a number (column frequency)``.
    """
    path = Path(path)
    names = [str(n).strip().lower() for n in names]
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a UTF-8 text file") from None
    header: list[str] | None = None
    cols: list[int] = []
    data: list[list[float]] = []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in next(csv.reader([line]))]
        if header is None:
            header = [f.lower() for f in fields]
            dup = sorted({h for h in header if header.count(h) > 1 and h})
            if dup:
                raise ConfigError(f"{path} line {lineno}: column {dup[0]!r} appears twice in the header")
            missing = [n for n in names if n not in header]
            if missing:
                raise ConfigError(f"{path} line {lineno}: header has no column {', '.join(map(repr, missing))} "
                                  f"(need {','.join(names)}; got {','.join(fields)})")
            cols = [header.index(n) for n in names]
            continue
        if len(fields) != len(header):
            raise ConfigError(f"{path} line {lineno}: {len(fields)} fields, the header has {len(header)}")
        row = []
        for n, j in zip(names, cols):
            cell = fields[j]
            try:
                v = float(cell)
            except ValueError:
                raise ConfigError(f"{path} line {lineno}: {cell!r} is not a number (column {n})") from None
            if not math.isfinite(v):
                raise ConfigError(f"{path} line {lineno}: {cell!r} is not a finite number (column {n})")
            row.append(v)
        data.append(row)
    if header is None:
        raise ConfigError(f"{path}: empty file (need a header row {','.join(names)})")
    if not data:
        raise ConfigError(f"{path}: no data rows after the header")
    arr = np.array(data, dtype=float)
    return {n: arr[:, i].copy() for i, n in enumerate(names)}


# ---------------------------------------------------- effective blade mass (p. 9)

_MATCH = ("damped", "natural")


def _pylon_root(rotor: PhysicalRotor) -> complex:
    """The x-pylon root of the characteristic equation at zero rotor speed, per ``w_r``.

    Found by continuation in the coupling ``A3``: at ``A3 = 0`` the blades do
    not move the pylon and the x-pylon root is the one nearest
    ``sqrt(1 - lambda_x^2/4) + i lambda_x/2`` (the uncoupled damped pylon,
    ``K_x``, ``M_x``, ``B_x``, in units of ``w_r``); it is followed to the
    rotor's ``A3`` by nearest-neighbour matching, with the step halved until
    the match is unambiguous (the nearest root at most a quarter as far as any
    other distinct root).
    """
    nd = rotor.to_rotor()
    lam = nd.lambda_x
    # At omega = 0 nothing couples x and y: the x pylon and the blades' cyclic
    # lag mode that moves the hub in x form a system the y pylon does not enter.
    # Giving y the x values makes the pylon isotropic: the x roots are unchanged,
    # the y roots become their exact twins instead of near neighbours.
    nd = nd.replace(s=1.0, mu=1.0, lambda_y=lam)

    def roots_at(a3: float) -> np.ndarray:
        return CharacteristicPolynomial(nd.replace(A3=a3)).roots(0.0)[0]

    def nearest(roots: np.ndarray, prev: complex) -> tuple[complex, bool]:
        d = np.abs(roots - prev)
        best = complex(roots[int(np.argmin(d))])
        # a degenerate twin (x and y modes of an isotropic pylon) is the same root
        other = d[np.abs(roots - best) > 1e-7 * (1.0 + abs(best))]
        return best, other.size == 0 or d.min() <= 0.25 * other.min()

    prev, _ = nearest(roots_at(0.0), complex(math.sqrt(max(1.0 - lam * lam / 4.0, 0.0)), lam / 2.0))
    frac, step = 0.0, 1.0
    while frac < 1.0:
        step = min(step, 1.0 - frac)
        cand, clear = nearest(roots_at(nd.A3 * min(frac + step, 1.0)), prev)
        if clear or step < 1e-3:
            prev, frac, step = cand, frac + step, 2.0 * step
        else:
            step *= 0.5
    return prev


def _match(match: str) -> str:
    if match not in _MATCH:
        raise ParameterError("match", match, f"must be one of {', '.join(_MATCH)}")
    return match


def pylon_frequency(rotor: PhysicalRotor, *, match: str = "damped") -> float:
    """The theory's x-pylon frequency at zero rotor speed [rad/s].

    The x-pylon root ``w_f`` of the characteristic equation (eq. 31; for one
    or two blades the rotating-frame determinant, the same at ``omega = 0``)
    at ``omega = 0``, in rad/s: the mode in which the pylon moves in x with the
    blades free to lag on their hinges (lag springs and dampers acting) while
    the rotor is at rest.  The root is identified by continuation from the
    uncoupled pylon (``A3 = 0``).

    Parameters
    ----------
    rotor : PhysicalRotor
        The rotor on its pylon.
    match : {"damped", "natural"}
        ``"damped"`` (default): ``Re(w_f) w_r``, the frequency at which the
        pylon rings in a free-decay or tap test.  ``"natural"``:
        ``|w_f| w_r``, the undamped natural frequency of the mode
        (``sqrt(K/M)`` for one degree of freedom); the two are equal without
        damping.

    Returns
    -------
    float
        Frequency in rad/s.

    References
    ----------
    .. [1] R. P. Coleman, NACA ARR 3G29 (1943), p. 9, and eq. 31.
    """
    if not isinstance(rotor, PhysicalRotor):
        raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
    root = _pylon_root(rotor)
    value = root.real if _match(match) == "damped" else abs(root)
    return float(value * rotor.reference_frequency)


def effective_blade_mass(rotor: PhysicalRotor, measured_frequency: float, *, match: str = "damped") -> float:
    """Blade mass that makes the theory give the measured pylon frequency at zero rotor speed.

    The report (p. 9) allows for blade flexibility by "an effective blade mass
    that makes the theory give the measured pylon frequency at zero rotor
    speed".  What is matched is :func:`pylon_frequency`: the x-pylon root of
    the characteristic equation at ``omega = 0``, in rad/s (by default its real
    part, the ringing frequency), with the blades on their hinges.  The
    reference frequency ``w_r = sqrt(K_x / (m_x + n m_b))`` itself changes
    with ``m_b``, so the frequency in rad/s, not per ``w_r``, is matched.

    Only ``blade_mass`` changes.  The blade geometry is kept: hinge offset
    ``a``, centre-of-mass offset ``b`` and radius of gyration ``r`` (so the
    inertia ``I = m_b (b^2 + r^2)`` scales with ``m_b``; a rotor given by
    ``blade_inertia`` is first converted to its ``r``), and so are the pylon
    (``m_x``, ``m_y``, ``K_x``, ``K_y``, dampers) and the lag spring and
    damper.

    The x-pylon root is followed by continuation in the coupling ``A3`` from
    the uncoupled pylon (``A3 = 0``), so it keeps its identity when a lag mode
    is near.  Blade masses from ``1e-6`` to ``1e6`` times the rotor's are
    searched on a logarithmic grid and the match is refined by Brent's method
    to full precision; if several blade masses reproduce the frequency
    (possible with a stiff lag spring) the one nearest the rotor's
    ``blade_mass`` (in ratio) is returned.  Without a lag spring the frequency
    falls monotonically from about ``sqrt(K_x/m_x)`` as ``m_b`` grows and the
    match is unique.

    Parameters
    ----------
    rotor : PhysicalRotor
        The rotor with its nominal blade mass.
    measured_frequency : float
        Measured pylon frequency in x at zero rotor speed [rad/s].
    match : {"damped", "natural"}
        Which frequency of the root is compared, see :func:`pylon_frequency`.

    Returns
    -------
    float
        The effective blade mass ``m_b`` [kg].

    Raises
    ------
    ParameterError
        ``measured_frequency`` not a finite number > 0, an unknown ``match``,
        or no blade mass in the searched range reproduces the frequency (the
        message gives the range the theory spans).

    References
    ----------
    .. [1] R. P. Coleman, NACA ARR 3G29 (1943), p. 9, "measuring the physical
       parameters".
    """
    if not isinstance(rotor, PhysicalRotor):
        raise ParameterError("rotor", rotor, "must be a PhysicalRotor")
    target = _positive_scalar("measured_frequency", measured_frequency)
    _match(match)
    base = replace(rotor, blade_radius_of_gyration=rotor.radius_of_gyration, blade_inertia=None)
    m0 = rotor.blade_mass

    def miss(mb: float) -> float:
        try:
            return pylon_frequency(replace(base, blade_mass=float(mb)), match=match) - target
        except ParameterError:  # e.g. A3 >= mu/2 for a light pylon in y
            return math.nan

    grid = np.geomspace(m0 * 1e-6, m0 * 1e6, 49)
    f = np.array([miss(mb) for mb in grid])
    roots = [float(grid[i]) for i in np.flatnonzero(f == 0)]
    for i in range(grid.size - 1):
        if math.isfinite(f[i]) and math.isfinite(f[i + 1]) and f[i] * f[i + 1] < 0:
            roots.append(brentq(miss, grid[i], grid[i + 1], xtol=1e-300, rtol=4 * np.finfo(float).eps,
                                maxiter=200))
    if not roots:
        ok = f[np.isfinite(f)] + target
        span = f"{ok.min():.6g} .. {ok.max():.6g} rad/s" if ok.size else "nothing"
        raise ParameterError("measured_frequency", measured_frequency,
                             f"no blade mass in [{grid[0]:.3g}, {grid[-1]:.3g}] kg makes the theory give this "
                             f"pylon frequency at zero rotor speed (it spans {span} there)")
    return float(min(roots, key=lambda mb: abs(math.log(mb / m0))))
