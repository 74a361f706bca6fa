"""The numba kernel (the ``fast`` extra) against the numpy integrator, the reference (docs/drillstring.md).

Both run the same Dormand-Prince 5(4) with the same tolerances on the same equations; they differ only in
the order of floating-point operations.  Where the runs are not sensitive (no contact, away from the
critical) they take the same steps and agree to round-off (1e-9 asked).  With stabilizer contact at the
critical the rounding differences grow along the run (the dead band's kink); there they agree to the level
of the integration error (rtol = 1e-7 gives differences of about 1e-7), and the test asks 1e-5.
"""

from __future__ import annotations

import importlib.util
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import coleman
from coleman.drillstring import Drillstring, Settings, simulate_batch
from coleman.drillstring.simulation import resolve_engine
from coleman.errors import ParameterError
from coleman.io.drillstring_file import load_drillstring

HAVE_NUMBA = importlib.util.find_spec("numba") is not None
needs_numba = pytest.mark.skipif(not HAVE_NUMBA, reason="numba is not installed (the optional 'fast' extra): "
                                                        "only the numpy path can run")
RIG = load_drillstring(Path(coleman.__file__).parent / "examples" / "drillstring_backreaming.toml").model
SETTINGS = Settings(transient=100.0, window=100.0)


def both(model, rpm, pull):
    R = np.asarray(rpm, dtype=float) * np.pi / 30
    return (simulate_batch(model, R, pull, settings=SETTINGS, engine="numba"),
            simulate_batch(model, R, pull, settings=SETTINGS, engine="numpy"))


@needs_numba
@pytest.mark.parametrize("rigid", [False, True], ids=["torsion", "rigid pipe"])
def test_kernel_equals_numpy_without_contact(rigid):
    model = replace(RIG, torsional_stiffness=np.inf) if rigid else RIG
    a, b = both(model, [1600.0, 2300.0, 3200.0, 1600.0], [0.0, 0.5, 0.2, 0.5])
    assert np.array_equal(a.steps, b.steps)
    np.testing.assert_allclose(a.acceleration_rms, b.acceleration_rms, rtol=1e-9, atol=0)
    np.testing.assert_allclose(a.acceleration_rms_total, b.acceleration_rms_total, rtol=1e-9, atol=0)
    np.testing.assert_allclose(a.energy_input, b.energy_input, rtol=1e-9, atol=0)
    np.testing.assert_allclose(a.energy_closure, b.energy_closure, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.max_radius, b.max_radius, rtol=1e-9, atol=0)
    assert list(a.whirl) == list(b.whirl)


@needs_numba
def test_kernel_agrees_with_numpy_in_contact_to_the_integration_error():
    a, b = both(replace(RIG, eccentricity=0.2e-3), [2450.0, 2450.0, 2600.0], [0.0, 0.5, 0.0])
    assert np.all(b.impulse > 0) and np.all(b.stabilizer_contact > 0)     # the contact case indeed
    np.testing.assert_allclose(a.acceleration_rms, b.acceleration_rms, rtol=1e-5, atol=0)
    np.testing.assert_allclose(a.impulse, b.impulse, rtol=1e-5, atol=0)
    np.testing.assert_allclose(a.stabilizer_contact, b.stabilizer_contact, rtol=0, atol=1e-4)
    assert np.all(a.energy_closure < 1e-5) and np.all(b.energy_closure < 1e-5)
    assert list(a.whirl) == list(b.whirl)


def test_engine_choice(monkeypatch):
    monkeypatch.setenv("COLEMAN_DRILLSTRING_ENGINE", "numpy")
    assert resolve_engine() == "numpy"
    assert resolve_engine("auto") == ("numba" if HAVE_NUMBA else "numpy")
    monkeypatch.setenv("COLEMAN_DRILLSTRING_ENGINE", "fortran")
    with pytest.raises(ParameterError, match="COLEMAN_DRILLSTRING_ENGINE"):
        resolve_engine()
    with pytest.raises(ParameterError, match="engine"):
        simulate_batch(RIG, [100.0], engine="gpu")
    monkeypatch.delenv("COLEMAN_DRILLSTRING_ENGINE")
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "numba" else real(name, *a))
    assert resolve_engine() == "numpy"
    with pytest.raises(ParameterError, match="not installed"):
        resolve_engine("numba")


def test_numpy_engine_runs_without_numba(monkeypatch):
    """Forced numpy path: the result of a short run does not depend on numba being there."""
    m = Drillstring(length=0.73, outer_diameter=0.012, borehole_diameter=0.021, stabilizer_diameter=0.019,
                    support_stiffness=2.68e4, linear_damping=4.0, eccentricity=2e-5)
    s = Settings(transient=10.0, window=10.0)
    ref = simulate_batch(m, [200.0], settings=s, engine="numpy")
    monkeypatch.setenv("COLEMAN_DRILLSTRING_ENGINE", "numpy")
    again = simulate_batch(m, [200.0], settings=s)
    assert again.acceleration_rms[0] == ref.acceleration_rms[0] > 0
