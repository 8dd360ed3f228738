"""Golden files: the exact rendered output of a few systems in every format.

A change in how equations are simplified or printed shows up here as a readable diff. After an
intended change, regenerate with ``python -m pytest tests/test_goldens.py --update-goldens`` and
review the diff before committing.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from lagrange_cli.mechanics import derive
from lagrange_cli.model import load_system
from lagrange_cli.render import render

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "data" / "golden"
SYSTEMS = [
    "elastic_pendulum",
    "free_fall",
    "double_pendulum",
    "cartesian_pendulum",
    "atwood_machine",
    "chaplygin_sled",  # velocity constraints
]
EXTENSIONS = {"text": "txt", "latex": "tex", "json": "json", "markdown": "md"}


@pytest.mark.parametrize("fmt", sorted(EXTENSIONS))
@pytest.mark.parametrize("name", SYSTEMS)
def test_output_matches_golden(name: str, fmt: str, update_goldens: bool) -> None:
    output = render(derive(load_system(ROOT / "systems" / f"{name}.yaml")), fmt)
    golden = GOLDEN / f"{name}.{EXTENSIONS[fmt]}"
    if update_goldens:
        golden.parent.mkdir(parents=True, exist_ok=True)
        golden.write_text(output, encoding="utf-8")
    assert golden.exists(), f"missing {golden}; run with --update-goldens"
    assert output == golden.read_text(encoding="utf-8")


def test_seed_equations_are_matlab_clean() -> None:
    """The post's elastic pendulum: MATLAB's terms, with dots, coefficients first."""
    text = (GOLDEN / "elastic_pendulum.txt").read_text(encoding="utf-8")
    assert "  m·l̈ − m·l·θ̇² − m·g·cos(θ) + k·l = 0\n" in text
    assert "  l·θ̈ + 2·l̇·θ̇ + g·sin(θ) = 0\n" in text


def test_free_particle_equation_keeps_its_acceleration() -> None:
    text = (GOLDEN / "free_fall.txt").read_text(encoding="utf-8")
    x_ddot, y_ddot = "x\u0308", "y\u0308"  # combining diaeresis, as the output writes them
    assert f"  {x_ddot} = 0\n  {y_ddot} + g = 0\n" in text
