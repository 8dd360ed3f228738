"""Names physicists write: ``I``, ``E``, ``Q``, ``N``, ``S``, ``O``, ``lambda`` are plain symbols.

They are accepted as coordinates, parameters and definitions; inside they are plain real symbols
(never the imaginary unit or Euler's number); the JSON keeps them as written and
:func:`lagrange_cli.read_expression` reads every JSON expression back to the derivation's own
expression; LaTeX prints ``\\lambda``; messages about ``lambda`` point at the right column.
"""

from __future__ import annotations

import json
import random
import re
from pathlib import Path
from typing import Any

import pytest
import sympy as sp
from click.testing import CliRunner

import lagrange_cli
from lagrange_cli.cli import main
from lagrange_cli.document import document
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.readback import expression_names
from lagrange_cli.render import json_expr, latex_name
from lagrange_cli.units import check_dimensions

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))

# A particle in a harmonic well with a coupling: each name is one SymPy or Python would misread.
NAMES = """\
name: names
coordinates: [I, lambda]
parameters:
  Q: {value: 2}
  N: {value: 3}
  S: {value: 1.5}
  O: {value: 0.5}
  E: {value: 1.1}
definitions:
  Lambda: Q*I
particles:
  a: {mass: N, position: [I, lambda]}
potential: S*I**2/2 + O*lambda**2/2 + E*Lambda*lambda/10 + E*exp(1)*I
initial: {I: 0.1, lambda: 0.3}
"""


def names_derivation() -> Derivation:
    return derive(parse_system(NAMES, "names.yaml"))


def test_reserved_looking_names_are_plain_real_symbols() -> None:
    d = names_derivation()
    s = d.state
    I, lam = s.q  # noqa: E741
    Q, N, S, O, E = (p.symbol for p in d.system.parameters)  # noqa: E741
    assert [type(x) for x in (I, lam, Q, N, S, O, E)] == [sp.Symbol] * 7
    assert (I.name, lam.name) == ("I", "lambda")
    assert I is not sp.I and E is not sp.E and N.is_real and I.is_real
    # hand-derived: N I'' = -S I - E Q lambda / 10 - E e, N lambda'' = -O lambda - E Q I / 10
    assert d.accelerations is not None
    want_I = (-S * I - E * Q * lam / 10 - E * sp.E) / N
    want_lam = (-O * lam - E * Q * I / 10) / N
    assert sp.simplify(d.accelerations[I] - want_I) == 0
    assert sp.simplify(d.accelerations[lam] - want_lam) == 0
    assert not d.lagrangian.has(sp.I)


def test_json_keeps_the_names_and_euler_number_is_exp_1() -> None:
    data = json.loads(document(names_derivation(), "json"))
    assert data["coordinates"] == ["I", "lambda"]
    assert data["parameters"] == ["E", "N", "O", "Q", "S"]
    assert "exp(1)*E" in data["accelerations"]["I"] or "E*exp(1)" in data["accelerations"]["I"]
    assert json_expr(sp.E * sp.Symbol("E")) in ("exp(1)*E", "E*exp(1)")


def test_latex_names_of_lambda() -> None:
    assert latex_name("lambda") == "\\lambda"
    assert latex_name("Lambda") == "\\Lambda"
    assert latex_name("lambda_dot") == "\\dot{\\lambda}"
    assert latex_name("lambda_1") == "\\lambda_{1}"
    tex = document(names_derivation(), "latex")
    assert "\\ddot{\\lambda}" in tex and "\\ddot{I}" in tex


def test_multipliers_do_not_collide_with_a_user_lambda() -> None:
    text = """\
coordinates: [x, y]
parameters: {lambda: 2.0, g: 9.8}
particles: {p: {mass: lambda, position: [x, y]}}
potential: lambda*g*y
constraints: [x**2 + y**2 - 1]
"""
    d = derive(parse_system(text, "c.yaml"))
    names = {m.name for m in d.multipliers}
    assert names == {"lambda_1"}
    assert {s.name for e in d.equations for s in e.free_symbols} >= {"lambda", "lambda_1"}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("coordinates: [lambda1]\nkinetic: lambda1_dot**2\n",
         "c.yaml:1:15: error: 'lambda1' is reserved: names 'lambdaN' print as the constraint"
         " multipliers 'lambda_N' (λ₁); choose another"),
        ("coordinates: [x]\nkinetic: x_dot**2 + 2lambda\n",
         "c.yaml:2:21: error: invalid number (a product needs '*', as in 2*x)"),
        ("coordinates: [x]\nkinetic: x_dot**2*lambda\n",
         "c.yaml:2:19: error: undefined name 'lambda'"),
        ("coordinates: [x]\nparameters: [lambda]\nkinetic: x_dot**2*lambda lambda\n",
         "c.yaml:3:26: error: syntax error in expression at 'lambda' (a missing '*'?)"),
        ("coordinates: [x]\nkinetic: x_dot**2*E\n",
         "c.yaml:2:19: error: undefined name 'E' (Euler's number is written exp(1); a quantity E"
         " is declared as a parameter)"),
    ],
)  # fmt: skip
def test_messages_about_these_names(text: str, message: str) -> None:
    with pytest.raises(InputError) as error:
        parse_system(text, "c.yaml")
    assert str(error.value).splitlines()[0] == message


def test_units_are_checked_through_lambda() -> None:
    text = """\
coordinates: {x: {unit: m}}
parameters:
  lambda: {value: 2.0, unit: kg/m}
  L: {value: 1.0, unit: m}
kinetic: lambda*L*x_dot**2/2 + lambda*x_dot
"""
    problems = [str(d) for d in check_dimensions(parse_system(text, "u.yaml"))]
    assert len(problems) == 1
    assert problems[0].startswith("u.yaml:5:32: error: term 'lambda*x_dot' of kinetic energy")


def _expressions(data: Any, key: str = "") -> list[tuple[str, str]]:
    """Every (key path, expression text) of a derivation's JSON."""
    skip = {"name", "title", "description", "reason", "kind", "time", "solve_status", "units",
            "coordinates", "velocities", "parameters", "multipliers", "notes",
            "hamiltonian_note"}  # fmt: skip
    out: list[tuple[str, str]] = []
    if isinstance(data, dict):
        for k, v in data.items():
            if k not in skip:
                out += _expressions(v, f"{key}.{k}")
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out += _expressions(v, f"{key}[{i}]")
    elif isinstance(data, str):
        out.append((key, data))
    return out


def sympy_recipe(text: str, data: dict[str, Any]) -> sp.Expr:
    """The recipe of docs/cli.md: ``parse_expr`` with every name of the JSON as a plain symbol."""
    from sympy.parsing.sympy_parser import parse_expr

    coordinates = data["coordinates"]
    names = [data["time"], *coordinates, *data["velocities"], *data["parameters"]]
    names += [*data["multipliers"], *(f"{q}_ddot" for q in coordinates)]
    names += [f"p_{q}" for q in coordinates]
    local = {n: sp.Symbol(n, real=True) for n in names}
    local["_lmbda"] = local.pop("lambda", sp.Symbol("lambda"))  # lambda is a Python keyword
    return parse_expr(re.sub(r"\blambda\b", "_lmbda", text), local_dict=local)


def _value(expr: sp.Expr, point: dict[str, float]) -> complex:
    values = {s: point[s.name] for s in expr.free_symbols}
    return complex(sp.N(expr.xreplace(values), 30))


def _check_round_trip(d: Derivation) -> int:
    data = json.loads(document(d, "json", hamiltonian=True))
    pairs = _expressions(data)
    names = expression_names(d)
    rng = random.Random(d.system.name)
    point = {name: rng.uniform(0.5, 1.5) for name in names}
    for key, text in pairs:
        expr = lagrange_cli.read_expression(text, d)
        assert expr.free_symbols <= set(names.values()), key
        assert _value(expr, point) == pytest.approx(
            _value(sympy_recipe(text, data), point), rel=1e-12, abs=1e-12
        ), key
    ours = [(d.lagrangian, data["lagrangian"])]
    if d.accelerations is not None:
        ours += [(d.accelerations[q], data["accelerations"][q.name]) for q in d.state.q]
    for expr, text in ours:
        got = lagrange_cli.read_expression(text, d)
        assert got.free_symbols <= expr.free_symbols
        assert _value(got, point) == pytest.approx(_value(expr, point), rel=1e-12, abs=1e-12)
    return len(pairs)


def test_read_expression_round_trips_the_names_system() -> None:
    assert _check_round_trip(names_derivation()) > 10


@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_read_expression_round_trips_every_json_expression(path: Path) -> None:
    assert _check_round_trip(derive(load_system(path))) > 5


def test_cli_derives_a_file_with_every_such_name(tmp_path: Path) -> None:
    path = tmp_path / "names.yaml"
    path.write_text(NAMES)
    result = CliRunner().invoke(main, ["derive", str(path), "--format", "json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["coordinates"] == ["I", "lambda"]
    checked = CliRunner().invoke(main, ["check", str(path)])
    assert checked.exit_code == 0, checked.output


def test_euler_number_is_never_printed_as_a_user_name() -> None:
    from lagrange_cli.render import latex_expr, text_expr

    e, E = sp.Symbol("e", positive=True), sp.Symbol("E", positive=True)
    expr = e * sp.E + E * sp.exp(e)
    assert latex_expr(expr) == "E \\mathrm{e}^{e} + e \\mathrm{e}"
    assert "ℯ" in text_expr(e * sp.E)
    assert json_expr(e * sp.E) in ("exp(1)*e", "e*exp(1)")
    assert latex_expr(sp.E * E) == "E \\mathrm{e}"  # Euler's number is always upright
