"""The one-way data flow, measured from the code with ``ast``.

case (schema) -> model (assembly) -> physics (pure models) -> solver -> Result -> io, post,
plots. Every ``import`` and ``from ... import`` statement counts, at module level, inside
functions and under ``TYPE_CHECKING`` alike. The rules:

- ``tensim/physics/`` imports no case schema, no file formats (``tensim.io``), nothing above it
  (model, solver, commands, api, cli, plots) and none of yaml, h5py, matplotlib, typer;
- ``tensim/case/`` imports no physics, model, solver or io (validation needs no models);
- ``tensim/solver/`` imports no commands and no file formats;
- ``tensim/post/`` and ``tensim/plots.py`` never read the case schema (they read results);
- no import cycle among tensim modules.

Where a file of the coupled-kernel rewrite still breaks a rule, the pair is in an explicit
allow-list below, which the lead empties; an entry that no longer matches anything fails, so
the lists only shrink.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "tensim"

#: Import prefixes each package (or module) must not use.
FORBIDDEN: dict[str, tuple[str, ...]] = {
    "tensim.physics": (
        "tensim.case",
        "tensim.io",
        "tensim.model",
        "tensim.solver",
        "tensim.commands",
        "tensim.api",
        "tensim.cli",
        "tensim.plots",
        "tensim.sweep",
        "yaml",
        "h5py",
        "matplotlib",
        "typer",
    ),
    "tensim.case": ("tensim.physics", "tensim.model", "tensim.solver", "tensim.io"),
    "tensim.solver": ("tensim.commands", "tensim.io"),
    "tensim.post": ("tensim.case",),
    "tensim.plots": ("tensim.case",),
}

#: (importing module, imported module) pairs still allowed: none left (add one only with the
#: reason beside it).
ALLOWED_IMPORTS: set[tuple[str, str]] = set()

#: Import cycles still allowed (as sets of modules): none.
ALLOWED_CYCLES: list[frozenset[str]] = []


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def imports_of(name: str) -> set[str]:
    """Every module ``name`` imports (absolute names; ``from pkg import sub`` is ``pkg.sub``
    when ``sub`` is a module of tensim)."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            for alias in node.names:
                sub = f"{module}.{alias.name}"
                found.add(sub if sub in MODULES else module)
    return found


def _matches(name: str, prefix: str) -> bool:
    return name == prefix or name.startswith(prefix + ".")


def violations() -> set[tuple[str, str]]:
    """(module, imported) pairs that break a rule of :data:`FORBIDDEN`."""
    bad = set()
    for name in MODULES:
        rules = [f for owner, f in FORBIDDEN.items() if _matches(name, owner)]
        for imported in imports_of(name):
            if any(_matches(imported, prefix) for forbidden in rules for prefix in forbidden):
                bad.add((name, imported))
    return bad


def import_cycles() -> list[frozenset[str]]:
    """Strongly connected components (more than one module) of the tensim import graph."""
    graph = {name: {m for m in imports_of(name) if m in MODULES and m != name} for name in MODULES}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    cycles: list[frozenset[str]] = []

    def visit(v: str) -> None:  # Tarjan's algorithm
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                component.add(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(frozenset(component))

    for name in graph:
        if name not in index:
            visit(name)
    return cycles


def test_layers_import_only_downwards():
    bad = violations() - ALLOWED_IMPORTS
    assert not bad, "imports against the data flow:\n" + "\n".join(
        f"  {module} imports {imported}" for module, imported in sorted(bad)
    )


def test_allow_list_has_no_stale_entries():
    stale = ALLOWED_IMPORTS - violations()
    assert not stale, f"remove from ALLOWED_IMPORTS (no longer imported): {sorted(stale)}"
    stale_cycles = set(ALLOWED_CYCLES) - set(import_cycles())
    assert not stale_cycles, f"remove from ALLOWED_CYCLES: {[sorted(c) for c in stale_cycles]}"


def test_no_import_cycles():
    cycles = [c for c in import_cycles() if c not in ALLOWED_CYCLES]
    assert not cycles, "import cycles:\n" + "\n".join(f"  {sorted(c)}" for c in cycles)


def test_the_test_sees_imports():
    """Guard against a test that cannot fail: known imports of each kind are found."""
    assert "tensim.physics.hydro" in imports_of("tensim.physics.drift")  # module level
    assert "tensim.model.waves" in imports_of("tensim.api")  # inside a function
    assert "tensim.model.platform" in imports_of("tensim.solver.platform_kernel")  # TYPE_CHECKING


@pytest.mark.parametrize("path", sorted((PACKAGE / "physics").glob("*.py")), ids=lambda p: p.name)
def test_physics_imports_no_io_libraries(path):
    libraries = {"yaml", "h5py", "matplotlib", "typer"}
    found = {m.split(".")[0] for m in imports_of(_module_name(path))} & libraries
    assert not found, f"{path.name} imports {sorted(found)}"


def test_importing_tensim_is_light():
    code = (
        "import sys, tensim, tensim.case.load; "
        "heavy = [m for m in ('matplotlib', 'capytaine', 'moorpy', 'dask', 'h5py', 'numba') "
        "if m in sys.modules]; print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
