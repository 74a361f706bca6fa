"""The compliance report (``coleman report``) in a real browser (issue 19): headless Chromium through playwright.

The report for Hammond's rotor is written to a temporary folder and opened from disk with the network cut
off (the file must be self-contained): it must load with no console error, no failed request and every
figure decoded.  ``COLEMAN_REPORT_SCREENSHOT=PATH`` also saves a screenshot of its first page (the
docs' ``docs/images/report.png`` was made so).  Skipped like the explorer's browser test.
"""

from __future__ import annotations

import os

import pytest

from browser.lab import chromium, missing

pytestmark = [pytest.mark.browser, pytest.mark.skipif(missing() is not None, reason=str(missing()))]


def test_report_loads_offline_without_errors(tmp_path):
    from coleman.cli.app import main

    out = tmp_path / "report"
    assert main(["report", "--example", "hammond", "--operating", "240 rpm", "265 rpm", "--rated", "240 rpm",
                 "--floquet-points", "31", "--no-progress", "--out", str(out)]) == 0
    html = out / "report.html"
    with chromium() as page:
        problems, requests = [], []
        page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
        page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
        page.on("requestfailed", lambda r: problems.append(f"failed request: {r.url}"))
        page.on("request", lambda r: requests.append(r.url))
        page.context.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:"))
                           else route.abort())
        page.goto(html.as_uri(), wait_until="load")
        images = page.locator("img")
        assert images.count() >= 2
        sizes = page.evaluate("() => Array.from(document.images).map((i) => [i.complete, i.naturalWidth])")
        assert all(done and width > 0 for done, width in sizes), sizes
        assert "COMPLIANT" in page.inner_text("body")
        assert problems == [], problems
        assert all(u.startswith(("file:", "data:")) for u in requests), requests
        if os.environ.get("COLEMAN_REPORT_SCREENSHOT"):
            page.screenshot(path=os.environ["COLEMAN_REPORT_SCREENSHOT"])
