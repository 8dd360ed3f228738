"""``lagrange check``: validation without derivation, the same messages and exit codes as
``lagrange derive``, and the pre-commit hook that runs it."""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import pytest
import yaml
from click.testing import CliRunner

from lagrange_cli import batch, mechanics
from lagrange_cli.cli import main
from lagrange_cli.errors import Diagnostic, Location

ROOT = Path(__file__).resolve().parent.parent

GOOD = """\
coordinates: [x]
parameters: [m, k]
particles:
  a: {mass: m, position: [x]}
potential: k*x**2/2
"""

# two problems in one file, both reported
BAD = """\
coordinates: [x]
parameters: [m, k]
particles:
  a: {mass: m, position: [x]}
potential: k*x**2/2 + q
dissipation: x_dot**
"""


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture
def files(tmp_path: Path) -> Path:
    (tmp_path / "sub").mkdir()
    (tmp_path / "good.yaml").write_text(GOOD)
    (tmp_path / "sub" / "other.yml").write_text(GOOD.replace("k*x", "2*k*x"))
    (tmp_path / "bad.yaml").write_text(BAD)
    return tmp_path


def test_good_files_pass_silently(files: Path) -> None:
    code, out, err = run("check", str(files / "good.yaml"), str(files / "sub"))
    assert (code, out, err) == (0, "", "")


def test_verbose_names_each_file(files: Path) -> None:
    code, _, err = run("check", "-v", str(files / "good.yaml"), str(files / "sub"))
    assert code == 0
    assert err.splitlines() == [
        f"{files / 'good.yaml'}: ok",
        f"{files / 'sub' / 'other.yml'}: ok",
    ]


def test_errors_are_those_of_derive_and_exit_2(files: Path) -> None:
    bad = str(files / "bad.yaml")
    code, out, err = run("check", str(files / "good.yaml"), bad)
    assert code == 2
    assert out == ""
    derive_code, _, derive_err = run("derive", bad)
    assert derive_code == 2
    assert err == derive_err
    lines = err.splitlines()
    assert len(lines) == 2
    assert all(re.fullmatch(re.escape(bad) + r":\d+:\d+: error: .+", line) for line in lines)
    assert lines[0].startswith(f"{bad}:5:")
    assert "'q'" in lines[0]
    assert lines[1].startswith(f"{bad}:6:")


def test_every_bad_file_is_reported(files: Path) -> None:
    (files / "worse.yaml").write_text("coordinates: [x]\npotentail: x\n")
    code, _, err = run("check", str(files))
    assert code == 2
    assert [line.split(":")[0] for line in err.splitlines()] == [
        str(files / "bad.yaml"),
        str(files / "bad.yaml"),
        str(files / "worse.yaml"),
    ]
    assert f"{files / 'worse.yaml'}:2:1: error: unknown key 'potentail'" in err


def test_a_missing_file_and_no_arguments(tmp_path: Path) -> None:
    code, _, err = run("check", str(tmp_path / "nope.yaml"))
    assert (code, err) == (2, f"{tmp_path / 'nope.yaml'}: error: no such file or directory\n")
    code, _, err = run("check")
    assert code == 2
    assert "Missing argument 'PATHS...'" in err


def test_check_does_not_derive(files: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def fail(*args: Any, **kwargs: Any) -> None:
        raise AssertionError("derive was called")

    monkeypatch.setattr(mechanics, "derive", fail)
    assert run("check", str(files / "good.yaml"))[0] == 0


def test_every_example_in_systems_passes() -> None:
    code, _, err = run("check", str(ROOT / "systems"))
    assert (code, err) == (0, "")


def test_the_dimensional_check_is_made(tmp_path: Path) -> None:
    good = tmp_path / "units.yaml"
    good.write_text(
        GOOD.replace("[x]\n", "\n  x: {unit: m}\n", 1).replace(
            "[m, k]", "{m: {unit: kg}, k: {unit: N/m}}"
        )
    )
    assert run("check", str(good)) == (0, "", "")
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(good.read_text().replace("k*x**2/2", "k*x**2/2 + m*x"))
    code, _, err = run("check", str(wrong))
    assert code == 2
    assert err == CliRunner().invoke(main, ["derive", str(wrong)]).stderr
    assert err.startswith(f"{wrong}:6:23: error: term 'm*x' of potential has dimension mass*length")
    plain = tmp_path / "plain.yaml"
    plain.write_text(GOOD)
    assert run("check", str(plain)) == (0, "", "")
    code, _, err = run("check", "--strict-units", str(good), str(plain))
    assert code == 2
    assert err.startswith(f"{plain}:1:")
    assert err == CliRunner().invoke(main, ["derive", "--strict-units", str(plain)]).stderr


def test_extra_checks_run_after_loading(files: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The place where issue 7's dimensional check plugs in."""

    def units(system: Any) -> Iterable[Diagnostic]:
        where = Location(system.source.name, 5, 12)
        severity = "warning" if system.name == "good" else "error"
        return [Diagnostic(where, f"{system.name}: mismatched units", severity)]

    monkeypatch.setattr(batch, "SYSTEM_CHECKS", [units])
    good = str(files / "good.yaml")
    code, _, err = run("check", good)
    assert (code, err) == (0, f"{good}:5:12: warning: good: mismatched units\n")
    other = str(files / "sub" / "other.yml")
    code, _, err = run("check", other)
    assert (code, err) == (2, f"{other}:5:12: error: other: mismatched units\n")


def test_pre_commit_hook_runs_lagrange_check() -> None:
    hooks = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    assert isinstance(hooks, list) and len(hooks) == 1
    hook = hooks[0]
    assert hook["id"] == "lagrange-check"
    assert hook["entry"] == "lagrange check"
    assert hook["language"] == "python"
    assert set(hook) <= {"id", "name", "description", "entry", "language", "files", "types"}
    files = re.compile(hook["files"])
    assert files.search("systems/pendulum.yaml") and files.search("a/systems/b/c.yml")
    assert not files.search(".github/workflows/ci.yml")
    assert not files.search(".pre-commit-config.yaml")
    assert main.get_command(None, "check") is not None  # type: ignore[arg-type]
