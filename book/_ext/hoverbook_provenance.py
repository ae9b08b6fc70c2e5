"""Where a copy of the book came from: version, ``git describe``, commit, build date, repository.

Read when the site is built (never stored in a notebook output, which would change at
every commit): the landing page, the Status page, every page's footer and the PDF's
title page show it. A copy built from a tree without ``.git`` (an unpacked archive)
says "commit unknown"; a ``_config.yml`` without a repository address says so.
"""

from __future__ import annotations

import datetime as dt
import os
import subprocess
from pathlib import Path

__all__ = ["provenance", "provenance_text"]

UNKNOWN = "commit unknown"


def _git(repo: Path, *args: str) -> str | None:
    if not (repo / ".git").exists():
        return None
    try:
        out = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, timeout=20, check=True)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def provenance(repo: Path, repository_url: str = "", *, now: dt.datetime | None = None) -> dict[str, str]:
    """The provenance of a build of ``repo``: ``version``, ``describe``, ``commit``, ``date``, ``repository``.

    ``date`` is the build's UTC date (``SOURCE_DATE_EPOCH`` when set, for reproducible
    builds). Without ``.git`` (or git), ``describe`` and ``commit`` are "commit unknown".
    """
    import hoverlib

    if now is None:
        epoch = os.environ.get("SOURCE_DATE_EPOCH")
        now = dt.datetime.fromtimestamp(int(epoch), dt.UTC) if epoch else dt.datetime.now(dt.UTC)
    return {
        "version": hoverlib.__version__,
        "describe": _git(repo, "describe", "--always", "--dirty") or UNKNOWN,
        "commit": _git(repo, "rev-parse", "HEAD") or UNKNOWN,
        "date": now.strftime("%Y-%m-%d"),
        "repository": repository_url.strip(),
    }


def provenance_text(p: dict[str, str]) -> str:
    """One line: ``hoverlib 0.1.0 · 63d4d09-dirty · commit 63d4d09… · built 2026-12-24 · repository …``."""
    commit = p["commit"] if p["commit"] == UNKNOWN else f"commit {p['commit']}"
    repo = f"repository {p['repository']}" if p["repository"] else "repository address not set (book/_config.yml)"
    return f"hoverlib {p['version']} · version {p['describe']} · {commit} · built {p['date']} · {repo}"
