"""Parts of `tensim report` that need no coupled run: the run store (reuse of complete
files keyed by the resolved case), the Markdown-to-HTML page, the cases folder lookup."""

from __future__ import annotations

import pytest

import tensim
from tensim.commands import report
from tensim.errors import CaseError
from tensim.io.html import markdown_to_html


def test_runs_are_reused_from_the_store(tmp_path, cases_dir, monkeypatch):
    calls = []
    real = tensim.run

    def counting(case):
        calls.append(case.name)
        return real(case)

    monkeypatch.setattr(tensim, "run", counting)
    run = report.cached_runner(cases_dir, tmp_path)
    first = run("tensioner_cyclic", "tensioner.model=nonlinear")
    again = run("tensioner_cyclic", "tensioner.model=nonlinear")
    other = run("tensioner_cyclic", "tensioner.model=hysteretic")
    assert calls == ["tensioner_cyclic", "tensioner_cyclic"]  # the second call read the file
    assert len(list(tmp_path.glob("tensioner_cyclic-*.h5"))) == 2
    assert again.summary["tension_max"] == first.summary["tension_max"]
    assert other.summary["tension_max"] != first.summary["tension_max"]


def test_html_page():
    text = "# Title\n\n| a | b |\n|---|---|\n| **1** | `x<y` |\n\n![fig](f.png)\n\n- item\n"
    page = markdown_to_html(text, "t")
    assert "<h1>Title</h1>" in page
    assert "<td><b>1</b></td><td><code>x&lt;y</code></td>" in page
    assert '<img src="f.png" alt="fig">' in page
    assert "<li>item</li>" in page


def test_missing_cases_folder(tmp_path):
    with pytest.raises(CaseError, match=r"--cases .*: no shipped cases here"):
        report.find_cases(tmp_path)
