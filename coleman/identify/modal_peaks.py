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
from scipy.signal import find_peaks

from ..errors import ParameterError
from ..rotor.speed import to_hz

__all__ = ["HALF_POWER", "MIN_BAND_POINTS", "NOISE_PROMINENCE", "noise_level", "pick_peaks"]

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
    idx, props = find_peaks(y, prominence=floor)
    band = f"{to_hz(w[0]):.4g} .. {to_hz(w[-1]):.4g} Hz"
    if idx.size == 0:
        raise ParameterError("magnitude", f"{w.size} points in {band}",
                             f"no resonance peak stands {_db(floor)} or more above its surroundings "
                             "(a peak at either end of the record is not resolved)")
    if modes is not None and modes > idx.size:
        raise ParameterError("modes", modes, f"only {idx.size} resonance peak(s) stand 3 dB or more above their "
                             f"surroundings in {band} (at {', '.join(f'{to_hz(w[i]):.4g}' for i in idx)} Hz)")
    if modes is not None:
        keep = np.sort(np.argsort(-props["prominences"], kind="stable")[:modes])
        idx = idx[keep]
        props = {k: v[keep] for k, v in props.items()}
    rows = []
    for p, lo, hi in zip(idx, props["left_bases"], props["right_bases"]):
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
