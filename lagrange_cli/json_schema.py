"""A JSON Schema (draft 2020-12) of the system file, generated from :mod:`lagrange_cli.schema`.

Editors read it to complete keys and flag mistakes as a file is typed (the YAML language
server's ``# yaml-language-server: $schema=...`` modeline). Every key, its description, kind,
default and allowed values come from the declarations in ``schema.py``; this module only says
which JSON shape each declared *kind* has (:data:`SHAPES`), so the two cannot drift apart.

The schema is deliberately no stricter than ``lagrange check``: every file the checker accepts
validates. What it cannot express (names in scope, units, a constraint's meaning) is left to the
checker. Expressions are strings, or numbers where YAML reads a plain number (``kinetic: 0``).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

from .schema import KEYS, SUBTABLES, Key
from .symbols import MAX_NAME_LENGTH

DIALECT = "https://json-schema.org/draft/2020-12/schema"
#: Where the package ships the generated schema, relative to the package.
PACKAGE_FILE = "data/system-file.schema.json"

Json = dict[str, Any]

_NAME_RE = "[A-Za-z][A-Za-z0-9_]*"
NAME: Json = {"type": "string", "pattern": f"^{_NAME_RE}$", "maxLength": MAX_NAME_LENGTH}
#: A list of names may also be written as one string, "l, theta".
NAMES_TEXT: Json = {
    "type": "string",
    "pattern": rf"^\s*{_NAME_RE}(\s*,\s*{_NAME_RE})*\s*$",
    "description": "names separated by commas, such as 'l, theta'",
}
EXPRESSION: Json = {"type": ["string", "number"]}
NUMBER: Json = {"type": ["number", "string"]}  # a number, or an expression of numbers: pi/4
TEXT: Json = {"type": ["string", "number", "boolean"]}  # any YAML scalar reads as text
UNIT: Json = {"type": ["string", "number"]}
NULL: Json = {"type": "null"}


def _list(item: Json, low: int | None = None, high: int | None = None) -> Json:
    out: Json = {"type": "array", "items": item}
    if low is not None:
        out["minItems"] = low
    if high is not None:
        out["maxItems"] = high
    return out


def _name_map(value: Json, at_least_one: bool = False) -> Json:
    out: Json = {"type": "object", "propertyNames": NAME, "additionalProperties": value}
    if at_least_one:
        out["minProperties"] = 1
    return out


def _exactly_one_of(*names: str) -> list[Json]:
    return [
        {"required": [name], "not": {"anyOf": [{"required": [o]} for o in names if o != name]}}
        for name in names
    ]


def _orientation(table: tuple[Key, ...]) -> Json:
    out = table_schema(table)
    # {sequence, angles} or {matrix}, never a mix
    out["oneOf"] = [
        {"required": ["sequence", "angles"], "not": {"required": ["matrix"]}},
        {
            "required": ["matrix"],
            "not": {"anyOf": [{"required": ["sequence"]}, {"required": ["angles"]}]},
        },
    ]
    return out


def _rigid_body(table: tuple[Key, ...]) -> Json:
    out = table_schema(table)
    out["oneOf"] = _exactly_one_of("angle", "orientation")  # planar or 3-D
    return out


#: The JSON shape of each kind a key is declared with in ``schema.py``; ``table`` is the key's
#: sub-table (``schema.SUBTABLES``), for the kinds that are mappings of declared keys.
SHAPES: dict[str, Callable[[tuple[Key, ...]], Json]] = {
    "text": lambda _: TEXT,
    "name": lambda _: NAME,
    "unit": lambda _: UNIT,
    "number": lambda _: NUMBER,
    "boolean": lambda _: {"type": "boolean"},
    "expression": lambda _: EXPRESSION,
    "name, or mapping {name, unit}": lambda t: {"anyOf": [NAME, table_schema(t)]},
    "list of names, or mapping name -> {unit, description}": lambda t: {
        "anyOf": [
            NAMES_TEXT,
            _list(NAME, low=1),
            _name_map({"anyOf": [NULL, table_schema(t)]}, at_least_one=True),
        ]
    },
    "list of names, or mapping name -> number | {value, description, positive}": lambda t: {
        "anyOf": [NAMES_TEXT, _list(NAME), _name_map({"anyOf": [NULL, NUMBER, table_schema(t)]})]
    },
    "ordered mapping name -> expression": lambda _: {
        "anyOf": [
            _name_map(EXPRESSION),
            _list(_name_map(EXPRESSION) | {"minProperties": 1, "maxProperties": 1}),
        ]
    },
    "mapping name -> {mass, position}": lambda t: _name_map(table_schema(t)),
    "mapping name -> {mass, position, inertia, angle | orientation}": lambda t: _name_map(
        _rigid_body(t)
    ),
    "mapping coordinate -> expression": lambda _: _name_map(EXPRESSION),
    "list of expressions": lambda _: {"anyOf": [EXPRESSION, _list(EXPRESSION)]},
    "mapping name -> number": lambda _: {"type": "object", "additionalProperties": NUMBER},
    "list of 1 to 3 expressions": lambda _: _list(EXPRESSION, 1, 3),
    "expression, or list of 3 or 6 expressions": lambda _: {
        "anyOf": [EXPRESSION, _list(EXPRESSION, 3, 3), _list(EXPRESSION, 6, 6)]
    },
    "mapping {sequence, angles} or {matrix}": lambda _: _orientation(SUBTABLES["orientation"]),
    "list of 3 expressions": lambda _: _list(EXPRESSION, 3, 3),
    "list of 3 rows of 3 expressions": lambda _: _list(_list(EXPRESSION, 3, 3), 3, 3),
}


def _fallback(kind: str) -> Json:
    """A shape for a kind :data:`SHAPES` does not know yet: as loose as its words allow."""
    if "expression" in kind and "list" in kind:
        return {"anyOf": [EXPRESSION, _list(EXPRESSION)]}
    if "mapping" in kind:
        return {"type": "object"}
    return {}


def _default(key: Key) -> Any:
    """The key's default as a JSON value, or None where it is no value (none, the file's stem)."""
    text = key.default
    if not text or text == "none" or " " in text:
        return None
    if key.kind == "boolean":
        return text == "true"
    try:
        return int(text)
    except ValueError:
        return text


def _choices(key: Key) -> Json:
    """The declared values; any letter case, as the checker reads them."""
    exact = "|".join("".join(f"[{c.upper()}{c.lower()}]" for c in v) for v in key.choices)
    return {"anyOf": [{"enum": list(key.choices)}, {"type": "string", "pattern": f"^({exact})$"}]}


def key_schema(key: Key) -> Json:
    """The schema of one declared key: its shape, description, kind and default."""
    if key.choices:
        out: Json = _choices(key)
    elif key.kind in SHAPES:
        out = dict(SHAPES[key.kind](SUBTABLES.get(key.name, ())))
    else:
        out = _fallback(key.kind)
    description = f"{key.doc}. Kind: {key.kind}."
    if key.required:
        description += " Required."
    elif key.default:
        description += f" Default: {key.default}."
    out["description"] = description
    default = _default(key)
    if default is not None:
        out["default"] = default
    return out


def table_schema(keys: tuple[Key, ...]) -> Json:
    """An object with exactly the declared ``keys``."""
    out: Json = {
        "type": "object",
        "properties": {k.name: key_schema(k) for k in keys},
        "additionalProperties": False,
    }
    required = [k.name for k in keys if k.required]
    if required:
        out["required"] = required
    return out


def json_schema() -> Json:
    """The JSON Schema of a system file (format v1)."""
    return {
        "$schema": DIALECT,
        "title": "lagrange-cli system file",
        "description": (
            "A mechanical system for lagrange-cli (format v1, docs/system-file.md):"
            " coordinates, parameters, bodies and energies, from which 'lagrange derive' forms"
            " the equations of motion. Generated from lagrange-cli's declarations of the format"
            " ('lagrange schema')."
        ),
        **table_schema(KEYS),
    }


def to_text(schema: Json) -> str:
    """The schema as the committed file holds it: two-space indented, one newline."""
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"
