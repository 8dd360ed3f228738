"""Units of a system file and the dimensional check of every term of every expression.

A unit string (``kg*m^2``, ``N/m``, ``m/s^2``) is parsed here by a small recursive-descent
parser against a whitelist of unit names, never evaluated; what each name means (its dimension
and its SI factor) comes from :mod:`sympy.physics.units`, loaded only when a file declares units.

The check re-reads each expression's text with :mod:`ast` and computes a dimension per syntax
node (a small algebra of exponents over the SI base dimensions), because SymPy reorders and
merges terms and could no longer say where a term stands in the file. It checks:

* kinetic energy and potential: energy; dissipation (Rayleigh): power; the force on coordinate
  ``q``: energy/[q]; masses: mass; positions: length; inertias: mass*length^2; angles: none;
* every term of every sum: one dimension (so each constraint is homogeneous);
* arguments of sin, cos, exp, log, …: dimensionless (radians are dimensionless); exponents:
  dimensionless numbers.

Definitions carry the dimension inferred from their own expression; a velocity ``q_dot`` has
[q]/[t]. Names without a unit have an unknown dimension: terms using them are not compared.
"""

from __future__ import annotations

import ast
import functools
import re
from collections import Counter
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Protocol

import yaml

from .errors import Collector, Diagnostic, InputError, Location
from .expressions import suggest
from .symbols import alias_keywords, real_name

if TYPE_CHECKING:
    from .schema import Spec, Text
    from .yamlsource import Source


class System(Protocol):
    """What the dimensional check reads of a :class:`lagrange_cli.model.System`."""

    @property
    def name(self) -> str: ...

    @property
    def source(self) -> Source | None: ...

    @property
    def units(self) -> Mapping[str, str]: ...


#: SI base dimensions, in the order they are printed.
BASES = ("mass", "length", "time", "current", "temperature", "amount", "luminous_intensity")
_SYMPY_BASES = {"amount_of_substance": "amount"}

MAX_UNIT_LENGTH = 200
MAX_UNIT_EXPONENT = 12
MAX_UNIT_DEPTH = 10
DEFAULT_TIME_UNIT = "s"


# -- dimensions ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Dimension:
    """A product of powers of the SI base dimensions (exponents in :data:`BASES` order)."""

    exponents: tuple[Fraction, ...] = (Fraction(0),) * len(BASES)

    @classmethod
    def of(cls, **powers: int | Fraction) -> Dimension:
        return cls(tuple(Fraction(powers.get(b, 0)) for b in BASES))

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a + b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a - b for a, b in zip(self.exponents, other.exponents, strict=True)))

    def __pow__(self, power: Fraction | int) -> Dimension:
        return Dimension(tuple(a * power for a in self.exponents))

    @property
    def dimensionless(self) -> bool:
        return not any(self.exponents)

    def formula(self) -> str:
        """``mass*length^2/time^2``; ``dimensionless`` for no dimension."""
        if self.dimensionless:
            return "dimensionless"
        up = [_power(b, e) for b, e in zip(BASES, self.exponents, strict=True) if e > 0]
        down = [_power(b, -e) for b, e in zip(BASES, self.exponents, strict=True) if e < 0]
        text = "*".join(up) or "1"
        if down:
            text += "/" + (down[0] if len(down) == 1 else "(" + "*".join(down) + ")")
        return text

    @property
    def name(self) -> str | None:
        """A physical name of this dimension (``energy``), when it has a common one."""
        return _NAMED.get(self.exponents)

    def describe(self) -> str:
        """``mass*length/time^2 (force)``: the formula, then the name when there is one."""
        name = self.name
        formula = self.formula()
        return f"{formula} ({name})" if name and name != formula else formula

    def expected(self) -> str:
        """``energy (mass*length^2/time^2)``: the name first, as an expectation reads."""
        name = self.name
        formula = self.formula()
        return f"{name} ({formula})" if name and name != formula else formula

    def __str__(self) -> str:
        return self.formula()


def _power(base: str, exponent: Fraction) -> str:
    if exponent == 1:
        return base
    if exponent.denominator == 1:
        return f"{base}^{exponent.numerator}"
    return f"{base}^({exponent})"


DIMENSIONLESS = Dimension()
MASS = Dimension.of(mass=1)
LENGTH = Dimension.of(length=1)
TIME = Dimension.of(time=1)
ENERGY = Dimension.of(mass=1, length=2, time=-2)
POWER = Dimension.of(mass=1, length=2, time=-3)
INERTIA = Dimension.of(mass=1, length=2)

_NAMED: dict[tuple[Fraction, ...], str] = {
    d.exponents: name
    for d, name in (
        (ENERGY, "energy"),
        (POWER, "power"),
        (Dimension.of(mass=1, length=1, time=-2), "force"),
        (Dimension.of(mass=1, length=1, time=-1), "momentum"),
        (Dimension.of(mass=1, length=2, time=-1), "angular momentum"),
        (Dimension.of(length=1, time=-1), "velocity"),
        (Dimension.of(length=1, time=-2), "acceleration"),
        (Dimension.of(mass=1, length=-1, time=-2), "pressure"),
        (Dimension.of(time=-1), "frequency"),
        (INERTIA, "moment of inertia"),
        (Dimension.of(length=2), "area"),
        (Dimension.of(length=3), "volume"),
        (Dimension.of(mass=1, time=-2), "stiffness"),
    )
}


# -- units ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Unit:
    """A parsed unit: the text as written, its dimension and the SI value of one unit."""

    text: str
    dimension: Dimension
    factor: float = 1.0


# symbol -> name in sympy.physics.units; these take SI prefixes (km, ms, kN, MPa, mrad, ...)
_PREFIXABLE = {
    "m": "meter", "g": "gram", "s": "second", "N": "newton", "J": "joule", "W": "watt",
    "Pa": "pascal", "Hz": "hertz", "A": "ampere", "K": "kelvin", "mol": "mole",
    "cd": "candela", "V": "volt", "C": "coulomb", "T": "tesla", "rad": "radian", "L": "liter",
    "eV": "electronvolt",
}  # fmt: skip
# symbols without prefixes
_PLAIN = {"deg": "degree", "min": "minute", "h": "hour", "d": "day"}
# full names (prefixable with full prefix names: kilometer, millisecond)
_FULL = {
    "meter": "meter", "metre": "meter", "gram": "gram", "second": "second",
    "newton": "newton", "joule": "joule", "watt": "watt", "pascal": "pascal",
    "hertz": "hertz", "radian": "radian", "degree": "degree", "ampere": "ampere",
    "kelvin": "kelvin", "mole": "mole", "volt": "volt", "coulomb": "coulomb", "liter": "liter",
    "litre": "liter", "minute": "minute", "hour": "hour", "day": "day",
}  # fmt: skip
_MICRO = ("u", "µ", "μ")
# spellings people write that are not unit symbols here, and what they mean
_MISSPELT = {
    "sec": "s", "secs": "s", "seconds": "s", "hr": "h", "hrs": "h", "mins": "min",
    "Kg": "kg", "KG": "kg", "kgs": "kg", "meters": "m", "metres": "m",
    "degrees": "deg", "radians": "rad", "Nm": "N*m", "newtons": "N", "hz": "Hz", "HZ": "Hz",
    "pa": "Pa",
}  # fmt: skip
_DIMENSIONLESS_NAMES = ("1", "dimensionless")


def unit_names() -> list[str]:
    """Every unit symbol and name accepted without a prefix."""
    return [*_PREFIXABLE, *_PLAIN, *_FULL, "dimensionless"]


@functools.lru_cache(maxsize=512)
def _lookup(name: str) -> tuple[Dimension, float] | None:
    """The dimension and SI factor of the unit symbol ``name`` (prefix allowed), or None."""
    if name == "dimensionless":
        return DIMENSIONLESS, 1.0
    if name in _PREFIXABLE:
        return _quantity(_PREFIXABLE[name], 1.0)
    if name in _PLAIN:
        return _quantity(_PLAIN[name], 1.0)
    if name in _FULL:
        return _quantity(_FULL[name], 1.0)
    prefixes = _prefixes()
    for symbol, factor in prefixes["symbols"]:
        rest = name[len(symbol) :]
        if name.startswith(symbol) and rest in _PREFIXABLE:
            return _quantity(_PREFIXABLE[rest], factor)
    for full, factor in prefixes["names"]:
        rest = name[len(full) :]
        if name.startswith(full) and rest in _FULL:
            return _quantity(_FULL[rest], factor)
    return None


@functools.lru_cache(maxsize=1)
def _prefixes() -> dict[str, list[tuple[str, float]]]:
    from sympy.physics.units.prefixes import PREFIXES

    symbols = [(k, float(p.scale_factor)) for k, p in PREFIXES.items() if k != "mu"]
    micro = float(PREFIXES["mu"].scale_factor)
    symbols += [(m, micro) for m in _MICRO]
    names = [(str(p.name), float(p.scale_factor)) for p in PREFIXES.values()]
    # longest first, so 'da' is tried before 'd'
    return {
        "symbols": sorted(symbols, key=lambda s: -len(s[0])),
        "names": sorted(names, key=lambda s: -len(s[0])),
    }


def _quantity(sympy_name: str, prefix: float) -> tuple[Dimension, float]:
    from sympy.physics import units as u
    from sympy.physics.units.systems.si import SI, dimsys_SI

    quantity = getattr(u, sympy_name)
    dependencies = dimsys_SI.get_dimensional_dependencies(SI.get_quantity_dimension(quantity))
    powers: dict[str, Fraction] = {}
    for dim, exponent in dependencies.items():
        base = str(dim.name)
        powers[_SYMPY_BASES.get(base, base)] = Fraction(str(exponent))
    dimension = Dimension.of(**powers)
    # SymPy's SI scale factors are relative to the gram; ours are relative to the kilogram
    factor = float(SI.get_quantity_scale_factor(quantity)) / 1000.0 ** float(powers.get("mass", 0))
    return dimension, prefix * factor


class _UnitFail(Exception):
    def __init__(self, offset: int, message: str):
        self.offset = offset
        self.message = message


_TOKEN = re.compile(r"\s*(?:(\d+)|([^\W\d]\w*)|(\*\*|[*/^()·⋅-])|(\S))")


def parse_unit(text: str, where: Callable[[int], Location] | None = None) -> Unit:
    """Parse the unit string ``text`` (``kg*m^2/s^2``, ``N/m``, ``1``); never evaluates it.

    Raises :class:`InputError` at ``where(offset)`` of the offending character.
    """
    try:
        return _UnitParser(text).parse()
    except _UnitFail as fail:
        location = where(fail.offset) if where is not None else Location("<unit>")
        raise InputError(location, fail.message) from None


class _UnitParser:
    def __init__(self, text: str):
        self.text = text
        self.tokens: list[tuple[str, str, int]] = []  # (kind, text, offset)
        self.i = 0
        self.depth = 0

    def parse(self) -> Unit:
        text = self.text
        if not text.strip():
            raise _UnitFail(0, "unit is empty (write '1' for a dimensionless quantity)")
        if len(text) > MAX_UNIT_LENGTH:
            raise _UnitFail(0, f"unit is longer than {MAX_UNIT_LENGTH} characters")
        for match in _TOKEN.finditer(text):
            number, name, op, other = match.groups()
            start = match.start(match.lastindex or 0)
            if other is not None:
                raise _UnitFail(start, f"unexpected '{other}' in unit '{text.strip()}'")
            if number is not None:
                self.tokens.append(("number", number, start))
            elif name is not None:
                self.tokens.append(("name", name, start))
            else:
                self.tokens.append(("op", "*" if op in "·⋅" else op, start))
        dimension, factor = self.product()
        if self.i < len(self.tokens):
            kind, token, offset = self.tokens[self.i]
            why = "use '*' between units" if kind == "name" else f"unexpected '{token}'"
            raise _UnitFail(offset, f"{why} in unit '{text.strip()}'")
        return Unit(text.strip(), dimension, factor)

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def end_offset(self) -> int:
        return len(self.text.rstrip())

    def product(self) -> tuple[Dimension, float]:
        dimension, factor = self.power()
        while (token := self.peek()) is not None and token[1] in ("*", "/"):
            self.i += 1
            d, f = self.power()
            if token[1] == "*":
                dimension, factor = dimension * d, factor * f
            else:
                dimension, factor = dimension / d, factor / f
        return dimension, factor

    def power(self) -> tuple[Dimension, float]:
        dimension, factor = self.atom()
        token = self.peek()
        if token is not None and token[1] in ("^", "**"):
            self.i += 1
            exponent = self.exponent()
            dimension, factor = dimension**exponent, factor ** float(exponent)
        return dimension, factor

    def atom(self) -> tuple[Dimension, float]:
        token = self.peek()
        if token is None:
            raise _UnitFail(self.end_offset(), f"unit '{self.text.strip()}' ends too early")
        kind, text, offset = token
        self.i += 1
        if kind == "name":
            found = _lookup(text)
            if found is None:
                hint = (
                    f" (did you mean '{_MISSPELT[text]}'?)"
                    if text in _MISSPELT
                    else suggest(text, unit_names())
                )
                raise _UnitFail(
                    offset,
                    f"'{text}' is not a unit{hint}; units are SI symbols with optional prefixes"
                    " (kg, m, cm, s, ms, N, J, W, Pa, Hz, rad, deg, ...), combined with *, /, ^",
                )
            return found
        if kind == "number":
            if text != "1":
                raise _UnitFail(offset, f"a unit cannot contain the number {text} (only '1')")
            return DIMENSIONLESS, 1.0
        if text == "(":
            self.depth += 1
            if self.depth > MAX_UNIT_DEPTH:
                raise _UnitFail(offset, f"unit is nested deeper than {MAX_UNIT_DEPTH}")
            result = self.product()
            close = self.peek()
            if close is None or close[1] != ")":
                where = close[2] if close is not None else self.end_offset()
                raise _UnitFail(where, "missing ')' in unit")
            self.i += 1
            self.depth -= 1
            return result
        raise _UnitFail(offset, f"expected a unit name, got '{text}'")

    def exponent(self) -> Fraction:
        token = self.peek()
        if token is not None and token[1] == "(":
            self.i += 1
            value = self.signed_integer()
            after = self.peek()
            if after is not None and after[1] == "/":
                self.i += 1
                denominator = self.signed_integer()
                if denominator == 0:
                    raise _UnitFail(after[2], "division by zero in an exponent")
                value = value / denominator
            close = self.peek()
            if close is None or close[1] != ")":
                where = close[2] if close is not None else self.end_offset()
                raise _UnitFail(where, "missing ')' in exponent")
            self.i += 1
        else:
            value = self.signed_integer()
        if abs(value) > MAX_UNIT_EXPONENT:
            raise _UnitFail(self.tokens[self.i - 1][2], f"exponent larger than {MAX_UNIT_EXPONENT}")
        return value

    def signed_integer(self) -> Fraction:
        sign = 1
        token = self.peek()
        if token is not None and token[1] == "-":
            sign = -1
            self.i += 1
            token = self.peek()
        if token is None or token[0] != "number":
            where = token[2] if token is not None else self.end_offset()
            raise _UnitFail(where, "an exponent must be an integer, or a fraction like (1/2)")
        self.i += 1
        return Fraction(sign * int(token[1]))


# -- units of a file ----------------------------------------------------------------------------
def declared_units(spec: Spec, errors: Collector) -> dict[str, str]:
    """Name → unit string for the time, coordinates, velocities and parameters of ``spec``.

    Parses every unit (bad ones are reported to ``errors`` at their place). The time's unit is
    ``s`` unless given, when any unit is declared; a velocity's unit is [q]/[t]. Empty when the
    file declares no units.
    """
    source = spec.source
    named: list[tuple[str, Text]] = []
    if spec.time_unit is not None and spec.time is not None:
        named.append((spec.time.value, spec.time_unit))
    named += [(name.value, unit) for name, unit in spec.coordinate_units]
    named += [(p.name.value, p.unit) for p in spec.parameters if p.unit is not None]
    if not named:
        return {}
    parsed: dict[str, Unit] = {}
    for name, text in named:
        try:
            parsed[name] = parse_unit(text.value, _locator(source, text))
        except InputError as error:
            errors.extend(error)
    time_name = spec.time.value if spec.time is not None else "t"
    if spec.time_unit is not None and time_name in parsed:
        unit = parsed[time_name]
        if unit.dimension != TIME:
            errors.error(
                _at(source, spec.time_unit),
                f"the unit of time must be a time (s, ms, min, ...), but '{unit.text}'"
                f" is {unit.dimension.describe()}",
            )
    time_unit = parsed[time_name].text if time_name in parsed else DEFAULT_TIME_UNIT
    out: dict[str, str] = {time_name: time_unit}
    with_units = [q.value for q in spec.coordinates if q.value in parsed]
    out.update({q: parsed[q].text for q in with_units})
    out.update({q + "_dot": velocity_unit(parsed[q].text, time_unit) for q in with_units})
    for p in spec.parameters:
        if p.name.value in parsed:
            out[p.name.value] = parsed[p.name.value].text
    return out


def _locator(source: Source, text: Text) -> Callable[[int], Location]:
    start = getattr(text, "offset", 0)
    return lambda offset: source.location_in(text.node, start + offset)


def _at(source: Source, text: Text) -> Location:
    """Where ``text`` (a name, perhaps one of several in a scalar) starts."""
    offset = getattr(text, "offset", 0)
    return source.location_in(text.node, offset) if offset else source.location(text.node)


def velocity_unit(unit: str, time_unit: str = DEFAULT_TIME_UNIT) -> str:
    """The unit of a velocity ``q_dot`` whose coordinate has ``unit``: ``m/s``, ``rad/s``."""
    if unit in _DIMENSIONLESS_NAMES:
        return f"1/{time_unit}"
    if re.fullmatch(r"[^\W\d]\w*(\^-?\d+)?", unit) is None:
        unit = f"({unit})"
    return f"{unit}/{time_unit}"


def latex_unit(text: str) -> str:
    r"""LaTeX (math mode) of a unit string: ``m/s^2`` → ``\mathrm{m/s^{2}}``."""
    out: list[str] = []
    tokens = [(m.groups(), m.group(0).strip()) for m in _TOKEN.finditer(text)]
    i = 0
    while i < len(tokens):
        (_, name, op, _), raw = tokens[i]
        if op in ("^", "**"):
            exponent = []
            i += 1
            depth = 0
            while i < len(tokens):
                piece = tokens[i][1]
                exponent.append(piece)
                depth += piece.count("(") - piece.count(")")
                i += 1
                if depth == 0 and piece != "-":
                    break
            out.append("^{" + "".join(exponent).removeprefix("(").removesuffix(")") + "}")
            continue
        if name is not None and name[:1] in _MICRO and name[1:] in _PREFIXABLE:
            out.append("\\mu{}" + name[1:])
        elif op in ("*", "·", "⋅"):
            out.append("\\,")
        else:
            out.append(raw)
        i += 1
    return "\\mathrm{" + "".join(out) + "}"


def unit_of(text: str) -> Unit:
    """The parsed form of a unit string that was already validated (``system.units`` values)."""
    return parse_unit(text)


# -- the dimensional check ----------------------------------------------------------------------
def check_dimensions(system: System, strict: bool = False) -> list[Diagnostic]:
    """Every dimensional problem of ``system``, as errors and warnings (pure; never raises).

    A file that declares no units gives no diagnostics, unless ``strict``: then every
    coordinate and parameter without a unit is an error, as it is whenever ``strict`` is set.
    """
    from .schema import validate

    source = system.source
    if source is None or (not system.units and not strict):
        return []
    try:
        spec = validate(source, system.name)
    except InputError as error:  # cannot happen for a loaded system; report rather than hide
        return list(error.diagnostics)
    checker = _Checker(spec, system.units, strict)
    checker.run()
    return sorted(set(checker.diagnostics), key=_order)


def enforce_units(system: System, strict: bool = False) -> list[Diagnostic]:
    """Run :func:`check_dimensions`; raise :class:`InputError` (with the warnings too) on any
    error, else return the warnings for the caller to print."""
    diagnostics = check_dimensions(system, strict)
    if any(d.severity == "error" for d in diagnostics):
        raise InputError(diagnostics)
    return diagnostics


def _order(d: Diagnostic) -> tuple[str, int, int, str]:
    return (d.location.file, d.location.line, d.location.column, d.message)


class _Checker:
    def __init__(self, spec: Spec, units: Mapping[str, str], strict: bool):
        self.spec = spec
        self.source = spec.source
        self.strict = strict
        self.diagnostics: list[Diagnostic] = []
        self.dims: dict[str, Dimension | None] = {"pi": DIMENSIONLESS}
        for name, text in units.items():
            try:
                self.dims[name] = unit_of(text).dimension
            except InputError:
                self.dims[name] = None
        self.time_name = spec.time.value if spec.time is not None else "t"
        self.dims[self.time_name] = TIME

    def report(self, location: Location, message: str, severity: str = "error") -> None:
        self.diagnostics.append(Diagnostic(location, message, severity))

    def run(self) -> None:
        spec = self.spec
        severity = "error" if self.strict else "warning"
        coordinates_with_units = {name.value for name, _ in spec.coordinate_units}
        angles = _angle_names(spec, self.source)
        for q in spec.coordinates:
            if q.value not in coordinates_with_units:
                unit = "rad" if q.value in angles else "m"
                self.report(
                    _at(self.source, q),
                    f"coordinate '{q.value}' has no unit (write coordinates as a mapping,"
                    f" '{q.value}: {{unit: {unit}}}'); terms with it are not checked",
                    severity,
                )
            self.dims.setdefault(q.value, None)
            self.dims.setdefault(q.value + "_dot", None)
        for p in spec.parameters:
            if p.unit is None:
                self.report(
                    _at(self.source, p.name),
                    f"parameter '{p.name.value}' has no unit (give 'unit: ...', or 'unit: 1'"
                    " if it is dimensionless); terms with it are not checked",
                    severity,
                )
            self.dims.setdefault(p.name.value, None)
        for name, text in spec.definitions:
            self.dims[name.value] = self.expression(text, f"definition '{name.value}'")
        for body in (*spec.particles, *spec.rigid_bodies):
            label = body.name.value
            self.expression(body.mass, f"mass of '{label}'", MASS)
            for component in body.position:
                self.expression(component, f"position of '{label}'", LENGTH)
            if body.inertia is not None:
                self.expression(body.inertia, f"inertia of '{label}'", INERTIA)
            if body.angle is not None:
                self.expression(body.angle, f"angle of '{label}'", DIMENSIONLESS)
            # a 3-D body: inertia tensor entries and orientation
            for component in getattr(body, "inertia_components", ()):
                self.expression(component, f"inertia of '{label}'", INERTIA)
            orientation = getattr(body, "orientation", None)
            if orientation is not None:
                cells = [*orientation.angles, *(c for row in orientation.matrix for c in row)]
                for cell in cells:
                    self.expression(cell, f"orientation of '{label}'", DIMENSIONLESS)
        if spec.kinetic is not None:
            self.expression(spec.kinetic, "kinetic energy", ENERGY)
        if spec.potential is not None:
            self.expression(spec.potential, "potential", ENERGY)
        if spec.dissipation is not None:
            self.expression(spec.dissipation, "dissipation", POWER)
        for coordinate, text in spec.forces:
            dim = self.dims.get(coordinate.value)
            expected = None if dim is None else ENERGY / dim
            self.expression(text, f"force on '{coordinate.value}'", expected)
        for text in spec.constraints:
            self.expression(text, "constraint")
        for text in spec.velocity_constraints:
            self.expression(text, "velocity constraint")

    def expression(
        self, text: Text, what: str, expected: Dimension | None = None
    ) -> Dimension | None:
        parsed = _Parsed.make(text, self.source)
        if parsed is None:
            return None
        walk = _Walk(self, parsed)
        return walk.top(what, expected)


@dataclass(frozen=True)
class _Parsed:
    """One expression's syntax tree, and the way back from its nodes to the file."""

    text: str  # the value as written
    node: yaml.Node
    source: Source
    tree: ast.expr
    stripped: str  # what was parsed: '^' rewritten to '**', outer blanks stripped
    lead: int
    offsets: tuple[int, ...]  # index in the rewritten text -> index in ``text``
    line_starts: tuple[int, ...]
    start: int = 0  # where ``text`` starts in the node's value

    @classmethod
    def make(cls, text: Text, source: Source) -> _Parsed | None:
        rewritten: list[str] = []
        offsets: list[int] = []
        for i, char in enumerate(text.value):
            # '^' is power; line breaks (block scalars) are blanks, as for the expression parser
            rewritten.append("**" if char == "^" else " " if char in "\n\r" else char)
            offsets.extend((i, i) if char == "^" else (i,))
        offsets.append(len(text.value))
        full = alias_keywords("".join(rewritten))  # lambda as a name: same length
        stripped = full.strip(" \t\r\n")
        lead = len(full) - len(full.lstrip(" \t\r\n"))
        try:
            tree = ast.parse(stripped, mode="eval").body
        except (SyntaxError, ValueError, RecursionError, MemoryError):
            return None  # the model has already reported it
        starts = (0, *(m.end() for m in re.finditer("\n", stripped)))
        start = getattr(text, "offset", 0)
        return cls(
            text.value, text.node, source, tree, stripped, lead, tuple(offsets), starts, start
        )

    def _index(self, line: int, col_bytes: int) -> int:
        start = self.line_starts[min(line - 1, len(self.line_starts) - 1)]
        rest = self.stripped[start:]
        col = len(rest.encode("utf-8")[:col_bytes].decode("utf-8", "ignore"))
        return self.offsets[min(self.lead + start + col, len(self.offsets) - 1)]

    def span(self, node: ast.AST) -> tuple[int, int]:
        """Where ``node`` starts and ends in the value as written."""
        line: int = getattr(node, "lineno", 1)
        start = self._index(line, getattr(node, "col_offset", 0))
        end_line: int = getattr(node, "end_lineno", None) or line
        end_col: int | None = getattr(node, "end_col_offset", None)
        end = self._index(end_line, end_col) if end_col is not None else len(self.text)
        return start, end

    def term(self, node: ast.AST) -> tuple[str, Location]:
        """The text of ``node`` as written (a leading sign dropped) and where it starts."""
        start, end = self.span(node)
        segment = self.text[start:end]
        stripped = segment.lstrip("+- \t")  # a term's sign is no part of its dimension
        if stripped and stripped != segment:
            start += len(segment) - len(stripped)
            segment = stripped
        words = " ".join(segment.split())
        if len(words) > 60:
            words = words[:57] + "..."
        return words, self.source.location_in(self.node, self.start + start)


class _Walk:
    """Dimensions of one expression's syntax nodes; problems go to the checker."""

    def __init__(self, checker: _Checker, parsed: _Parsed):
        self.checker = checker
        self.parsed = parsed
        self.dims = checker.dims

    def fail(self, node: ast.AST, message: str) -> None:
        _, location = self.parsed.term(node)
        self.checker.report(location, message)

    def top(self, what: str, expected: Dimension | None) -> Dimension | None:
        node = self.parsed.tree
        return self.sum(node, list(_terms(node)), what, expected)

    def sum(
        self,
        node: ast.AST,
        terms: list[ast.expr],
        what: str | None,
        expected: Dimension | None = None,
        hint: Dimension | None = None,
    ) -> Dimension | None:
        """All ``terms`` of the sum ``node`` must share one dimension: report those that don't.

        ``expected`` (a whole energy, force, ...) is what every term must have. ``hint`` is what
        the sum should have for the product around it to fit: when the terms disagree, it says
        which of them are wrong, rather than a majority vote.
        """
        dims = [self.visit(t, expected or hint) for t in terms]
        pairs = zip(terms, dims, strict=True)
        known = [(t, d) for t, d in pairs if d is not None and not _is_zero(t)]
        if expected is None and len(terms) == 1:
            return dims[0]
        if expected is None and not known:
            return None
        counts = Counter(d for _, d in known)
        if expected is not None:
            reference = expected
        elif hint is not None and hint in counts and len(counts) > 1:
            reference = hint
        else:
            reference = max(counts, key=lambda d: (counts[d], -[k for _, k in known].index(d)))
        if len(counts) == 1 and reference in counts:
            return reference
        whole, _ = self.parsed.term(node)
        where = what if what is not None else f"the sum '{whole}'"
        for term, dim in known:
            if dim == reference:
                continue
            if expected is not None or reference == hint:
                tail = f"expected {reference.expected()}"
            elif len(counts) == 2:
                tail = f"the other terms have {reference.expected()}"
            else:
                tail = f"most terms have {reference.expected()}"
            text, location = self.parsed.term(term)
            self.checker.report(
                location,
                f"term '{text}' of {where} has dimension {dim.describe()};"
                f" {tail}{_hint(reference, dim)}",
            )
        return reference

    def visit(self, node: ast.AST, hint: Dimension | None = None) -> Dimension | None:
        """The dimension of ``node`` (None: unknown); ``hint``: what it should be, if known."""
        if isinstance(node, ast.Constant):
            return DIMENSIONLESS
        if isinstance(node, ast.Name):
            return self.dims.get(real_name(node.id))
        if isinstance(node, ast.UnaryOp):
            return self.visit(node.operand, hint)
        if isinstance(node, ast.BinOp):
            op = node.op
            if isinstance(op, ast.Add | ast.Sub):
                return self.sum(node, list(_terms(node)), None, hint=hint)
            if isinstance(op, ast.Pow):
                return self.power(node)
            if isinstance(op, ast.Mult | ast.Div):
                return self.product(node, hint)
            return None
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            return self.call(node, real_name(node.func.id))
        return None

    def product(self, node: ast.BinOp, hint: Dimension | None) -> Dimension | None:
        """``a*b`` or ``a/b``; the side holding a sum learns what it should be from the other."""
        divide = isinstance(node.op, ast.Div)
        left: Dimension | None
        right: Dimension | None
        if hint is not None and _has_sum(node.right) and not _has_sum(node.left):
            left = self.visit(node.left)
            inner = None if left is None else (left / hint if divide else hint / left)
            right = self.visit(node.right, inner)
        elif hint is not None and _has_sum(node.left) and not _has_sum(node.right):
            right = self.visit(node.right)
            inner = None if right is None else (hint * right if divide else hint / right)
            left = self.visit(node.left, inner)
        else:
            left, right = self.visit(node.left), self.visit(node.right)
        if left is None or right is None:
            return None
        return left / right if divide else left * right

    def power(self, node: ast.BinOp) -> Dimension | None:
        base = self.visit(node.left)
        exponent = self.visit(node.right)
        if exponent is not None and not exponent.dimensionless:
            text, _ = self.parsed.term(node.right)
            self.fail(
                node.right,
                f"exponent '{text}' has dimension {exponent.describe()};"
                " an exponent must be dimensionless",
            )
            return None
        if base is None:
            return None
        if base.dimensionless:
            return DIMENSIONLESS
        value = _constant(node.right)
        if value is None:
            text, _ = self.parsed.term(node.right)
            self.fail(
                node.right,
                f"exponent '{text}' of a quantity with dimension {base.describe()} must be a"
                " number",
            )
            return None
        return base**value

    def call(self, node: ast.Call, name: str) -> Dimension | None:
        args = node.args
        if name == "diff" and args:
            inner = self.visit(args[0])
            order = _constant(args[2]) if len(args) == 3 else Fraction(1)
            if inner is None or order is None:
                return None
            return inner / TIME**order
        dims = [self.visit(a) for a in args]
        if name in _DIMENSIONLESS_ARGUMENT and len(args) == 1:
            dim = dims[0]
            if dim is not None and not dim.dimensionless:
                text, _ = self.parsed.term(args[0])
                self.fail(
                    args[0],
                    f"argument '{text}' of {name} has dimension {dim.describe()}; expected"
                    " dimensionless (an angle in rad or deg, or a ratio)"
                    + _hint(DIMENSIONLESS, dim),
                )
            return DIMENSIONLESS
        if name == "atan2" and len(args) == 2:
            y, x = dims
            if y is not None and x is not None and y != x:
                y_text, _ = self.parsed.term(args[0])
                x_text, _ = self.parsed.term(args[1])
                self.fail(
                    args[1],
                    f"the arguments of atan2 differ in dimension: '{y_text}' has"
                    f" {y.describe()}, '{x_text}' has {x.describe()}",
                )
            return DIMENSIONLESS
        if name == "sqrt" and len(args) == 1:
            return None if dims[0] is None else dims[0] ** Fraction(1, 2)
        if name == "Abs" and len(args) == 1:
            return dims[0]
        if name == "sign":
            return DIMENSIONLESS
        return None


_TRIGONOMETRIC = frozenset("sin cos tan sec csc cot".split())  # noqa: SIM905


def _angle_names(spec: Spec, source: Source) -> set[str]:
    """Names used as angles: inside sin, cos, … (directly or through a definition), or as a
    rigid body's angle or orientation; what a unit-less coordinate's suggested unit rests on."""
    texts: list[Text] = [e for _, e in spec.definitions]
    for body in (*spec.particles, *spec.rigid_bodies):
        texts += [body.mass, *body.position, *body.inertia_components]
        texts += [t for t in (body.inertia,) if t is not None]
    texts += [t for t in (spec.kinetic, spec.potential, spec.dissipation) if t is not None]
    texts += [e for _, e in spec.forces] + list(spec.constraints)
    direct: list[Text] = [b.angle for b in spec.rigid_bodies if b.angle is not None]
    for body in spec.rigid_bodies:
        if body.orientation is not None:
            direct += list(body.orientation.angles)
    angles: set[str] = set()
    for text in direct:
        parsed = _Parsed.make(text, source)
        if parsed is not None:
            angles |= _names(parsed.tree)
    for text in texts:
        parsed = _Parsed.make(text, source)
        if parsed is None:
            continue
        for node in ast.walk(parsed.tree):
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id in _TRIGONOMETRIC
            ):
                for arg in node.args:
                    angles |= _names(arg)
    uses = {d.value: _Parsed.make(e, source) for d, e in spec.definitions}
    for name, parsed in reversed(list(uses.items())):  # a definition used as an angle
        if name in angles and parsed is not None:
            angles |= _names(parsed.tree)
    return angles


def _names(tree: ast.AST) -> set[str]:
    return {real_name(n.id) for n in ast.walk(tree) if isinstance(n, ast.Name)}


_DIMENSIONLESS_ARGUMENT = frozenset(
    "sin cos tan sec csc cot asin acos atan sinh cosh tanh exp log".split()  # noqa: SIM905
)


def _terms(node: ast.expr) -> Iterator[ast.expr]:
    """The terms of a sum, nested sums flattened (``a - (b + c)`` has terms a, b, c)."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add | ast.Sub):
        yield from _terms(node.left)
        yield from _terms(node.right)
    elif (
        isinstance(node, ast.UnaryOp)
        and isinstance(node.op, ast.USub | ast.UAdd)
        and isinstance(node.operand, ast.BinOp)
        and isinstance(node.operand.op, ast.Add | ast.Sub)
    ):
        yield from _terms(node.operand)
    else:
        yield node


def _has_sum(node: ast.AST) -> bool:
    """Whether a sum is a factor of ``node`` (``(a + b)/2``, ``-k*(x - y)``)."""
    if isinstance(node, ast.UnaryOp):
        return _has_sum(node.operand)
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, ast.Add | ast.Sub):
            return True
        if isinstance(node.op, ast.Mult | ast.Div):
            return _has_sum(node.left) or _has_sum(node.right)
    return False


def _is_zero(node: ast.AST) -> bool:
    """A literal 0 fits a sum of any dimension."""
    while isinstance(node, ast.UnaryOp):
        node = node.operand
    return isinstance(node, ast.Constant) and node.value == 0


def _constant(node: ast.AST) -> Fraction | None:
    """The rational value of an exponent made of literals (``2``, ``-1``, ``1/2``, ``0.5``)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
        if isinstance(node.value, bool):
            return None
        return Fraction(str(node.value)) if isinstance(node.value, float) else Fraction(node.value)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
        value = _constant(node.operand)
        if value is None:
            return None
        return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add | ast.Sub | ast.Mult | ast.Div):
        left, right = _constant(node.left), _constant(node.right)
        if left is None or right is None:
            return None
        if isinstance(node.op, ast.Add):
            return left + right
        if isinstance(node.op, ast.Sub):
            return left - right
        if isinstance(node.op, ast.Mult):
            return left * right
        return left / right if right else None
    return None


def _hint(expected: Dimension, actual: Dimension) -> str:
    """``; missing a factor of length?`` when one simple factor would make ``actual`` fit.

    "One factor of X too many" only where ``actual`` has an X to lose; otherwise the missing
    factor is named as it is, ``1/time^2``.
    """
    missing = expected / actual
    if missing.dimensionless:
        return ""
    extra = DIMENSIONLESS / missing
    for simple in (_single, _named):
        if simple(missing):
            return f"; missing a factor of {_factor(missing)}?"
        if simple(extra):
            if all(
                e <= 0 or a >= e for e, a in zip(extra.exponents, actual.exponents, strict=True)
            ):
                return f"; one factor of {_factor(extra)} too many?"
            return f"; missing a factor of {missing.formula()}?"
    return ""


def _factor(d: Dimension) -> str:
    name = d.name
    return f"{d.formula()} ({name})" if name in _HINT_NAMES else d.formula()


_HINT_NAMES = {"velocity", "acceleration", "frequency"}


def _single(d: Dimension) -> bool:
    """One base dimension to a positive integer power: length, time^2."""
    nonzero = [e for e in d.exponents if e]
    return len(nonzero) == 1 and nonzero[0] > 0 and nonzero[0].denominator == 1


def _named(d: Dimension) -> bool:
    return d.name in _HINT_NAMES
