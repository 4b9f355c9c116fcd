"""The one-way data flow of DESIGN.md, enforced: physics never imports I/O, plotting or CLI
libraries; the top-level package imports nothing heavy."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "tensim"
FORBIDDEN_IN_PHYSICS = {
    "yaml",
    "h5py",
    "matplotlib",
    "typer",
    "tensim.io",
    "tensim.cli",
    "tensim.plots",
    "tensim.api",
    "tensim.solver",
}


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.mark.parametrize("path", sorted((PACKAGE / "physics").glob("*.py")), ids=lambda p: p.name)
def test_physics_is_pure(path):
    bad = {
        name
        for name in _imports(path)
        if any(name == f or name.startswith(f + ".") for f in FORBIDDEN_IN_PHYSICS)
    }
    assert not bad, f"{path.name} imports {sorted(bad)}"


def test_importing_tensim_is_light():
    code = (
        "import sys, tensim, tensim.case.load; "
        "heavy = [m for m in ('matplotlib', 'capytaine', 'moorpy', 'dask', 'h5py', 'numba') "
        "if m in sys.modules]; print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
