"""Airframe modes at the hub from a shake test (issue 14): ``modal_fit`` and ``coleman identify modal``.

The synthetic frequency responses are written here from their definition,
``H(w) = sum_j 1 / (m_j (w_j^2 - w^2 + 2 i zeta_j w_j w))``, without
coleman's model.  Noise is what the fit assumes of a measured frequency
response, ``H (1 + e)`` with ``ln |H|`` and the phase [rad] disturbed by
independent normal errors of one size; the coverage test counts how often the
reported 95% intervals hold the truth in 200 seeded trials and checks that
the count is what an honest 95% interval gives, and that intervals 0.8 or 1.25
times as wide would fail the same check.

``python tests/identify/test_modal_fit.py`` rewrites ``coleman/examples/hub_frf.csv``
from :func:`example_rows` (the test below checks the shipped file is exactly that).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.stats import binom, t as student_t

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(ROOT))

import coleman.cli.app  # noqa: E402
from coleman.cli.identify import add_identify_parser  # noqa: E402
from coleman.errors import ColemanError, ParameterError, SuspiciousInput  # noqa: E402
from coleman.identify import ModalFit, modal_fit, receptance_model  # noqa: E402
from coleman.io.units import parse_quantity  # noqa: E402

TWO_PI = 2.0 * math.pi
EXAMPLE = ROOT / "coleman" / "examples" / "hub_frf.csv"

# (frequency [Hz], modal mass [kg], damping ratio) of the synthetic airframes
ONE = [(2.0, 2500.0, 0.03)]
TWO = [(2.0, 2500.0, 0.03), (4.6, 1800.0, 0.025)]
THREE = [(2.0, 2500.0, 0.03), (4.6, 1800.0, 0.025), (7.3, 1200.0, 0.02)]
F_HZ = np.arange(0.5, 10.0 + 1e-9, 0.02)


def frf(modes, f_hz, noise=0.0, rng=None):
    """Receptance [m/N] of ``modes`` at ``f_hz``, written from its definition; relative noise on request."""
    w = TWO_PI * np.asarray(f_hz, dtype=float)
    h = np.zeros(w.shape, dtype=complex)
    for fj, mj, zj in modes:
        wj = TWO_PI * fj
        h += 1.0 / (mj * (wj * wj - w * w + 2j * zj * wj * w))
    if noise:
        h = h * np.exp(noise * (rng.standard_normal(w.size) + 1j * rng.standard_normal(w.size)))
    return h


def fit_of(h, f_hz=F_HZ, **kw) -> ModalFit:
    return modal_fit(f_hz, np.abs(h), np.degrees(np.angle(h)), frequency_unit="Hz", **kw)


def truth(modes) -> np.ndarray:
    """``(K, 3)``: rad/s, kg, 1."""
    return np.array([(TWO_PI * f, m, z) for f, m, z in modes])


def estimates(fit: ModalFit) -> np.ndarray:
    return np.column_stack([fit.frequency, fit.modal_mass, fit.damping_ratio])


# ------------------------------------------------------------------ recovery without noise

CLOSE = [(4.6, 1800.0, 0.02), (5.0, 1500.0, 0.02)]  # half-power bands 0.18 and 0.2 Hz, 0.4 Hz apart


@pytest.mark.parametrize("modes", [ONE, TWO, THREE, CLOSE], ids=["1 mode", "2 modes", "3 modes", "2 close modes"])
def test_noise_free_response_gives_its_modes(modes):
    fit = fit_of(frf(modes, F_HZ))
    assert fit.n_modes == len(modes)
    np.testing.assert_allclose(estimates(fit), truth(modes), rtol=1e-8, atol=0, err_msg=f"{len(modes)} modes")
    assert fit.relative_noise < 1e-10 and fit.dof == 2 * F_HZ.size - 3 * len(modes)
    # the same modes from the mobility and the accelerance, and with the frequencies in rad/s and rpm
    w = TWO_PI * F_HZ
    for response, k in (("mobility", 1), ("accelerance", 2)):
        y = frf(modes, F_HZ) * (1j * w) ** k
        other = modal_fit(w, np.abs(y), np.degrees(np.angle(y)), response=response)
        np.testing.assert_allclose(estimates(other), truth(modes), rtol=1e-8, err_msg=response)
        np.testing.assert_allclose(other.model(w), y, rtol=1e-8)
    h = frf(modes, F_HZ)
    rpm = modal_fit(60 * F_HZ, np.abs(h), np.degrees(np.angle(h)), frequency_unit="rpm")
    np.testing.assert_allclose(estimates(rpm), truth(modes), rtol=1e-8)


@pytest.mark.parametrize("gain, stretch", [(1e3, 1.0), (1.0, 7.0), (0.01, 0.3)])
def test_rescaled_record_gives_rescaled_modes(gain, stretch):
    """``c H(w / s)`` is the response of modes with ``w_j s`` and ``m_j / (c s^2)``: the fit commutes with that."""
    rng = np.random.default_rng(SEED)
    h = frf(THREE, F_HZ, 0.02, rng)
    base = fit_of(h)
    other = modal_fit(stretch * F_HZ, gain * np.abs(h), np.degrees(np.angle(h)) % 360.0, frequency_unit="Hz")
    np.testing.assert_allclose(other.frequency, stretch * base.frequency, rtol=1e-7)
    np.testing.assert_allclose(other.modal_mass, base.modal_mass / (gain * stretch**2), rtol=1e-7)
    np.testing.assert_allclose(other.damping_ratio, base.damping_ratio, rtol=1e-7)
    np.testing.assert_allclose(other.modal_mass_ci, base.modal_mass_ci / (gain * stretch**2), rtol=1e-6)
    np.testing.assert_allclose(other.damping_ratio_stderr, base.damping_ratio_stderr, rtol=1e-6)


def test_modes_option_picks_the_most_prominent_peaks():
    """Prominences of ln|H| here: 2.4 (2 Hz), 3.2 (4.6 Hz), 1.3 (7.3 Hz, zeta 0.08)."""
    modes = [(2.0, 2500.0, 0.03), (4.6, 1800.0, 0.025), (7.3, 1200.0, 0.08)]
    h = frf(modes, F_HZ)
    with warnings.catch_warnings():  # fewer modes than the record holds: a poor fit, which may warn
        warnings.simplefilter("ignore", SuspiciousInput)
        assert fit_of(h, modes=1).initial[:, 0] / TWO_PI == pytest.approx([4.6])
        assert fit_of(h, modes=2).initial[:, 0] / TWO_PI == pytest.approx([2.0, 4.6])
    every = fit_of(h)
    assert every.n_modes == 3
    np.testing.assert_allclose(estimates(every), truth(modes), rtol=1e-8)


def test_model_function_is_the_definition():
    w = TWO_PI * F_HZ
    t = truth(THREE)
    np.testing.assert_allclose(receptance_model(w, t[:, 0], t[:, 1], t[:, 2]), frf(THREE, F_HZ), rtol=1e-13)
    np.testing.assert_allclose(receptance_model(w, t[:, 0], t[:, 1], t[:, 2], 1e-7, 2e-3),
                               frf(THREE, F_HZ) + 1e-7 - 2e-3 / w**2, rtol=1e-13)


def test_residual_terms_take_the_modes_outside_the_band():
    """Band 4 .. 6 Hz around the 4.6 Hz mode; modes at 0.6 and 25 Hz outside it.

    ``R_u - R_l / w^2`` only approximates the modes outside the band (to
    O(w_1^2/w^2), O(w^2/w_3^2) and their damping), so the mode is recovered to
    a few parts in a thousand, not exactly, but ten times better than without.
    """
    modes = [(0.6, 900.0, 0.01), (4.6, 1800.0, 0.025), (25.0, 100.0, 0.02)]
    f = np.arange(4.0, 6.0 + 1e-9, 0.01)
    h = frf(modes, f)
    plain, with_r = fit_of(h, f), fit_of(h, f, residuals=True)
    ref = np.array(truth(modes)[1])
    err_plain = np.max(np.abs(estimates(plain)[0] / ref - 1))
    err_r = np.max(np.abs(estimates(with_r)[0] / ref - 1))
    assert err_r < 5e-3 and err_r < err_plain / 10, (err_plain, err_r)
    # R_u ~ the 25 Hz mode's static compliance, R_l ~ the 0.6 Hz mode's inverse mass
    assert with_r.upper_residual == pytest.approx(1 / (100.0 * (TWO_PI * 25.0) ** 2), rel=0.25)
    assert with_r.lower_residual == pytest.approx(1 / 900.0, rel=0.25)
    assert plain.upper_residual is None and with_r.to_dict()["residual_terms"]["upper"] == with_r.upper_residual
    assert with_r.dof == 2 * f.size - 5


# ------------------------------------------------------------------ half-power closed form

def test_lightly_damped_mode_agrees_with_the_half_power_closed_form():
    """One mode, zeta = 0.004.  Independent: the half-power points of the exact |H| by root finding.

    For ``|H|^2 = 1 / (m^2 ((w_n^2 - w^2)^2 + 4 zeta^2 w_n^2 w^2))`` the peak is at
    ``w_p = w_n sqrt(1 - 2 zeta^2)``, ``|H|_max = 1 / (2 m zeta w_n^2 sqrt(1 - zeta^2))``, and the
    half-power points are ``w_{1,2}^2 = w_n^2 (1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2))``; the classical
    estimates ``zeta_hp = (w_2 - w_1) / (2 w_p)``, ``m_hp = 1 / (2 zeta_hp w_p^2 |H|_max)`` differ from the
    truth by O(zeta^2), whose leading terms follow from expanding these closed forms.
    """
    fn, m, z = 3.0, 1500.0, 0.004
    wn = TWO_PI * fn
    f = np.linspace(2.8, 3.2, 801)
    h = frf([(fn, m, z)], f)
    fit = fit_of(h, f)

    mag = lambda w: abs(frf([(fn, m, z)], [w / TWO_PI])[0])  # noqa: E731
    wp = brentq(lambda w: (mag(w * (1 + 1e-7)) - mag(w * (1 - 1e-7))), wn * 0.99, wn * 1.001, xtol=1e-13)
    hmax = mag(wp)
    w1 = brentq(lambda w: mag(w) - hmax / math.sqrt(2), wn * 0.95, wp, xtol=1e-13)
    w2 = brentq(lambda w: mag(w) - hmax / math.sqrt(2), wp, wn * 1.05, xtol=1e-13)
    z_hp = (w2 - w1) / (2 * wp)
    m_hp = 1 / (2 * z_hp * wp**2 * hmax)
    # expanding the closed forms: zeta_hp = zeta (1 + 2 zeta^2), m_hp = m (1 - zeta^2 / 2), w_p = w_n (1 - zeta^2),
    # each + O(zeta^4) (relative 3e-10 here)
    zf, wf, mf = fit.damping_ratio[0], fit.frequency[0], fit.modal_mass[0]
    assert z_hp == pytest.approx(zf * (1 + 2 * zf**2), rel=1e-7)
    assert m_hp == pytest.approx(mf * (1 - zf**2 / 2), rel=1e-7)
    assert wp == pytest.approx(wf * (1 - zf**2), rel=1e-7)
    # the fitted mode's own half-power points (closed form) are the root-found ones
    for sign, wk in ((-1, w1), (1, w2)):
        assert wf * math.sqrt(1 - 2 * zf**2 + sign * 2 * zf * math.sqrt(1 - zf**2)) == pytest.approx(wk, rel=1e-9)
    # and the fit's starting values are the half-power estimate read off the samples
    assert fit.initial[0] == pytest.approx([wp, m_hp, z_hp], rel=2e-3)


# ------------------------------------------------------------------ intervals

SEED = 14
TRIALS = 200
NOISE = 0.02  # sd of ln|H| and of the phase [rad]: 0.17 dB, 1.1 deg


def _covered(cis: np.ndarray, true: np.ndarray) -> np.ndarray:
    return (cis[..., 0] <= true) & (true <= cis[..., 1])


@pytest.fixture(scope="module")
def noisy_fits():
    rng = np.random.default_rng(SEED)
    fits = [fit_of(frf(THREE, F_HZ, NOISE, rng)) for _ in range(TRIALS)]
    return fits


def test_intervals_cover_the_truth_at_their_level(noisy_fits):
    """Per parameter (9 of them), the 95% intervals of 200 trials hold the truth as often as an honest one does.

    The accepted range is where an honest 95% interval's count falls with probability 0.999
    (binomial, 200 trials: 179 .. 198).  Pooled over the 9 parameters (1800 intervals) the
    range is 0.932 .. 0.966, which intervals 0.8 or 1.25 times as wide (true coverage 0.88
    and 0.986) miss: the test cannot pass a wrong interval.
    """
    true = truth(THREE)
    lo, hi = binom.ppf([0.0005, 0.9995], TRIALS, 0.95)
    est = np.array([estimates(f) for f in noisy_fits])                               # (T, 3, 3)
    se = np.array([np.column_stack([f.frequency_stderr, f.modal_mass_stderr, f.damping_ratio_stderr])
                   for f in noisy_fits])
    cis = np.array([np.stack([f.frequency_ci, f.modal_mass_ci, f.damping_ratio_ci], axis=1) for f in noisy_fits])
    tq = student_t.ppf(0.975, noisy_fits[0].dof)
    np.testing.assert_allclose(cis[..., 1] - cis[..., 0], 2 * tq * se, rtol=1e-12)   # the interval is +- t se
    hits = _covered(cis, true).sum(axis=0)                                            # (3, 3)
    names = ("frequency", "modal_mass", "damping_ratio")
    for j in range(3):
        for q in range(3):
            assert lo <= hits[j, q] <= hi, f"mode {j + 1} {names[q]}: {hits[j, q]}/{TRIALS} intervals hold the truth"
    plo, phi = binom.ppf([0.0005, 0.9995], 9 * TRIALS, 0.95) / (9 * TRIALS)
    pooled = hits.sum() / (9 * TRIALS)
    assert plo <= pooled <= phi, pooled
    for factor in (0.8, 1.25):
        half = factor * (cis[..., 1] - cis[..., 0]) / 2
        wrong = _covered(np.stack([est - half, est + half], axis=-1), true).sum() / (9 * TRIALS)
        assert not plo <= wrong <= phi, (factor, wrong)
    # the standard errors are the scatter of the estimates (within the sampling error of 200 trials)
    np.testing.assert_allclose(est.std(axis=0, ddof=1), se.mean(axis=0), rtol=0.15)
    assert np.mean([f.relative_noise for f in noisy_fits]) == pytest.approx(NOISE, rel=0.01)


def test_confidence_sets_the_interval_level(noisy_fits):
    rng = np.random.default_rng(SEED)
    h = frf(THREE, F_HZ, NOISE, rng)
    f95, f99 = fit_of(h), fit_of(h, confidence=0.99)
    np.testing.assert_allclose(f99.frequency_stderr, f95.frequency_stderr, rtol=1e-12)
    ratio = (f99.modal_mass_ci[:, 1] - f99.modal_mass) / (f95.modal_mass_ci[:, 1] - f95.modal_mass)
    dof = f95.dof
    np.testing.assert_allclose(ratio, student_t.ppf(0.995, dof) / student_t.ppf(0.975, dof), rtol=1e-10)
    assert f99.confidence == 0.99 and f99.to_dict()["confidence"] == 0.99


def test_peaks_and_prominences_are_scipys():
    """``prominent_peaks`` against :func:`scipy.signal.find_peaks` on noisy records and flat tops."""
    from scipy.signal import find_peaks

    from coleman.identify.modal_peaks import prominent_peaks

    rng = np.random.default_rng(SEED)
    records = [np.log(np.abs(frf(THREE, F_HZ, noise, rng))) for noise in (0.0, 0.02, 0.2)]
    records += [np.round(rng.standard_normal(300), 1), np.array([0, 1, 1, 1, 0, 2, 2, 0, 3, 3, 3, 3, 1.0]),
                np.array([1.0, 1.0, 1.0]), np.array([0.0, 5.0])]
    for y in records:
        for floor in (0.0, 0.3466, 1.0):
            idx, props = find_peaks(y, prominence=floor)
            mine = prominent_peaks(y, floor)
            np.testing.assert_array_equal(mine[0], idx)
            np.testing.assert_allclose(mine[1], props["prominences"], rtol=0, atol=0)
            np.testing.assert_array_equal(mine[2], props["left_bases"])
            np.testing.assert_array_equal(mine[3], props["right_bases"])


def test_identify_does_not_load_scipy_signal():
    """``prominent_peaks`` exists so that every identify command starts without scipy.signal (0.5 to 1 s)."""
    import subprocess

    code = "import sys, coleman.identify, coleman.cli.identify; print('scipy.signal' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}).stdout
    assert out.strip() == "False"


def test_noise_makes_no_modes():
    """Peak picking on noisy records: the noise floor is estimated and no noise spike becomes a mode.

    At 20 % (1.7 dB, 11 deg) single samples rise 3 dB above their neighbours often; the 6-sigma floor keeps
    them out.  Seeds 0 .. 19, a fixed outcome: every record gives the three modes.
    """
    from coleman.identify.modal_peaks import noise_level

    for noise in (0.02, 0.2):
        sds = []
        for seed in range(20):
            h = frf(THREE, F_HZ, noise, np.random.default_rng(seed))
            sds.append(noise_level(np.log(np.abs(h))))
            fit = fit_of(h)
            assert fit.n_modes == 3, (noise, seed)
            se = np.column_stack([fit.frequency_stderr, fit.modal_mass_stderr, fit.damping_ratio_stderr])
            assert np.all(np.abs(estimates(fit) - truth(THREE)) < 5 * se), (noise, seed)
        assert np.mean(sds) == pytest.approx(noise, rel=0.05)
    # with --modes the floor is 3 dB and the most prominent peaks are taken
    h = frf(THREE, F_HZ, 0.2, np.random.default_rng(0))
    assert fit_of(h, modes=3).initial[:, 0] / TWO_PI == pytest.approx([2.0, 4.6, 7.3], abs=0.05)


# ------------------------------------------------------------------ bad input (API)

def _args(modes=ONE, f=F_HZ):
    h = frf(modes, f)
    return [np.array(f, float), np.abs(h), np.degrees(np.angle(h))]


@pytest.mark.parametrize("change, name, match", [
    (lambda a: a[0].__setitem__(0, 0.0), "frequency", "must be > 0"),
    (lambda a: a[0].__setitem__(3, -1.0), "frequency", "must be > 0"),
    (lambda a: a[0].__setitem__(5, a[0][4]), "frequency", "strictly increasing"),
    (lambda a: a[1].__setitem__(7, math.nan), "magnitude", "finite"),
    (lambda a: a[2].__setitem__(7, math.nan), "phase", "finite"),
    (lambda a: a[1].__setitem__(7, 0.0), "magnitude", "must be > 0"),
    (lambda a: a.__setitem__(2, a[2][:-1]), "phase", "as many values as frequency"),
    (lambda a: a.__setitem__(2, -a[2]), "phase", "leads the force"),
])
def test_bad_input_names_the_field(change, name, match):
    a = _args()
    change(a)
    with pytest.raises(ParameterError, match=match) as e:
        modal_fit(*a, frequency_unit="Hz")
    assert e.value.name == name and "\n" not in str(e.value)


def test_too_few_points_per_mode():
    # 0.05 Hz steps: the 2 Hz mode's half-power band (0.12 Hz) holds two or three samples; 0.1 Hz: one
    coarse = np.arange(0.5, 10.0, 0.1)
    with pytest.raises(ParameterError, match=r"half-power band .*need at least 3") as e:
        modal_fit(*_args(ONE, coarse), frequency_unit="Hz")
    assert e.value.name == "frequency"
    few = np.linspace(1.9, 2.1, 4)
    with pytest.raises(ParameterError, match="too few points: need at least 5") as e:
        modal_fit(*_args(ONE, few), frequency_unit="Hz")
    with pytest.raises(ParameterError, match="too few points: need at least 15"):
        modal_fit(*_args(ONE, np.linspace(1.9, 2.1, 12)), frequency_unit="Hz", modes=3)


def test_more_modes_than_peaks():
    with pytest.raises(ParameterError, match=r"modes = 3: only 2 resonance peak\(s\) stand 3 dB") as e:
        modal_fit(*_args(TWO), frequency_unit="Hz", modes=3)
    assert e.value.name == "modes"
    flat = np.full(F_HZ.size, 1e-6)
    with pytest.raises(ParameterError, match="magnitude.*no resonance peak"):
        modal_fit(F_HZ, flat, np.full(F_HZ.size, -10.0), frequency_unit="Hz")
    for bad in (0, -1, 1.5, True, "2"):
        with pytest.raises(ParameterError, match="modes"):
            modal_fit(*_args(), frequency_unit="Hz", modes=bad)
    with pytest.raises(ParameterError, match="response"):
        modal_fit(*_args(), response="compliance")
    with pytest.raises(ParameterError, match="frequency_unit"):
        modal_fit(*_args(), frequency_unit="kHz")
    with pytest.raises(ParameterError, match="confidence"):
        modal_fit(*_args(), confidence=95)


def test_suspicious_fits_warn():
    """A mode outside the band, an overdamped mode, two merged modes, no convergence: one warning each."""
    from types import SimpleNamespace

    from coleman.identify.modal import _warn_about

    w = TWO_PI * F_HZ
    cases = [
        (np.array([[TWO_PI * 12.0, 1.0, 0.02]]), True, "outside the measured band"),
        (np.array([[TWO_PI * 3.0, 1.0, 1.5]]), True, "overdamped"),
        (np.array([[TWO_PI * 3.0, 1.0, 0.02], [TWO_PI * 3.0001, 1.0, 0.02]]), True, "same frequency"),
        (np.array([[TWO_PI * 3.0, 1.0, 0.02]]), False, "without converging"),
    ]
    for values, ok, match in cases:
        with pytest.warns(SuspiciousInput, match=match):
            _warn_about(values, w, SimpleNamespace(success=ok, message="max nfev"))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _warn_about(np.array([[TWO_PI * 3.0, 1.0, 0.02]]), w, SimpleNamespace(success=True, message=""))
        fit_of(frf(THREE, F_HZ))  # a clean fit: no warning


def test_hostile_records_give_a_fit_or_a_parameter_error():
    """400 seeded random records (extreme magnitudes, random phases, unsorted frequencies): never another error.

    A result, however poor, serialises to strict JSON and to TOML; numpy's overflow warnings stay inside.
    """
    rng = np.random.default_rng(2024)
    outcomes = {"fit": 0, "refused": 0}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", SuspiciousInput)
        for _ in range(400):
            n = int(rng.integers(1, 80))
            f = np.sort(rng.uniform(0.1, 100, n)) if rng.random() < 0.9 else rng.uniform(-1, 100, n)
            kind = int(rng.integers(0, 5))
            mag = [lambda: 10 ** rng.uniform(-12, 3, n), lambda: np.exp(np.cumsum(rng.standard_normal(n))),
                   lambda: 1e-300 * 10 ** rng.uniform(0, 5, n), lambda: np.abs(rng.standard_normal(n)) * 1e300,
                   lambda: np.exp(3 * np.sin(np.linspace(0, rng.uniform(1, 30), n)))][kind]()
            ph = rng.uniform(-720, 720, n) if rng.random() < 0.5 else -90 + 30 * rng.standard_normal(n)
            modes = None if rng.random() < 0.5 else int(rng.integers(1, 4))
            try:
                fit = modal_fit(f, mag, ph, modes=modes, residuals=bool(rng.random() < 0.3))
            except ParameterError:
                outcomes["refused"] += 1
                continue
            outcomes["fit"] += 1
            json.dumps(fit.to_dict(), allow_nan=False)
            tomllib.loads(fit.to_toml())
    assert outcomes["fit"] > 20 and outcomes["refused"] > 200, outcomes


# ------------------------------------------------------------------ command line

def _parser() -> argparse.ArgumentParser:
    ap = coleman.cli.app._Parser(prog="coleman")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=coleman.cli.app._Parser)
    add_identify_parser(sub)
    return ap


def _main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except ColemanError as e:
        print(f"coleman {args.command}: error: {e}", file=sys.stderr)
        return 2


def _write(path: Path, f, h, header="frequency,magnitude,phase") -> Path:
    rows = "\n".join(f"{a:.10g},{abs(b):.12g},{math.degrees(np.angle(b)):.12g}" for a, b in zip(f, h))
    path.write_text(f"# synthetic hub receptance, frequency in Hz\n{header}\n{rows}\n")
    return path


@pytest.fixture
def frf_csv(tmp_path):
    h = frf(TWO, F_HZ, NOISE, np.random.default_rng(SEED))
    return _write(tmp_path / "frf.csv", F_HZ, h), h


def test_cli_text_json_and_toml(frf_csv, capsys):
    p, h = frf_csv
    ref = fit_of(h)
    assert coleman.cli.app.main(["identify", "modal", str(p), "--unit", "Hz"]) == 0
    out = capsys.readouterr().out
    assert "Hub frequency response" in out and out.count("95% interval") == 8
    assert f"{ref.frequency[0] / TWO_PI:.6g} Hz" in out and f"{ref.modal_mass[1]:.6g} kg" in out
    assert "frequencies read in Hz" in out and "modes: 2" in out

    assert coleman.cli.app.main(["identify", "modal", str(p), "--unit", "hz", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["method"] == "modal" and d["response"] == "receptance" and len(d["modes"]) == 2
    m0 = d["modes"][0]
    assert m0["frequency"]["hz"] == pytest.approx(ref.frequency[0] / TWO_PI, rel=1e-8)
    assert m0["frequency"]["rad_s"] == pytest.approx(ref.frequency[0], rel=1e-8)
    assert [c["hz"] for c in m0["frequency_ci"]] == pytest.approx(list(ref.frequency_ci[0] / TWO_PI), rel=1e-8)
    assert m0["modal_mass_ci"] == pytest.approx(list(ref.modal_mass_ci[0]), rel=1e-8)
    assert d["modes"][1]["damping_ratio"] == pytest.approx(ref.damping_ratio[1], rel=1e-8)
    assert d["units"]["modal_mass"] == "kg" and d["units"]["response"] == "m/N" and d["confidence"] == 0.95

    assert coleman.cli.app.main(["identify", "modal", str(p), "--unit", "Hz", "--toml"]) == 0
    text = capsys.readouterr().out
    doc = tomllib.loads(text)
    modes = doc["airframe_mode"]
    assert len(modes) == 2 and all(set(m) == {"frequency", "modal_mass", "damping_ratio", "hub_x"} for m in modes)
    for j, m in enumerate(modes):
        assert parse_quantity("frequency", m["frequency"], "angular_speed") == pytest.approx(ref.frequency[j],
                                                                                              rel=1e-6)
        assert m["frequency"].endswith(" Hz") and m["modal_mass"].endswith(" kg")
        assert parse_quantity("modal_mass", m["modal_mass"], "mass") == pytest.approx(ref.modal_mass[j], rel=1e-6)
        assert m["damping_ratio"] == pytest.approx(ref.damping_ratio[j], rel=1e-6) and m["hub_x"] == 1.0
    assert "direction is the measurement's" in text and "blades on" in text and "docs/file_formats.md" in text


def test_cli_response_and_residuals(tmp_path, capsys):
    w = TWO_PI * F_HZ
    acc = frf(TWO, F_HZ) * (1j * w) ** 2
    p = _write(tmp_path / "acc.csv", F_HZ, acc)
    assert _main(["identify", "modal", str(p), "--unit", "Hz", "--response", "accelerance", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["response"] == "accelerance" and d["units"]["response"] == "m/(N s^2)"
    assert [m["modal_mass"] for m in d["modes"]] == pytest.approx([2500.0, 1800.0], rel=1e-8)
    assert d["residual_terms"] is None
    assert _main(["identify", "modal", str(p), "--unit", "Hz", "--response", "accelerance", "--residuals"]) == 0
    out = capsys.readouterr().out
    assert "+ R_u - R_l/w^2" in out and "residual terms: R_u = " in out and "response: accelerance [m/(N s^2)]" in out


def test_cli_plot(frf_csv, tmp_path, capsys):
    out = tmp_path / "bode.png"
    assert _main(["identify", "modal", str(frf_csv[0]), "--unit", "Hz", "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and not list(tmp_path.glob(".*.tmp"))
    capsys.readouterr()
    from matplotlib.figure import Figure

    fig = Figure()
    axes = fig.subplots(2, 1, sharex=True)
    arts = fit_of(frf_csv[1]).plot(ax=axes)
    assert len(arts) == 4 + 2 * 2
    assert axes[0].get_yscale() == "log" and "[m/N]" in axes[0].get_ylabel()
    assert axes[1].get_ylabel() == "phase [deg]" and axes[1].get_xlabel() == "frequency f [Hz]"
    # the fitted curve passes through the record (noise 2 %) and the phase axis is centred on -90 deg
    line = arts[1]
    xs, ys = line.get_data()
    assert np.all(np.diff(xs) > 0) and xs[0] == pytest.approx(F_HZ[0]) and xs[-1] == pytest.approx(F_HZ[-1])
    meas = np.interp(F_HZ, xs, ys)
    assert np.max(np.abs(np.log(meas / np.abs(frf_csv[1])))) < 0.15
    assert axes[1].get_ylim() == pytest.approx((-280.0, 100.0))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    fresh = fit_of(frf_csv[1]).plot()  # no axes: a new pyplot figure with both panels
    new = [n for n in plt.get_fignums() if n not in before]
    assert len(new) == 1 and len(plt.figure(new[0]).axes) == 2 and len(fresh) == 8
    plt.close(new[0])


@pytest.mark.parametrize("content, argv, match", [
    ("frequency,magnitude\n1,2\n", [], r"bad\.csv line 1: header has no column 'phase'"),
    ("frequency,magnitude,phase\n" + "".join(f"{i},1e-5,-90\n" for i in range(0, 20)), [],
     r"bad\.csv: frequency = 0\.0: frequencies must be > 0"),
    ("frequency,magnitude,phase\n1,nan,-90\n", [],
     r"bad\.csv line 2: 'nan' is not a finite number \(column magnitude\)"),
    ("{two}", ["--modes", "3"], r"bad\.csv: modes = 3: only 2 resonance peak"),
    ("{coarse}", [], r"bad\.csv: frequency = .*half-power band.*need at least 3"),
    ("{two}", ["--plot", "{dir}/bode.jpg"], r"plot = .*must end in \.png"),
])
def test_cli_bad_input_is_one_line_exit_2(tmp_path, capsys, content, argv, match):
    two = _write(tmp_path / "two.csv", F_HZ, frf(TWO, F_HZ)).read_text()
    coarse = np.arange(0.5, 10.0, 0.1)
    coarse_text = _write(tmp_path / "coarse.csv", coarse, frf(ONE, coarse)).read_text()
    bad = tmp_path / "bad.csv"
    bad.write_text({"{two}": two, "{coarse}": coarse_text}.get(content, content))
    argv = ["identify", "modal", str(bad), "--unit", "Hz"] + [a.format(dir=tmp_path) for a in argv]
    assert _main(argv) == 2
    cap = capsys.readouterr()
    assert cap.out == "" and len(cap.err.strip().splitlines()) == 1
    assert cap.err.startswith("coleman identify: error: ") and re.search(match, cap.err), cap.err


@pytest.mark.parametrize("argv, match", [
    (["identify", "modal", "f.csv", "--modes", "0"], "modes = '0'"),
    (["identify", "modal", "f.csv", "--response", "compliance"], "invalid choice"),
    (["identify", "modal", "f.csv", "--json", "--toml"], "not allowed with"),
    (["identify", "modal", "f.csv", "--confidence", "1"], "confidence = '1': must satisfy 0 < confidence < 1"),
])
def test_cli_usage_errors_exit_2(capsys, argv, match):
    with pytest.raises(SystemExit) as e:
        _parser().parse_args(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and match in err, err


# ------------------------------------------------------------------ the example file

EXAMPLE_MODES = THREE
EXAMPLE_NOISE = 0.01
EXAMPLE_SEED = 14


def example_rows() -> str:
    """The text of coleman/examples/hub_frf.csv: :data:`EXAMPLE_MODES`, 1% relative noise, seed 14."""
    h = frf(EXAMPLE_MODES, F_HZ, EXAMPLE_NOISE, np.random.default_rng(EXAMPLE_SEED))
    modes = "; ".join(f"{f:g} Hz, {m:g} kg, zeta {z:g}" for f, m, z in EXAMPLE_MODES)
    head = ("# Shake test at the hub (issue 14), generated: receptance x/F [m/N] of three airframe modes,\n"
            f"# {modes};\n"
            "# hub participation 1, times exp(0.01 (N(0,1) + i N(0,1))) noise, numpy default_rng(14).\n"
            "# Frequency in Hz, magnitude in m/N, phase in deg (displacement lags force).\n"
            "# Written by tests/identify/test_modal_fit.py.  Fit: coleman identify modal examples/hub_frf.csv "
            "--unit Hz\n")
    rows = "".join(f"{f:.2f},{abs(v):.6e},{math.degrees(np.angle(v)):.4f}\n" for f, v in zip(F_HZ, h))
    return head + "frequency,magnitude,phase\n" + rows


def test_example_file_is_what_its_generator_writes():
    assert EXAMPLE.read_text() == example_rows(), "run python tests/identify/test_modal_fit.py to rewrite it"


def test_example_file_gives_its_modes(capsys):
    assert coleman.cli.app.main(["identify", "modal", str(EXAMPLE), "--unit", "Hz", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["modes"]) == 3
    for m, (fj, mj, zj) in zip(d["modes"], EXAMPLE_MODES):
        assert m["frequency"]["hz"] == pytest.approx(fj, rel=1e-3)
        assert m["modal_mass"] == pytest.approx(mj, rel=0.02) and m["damping_ratio"] == pytest.approx(zj, rel=0.03)
        # each interval holds the truth (seeded: a fixed outcome)
        lo, hi = (c["hz"] for c in m["frequency_ci"])
        assert lo <= fj <= hi
        assert m["modal_mass_ci"][0] <= mj <= m["modal_mass_ci"][1]
        assert m["damping_ratio_ci"][0] <= zj <= m["damping_ratio_ci"][1]
    assert d["relative_noise"] == pytest.approx(EXAMPLE_NOISE, rel=0.05)


if __name__ == "__main__":
    EXAMPLE.write_text(example_rows())
    print(f"wrote {EXAMPLE}")


def test_printed_tables_feed_a_rotor_file(tmp_path):
    """``--toml`` output pasted under a rotor file's blade keys is read by the airframe-mode reader."""
    import subprocess

    from coleman.io.rotor_file import loads_rotor

    csv = Path(__file__).resolve().parents[2] / "coleman" / "examples" / "hub_frf.csv"
    out = subprocess.run([sys.executable, "-m", "coleman.cli", "identify", "modal", str(csv), "--unit", "Hz",
                          "--toml"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    blades = ('blades = 4\nblade_mass = "40 kg"\nhinge_offset = "0.3 m"\nblade_cg_offset = "2.5 m"\n'
              'blade_radius_of_gyration = "1.6 m"\nlag_damper = "3000 N*m*s/rad"\n')
    cfg = loads_rotor(blades + out.stdout, airframe=True)
    freqs = sorted(m.frequency / (2 * np.pi) for m in cfg.airframe.modes)
    assert freqs == pytest.approx([2.0, 4.6, 7.3], rel=1e-3)
    assert all(m.hub_x == 1.0 for m in cfg.airframe.modes)
