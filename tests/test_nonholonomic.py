"""Velocity constraints (nonholonomic systems), checked against references outside our code path.

- ``sympy.physics.mechanics.KanesMethod`` with dependent speeds, the bodies and the no-slip
  conditions built here from frames and points (not from our files): the Chaplygin sled, the
  3-D rolling disc, the two-wheeled robot, a skate on a belt whose speed varies with time
  (rheonomic);
- closed forms: the knife edge on an incline (Neimark & Fufaev; Bloch 1.6), the vertical disc
  (Bloch 1.4), the reduced equations of the sled and of the robot;
- simulated trajectories: energy conserved where it must be, the constraints held (< 1e-8);
- a mixed file (holonomic + velocity constraints) against the same system without the
  holonomic ones.
"""

from __future__ import annotations

import json
import math
import random
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner
from sympy.physics import mechanics as me

from lagrange_cli.cli import main
from lagrange_cli.conserved import conserved_quantities
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.numeric import build_model, resolve_initial, resolve_parameters
from lagrange_cli.simulate import simulate

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"
NONHOLONOMIC = [
    "knife_edge_incline",
    "chaplygin_sled",
    "vertical_rolling_disc",
    "rolling_disc_3d",
    "differential_drive_robot",
]


def _derive(name: str, solve: str = "auto") -> Derivation:
    return derive(load_system(SYSTEMS / f"{name}.yaml"), solve=solve)


def _values(d: Derivation) -> dict[sp.Symbol, float]:
    return {p.symbol: p.value for p in d.system.parameters if p.value is not None}


def _ours(d: Derivation, state: dict[str, float], t: float = 0.0) -> dict[str, float]:
    """Our q̈ at a state given by name (coordinates and ``_dot`` velocities)."""
    assert d.accelerations is not None
    s = d.state
    subs: dict[Any, float] = {s.time: t, **_values(d)}
    for q, v in zip(s.q, s.qd, strict=True):
        subs[q] = state[q.name]
        subs[v] = state[v.name]
    return {q.name: float(d.accelerations[q].xreplace(subs)) for q in s.q}


def _kane_accelerations(
    kane: me.KanesMethod,
    speeds: dict[Any, str],
    state: dict[str, float],
    params: dict[sp.Symbol, float],
    t: float = 0.0,
) -> dict[str, float]:
    """u̇ (= q̈, the speeds being the coordinates' rates) from Kane's full mass matrix."""
    names = {**{q: q.name.removesuffix("(t)") for q in kane.q}}
    subs: dict[Any, float] = {me.dynamicsymbols._t: t, **params}
    for q in kane.q:
        subs[q] = state[str(q.func)]
    for u, name in speeds.items():
        subs[u] = state[name + "_dot"]
    M = np.array(kane.mass_matrix_full.xreplace(subs).evalf(), dtype=float)
    F = np.array(kane.forcing_full.xreplace(subs).evalf(), dtype=float).ravel()
    z = np.linalg.solve(M, F)
    n = len(kane.q)
    del names
    return {speeds[u]: float(z[n + i]) for i, u in enumerate(kane.u)}


def _close(ours: dict[str, float], reference: dict[str, float], tol: float = 1e-9) -> None:
    for name, value in reference.items():
        assert ours[name] == pytest.approx(value, rel=tol, abs=tol), name


# -- the file format ----------------------------------------------------------------------------
def test_multipliers_are_numbered_holonomic_first_then_velocity() -> None:
    d = derive(parse_system(MIXED_SLED))
    assert [m.name for m in d.multipliers] == ["lambda_1", "lambda_2", "lambda_3"]
    s = d.state
    # λ₃ belongs to the blade: its force a = ∂g/∂q̇ = (0, 0, 0, −sin θ, cos θ) in (X, Y, θ, x, y)
    theta = s.q[2]
    row = list(d.constraint_jacobian.row(2))
    assert row == [0, 0, 0, -sp.sin(theta), sp.cos(theta)]
    # the Lagrange–d'Alembert equation of x: λ₃ enters as − λ₃ a_x = + λ₃ sin θ
    lam3 = d.multipliers[2]
    assert sp.simplify(d.residuals[3].diff(lam3) - sp.sin(theta)) == 0
    assert sp.simplify(d.residuals[4].diff(lam3) + sp.cos(theta)) == 0


def test_json_has_velocity_constraints_rows_and_multipliers() -> None:
    result = CliRunner().invoke(
        main, ["derive", str(SYSTEMS / "chaplygin_sled.yaml"), "--format", "json"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["multipliers"] == ["lambda_1"]
    assert data["velocity_constraints"] == ["-x_dot*sin(theta) + y_dot*cos(theta)"]
    assert data["velocity_constraint_jacobian"] == [["-sin(theta)", "cos(theta)", "0"]]
    assert data["velocity_constraint_offset"] == ["0"]
    assert data["constraint_jacobian"] == [["-sin(theta)", "cos(theta)", "0"]]
    assert len(data["constraint_bias"]) == 1
    assert all("lambda_1" in e for e in data["equations"][:2])
    assert data["accelerations"] is not None
    assert data["constraints"] == []


@pytest.mark.parametrize("fmt", ["text", "latex", "markdown"])
def test_every_format_shows_the_velocity_constraints_and_multipliers(fmt: str) -> None:
    args = ["derive", str(SYSTEMS / "differential_drive_robot.yaml"), "--format", fmt]
    out = CliRunner().invoke(main, args).stdout
    if fmt == "text":
        assert "Constraints (λ₁, λ₂, λ₃: velocity)" in out
        assert "−r·φ̇_r" in out or "r·φ̇_r" in out or "φ̇" in out
    else:
        assert "\\lambda_{1}" in out and "\\lambda_{3}" in out
        assert "velocity" in out
    steps = CliRunner().invoke(main, [*args, "--steps"]).stdout
    assert "velocity constraints" in steps
    assert ("∂g3/∂" in steps) if fmt == "text" else ("g_{3}" in steps)


def test_mixed_text_names_both_kinds() -> None:
    path = ROOT / "tests" / "_mixed.yaml"
    try:
        path.write_text(MIXED_SLED, encoding="utf-8")
        out = CliRunner().invoke(main, ["derive", str(path)]).stdout
    finally:
        path.unlink()
    assert "Constraints (λ₁, λ₂: holonomic; λ₃: velocity)" in out


def test_integrable_velocity_constraint_is_accepted_and_noted() -> None:
    text = """
coordinates: [x, y]
parameters: [m]
particles: {p: {mass: m, position: [x, y]}}
velocity_constraints: [y*x_dot + x*y_dot]   # d/dt (x y) = 0
"""
    d = derive(parse_system(text))
    assert any("integrable" in n for n in d.notes)
    sled = _derive("chaplygin_sled")
    assert not any("integrable" in n for n in sled.notes)
    # rheonomic and integrable: x − c t is constant; the knife edge and the rolling discs are not
    moving = derive(parse_system(text.replace("y*x_dot + x*y_dot", "x_dot - 2*t")))
    assert any("integrable" in n for n in moving.notes)
    for name in ("knife_edge_incline", "vertical_rolling_disc", "rolling_disc_3d"):
        assert not any("integrable" in n for n in _derive(name).notes), name


def test_constraints_that_repeat_one_another_are_named_as_a_cause() -> None:
    text = """
coordinates: [x, y]
parameters: [m]
particles: {p: {mass: m, position: [x, y]}}
velocity_constraints: [x_dot - y_dot, 2*x_dot - 2*y_dot]
"""
    d = derive(parse_system(text))
    assert d.accelerations is None and d.solve_status == "singular"
    assert any("constraints that repeat one another" in n for n in d.notes)


# -- Kane's method: the Chaplygin sled -----------------------------------------------------------
def _sled_kane() -> tuple[me.KanesMethod, dict[Any, str], dict[sp.Symbol, float]]:
    x, y, th = me.dynamicsymbols("x y theta")
    ux, uy, uth = me.dynamicsymbols("u_x u_y u_theta")
    m, J, a = sp.symbols("m J a", positive=True)
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [th, N.z])
    B.set_ang_vel(N, uth * N.z)
    P = me.Point("P")
    P.set_vel(N, ux * N.x + uy * N.y)
    G = P.locatenew("G", a * B.x)
    G.v2pt_theory(P, N, B)
    body = me.RigidBody("sled", G, B, m, (me.inertia(B, 0, 0, J), G))
    # the blade at P does not slip sideways: v_P · B.y = 0
    constraint = P.vel(N).dot(B.y)
    kane = me.KanesMethod(
        N,
        q_ind=[x, y, th],
        u_ind=[ux, uth],
        u_dependent=[uy],
        kd_eqs=[x.diff() - ux, y.diff() - uy, th.diff() - uth],
        velocity_constraints=[constraint],
    )
    kane.kanes_equations([body], [])
    return kane, {ux: "x", uy: "y", uth: "theta"}, {m: 2.0, J: 0.3, a: 0.4}


def test_sled_matches_kanes_method_at_random_states() -> None:
    d = _derive("chaplygin_sled")
    kane, speeds, params = _sled_kane()
    rng = random.Random(3)
    for _ in range(5):
        theta = rng.uniform(-1.2, 1.2)
        v, w = rng.uniform(-2, 2), rng.uniform(-2, 2)
        state = {"x": rng.uniform(-1, 1), "y": rng.uniform(-1, 1), "theta": theta}
        state |= {"x_dot": v * math.cos(theta), "y_dot": v * math.sin(theta), "theta_dot": w}
        _close(_ours(d, state), _kane_accelerations(kane, speeds, state, params))


def test_sled_reduced_equations() -> None:
    """v̇ = a ω², (J + m a²) ω̇ = −m a v ω (Bloch 1.7), with v the speed along the blade."""
    d = _derive("chaplygin_sled")
    m, J, a = 2.0, 0.3, 0.4
    theta, v, w = 0.7, 1.3, -0.8
    state = {"x": 0.0, "y": 0.0, "theta": theta, "theta_dot": w}
    state |= {"x_dot": v * math.cos(theta), "y_dot": v * math.sin(theta)}
    acc = _ours(d, state)
    v_dot = acc["x"] * math.cos(theta) + acc["y"] * math.sin(theta)
    assert v_dot == pytest.approx(a * w**2, rel=1e-12)
    assert acc["theta"] == pytest.approx(-m * a * v * w / (J + m * a**2), rel=1e-12)


def test_sled_conserved_quantities_say_why() -> None:
    report = conserved_quantities(_derive("chaplygin_sled"))
    names = [c.name for c in report.quantities]
    assert names == ["h"]
    assert "no part without velocities (b = 0)" in report.quantities[0].reason
    assert any(r.startswith("p_x is not conserved") and "velocity constraint" in r
               for r in report.remarks)  # fmt: skip


# -- Kane's method: the rolling disc with a lean angle -------------------------------------------
def _rolling_disc_kane() -> tuple[me.KanesMethod, dict[Any, str], dict[sp.Symbol, float]]:
    x, y, psi, th, ph = me.dynamicsymbols("x y psi theta phi")
    u = me.dynamicsymbols("u1:6")
    m, r, g = sp.symbols("m r g", positive=True)
    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", [psi, N.z])
    L = Y.orientnew("L", "Axis", [th, Y.x])
    R = L.orientnew("R", "Axis", [ph, L.y])
    origin = me.Point("O")
    origin.set_vel(N, 0)
    C = origin.locatenew("C", x * N.x + y * N.y)  # the contact point on the plane
    D = C.locatenew("D", r * L.z)  # the disc's centre
    D.set_vel(N, D.pos_from(origin).dt(N))
    disc = me.RigidBody(
        "disc", D, R, m, (me.inertia(L, m * r**2 / 4, m * r**2 / 2, m * r**2 / 4), D)
    )
    # the material point of the disc at the contact has no velocity (no slip)
    contact = D.vel(N) + R.ang_vel_in(N).cross(-r * L.z)
    qd = [x.diff(), y.diff(), psi.diff(), th.diff(), ph.diff()]
    to_u = dict(zip(qd, u, strict=True))
    constraints = [contact.dot(N.x).subs(to_u), contact.dot(N.y).subs(to_u)]
    kane = me.KanesMethod(
        N,
        q_ind=[x, y, psi, th, ph],
        u_ind=[u[2], u[3], u[4]],
        u_dependent=[u[0], u[1]],
        kd_eqs=[a - b for a, b in zip(qd, u, strict=True)],
        velocity_constraints=constraints,
    )
    kane.kanes_equations([disc], [(D, -m * g * N.z)])
    names = dict(zip(u, ["x", "y", "psi", "theta", "phi"], strict=True))
    return kane, names, {m: 1.0, r: 0.2, g: 9.81}


@pytest.mark.timeout(600)
def test_rolling_disc_matches_kanes_method_at_random_states() -> None:
    d = _derive("rolling_disc_3d")
    assert d.accelerations is not None  # solved, not left in the mass-matrix form
    kane, speeds, params = _rolling_disc_kane()
    rng = random.Random(5)
    for _ in range(4):
        psi, phi_dot = rng.uniform(-2, 2), rng.uniform(-6, 6)
        state = {"x": rng.uniform(-1, 1), "y": rng.uniform(-1, 1), "psi": psi}
        state |= {"theta": rng.uniform(-0.8, 0.8), "phi": rng.uniform(-3, 3)}
        state |= {"psi_dot": rng.uniform(-2, 2), "theta_dot": rng.uniform(-2, 2)}
        state |= {"phi_dot": phi_dot, "x_dot": 0.2 * phi_dot * math.cos(psi)}
        state |= {"y_dot": 0.2 * phi_dot * math.sin(psi)}
        _close(_ours(d, state), _kane_accelerations(kane, speeds, state, params), 1e-8)


# -- Kane's method: the two-wheeled robot; and its reduced equations ----------------------------
def _robot_kane() -> tuple[me.KanesMethod, dict[Any, str], dict[sp.Symbol, float]]:
    x, y, th, pr, pl = me.dynamicsymbols("x y theta phi_r phi_l")
    u = me.dynamicsymbols("v1:6")
    M, J, d, b, r, Iw, tr, tl = sp.symbols("M J d b r Iw tau_r tau_l", positive=True)
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [th, N.z])
    Wr = B.orientnew("Wr", "Axis", [pr, B.y])
    Wl = B.orientnew("Wl", "Axis", [pl, B.y])
    origin = me.Point("O")
    origin.set_vel(N, 0)
    P = origin.locatenew("P", x * N.x + y * N.y)  # the middle of the axle
    P.set_vel(N, P.pos_from(origin).dt(N))
    G = P.locatenew("G", d * B.x)
    G.v2pt_theory(P, N, B)
    Pr = P.locatenew("Pr", -b * B.y)  # right wheel (B.y points left)
    Pl = P.locatenew("Pl", b * B.y)
    Pr.v2pt_theory(P, N, B)
    Pl.v2pt_theory(P, N, B)
    chassis = me.RigidBody("chassis", G, B, M, (me.inertia(B, 0, 0, J), G))
    right = me.RigidBody("right", Pr, Wr, 0, (me.inertia(B, 0, Iw, 0), Pr))
    left = me.RigidBody("left", Pl, Wl, 0, (me.inertia(B, 0, Iw, 0), Pl))
    qd = [x.diff(), y.diff(), th.diff(), pr.diff(), pl.diff()]
    to_u = dict(zip(qd, u, strict=True))

    def contact(centre: me.Point, wheel: me.ReferenceFrame) -> me.Vector:
        return centre.vel(N) + wheel.ang_vel_in(N).cross(-r * N.z)

    constraints = [
        contact(Pr, Wr).dot(B.x).subs(to_u),
        contact(Pr, Wr).dot(B.y).subs(to_u),
        contact(Pl, Wl).dot(B.x).subs(to_u),
    ]
    kane = me.KanesMethod(
        N,
        q_ind=[x, y, th, pr, pl],
        u_ind=[u[3], u[4]],
        u_dependent=[u[0], u[1], u[2]],
        kd_eqs=[a - c for a, c in zip(qd, u, strict=True)],
        velocity_constraints=constraints,
    )
    kane.kanes_equations([chassis, right, left], [(Wr, tr * B.y), (Wl, tl * B.y)])
    names = dict(zip(u, ["x", "y", "theta", "phi_r", "phi_l"], strict=True))
    values = {M: 4.0, J: 0.1, d: 0.05, b: 0.15, r: 0.05, Iw: 0.0005, tr: 0.02, tl: 0.01}
    return kane, names, values


def _robot_state(rng: random.Random) -> dict[str, float]:
    theta, v, w = rng.uniform(-1.2, 1.2), rng.uniform(-1, 1), rng.uniform(-2, 2)
    b, r = 0.15, 0.05
    return {
        "x": 0.3, "y": -0.2, "theta": theta, "phi_r": 1.0, "phi_l": -2.0,
        "x_dot": v * math.cos(theta), "y_dot": v * math.sin(theta), "theta_dot": w,
        "phi_r_dot": (v + b * w) / r, "phi_l_dot": (v - b * w) / r,
    }  # fmt: skip


@pytest.mark.timeout(600)
def test_robot_matches_kanes_method_and_the_reduced_equations() -> None:
    d = _derive("differential_drive_robot")
    kane, speeds, params = _robot_kane()
    M, J, dd, b, r, Iw, tr, tl = 4.0, 0.1, 0.05, 0.15, 0.05, 0.0005, 0.02, 0.01
    rng = random.Random(7)
    for _ in range(4):
        state = _robot_state(rng)
        acc = _ours(d, state)
        _close(acc, _kane_accelerations(kane, speeds, state, params), 1e-8)
        theta, w = state["theta"], state["theta_dot"]
        v = state["x_dot"] * math.cos(theta) + state["y_dot"] * math.sin(theta)
        v_dot = acc["x"] * math.cos(theta) + acc["y"] * math.sin(theta)
        lhs = (M + 2 * Iw / r**2) * v_dot - M * dd * w**2
        assert lhs == pytest.approx((tr + tl) / r, rel=1e-10)
        lhs = (J + M * dd**2 + 2 * Iw * b**2 / r**2) * acc["theta"] + M * dd * v * w
        assert lhs == pytest.approx(b * (tr - tl) / r, rel=1e-10)


# -- rheonomic: a skate on a belt whose speed varies with time ------------------------------------
BELT = """
name: belt_skate
coordinates: [x, y, phi]
parameters: {m: 1.5, J: 0.2, V: 0.7, w: 2.0}
rigid_bodies:
  skate: {mass: m, position: [x, y], inertia: J, angle: phi}
velocity_constraints:
  - x_dot*sin(phi) - (y_dot - V*sin(w*t))*cos(phi)   # no sideways slip relative to the belt
initial: {x: 0, y: 0, phi: 0.3, phi_dot: 1.0, x_dot: 0.5, y_dot: 0.15466805}
"""


def _belt_kane() -> tuple[me.KanesMethod, dict[Any, str], dict[sp.Symbol, float]]:
    x, y, ph = me.dynamicsymbols("x y phi")
    u = me.dynamicsymbols("w1:4")
    t = me.dynamicsymbols._t
    m, J, V, w = sp.symbols("m J V w", positive=True)
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [ph, N.z])
    origin = me.Point("O")
    origin.set_vel(N, 0)
    P = origin.locatenew("P", x * N.x + y * N.y)
    P.set_vel(N, P.pos_from(origin).dt(N))
    body = me.RigidBody("skate", P, B, m, (me.inertia(B, 0, 0, J), P))
    belt = V * sp.sin(w * t) * N.y
    qd = [x.diff(), y.diff(), ph.diff()]
    to_u = dict(zip(qd, u, strict=True))
    constraint = (P.vel(N) - belt).dot(B.y).subs(to_u)
    kane = me.KanesMethod(
        N,
        q_ind=[x, y, ph],
        u_ind=[u[0], u[2]],
        u_dependent=[u[1]],
        kd_eqs=[a - c for a, c in zip(qd, u, strict=True)],
        velocity_constraints=[constraint],
    )
    kane.kanes_equations([body], [])
    return kane, dict(zip(u, ["x", "y", "phi"], strict=True)), {m: 1.5, J: 0.2, V: 0.7, w: 2.0}


def test_rheonomic_skate_matches_kanes_method_and_energy_is_not_claimed() -> None:
    d = derive(parse_system(BELT))
    kane, speeds, params = _belt_kane()
    rng = random.Random(11)
    for _ in range(4):
        t, phi, v = rng.uniform(0, 3), rng.uniform(-1, 1), rng.uniform(-1, 1)
        belt = 0.7 * math.sin(2.0 * t)
        state = {"x": 0.1, "y": 0.2, "phi": phi, "phi_dot": rng.uniform(-2, 2)}
        state |= {"x_dot": v * math.cos(phi), "y_dot": v * math.sin(phi) + belt}
        _close(_ours(d, state, t), _kane_accelerations(kane, speeds, state, params, t), 1e-9)
    report = conserved_quantities(d)
    # φ is cyclic and the constraint does not involve φ̇ (its force has no φ component)
    assert [c.name for c in report.quantities] == ["p_phi"]
    assert any("h is not conserved" in r and "b ≠ 0" in r for r in report.remarks)


def test_time_in_a_but_b_zero_conserves_energy() -> None:
    """A heading prescribed in time, ẋ sin(Ωt) − ẏ cos(Ωt) = 0: the speed is constant."""
    text = """
name: turning_skate
coordinates: [x, y]
parameters: {m: 1.0, W: 1.5}
particles: {p: {mass: m, position: [x, y]}}
velocity_constraints: [x_dot*sin(W*t) - y_dot*cos(W*t)]
initial: {x: 0, y: 0, x_dot: 0.8, y_dot: 0}
"""
    d = derive(parse_system(text))
    report = conserved_quantities(d)
    assert [c.name for c in report.quantities] == ["h"]
    model = build_model(d, resolve_parameters(d.system))
    result = simulate(model, resolve_initial(d.system), t_end=4.0, dt=0.01)
    assert result.energy_drift is not None and result.energy_drift < 1e-9
    t = result.t
    # closed form: x = (v/Ω) sin Ωt, y = (v/Ω)(1 − cos Ωt)
    assert np.max(np.abs(result.y[:, 0] - 0.8 / 1.5 * np.sin(1.5 * t))) < 1e-8
    assert np.max(np.abs(result.y[:, 1] - 0.8 / 1.5 * (1 - np.cos(1.5 * t)))) < 1e-8


# -- mixed: the sled with its centre of mass as two more coordinates, held holonomically -----------
MIXED_SLED = """
name: mixed_sled
coordinates: [X, Y, theta, x, y]
parameters: {m: 2.0, J: 0.3, a: 0.4}
rigid_bodies:
  sled: {mass: m, position: [X, Y], inertia: J, angle: theta}
constraints:
  - X - x - a*cos(theta)
  - Y - y - a*sin(theta)
velocity_constraints:
  - -x_dot*sin(theta) + y_dot*cos(theta)
initial: {X: 0.4, Y: 0, theta: 0, x: 0, y: 0, X_dot: 1.0, x_dot: 1.0}
"""


def test_mixed_constraints_give_the_sleds_motion() -> None:
    mixed = derive(parse_system(MIXED_SLED), solve="always")
    sled = _derive("chaplygin_sled")
    a = 0.4
    rng = random.Random(13)
    for _ in range(4):
        theta, v, w = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-2, 2)
        xd, yd = v * math.cos(theta), v * math.sin(theta)
        state = {"x": 0.1, "y": -0.3, "theta": theta, "x_dot": xd, "y_dot": yd, "theta_dot": w}
        reference = _ours(sled, state)
        state |= {"X": 0.1 + a * math.cos(theta), "Y": -0.3 + a * math.sin(theta)}
        state |= {"X_dot": xd - a * w * math.sin(theta), "Y_dot": yd + a * w * math.cos(theta)}
        _close(_ours(mixed, state), reference, 1e-9)


def test_mixed_simulation_holds_both_kinds_of_constraint() -> None:
    d = derive(parse_system(MIXED_SLED))
    model = build_model(d, resolve_parameters(d.system))
    y0 = resolve_initial(d.system, ["theta_dot=1.2", "Y_dot=0.48"])
    result = simulate(model, y0, t_end=5.0, dt=0.05)
    assert result.constraint_drift is not None and result.constraint_drift < 1e-8
    assert max(result.velocity_constraint_drift) < 1e-8
    assert result.energy_drift is not None and result.energy_drift < 1e-9


# -- closed forms along simulated trajectories --------------------------------------------------
def test_knife_edge_on_incline_closed_form() -> None:
    """φ = ω t, x = g sin α sin²(ω t)/(2ω²), y = g sin α (ω t − sin ω t cos ω t)/(2ω²)."""
    d = _derive("knife_edge_incline")
    model = build_model(d, resolve_parameters(d.system))
    result = simulate(model, resolve_initial(d.system), t_end=6.0, dt=0.01)
    t, y = result.t, result.y
    omega, k = 2.0, 9.81 * math.sin(0.3) / (2 * 2.0**2)
    assert np.max(np.abs(y[:, 2] - omega * t)) < 1e-9
    assert np.max(np.abs(y[:, 0] - k * np.sin(omega * t) ** 2)) < 1e-8
    assert np.max(np.abs(y[:, 1] - k * (omega * t - np.sin(omega * t) * np.cos(omega * t)))) < 1e-8
    assert max(result.velocity_constraint_drift) < 1e-8
    assert result.energy_drift is not None and result.energy_drift < 1e-8


def test_vertical_disc_rolls_on_a_circle_at_constant_rates() -> None:
    d = _derive("vertical_rolling_disc")
    acc = d.accelerations
    assert acc is not None
    s = d.state
    assert acc[s.q[2]] == 0 and acc[s.q[3]] == 0  # φ̈ = θ̈ = 0 (Bloch 1.4)
    model = build_model(d, resolve_parameters(d.system))
    result = simulate(model, resolve_initial(d.system), t_end=10.0, dt=0.05)
    t, y = result.t, result.y
    R, rate, turn = 0.3, 2.0, 0.5  # x = (Rθ̇/φ̇) sin φ̇t, y = (Rθ̇/φ̇)(1 − cos φ̇t)
    assert np.max(np.abs(y[:, 0] - R * rate / turn * np.sin(turn * t))) < 1e-8
    assert np.max(np.abs(y[:, 1] - R * rate / turn * (1 - np.cos(turn * t)))) < 1e-8
    assert max(result.velocity_constraint_drift) < 1e-8


@pytest.mark.timeout(900)
@pytest.mark.parametrize("name", NONHOLONOMIC)
def test_simulated_examples_keep_energy_and_constraints(name: str) -> None:
    d = _derive(name)
    model = build_model(d, resolve_parameters(d.system))
    y0 = resolve_initial(d.system)
    result = simulate(model, y0, t_end=5.0, dt=0.05)
    assert len(result.velocity_constraint_drift) == len(d.velocity_constraints)
    assert max(result.velocity_constraint_drift) < 1e-8
    if name == "differential_drive_robot":  # driven: dT/dt = τ_r φ̇_r + τ_l φ̇_l
        assert result.energy_drift is None
        work = np.trapezoid(0.02 * result.y[:, 8] + 0.01 * result.y[:, 9], result.t)
        assert result.energy[-1] - result.energy[0] == pytest.approx(work, rel=1e-5)
    else:
        assert result.energy_drift is not None and result.energy_drift < 1e-8


def test_inconsistent_initial_velocity_is_refused_with_the_constraint_named() -> None:
    path = str(SYSTEMS / "chaplygin_sled.yaml")
    result = CliRunner().invoke(main, ["simulate", path, "--initial", "y_dot=0.2"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"{path}:19:5: error: the initial velocities violate")
    assert "violate velocity constraint 1, " in result.stderr
    assert "sin(θ) + " in result.stderr and "·cos(θ) = 0: it is 0.2 at t = 0" in result.stderr


def test_simulate_summary_reports_each_velocity_constraints_drift() -> None:
    path = str(SYSTEMS / "vertical_rolling_disc.yaml")
    result = CliRunner().invoke(main, ["simulate", path, "--t-end", "1"])
    assert result.exit_code == 0, result.output
    assert "relative energy drift" in result.stderr
    drift = result.stderr.split("velocity constraint drift ")[1].strip().split(", ")
    assert len(drift) == 2 and all(float(x) < 1e-8 for x in drift)


# -- modes and the Hamiltonian ------------------------------------------------------------------
def test_modes_refuses_with_the_reason() -> None:
    result = CliRunner().invoke(main, ["modes", str(SYSTEMS / "chaplygin_sled.yaml")])
    assert result.exit_code == 2
    assert "velocity constraints" in result.stderr and "wrong modes" in result.stderr


def test_hamiltonian_carries_the_constraint_in_momenta() -> None:
    args = ["derive", str(SYSTEMS / "chaplygin_sled.yaml"), "--hamiltonian", "--format", "json"]
    data = json.loads(CliRunner().invoke(main, args).stdout)
    held = data["hamilton_velocity_constraints"]
    assert len(held) == 1
    # with q̇ = ∂H/∂p, the constraint is the blade's: −ẋ sin θ + ẏ cos θ, evaluated at p = M q̇
    d = _derive("chaplygin_sled")
    s = d.state
    momenta = [sp.Symbol(f"p_{q.name}", real=True) for q in s.q]
    names = {str(x): x for x in [*s.q, *momenta, *(p.symbol for p in d.system.parameters)]}
    g = sp.parse_expr(held[0], local_dict=names)
    qd = sp.Matrix([0.3, -0.4, 0.9])
    values = {p.symbol: p.value for p in d.system.parameters}
    at_q = {s.q[2]: 0.5}
    p = (d.mass_matrix.xreplace(values).xreplace(at_q) * qd).applyfunc(float)
    number = float(g.xreplace(values).xreplace(at_q).xreplace(dict(zip(momenta, p, strict=True))))
    assert number == pytest.approx(-0.3 * math.sin(0.5) - 0.4 * math.cos(0.5), rel=1e-12)
    assert "lambda_1" in data["hamilton_equations"]["p_x_dot"]


def test_animate_refuses_inconsistent_initial_velocities(tmp_path: Path) -> None:
    target = tmp_path / "page.html"
    path = str(SYSTEMS / "chaplygin_sled.yaml")
    args = ["animate", path, "--initial", "y_dot=0.2", "-o", str(target)]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 2
    assert "violate velocity constraint 1" in result.stderr
    assert not target.exists()
    ok = CliRunner().invoke(main, ["animate", path, "-o", str(target)])
    assert ok.exit_code == 0, ok.output
    assert target.exists()


def test_rounded_initial_velocities_are_projected_and_said_so() -> None:
    # the belt skate's y_dot = x_dot tan(phi) = 0.154668049..., written to 8 digits
    d = derive(parse_system(BELT))
    model = build_model(d, resolve_parameters(d.system))
    result = simulate(model, resolve_initial(d.system), t_end=2.0, dt=0.1)
    assert any("projected onto them" in m for m in result.messages)
    xd, yd = result.y[0][3], result.y[0][4]
    assert xd * math.sin(0.3) - yd * math.cos(0.3) == pytest.approx(0, abs=1e-14)
    assert max(result.velocity_constraint_drift) < 1e-10
    # the smallest change in the kinetic metric: with M = diag(m, m, J), Δq̇ ∥ a = (sin φ, −cos φ)
    change = np.array(result.y[0][3:5]) - np.array([0.5, 0.15466805])
    assert change[0] * math.cos(0.3) + change[1] * math.sin(0.3) == pytest.approx(0, abs=1e-15)
    path = ROOT / "tests" / "_belt.yaml"
    try:
        path.write_text(BELT, encoding="utf-8")
        cli = CliRunner().invoke(main, ["simulate", str(path), "--t-end", "0.5"])
    finally:
        path.unlink()
    assert cli.exit_code == 0, cli.output
    assert "warning: the initial velocities were off the velocity constraints" in cli.stderr


@pytest.mark.timeout(600)
def test_upright_rolling_disc_is_stable_above_the_textbook_spin() -> None:
    """Upright rolling of a thin uniform disc is stable iff φ̇² > g/(3r) (Routh; Neimark &
    Fufaev ch. V): a lean of 1e-4 stays small at 1.1 times that spin, and grows at 0.9 times."""
    d = _derive("rolling_disc_3d")
    model = build_model(d, resolve_parameters(d.system))
    critical = math.sqrt(9.81 / (3 * 0.2))
    growth = {}
    for factor in (1.1, 0.9):
        spin = factor * critical
        y0 = [0, 0, 0, 1e-4, 0, 0.2 * spin, 0, 0, 0, spin]  # (x, y, ψ, θ, φ) and rates
        result = simulate(model, y0, t_end=6.0, dt=0.01)
        growth[factor] = float(np.max(np.abs(result.y[:, 3]))) / 1e-4
        assert max(result.velocity_constraint_drift) < 1e-8
    assert growth[1.1] < 50
    assert growth[0.9] > 1000
