"""The result of a modal fit of a hub frequency response: modes, intervals, the record fitted.

:class:`ModalFit` is what :func:`coleman.identify.modal.modal_fit` returns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..rotor.speed import speed_point, to_hz
from ._common import _jsonable

__all__ = ["RESPONSES", "ModalFit", "receptance_model"]

RESPONSES: dict[str, tuple[int, str]] = {
    "receptance": (0, "m/N"),
    "mobility": (1, "m/(N s)"),
    "accelerance": (2, "m/(N s^2)"),
}
"""Measured response -> (power ``k`` of ``i w`` that turns receptance into it, its SI unit).

Receptance is displacement per unit force, mobility velocity per unit force
(``i w H``), accelerance acceleration per unit force (``(i w)^2 H = -w^2 H``)."""


def receptance_model(w, frequency, modal_mass, damping_ratio, upper_residual: float = 0.0,
                     lower_residual: float = 0.0) -> np.ndarray:
    """The receptance of the modal model (docs/file_formats.md, "Hub frequency response").

    ``H(w) = sum_j 1 / (m_j (w_j^2 - w^2 + 2 i zeta_j w_j w)) + R_u - R_l / w^2``

    Parameters
    ----------
    w : array_like
        Frequencies [rad/s], ``> 0``.
    frequency, modal_mass, damping_ratio : array_like, shape (K,)
        ``w_j`` [rad/s], ``m_j`` [kg] and ``zeta_j`` of each mode.
    upper_residual : float
        ``R_u`` [m/N]: the static compliance of the modes above the band.
    lower_residual : float
        ``R_l`` [1/kg]: the inverse mass of the modes below the band.

    Returns
    -------
    ndarray of complex
        ``H`` [m/N] at each ``w``; displacement lags force (``e^{i w t}``).
    """
    w = np.asarray(w, dtype=float)[..., None]
    wj, mj, zj = (np.asarray(v, dtype=float) for v in (frequency, modal_mass, damping_ratio))
    h = np.sum(1.0 / (mj * (wj**2 - w**2 + 2j * zj * wj * w)), axis=-1)
    return h + upper_residual - lower_residual / w[..., 0] ** 2


@dataclass(frozen=True)
class ModalFit:
    """Modes fitted to a hub frequency response (docs/file_formats.md, "Hub frequency response").

    The model is ``H(w) = sum_j 1 / (m_j (w_j^2 - w^2 + 2 i zeta_j w_j w))``
    (:func:`receptance_model`), optionally plus ``R_u - R_l / w^2``; the
    hub's participation in each mode is 1 in the measured direction, so
    ``m_j`` is the modal mass seen at the hub.  Arrays of the modes are in
    increasing frequency.

    Attributes
    ----------
    frequency, frequency_stderr : ndarray, shape (K,)
        Undamped natural frequencies ``w_j`` [rad/s] and standard errors.
    frequency_ci : ndarray, shape (K, 2)
        Intervals at level :attr:`confidence`, ``w_j +- t stderr`` [rad/s].
    modal_mass, modal_mass_stderr : ndarray, shape (K,)
        ``m_j`` [kg] and standard errors.
    modal_mass_ci : ndarray, shape (K, 2)
        Intervals [kg].
    damping_ratio, damping_ratio_stderr : ndarray, shape (K,)
        ``zeta_j`` and standard errors.
    damping_ratio_ci : ndarray, shape (K, 2)
        Intervals.
    upper_residual, lower_residual : float or None
        ``R_u`` [m/N] and ``R_l`` [1/kg] when the fit had residual terms.
    upper_residual_stderr, lower_residual_stderr : float or None
        Their standard errors.
    initial : ndarray, shape (K, 3)
        The half-power estimates the fit started from: peak frequency
        [rad/s], modal mass [kg], damping ratio.
    covariance : ndarray
        Covariance of ``(w_1, m_1, zeta_1, w_2, ...)`` then ``(R_u, R_l)``.
    w : ndarray, shape (N,)
        Frequencies of the record [rad/s].
    measured : ndarray of complex, shape (N,)
        The record as given (magnitude and phase), in :attr:`response`.
    response : {"receptance", "mobility", "accelerance"}
        What the record measures (:data:`RESPONSES`).
    residuals : ndarray of complex, shape (N,)
        ``ln(H_measured / H_fitted)``: real part the log-magnitude error,
        imaginary part the phase error [rad].
    relative_noise : float
        ``s = sqrt(sum |residuals|^2 / dof)``: the estimated standard
        deviation of ``ln |H|`` and of the phase [rad].
    dof : int
        Degrees of freedom, ``2 N`` minus the number of parameters.
    frequency_unit : str
        Unit the frequencies were given in (for display only).
    confidence : float
        Level of the intervals.
    """

    frequency: np.ndarray
    frequency_stderr: np.ndarray
    frequency_ci: np.ndarray
    modal_mass: np.ndarray
    modal_mass_stderr: np.ndarray
    modal_mass_ci: np.ndarray
    damping_ratio: np.ndarray
    damping_ratio_stderr: np.ndarray
    damping_ratio_ci: np.ndarray
    upper_residual: float | None
    upper_residual_stderr: float | None
    lower_residual: float | None
    lower_residual_stderr: float | None
    initial: np.ndarray = field(repr=False)
    covariance: np.ndarray = field(repr=False)
    w: np.ndarray = field(repr=False)
    measured: np.ndarray = field(repr=False)
    residuals: np.ndarray = field(repr=False)
    response: str = "receptance"
    relative_noise: float = math.nan
    dof: int = 0
    frequency_unit: str = "rad/s"
    confidence: float = 0.95

    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return int(self.frequency.size)

    @property
    def unit(self) -> str:
        """SI unit of :attr:`measured` and of :meth:`model`."""
        return RESPONSES[self.response][1]

    def model(self, w) -> np.ndarray:
        """The fitted response (in :attr:`response`, SI) at frequencies ``w`` [rad/s].

        Parameters
        ----------
        w : array_like
            Frequencies [rad/s], ``> 0``.

        Returns
        -------
        ndarray of complex
        """
        w = np.asarray(w, dtype=float)
        h = receptance_model(w, self.frequency, self.modal_mass, self.damping_ratio,
                             self.upper_residual or 0.0, self.lower_residual or 0.0)
        return h * (1j * w) ** RESPONSES[self.response][0]

    def modes(self) -> list[dict]:
        """One JSON-ready dict per mode (frequencies as ``{"rad_s", "hz", "rpm"}``, SI units)."""
        out = []
        for j in range(self.n_modes):
            out.append({
                "frequency": speed_point(self.frequency[j]),
                "frequency_stderr": speed_point(self.frequency_stderr[j]),
                "frequency_ci": [speed_point(v) for v in self.frequency_ci[j]],
                "modal_mass": float(self.modal_mass[j]),
                "modal_mass_stderr": float(self.modal_mass_stderr[j]),
                "modal_mass_ci": [float(v) for v in self.modal_mass_ci[j]],
                "damping_ratio": float(self.damping_ratio[j]),
                "damping_ratio_stderr": float(self.damping_ratio_stderr[j]),
                "damping_ratio_ci": [float(v) for v in self.damping_ratio_ci[j]],
                "initial": {"frequency": speed_point(self.initial[j, 0]), "modal_mass": float(self.initial[j, 1]),
                            "damping_ratio": float(self.initial[j, 2])},
            })
        return out

    def to_dict(self) -> dict:
        """JSON-ready dict of the estimates (SI units; NaN becomes ``None``; the record is left out)."""
        res = None if self.upper_residual is None else {
            "upper": self.upper_residual, "upper_stderr": self.upper_residual_stderr,
            "lower": self.lower_residual, "lower_stderr": self.lower_residual_stderr}
        return _jsonable({
            "method": "modal",
            "response": self.response,
            "modes": self.modes(),
            "residual_terms": res,
            "confidence": self.confidence,
            "points": int(self.w.size),
            "band": [speed_point(self.w[0]), speed_point(self.w[-1])],
            "relative_noise": self.relative_noise,
            "dof": self.dof,
            "frequency_unit": self.frequency_unit,
            "covariance": self.covariance.tolist(),
            "units": {"frequency": "rad/s", "modal_mass": "kg", "damping_ratio": "1",
                      "relative_noise": "1 (ln |H|) and rad (phase)", "residual_terms.upper": "m/N",
                      "residual_terms.lower": "1/kg", "response": self.unit},
        })

    def to_toml(self, source: str | None = None) -> str:
        """The modes as ``[[airframe_mode]]`` tables of a rotor file, with a commented header.

        Parameters
        ----------
        source : str, optional
            The measurement's file name, quoted in the header comment.

        Returns
        -------
        str
            TOML text: ``frequency = "... Hz"``, ``modal_mass = "... kg"``,
            ``damping_ratio`` and ``hub_x = 1.0`` per mode; the intervals
            are in comments.
        """
        pct = f"{100.0 * self.confidence:.10g}%"
        what = f" of {source}" if source else ""
        lines = [
            f"# Airframe modes at the hub: modal fit{what} ({self.response}, {self.n_modes} mode(s), "
            f"{pct} intervals in the comments).",
            "# hub_x = 1.0: each mode is scaled to unit hub displacement in the measured direction, so",
            "# modal_mass is the mass the mode shows at the hub.  The direction is the measurement's: the",
            "# shaker's line of action at the hub is taken as x here.",
            "# A shake test with the blades on measures them with the airframe: convert to blades-off modes",
            "# first (docs/file_formats.md, \"Hub frequency response\", \"Blades on or off\").",
        ]
        for j in range(self.n_modes):
            f_ci = to_hz(self.frequency_ci[j])
            lines += [
                "",
                "[[airframe_mode]]",
                f'frequency = "{to_hz(self.frequency[j]):.7g} Hz"'
                f"   # {pct} interval {_g(f_ci[0])} .. {_g(f_ci[1])} Hz",
                f'modal_mass = "{self.modal_mass[j]:.7g} kg"'
                f"   # {pct} interval {_g(self.modal_mass_ci[j, 0])} .. {_g(self.modal_mass_ci[j, 1])} kg",
                f"damping_ratio = {_toml_float(self.damping_ratio[j])}"
                f"   # {pct} interval {_g(self.damping_ratio_ci[j, 0])} .. {_g(self.damping_ratio_ci[j, 1])}",
                "hub_x = 1.0",
            ]
        return "\n".join(lines) + "\n"

    def plot(self, ax=None):
        """Bode plot of the record and the fit: magnitude (log scale) and phase against frequency [Hz].

        Parameters
        ----------
        ax : pair of matplotlib.axes.Axes, optional
            Magnitude and phase axes; a new figure with both when omitted.

        Returns
        -------
        list
            The artists drawn.
        """
        from ..plotting.identify import plot_modal_fit

        return plot_modal_fit(self, ax=ax)


def _toml_float(v: float) -> str:
    s = format(float(v), ".7g")
    return s if any(c in s for c in ".einf") else s + ".0"


def _g(v: float) -> str:
    return format(float(v), ".6g") if math.isfinite(v) else "n/a"
