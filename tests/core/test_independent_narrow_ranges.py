"""Ranges narrower than the speed grid, in its first, a middle and its last interval, against the
reference state-space model (``tests/reference/multiblade_model.py``).

Undamped worked example with a weak coupling ``A3``: the self-excited range between folds B and
D is ~3.05 sqrt(A3) wide near omega = 1.64 (Fig. 2), far narrower than the grids used here.
The reference finds the range's ends by brentq on its own growth rate (to 1e-13) on a scan
of step 2.5e-4 (an mpmath discriminant root of the quartic agrees with them to 6e-14 at
A3 = 1e-5); the package must report exactly one range there, with the same ends and the
same largest growth.

* Ends the package locates as double roots (``method == "double-root"``): 1e-12 (measured
  <= 3.1e-13).  An end it falls back to bisection for (seen on the 11-point grid over
  0 .. 3 at A3 = 1e-5) is where its growth crosses its verdict tolerance (~1e-7, scaled
  up near a multiple root), which on a square-root onset g = c sqrt(d) (c ~ 0.03) lies
  (tol / c)^2 ~ 3e-11 inside the range (measured 2.97e-11): 1e-10.
* Largest growth: at the top of the range two roots are only 2 g apart, so rounding of
  1e-16 moves them by ~1e-16 / (2 g) ~ 1e-13; measured up to 3.3e-13 (A3 = 1e-6, and the
  package's value changes with the grid at that level): 1e-12.
"""

from __future__ import annotations

import pytest

import coleman as cm
from coleman.core.analysis import critical_speeds
from coleman.models import worked_example
from reference import multiblade_model as mb

# (omega_min, omega_max, points): where the range ~[1.63, 1.65] falls on the grid
GRIDS = {
    "first interval": (1.62, 3.0, 11),
    "middle interval": (0.0, 3.0, 11),
    "last interval": (0.0, 1.70, 11),
    "last interval, fine grid": (0.0, 1.66, 401),
}


@pytest.mark.parametrize("a3", [1e-6, 1e-5, 1e-4])
@pytest.mark.parametrize("where", list(GRIDS))
def test_narrow_range_anywhere_on_the_grid_matches_reference(a3, where):
    lo, hi, points = GRIDS[where]
    rotor = worked_example(A3=a3)
    p = dict(n=4, s=1.0, A1=0.07, A2=0.22, A3=a3)
    ends = mb.sign_changes_nd(1.55, 1.70, step=2.5e-4, **p)   # source: reference model
    assert len(ends) == 2 and lo < ends[0] < ends[1] < hi, ends
    res = cm.stability(rotor, omega_max=hi, omega_min=lo, points=points)
    near = [r for r in res.unstable_ranges if r.start is not None and 1.55 < r.start.omega < 1.70]
    assert len(near) == 1, (where, res.unstable_ranges)
    r = near[0]
    for b, e in ((r.start, ends[0]), (r.end, ends[1])):
        assert b.method in ("double-root", "bisection"), b
        assert b.omega == pytest.approx(e, rel=0, abs=1e-12 if b.method == "double-root" else 1e-10), b
    ref_max, _ = mb.max_growth_in(lambda w: mb.growth_nd(w, **p), ends[0], ends[1])
    assert r.max_growth == pytest.approx(ref_max, rel=0, abs=1e-12)


@pytest.mark.parametrize("path", ["stability", "critical_speeds"])
def test_a_stable_window_where_three_roots_meet_matches_reference(path):
    """Undamped three-blade worked example at s = 0.5: inside its self-excited range a complex pair
    becomes real at omega = 1.48704 and one of the two real roots pairs off with a third at 1.48811
    (omega^2 = 2.2113 .. 2.2145), a stable window 1.07e-3 wide between two points of the default grid
    (spacing 0.0075).  The pair models of the sub-grid search cannot follow three roots; the interval is
    bisected as the tracking does, for stability() and for the design queries' critical_speeds alike.
    Reference: the state-space model's sign changes of its growth rate (threshold 1e-9, see
    multiblade_model.range_end): the ends agree within the square-root onset (g ~ 0.03 sqrt(d):
    (1e-9 / 0.03)^2 ~ 1e-15; 1e-9 allowed)."""
    p = dict(n=3, s=0.5, A1=0.07, A2=0.22, A3=0.1)
    ends = mb.sign_changes_nd(1.0, 2.2, step=2.5e-4, **p)  # source: reference model
    assert len(ends) == 4 and ends[2] - ends[1] < 1.1e-3, ends
    rotor = worked_example(blades=3, s=0.5)
    ranges = (cm.stability(rotor, omega_max=3.0).unstable_ranges if path == "stability"
              else critical_speeds(rotor, 3.0)[1])
    found = [b.omega for r in ranges for b in (r.start, r.end)]
    assert found == pytest.approx(ends, rel=0, abs=1e-9), (found, ends)
