"""Mutation checks: plant each bug of :data:`mutants.MUTANTS` in a copy of the tree and run its tests.

Every mutant must be caught (a test fails or the run times out); the script
exits with status 1 if any survives, or if a mutant's original text is not
found as often as it expects (the code moved: update the mutant).  The unmutated copy
must pass the same tests first, so a failure is the mutant's doing.

Usage: ``python tests/mutation/run.py [--jobs N] [--only ID ...] [--list]``.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutants import MUTANTS, Mutant  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
COPY = ("coleman", "tests", "pyproject.toml", "charts", "README.md")
TIMEOUT = 300


def make_tree(dest: Path) -> Path:
    for name in COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__", "output", "mutation"))
        else:
            shutil.copy2(src, dest / name)
    # numba's compiled kernels (cache=True): valid in the copy while their source is unchanged (the stamp is
    # the source's mtime and size, which copy2 keeps), so each copy need not compile them again
    for cached in (ROOT / "coleman").glob("**/__pycache__/*.nb[ic]"):
        target = dest / cached.relative_to(ROOT)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(cached, target)
    return dest


def apply(tree: Path, m: Mutant) -> None:
    path = tree / m.file
    text = path.read_text(encoding="utf-8")
    for old, new, expected in ((m.old, m.new, m.count), *((o, n, 1) for o, n in m.extra)):
        count = text.count(old)
        if count != expected:
            raise LookupError(f"{m.id}: the original text occurs {count} times in {m.file} (expected {expected})")
        text = text.replace(old, new)
    path.write_text(text, encoding="utf-8")


def run_tests(tree: Path, tests: tuple[str, ...]) -> tuple[bool, str, float]:
    """Run ``tests`` in ``tree``; (passed, last lines of output, seconds)."""
    env = dict(os.environ, PYTHONPATH=str(tree), MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1")
    cmd = [sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "--no-header",
           "-o", "addopts=", *tests]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=tree, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return False, f"timed out after {TIMEOUT} s", time.perf_counter() - t0
    lines = (proc.stdout + proc.stderr).strip().splitlines()
    failed = [x.split(" - ")[0].removeprefix("FAILED ") for x in lines if x.startswith(("FAILED ", "ERROR "))]
    return proc.returncode == 0, "\n".join(lines[-3:] + failed[:1]), time.perf_counter() - t0


def check(m: Mutant) -> tuple[Mutant, str, str, float]:
    with tempfile.TemporaryDirectory(prefix=f"mutant-{m.id}-") as tmp:
        tree = make_tree(Path(tmp))
        try:
            apply(tree, m)
        except LookupError as e:
            return m, "stale", str(e), 0.0
        passed, tail, seconds = run_tests(tree, m.tests)
        return m, "SURVIVED" if passed else "caught", tail, seconds


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None, help="mutant ids")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    args = ap.parse_args(argv)
    chosen = [m for m in MUTANTS if args.only is None or m.id in args.only]
    if args.list:
        for m in chosen:
            print(f"{m.id:28s} {m.file}: {m.why}")
        return 0
    with tempfile.TemporaryDirectory(prefix="mutant-baseline-") as tmp:
        tests = tuple(sorted({t for m in chosen for t in m.tests}))
        passed, tail, seconds = run_tests(make_tree(Path(tmp)), tests)
        if not passed:
            print(f"baseline: the unmutated tree fails its tests:\n{tail}")
            return 1
        print(f"baseline: {len(tests)} test selections pass unmutated ({seconds:.0f} s)")
    bad = 0
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        for m, verdict, tail, seconds in ex.map(check, chosen):
            line = tail.splitlines()[-1] if tail else ""
            print(f"{verdict:8s} {m.id:28s} {seconds:5.0f} s  {line}", flush=True)
            bad += verdict != "caught"
    print(f"{len(chosen) - bad} of {len(chosen)} mutants caught")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
