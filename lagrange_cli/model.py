"""The system model: a validated file turned into SymPy symbols and expressions.

:func:`parse_system` checks names (clashes, reserved names) and every expression, reporting all
problems of a file in one pass; the result, :class:`System`, is immutable and is what
:func:`lagrange_cli.mechanics.derive` consumes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
import yaml

from .errors import Collector, InputError, Location
from .expressions import parse_expression
from .schema import BodySpec, Spec, Text, validate
from .symbols import State, acceleration_name, name_problem, velocity_name
from .units import declared_units
from .yamlsource import Source, read_source

MAX_DEFINITION_OPS = 20_000  # a definition (after substitution) larger than this is refused


@dataclass(frozen=True)
class Parameter:
    symbol: sp.Symbol
    value: float | None = None
    description: str = ""
    unit: str = ""  # as written in the file ('' when none); issue 7

    @property
    def name(self) -> str:
        return str(self.symbol.name)


@dataclass(frozen=True)
class Body:
    """A point mass (``inertia`` is None), a planar rigid body, or a 3-D one (``rotation``)."""

    name: str
    mass: sp.Expr
    position: tuple[sp.Expr, ...]
    inertia: sp.Expr | None = None
    angle: sp.Expr | None = None
    rotation: sp.ImmutableMatrix | None = None  # 3-D: R(q, t), body axes as columns
    inertia_tensor: sp.ImmutableMatrix | None = None  # 3-D: about the centre, in body axes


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
    initial: tuple[tuple[str, float], ...] = ()
    title: str = ""
    description: str = ""
    source: Source | None = field(default=None, compare=False)
    #: name -> unit string for time, coordinates, velocities and parameters (issue 7)
    units: dict[str, str] = field(default_factory=dict, hash=False)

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
    source = read_source(str(path))
    stem = "stdin" if str(path) == "-" else Path(path).stem
    return parse_system(source.text, source.name, default_name=stem)


def parse_system(text: str, filename: str = "<string>", default_name: str | None = None) -> System:
    """Validate and build the system described by YAML ``text``."""
    source = Source(filename, text)
    if default_name is None:
        default_name = Path(filename).stem if filename not in ("<string>", "<stdin>") else "system"
    errors = Collector()
    spec = validate(source, default_name, errors)
    return _Builder(spec, errors).build()


class _Builder:
    def __init__(self, spec: Spec, errors: Collector):
        self.spec = spec
        self.source = spec.source
        self.errors = errors
        self.taken: dict[str, tuple[str, Text]] = {}

    def loc(self, text: Text) -> Location:
        return self.source.location(text.node)

    def where(self, text: Text) -> Callable[[int], Location]:
        node = text.node
        return lambda offset: self.source.location_in(node, offset)

    def claim(self, text: Text, role: str) -> bool:
        """Record ``text`` as the name of a ``role``; report a bad or clashing name."""
        problem = name_problem(text.value)
        if problem:
            self.errors.error(self.loc(text), problem)
            return False
        if text.value in self.taken:
            other_role, other = self.taken[text.value]
            line = self.loc(other).line
            self.errors.error(
                self.loc(text),
                f"'{text.value}' is already used as {other_role} (line {line})",
            )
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
            self.taken["t"] = ("the time variable", Text("t", spec.root))
        coordinates = []
        for c in spec.coordinates:
            if self.claim(c, "a coordinate"):
                coordinates.append(c.value)
        parameters: list[tuple[ParameterSpecLike, sp.Symbol]] = []
        for p in spec.parameters:
            if self.claim(p.name, "a parameter"):
                assumptions = {"positive": True} if p.positive else {"real": True}
                parameters.append((p, sp.Symbol(p.name.value, **assumptions)))
        self.state = state = State.make(time_name, coordinates)
        units = declared_units(spec, self.errors)
        self.errors.raise_if_any()  # names must be sound before expressions can be read

        self.scope: dict[str, sp.Expr] = dict(state.names())
        self.scope.update({sym.name: sym for _, sym in parameters})
        values = self._parameter_values(parameters)
        self.later = {name: text for (name, text) in ((d.value, d) for d, _ in spec.definitions)}

        definitions = []
        for name_text, expr_text in spec.definitions:
            if not self.claim(name_text, "a definition"):
                continue
            expr = self.expr(expr_text, f"definition '{name_text.value}'", self_name=name_text.value)
            self.later.pop(name_text.value, None)
            if expr is None:
                self.scope[name_text.value] = sp.Symbol(name_text.value)  # avoid cascades
                continue
            if sp.count_ops(expr) > MAX_DEFINITION_OPS:
                self.errors.error(
                    self.loc(expr_text),
                    f"definition '{name_text.value}' grows beyond {MAX_DEFINITION_OPS} operations",
                )
                continue
            self.scope[name_text.value] = expr
            definitions.append((name_text.value, expr))
        self.later = {}

        particles = tuple(b for b in (self.body(s) for s in spec.particles) if b is not None)
        bodies = tuple(b for b in (self.body(s) for s in spec.rigid_bodies) if b is not None)
        names_seen: dict[str, Text] = {}
        for s in (*spec.particles, *spec.rigid_bodies):
            if s.name.value in names_seen:
                self.errors.error(self.loc(s.name), f"body name '{s.name.value}' is used twice")
            names_seen[s.name.value] = s.name

        kinetic = self.optional(spec.kinetic, "kinetic energy", velocities=True)
        potential = self.optional(spec.potential, "potential", velocities=True)
        dissipation = self.optional(spec.dissipation, "dissipation", velocities=True)
        forces = [sp.S.Zero] * state.n
        index = {q.name: i for i, q in enumerate(state.q)}
        for coord, expr_text in spec.forces:
            if coord.value not in index:
                self.errors.error(
                    self.loc(coord), f"'{coord.value}' is not a coordinate; forces act on one"
                )
                continue
            expr = self.expr(expr_text, f"force on '{coord.value}'", velocities=True)
            if expr is not None:
                forces[index[coord.value]] = expr
        constraints = []
        for c in spec.constraints:
            expr = self.expr(c, "constraint", velocities=False)
            if expr is None:
                continue
            if expr.is_number:
                self.errors.error(self.loc(c), "constraint does not involve any coordinate")
                continue
            if not expr.free_symbols & set(state.q):
                self.errors.error(self.loc(c), "constraint does not involve any coordinate")
                continue
            constraints.append(expr)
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
            initial=initial,
            title=spec.title,
            description=spec.description,
            source=self.source,
            units=units,
        )

    # -- expressions ---------------------------------------------------------------------------
    def unknown(self, name: str, self_name: str | None = None) -> str | None:
        if name == self_name:
            return f"definition '{name}' refers to itself"
        if name in self.later:
            line = self.loc(self.later[name]).line
            return (
                f"'{name}' is defined later (line {line}); definitions may only use earlier ones"
            )
        for q in self.state.q:
            if name == acceleration_name(q.name):
                return f"accelerations like '{name}' cannot appear in a system file"
        return None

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
                self.scope,
                self.where(text),
                time_derivative=self.state.dt,
                time_name=self.state.time.name,
                unknown=lambda name: self.unknown(name, self_name),
            )
        except InputError as error:
            self.errors.extend(error)
            return None
        free = expr.free_symbols
        if free & set(self.state.qdd):
            self.errors.error(
                self.loc(text), f"{what} contains an acceleration (diff of a velocity)"
            )
            return None
        if not velocities and free & set(self.state.qd):
            names = ", ".join(sorted(s.name for s in free & set(self.state.qd)))
            self.errors.error(self.loc(text), f"{what} cannot depend on velocities ({names})")
            return None
        return expr

    def optional(self, text: Text | None, what: str, velocities: bool) -> sp.Expr:
        if text is None:
            return sp.S.Zero
        return self.expr(text, what, velocities=velocities) or sp.S.Zero

    def body(self, spec: BodySpec) -> Body | None:
        label = spec.name.value
        mass = self.expr(spec.mass, f"mass of '{label}'", velocities=False)
        position = [self.expr(p, f"position of '{label}'", velocities=False) for p in spec.position]
        inertia = angle = None
        if spec.inertia is not None and spec.angle is not None:
            inertia = self.expr(spec.inertia, f"inertia of '{label}'", velocities=False)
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
        """A 3-D rigid body: its rotation matrix and inertia tensor (issue 8)."""
        from . import rigid3d

        orientation = spec.orientation
        assert orientation is not None
        what = f"orientation of '{label}'"
        components = [self.expr(c, f"inertia of '{label}'", velocities=False)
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
            rotation = rigid3d.sequence_rotation(
                orientation.sequence.value, tuple(a for a in angles if a is not None)
            )
        tensor = rigid3d.inertia_matrix(tuple(c for c in components if c is not None))
        return Body(label, mass, position, rotation=rotation, inertia_tensor=tensor)

    # -- numbers -------------------------------------------------------------------------------
    def number(self, text: Text, scope: dict[str, sp.Expr], what: str) -> float | None:
        try:
            expr = parse_expression(text.value, scope, self.where(text))
        except InputError as error:
            self.errors.extend(error)
            return None
        try:
            value = float(sp.N(expr))
        except (TypeError, ValueError):
            self.errors.error(self.loc(text), f"{what} must be a real number")
            return None
        if not math.isfinite(value):
            self.errors.error(self.loc(text), f"{what} must be finite")
            return None
        return value

    def _parameter_values(
        self, parameters: list[tuple[ParameterSpecLike, sp.Symbol]]
    ) -> dict[str, float]:
        values: dict[str, float] = {}
        for p, sym in parameters:
            if p.value is None:
                continue
            known: dict[str, sp.Expr] = {k: sp.Float(v) for k, v in values.items()}
            value = self.number(p.value, known, f"value of '{sym.name}'")
            if value is None:
                continue
            if p.positive and value <= 0:
                self.errors.error(
                    self.loc(p.value),
                    f"parameter '{sym.name}' is positive, but its value is {value:g}"
                    " (add 'positive: false' for a parameter that may be zero or negative)",
                )
                continue
            values[sym.name] = value
        return values

    def _initial(self, values: dict[str, float]) -> tuple[tuple[str, float], ...]:
        allowed = {q.name for q in self.state.q} | {velocity_name(q.name) for q in self.state.q}
        known: dict[str, sp.Expr] = {k: sp.Float(v) for k, v in values.items()}
        out = []
        for name, value_text in self.spec.initial:
            if name.value not in allowed:
                hint = ""
                from .expressions import suggest

                hint = suggest(name.value, sorted(allowed))
                self.errors.error(
                    self.loc(name),
                    f"'{name.value}' is not a coordinate or velocity{hint}",
                )
                continue
            value = self.number(value_text, known, f"initial value of '{name.value}'")
            if value is not None:
                out.append((name.value, value))
        return tuple(out)


ParameterSpecLike = object  # the schema's ParameterSpec; kept loose to avoid a cycle in types
_ = yaml
