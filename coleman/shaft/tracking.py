"""One damped mode followed across spin speed (the root-finding under the threshold speed and the damped
critical speeds, docs/shafts.md, eqs. S14, S15).

A mode is a root ``s(Omega)`` of Lund's determinant (:func:`coleman.shaft.lund.determinant`).  Between two
speeds of a grid it is followed by continuation: from the root at one end, small steps in ``Omega``, each
root found by Muller's method from the extrapolated one (a step that jumps is halved).  A boundary is then
a root of a scalar function of the followed root (``Re s``, ``Im s - Omega``), found by Brent's method on a
sub-interval whose ends the continuation has found, each evaluation's root found by Muller from the
linear interpolation of those ends, so that the function is the same branch throughout.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from ..errors import ColemanError
from .lund import _muller, damped_modes
from .model import Shaft

__all__ = ["LostMode", "root_near", "follow", "boundary"]

_STEPS = 8
_JUMP = 0.15          # a continuation step may move the root by at most this fraction of its size from the guess
_XTOL = 1e-13
_MIN_STEP = 1e-7      # of the first step: below it the continuation gives up
_MAX_STEPS = 2000


class LostMode(ColemanError, RuntimeError):
    """A mode could not be followed (it meets another at a branch point, or leaves the searched region);
    on the command line one line, exit 2."""


def root_near(shaft: Shaft, spin: float, guess: complex, omega_max: float, radius: float | None = None) -> complex:
    """The root of Lund's determinant at ``spin`` nearest ``guess`` (Muller's method from ``guess``).

    Parameters
    ----------
    shaft : Shaft
    spin : float
        [rad/s].
    guess : complex
        [1/s].
    omega_max : float
        The frequency range of a full search (:func:`~coleman.shaft.lund.damped_modes`), used when Muller's
        method does not converge within ``radius`` of the guess.
    radius : float, optional
        Largest accepted distance from ``guess`` (default ``0.15 |guess|``).

    Returns
    -------
    complex
    """
    radius = _JUMP * abs(guess) if radius is None else radius
    z = _muller(shaft, spin, complex(guess), 1e-2 * abs(guess))
    if z is not None and abs(z - guess) <= radius:
        return z
    ev = damped_modes(shaft, omega_max, spin).eigenvalues
    if ev.size == 0:
        raise LostMode(f"no damped mode at {spin:g} rad/s below {omega_max:g} rad/s to follow")
    return complex(ev[np.argmin(np.abs(ev - guess))])


def follow(shaft: Shaft, start: float, z: complex, end: float, omega_max: float) -> list[tuple[float, complex]]:
    """The mode through ``z`` at the speed ``start``, followed to the speed ``end`` by continuation.

    Parameters
    ----------
    shaft : Shaft
    start, end : float
        Spin speeds [rad/s].
    z : complex
        A root at ``start``.
    omega_max : float
        As :func:`root_near`.

    Returns
    -------
    list of (float, complex)
        ``(spin, root)`` from ``start`` to ``end``.

    Raises
    ------
    LostMode
        When a step would have to shrink below ``1e-7`` of the first to stay on the mode (a branch point,
        where two modes meet, e.g. on the real axis as they become overdamped).
    """
    end = float(end)
    path = [(float(start), complex(z))]
    if end == path[0][0]:
        return path
    h0 = (end - start) / _STEPS
    h = h0
    steps = 0
    while path[-1][0] != end:
        steps += 1
        if steps > _MAX_STEPS:
            raise LostMode(f"the mode at {z:.6g} 1/s could not be followed from {start:g} to {end:g} rad/s")
        w0, z0 = path[-1]
        w1 = end if abs(end - w0) <= abs(h) * (1 + 1e-9) else w0 + h
        slope = (path[-1][1] - path[-2][1]) / (path[-1][0] - path[-2][0]) if len(path) > 1 else 0.0
        guess = z0 + slope * (w1 - w0)
        # Muller's first points as far from the guess as the root moved in the step (not a fixed fraction
        # of the root's size), so that it converges to this mode and not to a close neighbour
        zn = _muller(shaft, w1, guess, 100.0 * max(abs(guess - z0), 1e-8 * abs(z0)))
        # the extrapolation's error is second order in the step: a root farther off is another mode
        limit = _JUMP * max(abs(guess - z0), 1e-2 * abs(z0) if len(path) == 1 else 1e-6 * abs(z0))
        if zn is None or abs(zn - guess) > limit:
            if abs(h) < _MIN_STEP * abs(h0):
                raise LostMode(f"the mode at {z:.6g} 1/s is lost near {w0:g} rad/s (it meets another mode "
                               "or leaves the searched region)")
            h /= 2
            continue
        path.append((w1, complex(zn)))
        h = h * 1.5 if abs(h * 1.5) <= abs(h0) else h0
    return path


def boundary(shaft: Shaft, path, value, omega_max: float):
    """The first speed along ``path`` where ``value(spin, root)`` changes sign, by Brent's method.

    Parameters
    ----------
    shaft : Shaft
    path : list of (float, complex)
        From :func:`follow`.
    value : callable
        ``value(spin, root) -> float``.
    omega_max : float
        As :func:`root_near`.

    Returns
    -------
    (float, complex) or None
        The speed [rad/s] and the root there; ``None`` without a sign change.
    """
    for (wa, za), (wb, zb) in zip(path[:-1], path[1:]):
        fa, fb = value(wa, za), value(wb, zb)
        if fa == 0.0:
            return wa, za
        if fa * fb > 0:
            continue

        def root(w, wa=wa, za=za, wb=wb, zb=zb):
            t = (w - wa) / (wb - wa)
            return root_near(shaft, w, za + t * (zb - za), omega_max, radius=abs(zb - za) + 1e-3 * abs(za))

        w = brentq(lambda x: value(x, root(x)), wa, wb, xtol=_XTOL * max(abs(wa), abs(wb)),
                   rtol=4 * np.finfo(float).eps, maxiter=200)
        return float(w), root(w)
    return None
