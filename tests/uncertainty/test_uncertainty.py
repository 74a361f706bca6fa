"""Uncertainty files, vectorised physical -> nondimensional reduction, worst case over a box
(checked against dense sampling) and Monte Carlo (checked against the single-rotor root-finding)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from coleman import CharacteristicPolynomial, ConfigError, ParameterError, Rotor
from coleman.io.rotor_file import load_rotor
from coleman.core.range_ends import maximise_growth, refine_boundary
from coleman.uncertainty.probability import monte_carlo
from coleman.rotor.physical import PhysicalRotor
from coleman.io.uncertainty_file import loads_uncertainty
from coleman.uncertainty.spec import nondimensional, physical_growth
from coleman.io.units import from_rpm
from coleman.uncertainty.tolerance_box import worst_case

ROOT = Path(__file__).resolve().parents[2]
CFG = load_rotor(ROOT / "coleman" / "examples" / "rotor.toml")
RANGE = 'range = ["100 rpm", "400 rpm"]\n'
UNSTABLE_CORNER = RANGE + '[parameters]\nlag_damper = ["1000 N*m*s/rad", "4000 N*m*s/rad"]\n' \
    'damping_y = ["6 kN*s/m", "14 kN*s/m"]\n'
STABLE_BOX = RANGE + '[parameters]\nlag_damper = ["3000 N*m*s/rad", "5000 N*m*s/rad"]\n' \
    'damping_y = ["10 kN*s/m", "14 kN*s/m"]\n'


def spec_of(text: str):
    return loads_uncertainty(text, CFG)


def test_intervals_in_every_form():
    s = spec_of(RANGE + """
[parameters]
lag_damper = ["2400 N*m*s/rad", "3600 N*m*s/rad"]
stiffness_x = "±15 %"
damping_y = "+-2 kN*s/m"
damping_x = [8000, 12000]
""")
    b = dict(zip(s.names, s.bounds.tolist()))
    assert b["lag_damper"] == [2400.0, 3600.0]
    assert b["stiffness_x"] == pytest.approx([0.85 * 420e3, 1.15 * 420e3], rel=1e-15)
    assert b["damping_y"] == pytest.approx([10e3, 14e3], rel=1e-15)
    assert b["damping_x"] == [8000.0, 12000.0]
    assert s.speed_range == pytest.approx((from_rpm(100.0), from_rpm(400.0)))
    ft_lbf = 1.3558179483314004  # N m per ft lbf
    s2 = spec_of('[parameters]\nlag_damper = ["2000 ft*lbf*s/rad", "3000 ft*lbf*s/rad"]\n')
    assert s2.bounds[0].tolist() == pytest.approx([2000 * ft_lbf, 3000 * ft_lbf], rel=1e-12)


def test_distributions_and_their_default_boxes():
    s = spec_of("""
[parameters]
damping_x = { distribution = "normal", std = "10 %" }
pylon_mass_x = { distribution = "lognormal", sigma = 0.1 }
lag_damper = { distribution = "normal", mean = "3000 N*m*s/rad", std = "300 N*m*s/rad", interval = "±10 %" }
""")
    p = {q.name: q for q in s.parameters}
    assert (p["damping_x"].lo, p["damping_x"].hi) == pytest.approx((7000.0, 13000.0))
    assert (p["pylon_mass_x"].lo, p["pylon_mass_x"].hi) == pytest.approx((2500 * math.exp(-0.3), 2500 * math.exp(0.3)))
    x = s.sample(np.random.default_rng(1), 20000)
    assert np.all((x >= s.bounds[:, 0]) & (x <= s.bounds[:, 1]))
    # truncated normal at +-3 std: mean 10000, std 0.9866 * 1000
    assert abs(x[:, 0].mean() - 10000.0) < 4 * 1000 / math.sqrt(20000)
    assert x[:, 0].std() == pytest.approx(986.6, rel=0.03)
    assert np.median(x[:, 1]) == pytest.approx(2500.0, rel=0.01)
    assert np.median(np.log(x[:, 1])) == pytest.approx(math.log(2500), abs=0.01)


def test_sampling_is_reproducible():
    s = spec_of(STABLE_BOX)
    a = s.sample(np.random.default_rng(7), 5)
    b = s.sample(np.random.default_rng(7), 5)
    assert np.array_equal(a, b)


@pytest.mark.parametrize(("text", "err", "match"), [
    ('[parameters]\nlag_dampr = [1, 2]\n', ConfigError, "did you mean 'lag_damper'"),
    ('lag_damper = [1, 2]\n', ConfigError, r"\[parameters\]"),
    ('[parameters]\nlag_damper = ["3 kg", "4 kg"]\n', ParameterError, r"lag_damper\[0\]"),
    ('[parameters]\nlag_damper = [4000, 3000]\n', ParameterError, "lower end"),
    ('[parameters]\nlag_damper = "15 %"\n', ParameterError, "lag_damper"),
    ('[parameters]\npylon_mass_x = { distribution = "lognormal" }\n', ParameterError, "pylon_mass_x.sigma"),
    ('[parameters]\npylon_mass_x = { distribution = "beta", interval = "±1 %" }\n', ParameterError,
     "pylon_mass_x.distribution"),
    ('[parameters]\ndamping_x = { distribution = "normal" }\n', ParameterError, "damping_x.std"),
    ('[parameters]\nblade_inertia = "±5 %"\n', ParameterError, "blade_radius_of_gyration"),
    ('[parameters]\nstiffness_x = "±150 %"\n', ParameterError, "stiffness_x"),
    ('[parameters]\n', ConfigError, "no uncertain parameters"),
    ('samples = -1\n[parameters]\nlag_damper = [1, 2]\n', ParameterError, "samples"),
    ('[parameters\n', ConfigError, "invalid TOML"),
])
def test_bad_uncertainty_files(text, err, match):
    with pytest.raises(err, match=match):
        spec_of(text)


def test_vectorised_reduction_equals_physical_rotor():
    s = spec_of("""[parameters]
blade_mass = "±10 %"
hinge_offset = "±10 %"
blade_radius_of_gyration = "±10 %"
lag_spring = [0, 5e4]
pylon_mass_y = "±10 %"
stiffness_y = "±10 %"
shaft_damping = [0, 1000]
""")
    x = s.sample(np.random.default_rng(0), 25)
    params, wr = nondimensional(CFG.rotor, s.names, x)
    for i in range(25):
        d = CFG.rotor.to_dict()
        d.update(dict(zip(s.names, x[i])))
        r = PhysicalRotor(**d).to_rotor()
        for k in ("A1", "A2", "A3", "s", "mu", "lambda_x", "lambda_y", "lambda_beta", "lambda_a"):
            assert params[k][i] == pytest.approx(getattr(r, k), rel=1e-14, abs=0), k
        assert wr[i] == pytest.approx(r.w_r, rel=1e-14)


def _dense(spec, n=9, speeds=201):
    b = spec.bounds
    g = np.linspace(0.0, 1.0, n)
    Z = np.array(np.meshgrid(*[g] * len(b), indexing="ij")).reshape(len(b), -1).T
    X = b[:, 0] + Z * (b[:, 1] - b[:, 0])
    sig, unst, _, _ = physical_growth(CFG.rotor, spec.names, X, np.linspace(*spec.speed_range, speeds))
    return X, sig, unst


def test_worst_case_finds_the_known_unstable_corner():
    spec = spec_of(UNSTABLE_CORNER)
    X, sig, unst = _dense(spec)
    bad = unst.any(axis=1)
    # dense sampling: only the (low damper, low damping) corner is unstable
    assert bad.sum() == 1 and np.array_equal(X[bad][0], spec.bounds[:, 0])
    wc = worst_case(CFG.rotor, spec)
    assert wc.unstable
    assert wc.at_bound == {"lag_damper": "lo", "damping_y": "lo"}
    assert wc.growth >= sig.max() - 1e-9
    # the reported growth is a real evaluation at the reported point
    g, _, _, _ = physical_growth(CFG.rotor, spec.names, wc.values[None, :], np.array([wc.speed]))
    assert g[0, 0] == pytest.approx(wc.growth, rel=1e-10)
    assert from_rpm(100) <= wc.speed <= from_rpm(400)


def test_differential_evolution_alone_finds_the_corner():
    wc = worst_case(CFG.rotor, spec_of(UNSTABLE_CORNER), max_corners=0, seed=4)
    assert wc.unstable


def test_stable_box_is_reported_stable_with_its_margin():
    spec = spec_of(STABLE_BOX)
    _, sig, unst = _dense(spec)
    assert not unst.any()
    wc = worst_case(CFG.rotor, spec)
    assert not wc.unstable
    assert wc.margin > 0
    # the optimiser's worst point is at least as bad as the densest sample, and not worse than exists
    assert wc.growth >= sig.max() - 1e-9
    assert wc.margin == pytest.approx(-sig.max(), rel=1e-4)
    d = wc.to_dict()
    assert d["unstable"] is False and d["margin_per_s"] == wc.margin


def test_optimiser_agrees_with_dense_sampling_on_a_three_parameter_box():
    spec = spec_of(RANGE + '[parameters]\nlag_damper = ["1500 N*m*s/rad", "4500 N*m*s/rad"]\n'
                   'stiffness_x = "±15 %"\npylon_mass_y = "±20 %"\n')
    _, sig, _ = _dense(spec, n=5, speeds=101)
    wc = worst_case(CFG.rotor, spec)
    assert wc.growth >= sig.max() - 1e-9
    assert wc.growth <= sig.max() + 0.05 * abs(sig.max())


def test_monte_carlo_against_single_rotor_root_finding():
    spec = spec_of('seed = 5\npoints = 41\n' + UNSTABLE_CORNER.replace('"1000 N*m*s/rad"', '"0 N*m*s/rad"'))
    mc = monte_carlo(CFG.rotor, spec, 40, executor="serial", chunk_size=15)
    S = mc.samples
    assert mc.n == 40 and 0 < mc.unstable_count < 40
    lo, hi = mc.confidence_interval(0.95, "wilson")
    assert lo < mc.probability < hi
    from scipy.stats import binomtest

    ci = binomtest(mc.unstable_count, 40).proportion_ci(0.95, method="exact")
    assert mc.confidence_interval(0.95, "exact") == pytest.approx((ci.low, ci.high))
    lo_w, hi_w = spec.speed_range
    checked = 0
    for i in range(40):
        p = {k: float(S[k][i]) for k in ("A1", "A2", "A3", "s", "mu")}
        params, wr = nondimensional(CFG.rotor, spec.names, S["values"][i:i + 1])
        r = Rotor(**{k: float(v[0]) for k, v in params.items() if k != "blades"}, blades=4)
        assert (r.A1, r.A2, r.A3, r.s, r.mu) == pytest.approx(tuple(p.values()))
        poly = CharacteristicPolynomial(r)
        om = np.linspace(lo_w, hi_w, 41) / wr[0]
        g = np.max(-poly.roots(om).imag, axis=1)
        assert bool(S["unstable"][i]) == bool(np.any(g > 1e-11))
        j = int(np.argmax(g))
        _, gm, _ = maximise_growth(poly, om[max(j - 1, 0)], om[min(j + 1, 40)], om[j])
        assert S["max_growth"][i] == pytest.approx(max(gm, g[j]) * wr[0], rel=1e-7, abs=1e-12)
        if S["unstable"][i] and g[0] <= 1e-11:
            k = int(np.argmax(g > 1e-11))
            b = refine_boundary(poly, om[k - 1], om[k])
            assert S["onset"][i] == pytest.approx(b.omega * wr[0], rel=1e-9)
            checked += 1
        elif not S["unstable"][i]:
            assert math.isnan(S["onset"][i])
    assert checked >= 2


def test_monte_carlo_results_object():
    import matplotlib

    matplotlib.use("Agg")
    spec = spec_of('seed = 2\npoints = 21\n' + STABLE_BOX)
    mc = monte_carlo(CFG.rotor, spec, 12, executor="serial")
    d = mc.to_dict(include_samples=True)
    assert d["unstable"] == 0 and d["probability"] == 0.0 and d["onset_rpm"] is None
    assert d["margin_per_s"]["min"] > 0
    assert len(d["per_sample"]["onset"]) == 12
    assert mc.plot() and mc.plot("chart")
    with pytest.raises(ParameterError, match="kind"):
        mc.plot("pie")


def test_vectorised_reduction_is_the_scalar_one():
    """coleman.rotor.reduction.reduce serves PhysicalRotor.to_rotor and uncertainty.spec.nondimensional alike."""
    import dataclasses

    names = ("lag_damper", "stiffness_x", "blade_mass", "pylon_mass_y")
    rows = np.array([[3000.0, 4.2e5, 40.0, 3500.0], [1.0, 1e3, 1e-2, 1.0], [1e6, 1e9, 900.0, 1e5]])
    params, wr = nondimensional(CFG.rotor, names, rows)
    for i, row in enumerate(rows):
        r = dataclasses.replace(CFG.rotor, **dict(zip(names, row))).to_rotor()
        assert wr[i] == r.w_r
        for k in ("A1", "A2", "A3", "s", "mu", "lambda_x", "lambda_y", "lambda_beta", "lambda_a"):
            assert params[k][i] == pytest.approx(getattr(r, k), rel=1e-15, abs=0), k


def test_vectorised_reduction_names_the_field_as_the_scalar_one_does():
    import dataclasses

    inertia = dataclasses.replace(CFG.rotor, blade_radius_of_gyration=None, blade_inertia=CFG.rotor.inertia)
    with pytest.raises(ParameterError, match=r"^blade_inertia = .*must be >= blade_mass \* blade_cg_offset\^2"):
        nondimensional(inertia, ["blade_inertia"], np.array([[inertia.inertia], [1.0]]))
    with pytest.raises(ParameterError, match=r"^stiffness_x = 1e\+305: w_r = sqrt\(K_x / M_x\) = .* is out of"):
        nondimensional(CFG.rotor, ["stiffness_x"], np.array([[4.2e5], [1e305]]))

