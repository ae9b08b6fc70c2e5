"""A reader's plain clone: no thesis text beside it. The README's commands still work.

The checks that need the thesis text skip there, and the run says so once;
under REQUIRE_THESIS=1 (CI) the same missing text is an error. These run a
small pytest in a subprocess with the thesis made unreachable.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _pytest(tmp_path: Path, **env: str) -> subprocess.CompletedProcess[str]:
    e = {k: v for k, v in os.environ.items() if k != "REQUIRE_THESIS"}
    e.update({"THESIS_DIR": str(tmp_path / "no-thesis-here"), **env})
    files = ["tests/thesis/test_transcription.py", "tests/thesis/test_parameters.py"]
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *files],
        cwd=REPO,
        env=e,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_missing_thesis_skips_with_one_message(tmp_path: Path) -> None:
    r = _pytest(tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count("thesis text not found") == 1, r.stdout
    assert "THESIS_DIR" in r.stdout and "REQUIRE_THESIS=1" in r.stdout


def test_missing_thesis_is_an_error_when_required(tmp_path: Path) -> None:
    r = _pytest(tmp_path, REQUIRE_THESIS="1")
    assert r.returncode != 0, r.stdout
    assert "REQUIRE_THESIS=1 makes that an error" in r.stdout


def test_make_scorecard_command_runs() -> None:
    """`make scorecard` is `python -m hoverlib.replication`: exit 0 and the evidence counts."""
    r = subprocess.run(
        [sys.executable, "-m", "hoverlib.book.replication"], cwd=REPO, capture_output=True, text=True, timeout=600
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert "rows per evidence class and status" in r.stdout
    assert "pass their status" in r.stdout
