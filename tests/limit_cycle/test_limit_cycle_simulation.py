"""Time simulation with the damper laws against the describing-function limit cycles.

Each simulation starts on the critical mode of the equivalent rotor (the individual-blade eigenproblem in
the rotating frame) at a chosen lag amplitude, integrates the linearised rotor equations with the law's
moment at every hinge (DOP853), and measures the envelope of the lag motion.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from coleman.errors import ParameterError
from coleman.floquet import BladedRotor
from coleman.floquet.simulate import simulate
from coleman.io.rotor_file import load_rotor
from coleman.models import example_file
from coleman.rotor.damper_law import ElastomericLaw, LinearLaw, ReliefValveLaw
from coleman.theory.limit_cycle import limit_cycles_at

from limit_cycle.simulation_helpers import run, run_floquet  # tests/ is on sys.path (conftest)

RPM = math.pi / 30
SPR = 32  # samples per revolution in simulation_helpers.run


@pytest.fixture(scope="module")
def example():
    cfg = load_rotor(example_file("friction_damped"))
    return cfg.rotor, cfg.lag_damper_law


@pytest.mark.parametrize("rpm", [160.0, 180.0, 200.0])
def test_friction_unstable_cycle_divides_decay_from_growth(example, rpm):
    """Just below the unstable limit cycle (-5 %) a disturbance decays; just above it (+5 %) grows (40 revolutions)."""
    rotor, law = example
    (c,) = limit_cycles_at(rotor, law, rpm * RPM)
    assert not c.stable
    _, below = run(rotor, law, c.speed, 0.95 * c.amplitude, c.frequency, 40)
    _, above = run(rotor, law, c.speed, 1.05 * c.amplitude, c.frequency, 40)
    assert below[0] == pytest.approx(0.95 * c.amplitude, rel=0.02)
    assert above[0] == pytest.approx(1.05 * c.amplitude, rel=0.02)
    assert np.mean(below[-SPR:]) < 0.5 * below[0], f"{rpm} rpm: started below the cycle, did not decay"
    assert np.mean(above[-SPR:]) > 1.5 * above[0], f"{rpm} rpm: started above the cycle, did not grow"


@pytest.mark.parametrize("rpm", [160.0, 180.0, 200.0])
def test_friction_unstable_cycle_on_an_anisotropic_pylon(example, rpm):
    """The example on an anisotropic pylon (K_y = 1.5 K_x, m_y = 1.3 m_x): the describing function uses the
    root with Re w_f >= 0 of each mirror pair; started on the Floquet mode at 0.95 and 1.05 times the cycle,
    the simulation decays and grows."""
    base, law = example
    rotor = replace(base, stiffness_y=1.5 * base.stiffness_x, pylon_mass_y=1.3 * base.pylon_mass_x, damping_y=12e3)
    assert not rotor.to_rotor().isotropic
    (c,) = limit_cycles_at(rotor, law, rpm * RPM)
    assert not c.stable
    _, below = run_floquet(rotor, law, c.speed, 0.95 * c.amplitude, c.frequency, 40)
    _, above = run_floquet(rotor, law, c.speed, 1.05 * c.amplitude, c.frequency, 40)
    assert np.mean(below[-SPR:]) < 0.5 * np.mean(below[:SPR]), f"{rpm} rpm: started below the cycle, did not decay"
    assert np.mean(above[-SPR:]) > 1.5 * np.mean(above[:SPR]), f"{rpm} rpm: started above the cycle, did not grow"


@pytest.mark.parametrize("rpm", [160.0, 180.0, 200.0])
def test_stable_cycle_amplitude_agrees_with_the_describing_function(rpm):
    """A progressive bilinear damper: started at 0.7 and 1.4 times the cycle, both settle on it within 5 %."""
    rotor = replace(load_rotor(example_file("friction_damped")).rotor, lag_damper=0.0)
    law = ReliefValveLaw(300.0, 3000.0, 30.0)
    (c,) = limit_cycles_at(rotor, law, rpm * RPM)
    assert c.stable
    for start in (0.7, 1.4):
        _, env = run(rotor, law, c.speed, start * c.amplitude, c.frequency, 60)
        settled = float(np.mean(env[-20 * SPR:]))  # the mean over the last 20 revolutions
        assert settled == pytest.approx(c.amplitude, rel=0.05), (rpm, start, math.degrees(settled),
                                                                 math.degrees(c.amplitude))


@pytest.mark.parametrize("linear", [True, False])
def test_linear_law_simulates_as_the_linear_damper(linear):
    rotor = load_rotor(example_file("friction_damped")).rotor
    bare = BladedRotor.from_physical(replace(rotor, lag_damper=0.0))
    plain = BladedRotor.from_physical(rotor)
    omega = 175 * RPM
    kw = dict(initial={"beta": [0.03, 0, 0, 0]}, samples_per_rev=16, linear=linear)
    a = simulate(plain, omega, 10 * 2 * math.pi / omega, **kw)
    b = simulate(bare, omega, 10 * 2 * math.pi / omega, lag_damper_law=LinearLaw(rotor.lag_damper), **kw)
    scale = np.max(np.abs(a.q), axis=0)
    assert np.max(np.abs(a.q - b.q) / scale) < 1e-7


def test_simulate_refuses_a_law_without_time_domain_form():
    rotor = BladedRotor.from_physical(load_rotor(example_file("friction_damped")).rotor)
    law = ElastomericLaw([0.01, 0.02], [1.0, 1.0], [1.0, 1.0])
    with pytest.raises(ParameterError, match="lag_damper_law"):
        simulate(rotor, 18.0, 1.0, lag_damper_law=law)
    with pytest.raises(ParameterError, match="lag_damper_law"):
        simulate(rotor, 18.0, 1.0, lag_damper_law="friction")
