"""`tensim report --quick`: a self-contained HTML report whose tables carry the paper's
numbers (tensim/data/paper_reference.yaml) and whose figures all exist.

The runs come from the in-process cache of tests/coupled_runs.py (the 300 s regular-wave
runs and the convergence runs are shared with the verification tests), so the test costs
the extra runs only: regular waves 1 nonlinear, regular waves 2 and two 300 s irregular runs.
"""

from __future__ import annotations

import re

import pytest
from coupled_runs import coupled_run
from typer.testing import CliRunner

from tensim.cli import app
from tensim.commands import report
from tensim.io.paper_reference import paper_reference

RUNNER = CliRunner()


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    patch = pytest.MonkeyPatch()
    patch.setattr(report, "cached_runner", lambda cases_dir, store: coupled_run)
    try:
        done = RUNNER.invoke(app, ["report", "--quick", "--out", str(out)])
    finally:
        patch.undo()
    assert done.exit_code == 0, done.output
    return out


def test_html_references_only_existing_files(quick_report):
    page = (quick_report / "report.html").read_text()
    links = re.findall(r'(?:src|href)="([^"]+)"', page)
    assert links, "no figures referenced"
    missing = [link for link in links if not (quick_report / link).is_file()]
    assert not missing
    images = re.findall(r'<img src="([^"]+\.png)"', page)
    assert len(set(images)) >= 8  # paper Figs 3-7, 9-16, extremes and fatigue
    assert "http" not in "".join(links)  # self-contained: no external resources


def test_tables_carry_the_papers_numbers(quick_report):
    text = (quick_report / "report.md").read_text()
    ref = paper_reference()
    for case in ("regular1", "irregular"):
        for low, high in ref["coupled"][case]["tension"].values():
            assert f"{low / 1e6:.4f} MN" in text
            assert f"{high / 1e6:.4f} MN" in text
    for value in ref["single_cylinder"]["loss_ratio_percent"].values():
        assert f"{value:.1f} %" in text
    assert f"| {ref['fatigue_closed_form']['damage_ratio']} |" in text
    html = (quick_report / "report.html").read_text()
    assert "<td>5.7280 MN</td>" in html and "<table>" in html
    for section in (
        "Single cylinder",
        "Coupled cases",
        "Convergence",
        "Extremes",
        "Fatigue",
        "Assumptions and calibrations",
    ):
        assert f"## {section}" in text
