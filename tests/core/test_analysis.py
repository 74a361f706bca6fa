"""Numeric analysis: exactness of the located speeds, limits, root structure and tracking."""

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import coleman as cm
from coleman import CharacteristicPolynomial, Rotor
from coleman.models import worked_example

mp.mp.dps = 40


def theory_F(w, om, A1=0.07, A2=0.22, A3=0.1):
    """docs/theory.md's isotropic undamped equation (mpmath, independent of the generated code)."""
    nu2 = A2 + A1 * om**2
    return (1 - w**2) * (nu2 - (w - om) ** 2) - A3 * w**4


def test_boundaries_are_exact_double_roots():
    """B and D solve F = dF/dw = 0 (40-digit mpmath) to 1e-12 relative, not to grid resolution."""
    res = cm.stability(worked_example(), omega_max=3.0, points=51)
    for b in (res.unstable_ranges[0].start, res.unstable_ranges[0].end):
        f = lambda w, om: theory_F(w, om)  # noqa: E731
        fw = lambda w, om: mp.diff(lambda x: theory_F(x, om), w)  # noqa: E731
        w0, om0 = mp.findroot([f, fw], (mp.mpf(b.frequency), mp.mpf(b.omega)))
        assert abs(b.omega - float(om0)) <= 1e-12 * float(om0), (b, om0)
        assert abs(b.frequency - float(w0)) <= 1e-9, (b, w0)


def test_results_do_not_depend_on_grid():
    coarse = cm.stability(worked_example(), points=31)
    fine = cm.stability(worked_example(), points=3001)
    assert len(coarse.unstable_ranges) == len(fine.unstable_ranges) == 1
    for a, b in zip(coarse.unstable_ranges, fine.unstable_ranges, strict=True):
        assert a.start.omega == pytest.approx(b.start.omega, rel=1e-12)
        assert a.end.omega == pytest.approx(b.end.omega, rel=1e-12)
        assert a.max_growth == pytest.approx(b.max_growth, rel=1e-8)
    assert coarse.shaft_critical == pytest.approx(fine.shaft_critical, rel=1e-14)


@pytest.mark.parametrize("rotor", [
    worked_example(lambda_x=0.02, lambda_y=0.02, lambda_beta=0.05),
    worked_example(lambda_x=0.03, lambda_y=0.01, lambda_beta=0.04, s=0.7, mu=1.1),
    worked_example(lambda_x=0.02, lambda_beta=0.04, s=math.inf),
    worked_example(lambda_x=0.02, lambda_beta=0.04, lambda_a=0.004, s=0.0, lambda_y=0.01),
], ids=["isotropic", "anisotropic", "s-inf", "s-zero"])
def test_damped_limits_growth_rate_and_coleman_method_agree(rotor):
    """Report p. 29: the intersections of the real and imaginary equations are the range limits;
    Brent on the largest growth rate must give the same speeds."""
    res = cm.stability(rotor, omega_max=3.0)
    assert res.unstable_ranges
    for rng in res.unstable_ranges:
        for b in (rng.start, rng.end):
            if b is None:
                continue
            assert b.method == "coleman", b
            assert abs(b.omega - b.omega_growth) <= 1e-9 * b.omega, b
            P = CharacteristicPolynomial(rotor).evaluate(b.frequency, b.omega)
            scale = np.sum(np.abs(CharacteristicPolynomial(rotor).coefficients(b.omega)))
            assert abs(P) <= 1e-12 * scale


def test_worst_mode_is_the_maximum():
    res = cm.stability(worked_example(), omega_max=3.0)
    rng = res.unstable_ranges[0]
    om = np.linspace(rng.start.omega, rng.end.omega, 2001)
    from coleman.core.verdict import growth_rate

    g = growth_rate(CharacteristicPolynomial(res.rotor), om)
    assert rng.max_growth >= g.max() - 1e-12
    assert rng.max_growth - g.max() < 1e-6


def test_range_past_the_speed_range_has_no_end():
    res = cm.stability(worked_example(), omega_max=1.5)
    assert res.unstable_ranges[0].end is None
    assert res.to_dict()["unstable_ranges"][0]["end"] is None


@pytest.mark.parametrize("s_big", [1e6, 1e9, 1e12])
def test_large_s_approaches_exact_inf_limit(s_big):
    exact = cm.stability(worked_example(s=math.inf))
    near = cm.stability(worked_example(s=s_big))
    tol = 10 / s_big
    assert len(near.unstable_ranges) == len(exact.unstable_ranges)
    for a, b in zip(near.unstable_ranges, exact.unstable_ranges, strict=True):
        assert abs(a.start.omega - b.start.omega) <= tol and abs(a.end.omega - b.end.omega) <= tol
    assert near.shaft_critical == pytest.approx(exact.shaft_critical, abs=tol)


@pytest.mark.parametrize("s_small", [1e-6, 1e-9])
def test_small_s_approaches_exact_zero_limit(s_small):
    """Wide ranges converge to the s = 0 ones; the only extra range is the narrow one above point E.

    That one has width 0.690 s^(3/4) (test_edge_cases.py::test_small_s_approaches_the_exact_s_zero_limit_like_s)
    and vanishes with s.
    """
    exact = cm.stability(worked_example(s=0.0))
    near = cm.stability(worked_example(s=s_small))
    tol = 1e3 * s_small ** 0.5

    def width(r):
        return (r.end.omega if r.end else 3.0) - (r.start.omega if r.start else 0.0)

    narrow = 2 * 0.690 * s_small ** 0.75
    wide = [r for r in near.unstable_ranges if width(r) > narrow]
    assert len(near.unstable_ranges) - len(wide) <= 1
    assert len(wide) == len(exact.unstable_ranges)
    for a, b in zip(wide, exact.unstable_ranges, strict=True):
        assert abs(a.start.omega - b.start.omega) <= tol and abs(a.end.omega - b.end.omega) <= tol


def test_root_counts_equal_degree():
    cases = {
        worked_example(): 8,
        worked_example(s=2.0): 8,
        worked_example(s=math.inf): 6,
        worked_example(s=0.0): 6,                      # two zero roots (free drift in y) deflated
        worked_example(s=0.0, lambda_y=0.1): 7,        # one zero root deflated
        worked_example(blades=2): 8,
        worked_example(blades=1): 6,
    }
    for rotor, deg in cases.items():
        p = CharacteristicPolynomial(rotor)
        assert p.degree == deg, rotor
        assert p.roots(np.linspace(0, 3, 7)).shape == (7, deg)


rotor_strategy = st.builds(
    Rotor, A1=st.floats(0, 0.5), A2=st.floats(0, 2), A3=st.floats(0, 0.3), s=st.floats(0.05, 20),
    mu=st.floats(0.7, 1.5), lambda_x=st.floats(0, 0.2), lambda_y=st.floats(0, 0.2),
    lambda_beta=st.floats(0, 0.2), lambda_a=st.floats(0, 0.05), blades=st.integers(3, 8))


def _matched(a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(cost)
    return bool(np.all(cost[r, c] <= tol * (1 + np.abs(a[r]))))


@settings(max_examples=60, deadline=None)
@given(rotor=rotor_strategy, omega=st.floats(0, 3))
def test_roots_come_in_mirrored_pairs(rotor, omega):
    """A real system: roots are symmetric under w -> -conj(w); undamped, also under conjugation."""
    r = CharacteristicPolynomial(rotor).roots([omega])[0]
    assert _matched(r, -np.conj(r), 1e-6)
    r0 = CharacteristicPolynomial(rotor.undamped()).roots([omega])[0]
    assert _matched(r0, np.conj(r0), 1e-6)


@settings(max_examples=30, deadline=None)
@given(rotor=rotor_strategy, omega=st.floats(0, 3))
def test_rotating_and_fixed_frames_agree(rotor, omega):
    """Eq. 33: w_a = w_f - omega; the fixed-frame polynomial at w_a + omega vanishes."""
    p = CharacteristicPolynomial(rotor)
    wf = p.roots([omega])[0]
    whirl = cm.whirl_speeds(rotor, omega_max=max(omega, 0.1), points=11, extra=[omega])
    i = int(np.argmin(np.abs(whirl.omega - omega)))
    wa = whirl.in_frame("rotating")[i]
    assert _matched(wa + whirl.omega[i], wf if whirl.omega[i] == omega else p.roots([whirl.omega[i]])[0], 1e-8)


def test_two_blade_frames_agree():
    """n = 2: native rotating-frame roots plus omega are the fixed-frame whirl speeds."""
    rotor = worked_example(blades=2, lambda_x=0.01, lambda_y=0.01)
    whirl = cm.whirl_speeds(rotor, omega_max=2.0, points=21)
    native = CharacteristicPolynomial(rotor).roots(whirl.omega)
    for i in range(len(whirl.omega)):
        assert _matched(whirl.in_frame("rotating")[i], native[i], 1e-10)


def test_branches_stay_on_their_curves_through_exact_crossings():
    """A3 = 0: the branches are w = +-1 and the lag lines omega +- nu and mirrors (Fig. 2,
    long dashes).  They cross; each tracked branch must stay on one curve."""
    rotor = worked_example(A3=0.0)
    whirl = cm.whirl_speeds(rotor, omega_max=2.6, points=201)
    om = whirl.omega
    nu = np.sqrt(0.22 + 0.07 * om**2)
    curves = [np.ones_like(om), -np.ones_like(om), om + nu, om - nu, -om + nu, -om - nu]
    for j in range(whirl.roots.shape[1]):
        br = whirl.roots[:, j].real
        assert any(np.max(np.abs(br - c)) < 1e-6 for c in curves), j


def test_branches_continuous_at_near_crossing():
    """A3 small: branches veer close to the crossings; no jump larger than the local step allows."""
    whirl = cm.whirl_speeds(worked_example(A3=1e-4), omega_max=2.6, points=101)
    dom = np.diff(whirl.omega)[:, None]
    jumps = np.abs(np.diff(whirl.roots, axis=0))
    # slopes of the branches are bounded (|dw/domega| <= ~3 away from the tiny gaps)
    assert np.all(jumps <= 3.5 * dom + 0.02), np.max(jumps - 3.5 * dom)


def test_classification_marks_shaft_critical_and_self_excited():
    res = cm.stability(worked_example(), omega_max=3.0)
    cls = res.whirl.classification
    om = res.whirl.omega
    i = int(np.argmin(np.abs(om - res.shaft_critical[0])))
    assert om[i] == res.shaft_critical[0] and "shaft-critical" in cls[i]
    mid = 0.5 * (res.unstable_ranges[0].start.omega + res.unstable_ranges[0].end.omega)
    k = int(np.argmin(np.abs(om - mid)))
    assert "self-excited" in cls[k]
    assert set(cls[np.argmin(np.abs(om - 0.3))]) == {"ordinary"}


@settings(max_examples=25, deadline=None)
@given(mass=st.floats(1e-3, 1e3), length=st.floats(1e-2, 1e2))
def test_rescaling_physical_units_leaves_rpm_unchanged(mass, length):
    """The same helicopter in other mass and length units gives the same speeds in rpm."""
    from coleman.models import example_helicopter

    heli = example_helicopter()
    base = cm.stability(heli.to_rotor(), omega_max=3.0).to_dict()
    other = cm.stability(heli.scaled(mass=mass, length=length).to_rotor(), omega_max=3.0).to_dict()
    rpm = lambda d: [r["rpm"] for r in d["shaft_critical"]] + [  # noqa: E731
        e["rpm"] for r in d["unstable_ranges"] for e in (r["start"], r["end"]) if e]
    assert rpm(other) == pytest.approx(rpm(base), rel=1e-9)


def test_floquet_required_for_two_blades_on_anisotropic_pylon():
    with pytest.raises(cm.FloquetRequired, match="Floquet"):
        worked_example(blades=2, s=2.0)
    with pytest.raises(cm.FloquetRequired, match="Floquet"):
        worked_example(blades=1, lambda_x=0.1)


def test_json_round_trip_has_no_nan():
    import json

    res = cm.stability(worked_example(s=math.inf, lambda_x=0.01, lambda_beta=0.02))
    d = json.loads(res.to_json(include_whirl=True))
    assert d["parameters"]["s"] == "inf"
    assert len(d["whirl"]["omega"]) == len(d["whirl"]["real"])


@pytest.mark.parametrize("rotor", [worked_example(lambda_x=0.02, lambda_y=0.02, lambda_beta=0.05),
                                   worked_example(blades=3, s=0.5), worked_example(blades=2)])
def test_branches_are_tracked_when_first_asked_for_and_carry_the_range_ends(rotor):
    """The ranges come from the uniform grid; the branches (``result.whirl``) are tracked on first use,
    once, from the same roots, and hold every range end as one of their speeds, where the worst branch
    is neutral.  A result pickles before and after (a dask sweep sends results between processes)."""
    import pickle

    res = cm.stability(rotor, omega_max=3.0)
    again = pickle.loads(pickle.dumps(res))
    w = res.whirl
    assert res.whirl is w  # kept
    ends = [b.omega for r in res.unstable_ranges for b in (r.start, r.end) if b is not None]
    assert ends and set(ends) <= set(w.omega.tolist())
    grid = np.union1d(np.linspace(0.0, 3.0, 401), res.shaft_critical + res.point_e)
    assert set(grid.tolist()) <= set(w.omega.tolist())  # the tracking grid holds the ranges' grid
    for om in ends:
        k = int(np.flatnonzero(w.omega == om)[0])
        assert abs(np.max(-w.roots[k].imag)) <= 1e-6
    w2 = again.whirl
    assert np.array_equal(w2.omega, w.omega) and np.array_equal(w2.roots, w.roots)
    assert again.unstable_ranges == res.unstable_ranges
    assert pickle.loads(pickle.dumps(res)).whirl.omega.size == w.omega.size
