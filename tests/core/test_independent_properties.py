"""Property tests against the independent reference model, in the hard corners.

The strategies deliberately include what the older properties avoid: ``s = 0`` and
``s = inf`` exactly, ``s`` within 1e-3 of 1, ``A3`` down to 1e-8, damping from zero up
through tiny values (1e-7) to moderate ones, lag damping within 1e-6 .. 1e-2 of the least
stabilising value, and speeds placed within 1e-10 .. 1e-3 of a reported range end.  The
reference is ``tests/reference/multiblade_model.py`` (real fixed-frame multiblade
state-space model, restricted to the coordinates of eq. 31, ``x, y, beta_1c, beta_1s``).

``test_verdict_near_range_ends_matches_reference_random`` is NOT derandomised: every run
draws new examples.  When it fails, Hypothesis prints the falsifying example (and
``print_blob``); add it to ``EXPLICIT`` below as a permanent case.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, note, settings
from hypothesis import strategies as st

import coleman as cm
from coleman import CharacteristicPolynomial, Rotor
from coleman.core.verdict import root_tolerances
from coleman.design.queries import min_damping
from coleman.models import worked_example
from reference import floquet_model as fm
from reference import multiblade_model as mb

OMEGA_MAX = 3.0


def _cyclic_growth(rotor: Rotor, omega: float) -> float:
    """Largest real part of the reference's eq.-31 exponents (collective / differential modes left out)."""
    rigid = math.isinf(rotor.s)
    model = fm.from_nondimensional(rotor.A1, rotor.A2, rotor.A3, s=0.0 if rigid else rotor.s, mu=rotor.mu,
                                   lambda_x=rotor.lambda_x, lambda_y=rotor.lambda_y,
                                   lambda_beta=rotor.lambda_beta, lambda_a=rotor.lambda_a, n=rotor.blades, w_r=1.0)
    A = mb.state_matrix(model, omega, rigid_y=rigid, cyclic_only=True, check_constant=False)
    return float(np.max(np.linalg.eigvals(A).real))


s_values = st.one_of(st.just(0.0), st.just(math.inf), st.just(1.0),
                     st.floats(-1e-3, 1e-3).map(lambda d: 1.0 + d),
                     st.floats(-1.3, 1.3).map(lambda e: 10.0 ** e))
damping = st.one_of(st.just(0.0), st.floats(-7, -1).map(lambda e: 10.0 ** e))


@st.composite
def hard_rotors(draw):
    mu = draw(st.floats(0.7, 1.5))
    s = draw(s_values)
    iso = s == 1.0 and draw(st.booleans())
    mu = 1.0 if iso else mu
    a3 = 10.0 ** draw(st.floats(-8, math.log10(0.45 * min(1.0, mu))))
    lx = draw(damping)
    return Rotor(A1=draw(st.floats(0.0, 0.3)), A2=draw(st.floats(0.0, 1.0)), A3=a3, s=s, mu=mu,
                 lambda_x=lx, lambda_y=lx if iso else draw(damping), lambda_beta=draw(damping),
                 lambda_a=draw(st.one_of(st.just(0.0), st.floats(-6, -1.5).map(lambda e: 10.0 ** e))),
                 blades=draw(st.integers(3, 6)))


@given(rotor=hard_rotors(), omega=st.floats(0.05, OMEGA_MAX))
@settings(max_examples=120, deadline=None, derandomize=True)
def test_eq31_growth_rate_matches_reference_in_hard_corners(rotor, omega):
    """The package's growth rate (roots of eq. 31) equals the reference's to rounding.

    Away from a multiple root both are exact to ~1e-15 times the size of the roots; close to a
    double root (a range end, or A3 -> 0 where branches touch) a root moves by up to
    ~sqrt(1e-16) = 1e-8.  Measured maximum on 2000 random draws of this strategy: 4.9e-11
    (A3 = 1e-8, lambda_beta = 1e-7); held to 1e-9.
    """
    g_pkg = float(np.max(-CharacteristicPolynomial(rotor).roots(np.array([omega]))[0].imag))
    g_ref = _cyclic_growth(rotor, omega)
    note(f"package {g_pkg!r}, reference {g_ref!r}")
    assert g_pkg == pytest.approx(g_ref, rel=0, abs=1e-9)


#: Falsifying examples found by the random run, kept as explicit cases: (rotor keywords, which end, offset).
EXPLICIT: list[tuple[dict, float, float]] = [
    # undamped, 1e-10 inside a range start whose growth rises as ~8.7e-4 sqrt(d): the true growth is
    # ~9e-9, but the reference's eigenvalues, ill-conditioned at the double root, read 4e-13 .. 1e-9
    (dict(A1=0.0, A2=0.0, A3=1e-6, s=0.0, mu=1.5), 0.0, 1e-10),
    # damped, near-double roots at low speed: the package reports omega < 0.0626 as a marginal range
    # (max growth -2.5e-13, within its per-root tolerance there); the reference decays at -1.6e-9
    (dict(A1=0.0, A2=0.875, A3=1e-8, lambda_y=0.1, lambda_beta=1e-5, blades=3), 0.0, -1e-4),
    # undamped, A3 = 1e-8: 1e-10 inside a range start the growth is only 5.7e-10
    (dict(A1=0.0, A2=0.0, A3=1e-8, s=0.0, mu=1.392640569151761), 0.0, 1e-10),
    # damped, a nearly double root: 1e-6 past a range start placed at the tolerance band's edge the
    # reference decays at -3.3e-9, inside the least-damped root's tolerance of 5.5e-9 ("not stable")
    (dict(A1=6.103515625e-05, A2=0.0, A3=1e-08, s=1.0, mu=0.875, lambda_beta=10.0 ** -2.5, blades=3), 0.0, 1e-6),
]


#: An end the package could only bisect (Newton on the double root did not converge) is placed by the
#: verdict's tolerance band, not to rounding: before the sub-grid search stopped examining mirror-image
#: root pairs twice (issue 13), the end near omega = 1.0025685 at A3 = 1e-8, s = 0, A1 = A2 = 0, mu = 1.5
#: was bisected and came out 3.8e-9 early (see test_nearly_degenerate_double_root_end_to_rounding).
#: Speeds that close to a bisected end are not judged.
BISECTION_RESOLUTION = 1e-7


def _verdict_case(rotor: Rotor, which: float, offset: float):
    res = cm.stability(rotor, omega_max=OMEGA_MAX)
    ends = sorted(((b.omega, b.method) for r in res.unstable_ranges for b in (r.start, r.end) if b is not None))
    if not ends:
        return None
    end, method = ends[int(which * len(ends)) % len(ends)]
    if method == "bisection" and abs(offset) < BISECTION_RESOLUTION:
        return None
    omega = end + offset
    if not 0.02 < omega < OMEGA_MAX:
        return None
    hits = [r for r in res.unstable_ranges
            if (r.start is None or r.start.omega <= omega) and (r.end is None or omega <= r.end.omega)]
    return omega, bool(hits), bool(hits) and all(r.marginal for r in hits)


@given(rotor=hard_rotors(), which=st.floats(0, 1, exclude_max=True),
       offset=st.floats(-10, -3).map(lambda e: 10.0 ** e) | st.floats(-10, -3).map(lambda e: -(10.0 ** e)))
@settings(max_examples=25, deadline=None, derandomize=False, database=None, print_blob=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
def test_verdict_near_range_ends_matches_reference_random(rotor, which, offset):
    """A speed 1e-10 .. 1e-3 to either side of a reported range end is called unstable exactly when the
    reference clearly grows there, and stable when it clearly decays.

    "Clearly": the verdict is conservative, so a speed whose growth lies within the package's
    tolerance of zero (1e-11 damped, 1e-7 undamped, larger near multiple roots) is "not stable"
    and may sit inside a range reported as marginal.  Judged are damped |g| > 1e-9, undamped
    g > 1e-6 (unstable) and g < 1e-12 (a neutral side reads ~1e-14), the latter only when the
    reference is also below 1e-12 ten times as far from the end.  Undamped, any positive growth is
    an instability, and with A3 down to 1e-8 it rises only as ~6e-5 sqrt(d) from a range end
    (5.7e-10 at d = 1e-10); next to the double root the reference's eigenvalues also carry errors
    of ~sqrt(eps) (1e-8) either way, so an unstable side can read near zero 1e-10 from the end,
    but not 1e-9 from it.
    """
    case = _verdict_case(rotor, which, offset)
    if case is None:
        return
    omega, inside, marginal = case
    g = _cyclic_growth(rotor, omega)
    note(f"omega {omega!r}, reported unstable {inside} (marginal {marginal}), reference growth {g!r}")
    if rotor.damped:
        # the verdict promises "stable" only below minus the least-damped root's own tolerance, which near
        # a nearly double root exceeds 1e-9 (5.5e-9 for A3 = 1e-8, lambda_beta = 10^-2.5, mu = 0.875)
        roots, tol = root_tolerances(CharacteristicPolynomial(rotor), np.array([omega]))
        band = max(1e-9, float(tol[0][np.argmax(-roots.imag[0])]))
        if g > 1e-9:
            assert inside
        elif g < -band:
            assert not inside or marginal  # a marginal range may hold decay within its per-root tolerance
    elif g > 1e-6:
        assert inside
    elif g < 1e-12 and 0.02 < omega + 9 * offset < OMEGA_MAX and _cyclic_growth(rotor, omega + 9 * offset) < 1e-12:
        assert not inside


for _kw, _which, _offset in EXPLICIT:  # pragma: no cover - filled from failures
    test_verdict_near_range_ends_matches_reference_random = example(Rotor(**_kw), _which, _offset)(
        test_verdict_near_range_ends_matches_reference_random)


def test_nearly_degenerate_double_root_end_to_rounding():
    """Undamped A3 = 1e-8, s = 0, A1 = A2 = 0, mu = 1.5: the range end near omega = 1.0025685 is the double root
    (P = P_w = 0, found by Newton from 1e-6 inside) at 1.00256849718, to rounding.

    This end used to be bisected, 3.8e-9 early (the reference still grows at 1.8e-6 1e-9 past it): Newton
    did not converge from the bisected end.  Since the sub-grid search examines each mirror-image pair of
    roots once (issue 13) the bracket is another and Newton converges; Newton's basin at such ends is still
    narrow (it converges from 1e-6 and 1e-4 inside, not from 3e-7 or 3e-6), and with numpy 2.4.6 the
    bisected end fell outside it again; so ``refine_boundary`` also starts Newton 1e-6, 1e-5 and 1e-4
    inside the unstable side.  Other nearly degenerate ends may still be bisected
    (``Boundary.method == "bisection"``, placed by the verdict's tolerance).
    """
    rotor = Rotor(A1=0.0, A2=0.0, A3=1e-8, s=0.0, mu=1.5)
    end = cm.stability(rotor, omega_max=OMEGA_MAX).unstable_ranges[0].end
    assert end.method == "double-root"
    assert end.omega == pytest.approx(1.00256849718, abs=1e-10)


@pytest.fixture(scope="module")
def least_lag_damping():
    """Fig. 10 style: lambda_x = lambda_y = 0.145 on the worked example, lag damper sized over 0 .. 2.5."""
    rotor = worked_example(lambda_x=0.145, lambda_y=0.145)
    return rotor, min_damping(rotor, "lag", (0.0, 2.5), limit=5.0).value


@given(eps=st.floats(-6, -2).map(lambda e: 10.0 ** e), side=st.sampled_from([-1.0, 1.0]))
@settings(max_examples=8, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_least_lag_damping_is_the_reference_threshold(least_lag_damping, eps, side):
    """(1 - eps) times the least lag damping leaves the reference unstable somewhere in 0 .. 2.5, and
    (1 + eps) times it stable everywhere (eps down to 1e-6; the damping is found to ~1e-10 relative)."""
    rotor, value = least_lag_damping
    r = rotor.replace(lambda_beta=value * (1.0 + side * eps))
    worst, at = mb.max_growth_in(lambda w: _cyclic_growth(r, w), 0.02, 2.5)
    note(f"lambda_beta {r.lambda_beta!r}: reference worst growth {worst!r} at {at!r}")
    assert (worst > 0) == (side < 0)
