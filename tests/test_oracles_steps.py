"""The step-by-step transcript (``derive --steps``), row by row, against derivations by hand.

Seven small systems are derived on paper in the comments below: a rod with a bob (a pendulum of
two bodies, one of them rigid and planar), a mass on a spring in a frame that shakes (with its
own time name, damping and a driving force), the same oscillator written with ``kinetic``, a
charge in a changing magnetic field (two coordinates, a potential of the velocities and time,
a definition), a particle with one holonomic and one velocity constraint, a pendulum of one 3-D
body, and two systems left in mass-matrix form (a coupled one, a chain of ten).

Every row's value is compared *by value* at fixed points with the hand result; the steps'
order, keys, titles and coordinates, every row's three labels (Unicode, LaTeX, JSON name) and
the symbols printed first are compared with hand-written lists; the notes, the JSON layout
(keys, nesting, values that read back) and the printed forms of a one-coordinate transcript in
text, Markdown and LaTeX with hand-written expected lines (each checked against the
derivation in the comment above it).
"""

from __future__ import annotations

import functools
import json
import random

import pytest
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import parse_system
from lagrange_cli.render import Section, to_json_dict
from lagrange_cli.steps import Label, Row, Step, render_steps, steps_json, transcript

pytestmark = pytest.mark.core

# -- the systems ------------------------------------------------------------------------------

#: A uniform rod (mass M, length l, pivot at one end) with a bob m at its free end.
#:   bob: r = l (sin θ, −cos θ), v = l θ̇ (cos θ, sin θ), T_bob = m l² θ̇²/2
#:   rod: r = l/2 (sin θ, −cos θ), v = l θ̇/2 (cos θ, sin θ), φ = θ, ω = θ̇,
#:        T_rod = M (l/2)² θ̇²/2 + (M l²/12) θ̇²/2 = M l² θ̇²/6
#:   U = −(M/2 + m) g l cos θ
#:   ∂L/∂θ = −(M/2 + m) g l sin θ,  ∂L/∂θ̇ = (M/3 + m) l² θ̇,  d/dt ∂L/∂θ̇ = (M/3 + m) l² θ̈
#:   θ̈ = −(M/2 + m) g sin θ / ((M/3 + m) l)
PENDULUM = """
name: rod_and_bob
title: Rod with a bob
description: A uniform rod of mass M and length l, a bob of mass m at its end.
coordinates: [theta]
parameters: [M, m, l, g]
particles:
  bob: {mass: m, position: [l*sin(theta), -l*cos(theta)]}
rigid_bodies:
  rod: {mass: M, position: [l*sin(theta)/2, -l*cos(theta)/2], inertia: M*l**2/12, angle: theta}
potential: -(M/2 + m)*g*l*cos(theta)
"""

#: A mass m on a spring k whose anchor shakes as a cos(w τ) (time named τ); x is measured from
#: the anchor, the damping c acts on ẋ, and a force F0 cos(W τ) drives it.
#:   r = a cos(w τ) + x,  v = ẋ − a w sin(w τ),  T = m v²/2,  U = k x²/2,  R = c ẋ²/2
#:   ∂L/∂x = −k x,  ∂L/∂ẋ = m (ẋ − a w sin(w τ)),  d/dτ ∂L/∂ẋ = m (ẍ − a w² cos(w τ))
#:   ∂R/∂ẋ = c ẋ,  Q_x = F0 cos(W τ)
#:   residual m ẍ − m a w² cos(w τ) + k x + c ẋ − F0 cos(W τ)
#:   ẍ = a w² cos(w τ) − (k x + c ẋ − F0 cos(W τ))/m
FRAME = """
name: shaken_spring
coordinates: [x]
time: tau
parameters: [m, k, a, w, c, F0, W]
particles:
  mass: {mass: m, position: [x + a*cos(w*tau)]}
potential: k*x**2/2
dissipation: c*x_dot**2/2
forces: {x: F0*cos(W*tau)}
"""

#: The same shaken oscillator with its kinetic energy given whole (no bodies):
#:   T = m (ẋ − a w sin(w t))²/2, U = k x²/2, ẍ = a w² cos(w t) − k x/m
SHAKEN = """
coordinates: [x]
parameters: [m, a, w, k]
kinetic: m*(x_dot - a*w*sin(w*t))**2/2
potential: k*x**2/2
"""

#: A charge q in B(t) = B0 + B1 sin(w t) along z, U = −q v·A with A = B/2 (−y, x, 0):
#:   U = −q B (x ẏ − y ẋ)/2,  B' = B1 w cos(w t)
#:   ∂L/∂x = q B ẏ/2,   ∂L/∂ẋ = m ẋ − q B y/2,  d/dt ∂L/∂ẋ = m ẍ − q (B' y + B ẏ)/2
#:   ∂L/∂y = −q B ẋ/2,  ∂L/∂ẏ = m ẏ + q B x/2,  d/dt ∂L/∂ẏ = m ÿ + q (B' x + B ẋ)/2
#:   ẍ = q (B ẏ + B' y/2)/m,  ÿ = −q (B ẋ + B' x/2)/m   (the Lorentz force with E = −∂A/∂t)
CHARGE = """
coordinates: [x, y]
parameters: [m, q, B0, B1, w]
definitions:
  B: B0 + B1*sin(w*t)
particles:
  charge: {mass: m, position: [x, y]}
potential: -q*B*(x*y_dot - y*x_dot)/2
"""

#: A free particle held by f1 = z − 2x = 0 (multiplier λ1) and g1 = ẏ − 3ẋ = 0 (λ2):
#:   ∂f1/∂x = −2, ∂f1/∂z = 1, ∂g1/∂ẋ = −3, ∂g1/∂ẏ = 1 (the other rates 0), so
#:   x: m ẍ + 2 λ1 + 3 λ2,  y: m ÿ − λ2,  z: m z̈ + m g − λ1.
#:   With z̈ = 2ẍ, ÿ = 3ẍ: λ2 = 3 m ẍ, λ1 = 2 m ẍ + m g, so 14 m ẍ + 2 m g = 0:
#:   ẍ = −g/7, ÿ = −3g/7, z̈ = −2g/7.
#:   Unsolved: M = m·1, F = (0, 0, −m g) (M q̈ = F + Aᵀ λ).
MIXED = """
coordinates: [x, y, z]
parameters: [m, g]
particles:
  p: {mass: m, position: [x, y, z]}
potential: m*g*z
constraints: [z - 2*x]
velocity_constraints: [y_dot - 3*x_dot]
"""

#: A 3-D body turning about the x axis by θ (XYZ angles θ, 0, 0), its centre a distance l from
#: the pivot: R = R_x(θ) = [[1, 0, 0], [0, cos θ, −sin θ], [0, sin θ, cos θ]]; in body axes
#: ω = (θ̇, 0, 0); v = l θ̇ (0, cos θ, sin θ); T = (M l² + I1) θ̇²/2.
ROD3D = """
coordinates: [theta]
parameters: [M, l, g, I1, I2, I3]
rigid_bodies:
  rod:
    mass: M
    position: [0, l*sin(theta), -l*cos(theta)]
    orientation: {sequence: XYZ, angles: [theta, 0, 0]}
    inertia: [I1, I2, I3]
potential: -M*g*l*cos(theta)
"""

#: Two masses m at x + y and at y: T = m (ẋ + ẏ)²/2 + m ẏ²/2, so M = [[m, m], [m, 2m]];
#: U = k (x² + y²)/2, F = (−k x, −k y). Each equation holds both accelerations:
#:   x: m (ẍ + ÿ) + k x,  y: m (ẍ + 2ÿ) + k y.
COUPLED = """
coordinates: [x, y]
parameters: [m, k]
particles:
  a: {mass: m, position: [x + y]}
  b: {mass: m, position: [y]}
potential: k*x**2/2 + k*y**2/2
"""

#: Ten free masses on springs to their rest points: M = m·1, F_i = −k x_i.
CHAIN = "\n".join(
    [
        "coordinates: [" + ", ".join(f"x{i}" for i in range(1, 11)) + "]",
        "parameters: [m, k]",
        "particles:",
        *(f"  p{i}: {{mass: m, position: [x{i}]}}" for i in range(1, 11)),
        "potential: " + " + ".join(f"k*x{i}**2/2" for i in range(1, 11)),
    ]
)

#: One holonomic constraint alone (s − R φ = 0, multiplier λ1), no velocity constraint.
HOLONOMIC = """
coordinates: [s, phi]
parameters: [m, R, g]
particles:
  c: {mass: m, position: [s]}
potential: -m*g*s
constraints: [s - R*phi]
"""

SYSTEMS = {
    "pendulum": PENDULUM,
    "frame": FRAME,
    "shaken": SHAKEN,
    "charge": CHARGE,
    "mixed": MIXED,
    "rod3d": ROD3D,
    "coupled": COUPLED,
    "chain": CHAIN,
    "holonomic": HOLONOMIC,
}


@functools.cache
def derivation(name: str, solve: str = "auto") -> Derivation:
    return derive(parse_system(SYSTEMS[name]), solve=solve)


@functools.cache
def steps_of(name: str, solve: str = "auto") -> tuple[Step, ...]:
    return transcript(derivation(name, solve))


# -- symbols (compared by name: the values below do not depend on assumptions) -----------------
M, m, ell, g, k, a, w, c, F0, W = sp.symbols("M m l g k a w c F0 W")  # ell is l
q, B0, B1, I1 = sp.symbols("q B0 B1 I1")
t, tau = sp.symbols("t tau")
theta, theta_dot, theta_ddot = sp.symbols("theta theta_dot theta_ddot")
x, x_dot, x_ddot = sp.symbols("x x_dot x_ddot")
y, y_dot, y_ddot = sp.symbols("y y_dot y_ddot")
z, z_dot, z_ddot = sp.symbols("z z_dot z_ddot")
lambda_1, lambda_2 = sp.symbols("lambda_1 lambda_2")

EQUATION = "an equation expr = 0"  # marks a row whose left side is an expression


def at(expr: object, seed: int) -> sp.Float:
    """``expr`` at a point fixed by ``seed``: every symbol named ``s`` gets the same value."""
    e = sp.sympify(expr)
    point = {}
    for s in e.free_symbols:
        rng = random.Random(f"{seed}:{s.name}")
        point[s] = sp.Rational(rng.randint(3, 40), rng.randint(7, 23))
    return sp.N(e.xreplace(point), 30)


def by_name(expr: sp.Expr, values: dict[str, object]) -> sp.Expr:
    """``expr`` with the symbols of the given names replaced."""
    return expr.xreplace({s: values[s.name] for s in expr.free_symbols if s.name in values})


def same(ours: object, ref: object) -> bool:
    """Equal at three points (to 20 digits): the value, not the printed form, is compared."""
    for seed in range(3):
        u, v = at(ours, seed), at(ref, seed)
        if abs(u - v) > sp.Float("1e-20") * (1 + abs(v)):
            return False
    return True


def names(value: object) -> list[str]:
    """The names of a tuple of symbols (our symbols carry assumptions, the test's do not)."""
    assert isinstance(value, tuple)
    return [str(v) for v in value]


def step(steps: tuple[Step, ...], key: str) -> Step:
    (found,) = [s for s in steps if s.key == key]
    return found


def rows_by_key(s: Step) -> dict[str, Row]:
    return {r.lhs.key: r for r in s.rows if isinstance(r.lhs, Label)}


def labels(s: Step) -> list[object]:
    return [
        (r.lhs.text, r.lhs.latex, r.lhs.key) if isinstance(r.lhs, Label) else EQUATION
        for r in s.rows
    ]


def check_values(s: Step, expected: dict[str, object]) -> None:
    """Every named row of ``s`` against ``expected`` (tuples entry by entry)."""
    rows = rows_by_key(s)
    assert set(rows) == set(expected)
    for key, ref in expected.items():
        value = rows[key].value
        if isinstance(ref, tuple):
            assert isinstance(value, tuple) and len(value) == len(ref), key
            assert all(same(u, v) for u, v in zip(value, ref, strict=True)), key
        else:
            assert isinstance(value, sp.Basic), key
            assert same(value, ref), (key, value, ref)


def el_latex(q: str, qd: str, time: str = "t") -> str:
    """d/dt ∂L/∂q̇ − ∂L/∂q in LaTeX."""
    return (
        f"\\frac{{d}}{{d{time}}} \\frac{{\\partial L}}{{\\partial {qd}}}"
        f" - \\frac{{\\partial L}}{{\\partial {q}}}"
    )


def partial_labels(q: str, qd: str, q_tex: str, qd_tex: str, time: str = "t") -> list[object]:
    """The first three rows of an Euler–Lagrange step: ∂L/∂q, ∂L/∂q̇, d/dt ∂L/∂q̇."""
    from lagrange_cli.render import unicode_name

    uq, uqd, ut = unicode_name(q), unicode_name(qd), unicode_name(time)
    t_tex = "\\tau" if time == "tau" else time
    return [
        (f"∂L/∂{uq}", f"\\frac{{\\partial L}}{{\\partial {q_tex}}}", f"dL/d{q}"),
        (f"∂L/∂{uqd}", f"\\frac{{\\partial L}}{{\\partial {qd_tex}}}", f"dL/d{qd}"),
        (
            f"d/d{ut} ∂L/∂{uqd}",
            f"\\frac{{d}}{{d{t_tex}}} \\frac{{\\partial L}}{{\\partial {qd_tex}}}",
            f"d/d{time} dL/d{qd}",
        ),
    ]


# -- the pendulum: every step, label and value -------------------------------------------------
def test_pendulum_steps_in_order_with_their_titles() -> None:
    steps = steps_of("pendulum")
    assert [(s.key, s.title, s.coordinate) for s in steps] == [
        ("coordinates", "Coordinates and their velocities", None),
        ("positions", "Positions and velocities", None),
        ("body_kinetic", "Kinetic energy of each body", None),
        ("lagrangian", "Kinetic energy, potential energy, Lagrangian", None),
        ("euler_lagrange_theta", "Euler–Lagrange equation for θ", "theta"),
        ("accelerations", "Accelerations", None),
    ]
    assert all(s.note == "" and s.latex_note == "" for s in steps)


def test_pendulum_labels_in_every_notation() -> None:
    steps = steps_of("pendulum")
    assert labels(step(steps, "coordinates")) == [("q", "q", "q"), ("q̇", "\\dot{q}", "q_dot")]
    assert labels(step(steps, "positions")) == [
        ("r_bob", "\\mathbf{r}_{\\mathrm{bob}}", "r_bob"),
        ("v_bob", "\\mathbf{v}_{\\mathrm{bob}}", "v_bob"),
        ("r_rod", "\\mathbf{r}_{\\mathrm{rod}}", "r_rod"),
        ("v_rod", "\\mathbf{v}_{\\mathrm{rod}}", "v_rod"),
        ("φ_rod", "\\varphi_{\\mathrm{rod}}", "angle_rod"),
        ("ω_rod", "\\omega_{\\mathrm{rod}}", "omega_rod"),
    ]
    assert labels(step(steps, "body_kinetic")) == [
        ("T_bob", "T_{\\mathrm{bob}}", "T_bob"),
        ("T_rod", "T_{\\mathrm{rod}}", "T_rod"),
    ]
    assert labels(step(steps, "lagrangian")) == [
        ("T", "T", "T"),
        ("U", "U", "U"),
        ("L = T − U", "L = T - U", "L"),
    ]
    el = step(steps, "euler_lagrange_theta")
    assert labels(el) == [
        *partial_labels("theta", "theta_dot", "\\theta", "\\dot{\\theta}"),
        ("d/dt ∂L/∂θ̇ − ∂L/∂θ", el_latex("\\theta", "\\dot{\\theta}"), "euler_lagrange"),
        EQUATION,
    ]
    assert labels(step(steps, "accelerations")) == [("θ̈", "\\ddot{\\theta}", "theta_ddot")]


def test_pendulum_values_against_the_hand_derivation() -> None:
    steps = steps_of("pendulum")
    assert names(rows_by_key(step(steps, "coordinates"))["q"].value) == ["theta"]
    assert names(rows_by_key(step(steps, "coordinates"))["q_dot"].value) == ["theta_dot"]
    s, co = sp.sin(theta), sp.cos(theta)
    check_values(
        step(steps, "positions"),
        {
            "r_bob": (ell * s, -ell * co),
            "v_bob": (ell * theta_dot * co, ell * theta_dot * s),
            "r_rod": (ell * s / 2, -ell * co / 2),
            "v_rod": (ell * theta_dot * co / 2, ell * theta_dot * s / 2),
            "angle_rod": theta,
            "omega_rod": theta_dot,
        },
    )
    T_bob, T_rod = m * ell**2 * theta_dot**2 / 2, M * ell**2 * theta_dot**2 / 6
    check_values(step(steps, "body_kinetic"), {"T_bob": T_bob, "T_rod": T_rod})
    U = -(M / 2 + m) * g * ell * co
    check_values(step(steps, "lagrangian"), {"T": T_bob + T_rod, "U": U, "L": T_bob + T_rod - U})
    el = step(steps, "euler_lagrange_theta")
    residual = (M / 3 + m) * ell**2 * theta_ddot + (M / 2 + m) * g * ell * s
    check_values(
        el,
        {
            "dL/dtheta": -(M / 2 + m) * g * ell * s,
            "dL/dtheta_dot": (M / 3 + m) * ell**2 * theta_dot,
            "d/dt dL/dtheta_dot": (M / 3 + m) * ell**2 * theta_ddot,
            "euler_lagrange": residual,
        },
    )
    accel = -(M / 2 + m) * g * s / ((M / 3 + m) * ell)
    check_values(step(steps, "accelerations"), {"theta_ddot": accel})
    # the equation row is the derivation's equation, which the hand acceleration satisfies
    (equation,) = [r for r in el.rows if not isinstance(r.lhs, Label)]
    assert equation.lhs == derivation("pendulum").equations[0] and equation.value == 0
    assert same(by_name(equation.lhs, {"theta_ddot": accel}), 0)
    assert not same(equation.lhs, 0)


def test_accelerations_and_their_own_coordinate_are_printed_first() -> None:
    # d/dt ∂L/∂q̇ leads with the accelerations; the Euler–Lagrange residual and the equation
    # with this coordinate's acceleration, then the others', then the multipliers
    el = step(steps_of("pendulum"), "euler_lagrange_theta")
    assert [names(r.leading) for r in el.rows] == [[], [], ["theta_ddot"]] + [["theta_ddot"]] * 2
    el_y = step(steps_of("coupled", "never"), "euler_lagrange_y")
    assert [names(r.leading) for r in el_y.rows] == [
        [],
        [],
        ["x_ddot", "y_ddot"],
        ["y_ddot", "x_ddot"],
        ["y_ddot", "x_ddot"],
    ]
    mixed = steps_of("mixed")
    el_x, el_z = step(mixed, "euler_lagrange_x"), step(mixed, "euler_lagrange_z")
    assert names(el_x.rows[-1].leading) == ["x_ddot", "y_ddot", "z_ddot", "lambda_1", "lambda_2"]
    assert names(el_z.rows[-2].leading) == ["z_ddot", "x_ddot", "y_ddot", "lambda_1", "lambda_2"]
    for s in mixed:
        if not s.key.startswith("euler_lagrange"):
            assert all(r.leading == () for r in s.rows), s.key


# -- the shaken spring: its own time name, damping and a force ---------------------------------
def test_moving_frame_labels_name_the_time_and_every_term() -> None:
    steps = steps_of("frame")
    assert [s.key for s in steps] == [
        "coordinates",
        "positions",
        "body_kinetic",
        "lagrangian",
        "euler_lagrange_x",
        "accelerations",
    ]
    assert labels(step(steps, "lagrangian"))[-1] == ("R", "R", "R")
    el = step(steps, "euler_lagrange_x")
    el_tex = el_latex("x", "\\dot{x}", "\\tau")
    assert labels(el) == [
        *partial_labels("x", "x_dot", "x", "\\dot{x}", time="tau"),
        ("∂R/∂ẋ", "\\frac{\\partial R}{\\partial \\dot{x}}", "dR/dx_dot"),
        ("Q_x", "Q_{x}", "Q_x"),
        (
            "d/dτ ∂L/∂ẋ − ∂L/∂x + ∂R/∂ẋ − Q_x",
            el_tex + " + \\frac{\\partial R}{\\partial \\dot{x}} - Q_{x}",
            "euler_lagrange",
        ),
        EQUATION,
    ]


def test_moving_frame_values_against_the_hand_derivation() -> None:
    steps = steps_of("frame")
    v = x_dot - a * w * sp.sin(w * tau)
    check_values(step(steps, "positions"), {"r_mass": (x + a * sp.cos(w * tau),), "v_mass": (v,)})
    check_values(step(steps, "body_kinetic"), {"T_mass": m * v**2 / 2})
    check_values(
        step(steps, "lagrangian"),
        {
            "T": m * v**2 / 2,
            "U": k * x**2 / 2,
            "L": m * v**2 / 2 - k * x**2 / 2,
            "R": c * x_dot**2 / 2,
        },
    )
    drive = F0 * sp.cos(W * tau)
    residual = m * x_ddot - m * a * w**2 * sp.cos(w * tau) + k * x + c * x_dot - drive
    check_values(
        step(steps, "euler_lagrange_x"),
        {
            "dL/dx": -k * x,
            "dL/dx_dot": m * v,
            "d/dtau dL/dx_dot": m * (x_ddot - a * w**2 * sp.cos(w * tau)),
            "dR/dx_dot": c * x_dot,
            "Q_x": drive,
            "euler_lagrange": residual,
        },
    )
    accel = a * w**2 * sp.cos(w * tau) - (k * x + c * x_dot - drive) / m
    check_values(step(steps, "accelerations"), {"x_ddot": accel})


def test_kinetic_energy_given_whole_is_its_own_row() -> None:
    steps = steps_of("shaken")
    # no bodies: no positions, and T_extra is the only kinetic energy
    assert [s.key for s in steps] == [
        "coordinates",
        "body_kinetic",
        "lagrangian",
        "euler_lagrange_x",
        "accelerations",
    ]
    T = m * (x_dot - a * w * sp.sin(w * t)) ** 2 / 2
    assert labels(step(steps, "body_kinetic")) == [("T_extra", "T_{\\mathrm{extra}}", "T_extra")]
    check_values(step(steps, "body_kinetic"), {"T_extra": T})
    check_values(step(steps, "lagrangian"), {"T": T, "U": k * x**2 / 2, "L": T - k * x**2 / 2})
    check_values(step(steps, "accelerations"), {"x_ddot": a * w**2 * sp.cos(w * t) - k * x / m})


# -- the charge: two coordinates, a velocity-dependent potential, a definition -----------------
def test_charge_steps_and_definitions() -> None:
    steps = steps_of("charge")
    assert [(s.key, s.title, s.coordinate) for s in steps] == [
        ("coordinates", "Coordinates and their velocities", None),
        ("definitions", "Definitions", None),
        ("positions", "Positions and velocities", None),
        ("body_kinetic", "Kinetic energy of each body", None),
        ("lagrangian", "Kinetic energy, potential energy, Lagrangian", None),
        ("euler_lagrange_x", "Euler–Lagrange equation for x", "x"),
        ("euler_lagrange_y", "Euler–Lagrange equation for y", "y"),
        ("accelerations", "Accelerations", None),
    ]
    definitions = step(steps, "definitions")
    assert labels(definitions) == [("B", "B", "B")]
    check_values(definitions, {"B": B0 + B1 * sp.sin(w * t)})
    assert names(rows_by_key(step(steps, "coordinates"))["q"].value) == ["x", "y"]
    assert names(rows_by_key(step(steps, "coordinates"))["q_dot"].value) == ["x_dot", "y_dot"]
    assert labels(step(steps, "accelerations")) == [
        ("ẍ", "\\ddot{x}", "x_ddot"),
        ("ÿ", "\\ddot{y}", "y_ddot"),
    ]


def test_charge_values_against_the_hand_derivation() -> None:
    steps = steps_of("charge")
    B = B0 + B1 * sp.sin(w * t)
    dB = B1 * w * sp.cos(w * t)
    T = m * (x_dot**2 + y_dot**2) / 2
    U = -q * B * (x * y_dot - y * x_dot) / 2
    check_values(step(steps, "positions"), {"r_charge": (x, y), "v_charge": (x_dot, y_dot)})
    check_values(step(steps, "lagrangian"), {"T": T, "U": U, "L": T - U})
    check_values(
        step(steps, "euler_lagrange_x"),
        {
            "dL/dx": q * B * y_dot / 2,
            "dL/dx_dot": m * x_dot - q * B * y / 2,
            "d/dt dL/dx_dot": m * x_ddot - q * (dB * y + B * y_dot) / 2,
            "euler_lagrange": m * x_ddot - q * B * y_dot - q * dB * y / 2,
        },
    )
    check_values(
        step(steps, "euler_lagrange_y"),
        {
            "dL/dy": -q * B * x_dot / 2,
            "dL/dy_dot": m * y_dot + q * B * x / 2,
            "d/dt dL/dy_dot": m * y_ddot + q * (dB * x + B * x_dot) / 2,
            "euler_lagrange": m * y_ddot + q * B * x_dot + q * dB * x / 2,
        },
    )
    check_values(
        step(steps, "accelerations"),
        {"x_ddot": q * (B * y_dot + dB * y / 2) / m, "y_ddot": -q * (B * x_dot + dB * x / 2) / m},
    )
    d = derivation("charge")
    for i, key in enumerate(["euler_lagrange_x", "euler_lagrange_y"]):
        (equation,) = [r for r in step(steps, key).rows if not isinstance(r.lhs, Label)]
        assert equation.lhs == d.equations[i]


# -- constraints: holonomic and velocity ones, with their multipliers --------------------------
def test_constraints_are_rows_and_their_multipliers_are_in_the_title() -> None:
    steps = steps_of("mixed")
    energies = step(steps, "lagrangian")
    assert energies.title == (
        "Kinetic energy, potential energy, Lagrangian; constraints, with multipliers λ₁;"
        " velocity constraints g_k = 0, with multipliers λ₂"
    )
    assert labels(energies) == [
        ("T", "T", "T"),
        ("U", "U", "U"),
        ("L = T − U", "L = T - U", "L"),
        EQUATION,
        EQUATION,
    ]
    f, g1 = energies.rows[3], energies.rows[4]
    assert same(f.lhs, z - 2 * x) and f.value == 0
    assert same(g1.lhs, y_dot - 3 * x_dot) and g1.value == 0
    T = m * (x_dot**2 + y_dot**2 + z_dot**2) / 2
    check_values(energies, {"T": T, "U": m * g * z, "L": T - m * g * z})


def test_multiplier_terms_of_each_equation() -> None:
    steps = steps_of("mixed")
    term = {
        "x": " − λ₁·∂f1/∂x − λ₂·∂g1/∂ẋ",
        "y": " − λ₂·∂g1/∂ẏ",  # ∂f1/∂y = 0: no λ1 term
        "z": " − λ₁·∂f1/∂z",  # ∂g1/∂ż = 0: no λ2 term
    }
    term_tex = {
        "x": " - \\lambda_{1} \\frac{\\partial f_{1}}{\\partial x}"
        " - \\lambda_{2} \\frac{\\partial g_{1}}{\\partial \\dot{x}}",
        "y": " - \\lambda_{2} \\frac{\\partial g_{1}}{\\partial \\dot{y}}",
        "z": " - \\lambda_{1} \\frac{\\partial f_{1}}{\\partial z}",
    }
    residual = {
        "x": m * x_ddot + 2 * lambda_1 + 3 * lambda_2,
        "y": m * y_ddot - lambda_2,
        "z": m * z_ddot + m * g - lambda_1,
    }
    for name in "xyz":
        qd = f"{name}_dot"
        el = step(steps, f"euler_lagrange_{name}")
        dot = {"x": "ẋ", "y": "ẏ", "z": "ż"}[name]
        assert labels(el)[3:] == [
            (
                f"d/dt ∂L/∂{dot} − ∂L/∂{name}" + term[name],
                el_latex(name, f"\\dot{{{name}}}") + term_tex[name],
                "euler_lagrange",
            ),
            EQUATION,
        ]
        rows = rows_by_key(el)
        assert same(rows["euler_lagrange"].value, residual[name]), name
        assert same(rows[f"dL/d{qd}"].value, m * sp.Symbol(qd))
    accelerations = step(steps, "accelerations")
    check_values(accelerations, {"x_ddot": -g / 7, "y_ddot": -3 * g / 7, "z_ddot": -2 * g / 7})
    assert accelerations.note == "the multipliers eliminated with the constraints"
    assert accelerations.latex_note == ""


def test_a_constraint_alone_names_only_its_own_multiplier() -> None:
    steps = steps_of("holonomic")
    title = step(steps, "lagrangian").title
    assert title == "Kinetic energy, potential energy, Lagrangian; constraints, with multipliers λ₁"


# -- a 3-D body ---------------------------------------------------------------------------------
def test_a_3d_body_has_its_rotation_and_body_axis_angular_velocity() -> None:
    steps = steps_of("rod3d")
    positions = step(steps, "positions")
    assert labels(positions) == [
        ("r_rod", "\\mathbf{r}_{\\mathrm{rod}}", "r_rod"),
        ("v_rod", "\\mathbf{v}_{\\mathrm{rod}}", "v_rod"),
        ("R_rod", "R_{\\mathrm{rod}}", "R_rod"),
        ("ω_rod", "\\boldsymbol{\\omega}_{\\mathrm{rod}}", "omega_rod"),
    ]
    assert positions.note == "ω of a 3-D body is in body axes, from ω̃ = RᵀṘ"
    assert positions.latex_note == (
        "$\\boldsymbol{\\omega}$ of a 3-D body is in body axes, from"
        " $\\tilde{\\omega} = R^{\\mathsf{T}} \\dot{R}$"
    )
    rows = rows_by_key(positions)
    s, co = sp.sin(theta), sp.cos(theta)
    rotation = sp.Matrix([[1, 0, 0], [0, co, -s], [0, s, co]])
    R = rows["R_rod"].value
    assert isinstance(R, sp.MatrixBase) and R.shape == (3, 3)
    assert all(same(R[i, j], rotation[i, j]) for i in range(3) for j in range(3))
    omega = rows["omega_rod"].value
    assert isinstance(omega, tuple)
    assert all(same(u, v) for u, v in zip(omega, (theta_dot, 0, 0), strict=True))
    check_values(step(steps, "body_kinetic"), {"T_rod": (M * ell**2 + I1) * theta_dot**2 / 2})


# -- the mass-matrix form -----------------------------------------------------------------------
def test_unsolved_system_lists_the_upper_triangle_and_the_forcing() -> None:
    last = steps_of("coupled", "never")[-1]
    assert (last.key, last.title) == ("mass_matrix", "Mass-matrix form")
    assert labels(last) == [
        ("M11", "M_{11}", "M11"),
        ("M12", "M_{12}", "M12"),
        ("M22", "M_{22}", "M22"),
        ("F1", "F_{1}", "F1"),
        ("F2", "F_{2}", "F2"),
    ]
    check_values(last, {"M11": m, "M12": m, "M22": 2 * m, "F1": -k * x, "F2": -k * y})
    assert last.note == "accelerations not solved (not requested): M·q̈ = F"
    assert last.latex_note == "accelerations not solved (not requested): $M \\ddot{q} = F$"
    el_x = step(steps_of("coupled", "never"), "euler_lagrange_x")
    check_values(
        el_x,
        {
            "dL/dx": -k * x,
            "dL/dx_dot": m * (x_dot + y_dot),
            "d/dt dL/dx_dot": m * (x_ddot + y_ddot),
            "euler_lagrange": m * (x_ddot + y_ddot) + k * x,
        },
    )


def test_unsolved_system_with_multipliers_says_so_and_skips_zero_entries() -> None:
    last = steps_of("mixed", "never")[-1]
    assert labels(last) == [
        ("M11", "M_{11}", "M11"),
        ("M22", "M_{22}", "M22"),
        ("M33", "M_{33}", "M33"),
        ("F1", "F_{1}", "F1"),
        ("F2", "F_{2}", "F2"),
        ("F3", "F_{3}", "F3"),
    ]
    check_values(last, {"M11": m, "M22": m, "M33": m, "F1": 0, "F2": 0, "F3": -m * g})
    assert last.note == "accelerations not solved (not requested): M·q̈ = F + Aᵀ·λ"
    assert last.latex_note == (
        "accelerations not solved (not requested): $M \\ddot{q} = F + A^{\\mathsf{T}} \\lambda$"
    )


def test_ten_coordinates_separate_the_indices_with_a_comma() -> None:
    last = steps_of("chain", "never")[-1]
    expected = [(f"M{i},{i}", f"M_{{{i},{i}}}", f"M{i},{i}") for i in range(1, 11)]
    expected += [(f"F{i}", f"F_{{{i}}}", f"F{i}") for i in range(1, 11)]
    assert labels(last) == expected
    rows = rows_by_key(last)
    for i in range(1, 11):
        assert same(rows[f"M{i},{i}"].value, m)
        assert same(rows[f"F{i}"].value, -k * sp.Symbol(f"x{i}"))


# -- JSON ---------------------------------------------------------------------------------------
def test_json_steps_have_exactly_their_keys() -> None:
    data = steps_json(steps_of("pendulum"))
    assert [s["step"] for s in data] == [1, 2, 3, 4, 5, 6]
    assert data[0] == {
        "step": 1,
        "key": "coordinates",
        "title": "Coordinates and their velocities",
        "coordinate": None,
        "rows": [
            {"name": "q", "value": ["theta"]},
            {"name": "q_dot", "value": ["theta_dot"]},
        ],
        "note": "",
    }
    el = data[4]
    assert list(el) == ["step", "key", "title", "coordinate", "rows", "note"]
    assert (el["key"], el["coordinate"]) == ("euler_lagrange_theta", "theta")
    assert [r["name"] for r in el["rows"]] == [
        "dL/dtheta",
        "dL/dtheta_dot",
        "d/dt dL/dtheta_dot",
        "euler_lagrange",
        None,
    ]
    assert all(list(r) == ["name", "value"] for s in data for r in s["rows"])
    # the values read back to the hand results: a scalar is a string, a vector a list
    names = {str(s): s for s in (M, m, ell, g, theta, theta_dot, theta_ddot)}
    (dq, _, dt, _, eq) = [r["value"] for r in el["rows"]]
    assert same(parse_expr(dq, local_dict=names), -(M / 2 + m) * g * ell * sp.sin(theta))
    assert same(parse_expr(dt, local_dict=names), (M / 3 + m) * ell**2 * theta_ddot)
    assert parse_expr(eq, local_dict=names) == parse_expr(
        str(derivation("pendulum").equations[0]), local_dict=names
    )
    r_bob = data[1]["rows"][0]
    assert r_bob["name"] == "r_bob"
    assert [parse_expr(v, local_dict=names) for v in r_bob["value"]] == [
        ell * sp.sin(theta),
        -ell * sp.cos(theta),
    ]


def test_json_rotation_is_a_list_of_rows_and_notes_are_kept() -> None:
    data = steps_json(steps_of("rod3d"))
    positions = data[1]
    assert positions["note"] == "ω of a 3-D body is in body axes, from ω̃ = RᵀṘ"
    (R,) = [r["value"] for r in positions["rows"] if r["name"] == "R_rod"]
    names = {"theta": theta}
    back = sp.Matrix([[parse_expr(e, local_dict=names) for e in row] for row in R])
    s, co = sp.sin(theta), sp.cos(theta)
    assert back == sp.Matrix([[1, 0, 0], [0, co, -s], [0, s, co]])
    mixed = steps_json(steps_of("mixed"))
    assert mixed[-1]["note"] == "the multipliers eliminated with the constraints"
    constraint_rows = mixed[3]["rows"][3:]
    assert [r["name"] for r in constraint_rows] == [None, None]
    names = {str(s): s for s in (x, y, z, x_dot, y_dot)}
    values = [parse_expr(r["value"], local_dict=names) for r in constraint_rows]
    assert sp.expand(values[0] - (z - 2 * x)) == 0
    assert sp.expand(values[1] - (y_dot - 3 * x_dot)) == 0


def test_render_json_is_the_derivations_json_with_the_steps_added() -> None:
    d = derivation("pendulum")
    extra = Section("Extra", json={"extra_key": [1, 2]})
    data = json.loads(render_steps(d, "json", sections=(extra,)))
    plain = json.loads(json.dumps(to_json_dict(d)))
    assert set(data) == set(plain) | {"steps", "extra_key"}
    assert {key: data[key] for key in plain} == plain
    assert data["extra_key"] == [1, 2]
    assert data["steps"] == json.loads(json.dumps(steps_json(transcript(d))))


def test_no_section_may_take_the_steps_key() -> None:
    taken = Section("Other", json={"steps": []})
    with pytest.raises(
        ValueError, match=r"^section 'Steps' would overwrite JSON keys \['steps'\]$"
    ):
        render_steps(derivation("pendulum"), "json", sections=(taken,))


# -- the printed forms ----------------------------------------------------------------------------
#: The pendulum's transcript in text, each row the hand derivation above in the printer's order
#: (numbers and parameters first, then coordinates, velocities; accelerations leading).
PENDULUM_TEXT = """\
rod_and_bob — Rod with a bob
Derivation, step by step

1. Coordinates and their velocities
  q = (θ)
  q̇ = (θ̇)

2. Positions and velocities
  r_bob = (l·sin(θ), −l·cos(θ))
  v_bob = (l·θ̇·cos(θ), l·θ̇·sin(θ))
  r_rod = (l·sin(θ)/2, −l·cos(θ)/2)
  v_rod = (l·θ̇·cos(θ)/2, l·θ̇·sin(θ)/2)
  φ_rod = θ
  ω_rod = θ̇

3. Kinetic energy of each body
  T_bob = m·l²·θ̇²/2
  T_rod = M·l²·θ̇²/6

4. Kinetic energy, potential energy, Lagrangian
  T = M·l²·θ̇²/6 + m·l²·θ̇²/2
  U = (−M/2 − m)·g·l·cos(θ)
  L = T − U = l·((M + 3·m)·l·θ̇² + 3·(M + 2·m)·g·cos(θ))/6

5. Euler–Lagrange equation for θ
  ∂L/∂θ = −(M + 2·m)·g·l·sin(θ)/2
  ∂L/∂θ̇ = (M + 3·m)·l²·θ̇/3
  d/dt ∂L/∂θ̇ = (M + 3·m)·l²·θ̈/3
  d/dt ∂L/∂θ̇ − ∂L/∂θ = l·(3·(M + 2·m)·g·sin(θ) + 2·(M + 3·m)·l·θ̈)/6
  2·(M + 3·m)·l·θ̈ + 3·(M + 2·m)·g·sin(θ) = 0

6. Accelerations
  θ̈ = −3·(M + 2·m)·g·sin(θ)/(2·(M + 3·m)·l)
"""


def test_text_transcript_of_the_pendulum() -> None:
    assert render_steps(derivation("pendulum"), "text") == PENDULUM_TEXT


def test_text_knows_the_coordinates_and_the_time() -> None:
    # x is a coordinate (after the parameter a) and τ the time (after the parameter w)
    lines = render_steps(derivation("frame"), "text", steps=steps_of("frame")).splitlines()
    assert lines[:2] == ["shaken_spring", "Derivation, step by step"]
    assert "  r_mass = (a·cos(w·τ) + x)" in lines
    assert "  ∂R/∂ẋ = c·ẋ" in lines
    assert "  Q_x = F₀·cos(W·τ)" in lines


def test_a_coordinate_stands_after_the_parameters_of_its_product() -> None:
    # U = m w² u²/2: ∂L/∂u = −m w² u. Known as the coordinate, u goes last; taken for a
    # parameter it would sort by name, before w.
    d = derive(
        parse_system(
            "coordinates: [u]\nparameters: [m, w]\nparticles:\n  p: {mass: m, position: [u]}\n"
            "potential: m*w**2*u**2/2\n"
        )
    )
    assert "  ∂L/∂u = −m·w²·u" in render_steps(d, "text").splitlines()
    assert "- m w^{2} u" in render_steps(d, "latex")


def test_text_prints_the_own_acceleration_first() -> None:
    # the coupled masses, the equation for y: m (ẍ + 2ÿ) + k y, read with ÿ first
    text = render_steps(derivation("coupled", "never"), "text").splitlines()
    start = text.index("6. Euler–Lagrange equation for y")
    assert text[start + 4 : start + 6] == [
        "  d/dt ∂L/∂ẏ − ∂L/∂y = 2·m·ÿ + m·ẍ + k·y",
        "  2·m·ÿ + m·ẍ + k·y = 0",
    ]


def test_text_notes_follow_their_step() -> None:
    text = render_steps(derivation("mixed"), "text")
    assert text.endswith(
        "8. Accelerations\n  ẍ = −g/7\n  ÿ = −3·g/7\n  z̈ = −2·g/7\n"
        "  (the multipliers eliminated with the constraints)\n"
    )
    rod = render_steps(derivation("rod3d"), "text")
    assert "  ω_rod = (θ̇, 0, 0)\n  (ω of a 3-D body is in body axes, from ω̃ = RᵀṘ)\n" in rod


def test_text_wraps_to_a_width() -> None:
    # the shaken spring's Euler–Lagrange row is one line of 80 characters; at a width of 60 it
    # breaks before a top-level + or −, the continuation indented past the = sign
    d = derivation("frame")
    head = "  d/dτ ∂L/∂ẋ − ∂L/∂x + ∂R/∂ẋ − Q_x = "
    plain = render_steps(d, "text").splitlines()
    wrapped = render_steps(d, "text", width=60).splitlines()
    (row,) = [line for line in plain if line.startswith(head)]
    assert row == head + "m·ẍ + c·ẋ − F₀·cos(W·τ) − m·a·w²·cos(w·τ) + k·x"
    (start,) = [i for i, line in enumerate(wrapped) if line.startswith(head)]
    assert wrapped[start] == head + "m·ẍ + c·ẋ"
    assert wrapped[start + 1] == " " * (len(head) + 2) + "− F₀·cos(W·τ)"
    assert len(wrapped) > len(plain)


def test_markdown_transcript_of_the_pendulum() -> None:
    md = render_steps(derivation("pendulum"), "markdown").splitlines()
    assert md[:4] == [
        "# Rod with a bob: the derivation, step by step",
        "",
        "A uniform rod of mass M and length l, a bob of mass m at its end.",
        "",
    ]
    assert md[4] == "## 1. Coordinates and their velocities"
    assert "q &= (\\theta) \\\\" in md and "\\dot{q} &= (\\dot{\\theta})" in md
    assert "\\mathbf{r}_{\\mathrm{bob}} &= (l \\sin\\theta,\\ - l \\cos\\theta) \\\\" in md
    assert "\\varphi_{\\mathrm{rod}} &= \\theta \\\\" in md
    assert (
        "L = T - U &= \\frac{1}{6} l ((M + 3 m) l \\dot{\\theta}^{2} + 3 (M + 2 m) g \\cos\\theta)"
    ) in md
    # a step of one row is a display of its own too (the steps are subsections)
    assert md[-7:] == [
        "## 6. Accelerations",
        "",
        "$$",
        "\\begin{aligned}",
        "\\ddot{\\theta} &= - \\frac{3 (M + 2 m) g \\sin\\theta}{2 (M + 3 m) l}",
        "\\end{aligned}",
        "$$",
    ]


def test_latex_fragment_and_standalone_document() -> None:
    d = derivation("pendulum")
    fragment = render_steps(d, "latex")
    lines = fragment.splitlines()
    assert lines[:4] == [
        "% rod_and_bob: the derivation, step by step",
        "\\subsection*{\\raggedright 1. Coordinates and their velocities}",
        "\\begin{align*}",
        "  q &= (\\theta) \\\\",
    ]
    assert "\\subsection*{\\raggedright 5. Euler--Lagrange equation for $\\theta$}" in lines
    assert "  \\omega_{\\mathrm{rod}} &= \\dot{\\theta}" in lines
    assert "\\documentclass" not in fragment
    document = render_steps(d, "latex", standalone=True)
    assert document.startswith("\\documentclass{article}\n")
    assert (
        "\\section*{\\raggedright Rod with a bob: the derivation, step by step}\n"
        "\nA uniform rod of mass M and length l, a bob of mass m at its end.\n"
    ) in document
    assert document.endswith(fragment.split("\n", 1)[1] + "\\end{document}\n")


def test_latex_notes_use_their_own_latex() -> None:
    rod = render_steps(derivation("rod3d"), "latex")
    assert (
        "\\end{align*}\n($\\boldsymbol{\\omega}$ of a 3-D body is in body axes, from"
        " $\\tilde{\\omega} = R^{\\mathsf{T}} \\dot{R}$)\n\n\\subsection*{\\raggedright 3. "
    ) in rod
    mixed = render_steps(derivation("mixed"), "latex")
    assert mixed.endswith("\\end{align*}\n(the multipliers eliminated with the constraints)\n\n")
    unsolved = render_steps(derivation("mixed", "never"), "latex")
    assert unsolved.endswith(
        "\\end{align*}\n(accelerations not solved (not requested): $M \\ddot{q} = F"
        " + A^{\\mathsf{T}} \\lambda$)\n\n"
    )


def test_extra_sections_follow_the_steps_with_their_notes() -> None:
    d = derivation("pendulum")
    energy = Section("Energy", rows=((sp.Symbol("E"), m * g * ell),), text_notes=("conserved",))
    text = render_steps(d, "text", sections=(energy,))
    assert text == PENDULUM_TEXT + "\nEnergy\n  E = m·g·l\n  conserved\n"
    latex = render_steps(d, "latex", sections=(energy,))
    assert latex.endswith(
        "\\end{align*}\n\\subsection*{\\raggedright Energy}\n"
        "\\begin{align*}\n  E &= m g l\n\\end{align*}\nconserved\n\n"
    )


def test_unknown_format_is_refused() -> None:
    with pytest.raises(ValueError, match=r"^unknown format 'html'$"):
        render_steps(derivation("pendulum"), "html")
