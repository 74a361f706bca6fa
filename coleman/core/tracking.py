"""Whirl-speed branches tracked continuously across rotor speed.

Roots at each speed come from :meth:`CharacteristicPolynomial.roots` (on a grid, companion
eigenvalues at every 8th speed and the Aberth-Ehrlich method between them).  They are
matched to a linear extrapolation of the previous two points by an optimal
assignment (:func:`match_roots`), which carries branches straight through exact crossings
(``A3 = 0``) and near-crossings.  An interval is bisected wherever a matched
root moves further than ``max_step``, or where the match is ambiguous (the
best assignment is not clearly better than a swapped one).  Runs of grid
speeds that need no bisection are matched at once (:func:`_accepted_run`),
with the same arithmetic as the step-by-step loop, so the branches are
identical to it bit for bit.
"""

from __future__ import annotations

import numpy as np
from .polynomial import CharacteristicPolynomial

__all__ = ["track_roots", "match_roots"]


def match_roots(nxt: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """Permutation that matches the roots ``nxt[i]`` to the predictions ``pred[i]`` (both ``(N, m)``).

    The one root matcher of the package (branch tracking here, the sub-grid
    search of :mod:`coleman.core.subgrid`): the nearest prediction where that
    is one-to-one (then it is also the optimal assignment), an optimal
    assignment (``scipy.optimize.linear_sum_assignment``) elsewhere.

    Parameters
    ----------
    nxt : ndarray, shape (N, m), complex
        Roots at the new speeds, in any order.
    pred : ndarray, shape (N, m), complex
        Predicted branches at those speeds.

    Returns
    -------
    ndarray of int, shape (N, m)
        ``perm`` with ``nxt[i, perm[i, j]]`` matched to ``pred[i, j]``.
    """
    cost = np.abs(pred[:, :, None] - nxt[:, None, :])
    cost = np.where(np.isfinite(cost), cost, 1e300)
    perm = np.argmin(cost, axis=2)
    srt = np.sort(perm, axis=1)
    bad = np.flatnonzero(np.any(srt[:, 1:] == srt[:, :-1], axis=1))
    if bad.size:
        from scipy.optimize import linear_sum_assignment  # loaded on first use, not at import

        for i in bad:
            r, cols = linear_sum_assignment(cost[i])
            perm[i] = cols[np.argsort(r)]
    return perm


def _match(prev: np.ndarray, pred: np.ndarray, new: np.ndarray) -> tuple[np.ndarray, float, float]:
    # one speed: the nearest-prediction branch of match_roots without its batch overhead (same result)
    cost = np.abs(pred[:, None] - new[None, :])
    perm = np.argmin(cost, axis=1) if np.isfinite(cost).all() else None
    if perm is None or len(set(perm.tolist())) < perm.size:
        perm = match_roots(new[None, :], pred[None, :])[0]
    matched = new[perm]
    step = float(np.max(np.abs(matched - prev) / (1.0 + np.abs(prev))))
    miss = float(np.max(np.abs(matched - pred) / (1.0 + np.abs(pred))))
    return matched, step, miss


def _extrapolate(prev: np.ndarray, before: np.ndarray, fac) -> np.ndarray:
    """Branches ``prev`` moved on by ``fac`` times their last step ``prev - before`` (the loop's prediction)."""
    return prev + (prev - before) * fac


MAX_STEP = 0.02
"""Largest relative move of a root between neighbouring speeds before :func:`track_roots` bisects (and the
sub-grid search, :mod:`coleman.core.subgrid`, calls an interval fast)."""

_RUN = 1024  # at most this many speeds matched together by _accepted_run


def _accepted_run(om2: np.ndarray, out2: np.ndarray, grid: np.ndarray, raw: np.ndarray,
                  max_step: float) -> np.ndarray:
    """The leading speeds of ``grid`` that :func:`track_roots`'s step-by-step loop accepts unrefined, matched at once.

    ``om2``, ``out2``: the last two accepted speeds and branches; ``grid``,
    ``raw``: the next grid speeds and their roots (any order).  The loop
    matches the roots at a speed to the linear extrapolation of the previous
    two points, so a match depends on the one before it.  Written in terms
    of the links between the raw root orders of neighbouring speeds (which
    root at one speed follows which at the previous), that dependence is a
    recurrence, solved here by fixed-point iteration for all speeds at once
    from nearest-neighbour links.  The first ``j`` links that an iteration
    leaves unchanged are exact: the same elementwise arithmetic as the loop.
    A speed that the loop would bisect, or whose match is not one-to-one
    (optimal assignment there), ends the run; the loop takes it from there.

    Returns
    -------
    ndarray, shape (k, m), complex
        The branches at ``grid[:k]``, in the order of ``out2[1]``.
    """
    L, m = raw.shape
    X = np.concatenate([om2, grid])
    R = np.concatenate([out2, raw])
    h0 = X[1:-1] - X[:-2]
    ok = h0 > 1e-9 * (1 + np.abs(X[1:-1]))
    fac = np.where(ok, np.minimum((X[2:] - X[1:-1]) / np.where(ok, h0, 1.0), 4.0), 0.0)[:, None]
    gap_ok = (X[2:] - X[1:-1]) > 1e-9 * (1 + np.abs(X[2:]))
    prev, new = R[1:-1], R[2:]
    rows = np.arange(m)
    tau = np.argmin(np.abs(prev[:, :, None] - new[:, None, :]), axis=2)  # nearest-neighbour links
    nxt, stop = np.empty_like(tau), np.empty(L, dtype=bool)
    todo = np.arange(L)  # the speeds whose prediction changed: only they are matched again
    first = L  # the first speed whose link the last iteration changed (the links before it are exact)
    for _ in range(8):
        pre = np.zeros((todo.size, m), dtype=tau.dtype)  # the root at the speed before prev[s] that prev[s, a] follows
        at0 = todo == 0
        pre[at0] = rows
        pre[np.flatnonzero(~at0)[:, None], tau[todo[~at0] - 1]] = rows
        p_s = prev[todo]
        before = np.take_along_axis(R[todo], pre, axis=1)
        pred = np.where(ok[todo, None], _extrapolate(p_s, before, fac[todo]), p_s)
        n_s = new[todo]
        cost = np.abs(pred[:, :, None] - n_s[:, None, :])
        nx = np.argmin(cost, axis=2)
        srt = np.sort(nx, axis=1)
        valid = np.isfinite(cost).all(axis=(1, 2)) & np.all(srt[:, 1:] != srt[:, :-1], axis=1)
        matched = np.take_along_axis(n_s, nx, axis=1)
        step = np.max(np.abs(matched - p_s) / (1.0 + np.abs(p_s)), axis=1)
        miss = np.max(np.abs(matched - pred) / (1.0 + np.abs(pred)), axis=1)
        nxt[todo] = nx
        stop[todo] = ~valid | (((step > max_step) | (miss > 0.25 * max_step)) & gap_ok[todo])
        changed = todo[np.any(nx != tau[todo], axis=1)]
        first = int(changed[0]) if changed.size else L  # nxt[: first + 1] and stop[: first + 1] are exact
        bad = np.flatnonzero(stop[: first + 1])
        if bad.size or not changed.size:
            break
        tau[changed] = nxt[changed]
        todo = changed[changed + 1 < L] + 1  # a changed link moves the prediction at the next speed only
        if not todo.size:
            first = L
            break
    k = int(bad[0]) if bad.size else min(first + 1, L)
    if not k:
        return raw[:0]
    # back to the branch order: out[s][j] = raw[s][P_s[j]], P_s = tau_s o P_(s-1): a prefix scan by doubling
    perm, d = nxt[:k].copy(), 1
    while d < k:
        perm[d:] = np.take_along_axis(perm[d:], perm[:-d], axis=1)
        d *= 2
    return np.take_along_axis(raw[:k], perm, axis=1)


def track_roots(
    poly: CharacteristicPolynomial,
    omega_min: float,
    omega_max: float,
    *,
    points: int = 401,
    extra: np.ndarray | None = None,
    max_step: float = MAX_STEP,
    max_points: int = 20000,
    roots: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Continuous whirl-speed branches over ``[omega_min, omega_max]``.

    Parameters
    ----------
    poly : CharacteristicPolynomial
    omega_min, omega_max : float
        Speed range, nondimensional.
    points : int
        Initial uniform grid size.
    extra : array_like, optional
        Speeds inserted into the grid exactly (critical speeds), so the curves
        pass through them.
    max_step : float
        Largest relative move of any branch between neighbouring speeds before
        the interval is bisected.
    max_points : int
        Upper bound on the refined grid.
    roots : ndarray, shape (M, d), optional
        :meth:`CharacteristicPolynomial.roots` (any order) at the initial grid, the uniform
        grid with ``extra`` in it, when the caller has them.

    Returns
    -------
    omega : ndarray, shape (N,)
    roots : ndarray, shape (N, d), complex
        ``roots[:, j]`` is branch ``j`` in the polynomial's own frame.
    """
    grid = np.linspace(omega_min, omega_max, points)
    if extra is not None and len(extra):
        grid = np.union1d(grid, np.asarray(extra, dtype=float))
    if roots is None:
        raw = poly.roots(grid)
    elif len(roots) != grid.size:
        raise ValueError(f"roots at {len(roots)} speeds given for a grid of {grid.size}")
    else:
        raw = roots
    first = raw[0][np.lexsort((raw[0].imag, raw[0].real))]
    om = [grid[0]]
    out = [first]
    grid, raw = grid[1:], raw[1:]
    p, mids = 0, []  # the next grid speed; speeds inserted by bisection, a stack
    window, wait = _RUN, 0  # matched at once: how many speeds, from which grid index on
    while mids or p < len(grid):
        if not mids and len(om) >= 2 and p >= wait:
            asked = min(window, len(grid) - p)
            run = _accepted_run(np.array(om[-2:]), np.array(out[-2:]), grid[p: p + window],
                                raw[p: p + window], max_step)
            om.extend(grid[p: p + len(run)])
            out.extend(run)
            p += len(run)
            # where the grid is being refined, step by step for a while (the result is the same); a run
            # that ended early mostly ended at a speed to bisect, which a new run would stop at at once
            window = min(_RUN, max(8, 2 * len(run)))
            if len(run) < asked:
                wait = p + 8
            if len(run) or p == len(grid):
                continue
        grid_point = not mids
        w_next, r_next = (grid[p], raw[p]) if grid_point else mids.pop()
        pending = len(mids) + len(grid) - p - grid_point
        prev = out[-1]
        h0 = om[-1] - om[-2] if len(out) >= 2 else 0.0
        if h0 > 1e-9 * (1 + abs(om[-1])):
            # linear extrapolation, capped so a short previous step cannot throw it far
            pred = _extrapolate(prev, out[-2], min((w_next - om[-1]) / h0, 4.0))
        else:
            pred = prev
        matched, step, miss = _match(prev, pred, r_next)
        gap = w_next - om[-1]
        if (step > max_step or miss > 0.25 * max_step) and gap > 1e-9 * (1 + abs(w_next)) and \
                len(om) + pending < max_points:
            mid = 0.5 * (om[-1] + w_next)
            if not grid_point:
                mids.append((w_next, r_next))
            mids.append((mid, poly.roots(np.array([mid]))[0]))
            continue
        om.append(w_next)
        out.append(matched)
        p += grid_point
    return np.asarray(om), np.asarray(out)
