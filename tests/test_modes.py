"""Equilibria, stability, linearization and normal modes against textbook results.

References (issue 5): a simple pendulum ω = √(g/l); a double pendulum with equal masses and
lengths ω² = (2 ± √2) g/l; an elastic pendulum about its hanging equilibrium ω² = k/m and
g/(l₀ + m g/k); two equal masses between three equal springs ω² = k/m and 3k/m; a bead on a hoop
spinning at ω > √(g/R) has a stable off-axis equilibrium cos θ = g/(R ω²). Besides, a small
oscillation simulated with the full nonlinear equations has the period the modes predict, and
numerical modes agree with an eigenvalue problem assembled by hand.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from click.testing import CliRunner
from scipy.integrate import solve_ivp

from lagrange_cli.cli import main
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.modes import Analysis, NotAnEquilibrium, analyse, sections
from lagrange_cli.render import render

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))


def _system(name: str) -> Derivation:
    return derive(load_system(ROOT / "systems" / f"{name}.yaml"))


def _symbols(d: Derivation) -> dict[str, sp.Symbol]:
    table = {q.name: q for q in d.state.q}
    return table | {p.name: p.symbol for p in d.system.parameters}


def _omega_squared(a: Analysis) -> list[sp.Expr]:
    return [m.omega_squared for m in a.modes]


def _same_set(found: list[sp.Expr], expected: list[sp.Expr]) -> bool:
    left = list(found)
    for e in expected:
        match = next((f for f in left if sp.simplify(f - e) == 0), None)
        if match is None:
            return False
        left.remove(match)
    return not left


def test_simple_pendulum() -> None:
    d = _system("simple_pendulum")
    n = _symbols(d)
    a = analyse(d)
    assert [(e.point, e.stability) for e in a.equilibria] == [
        ({n["theta"]: 0}, "stable"),
        ({n["theta"]: sp.pi}, "unstable"),
    ]
    assert _omega_squared(a) == [n["g"] / n["l"]]
    (mode,) = a.modes
    assert mode.omega == pytest.approx(math.sqrt(9.81), rel=1e-11)  # 12 significant digits
    assert mode.period == pytest.approx(2 * math.pi / math.sqrt(9.81), rel=1e-11)


DOUBLE = """
name: double_pendulum_equal
coordinates: [theta1, theta2]
parameters: {m: 1.0, l: 0.5, g: 9.81}
definitions:
  x1: l*sin(theta1)
  y1: -l*cos(theta1)
  x2: x1 + l*sin(theta2)
  y2: y1 - l*cos(theta2)
particles:
  upper: {mass: m, position: [x1, y1]}
  lower: {mass: m, position: [x2, y2]}
potential: m*g*(y1 + y2)
"""


def test_double_pendulum_equal_masses_and_lengths() -> None:
    d = derive(parse_system(DOUBLE, "double.yaml"))
    n = _symbols(d)
    a = analyse(d)
    assert a.chosen is not None and a.chosen.point == {n["theta1"]: 0, n["theta2"]: 0}
    g, length = n["g"], n["l"]
    slow, fast = (2 - sp.sqrt(2)) * g / length, (2 + sp.sqrt(2)) * g / length
    assert _same_set(_omega_squared(a), [slow, fast])
    shapes = [m.shape_values for m in a.modes]
    assert shapes[0] == pytest.approx((1, math.sqrt(2)), rel=1e-10)  # in phase, slow
    assert shapes[1] == pytest.approx((1, -math.sqrt(2)), rel=1e-10)
    stabilities = sorted(e.stability for e in a.equilibria)
    assert stabilities == ["stable", "unstable", "unstable", "unstable"]


def test_elastic_pendulum_about_its_hanging_equilibrium() -> None:
    d = _system("elastic_pendulum_natural_length")
    n = _symbols(d)
    m, g, k, l0 = n["m"], n["g"], n["k"], n["l0"]
    about = {n["l"]: l0 + m * g / k, n["theta"]: sp.S.Zero}
    a = analyse(d, about=about)
    assert a.chosen is not None and a.chosen.stability == "stable"
    assert _same_set(_omega_squared(a), [k / m, g / (l0 + m * g / k)])
    default = analyse(d)  # the hanging equilibrium is also the one chosen by default
    assert default.chosen is not None
    assert {x: sp.simplify(v - about[x]) for x, v in default.chosen.point.items()} == {
        n["l"]: 0,
        n["theta"]: 0,
    }


THREE_SPRINGS = """
coordinates: [x1, x2]
parameters: {m: 1.5, k: 20}
particles:
  left: {mass: m, position: [x1]}
  right: {mass: m, position: [x2]}
potential: k*x1**2/2 + k*(x2 - x1)**2/2 + k*x2**2/2
"""


def test_two_equal_masses_between_three_equal_springs() -> None:
    d = derive(parse_system(THREE_SPRINGS, "springs.yaml"))
    n = _symbols(d)
    a = analyse(d)
    k, m = n["k"], n["m"]
    assert _omega_squared(a) == [k / m, 3 * k / m]
    assert [m.shape for m in a.modes] == [(1, 1), (1, -1)]


def test_bead_on_spinning_hoop_has_a_stable_off_axis_equilibrium() -> None:
    d = _system("bead_on_rotating_hoop")  # omega = 6 > sqrt(g/R) = 4.43
    n = _symbols(d)
    g, R, w = n["g"], n["R"], n["omega"]
    a = analyse(d)
    stable = [e for e in a.equilibria if e.stability == "stable"]
    assert len(stable) == 2
    for e in stable:
        assert sp.simplify(sp.cos(e.point[n["theta"]]) - g / (R * w**2)) == 0
        assert e.condition == (R * w**2 - g,)  # stable exactly where ω² > g/R
    bottom = next(e for e in a.equilibria if e.point[n["theta"]] == 0)
    assert bottom.stability == "unstable"
    # About the off-axis point: ω_osc² = ω² sin²θ₀ = ω² − g²/(R² ω⁴) ω² (textbook)
    assert sp.simplify(a.modes[0].omega_squared - w**2 * (1 - (g / (R * w**2)) ** 2)) == 0
    slow = analyse(d, settings={w: sp.Integer(3)})  # below sqrt(g/R): the bottom is stable
    assert [e.point[n["theta"]] for e in slow.equilibria] == [0, sp.pi]
    assert slow.equilibria[0].stability == "stable"


def test_small_oscillation_has_the_predicted_period() -> None:
    """Independent check: the full nonlinear equations, integrated from a tiny displacement
    along the slow mode of the elastic pendulum, swing with the predicted period."""
    d = derive(load_system(ROOT / "systems" / "elastic_pendulum_natural_length.yaml"))
    a = analyse(d)
    slow = a.modes[0]
    assert slow.period is not None and a.chosen is not None and a.chosen.values is not None
    s = d.state
    values = {p.symbol: float(p.value) for p in d.system.parameters if p.value is not None}
    assert d.accelerations is not None
    f = sp.lambdify([[*s.q, *s.qd]], [d.accelerations[q].xreplace(values) for q in s.q])
    q0 = np.array([a.chosen.values[q] for q in s.q])
    shape = np.array(slow.shape_values)
    y0 = np.concatenate([q0 + 1e-5 * shape, np.zeros(2)])

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return np.concatenate([y[2:], np.asarray(f(y), dtype=float)])

    def crossing(t: float, y: np.ndarray) -> float:
        return float(y[3])  # θ̇ = 0: the turning points

    crossing.direction = 1  # type: ignore[attr-defined]
    sol = solve_ivp(
        rhs, (0, 3 * slow.period), y0, "DOP853", rtol=1e-12, atol=1e-14, events=crossing
    )
    turns = sol.t_events[0]
    measured = float(np.mean(np.diff(turns)))
    assert measured == pytest.approx(slow.period, rel=1e-8)  # amplitude 1e-5: measured 1.4e-10


def test_numerical_modes_of_an_unequal_chain_match_a_hand_built_problem() -> None:
    d = _system("spring_chain")
    a = analyse(d)
    v = {p.name: float(p.value) for p in d.system.parameters if p.value is not None}
    K = np.array(
        [
            [v["k1"] + v["k2"], -v["k2"], 0],
            [-v["k2"], v["k2"] + v["k3"], -v["k3"]],
            [0, -v["k3"], v["k3"] + v["k4"]],
        ]
    )
    M = np.diag([v["m1"], v["m2"], v["m3"]])
    expected = scipy.linalg.eigh(K, M, eigvals_only=True)
    assert [m.value for m in a.modes] == pytest.approx(list(expected), rel=1e-10)
    for mode in a.modes:
        shape = np.array(mode.shape_values)
        assert np.allclose((K - mode.value * M) @ shape, 0, atol=1e-9)


def test_free_coordinates_and_zero_modes() -> None:
    d = _system("cart_pole")  # F = 0: the cart drifts freely
    n = _symbols(d)
    a = analyse(d)
    assert a.chosen is not None
    assert a.chosen.point == {n["theta"]: sp.pi} and a.chosen.free == (n["x"],)
    assert a.chosen.stability == "stable" and a.chosen.neutral == (n["x"],)
    assert a.modes[0].value == 0
    M, m, length, g = n["M"], n["m"], n["l"], n["g"]
    expected = 6 * g * (M + m) / (length * (4 * M + m))  # a rod on a free cart
    assert sp.simplify(a.modes[1].omega_squared - expected) == 0


def test_no_equilibrium() -> None:
    a = analyse(_system("kepler"))  # ∂U/∂r = GMm/r² never vanishes (and fades as r → ∞)
    assert a.equilibria == () and a.chosen is None and a.modes == ()


def test_damped_oscillator_with_the_drive_switched_off() -> None:
    d = _system("damped_driven_oscillator")
    n = _symbols(d)
    with pytest.raises(InputError, match="depend explicitly on time"):
        analyse(d)
    a = analyse(d, settings={n["F0"]: sp.S.Zero})
    assert a.C0 is not None and a.C0[0, 0] == n["c"]
    m, c, k = 1.0, 0.4, 4.0
    root = complex(-c / (2 * m), math.sqrt(k / m - (c / (2 * m)) ** 2))
    assert sorted(a.eigenvalues, key=lambda z: z.imag) == [
        pytest.approx(root.conjugate(), rel=1e-10),
        pytest.approx(root, rel=1e-10),
    ]


def test_constraints_are_refused() -> None:
    with pytest.raises(InputError, match="independent coordinates"):
        analyse(_system("cartesian_pendulum"))


def test_about_a_point_that_is_not_an_equilibrium() -> None:
    d = _system("simple_pendulum")
    with pytest.raises(NotAnEquilibrium, match="generalized force on theta"):
        analyse(d, about={d.state.q[0]: sp.Rational(1, 2)})


# -- the command --------------------------------------------------------------------------------
REFUSED = {"cartesian_pendulum", "rolling_disc_constrained", "kapitza_pendulum",
           "damped_driven_oscillator",
           # driven: explicit time in the kinetic energy, the field, the wind
           "shaken_frame_oscillator", "charge_in_changing_field",
           "drag_in_gusting_wind"}  # fmt: skip


def _run(*args: str) -> Any:
    return CliRunner().invoke(main, ["modes", *args])


@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_every_example_in_every_format(path: Path) -> None:
    d = derive(load_system(path))
    try:
        a = analyse(d)
    except InputError:
        assert d.multipliers or path.stem in REFUSED
        return
    for fmt in ("text", "markdown"):
        assert "Normal modes" in render(d, fmt, sections=sections(a, fmt))
    latex = render(d, "latex", sections=sections(a, "latex"))
    assert "\\noindent Equilibria:\n" in latex  # LaTeX shows the sections that have rows
    assert ("\\noindent Normal modes:\n" in latex) == bool(a.modes)
    data = json.loads(render(d, "json", sections=sections(a, "json")))
    assert {"equilibria", "linearization", "normal_modes", "modes_notes"} <= set(data)
    for mode in data["normal_modes"]:
        if mode["omega"] is not None:
            assert mode["period"] == pytest.approx(2 * math.pi / mode["omega"], rel=1e-10)


def test_cli_about_and_set() -> None:
    path = str(ROOT / "systems" / "elastic_pendulum_natural_length.yaml")
    result = _run(path, "--about", "theta=0,l=l0+m*g/k", "--set", "k=50", "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["set_parameters"] == {"k": "50"}
    assert data["linearization"]["about"] == {"l": "g*m/50 + l0", "theta": "0"}
    omegas = sorted(m["omega_squared_value"] for m in data["normal_modes"])
    assert omegas == pytest.approx([9.81 / (1.0 + 9.81 / 50), 50.0], rel=1e-10)
    text = _run(path)
    assert text.exit_code == 0
    assert "\nLinearization about (l, θ) = (m·g/k + l₀, 0) ≈ (1.24525, 0)\n" in text.stdout
    assert "  ω₂² = k/m ≈ 40\n  ω₂ = 6.32456 rad/s   (period T₂ = 0.993459 s)\n" in text.stdout
    latex = _run(path, "--latex")
    assert "M_{0} \\delta\\ddot{q} + K_{0} \\delta q &= 0" in latex.stdout
    assert (
        "\\begin{pmatrix} k & 0 \\\\ 0 & \\left(\\frac{m g}{k} + l_{0}\\right) m g" in latex.stdout
    )


def test_cli_errors() -> None:
    path = str(ROOT / "systems" / "elastic_pendulum_natural_length.yaml")
    bad = _run(path, "--about", "thet=0,l=l0+")
    assert bad.exit_code == 2
    assert bad.stderr.splitlines() == [
        "--about thet=0,l=l0+:1:1: error: 'thet' is not a coordinate (did you mean 'theta'?)",
        "--about thet=0,l=l0+:1:12: error: incomplete expression: nothing follows '+'",
    ]
    off = _run(path, "--about", "theta=0,l=l0")
    assert off.exit_code == 2
    assert "not an equilibrium: the generalized force on l at rest is m·g, not 0" in off.stderr
    missing = _run(path, "--about", "theta=0")
    assert missing.exit_code == 2 and "give a value for l too" in missing.stderr
    unknown = _run(path, "--set", "kk=3")
    assert unknown.exit_code == 2 and "'kk' is not a parameter" in unknown.stderr
    evil = _run(path, "--about", "theta=__import__('os'),l=l0")
    assert evil.exit_code == 2 and evil.stdout == ""
    driven = _run(str(ROOT / "systems" / "kapitza_pendulum.yaml"))
    assert driven.exit_code == 2
    assert "depend explicitly on time (t)" in driven.stderr


def _needs_pdflatex() -> None:
    """Skip without pdflatex, except under CI, where a missing tool is a failure."""
    import os
    import shutil

    if shutil.which("pdflatex") is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is required under CI")
        pytest.skip("pdflatex is not installed")


LATEX_CASES = [
    ["modes", "heavy_top"],  # free and neutral coordinates, a singular M
    ["modes", "bead_on_rotating_hoop"],  # conditions for stability
    ["modes", "damped_driven_oscillator", "--set", "F0=0"],  # C₀ and eigenvalues s
    ["modes", "double_pendulum"],
    ["derive", "cartesian_pendulum", "--hamiltonian", "--form", "mass-matrix"],  # λ terms
    ["derive", "heavy_top", "--hamiltonian"],
    ["derive", "bead_on_rotating_hoop", "--form", "mass-matrix"],
]


@pytest.mark.parametrize("case", LATEX_CASES, ids=[" ".join(c[:2]) for c in LATEX_CASES])
def test_standalone_latex_of_the_analysis_compiles(case: list[str], tmp_path: Path) -> None:
    import subprocess

    _needs_pdflatex()
    command, name, *options = case
    path = str(ROOT / "systems" / f"{name}.yaml")
    result = CliRunner().invoke(main, [command, path, "--standalone", *options])
    assert result.exit_code == 0, result.stderr
    (tmp_path / "doc.tex").write_text(result.stdout, encoding="utf-8")
    run = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-2000:]


def _chain(n: int) -> str:
    lines = [f"coordinates: [{', '.join(f'q{i}' for i in range(1, n + 1))}]"]
    lines += ["parameters: {m: 0.3, l: 0.7, g: 9.81}", "definitions:"]
    x, y = "0", "0"
    for i in range(1, n + 1):
        x, y = f"x{i}", f"y{i}"
        previous = ("0", "0") if i == 1 else (f"x{i - 1}", f"y{i - 1}")
        lines += [f"  {x}: {previous[0]} + l*sin(q{i})", f"  {y}: {previous[1]} - l*cos(q{i})"]
    lines.append("particles:")
    lines += [f"  b{i}: {{mass: m, position: [x{i}, y{i}]}}" for i in range(1, n + 1)]
    lines.append("potential: " + " + ".join(f"m*g*y{i}" for i in range(1, n + 1)))
    return "\n".join(lines) + "\n"


def test_a_five_link_chain() -> None:
    """2⁵ equilibria from the separable equations; numerical modes against the textbook
    linearization M_ij = m l² (N + 1 − max(i, j)), K = diag(m g l (N + 1 − i))."""
    n = 5
    d = derive(parse_system(_chain(n), "chain.yaml"))
    a = analyse(d)
    assert len(a.equilibria) == 2**n
    assert [e.stability for e in a.equilibria].count("stable") == 1
    assert a.chosen is not None and all(v == 0 for v in a.chosen.point.values())
    m, length, g = 0.3, 0.7, 9.81
    M = np.array(
        [[m * length**2 * (n + 1 - max(i, j)) for j in range(1, n + 1)] for i in range(1, n + 1)]
    )
    K = np.diag([m * g * length * (n + 1 - i) for i in range(1, n + 1)])
    expected = scipy.linalg.eigh(K, M, eigvals_only=True)
    assert [mode.value for mode in a.modes] == pytest.approx(list(expected), rel=1e-10)


QUARTIC = """
coordinates: [x, y]
parameters: {m: 1, k: 2, c: 0.5}
particles:
  a: {mass: m, position: [x]}
  b: {mass: m, position: [y]}
potential: k*x**4 + k*(x - y)**2 + c*y**3
"""


def test_polynomial_equilibria_are_found_numerically() -> None:
    """``solve`` takes half a minute on these two cubics: the numerical search answers, and
    its points are checked here with NumPy (zero gradient, and the Hessian's signs)."""
    d = derive(parse_system(QUARTIC, "quartic.yaml"))
    a = analyse(d)
    assert [e.found for e in a.equilibria] == ["numeric"] * 3
    k, c = 2.0, 0.5
    for e in a.equilibria:
        assert e.values is not None
        x, y = (e.values[q] for q in d.state.q)
        gradient = [4 * k * x**3 + 2 * k * (x - y), -2 * k * (x - y) + 3 * c * y**2]
        assert np.max(np.abs(gradient)) < 1e-9
        hessian = np.array([[12 * k * x**2 + 2 * k, -2 * k], [-2 * k, 2 * k + 6 * c * y]])
        eigenvalues = np.linalg.eigvalsh(hessian)
        expected = (
            "stable"
            if eigenvalues.min() > 1e-9
            else "unstable"
            if eigenvalues.min() < -1e-9
            else "marginal"
        )
        assert e.stability == expected
    unknown = QUARTIC.replace("{m: 1, k: 2, c: 0.5}", "[m, k, c]")
    b = analyse(derive(parse_system(unknown, "quartic.yaml")))
    assert b.equilibria == () and not b.searched


def test_bezout_size_counts_the_multiplicity_of_trigonometric_arguments() -> None:
    """sin(2θ + 2φ) is of degree 4 in sin θ, cos θ, sin φ, cos φ: ``solve`` must not be handed
    such a system as if it were linear (the Foucault pendulum's equilibria took forever)."""
    from lagrange_cli.modes import _bezout

    theta, phi = sp.symbols("theta phi")
    assert _bezout([sp.sin(theta) - 1], [theta]) == 1
    assert _bezout([sp.sin(2 * theta + 2 * phi), sp.cos(phi)], [theta, phi]) == 4
    assert _bezout([sp.sin(theta**2)], [theta]) == 10**6  # not a linear argument


def test_modes_of_the_foucault_pendulum_finishes() -> None:
    result = _run(str(ROOT / "systems" / "foucault_pendulum.yaml"), "--format", "json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["equilibria"]
