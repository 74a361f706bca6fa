"""The one range-finding pipeline: the shared searches and the exact/fast tolerance option."""

import math

import numpy as np
import pytest

import coleman as cm
from coleman.core.search import (CurvePeak, bisect_brackets, bracket_maximum, curve_peaks, least_zero, polish_maximum,
                                 runs)
from coleman.errors import ColemanError, ParameterError
from coleman.models import example_helicopter, worked_example

ROTORS = [
    worked_example(),
    worked_example(lambda_x=0.02, lambda_y=0.02, lambda_beta=0.05),
    worked_example(s=0.7, mu=1.1, lambda_x=0.03, lambda_y=0.01, lambda_beta=0.04),
    example_helicopter().to_rotor(),
]


def test_runs():
    assert runs([]) == []
    assert runs([True, True, False, True]) == [(0, 1), (3, 3)]


def test_bisect_brackets_keeps_one_verdict_each_side():
    edge = np.array([0.3, 0.71, 1.9])
    a, b = bisect_brackets(lambda x: x > edge[:, None], [0.0, 0.5, 1.0], [1.0, 1.0, 2.0], rtol=1e-13)
    assert np.all(a <= edge) and np.all(b > edge)
    assert np.all(b - a <= 1e-13 * np.maximum(1, b))
    a, b = bisect_brackets(lambda x: x > edge[:, None], [0.0, 0.5, 1.0], [1.0, 1.0, 2.0], samples=32, xtol=1e-9)
    assert np.all(a <= edge) and np.all(b > edge) and np.all(b - a <= 1e-9)


@pytest.mark.parametrize("samples", [None, 32])
def test_bracket_maximum(samples):
    peaks = np.array([0.25, 0.6])
    f = lambda x: -((x - (peaks if np.ndim(x) == 1 else peaks[:, None])) ** 2)  # noqa: E731
    x, g = bracket_maximum(f, [0.0, 0.0], [1.0, 1.0], samples=samples, xtol=1e-9)
    np.testing.assert_allclose(x, peaks, atol=1e-8)
    assert np.all(g <= 0)


def test_polish_maximum_finds_the_best_of_several_peaks():
    f = lambda x: math.sin(3 * x) + 0.2 * x  # noqa: E731
    xs = np.linspace(0, 6, 13)
    x, g = polish_maximum(f, xs, [f(v) for v in xs])
    ref = max((f(v), v) for v in np.linspace(0, 6, 600001))
    assert g >= ref[0] - 1e-12 and abs(x - ref[1]) < 1e-5


def test_least_zero_first_crossing_of_a_non_monotone_function():
    G = lambda x: math.cos(math.pi * x) + 0.5  # noqa: E731  (zeros at 2/3, 4/3, ...)
    assert least_zero(G, 5.0) == pytest.approx(2.0 / 3.0, abs=1e-11)
    assert least_zero(lambda x: 1.0 - x, 0.5, steps=1, doublings=3) == pytest.approx(1.0, abs=1e-11)
    assert math.isnan(least_zero(lambda x: 1.0, 3.0))
    assert least_zero(lambda x: -1.0, 3.0) == 0.0


# ------------------------------------------------ peaks of a response curve
def _sdof(zeta):
    """One degree of freedom: ``A(r) = |1 / (1 - r^2 + 2 i zeta r)|``, its slope, and the closed forms.

    ``|D|^2 = (1 - r^2)^2 + 4 zeta^2 r^2`` is least at ``r^2 = 1 - 2 zeta^2``, where
    ``A = 1 / (2 zeta sqrt(1 - zeta^2))``; ``|D|^2 = 2 / A_max^2`` is the quadratic in ``u = r^2``
    ``u^2 - 2 (1 - 2 zeta^2) u + 1 - 8 zeta^2 (1 - zeta^2) = 0``, ``u = 1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2)``.
    """
    def A(r):
        return 1.0 / abs(1.0 - r * r + 2j * zeta * r)

    def dA(r):
        return A(r) ** 3 * (2.0 * r * (1.0 - r * r) - 4.0 * zeta**2 * r)

    s = 2.0 * zeta * math.sqrt(1.0 - zeta**2)
    rp = math.sqrt(1.0 - 2.0 * zeta**2)
    u1 = 1.0 - 2.0 * zeta**2 - s
    if u1 <= 0:   # the response never falls that far below the peak
        return A, dA, rp, 1.0 / s, None, None
    r1, r2 = math.sqrt(u1), math.sqrt(1.0 - 2.0 * zeta**2 + s)
    return A, dA, rp, 1.0 / s, (r1, r2), rp / (r2 - r1)


@pytest.mark.parametrize("zeta", [0.01, 0.05, 0.2, 0.3])
@pytest.mark.parametrize("points", [24, 200])
def test_curve_peaks_single_degree_of_freedom_against_the_closed_form(zeta, points):
    A, dA, rp, top, (r1, r2), q = _sdof(zeta)
    xs = np.linspace(0.05, 3.0, points)
    vals = [A(x) for x in xs]
    (p,) = curve_peaks(xs, vals, A, slope=dA)      # the root of the slope
    assert isinstance(p, CurvePeak) and p.method == "derivative root"
    assert p.speed == pytest.approx(rp, rel=1e-10, abs=0)
    assert p.amplitude == pytest.approx(top, rel=1e-10, abs=0)
    assert p.half_power == pytest.approx((r1, r2), rel=1e-10, abs=0)
    assert p.amplification_factor == pytest.approx(q, rel=1e-10, abs=0)
    # without the slope, the bounded maximum: the amplitude and the half-power speeds as exact, the speed
    # (the curve flat at its top) to about sqrt(eps)
    (b,) = curve_peaks(xs, vals, A)
    assert b.method == "bounded maximum"
    assert b.amplitude == pytest.approx(top, rel=1e-12, abs=0)
    assert b.half_power == pytest.approx((r1, r2), rel=1e-10, abs=0)
    assert b.speed == pytest.approx(rp, rel=1e-7, abs=0)
    assert b.amplification_factor == pytest.approx(q, rel=1e-7, abs=0)


def test_curve_peaks_sdof_peak_far_from_the_grid_and_no_lower_half_power_speed():
    """zeta = 0.05 on 24 points: the grid's best speed is 5 % below the peak, with 72 % of its amplitude.
    zeta = 0.4: ``1 - 2 zeta^2 - 2 zeta sqrt(1 - zeta^2) < 0``, the response never falls to 1/sqrt(2) of
    the peak below it, so there are no half-power speeds."""
    A, dA, rp, top, _, _ = _sdof(0.05)
    xs = np.linspace(0.05, 3.0, 24)
    best = xs[int(np.argmax([A(x) for x in xs]))]
    assert abs(best - rp) > 0.04 * rp and A(best) < 0.75 * top
    (p,) = curve_peaks(xs, [A(x) for x in xs], A, slope=dA)
    assert p.speed == pytest.approx(rp, rel=1e-10) and p.amplitude == pytest.approx(top, rel=1e-10)
    A, dA, rp, top, _, _ = _sdof(0.4)
    (p,) = curve_peaks(xs, [A(x) for x in xs], A, slope=dA)
    assert p.speed == pytest.approx(rp, rel=1e-10) and p.amplitude == pytest.approx(top, rel=1e-10)
    assert p.half_power is None and p.amplification_factor is None


def test_curve_peaks_between_grid_points_two_peaks_and_a_gap():
    """Two Gaussians ``exp(-(x - c)^2 / (2 s^2))``: peaks at ``c`` (between grid points), half-power speeds
    ``c -+ s sqrt(ln 2)``; a third hidden in a run of NaN is not reported; one cut by the range end has no
    half-power speeds."""
    bumps = [(math.pi / 3, 0.05, 1.0), (math.sqrt(7.5), 0.11, 2.5), (4.6, 0.1, 0.7)]

    def f(x):
        return sum(h * math.exp(-((x - c) / s) ** 2 / 2) for c, s, h in bumps)

    def df(x):
        return sum(-h * (x - c) / s**2 * math.exp(-((x - c) / s) ** 2 / 2) for c, s, h in bumps)

    xs = np.linspace(0.4, 4.68, 97)
    vals = np.array([f(x) for x in xs])
    assert not np.any(np.isclose(xs[:, None], [c for c, _, _ in bumps], rtol=1e-3))
    for slope in (df, None):
        p1, p2, p3 = curve_peaks(xs, vals, f, slope=slope)
        for p, (c, s, h) in zip((p1, p2), bumps):
            d = s * math.sqrt(math.log(2.0))
            assert p.speed == pytest.approx(c, rel=1e-10 if slope else 1e-7)
            assert p.amplitude == pytest.approx(h, rel=1e-12)
            assert p.half_power == pytest.approx((c - d, c + d), rel=1e-10)
            assert p.amplification_factor == pytest.approx(c / (2 * d), rel=1e-10 if slope else 1e-7)
        assert p3.speed == pytest.approx(4.6, rel=1e-10 if slope else 1e-7)
        assert p3.half_power is None and p3.amplification_factor is None   # the range ends at 4.68
    gap = vals.copy()
    gap[(xs > 2.4) & (xs < 3.0)] = np.nan            # no response around the second peak
    p1, p3 = curve_peaks(xs, gap, f, slope=df)
    assert p1.speed == pytest.approx(bumps[0][0], rel=1e-10) and p3.half_power is None
    assert curve_peaks(xs, np.exp(-xs), lambda x: math.exp(-x)) == []          # monotone: no peak
    # the half-power speeds are bracketed inside the peak's own run: a gap before the curve falls that far
    A, dA, rp, top, (r1, r2), _ = _sdof(0.05)
    xs = np.linspace(0.05, 3.0, 200)
    vals = np.array([A(x) for x in xs])
    vals[(xs > 1.015) & (xs < 1.5)] = np.nan
    (p,) = curve_peaks(xs, vals, A, slope=dA)
    assert p.speed == pytest.approx(rp, rel=1e-10) and r2 > 1.015 and p.half_power is None


def test_curve_peaks_falls_back_to_the_bounded_maximum():
    A, dA, rp, top, _, _ = _sdof(0.1)
    xs = np.linspace(0.1, 3.0, 40)

    def unsolvable(r):
        raise ColemanError("no slope here")

    (p,) = curve_peaks(xs, [A(x) for x in xs], A, slope=unsolvable)
    assert p.method == "bounded maximum" and p.amplitude == pytest.approx(top, rel=1e-12)
    (p,) = curve_peaks(xs, [A(x) for x in xs], A, slope=lambda r: -1.0)   # no sign change on the bracket
    assert p.method == "bounded maximum" and p.speed == pytest.approx(rp, rel=1e-7)


def test_curve_peaks_bad_input():
    with pytest.raises(ParameterError, match="^values"):
        curve_peaks([1.0, 2.0, 3.0], [1.0, 2.0], float)
    with pytest.raises(ParameterError, match="^xs"):
        curve_peaks([1.0, 3.0, 2.0], [1.0, 2.0, 1.0], float)


@pytest.mark.parametrize("rotor", ROTORS)
def test_fast_tolerance_agrees_with_exact(rotor):
    exact = cm.stability(rotor, 3.0)
    fast = cm.stability(rotor, 3.0, tolerance="fast", xtol=1e-8)
    assert exact.shaft_critical == fast.shaft_critical and exact.point_e == fast.point_e
    assert [u.kind for u in exact.unstable_ranges] == [u.kind for u in fast.unstable_ranges]
    for e, f in zip(exact.unstable_ranges, fast.unstable_ranges):
        for be, bf in ((e.start, f.start), (e.end, f.end)):
            assert (be is None) == (bf is None)
            if be is not None:
                assert bf.method == "quick-bisection"
                assert abs(be.omega - bf.omega) <= 2e-8 * max(1.0, be.omega)
                assert bf.frequency == pytest.approx(be.frequency, rel=1e-4, abs=1e-6)
        assert f.max_growth <= e.max_growth + 1e-12
        assert f.max_growth == pytest.approx(e.max_growth, rel=1e-6, abs=1e-12)


@pytest.mark.parametrize("rotor", ROTORS)
def test_range_ends_are_on_the_branches(rotor):
    """The roots are tracked once; the range ends are inserted into the branches."""
    res = cm.stability(rotor, 3.0)
    om = res.whirl.omega
    assert np.all(np.diff(om) > 0)
    ends = [b.omega for u in res.unstable_ranges for b in (u.start, u.end) if b is not None]
    assert all(np.any(om == w) for w in ends)
    poly = cm.CharacteristicPolynomial(rotor)
    for w in ends:
        i = int(np.flatnonzero(om == w)[0])
        raw = poly.roots(np.array([w]))[0] + (0.0 if poly.frame == "fixed" else w)
        np.testing.assert_allclose(np.sort_complex(res.whirl.roots[i]), np.sort_complex(raw), atol=1e-12)


def test_tolerance_is_checked():
    with pytest.raises(ParameterError, match="tolerance"):
        cm.stability(worked_example(), 3.0, tolerance="loose")
