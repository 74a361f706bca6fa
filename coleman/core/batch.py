"""Stability of many rotors at many speeds in one vectorised call.

The constant-coefficient cases (``n >= 3`` blades on any pylon; ``n = 1, 2``
on an isotropic pylon) use the characteristic polynomials of
:mod:`coleman._generated.polynomials` (eq. 31 for ``n >= 3``; eq. 32 on an
isotropic pylon; the rotating-frame determinants of eqs. 33 and 38 for
``n = 1, 2``), combined in ``s`` and deflated of structural zero roots as
:class:`~coleman.core.polynomial.CharacteristicPolynomial` does, for all points at
once and with no Python loop over points.  Two root-finding methods
(:data:`METHODS`):

``method="bairstow"`` (default)
    1. per rotor, each coefficient as a polynomial in ``omega``
       (:func:`coleman.core.omega_series.omega_tables`: the generated code run
       once over a polynomial ring), so a point costs a short Horner scheme;
    2. with ``lambda = i w`` the polynomial has real coefficients (eq. 31 and
       the rotating-frame determinants alternate real and imaginary
       coefficients; on an isotropic pylon eq. 32 is multiplied by its
       conjugate, which has the conjugate roots and the same growth rates);
    3. its quadratic factors are tracked along each rotor's sorted speeds:
       extrapolated from the previous speeds, refined by Bairstow's method
       (:func:`coleman.core.polyroots.converge`: four steps, then the points not
       yet converged go on alone, up to eight) and accepted only when converged to
       ``d`` distinct roots (:func:`coleman.core.polyroots.accepted`); a point that
       fails is rescued by the Aberth-Ehrlich method; the first speed, and any
       point that fails both, is solved by companion eigenvalues.
       ``g`` is the largest real part of the factors' roots.
``method="eigvals"``
    The single-rotor arithmetic: companion eigenvalues of the polynomial in
    ``w`` at every point (one ``numpy.linalg.eigvals`` call per chunk).

Both agree with the single-rotor path to ~1e-13 on random sets (the tests
require 1e-12); at a double root (``omega = 0``, the ends of undamped
unstable ranges) every method carries the conditioning error, ~1e-11.

:func:`verdicts` gives the verdicts alone, without roots: a vectorised
Routh-Hurwitz test (:func:`coleman.core.hurwitz.right_of`) of the real polynomial
at ``Re lambda = tol``; points where it is unclear are decided by eigenvalues,
never called stable.

Growth rate and verdict: ``g = max(-Im w)`` in units of ``w_r`` (Coleman's
convention, a motion ``e^{i w t}`` grows when ``Im w < 0``); a point is
unstable when ``g > growth_tolerance(damped)``
(:func:`coleman.core.verdict.growth_tolerance`).

One or two blades on an anisotropic pylon have periodic coefficients and need
Floquet analysis.  :func:`stability` never answers those with a
constant-coefficient result: by default it computes their growth rates with
:func:`coleman.floquet.batch_rows.floquet_growth` (one rotor at a time,
chunks of speeds); ``floquet=False`` raises
:class:`~coleman.errors.FloquetRequired` instead, and a callable replaces the
Floquet routine.

Layers: the core may not import :mod:`coleman.floquet` (the import-linter
layers contract of ``pyproject.toml``), so the Floquet routine is *received*,
never imported: the ``floquet`` argument, or the default that the package
root :mod:`coleman` (above every layer) registers on import with
:func:`coleman.core.batch_floquet.use_floquet`.

This module is the entry point; the work is split by what it holds:
:mod:`~coleman.core.rotor_batch` (:class:`RotorBatch`, :func:`as_batch`, the
speed grids), :mod:`~coleman.core.batch_polynomials` (paths, coefficients,
``omega`` tables), :mod:`~coleman.core.batch_growth` (:func:`growth_rates`:
the Bairstow march and the eigenvalue path), :mod:`~coleman.core.batch_verdicts`
(:func:`verdicts`: Routh-Hurwitz) and :mod:`~coleman.core.batch_floquet` (the
Floquet rows).  Theory: ``docs/theory.md``, "The characteristic determinant
(eq. 31)" and "Where the theory stops".
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..errors import ParameterError
from .batch_floquet import floquet_rows, use_floquet
from .batch_growth import CHUNK_POINTS, METHODS, growth_rates
from .batch_verdicts import verdicts
from .rotor_batch import PARAMETERS, RotorBatch, as_batch, batch_speeds

__all__ = ["PARAMETERS", "RotorBatch", "BatchStability", "as_batch", "stability", "growth_rates", "verdicts",
           "use_floquet", "METHODS", "CHUNK_POINTS"]


@dataclass(frozen=True, eq=False)
class BatchStability:
    """Growth rates and verdicts of many rotors at many speeds (from :func:`stability`).

    Attributes
    ----------
    batch : RotorBatch
        The rotors.
    omega : ndarray, shape (R, S)
        Speeds in units of ``w_r`` (each rotor's own ``w_r``).
    growth : ndarray, shape (R, S)
        Largest growth rate ``max(-Im w)`` per ``w_r``.
    unstable : ndarray of bool, shape (R, S)
        ``growth > tolerance`` (:func:`coleman.core.verdict.growth_tolerance`).
    tolerance : ndarray, shape (R,)
        Verdict tolerance of each rotor.
    floquet : ndarray of bool, shape (R,)
        Rotors answered by the Floquet path.
    solved_by : dict
        Points of the constant-coefficient rotors by root-finding method:
        ``"eigenvalues"`` (companion eigenvalues: each rotor's first speed,
        and the fallbacks), ``"aberth"`` (rescued by the Aberth-Ehrlich
        method after Bairstow's failed), ``"bairstow"`` (the rest).
    """

    batch: RotorBatch
    omega: np.ndarray
    growth: np.ndarray
    unstable: np.ndarray
    tolerance: np.ndarray
    floquet: np.ndarray
    solved_by: dict = field(default_factory=dict)

    @property
    def any_unstable(self) -> np.ndarray:
        """Per rotor: unstable at some speed."""
        return np.any(self.unstable, axis=1)

    @property
    def max_growth(self) -> np.ndarray:
        """Per rotor: the largest growth rate over its speeds (grid maximum)."""
        return np.max(self.growth, axis=1)

    def to_dict(self) -> dict:
        """JSON-ready lists: parameters, speeds, growth rates, verdicts, tolerances."""
        return {"parameters": self.batch.to_dict(), "omega": self.omega.tolist(), "growth": self.growth.tolist(),
                "unstable": self.unstable.tolist(), "tolerance": self.tolerance.tolist(),
                "floquet": self.floquet.tolist()}

    def plot(self, ax=None, max_lines: int = 50):
        """Growth rate against speed for (up to ``max_lines``) rotors; unstable points marked.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Axes to draw on; a new figure when ``None``.
        max_lines : int
            Rotors drawn at most (the first ones).

        Returns
        -------
        list
            The matplotlib artists drawn.
        """
        from ..plotting.sweeps import plot_batch

        return plot_batch(self, ax=ax, max_lines=max_lines)


def stability(params, speeds, *, method: str = "bairstow", floquet: Callable | bool | None = None,
              chunk_points: int = CHUNK_POINTS, engine: str | None = None) -> BatchStability:
    """Largest growth rates and stability verdicts of many rotors at many speeds, vectorised.

    Parameters
    ----------
    params : RotorBatch, Rotor, sequence of Rotor, or mapping of arrays
        The rotors (see :func:`~coleman.core.rotor_batch.as_batch`); ``R`` of them.
    speeds : array_like
        Rotor speeds ``omega / w_r``: shape ``(S,)`` for the same speeds for
        every rotor, or ``(R, S)`` for each rotor's own.
    method : {"bairstow", "eigvals"}
        Root-finding of the constant-coefficient rotors (:func:`growth_rates`).
    floquet : None, True, False or callable
        For rotors with one or two blades on an anisotropic pylon (periodic
        coefficients).  ``None`` or ``True`` (default): the registered
        routine, :func:`coleman.floquet.batch_rows.floquet_growth` (one rotor
        at a time, slow: milliseconds per speed; module notes).  ``False``: such rotors raise
        :class:`~coleman.errors.FloquetRequired`.  A callable
        ``floquet(row, omega) -> growth``, with ``row`` the rotor's
        parameters (:meth:`RotorBatch.row`) and ``omega`` a 1-D array of
        speeds, returns ``max(-Im w)`` per ``w_r`` (the Floquet exponents'
        largest real part), one per speed.
    chunk_points : int
        Points per vectorised eigenvalue call (memory bound).
    engine : {"auto", "numba", "numpy"}, optional
        Who runs the Bairstow march (:func:`growth_rates`; ``None`` reads ``COLEMAN_ROOTS_ENGINE``, unset:
        ``"auto"``, numba when installed, the ``fast`` extra, and the batch large enough to repay its start-up).

    Returns
    -------
    BatchStability

    Raises
    ------
    FloquetRequired
        When some rotor needs Floquet analysis and ``floquet=False``.

    Notes
    -----
    The roots are those of eq. 31 (``n >= 3``), eq. 32 with its mirror
    (isotropic pylon) or eqs. 33/38 (``n = 1, 2``, rotating frame; the growth
    rate is the same in either frame).  ``method="eigvals"`` computes them as
    :meth:`coleman.core.polynomial.CharacteristicPolynomial.roots` does;
    ``"bairstow"`` as described in the module notes.

    Examples
    --------
    >>> from coleman.models import worked_example
    >>> res = stability([worked_example()], [1.0, 1.7, 2.5])
    >>> res.unstable.tolist()
    [[False, True, False]]
    """
    if method not in METHODS:
        raise ParameterError("method", method, f"must be one of {METHODS}")
    batch = as_batch(params)
    om = batch_speeds(speeds, len(batch))
    fl = batch.floquet
    growth = np.empty(om.shape)
    constant = np.flatnonzero(~fl)
    counts = {"eigenvalues": 0, "aberth": 0}
    if constant.size:
        growth[constant] = growth_rates(batch.take(constant), om[constant], method=method, chunk_points=chunk_points,
                                        counts=counts, engine=engine)
    counts["bairstow"] = constant.size * om.shape[1] - counts["eigenvalues"] - counts["aberth"]
    if np.any(fl):
        idx = np.flatnonzero(fl)
        growth[idx] = floquet_rows(batch.take(idx), om[idx], floquet)
    tol = batch.tolerance
    return BatchStability(batch, np.array(om), growth, growth > tol[:, None], tol, fl, counts)
