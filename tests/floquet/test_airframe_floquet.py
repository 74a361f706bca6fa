"""Individual blades on airframe modes (docs/airframe_modes.md, "The individual-blade model").

Checks, each against something the modal Floquet model did not produce:

* equal blades: the Floquet growth rates equal the roots of the airframe-mode determinant
  (:class:`coleman.core.airframe.ModalPolynomial`, derived with Coleman's complex variable)
  plus the decoupled collective/differential lag modes written here by hand
  (``I s^2 + B_beta s + K_beta + m_b a b omega^2 = 0``), three modes with a roll mode, n = 3, 4, 5;
* two modes ``hub_x = 1`` and ``hub_y = 1`` are the pylon: the exponents equal those of
  :class:`~coleman.floquet.BladedRotor`, also with one lag damper or one inter-blade damper
  inoperative;
* the independent reference model ``tests/reference/airframe_model.py`` (hand-written fixed-frame
  matrices, DOP853 monodromy, imports nothing from ``coleman``), with one damper inoperative;
* the rotor file and ``coleman floquet --json`` give what the Python API gives; bad input
  is refused with one line naming the field.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cli.test_cli import _assert_one_line_error, _main, _ok_json  # tests/ is on sys.path (conftest)
from coleman.core.airframe import ModalPolynomial
from coleman.errors import ConfigError, ParameterError
from coleman.floquet import Blade, BladedRotor, ModalBladedRotor, floquet_exponents, floquet_sweep, simulate
from coleman.io.rotor_file import load_rotor, loads_rotor
from coleman.models import example_file
from coleman.rotor.airframe import AirframeMode, AirframeRotor
from coleman.rotor.physical import PhysicalRotor
from reference import airframe_model as ref

BLADES = dict(blade_mass=40.0, hinge_offset=0.3, blade_cg_offset=2.5, blade_radius_of_gyration=1.6)


def _three_modes(n=4, shaft=0.0, lag_damper=900.0):
    """Three airframe modes (a roll mode among them) under ``n`` equal blades (as tests/core/test_airframe.py)."""
    modes = (AirframeMode(12.0, 2600.0, damping_ratio=0.03, hub_x=1.0, hub_y=0.15),
             AirframeMode(14.5, 3.1e4, damping_ratio=0.03, hub_roll=0.9, hub_height=1.8),
             AirframeMode(19.0, 1900.0, damping_ratio=0.03, hub_x=-0.4, hub_y=0.7))
    return AirframeRotor(blades=n, **BLADES, lag_spring=2.0e4, lag_damper=lag_damper, shaft_damping=shaft,
                         modes=modes)


def _decoupled_lag_roots(ar: AirframeRotor, omega: float) -> np.ndarray:
    """Exponents of the lag harmonics that do not move the hub (m != +-1 mod n): ``n - 2`` oscillators."""
    inertia = ar.inertia
    k = ar.lag_spring + ar.blade_mass * ar.hinge_offset * ar.blade_cg_offset * omega**2
    roots = np.roots([inertia, ar.lag_damper, k])
    return np.concatenate([roots] * (ar.blades - 2))


@pytest.mark.parametrize("n, shaft", [(3, 0.0), (4, 0.0), (5, 150.0)])
def test_equal_blades_reproduce_the_airframe_determinant(n, shaft):
    ar = _three_modes(n, shaft)
    rot = ar.to_rotor()
    poly = ModalPolynomial(rot)
    model = ModalBladedRotor.from_airframe(ar)
    assert model.reference_frequency == pytest.approx(ar.reference_frequency, rel=1e-15)
    wr = rot.w_r
    worst = 0.0
    for speed in (0.4, 1.1, 1.7, 2.6):
        omega = speed * wr
        det = -np.asarray(poly.roots([speed])[0]).imag * wr            # growth -Im w, 1/s
        lag = _decoupled_lag_roots(ar, omega).real
        expected = np.sort(np.concatenate([det, lag]))
        got = np.sort(floquet_exponents(model, omega).growth_rates)
        assert got.shape == expected.shape == (2 * model.dof,)
        worst = max(worst, float(np.max(np.abs(got - expected))) / wr)
        assert got == pytest.approx(expected, abs=1e-9 * wr), (speed, got - expected)
    assert worst < 1e-9


def _pylon_pair(n=4, interblade=0.0):
    """The README's pylon rotor and the same airframe as two modes, hub_x = 1 and hub_y = 1."""
    pr = PhysicalRotor(blades=n, **BLADES, lag_damper=100.0, pylon_mass_x=2500.0, pylon_mass_y=3500.0,
                       stiffness_x=420e3, stiffness_y=900e3, damping_x=1e3, damping_y=1.2e3, shaft_damping=60.0,
                       interblade_damper=interblade)
    modes = (AirframeMode(math.sqrt(420e3 / 2500.0), 2500.0, damping=1e3, hub_x=1.0),
             AirframeMode(math.sqrt(900e3 / 3500.0), 3500.0, damping=1.2e3, hub_y=1.0))
    ar = AirframeRotor(blades=n, **BLADES, lag_damper=100.0, shaft_damping=60.0, modes=modes)
    pylon = BladedRotor.from_physical(pr)
    modal = ModalBladedRotor.from_airframe(ar)
    if interblade:
        modal = ModalBladedRotor(modal.blades, modal.modes, modal.shaft_damping,
                                 interblade_dampers=pylon.interblade_dampers)
    return pylon, modal


@pytest.mark.parametrize("case", ["equal", "one lag damper inoperative", "one inter-blade damper inoperative",
                                  "three blades, one moved"])
def test_two_modes_are_the_pylon(case):
    if case == "one inter-blade damper inoperative":
        pylon, modal = _pylon_pair(5, interblade=700.0)
        c = (0.0,) + pylon.interblade_dampers[1:]
        pylon = BladedRotor(pylon.blades, pylon.pylon_mass_x, pylon.stiffness_x, pylon.pylon_mass_y,
                            pylon.stiffness_y, pylon.damping_x, pylon.damping_y, pylon.shaft_damping,
                            interblade_dampers=c)
        modal = ModalBladedRotor(modal.blades, modal.modes, modal.shaft_damping, interblade_dampers=c)
    elif case == "three blades, one moved":
        pylon, modal = _pylon_pair(3)
        pylon, modal = (r.with_blade(1, azimuth=1.9, lag_spring=5e3) for r in (pylon, modal))
    else:
        pylon, modal = _pylon_pair()
        if case != "equal":
            pylon, modal = pylon.with_blade(0, lag_damper=0.0), modal.with_blade(0, lag_damper=0.0)
    assert modal.reference_frequency == pytest.approx(pylon.reference_frequency, rel=1e-14)
    np.testing.assert_allclose(modal.mean_mass(), np.diag([pylon.total_mass_x, pylon.total_mass_y,
                                                           *(b.inertia for b in pylon.blades)]), rtol=1e-15)
    wr = pylon.reference_frequency
    for speed in (0.5, 1.0, 1.6):
        a = floquet_exponents(pylon, speed * wr)
        b = floquet_exponents(modal, speed * wr)
        assert b.method == "monodromy"
        assert np.max(np.abs(a.exponents - b.exponents)) < 1e-10 * wr, (speed, a.exponents - b.exponents)
        np.testing.assert_array_equal(a.harmonic, b.harmonic)


def test_hill_method_agrees_with_the_monodromy_matrix():
    modal = ModalBladedRotor.from_airframe(_three_modes(4)).with_blade(2, lag_damper=0.0)
    omega = 1.3 * modal.reference_frequency
    a = floquet_exponents(modal, omega, "monodromy")
    b = floquet_exponents(modal, omega, "hill")
    assert np.max(np.abs(a.exponents - b.exponents)) < 1e-8 * modal.reference_frequency


def _reference_kwargs(ar: AirframeRotor, B_beta, C1=0.0) -> dict:
    modes = [(m.modal_mass, m.stiffness, m.damping_coefficient,
              ref.mode_shape(m.hub_x, m.hub_y, m.hub_roll, m.hub_pitch, m.hub_height or 0.0)) for m in ar.modes]
    return dict(n=ar.blades, m_b=ar.blade_mass, a=ar.hinge_offset, b=ar.blade_cg_offset,
                r=ar.blade_radius_of_gyration, K_beta=ar.lag_spring, B_beta=np.asarray(B_beta, float),
                B_a=ar.shaft_damping, C1=np.asarray(C1, float), modes=modes)


@pytest.mark.parametrize("n, which", [(4, "lag damper"), (5, "inter-blade damper")])
def test_one_damper_inoperative_against_the_independent_reference_model(n, which):
    ar = _three_modes(n, shaft=80.0)
    model = ModalBladedRotor.from_airframe(ar)
    b_beta, c1 = [ar.lag_damper] * n, 0.0
    if which == "lag damper":
        b_beta[1] = 0.0
        model = model.with_blade(1, lag_damper=0.0)
    else:
        c1 = [600.0] * n
        c1[0] = 0.0
        model = ModalBladedRotor(model.blades, model.modes, model.shaft_damping, interblade_dampers=tuple(c1))
    kw = _reference_kwargs(ar, b_beta, c1)
    wr = model.reference_frequency
    worst = []
    for speed in (0.9, 1.85, 2.6):      # stable; (n = 4) unstable only with the damper inoperative; unstable
        g_ref = ref.floquet_growth(speed * wr, **kw)
        g_pkg = np.sort(floquet_exponents(model, speed * wr).growth_rates)[::-1]
        assert g_pkg[0] == pytest.approx(g_ref[0], abs=1e-10 * wr), (speed, g_pkg[0], g_ref[0])
        assert g_pkg == pytest.approx(g_ref, abs=1e-10 * wr)
        worst.append(g_ref[0])
    assert worst[0] < 0 < worst[2], worst   # the comparison covers stable and unstable states
    if which == "lag damper":               # with all dampers working 1.85 w_r is stable
        assert worst[1] > 0.1 and floquet_exponents(ModalBladedRotor.from_airframe(ar), 1.85 * wr).max_growth < 0


def test_one_damper_inoperative_differs_from_equal_blades():
    """The asymmetric case is not the symmetric one, so the checks above would catch a dropped override."""
    ar = _three_modes(4)
    equal = ModalBladedRotor.from_airframe(ar)
    broken = equal.with_blade(0, lag_damper=0.0)
    omega = 1.45 * equal.reference_frequency
    assert abs(floquet_exponents(broken, omega).max_growth - floquet_exponents(equal, omega).max_growth) > 1e-2


def test_a_mode_that_does_not_move_the_hub_is_uncoupled():
    ar = _three_modes(4)
    modal = ModalBladedRotor.from_airframe(ar).with_blade(0, lag_damper=0.0)
    still = AirframeMode(30.0, 500.0, damping_ratio=0.05, hub_x=0.0)
    more = ModalBladedRotor(modal.blades, modal.modes + (still,), modal.shaft_damping)
    omega = 1.2 * modal.reference_frequency
    a = floquet_exponents(modal, omega).growth_rates
    b = floquet_exponents(more, omega).growth_rates
    own = np.roots([500.0, 2 * 0.05 * 500.0 * 30.0, 500.0 * 900.0]).real
    np.testing.assert_allclose(np.sort(b), np.sort(np.concatenate([a, own])), atol=1e-9 * modal.reference_frequency)


def test_bad_arguments_name_the_parameter():
    ar = _three_modes(4)
    modal = ModalBladedRotor.from_airframe(ar)
    with pytest.raises(ParameterError, match="^rotor = "):
        ModalBladedRotor.from_airframe(PhysicalRotor(blades=4, **BLADES, pylon_mass_x=1.0, stiffness_x=1.0))
    with pytest.raises(ParameterError, match="^modes = "):
        ModalBladedRotor(modal.blades, ())
    with pytest.raises(ParameterError, match=r"^hub_x = .*no airframe mode moves the hub"):
        ModalBladedRotor(modal.blades, (AirframeMode(3.0, 1.0),))
    with pytest.raises(ParameterError, match="^blades = "):
        ModalBladedRotor((), ar.modes)
    with pytest.raises(ParameterError, match="^shaft_damping = "):
        ModalBladedRotor(modal.blades, ar.modes, -1.0)
    with pytest.raises(ParameterError, match="^interblade_dampers = "):
        ModalBladedRotor(modal.blades, ar.modes, interblade_dampers=(1.0, 2.0))
    with pytest.raises(ParameterError, match="^index = "):
        modal.with_blade(4, lag_damper=0.0)
    with pytest.raises(ParameterError, match="^method = 'rotating'"):
        floquet_exponents(modal, 10.0, "rotating")
    with pytest.raises(ParameterError, match="^rotor = "):
        simulate(modal, 10.0, 1.0)


def test_to_dict_rebuilds_the_rotor():
    modal = ModalBladedRotor.from_airframe(_three_modes(5)).with_blade(3, lag_damper=0.0)
    d = json.loads(json.dumps(modal.to_dict()))
    again = ModalBladedRotor(blades=[Blade(**b) for b in d["blades"]], modes=[AirframeMode(**m) for m in d["modes"]],
                             shaft_damping=d["shaft_damping"], interblade_dampers=d["interblade_dampers"],
                             interblade2_dampers=d["interblade2_dampers"])
    assert again == modal


# ------------------------------------------------------------------ rotor files and the command line
EXAMPLE = "helicopter_modes_one_damper_inoperative"


def test_example_file_is_the_python_rotor():
    cfg = load_rotor(example_file(EXAMPLE), per_blade=True, airframe=True)
    equal = load_rotor(example_file("helicopter_modes"), airframe=True)
    assert cfg.airframe == equal.airframe
    assert cfg.blade_overrides == ({"index": 0, "lag_damper": 0.0},)
    got = cfg.bladed_rotor()
    assert isinstance(got, ModalBladedRotor)
    assert got == ModalBladedRotor.from_airframe(equal.airframe).with_blade(0, lag_damper=0.0)
    assert equal.bladed_rotor() == ModalBladedRotor.from_airframe(equal.airframe)


def test_cli_floquet_json_equals_the_python_api(capsys):
    proc = _main(["floquet", "--example", EXAMPLE, "--json", "--points", "25", "--rpm-min", "100",
                  "--rpm-max", "220", "--no-progress"], capsys)
    d = _ok_json(proc)
    cfg = load_rotor(example_file(EXAMPLE), per_blade=True, airframe=True)
    rotor = cfg.bladed_rotor()
    rpm = 2 * math.pi / 60
    sweep = floquet_sweep(rotor, np.linspace(100 * rpm, 220 * rpm, 25))
    assert d["blades"] == 4 and d["airframe_modes"] == 3
    assert d["overrides"] == [{"index": 0, "lag_damper": 0.0}]
    assert d["floquet"]["max_growth"] == sweep.to_dict()["max_growth"]
    assert d["unstable_ranges"] == sweep.to_dict()["unstable_ranges"]
    assert d["unstable_ranges"], "the example has a self-excited range between 100 and 220 rpm"
    assert d["mean_damper_estimate"] is not None   # equal blades with the mean damper, on the airframe modes
    assert d["stable"] is False


def _example_text() -> str:
    return example_file(EXAMPLE).read_text()


@pytest.mark.parametrize("old, new, pattern", [
    ("index = 0", "index = 4", r"index = 4: must be an integer 0 \.\. 3"),
    ("lag_damper = 0 ", 'lag_damper = "-3 N*m*s/rad" ', r"blade\[0\]\.lag_damper = "),
    ("lag_damper = 0 ", 'blade_inertia = "10 kg*m^2" ', r"blade\[0\]\.blade_inertia = "),
    ("lag_damper = 0 ", "lag_dampr = 0 ", r"unknown key 'lag_dampr' \(did you mean 'lag_damper'\?\)"),
])
def test_bad_overrides_next_to_airframe_modes_give_one_line(tmp_path, capsys, old, new, pattern):
    text = _example_text()
    assert old in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new))
    line = _assert_one_line_error(_main(["floquet", str(path), "--json"], capsys))
    assert "bad.toml" in line
    assert __import__("re").search(pattern, line), line


def test_stability_and_simulate_refuse_overrides_on_airframe_modes(capsys):
    line = _assert_one_line_error(_main(["stability", "--example", EXAMPLE], capsys))
    assert "[[blade]]" in line and "coleman floquet" in line
    line = _assert_one_line_error(_main(["simulate", "--example", EXAMPLE, "--rpm", "200", "--duration", "1 rev",
                                         "--out", "unused"], capsys))
    assert "airframe_mode" in line
    with pytest.raises(ConfigError, match=r"\[\[blade\]\] overrides make the blades differ"):
        loads_rotor(_example_text(), airframe=True)
    line = _assert_one_line_error(_main(["floquet", "--example", EXAMPLE, "--points", "5", "--method", "rotating"],
                                        capsys))
    assert "method = 'rotating'" in line


def test_cli_floquet_on_equal_blades_finds_the_constant_coefficient_range(capsys):
    """`coleman floquet` on the equal-blade example finds the range `coleman stability` finds (the decoupled
    lag modes are damped), its ends by root-finding on the Floquet growth."""
    from coleman import stability

    d = _ok_json(_main(["floquet", "--example", "helicopter_modes", "--json", "--points", "17", "--rpm-min", "100",
                        "--rpm-max", "180", "--no-progress"], capsys))
    assert d["overrides"] == [] and d["mean_damper_estimate"] is None
    cfg = load_rotor(example_file("helicopter_modes"), airframe=True)
    rot = cfg.airframe.to_rotor()
    res = stability(rot, 180 * 2 * math.pi / 60 / rot.w_r, omega_min=100 * 2 * math.pi / 60 / rot.w_r)
    assert len(d["unstable_ranges"]) == len(res.unstable_ranges) == 1
    got, want = d["unstable_ranges"][0], res.unstable_ranges[0]
    for end in ("start", "end"):
        # the Floquet range is where the growth exceeds 1e-9 w_r, the determinant's where it exceeds 1e-11:
        # the ends differ by that over the slope of the growth, a few 1e-8 of w_r
        assert got[end]["omega"] == pytest.approx(getattr(want, end).omega, abs=5e-8)
    assert got["max_growth"] == pytest.approx(want.max_growth, rel=1e-9)
