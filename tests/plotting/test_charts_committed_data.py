"""The committed chart data (``charts/output/*.csv``, ``*_line_AB.json``) equals a fresh regeneration.

A change of the numbers behind the report's figures must come with regenerated data
(``python charts/regenerate.py``).  Figures 2-9 and 11 are regenerated here (about 10 s);
Fig. 10 (required damping, about 10 s more on its own) is left to ``tests/plotting/test_charts.py``'s
full run, which checks that regeneration is deterministic but not that it equals the commit.

The CSV files hold 12 significant digits; the numbers behind them (root-found curve
points, exact intersections) are reproducible to ~1e-12, so values are compared at
``rtol = 1e-9`` with ``atol = 1e-12`` for entries that are rounding-level zeros.

Chart contours (files with ``segment`` and ``parameter`` columns) are compared point by
point along each segment: where a contour ends at a fold, whether the adaptive refinement's
last point or two pass the candidate filters depends on the LAPACK build's rounding (with numpy
2.4 the refinement toward two tips of Fig. 6 stops at other points than with earlier
builds), so points within :data:`TIP_WIDTH` (relative) of either end of a segment's
parameter range may be present on one side only; every other point must be on both,
with equal values.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest

from coleman.plotting.figures import regenerate

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "charts" / "output"
FIGURES = "2,3,4,5,6,7,8,9,11"
RTOL, ATOL = 1e-9, 1e-12
TIP_WIDTH = 1e-5


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    out = tmp_path_factory.mktemp("fresh") / "charts"
    regenerate(out, formats="csv", progress=False, only=FIGURES)
    return out


def _close(a: float, b: float) -> bool:
    if a == b:  # also +-inf
        return True
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= ATOL + RTOL * abs(b)


def _cells_equal(a: str, b: str) -> bool:
    try:
        return _close(float(a), float(b))
    except ValueError:
        return a == b


def _segments(rows: list[list[str]], seg: int) -> dict[tuple, list[list[str]]]:
    out: dict[tuple, list[list[str]]] = {}
    for r in rows:
        out.setdefault(tuple(r[: seg + 1]), []).append(r)
    return out


def _contour_diff(name: str, a: list[list[str]], b: list[list[str]]) -> list[str]:
    """Differences of two chart files segment by segment, tip points aside (module notes)."""
    if a[0] != b[0]:
        return [f"{name}: header {a[0]} now, {b[0]} committed"]
    seg, par = a[0].index("segment"), a[0].index("parameter")
    sa, sb = _segments(a[1:], seg), _segments(b[1:], seg)
    if sa.keys() != sb.keys():
        return [f"{name}: segments {sorted(set(sa) ^ set(sb))} on one side only"]
    problems = []
    for key, ra in sa.items():
        rb = sb[key]
        pb = [float(r[par]) for r in rb]
        ends = [min(pb + [float(r[par]) for r in ra]), max(pb + [float(r[par]) for r in ra])]

        def tip(t: float) -> bool:
            return min(abs(t - e) for e in ends) <= TIP_WIDTH * (1.0 + abs(t))

        used = set()
        for r in ra:
            j = next((j for j, t in enumerate(pb) if _close(float(r[par]), t) and j not in used), None)
            if j is None:
                if not tip(float(r[par])):
                    problems.append(f"{name} {key}: point {r} now, not committed")
                continue
            used.add(j)
            if not all(_cells_equal(x, y) for x, y in zip(r, rb[j], strict=True)):
                problems.append(f"{name} {key}: {r} now, {rb[j]} committed")
        problems += [f"{name} {key}: point {rb[j]} committed, not now" for j in range(len(rb))
                     if j not in used and not tip(pb[j])]
    return problems


def _json_diff(a, b, path="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return [f"{path}: keys {sorted(a)} != {sorted(b)}"]
        return [d for k in a for d in _json_diff(a[k], b[k], f"{path}/{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} entries != {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b, strict=True)) for d in _json_diff(x, y, f"{path}[{i}]")]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return [] if _close(float(a), float(b)) else [f"{path}: {a!r} != {b!r}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


def test_fresh_regeneration_writes_the_committed_files(fresh):
    names = sorted(p.name for p in fresh.iterdir())
    assert names, "nothing regenerated"
    for name in names:
        assert (COMMITTED / name).is_file(), f"{name} regenerated but not committed"
    assert len([n for n in names if n.endswith(".csv")]) == len(FIGURES.split(","))


@pytest.mark.parametrize("suffix", [".csv", ".json"])
def test_committed_chart_data_equals_a_fresh_regeneration(fresh, suffix):
    problems = []
    for new in sorted(fresh.glob(f"*{suffix}")):
        old = COMMITTED / new.name
        if suffix == ".json":
            problems += [f"{new.name}{d}" for d in _json_diff(json.loads(new.read_text()),
                                                              json.loads(old.read_text()))]
            continue
        with new.open(newline="") as f:
            a = list(csv.reader(f))
        with old.open(newline="") as f:
            b = list(csv.reader(f))
        if "segment" in a[0] and "parameter" in a[0]:
            problems += _contour_diff(new.name, a, b)
            continue
        if len(a) != len(b):
            problems.append(f"{new.name}: {len(a)} rows now, {len(b)} committed")
            continue
        for i, (ra, rb) in enumerate(zip(a, b, strict=True)):
            if len(ra) != len(rb) or not all(_cells_equal(x, y) for x, y in zip(ra, rb, strict=True)):
                problems.append(f"{new.name} row {i}: {ra} now, {rb} committed")
                break
    assert not problems, ("committed charts/output differs from a regeneration (run "
                          "`python charts/regenerate.py` if the change is intended):\n  " + "\n  ".join(problems))
