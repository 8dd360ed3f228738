"""``python -m build`` makes an sdist and a wheel that install into a fresh virtual environment
and run there, away from any checkout: ``lagrange derive --example ...`` on a shipped example,
``lagrange schema`` from the shipped schema's source."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from test_setup import project_copy

from lagrange_cli.json_schema import json_schema, to_text

pytestmark = [pytest.mark.setup, pytest.mark.timeout(900)]


def run(command: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run(
        command, cwd=cwd, env=env, capture_output=True, text=True, timeout=600, check=False
    )


def test_the_wheel_and_the_sdist_install_and_run(tmp_path: Path) -> None:
    pytest.importorskip("build")
    source = project_copy(tmp_path / "src")
    built = run([sys.executable, "-m", "build", "--outdir", str(tmp_path / "dist"), "."], source)
    assert built.returncode == 0, built.stderr[-3000:]
    (wheel,) = (tmp_path / "dist").glob("*.whl")
    (sdist,) = (tmp_path / "dist").glob("*.tar.gz")

    venv = tmp_path / "venv"
    made = run([sys.executable, "-m", "venv", str(venv)], tmp_path)
    assert made.returncode == 0, made.stderr
    pip, lagrange = str(venv / "bin" / "pip"), str(venv / "bin" / "lagrange")
    elsewhere = tmp_path / "elsewhere"  # no checkout here: only what the package ships
    elsewhere.mkdir()
    for package, how in ((wheel, []), (sdist, ["--force-reinstall", "--no-deps"])):
        installed = run([pip, "install", *how, str(package)], elsewhere)
        assert installed.returncode == 0, installed.stderr[-3000:]
        derived = run([lagrange, "derive", "--example", "elastic_pendulum", "--latex"], elsewhere)
        assert derived.returncode == 0, derived.stderr
        assert "\\ddot{l} &=" in derived.stdout and "\\begin{align*}" in derived.stdout
        unknown = run([lagrange, "derive", "--example", "nope"], elsewhere)
        assert unknown.returncode == 2
        assert "elastic_pendulum, elastic_pendulum_natural_length" in unknown.stderr
        schema = run([lagrange, "schema"], elsewhere)
        assert schema.stdout == to_text(json_schema())
        shipped = run(
            [
                str(venv / "bin" / "python"),
                "-c",
                "from importlib import resources; import lagrange_cli;"
                " print(resources.files('lagrange_cli').joinpath('data/system-file.schema.json')"
                ".read_text(), end='')",
            ],
            elsewhere,
        )
        assert shipped.stdout == to_text(json_schema()), shipped.stderr
