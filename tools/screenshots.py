"""The three review screenshots of docs/: Chapter 7's Eq 7.1, the landing counts table, the Chapter 8 ledger on a phone.

Usage: ``python tools/screenshots.py SITE_DIR OUT_DIR TAG`` writes ``eq7-1-TAG.png`` (1280 px),
``landing-counts-TAG.png`` (1280 px) and ``ch8-ledger-390-TAG.png`` (390 px) of the built site
``SITE_DIR`` (``book/_build/html``), served on 127.0.0.1 with every other host blocked, in Debian's
Chromium as the browser test drives it.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from print_pdf import serve  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests_browser"))
from test_site import ARGS, CHROMIUM  # noqa: E402

SHOTS = [
    ("eq7-1", "ch07_dynamic_analysis.html", 1280, "document.getElementById('eq-7-1')", 250),
    ("landing-counts", "intro.html", 1280, "document.querySelector('main table')", 200),
    ("ch8-ledger-390", "ch08_future_design.html", 390, "document.querySelector('table.hoverlib-card')", 150),
]


def main(argv: list[str]) -> int:
    from playwright.sync_api import sync_playwright

    site, out, tag = Path(argv[0]), Path(argv[1]), argv[2]
    out.mkdir(parents=True, exist_ok=True)
    httpd, base = serve(site)
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
            for name, page, width, target, above in SHOTS:
                ctx = browser.new_context(viewport={"width": width, "height": 700 if width > 500 else 844})
                ctx.route("**/*", lambda r: r.continue_() if r.request.url.startswith(base) else r.abort())
                tab = ctx.new_page()
                tab.goto(base + page, wait_until="load")
                tab.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
                tab.wait_for_timeout(500)
                tab.evaluate(f"() => {{ const e = {target}; e.scrollIntoView(); window.scrollBy(0, -{above}); }}")
                tab.wait_for_timeout(300)
                tab.screenshot(path=str(out / f"{name}-{tag}.png"))
                ctx.close()
            browser.close()
    finally:
        httpd.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
