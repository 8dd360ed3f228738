"""The system-file format (v1), declared once: every key, its kind, default and meaning.

:data:`KEYS` (top level) and the tables of sub-keys are the single source of truth: the validator
below walks the YAML node tree against them, and ``docs/system-file.md`` is checked against them
by a test. Validation collects every structural problem of a file in one pass; names and
expressions are checked later, by :mod:`lagrange_cli.model`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import yaml

from .errors import Collector, InputError, Location
from .expressions import suggest
from .yamlsource import Source, compose, kind


@dataclass(frozen=True)
class Key:
    """One key of the file format."""

    name: str
    kind: str
    required: bool = False
    default: str = ""
    doc: str = ""


KEYS: tuple[Key, ...] = (
    Key("name", "text", default="the file's stem", doc="short identifier of the system"),
    Key("title", "text", default="none", doc="heading for LaTeX and Markdown output"),
    Key("description", "text", default="none", doc="free text, shown in Markdown output"),
    Key("time", "name", default="t", doc="name of the time variable"),
    Key(
        "coordinates",
        "list of names",
        required=True,
        doc="generalized coordinates, each a function of time",
    ),
    Key(
        "parameters",
        "list of names, or mapping name -> number | {value, description, positive}",
        default="none",
        doc="constant parameters; positive reals unless 'positive: false'",
    ),
    Key(
        "definitions",
        "ordered mapping name -> expression",
        default="none",
        doc="helper quantities; each may use coordinates, parameters, time and earlier ones",
    ),
    Key(
        "particles",
        "mapping name -> {mass, position}",
        default="none",
        doc="point masses; position is a list of 1 to 3 Cartesian components",
    ),
    Key(
        "rigid_bodies",
        "mapping name -> {mass, position, inertia, angle}",
        default="none",
        doc="planar rigid bodies: centre-of-mass position, inertia about it, rotation angle",
    ),
    Key("kinetic", "expression", default="0", doc="extra kinetic energy added to T"),
    Key("potential", "expression", default="0", doc="potential energy U"),
    Key("dissipation", "expression", default="0", doc="Rayleigh dissipation function R"),
    Key(
        "forces",
        "mapping coordinate -> expression",
        default="none",
        doc="generalized non-conservative forces Q_q",
    ),
    Key(
        "constraints",
        "list of expressions",
        default="none",
        doc="holonomic constraints f(q, t) = 0, each with a multiplier lambda_j",
    ),
    Key(
        "initial",
        "mapping name -> number",
        default="none",
        doc="initial state for simulation: coordinates and their '_dot' velocities",
    ),
)

PARAMETER_KEYS: tuple[Key, ...] = (
    Key("value", "number", default="none", doc="numerical value, for simulation"),
    Key("description", "text", default="none", doc="what the parameter is"),
    Key("positive", "boolean", default="true", doc="false makes the parameter merely real"),
)

PARTICLE_KEYS: tuple[Key, ...] = (
    Key("mass", "expression", required=True, doc="mass (constant)"),
    Key("position", "list of 1 to 3 expressions", required=True, doc="Cartesian position"),
)

RIGID_BODY_KEYS: tuple[Key, ...] = (
    Key("mass", "expression", required=True, doc="mass (constant)"),
    Key(
        "position",
        "list of 1 to 3 expressions",
        required=True,
        doc="Cartesian position of the centre of mass",
    ),
    Key("inertia", "expression", required=True, doc="moment of inertia about the centre of mass"),
    Key("angle", "expression", required=True, doc="rotation angle of the body in the plane"),
)

SUBTABLES: dict[str, tuple[Key, ...]] = {
    "parameters": PARAMETER_KEYS,
    "particles": PARTICLE_KEYS,
    "rigid_bodies": RIGID_BODY_KEYS,
}


@dataclass(frozen=True)
class Text:
    """A scalar from the file: its text and the node it came from (for locations)."""

    value: str
    node: yaml.Node


@dataclass(frozen=True)
class ParameterSpec:
    name: Text
    value: Text | None = None
    description: str = ""
    positive: bool = True


@dataclass(frozen=True)
class BodySpec:
    """A particle (``inertia`` and ``angle`` None) or a planar rigid body."""

    name: Text
    mass: Text
    position: tuple[Text, ...]
    node: yaml.Node
    inertia: Text | None = None
    angle: Text | None = None


@dataclass(frozen=True)
class Spec:
    """A system file after structural validation: every value still text, with its node."""

    source: Source
    root: yaml.Node
    name: str
    title: str = ""
    description: str = ""
    time: Text | None = None
    coordinates: tuple[Text, ...] = ()
    parameters: tuple[ParameterSpec, ...] = ()
    definitions: tuple[tuple[Text, Text], ...] = ()
    particles: tuple[BodySpec, ...] = ()
    rigid_bodies: tuple[BodySpec, ...] = ()
    kinetic: Text | None = None
    potential: Text | None = None
    dissipation: Text | None = None
    forces: tuple[tuple[Text, Text], ...] = ()
    constraints: tuple[Text, ...] = ()
    initial: tuple[tuple[Text, Text], ...] = ()
    extra: dict[str, object] = field(default_factory=dict)


def validate(source: Source, default_name: str, errors: Collector | None = None) -> Spec:
    """Check the structure of ``source`` against the format.

    Raises every problem at once; or, given a collector ``errors``, records them there and
    returns what was sound, so that later checks can report theirs in the same pass.
    """
    root = compose(source)
    own = errors is None
    errors = Collector() if errors is None else errors
    if root is None:
        raise InputError(
            Location(source.name, 1, 1), "file is empty: a system needs at least 'coordinates'"
        )
    if not isinstance(root, yaml.MappingNode):
        raise InputError(
            source.location(root), f"expected a mapping of keys, got {kind(root)}"
        )
    v = _Validator(source, errors)
    items = v.mapping_items(root, KEYS, "key")
    fields: dict[str, object] = {}
    for key, value in items.items():
        handler = getattr(v, "key_" + key)
        result = handler(value)
        if result is not None:
            fields[key] = result
    if own:
        errors.raise_if_any()
    name = fields.pop("name", default_name)
    return Spec(source=source, root=root, name=str(name), **fields)  # type: ignore[arg-type]


class _Validator:
    def __init__(self, source: Source, errors: Collector):
        self.source = source
        self.errors = errors

    def fail(self, node: yaml.Node, message: str) -> None:
        self.errors.error(self.source.location(node), message)

    # -- shapes ----------------------------------------------------------------------------
    def mapping_items(
        self, node: yaml.MappingNode, keys: tuple[Key, ...], what: str
    ) -> dict[str, yaml.Node]:
        known = {k.name: k for k in keys}
        out: dict[str, yaml.Node] = {}
        for key_node, value in node.value:
            name = key_node.value
            if name not in known:
                hint = suggest(name, known)
                self.fail(key_node, f"unknown {what} '{name}'{hint}")
                continue
            out[name] = value
        for k in keys:
            if k.required and k.name not in out:
                self.fail(node, f"missing required {what} '{k.name}'")
        return out

    def scalar(self, node: yaml.Node, what: str) -> Text | None:
        if not isinstance(node, yaml.ScalarNode) or node.tag.endswith(":null"):
            self.fail(node, f"expected {what}, got {kind(node)}")
            return None
        return Text(node.value, node)

    def text(self, node: yaml.Node, what: str = "text") -> str | None:
        t = self.scalar(node, what)
        return None if t is None else t.value

    def name_list(self, node: yaml.Node, what: str) -> tuple[Text, ...] | None:
        if isinstance(node, yaml.ScalarNode) and not node.tag.endswith(":null"):
            # a single name, or a comma-separated string "l, theta", is accepted as a list
            parts = [p.strip() for p in node.value.split(",")]
            if all(parts):
                return tuple(Text(p, node) for p in parts)
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f"expected a list of {what}, got {kind(node)}")
            return None
        out = []
        for item in node.value:
            t = self.scalar(item, f"a name of {what[:-1] if what.endswith('s') else what}")
            if t is not None:
                out.append(t)
        return tuple(out)

    def pairs(self, node: yaml.Node, what: str) -> tuple[tuple[Text, Text], ...] | None:
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, f"expected a mapping of {what}, got {kind(node)}")
            return None
        out = []
        for key_node, value in node.value:
            value_text = self.scalar(value, "an expression")
            if value_text is not None:
                out.append((Text(key_node.value, key_node), value_text))
        return tuple(out)

    # -- top-level keys --------------------------------------------------------------------
    def key_name(self, node: yaml.Node) -> str | None:
        return self.text(node)

    def key_title(self, node: yaml.Node) -> str | None:
        return self.text(node)

    def key_description(self, node: yaml.Node) -> str | None:
        return self.text(node)

    def key_time(self, node: yaml.Node) -> Text | None:
        return self.scalar(node, "the name of the time variable")

    def key_coordinates(self, node: yaml.Node) -> tuple[Text, ...] | None:
        result = self.name_list(node, "coordinates")
        if result is not None and not result:
            self.fail(node, "a system needs at least one coordinate")
        return result

    def key_parameters(self, node: yaml.Node) -> tuple[ParameterSpec, ...] | None:
        if isinstance(node, yaml.SequenceNode | yaml.ScalarNode) and not node.tag.endswith(
            ":null"
        ):
            names = self.name_list(node, "parameters")
            return None if names is None else tuple(ParameterSpec(n) for n in names)
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, f"expected a list or mapping of parameters, got {kind(node)}")
            return None
        out = []
        for key_node, value in node.value:
            name = Text(key_node.value, key_node)
            if isinstance(value, yaml.MappingNode):
                items = self.mapping_items(value, PARAMETER_KEYS, "parameter key")
                number = self.scalar(items["value"], "a number") if "value" in items else None
                description = ""
                if "description" in items:
                    description = self.text(items["description"]) or ""
                positive = True
                if "positive" in items:
                    p = items["positive"]
                    if isinstance(p, yaml.ScalarNode) and p.tag.endswith(":bool"):
                        positive = p.value.lower() in ("true", "yes", "on", "y")
                    else:
                        self.fail(p, f"expected true or false, got {kind(p)}")
                out.append(ParameterSpec(name, number, description, positive))
            elif isinstance(value, yaml.ScalarNode) and value.tag.endswith(":null"):
                out.append(ParameterSpec(name))
            else:
                number = self.scalar(value, "a number or a mapping {value, description}")
                out.append(ParameterSpec(name, number))
        return tuple(out)

    def key_definitions(self, node: yaml.Node) -> tuple[tuple[Text, Text], ...] | None:
        if isinstance(node, yaml.SequenceNode):
            # also accept a list of one-key mappings, the other common way to write order
            out = []
            for item in node.value:
                if isinstance(item, yaml.MappingNode) and len(item.value) == 1:
                    part = self.pairs(item, "definitions")
                    out.extend(part or ())
                else:
                    self.fail(item, f"expected 'name: expression', got {kind(item)}")
            return tuple(out)
        return self.pairs(node, "definitions")

    def _bodies(self, node: yaml.Node, keys: tuple[Key, ...], what: str) -> tuple[BodySpec, ...]:
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, f"expected a mapping of {what}, got {kind(node)}")
            return ()
        out = []
        for key_node, value in node.value:
            if not isinstance(value, yaml.MappingNode):
                self.fail(value, f"expected a mapping with keys {_names(keys)}, got {kind(value)}")
                continue
            items = self.mapping_items(value, keys, f"key of {what[:-1]}")
            if any(k.required and k.name not in items for k in keys):
                continue
            mass = self.scalar(items["mass"], "an expression for the mass")
            position = self.position(items["position"])
            inertia = angle = None
            if "inertia" in items:
                inertia = self.scalar(items["inertia"], "an expression for the inertia")
                angle = self.scalar(items["angle"], "an expression for the angle")
            if mass is None or position is None:
                continue
            out.append(
                BodySpec(Text(key_node.value, key_node), mass, position, value, inertia, angle)
            )
        return tuple(out)

    def position(self, node: yaml.Node) -> tuple[Text, ...] | None:
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f"expected a list of 1 to 3 coordinates [x, y, z], got {kind(node)}")
            return None
        if not 1 <= len(node.value) <= 3:
            self.fail(node, f"a position has 1 to 3 components, got {len(node.value)}")
            return None
        parts = [self.scalar(item, "an expression") for item in node.value]
        if any(p is None for p in parts):
            return None
        return tuple(p for p in parts if p is not None)

    def key_particles(self, node: yaml.Node) -> tuple[BodySpec, ...]:
        return self._bodies(node, PARTICLE_KEYS, "particles")

    def key_rigid_bodies(self, node: yaml.Node) -> tuple[BodySpec, ...]:
        return self._bodies(node, RIGID_BODY_KEYS, "rigid_bodies")

    def key_kinetic(self, node: yaml.Node) -> Text | None:
        return self.scalar(node, "an expression for the kinetic energy")

    def key_potential(self, node: yaml.Node) -> Text | None:
        return self.scalar(node, "an expression for the potential energy")

    def key_dissipation(self, node: yaml.Node) -> Text | None:
        return self.scalar(node, "an expression for the dissipation function")

    def key_forces(self, node: yaml.Node) -> tuple[tuple[Text, Text], ...] | None:
        return self.pairs(node, "coordinate -> generalized force")

    def key_constraints(self, node: yaml.Node) -> tuple[Text, ...] | None:
        if isinstance(node, yaml.ScalarNode) and not node.tag.endswith(":null"):
            return (Text(node.value, node),)
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f"expected a list of expressions f (meaning f = 0), got {kind(node)}")
            return None
        out = []
        for item in node.value:
            t = self.scalar(item, "an expression")
            if t is not None:
                out.append(t)
        return tuple(out)

    def key_initial(self, node: yaml.Node) -> tuple[tuple[Text, Text], ...] | None:
        return self.pairs(node, "initial values")


def _names(keys: tuple[Key, ...]) -> str:
    return ", ".join(k.name for k in keys)
