"""coleman.core.batch: vectorised growth rates and verdicts against the single-rotor path and an
independent real multiblade state-space model."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from coleman import CharacteristicPolynomial, FloquetRequired, ParameterError, Rotor
from coleman.core import batch_growth as batch_module
from coleman.core.batch import as_batch, stability, verdicts
from coleman.core.engine import resolve_engine
from coleman.core.hurwitz import right_of
from coleman.core.polyroots import accepted, factors_from_roots, refine
from coleman.models import worked_example

#: Verdict thresholds on the nondimensional growth rate, written out from the documented values
#: (coleman/core/critical.py module notes: 1e-7 undamped, where roots at the fold of a range end carry
#: ~1e-8 error; 1e-11 damped), not taken from the code, so that a changed threshold fails here.
VERDICT_TOL = {False: 1e-7, True: 1e-11}


def _random_rotors(rng, count):
    rotors = []
    for _ in range(count):
        iso = rng.random() < 0.35
        n = int(rng.integers(1, 7)) if iso else int(rng.integers(3, 7))
        mu = 1.0 if iso else float(rng.uniform(0.5, 2.0))
        s = 1.0 if iso else float(rng.choice([0.0, math.inf, rng.uniform(0.05, 1.0), rng.uniform(1.0, 5.0)]))
        damped = rng.random() < 0.6
        lx = float(rng.uniform(0, 0.1)) if damped else 0.0
        ly = lx if iso else (float(rng.uniform(0, 0.1)) if damped else 0.0)
        rotors.append(Rotor(A1=float(rng.uniform(0, 0.3)), A2=float(rng.uniform(0, 1)),
                            A3=float(rng.uniform(0, 0.45 * min(1.0, mu))), s=s, mu=mu, lambda_x=lx, lambda_y=ly,
                            lambda_beta=float(rng.uniform(0, 0.1)) if damped else 0.0,
                            lambda_a=float(rng.uniform(0, 0.05)) if damped and rng.random() < 0.5 else 0.0,
                            blades=n))
    return rotors


@pytest.mark.parametrize("method", ["bairstow", "eigvals"])
def test_batch_equals_single_rotor_roots_on_random_sets(method, engine):
    rng = np.random.default_rng(12)
    rotors = _random_rotors(rng, 150)
    om = np.sort(rng.uniform(0.0, 3.5, 37))
    res = stability(rotors, om, method=method, engine=engine)
    for i, r in enumerate(rotors):
        ref = np.max(-CharacteristicPolynomial(r).roots(om).imag, axis=1)
        np.testing.assert_allclose(res.growth[i], ref, rtol=0, atol=1e-12, err_msg=str(r))
        np.testing.assert_array_equal(res.unstable[i], ref > VERDICT_TOL[r.damped])
    assert res.unstable.any() and not res.unstable.all()


def test_bairstow_path_tracks_most_points(monkeypatch, engine):
    # the acceptance test above would pass vacuously if every point fell back to eigenvalues
    calls = []
    eig = batch_module.eig_points
    monkeypatch.setattr(batch_module, "eig_points", lambda a, q: calls.append(a.shape[1]) or eig(a, q))
    rng = np.random.default_rng(12)
    rotors = _random_rotors(rng, 150)
    om = np.sort(rng.uniform(0.0, 3.5, 37))
    stability(rotors, om, engine=engine)
    assert sum(calls) < 0.25 * om.size * len(rotors)


def test_few_rotors_many_unsorted_speeds_split_into_blocks(engine):
    rng = np.random.default_rng(8)
    rotors = [r for r in _random_rotors(rng, 12) if r.blades >= 3][:3]
    om = rng.permutation(np.linspace(0.05, 3.5, 700))
    res = stability(rotors, om, engine=engine)
    for i, r in enumerate(rotors):
        ref = np.max(-CharacteristicPolynomial(r).roots(om).imag, axis=1)
        np.testing.assert_allclose(res.growth[i], ref, rtol=0, atol=1e-12, err_msg=str(r))


def test_verdicts_equal_single_rotor_verdicts_on_random_sets():
    rng = np.random.default_rng(21)
    rotors = _random_rotors(rng, 200)
    om = np.sort(rng.uniform(0.0, 3.5, 41))
    v = verdicts(rotors, om)
    for i, r in enumerate(rotors):
        ref = np.max(-CharacteristicPolynomial(r).roots(om).imag, axis=1) > VERDICT_TOL[r.damped]
        np.testing.assert_array_equal(v[i], ref, err_msg=str(r))
    assert v.any() and not v.all()
    np.testing.assert_array_equal(verdicts(worked_example(), [1.0, 1.7]), [[False, True]])


def test_routh_hurwitz_never_calls_a_root_on_the_axis_left():
    rng = np.random.default_rng(4)
    polys, top, planted = [], [], []
    for _ in range(400):
        r = rng.normal(-0.3, 0.4, 3) + 1j * rng.normal(0, 1.5, 3)
        roots = np.concatenate([r, r.conj()])
        planted.append(rng.random() < 0.3)
        if planted[-1]:  # a pair exactly on Re = 0.01, or a real root there
            roots[:2] = (0.01 + 0.7j, 0.01 - 0.7j) if rng.random() < 0.5 else (0.01, -1.0)
        polys.append(np.poly(roots).real)
        top.append(roots.real.max())
    a, top, planted = np.array(polys).T, np.array(top), np.array(planted)
    left, right = right_of(a, 0.01)
    assert not np.any(left & (top >= 0.01 - 1e-12))
    assert not np.any(right & (top <= 0.01 - 1e-9))
    # clear answers when no root is near the axis (a root on it may leave the test unclear)
    assert np.all(left[top < 0.01 - 1e-6]) and np.all(right[(top > 0.01 + 1e-6) & ~planted])
    assert not np.any(left & right) and np.sum(top == 0.01) > 50


def test_factorisation_with_a_repeated_factor_is_not_accepted():
    r = np.array([[-0.1 + 1j, -0.1 - 1j, -0.3 + 2j, -0.3 - 2j, 0.2 + 3j, 0.2 - 3j]])
    a = np.poly(r[0]).real[:, None]
    u, v, _ = factors_from_roots(r)
    steps = refine(a, u, v, None, 2)
    assert accepted(u, v, None, *steps).all()
    np.testing.assert_allclose(np.sort(-u[:, 0] / 2), [-0.3, -0.1, 0.2], atol=1e-14)
    u[2], v[2] = u[0], v[0]  # two factors on the same root pair: the third pair is missing
    assert not accepted(u, v, None, *refine(a, u, v, None, 2)).any()


def test_per_rotor_speeds_and_mapping_input():
    rng = np.random.default_rng(3)
    rotors = _random_rotors(rng, 20)
    om = rng.uniform(0.0, 3.0, (20, 9))
    params = {k: np.array([getattr(r, k) for r in rotors]) for k in
              ("A1", "A2", "A3", "s", "mu", "lambda_x", "lambda_y", "lambda_beta", "lambda_a", "blades")}
    res = stability(params, om)
    for i, r in enumerate(rotors):
        ref = np.max(-CharacteristicPolynomial(r).roots(om[i]).imag, axis=1)
        np.testing.assert_allclose(res.growth[i], ref, rtol=0, atol=1e-12)


def _state_matrix(r: Rotor, om: float) -> np.ndarray:
    """Real multiblade coordinates [x, y, S, C] (S, C = sums of sin/cos psi_k beta_k), n >= 3.

    Written from the individual-blade equations of tests/reference/floquet_model.py, nondimensional
    time w_r t, S and C scaled by m_b b / M_x; no complex coordinates and no determinant.
    """
    nu2 = r.A2 + r.A1 * om**2
    la, lb = r.lambda_a, r.lambda_beta
    M = np.array([[1, 0, -1, 0], [0, r.mu, 0, 1], [-r.A3, 0, 1, 0], [0, r.A3, 0, 1]], dtype=float)
    C = np.array([[r.lambda_x + la, 0, 0, 0], [0, r.mu * r.lambda_y + la, 0, 0],
                  [0, 0, lb, -2 * om], [0, 0, 2 * om, lb]])
    K = np.array([[1, la * om, 0, 0], [-la * om, r.s, 0, 0],
                  [0, 0, nu2 - om**2, -lb * om], [0, 0, lb * om, nu2 - om**2]])
    Mi = np.linalg.inv(M)
    return np.block([[np.zeros((4, 4)), np.eye(4)], [-Mi @ K, -Mi @ C]])


def test_batch_matches_independent_state_space_model(engine):
    rng = np.random.default_rng(5)
    rotors = [r for r in _random_rotors(rng, 60) if r.blades >= 3 and math.isfinite(r.s) and r.s > 0 and r.damped]
    om = np.linspace(0.1, 3.0, 15)
    res = stability(rotors, om, engine=engine)
    for i, r in enumerate(rotors):
        ref = [np.max(np.linalg.eigvals(_state_matrix(r, w)).real) for w in om]
        np.testing.assert_allclose(res.growth[i], ref, rtol=0, atol=1e-9, err_msg=str(r))


def test_worked_example_verdicts_follow_the_reports_range():
    # report p. 28 / Fig. 4: self-excited for 1.609 < omega^2 < 4.836
    om2 = np.array([0.5, 1.55, 1.65, 3.0, 4.8, 4.9, 6.0])
    res = stability(worked_example(), np.sqrt(om2))
    assert res.unstable[0].tolist() == [False, False, True, True, True, False, False]


def test_one_or_two_blades_on_anisotropic_pylon_need_floquet():
    params = {"A1": [0.07, 0.07], "A2": 0.22, "A3": 0.1, "s": [1.0, 2.0], "blades": [4, 2]}
    with pytest.raises(FloquetRequired, match="blades=2"):
        stability(params, [1.0, 2.0], floquet=False)
    with pytest.raises(ParameterError, match="floquet"):
        stability(params, [1.0, 2.0], floquet="yes")


def test_floquet_rows_are_routed_to_the_floquet_callable():
    from reference import floquet_model as rf

    def floquet(row, omega):
        blade = rf.from_nondimensional(row["A1"], row["A2"], row["A3"], s=row["s"], mu=row["mu"],
                                       lambda_x=row["lambda_x"], lambda_y=row["lambda_y"],
                                       lambda_beta=row["lambda_beta"], lambda_a=row["lambda_a"], n=row["blades"])
        return np.array([rf.max_growth(blade, w) for w in omega])

    params = {"A1": 0.07, "A2": 0.22, "A3": 0.1, "s": [1.0, 1.5], "blades": [4, 2], "lambda_beta": 0.02}
    om = np.array([1.3])
    res = stability(params, om, floquet=floquet)
    assert res.floquet.tolist() == [False, True]
    ref0 = np.max(-CharacteristicPolynomial(worked_example(lambda_beta=0.02)).roots(om).imag, axis=1)
    np.testing.assert_allclose(res.growth[0], ref0, atol=1e-12)
    np.testing.assert_allclose(res.growth[1], floquet(as_batch(params).row(1), om), atol=1e-12)


def test_default_floquet_path_matches_independent_reference():
    from reference import floquet_model as rf

    params = {"A1": 0.07, "A2": 0.22, "A3": 0.1, "s": [1.5, 0.6], "mu": [1.0, 1.2], "blades": [2, 2],
              "lambda_beta": 0.02, "lambda_x": [0.0, 0.01], "lambda_y": [0.02, 0.0]}
    om = np.array([0.8, 1.3])
    res = stability(params, om)
    assert res.floquet.tolist() == [True, True]
    b = as_batch(params)
    for i in range(2):
        row = b.row(i)
        blade = rf.from_nondimensional(row["A1"], row["A2"], row["A3"], s=row["s"], mu=row["mu"],
                                       lambda_x=row["lambda_x"], lambda_y=row["lambda_y"],
                                       lambda_beta=row["lambda_beta"], lambda_a=row["lambda_a"], n=row["blades"])
        ref = [rf.max_growth(blade, w) for w in om]
        np.testing.assert_allclose(res.growth[i], ref, rtol=0, atol=1e-7, err_msg=str(row))
    np.testing.assert_array_equal(verdicts(params, om), res.unstable)


@pytest.mark.parametrize(("params", "match"), [
    ({"A1": [0.1, 0.1], "A2": 0.2, "A3": [0.1, 0.6]}, r"A3\[1\]"),
    ({"A1": [0.1, -1.0], "A2": 0.2, "A3": 0.1}, r"A1\[1\]"),
    ({"A1": 0.1, "A2": 0.2, "A3": 0.1, "blades": 2.5}, r"blades\[0\]"),
    ({"A1": 0.1, "A2": 0.2, "A3": 0.1, "lambda_z": 0.1}, "lambda_z"),
    ({"A1": 0.1, "A2": 0.2}, "A3"),
    ({"A1": [0.1, 0.2], "A2": [0.2, 0.3, 0.4], "A3": 0.1}, "lengths"),
])
def test_bad_parameters_are_named(params, match):
    with pytest.raises(ParameterError, match=match):
        stability(params, [1.0])


def test_bad_method_is_named():
    with pytest.raises(ParameterError, match="method"):
        stability(worked_example(), [1.0], method="lapack")


def test_bad_engine_is_named(monkeypatch):
    with pytest.raises(ParameterError, match="engine"):
        stability(worked_example(), [1.0], engine="gpu")
    monkeypatch.setenv("COLEMAN_ROOTS_ENGINE", "fortran")
    with pytest.raises(ParameterError, match="COLEMAN_ROOTS_ENGINE"):
        stability(worked_example(), [1.0])
    monkeypatch.setenv("COLEMAN_ROOTS_ENGINE", "numpy")
    assert stability(worked_example(), [1.7]).unstable.tolist() == [[True]]


def test_auto_engine_loads_numba_only_for_work_that_repays_it():
    # numba's start-up (about 0.8 s a process) would cost a small batch more than it saves
    code = ("import sys; from coleman.core.batch import stability; from coleman.models import worked_example; "
            "stability([worked_example()] * 10, [1.0, 1.7]); print('coleman.core._batch_kernel' in sys.modules)")
    env = {k: v for k, v in os.environ.items() if k != "COLEMAN_ROOTS_ENGINE"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False"]
    assert resolve_engine("auto", "COLEMAN_ROOTS_ENGINE", worth_it=False) == "numpy"
    assert resolve_engine("numpy", "COLEMAN_ROOTS_ENGINE") == "numpy"


def test_auto_engine_does_not_depend_on_what_the_process_ran(engine, monkeypatch):
    # a process that has run the kernel (here: the engine fixture's call) chooses as a fresh one would, so
    # that a sweep gives the same bits serially and in the workers of a pool or a dask cluster
    monkeypatch.delenv("COLEMAN_ROOTS_ENGINE", raising=False)
    rotors = [worked_example().replace(s=0.7, lambda_x=0.02, lambda_y=0.03, lambda_beta=0.01)] * 20
    om = np.linspace(0.0, 3.0, 40)
    stability(rotors, om, engine=engine)
    auto, plain = stability(rotors, om), stability(rotors, om, engine="numpy")
    assert auto.solved_by == plain.solved_by
    assert np.array_equal(auto.growth, plain.growth)


def test_bad_speeds_are_named():
    with pytest.raises(ParameterError, match="speeds"):
        stability(worked_example(), [1.0, -0.5])
    with pytest.raises(ParameterError, match="speeds"):
        stability(worked_example(), np.ones((2, 3)))


def test_results_object_to_dict_and_plot():
    import matplotlib

    matplotlib.use("Agg")
    res = stability([worked_example(), worked_example(A3=0.05)], np.linspace(0, 3, 7))
    d = res.to_dict()
    assert len(d["growth"]) == 2 and len(d["growth"][0]) == 7 and d["unstable"][0][3] is True
    assert res.plot()
