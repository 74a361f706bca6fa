"""Joining exactly computed curve points into continuous segments for drawing."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["link_points"]


def link_points(t: np.ndarray, x: np.ndarray, y: np.ndarray, gap: float) -> list[np.ndarray]:
    """Join points sorted by parameter ``t`` into continuous segments ``[t, x, y]``."""
    order = np.lexsort((x, t))
    t, x, y = t[order], x[order], y[order]
    segs: list[list[tuple[float, float, float]]] = []
    open_: list[int] = []
    i = 0
    while i < len(t):
        j = i
        while j < len(t) and t[j] == t[i]:
            j += 1
        pts = list(range(i, j))
        still_open = []
        used = set()
        for s_idx in open_:
            _, xs, ys = segs[s_idx][-1]
            best, bd = None, gap
            for p in pts:
                if p in used:
                    continue
                d = math.hypot(x[p] - xs, y[p] - ys)
                if d < bd:
                    best, bd = p, d
            if best is not None:
                segs[s_idx].append((t[best], x[best], y[best]))
                used.add(best)
                still_open.append(s_idx)
        for p in pts:
            if p not in used:
                segs.append([(t[p], x[p], y[p])])
                still_open.append(len(segs) - 1)
        open_ = still_open
        i = j
    return [np.array(s).T for s in segs if len(s) >= 3]
