"""Oracles for the dimension algebra of :mod:`lagrange_cli.units` and the dimensional check.

References that do not come from the code under test:

* the SI definitions of the derived units, written out by hand: N = kg m s^-2, J = N m,
  W = J/s, Pa = N/m^2, Hz = 1/s, C = A s, V = W/A, T = V s/m^2, L = dm^3 = 10^-3 m^3,
  1 eV = 1.602176634e-19 J (exact since 2019); the radian and the degree (pi/180 rad) are
  dimensionless; the SI prefixes are powers of ten applied to the unit before its exponent
  (1 mm^2 = (10^-3 m)^2);
* for the check, small system files whose terms are worked out by hand in the comments: a
  consistent file gives no diagnostic, an inconsistent one gives the diagnostic of each wrong
  term, read as ``FILE:LINE:COL: severity: message`` (as in tests/test_units.py; columns are
  1-based and counted by hand).
"""

from __future__ import annotations

import math
import textwrap
from fractions import Fraction
from types import SimpleNamespace

import pytest

from lagrange_cli.errors import InputError, Location
from lagrange_cli.model import parse_system
from lagrange_cli.units import (
    DIMENSIONLESS,
    ENERGY,
    INERTIA,
    LENGTH,
    MASS,
    POWER,
    TIME,
    Dimension,
    check_dimensions,
    parse_unit,
)

pytestmark = pytest.mark.core

FORCE = Dimension.of(mass=1, length=1, time=-2)
VELOCITY = Dimension.of(length=1, time=-1)
AREA = Dimension.of(length=2)
VOLUME = Dimension.of(length=3)
CURRENT = Dimension.of(current=1)
PRESSURE = Dimension.of(mass=1, length=-1, time=-2)


def diagnostics_of(text: str, strict: bool = False) -> list[str]:
    system = parse_system(textwrap.dedent(text), "s.yaml")
    return [str(d) for d in check_dimensions(system, strict)]


# -- the algebra of dimensions ----------------------------------------------------------------
def test_exponents_follow_the_order_of_the_si_base_dimensions() -> None:
    # (mass, length, time, current, temperature, amount, luminous intensity)
    assert Dimension.of(mass=1, length=1, time=-2).exponents == (1, 1, -2, 0, 0, 0, 0)
    others = Dimension.of(current=1, temperature=2, amount=3, luminous_intensity=4)
    assert others.exponents == (0, 0, 0, 1, 2, 3, 4)
    assert Dimension.of() == DIMENSIONLESS == Dimension()
    assert DIMENSIONLESS.exponents == (0,) * 7


def test_products_quotients_and_powers_of_dimensions() -> None:
    # J = N m, W = J/s, N = J/m, Pa = N/m^2
    assert FORCE * LENGTH == ENERGY
    assert ENERGY / TIME == POWER
    assert ENERGY / LENGTH == FORCE
    assert FORCE / AREA == PRESSURE
    assert MASS * AREA == INERTIA
    # a quotient is not a product: m/s is not m*s
    assert LENGTH / TIME == VELOCITY != LENGTH * TIME
    assert (LENGTH * TIME).exponents == (0, 1, 1, 0, 0, 0, 0)
    # (kg m s^-2)^2 = kg^2 m^2 s^-4; a square root halves the exponents
    assert (FORCE**2).exponents == (2, 2, -4, 0, 0, 0, 0)
    assert AREA ** Fraction(1, 2) == LENGTH
    assert (VOLUME ** Fraction(1, 3)).exponents[1] == 1
    assert FORCE**-1 * FORCE == DIMENSIONLESS
    assert FORCE**0 == DIMENSIONLESS


def test_only_no_exponent_at_all_is_dimensionless() -> None:
    assert DIMENSIONLESS.dimensionless
    assert (LENGTH / LENGTH).dimensionless
    assert not LENGTH.dimensionless
    assert not Dimension.of(time=-1).dimensionless
    assert not Dimension.of(luminous_intensity=1).dimensionless
    assert not (LENGTH ** Fraction(1, 3)).dimensionless


@pytest.mark.parametrize(
    ("dimension", "formula"),
    [
        (DIMENSIONLESS, "dimensionless"),
        (MASS, "mass"),
        (Dimension.of(length=-1), "1/length"),
        (Dimension.of(mass=-1, time=-2), "1/(mass*time^2)"),
        (Dimension.of(mass=1, length=2, time=-3), "mass*length^2/time^3"),
        # the electric field, V/m = kg m s^-3 A^-1: the bases keep their order below the bar
        (Dimension.of(mass=1, length=1, time=-3, current=-1), "mass*length/(time^3*current)"),
        (Dimension.of(time=1, current=1), "time*current"),
        (Dimension.of(length=Fraction(3, 2), time=Fraction(-1, 2)), "length^(3/2)/time^(1/2)"),
        (Dimension.of(temperature=1, amount=-1), "temperature/amount"),
    ],
)
def test_formula_puts_positive_powers_over_negative_ones(
    dimension: Dimension, formula: str
) -> None:
    assert dimension.formula() == formula
    assert str(dimension) == formula


def test_named_dimensions_read_name_first_as_an_expectation() -> None:
    assert POWER.describe() == "mass*length^2/time^3 (power)"
    assert POWER.expected() == "power (mass*length^2/time^3)"
    assert AREA.describe() == "length^2 (area)"
    assert AREA.expected() == "area (length^2)"
    assert Dimension.of(mass=1, time=-2).expected() == "stiffness (mass/time^2)"
    assert FORCE.name == "force"
    # no common name: the formula alone, both ways
    assert MASS.name is None
    assert MASS.describe() == MASS.expected() == "mass"
    assert CURRENT.expected() == "current"
    assert DIMENSIONLESS.expected() == "dimensionless"


# -- units: SI by hand ----------------------------------------------------------------------
EV = 1.602176634e-19  # J, exact by the 2019 definition of the elementary charge


@pytest.mark.parametrize(
    ("text", "dimension", "factor"),
    [
        ("kg", MASS, 1.0),
        ("g", MASS, 1e-3),
        ("Mg", MASS, 1e3),
        ("kilogram", MASS, 1.0),
        ("N", FORCE, 1.0),
        ("J", ENERGY, 1.0),
        ("W", POWER, 1.0),
        ("Pa", Dimension.of(mass=1, length=-1, time=-2), 1.0),
        ("GPa", Dimension.of(mass=1, length=-1, time=-2), 1e9),
        ("Hz", Dimension.of(time=-1), 1.0),
        ("C", Dimension.of(time=1, current=1), 1.0),
        ("A", CURRENT, 1.0),
        ("mA", CURRENT, 1e-3),
        ("V", Dimension.of(mass=1, length=2, time=-3, current=-1), 1.0),
        ("T", Dimension.of(mass=1, time=-2, current=-1), 1.0),
        ("K", Dimension.of(temperature=1), 1.0),
        ("mol", Dimension.of(amount=1), 1.0),
        ("mmol", Dimension.of(amount=1), 1e-3),
        ("mole", Dimension.of(amount=1), 1.0),
        ("cd", Dimension.of(luminous_intensity=1), 1.0),
        ("L", VOLUME, 1e-3),
        ("mL", VOLUME, 1e-6),
        ("litre", VOLUME, 1e-3),
        ("eV", ENERGY, EV),
        ("keV", ENERGY, 1e3 * EV),
        ("km", LENGTH, 1e3),
        ("dam", LENGTH, 10.0),  # deca, tried before deci
        ("dm", LENGTH, 0.1),
        ("nm", LENGTH, 1e-9),
        ("kilometre", LENGTH, 1e3),
        ("centimeter", LENGTH, 1e-2),
        ("ms", TIME, 1e-3),
        ("us", TIME, 1e-6),
        ("µs", TIME, 1e-6),  # micro sign U+00B5
        ("μs", TIME, 1e-6),  # Greek mu U+03BC
        ("ns", TIME, 1e-9),
        ("microsecond", TIME, 1e-6),
        ("min", TIME, 60.0),
        ("minute", TIME, 60.0),
        ("h", TIME, 3600.0),
        ("d", TIME, 86400.0),
        ("day", TIME, 86400.0),
        ("rad", DIMENSIONLESS, 1.0),
        ("radian", DIMENSIONLESS, 1.0),
        ("deg", DIMENSIONLESS, math.pi / 180),
        ("degree", DIMENSIONLESS, math.pi / 180),
        ("1", DIMENSIONLESS, 1.0),
        ("dimensionless", DIMENSIONLESS, 1.0),
        ("kilonewton", FORCE, 1e3),
    ],
)
def test_si_units_and_prefixes(text: str, dimension: Dimension, factor: float) -> None:
    unit = parse_unit(text)
    assert unit.dimension == dimension
    assert unit.factor == pytest.approx(factor, rel=1e-12)


@pytest.mark.parametrize(
    ("text", "dimension", "factor"),
    [
        # a prefix belongs to the unit before the exponent: 1 mm^2 = (1e-3 m)^2
        ("mm^2", AREA, 1e-6),
        ("cm^3", VOLUME, 1e-6),
        ("ms^-2", Dimension.of(time=-2), 1e6),
        ("1/ms", Dimension.of(time=-1), 1e3),
        ("kN*m/rad", ENERGY, 1e3),
        ("N*mm", ENERGY, 1e-3),
        ("(km/h)^2", VELOCITY**2, (1000 / 3600) ** 2),
        ("kg*m**2/s**2", ENERGY, 1.0),
        ("N·m", ENERGY, 1.0),
        ("N⋅m", ENERGY, 1.0),
        ("cm^(1/2)", LENGTH ** Fraction(1, 2), 0.1),
        ("m^(4/2)", AREA, 1.0),
        ("m^(-3/-1)", VOLUME, 1.0),
        ("m^-1", Dimension.of(length=-1), 1.0),
        ("s^(-2)", Dimension.of(time=-2), 1.0),
        ("kg/(m*s^2)", Dimension.of(mass=1, length=-1, time=-2), 1.0),
        ("kg/m/s^2", Dimension.of(mass=1, length=-1, time=-2), 1.0),
        ("g/mm/ms", Dimension.of(mass=1, length=-1, time=-1), 1e3),
        ("  N / m  ", Dimension.of(mass=1, time=-2), 1.0),
    ],
)
def test_compound_units(text: str, dimension: Dimension, factor: float) -> None:
    unit = parse_unit(text)
    assert unit.dimension == dimension
    assert unit.factor == pytest.approx(factor, rel=1e-12)
    assert unit.text == text.strip()


# -- the syntax of units: the limits and the places of errors ---------------------------------
def at(offset: int) -> Location:
    return Location("u.yaml", 1, 1 + offset)


def unit_error(text: str) -> tuple[int, str]:
    """The offset (0-based) and the message of the one error in unit ``text``."""
    with pytest.raises(InputError) as info:
        parse_unit(text, at)
    (diagnostic,) = info.value.diagnostics
    return diagnostic.location.column - 1, diagnostic.message


def test_the_longest_unit_has_two_hundred_characters() -> None:
    assert parse_unit("m" + " " * 199).dimension == LENGTH
    assert unit_error("m" + " " * 200) == (0, "unit is longer than 200 characters")


def test_exponents_go_up_to_twelve_either_way() -> None:
    assert parse_unit("m^12").dimension == Dimension.of(length=12)
    assert parse_unit("m^-12").dimension == Dimension.of(length=-12)
    assert parse_unit("m^(24/2)").dimension == Dimension.of(length=12)
    # the offset is that of the exponent's last token: '13' at 2, '13' at 3, ')' at 7
    assert unit_error("m^13") == (2, "exponent larger than 12")
    assert unit_error("m^-13") == (3, "exponent larger than 12")
    assert unit_error("m^(25/2)") == (7, "exponent larger than 12")


def test_units_nest_ten_parentheses_deep() -> None:
    assert parse_unit("(" * 10 + "m" + ")" * 10).dimension == LENGTH
    assert unit_error("(" * 11 + "m" + ")" * 11) == (10, "unit is nested deeper than 10")
    # groups side by side do not add up: eleven of them are one level deep
    assert parse_unit("*".join(["(m)"] * 11)).dimension == Dimension.of(length=11)
    # a closed group gives its level back, exactly: after "(m)*" ten levels are still free
    # and the eleventh is refused (at its '(', offset 4 + 10)
    assert parse_unit("(m)*" + "(" * 10 + "m" + ")" * 10).dimension == Dimension.of(length=2)
    assert unit_error("(m)*" + "(" * 11 + "m" + ")" * 11) == (14, "unit is nested deeper than 10")


@pytest.mark.parametrize(
    ("text", "offset", "message"),
    [
        ("  foo", 2, "'foo' is not a unit"),
        ("(m s", 3, "missing ')' in unit"),
        ("m^(1 2)", 5, "missing ')' in exponent"),
        ("m^(1/2", 6, "missing ')' in exponent"),
        ("m^(1/x)", 5, "an exponent must be an integer, or a fraction like (1/2)"),
        ("m^-", 3, "an exponent must be an integer, or a fraction like (1/2)"),
        ("m^(1/-)", 6, "an exponent must be an integer, or a fraction like (1/2)"),
        ("m^(1/0 )", 4, "division by zero in an exponent"),
        ("*m", 0, "expected a unit name, got '*'"),
        ("m*)", 2, "expected a unit name, got ')'"),
        ("m)", 1, "unexpected ')' in unit 'm)'"),
        ("m s", 2, "use '*' between units in unit 'm s'"),
        ("3", 0, "a unit cannot contain the number 3 (only '1')"),
        ("m*", 2, "unit 'm*' ends too early"),
    ],
)
def test_errors_in_units_point_at_their_character(text: str, offset: int, message: str) -> None:
    got_offset, got_message = unit_error(text)
    assert got_offset == offset
    assert got_message.startswith(message)


def test_a_unit_error_without_a_place_has_the_unit_as_its_file() -> None:
    with pytest.raises(InputError) as info:
        parse_unit("furlong")
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.location == Location("<unit>")
    assert diagnostic.message.startswith("'furlong' is not a unit")


# -- the dimensional check of a system file ---------------------------------------------------
def column(line: str, fragment: str, last: bool = False) -> int:
    """The 1-based column where ``fragment`` starts in ``line`` (its last occurrence if asked)."""
    return (line.rindex(fragment) if last else line.index(fragment)) + 1


WRONG_ENERGY = (
    "has dimension mass*length/time^2 (force); expected energy (mass*length^2/time^2);"
    " missing a factor of length?"
)

SWING = """\
time: {name: t, unit: s}
coordinates:
  l: {unit: m}
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  k: {value: 40, unit: N/m}
  c: {value: 0.1, unit: N*s/m}
  F: {value: 2, unit: N}
  tau: {value: 1, unit: N*m}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y + k*l^2/2
dissipation: c*l_dot^2/2
forces: {l: F*cos(theta), theta: tau}
"""


def test_a_consistent_system_passes_and_each_wrong_term_is_reported() -> None:
    # m g y = kg (m/s^2) m = J; k l^2 = (N/m) m^2 = J; c l_dot^2 = (N s/m)(m/s)^2 = N m/s = W;
    # the force on l is a force (N = J/m), the one on the angle theta a torque (N m = J/rad)
    assert diagnostics_of(SWING) == []
    assert diagnostics_of(SWING, strict=True) == []
    wrong = (
        SWING.replace("k*l^2/2", "k*l")
        .replace("c*l_dot^2/2", "c*l_dot")
        .replace("theta: tau}", "theta: F}")
    )
    lines = wrong.splitlines()
    assert diagnostics_of(wrong) == [
        f"s.yaml:17:{column(lines[16], 'k*l')}: error: term 'k*l' of potential {WRONG_ENERGY}",
        # (N s/m)(m/s) = N: one velocity short of a power
        f"s.yaml:18:{column(lines[17], 'c*l_dot')}: error: term 'c*l_dot' of dissipation has"
        " dimension mass*length/time^2 (force); expected power (mass*length^2/time^3); missing"
        " a factor of length/time (velocity)?",
        f"s.yaml:19:{column(lines[18], 'F}')}: error: term 'F' of force on 'theta' {WRONG_ENERGY}",
    ]


BASE = """\
coordinates: {x: {unit: m}}
parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}, g: {value: 1, unit: m/s^2}, l: {value: 1, unit: m}}
kinetic: m*x_dot^2/2
potential: POTENTIAL
"""  # noqa: E501


def potential_diagnostics(potential: str) -> list[str]:
    return diagnostics_of(BASE.replace("POTENTIAL", potential))


def force_term_at(potential: str, term: str) -> str:
    """The diagnostic of a term of the potential that is a force where an energy belongs."""
    line = f"potential: {potential}"
    return f"s.yaml:4:{column(line, term)}: error: term '{term}' of potential {WRONG_ENERGY}"


def test_pi_is_a_dimensionless_number() -> None:
    # pi k x^2 is an energy, pi k x a force
    potential = "pi*k*x^2 + pi*k*x"
    assert potential_diagnostics(potential) == [
        force_term_at(potential, "pi*k*x").replace(":12:", ":23:")
    ]


def test_the_time_has_the_dimension_of_time_under_its_own_name() -> None:
    text = textwrap.dedent(
        """\
    time: {name: tau, unit: ms}
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}}
    kinetic: m*x_dot^2/2
    potential: k*x^2/2 + m*x^2/tau^2 + m*x^2/tau
    """
    )
    # x_dot is in m/ms, a velocity; m x^2/tau^2 is an energy, m x^2/tau an energy times a time
    assert diagnostics_of(text) == [
        "s.yaml:5:36: error: term 'm*x^2/tau' of potential has dimension mass*length^2/time"
        " (angular momentum); expected energy (mass*length^2/time^2); missing a factor of 1/time?"
    ]
    plain = text.replace("time: {name: tau, unit: ms}\n", "").replace("tau", "t")
    assert diagnostics_of(plain) == [
        "s.yaml:4:34: error: term 'm*x^2/t' of potential has dimension mass*length^2/time"
        " (angular momentum); expected energy (mass*length^2/time^2); missing a factor of 1/time?"
    ]


def test_the_time_is_a_time_even_in_a_file_without_units() -> None:
    # --strict-units on a file that declares no unit: only the time, pi and numbers are
    # known, and the sum tau + 1 adds a time to a number
    text = """\
    time: tau
    coordinates: [x]
    parameters: [m, k]
    kinetic: m*x_dot^2/2
    potential: k*x^2*(tau + 1)
    """
    terms = [d for d in diagnostics_of(text, strict=True) if "term '" in d]
    assert terms == [
        "s.yaml:5:25: error: term '1' of the sum 'tau + 1' has dimension dimensionless; the"
        " other terms have time; missing a factor of time?"
    ]


def test_a_velocity_constraint_is_homogeneous() -> None:
    text = """\
    coordinates: {x: {unit: m}, y: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, w: {value: 1, unit: 1/s}}
    kinetic: m*(x_dot^2 + y_dot^2)/2
    velocity_constraints: [x_dot - w*y]
    """
    assert diagnostics_of(text) == []
    # x_dot is a velocity, y a length: the first term sets the dimension of the sum
    assert diagnostics_of(text.replace("w*y", "y")) == [
        "s.yaml:4:32: error: term 'y' of velocity constraint has dimension length; the other"
        " terms have velocity (length/time); missing a factor of 1/time?"
    ]


def test_the_cells_of_a_rotation_matrix_are_dimensionless() -> None:
    text = """\
    coordinates: {psi: {unit: rad}}
    parameters: {m: {value: 1, unit: kg}, J: {value: 1, unit: kg*m^2}, l: {value: 1, unit: m}}
    rigid_bodies:
      top:
        mass: m
        position: [0, 0, l]
        inertia: [J, J, J]
        orientation:
          matrix: [[cos(psi), -sin(psi), 0], [sin(psi), cos(psi), 0], [0, 0, 1 + 0*l/l]]
    """
    assert diagnostics_of(text) == []
    # 0*l is a length, not a literal zero: the sum 1 + 0*l is not homogeneous
    assert diagnostics_of(text.replace("0*l/l", "0*l")) == [
        "s.yaml:9:78: error: term '0*l' of orientation of 'top' has dimension length; expected"
        " dimensionless; one factor of length too many?"
    ]


@pytest.mark.parametrize(
    ("potential", "wrong"),
    [
        ("k*x^2*exp(x/l)", None),
        ("log(x/l)*k*x^2", None),
        ("k*x^2*atan2(x, l)", None),
        ("k*x*atan2(x, l)", "k*x*atan2(x, l)"),
        ("k*x^2*sign(x)", None),
        ("k*x*sign(x)", "k*x*sign(x)"),
        ("k*x*Abs(x)", None),
        ("k*Abs(x)", "k*Abs(x)"),
        ("k*x*sqrt(x^2 + l^2)", None),
        ("k*sqrt(x^2 + l^2)", "k*sqrt(x^2 + l^2)"),
        ("k*x^2*cosh(x/l)^2 - k*x^2*sinh(x/l)^2", None),
        ("k*x^2*tan(x/l) + k*x*tanh(x/l)", "k*x*tanh(x/l)"),
    ],
)
def test_functions_of_ratios_are_dimensionless_and_roots_halve(
    potential: str, wrong: str | None
) -> None:
    # exp, log, atan2, sign, the hyperbolic functions of x/l: numbers; |x| and sqrt(x^2 + l^2):
    # lengths; so k x^2 times a number is an energy, k x times one a force
    expected = [] if wrong is None else [force_term_at(potential, wrong)]
    assert potential_diagnostics(potential) == expected


def test_the_argument_of_a_function_must_be_dimensionless() -> None:
    # exp(x) of a length: reported at the argument; the function's value is still a number,
    # so the term k*x^2*exp(x) is an energy and nothing else is reported
    assert potential_diagnostics("k*x^2*exp(x)") == [
        "s.yaml:4:22: error: argument 'x' of exp has dimension length; expected dimensionless"
        " (an angle in rad or deg, or a ratio); one factor of length too many?"
    ]
    assert potential_diagnostics("k*x^2*atan2(x, m)") == [
        "s.yaml:4:27: error: the arguments of atan2 differ in dimension: 'x' has length, 'm' has"
        " mass"
    ]


def test_a_time_derivative_divides_by_a_time() -> None:
    text = """\
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}}
    definitions:
      v: diff(x, t)
      w: diff(x^2, t, 1)/x
    kinetic: m*x_dot^2/2
    potential: POTENTIAL
    """
    # v = dx/dt is a velocity, and so is w = d(x^2)/dt / x = 2 x_dot: m v w is an energy,
    # m v and m w momenta
    assert diagnostics_of(text.replace("POTENTIAL", "m*v*w + m*v^2")) == []
    momentum = (
        "has dimension mass*length/time (momentum); expected energy (mass*length^2/time^2);"
        " missing a factor of length/time (velocity)?"
    )
    assert diagnostics_of(text.replace("POTENTIAL", "m*v*w + m*w")) == [
        f"s.yaml:7:20: error: term 'm*w' of potential {momentum}"
    ]
    assert diagnostics_of(text.replace("POTENTIAL", "m*v^2 + m*v")) == [
        f"s.yaml:7:20: error: term 'm*v' of potential {momentum}"
    ]


@pytest.mark.parametrize(
    ("potential", "wrong"),
    [
        # exponents made of literals: 3-1 = 1+1 = 1*2 = 4/2 = 2.0 = +2 = 2, and 0.3 + 1.7 = 2
        ("k*x^(3-1)", None),
        ("k*x^(1+1)", None),
        ("k*x^(1*2)", None),
        ("k*x^(4/2)", None),
        ("k*x^2.0", None),
        ("k*x^(+2)", None),
        ("k*l^4*x^-2", None),
        ("k*x^0.3*l^1.7", None),
        ("k*(x^2)^(1/2)*x", None),
        ("k*x^2*(x/l)^(x/l)", None),
        # and the same forms one length short
        ("k*x^(3-2)", "k*x^(3-2)"),
        ("k*x^(1/2)*l^(1/2)", "k*x^(1/2)*l^(1/2)"),
        ("k*x^0.3*l^0.7", "k*x^0.3*l^0.7"),
        ("k*l^3*x^-2", "k*l^3*x^-2"),
        ("k*x*(x/l)^(x/l)", "k*x*(x/l)^(x/l)"),
    ],
)
def test_powers_multiply_the_exponents(potential: str, wrong: str | None) -> None:
    expected = [] if wrong is None else [force_term_at(potential, wrong)]
    assert potential_diagnostics(potential) == expected


def test_a_quantity_with_a_dimension_needs_a_number_as_its_exponent() -> None:
    assert potential_diagnostics("k*l^2*x^(x/l)") == [
        "s.yaml:4:21: error: exponent 'x/l' of a quantity with dimension length must be a number"
    ]
    assert potential_diagnostics("k*l^2*x^(2*x/l)") == [
        "s.yaml:4:21: error: exponent '2*x/l' of a quantity with dimension length must be a number"
    ]
    assert potential_diagnostics("k*l^2*(x/l)^x") == [
        "s.yaml:4:24: error: exponent 'x' has dimension length; an exponent must be dimensionless"
    ]


@pytest.mark.parametrize(
    ("potential", "wrong", "should"),
    [
        # k x^3/(...) is an energy when (...) is a length: x is right, m is wrong
        ("k*x^3/(m + x)", "m", "length"),
        ("k*x^3/(2*(m + x))", "m", "length"),
        ("k*x^3/((m + x)*2)", "m", "length"),
        # k x (...): (...) must be a length
        ("k*x*(m + x)", "m", "length"),
        ("-(m + x)*k*x", "m", "length"),
        # ((...)/m) k x^2: (...)/m must be a number, so (...) a mass
        ("(m + x)/m*k*x^2", "x", "mass"),
    ],
)
def test_a_sum_inside_a_product_learns_what_it_should_be(
    potential: str, wrong: str, should: str
) -> None:
    line = f"potential: {potential}"
    have = {"m": "mass", "x": "length"}[wrong]
    at_column = column(line, f"{wrong})" if wrong == "x" else f"{wrong} +")
    assert potential_diagnostics(potential) == [
        f"s.yaml:4:{at_column}: error: term '{wrong}' of the sum 'm + x' has dimension {have};"
        f" expected {should}"
    ]


def test_a_sum_with_nothing_to_learn_from_follows_its_majority_then_its_first_term() -> None:
    # (x + m)(x + l) k: both factors are sums, neither can tell the other what to be
    assert potential_diagnostics("(x + m)*(x + l)*k") == [
        "s.yaml:4:17: error: term 'm' of the sum 'x + m' has dimension mass; the other terms have"
        " length"
    ]
    assert potential_diagnostics("(x + l)*(x + m)*k") == [
        "s.yaml:4:25: error: term 'm' of the sum 'x + m' has dimension mass; the other terms have"
        " length"
    ]
    text = BASE.replace("kinetic:", "definitions:\n  h: DEFINITION\nkinetic:")
    text = text.replace("POTENTIAL", "h*g*x")
    # a tie: the first term sets the dimension, and the definition carries it (h*g*x is then
    # an energy)
    assert diagnostics_of(text.replace("DEFINITION", "m + x")) == [
        "s.yaml:4:10: error: term 'x' of definition 'h' has dimension length; the other terms"
        " have mass"
    ]
    assert diagnostics_of(text.replace("DEFINITION", "m + x + x")) == [
        "s.yaml:4:6: error: term 'm' of definition 'h' has dimension mass; the other terms have"
        " length",
        "s.yaml:6:12: error: term 'h*g*x' of potential has dimension length^3/time^2;"
        " expected energy (mass*length^2/time^2)",
    ]
    assert diagnostics_of(text.replace("DEFINITION", "x + m + x + g")) == [
        "s.yaml:4:10: error: term 'm' of definition 'h' has dimension mass; most terms have length",
        "s.yaml:4:18: error: term 'g' of definition 'h' has dimension length/time^2"
        " (acceleration); most terms have length; missing a factor of time^2?",
        "s.yaml:6:12: error: term 'h*g*x' of potential has dimension length^3/time^2;"
        " expected energy (mass*length^2/time^2)",
    ]


def test_every_term_unlike_the_expected_dimension_is_reported() -> None:
    # m x_dot is a momentum, twice: a majority of wrong terms is still wrong
    text = BASE.replace("m*x_dot^2/2", "m*x_dot + m*x_dot").replace("POTENTIAL", "k*x^2")
    message = (
        "has dimension mass*length/time (momentum); expected energy (mass*length^2/time^2);"
        " missing a factor of length/time (velocity)?"
    )
    assert diagnostics_of(text) == [
        f"s.yaml:3:10: error: term 'm*x_dot' of kinetic energy {message}",
        f"s.yaml:3:20: error: term 'm*x_dot' of kinetic energy {message}",
    ]


@pytest.mark.parametrize(
    ("potential", "wrong"),
    [
        ("k*x^2 - (m*g*x + k*x)", "k*x)"),
        ("k*x^2 + -(m*g*x + k*x)", "k*x)"),
        ("k*x^2 + +(m*g*x + k*x)", "k*x)"),
        ("-(k*x + m*g*x)", "k*x +"),
    ],
)
def test_a_bracketed_sum_is_part_of_the_outer_sum(potential: str, wrong: str) -> None:
    # a - (b + c) has the terms a, b, c: k*x is a term of the potential itself
    at_column = column(f"potential: {potential}", wrong)
    assert potential_diagnostics(potential) == [
        f"s.yaml:4:{at_column}: error: term 'k*x' of potential {WRONG_ENERGY}"
    ]


def test_a_literal_zero_fits_any_sum() -> None:
    text = BASE.replace("kinetic:", "definitions:\n  h: DEFINITION\nkinetic:")
    text = text.replace("POTENTIAL", "k*h^2/2")
    for zero in ("x + 0", "0 + x", "-0 + x", "x - -0", "x + 0.0", "x - (0)"):
        assert diagnostics_of(text.replace("DEFINITION", zero)) == [], zero
    # a zero times a length is a length, not a literal zero
    assert diagnostics_of(text.replace("DEFINITION", "0*m + x + x")) == [
        "s.yaml:4:6: error: term '0*m' of definition 'h' has dimension mass; the other terms"
        " have length"
    ]


def test_terms_of_unknown_dimension_are_not_compared() -> None:
    text = """\
    coordinates: {x: {unit: m}, y: }
    parameters: {m: {value: 1, unit: kg}, F: {value: 1, unit: N}, n: 2}
    definitions:
      h: n + n
      v: diff(y, t, 1)*atan2(x, y)*atan2(y, x)*sqrt(y^2)
    kinetic: m*(x_dot^2 + y_dot^2)/2
    potential: F*x*h + F*h + F*y + F*(x + y)*n + n*(x + y)*F + F*v
    forces: {y: F + m}
    """
    warnings = [
        "s.yaml:1:29: warning: coordinate 'y' has no unit (write coordinates as a mapping,"
        " 'y: {unit: m}'); terms with it are not checked",
        "s.yaml:2:63: warning: parameter 'n' has no unit (give 'unit: ...', or 'unit: 1' if it"
        " is dimensionless); terms with it are not checked",
    ]
    # h = n + n, y and v (made of y) have no dimension: the terms with them are not compared;
    # the force on y has no expected dimension, but its terms must still agree
    assert diagnostics_of(text) == [
        *warnings,
        "s.yaml:8:17: error: term 'm' of force on 'y' has dimension mass; the other terms have"
        " force (mass*length/time^2); missing a factor of length/time^2 (acceleration)?",
    ]
    assert diagnostics_of(text.replace("F + m", "F + F*y")) == warnings


def suggested_units(text: str) -> dict[str, str]:
    """Coordinate name -> the unit its 'has no unit' warning suggests."""
    return {
        d.split("'")[1]: d.split("{unit: ")[1].split("}")[0]
        for d in diagnostics_of(text)
        if "coordinate '" in d
    }


def test_a_coordinate_without_a_unit_is_suggested_rad_where_it_is_an_angle() -> None:
    text = """\
    coordinates: [a, c, e, f, p, q, r, x]
    parameters:
      m: {value: 1, unit: kg}
      g: {value: 1, unit: m/s^2}
      l: {value: 1, unit: m}
      J: {value: 1, unit: kg*m^2}
      c0: {value: 1, unit: N*s/m}
      F: {value: 1, unit: N}
    definitions:
      u: 2*a
      w: u
      z: x*cos(w)
    particles:
      bob: {mass: m, position: [x + l*sin(c), z]}
    rigid_bodies:
      rod: {mass: m, inertia: J, angle: r, position: [x, 0]}
    kinetic: m*x_dot^2*(2 + sin(e))
    potential: m*g*l*cos(f)
    dissipation: c0*x_dot^2*(2 + cos(p))
    forces: {x: F*sin(q)}
    """
    # a is an angle through the definitions w = u = 2a, r as the body's angle; the others
    # stand in a sine or a cosine; x is used as a length only (z = x cos(w) is no angle)
    assert suggested_units(text) == {
        "a": "rad",
        "c": "rad",
        "e": "rad",
        "f": "rad",
        "p": "rad",
        "q": "rad",
        "r": "rad",
        "x": "m",
    }


def test_orientation_angles_and_constraints_hold_angles_too() -> None:
    text = """\
    coordinates: [a, b, c, r, x]
    parameters: {m: {value: 1, unit: kg}, J: {value: 1, unit: kg*m^2}, l: {value: 1, unit: m}}
    rigid_bodies:
      rod: {mass: m, inertia: J, angle: r, position: [x, 0]}
      top:
        mass: m
        position: [x, 0, l]
        inertia: [J, J, J]
        orientation: {sequence: ZXZ, angles: [a, b, 0]}
    constraints: [x - l*sin(c)]
    """
    assert suggested_units(text) == {"a": "rad", "b": "rad", "c": "rad", "r": "rad", "x": "m"}


def test_diagnostics_come_in_the_order_of_the_file() -> None:
    # the potential stands above the definition: the check visits the definition first
    text = """\
    coordinates: {x: {unit: m}}
    parameters: {m: {value: 1, unit: kg}, k: {value: 1, unit: N/m}}
    potential: k*x + k*x^2
    kinetic: m*x_dot^2/2
    definitions:
      h: x + m
    """
    assert diagnostics_of(text) == [
        f"s.yaml:3:12: error: term 'k*x' of potential {WRONG_ENERGY}",
        "s.yaml:6:10: error: term 'm' of definition 'h' has dimension mass; the other terms have"
        " length",
    ]


def test_a_system_without_a_source_is_not_checked() -> None:
    system = SimpleNamespace(name="s", source=None, units={"x": "m"})
    assert check_dimensions(system) == []  # type: ignore[arg-type]
    assert check_dimensions(system, strict=True) == []  # type: ignore[arg-type]
