"""Design queries (report p. 29), minimum damping, sensitivities and the A1 >= 1 requirement."""

import dataclasses
import json
import math

import numpy as np
import pytest

import coleman as cm
from coleman import Rotor
from coleman.core.analysis import critical_speeds
from coleman.design.queries import (
    damping_tradeoff,
    feasible_region,
    keep_out,
    margin,
    min_damping,
    self_excitation_possible,
)
from coleman.models import worked_example
from coleman.design.sensitivity import sensitivities


def test_worked_example_keep_out_A2_edges_are_critical_speeds_at_the_range_end():
    """Acceptance: A1 = 0.07, A3 = 0.1, s = 1, operating range up to omega = 1.1: at each interval
    edge the core analysis has a critical speed exactly at the range boundary (1e-8).

    The shaft-critical speed of n >= 3 blades lies below omega = 1 for every nu^2 > 0
    (eq. 39), so over [0, 1.1] only the self-excited range can be kept out; over
    [0.95, 1.1] both must be.
    """
    for rng, sc in (((0.0, 1.1), False), ((0.95, 1.1), True)):
        res = keep_out(worked_example(), "A2", (0.0, 2.0), rng, shaft_critical=sc)
        assert res.intervals, rng
        edges = [(i.lo, e) for i in res.intervals for e in ("lo",) if i.lo_edge] + \
                [(i.hi, e) for i in res.intervals for e in ("hi",) if i.hi_edge]
        assert edges
        for value, _ in edges:
            shaft, ranges = critical_speeds(worked_example(A2=value), 3.0)
            speeds = (shaft if sc else []) + [b.omega for r in ranges for b in (r.start, r.end) if b is not None]
            assert min(min(abs(w - rng[0]), abs(w - rng[1])) for w in speeds) <= 1e-8, (rng, value, speeds)
        for i in res.intervals:
            assert i.margin > 0 and margin(worked_example(A2=0.5 * (i.lo + i.hi)), rng, shaft_critical=sc) > 0


def test_keep_out_infeasible_outside_intervals():
    res = keep_out(worked_example(), "A2", (0.0, 2.0), (0.95, 1.1))
    inside = lambda v: any(i.lo < v < i.hi for i in res.intervals)  # noqa: E731
    for v in np.linspace(0.01, 1.99, 23):
        assert inside(v) == (margin(worked_example(A2=v), (0.95, 1.1)) > 0), v


def test_keep_out_physical_pylon_stiffness():
    """Free parameter a physical field (pylon stiffness, i.e. w_r) with a range in rad/s."""
    from coleman.io.rotor_file import loads_rotor, dumps_example

    rotor = loads_rotor(dumps_example()).rotor
    lo, hi = 0.5 * rotor.reference_frequency, 1.6 * rotor.reference_frequency
    res = keep_out(rotor, "stiffness_x", (2e5, 2e6), (lo, hi), samples=21, shaft_critical=False)
    d = res.to_dict()
    assert d["parameter"] == "stiffness_x"
    json.dumps(d, allow_nan=False)
    assert res.intervals
    # the answer itself: inside every piece the rotor's margin (rad/s) is positive; at every root-found
    # edge a self-excited range starts or ends on the operating range's boundary (to Brent's 1e-12
    # relative in the stiffness, i.e. well below 1e-6 rad/s in the speed)
    for i in res.intervals:
        mid = dataclasses.replace(rotor, stiffness_x=0.5 * (i.lo + i.hi))
        assert margin(mid.to_rotor(), (lo, hi), physical=True, shaft_critical=False) > 0
        for value, is_edge in ((i.lo, i.lo_edge), (i.hi, i.hi_edge)):
            if not is_edge:
                continue
            nd = dataclasses.replace(rotor, stiffness_x=value).to_rotor()
            _, ranges = critical_speeds(nd, 1.5 * hi / nd.w_r)
            speeds = [b.omega * nd.w_r for r in ranges for b in (r.start, r.end) if b is not None]
            assert min(min(abs(w - lo), abs(w - hi)) for w in speeds) <= 1e-6, (value, speeds, lo, hi)
    # and outside the pieces (on the scan) the margin is not positive
    for v, m in zip(res.values, res.margins):
        if not any(i.lo <= v <= i.hi for i in res.intervals):
            assert m <= 0, (v, m)


def test_keep_out_rejects_bad_arguments():
    with pytest.raises(cm.ParameterError, match="parameter"):
        keep_out(worked_example(), "nope", (0, 1), (0, 1))
    with pytest.raises(cm.ParameterError, match="bounds"):
        keep_out(worked_example(), "A2", (1, 0), (0, 1))
    with pytest.raises(cm.ParameterError, match="operating_range"):
        keep_out(worked_example(), "A2", (0, 1), (2, 1))


def test_feasible_region_rows_are_exact_keep_out_queries():
    reg = feasible_region(worked_example(), "A1", [0.05, 0.1, 0.2], "A2", (0.0, 2.0), (0.0, 1.1), samples=21,
                          shaft_critical=False)
    assert len(reg.rows) == 3
    assert all(r.intervals for r in reg.rows)
    json.dumps(reg.to_dict(), allow_nan=False)
    # each row is the same answer as a separate keep_out with the first parameter fixed (exactly)
    for v, row in zip([0.05, 0.1, 0.2], reg.rows, strict=True):
        alone = keep_out(worked_example(A1=v), "A2", (0.0, 2.0), (0.0, 1.1), samples=21, shaft_critical=False)
        assert [(i.lo, i.hi, i.lo_edge, i.hi_edge) for i in row.intervals] == \
            [(i.lo, i.hi, i.lo_edge, i.hi_edge) for i in alone.intervals], v


@pytest.mark.parametrize("free,rotor", [
    ("lag", worked_example(lambda_x=0.3, lambda_y=0.3)),
    ("pylon", worked_example(lambda_beta=0.4)),
    ("lag", worked_example(s=math.inf, lambda_x=0.3)),
])
def test_min_damping_is_the_stability_threshold(free, rotor):
    """Acceptance: at 0.99 times the result an unstable range remains, at 1.01 times none."""
    rng = (0.0, 2.5)
    res = min_damping(rotor, free, rng)
    assert math.isfinite(res.value) and res.value > 0
    key = "lambda_beta" if free == "lag" else "lambda_x"

    def at(f):
        ch = {key: f * res.value}
        if free == "pylon":
            ch["lambda_y"] = f * res.value * (rotor.lambda_y / rotor.lambda_x if rotor.lambda_x else 1.0)
        return cm.stability(rotor.replace(**ch), omega_max=rng[1], points=801)

    assert not at(0.99).stable
    assert at(1.01).stable


def test_deutsch_and_report_criteria_approach_exact_for_light_coupling():
    """For light damping and weak coupling the coalescence criteria converge to the exact answer."""
    rotor = worked_example(A3=0.01, lambda_x=0.1, lambda_y=0.1)
    res = min_damping(rotor, "lag", (0.0, 3.0))
    assert res.deutsch == pytest.approx(res.value, rel=0.05)
    assert res.approximate == pytest.approx(res.value, rel=0.05)


def test_tradeoff_curve_decreases_with_pylon_damping():
    t = damping_tradeoff(worked_example(), [0.2, 0.3, 0.5], (0.0, 2.5))
    lag = t["lambda_beta"]
    assert all(math.isfinite(v) for v in lag) and lag[0] > lag[1] > lag[2]


@pytest.mark.parametrize("rotor", [
    worked_example(),
    worked_example(lambda_x=0.02, lambda_y=0.02, lambda_beta=0.04),
    worked_example(s=2.0, mu=1.2, lambda_x=0.02, lambda_y=0.01, lambda_beta=0.03),
], ids=["undamped", "damped-isotropic", "damped-anisotropic"])
def test_sensitivities_match_finite_differences(rotor):
    res = cm.stability(rotor)
    sens = sensitivities(res, operating_range=(0.0, 1.1))

    def speeds(r):
        out = cm.stability(r)
        return out.shaft_critical + [b.omega for g in out.unstable_ranges for b in (g.start, g.end) if b]

    assert len(sens) == len(speeds(rotor)) >= 3

    for p in sens[1].derivatives:
        v = getattr(rotor, p)
        if p.startswith("lambda") and v == 0:
            continue  # one-sided at zero damping; the derivative there is not smooth
        h = 1e-6 * max(1.0, abs(v))
        both = ("lambda_x", "lambda_y") if rotor.isotropic and p == "lambda_x" else (p,)  # common pylon damping
        up = speeds(rotor.replace(**{q: v + h for q in both}))
        dn = speeds(rotor.replace(**{q: v - h for q in both}))
        for s_, a, b in zip(sens, up, dn):
            fd = (a - b) / (2 * h)
            assert s_.derivatives[p] == pytest.approx(fd, rel=1e-4, abs=1e-6), (p, s_.kind, s_.derivatives[p], fd)
    if rotor.isotropic:
        assert sens[0].margin < 0 < sens[1].margin     # shaft critical inside [0, 1.1], range starts above


@pytest.mark.parametrize("s", [1.0, math.inf, 0.0])
def test_A1_at_least_one_eliminates_self_excitation(s):
    """Report p. 29: A1 >= 1 removes the self-excited instability; A1 just below 1 does not."""
    from coleman.theory.charts import stability_chart

    for A1, A2, A3 in ((1.0, 0.0, 0.3), (1.0, 0.5, 0.1), (1.5, 0.2, 0.2)):
        assert not self_excitation_possible(A1, A2)
        _, ranges = critical_speeds(Rotor(A1=A1, A2=A2, A3=A3, s=s), 30.0, points=3001)
        assert not ranges, (A1, A2, A3, s)
    assert self_excitation_possible(0.9)
    _, ranges = critical_speeds(Rotor(A1=0.9, A2=0.0, A3=0.2, s=s), 30.0, points=3001)
    assert ranges
    # across the chart: every self-excited boundary point lies below nu^2 = omega^2, the A1 = 1 line
    chart = stability_chart(s, x_max=5.0, y_max=2.5)
    for c in chart.curves:
        if c.kind == "self-excited":
            for seg in c.segments:
                assert np.all(seg[2] < seg[1] + 1e-12)


def test_cli_design_keep_out_and_min_damping(capsys):
    from coleman.cli.app import main

    assert main(["design", "keep-out", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--parameter", "A2",
                 "--bounds", "0", "2", "--range", "0", "1.1", "--ignore-shaft-critical", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["feasible"][0]["lo"] == pytest.approx(0.10986035798, rel=1e-9)
    assert main(["design", "min-damping", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--lambda-x", "0.3",
                 "--lambda-y", "0.3", "--range", "0", "2.5", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["value"] > 0 and d["deutsch_criterion"] > 0
    assert main(["design", "keep-out", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--parameter", "Z",
                 "--bounds", "0", "2", "--range", "0", "1.1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "parameter" in err[0]


def test_cli_design_json_vocabulary(capsys):
    """Physical values carry their unit; operating ranges are speed points (CHANGELOG, output vocabulary)."""
    from coleman.cli.app import main

    assert main(["design", "keep-out", "coleman/examples/rotor.toml", "--parameter", "lag_spring", "--bounds", "0",
                 "2e5", "--range", "0 rpm", "300 rpm", "--ignore-shaft-critical", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["bounds"] == [{"value": 0.0, "unit": "N*m/rad"}, {"value": 2e5, "unit": "N*m/rad"}]
    assert [p["rpm"] for p in d["operating_range"]] == pytest.approx([0.0, 300.0], abs=1e-9)
    assert d["operating_range"][1]["rad_s"] == pytest.approx(300 * 2 * np.pi / 60, rel=1e-12)
    i = d["feasible"][0]
    assert i["lo"]["unit"] == i["hi"]["unit"] == i["best"]["unit"] == "N*m/rad" and i["margin"]["unit"] == "rad/s"
    assert main(["design", "min-damping", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--lambda-x", "0.3",
                 "--lambda-y", "0.3", "--range", "0", "2.5", "--wr", "155 cpm", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["deutsch_note"] is None and d["physical"] is None
    assert d["operating_range"][1]["omega"] == 2.5 and d["operating_range"][1]["rpm"] == pytest.approx(2.5 * 155)
    assert main(["design", "min-damping", "--A1", "0.07", "--A2", "0.22", "--A3", "0.1", "--range", "0", "2.5",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["deutsch_criterion"] is None and "lambda_x" in d["deutsch_note"]
