"""``coleman drillstring map`` on the project's sweep machinery: serially, on a local process pool and on a
dask cluster (``--scheduler``) the map is the same, bit for bit (each chunk is integrated the same way,
wherever it runs), and a map finished on one resumes on another without recomputing."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import coleman
from coleman.cli import main

distributed = pytest.importorskip("distributed")

EXAMPLE = Path(coleman.__file__).parent / "examples" / "drillstring_high_unbalance.toml"
QUANTITIES = ("acceleration_rms", "impulse", "wall_contact_fraction", "whirl_ratio", "whirl", "whirl_counts")


def _map(out: Path, capsys, *where: str) -> dict:
    argv = ["drillstring", "map", str(EXAMPLE), "--rpm", "2000:3200:600", "--pull-speed", "0,0.3", "--transient",
            "15", "--window", "15", "--chunk-size", "2", "--no-progress", "--no-plots", "--json", "--out", str(out),
            *where]
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_serial_pool_and_dask_maps_are_identical(tmp_path, capsys):
    serial = _map(tmp_path / "serial", capsys, "--workers", "1")
    pool = _map(tmp_path / "pool", capsys, "--workers", "2")
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cl:
        dask = _map(tmp_path / "dask", capsys, "--scheduler", cl.scheduler_address)
    assert serial["shape"] == [3, 2, 1]
    assert sum(serial["whirl_counts"].values()) == 6 and serial["whirl_counts"]["no contact"] < 6  # contact too
    for other in (pool, dask):
        for q in QUANTITIES:
            assert other[q] == serial[q], q
    with np.load(tmp_path / "serial" / "results.npz") as a, np.load(tmp_path / "dask" / "results.npz") as b:
        assert sorted(a.files) == sorted(b.files)
        for k in a.files:
            assert np.array_equal(a[k], b[k], equal_nan=a[k].dtype.kind == "f"), k


def test_a_map_finished_serially_resumes_on_dask_without_work(tmp_path, capsys):
    first = _map(tmp_path, capsys, "--workers", "1")
    before = (tmp_path / "results.npz").stat().st_mtime_ns
    with distributed.LocalCluster(n_workers=1, processes=True, threads_per_worker=1, dashboard_address=None) as cl:
        again = _map(tmp_path, capsys, "--scheduler", cl.scheduler_address)
    assert again["acceleration_rms"] == first["acceleration_rms"]
    assert (tmp_path / "results.npz").stat().st_mtime_ns == before  # every chunk was stored: none sent
