"""The system model: a validated file turned into SymPy symbols and expressions.

:func:`parse_system` checks names (clashes, reserved names) and every expression, reporting all
problems of a file in one pass; the result, :class:`System`, is immutable and is what
:func:`lagrange_cli.mechanics.derive` consumes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from . import limits
from .bodies import Body
from .errors import Collector, InputError, Location
from .expressions import expression_size, names_in, parse_expression, suggest, to_float
from .schema import BodySpec, ParameterSpec, Spec, Text, validate
from .symbols import State, acceleration_name, name_problem, velocity_name
from .units import declared_units
from .yamlsource import Source, read_source

MAX_DEFINITION_SIZE = 20_000  # tree nodes of a definition, earlier definitions substituted
# a number then a unit, as in '9.81 m/s^2' or '0.5*kg' (the unit is checked with parse_unit)
_NUMBER_AND_UNIT = re.compile(
    r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*\*?\s*([A-Za-z].*)\Z", re.DOTALL
)


@dataclass(frozen=True)
class Parameter:
    symbol: sp.Symbol
    value: float | None = None
    description: str = ""
    unit: str = ""  # as written in the file ('' when none)

    @property
    def name(self) -> str:
        return str(self.symbol.name)


@dataclass(frozen=True)
class System:
    """A mechanical system: what the file says, as SymPy objects."""

    name: str
    state: State
    parameters: tuple[Parameter, ...] = ()
    definitions: tuple[tuple[str, sp.Expr], ...] = ()
    particles: tuple[Body, ...] = ()
    rigid_bodies: tuple[Body, ...] = ()
    kinetic: sp.Expr = sp.S.Zero
    potential: sp.Expr = sp.S.Zero
    dissipation: sp.Expr = sp.S.Zero
    forces: tuple[sp.Expr, ...] = ()
    constraints: tuple[sp.Expr, ...] = ()
    #: a(q, t)·q̇ + b(q, t), each meaning = 0 (linear in the velocities; multipliers after
    #: those of ``constraints``)
    velocity_constraints: tuple[sp.Expr, ...] = ()
    #: where each velocity constraint is written (for messages about it)
    velocity_constraint_locations: tuple[Location, ...] = field(default=(), compare=False)
    initial: tuple[tuple[str, float], ...] = ()
    title: str = ""
    description: str = ""
    source: Source | None = field(default=None, compare=False)
    #: name -> unit string for time, coordinates, velocities and parameters
    units: dict[str, str] = field(default_factory=dict, hash=False)
    #: where each part is written ("definition 'b'", "position of 'bob'", "potential",
    #: "constraint 1"), for messages about what grew too large in the derivation
    locations: dict[str, Location] = field(default_factory=dict, hash=False, compare=False)

    @property
    def coordinates(self) -> tuple[sp.Symbol, ...]:
        return self.state.q

    @property
    def bodies(self) -> tuple[Body, ...]:
        return self.particles + self.rigid_bodies

    def parameter_values(self) -> dict[str, float]:
        """Values of the parameters that have one."""
        return {p.name: p.value for p in self.parameters if p.value is not None}


def load_system(path: str | Path) -> System:
    """Read, validate and build the system in file ``path`` (``-`` for standard input)."""
    with limits.phase("reading the system file"):
        source = read_source(str(path))
        stem = "stdin" if str(path) == "-" else Path(path).stem
        return parse_system(source.text, source.name, default_name=stem)


def parse_system(text: str, filename: str = "<string>", default_name: str | None = None) -> System:
    """Validate and build the system described by YAML ``text``."""
    source = Source(filename, text.removeprefix("\ufeff"))
    if default_name is None:
        default_name = Path(filename).stem if filename not in ("<string>", "<stdin>") else "system"
    errors = Collector()
    spec = validate(source, default_name, errors)
    return _Builder(spec, errors).build()


class _Builder:
    """Names first (all of a file's structural and name errors in one pass), then expressions.

    A definition that fails leaves a stand-in symbol behind (``poisoned``); an expression that
    uses one is dropped without a second message, so one mistake gives one line.
    """

    def __init__(self, spec: Spec, errors: Collector):
        self.spec = spec
        self.source = spec.source
        self.errors = errors
        self.taken: dict[str, tuple[str, Text | None]] = {}
        self.poisoned: set[sp.Symbol] = set()
        self.later: dict[str, Text] = {}
        self.uses: dict[str, set[str]] = {}
        self.in_cycle: set[str] = set()
        self.locations: dict[str, Location] = {}

    def loc(self, text: Text) -> Location:
        if text.offset:
            return self.source.location_in(text.node, text.offset)
        return self.source.location(text.node)

    def where(self, text: Text) -> Callable[[int], Location]:
        node, start = text.node, text.offset
        return lambda offset: self.source.location_in(node, start + offset)

    def claim(self, text: Text, role: str) -> bool:
        """Record ``text`` as the name of a ``role``; report a bad or clashing name."""
        problem = name_problem(text.value)
        if problem:
            self.errors.error(self.loc(text), problem)
            return False
        if text.value in self.taken:
            other_role, other = self.taken[text.value]
            if other is None:
                message = (
                    f"'{text.value}' is {other_role}: choose another name, or name the time"
                    " otherwise with 'time: ...'"
                )
            else:
                message = (
                    f"'{text.value}' is already used as {other_role} (line {self.loc(other).line})"
                )
            self.errors.error(self.loc(text), message)
            return False
        self.taken[text.value] = (role, text)
        return True

    def build(self) -> System:
        spec = self.spec
        time_text = spec.time
        time_name = time_text.value if time_text is not None else "t"
        if time_text is not None:
            self.claim(time_text, "the time variable")
        else:
            self.taken["t"] = ("the time variable", None)
        coordinates = []
        for c in spec.coordinates:
            if self.claim(c, "a coordinate"):
                coordinates.append(c.value)
        parameters: list[tuple[ParameterSpec, sp.Symbol]] = []
        for p in spec.parameters:
            if self.claim(p.name, "a parameter"):
                assumptions = {"positive": True} if p.positive else {"real": True}
                parameters.append((p, sp.Symbol(p.name.value, **assumptions)))
        self.state = state = State.make(time_name, coordinates)
        units = declared_units(spec, self.errors)
        self.errors.raise_if_any()  # names must be sound before expressions can be read

        self.scope: dict[str, sp.Expr] = dict(state.names())
        self.scope.update({sym.name: sym for _, sym in parameters})
        velocities = {s.name for s in state.qd}
        # where velocities are not allowed (positions, masses, constraints) they are not in scope,
        # so that using one is reported at its own column
        self.static_scope = {k: v for k, v in self.scope.items() if k not in velocities}
        values = self._parameter_values(parameters)
        self.symbol_values = {sym: sp.Float(values[sym.name]) for _, sym in parameters
                              if sym.name in values}  # fmt: skip
        self.later = {d.value: d for d, _ in spec.definitions}
        self.uses = {d.value: names_in(e.value) for d, e in spec.definitions}

        definitions = []
        with limits.phase("substituting definitions"):
            for name_text, expr_text in spec.definitions:
                name = name_text.value
                if not self.claim(name_text, "a definition"):
                    continue
                expr = None
                if name not in self.in_cycle:  # else the cycle is reported where it was found
                    expr = self.expr(expr_text, f"definition '{name}'", self_name=name)
                self.later.pop(name, None)
                if (
                    expr is not None
                    and expression_size(expr, MAX_DEFINITION_SIZE) > MAX_DEFINITION_SIZE
                ):
                    self.errors.error(
                        self.loc(expr_text),
                        f"definition '{name}' grows beyond {MAX_DEFINITION_SIZE} terms once earlier"
                        " definitions are substituted (introduce a coordinate or simplify)",
                    )
                    expr = None
                if expr is None:
                    stand_in = sp.Dummy(name)
                    self.poisoned.add(stand_in)
                    expr = stand_in
                else:
                    definitions.append((name, expr))
                self.scope[name] = expr
                self.static_scope[name] = expr
        self.later = {}

        particles = tuple(b for b in (self.body(s) for s in spec.particles) if b is not None)
        bodies = tuple(b for b in (self.body(s) for s in spec.rigid_bodies) if b is not None)
        names_seen: dict[str, Text] = {}
        for s in (*spec.particles, *spec.rigid_bodies):
            if s.name.value in names_seen:
                line = self.loc(names_seen[s.name.value]).line
                self.errors.error(
                    self.loc(s.name),
                    f"body name '{s.name.value}' is used twice (first at line {line}): rename one",
                )
            else:
                names_seen[s.name.value] = s.name

        kinetic = self.optional(spec.kinetic, "kinetic energy", velocities=True)
        potential = self.optional(spec.potential, "potential", velocities=True)
        dissipation = self.optional(spec.dissipation, "dissipation", velocities=True)
        forces = [sp.S.Zero] * state.n
        index = {q.name: i for i, q in enumerate(state.q)}
        for coord, expr_text in spec.forces:
            if coord.value not in index:
                hint = suggest(coord.value, index) or f" (the coordinates are {', '.join(index)})"
                self.errors.error(
                    self.loc(coord),
                    f"'{coord.value}' is not a coordinate: forces are given per coordinate{hint}",
                )
                continue
            expr = self.expr(expr_text, f"force on '{coord.value}'", velocities=True)
            if expr is not None:
                forces[index[coord.value]] = expr
        constraints: list[sp.Expr] = []
        for c in spec.constraints:
            expr = self.expr(c, "constraint", velocities=False)
            if expr is None:
                continue
            self.locations.setdefault(f"constraint {len(constraints) + 1}", self.loc(c))
            if not expr.free_symbols & set(state.q):
                self.errors.error(
                    self.loc(c),
                    "constraint does not involve any coordinate (a constraint f = 0 restricts"
                    " the coordinates)",
                )
                continue
            constraints.append(expr)
        velocity_constraints = []
        velocity_locations = []
        for c in spec.velocity_constraints:
            expr = self.expr(c, "velocity constraint", velocities=True)
            if expr is not None and self._linear_in_velocities(expr, c):
                velocity_constraints.append(expr)
                velocity_locations.append(self.loc(c))
                self.locations.setdefault(
                    f"velocity constraint {len(velocity_constraints)}", self.loc(c)
                )
        if not (particles or bodies) and kinetic == 0 and not self.errors.diagnostics:
            self.errors.error(
                self.source.location(spec.root),
                "the system has no kinetic energy: give 'particles', 'rigid_bodies' or 'kinetic'",
            )
        initial = self._initial(values)
        self.errors.raise_if_any()
        return System(
            name=spec.name,
            state=state,
            parameters=tuple(
                Parameter(sym, values.get(sym.name), p.description, units.get(sym.name, ""))
                for p, sym in parameters
            ),
            definitions=tuple(definitions),
            particles=particles,
            rigid_bodies=bodies,
            kinetic=kinetic,
            potential=potential,
            dissipation=dissipation,
            forces=tuple(forces),
            constraints=tuple(constraints),
            velocity_constraints=tuple(velocity_constraints),
            velocity_constraint_locations=tuple(velocity_locations),
            initial=initial,
            title=spec.title,
            description=spec.description,
            source=self.source,
            units=units,
            locations=self.locations,
        )

    # -- expressions ---------------------------------------------------------------------------
    def unknown(self, name: str, self_name: str | None, what: str) -> str | None:
        """Why ``name`` is not in scope, when there is more to say than "undefined"."""
        if name == self_name:
            return f"definition '{name}' refers to itself: a definition cannot use its own name"
        if name in self.later:
            cycle = self._cycle(name, self_name)
            if cycle:
                self.in_cycle.update(cycle)
                return (
                    f"definitions refer to each other in a cycle ({' -> '.join(cycle)}):"
                    " write one of them without the others"
                )
            line = self.loc(self.later[name]).line
            return (
                f"'{name}' is defined later (line {line}); definitions may only use earlier ones:"
                " move it up"
            )
        for q, qd in zip(self.state.q, self.state.qd, strict=True):
            if name == qd.name:
                return f"{what} cannot depend on velocities ({name})"
            if name == acceleration_name(q.name):
                return (
                    f"accelerations like '{name}' cannot appear in a system file (the equations"
                    " of motion determine them)"
                )
        for suffix in ("_dot", "_ddot"):
            base = name.removesuffix(suffix)
            if base != name and base in self.scope:
                return f"'{name}' would be a derivative of '{base}', which is not a coordinate"
        return None

    def _cycle(self, start: str, target: str | None) -> list[str]:
        """A chain of later definitions from ``start`` back to ``target``, if there is one."""
        if target is None:
            return []
        paths = [[target, start]]
        seen = {start}
        while paths:
            path = paths.pop(0)
            for used in sorted(self.uses.get(path[-1], ())):
                if used == target:
                    return [*path, target]
                if used in self.later and used not in seen:
                    seen.add(used)
                    paths.append([*path, used])
        return []

    def expr(
        self,
        text: Text,
        what: str,
        *,
        velocities: bool = True,
        self_name: str | None = None,
    ) -> sp.Expr | None:
        try:
            expr = parse_expression(
                text.value,
                self.scope if velocities else self.static_scope,
                self.where(text),
                time_derivative=self.state.dt,
                time_name=self.state.time.name,
                unknown=lambda name: self.unknown(name, self_name, what),
            )
        except InputError as error:
            self.errors.extend(error)
            return None
        self.locations.setdefault(what, self.loc(text))
        free = expr.free_symbols
        if free & self.poisoned:
            return None  # uses a definition that failed: already reported
        if free & set(self.state.qdd):
            self.errors.error(
                self.loc(text),
                f"{what} contains an acceleration (diff() of a velocity); a system file may use"
                " coordinates and velocities only",
            )
            return None
        if not velocities and free & set(self.state.qd):
            names = ", ".join(sorted(s.name for s in free & set(self.state.qd)))
            self.errors.error(self.loc(text), f"{what} cannot depend on velocities ({names})")
            return None
        return expr

    def _linear_in_velocities(self, expr: sp.Expr, text: Text) -> bool:
        """Whether ``expr`` is a(q, t)·q̇ + b(q, t) with some a ≠ 0; report it where it is not."""
        velocities = set(self.state.qd)
        used = expr.free_symbols & velocities
        if not used:
            self.errors.error(
                self.loc(text),
                "velocity constraint does not involve any velocity: a constraint f(q, t) = 0"
                " on the coordinates alone belongs under 'constraints'",
            )
            return False
        for v in sorted(used, key=str):
            slope = sp.diff(expr, v)
            if slope.free_symbols & velocities:
                others = ", ".join(sorted(s.name for s in slope.free_symbols & velocities))
                self.errors.error(
                    self.loc(text),
                    f"velocity constraint is not linear in the velocities (its coefficient of"
                    f" {v.name} depends on {others}): write it as a(q, t)·q̇ + b(q, t)",
                )
                return False
        return True

    def constant(self, expr: sp.Expr | None, text: Text, what: str) -> sp.Expr | None:
        """``expr`` if it is constant in time (no coordinates, velocities or time), else None."""
        if expr is None:
            return None
        state = self.state
        varying = expr.free_symbols & {state.time, *state.q, *state.qd}
        if varying:
            names = ", ".join(sorted(str(s) for s in varying))
            self.errors.error(
                self.loc(text),
                f"{what} must be constant (numbers and parameters), but it depends on {names}",
            )
            return None
        return expr

    def optional(self, text: Text | None, what: str, velocities: bool) -> sp.Expr:
        if text is None:
            return sp.S.Zero
        return self.expr(text, what, velocities=velocities) or sp.S.Zero

    def body(self, spec: BodySpec) -> Body | None:
        label = spec.name.value
        what = f"mass of '{label}'"
        mass = self.constant(self.expr(spec.mass, what, velocities=False), spec.mass, what)
        if mass is not None and mass.is_nonpositive:
            self.errors.error(self.loc(spec.mass), f"{what} must be positive, got {mass}")
            mass = None
        elif mass is not None and mass.free_symbols <= set(self.symbol_values):
            try:
                value = to_float(mass.xreplace(self.symbol_values))
            except (TypeError, ValueError):
                value = math.nan
            if value <= 0:
                self.errors.error(
                    self.loc(spec.mass),
                    f"{what} is {value:g} at the parameter values: a mass must be positive",
                )
                mass = None
        position = [self.expr(p, f"position of '{label}'", velocities=False) for p in spec.position]
        inertia = angle = None
        if spec.inertia is not None and spec.angle is not None:
            what = f"inertia of '{label}'"
            inertia = self.expr(spec.inertia, what, velocities=False)
            inertia = self.constant(inertia, spec.inertia, what)
            angle = self.expr(spec.angle, f"angle of '{label}'", velocities=False)
            if inertia is None or angle is None:
                return None
        if mass is None or any(p is None for p in position):
            return None
        if spec.orientation is not None:
            return self.body3d(spec, label, mass, tuple(p for p in position if p is not None))
        return Body(label, mass, tuple(p for p in position if p is not None), inertia, angle)

    def body3d(
        self, spec: BodySpec, label: str, mass: sp.Expr, position: tuple[sp.Expr, ...]
    ) -> Body | None:
        """A 3-D rigid body: its rotation matrix and inertia tensor."""
        from . import rigid3d

        orientation = spec.orientation
        assert orientation is not None
        what = f"orientation of '{label}'"
        sequence: tuple[str, tuple[sp.Expr, ...]] | None = None
        inertia = f"inertia of '{label}'"
        components = [self.constant(self.expr(c, inertia, velocities=False), c, inertia)
                      for c in spec.inertia_components]  # fmt: skip
        if orientation.matrix:
            cells = [[self.expr(c, what, velocities=False) for c in row]
                     for row in orientation.matrix]  # fmt: skip
            if any(c is None for row in cells for c in row) or None in components:
                return None
            rotation = sp.ImmutableMatrix(cells)
            problem = rigid3d.rotation_problem(rotation)
            if problem:
                self.errors.error(self.source.location(orientation.node), problem)
                return None
        else:
            assert orientation.sequence is not None
            angles = [self.expr(a, what, velocities=False) for a in orientation.angles]
            if None in angles or None in components:
                return None
            sequence = (
                orientation.sequence.value.upper(),
                tuple(a for a in angles if a is not None),
            )
            rotation = rigid3d.sequence_rotation(*sequence)
        tensor = rigid3d.inertia_matrix(tuple(c for c in components if c is not None))
        return Body(label, mass, position, rotation=rotation, inertia_tensor=tensor,
                    rotation_sequence=sequence)  # fmt: skip

    # -- numbers -------------------------------------------------------------------------------
    def number(
        self, text: Text, scope: dict[str, sp.Expr], what: str, pending: Mapping[str, str]
    ) -> float | None:
        """The value of ``text``: a number, or an expression of numbers and known values.

        ``pending`` explains names that have no value here (name -> why).
        """

        def unknown(name: str) -> str:
            if name in pending:
                return f"{what} must be a number, and '{name}' {pending[name]}"
            return f"{what} must be a number, not '{name}'"

        try:
            expr = parse_expression(text.value, scope, self.where(text), unknown=unknown)
        except InputError as error:
            self.errors.extend(self._unit_in_value(text, what) or error)
            return None
        if expr.free_symbols & self.poisoned:
            return None  # uses a value that failed: already reported
        try:
            value = to_float(expr)
        except (TypeError, ValueError):
            self.errors.error(self.loc(text), f"{what} must be a real number")
            return None
        if not math.isfinite(value):
            self.errors.error(self.loc(text), f"{what} must be finite")
            return None
        return value

    def _unit_in_value(self, text: Text, what: str) -> InputError | None:
        """A value written with its unit (``9.81 m/s^2``): say where the unit belongs."""
        from .units import parse_unit

        match = _NUMBER_AND_UNIT.match(text.value)
        if match is None:
            return None
        number, unit = match.group(1), match.group(2).strip()
        try:
            parse_unit(unit)
        except InputError:
            return None
        name = what.rsplit(" ", 1)[-1].strip("'")
        if what.startswith("initial value"):
            fix = (
                f"an initial value is a number in the coordinate's unit, declared under"
                f" 'coordinates' ({name.removesuffix('_dot')}: {{unit: ...}})"
            )
        else:
            fix = f"the unit belongs in 'unit:' ({name}: {{value: {number}, unit: {unit}}})"
        return InputError(
            self.where(text)(match.start(2)),
            f"{what} is a number followed by a unit ('{unit}'): {fix}",
        )

    def _parameter_values(
        self, parameters: list[tuple[ParameterSpec, sp.Symbol]]
    ) -> dict[str, float]:
        values: dict[str, float] = {}
        pending = {sym.name: "has no value yet (a value may use those given before it)"
                   for _, sym in parameters}  # fmt: skip
        pending.update({name: "is not a parameter with a value" for name in self.state.names()})
        self.failed: dict[str, sp.Expr] = {}  # stand-ins for values that failed
        masses: dict[str, str] = {}  # a parameter that is a body's mass (all of it) -> the body
        for body in (*self.spec.particles, *self.spec.rigid_bodies):
            masses.setdefault(body.mass.value.strip(), body.name.value)
        for p, sym in parameters:
            if p.value is None:
                pending[sym.name] = "has no value"
                continue
            known: dict[str, sp.Expr] = {k: sp.Float(v) for k, v in values.items()}
            known.update(self.failed)
            value = self.number(p.value, known, f"value of '{sym.name}'", pending)
            if value is not None and value <= 0 and sym.name in masses:
                self.errors.error(
                    self.loc(p.value),
                    f"parameter '{sym.name}' is the mass of '{masses[sym.name]}', and a mass must"
                    f" be positive, but its value is {value:g}",
                )
                value = None
            if value is not None and p.positive and value <= 0:
                self.errors.error(
                    self.loc(p.value),
                    f"parameter '{sym.name}' is positive, but its value is {value:g}"
                    " (add 'positive: false' for a parameter that may be zero or negative)",
                )
                value = None
            if value is None:
                self.failed[sym.name] = stand_in = sp.Dummy(sym.name)
                self.poisoned.add(stand_in)
                continue
            values[sym.name] = value
        self.pending = pending
        return values

    def _initial(self, values: dict[str, float]) -> tuple[tuple[str, float], ...]:
        names = [n for q in self.state.q for n in (q.name, velocity_name(q.name))]
        known: dict[str, sp.Expr] = {k: sp.Float(v) for k, v in values.items()}
        known.update(self.failed)
        pending = {**self.pending, **{n: "is part of the state" for n in self.state.names()}}
        out = []
        for name, value_text in self.spec.initial:
            if name.value not in names:
                hint = suggest(name.value, names) or f" (expected {', '.join(names)})"
                self.errors.error(
                    self.loc(name), f"'{name.value}' is not a coordinate or a velocity{hint}"
                )
                continue
            value = self.number(value_text, known, f"initial value of '{name.value}'", pending)
            if value is not None:
                out.append((name.value, value))
        return tuple(out)
