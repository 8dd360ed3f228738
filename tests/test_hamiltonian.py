"""The Hamiltonian: momenta, the Legendre transform, Hamilton's equations, ``derive --hamiltonian``.

The main oracle is dynamical: for every file in ``systems/`` (forces and dissipation included),
Hamilton's equations integrated from (q₀, p₀ = ∂L/∂q̇(q₀, q̇₀)) give the same trajectory as the
Lagrangian accelerations from (q₀, q̇₀), to 1e-8. With constraints the multipliers in ṗ are
found here on the Hamiltonian side alone, from d²f/dt² = 0 written with H's own derivatives.
Textbook Hamiltonians are compared exactly.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner
from scipy.integrate import solve_ivp

from lagrange_cli.cli import main
from lagrange_cli.hamiltonian import hamiltonian, momentum_symbol
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))
T_END = 1.0


def _values(d: Derivation) -> dict[sp.Symbol, float]:
    return {p.symbol: float(p.value) for p in d.system.parameters if p.value is not None}


def _initial(d: Derivation) -> tuple[np.ndarray, np.ndarray]:
    given = dict(d.system.initial)
    s = d.state
    q0 = np.array([given.get(q.name, 0.0) for q in s.q], dtype=float)
    v0 = np.array([given.get(v.name, 0.0) for v in s.qd], dtype=float)
    return q0, v0


def _lagrangian_trajectory(d: Derivation, times: np.ndarray) -> np.ndarray:
    s = d.state
    assert d.accelerations is not None
    acc = [d.accelerations[q].xreplace(_values(d)) for q in s.q]
    f = sp.lambdify([s.time, [*s.q, *s.qd]], acc, "numpy")
    n = s.n

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return np.concatenate([y[n:], np.asarray(f(t, y), dtype=float).reshape(n)])

    q0, v0 = _initial(d)
    sol = solve_ivp(
        rhs, (0, T_END), np.concatenate([q0, v0]), "DOP853", times, rtol=1e-12, atol=1e-12
    )
    assert sol.success
    return np.asarray(sol.y)


def _hamiltonian_trajectory(d: Derivation, times: np.ndarray) -> np.ndarray:
    """(q, q̇) along Hamilton's equations; q̇ from ∂H/∂p, λ (if any) from d²f/dt² = 0."""
    h = hamiltonian(d)
    assert h.hamiltonian is not None and h.velocities is not None
    assert h.momentum_rates is not None
    s = d.state
    n = s.n
    values = _values(d)
    p = list(h.momenta)
    lambdas = list(d.multipliers)
    G = sp.Matrix([sp.diff(h.hamiltonian, pi) for pi in p]).xreplace(values)  # q̇ = ∂H/∂p
    P = sp.Matrix(h.momentum_rates).xreplace(values)
    args = [s.time, [*s.q, *p], lambdas]
    g = sp.lambdify(args[:2], list(G), "numpy")
    rates = sp.lambdify(args, list(P), "numpy")
    if lambdas:
        # The constraint velocity φ = A q̇ + ∂f/∂t with q̇ = ∂H/∂p stays 0: dφ/dt = φ_q q̇ + φ_p ṗ
        # + φ_t = 0 is linear in λ, because ṗ is.
        A = sp.Matrix([[sp.diff(f, q) for q in s.q] for f in d.system.constraints])
        f_t = sp.Matrix([sp.diff(f, s.time) for f in d.system.constraints])
        phi = (A * G + f_t) if d.system.constraints else sp.zeros(0, 1)
        # a velocity constraint g(q, q̇, t) = 0 is itself a constraint velocity, at q̇ = ∂H/∂p
        at = dict(zip(s.qd, G, strict=True))
        held = [g.xreplace(at) for g in d.system.velocity_constraints]
        phi = sp.Matrix.vstack(phi, sp.Matrix(len(held), 1, held)).xreplace(values)
        constraint = phi.jacobian(s.q) * G + phi.jacobian(p) * P + sp.diff(phi, s.time)
        coefficients = constraint.jacobian(lambdas)
        rest = constraint.xreplace({lam: 0 for lam in lambdas})
        solve_for = sp.lambdify(args[:2], [coefficients, rest], "numpy")

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        lam = np.zeros(len(lambdas))
        if lambdas:
            C, r = solve_for(t, y)
            lam = np.linalg.solve(np.asarray(C, dtype=float), -np.asarray(r, dtype=float).ravel())
        dq = np.asarray(g(t, y), dtype=float).reshape(n)
        dp = np.asarray(rates(t, y, lam), dtype=float).reshape(n)
        return np.concatenate([dq, dp])

    q0, v0 = _initial(d)
    p_of_v = sp.lambdify(
        [s.time, [*s.q, *s.qd]], [e.xreplace(values) for e in h.momentum_expressions], "numpy"
    )
    p0 = np.asarray(p_of_v(0.0, np.concatenate([q0, v0])), dtype=float).reshape(n)
    sol = solve_ivp(
        rhs, (0, T_END), np.concatenate([q0, p0]), "DOP853", times, rtol=1e-12, atol=1e-12
    )
    assert sol.success
    velocities = np.array([g(t, y) for t, y in zip(sol.t, sol.y.T, strict=True)], dtype=float)
    return np.vstack([sol.y[:n], velocities.reshape(len(sol.t), n).T])


@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_hamilton_equations_give_the_lagrangian_trajectory(path: Path) -> None:
    d = derive(load_system(path), solve="always")
    h = hamiltonian(d)
    if h.hamiltonian is None:
        assert "singular" in h.note or "large" in h.note
        pytest.skip(h.note)
    times = np.linspace(0, T_END, 11)
    lagrange = _lagrangian_trajectory(d, times)
    hamilton = _hamiltonian_trajectory(d, times)
    scale = 1 + np.abs(lagrange)
    assert np.max(np.abs(hamilton - lagrange) / scale) < 1e-8


def _names(d: Derivation) -> dict[str, sp.Symbol]:
    table = {q.name: q for q in d.state.q} | {p.name: p.symbol for p in d.system.parameters}
    table |= {momentum_symbol(q).name: momentum_symbol(q) for q in d.state.q}
    return table


def test_kepler_hamiltonian_is_the_textbook_one() -> None:
    d = derive(load_system(ROOT / "systems" / "kepler.yaml"))
    h = hamiltonian(d)
    n = _names(d)
    r, m, G, M = n["r"], n["m"], n["G"], n["M"]
    p_r, p_phi = n["p_r"], n["p_phi"]
    expected = p_r**2 / (2 * m) + p_phi**2 / (2 * m * r**2) - G * M * m / r
    assert h.hamiltonian is not None and sp.simplify(h.hamiltonian - expected) == 0
    assert h.momentum_rates is not None
    assert sp.simplify(h.momentum_rates[0] - (p_phi**2 / (m * r**3) - G * M * m / r**2)) == 0
    assert h.momentum_rates[1] == 0  # φ is cyclic


def test_rotating_hoop_hamiltonian_has_the_centrifugal_term() -> None:
    d = derive(load_system(ROOT / "systems" / "bead_on_rotating_hoop.yaml"))
    h = hamiltonian(d)
    n = _names(d)
    theta, m, R, g, w, p = n["theta"], n["m"], n["R"], n["g"], n["omega"], n["p_theta"]
    expected = (
        p**2 / (2 * m * R**2) - m * R**2 * w**2 * sp.sin(theta) ** 2 / 2 - m * g * R * sp.cos(theta)
    )
    assert h.hamiltonian is not None and sp.simplify(h.hamiltonian - expected) == 0


def test_double_pendulum_velocities_invert_the_momenta() -> None:
    d = derive(load_system(ROOT / "systems" / "double_pendulum.yaml"))
    h = hamiltonian(d)
    assert h.velocities is not None
    s = d.state
    back = {momentum_symbol(q): e for q, e in zip(s.q, h.momentum_expressions, strict=True)}
    for v, expr in zip(s.qd, h.velocities, strict=True):
        assert sp.simplify(expr.xreplace(back) - v) == 0


SINGULAR = """
coordinates: [x, y]
parameters: {m: 1, k: 2}
kinetic: m*x_dot**2/2
potential: k*(x - y)**2/2 + k*y**2/2
"""

RELATIVISTIC = """
coordinates: [x]
parameters: {m: 1, c: 3, k: 2}
kinetic: m*c**2*(1 - sqrt(1 - x_dot**2/c**2))
potential: k*x**2/2
initial: {x: 1, x_dot: 0}
"""


def test_singular_mass_matrix_has_no_hamiltonian() -> None:
    d = derive(parse_system(SINGULAR, "singular.yaml"))
    h = hamiltonian(d)
    assert h.hamiltonian is None and h.velocities is None
    assert "singular" in h.note
    assert [str(p) for p in h.momenta] == ["p_x", "p_y"]


def test_non_quadratic_lagrangian_is_inverted_by_solve() -> None:
    d = derive(parse_system(RELATIVISTIC, "relativistic.yaml"), solve="always")
    h = hamiltonian(d)
    assert h.hamiltonian is not None, h.note
    x = d.state.q[0]
    p = momentum_symbol(x)
    m, c, k = (sp.Symbol(n, positive=True) for n in ("m", "c", "k"))
    expected = c * sp.sqrt(p**2 + m**2 * c**2) - m * c**2 + k * x**2 / 2
    for point in ({p: 0.7, x: 0.3}, {p: -2.5, x: -1.1}):
        point |= {m: 1, c: 3, k: 2}
        assert abs(float(h.hamiltonian.xreplace(point)) - float(expected.xreplace(point))) < 1e-12
    times = np.linspace(0, T_END, 5)
    assert (
        np.max(np.abs(_hamiltonian_trajectory(d, times) - _lagrangian_trajectory(d, times))) < 1e-8
    )


def _run(*args: str) -> Any:
    return CliRunner().invoke(main, list(args))


def test_cli_hamiltonian_in_every_format() -> None:
    path = str(ROOT / "systems" / "spherical_pendulum.yaml")
    text = _run("derive", path, "--hamiltonian")
    assert text.exit_code == 0, text.output
    assert "Hamiltonian\n  p_θ = m·l²·θ̇\n" in text.stdout
    assert "\n  p\u0307_φ = 0\n" in text.stdout  # ṗ as p and a combining dot
    latex = _run("derive", path, "--hamiltonian", "--latex")
    assert "p_{\\phi} &= m l^{2} \\dot{\\phi} \\sin^{2}\\theta" in latex.stdout
    assert "\\dot{p}_{\\theta} &=" in latex.stdout
    markdown = _run("derive", path, "--hamiltonian", "--format", "markdown")
    assert "## Hamiltonian" in markdown.stdout
    result = _run("derive", path, "--hamiltonian", "--format", "json")
    data = json.loads(result.stdout)
    assert set(data["momenta"]) == {"p_theta", "p_phi"}
    assert set(data["hamilton_equations"]) == {"theta_dot", "phi_dot", "p_theta_dot", "p_phi_dot"}
    names = ["theta", "phi", "p_theta", "p_phi", "theta_dot", "phi_dot", "m", "l", "g", "t"]
    local = {n: sp.Symbol(n) for n in names}
    H = sp.parse_expr(data["hamiltonian"], local_dict=local)
    # H at p = ∂L/∂q̇ equals h = T + U, read back from the same JSON.
    at_v = {local[k]: sp.parse_expr(v, local_dict=local) for k, v in data["momenta"].items()}
    T = sp.parse_expr(data["kinetic"], local_dict=local)
    U = sp.parse_expr(data["potential"], local_dict=local)
    assert sp.simplify(H.xreplace(at_v) - T - U) == 0


def test_cli_without_hamiltonian_adds_no_hamiltonian_keys() -> None:
    result = _run("derive", str(ROOT / "systems" / "kepler.yaml"), "--format", "json")
    data = json.loads(result.stdout)
    assert "hamiltonian" not in data and "momenta" not in data
    assert "conserved" in data


def test_cli_singular_hamiltonian_is_null_with_a_note(tmp_path: Path) -> None:
    path = tmp_path / "singular.yaml"
    path.write_text(SINGULAR, encoding="utf-8")
    result = _run("derive", str(path), "--hamiltonian", "--format", "json")
    data = json.loads(result.stdout)
    assert data["hamiltonian"] is None and data["hamilton_equations"] is None
    assert "singular" in data["hamiltonian_note"]
    text = _run("derive", str(path), "--hamiltonian")
    assert "No Hamiltonian: the mass matrix is singular" in text.stdout


def test_cli_mass_matrix_form() -> None:
    path = str(ROOT / "systems" / "elastic_pendulum.yaml")
    latex = _run("derive", path, "--form", "mass-matrix", "--latex")
    assert latex.exit_code == 0
    assert (
        "\\begin{pmatrix} m & 0 \\\\ 0 & m l^{2} \\end{pmatrix}"
        " \\begin{pmatrix} \\ddot{l} \\\\ \\ddot{\\theta} \\end{pmatrix} &= \\begin{pmatrix}"
    ) in latex.stdout
    assert "Accelerations:" not in latex.stdout
    data = json.loads(_run("derive", path, "--form", "mass-matrix", "--format", "json").stdout)
    assert data["accelerations"] is None and data["solve_status"] == "not requested"
    assert data["mass_matrix"] == [["m", "0"], ["0", "l**2*m"]]
    text = _run("derive", path, "--form", "mass-matrix")
    assert "Mass-matrix form  M·q̈ = F" in text.stdout and "Accelerations" not in text.stdout
    clash = _run("derive", path, "--form", "mass-matrix", "--solve", "always")
    assert clash.exit_code == 2
    assert "--form mass-matrix contradicts --solve always" in clash.stderr
