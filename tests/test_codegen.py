"""``lagrange codegen``: the generated code is run and compared with the library's equations.

The reference at each random state is the derivation's own accelerations (or M q̈ = F solved
with NumPy, for the mass-matrix form) evaluated by SymPy with ``evalf``; every language must
agree to 1e-10. Python is imported, C compiled with gcc, JavaScript run under node, Octave
under octave-cli; a tool that is missing skips its test, except under CI (``CI`` set), where
it fails.
"""

from __future__ import annotations

import functools
import importlib.util
import json
import os
import shutil
import subprocess
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner

from lagrange_cli.cli import main
from lagrange_cli.codegen import generate, identifier_map
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"

# A system whose names clash with every target language: a parameter 'M' beside the solver's
# matrix, 'end' (Octave, Julia), 'int' (C), 'function' (JS), 'math' and 'abs' (Python), 'y'
# (the state vector), and a coordinate named like a CSE temporary.
CLASHING = """\
name: clashing
coordinates: [cse0, y]
parameters:
  M: {value: 1.5}
  end: {value: 2.0}
  int: {value: 0.7}
  function: {value: 9.0}
  math: {value: 0.3}
  abs: {value: 1.1}
particles:
  a: {mass: M, position: [cse0, 0]}
  b: {mass: end, position: [cse0 + int*sin(y), -int*cos(y)]}
potential: -end*function*int*cos(y) + math*cse0**2/2 + abs*cse0**4/4
dissipation: abs*y_dot**2/20
forces: {cse0: math*cos(2*t)}
initial: {cse0: 0.1, y: 0.5}
"""

# The names physicists write, each a clash somewhere: 'I', 'i', 'j', 'e' (Octave's imaginary
# unit and Euler's number), 'im', 'e' (Julia), 'lambda' (Python), 'NaN', 'Inf' (Octave, JS),
# 'E' beside Euler's number exp(1), and 'Q', 'N', 'S', 'O' (SymPy's own objects).
PHYSICIST = """\
name: physicist
coordinates: [I, E, lambda]
parameters:
  Q: {value: 2}
  N: {value: 3}
  S: {value: 1.5}
  O: {value: 0.5}
  e: {value: 1.1}
  i: {value: 1.2}
  j: {value: 1.3}
  im: {value: 0.4}
  NaN: {value: 0.25}
  Inf: {value: 0.75}
  J: {value: 0.1}
particles:
  a: {mass: N, position: [I, E, lambda]}
potential: >-
  S*I**2/2 + O*E**2/2 + e*lambda**2/2 + i*j*I*E + Q*I*lambda/10 + im*cos(E) + NaN*sin(lambda)
  + Inf*E*lambda*exp(1) + J*I**4
dissipation: J*lambda_dot**2/2
forces: {I: Q*cos(2*t)}
initial: {I: 0.1, E: 0.2, lambda: 0.3}
"""

CASES = [
    ("physicist", "auto"),
    ("physicist", "never"),
    ("elastic_pendulum", "auto"),
    ("double_pendulum", "auto"),
    ("cart_pole", "auto"),
    ("kapitza_pendulum", "auto"),
    ("cartesian_pendulum", "auto"),
    ("cartesian_pendulum", "never"),
    ("double_pendulum", "never"),
    ("damped_driven_oscillator", "auto"),
    ("clashing", "auto"),
    ("clashing", "never"),
    ("chaplygin_sled", "auto"),  # velocity constraints: explicit, and solved at each call
    ("differential_drive_robot", "never"),
]


@functools.cache
def derivation(name: str, solve: str) -> Derivation:
    if name == "clashing":
        return derive(parse_system(CLASHING, "clashing.yaml"), solve=solve)
    if name == "physicist":
        return derive(parse_system(PHYSICIST, "physicist.yaml"), solve=solve)
    return derive(load_system(SYSTEMS / f"{name}.yaml"), solve=solve)


def states(d: Derivation, count: int = 5, seed: int = 1) -> list[tuple[float, list[float]]]:
    rng = np.random.default_rng(seed)
    n = d.system.state.n
    out = []
    for _ in range(count):
        y = rng.uniform(-1, 1, 2 * n)
        if d.system.name in ("elastic_pendulum",):
            y[0] = 1 + abs(y[0])  # keep l away from zero
        out.append((float(rng.uniform(0, 3)), [float(v) for v in y]))
    return out


def reference(d: Derivation, t: float, y: list[float]) -> list[float]:
    """dy/dt from the library's own equations, evaluated by SymPy (50 digits)."""
    s = d.system.state
    subs: dict[sp.Basic, float] = {s.time: t}
    subs.update(zip((*s.q, *s.qd), y, strict=True))
    subs.update({p.symbol: p.value for p in d.system.parameters if p.value is not None})
    n = s.n
    if d.accelerations is not None:
        acc = [float(d.accelerations[q].evalf(50, subs=subs)) for q in s.q]
    else:
        m = len(d.multipliers)
        K = np.zeros((n + m, n + m))
        r = np.zeros(n + m)
        K[:n, :n] = np.array(d.mass_matrix.evalf(50, subs=subs), dtype=float)
        r[:n] = np.array(d.forcing.evalf(50, subs=subs), dtype=float).ravel()
        if m:
            A = np.array(d.constraint_jacobian.evalf(50, subs=subs), dtype=float)
            K[:n, n:] = -A.T
            K[n:, :n] = A
            r[n:] = -np.array(d.constraint_bias.evalf(50, subs=subs), dtype=float).ravel()
        acc = list(np.linalg.solve(K, r)[:n])
    return [*y[n:], *acc]


def close(got: list[float], want: list[float]) -> None:
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def need(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:
        if os.environ.get("CI"):
            pytest.fail(f"{tool} is required under CI (install it in .ci/run)")
        pytest.skip(f"{tool} is not installed")
    return path


def load_python(source: str, path: Path) -> ModuleType:
    path.write_text(source)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(("name", "solve"), CASES)
def test_python_output_matches_library(name: str, solve: str, tmp_path: Path) -> None:
    d = derivation(name, solve)
    module = load_python(generate(d, "python"), tmp_path / f"gen_{name}.py")
    params = module.default_parameters()
    assert params == {p.name: p.value for p in d.system.parameters}
    for t, y in states(d):
        close(module.rhs(t, y, params), reference(d, t, y))
    assert len(module.initial_state()) == 2 * d.system.state.n


C_DRIVER = """\
#include <stdio.h>
int {name}_rhs(double t, const double *y, const double *params, double *dydt);
void {name}_default_parameters(double *params);
int main(void)
{{
    double params[64], y[64], dydt[64], t;
    int size = {size};
    {name}_default_parameters(params);
    while (scanf("%lf", &t) == 1) {{
        for (int i = 0; i < size; i++)
            if (scanf("%lf", &y[i]) != 1)
                return 2;
        if ({name}_rhs(t, y, params, dydt) != 0)
            return 3;
        for (int i = 0; i < size; i++)
            printf("%.17g%c", dydt[i], i + 1 < size ? ' ' : '\\n');
    }}
    return 0;
}}
"""


def _state_lines(cases: list[tuple[float, list[float]]]) -> str:
    return "".join(" ".join(repr(v) for v in (t, *y)) + "\n" for t, y in cases)


@pytest.mark.parametrize(("name", "solve"), CASES)
def test_c_output_compiles_and_matches_library(name: str, solve: str, tmp_path: Path) -> None:
    gcc = need("gcc")
    d = derivation(name, solve)
    (tmp_path / "rhs.c").write_text(generate(d, "c"))
    (tmp_path / "main.c").write_text(C_DRIVER.format(name=name, size=2 * d.system.state.n))
    build = subprocess.run(
        [gcc, "-std=c99", "-O1", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o",
         str(tmp_path / "run"), str(tmp_path / "rhs.c"), str(tmp_path / "main.c"), "-lm"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert build.returncode == 0, build.stderr
    cases = states(d)
    ran = subprocess.run(
        [str(tmp_path / "run")], input=_state_lines(cases), capture_output=True, text=True
    )
    assert ran.returncode == 0, ran.stderr
    rows = [list(map(float, line.split())) for line in ran.stdout.splitlines()]
    assert len(rows) == len(cases)
    for (t, y), row in zip(cases, rows, strict=True):
        close(row, reference(d, t, y))


@pytest.mark.parametrize(("name", "solve"), CASES)
def test_js_output_runs_under_node(name: str, solve: str, tmp_path: Path) -> None:
    node = need("node")
    d = derivation(name, solve)
    (tmp_path / "rhs.js").write_text(generate(d, "js"))
    cases = states(d)
    script = (
        "const m = require('./rhs.js');\n"
        f"const cases = {json.dumps(cases)};\n"
        "const p = m.defaultParameters();\n"
        "console.log(JSON.stringify(cases.map(([t, y]) => m.rhs(t, y, p))));\n"
    )
    (tmp_path / "run.js").write_text(script)
    ran = subprocess.run([node, "run.js"], cwd=tmp_path, capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    for (t, y), row in zip(cases, json.loads(ran.stdout), strict=True):
        close(row, reference(d, t, y))


OCTAVE_CASES = [
    c
    for c in CASES
    if c[0]
    in (
        "elastic_pendulum",
        "cartesian_pendulum",
        "clashing",
        "physicist",
        "differential_drive_robot",
    )
]


@pytest.mark.parametrize(("name", "solve"), OCTAVE_CASES)
def test_octave_output_runs_under_octave_cli(name: str, solve: str, tmp_path: Path) -> None:
    octave = need("octave-cli")
    d = derivation(name, solve)
    (tmp_path / f"{name}.m").write_text(generate(d, "octave"))
    cases = states(d)
    lines = [f"[p, y0] = {name}();"]
    for t, y in cases:
        vector = "; ".join(repr(v) for v in y)
        lines.append(f"printf('%.17g ', {name}({t!r}, [{vector}], p)); printf('\\n');")
    # and the ode45 workflow of the header comment runs
    lines.append(f"[tt, yy] = ode45(@(t, y) {name}(t, y, p), [0 0.1], y0);")
    lines.append("printf('%d\\n', all(isfinite(yy(:))));")
    (tmp_path / "run.m").write_text("\n".join(lines) + "\n")
    ran = subprocess.run(
        [octave, "--no-gui", "--norc", "--quiet", "run.m"],
        cwd=tmp_path, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert ran.returncode == 0, ran.stderr
    out = ran.stdout.splitlines()
    assert out[-1] == "1"
    for (t, y), line in zip(cases, out[:-1], strict=True):
        close(list(map(float, line.split())), reference(d, t, y))


@pytest.mark.parametrize(("name", "solve"), CASES)
def test_julia_output_is_well_formed(name: str, solve: str, tmp_path: Path) -> None:
    d = derivation(name, solve)
    text = generate(d, "julia")
    code = [line.split("#")[0] for line in text.splitlines()]
    opened = sum(
        1 for line in code if line.strip().startswith(("function ", "if ", "for ", "begin"))
    )
    closed = sum(1 for line in code if line.strip() == "end")
    assert opened == closed == 1
    assert "function rhs(t, y, params)" in text
    assert text.count("[") == text.count("]") and text.count("(") == text.count(")")
    n = d.system.state.n
    assert f"= y[{2 * n}]" in text and "= y[0]" not in text
    julia = shutil.which("julia")
    if julia:  # pragma: no cover - not installed here
        (tmp_path / "rhs.jl").write_text(text)
        cases = states(d)
        script = 'include("rhs.jl"); p = default_parameters()\n' + "".join(
            f"println(join(rhs({t!r}, {y!r}, p), ' '))\n" for t, y in cases
        )
        ran = subprocess.run([julia, "-e", script], cwd=tmp_path, capture_output=True, text=True)
        assert ran.returncode == 0, ran.stderr
        for (t, y), line in zip(cases, ran.stdout.splitlines(), strict=True):
            close(list(map(float, line.split())), reference(d, t, y))


def test_identifiers_are_renamed_only_on_clash() -> None:
    assert identifier_map(["theta", "M", "end", "y"], "octave") == {
        "theta": "theta",
        "M": "M",
        "end": "end_",
        "y": "y_",
    }
    assert identifier_map(["int", "x", "sin"], "c") == {"int": "int_", "x": "x", "sin": "sin_"}
    assert identifier_map(["math", "lambda_"], "python")["math"] == "math_"


def test_header_documents_state_order_and_cse_is_applied() -> None:
    text = generate(derivation("double_pendulum", "auto"), "python")
    for i, name in enumerate(["theta1", "theta2", "theta1_dot", "theta2_dot"]):
        assert f"  y[{i}] = {name}\n" in text
    assert "cse0 = " in text  # the two accelerations share subexpressions


def test_user_text_cannot_escape_the_header_comment(tmp_path: Path) -> None:
    system = parse_system(
        'title: "evil */ \\"\\"\\" \\\\x\\n  oops = 1"\ncoordinates: [x]\n'
        "parameters: {m: {value: 1, description: 'a\\n\\nraise SystemExit'}}\n"
        "particles: {p: {mass: m, position: [x]}}\ninitial: {x: 0}\n",
        "evil.yaml",
    )
    assert "*/" in system.title and '"""' in system.title and "\n" in system.title
    d = derive(system)
    module = load_python(generate(d, "python"), tmp_path / "evil.py")
    assert module.rhs(0.0, [0.0, 0.0], module.default_parameters()) == [0.0, 0.0]
    assert "oops" not in vars(module)
    c_text = generate(d, "c")
    header, rest = c_text.split("*/", 1)  # the header comment ends where ours does
    assert "oops" in header and "#include <math.h>" in rest
    for language in ("js", "octave", "julia"):
        for line in generate(d, language).splitlines():
            assert "oops" not in line or line.lstrip().startswith(("//", "%", "#"))


# -- the command line ----------------------------------------------------------------------------
def invoke(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def test_cli_codegen_writes_each_language(tmp_path: Path) -> None:
    system = str(SYSTEMS / "simple_pendulum.yaml")
    code, out, err = invoke("codegen", system, "--lang", "python")
    assert code == 0, err
    assert out.startswith('"""Simple pendulum: first-order ODE right-hand side')
    code, out, err = invoke("codegen", system, "--lang", "octave", "-o", str(tmp_path / "pend.m"))
    assert code == 0, err
    assert out == ""
    assert (tmp_path / "pend.m").read_text().startswith("function [dydt, y0] = pend(t, y, params)")


def test_cli_codegen_errors(tmp_path: Path) -> None:
    system = str(SYSTEMS / "simple_pendulum.yaml")
    code, _, err = invoke("codegen", system, "--lang", "octave", "-o", str(tmp_path / "my-f.m"))
    assert code == 2
    assert err == (
        f"{tmp_path / 'my-f.m'}: error: an Octave function file must be named like a function,"
        " not 'my-f'\n"
    )
    assert not (tmp_path / "my-f.m").exists()
    code, _, err = invoke("codegen", system, "--lang", "fortran")
    assert code == 2
    singular = tmp_path / "singular.yaml"
    singular.write_text(
        "coordinates: [x, z]\nparameters: {m: {value: 1}}\n"
        "particles: {p: {mass: m, position: [x + z]}}\ninitial: {x: 0, z: 0}\n"
    )
    code, _, err = invoke("codegen", str(singular), "--lang", "c")
    assert code == 2
    assert "error: the mass matrix is singular" in err
