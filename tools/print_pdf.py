"""The whole book as one PDF: Chromium prints the single-page HTML build (``make pdf``).

Usage: ``python tools/print_pdf.py SINGLEHTML_DIR OUT.pdf``

The single-page build (``jupyter-book build book --builder singlehtml``) holds
every page of the table of contents, from the same executed notebooks as the
site. This script serves it on 127.0.0.1 (every other host is blocked), lets
MathJax typeset it, puts a title page with the provenance line and a table of
contents in front, starts each chapter on a new page, checks what will be
printed and prints it with Playwright's ``page.pdf`` (A4, page numbers in the
footer, the headings as PDF bookmarks, a tagged PDF). The checks fail the
build, naming what is wrong:

* every page of ``book/_toc.yml`` is present with its heading;
* no MathJax error and no display equation left as raw TeX;
* every image has loaded.

Then :func:`check_pdf` reads the PDF back with poppler's ``pdftotext``: every
chapter and appendix title, the provenance line and the page-number footer are in it.
"""

from __future__ import annotations

import functools
import http.server
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests_browser"))
from test_site import ARGS, CHROMIUM  # noqa: E402  (the browser test's Chromium and its flags)

FOOTER = (
    '<div style="font-size:8px; width:100%; padding:0 15mm; display:flex; justify-content:space-between;'
    ' color:#444;"><span>{provenance}</span><span>page <span class="pageNumber"></span> of'
    ' <span class="totalPages"></span></span></div>'
)
HEADER = '<div style="font-size:8px; width:100%; padding:0 15mm; color:#444;"><span class="title"></span></div>'

PREPARE_JS = r"""
(pages) => {
  const problems = [];
  const main = document.querySelector('article.bd-article') || document.querySelector('main');
  // each page of the book starts on a new sheet; note which are present
  const titles = [];
  for (const page of pages) {
    const marker = document.getElementById('document-' + page);
    const section = page === pages[0] ? main.querySelector('section') : marker && marker.nextElementSibling;
    const h1 = section && section.querySelector('h1');
    if (!h1) { problems.push(`page ${page}: not in the single-page build (no heading)`); continue; }
    if (page !== pages[0]) section.style.breakBefore = 'page';
    titles.push([page, h1.id || section.id, h1.innerText.replace(/#$/, '').trim()]);
  }
  document.querySelectorAll('mjx-merror').forEach((e) => problems.push('MathJax error: ' + (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 80)));
  const c = main.cloneNode(true);
  c.querySelectorAll('pre, code, .highlight, mjx-container, script, style').forEach((e) => e.remove());
  const raw = (c.innerText.match(/\$\$|\\begin\{|\\\[/g) || []).length;
  if (raw) problems.push(`${raw} display equation(s) left as raw TeX`);
  const broken = Array.from(document.images).filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.getAttribute('src'));
  broken.forEach((s) => problems.push('image did not load: ' + s));
  // the title page: the book's title, the provenance line, the contents
  const prov = document.querySelector('.hoverlib-provenance');
  const front = document.createElement('section');
  front.className = 'hoverlib-title-page';
  front.innerHTML = `<h1 class="hoverlib-book-title"></h1><p class="hoverlib-book-author"></p><p class="hoverlib-book-prov"></p><h2>Contents</h2><ol class="hoverlib-pdf-toc"></ol>`;
  front.querySelector('h1').textContent = document.title.split(' — ').slice(0, 2).join(' — ').replace(/ &#8212;.*/, '');
  front.querySelector('.hoverlib-book-author').textContent = 'The heave-control replication team';
  front.querySelector('.hoverlib-book-prov').textContent = prov ? prov.innerText : 'provenance missing';
  if (!prov) problems.push('no provenance line in the single-page build');
  const toc = front.querySelector('ol');
  for (const [, id, title] of titles) {
    const li = document.createElement('li'); const a = document.createElement('a');
    a.href = '#' + id; a.textContent = title; li.appendChild(a); toc.appendChild(li);
  }
  front.style.breakAfter = 'page';
  main.insertBefore(front, main.firstChild);
  return {problems, titles, images: document.images.length, equations: document.querySelectorAll('mjx-container[display="true"]').length};
}
"""

TITLE_CSS = """
.hoverlib-title-page h1 { font-size: 2em; margin-top: 30%; }
.hoverlib-title-page .hoverlib-book-prov { font-size: 0.85em; margin-bottom: 3em; }
.hoverlib-pdf-toc { font-size: 1em; line-height: 1.6; }
"""


def toc_pages() -> list[str]:
    """The pages of the table of contents, in order (the root first)."""
    from hoverlib.book.scope import toc_pages as pages

    return list(pages(REPO / "book"))


def serve(directory: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(directory)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}/"


def print_book(site: Path, out: Path) -> dict:
    """Print ``site``/index.html to ``out``; return what was checked. Raises SystemExit naming each problem."""
    from playwright.sync_api import sync_playwright

    pages = toc_pages()
    httpd, base = serve(site)
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
            context = browser.new_context(viewport={"width": 1000, "height": 1400})
            blocked = []
            context.route(
                "**/*",
                lambda r: r.continue_() if r.request.url.startswith(base) else (blocked.append(r.request.url), r.abort()),
            )
            tab = context.new_page()
            tab.emulate_media(media="print")
            tab.goto(base + "index.html", wait_until="load", timeout=300_000)
            tab.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
            info = tab.evaluate(PREPARE_JS, pages)
            tab.add_style_tag(content=TITLE_CSS)
            prov = info["titles"] and tab.evaluate(
                "() => (document.querySelector('.hoverlib-provenance') || {}).innerText || ''"
            )
            if blocked:
                info["problems"].append(f"{len(blocked)} request(s) to other hosts blocked: {blocked[:3]}")
            if info["problems"]:
                raise SystemExit("make pdf: the single-page build is not fit to print:\n  " + "\n  ".join(info["problems"]))
            out.parent.mkdir(parents=True, exist_ok=True)
            tab.pdf(
                path=str(out),
                format="A4",
                scale=0.8,
                margin={"top": "18mm", "bottom": "18mm", "left": "15mm", "right": "15mm"},
                display_header_footer=True,
                header_template=HEADER,
                footer_template=FOOTER.format(provenance=_html_escape(_short_provenance(prov))),
                print_background=False,
                outline=True,
                tagged=True,
            )
            browser.close()
    finally:
        httpd.shutdown()
    return info


def _short_provenance(text: str) -> str:
    text = re.sub(r"^This copy:\s*", "", text.strip()).rstrip(".")
    return re.sub(r" · repository.*$", "", text)


def _html_escape(text: str) -> str:
    import html

    return html.escape(text)


def check_pdf(pdf: Path, titles: list[str]) -> list[str]:
    """What is missing from ``pdf``: each title, the provenance line, the page-number footers."""
    if not shutil.which("pdftotext"):
        return ["pdftotext (poppler-utils) is not installed: `make pdf` installs it"]
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    flat = " ".join(text.split())
    problems = [f"title {t!r} not in the PDF's text" for t in titles if " ".join(t.split())[:40] not in flat]
    if "hoverlib " not in flat or "built " not in flat:
        problems.append("no provenance line in the PDF")
    pages = len(re.findall(r"page \d+ of \d+", flat))
    if pages < 2:
        problems.append("no page-number footers in the PDF")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    site, out = Path(argv[0]), Path(argv[1])
    if not (site / "index.html").exists():
        print(f"make pdf: no single-page build at {site}/index.html", file=sys.stderr)
        return 1
    info = print_book(site, out)
    problems = check_pdf(out, [t for _, _, t in info["titles"]])
    if problems:
        print("make pdf: the PDF is incomplete:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 1
    size = out.stat().st_size / 1e6
    print(
        f"make pdf: {out} ({size:.1f} MB): {len(info['titles'])} pages of the book, {info['equations']} display "
        f"equations, {info['images']} images; every chapter present, no MathJax error, no image missing"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
