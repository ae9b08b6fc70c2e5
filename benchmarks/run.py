"""``make bench``: one table of where the time goes, for the README. NOT a test (timings depend on the machine).

Rows, in four groups:

``response``
    every method of ``benchmarks/bench_lti.py`` (hoverlib.lti against
    python-control on Eq 7.1; its own table, written to
    ``benchmarks/results/bench_lti.csv``, which Appendix D shows);
``fit``
    each identification fit of Chapter 7 (``hoverlib.chapters.ch7.fit(inputs, name, ...)``
    at the page's default inputs), its surrogate experiment built beforehand, so the
    time is the fit's alone;
``notebook``
    each notebook of ``book/`` executed top to bottom in a fresh kernel (on a
    copy; the stored outputs are not touched);
``book``
    the whole book, ``jupyter-book build`` strict, into temporary folders:
    cold with jupyter-book executing the notebooks one after another; cold as
    ``make book`` does it (``tools/execute_cache.py`` fills the execution cache
    on every core, then the build); cached (the same again: nothing executes).

``--quick`` (``make bench QUICK=1``) is the smoke mode the tests run: one
short call per response method, one fit, the landing-page notebook, no book
build, nothing written; seconds. Run from the repository root.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
BOOK = REPO / "book"
OUT = REPO / "benchmarks" / "results" / "bench_all.md"
sys.path.insert(0, str(REPO / "benchmarks"))


def _row(group: str, item: str, seconds: float, detail: str = "") -> dict[str, object]:
    return {"group": group, "item": item, "time": _fmt_time(seconds), "seconds": seconds, "detail": detail}


def _fmt_time(s: float) -> str:
    return f"{1e3 * s:.3g} ms" if s < 1 else f"{s:.3g} s"


def responses(quick: bool) -> list[dict[str, object]]:
    """bench_lti's methods: its own medians (full), or one call each on 1000 samples (quick)."""
    import bench_lti
    import numpy as np

    from hoverlib.thesis import models as M

    if not quick:
        df, _meta = bench_lti.main()
        return [
            _row(
                "response",
                r["method"],
                r["median_ms"] / 1e3,
                f"{r['speedup_vs_forced_response']:g}x forced_response; rel. error {r['rel_error']:.2g}",
            )
            for r in df.to_dict("records")
        ]
    G = M.G_alpha()
    t = np.arange(1000) * bench_lti.DT
    rows = []
    for method, _call, _assumption, f in bench_lti.cases(G, t):
        t0 = time.perf_counter()
        f()
        rows.append(_row("response", method, time.perf_counter() - t0, "quick: one call, 1000 samples"))
    return rows


#: the Chapter 7 fits, as the arguments after the inputs of ``hoverlib.chapters.ch7.fit(inputs, name, *args)``
FITS = [
    ("fig7_2",),
    ("fig7_3",),
    ("fig7_4",),
    *(("release", i) for i in range(6)),
    *(("fig7_7", k) for k in ("height", "p_cushion", "acceleration")),
    ("fig7_9",),
    ("fig7_11",),
    ("fig7_14", "start"),
    ("fig7_14", "A"),
    ("fig7_16",),
    ("fig7_17",),
]


def fits(quick: bool) -> list[dict[str, object]]:
    """Each Chapter 7 identification, timed with its surrogate experiment already built."""
    from hoverlib.chapters import ch7

    fit = getattr(ch7, "fit", None)
    if fit is None or not hasattr(fit, "cache_clear"):
        return [_row("fit", "hoverlib.chapters.ch7.fit(inputs, name, ...) not found", 0.0, "update benchmarks/run.py")]
    inputs = ch7.Inputs.build()
    rows = []
    for call in FITS[2:3] if quick else FITS:
        name = f"ch7.fit{call!r}".replace(",)", ")")
        try:
            fit(inputs, *call)  # builds (and caches) the surrogate experiment
        except KeyError as exc:
            rows.append(_row("fit", name, 0.0, f"not timed: {exc}"))
            continue
        fit.cache_clear()  # the fit again, its experiment still cached
        t0 = time.perf_counter()
        res = fit(inputs, *call)
        dt = time.perf_counter() - t0
        nfev = getattr(res, "nfev", None)
        rows.append(_row("fit", name, dt, f"{nfev} cost evaluations" if nfev else ""))
    return rows


def notebooks(quick: bool) -> list[dict[str, object]]:
    """Each notebook executed in a fresh kernel, from book/, on an in-memory copy."""
    import nbformat
    from nbclient import NotebookClient

    paths = [BOOK / "intro.ipynb"] if quick else sorted(BOOK.glob("*.ipynb"))
    rows = []
    for p in paths:
        nb = nbformat.read(p, as_version=4)
        t0 = time.perf_counter()
        NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(BOOK)}}).execute()
        rows.append(_row("notebook", p.stem, time.perf_counter() - t0, "fresh kernel, top to bottom"))
    return rows


def book() -> list[dict[str, object]]:
    """The whole book built strictly into temporary folders: cold serial, cold as ``make book``, then cached."""
    bindir = Path(sys.executable).parent
    jb = [str(bindir / "jupyter-book"), "build", str(BOOK), "-n", "-W", "--keep-going", "--path-output"]
    pre = [sys.executable, str(REPO / "tools" / "execute_cache.py")]
    quiet = {"check": True, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "cwd": REPO}
    rows = []
    with (
        tempfile.TemporaryDirectory(prefix="bench-book-") as serial,
        tempfile.TemporaryDirectory(prefix="bench-") as tmp,
    ):
        t0 = time.perf_counter()
        subprocess.run([*jb, serial], **quiet)
        rows.append(_row("book", "cold, jupyter-book executes one notebook after another", time.perf_counter() - t0,
                         "strict (-n -W)"))  # fmt: skip
        cache = str(Path(tmp) / "_build" / ".jupyter_cache")
        for label in (
            "cold, as make book: execute_cache.py on every core, then the build",
            "cached (nothing executes)",
        ):
            shutil.rmtree(Path(tmp) / "_build" / "html", ignore_errors=True)
            shutil.rmtree(Path(tmp) / "_build" / ".doctrees", ignore_errors=True)
            t0 = time.perf_counter()
            subprocess.run([*pre, cache], **quiet)
            subprocess.run([*jb, tmp], **quiet)
            rows.append(_row("book", label, time.perf_counter() - t0, "strict (-n -W)"))
    return rows


def machine() -> str:
    """The machine and versions the table was measured on."""
    import control
    import numpy
    import scipy

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return (
        f"{datetime.date.today().isoformat()}; {platform.machine()}, {os.cpu_count()} CPUs, {platform.system()}; "
        f"load average {load:.1f} at start; python {sys.version.split()[0]}, numpy {numpy.__version__}, "
        f"scipy {scipy.__version__}, control {control.__version__}"
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smoke mode (seconds; writes nothing)")
    args = ap.parse_args(argv)
    header = machine()
    rows = responses(args.quick) + fits(args.quick) + notebooks(args.quick)
    if not args.quick:
        nb_total = sum(r["seconds"] for r in rows if r["group"] == "notebook")
        rows.append(_row("notebook", "all notebooks, one after another", nb_total, "sum of the rows above"))
        rows += book()
    table = pd.DataFrame(rows)[["group", "item", "time", "detail"]]
    text = table.to_string(index=False)
    print(("quick smoke run (not a measurement); " if args.quick else "") + "measured " + header)
    print(text)
    if not args.quick:
        OUT.write_text(f"measured {header}\n\n" + table.to_markdown(index=False) + "\n")
        print(f"written: {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
