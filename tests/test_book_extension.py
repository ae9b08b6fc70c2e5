"""The book's Sphinx extension (book/_ext): TeX as plain text, provenance, tagged multi-line equations."""

from __future__ import annotations

import datetime as dt
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from docutils import nodes

EXT = Path(__file__).resolve().parents[1] / "book" / "_ext"
sys.path.insert(0, str(EXT))

import hoverbook  # noqa: E402
import hoverbook_provenance as prov  # noqa: E402
from hoverbook_text import tex_to_text, text_with_math  # noqa: E402


@pytest.mark.parametrize(
    ("tex", "text"),
    [
        (r"\Delta P_c/\Delta\alpha", "Δ Pc/Δα"),
        (r"1.4\times10^5", "1.4×10⁵"),
        (r"\tfrac12\gamma(P_f + P_c)", "1/2γ(Pf + Pc)"),
        (r"|P(j\omega)|", "|P(jω)|"),
        (r"\zeta_i = R_h C_h\,\omega_{ni}/2", "ζᵢ = Rₕ Cₕ ωₙᵢ/2"),
        (r"\dot X_1", "Ẋ₁"),
        (r"0 < \omega \le 2.27", "0 < ω ≤ 2.27"),
    ],
)
def test_tex_to_text(tex: str, text: str) -> None:
    assert tex_to_text(tex) == text
    assert "\\" not in text and "{" not in text


def test_text_with_math_replaces_only_the_maths() -> None:
    assert text_with_math(r"Appendix B — model of \(\Delta P_c\) and $\alpha$") == "Appendix B — model of Δ Pc and α"


def test_provenance_names_version_commit_and_date(tmp_path: Path) -> None:
    now = dt.datetime(2026, 12, 24, tzinfo=dt.UTC)
    p = prov.provenance(tmp_path, "", now=now)  # no .git here
    assert p["commit"] == p["describe"] == "commit unknown" and p["date"] == "2026-12-24"
    line = prov.provenance_text(p)
    assert line.startswith("hoverlib ") and "commit unknown" in line
    assert "repository address not set" in line
    assert "repository https://example.org/x" in prov.provenance_text({**p, "repository": "https://example.org/x"})


@pytest.mark.skipif(not shutil.which("git"), reason="git is not installed")
def test_provenance_of_a_git_tree(tmp_path: Path) -> None:
    run = lambda *a: subprocess.run(["git", "-C", str(tmp_path), *a], check=True, capture_output=True)  # noqa: E731
    run("init", "-q")
    (tmp_path / "f").write_text("x")
    run("add", "f")
    run("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "one")
    p = prov.provenance(tmp_path, "https://example.org/x")
    assert len(p["commit"]) == 40 and p["describe"] == p["commit"][:7]
    (tmp_path / "f").write_text("y")
    assert prov.provenance(tmp_path)["describe"].endswith("-dirty")


def test_a_tag_inside_split_moves_after_it() -> None:
    doc = nodes.document(None, None)
    eq = nodes.math_block("", r"\begin{bmatrix} a \\ b \end{bmatrix} = x \tag{D.9}")
    eq["nowrap"] = False
    plain = nodes.math_block("", r"y = 1 \tag{7.1}")
    plain["nowrap"] = False
    doc += [eq, plain]
    hoverbook._tag_outside_split(None, doc)
    body = r"\begin{bmatrix} a \\ b \end{bmatrix} = x"
    assert eq["nowrap"] and eq.astext() == r"\[\begin{split}" + body + r"\end{split}\tag{D.9}\]"
    assert not plain["nowrap"], "an equation without a line break is left to Sphinx"
