"""The README's two Quick start commands, run as a user meets them on a stock Debian or Ubuntu.

The distribution's own ``/usr/bin/python3`` first on PATH, no virtual environment active, in a
fresh copy of the project: there ``pip install .`` outside a virtual environment is refused
(PEP 668), so the commands must make their own. The commands are read from README.md, so the
README and this test cannot drift apart.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DISTRIBUTION_PYTHON = Path("/usr/bin/python3")

pytestmark = [pytest.mark.setup, pytest.mark.timeout(1200)]


def quick_start() -> list[str]:
    """The shell commands of the README's Quick start, one per code block."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return [block.strip() for block in re.findall(r"```sh\n(.*?)```", section, flags=re.S)]


def test_quick_start_is_two_one_line_commands() -> None:
    commands = quick_start()
    assert len(commands) == 2
    assert all("\n" not in c for c in commands), commands
    install, test = commands
    assert "lagrange derive systems/elastic_pendulum.yaml --latex" in install
    assert test == "scripts/test.sh"


def externally_managed() -> bool:
    """Whether /usr/bin/python3 is a distribution's Python that refuses pip outside a venv."""
    if not DISTRIBUTION_PYTHON.exists():
        return False
    found = subprocess.run(
        [str(DISTRIBUTION_PYTHON), "-c", "import sysconfig; print(sysconfig.get_path('stdlib'))"],
        capture_output=True,
        text=True,
        check=True,
    )
    return (Path(found.stdout.strip()) / "EXTERNALLY-MANAGED").exists()


def project_copy(destination: Path) -> Path:
    """The project's tracked files (a fresh clone's worth), copied to ``destination``."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=False)
    if listed.returncode != 0:  # not a git checkout: copy the tree without local state
        shutil.copytree(
            ROOT,
            destination,
            ignore=shutil.ignore_patterns(
                ".venv", ".git", "build", "dist", "*.egg-info", ".*cache"
            ),
        )
        return destination
    for name in listed.stdout.decode().split("\0"):
        if name and (ROOT / name).is_file():
            target = destination / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target)
    return destination


def stock_environment() -> dict[str, str]:
    """The environment of a user on a stock system: the distribution's python3 first on PATH."""
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("VIRTUAL_ENV", "CONDA_PREFIX", "PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP")
        and not k.startswith("PYENV")
        and not k.startswith("PYTEST")
    }
    env["PATH"] = "/usr/bin:/bin"
    return env


@pytest.fixture(scope="module")
def stock_project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not externally_managed():
        pytest.skip("/usr/bin/python3 is not an externally managed distribution Python")
    return project_copy(tmp_path_factory.mktemp("stock") / "lagrange-cli")


def run(
    command: str, cwd: Path, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        ["bash", "-c", command],
        cwd=cwd,
        env={**stock_environment(), **(env or {})},
        capture_output=True,
        text=True,
        timeout=900,
        stdin=subprocess.DEVNULL,
    )


def test_readme_quick_start_on_the_distribution_python(stock_project: Path) -> None:
    """Both commands in order, as a user types them; one test, so they run in one place."""
    # What the Quick start works around: a bare 'pip install .' is refused here.
    refused = run("python3 -m pip install --dry-run --no-deps .", stock_project)
    assert refused.returncode != 0
    assert "externally-managed-environment" in refused.stdout + refused.stderr

    install, test = quick_start()
    result = run(install, stock_project)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "\\begin{align*}" in result.stdout
    assert "\\ddot{l} &=" in result.stdout and "\\ddot{\\theta} &=" in result.stdout
    venv_python = str(stock_project / ".venv" / "bin" / "python")
    base = python_says(venv_python, "import sys; print(sys.base_prefix)")
    assert base == "/usr"  # the venv is the distribution's Python's

    # scripts/test.sh with no venv active installs into .venv and runs pytest there: one small
    # test file here (its arguments go to pytest), not the whole suite again.
    result = run(f"{test} -n 0 -q -p no:cacheprovider tests/test_schema.py", stock_project)
    assert result.returncode == 0, (result.stdout + result.stderr)[-3000:]
    assert re.search(r"^\d+ passed", result.stdout, flags=re.M), result.stdout[-2000:]
    where = python_says(venv_python, "import pytest, jsonschema; print(pytest.__file__)")
    assert where.startswith(str(stock_project / ".venv"))

    # With a virtual environment active, scripts/test.sh uses it and makes no .venv.
    active = stock_project / "active-env"
    (stock_project / ".venv").rename(active)
    activated = {"VIRTUAL_ENV": str(active), "PATH": f"{active}/bin:/usr/bin:/bin"}
    result = run(
        f"{test} -n 0 -q -p no:cacheprovider tests/test_schema.py", stock_project, activated
    )
    assert result.returncode == 0, (result.stdout + result.stderr)[-3000:]
    assert re.search(r"^\d+ passed", result.stdout, flags=re.M)
    assert "creating .venv" not in result.stderr and not (stock_project / ".venv").exists()


def python_says(python: str, code: str) -> str:
    done = subprocess.run([python, "-c", code], capture_output=True, text=True, check=True)
    return done.stdout.strip()
