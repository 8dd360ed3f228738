"""Conserved quantities: cyclic momenta and the energy function, checked along trajectories.

Every quantity reported for a file in ``systems/`` is evaluated along a numerical integration of
the accelerations (scipy, tight tolerances) and must stay constant to 1e-9 of its size; the sets
reported are compared with what the textbooks say (the Kepler problem's angular momentum, the
free cart's momentum, h ≠ T + U on a spinning hoop, nothing for a driven or damped system).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner
from scipy.integrate import solve_ivp

from lagrange_cli.cli import main
from lagrange_cli.conserved import conserved_quantities
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))


def _trajectory(d: Derivation, t_end: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    s = d.state
    values = {p.symbol: float(p.value) for p in d.system.parameters if p.value is not None}
    assert d.accelerations is not None
    acc = [d.accelerations[q].xreplace(values) for q in s.q]
    f = sp.lambdify([s.time, [*s.q, *s.qd]], acc, "numpy")
    n = s.n
    given = dict(d.system.initial)
    y0 = [given.get(x.name, 0.0) for x in (*s.q, *s.qd)]

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return np.concatenate([y[n:], np.asarray(f(t, y), dtype=float).reshape(n)])

    times = np.linspace(0, t_end, 41)
    sol = solve_ivp(rhs, (0, t_end), y0, "DOP853", times, rtol=1e-12, atol=1e-12)
    assert sol.success
    return sol.t, sol.y


def _along(d: Derivation, expr: sp.Expr, t: np.ndarray, y: np.ndarray) -> np.ndarray:
    s = d.state
    values = {p.symbol: float(p.value) for p in d.system.parameters if p.value is not None}
    f = sp.lambdify([s.time, [*s.q, *s.qd]], expr.xreplace(values), "numpy")
    return np.array([float(f(ti, yi)) for ti, yi in zip(t, y.T, strict=True)])


def _size(d: Derivation, expr: sp.Expr, t: np.ndarray, y: np.ndarray) -> float:
    """The largest term of ``expr`` along the trajectory: the scale a constant is judged on."""
    terms = sp.Add.make_args(sp.expand(expr))
    return max(1e-12, *(float(np.max(np.abs(_along(d, term, t, y)))) for term in terms))


@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_every_reported_quantity_is_constant_along_the_motion(path: Path) -> None:
    d = derive(load_system(path), solve="always")
    report = conserved_quantities(d)
    if not report.quantities:
        pytest.skip("nothing conserved: " + "; ".join(report.remarks))
    t, y = _trajectory(d)
    for c in report.quantities:
        values = _along(d, c.expression, t, y)
        drift = float(np.max(np.abs(values - values[0])))
        assert drift <= 1e-9 * _size(d, c.expression, t, y), (c.name, drift)


def test_a_quantity_that_is_not_conserved_drifts() -> None:
    """The check above can fail: the hoop's T + U (not its h) changes along the motion."""
    d = derive(load_system(ROOT / "systems" / "bead_on_rotating_hoop.yaml"), solve="always")
    t, y = _trajectory(d)
    values = _along(d, d.kinetic + d.potential, t, y)
    assert np.max(np.abs(values - values[0])) > 1e-3 * _size(d, d.kinetic + d.potential, t, y)


def _summary(d: Derivation) -> dict[str, bool | None]:
    return {c.name: c.equals_total_energy for c in conserved_quantities(d).quantities}


EXPECTED = {
    "kepler": {"p_phi": None, "h": True},
    "spherical_pendulum": {"p_phi": None, "h": True},
    "particle_on_cone": {"p_phi": None, "h": True},
    "heavy_top": {"p_phi": None, "p_psi": None, "h": True},
    "two_particles": {"p_x1": None, "p_x2": None, "h": True},
    "free_fall": {"p_x": None, "h": True},
    "bead_on_rotating_hoop": {"h": False},
    "double_pendulum": {"h": True},
    "cartesian_pendulum": {"h": True},  # x is cyclic in L, but the constraint involves it
    "cart_pole": {},  # x is cyclic, but the force F acts on it
    "damped_driven_oscillator": {},
    "kapitza_pendulum": {},  # L depends on t through the moving pivot
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_the_textbook_conserved_quantities(name: str) -> None:
    d = derive(load_system(ROOT / "systems" / f"{name}.yaml"))
    assert _summary(d) == EXPECTED[name]


def _by_name(d: Derivation) -> dict[str, sp.Symbol]:
    table = {x.name: x for x in (*d.state.q, *d.state.qd)}
    return table | {p.name: p.symbol for p in d.system.parameters}


def test_kepler_angular_momentum_and_energy() -> None:
    d = derive(load_system(ROOT / "systems" / "kepler.yaml"))
    n = _by_name(d)
    found = {c.name: c.expression for c in conserved_quantities(d).quantities}
    assert sp.simplify(found["p_phi"] - n["m"] * n["r"] ** 2 * n["phi_dot"]) == 0
    energy = n["m"] * (n["r_dot"] ** 2 + n["r"] ** 2 * n["phi_dot"] ** 2) / 2
    energy -= n["G"] * n["M"] * n["m"] / n["r"]
    assert sp.simplify(found["h"] - energy) == 0


def test_rotating_hoop_energy_function_is_not_t_plus_u() -> None:
    d = derive(load_system(ROOT / "systems" / "bead_on_rotating_hoop.yaml"))
    n = _by_name(d)
    (h,) = conserved_quantities(d).quantities
    theta, m, R, g, w = n["theta"], n["m"], n["R"], n["g"], n["omega"]
    expected = m * R**2 * n["theta_dot"] ** 2 / 2 - m * R**2 * w**2 * sp.sin(theta) ** 2 / 2
    expected -= m * g * R * sp.cos(theta)
    assert sp.simplify(h.expression - expected) == 0
    assert h.equals_total_energy is False and "h ≠ T + U" in h.reason


FREE_CART = """
name: free_cart_pendulum
coordinates: [x, theta]
parameters: {M: 2, m: 0.5, l: 0.8, g: 9.81}
definitions:
  xb: x + l*sin(theta)
  yb: -l*cos(theta)
particles:
  cart: {mass: M, position: [x, 0]}
  bob: {mass: m, position: [xb, yb]}
potential: m*g*yb
initial: {x: 0, theta: 0.7, x_dot: 0.3, theta_dot: 0}
"""


def test_free_cart_pendulum_conserves_the_horizontal_momentum() -> None:
    d = derive(parse_system(FREE_CART, "free_cart.yaml"), solve="always")
    n = _by_name(d)
    found = {c.name: c.expression for c in conserved_quantities(d).quantities}
    assert set(found) == {"p_x", "h"}
    px = (n["M"] + n["m"]) * n["x_dot"] + n["m"] * n["l"] * sp.cos(n["theta"]) * n["theta_dot"]
    assert sp.simplify(found["p_x"] - px) == 0
    t, y = _trajectory(d)
    values = _along(d, found["p_x"], t, y)
    assert np.max(np.abs(values - values[0])) < 1e-10


def test_remarks_say_why_a_cyclic_momentum_is_not_conserved() -> None:
    d = derive(load_system(ROOT / "systems" / "cart_pole.yaml"))
    report = conserved_quantities(d)
    assert report.remarks == (
        "p_x is not conserved: x is cyclic, but a generalized force acts on it",
        "h is not conserved: a generalized force acts on x",
    )


def test_conserved_quantities_in_every_format() -> None:
    path = str(ROOT / "systems" / "spherical_pendulum.yaml")
    runner = CliRunner()
    text = runner.invoke(main, ["derive", path]).stdout
    assert "\nConserved quantities\n  p_φ = m·l²·φ̇·sin(θ)²\n" in text
    assert "  p_φ: φ is cyclic: L does not depend on φ and no force acts on it\n" in text
    latex = runner.invoke(main, ["derive", path, "--latex"]).stdout
    assert "\\noindent Conserved quantities:\n" in latex
    # the reason on a line of its own, not after \qquad
    row = "p_{\\phi} &= m l^{2} \\dot{\\phi} \\sin^{2}\\theta \\\\\n"
    assert row + "  &\\quad \\text{(}\\phi\\text{ cyclic)}" in latex
    assert "\\qquad" not in latex
    markdown = runner.invoke(main, ["derive", path, "--format", "markdown"]).stdout
    assert "## Conserved quantities" in markdown
    data = json.loads(runner.invoke(main, ["derive", path, "--format", "json"]).stdout)
    assert [c["name"] for c in data["conserved"]] == ["p_phi", "h"]
    assert data["conserved"][1]["equals_total_energy"] is True
    assert set(data["conserved"][0]) == {"name", "expression", "reason", "kind"}
