"""hoverlib installs as a wheel that works away from this checkout: its sub-packages and its CSV tables ship.

The slow test builds the wheel offline, installs it into a folder of its own and
runs the library from another working directory, with the environment's
dependencies but without this checkout on the path.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SLOW = pytest.mark.skipif(os.environ.get("HOVERLIB_SLOW", "") in ("", "0"), reason="slow: HOVERLIB_SLOW=1 (CI)")


def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_every_sub_package_is_listed_for_the_wheel() -> None:
    listed = set(_pyproject()["tool"]["setuptools"]["packages"])
    tree = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "hoverlib").rglob("__init__.py")}
    assert listed - {"hoverlib.datafiles"} == tree, f"pyproject.toml packages differ from the tree: {listed ^ tree}"
    assert _pyproject()["tool"]["setuptools"]["package-dir"] == {"hoverlib.datafiles": "data"}


def test_the_tables_ship_from_data_without_a_copy() -> None:
    from hoverlib.tables import data_file

    csvs = sorted(p.name for p in (ROOT / "data").glob("*.csv"))
    assert csvs, "data/ holds no CSV"
    for name in csvs:
        assert Path(str(data_file(name))).resolve() == (ROOT / "data" / name).resolve()
    assert not list((ROOT / "hoverlib").rglob("*.csv")), "a CSV copied into hoverlib/: data/ is the one source"
    with pytest.raises(FileNotFoundError, match="not among the tables shipped"):
        data_file("no_such_table.csv")


@pytest.mark.slow
@SLOW
def test_the_wheel_works_installed_away_from_the_checkout(tmp_path: Path) -> None:
    src, dist, site, elsewhere = (tmp_path / d for d in ("src", "dist", "site", "elsewhere"))
    elsewhere.mkdir()
    # build from a copy of the sources, so that setuptools' build/ folder never lands in the checkout
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for part in ("hoverlib", "data"):
        shutil.copytree(ROOT / part, src / part, ignore=ignore)
    shutil.copy(ROOT / "pyproject.toml", src / "pyproject.toml")
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "--no-input", "-q"]
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(dist), str(src)], check=True)
    (wheel,) = dist.glob("hoverlib-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    for name in ("thesis_values.csv", "table_5_1.csv", "parameters.csv", "scope.csv", "iso2631_1974_fdp_levels.csv"):
        assert f"hoverlib/datafiles/{name}" in names, f"{name} is not in the wheel"
    subprocess.run([*pip, "install", "--no-deps", "--target", str(site), str(wheel)], check=True)
    script = (
        "import hoverlib, sys\n"
        f"assert hoverlib.__file__.startswith({str(site)!r}), hoverlib.__file__\n"
        "from hoverlib import replication\n"
        "from hoverlib.thesis import data\n"
        "counts = replication.summary()\n"
        "assert counts.loc['all', 'all'] > 0\n"
        "assert data.load_table_5_1().shape == (60, 7)\n"
        "print(round(replication.rebuild('ch5.t5_1.Q.h+5.a20'), 3), int(counts.loc['all', 'all']))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"} | {"PYTHONPATH": str(site)}
    out = subprocess.run([sys.executable, "-c", script], cwd=elsewhere, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    rebuilt, rows = out.stdout.split()
    assert float(rebuilt) == pytest.approx(0.484, abs=5e-4)
    assert int(rows) == len((ROOT / "data" / "thesis_values.csv").read_text(encoding="utf-8").splitlines()) - 1
