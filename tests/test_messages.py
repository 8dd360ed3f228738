"""Messages that name their thing: exact text, location and exit status (see also the golden
files ``tests/data/invalid/``: particle_without_mass, mass_negative, value_with_unit)."""

from __future__ import annotations

from pathlib import Path

from click.testing import CliRunner

from lagrange_cli.cli import main

ROOT = Path(__file__).resolve().parent.parent

DRIVEN = """\
coordinates: [theta]
parameters:
  m: {value: 1.0}
  l: {value: 1.0}
  g: {value: 9.81}
  tau0: {value: 0.5, positive: false}
  w: {value: 2.0}
particles: {bob: {mass: m, position: [l*sin(theta), -l*cos(theta)]}}
potential: -m*g*l*cos(theta)
forces: {theta: tau0*cos(w*t)}
initial: {theta: 0.1}
"""


def invoke(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def test_modes_names_the_parameter_that_stops_the_driving(tmp_path: Path) -> None:
    path = tmp_path / "driven.yaml"
    path.write_text(DRIVEN)
    code, out, err = invoke("modes", str(path))
    assert code == 2 and out == ""
    assert err == (
        f"{path}: error: the equations of motion depend explicitly on time (t): a driven or"
        " moving system has no fixed equilibria (stop the driving with --set tau0=0)\n"
    )
    code, out, err = invoke("modes", str(path), "--set", "tau0=0")
    assert code == 0, err
    assert "θ = 0   stable" in out and "With tau0 = 0 (--set)." in out


def test_modes_on_a_positive_amplitude_says_to_declare_it_first() -> None:
    code, _, err = invoke("modes", str(ROOT / "systems" / "kapitza_pendulum.yaml"))
    assert code == 2
    assert err.endswith(
        "(stop the driving with --set a=0, after giving 'a' 'positive: false' in the file)\n"
    )


UNITLESS = """\
coordinates: [x, theta, phi]
parameters: {m: 1, l: 1, g: 9.8}
definitions:
  px: x + l*sin(theta)
  turn: 2*phi
particles:
  cart: {mass: m, position: [x, 0]}
  bob: {mass: m, position: [px, -l*cos(theta) + cos(turn)]}
potential: -m*g*l*cos(theta)
"""


def test_strict_units_suggests_rad_for_an_angle_and_m_otherwise(tmp_path: Path) -> None:
    path = tmp_path / "u.yaml"
    path.write_text(UNITLESS)
    code, _, err = invoke("check", str(path), "--strict-units")
    assert code == 2
    lines = err.splitlines()
    assert lines[:3] == [
        f"{path}:1:15: error: coordinate 'x' has no unit (write coordinates as a mapping,"
        " 'x: {unit: m}'); terms with it are not checked",
        f"{path}:1:18: error: coordinate 'theta' has no unit (write coordinates as a mapping,"
        " 'theta: {unit: rad}'); terms with it are not checked",
        f"{path}:1:25: error: coordinate 'phi' has no unit (write coordinates as a mapping,"
        " 'phi: {unit: rad}'); terms with it are not checked",
    ]


def test_a_rigid_body_angle_is_an_angle(tmp_path: Path) -> None:
    path = tmp_path / "disc.yaml"
    path.write_text(
        "coordinates: [s, a]\nparameters: {m: 1, R: 1}\n"
        "rigid_bodies: {disc: {mass: m, position: [s, 0], inertia: m*R**2/2, angle: a}}\n"
    )
    code, _, err = invoke("check", str(path), "--strict-units")
    assert code == 2
    assert "'s: {unit: m}'" in err and "'a: {unit: rad}'" in err


# -- degenerate systems, named ----------------------------------------------------------------
DEGENERATE = """\
coordinates: [x, Y, Z]
parameters: {m: 1, k: 2}
particles:
  p: {mass: m, position: [x]}
potential: k*x**2/2 + k*Y**2/2
"""
NO_INERTIA = "{path}:1:18: warning: coordinate Y has no inertia: T does not depend on Y_dot"
NOWHERE = (
    "{path}:1:21: warning: coordinate Z appears nowhere: neither T, U nor a force depends on Z"
    " or Z_dot (remove it)"
)


def test_check_and_derive_name_a_coordinate_without_inertia(tmp_path: Path) -> None:
    path = tmp_path / "d.yaml"
    path.write_text(DEGENERATE)
    code, out, err = invoke("check", str(path))
    assert code == 0 and out == ""
    assert err.splitlines() == [NO_INERTIA.format(path=path), NOWHERE.format(path=path)]
    code, out, err = invoke("derive", str(path), "--format", "json")
    assert code == 0
    lines = err.splitlines()
    assert lines[:2] == [NO_INERTIA.format(path=path), NOWHERE.format(path=path)]
    assert lines[2].endswith("; its null space is spanned by the coordinates Y, Z")


def test_a_singular_mass_matrix_names_its_null_space(tmp_path: Path) -> None:
    # x and y enter only as x + y: T depends on x_dot + y_dot alone, so (1, -1) is null
    path = tmp_path / "s.yaml"
    path.write_text(
        "coordinates: [x, y, z]\nparameters: {m: 1}\n"
        "particles: {p: {mass: m, position: [x + y, z]}}\n"
    )
    code, _, err = invoke("derive", str(path))
    assert code == 0
    assert err.splitlines()[-1].endswith("its null space is spanned by the coordinates x, y")
    assert "has no inertia" not in err  # each has inertia; together they are dependent


def test_every_example_system_has_inertia_in_every_coordinate() -> None:
    from lagrange_cli.degenerate import coordinate_warnings
    from lagrange_cli.model import load_system

    for path in sorted((ROOT / "systems").glob("*.yaml")):
        assert coordinate_warnings(load_system(path)) == [], path


def test_the_equation_of_a_coordinate_without_inertia_stays_true() -> None:
    # k*Y = 0 says Y = 0; divided by the coordinate Y it would claim 1 = 0
    from lagrange_cli.mechanics import derive
    from lagrange_cli.model import parse_system

    d = derive(parse_system(DEGENERATE, "d.yaml"))
    _, Y, _ = d.state.q
    assert d.equations[1] == Y
    assert d.equations[2] == 0
