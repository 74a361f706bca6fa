"""Peak picking on a hub frequency response: the starting values of the modal fit.

Each resonance peak of ``|H|`` that rises at least 3 dB above its
surroundings (and :data:`NOISE_PROMINENCE` noise standard deviations, unless
the number of modes is given) gives a mode: its frequency is the peak's, its
damping ratio the half-power bandwidth ``zeta = (w_2 - w_1) / (2 w_p)`` and
its modal mass the peak height of a single mode,
``|H|_max = 1 / (2 m zeta w_p^2)`` (docs/file_formats.md, "Hub frequency
response").  These are the starting values of
:func:`coleman.identify.modal.modal_fit`, which refines them.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from ..rotor.speed import to_hz

__all__ = ["HALF_POWER", "MIN_BAND_POINTS", "NOISE_PROMINENCE", "noise_level", "prominent_peaks", "pick_peaks"]

HALF_POWER = 0.5 * math.log(2.0)
"""``ln sqrt(2)``: the half-power drop (3 dB) of ``ln |H|``."""

MIN_BAND_POINTS = 3
"""Samples needed inside each fitted mode's half-power band ``w_j (1 -+ zeta_j)`` for it to be resolved."""

NOISE_PROMINENCE = 6.0
"""Without ``modes``, a peak must also stand this many noise standard deviations above its surroundings."""


def noise_level(y: np.ndarray) -> float:
    """Robust standard deviation of the noise on a smooth curve ``y`` sampled densely.

    The second difference of independent noise of standard deviation ``s`` has
    standard deviation ``sqrt(6) s``; that of a smooth curve is small except
    at a few samples (the peaks), which the median ignores.

    Parameters
    ----------
    y : ndarray, shape (N,)
        The samples (here ``ln |H|``), ``N >= 3``.

    Returns
    -------
    float
        ``1.4826 median(|y[k-1] - 2 y[k] + y[k+1]|) / sqrt(6)``.
    """
    d2 = y[:-2] - 2.0 * y[1:-1] + y[2:]
    return float(1.4826 * np.median(np.abs(d2)) / math.sqrt(6.0))


def prominent_peaks(y: np.ndarray, floor: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Local maxima of ``y`` at least ``floor`` prominent, with their prominences and bases.

    The definition of :func:`scipy.signal.find_peaks` (not imported: loading
    :mod:`scipy.signal` would double the start-up time of every ``identify``
    command): a peak is a sample higher than the one before it and not lower
    than the one after it (the middle of a flat top), not at either end; on
    each side the search runs to the first strictly higher sample or the end,
    the base is the lowest sample found, and the prominence is the peak's
    height above the higher of its two bases.

    Parameters
    ----------
    y : ndarray, shape (N,)
        The samples.
    floor : float
        Least prominence kept.

    Returns
    -------
    peaks, prominences, left_bases, right_bases : ndarray
        Indices of the peaks in increasing order, their prominences, and the
        indices of their bases.
    """
    n = y.size
    peaks = []
    i = 1
    while i < n - 1:
        if y[i - 1] < y[i]:
            j = i
            while j + 1 < n - 1 and y[j + 1] == y[i]:  # a flat top: its middle
                j += 1
            if y[j + 1] < y[i]:
                peaks.append((i + j) // 2)
                i = j
        i += 1
    out = []
    for p in peaks:
        higher = np.flatnonzero(y[:p] > y[p])
        lo = int(higher[-1]) + 1 if higher.size else 0
        left = p - int(np.argmin(y[lo:p + 1][::-1]))  # of equal minima, the one nearest the peak
        higher = np.flatnonzero(y[p + 1:] > y[p])
        hi = p + int(higher[0]) if higher.size else n - 1
        right = p + int(np.argmin(y[p:hi + 1]))
        prom = float(y[p] - max(y[left], y[right]))
        if prom >= floor:
            out.append((p, prom, left, right))
    if not out:
        empty = np.zeros(0, dtype=int)
        return empty, np.zeros(0), empty, empty
    p, prom, left, right = (np.array(c) for c in zip(*out))
    return p.astype(int), prom.astype(float), left.astype(int), right.astype(int)


def _crossing(w: np.ndarray, y: np.ndarray, p: int, level: float, step: int, stop: int) -> float:
    """Frequency where ``y`` falls to ``level`` going from index ``p`` in direction ``step`` up to ``stop``.

    The first sample at or below ``level`` whose next sample is too (a single
    dip of the noise is not the half-power point), else the first sample at or
    below it; linear interpolation of ``ln |H|`` between it and the sample
    before.  NaN when none is found before ``stop`` (the peak's base, which is
    lower than ``level`` for a peak as prominent as the half-power drop).
    """
    first = math.nan
    i = p
    while i != stop:
        j = i + step
        if y[j] <= level:
            f = (y[i] - level) / (y[i] - y[j])
            x = float(w[i] + f * (w[j] - w[i]))
            after = j + step
            if (after - stop) * step > 0 or y[after] <= level:
                return x
            if math.isnan(first):
                first = x
        i = j
    return first


def _db(ln_ratio: float) -> str:
    return f"{20.0 * ln_ratio / math.log(10.0):.3g} dB"


def pick_peaks(w: np.ndarray, h: np.ndarray, modes: int | None) -> np.ndarray:
    """Half-power estimates ``(w_p, m, zeta)`` of the resonance peaks of a receptance.

    Parameters
    ----------
    w : ndarray, shape (N,)
        Frequencies [rad/s], strictly increasing.
    h : ndarray of complex, shape (N,)
        Receptance [m/N].
    modes : int or None
        Number of modes wanted: the most prominent of the peaks at least
        3 dB prominent; ``None``: every peak at least 3 dB and
        :data:`NOISE_PROMINENCE` times :func:`noise_level` prominent (so that
        the noise makes no peaks).

    Returns
    -------
    ndarray, shape (K, 3)
        One row per mode, in increasing frequency: peak frequency [rad/s],
        modal mass [kg], damping ratio (at least half the sample spacing
        over the peak frequency: a noisy peak sample narrows the band read
        off the record).

    Raises
    ------
    ParameterError
        No peak, or fewer peaks than ``modes``.
    """
    y = np.log(np.abs(h))
    floor = HALF_POWER if modes is not None else max(HALF_POWER, NOISE_PROMINENCE * noise_level(y))
    idx, prominences, left_bases, right_bases = prominent_peaks(y, floor)
    band = f"{to_hz(w[0]):.4g} .. {to_hz(w[-1]):.4g} Hz"
    if idx.size == 0:
        raise ParameterError("magnitude", f"{w.size} points in {band}",
                             f"no resonance peak stands {_db(floor)} or more above its surroundings "
                             "(a peak at either end of the record is not resolved)")
    if modes is not None and modes > idx.size:
        raise ParameterError("modes", modes, f"only {idx.size} resonance peak(s) stand 3 dB or more above their "
                             f"surroundings in {band} (at {', '.join(f'{to_hz(w[i]):.4g}' for i in idx)} Hz)")
    if modes is not None:
        keep = np.sort(np.argsort(-prominences, kind="stable")[:modes])
        idx, left_bases, right_bases = idx[keep], left_bases[keep], right_bases[keep]
    rows = []
    for p, lo, hi in zip(idx, left_bases, right_bases):
        level = y[p] - HALF_POWER
        w1, w2 = _crossing(w, y, p, level, -1, int(lo)), _crossing(w, y, p, level, +1, int(hi))
        # both exist for a 3 dB prominent peak; guard anyway (one side: assume symmetry)
        if math.isnan(w1):
            w1 = 2 * w[p] - w2
        if math.isnan(w2):
            w2 = 2 * w[p] - w1
        wp = float(w[p])
        # noise on the peak sample narrows the band read off it: at least the local sample spacing
        spacing = float(w[min(p + 1, w.size - 1)] - w[max(p - 1, 0)])
        zeta = max(w2 - w1, spacing) / (2.0 * wp)
        mass = 1.0 / (2.0 * zeta * wp * wp * abs(h[p]))
        rows.append((wp, mass, zeta))
    return np.array(rows, dtype=float)
