"""The JSON Schema of the system file: generated from the declarations, committed, shipped, and
never stricter than ``lagrange check`` (a file the schema rejects is one the checker rejects)."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from lagrange_cli import schema
from lagrange_cli.cli import main
from lagrange_cli.errors import InputError
from lagrange_cli.json_schema import PACKAGE_FILE, SHAPES, json_schema, to_text
from lagrange_cli.model import parse_system
from lagrange_cli.rigid3d import SEQUENCES
from lagrange_cli.yamlsource import Source, compose

jsonschema = pytest.importorskip("jsonschema")

ROOT = Path(__file__).resolve().parent.parent
COMMITTED = ROOT / "docs" / "schema" / "system-file.schema.json"
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))
INVALID = sorted((ROOT / "tests" / "data" / "invalid").glob("*.yaml"))
REGENERATE = "regenerate it: lagrange schema -o docs/schema/system-file.schema.json"


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(json_schema())


def checker_errors(text: str, name: str = "f.yaml") -> list[str]:
    """What ``lagrange check`` says of ``text`` (the same load), [] when it accepts it."""
    try:
        parse_system(text, name)
    except InputError as error:
        return [d.message for d in error.diagnostics]
    return []


def test_committed_schema_is_fresh() -> None:
    assert COMMITTED.read_text(encoding="utf-8") == to_text(json_schema()), REGENERATE


def test_the_package_ships_the_same_schema() -> None:
    shipped = resources.files("lagrange_cli").joinpath(PACKAGE_FILE).read_text(encoding="utf-8")
    assert shipped == to_text(json_schema()), (
        "regenerate it: lagrange schema -o lagrange_cli/" + PACKAGE_FILE
    )


def test_lagrange_schema_prints_it() -> None:
    result = CliRunner().invoke(main, ["schema"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout) == json_schema()
    assert result.stdout == to_text(json_schema())


def test_it_is_a_valid_draft_2020_12_schema() -> None:
    s = json_schema()
    assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(s)


def test_every_declared_kind_has_a_json_shape() -> None:
    kinds = {k.kind for table in (schema.KEYS, *schema.SUBTABLES.values()) for k in table}
    assert kinds - set(SHAPES) == set(), "add the new kinds to json_schema.SHAPES"


def test_every_key_with_its_description_default_and_required() -> None:
    s = json_schema()
    assert list(s["properties"]) == [k.name for k in schema.KEYS]
    assert s["required"] == ["coordinates"] and s["additionalProperties"] is False
    potential = s["properties"]["potential"]
    assert (
        potential["description"] == ("potential energy U. Kind: expression. Default: 0.")
        and potential["default"] == 0
    )
    assert potential["type"] == ["string", "number"]  # an expression, or a plain number
    assert s["properties"]["time"]["default"] == "t"
    parameter = s["properties"]["parameters"]["anyOf"][2]["additionalProperties"]["anyOf"][2]
    assert list(parameter["properties"]) == [k.name for k in schema.PARAMETER_KEYS]
    assert parameter["properties"]["positive"] == {
        "type": "boolean",
        "description": "false makes the parameter merely real. Kind: boolean. Default: true.",
        "default": True,
    }
    assert parameter["properties"]["value"]["type"] == ["number", "string"]
    body = s["properties"]["particles"]["additionalProperties"]
    assert body["required"] == ["mass", "position"]
    assert body["properties"]["position"]["minItems"] == 1
    assert body["properties"]["position"]["maxItems"] == 3


def test_the_rotation_sequences_are_an_enum() -> None:
    orientation = json_schema()["properties"]["rigid_bodies"]["additionalProperties"]
    sequence = orientation["properties"]["orientation"]["properties"]["sequence"]
    assert sequence["anyOf"][0]["enum"] == list(SEQUENCES)
    assert set(schema.ORIENTATION_KEYS[0].choices) == set(SEQUENCES)


@pytest.mark.parametrize("path", SYSTEMS, ids=lambda p: p.name)
def test_every_example_system_validates(
    path: Path, validator: jsonschema.Draft202012Validator
) -> None:
    errors = [e.message for e in validator.iter_errors(yaml.safe_load(path.read_text("utf-8")))]
    assert errors == []


def test_yaml_shown_in_the_docs_validates(validator: jsonschema.Draft202012Validator) -> None:
    from test_docs import SYSTEM_BLOCKS

    assert len(SYSTEM_BLOCKS) > 5
    for param in SYSTEM_BLOCKS:
        (block,) = param.values
        assert list(validator.iter_errors(yaml.safe_load(block))) == [], param.id


def schema_accepts(validator: jsonschema.Draft202012Validator, text: str) -> bool | None:
    """The schema's verdict on a file, or None where the file is no YAML an editor could read."""
    try:
        compose(Source("f.yaml", text))  # bounded: an alias bomb stops here
    except InputError:
        return None
    return validator.is_valid(yaml.safe_load(text))


def test_files_the_schema_rejects_are_ones_check_rejects(
    validator: jsonschema.Draft202012Validator,
) -> None:
    rejected = []
    for path in INVALID:
        text = path.read_bytes().decode("utf-8", errors="replace")
        if schema_accepts(validator, text) is False:
            rejected.append(path.name)
            assert checker_errors(text, path.name), path.name
    assert {"missing_coordinates.yaml", "empty_file.yaml", "invalid_greek_name.yaml"} <= set(
        rejected
    )


#: Structural mistakes the editor flags as they are typed; each is one the checker refuses too.
STRUCTURAL_MISTAKES = {
    "misspelt key": "coordinates: [x]\npotentail: x**2\n",
    "no coordinates": "potential: 0\n",
    "empty coordinates": "coordinates: []\nkinetic: x_dot**2\n",
    "unknown parameter key": "coordinates: [x]\nparameters: {m: {valu: 1}}\n",
    "particle without mass": "coordinates: [x]\nparticles: {p: {position: [x]}}\n",
    "four components": "coordinates: [x]\nparticles: {p: {mass: 1, position: [x, 0, 0, 0]}}\n",
    "position not a list": "coordinates: [x]\nparticles: {p: {mass: 1, position: x}}\n",
    "positive not boolean": "coordinates: [x]\nparameters: {m: {positive: maybe}}\n",
    "body with angle and orientation": (
        "coordinates: [a]\nrigid_bodies:\n  b: {mass: 1, position: [0, 0, 0], inertia: [1, 1, 1],"
        " angle: a, orientation: {sequence: ZXZ, angles: [a, 0, 0]}}\n"
    ),
    "body without angle": (
        "coordinates: [a]\nrigid_bodies: {b: {mass: 1, position: [0], inertia: 1}}\n"
    ),
    "bad sequence": (
        "coordinates: [a]\nrigid_bodies:\n  b: {mass: 1, position: [0, 0, 0], inertia: [1, 1, 1],"
        " orientation: {sequence: ZZX, angles: [a, 0, 0]}}\n"
    ),
    "matrix and sequence": (
        "coordinates: [a]\nrigid_bodies:\n  b: {mass: 1, position: [0, 0, 0], inertia: [1, 1, 1],"
        " orientation: {sequence: ZXZ, angles: [a, 0, 0], matrix: [[1,0,0],[0,1,0],[0,0,1]]}}\n"
    ),
    "two angles": (
        "coordinates: [a]\nrigid_bodies:\n  b: {mass: 1, position: [0, 0, 0], inertia: [1, 1, 1],"
        " orientation: {sequence: ZXZ, angles: [a, 0]}}\n"
    ),
    "null potential": "coordinates: [x]\nkinetic: x_dot**2\npotential:\n",
    "list as expression": "coordinates: [x]\nkinetic: x_dot**2\npotential: [x]\n",
    "initial value missing": "coordinates: [x]\nkinetic: x_dot**2\ninitial: {x: }\n",
    "non-ASCII name": "coordinates: [θ]\nkinetic: 1\n",
}


@pytest.mark.parametrize("text", STRUCTURAL_MISTAKES.values(), ids=list(STRUCTURAL_MISTAKES))
def test_structural_mistakes_are_flagged_by_both(
    text: str, validator: jsonschema.Draft202012Validator
) -> None:
    assert schema_accepts(validator, text) is False
    assert checker_errors(text)


#: Valid forms the checker accepts that a too-strict schema would flag.
LENIENT_FORMS = {
    "names as one string": "coordinates: l, theta\nparameters: m, g\nkinetic: m*l_dot**2\n",
    "ordered definitions as a list": (
        "coordinates: [x]\ndefinitions:\n  - a: 2*x\n  - b: a + 1\n"
        "kinetic: x_dot**2\npotential: b\n"
    ),
    "one constraint as a scalar": (
        "coordinates: [x, y]\nparticles: {p: {mass: 1, position: [x, y]}}\n"
        "constraints: x**2 + y**2 - 1\n"
    ),
    "lower-case sequence": (
        "coordinates: [a]\nrigid_bodies:\n  b: {mass: 1, position: [0, 0, 0], inertia: [1, 2, 3],"
        " orientation: {sequence: zxZ, angles: [a, 0.5, 0]}}\n"
    ),
    "numbers for expressions": (
        "coordinates: [x]\nparameters: {m: 2, k: {value: pi/4}}\n"
        "particles: {p: {mass: 1, position: [x, 0]}}\npotential: 0\ninitial: {x: 1, x_dot: 0}\n"
    ),
    "a parameter without value": "coordinates: [x]\nparameters: {m: }\nkinetic: m*x_dot**2\n",
    "coordinates with units": (
        "coordinates:\n  x: {unit: m}\n  y:\nparticles: {p: {mass: 1, position: [x, y]}}\n"
    ),
    "time with unit": "time: {name: s, unit: s}\ncoordinates: [x]\nkinetic: x_dot**2\n",
    "title as a number": "title: 2024\ncoordinates: [x]\nkinetic: x_dot**2\n",
}


@pytest.mark.parametrize("text", LENIENT_FORMS.values(), ids=list(LENIENT_FORMS))
def test_every_form_the_checker_accepts_validates(
    text: str, validator: jsonschema.Draft202012Validator
) -> None:
    assert checker_errors(text) == []
    assert [e.message for e in validator.iter_errors(yaml.safe_load(text))] == []


def test_draft_7_tools_read_it_the_same() -> None:
    """Only keywords that mean the same in draft 7 (what many YAML language servers implement):
    a draft-7 validator gives every example and every structural mistake the same verdict."""
    s = {k: v for k, v in json_schema().items() if k != "$schema"}
    jsonschema.Draft7Validator.check_schema(s)
    draft7 = jsonschema.Draft7Validator(s)
    for path in SYSTEMS:
        assert draft7.is_valid(yaml.safe_load(path.read_text("utf-8"))), path.name
    for name, text in STRUCTURAL_MISTAKES.items():
        assert not draft7.is_valid(yaml.safe_load(text)), name
    for name, text in LENIENT_FORMS.items():
        assert draft7.is_valid(yaml.safe_load(text)), name
