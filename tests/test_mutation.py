"""The CI part of the mutation testing: mutants of a small region of ``mechanics.py``.

The full run (``mutmut run``, docs/testing.md) takes hours on two cores and is run by hand. This
test runs mutmut on a copy of the tree, with ``only_mutate`` narrowed to ``mechanics.py`` and the
mutants of a few of its functions named, against the same fast physics subset
(``tests/test_core_oracles.py``), and asserts that every mutant is killed
but the known equivalent ones. A new survivor here means a change to the derivation core that no
test can see: add a test that fails on it (docs/testing.md says how to look at it).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: The region: the velocity "at rest" (the a⁰ of the projected equations, and the constraint
#: bias b), the kinetic energy and the sums of the general rule. Named by function, so the
#: region moves with the code.
REGION = [
    "lagrange_cli.mechanics.x__at_rest__mutmut_*",
    "lagrange_cli.mechanics.x_kinetic_energy__mutmut_*",
    "lagrange_cli.mechanics.x_add_into_copy__mutmut_*",
]

#: Survivors that cannot change any output (docs/testing.md lists them all, with reasons):
#: ``zip(..., strict=True)`` weakened to ``strict=False``/``None`` or dropped — the zipped
#: sequences always have the same length, so ``strict`` never fires; the default ``factor`` of
#: ``add_into_copy`` changed — every caller passes its factor.
EQUIVALENT = re.compile(r"strict|def add_into_copy\(p: Poly, q: Poly, factor")

# about a minute on two idle cores; the timeouts only guard against a hang on a loaded machine
pytestmark = [pytest.mark.mutation, pytest.mark.timeout(960)]


def _copy_tree(target: Path) -> None:
    for name in ("lagrange_cli", "tests", "systems"):
        shutil.copytree(
            ROOT / name, target / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc")
        )
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    narrowed, count = re.subn(
        r"only_mutate = \[[^\]]*\]", 'only_mutate = ["lagrange_cli/mechanics.py"]', text
    )
    assert count == 1, "pyproject.toml has no [tool.mutmut] only_mutate list"
    narrowed, count = re.subn(
        r"pytest_add_cli_args_test_selection = \[[^\]]*\]",
        'pytest_add_cli_args_test_selection = ["tests/test_core_oracles.py"]',
        narrowed,
    )
    assert count == 1, "pyproject.toml has no [tool.mutmut] test selection"
    (target / "pyproject.toml").write_text(narrowed, encoding="utf-8")


def _mutated_line(work: Path, name: str) -> str:
    shown = subprocess.run(
        [sys.executable, "-m", "mutmut", "show", name],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=60,
    )
    return " ".join(
        line for line in shown.stdout.splitlines() if line.startswith(("+", "-"))
    ).strip()


def test_mutants_of_a_mechanics_region_are_killed(tmp_path: Path) -> None:
    if shutil.which("mutmut") is None:
        pytest.skip("mutmut is not installed (pip install -e '.[test]')")
    work = tmp_path / "tree"
    work.mkdir()
    _copy_tree(work)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MUTANT_UNDER_TEST")}
    run = subprocess.run(
        [sys.executable, "-m", "mutmut", "run", "--max-children", "2", *REGION],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    listed = subprocess.run(
        [sys.executable, "-m", "mutmut", "results", "--all", "true"],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    statuses = dict(
        line.strip().rsplit(": ", 1) for line in listed.stdout.splitlines() if ": " in line
    )
    region = {
        name: status
        for name, status in statuses.items()
        if any(re.fullmatch(p.replace("*", ".*"), name) for p in REGION)
    }
    assert len(region) >= 25, f"too few mutants in the region: {region}"
    assert "not checked" not in region.values(), region
    survivors = [name for name, status in region.items() if status != "killed"]
    unexplained = []
    for name in survivors:
        line = _mutated_line(work, name)
        if not EQUIVALENT.search(line):
            unexplained.append(f"{name} ({region[name]}): {line}")
    assert not unexplained, "mutants no test kills:\n" + "\n".join(unexplained)
