"""The interactive explorer in a real browser: JupyterLab and headless Chromium through playwright (issue 18).

Skipped unless Chromium is at ``/usr/bin/chromium`` (``apt-get install chromium``; no browser download) and
playwright, JupyterLab and ipywidgets are installed.  Run with ``python -m pytest -m browser tests/browser``.
Latencies are printed (``-s``), never asserted: ``benchmarks/bench_explorer_browser.py`` measures them.
"""

from __future__ import annotations

import statistics

import pytest

from browser.lab import Explorer, chromium, ends_on, jupyterlab, missing

pytestmark = [pytest.mark.browser, pytest.mark.skipif(missing() is not None, reason=str(missing()))]


def test_explorer_runs_and_redraws_in_chromium():
    with jupyterlab() as (url, _), chromium() as page:
        ex = Explorer(page, url)
        ex.run_all(timeout=240)
        assert ex.errors() == []
        cell = ex.explorer_cell()
        assert cell.locator(".widget-hslider").count() >= 9           # A1 .. omega_max
        assert cell.locator(".widget-dropdown").count() == 1            # s
        page.wait_for_function("document.querySelectorAll('.jp-OutputArea-output img').length >= 2",
                               timeout=60_000)                          # the static dashboard and the explorer
        assert ex.images() >= 1
        label = page.locator(".coleman-s .widget-label").first          # "s = K_y/K_x", typeset, not cut off
        assert label.evaluate("(e) => e.scrollWidth <= e.clientWidth + 1"), label.inner_text()
        assert "136.8 rpm" in cell.inner_text()

        ex.observe()
        ex.settle()
        latencies = {}
        for name, key, shows in (("A2", "ArrowRight", "A2 = 0.23,"), ("A3", "ArrowRight", "A3 = 0.11,"),
                                 ("lambda_x", "ArrowRight", "lambda_x = 0.005")):
            latencies[name] = ex.press(name, key, timeout=30)
            ex.settle(timeout=30)
            assert latencies[name] is not None, f"no new picture after moving {name}"
            assert shows in cell.inner_text(), (name, cell.inner_text()[:400])
        burst = ex.burst("A2", wait=3.0)
        assert burst["redraws"] >= 1
        assert ends_on(burst["text"], "A2", burst["value"]), (burst["value"], burst["text"][:300])
        assert ex.errors() == []
        print(f"\npress-to-redraw: {', '.join(f'{k} {v:.0f} ms' for k, v in latencies.items())} "
              f"(median {statistics.median(latencies.values()):.0f} ms); burst of 5: {burst['redraws']} pictures, "
              f"last {burst['after_last_ms']} ms after the last press, ends on A2 = {burst['value']}")
