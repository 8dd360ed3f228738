"""The file format's structure: each key's valid forms, and the exact message for each wrong one."""

from __future__ import annotations

import pytest

from lagrange_cli import schema
from lagrange_cli.errors import InputError
from lagrange_cli.schema import KEYS, SUBTABLES, Spec, validate
from lagrange_cli.yamlsource import Source


def spec(text: str) -> Spec:
    return validate(Source("f.yaml", text), "stem")


def errors(text: str) -> list[str]:
    with pytest.raises(InputError) as caught:
        spec(text)
    return [str(d).removeprefix("f.yaml:") for d in caught.value.diagnostics]


def test_every_key_is_declared_once_with_a_handler_and_a_doc() -> None:
    names = [k.name for k in KEYS]
    assert len(names) == len(set(names))
    assert [k.name for k in KEYS if k.required] == ["coordinates"]
    for key in KEYS:
        assert callable(getattr(schema._Validator, "key_" + key.name)), key.name
        assert key.doc and key.kind, key.name
    for table in SUBTABLES.values():
        assert all(k.doc and k.kind for k in table)


def test_a_full_file_in_its_structure() -> None:
    s = spec(
        "name: demo\ntitle: Demo\ndescription: free text\ntime: s\ncoordinates: [l, theta]\n"
        "parameters:\n  m: {value: 2, description: bob mass}\n  g: 9.81\n  q: {positive: false}\n"
        "  h:\n"
        "definitions:\n  x: l*sin(theta)\n  y: -l*cos(theta)\n"
        "particles:\n  bob: {mass: m, position: [x, y]}\n"
        "rigid_bodies:\n  rod: {mass: m, position: [0, 0], inertia: m, angle: theta}\n"
        "kinetic: 0\npotential: m*g*y\ndissipation: l_dot**2\nforces: {theta: q}\n"
        "constraints: l - 1\ninitial: {l: 1, theta_dot: 0}\n"
    )
    assert (s.name, s.title, s.description) == ("demo", "Demo", "free text")
    assert s.time is not None and s.time.value == "s"
    assert [c.value for c in s.coordinates] == ["l", "theta"]
    params = {p.name.value: p for p in s.parameters}
    assert list(params) == ["m", "g", "q", "h"]
    m_value = params["m"].value
    assert m_value is not None and m_value.value == "2"
    assert params["m"].description == "bob mass"
    assert params["q"].positive is False and params["q"].value is None
    assert params["h"].value is None and params["h"].positive is True
    assert [(n.value, e.value) for n, e in s.definitions] == [
        ("x", "l*sin(theta)"),
        ("y", "-l*cos(theta)"),
    ]
    (bob,) = s.particles
    assert (bob.name.value, bob.mass.value, [p.value for p in bob.position]) == (
        "bob",
        "m",
        ["x", "y"],
    )
    (rod,) = s.rigid_bodies
    assert rod.inertia is not None and rod.angle is not None
    assert (rod.inertia.value, rod.angle.value) == ("m", "theta")
    assert [(c.value, f.value) for c, f in s.forces] == [("theta", "q")]
    assert [c.value for c in s.constraints] == ["l - 1"]
    assert [(n.value, v.value) for n, v in s.initial] == [("l", "1"), ("theta_dot", "0")]


def test_defaults() -> None:
    s = spec("coordinates: [x]\n")
    assert s.name == "stem"
    assert (s.title, s.description, s.time, s.parameters, s.definitions) == ("", "", None, (), ())
    assert (s.kinetic, s.potential, s.dissipation, s.constraints, s.initial) == (
        None,
        None,
        None,
        (),
        (),
    )


def test_other_forms_of_lists() -> None:
    s = spec(
        "coordinates: 'x,  y ,z'\nparameters: m, k\ndefinitions:\n  - a: x\n  - b: 2*a\n"
        "constraints: [x - y, y - z]\n"
    )
    assert [(c.value, c.offset) for c in s.coordinates] == [("x", 0), ("y", 4), ("z", 7)]
    assert [p.name.value for p in s.parameters] == ["m", "k"]
    assert [(n.value, e.value) for n, e in s.definitions] == [("a", "x"), ("b", "2*a")]
    assert [c.value for c in s.constraints] == ["x - y", "y - z"]


def test_scalars_are_text_whatever_yaml_would_make_of_them() -> None:
    s = spec("name: 1e3\ncoordinates: [x]\npotential: on\nkinetic: 0x10\nparameters: {m: yes}\n")
    assert s.name == "1e3"
    assert s.potential is not None and s.potential.value == "on"
    assert s.kinetic is not None and s.kinetic.value == "0x10"
    (m,) = s.parameters
    assert m.value is not None and m.value.value == "yes"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("coordinates: [x]\nname: [a]\n", "2:7: error: expected text, got a list"),
        ("coordinates: [x]\ntitle: {a: 1}\n", "2:8: error: expected text, got a mapping"),
        ("coordinates: [x]\ndescription:\n", "2:13: error: expected text, got nothing"),
        ("coordinates: [x]\ntime: [t]\n",
         "2:7: error: expected the name of the time variable, got a list"),
        ("coordinates: []\n", "1:14: error: a system needs at least one coordinate"),
        ("coordinates:\n", "1:13: error: expected a list of coordinates, got nothing"),
        ("coordinates: [[x]]\n", "1:15: error: expected a name of coordinate, got a list"),
        ("coordinates: x,,y\n", "1:14: error: expected a list of coordinates, got text"),
        ("coordinates: [x]\nparameters: 3.5e\n", None),  # a name, checked by the model
        ("coordinates: [x]\nparameters: {m: [1]}\n",
         "2:17: error: expected a number or a mapping {value, description}, got a list"),
        ("coordinates: [x]\nparameters: {m: {value: [1]}}\n",
         "2:25: error: expected a number, got a list"),
        ("coordinates: [x]\nparameters: {m: {positive: maybe}}\n",
         "2:28: error: expected true or false, got text"),
        ("coordinates: [x]\nparameters: {m: {valu: 1}}\n",
         "2:18: error: unknown parameter key 'valu' (did you mean 'value'?)"),
        ("coordinates: [x]\nparameters: {m: {colour: red}}\n",
         "2:18: error: unknown parameter key 'colour' (expected value, description, positive,"
         " unit)"),
        ("coordinates: [x]\ndefinitions: [a]\n",
         "2:15: error: expected 'name: expression', got text"),
        ("coordinates: [x]\ndefinitions: x\n",
         "2:14: error: expected a mapping of definitions, got text"),
        ("coordinates: [x]\ndefinitions: {a: [x]}\n",
         "2:18: error: expected an expression, got a list"),
        ("coordinates: [x]\nparticles: {p: 1}\n",
         "2:16: error: expected a mapping with keys mass, position, got a number"),
        ("coordinates: [x]\nparticles: {p: {mass: 1, position: []}}\n",
         "2:36: error: a position has 1 to 3 components [x, y, z], got none"),
        ("coordinates: [x]\nparticles: {p: {mass: 1, position: x}}\n",
         "2:36: error: expected a list of 1 to 3 components [x, y, z], got text"),
        ("coordinates: [x]\nparticles: {p: {mass: [1], position: [x]}}\n",
         "2:23: error: expected an expression for the mass, got a list"),
        ("coordinates: [x]\nkinetic: [1]\n",
         "2:10: error: expected an expression for the kinetic energy, got a list"),
        ("coordinates: [x]\npotential:\n",
         "2:11: error: expected an expression for the potential energy, got nothing"),
        ("coordinates: [x]\ndissipation: {a: 1}\n",
         "2:14: error: expected an expression for the dissipation function, got a mapping"),
        ("coordinates: [x]\nforces: [x]\n",
         "2:9: error: expected a mapping of coordinate -> generalized force, got a list"),
        ("coordinates: [x]\nconstraints: {a: 1}\n",
         "2:14: error: expected a list of expressions f (meaning f = 0), got a mapping"),
        ("coordinates: [x]\ninitial: [1]\n",
         "2:10: error: expected a mapping of initial values, got a list"),
        ("coordinates: [x]\ninitial: {x: [1]}\n", "2:14: error: expected a number, got a list"),
        ("coordinates: [x]\nforces: {x: atan2(x, 1)}\n",
         "2:13: error: inside [ ] or { } a ',' ends the value, so this expression is cut short:"
         " put it in quotes, like 'atan2(y, x)'"),
    ],
)  # fmt: skip
def test_each_key_refuses_the_wrong_shape(text: str, expected: str | None) -> None:
    if expected is None:
        spec(text)
    else:
        assert errors(text) == [expected]


def test_the_root_must_be_a_mapping() -> None:
    assert errors("[x]\n") == ["1:1: error: expected a mapping of keys, got a list"]
    assert errors("x\n") == ["1:1: error: expected a mapping of keys, got text"]
    assert errors("# nothing\n") == [
        "1:1: error: file is empty: a system needs at least 'coordinates'"
    ]


def test_every_structural_problem_is_reported_at_once_in_file_order() -> None:
    assert errors(
        "potentail: 1\ncoordinates: [x]\nparticles:\n  p: {mass: 1, position: [x, 1, 2, 3]}\n"
        "  q: 3\ninitial: [1]\nzzz: 1\n"
    ) == [
        "1:1: error: unknown key 'potentail' (did you mean 'potential'?)",
        "4:36: error: a position has at most 3 components [x, y, z], got 4",
        "5:6: error: expected a mapping with keys mass, position, got a number",
        "6:10: error: expected a mapping of initial values, got a list",
        "7:1: error: unknown key 'zzz' (docs/system-file.md lists the keys of a system file)",
    ]
