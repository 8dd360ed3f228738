"""The command line: formats, output files, errors and exit statuses (CliRunner, stdout and
stderr apart)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from lagrange_cli import __version__
from lagrange_cli.cli import main

ROOT = Path(__file__).resolve().parent.parent
ELASTIC = str(ROOT / "systems" / "elastic_pendulum.yaml")

PENDULUM = """\
coordinates: [theta]
parameters: [m, l, g]
particles:
  bob: {mass: m, position: [l*sin(theta), -l*cos(theta)]}
potential: -m*g*l*cos(theta)
"""

SINGULAR = """\
coordinates: [x, y]
parameters: [m]
particles:
  a: {mass: m, position: [x]}
potential: y**2
"""


def run(*args: str, input: str | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args), input=input)
    return result.exit_code, result.stdout, result.stderr


def test_version() -> None:
    code, out, _ = run("--version")
    assert code == 0
    assert out.strip() == f"lagrange, version {__version__}"


def test_help_lists_exit_codes() -> None:
    code, out, _ = run("derive", "--help")
    assert code == 0
    assert "Exit status: 0 success" in out
    assert "--standalone" in out


def test_text_is_the_default_and_uses_dots() -> None:
    code, out, err = run("derive", ELASTIC)
    assert code == 0, err
    assert err == ""
    assert "  l̈ = l·θ̇² + g·cos(θ) − k·l/m" in out
    assert "  θ̈ = −(2·l̇·θ̇ + g·sin(θ))/l" in out
    assert "  m·l̈ − m·l·θ̇² − m·g·cos(θ) + k·l = 0" in out
    assert "  l·θ̈ + 2·l̇·θ̇ + g·sin(θ) = 0" in out


def test_latex_flag_equals_format_latex() -> None:
    _, a, _ = run("derive", ELASTIC, "--latex")
    _, b, _ = run("derive", ELASTIC, "--format", "latex")
    assert a == b
    assert "\\begin{align*}" in a
    assert "\\ddot{l} &= l \\dot{\\theta}^{2} + g \\cos\\theta - \\frac{k l}{m}" in a
    assert "\\frac{\\partial}{\\partial t}" not in a


def test_standalone_is_a_document() -> None:
    code, out, _ = run("derive", ELASTIC, "--standalone")
    assert code == 0
    assert out.startswith("\\documentclass{article}")
    assert "\\usepackage{amsmath}" in out
    assert out.rstrip().endswith("\\end{document}")


def test_standalone_with_json_is_a_usage_error() -> None:
    code, out, err = run("derive", ELASTIC, "--standalone", "--format", "json")
    assert code == 2
    assert out == ""
    assert "--standalone goes with LaTeX output" in err


def test_json_is_one_object_with_the_contract_keys() -> None:
    code, out, err = run("derive", ELASTIC, "--format", "json")
    assert code == 0, err
    data = json.loads(out)
    assert list(data)[:7] == [
        "name",
        "time",
        "coordinates",
        "parameters",
        "lagrangian",
        "equations",
        "accelerations",
    ]
    assert data["name"] == "elastic_pendulum"
    assert data["coordinates"] == ["l", "theta"]
    assert data["parameters"] == ["g", "k", "m"]
    assert data["accelerations"] == {
        "l": "g*cos(theta) - k*l/m + l*theta_dot**2",
        "theta": "-(g*sin(theta) + 2*l_dot*theta_dot)/l",
    }
    assert data["mass_matrix"] == [["m", "0"], ["0", "l**2*m"]]


def test_markdown_has_title_and_math_blocks() -> None:
    code, out, _ = run("derive", ELASTIC, "--format", "markdown")
    assert code == 0
    assert out.startswith("# Elastic pendulum\n")
    assert "$$" in out
    assert "| $m$ | 1 | kg | bob mass |" in out  # with its unit (issue 7)


def test_stdin_is_read_with_dash() -> None:
    code, out, err = run("derive", "-", "--format", "json", input=PENDULUM)
    assert code == 0, err
    assert json.loads(out)["accelerations"] == {"theta": "-g*sin(theta)/l"}
    assert json.loads(out)["name"] == "stdin"


def test_output_file_is_written_and_stdout_is_empty(tmp_path: Path) -> None:
    target = tmp_path / "out" / "ep.tex"
    code, out, err = run("derive", ELASTIC, "--latex", "-o", str(target))
    assert code == 0, err
    assert out == ""
    assert target.read_text(encoding="utf-8").startswith("% elastic_pendulum")
    assert [p.name for p in target.parent.iterdir()] == ["ep.tex"]  # no temporary left


def test_error_leaves_the_target_untouched(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("coordinates: [x]\npotentail: x\n", encoding="utf-8")
    target = tmp_path / "keep.txt"
    target.write_text("old contents", encoding="utf-8")
    code, out, err = run("derive", str(bad), "-o", str(target))
    assert code == 2
    assert out == ""
    assert err == f"{bad}:2:1: error: unknown key 'potentail' (did you mean 'potential'?)\n"
    assert target.read_text(encoding="utf-8") == "old contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "keep.txt"]


def test_every_error_of_a_file_in_one_pass(tmp_path: Path) -> None:
    bad = tmp_path / "many.yaml"
    bad.write_text(
        "coordinates: [x]\nmases: 1\nparticles:\n  a: {mass: m, postion: [x]}\nforce: {}\n",
        encoding="utf-8",
    )
    code, _, err = run("derive", str(bad))
    assert code == 2
    lines = err.splitlines()
    assert lines == [
        f"{bad}:2:1: error: unknown key 'mases'"
        " (docs/system-file.md lists the keys of a system file)",
        f"{bad}:4:6: error: particle 'a' has no 'position'",
        f"{bad}:4:16: error: unknown key of particle 'postion' (did you mean 'position'?)",
        f"{bad}:5:1: error: unknown key 'force' (did you mean 'forces'?)",
    ]


def test_missing_file_is_exit_2() -> None:
    code, out, err = run("derive", "no/such/file.yaml")
    assert code == 2
    assert out == ""
    assert err == "no/such/file.yaml: error: cannot read file: No such file or directory\n"


def test_singular_mass_matrix_warns_and_exits_0() -> None:
    code, out, err = run("derive", "-", "--format", "json", input=SINGULAR)
    assert code == 0
    assert json.loads(out)["accelerations"] is None
    assert json.loads(out)["solve_status"] == "singular"
    assert err.splitlines() == [
        "<stdin>:1:18: warning: coordinate y has no inertia: T does not depend on y_dot",
        "<stdin>: warning: the mass matrix is singular: the accelerations are not determined by"
        " these equations (a coordinate without inertia, or dependent coordinates); its null"
        " space is spanned by the coordinate y",
    ]


def test_solve_never_gives_the_mass_matrix_form() -> None:
    code, out, _ = run("derive", ELASTIC, "--solve", "never")
    assert code == 0
    assert "Mass-matrix form" in out
    assert "  M11 = m" in out
    assert "  M22 = m·l²" in out


def test_internal_error_is_exit_3_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    import lagrange_cli.mechanics as mechanics

    def boom(*args: object, **kwargs: object) -> None:
        raise RuntimeError("kaboom\nsecond line")

    monkeypatch.setattr(mechanics, "derive", boom)
    code, out, err = run("derive", ELASTIC)
    assert code == 3
    assert out == ""
    assert err == (
        "lagrange: internal error: RuntimeError: kaboom (run with --traceback for details)\n"
    )


def test_python_dash_m_runs_the_cli() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "lagrange_cli", "derive", ELASTIC, "--format", "json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["coordinates"] == ["l", "theta"]


def test_help_does_not_import_sympy() -> None:
    code = "import sys; from lagrange_cli.cli import main; sys.argv=['lagrange','--help']\n"
    code += "try:\n    main()\nexcept SystemExit:\n    pass\n"
    code += "assert 'sympy' not in sys.modules, 'sympy imported by --help'\n"
    code += "assert 'numpy' not in sys.modules, 'numpy imported by --help'\n"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_output_is_identical_across_hash_seeds() -> None:
    outputs = set()
    for seed in ("0", "1", "12345"):
        result = subprocess.run(
            [
                sys.executable,
                "-m",
                "lagrange_cli",
                "derive",
                str(ROOT / "systems" / "double_pendulum.yaml"),
                "--format",
                "json",
            ],
            capture_output=True,
            text=True,
            env={"PYTHONHASHSEED": seed, "PATH": "/usr/bin:/bin"},
            check=True,
        )
        outputs.add(result.stdout)
    assert len(outputs) == 1


def test_missing_numerics_extra_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    import lagrange_cli.mechanics as mechanics

    def needs_numpy(*args: object, **kwargs: object) -> None:
        raise ModuleNotFoundError("No module named 'numpy'", name="numpy")

    monkeypatch.setattr(mechanics, "derive", needs_numpy)
    code, out, err = run("derive", ELASTIC)
    assert code == 3
    assert out == ""
    assert err == (
        "lagrange: 'derive' needs numpy, which is not installed:"
        " pip install 'lagrange-cli[numerics]'\n"
    )
