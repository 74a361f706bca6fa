"""The drillstring simulation against closed forms and an independent formulation (issue 16's checks).

Every case is short (a few hundred steps per run) so that the file runs in about half a minute.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from coleman.drillstring import Drillstring, Settings, simulate, simulate_batch
from coleman.drillstring.rhs import STATE

GEOM = dict(length=0.73, outer_diameter=0.012, borehole_diameter=0.021)
BASE = Drillstring(stabilizer_diameter=0.021, **GEOM)
M, K, W, C = BASE.total_mass, BASE.stiffness, BASE.natural_frequency, BASE.clearance
R_C = 0.006 / C                                        # collar radius over clearance


def jeffcott(zeta=0.1, **kw):
    """Full-gauge stabilizers (no dead band), linear damping zeta, rigid pipe: the damped Jeffcott rotor."""
    return Drillstring(stabilizer_diameter=0.021, linear_damping=2 * zeta * M * W, **GEOM, **kw)


@pytest.mark.parametrize("eta", [0.5, 2.0])
def test_linear_limit_is_the_damped_jeffcott_orbit_with_phase_inversion(eta):
    """Steady orbit = eq. (B9) to 1e-6 of its amplitude; lag below 90 deg under the critical, near 180 above."""
    zeta = 0.1
    m = jeffcott(zeta, eccentricity=2e-4)
    s = simulate(m, eta * W, settings=Settings(transient=140.0, window=8.0, rtol=1e-9, atol=1e-12))
    eps = m.groups(eta * W)["eps"]
    H = eps * eta**2 / (1 - eta**2 + 2j * zeta * eta)
    w = s.window
    z = s.states[0, w] + 1j * s.states[1, w]
    exact = H * np.exp(1j * eta * s.tau[w])
    assert np.max(np.abs(z - exact)) < 1e-6 * abs(H), (eta, np.max(np.abs(z - exact)) / abs(H))
    lag = math.degrees(-np.angle(np.mean(z / np.exp(1j * eta * s.tau[w]))))
    assert lag == pytest.approx(math.degrees(math.atan2(2 * zeta * eta, 1 - eta**2)), abs=1e-4)
    assert (lag < 90) if eta < 1 else (lag > 150)      # above the critical the centre of mass moves inside
    assert s.measures.whirl[0] == "no contact"


def test_energy_closes_over_a_run_with_contact():
    """Flexible torsion and axial pipe, pull-out, wall and stabilizer contact with friction and damping."""
    m = Drillstring(stabilizer_diameter=0.019, eccentricity=3e-3, drag=3.0, linear_damping=4.0,
                    wall_stiffness=10 * K, wall_damping=5.0, wall_friction=0.3, stabilizer_friction=0.2,
                    torsional_stiffness=0.17, polar_inertia=8.3e-4 + 0.324 * 9e-6, torsional_damping=2.4e-3,
                    axial_stiffness=2e3, axial_damping=5.0, axial_mass=0.6, **GEOM)
    r = simulate_batch(m, np.array([0.8, 1.3]) * W, [0.3, 0.1],
                       settings=Settings(transient=5.0, window=20.0, rtol=1e-9, atol=1e-12))
    assert np.all(r.wall_contact > 0.05) and np.all(r.stabilizer_contact > 0.05), r.wall_contact
    assert all(np.all(d > 0) for d in r.dissipation.values()), r.dissipation
    assert np.all(r.energy_closure < 1e-6), r.energy_closure


def _whirl_residual(theta, eta, nu, mu, xi, s_eps):
    """Tangential balance of a steady circular backward whirl in full contact (S = 0, no unbalance)."""
    p = (theta**2 - 1) / (nu + 1 - theta**2)        # radial balance: delta theta^2 = delta + nu p
    v = (1 + p) * theta
    st = v + R_C * eta                              # collar slip, eq. (B5)
    return -xi * abs(v) * v - mu * nu * p * st / math.hypot(st, s_eps)


def test_rolling_follows_the_kinematic_whirl_then_dry_whip_locks():
    """Rolling: lambda = -R/(c_o + p) up to the creep of the regularised friction; dry whip: the whirl
    slips at a frequency that no longer follows the speed (the steady root, found by brentq)."""
    nu, mu, xi, s_eps = 30.0, 0.5, 0.2, 0.05
    m = Drillstring(stabilizer_diameter=0.021, drag=xi * M / C, wall_stiffness=nu * K, wall_friction=mu,
                    stabilizer_friction=0.0, wall_damping=0.05 * M * W, **GEOM)
    etas = np.array([1.5, 10.0])
    th0 = -R_C * etas / 1.05
    r = simulate_batch(m, etas * W, settings=Settings(transient=30.0, window=15.0, slip=s_eps),
                       initial=np.array([[1.05, 1.05], [0, 0], [0, 0], th0 * 1.05]))
    theta = r.whirl_ratio * etas
    grid = np.linspace(-math.sqrt(nu + 1) + 1e-9, -1 - 1e-9, 4001)

    def roots(eta, se):
        f = [_whirl_residual(t, eta, nu, mu, xi, se) for t in grid]
        return [brentq(_whirl_residual, grid[i], grid[i + 1], args=(eta, nu, mu, xi, se))
                for i in range(len(grid) - 1) if np.sign(f[i]) != np.sign(f[i + 1])]

    def rolling(eta, se):                               # the root with the least slip
        return min(roots(eta, se), key=lambda t: abs((1 + (t**2 - 1) / (nu + 1 - t**2)) * t + R_C * eta))

    # rolling at eta = 1.5: the simulated whirl is the steady rolling root, which tends to the kinematic value
    roll = rolling(1.5, s_eps)
    assert theta[0] == pytest.approx(roll, rel=1e-5)
    p = (roll**2 - 1) / (nu + 1 - roll**2)
    kinematic = -R_C * 1.5 / (1 + p)
    assert abs(roll / kinematic - 1) < 0.025          # creep of s_eps = 0.05
    sharp = rolling(1.5, 1e-5)
    p = (sharp**2 - 1) / (nu + 1 - sharp**2)
    assert sharp == pytest.approx(-R_C * 1.5 / (1 + p), rel=1e-4)   # s_eps -> 0: the kinematic whirl
    assert r.whirl[0] == "backward whirl, rolling" and r.slip[0] < 0.05
    # dry whip at eta = 10: slipping, at the slipping root, which hardly moves with the speed (the lock)
    whip = min(roots(10.0, s_eps))                     # the fastest backward whirl
    assert theta[1] == pytest.approx(whip, rel=1e-5)
    assert r.whirl[1] == "backward whirl, slipping" and r.slip[1] > 0.2
    assert min(roots(20.0, s_eps)) == pytest.approx(whip, rel=2e-3)
    assert 0.7 * math.sqrt(1 + nu) < abs(whip) < math.sqrt(1 + nu)   # below the natural frequency in contact
    assert abs(whip) < R_C * 10.0 / 3                 # far below the kinematic whirl speed


def test_frictionless_rub_is_forward_synchronous_at_clearance_plus_wall_deflection():
    nu, zeta, eta = 10.0, 0.3, 2.0
    m = jeffcott(zeta, eccentricity=0.0, wall_stiffness=nu * K, wall_friction=0.0, stabilizer_friction=0.0)
    m = Drillstring(**{**m.__dict__, "eccentricity": 1.5 * C * M / BASE.mass})   # eps = 1.5
    eps = m.groups(eta * W)["eps"]
    r_exact = brentq(lambda r: r * abs(1 - eta**2 + nu * (r - 1) / r + 2j * zeta * eta) - eps * eta**2, 1.0, 5.0)
    s = simulate(m, eta * W, settings=Settings(transient=100.0, window=10.0, rtol=1e-9, atol=1e-12))
    w = s.window
    radius = s.derived["radius"][w]
    assert s.measures.whirl[0] == "forward synchronous rub"
    assert np.max(np.abs(radius - r_exact)) < 1e-6 * r_exact
    deflection = s.derived["wall_force"][w] / nu          # the static wall deflection N / k_w
    assert np.max(np.abs(radius - (1 + deflection))) < 1e-9
    assert r_exact > 1.01


def test_batch_runs_equal_single_runs():
    m = Drillstring(stabilizer_diameter=0.019, eccentricity=2e-4, support_stiffness=K, drag=3.0, **GEOM)
    sets = Settings(transient=20.0, window=20.0)
    b = simulate_batch(m, np.array([0.7, 1.0, 1.2]) * W, [0.0, 0.2, 0.5], settings=sets)
    for i, (eta, v) in enumerate(zip((0.7, 1.0, 1.2), (0.0, 0.2, 0.5))):
        one = simulate_batch(m, [eta * W], [v], settings=sets)
        assert one.acceleration_rms[0] == pytest.approx(b.acceleration_rms[i], rel=1e-12)
        assert one.steps[0] == b.steps[i]


def test_against_an_independent_formulation_with_contact():
    """solve_ivp with a plain-Python right-hand side (tests/reference) gives the same RMS acceleration."""
    from reference.drillstring_model import rhs

    m = Drillstring(stabilizer_diameter=0.019, eccentricity=3e-3, support_stiffness=K, drag=3.0, linear_damping=4.0,
                    wall_stiffness=10 * K, wall_damping=5.0, **GEOM)
    eta = 1.2
    sets = Settings(transient=15.0, window=15.0, rtol=1e-10, atol=1e-12)
    ours = simulate_batch(m, [eta * W], settings=sets)
    g = m.groups(eta * W)
    args = tuple(g[k] for k in ("eta", "eps", "zeta_s", "k0", "nu", "cw", "xi", "z2", "mu_s", "mu_c", "r_s", "r_c",
                                "v", "s_eps", "pe"))
    from coleman.drillstring.simulation import initial_state
    from coleman.drillstring.model import parameter_matrix

    y0 = list(initial_state(parameter_matrix([g]))[:4, 0]) + [0.0]
    a = solve_ivp(rhs, (0, 15.0), y0, method="DOP853", rtol=1e-12, atol=1e-14, args=args)
    y1 = list(a.y[:, -1])
    y1[4] = 0.0
    b = solve_ivp(rhs, (15.0, 30.0), y1, method="DOP853", rtol=1e-12, atol=1e-14, args=args)
    assert ours.wall_contact[0] > 0.1
    assert ours.acceleration_rms[0] == pytest.approx(math.sqrt(b.y[4, -1] / 15.0), rel=1e-6)
    assert len(STATE) == 21


def test_tolerance_convergence_of_the_rms_acceleration():
    m = Drillstring(stabilizer_diameter=0.019, eccentricity=2e-3, support_stiffness=K, drag=3.0, linear_damping=4.0,
                    wall_stiffness=10 * K, wall_damping=5.0, **GEOM)
    a = [simulate_batch(m, [1.2 * W], settings=Settings(transient=15.0, window=15.0, rtol=rt, atol=rt * 1e-2))
         for rt in (1e-7, 1e-9)]
    assert a[0].wall_contact[0] > 0.1
    assert a[0].acceleration_rms[0] == pytest.approx(a[1].acceleration_rms[0], rel=1e-4)
