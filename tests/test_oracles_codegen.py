"""Generated code against SymPy's own evaluation of the equations, and small outputs by hand.

What is checked, and against what:

- the generated Python, executed in this process, against the derivation's accelerations
  evaluated through ``sympy.lambdify`` (an independent printer and evaluation path): the
  explicit form, with sec, csc and cot in the equations, the mass-matrix form of a constrained
  system (against the explicit accelerations of the same system), parameters passed or baked
  in, and with common subexpressions switched off by the size budget;
- the solve form's documented layout K = [[M, −Aᵀ], [A, 0]], r = [F; −b], entry by entry;
- the complete Python, C and JavaScript text of a one-coordinate spring, written out by hand
  (state order, parameters in order, nan for a value the file does not give, a missing
  initial velocity 0 and a missing coordinate nan);
- C compiled with warnings as errors for a system without parameters, and JavaScript run under
  node (values, defaults, the initial state, ``emit_js_function``), each only where the tool is
  installed;
- the refusals: an unknown language, a singular mass matrix (with its null space and where).

Mutation testing runs this file against every mutant of ``codegen``: it stays small (one- and
two-coordinate systems), with at most one compiler and one node run.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import random
import shutil
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sympy as sp

from lagrange_cli import limits
from lagrange_cli.codegen import (
    Program,
    build_program,
    emit_c,
    emit_js,
    emit_js_function,
    emit_python,
    generate,
)
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import parse_system

pytestmark = pytest.mark.core

# m ẍ = −k x: ẍ = −k x/m. k has no value in the file; x_dot has no initial value (0).
SPRING = """\
name: spring
coordinates: [x]
parameters: {m: {value: 2}, k: {description: stiffness}}
particles: {p: {mass: m, position: [x]}}
potential: k*x**2/2
initial: {x: 0.5}
"""

# U = sec x + csc(x + 2) + cot(x + 1): m ẍ = −U'(x), with sec' = sec tan, csc' = −csc cot,
# cot' = −csc² = −(1 + cot²).
TRIG = """\
name: trig
coordinates: [x]
parameters: {m: {value: 1.5}}
particles: {p: {mass: m, position: [x]}}
potential: sec(x) + csc(x + 2) + cot(x + 1)
initial: {x: 0.3}
"""

# A bob on a rod, in Cartesian coordinates with x² + y² − l² = 0; initial y and both
# velocities are left out.
ROD = """\
name: rod
title: Pendulum on a rod
coordinates: [x, y]
parameters: {m: {value: 1.0}, l: {value: 1.0}, g: {value: 9.81}}
particles: {bob: {mass: m, position: [x, y]}}
potential: m*g*y
constraints: [x**2 + y**2 - l**2]
initial: {x: 0.6}
"""

# No parameters at all; x appears in no equation (ẍ = 0).
BARE = """\
name: bare
coordinates: [x]
kinetic: x_dot**2/2
initial: {x: 1}
"""

# T = ½ (ẋ + ż)²: M = [[1, 1], [1, 1]] is singular.
SINGULAR = """\
name: singular
coordinates: [x, z]
parameters: {m: {value: 1}}
particles: {p: {mass: m, position: [x + z]}}
initial: {x: 0, z: 0}
"""

# The same constraint twice: the augmented matrix is singular, with no coordinate to blame.
TWICE = """\
name: twice
coordinates: [x, y]
parameters: {m: {value: 1}}
particles: {p: {mass: m, position: [x, y]}}
constraints: [x - y, 2*x - 2*y]
initial: {x: 0, y: 0}
"""


@functools.cache
def derivation(text: str, solve: str = "auto") -> Derivation:
    name = text.split("\n", 1)[0].removeprefix("name: ")
    return derive(parse_system(text, f"{name}.yaml"), solve=solve)


def load(source: str) -> dict[str, Any]:
    namespace: dict[str, Any] = {"__name__": "generated"}
    exec(compile(source, "<generated>", "exec"), namespace)  # the code under test, in-process
    return namespace


def reference(d: Derivation, values: dict[str, float]) -> Callable[[float, list[float]], list]:
    """dy/dt from the derivation's explicit accelerations, through ``sympy.lambdify``."""
    s = d.system.state
    assert d.accelerations is not None
    numbers = {p.symbol: values[p.name] for p in d.system.parameters}
    exprs = [sp.sympify(d.accelerations[q]).xreplace(numbers) for q in s.q]
    f = sp.lambdify((s.time, *s.q, *s.qd), exprs, modules="math")
    n = s.n
    return lambda t, y: [*y[n:], *f(t, *y)]


def states(n: int, count: int = 4, seed: int = 3) -> list[tuple[float, list[float]]]:
    rng = random.Random(seed)
    return [
        (rng.uniform(0, 2), [rng.uniform(-0.9, 0.9) for _ in range(2 * n)]) for _ in range(count)
    ]


def defaults(d: Derivation) -> dict[str, float]:
    return {p.name: p.value for p in d.system.parameters if p.value is not None}


# -- values of the generated Python ------------------------------------------------------------
def test_python_with_sec_csc_cot_matches_lambdify() -> None:
    d = derivation(TRIG)
    program = build_program(d, "python")
    # the targets without sec, csc, cot get them as 1/cos, 1/sin, 1/tan
    (acceleration,) = program.accelerations
    everything = [acceleration, *(e for _, e in program.temporaries)]
    assert not any(e.has(sp.sec, sp.csc, sp.cot) for e in everything)
    module = load(emit_python(program))
    params = module["default_parameters"]()
    assert params == {"m": 1.5}
    expected = reference(d, params)
    for t, y in states(1):
        np.testing.assert_allclose(module["rhs"](t, y, params), expected(t, y), rtol=1e-12)


def test_python_mass_matrix_form_of_a_constrained_system_matches_the_explicit_form() -> None:
    explicit = derivation(ROD)
    solved = derivation(ROD, "never")
    program = build_program(solved, "python")
    assert program.mode == "solve" and program.accelerations == ()
    source = emit_python(program)
    # the header says how the accelerations are found; NumPy is imported beside math
    assert source.startswith(
        '"""Pendulum on a rod: first-order ODE right-hand side, generated by lagrange-cli.\n'
    )
    assert (
        "  g = 9.81\nThe accelerations are found by solving the mass-matrix system at each"
        ' call.\n"""\n\nimport math\n\nimport numpy\n\n\ndef rhs(t, y, params):\n'
    ) in source
    module = load(source)
    params = module["default_parameters"]()
    expected = reference(explicit, params)
    for t, y in states(2):
        np.testing.assert_allclose(module["rhs"](t, y, params), expected(t, y), rtol=1e-10)


def test_baked_parameters_replace_the_params_argument() -> None:
    d = derivation(SPRING)
    program = build_program(d, "python")
    baked = load(emit_python(program, baked={"m": 2.0, "k": 8.0}))
    assert baked["rhs"](0.0, [0.5, 0.25]) == [0.25, -2.0]  # ẍ = −(8/2)·0.5
    # a parameter missing from the baked values is nan, and so is what depends on it
    missing = load(emit_python(program, baked={"m": 2.0}))
    velocity, acceleration = missing["rhs"](0.0, [0.5, 0.25])
    assert velocity == 0.25 and math.isnan(acceleration)
    text = emit_python(program, baked={"m": 2.0})
    assert "def rhs(t, y):\n" in text
    assert "    m = 2.0\n    k = math.nan\n" in text


def test_without_common_subexpressions_the_code_is_the_same_function(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    d = derivation(ROD)
    with_cse = build_program(d, "python")
    # the accelerations share subexpressions, named cse0, cse1, … (no user name is)
    names = [str(symbol) for symbol, _ in with_cse.temporaries]
    assert names and names == [f"cse{i}" for i in range(len(names))]
    monkeypatch.setattr(limits, "MAX_CSE", 0)  # past the budget: no sympy.cse
    program = build_program(d, "python")
    assert program.temporaries == ()
    source = emit_python(program)
    assert "cse" not in source
    module = load(source)
    params = module["default_parameters"]()
    expected = reference(d, params)
    for t, y in states(2):
        np.testing.assert_allclose(module["rhs"](t, y, params), expected(t, y), rtol=1e-12)


# -- the solve form's layout -------------------------------------------------------------------
def evaluate(program: Program, exprs: list[Any], t: float, y: list[float]) -> list[float]:
    """Values of ``exprs`` of ``program`` at (t, y) and the file's parameter values."""
    values: dict[Any, Any] = {program.time: sp.Float(t)}
    values.update(zip(program.state, map(sp.Float, y), strict=True))
    values.update(zip(program.params, (sp.Float(v) for v in program.parameter_values), strict=True))
    for symbol, e in program.temporaries:
        values[symbol] = e.xreplace(values)
    return [float(sp.sympify(e).xreplace(values)) for e in exprs]


def test_solve_form_is_the_augmented_system_of_the_derivation() -> None:
    d = derivation(ROD, "never")
    s = d.system.state
    program = build_program(d, "c")
    n, m = 2, 1
    assert len(program.matrix) == n + m and all(len(row) == n + m for row in program.matrix)
    assert len(program.vector) == n + m
    M, F = d.mass_matrix, d.forcing
    A, b = d.constraint_jacobian, d.constraint_bias
    zero = sp.S.Zero
    # K = [[M, −Aᵀ], [A, 0]], r = [F; −b]
    expected_K = [
        [M[0, 0], M[0, 1], -A[0, 0]],
        [M[1, 0], M[1, 1], -A[0, 1]],
        [A[0, 0], A[0, 1], zero],
    ]
    expected_r = [F[0], F[1], -b[0]]
    numbers = {p.symbol: p.value for p in d.system.parameters}
    for t, y in states(2):
        point = {s.time: t, **dict(zip((*s.q, *s.qd), y, strict=True)), **numbers}
        for i in range(n + m):
            got = evaluate(program, list(program.matrix[i]), t, y)
            want = [float(sp.sympify(e).xreplace(point)) for e in expected_K[i]]
            np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
        got = evaluate(program, list(program.vector), t, y)
        want = [float(sp.sympify(e).xreplace(point)) for e in expected_r]
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


def test_program_describes_the_system() -> None:
    d = derivation(ROD)
    program = build_program(d, "python")
    assert program.mode == "explicit"
    assert (program.name, program.title) == ("rod", "Pendulum on a rod")
    assert program.coordinates == ("x", "y")
    assert program.state_names == ("x", "y", "x_dot", "y_dot")
    # y is the name of the state vector in the generated code: that coordinate becomes y_
    assert [str(s) for s in program.state] == ["x", "y_", "x_dot", "y_dot"]
    assert str(program.time) == "t"
    assert program.parameter_names == ("m", "l", "g")
    assert program.parameter_values == (1.0, 1.0, 9.81)
    # a coordinate without an initial value has none; a velocity without one starts at 0
    assert program.initial == (0.6, None, 0.0, 0.0)
    assert len(program.accelerations) == 2
    assert build_program(d, "c", name="lg_model").name == "lg_model"
    spring = build_program(derivation(SPRING), "js")
    assert (spring.title, spring.parameter_docs) == ("spring", ("", "stiffness"))


# -- complete small outputs, by hand ---------------------------------------------------------------
SPRING_PYTHON = '''\
"""spring: first-order ODE right-hand side, generated by lagrange-cli.

rhs(t, y, params) returns dy/dt for the state
  y[0] = x
  y[1] = x_dot
parameters:
  m = 2.0
  k = no value in the file  (stiffness)
"""

import math


def rhs(t, y, params):
    """dy/dt at time t for state y."""
    x, x_dot = y
    m = params['m']
    k = params['k']
    return [
        x_dot,
        -k*x/m,
    ]


def default_parameters():
    """The parameter values of the system file (nan where it gives none)."""
    return {
        'm': 2.0,
        'k': math.nan,
    }


def initial_state():
    """The initial state y of the system file (nan where it gives none)."""
    return [0.5, 0.0]
'''

SPRING_C = """\
/*
 * spring: first-order ODE right-hand side, generated by lagrange-cli.
 *
 * rhs(t, y, params) returns dy/dt for the state
 *   y[0] = x
 *   y[1] = x_dot
 * parameters:
 *   m = 2.0
 *   k = no value in the file  (stiffness)
 *
 * int spring_rhs(double t, const double *y, const double *params, double *dydt);
 * params[i] in the order above (SPRING_N_PARAMS of them); returns 0, or -1
 * where the mass matrix is singular.
 */
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_E
#define M_E 2.71828182845904523536
#endif

#define SPRING_N_STATE 2
#define SPRING_N_PARAMS 2

int spring_rhs(double t, const double *y, const double *params, double *dydt)
{
    (void)t;
    (void)params;
    const double x = y[0];
    const double x_dot = y[1];
    const double m = params[0];
    const double k = params[1];
    dydt[0] = x_dot;
    dydt[1] = -k*x/m;
    return 0;
}

/* The parameter values of the system file (NAN where it gives none). */
void spring_default_parameters(double *params)
{
    params[0] = 2.0;
    params[1] = NAN;
}

/* The initial state y of the system file (NAN where it gives none). */
void spring_initial_state(double *y)
{
    y[0] = 0.5;
    y[1] = 0.0;
}
"""

SPRING_JS = """\
// spring: first-order ODE right-hand side, generated by lagrange-cli.
//
// rhs(t, y, params) returns dy/dt for the state
//   y[0] = x
//   y[1] = x_dot
// parameters:
//   m = 2.0
//   k = no value in the file  (stiffness)

function rhs(t, y, params) {
  const x = y[0];
  const x_dot = y[1];
  const m = params["m"];
  const k = params["k"];
  return [
    x_dot,
    -k*x/m,
  ];
}

// The parameter values of the system file (NaN where it gives none).
function defaultParameters() {
  return {
    "m": 2.0,
    "k": NaN,
  };
}

// The initial state y of the system file (NaN where it gives none).
function initialState() {
  return [0.5, 0.0];
}

if (typeof module !== "undefined" && module.exports) {
  module.exports = { rhs, defaultParameters, initialState };
}
"""


@pytest.mark.parametrize(
    ("language", "expected"), [("python", SPRING_PYTHON), ("c", SPRING_C), ("js", SPRING_JS)]
)
def test_spring_source_by_hand(language: str, expected: str) -> None:
    assert generate(derivation(SPRING), language) == expected


def test_js_without_the_module_footer_exports_nothing() -> None:
    text = emit_js(build_program(derivation(SPRING), "js"), module_footer=False)
    assert text == SPRING_JS.split("\nif (typeof module")[0]


def test_c_declares_unused_state_and_a_missing_parameter_block() -> None:
    text = generate(derivation(BARE), "c")
    # no parameters: the array still has one entry, and params is marked as used
    assert "#define BARE_N_STATE 2\n#define BARE_N_PARAMS 1\n" in text
    assert "void bare_default_parameters(double *params)\n{\n    (void)params;\n}\n" in text
    # x appears in no equation (ẍ = 0): declared, then marked as used
    assert "    const double x = y[0];\n    const double x_dot = y[1];\n    (void)x;\n" in text
    assert "    dydt[0] = x_dot;\n    dydt[1] = 0;\n    return 0;\n" in text
    assert load(generate(derivation(BARE), "python"))["default_parameters"]() == {}


def test_initial_state_and_defaults_in_python_carry_nan_where_the_file_gives_none() -> None:
    module = load(generate(derivation(ROD), "python"))
    initial = module["initial_state"]()
    assert initial[0] == 0.6 and math.isnan(initial[1]) and initial[2:] == [0.0, 0.0]
    assert module["default_parameters"]() == {"m": 1.0, "l": 1.0, "g": 9.81}


# -- compiled and run ------------------------------------------------------------------------------
C_DRIVER = """\
#include <stdio.h>
int main(void)
{
    double params[BARE_N_PARAMS], y[BARE_N_STATE], dydt[BARE_N_STATE];
    bare_default_parameters(params);
    bare_initial_state(y);
    y[1] = 0.25;
    int status = bare_rhs(0.0, y, params, dydt);
    printf("%d %d %d %.17g %.17g %.17g\\n", BARE_N_STATE, BARE_N_PARAMS, status, y[0], dydt[0],
           dydt[1]);
    double p[ROD_N_PARAMS], q[ROD_N_STATE] = {T_Y}, a[ROD_N_STATE], b[ROD_N_STATE];
    rod_default_parameters(p);
    int s1 = rod_rhs(TIME, q, p, a), s2 = rod_solved_rhs(TIME, q, p, b);
    printf("%d %d", s1, s2);
    for (int i = 0; i < ROD_N_STATE; i++)
        printf(" %.17g %.17g", a[i], b[i]);
    printf("\\n");
    return 0;
}
"""


def test_c_compiles_without_warnings_and_runs_like_lambdify(tmp_path: Path) -> None:
    gcc = shutil.which("gcc") or shutil.which("cc")
    if gcc is None:
        pytest.skip("no C compiler")
    # a system without parameters, and the rod in both forms, in one file
    rod = derivation(ROD)
    solved = emit_c(build_program(derivation(ROD, "never"), "c", name="rod_solved"))
    ((t, y),) = states(2, count=1)
    state = "{" + ", ".join(map(repr, y)) + "}"
    driver = C_DRIVER.replace("{T_Y}", state).replace("TIME", repr(t))
    parts = [generate(derivation(BARE), "c"), generate(rod, "c"), solved, driver]
    (tmp_path / "all.c").write_text("\n".join(parts))
    build = subprocess.run(
        [gcc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o",
         str(tmp_path / "run"), str(tmp_path / "all.c"), "-lm"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert build.returncode == 0, build.stderr
    ran = subprocess.run([str(tmp_path / "run")], capture_output=True, text=True)
    bare, rows = ran.stdout.splitlines()
    assert bare.split() == ["2", "1", "0", "1", "0.25", "0"]
    status, status_solved, *values = rows.split()
    assert (status, status_solved) == ("0", "0")
    expected = reference(rod, defaults(rod))(t, y)
    np.testing.assert_allclose([float(v) for v in values[0::2]], expected, rtol=1e-12)
    np.testing.assert_allclose([float(v) for v in values[1::2]], expected, rtol=1e-10)


def test_a_js_function_of_the_state_names_its_common_subexpressions() -> None:
    # sin²x appears in both entries: one temporary, read by both. The coordinate y is
    # renamed y_ (y is the state array), and every parameter is read from params.
    rod = derivation(ROD)
    s = rod.system.state
    x, x_dot = s.q[0], s.qd[0]
    square = sp.sin(x) ** 2
    assert emit_js_function(rod.system, "f", [square + x_dot, square * x_dot]) == (
        "function f(t, y, params) {\n"
        "  const x = y[0];\n"
        "  const y_ = y[1];\n"
        "  const x_dot = y[2];\n"
        "  const y_dot = y[3];\n"
        '  const m = params["m"];\n'
        '  const l = params["l"];\n'
        '  const g = params["g"];\n'
        "  const cse0 = Math.pow(Math.sin(x), 2);\n"
        "  return [cse0 + x_dot, cse0*x_dot];\n"
        "}\n"
    )


def test_js_runs_under_node_like_lambdify(tmp_path: Path) -> None:
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed")
    trig, rod = derivation(TRIG), derivation(ROD)
    (tmp_path / "trig.js").write_text(generate(trig, "js"))
    (tmp_path / "rod.js").write_text(generate(rod, "js"))
    (tmp_path / "solved.js").write_text(generate(derivation(ROD, "never"), "js"))
    # T and U of the rod, as one function of the state (the animation page's way)
    s = rod.system.state
    (tmp_path / "energy.js").write_text(
        emit_js_function(rod.system, "energy", [rod.kinetic, rod.potential])
        + "module.exports = { energy };\n"
    )
    cases = states(1)
    rod_cases = states(2)
    script = (
        "const trig = require('./trig.js'), rod = require('./rod.js');\n"
        "const solved = require('./solved.js');\n"
        "const { energy } = require('./energy.js');\n"
        f"const cases = {json.dumps(cases)}, rodCases = {json.dumps(rod_cases)};\n"
        "const p = trig.defaultParameters(), q = rod.defaultParameters();\n"
        "console.log(JSON.stringify({\n"
        "  trig: cases.map(([t, y]) => trig.rhs(t, y, p)),\n"
        "  energy: rodCases.map(([t, y]) => energy(t, y, q)),\n"
        "  rod: rodCases.map(([t, y]) => rod.rhs(t, y, q)),\n"
        "  solved: rodCases.map(([t, y]) => solved.rhs(t, y, q)),\n"
        "  trigDefaults: p, rodDefaults: q, rodInitial: rod.initialState(),\n"
        "}));\n"
    )
    (tmp_path / "run.js").write_text(script)
    ran = subprocess.run([node, "run.js"], cwd=tmp_path, capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    out = json.loads(ran.stdout)
    assert out["trigDefaults"] == {"m": 1.5}
    assert out["rodDefaults"] == {"m": 1.0, "l": 1.0, "g": 9.81}
    assert out["rodInitial"] == [0.6, None, 0.0, 0.0]  # NaN prints as null in JSON
    expected = reference(trig, {"m": 1.5})
    for (t, y), row in zip(cases, out["trig"], strict=True):
        np.testing.assert_allclose(row, expected(t, y), rtol=1e-12)
    expected = reference(rod, out["rodDefaults"])
    for (t, y), row, row_solved in zip(rod_cases, out["rod"], out["solved"], strict=True):
        np.testing.assert_allclose(row, expected(t, y), rtol=1e-12)
        np.testing.assert_allclose(row_solved, expected(t, y), rtol=1e-10)
    numbers = {p.symbol: p.value for p in rod.system.parameters}
    f = sp.lambdify(
        (s.time, *s.q, *s.qd), [rod.kinetic.xreplace(numbers), rod.potential.xreplace(numbers)]
    )
    for (t, y), row in zip(rod_cases, out["energy"], strict=True):
        np.testing.assert_allclose(row, f(t, *y), rtol=1e-12)


# -- refusals ----------------------------------------------------------------------------------
def test_an_unknown_language_is_refused() -> None:
    with pytest.raises(ValueError, match=r"^unknown language 'fortran'$"):
        build_program(derivation(SPRING), "fortran")


def test_a_singular_mass_matrix_has_no_right_hand_side() -> None:
    d = derivation(SINGULAR)
    assert d.solve_status == "singular"
    (note,) = [n for n in d.notes if "its null space" in n]
    span = note[note.index("its null space") :]
    message = (
        "the mass matrix is singular: the accelerations are not determined by the equations,"
        f" so there is no right-hand side to integrate ({span})"
    )
    with pytest.raises(InputError) as excinfo:
        build_program(d, "python")
    (diagnostic,) = excinfo.value.diagnostics
    assert (diagnostic.location.file, diagnostic.message) == ("singular.yaml", message)
    # a system built in memory has no file to name
    in_memory = dataclasses.replace(d, system=dataclasses.replace(d.system, source=None))
    with pytest.raises(InputError) as excinfo:
        build_program(in_memory, "c")
    (diagnostic,) = excinfo.value.diagnostics
    assert (diagnostic.location.file, diagnostic.message) == ("<string>", message)
    # without a null space to name, the message ends at "integrate"
    twice = derivation(TWICE)
    assert twice.solve_status == "singular"
    with pytest.raises(InputError) as excinfo:
        build_program(twice, "js")
    (diagnostic,) = excinfo.value.diagnostics
    assert diagnostic.message == message.split(" (its null space")[0]
