"""Coleman's real and imaginary equations (report p. 29, Figs. 7-9).

At a limit of an unstable range the whirl speed ``w_f`` is real.  Splitting
eq. 31 (or eq. 32) into real and imaginary parts with ``w_f`` real gives two
curves in the ``(omega, w_f)`` plane; their intersections are the beginning
and end of each unstable range.  As the report recommends, ``w_f`` is chosen
and each equation -- a real polynomial in ``omega`` -- is solved for
``omega`` exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._generated import polynomials as gen
from ..core.analysis import stability
from ..core.curves import adaptive_points, join_segments, link_points
from ..errors import ParameterError
from ..core.polynomial import CharacteristicPolynomial, batched_roots
from ..rotor.nondimensional import Rotor

__all__ = ["RealImaginaryCurves", "real_imaginary_curves"]


@dataclass(frozen=True)
class RealImaginaryCurves:
    """The real and imaginary equations of one rotor and their intersections.

    Attributes
    ----------
    rotor : Rotor
    real, imaginary : list of ndarray ``(3, m)``
        Segments; rows ``w_f`` (the parameter), ``omega``, ``w_f``.
    intersections : list of tuple
        ``(omega, w_f)`` of the range limits, from the core analysis
        (Coleman's method, :func:`coleman.core.range_ends.refine_boundary`).
    """

    rotor: Rotor
    real: list[np.ndarray]
    imaginary: list[np.ndarray]
    intersections: list[tuple[float, float]]
    omega_max: float

    def to_csv(self) -> str:
        """Every curve point as CSV: ``equation, segment, omega, w_f``.

        ``equation`` is ``real``, ``imaginary`` or ``intersection`` (the range limits).
        """
        lines = ["equation,segment,omega,w_f"]
        for name, segs in (("real", self.real), ("imaginary", self.imaginary)):
            for k, seg in enumerate(segs):
                lines += [f"{name},{k},{o:.12g},{w:.12g}" for _, o, w in seg.T]
        lines += [f"intersection,0,{o:.12g},{w:.12g}" for o, w in self.intersections]
        return "\n".join(lines) + "\n"

    def plot(self, ax=None):
        """Draw both equations and their intersections (Figs. 7-9); see :mod:`coleman.plotting.real_imaginary`.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Axes to draw on; a new figure when ``None``.

        Returns
        -------
        list
            The matplotlib artists drawn.
        """
        from ..plotting.real_imaginary import plot_real_imaginary

        return plot_real_imaginary(self, ax=ax)


def _omega_polynomials(poly: CharacteristicPolynomial, w: np.ndarray) -> np.ndarray:
    r = poly.rotor
    if poly.mirrored:
        return gen.isotropic_omega(w, r.A1, r.A2, r.A3, r.lambda_x, r.lambda_beta, r.lambda_a)[0]
    return poly.combine_s(gen.fixed_frame_omega(w, r.A1, r.A2, r.A3, r.mu, r.lambda_x, r.lambda_y,
                                                r.lambda_beta, r.lambda_a))


def _real_roots(c: np.ndarray, w: np.ndarray, omega_max: float):
    c = np.asarray(c, dtype=float)
    # drop identically-zero leading coefficients, then solve row by row in bulk
    while c.shape[1] > 1 and np.all(np.abs(c[:, 0]) <= 1e-14 * np.max(np.abs(c), axis=1)):
        c = c[:, 1:]
    ok = np.abs(c[:, 0]) > 1e-14 * np.max(np.abs(c), axis=1)
    om = batched_roots(c[ok])
    ww = np.repeat(w[ok][:, None], om.shape[1], axis=1)
    keep = (np.abs(om.imag) <= 1e-9 * (1 + np.abs(om))) & (om.real >= 0) & (om.real <= omega_max)
    return ww[keep], om.real[keep]


def real_imaginary_curves(rotor: Rotor, omega_max: float = 3.0, w_max: float = 2.0,
                          samples: int = 800) -> RealImaginaryCurves:
    """Real and imaginary equations of eq. 31/32 for a damped rotor (Figs. 7-9).

    Parameters
    ----------
    rotor : Rotor
        ``n >= 3`` blades.
    omega_max, w_max : float
        Plot extent in ``omega`` and ``|w_f|``.
    samples : int
        Values of ``w_f`` at which both equations are solved for ``omega``.
    """
    if rotor.blades < 3:
        raise ParameterError("blades", rotor.blades, "the real/imaginary construction uses eq. 31 (n >= 3)")
    poly = CharacteristicPolynomial(rotor)
    step = 0.01 * max(omega_max, w_max)
    curves = []
    for part in (np.real, np.imag):
        def points(w, part=part):
            ww, om = _real_roots(part(_omega_polynomials(poly, w)), w, 1.2 * omega_max)
            return ww, om, ww

        t, om, ww = adaptive_points(points, np.linspace(-w_max, w_max, samples), step)
        curves.append(join_segments(link_points(t, om, ww, 2 * step), 2 * step))
    res = stability(rotor, omega_max)
    inter = [(b.omega, b.frequency) for r in res.unstable_ranges for b in (r.start, r.end) if b is not None]
    return RealImaginaryCurves(rotor, curves[0], curves[1], inter, float(omega_max))
