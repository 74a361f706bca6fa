"""Peak picking on a hub frequency response: the starting values of the modal fit.

Each resonance peak of ``|H|`` that rises at least 3 dB above its
surroundings gives a mode: its frequency is the peak's, its damping ratio the
half-power bandwidth ``zeta = (w_2 - w_1) / (2 w_p)`` and its modal mass the
peak height of a single mode, ``|H|_max = 1 / (2 m zeta w_p^2)``
(docs/file_formats.md, "Hub frequency response").  These are the starting
values of :func:`coleman.identify.modal.modal_fit`, which refines them.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.signal import find_peaks

from ..errors import ParameterError
from ..rotor.speed import to_hz

__all__ = ["HALF_POWER", "MIN_BAND_POINTS", "pick_peaks"]

HALF_POWER = 0.5 * math.log(2.0)
"""``ln sqrt(2)``: the half-power drop (3 dB) of ``ln |H|``."""

MIN_BAND_POINTS = 3
"""Samples needed inside each half-power band for the mode to be resolved."""


def _crossing(w: np.ndarray, y: np.ndarray, p: int, level: float, step: int) -> float:
    """Frequency where ``y`` first falls to ``level`` going from index ``p`` in direction ``step``.

    Linear interpolation of ``ln |H|`` between the two samples on either side;
    NaN when the end of the record comes first.
    """
    i = p
    while 0 <= i + step < y.size:
        j = i + step
        if y[j] <= level:
            f = (y[i] - level) / (y[i] - y[j])
            return float(w[i] + f * (w[j] - w[i]))
        i = j
    return math.nan


def pick_peaks(w: np.ndarray, h: np.ndarray, modes: int | None) -> np.ndarray:
    """Half-power estimates ``(w_p, m, zeta)`` of the resonance peaks of a receptance.

    Parameters
    ----------
    w : ndarray, shape (N,)
        Frequencies [rad/s], strictly increasing.
    h : ndarray of complex, shape (N,)
        Receptance [m/N].
    modes : int or None
        Number of modes wanted: the most prominent peaks; ``None``: every
        peak at least 3 dB prominent.

    Returns
    -------
    ndarray, shape (K, 3)
        One row per mode, in increasing frequency: peak frequency [rad/s],
        modal mass [kg], damping ratio.

    Raises
    ------
    ParameterError
        No peak, fewer peaks than ``modes``, or fewer than
        :data:`MIN_BAND_POINTS` samples in a peak's half-power band.
    """
    y = np.log(np.abs(h))
    idx, props = find_peaks(y, prominence=HALF_POWER)
    band = f"{to_hz(w[0]):.4g} .. {to_hz(w[-1]):.4g} Hz"
    if idx.size == 0:
        raise ParameterError("magnitude", f"{w.size} points in {band}",
                             "no resonance peak stands 3 dB or more above its surroundings "
                             "(a peak at either end of the record is not resolved)")
    if modes is not None and modes > idx.size:
        raise ParameterError("modes", modes, f"only {idx.size} resonance peak(s) stand 3 dB or more above their "
                             f"surroundings in {band} (at {', '.join(f'{to_hz(w[i]):.4g}' for i in idx)} Hz)")
    if modes is not None:
        keep = np.sort(np.argsort(-props["prominences"], kind="stable")[:modes])
        idx = idx[keep]
    rows = []
    for p in idx:
        level = y[p] - HALF_POWER
        w1, w2 = _crossing(w, y, p, level, -1), _crossing(w, y, p, level, +1)
        # both exist for a 3 dB prominent peak; guard anyway (one side: assume symmetry)
        if math.isnan(w1):
            w1 = 2 * w[p] - w2
        if math.isnan(w2):
            w2 = 2 * w[p] - w1
        inside = int(np.count_nonzero((w >= w1) & (w <= w2)))
        if inside < MIN_BAND_POINTS:
            raise ParameterError("frequency", f"{inside} point(s) in the half-power band "
                                 f"{to_hz(w1):.4g} .. {to_hz(w2):.4g} Hz of the peak at {to_hz(w[p]):.4g} Hz",
                                 f"too few points for this mode: need at least {MIN_BAND_POINTS} "
                                 "(measure more finely around the resonance)")
        wp = float(w[p])
        zeta = (w2 - w1) / (2.0 * wp)
        mass = 1.0 / (2.0 * zeta * wp * wp * abs(h[p]))
        rows.append((wp, mass, zeta))
    return np.array(rows, dtype=float)
