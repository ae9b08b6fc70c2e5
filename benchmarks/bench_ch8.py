"""Benchmark of Chapter 8: the sea-filter fit, the sea part of the page and the whole page.

Goals: each :func:`hoverlib.craft.sea.fit_sea_filter` call <= 0.5 s; the sea part
of ``book/ch08_future_design.ipynb`` (§8.1.3 and Tables 8.1-8.2) <= 5 s; the whole page
<= 15 s, on the 2-core machine.

* ``fit_sea_filter``: median wall time of one call (six starts, 400 points) over several
  wave heights, both forms and both criteria, ``time.perf_counter`` around each call.
* The page: executed once in a fresh kernel (nbclient, as ``make outputs`` does, but the
  notebook is not written); each cell's time is the kernel's own ``execute_input`` to
  ``execute_reply`` interval. The sea part is every cell from the ``spectrum-md`` cell up to
  the ``ledger82`` cell; the imports of the set-up cell are reported apart.

Run from the repository root::

    PYTHONPATH=. .venv/bin/python benchmarks/bench_ch8.py

It prints the table and writes ``benchmarks/results/bench_ch8.csv`` (with ``# key: value``
header lines giving the date, machine and load). This is NOT a test: timings depend on
the machine and its load (the 1-minute load average is recorded).
"""

from __future__ import annotations

import datetime
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import nbformat
import pandas as pd
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
NOTEBOOK = BOOK / "ch08_future_design.ipynb"
OUT = Path(__file__).resolve().parent / "results" / "bench_ch8.csv"
SEA_FIRST, SEA_LAST = "spectrum-md", "ledger82"


def bench_fit(repeats: int = 3) -> list[dict[str, object]]:
    """Median time of one ``fit_sea_filter`` call per (form, criterion), over five wave heights."""
    from hoverlib.craft import sea

    rows = []
    for form in ("s2", "s3"):
        for criterion in ("power", "amplitude"):
            times = []
            for h in (0.5, 1.1, 4.5, 15.5, 30.0):
                for _ in range(repeats):
                    t0 = time.perf_counter()
                    sea.fit_sea_filter(h, form=form, criterion=criterion)
                    times.append(time.perf_counter() - t0)
            rows.append(
                {
                    "what": f"fit_sea_filter(form={form!r}, criterion={criterion!r})",
                    "seconds": statistics.median(times),
                    "max seconds": max(times),
                    "goal seconds": 0.5,
                }
            )
    return rows


def _cell_seconds(cell) -> float:
    ex = cell.get("metadata", {}).get("execution", {})
    t0, t1 = ex.get("iopub.execute_input"), ex.get("shell.execute_reply")
    if not (t0 and t1):
        return 0.0
    parse = datetime.datetime.fromisoformat
    return (parse(t1.replace("Z", "+00:00")) - parse(t0.replace("Z", "+00:00"))).total_seconds()


def bench_page() -> list[dict[str, object]]:
    """Execute the Chapter 8 page once; the time of its sea part, its set-up cell and all of it."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(
        nb, timeout=600, kernel_name="python3", record_timing=True, resources={"metadata": {"path": str(BOOK)}}
    ).execute()
    wall = time.perf_counter() - t0
    ids = [c.get("id") for c in nb.cells]
    first, last = ids.index(SEA_FIRST), ids.index(SEA_LAST)
    code = [(i, c) for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    sea = sum(_cell_seconds(c) for i, c in code if first <= i <= last)
    setup = sum(_cell_seconds(c) for _, c in code if c.get("id") == "setup")
    total = sum(_cell_seconds(c) for _, c in code)
    return [
        {"what": "page: set-up cell (imports)", "seconds": setup, "max seconds": setup, "goal seconds": ""},
        {"what": "page: sea part (§8.1.3, Tables 8.1-8.2)", "seconds": sea, "max seconds": sea, "goal seconds": 5.0},
        {"what": "page: all cells", "seconds": total, "max seconds": total, "goal seconds": 15.0},
        {"what": "page: wall time incl. kernel start", "seconds": wall, "max seconds": wall, "goal seconds": ""},
    ]


def main() -> int:
    """Run both benchmarks, print the table, write ``benchmarks/results/bench_ch8.csv``."""
    sys.path.insert(0, str(ROOT))
    rows = bench_fit() + bench_page()
    df = pd.DataFrame(rows)
    with pd.option_context("display.width", 160, "display.max_colwidth", 60):
        print(df.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    OUT.parent.mkdir(exist_ok=True)
    header = {
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": f"{platform.machine()} {platform.processor() or ''} {os.cpu_count()} cores".strip(),
        "python": platform.python_version(),
        "load average (1 min) at end": f"{os.getloadavg()[0]:.2f}",
    }
    with OUT.open("w", encoding="utf-8") as fh:
        for k, v in header.items():
            fh.write(f"# {k}: {v}\n")
        df.to_csv(fh, index=False, float_format="%.4f")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
