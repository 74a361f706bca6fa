"""Whirl classification of a run from its window measures (docs/drillstring.md, eq. B12)."""

from __future__ import annotations

import numpy as np

__all__ = ["WHIRL_CLASSES", "classify", "FULL_CONTACT", "SYNCHRONOUS", "STEADY", "ROLLING", "BACKWARD"]

#: The classes of eq. (B12), in the order of the map's legend.
WHIRL_CLASSES = ("no contact", "forward synchronous rub", "backward whirl, rolling", "backward whirl, slipping",
                 "chaotic/intermittent")
FULL_CONTACT = 0.95
"""Wall-contact fraction from which a whirl is in full annular contact."""
SYNCHRONOUS = 0.05
"""Largest ``|lambda - 1|`` of a forward synchronous rub."""
STEADY = 0.05
"""Largest spread ``sigma_lambda / max(1, |lambda|)`` of a steady whirl."""
ROLLING = 0.05
"""Largest mean slip ``|s_t| / (R Omega)`` of rolling."""
BACKWARD = -0.05
"""Largest ``lambda`` of a backward whirl (dry whip whirls at a fraction of the shaft speed)."""


def classify(wall_fraction, whirl_ratio, whirl_spread, slip) -> np.ndarray:
    """The whirl class of each run (eq. B12).

    Parameters
    ----------
    wall_fraction : array_like
        Share of the window in wall contact.
    whirl_ratio : array_like
        ``lambda``: mean whirl rate in contact over the shaft speed (``nan`` without contact).
    whirl_spread : array_like
        ``sigma_lambda``, its standard deviation over the shaft speed.
    slip : array_like
        Mean collar slip in contact over the surface speed ``R Omega``.

    Returns
    -------
    ndarray of str
        Entries of :data:`WHIRL_CLASSES`.
    """
    f = np.asarray(wall_fraction, dtype=float)
    lam = np.nan_to_num(np.asarray(whirl_ratio, dtype=float))
    sig = np.nan_to_num(np.asarray(whirl_spread, dtype=float), nan=np.inf)
    sl = np.nan_to_num(np.asarray(slip, dtype=float), nan=np.inf)
    full = f >= FULL_CONTACT
    steady = sig < STEADY * np.maximum(1.0, np.abs(lam))
    out = np.full(f.shape, WHIRL_CLASSES[4], dtype=object)
    out[full & steady & (np.abs(lam - 1.0) < SYNCHRONOUS)] = WHIRL_CLASSES[1]
    back = full & steady & (lam < BACKWARD)
    out[back & (sl < ROLLING)] = WHIRL_CLASSES[2]
    out[back & (sl >= ROLLING)] = WHIRL_CLASSES[3]
    out[f <= 0.0] = WHIRL_CLASSES[0]
    return out.astype(str)
