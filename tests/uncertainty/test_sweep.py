"""Sweeps: per-chunk seeds give bit-identical Monte Carlo results serially, on a process pool and on a
dask LocalCluster; finished chunks are stored atomically and skipped on a rerun; `coleman sweep`."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import coleman.uncertainty.probability as mcm
from coleman.io.rotor_file import load_rotor
from coleman.errors import ColemanError
from coleman.uncertainty.probability import monte_carlo
from coleman.uncertainty.executors import ResultsFile, chunk_seeds, chunk_sizes, local_executor
from coleman.io.uncertainty_file import loads_uncertainty

ROOT = Path(__file__).resolve().parents[2]
CFG = load_rotor(ROOT / "coleman" / "examples" / "rotor.toml")
SPEC = loads_uncertainty('seed = 11\npoints = 21\nrange = ["100 rpm", "400 rpm"]\n[parameters]\n'
                         'lag_damper = ["0 N*m*s/rad", "4000 N*m*s/rad"]\nstiffness_x = "±15 %"\n'
                         'damping_y = { distribution = "normal", std = "20 %" }\n', CFG)


def _same(a, b):
    assert a.samples.keys() == b.samples.keys()
    for k in a.samples:
        assert np.array_equal(a.samples[k], b.samples[k], equal_nan=True), k


def test_chunking_and_seeds():
    assert chunk_sizes(0) == [] and chunk_sizes(5, 2) == [2, 2, 1]
    assert chunk_seeds(3, 2) == chunk_seeds(3, 5)[:2]
    assert chunk_seeds(3, 2) != chunk_seeds(4, 2)


def test_serial_process_pool_and_dask_cluster_are_bit_identical():
    distributed = pytest.importorskip("distributed")
    serial = monte_carlo(CFG.rotor, SPEC, 30, executor="serial", chunk_size=10)
    assert 0 < serial.unstable_count < 30
    with local_executor(2) as ex:
        pool = monte_carlo(CFG.rotor, SPEC, 30, executor=ex, chunk_size=10)
    _same(serial, pool)
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cl, \
            distributed.Client(cl) as client:
        dask = monte_carlo(CFG.rotor, SPEC, 30, executor=client.get_executor(), chunk_size=10)
    _same(serial, dask)
    # the chunk size, not the executor, defines the samples
    other = monte_carlo(CFG.rotor, SPEC, 30, executor="serial", chunk_size=15)
    assert not np.array_equal(other.samples["values"], serial.samples["values"])


def test_interrupted_run_resumes_and_skips_finished_chunks(tmp_path, monkeypatch):
    path = tmp_path / "results.npz"
    full = monte_carlo(CFG.rotor, SPEC, 25, executor="serial", chunk_size=10)
    real = mcm.evaluate_chunk
    calls = []

    def failing(*args):
        if args[-1][-1] == 1:  # chunk 1 "crashes"
            raise KeyboardInterrupt
        calls.append(args[-1][-1])
        return real(*args)

    monkeypatch.setattr(mcm, "evaluate_chunk", failing)
    with pytest.raises(KeyboardInterrupt):
        monte_carlo(CFG.rotor, SPEC, 25, executor="serial", chunk_size=10, results_file=path)
    assert calls == [0]
    store = ResultsFile(path, mcm.problem_fingerprint(CFG.rotor, SPEC, SPEC.speed_range, 21, 11, 10))
    assert sorted(store.chunks) == [0]

    def counting(*args):
        calls.append(args[-1][-1])
        return real(*args)

    monkeypatch.setattr(mcm, "evaluate_chunk", counting)
    calls.clear()
    resumed = monte_carlo(CFG.rotor, SPEC, 25, executor="serial", chunk_size=10, results_file=path)
    assert calls == [1, 2]
    _same(full, resumed)
    calls.clear()
    again = monte_carlo(CFG.rotor, SPEC, 25, executor="serial", chunk_size=10, results_file=path)
    assert calls == []
    _same(full, again)
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporaries


def test_results_file_of_another_run_is_refused(tmp_path):
    path = tmp_path / "results.npz"
    monte_carlo(CFG.rotor, SPEC, 5, executor="serial", chunk_size=5, results_file=path)
    with pytest.raises(ColemanError, match="different run"):
        monte_carlo(CFG.rotor, SPEC, 5, seed=12, executor="serial", chunk_size=5, results_file=path)
    path.write_bytes(b"not a zip")
    with pytest.raises(ColemanError, match="cannot read"):
        monte_carlo(CFG.rotor, SPEC, 5, executor="serial", chunk_size=5, results_file=path)


def _cli(*argv, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "coleman.cli", "sweep", *argv], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_cli_sweep_json_outputs_and_rerun(tmp_path):
    unc = tmp_path / "unc.toml"
    unc.write_text('seed = 3\nsamples = 12\npoints = 21\nrange = ["150 rpm", "300 rpm"]\n[parameters]\n'
                   'lag_damper = ["1000 N*m*s/rad", "4000 N*m*s/rad"]\ndamping_y = ["6 kN*s/m", "14 kN*s/m"]\n')
    out = tmp_path / "out"
    args = ("coleman/examples/rotor.toml", "--uncertainty", str(unc), "--out", str(out), "--workers", "1", "--json",
            "--no-progress")
    p = _cli(*args)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["monte_carlo"]["samples"] == 12
    wc = d["worst_case"]
    # Lag damper 1000 N m s/rad and pylon damper 6 kN s/m (both lower bounds, the least damping) leave
    # coleman/examples/rotor.toml unstable near 214 rpm (regression: growth 0.0522 1/s); the verdict must follow
    # its own numbers, whatever they are.
    assert wc["unstable"] is True
    assert wc["growth_per_s"] > wc["tolerance_nondim"] * wc["w_r"]
    assert wc["margin_per_s"] == -wc["growth_per_s"]
    assert wc["growth_nondim"] * wc["w_r"] == pytest.approx(wc["growth_per_s"], rel=1e-14)
    assert wc["speed"]["omega"] * wc["w_r"] == pytest.approx(wc["speed"]["rad_s"], rel=1e-14)
    assert 150.0 <= wc["speed"]["rpm"] <= 300.0
    assert {k: v["at_bound"] for k, v in wc["parameters"].items()} == {"lag_damper": "lo", "damping_y": "lo"}
    # no Monte-Carlo sample can be worse than the worst case
    assert d["monte_carlo"]["margin_per_s"]["min"] >= wc["margin_per_s"]
    assert json.loads((out / "summary.json").read_text()) == d
    assert {"results.npz", "histograms.png", "chart.png", "worst_case.png", "summary.json"} <= \
        {f.name for f in out.iterdir()}
    p2 = _cli(*args, "--no-worst-case", "--no-plots")
    assert p2.returncode == 0, p2.stderr
    assert json.loads(p2.stdout)["monte_carlo"] == d["monte_carlo"]


@pytest.mark.parametrize(("extra", "match"), [
    (["--uncertainty", "missing.toml", "--out", "{tmp}"], "cannot read uncertainty file"),
    (["--uncertainty", "{bad}", "--out", "{tmp}"], "lag_damper"),
    (["--uncertainty", "{bad}", "--out", "{tmp}", "--workers", "0"], "workers"),
    (["--uncertainty", "{bad}", "--out", "{tmp}", "--workers", "2", "--scheduler", "tcp://x:1"], "not allowed"),
])
def test_cli_sweep_errors_are_one_line_with_status_2(tmp_path, extra, match):
    bad = tmp_path / "bad.toml"
    bad.write_text('[parameters]\nlag_damper = ["3 kg", "4 kg"]\n')
    argv = [a.format(tmp=tmp_path / "o", bad=bad) for a in extra]
    p = _cli("coleman/examples/rotor.toml", *argv)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and match in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_cli_sweep_help():
    p = _cli("--help")
    assert p.returncode == 0 and "--scheduler" in p.stdout and "--samples" in p.stdout
