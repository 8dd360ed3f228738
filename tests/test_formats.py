"""Every example in ``systems/`` through every format.

LaTeX compiles with pdflatex, JSON expressions read back with ``sympy.parse_expr`` to the same
values, Markdown and text render deterministically."""

from __future__ import annotations

import functools
import json
import os
import random
import shutil
import subprocess
from pathlib import Path

import pytest
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system
from lagrange_cli.render import FORMATS, render

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))
IDS = [p.stem for p in SYSTEMS]


@functools.cache
def derivation(path: Path) -> Derivation:
    return derive(load_system(path))


def needs(tool: str) -> None:
    """Skip when ``tool`` is missing, except under CI, where a missing tool is a failure."""
    if shutil.which(tool) is None:
        if os.environ.get("CI"):
            pytest.fail(f"{tool} is required under CI (scripts/test.sh installs it)")
        pytest.skip(f"{tool} is not installed")


def test_there_are_enough_examples() -> None:
    assert len(SYSTEMS) >= 12


@pytest.mark.parametrize("path", SYSTEMS, ids=IDS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_every_format_renders(path: Path, fmt: str) -> None:
    text = render(derivation(path), fmt)
    assert text.endswith("\n")
    assert "Derivative(" not in text and "\\frac{\\partial" not in text
    assert text == render(derivation(path), fmt)  # deterministic within a process
    if fmt == "json":
        assert json.loads(text)["name"] == load_system(path).name


@pytest.mark.parametrize("path", SYSTEMS, ids=IDS)
def test_standalone_latex_compiles(path: Path, tmp_path: Path) -> None:
    needs("pdflatex")
    tex = tmp_path / "doc.tex"
    tex.write_text(render(derivation(path), "latex", standalone=True), encoding="utf-8")
    result = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stdout[-2000:]
    assert (tmp_path / "doc.pdf").stat().st_size > 1000


def _names(data: dict[str, object]) -> dict[str, sp.Symbol]:
    names = [data["time"], *data["coordinates"], *data["velocities"], *data["parameters"]]  # type: ignore[misc]
    names += [f"{q}_ddot" for q in data["coordinates"]]  # type: ignore[union-attr]
    names += list(data["multipliers"])  # type: ignore[call-overload]
    return {str(n): sp.Symbol(str(n)) for n in names}


@pytest.mark.parametrize("path", SYSTEMS, ids=IDS)
def test_json_expressions_read_back_to_the_same_values(path: Path) -> None:
    d = derivation(path)
    data = json.loads(render(d, "json"))
    local = _names(data)
    rng = random.Random(path.stem)
    ours = {s.name: s for e in [d.lagrangian, *d.equations] for s in e.free_symbols}
    point = {name: rng.uniform(0.5, 1.5) for name in local}

    def value_of_ours(expr: sp.Expr) -> complex:
        return complex(expr.subs({ours[n]: v for n, v in point.items() if n in ours}).evalf())

    def value_of_json(text: str) -> complex:
        assert "^" not in text
        parsed = parse_expr(text, local_dict=local)
        assert parsed.free_symbols <= set(local.values())
        return complex(parsed.subs({local[n]: v for n, v in point.items()}).evalf())

    pairs = [(d.lagrangian, data["lagrangian"])]
    pairs += list(zip(d.equations, data["equations"], strict=True))
    if d.accelerations is not None:
        for q in d.state.q:
            ours.update({s.name: s for s in d.accelerations[q].free_symbols})
            pairs.append((d.accelerations[q], data["accelerations"][q.name]))
    for expr, text in pairs:
        assert value_of_json(text) == pytest.approx(value_of_ours(expr), rel=1e-12, abs=1e-12)
