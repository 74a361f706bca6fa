"""coleman.core.subgrid on its own: speeds between grid points where a range narrower than the grid lies.

Constructed cases with a known narrow range: the undamped worked example with a tiny coupling
``A3`` (a range between folds B and D of width ~3 sqrt(A3), Fig. 2), on a grid whose spacing is
far larger than the range.  Each test uses a coarse grid and only the root solver, so it is fast.
"""

from __future__ import annotations

import numpy as np
import pytest

from coleman import Rotor, stability
from coleman.core.verdict import growth_rate, verdict_growth
from coleman.core.polynomial import CharacteristicPolynomial
from coleman.core.subgrid import match_roots, root_velocities, subgrid_speeds

GRID = np.linspace(0.0, 3.0, 61)  # spacing 0.05


def poly(**kw) -> CharacteristicPolynomial:
    return CharacteristicPolynomial(Rotor(**{"A1": 0.07, "A2": 0.22, "A3": 0.1, "s": 1.0, **kw}))


@pytest.mark.parametrize("a3", [1e-6, 1e-8, 1e-10])
def test_a_range_narrower_than_the_grid_gets_a_speed_inside_it(a3):
    """Undamped A3 << 1: the range near omega = 1.638734 is ~3 sqrt(A3) wide (3e-3 ... 3e-5), below the
    grid spacing 0.05; no grid point is unstable, and a sub-grid speed is."""
    p = poly(A3=a3)
    assert np.all(verdict_growth(p, GRID) <= 0)
    extra = subgrid_speeds(p, GRID)
    assert np.all((extra > GRID[0]) & (extra < GRID[-1])) and np.all(np.diff(extra) > 0)
    v = verdict_growth(p, extra)
    inside = extra[v > 0]
    assert inside.size and np.all(np.abs(inside - 1.638734) < 2 * np.sqrt(a3) + 1e-6), (extra, v)
    # the speed found is near the range's growth peak, not just anywhere in it
    dense = np.linspace(1.638734 - 3 * np.sqrt(a3), 1.638734 + 3 * np.sqrt(a3), 20001)
    assert growth_rate(p, inside).max() >= 0.5 * growth_rate(p, dense).max()


def test_a_smooth_growth_hump_between_grid_points_is_maximised():
    """Damped worked example just below its least-stabilising lag damping (lambda_x = 0.3, lambda_beta =
    0.523): the growth rises above zero (3.4e-5) only over 0.021 w_r near omega = 1.613, between two
    stable points of a grid of spacing 0.1; the hump speed returned has the growth of a dense search, and
    the range is found."""
    p = poly(lambda_x=0.3, lambda_y=0.3, lambda_beta=0.523)
    grid = np.linspace(0.0, 3.0, 31)
    assert np.all(verdict_growth(p, grid) < 0)
    extra = subgrid_speeds(p, grid)
    dense = np.linspace(1.5, 1.7, 20001)
    peak = growth_rate(p, dense).max()
    assert 3e-5 < peak < 4e-5
    assert growth_rate(p, extra).max() >= peak - 1e-12
    (r,) = stability(p.rotor, points=31).unstable_ranges
    assert 1.60 < r.start.omega < 1.613 < r.end.omega < 1.625


def test_a_stable_rotor_gets_no_unstable_speed():
    """No coupling (A3 = 0) and no damping: every root is real at every speed, so whatever sub-grid
    speeds are proposed (crossing pairs), none is unstable."""
    p = poly(A3=0.0)
    extra = subgrid_speeds(p, GRID)
    assert extra.size == 0 or np.all(verdict_growth(p, extra) <= 0)


def test_degenerate_grids():
    p = poly()
    assert subgrid_speeds(p, np.array([1.0])).size == 0
    assert np.all(verdict_growth(p, subgrid_speeds(p, np.array([0.0, 0.5]))) <= 0)


def test_max_features_bounds_the_work():
    p = poly(A3=1e-6, s=2.0, mu=1.5)
    assert subgrid_speeds(p, GRID, max_features=1).size <= 3  # one pair: approach and model peak; one hump


def test_root_velocities_match_finite_differences():
    p = poly(lambda_x=0.01, lambda_y=0.01, lambda_beta=0.02)
    om = np.array([0.7, 1.3, 2.4])
    h = 1e-6
    r = p.own_roots(om)
    v = root_velocities(p, om, r)
    nxt = p.own_roots(om + h)
    perm = match_roots(nxt, r + v * h)
    fd = (np.take_along_axis(nxt, perm, axis=1) - r) / h
    np.testing.assert_allclose(v, fd, rtol=1e-4, atol=1e-6)


def test_match_roots_is_a_permutation_even_when_nearest_is_ambiguous():
    nxt = np.array([[0.0, 1.0, 2.0]])
    pred = np.array([[0.9, 1.1, 1.9]])  # two predictions nearest to 1.0
    perm = match_roots(nxt, pred)
    assert sorted(perm[0]) == [0, 1, 2]
    assert perm[0, 2] == 2


@pytest.mark.parametrize("cap", [1, 2, 3])
def test_max_features_keeps_exactly_the_nearest_approaches(cap, monkeypatch):
    """With more candidate pairs than ``max_features``, exactly ``max_features`` are refined, and they
    are the nearest approaches (the cap must neither drop one more nor keep the wrong ones)."""
    import coleman.core.subgrid as sg

    seen = []
    real = sg._closest_approaches

    def spy(poly_, lo, hi, d0, dv0, d1, *rest):  # the cap ranks pairs by their nearer end
        seen.append((np.asarray(lo).copy(), np.minimum(np.abs(d0), np.abs(d1))))
        return real(poly_, lo, hi, d0, dv0, d1, *rest)

    p = poly(A3=1e-6, s=2.0, mu=1.5)
    monkeypatch.setattr(sg, "_closest_approaches", spy)
    sg.subgrid_speeds(p, GRID)
    all_lo, all_d = seen.pop()
    assert all_lo.size > cap, "the case must have more candidates than the cap"
    sg.subgrid_speeds(p, GRID, max_features=cap)
    lo, d = seen.pop()
    assert lo.size == cap
    assert np.all(np.sort(d) <= np.sort(all_d)[cap - 1] * (1 + 1e-12))


def test_a_range_in_the_last_grid_interval_is_found():
    """The narrow range near omega = 1.638734 (A3 = 1e-8) when it lies in the grid's last interval."""
    p = poly(A3=1e-8)
    grid = np.linspace(0.0, 1.66, 34)  # last interval (1.6097, 1.66) holds the range
    assert grid[-2] < 1.638734 < grid[-1]
    extra = subgrid_speeds(p, grid)
    assert np.any(verdict_growth(p, extra) > 0), extra
