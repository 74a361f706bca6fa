"""The short paths of one analysis (issue 13) give the answers of the plain ones.

* one speed: :meth:`CharacteristicPolynomial.own_roots` equals :func:`batched_roots` of
  :meth:`CharacteristicPolynomial.reduced_coefficients` bit for bit;
* a speed grid: the anchored roots (eigenvalues at every 8th speed, Aberth's method between) equal
  companion eigenvalues at every speed to rounding, in the same exact mirror pairs;
* the range ends and the largest growth found by following one root with Newton's method equal those
  of Brent's method on all the roots, and a followed root that is not the worst is not certified;
* the coefficients at a refined grid, taken from the grid it refines, equal a fresh evaluation, and a
  speed where a power overflows gives non-finite coefficients (as on arrays), not an exception.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from coleman.core import range_ends
from coleman.core.polynomial import CharacteristicPolynomial, _anchored_roots, batched_roots
from coleman.core.range_ends import maximise_growth, refine_boundary
from coleman.models import worked_example
from coleman.rotor.nondimensional import Rotor

DAMPED = [dict(s=0.5, lambda_x=0.04, lambda_y=0.04, lambda_beta=0.02),
          dict(s=math.inf, lambda_x=0.03, lambda_beta=0.03),
          dict(s=2.0, mu=1.3, lambda_x=0.02, lambda_y=0.01, lambda_beta=0.01, lambda_a=0.005)]
ROTORS = DAMPED + [dict(), dict(s=0.5), dict(s=0.0, lambda_beta=0.02)]


@pytest.mark.parametrize("changes", ROTORS)
def test_one_speed_roots_are_those_of_the_batch(changes):
    poly = CharacteristicPolynomial(worked_example(blades=3, **changes))
    for om in np.linspace(0.0, 3.0, 31):
        one = poly.own_roots(np.array([om]))
        assert np.array_equal(one, batched_roots(poly.reduced_coefficients(np.array([om])))), om


@pytest.mark.parametrize("blades", [1, 2, 3, 4])
@pytest.mark.parametrize("changes", ROTORS[:2] + ROTORS[3:5])
def test_anchored_grid_roots_equal_eigenvalues(blades, changes):
    if blades <= 2:  # isotropic pylon (constant coefficients)
        lx = changes.get("lambda_x", 0.0)
        changes = dict(lambda_x=lx, lambda_y=lx, lambda_beta=changes.get("lambda_beta", 0.0))
    poly = CharacteristicPolynomial(worked_example(blades=blades, **changes))
    c = poly.reduced_coefficients(np.linspace(0.0, 3.0, 401))
    fast, plain = _anchored_roots(c), batched_roots(c)
    # exact pairs, as batched_roots gives them: w and conj(w) for real coefficients, w and -conj(w)
    # for the real form in lambda = i w (eq. 31 damped), none for other complex coefficients
    real = not np.any(c.imag)
    turned = not real and all(_has_real_form(row) for row in c)
    for k in range(len(c)):
        gap = np.min(np.abs(fast[k][:, None] - plain[k][None, :]), axis=1)
        assert np.all(gap <= 1e-12 * (1.0 + np.abs(fast[k]))), k
        if real or turned:
            mirror = np.conj(fast[k]) if real else -np.conj(fast[k])
            assert np.all(np.min(np.abs(mirror[:, None] - fast[k][None, :]), axis=1) == 0.0), k


def _has_real_form(c: np.ndarray) -> bool:
    r = c * np.array([1.0, -1j, -1.0, 1j])[np.arange(c.size) % 4]
    return not np.any(r.imag)


def _plain(monkeypatch):
    monkeypatch.setattr(range_ends, "_follower", lambda poly, om: None)
    monkeypatch.setattr(CharacteristicPolynomial, "_coefficients_one", None)


@pytest.mark.parametrize("changes", DAMPED)
def test_followed_root_gives_the_plain_ends_and_maxima(changes, monkeypatch):
    from coleman import stability

    rotor = worked_example(blades=3, **changes)
    poly = CharacteristicPolynomial(rotor)
    ranges = stability(rotor, omega_max=3.0).unstable_ranges
    assert ranges
    h = 3.0 / 400
    cases = []
    for r in ranges:
        for b, out in ((r.start, -1.0), (r.end, 1.0)):
            if b is not None:  # a bracket of one grid step around the end, stable side first
                cases.append((b.omega + out * 0.37 * h, b.omega - out * 0.63 * h))
    fast = [refine_boundary(poly, *c) for c in cases]
    peaks = [maximise_growth(poly, r.start.omega if r.start else 0.0, r.end.omega if r.end else 3.0,
                             r.omega_max_growth) for r in ranges]
    with monkeypatch.context() as m:
        _plain(m)
        plain = [refine_boundary(CharacteristicPolynomial(rotor), *c) for c in cases]
        plain_peaks = [maximise_growth(CharacteristicPolynomial(rotor), r.start.omega if r.start else 0.0,
                                       r.end.omega if r.end else 3.0, r.omega_max_growth) for r in ranges]
    for a, b in zip(fast, plain):
        assert a.method == b.method
        assert a.omega == pytest.approx(b.omega, rel=1e-13, abs=1e-15)
        assert a.omega_growth == pytest.approx(b.omega_growth, rel=1e-13, abs=1e-15)
    for (om_a, g_a, w_a), (om_b, g_b, w_b) in zip(peaks, plain_peaks):
        assert g_a == pytest.approx(g_b, rel=1e-12)
        assert om_a == pytest.approx(om_b, rel=1e-6)  # a flat maximum: its place is known to ~sqrt(eps)
        assert w_a.imag == -g_a


def test_a_followed_root_that_is_not_the_worst_is_not_certified():
    poly = CharacteristicPolynomial(worked_example(blades=3, **DAMPED[0]))
    om = 1.8
    r = poly.own_roots(np.array([om]))[0]
    best, least = r[np.argmax(-r.imag)], r[np.argmin(-r.imag)]
    assert range_ends._certified(poly, range_ends._Followed(poly, om, best), om + 1e-3)
    assert not range_ends._certified(poly, range_ends._Followed(poly, om, least), om + 1e-3)
    assert not range_ends._certified(poly, range_ends._Followed(poly, om, least), om)


def test_newton_that_does_not_converge_is_lost():
    poly = CharacteristicPolynomial(Rotor(A1=0.07, A2=0.22, A3=0.1, s=0.5, lambda_x=0.04, lambda_y=0.04,
                                          lambda_beta=0.02))
    fol = range_ends._Followed(poly, 1.0, complex(np.nan, 0.0))
    with pytest.raises(range_ends._Lost):
        fol.root(1.1)


@pytest.mark.parametrize("changes", ROTORS)
def test_refined_grid_coefficients_equal_a_fresh_evaluation(changes):
    """The coefficients at a refined grid, taken from those of the grid it refines, equal a fresh evaluation."""
    rotor = worked_example(blades=3, **changes)
    poly = CharacteristicPolynomial(rotor)
    grid = np.linspace(0.0, 3.0, 401)
    refined = np.union1d(grid, [0.00374, 1.2345, 2.9999])
    for suffix in ("", "_domega"):
        poly._generated(grid, suffix)
        got = poly._generated(refined, suffix)
        want = CharacteristicPolynomial(rotor)._generated_array(refined, suffix)
        np.testing.assert_allclose(got, want, rtol=1e-15, atol=0)
        np.testing.assert_array_equal(got[np.isin(refined, grid)], poly._generated(grid, suffix))


def test_a_diverging_newton_speed_gives_inf_not_an_error():
    """A speed where a power overflows (a Newton step of a range end that diverged) gives non-finite
    coefficients, as the array path does, not OverflowError; the analysis that met it completes."""
    rotor = Rotor(A1=1.4935803599467508e-122, A2=0.32, A3=0.1, s=math.inf, lambda_a=0.001)
    poly = CharacteristicPolynomial(rotor)
    with np.errstate(all="ignore"):
        assert not np.all(np.isfinite(poly.coefficients(np.array([2.57e105]))))
        assert not all(math.isfinite(abs(c)) for c in poly._coefficients_one(2.57e105))
    from coleman import stability

    with np.errstate(all="ignore"):
        res = stability(rotor, omega_max=3.0)
    assert res.unstable_ranges
