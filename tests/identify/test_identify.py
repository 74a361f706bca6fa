"""Identification from tests (report p. 9): added-mass and free-decay fits, CSV input, command line,
effective blade mass.

The statistical tests use fixed seeds (``numpy.random.default_rng(12345)``) and
synthetic data with known parameters; they check that the *reported*
uncertainty is honest, i.e. that its 95% intervals contain the true value in
about 95% of noisy trials, neither much less (overconfident) nor much more
(inflated).  Issue 4's acceptance item ("within the uncertainty it reports, in
at least 95% of 200 noisy trials") is tested literally with the 99% intervals
the fits report with ``confidence=0.99``: an honest 95% interval falls below
95% in 200 trials about half the time, so it cannot be the interval asked for.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import binom

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(ROOT))

import coleman.cli.app  # noqa: E402
from coleman.cli.identify import add_identify_parser  # noqa: E402
from coleman.errors import ColemanError, ConfigError, ParameterError  # noqa: E402
from coleman.identify import (  # noqa: E402
    FREQUENCY_UNITS, added_mass_fit, decay_fit, effective_blade_mass, pylon_frequency, read_columns,
)
from coleman.models import example_helicopter  # noqa: E402

SEED = 12345
TRIALS = 200
# Synthetic added-mass test: the example helicopter's pylon (M_x = m_x + n m_b).
K_X, M_X = 1_240_481.8, 8026.6 + 4 * 94.9
ADDED = np.linspace(0.0, 3000.0, 7)
W_TRUE = np.sqrt(K_X / (M_X + ADDED))
REL_NOISE = 0.005  # 0.5% (1 sd) on each measured frequency
# Synthetic free decay: sigma = 0.5 1/s at 2 Hz, 100 samples/s for 10 s, noise 2% of the first amplitude.
SIGMA, W_D = 0.5, 2 * math.pi * 2.0
T = np.arange(1001) * 0.01
NOISE = 0.02


def _binomial_range(n: int, p: float = 0.95, level: float = 0.999) -> tuple[float, float]:
    """Coverage fractions an honest ``p`` interval gives in ``n`` trials, with probability ``level``."""
    lo, hi = binom.ppf([(1 - level) / 2, (1 + level) / 2], n, p)
    return lo / n, hi / n


def _inside(ci, value) -> bool:
    return ci[0] <= value <= ci[1]


# --------------------------------------------------------------- added-mass test

@pytest.mark.parametrize("unit", list(FREQUENCY_UNITS))
def test_added_mass_exact_data_every_unit(unit):
    fit = added_mass_fit(ADDED, W_TRUE / FREQUENCY_UNITS[unit], frequency_unit=unit)
    assert fit.stiffness == pytest.approx(K_X, rel=1e-10)
    assert fit.mass == pytest.approx(M_X, rel=1e-10)
    assert fit.slope == pytest.approx(1 / K_X, rel=1e-10) and fit.intercept == pytest.approx(M_X / K_X, rel=1e-10)
    assert np.allclose(fit.frequency, W_TRUE) and fit.rms_residual < 1e-15
    assert fit.points.shape == (ADDED.size, 2) and fit.n_points == ADDED.size and fit.dof == ADDED.size - 2


def test_added_mass_unit_conversions():
    assert FREQUENCY_UNITS["Hz"] == pytest.approx(2 * math.pi)
    assert FREQUENCY_UNITS["rpm"] == FREQUENCY_UNITS["cpm"] == pytest.approx(2 * math.pi / 60)
    hz = added_mass_fit(ADDED, W_TRUE / (2 * math.pi), frequency_unit="hz")  # case ignored
    assert hz.frequency_unit == "Hz" and hz.stiffness == pytest.approx(K_X, rel=1e-10)


def _added_mass_trials(rng, n, weighting="relative", confidence=0.95):
    return [added_mass_fit(ADDED, W_TRUE * (1 + REL_NOISE * rng.standard_normal(ADDED.size)), weighting=weighting,
                           confidence=confidence) for _ in range(n)]


def test_added_mass_coverage_200_trials():
    """The 95% intervals of K_x and M_x contain the true values as often as an honest 95% interval does.

    With seed 12345 the coverage is 0.925 for both (185 of 200).  An exactly
    calibrated 95% interval reaches 190 of 200 only about 56% of the time, so
    the check is against the binomial range, not ``>= 0.95``;
    :func:`test_added_mass_coverage_is_calibrated` pins the coverage down with
    more trials, and :func:`test_added_mass_acceptance_99_intervals_200_trials`
    is issue 4's acceptance test.
    """
    fits = _added_mass_trials(np.random.default_rng(SEED), TRIALS)
    cov_k = np.mean([_inside(f.stiffness_ci, K_X) for f in fits])
    cov_m = np.mean([_inside(f.mass_ci, M_X) for f in fits])
    lo, hi = _binomial_range(TRIALS)
    assert lo <= cov_k <= hi, f"K_x coverage {cov_k} outside {lo} .. {hi}"
    assert lo <= cov_m <= hi, f"M_x coverage {cov_m} outside {lo} .. {hi}"
    print(f"added-mass coverage over {TRIALS} trials: K_x {cov_k:.3f}, M_x {cov_m:.3f}")


@pytest.mark.parametrize("weighting", ["relative", "none"])
def test_added_mass_coverage_is_calibrated(weighting):
    """2000 trials: coverage 0.95 +- 0.02 (4 binomial sd), and the standard errors match the scatter."""
    rng = np.random.default_rng(SEED + 1)
    fits = _added_mass_trials(rng, 2000, weighting)
    cov_k = np.mean([_inside(f.stiffness_ci, K_X) for f in fits])
    cov_m = np.mean([_inside(f.mass_ci, M_X) for f in fits])
    assert abs(cov_k - 0.95) < 0.02 and abs(cov_m - 0.95) < 0.02, (weighting, cov_k, cov_m)
    k = np.array([f.stiffness for f in fits])
    m = np.array([f.mass for f in fits])
    # the reported standard error (with the a-b correlation) estimates the scatter of the estimates;
    # s has N - 2 = 5 degrees of freedom, so compare its root mean square with the sample sd
    k_se = np.sqrt(np.mean([f.stiffness_stderr**2 for f in fits]))
    m_se = np.sqrt(np.mean([f.mass_stderr**2 for f in fits]))
    assert k_se == pytest.approx(np.std(k), rel=0.1)
    assert m_se == pytest.approx(np.std(m), rel=0.1)
    assert abs(np.mean(k) - K_X) < 4 * np.std(k) / math.sqrt(len(k))


def test_added_mass_acceptance_99_intervals_200_trials():
    """Issue 4 acceptance: seed 12345, 200 noisy trials, the reported 99% intervals contain K_x and M_x
    in at least 95% of them (198 of 200 with this seed)."""
    fits = _added_mass_trials(np.random.default_rng(SEED), TRIALS, confidence=0.99)
    assert all(f.confidence == 0.99 for f in fits)
    cov_k = np.mean([_inside(f.stiffness_ci, K_X) for f in fits])
    cov_m = np.mean([_inside(f.mass_ci, M_X) for f in fits])
    assert cov_k >= 0.95 and cov_m >= 0.95, (cov_k, cov_m)
    print(f"added-mass 99% interval coverage over {TRIALS} trials: K_x {cov_k:.3f}, M_x {cov_m:.3f}")


def test_added_mass_99_intervals_are_calibrated():
    """2000 trials: the 99% intervals cover 0.99 +- 0.009 (4 binomial sd), neither over- nor under-confident."""
    fits = _added_mass_trials(np.random.default_rng(SEED + 2), 2000, confidence=0.99)
    cov_k = np.mean([_inside(f.stiffness_ci, K_X) for f in fits])
    cov_m = np.mean([_inside(f.mass_ci, M_X) for f in fits])
    assert abs(cov_k - 0.99) < 0.009 and abs(cov_m - 0.99) < 0.009, (cov_k, cov_m)


def test_added_mass_confidence_sets_only_the_intervals():
    """Estimates and standard errors do not depend on ``confidence``; the slope's interval is
    ``b +- t sd(b)`` with the Student t quantile from scipy.stats, mapped through ``1/b``."""
    from scipy.stats import t as student_t

    w = W_TRUE * (1 + REL_NOISE * np.random.default_rng(SEED).standard_normal(ADDED.size))
    fits = {c: added_mass_fit(ADDED, w, confidence=c) for c in (0.5, 0.95, 0.99, 0.999)}
    ref = fits[0.95]
    for c, f in fits.items():
        assert (f.stiffness, f.mass, f.stiffness_stderr, f.mass_stderr) == \
            (ref.stiffness, ref.mass, ref.stiffness_stderr, ref.mass_stderr)
        q = student_t.ppf(0.5 + c / 2, ADDED.size - 2)
        sd_b = math.sqrt(f.covariance[1, 1])
        assert f.stiffness_ci == pytest.approx((1 / (f.slope + q * sd_b), 1 / (f.slope - q * sd_b)), rel=1e-12)
        assert f.to_dict()["confidence"] == c and f.to_dict()["mass_ci"] == list(f.mass_ci)
    for lo, hi in zip((0.5, 0.95, 0.99), (0.95, 0.99, 0.999)):  # nested, growing intervals
        a, b = fits[lo], fits[hi]
        assert b.stiffness_ci[0] < a.stiffness_ci[0] < a.stiffness_ci[1] < b.stiffness_ci[1]
        assert b.mass_ci[0] < a.mass_ci[0] < a.mass_ci[1] < b.mass_ci[1]


def test_added_mass_mass_error_uses_the_correlation():
    fit = added_mass_fit(ADDED, W_TRUE * (1 + REL_NOISE * np.random.default_rng(SEED).standard_normal(ADDED.size)))
    (va, cab), (_, vb) = fit.covariance
    a, b = fit.intercept, fit.slope
    assert cab < 0  # intercept and slope anticorrelate for dM >= 0 ...
    without = math.sqrt(va / b**2 + a**2 * vb / b**4)
    assert fit.mass_stderr > 1.1 * without  # ... so a/b varies more: leaving cov(a, b) out understates it
    assert fit.mass_stderr == pytest.approx(math.sqrt(va / b**2 + a**2 * vb / b**4 - 2 * a * cab / b**3))
    assert fit.stiffness_stderr == pytest.approx(math.sqrt(vb) / b**2)
    assert fit.stiffness_ci[0] < fit.stiffness < fit.stiffness_ci[1]
    assert fit.mass_ci[0] < fit.mass < fit.mass_ci[1]


def test_added_mass_two_points_have_no_error_estimate():
    fit = added_mass_fit([0.0, 1000.0], W_TRUE[[0, 2]])
    assert fit.stiffness == pytest.approx(K_X, rel=1e-12) and fit.mass == pytest.approx(M_X, rel=1e-12)
    assert math.isnan(fit.stiffness_stderr) and math.isnan(fit.mass_stderr)
    assert all(math.isnan(v) for v in (*fit.stiffness_ci, *fit.mass_ci))
    d = json.loads(json.dumps(fit.to_dict(), allow_nan=False))
    assert d["stiffness_stderr"] is None and d["stiffness_ci"] == [None, None]


def test_added_mass_to_dict_and_plot():
    from matplotlib.figure import Figure

    fit = added_mass_fit(ADDED, W_TRUE * 1.001)
    d = json.loads(json.dumps(fit.to_dict(), allow_nan=False))
    assert d["stiffness"] == pytest.approx(fit.stiffness) and d["mass"] == pytest.approx(fit.mass)
    assert len(d["residuals"]) == ADDED.size and d["units"]["stiffness"] == "N/m"
    ax = Figure().subplots()
    arts = fit.plot(ax=ax)
    assert len(arts) == 2 and "dM" in ax.get_xlabel() and "w_f^2" in ax.get_ylabel()


@pytest.mark.parametrize("kwargs, match", [
    (dict(added_mass=[0.0], frequency=[10.0]), "added_mass.*at least two points"),
    (dict(added_mass=[0.0, 1.0, 2.0], frequency=[10.0, 9.0]), "frequency.*as many values"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, math.nan]), "frequency.*finite"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, math.inf]), "frequency.*finite"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, 0.0]), "frequency.*> 0"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, -9.0]), "frequency.*> 0"),
    (dict(added_mass=[-1.0, 100.0], frequency=[10.0, 9.0]), "added_mass.*>= 0"),
    (dict(added_mass=[100.0, 100.0], frequency=[10.0, 9.0]), "added_mass.*two different"),
    (dict(added_mass=["a", 100.0], frequency=[10.0, 9.0]), "added_mass.*real numbers"),
    (dict(added_mass=[0.0, 100.0], frequency=[9.0, 10.0]), "slope.*must lower the frequency"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, 10.0]), "slope"),
    (dict(added_mass=[100.0, 200.0], frequency=[10.0, 5.0]), "mass.*M_x must be > 0"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, 9.0], frequency_unit="kHz"), "frequency_unit"),
    (dict(added_mass=[0.0, 100.0], frequency=[10.0, 9.0], weighting="robust"), "weighting"),
    *[(dict(added_mass=[0.0, 100.0, 200.0], frequency=[10.0, 9.6, 9.2], confidence=c), "confidence")
      for c in (0, 1, 0.0, 1.0, -0.5, 95, math.nan, math.inf, True, "0.95", None)],
])
def test_added_mass_errors(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        added_mass_fit(**kwargs)


# --------------------------------------------------------------------- decay test

def _record(rng, sigma=SIGMA, w=W_D, noise=NOISE, t=T, offset=0.05):
    phi = rng.uniform(-math.pi, math.pi)
    return np.exp(-sigma * t) * np.cos(w * t + phi) + offset + noise * rng.standard_normal(t.size)


def test_decay_exact_record():
    x = 3.0 * np.exp(-SIGMA * T) * np.cos(W_D * T + 1.0) - 0.2
    fit = decay_fit(T + 5.0, x, mass=120.0)
    assert fit.sigma == pytest.approx(SIGMA, rel=1e-9)
    assert fit.damped_frequency == pytest.approx(W_D, rel=1e-10)
    assert fit.natural_frequency == pytest.approx(math.hypot(SIGMA, W_D), rel=1e-10)
    assert fit.damping_ratio == pytest.approx(SIGMA / math.hypot(SIGMA, W_D), rel=1e-9)
    assert fit.amplitude == pytest.approx(3.0) and fit.phase == pytest.approx(1.0) and fit.offset == pytest.approx(-0.2)
    assert fit.damping_coefficient == pytest.approx(2 * 120.0 * SIGMA, rel=1e-9) and fit.damping_unit == "N s/m"
    assert fit.log_decrement == pytest.approx(2 * math.pi * SIGMA / W_D, rel=1e-6)
    assert fit.cycles == pytest.approx(20.0, rel=1e-6)
    assert np.allclose(fit.model(T + 5.0), x, atol=1e-9)


def test_decay_nonuniform_times_and_inertia():
    rng = np.random.default_rng(SEED)
    t = np.sort(rng.uniform(0.0, 8.0, 900))
    x = np.exp(-0.3 * t) * np.cos(5.0 * t + 0.4) + 0.001 * rng.standard_normal(t.size)
    fit = decay_fit(t, x, inertia=1084.7)
    assert fit.sigma == pytest.approx(0.3, rel=0.01) and fit.damped_frequency == pytest.approx(5.0, rel=1e-3)
    assert fit.damping_coefficient == pytest.approx(2 * 1084.7 * fit.sigma) and fit.damping_unit == "N m s/rad"
    assert fit.damping_coefficient_stderr == pytest.approx(2 * 1084.7 * fit.sigma_stderr)
    assert fit.mass is None and fit.inertia == 1084.7


def test_decay_coverage_200_trials():
    """The 95% interval of sigma contains the truth as often as an honest interval does; B = 2 m sigma;
    the log decrement of the peaks agrees with the fit to a few per cent.

    With seed 12345 the coverage is 0.935 (187 of 200); see
    :func:`test_added_mass_coverage_200_trials` for why the bound is binomial,
    and :func:`test_decay_acceptance_99_intervals_200_trials` for issue 4's
    acceptance test.
    """
    rng = np.random.default_rng(SEED)
    fits = [decay_fit(T, _record(rng), mass=250.0) for _ in range(TRIALS)]
    cov_s = np.mean([_inside(f.sigma_ci, SIGMA) for f in fits])
    cov_w = np.mean([abs(f.damped_frequency - W_D) <= 1.962 * f.damped_frequency_stderr for f in fits])
    lo, hi = _binomial_range(TRIALS)
    assert lo <= cov_s <= hi, f"sigma coverage {cov_s} outside {lo} .. {hi}"
    assert lo <= cov_w <= hi, f"w_d coverage {cov_w} outside {lo} .. {hi}"
    assert np.mean([_inside(f.damping_coefficient_ci, 2 * 250.0 * SIGMA) for f in fits]) == cov_s
    for f in fits:
        assert f.damping_coefficient == pytest.approx(2 * 250.0 * f.sigma, rel=1e-12)
    ld = np.array([f.log_decrement / (2 * math.pi * f.sigma / f.damped_frequency) - 1 for f in fits])
    assert np.max(np.abs(ld)) < 0.05 and np.mean(np.abs(ld)) < 0.015, (np.max(np.abs(ld)), np.mean(np.abs(ld)))
    s = np.array([f.sigma for f in fits])
    assert np.sqrt(np.mean([f.sigma_stderr**2 for f in fits])) == pytest.approx(np.std(s), rel=0.15)
    print(f"decay coverage over {TRIALS} trials: sigma {cov_s:.3f}, w_d {cov_w:.3f}; "
          f"log decrement vs fit: max {np.max(np.abs(ld)):.3%}")


def test_decay_acceptance_99_intervals_200_trials():
    """Issue 4 acceptance: seed 12345, 200 noisy records, the reported 99% intervals contain the true
    sigma and the true damping B = 2 m sigma in at least 95% of them (198 of 200 with this seed)."""
    rng = np.random.default_rng(SEED)
    fits = [decay_fit(T, _record(rng), mass=250.0, confidence=0.99) for _ in range(TRIALS)]
    cov_s = np.mean([_inside(f.sigma_ci, SIGMA) for f in fits])
    cov_b = np.mean([_inside(f.damping_coefficient_ci, 2 * 250.0 * SIGMA) for f in fits])
    assert cov_s >= 0.95 and cov_b >= 0.95, (cov_s, cov_b)
    assert all(f.confidence == 0.99 and f.to_dict()["confidence"] == 0.99 for f in fits)
    print(f"decay 99% interval coverage over {TRIALS} trials: sigma {cov_s:.3f}, B {cov_b:.3f}")


@pytest.mark.parametrize("method", ["envelope", "log-decrement"])
def test_decay_confidence_sets_only_the_intervals(method):
    from scipy.stats import t as student_t

    x = _record(np.random.default_rng(SEED))
    ref = decay_fit(T, x, inertia=3.0, method=method)
    for c in (0.5, 0.9, 0.99):
        f = decay_fit(T, x, inertia=3.0, method=method, confidence=c)
        assert (f.sigma, f.sigma_stderr, f.dof) == (ref.sigma, ref.sigma_stderr, ref.dof)
        half = student_t.ppf(0.5 + c / 2, f.dof) * f.sigma_stderr
        assert f.sigma_ci == pytest.approx((f.sigma - half, f.sigma + half), rel=1e-12)
        assert f.damping_coefficient_ci == pytest.approx((6.0 * (f.sigma - half), 6.0 * (f.sigma + half)), rel=1e-12)
        assert f.to_dict()["sigma_ci"] == list(f.sigma_ci) and f.to_dict()["confidence"] == c
    for c in (0, 1, -0.1, 1.01, math.nan, False, "high"):
        with pytest.raises(ParameterError, match="confidence"):
            decay_fit(T, x, method=method, confidence=c)


def test_decay_log_decrement_method():
    rng = np.random.default_rng(SEED)
    x = _record(rng)
    env = decay_fit(T, x)
    ld = decay_fit(T, x, method="log-decrement", mass=2.0)
    assert ld.method == "log-decrement" and len(ld.peaks) >= 6
    assert ld.sigma == pytest.approx(env.sigma, rel=0.03)
    assert abs(ld.damped_frequency - env.damped_frequency) < 3 * ld.damped_frequency_stderr
    assert ld.damped_frequency == pytest.approx(env.damped_frequency, rel=3e-3)
    assert _inside(ld.sigma_ci, SIGMA) and ld.sigma_stderr > env.sigma_stderr
    assert ld.damping_coefficient == pytest.approx(4.0 * ld.sigma)
    assert ld.log_decrement == pytest.approx(env.log_decrement)  # the same peaks either way
    assert ld.log_decrement == pytest.approx(2 * math.pi * ld.sigma / ld.damped_frequency, rel=1e-12)


def test_decay_to_dict_and_plot():
    from matplotlib.figure import Figure

    fit = decay_fit(T, _record(np.random.default_rng(SEED)), inertia=3.0)
    d = json.loads(json.dumps(fit.to_dict(), allow_nan=False))
    assert d["sigma"] == pytest.approx(fit.sigma) and d["damping_unit"] == "N m s/rad"
    assert d["samples"] == T.size and d["units"]["sigma"] == "1/s"
    ax = Figure().subplots()
    arts = fit.plot(ax=ax)
    assert len(arts) == 5 and "time" in ax.get_xlabel()


def _growing():
    return np.exp(0.1 * T) * np.cos(W_D * T) + 0.001 * np.random.default_rng(SEED).standard_normal(T.size)


@pytest.mark.parametrize("args, kwargs, match", [
    ((T, np.cos(W_D * T)[:-1]), {}, "x.*as many values as t"),
    ((T, np.where(T == 1.0, math.nan, np.cos(W_D * T))), {}, "x = nan.*finite"),
    ((np.where(T == 1.0, math.inf, T), np.cos(W_D * T)), {}, "t = inf.*finite"),
    ((T[::-1], np.cos(W_D * T)), {}, "t.*strictly increasing"),
    ((np.r_[T[:5], T[4:]], np.cos(W_D * np.r_[T[:5], T[4:]])), {}, "t.*strictly increasing"),
    ((T[:8], np.cos(W_D * T[:8])), {}, "t.*at least 10"),
    ((T[:101], np.exp(-T[:101]) * np.cos(W_D * T[:101])), {}, "t.*cycles.*at least 3"),
    ((T, np.full(T.size, 2.0)), {}, "x.*constant"),
    ((T, _growing()), {}, "x.*record does not decay"),
    ((T, np.cos(W_D * T)), {"mass": 1.0, "inertia": 1.0}, "inertia.*not both"),
    ((T, np.cos(W_D * T)), {"mass": -1.0}, "mass.*> 0"),
    ((T, np.cos(W_D * T)), {"inertia": math.nan}, "inertia.*> 0"),
    ((T, np.cos(W_D * T)), {"method": "hilbert"}, "method"),
    ((T, np.exp(-3 * T) * np.cos(W_D * T) + 0.05 * np.random.default_rng(1).standard_normal(T.size)),
     {"method": "log-decrement"}, "x.*too few peaks"),
])
def test_decay_errors(args, kwargs, match):
    with pytest.raises(ParameterError, match=match):
        decay_fit(*args, **kwargs)


# ---------------------------------------------------------------------- CSV files

def test_read_columns_comments_blank_lines_bom_extra_columns(tmp_path):
    p = tmp_path / "tests.csv"
    p.write_text("\ufeff# added-mass test, 2024-05-01\n\n Added_Mass , frequency, note\n0, 12.1, a\n"
                 "# a comment in the middle\n500,11.8 ,b\n\n1000,11.5,\"c, d\"\n", encoding="utf-8")
    cols = read_columns(p, ["added_mass", "frequency"])
    assert list(cols) == ["added_mass", "frequency"]
    assert cols["added_mass"].tolist() == [0.0, 500.0, 1000.0] and cols["frequency"].tolist() == [12.1, 11.8, 11.5]


@pytest.mark.parametrize("text, match", [
    ("added_mass,frequency\n0,12\n# note\n\n500,11\n1000,abc\n",
     r"tests\.csv line 6: 'abc' is not a number \(column frequency\)"),
    ("added_mass,frequency\n0,12\n500,nan\n", r"tests\.csv line 3: 'nan' is not a finite number"),
    ("added_mass,frequency\n0,12\n500\n", r"tests\.csv line 3: 1 fields, the header has 2"),
    ("added_mass,frequency\n0,12,3\n", r"tests\.csv line 2: 3 fields"),
    ("# only\nmass,frequency\n0,12\n", r"tests\.csv line 2: header has no column 'added_mass'"),
    ("added_mass,frequency,frequency\n0,1,2\n", r"tests\.csv line 1: column 'frequency' appears twice"),
    ("# nothing\n\n", r"tests\.csv: empty file"),
    ("added_mass,frequency\n# none\n", r"tests\.csv: no data rows"),
    ("added_mass,frequency\n0,__import__('os')\n", r"line 2: \"__import__\('os'\)\" is not a number"),
])
def test_read_columns_errors(tmp_path, text, match):
    p = tmp_path / "tests.csv"
    p.write_text(text, encoding="utf-8")
    with pytest.raises(ConfigError, match=match):
        read_columns(p, ("added_mass", "frequency"))


def test_read_columns_unreadable(tmp_path):
    with pytest.raises(ConfigError, match="missing.csv: cannot read"):
        read_columns(tmp_path / "missing.csv", ("time",))
    bad = tmp_path / "latin.csv"
    bad.write_bytes(b"time\n\xe9\n")
    with pytest.raises(ConfigError, match="latin.csv: not a UTF-8"):
        read_columns(bad, ("time",))


# ------------------------------------------------------------------ command line

def _parser() -> argparse.ArgumentParser:
    ap = coleman.cli.app._Parser(prog="coleman")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=coleman.cli.app._Parser)
    add_identify_parser(sub)
    return ap


def _main(argv: list[str]) -> int:
    """What ``coleman.cli.app.main`` does once ``identify`` is wired into its parser."""
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except ColemanError as e:
        print(f"coleman {args.command}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"coleman {args.command}: error: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 2


@pytest.fixture
def added_csv(tmp_path):
    p = tmp_path / "added.csv"
    noisy = W_TRUE * (1 + REL_NOISE * np.random.default_rng(SEED).standard_normal(ADDED.size))
    rows = "\n".join(f"{m:g},{w / (2 * math.pi):.10g}" for m, w in zip(ADDED, noisy))
    p.write_text(f"# pylon frequencies in Hz\nadded_mass,frequency\n{rows}\n")
    return p, added_mass_fit(ADDED, noisy)


@pytest.fixture
def decay_csv(tmp_path):
    p = tmp_path / "decay.csv"
    x = _record(np.random.default_rng(SEED))
    p.write_text("time,displacement\n" + "\n".join(f"{t:.6g},{v:.12g}" for t, v in zip(T, x)) + "\n")
    return p, x


def test_cli_added_mass_table_and_json(added_csv, capsys):
    p, ref = added_csv
    assert _main(["identify", "added-mass", str(p), "--unit", "Hz"]) == 0
    out = capsys.readouterr().out
    assert "Added-mass test" in out and "K_x = " in out and "M_x = " in out and "95% interval" in out
    assert f"{ref.stiffness:.6g}" in out
    assert _main(["identify", "added-mass", str(p), "--unit", "hz", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["stiffness"] == pytest.approx(ref.stiffness, rel=1e-8) and d["mass"] == pytest.approx(ref.mass, rel=1e-8)
    assert d["frequency_unit"] == "Hz" and d["weighting"] == "relative"


def test_cli_decay_table_and_json(decay_csv, capsys):
    p, x = decay_csv
    ref = decay_fit(T, x, mass=250.0)
    assert _main(["identify", "decay", str(p), "--mass", "250", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["sigma"] == pytest.approx(ref.sigma, rel=1e-6)
    assert d["damping_coefficient"] == pytest.approx(500.0 * ref.sigma, rel=1e-6) and d["damping_unit"] == "N s/m"
    assert _main(["identify", "decay", str(p), "--inertia", "2", "--method", "log-decrement"]) == 0
    out = capsys.readouterr().out
    assert "method: log-decrement" in out and "B_beta = 2 I sigma" in out and "N m s/rad" in out


def test_cli_confidence(added_csv, decay_csv, capsys):
    p, _ = added_csv
    ref = added_mass_fit(*read_columns(p, ("added_mass", "frequency")).values(), frequency_unit="Hz", confidence=0.99)
    assert _main(["identify", "added-mass", str(p), "--unit", "Hz", "--confidence", "0.99", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["confidence"] == 0.99 and d["stiffness_ci"] == pytest.approx(list(ref.stiffness_ci), rel=1e-12)
    assert d["mass_ci"] == pytest.approx(list(ref.mass_ci), rel=1e-12)
    assert _main(["identify", "added-mass", str(p), "--confidence", "0.99"]) == 0
    out = capsys.readouterr().out
    assert out.count("99% interval") == 2 and "95%" not in out
    assert _main(["identify", "decay", str(decay_csv[0]), "--mass", "2", "--confidence", "0.999"]) == 0
    out = capsys.readouterr().out
    assert out.count("99.9% interval") == 2 and "95%" not in out
    assert _main(["identify", "decay", str(decay_csv[0]), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["confidence"] == 0.95


def test_cli_plot_is_written_atomically(added_csv, decay_csv, tmp_path, monkeypatch, capsys):
    import coleman.io.files

    calls = []
    real = coleman.io.files.atomic_write
    monkeypatch.setattr(coleman.io.files, "atomic_write", lambda path, data: calls.append(path) or real(path, data))
    out = tmp_path / "fit.png"
    assert _main(["identify", "added-mass", str(added_csv[0]), "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and calls == [out]
    assert _main(["identify", "decay", str(decay_csv[0]), "--plot", str(tmp_path / "decay.svg")]) == 0
    assert (tmp_path / "decay.svg").read_text().lstrip().startswith("<?xml")
    assert not list(tmp_path.glob(".*.tmp"))
    capsys.readouterr()

    # rendering fails: the old image stays as it was (nothing is written before the image is complete)
    from matplotlib.figure import Figure

    before = out.read_bytes()
    monkeypatch.setattr(Figure, "savefig", lambda *a, **k: (_ for _ in ()).throw(RuntimeError("render failed")))
    with pytest.raises(RuntimeError):
        _main(["identify", "added-mass", str(added_csv[0]), "--plot", str(out)])
    assert out.read_bytes() == before and not list(tmp_path.glob(".*.tmp"))


@pytest.mark.parametrize("argv, match", [
    (["identify", "added-mass", "{bad}"], r"bad\.csv line 3: 'x' is not a number"),
    (["identify", "added-mass", "{missing}"], r"missing\.csv: cannot read"),
    (["identify", "added-mass", "{slope}"], r"slope\.csv: slope = .*must lower the frequency"),
    (["identify", "decay", "{bad}"], r"bad\.csv line 1: header has no column 'time'"),
    (["identify", "decay", "{short}"], r"short\.csv: t = .*at least 10"),
    (["identify", "added-mass", "{good}", "--plot", "{dir}/fit.jpg"], r"plot = .*must end in \.png"),
    (["identify", "added-mass", "{good}", "--plot", "{dir}/nowhere/fit.png"], r"plot = .*does not exist"),
])
def test_cli_bad_input_is_one_line_exit_2(tmp_path, capsys, argv, match):
    (tmp_path / "bad.csv").write_text("added_mass,frequency\n0,12\n500,x\n")
    (tmp_path / "slope.csv").write_text("added_mass,frequency\n0,10\n500,11\n")
    (tmp_path / "short.csv").write_text("time,displacement\n" + "".join(f"{i},{(-1) ** i}\n" for i in range(5)))
    (tmp_path / "good.csv").write_text("added_mass,frequency\n0,12\n500,11.6\n1000,11.3\n")
    names = {k: str(tmp_path / f"{k}.csv") for k in ("bad", "missing", "slope", "short", "good")}
    argv = [a.format(dir=tmp_path, **names) for a in argv]
    assert _main(argv) == 2
    cap = capsys.readouterr()
    assert cap.out == "" and len(cap.err.strip().splitlines()) == 1
    assert cap.err.startswith("coleman identify: error: ") and re.search(match, cap.err), cap.err


@pytest.mark.parametrize("argv, match", [
    (["identify"], "required"),
    (["identify", "decay", "f.csv", "--mass", "1", "--inertia", "2"], "not allowed with"),
    (["identify", "decay", "f.csv", "--mass", "-1"], "mass = '-1': must be a finite number > 0"),
    (["identify", "added-mass", "f.csv", "--unit", "kHz"], "unit = 'kHz'"),
    (["identify", "added-mass", "f.csv", "--confidence", "1"], "confidence = '1': must satisfy 0 < confidence < 1"),
    (["identify", "decay", "f.csv", "--confidence", "95"], "confidence = '95': must satisfy"),
    (["identify", "decay", "f.csv", "--confidence", "nan"], "confidence = 'nan': must satisfy"),
    (["identify", "decay", "f.csv", "--confidence", "high"], "confidence = 'high': not a number"),
])
def test_cli_usage_errors_exit_2(capsys, argv, match):
    with pytest.raises(SystemExit) as e:
        _parser().parse_args(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and match in err, err


# ---------------------------------------------------------- effective blade mass

def test_effective_blade_mass_recovers_the_blade_mass():
    heli = example_helicopter()
    for mb in (heli.blade_mass, 140.0):
        f = pylon_frequency(replace(heli, blade_mass=mb, blade_inertia=None,
                                    blade_radius_of_gyration=heli.radius_of_gyration))
        assert effective_blade_mass(heli, f) == pytest.approx(mb, rel=1e-8)
    f = pylon_frequency(heli, match="natural")
    assert f > pylon_frequency(heli)  # damped pylon: |w_f| > Re w_f
    assert effective_blade_mass(heli, f, match="natural") == pytest.approx(heli.blade_mass, rel=1e-8)


def test_pylon_frequency_closed_form_undamped():
    """At rest, without lag spring or damping, each free blade takes m_b^2 b^2/(2I) off the pylon's mass.

    So ``w = sqrt(K_x / (M_x (1 - A3)))``, derived independently of eq. 31.
    """
    heli = replace(example_helicopter(), damping_x=0.0, damping_y=0.0, lag_damper=0.0)
    a3 = heli.to_rotor().A3
    assert pylon_frequency(heli) == pytest.approx(heli.reference_frequency / math.sqrt(1 - a3), rel=1e-12)
    assert pylon_frequency(heli, match="natural") == pytest.approx(pylon_frequency(heli), rel=1e-12)
    # isotropic pylon and a lag spring near the pylon frequency: still recovered
    iso = replace(heli, pylon_mass_y=heli.pylon_mass_x, lag_spring=0.9 * heli.inertia * heli.reference_frequency**2)
    assert effective_blade_mass(iso, pylon_frequency(iso)) == pytest.approx(iso.blade_mass, rel=1e-8)


def test_effective_blade_mass_errors():
    heli = example_helicopter()
    top = math.sqrt(heli.stiffness_x / heli.pylon_mass_x)
    with pytest.raises(ParameterError, match="measured_frequency.*no blade mass"):
        effective_blade_mass(heli, 1.1 * top)
    for bad in (0.0, -1.0, math.nan, math.inf, "12"):
        with pytest.raises(ParameterError, match="measured_frequency"):
            effective_blade_mass(heli, bad)
    with pytest.raises(ParameterError, match="match"):
        effective_blade_mass(heli, 11.0, match="undamped")
    with pytest.raises(ParameterError, match="rotor"):
        effective_blade_mass(heli.to_rotor(), 11.0)


# ------------------------------------------------- the example files and the blades-excluded mass

EXAMPLES = Path(__file__).resolve().parents[2] / "coleman" / "examples"


def test_example_added_mass_file_recovers_its_rotor(capsys):
    """coleman/examples/added_mass.csv: K_x = 420 kN/m, M_x = 2660 kg (blades included), 0.3 % noise (its header)."""
    assert coleman.cli.app.main(["identify", "added-mass", str(EXAMPLES / "added_mass.csv"), "--json",
                                 "--blade-mass", "40", "--blades", "4"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["stiffness"] == pytest.approx(420e3, rel=0.03) and d["mass"] == pytest.approx(2660, rel=0.03)
    p = d["pylon_mass_x"]
    assert p["unit"] == "kg" and p["value"] == pytest.approx(d["mass"] - 160, rel=1e-12)
    assert p["value"] == pytest.approx(2500, rel=0.04)   # coleman/examples/rotor.toml's pylon_mass_x
    assert p["interval"][0] < p["value"] < p["interval"][1]


def test_added_mass_text_says_blades_included_and_offers_pylon_mass(capsys):
    f = str(EXAMPLES / "added_mass.csv")
    assert coleman.cli.app.main(["identify", "added-mass", f]) == 0
    out = capsys.readouterr().out
    assert "M_x includes the blades" in out and "--blade-mass" in out
    assert coleman.cli.app.main(["identify", "added-mass", f, "--blade-mass", "40", "--json"]) == 0
    mass = json.loads(capsys.readouterr().out)["mass"]
    assert coleman.cli.app.main(["identify", "added-mass", f, "--blade-mass", "40"]) == 0
    out = capsys.readouterr().out
    assert f"pylon_mass_x = M_x - 4 x 40 kg = {mass - 160:.6g} kg (blades excluded" in out


def test_example_decay_file_recovers_its_damping(capsys):
    """coleman/examples/decay.csv: sigma = 0.4 1/s, w_d = 12 rad/s; with m = 2660 kg, B = 2128 N s/m (its header)."""
    assert coleman.cli.app.main(["identify", "decay", str(EXAMPLES / "decay.csv"), "--mass", "2660",
                                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["sigma"] == pytest.approx(0.4, rel=0.02) and d["damping_coefficient"] == pytest.approx(2128, rel=0.02)
