"""The seed's qualitative findings (Agostini & Nicoletti 2014, section 4) with the example rig.

The rig of ``coleman/examples/drillstring_backreaming.toml``; short windows (100 natural periods / 2 pi)
and few speeds.  Where the model does not reproduce a finding, the test says so and pins what it gives.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from coleman.drillstring import Settings, simulate_batch
from coleman.drillstring.map import drillstring_map
from coleman.io.drillstring_file import load_drillstring
import coleman

EXAMPLES = Path(coleman.__file__).parent / "examples"
RPM = np.array([1600.0, 2000.0, 2300.0, 2450.0, 2600.0, 2800.0, 3200.0])
SETTINGS = Settings(transient=100.0, window=100.0)


@pytest.fixture(scope="module")
def rig():
    return load_drillstring(EXAMPLES / "drillstring_backreaming.toml").model


def test_acceleration_peaks_near_the_critical_speed_and_drops_above(rig):
    """Seed fig. 6: the RMS acceleration peaks at the first bending critical (the seed: 39.9 Hz) and drops
    above it (the self-centring of the unbalance); the pull-out speed hardly matters without contact."""
    m = drillstring_map(rig, RPM * np.pi / 30, [0.0, 0.5], settings=SETTINGS)
    a = m.grid("acceleration_rms")[:, :, 0]
    crit = rig.critical_speed * 30 / np.pi
    peak = RPM[np.argmax(a[:, 0])]
    assert abs(peak - crit) / crit < 0.08, (peak, crit)
    assert a[-1, 0] < 0.3 * a[:, 0].max()                  # 3200 rpm: well below the peak
    assert np.all(np.diff(a[:3, 0]) > 0)                    # rising towards the critical
    assert np.allclose(a[:, 0], a[:, 1], rtol=0.05)         # pull-out speed: a few per cent at most
    assert set(m.measures.whirl) == {"no contact"}          # seed fig. 8a: the shaft never touches the tube


def test_impulse_with_ten_times_the_unbalance(rig):
    """Seed fig. 9 (ten times the unbalance): the impulse grows with speed below the critical and drops past
    it.  The seed's rise again far above the critical is NOT reproduced: here the self-centred orbit
    (radius m e / (m + m_f) = 0.035 c_o) stays inside the stabilizer clearance (0.22 c_o), so far above
    the critical nothing touches and the impulse is 0."""
    m = drillstring_map(replace(rig, eccentricity=0.2e-3), np.array([2000.0, 2300.0, 2450.0, 2600.0, 2800.0, 4000.0])
                        * np.pi / 30, [0.0], settings=SETTINGS)
    imp = m.grid("impulse")[:, 0, 0]
    assert imp[0] < imp[1] < imp[2] < imp[3]                # grows up to the critical
    assert imp[4] < 0.2 * imp[3]                            # drops past it
    assert imp[5] == 0.0                                    # far above: no contact (the seed: rises again)


def test_stabilizer_friction_effect(rig):
    """Seed fig. 7: a higher stabilizer friction raises the acceleration by about 30 %.  NOT reproduced:
    here the stabilizers touch only near the critical with ten times the unbalance, and doubling the friction
    changes the RMS acceleration there by a few per cent (either sign); without contact it changes nothing."""
    m = drillstring_map(replace(rig, eccentricity=0.2e-3), np.array([2000.0, 2450.0]) * np.pi / 30, [0.0],
                        [0.13, 0.26], settings=SETTINGS)
    a = m.grid("acceleration_rms")[:, 0, :]
    assert a[0, 0] == pytest.approx(a[0, 1], rel=1e-9)      # 2000 rpm: no stabilizer contact
    assert m.grid("stabilizer_contact")[1, 0, 0] > 0
    assert abs(a[1, 1] / a[1, 0] - 1) < 0.1


def test_friction_cannot_act_at_the_seed_unbalance_even_with_the_bare_dead_band(rig):
    """Why seed fig. 7 (+30 % with the stabilizer friction, low unbalance) is not reproduced
    (docs/drillstring.md, "Checks and the seed's findings"): at e = 0.02 mm nothing touches, with the support
    stiffness or with the seed's bare dead band (k_0 = 0), even starting against the stabilizers, so the
    friction coefficient (0.13 or 0.22) cannot change the motion."""
    rpm = np.array([1800.0, 2450.0, 3200.0])
    for k0, initial in ((rig.support_stiffness, None), (0.0, "leaning")):
        model = replace(rig, support_stiffness=k0)
        R = np.repeat(rpm * np.pi / 30, 2)
        init = None
        if initial:
            init = np.zeros((4, R.size))
            init[0] = 1.01 * model.groups(R[0])["zeta_s"]      # at rest against the stabilizers
        m = simulate_batch(model, R, 0.1, np.tile([0.13, 0.22], rpm.size), settings=SETTINGS, initial=init)
        assert np.all(m.stabilizer_contact[1::2] == 0) and np.all(m.wall_contact == 0), k0
        # leaning: the friction acts only while the BHA is pushed off the stabilizers, before the window
        # (it shifts where the BHA comes to rest in the dead band: 7e-7 at most), not the 30 % of the seed
        tol = 1e-5 if initial else 1e-12
        assert np.allclose(m.acceleration_rms[1::2], m.acceleration_rms[::2], rtol=tol, atol=0), k0


def test_seed_equations_as_written_friction_drives_a_backward_stabilizer_whirl(rig):
    """The seed's equations as written (bare dead band k_0 = 0, quadratic drag only, no linear damping), at its
    unbalance (docs/drillstring.md, "Checks and the seed's findings"): without friction the BHA barely touches
    the stabilizers; with friction it whirls backwards on them (0.13) and strikes the tube (0.22).  Friction
    changes the RMS acceleration by factors there, not the seed's 30 %, and 0.22 contradicts the seed's
    "the shaft did not shock against the tube": this reading does not reproduce fig. 7 either."""
    model = replace(rig, support_stiffness=0.0, linear_damping=0.0)
    m = simulate_batch(model, np.full(3, 2400.0 * np.pi / 30), 0.1, [0.0, 0.13, 0.22], settings=SETTINGS)
    assert m.stabilizer_contact[0] < 0.5 and m.wall_contact[0] == 0          # measured 25 %
    assert m.stabilizer_contact[1] > 0.95 and m.wall_contact[1] == 0         # measured 100 %, 0
    assert m.wall_contact[2] > 0.5 and m.whirl_ratio[2] < -0.5               # measured 83 %, -1.21 (backward)
    a = m.acceleration_rms                                                  # measured 0.0123, 0.327, 1.020
    assert a[1] > 10 * a[0] and a[2] > 2 * a[1]
