"""The import graph of the package points one way where it matters: the model and the modules
it builds on (3-D bodies, the dimensional check) never import each other in a cycle."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "lagrange_cli"


def _graph() -> dict[str, set[str]]:
    """Module → the package modules it imports anywhere (top level, TYPE_CHECKING, functions)."""
    graph: dict[str, set[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        module = ".".join(p for p in parts if p != "__init__")
        package = parts[:-1]
        deps: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.level:
                base = list(package[: len(package) - (node.level - 1)])
                if node.module:
                    deps.add(".".join([*base, node.module]))
                else:
                    deps.update(".".join([*base, a.name]) for a in node.names)
        graph[module] = deps
    return {m: {d for d in deps if d in graph} for m, deps in graph.items()}


def _reaches(graph: dict[str, set[str]], start: str, goal: str) -> bool:
    seen, todo = set(), [start]
    while todo:
        m = todo.pop()
        if m == goal:
            return True
        if m not in seen:
            seen.add(m)
            todo.extend(graph[m])
    return False


def test_the_graph_reader_sees_real_imports() -> None:
    graph = _graph()
    assert "rigid3d" in graph["model"]
    assert "units" in graph["model"]
    assert "bodies" in graph["rigid3d"]


def test_model_rigid3d_and_units_form_no_cycle() -> None:
    graph = _graph()
    for module in ("rigid3d", "units", "bodies", "schema", "expressions", "symbols"):
        assert not _reaches(graph, module, "model"), f"{module} imports model (a cycle)"


def test_every_subpackage_is_installed() -> None:
    """pyproject.toml lists the packages by name: a new subpackage missing there imports from a
    checkout but not from an installed wheel (``No module named 'lagrange_cli.layout'``)."""
    import tomllib

    config = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text(encoding="utf-8"))
    listed = set(config["tool"]["setuptools"]["packages"])
    found = {
        ".".join(("lagrange_cli", *p.parent.relative_to(PACKAGE).parts))
        for p in PACKAGE.rglob("__init__.py")
    }
    assert found <= listed, sorted(found - listed)
