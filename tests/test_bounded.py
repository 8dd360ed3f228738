"""Bounded work: no accepted file hangs a command; --timeout and the memory bound stop cleanly.

- Pathological but valid files (``tests/data/bounded/*.yaml``, each opening with a
  ``# outcome:`` line): ``lagrange check`` accepts each, and ``lagrange derive`` ends with the
  stated outcome — derived (exit 0, perhaps with a note) or refused at the expression that grew
  (exit 2, ``FILE:LINE:COL: error:``). Each runs in a subprocess under a hard timeout, so that
  a regression fails instead of hanging; the outcome is asserted, never the time.
- The size budgets of :mod:`lagrange_cli.limits` are checked before the work they bound.
- ``--timeout`` is tested deterministically: a phase made to sleep (in process), and a tiny
  timeout on a file known to take long (in a subprocess): exit 4, one line, no output file.
- The memory bound: ``MemoryError`` and the watchdog's stop are one line with exit 5.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import sympy as sp
from click.testing import CliRunner

from lagrange_cli import limits
from lagrange_cli.cli import EXIT_MEMORY, EXIT_TIMEOUT, main
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import derive
from lagrange_cli.model import parse_system
from lagrange_cli.trigpoly import Ring

ROOT = Path(__file__).resolve().parent.parent
BOUNDED = sorted((ROOT / "tests" / "data" / "bounded").glob("*.yaml"))
HARD_TIMEOUT = 120  # seconds: far beyond any outcome, so that only a hang reaches it


def outcome(path: Path) -> str:
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# outcome: "), f"{path.name} must open with '# outcome: ...'"
    return first.removeprefix("# outcome: ")


def run(*args: str, timeout: float = HARD_TIMEOUT) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "lagrange_cli", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        cwd=ROOT,
    )


def test_there_are_pathological_files() -> None:
    assert len(BOUNDED) >= 10


@pytest.mark.parametrize("path", BOUNDED, ids=lambda p: p.stem)
def test_pathological_file_is_accepted_by_check(path: Path) -> None:
    result = run("check", str(path))
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("path", BOUNDED, ids=lambda p: p.stem)
def test_pathological_file_ends_with_its_outcome(path: Path, tmp_path: Path) -> None:
    """``derive`` (default options) derives, or refuses at the expression that grew."""
    expected = outcome(path)
    target = tmp_path / "out.json"
    result = run("derive", str(path.relative_to(ROOT)), "--format", "json", "-o", str(target))
    rel = str(path.relative_to(ROOT))
    if expected.startswith("derived"):
        assert result.returncode == 0, result.stderr
        assert target.read_text(encoding="utf-8").startswith("{")
        note = expected.removeprefix("derived").strip(" ,")
        if note:
            assert note in result.stderr, result.stderr
    else:
        assert expected.startswith("refused "), expected
        assert result.returncode == 2, result.stderr
        lines = result.stderr.splitlines()
        assert len(lines) == 1, result.stderr
        assert lines[0].startswith(f"{rel}{expected.removeprefix('refused ')}"), lines[0]
        assert not target.exists()


def test_the_explicit_opt_in_is_bounded_by_the_same_budgets() -> None:
    """``--solve always`` falls back to the mass-matrix form past the budget, with a note."""
    path = ROOT / "tests" / "data" / "bounded" / "long_definition_chain.yaml"
    result = run("derive", str(path), "--solve", "always", "--format", "json")
    assert result.returncode == 0, result.stderr
    assert "explicit accelerations were not formed" in result.stderr
    assert '"accelerations": null' in result.stdout


# -- the budgets, checked before the work ---------------------------------------------------------
x, y = sp.symbols("x y", real=True)


def test_a_product_is_refused_before_it_is_computed() -> None:
    ring = Ring(state=[x, y], angles=[])
    a = ring.poly((x + y + 1) ** 12)  # 91 terms
    b = ring.power(a, 4)
    assert len(a) == 91 and len(b) == 1225
    with limits.metered() as meter, pytest.raises(limits.TooLarge) as error:
        ring.mul(ring.power(b, 2), ring.power(b, 2))  # (4 753 terms)² pairs
    assert "term products" in str(error.value)
    # refused at the charge: no product beyond the squares was formed
    assert meter.work <= limits.MAX_WORK + 4753**2


def test_terms_are_bounded_inside_a_product() -> None:
    ring = Ring(state=[x, y], angles=[])
    original = limits.MAX_TERMS
    limits.MAX_TERMS = 50
    try:
        with pytest.raises(limits.TooLarge, match="more than 50 terms"):
            ring.poly((x + y + 1) ** 12)
    finally:
        limits.MAX_TERMS = original


def test_a_too_large_definition_is_named_where_it_is_written() -> None:
    text = (
        "coordinates: [x, y]\n"
        "definitions:\n"
        "  a: (x + y + 1)**12\n"
        "  b: (a + x)**12\n"
        "particles: {p: {mass: 1, position: [b, y]}}\n"
    )
    with pytest.raises(InputError) as error:
        derive(parse_system(text, "f.yaml"))
    (diagnostic,) = error.value.diagnostics
    assert str(diagnostic).startswith(
        "f.yaml:4:6: error: definition 'b' needs more than 1,000,000 term products to expand"
    )


def test_the_budgets_do_not_change_ordinary_results() -> None:
    """The double pendulum's acceleration as the textbook writes it, under the budgets."""
    d = derive(parse_system((ROOT / "systems" / "double_pendulum.yaml").read_text(), "dp.yaml"))
    assert d.solve_status == "solved" and not any("budget" in n for n in d.notes)


# -- --timeout -----------------------------------------------------------------------------------
@pytest.fixture
def slow_form(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """Make the expansion of the Lagrangian sleep (a test-only stand-in for a slow file)."""
    from lagrange_cli import mechanics

    # warm up: the first command of a process imports SymPy's units while reading the file,
    # which alone can take longer than the short timeouts below
    warm = CliRunner().invoke(main, ["check", str(ROOT / "systems" / "simple_pendulum.yaml")])
    assert warm.exit_code == 0, warm.output
    original = mechanics._form

    def sleepy(*args: object, **kwargs: object) -> object:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:  # Python code, so the alarm can interrupt it
            time.sleep(0.01)
        return original(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(mechanics, "_form", sleepy)
    yield


@pytest.mark.parametrize(
    "command",
    [
        ["derive"],
        ["modes"],
        ["codegen", "--lang", "python"],
        ["simulate", "--t-end", "0.1"],
        ["animate"],
    ],
    ids=lambda c: c[0],
)
def test_timeout_stops_with_one_line_and_no_output(
    command: list[str], slow_form: None, tmp_path: Path
) -> None:
    path = str(ROOT / "systems" / "simple_pendulum.yaml")
    target = tmp_path / "out.txt"
    result = CliRunner().invoke(
        main, [*command, path, "--timeout", "0.5", "-o", str(target)], catch_exceptions=False
    )
    assert result.exit_code == EXIT_TIMEOUT, result.output
    assert result.stderr == (
        f"{path}: error: timed out after 0.5 s while expanding the Lagrangian\n"
    )
    assert result.stdout == ""
    assert not target.exists() and not list(tmp_path.iterdir())


def test_timeout_on_a_file_that_takes_long_in_a_subprocess(tmp_path: Path) -> None:
    path = "tests/data/bounded/long_definition_chain.yaml"
    target = tmp_path / "out.tex"
    result = run("derive", path, "--latex", "--timeout", "0.3", "-o", str(target), timeout=60)
    assert result.returncode == EXIT_TIMEOUT, result.stderr
    assert re.fullmatch(
        rf"{re.escape(path)}: error: timed out after 0\.3 s while [a-z][a-zA-Z –-]+\n",
        result.stderr,
    ), result.stderr
    assert not target.exists()


def test_check_takes_a_timeout_too(slow_form: None) -> None:
    result = CliRunner().invoke(
        main, ["check", str(ROOT / "systems"), "--timeout", "30"], catch_exceptions=False
    )
    assert result.exit_code == 0, result.output


def test_without_timeout_nothing_is_armed(slow_form: None) -> None:
    with limits.time_limit(None):
        assert limits.current_phase() == "starting up"


def test_timeout_and_exit_statuses_are_documented() -> None:
    result = CliRunner().invoke(main, ["derive", "--help"])
    assert "--timeout SECONDS" in result.output
    assert "4 timed out" in result.output and "5 out of memory" in result.output
    cli_doc = (ROOT / "docs" / "cli.md").read_text(encoding="utf-8")
    assert "--timeout" in cli_doc and "| 4 |" in cli_doc and "| 5 |" in cli_doc


# -- memory --------------------------------------------------------------------------------------
def test_memory_error_is_one_line(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    from lagrange_cli import mechanics

    def exhausted(*args: object, **kwargs: object) -> object:
        raise MemoryError

    monkeypatch.setattr(mechanics, "_form", exhausted)
    path = str(ROOT / "systems" / "simple_pendulum.yaml")
    result = CliRunner().invoke(main, ["derive", path, "-o", str(tmp_path / "x.txt")])
    assert result.exit_code == EXIT_MEMORY
    assert result.stderr == (
        f"{path}: error: ran out of memory (more than 2 GiB) while expanding the Lagrangian\n"
    )
    assert not list(tmp_path.iterdir())


@pytest.mark.skipif(not Path("/proc/self/statm").exists(), reason="needs /proc (Linux)")
def test_the_memory_watchdog_stops_the_main_thread() -> None:
    with (
        pytest.raises(limits.OutOfMemory, match=r"ran out of memory .* while holding on"),
        limits.memory_limit(limit=1),  # any process is above one byte
        limits.phase("holding on"),
    ):
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            time.sleep(0.01)


def test_timeout_in_a_call_that_never_returns_to_python(tmp_path: Path) -> None:
    """A stage stuck where the alarm cannot reach it (here: the alarm blocked, as inside a long
    C call) is still stopped, by the watchdog thread, with the same one line and exit status."""
    script = tmp_path / "stuck.py"
    script.write_text(
        "import signal, sys, time\n"
        "from lagrange_cli import mechanics\n"
        "from lagrange_cli.cli import main\n"
        "def stuck(*args, **kwargs):\n"
        "    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGALRM})\n"
        "    time.sleep(30)\n"
        "mechanics._form = stuck\n"
        "sys.argv = ['lagrange', 'derive', sys.argv[1], '--timeout', '0.5', '-o', sys.argv[2]]\n"
        "main()\n"
    )
    path = str(ROOT / "systems" / "simple_pendulum.yaml")
    target = tmp_path / "out.txt"
    result = subprocess.run(
        [sys.executable, str(script), path, str(target)],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=ROOT,
    )
    assert result.returncode == EXIT_TIMEOUT, result.stderr
    assert result.stderr == f"{path}: error: timed out after 0.5 s while expanding the Lagrangian\n"
    assert not target.exists()
