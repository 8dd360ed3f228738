"""The system-file format (v1), declared once: every key, its kind, default and meaning.

:data:`KEYS` (top level) and the tables of sub-keys are the single source of truth: the validator
below walks the YAML node tree against them, and ``docs/system-file.md`` is checked against them
by a test. Validation collects every structural problem of a file in one pass; names and
expressions are checked later, by :mod:`lagrange_cli.model`.
"""

from __future__ import annotations

from dataclasses import dataclass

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
    choices: tuple[str, ...] = ()  # the only values allowed (letter case aside), when listed


KEYS: tuple[Key, ...] = (
    Key("name", "text", default="the file's stem", doc="short identifier of the system"),
    Key("title", "text", default="none", doc="heading for LaTeX and Markdown output"),
    Key("description", "text", default="none", doc="free text, shown in Markdown output"),
    Key(
        "time",
        "name, or mapping {name, unit}",
        default="t",
        doc="name of the time variable (and its unit, docs/units.md)",
    ),
    Key(
        "coordinates",
        "list of names, or mapping name -> {unit, description}",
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
        "mapping name -> {mass, position, inertia, angle | orientation}",
        default="none",
        doc="rigid bodies: planar (inertia, angle) or 3-D (inertia tensor, orientation)",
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
        "velocity_constraints",
        "list of expressions",
        default="none",
        doc="constraints a(q, t)·q̇ + b(q, t) = 0 linear in the velocities (rolling, skates),"
        " each with a multiplier lambda_{m+k} after the m holonomic ones",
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
    Key("unit", "unit", default="none", doc="unit, such as kg or m/s^2 (docs/units.md)"),
)

#: Keys of ``time`` in its mapping form, ``time: {name: t, unit: s}``.
TIME_KEYS: tuple[Key, ...] = (
    Key("name", "name", required=True, doc="name of the time variable"),
    Key("unit", "unit", default="s", doc="unit of time"),
)

#: Keys of one coordinate in the mapping form, ``l: {unit: m}``.
COORDINATE_KEYS: tuple[Key, ...] = (
    Key("unit", "unit", default="none", doc="unit of the coordinate, such as m or rad"),
    Key("description", "text", default="none", doc="what the coordinate is"),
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
    Key(
        "inertia",
        "expression, or list of 3 or 6 expressions",
        required=True,
        doc="inertia about the centre of mass: a moment (planar), or 3 principal moments or"
        " [Ixx, Iyy, Izz, Ixy, Iyz, Izx] tensor entries in body axes (3-D)",
    ),
    Key("angle", "expression", doc="rotation angle of a planar body (planar bodies only)"),
    Key(
        "orientation",
        "mapping {sequence, angles} or {matrix}",
        doc="orientation of a 3-D body (instead of 'angle')",
    ),
)

#: The rotation sequences ``orientation: {sequence}`` allows: six proper Euler, six Tait–Bryan.
ROTATION_SEQUENCES: tuple[str, ...] = (
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
)  # fmt: skip

#: Keys of a 3-D body's ``orientation``: {sequence, angles} or {matrix}.
ORIENTATION_KEYS: tuple[Key, ...] = (
    Key(
        "sequence",
        "text",
        doc="Euler or Tait–Bryan axes, e.g. ZXZ or ZYX: body-fixed rotations",
        choices=ROTATION_SEQUENCES,
    ),
    Key("angles", "list of 3 expressions", doc="the three rotation angles, in sequence order"),
    Key(
        "matrix",
        "list of 3 rows of 3 expressions",
        doc="rotation matrix R whose columns are the body axes in the fixed frame",
    ),
)

SUBTABLES: dict[str, tuple[Key, ...]] = {
    "parameters": PARAMETER_KEYS,
    "time": TIME_KEYS,
    "coordinates": COORDINATE_KEYS,
    "particles": PARTICLE_KEYS,
    "rigid_bodies": RIGID_BODY_KEYS,
    "orientation": ORIENTATION_KEYS,  # of a 3-D rigid body
}


@dataclass(frozen=True)
class Text:
    """A scalar from the file: its text, the node it came from and where in it the text starts."""

    value: str
    node: yaml.Node
    offset: int = 0  # of the text in the node's value (a name in "l, theta" is not at 0)


@dataclass(frozen=True)
class ParameterSpec:
    name: Text
    value: Text | None = None
    description: str = ""
    positive: bool = True
    unit: Text | None = None


@dataclass(frozen=True)
class BodySpec:
    """A particle (``inertia`` and ``angle`` None) or a planar rigid body."""

    name: Text
    mass: Text
    position: tuple[Text, ...]
    node: yaml.Node
    inertia: Text | None = None
    angle: Text | None = None
    inertia_components: tuple[Text, ...] = ()  # a 3-D body's 3 or 6 inertia entries
    orientation: OrientationSpec | None = None  # a 3-D body's orientation


@dataclass(frozen=True)
class OrientationSpec:
    """A 3-D body's orientation: a rotation ``sequence`` with ``angles``, or a ``matrix``."""

    node: yaml.Node
    sequence: Text | None = None
    angles: tuple[Text, ...] = ()
    matrix: tuple[tuple[Text, ...], ...] = ()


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
    velocity_constraints: tuple[Text, ...] = ()
    initial: tuple[tuple[Text, Text], ...] = ()
    time_unit: Text | None = None  # units
    coordinate_units: tuple[tuple[Text, Text], ...] = ()
    coordinate_descriptions: tuple[tuple[Text, str], ...] = ()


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
        raise InputError(source.location(root), f"expected a mapping of keys, got {kind(root)}")
    v = _Validator(source, errors)
    items = v.mapping_items(root, KEYS, "key")
    fields: dict[str, object] = {}
    for key, value in items.items():
        handler = getattr(v, "key_" + key)
        result = handler(value)
        if result is not None:
            fields[key] = result
    fields.update(v.more)
    if own:
        errors.raise_if_any()
    name = fields.pop("name", default_name)
    return Spec(source=source, root=root, name=str(name), **fields)  # type: ignore[arg-type]


def _shown(node: yaml.Node) -> str:
    """A key as a message shows it: cut to 64 characters."""
    name = str(getattr(node, "value", ""))
    return name if len(name) <= 64 else name[:61] + "..."


class _Validator:
    def __init__(self, source: Source, errors: Collector):
        self.source = source
        self.errors = errors
        self.more: dict[str, object] = {}  # Spec fields a key sets besides its own

    def fail(self, node: yaml.Node, message: str) -> None:
        self.errors.error(self.source.location(node), message)

    # -- shapes ----------------------------------------------------------------------------
    def mapping_items(
        self, node: yaml.MappingNode, keys: tuple[Key, ...], what: str, owner: str = ""
    ) -> dict[str, yaml.Node]:
        """The items of ``node`` by key; unknown and missing keys are reported (a missing key
        as "particle 'block' has no 'mass'" when the ``owner`` is named)."""
        known = {k.name: k for k in keys}
        out: dict[str, yaml.Node] = {}
        for key_node, value in node.value:
            name = key_node.value
            if name not in known:
                hint = suggest(name, known)
                if not hint and what == "key":
                    hint = " (docs/system-file.md lists the keys of a system file)"
                elif not hint:
                    hint = f" (expected {_names(keys)})"
                shown = name if len(name) <= 64 else name[:61] + "..."
                self.fail(key_node, f"unknown {what} '{shown}'{hint}")
                continue
            out[name] = value
        for k in keys:
            if k.required and k.name not in out:
                if owner:
                    self.fail(node, f"{owner} has no '{k.name}'")
                else:
                    self.fail(node, f"missing required {what} '{k.name}'")
        return out

    def scalar(self, node: yaml.Node, what: str) -> Text | None:
        if not isinstance(node, yaml.ScalarNode) or node.tag.endswith(":null"):
            self.fail(node, f"expected {what}, got {kind(node)}")
            return None
        if self.cut_by_comma(node):
            self.fail(
                node,
                "inside [ ] or { } a ',' ends the value, so this expression is cut short:"
                " put it in quotes, like 'atan2(y, x)'",
            )
            return None
        return Text(node.value, node)

    def cut_by_comma(self, node: yaml.ScalarNode) -> bool:
        """Whether a plain scalar in a flow collection was cut short by a ',' in brackets."""
        if node.style is not None or node.value.count("(") <= node.value.count(")"):
            return False
        rest = self.source.text[node.end_mark.index : node.end_mark.index + 200].lstrip()
        return rest.startswith(",")

    def text(self, node: yaml.Node, what: str = "text") -> str | None:
        t = self.scalar(node, what)
        return None if t is None else t.value

    def name_list(self, node: yaml.Node, what: str) -> tuple[Text, ...] | None:
        if isinstance(node, yaml.ScalarNode) and not node.tag.endswith(":null"):
            # a single name, or a comma-separated string "l, theta", is accepted as a list
            parts: list[tuple[str, int]] = []
            start = 0
            for piece in node.value.split(","):
                parts.append((piece.strip(), start + len(piece) - len(piece.lstrip())))
                start += len(piece) + 1
            if all(p for p, _ in parts):
                return tuple(Text(p, node, at) for p, at in parts)
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f"expected a list of {what}, got {kind(node)}")
            return None
        out: list[Text] = []
        for item in node.value:
            t = self.scalar(item, f"a name of {what[:-1] if what.endswith('s') else what}")
            if t is not None:
                out.append(t)
        return tuple(out)

    def pairs(
        self, node: yaml.Node, what: str, value_what: str = "an expression"
    ) -> tuple[tuple[Text, Text], ...] | None:
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, f"expected a mapping of {what}, got {kind(node)}")
            return None
        out = []
        cut = False
        for key_node, value in node.value:
            if cut and isinstance(value, yaml.ScalarNode) and value.tag.endswith(":null"):
                continue  # the rest of an expression cut short by ',': already reported
            cut = isinstance(value, yaml.ScalarNode) and self.cut_by_comma(value)
            value_text = self.scalar(value, value_what)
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
        if isinstance(node, yaml.MappingNode):
            items = self.mapping_items(node, TIME_KEYS, "key of time")
            if "unit" in items:
                self.more["time_unit"] = self.scalar(items["unit"], "a unit of time, such as s")
            if "name" not in items:
                return None
            return self.scalar(items["name"], "the name of the time variable")
        return self.scalar(node, "the name of the time variable")

    def coordinate_mapping(self, node: yaml.MappingNode) -> tuple[Text, ...]:
        """The mapping form ``l: {unit: m, description: ...}``."""
        names, units, descriptions = [], [], []
        for key_node, value in node.value:
            name = Text(key_node.value, key_node)
            names.append(name)
            if isinstance(value, yaml.ScalarNode) and value.tag.endswith(":null"):
                continue
            if not isinstance(value, yaml.MappingNode):
                self.fail(value, f"expected a mapping {{unit, description}}, got {kind(value)}")
                continue
            items = self.mapping_items(value, COORDINATE_KEYS, "key of a coordinate")
            if "unit" in items:
                unit = self.scalar(items["unit"], "a unit, such as m or rad")
                if unit is not None:
                    units.append((name, unit))
            if "description" in items:
                descriptions.append((name, self.text(items["description"]) or ""))
        self.more["coordinate_units"] = tuple(units)
        self.more["coordinate_descriptions"] = tuple(descriptions)
        return tuple(names)

    def key_coordinates(self, node: yaml.Node) -> tuple[Text, ...] | None:
        if isinstance(node, yaml.MappingNode):
            result: tuple[Text, ...] | None = self.coordinate_mapping(node)
            if not result:
                self.fail(node, "a system needs at least one coordinate")
            return result
        if isinstance(node, yaml.SequenceNode):
            mappings = [item for item in node.value if isinstance(item, yaml.MappingNode)]
            if mappings:
                mixed = len(mappings) < len(node.value)
                self.fail(
                    mappings[0],
                    ("'coordinates' mixes the list form ('- theta') and the mapping form"
                     if mixed else "a list of coordinates holds plain names")
                    + ": to give units, write every coordinate as 'name: {unit: ...}' under"
                    " 'coordinates:', without '-'; or list plain names",
                )  # fmt: skip
                return None
        result = self.name_list(node, "coordinates")
        if result is not None and not result and not getattr(node, "value", None):
            self.fail(node, "a system needs at least one coordinate")  # (not: all were bad)
        return result

    def key_parameters(self, node: yaml.Node) -> tuple[ParameterSpec, ...] | None:
        if isinstance(node, yaml.SequenceNode | yaml.ScalarNode) and not node.tag.endswith(":null"):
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
                unit = self.scalar(items["unit"], "a unit, such as kg") if "unit" in items else None
                out.append(ParameterSpec(name, number, description, positive, unit))
            elif isinstance(value, yaml.ScalarNode) and value.tag.endswith(":null"):
                out.append(ParameterSpec(name))
            else:
                number = self.scalar(value, "a number or a mapping {value, description}")
                out.append(ParameterSpec(name, number))
        return tuple(out)

    def key_definitions(self, node: yaml.Node) -> tuple[tuple[Text, Text], ...] | None:
        if isinstance(node, yaml.SequenceNode):
            # also accept a list of one-key mappings, the other common way to write order
            out: list[tuple[Text, Text]] = []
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
            singular = {"particles": "particle", "rigid_bodies": "rigid body"}.get(what, what)
            known = len(self.errors.diagnostics)
            owner = f"{singular} '{_shown(key_node)}'"
            items = self.mapping_items(value, keys, f"key of {singular}", owner)
            misspelt = len(self.errors.diagnostics) > known
            if any(k.required and k.name not in items for k in keys):
                continue
            mass = self.scalar(items["mass"], "an expression for the mass")
            position = self.position(items["position"])
            inertia = angle = None
            components: tuple[Text, ...] = ()
            orientation = None
            if "inertia" in items and "orientation" in items:  # a 3-D body
                if "angle" in items:
                    self.fail(
                        items["angle"],
                        "a body has either 'angle' (planar) or 'orientation' (3-D), not both",
                    )
                components = self.inertia_components(items["inertia"])
                orientation = self.orientation(items["orientation"])
                if not components or orientation is None:
                    continue
            elif "inertia" in items:
                if "angle" not in items:
                    if not misspelt:
                        self.fail(
                            value, "a rigid body needs 'angle' (planar) or 'orientation' (3-D)"
                        )
                    continue
                if isinstance(items["inertia"], yaml.SequenceNode):
                    self.fail(
                        items["inertia"],
                        "a list of moments of inertia needs 'orientation' (a 3-D body);"
                        " a planar body, with 'angle', has one moment of inertia",
                    )
                    continue
                inertia = self.scalar(items["inertia"], "an expression for the inertia")
                angle = self.scalar(items["angle"], "an expression for the angle")
            if mass is None or position is None:
                continue
            out.append(
                BodySpec(
                    Text(key_node.value, key_node),
                    mass,
                    position,
                    value,
                    inertia,
                    angle,
                    inertia_components=components,
                    orientation=orientation,
                )
            )
        return tuple(out)

    def position(self, node: yaml.Node) -> tuple[Text, ...] | None:
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f"expected a list of 1 to 3 components [x, y, z], got {kind(node)}")
            return None
        if not node.value:
            self.fail(node, "a position has 1 to 3 components [x, y, z], got none")
            return None
        if len(node.value) > 3:
            self.fail(
                node.value[3],
                f"a position has at most 3 components [x, y, z], got {len(node.value)}",
            )
            return None
        parts = [self.scalar(item, "an expression") for item in node.value]
        if any(p is None for p in parts):
            return None
        return tuple(p for p in parts if p is not None)

    # -- 3-D rigid bodies ----------------------------------------------------------
    def inertia_components(self, node: yaml.Node) -> tuple[Text, ...]:
        if not isinstance(node, yaml.SequenceNode) or len(node.value) not in (3, 6):
            got = (
                f"{len(node.value)} entries" if isinstance(node, yaml.SequenceNode) else kind(node)
            )
            self.fail(
                node,
                "a 3-D body's inertia is a list of 3 principal moments [I1, I2, I3] or of 6"
                f" components [Ixx, Iyy, Izz, Ixy, Iyz, Izx], got {got}",
            )
            return ()
        parts = [self.scalar(item, "an expression") for item in node.value]
        return tuple(p for p in parts if p is not None) if all(parts) else ()

    def orientation(self, node: yaml.Node) -> OrientationSpec | None:
        if not isinstance(node, yaml.MappingNode):
            self.fail(
                node, f"expected a mapping {{sequence, angles}} or {{matrix}}, got {kind(node)}"
            )
            return None
        known = len(self.errors.diagnostics)
        items = self.mapping_items(node, ORIENTATION_KEYS, "key of orientation")
        misspelt = len(self.errors.diagnostics) > known
        if "matrix" in items:
            if "sequence" in items or "angles" in items:
                self.fail(node, "give either 'sequence' and 'angles', or 'matrix', not both")
                return None
            rows = items["matrix"]
            if (
                not isinstance(rows, yaml.SequenceNode)
                or len(rows.value) != 3
                or not all(
                    isinstance(r, yaml.SequenceNode) and len(r.value) == 3 for r in rows.value
                )
            ):
                self.fail(rows, "a rotation matrix is a list of 3 rows of 3 expressions")
                return None
            cells = [[self.scalar(c, "an expression") for c in r.value] for r in rows.value]
            if not all(c for row in cells for c in row):
                return None
            matrix = tuple(tuple(c for c in row if c is not None) for row in cells)
            return OrientationSpec(node, matrix=matrix)
        if "sequence" not in items or "angles" not in items:
            if not misspelt:
                self.fail(node, "an orientation needs 'sequence' and 'angles' (or a 'matrix')")
            return None
        sequence = self.scalar(items["sequence"], "a rotation sequence such as ZXZ")
        if sequence is not None:
            axes = sequence.value.upper()
            if not (len(axes) == 3 and set(axes) <= set("XYZ") and axes[0] != axes[1] != axes[2]):
                self.fail(
                    items["sequence"],
                    f"'{sequence.value}' is not a rotation sequence: use three of X, Y, Z with no"
                    " axis twice in a row, e.g. ZXZ (Euler angles) or ZYX (Tait–Bryan angles)",
                )
                sequence = None
        angles = items["angles"]
        if not isinstance(angles, yaml.SequenceNode) or len(angles.value) != 3:
            got = f"{len(angles.value)}" if isinstance(angles, yaml.SequenceNode) else kind(angles)
            self.fail(angles, f"expected a list of 3 angles, got {got}")
            return None
        parts = [self.scalar(a, "an expression for an angle") for a in angles.value]
        if sequence is None or not all(parts):
            return None
        return OrientationSpec(node, sequence, tuple(p for p in parts if p is not None))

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
            elif isinstance(item, yaml.ScalarNode) and self.cut_by_comma(item):
                return None  # what follows is the rest of the cut expression
        return tuple(out)

    def key_velocity_constraints(self, node: yaml.Node) -> tuple[Text, ...] | None:
        return self.key_constraints(node)

    def key_initial(self, node: yaml.Node) -> tuple[tuple[Text, Text], ...] | None:
        return self.pairs(node, "initial values", "a number")


def _names(keys: tuple[Key, ...]) -> str:
    return ", ".join(k.name for k in keys)
