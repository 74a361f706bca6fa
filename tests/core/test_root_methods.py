"""The faster root-finding paths (issue 13) give the answers of the plain ones.

* the ``*_scalar`` twins of the generated coefficient functions equal the array functions to rounding;
* eq. 31 solved in its real form (``lambda = i w``) equals complex companion eigenvalues written out here;
* :func:`coleman.core.polyroots.aberth` finds every root of polynomials built from known roots, keeps
  conjugate pairs exact for real coefficients, and refuses a double root; :func:`~coleman.core.polyroots.newton`
  does too from close starts, and refuses starts that fall to one root;
* one rotor's grid roots (eigenvalues at every 8th speed, Newton between) equal eigenvalues at every speed;
* the batch path counts how each point was solved, and the Aberth rescue leaves few fallbacks;
* :func:`coleman.theory.damping.least_stabilising_damping` equals the plain scan and Brent's method on
  the full largest growth rate.
"""

from __future__ import annotations

import inspect
import math

import numpy as np
import pytest

from coleman._generated import polynomials as gen
from coleman.core.batch import stability as batch_stability
from coleman.core.polynomial import CharacteristicPolynomial, _anchored_roots, batched_roots
from coleman.core.polyroots import aberth, newton
from coleman.core.search import least_zero
from coleman.models import worked_example
from coleman.theory.damping import least_stabilising_damping, max_growth_over_speed

TWINS = sorted(n for n in dir(gen) if hasattr(gen, n + "_scalar") and not n.startswith("_"))


def test_every_generated_function_has_a_scalar_twin():
    public = {n for n in dir(gen) if not n.startswith("_") and callable(getattr(gen, n)) and not n.endswith("_scalar")}
    assert public and set(TWINS) == public


@pytest.mark.parametrize("name", TWINS)
def test_scalar_twin_equals_the_array_function(name):
    fn, twin = getattr(gen, name), getattr(gen, name + "_scalar")
    rng = np.random.default_rng(len(name))
    k = len(inspect.signature(fn).parameters)
    args = rng.uniform(-2.0, 2.0, size=(k, 40)) * rng.choice([1e-3, 1.0, 10.0], size=(k, 40))
    arrays = fn(*args)
    for i in range(args.shape[1]):
        for part, one in zip(arrays, twin(*(float(a) for a in args[:, i])), strict=True):
            one = np.array(one, dtype=complex)
            scale = np.max(np.abs(part[i])) + 1e-300
            assert np.max(np.abs(part[i] - one)) <= 4 * np.finfo(float).eps * scale, (name, args[:, i])


def test_coefficients_at_few_speeds_equal_the_array_path():
    poly = CharacteristicPolynomial(worked_example(blades=3).replace(s=0.5, lambda_x=0.04, lambda_y=0.04,
                                                                     lambda_beta=0.02))
    om = np.linspace(0.1, 2.9, 40)  # above the point-by-point limit: the array function
    many = poly.coefficients(om)
    few = np.concatenate([poly.coefficients(om[i:i + 4]) for i in range(0, 40, 4)])
    np.testing.assert_allclose(few, many, rtol=1e-14, atol=1e-14 * np.abs(many).max())


def _complex_companion_roots(c):
    d = c.shape[-1] - 1
    comp = np.zeros(c.shape[:-1] + (d, d), dtype=complex)
    comp[..., 0, :] = -c[..., 1:] / c[..., :1]
    comp[..., np.arange(1, d), np.arange(d - 1)] = 1.0
    return np.linalg.eigvals(comp)


@pytest.mark.parametrize("kw", [dict(s=0.5, lambda_x=0.04, lambda_y=0.04, lambda_beta=0.02),
                                dict(s=math.inf, lambda_x=0.03, lambda_beta=0.03),
                                dict(s=2.0, mu=1.3, lambda_x=0.1, lambda_y=0.02, lambda_beta=0.05, lambda_a=0.01)])
def test_real_form_roots_equal_complex_eigenvalues(kw):
    poly = CharacteristicPolynomial(worked_example(blades=4).replace(**kw))
    om = np.linspace(0.05, 3.0, 60)
    c = poly.reduced_coefficients(om)
    assert np.any(c.imag)  # damped: the complex coefficients of eq. 31
    ours = batched_roots(c)
    ref = _complex_companion_roots(c)
    for a, b in zip(ours, ref, strict=True):
        assert np.max(np.min(np.abs(a[:, None] - b[None, :]), axis=1)) <= 1e-11 * (1 + np.abs(b).max())
        # the pairs w, -conj(w) are exact
        assert np.max(np.min(np.abs(a[:, None] + np.conj(a)[None, :]), axis=1)) == 0.0


def test_aberth_finds_known_roots_from_rough_starts():
    rng = np.random.default_rng(3)
    N, F = 200, 4
    re, im = rng.uniform(-3, 3, (N, F)), rng.uniform(0.05, 2, (N, F))
    roots = np.concatenate([re + 1j * im, re - 1j * im], axis=1)  # conjugate pairs: real coefficients
    c = np.array([np.poly(r).real for r in roots])
    start = roots + rng.normal(scale=0.02, size=roots.shape) * (1 + np.abs(roots))
    z, ok = aberth(c, start, real=True)
    assert ok.mean() > 0.95
    for a, b in zip(z[ok], roots[ok]):
        assert np.max(np.min(np.abs(a[:, None] - b[None, :]), axis=1)) <= 1e-10 * (1 + np.abs(b).max())
        assert set(np.round(a, 12)) == set(np.round(np.conj(a), 12))  # closed under conjugation
        assert np.array_equal(np.sort_complex(a), np.sort_complex(np.conj(a)))  # exactly


def test_newton_finds_known_roots_from_close_starts_and_refuses_starts_that_meet():
    rng = np.random.default_rng(4)
    N, F = 200, 4
    re, im = rng.uniform(-3, 3, (N, F)), rng.uniform(0.05, 2, (N, F))
    roots = np.concatenate([re + 1j * im, re - 1j * im], axis=1)
    c = np.array([np.poly(r).real for r in roots])
    start = roots + rng.normal(scale=1e-3, size=roots.shape) * (1 + np.abs(roots))
    z, ok = newton(c, start, real=True)
    assert ok.mean() > 0.95
    for a, b in zip(z[ok], roots[ok]):
        # each start polished to the root it started next to, in its order
        assert np.max(np.abs(a - b)) <= 1e-10 * (1 + np.abs(b).max())
        assert np.array_equal(np.sort_complex(a), np.sort_complex(np.conj(a)))
    # two starts next to the same root converge to it: not all the roots, refused
    bad = start[:1].copy()
    bad[0, 1] = bad[0, 0] * (1 + 1e-6)
    assert not newton(c[:1], bad, real=True)[1][0]
    # a start that does not converge in the steps allowed is refused, not returned as a root
    assert not newton(c[:1], roots[:1] + 0.5, iterations=2)[1][0]


@pytest.mark.parametrize("kw", [dict(s=0.5, lambda_x=0.04, lambda_y=0.04, lambda_beta=0.02),
                                dict(s=math.inf, lambda_x=0.03, lambda_beta=0.03), dict(s=0.5), dict()])
def test_grid_roots_between_anchors_equal_eigenvalues_at_every_speed(kw):
    """The grid path (eigenvalues at every 8th speed, Newton's method from their quadratic interpolation
    between, eigenvalues where Newton is refused) against companion eigenvalues at every speed, on a
    uniform grid and on one with speeds inserted (unequal spacing, a short last interval)."""
    poly = CharacteristicPolynomial(worked_example(blades=3).replace(**kw))
    for om in (np.linspace(0.0, 3.0, 401), np.union1d(np.linspace(0.0, 3.0, 77), [0.1234, 0.48637, 2.5, 2.99])):
        c = poly.reduced_coefficients(om)
        ours = _anchored_roots(c)
        ref = batched_roots(c)
        assert ours.shape == ref.shape
        for a, b in zip(ours, ref, strict=True):
            gap = np.abs(a[:, None] - b[None, :])
            assert np.max(np.min(gap, axis=1)) <= 1e-12 * (1 + np.abs(b).max())  # every root found is a root
            assert np.max(np.min(gap, axis=0)) <= 1e-12 * (1 + np.abs(b).max())  # and every root is found


def test_aberth_refuses_a_double_root():
    c = np.poly([1.0, 1.0, -2.0, 0.5 + 1j, 0.5 - 1j]).real[None, :]
    z, ok = aberth(c, np.array([[0.9, 1.2, -2.1, 0.4 + 1.1j, 0.4 - 1.1j]]), real=True)
    assert not ok[0]


@pytest.mark.parametrize("case", ["aniso-damped", "aniso-undamped", "iso-damped"])
def test_batch_counts_how_each_point_was_solved_and_rarely_falls_back(engine, case):
    # undamped: inside an unstable range the roots are a quartet off the imaginary axis, and Aberth's steps
    # from the predicted roots on the axis would never leave it; isotropic: every root is double at
    # omega = 0, and so is every start at the next speed (the starts are moved apart for both)
    rng = np.random.default_rng(0)
    R, S = 300, 30
    p = {"A1": rng.uniform(0, 0.3, R), "A2": rng.uniform(0, 1, R), "A3": rng.uniform(0.01, 0.2, R),
         "blades": np.full(R, 4)}
    if case.startswith("aniso"):
        p.update(s=rng.uniform(0.3, 3, R), mu=rng.uniform(0.8, 1.6, R))
    if case.endswith("-damped"):
        lx = rng.uniform(0, 0.1, R)
        p.update(lambda_x=lx, lambda_y=lx if case.startswith("iso") else rng.uniform(0, 0.1, R),
                 lambda_beta=rng.uniform(0, 0.1, R))
    om = np.linspace(0.0, 3.0, S)
    res = batch_stability(p, om, engine=engine)
    n = res.solved_by
    assert n["eigenvalues"] + n["aberth"] + n["bairstow"] == R * S
    assert n["bairstow"] >= 0.85 * R * (S - 1)  # the march itself: a broken Bairstow step would leave it to Aberth
    if engine == "numpy":
        assert n["eigenvalues"] >= R and n["aberth"] > 0  # each first speed; speeds after omega = 0 need the rescue
        assert n["eigenvalues"] - R <= 0.01 * R * (S - 1)
    else:  # the kernel starts each rotor by Aberth's method from a circle (on eq. 32 for an isotropic pylon)
        assert n["aberth"] >= 0.9 * R and n["eigenvalues"] <= 0.01 * R * S
    ref = batch_stability(p, om, method="eigvals")
    assert ref.solved_by["eigenvalues"] == R * S
    np.testing.assert_allclose(res.growth[:, 1:], ref.growth[:, 1:], rtol=0, atol=1e-12)


@pytest.mark.parametrize("free, kw", [("lag", dict(s=0.5, lambda_x=0.2, lambda_y=0.2)),
                                      ("pylon", dict(lambda_beta=0.3)),
                                      ("lag", dict(s=2.0, mu=1.2, lambda_x=0.3, lambda_y=0.1))])
def test_least_stabilising_damping_equals_plain_scan_and_brent(free, kw):
    base = worked_example(blades=3).replace(**kw)

    def rotor_at(lam):
        return base.replace(lambda_beta=lam) if free == "lag" else base.replace(lambda_x=lam, lambda_y=lam)

    fast = least_stabilising_damping(rotor_at, 3.0, omega_min=1e-6, limit=5.0)
    plain = least_zero(lambda lam: max_growth_over_speed(rotor_at(lam), 3.0, omega_min=1e-6), 5.0,
                       steps=200, xtol=1e-12, rtol=1e-10)
    assert math.isfinite(fast) and abs(fast - plain) <= 1e-10 * max(1.0, plain)
    assert max_growth_over_speed(rotor_at(0.99 * fast), 3.0, omega_min=1e-6) > 0
    assert max_growth_over_speed(rotor_at(1.01 * fast), 3.0, omega_min=1e-6) < 0
