"""Units (issue 7): unit strings, the file forms that declare them, and the dimensional check.

Files in tests/data/units/ state their expected diagnostics in leading ``# expect:`` lines
(LINE:COL: severity: message); the locations there were counted by hand.
"""

from __future__ import annotations

import json
import math
import textwrap
from fractions import Fraction
from pathlib import Path

import pytest
from click.testing import CliRunner

from lagrange_cli.cli import main
from lagrange_cli.errors import InputError, Location
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.units import (
    DIMENSIONLESS,
    ENERGY,
    LENGTH,
    Dimension,
    check_dimensions,
    parse_unit,
    velocity_unit,
)

DATA = Path(__file__).parent / "data" / "units"
SYSTEMS = Path(__file__).parent.parent / "systems"
FORCE = Dimension.of(mass=1, length=1, time=-2)


def expected_diagnostics(path: Path) -> list[str]:
    prefix = "# expect: "
    return [
        line[len(prefix) :] for line in path.read_text().splitlines() if line.startswith(prefix)
    ]


def diagnostics_of(text: str, filename: str = "s.yaml", strict: bool = False) -> list[str]:
    system = parse_system(textwrap.dedent(text), filename)
    return [str(d) for d in check_dimensions(system, strict)]


def load_error(text: str) -> list[str]:
    with pytest.raises(InputError) as info:
        parse_system(textwrap.dedent(text), "s.yaml")
    return [str(d) for d in info.value.diagnostics]


# -- unit strings ---------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("a", "b"),
    [
        ("N", "kg*m/s^2"),
        ("N", "kg*m*s^-2"),
        ("N", "kg * m / s**2"),
        ("J", "N*m"),
        ("J", "kg*(m/s)^2"),
        ("W", "J/s"),
        ("Pa", "N/m^2"),
        ("Hz", "1/s"),
        ("N/m", "kg/s^2"),
        ("N*m/rad", "J"),
        ("deg", "rad"),
        ("rad", "1"),
        ("dimensionless", "1"),
        ("m^(1/2)*m^(1/2)", "m"),
        ("m^(-1)", "1/m"),
        ("kg·m²".replace("²", "^2"), "kg*m^2"),
    ],
)
def test_equivalent_spellings_have_one_dimension(a: str, b: str) -> None:
    assert parse_unit(a).dimension == parse_unit(b).dimension


@pytest.mark.parametrize(
    ("text", "dimension", "factor"),
    [
        ("kg", Dimension.of(mass=1), 1.0),
        ("g", Dimension.of(mass=1), 1e-3),
        ("mg", Dimension.of(mass=1), 1e-6),
        ("m", LENGTH, 1.0),
        ("cm", LENGTH, 1e-2),
        ("mm", LENGTH, 1e-3),
        ("km", LENGTH, 1e3),
        ("um", LENGTH, 1e-6),
        ("µm", LENGTH, 1e-6),
        ("s", Dimension.of(time=1), 1.0),
        ("ms", Dimension.of(time=1), 1e-3),
        ("min", Dimension.of(time=1), 60.0),
        ("h", Dimension.of(time=1), 3600.0),
        ("kN", FORCE, 1e3),
        ("N", FORCE, 1.0),
        ("J", ENERGY, 1.0),
        ("kJ", ENERGY, 1e3),
        ("MPa", Dimension.of(mass=1, length=-1, time=-2), 1e6),
        ("hPa", Dimension.of(mass=1, length=-1, time=-2), 1e2),
        ("kHz", Dimension.of(time=-1), 1e3),
        ("rad", DIMENSIONLESS, 1.0),
        ("mrad", DIMENSIONLESS, 1e-3),
        ("deg", DIMENSIONLESS, math.pi / 180),
        ("g/cm^3", Dimension.of(mass=1, length=-3), 1e3),
        ("km/h", Dimension.of(length=1, time=-1), 1000 / 3600),
        ("kilometer", LENGTH, 1e3),
        ("millisecond", Dimension.of(time=1), 1e-3),
    ],
)
def test_prefixes_and_factors(text: str, dimension: Dimension, factor: float) -> None:
    unit = parse_unit(text)
    assert unit.dimension == dimension
    assert unit.factor == pytest.approx(factor, rel=1e-12)


def test_dimension_formula_and_names() -> None:
    assert ENERGY.formula() == "mass*length^2/time^2"
    assert ENERGY.describe() == "mass*length^2/time^2 (energy)"
    assert ENERGY.expected() == "energy (mass*length^2/time^2)"
    assert FORCE.describe() == "mass*length/time^2 (force)"
    assert Dimension.of(time=-1).formula() == "1/time"
    assert Dimension.of(mass=1, length=-1, time=-2).formula() == "mass/(length*time^2)"
    assert (LENGTH ** Fraction(1, 2)).formula() == "length^(1/2)"
    assert DIMENSIONLESS.describe() == "dimensionless"
    assert LENGTH.describe() == "length"


def where(offset: int) -> Location:
    return Location("f.yaml", 3, 10 + offset)


@pytest.mark.parametrize(
    ("text", "column", "message"),
    [
        ("foo", 10, "'foo' is not a unit;"),
        ("kg*sec", 13, "'sec' is not a unit (did you mean 's'?)"),
        ("kgg", 10, "'kgg' is not a unit"),
        ("kkg", 10, "'kkg' is not a unit"),
        ("Newton", 10, "'Newton' is not a unit (did you mean 'newton'?)"),
        ("", 10, "unit is empty (write '1' for a dimensionless quantity)"),
        ("m/", 12, "unit 'm/' ends too early"),
        ("m^", 12, "an exponent must be an integer, or a fraction like (1/2)"),
        ("m^x", 12, "an exponent must be an integer, or a fraction like (1/2)"),
        ("m^1.5", 13, "unexpected '.' in unit 'm^1.5'"),
        ("m^(1/0)", 14, "division by zero in an exponent"),
        ("m^100", 12, "exponent larger than 12"),
        ("2*m", 10, "a unit cannot contain the number 2 (only '1')"),
        ("(m", 12, "missing ')' in unit"),
        ("kg m", 13, "use '*' between units in unit 'kg m'"),
        ("m; s", 11, "unexpected ';' in unit 'm; s'"),
        ("__import__('os')", 21, "unexpected ''' in unit"),
        ("__import__", 10, "'__import__' is not a unit"),
        ("m.__class__", 11, "unexpected '.' in unit 'm.__class__'"),
    ],
)
def test_strings_that_are_not_units(text: str, column: int, message: str) -> None:
    with pytest.raises(InputError) as info:
        parse_unit(text, where)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.location.column == column
    assert diagnostic.message.startswith(message)


def test_velocity_units() -> None:
    assert velocity_unit("m") == "m/s"
    assert velocity_unit("rad", "ms") == "rad/ms"
    assert velocity_unit("m^2") == "m^2/s"
    assert velocity_unit("N*m") == "(N*m)/s"
    assert velocity_unit("1") == "1/s"
    assert parse_unit(velocity_unit("kg*m", "s")).dimension == Dimension.of(
        mass=1, length=1, time=-1
    )


# -- the file forms ----------------------------------------------------------------------------
ELASTIC = """\
time: {name: t, unit: s}
coordinates:
  l: {unit: m, description: spring length}
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  k: {value: 40, unit: N/m}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y + k*l^2/2
"""


def test_mapping_forms_give_units_and_the_same_system() -> None:
    system = parse_system(ELASTIC, "elastic.yaml")
    assert system.units == {
        "t": "s",
        "l": "m",
        "theta": "rad",
        "l_dot": "m/s",
        "theta_dot": "rad/s",
        "m": "kg",
        "g": "m/s^2",
        "k": "N/m",
    }
    assert [p.unit for p in system.parameters] == ["kg", "m/s^2", "N/m"]
    assert [q.name for q in system.coordinates] == ["l", "theta"]
    plain = parse_system(
        "coordinates: [l, theta]\nparameters: {m: 1.0, g: 9.81, k: 40}\n"
        + ELASTIC[ELASTIC.index("definitions:") :],
        "plain.yaml",
    )
    assert plain.units == {}
    assert plain.potential == system.potential
    assert check_dimensions(system) == []
    assert check_dimensions(system, strict=True) == []


def test_time_as_a_plain_name_has_seconds() -> None:
    system = parse_system(ELASTIC.replace("time: {name: t, unit: s}", "time: tau"), "e.yaml")
    assert system.units["tau"] == "s"
    system = parse_system(ELASTIC.replace("{name: t, unit: s}", "{name: t, unit: ms}"), "e.yaml")
    assert system.units["l_dot"] == "m/ms"


def test_a_unit_of_time_that_is_not_a_time() -> None:
    assert load_error(ELASTIC.replace("unit: s}", "unit: m}")) == [
        "s.yaml:1:23: error: the unit of time must be a time (s, ms, min, ...), but 'm' is length"
    ]


def test_bad_unit_strings_in_a_file_are_located() -> None:
    errors = load_error(ELASTIC.replace("m/s^2", "m/sec^2").replace("unit: rad", "unit: radians"))
    assert errors == [
        "s.yaml:4:17: error: 'radians' is not a unit (did you mean 'rad'?); units are SI"
        " symbols with optional prefixes (kg, m, cm, s, ms, N, J, W, Pa, Hz, rad, deg, ...),"
        " combined with *, /, ^",
        "s.yaml:7:28: error: 'sec' is not a unit (did you mean 's'?); units are SI symbols with"
        " optional prefixes (kg, m, cm, s, ms, N, J, W, Pa, Hz, rad, deg, ...), combined with"
        " *, /, ^",
    ]


def test_mixed_coordinate_forms_are_refused() -> None:
    mixed = "coordinates:\n  - l: {unit: m}\n  - theta\nkinetic: l_dot^2\n"
    assert load_error(mixed) == [
        "s.yaml:2:5: error: 'coordinates' mixes the list form ('- theta') and the mapping form:"
        " to give units, write every coordinate as 'name: {unit: ...}' under 'coordinates:',"
        " without '-'; or list plain names"
    ]
    listed = "coordinates:\n  - l: {unit: m}\n  - theta: {unit: rad}\nkinetic: l_dot^2\n"
    assert load_error(listed) == [
        "s.yaml:2:5: error: a list of coordinates holds plain names: to give units, write every"
        " coordinate as 'name: {unit: ...}' under 'coordinates:', without '-'; or list plain"
        " names"
    ]


def test_coordinate_mapping_keys_are_checked() -> None:
    errors = load_error("coordinates:\n  l: {units: m}\n  x: 3\nkinetic: l_dot^2\n")
    assert errors == [
        "s.yaml:2:7: error: unknown key of a coordinate 'units' (did you mean 'unit'?)",
        "s.yaml:3:6: error: expected a mapping {unit, description}, got a number",
    ]
    system = parse_system("coordinates:\n  l:\n  x: {description: across}\nkinetic: l_dot^2\n")
    assert [q.name for q in system.coordinates] == ["l", "x"]
    assert system.units == {}


# -- the dimensional check ------------------------------------------------------------------------
@pytest.mark.parametrize("path", sorted(DATA.glob("*.yaml")), ids=lambda p: p.stem)
def test_dimensional_errors_at_their_terms(path: Path) -> None:
    expected = expected_diagnostics(path)
    assert expected, f"{path.name} states no '# expect:' line"
    system = load_system(path)
    got = [str(d).removeprefix(f"{path}:") for d in check_dimensions(system)]
    assert got == expected


def test_post_pendulum_is_rejected_at_its_potential() -> None:
    path = DATA / "post_pendulum.yaml"
    lines = path.read_text().splitlines()
    line = next(i for i, text in enumerate(lines, 1) if text.startswith("potential:"))
    column = lines[line - 1].index("m*g*cos(theta)") + 1
    result = CliRunner().invoke(main, ["derive", str(path)])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        f"{path}:{line}:{column}: error: term 'm*g*cos(theta)' of potential has dimension"
        " mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor"
        " of length?\n"
    )
    fixed = path.read_text().replace("m*g*cos(theta)", "-m*g*l*cos(theta)")
    assert diagnostics_of(fixed) == []


def test_every_term_is_reported() -> None:
    text = """\
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}, v: {value: 1, unit: m/s}}
    kinetic: m*x_dot^2/2
    potential: k*x + k*x^2/2 + m*v + m*v^2/2
    """
    assert diagnostics_of(text) == [
        "s.yaml:4:12: error: term 'k*x' of potential has dimension mass*length/time^2 (force);"
        " expected energy (mass*length^2/time^2); missing a factor of length?",
        "s.yaml:4:28: error: term 'm*v' of potential has dimension mass*length/time (momentum);"
        " expected energy (mass*length^2/time^2); missing a factor of length/time (velocity)?",
    ]


def test_quoted_expressions_and_signs() -> None:
    text = """\
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}}
    kinetic: m*x_dot^2/2
    potential: "k*x^2/2 - k*x"
    """
    assert diagnostics_of(text) == [
        "s.yaml:4:23: error: term 'k*x' of potential has dimension mass*length/time^2 (force);"
        " expected energy (mass*length^2/time^2); missing a factor of length?"
    ]
    leading = text.replace('"k*x^2/2 - k*x"', "-k*x + k*x^2/2")
    assert diagnostics_of(leading)[0].startswith("s.yaml:4:13: error: term 'k*x' of potential")


def test_numbers_and_zero_in_sums() -> None:
    base = """\
    coordinates: {x: {unit: m}, phi: {unit: deg}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}, l0: {value: 1, unit: m}}
    kinetic: m*x_dot^2/2 + 0
    potential: POTENTIAL
    """
    ok = ["k*(x - l0)^2/2", "k*l0^2*(1 - cos(phi))", "0", "k*x^2*(2 + sin(phi)^2)", "k*x^2/2 - 0"]
    for potential in ok:
        assert diagnostics_of(base.replace("POTENTIAL", potential)) == [], potential
    assert diagnostics_of(base.replace("POTENTIAL", "k*(x - 1)^2/2")) == [
        "s.yaml:4:19: error: term '1' of the sum 'x - 1' has dimension dimensionless;"
        " the other terms have length; missing a factor of length?"
    ]


def test_derivatives_and_roots() -> None:
    text = """\
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}, c: {value: 1, unit: kg/s}}
    definitions:
      v: diff(x, t)
      w: diff(x^2, t)/(2*x)
      r: sqrt(x^2 + (c/k)^2*v^2)
    kinetic: m*v*w/2
    potential: k*r^2/2 + m*w^2
    dissipation: c*Abs(v)^2/2
    """
    assert diagnostics_of(text) == []
    wrong = text.replace("m*w^2", "m*w")
    assert diagnostics_of(wrong) == [
        "s.yaml:8:22: error: term 'm*w' of potential has dimension mass*length/time (momentum);"
        " expected energy (mass*length^2/time^2); missing a factor of length/time (velocity)?"
    ]


def test_forces_on_angles_are_torques() -> None:
    text = """\
    coordinates: {theta: {unit: deg}, x: {unit: mm}}
    parameters: {m: {value: 1, unit: g}, tau: {value: 1, unit: N*m}, F: {value: 1, unit: kN}}
    kinetic: m*x_dot^2/2 + m*x^2*theta_dot^2
    forces: {theta: tau*cos(theta), x: F*sin(theta)}
    """
    assert diagnostics_of(text) == []


def test_inertia_and_orientation_of_3d_bodies() -> None:
    text = """\
    coordinates: {phi: {unit: rad}, theta: {unit: rad}, psi: {unit: rad}}
    parameters: {m: {value: 1, unit: kg}, J: {value: 1, unit: kg*m^2}, l: {value: 1, unit: m}}
    rigid_bodies:
      top:
        mass: m
        position: [0, 0, l]
        inertia: [J, J, m]
        orientation: {sequence: ZXZ, angles: [phi, theta, l]}
    """
    got = diagnostics_of(text)
    assert got == [
        "s.yaml:7:21: error: term 'm' of inertia of 'top' has dimension mass; expected moment of"
        " inertia (mass*length^2); missing a factor of length^2?",
        "s.yaml:8:55: error: term 'l' of orientation of 'top' has dimension length; expected"
        " dimensionless; one factor of length too many?",
    ]


# -- names without units -----------------------------------------------------------------------
PARTIAL = """\
coordinates:
  x: {unit: m}
  y:
parameters:
  m: {value: 1, unit: kg}
  k: 40
kinetic: m*(x_dot^2 + y_dot^2)/2
potential: k*(x^2 + y^2)/2
"""


def test_names_without_units_are_warned_about_once() -> None:
    system = parse_system(PARTIAL, "p.yaml")
    diagnostics = check_dimensions(system)
    assert [str(d) for d in diagnostics] == [
        "p.yaml:3:3: warning: coordinate 'y' has no unit (write coordinates as a mapping,"
        " 'y: {unit: m}'); terms with it are not checked",
        "p.yaml:6:3: warning: parameter 'k' has no unit (give 'unit: ...', or 'unit: 1' if it is"
        " dimensionless); terms with it are not checked",
    ]
    strict = check_dimensions(system, strict=True)
    assert [d.severity for d in strict] == ["error", "error"]
    assert [d.message for d in strict] == [d.message for d in diagnostics]


def test_unknown_dimensions_do_not_cascade() -> None:
    # 'k' has no unit: k*x is not compared, but the sum x + m still is
    text = PARTIAL.replace("k*(x^2 + y^2)/2", "k*x + k*(x + m)")
    assert [d.message for d in check_dimensions(parse_system(text)) if d.severity == "error"] == [
        "term 'm' of the sum 'x + m' has dimension mass; the other terms have length"
    ]


def test_files_without_units_are_unchanged() -> None:
    text = "coordinates: [x]\nparameters: [m, k]\nkinetic: m*x_dot^2/2\npotential: k*x\n"
    system = parse_system(text, "plain.yaml")
    assert system.units == {}
    assert check_dimensions(system) == []
    assert [str(d) for d in check_dimensions(system, strict=True)] == [
        "plain.yaml:1:15: error: coordinate 'x' has no unit (write coordinates as a mapping,"
        " 'x: {unit: m}'); terms with it are not checked",
        "plain.yaml:2:14: error: parameter 'm' has no unit (give 'unit: ...', or 'unit: 1' if it"
        " is dimensionless); terms with it are not checked",
        "plain.yaml:2:17: error: parameter 'k' has no unit (give 'unit: ...', or 'unit: 1' if it"
        " is dimensionless); terms with it are not checked",
    ]


# -- the command line ---------------------------------------------------------------------------
def write(tmp_path: Path, text: str, name: str = "s.yaml") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_derive_warns_for_missing_units_and_strict_refuses(tmp_path: Path) -> None:
    path = write(tmp_path, PARTIAL)
    result = CliRunner().invoke(main, ["derive", path, "--format", "json"])
    assert result.exit_code == 0, result.stderr
    assert result.stderr.count(": warning: ") == 2
    assert f"{path}:3:3: warning: coordinate 'y' has no unit" in result.stderr
    data = json.loads(result.stdout)
    assert data["units"] == {"t": "s", "x": "m", "x_dot": "m/s", "m": "kg"}
    out = tmp_path / "out.json"
    result = CliRunner().invoke(main, ["derive", path, "--strict-units", "-o", str(out)])
    assert result.exit_code == 2
    assert result.stderr.count(": error: ") == 2
    assert not out.exists()


def test_derive_of_a_file_without_units_says_nothing_about_units(tmp_path: Path) -> None:
    path = write(tmp_path, "coordinates: [x]\nparameters: [m]\nkinetic: m*x_dot^2/2\n")
    result = CliRunner().invoke(main, ["derive", path, "--format", "json"])
    assert result.exit_code == 0
    assert "unit" not in result.stderr
    assert json.loads(result.stdout)["units"] == {}


def test_markdown_parameter_table_has_units(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        ELASTIC.replace(
            "k: {value: 40, unit: N/m}", "k: {value: 40, unit: N/m, description: stiffness}"
        ),
    )
    result = CliRunner().invoke(main, ["derive", path, "--format", "markdown"])
    assert result.exit_code == 0, result.stderr
    assert "| parameter | value | unit | description |" in result.stdout
    assert "| $k$ | 40 | N/m | stiffness |" in result.stdout
    plain = write(
        tmp_path, "coordinates: [x]\nparameters: {m: 2}\nkinetic: m*x_dot^2/2\n", "p.yaml"
    )
    result = CliRunner().invoke(main, ["derive", plain, "--format", "markdown"])
    assert "| parameter | value | description |" in result.stdout


def test_latex_standalone_parameter_table(tmp_path: Path) -> None:
    path = write(tmp_path, ELASTIC)
    result = CliRunner().invoke(main, ["derive", path, "--latex", "--standalone"])
    assert result.exit_code == 0, result.stderr
    assert "\\begin{tabular}{lllp{" in result.stdout  # the description wraps to the room left
    assert "$g$ & 9.81 & $\\mathrm{m/s^{2}}$ &  \\\\" in result.stdout


# -- the examples -------------------------------------------------------------------------------
@pytest.mark.parametrize("path", sorted(SYSTEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_example_declares_units_and_passes_strictly(path: Path) -> None:
    system = load_system(path)
    assert system.units, f"{path.name} declares no units"
    assert [str(d) for d in check_dimensions(system, strict=True)] == []


@pytest.mark.parametrize("path", sorted(SYSTEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_a_wrong_factor_in_an_example_is_caught(path: Path) -> None:
    """The check is not vacuous on the examples: a potential times a time is refused."""
    text = path.read_text()
    lines = text.splitlines()
    line = next((i for i, t in enumerate(lines, 1) if t.startswith("potential: ")), None)
    if line is None:
        pytest.skip("no potential")
    lines[line - 1] = f"potential: ({lines[line - 1].removeprefix('potential: ')})*t"
    diagnostics = check_dimensions(parse_system("\n".join(lines), path.name), strict=True)
    assert [(d.location.line, d.location.column, d.severity) for d in diagnostics] == [
        (line, 12, "error")
    ]
    assert "of potential has dimension" in diagnostics[0].message
    assert diagnostics[0].message.endswith("; missing a factor of 1/time?")


def test_a_sum_inside_a_product_learns_its_dimension_from_the_product() -> None:
    base = """\
    coordinates: {x: {unit: m}, y: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}, g: {value: 1, unit: m/s^2}}
    kinetic: m*(x_dot^2 + y_dot^2)/2
    potential: POTENTIAL
    """
    # two terms, one wrong: a majority cannot tell which; the energy around the sum can
    assert diagnostics_of(base.replace("POTENTIAL", "(k*x + m*g*x)/2")) == [
        "s.yaml:4:13: error: term 'k*x' of the sum 'k*x + m*g*x' has dimension"
        " mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor"
        " of length?"
    ]
    assert diagnostics_of(base.replace("POTENTIAL", "(m*g*y - k*x)*3")) == [
        "s.yaml:4:21: error: term 'k*x' of the sum 'm*g*y - k*x' has dimension"
        " mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor"
        " of length?"
    ]
    # a consistent sum under a wrong factor: one error, at the whole term
    assert diagnostics_of(base.replace("POTENTIAL", "m*(x^2 + y^2)/2")) == [
        "s.yaml:4:12: error: term 'm*(x^2 + y^2)/2' of potential has dimension mass*length^2"
        " (moment of inertia); expected energy (mass*length^2/time^2); missing a factor of"
        " 1/time^2?"
    ]
    # three dimensions in one sum, nothing around it to tell: the majority wins
    assert diagnostics_of(base.replace("POTENTIAL", "k*x^2*cos(x/y + x + m + x)")) == [
        "s.yaml:4:22: error: argument 'x/y + x + m + x' of cos has dimension length; expected"
        " dimensionless (an angle in rad or deg, or a ratio); one factor of length too many?",
        "s.yaml:4:22: error: term 'x/y' of the sum 'x/y + x + m + x' has dimension"
        " dimensionless; most terms have length; missing a factor of length?",
        "s.yaml:4:32: error: term 'm' of the sum 'x/y + x + m + x' has dimension mass;"
        " most terms have length",
    ]


def test_check_command_runs_the_dimensional_check(tmp_path: Path) -> None:
    path = DATA / "post_pendulum.yaml"
    result = CliRunner().invoke(main, ["check", str(path)])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(
        f"{path}:11:12: error: term 'm*g*cos(theta)' of potential has dimension"
    )
    partial = write(tmp_path, PARTIAL)
    result = CliRunner().invoke(main, ["check", partial])
    assert result.exit_code == 0
    assert result.stderr.count(": warning: ") == 2
    result = CliRunner().invoke(main, ["check", "--strict-units", partial])
    assert result.exit_code == 2
    assert result.stderr.count(": error: ") == 2


def test_check_strict_units_passes_on_every_example() -> None:
    result = CliRunner().invoke(main, ["check", "--strict-units", str(SYSTEMS)])
    assert result.exit_code == 0, result.stderr
    assert result.stderr == ""
