"""The fast physics subset: small systems compared exactly with hand-derived references.

Mutation testing (docs/testing.md) runs this module against every mutant of the derivation core,
so it must be quick (a few seconds) and sharp: each test derives a handful of one- and
two-coordinate systems and compares *values* — the mass matrix, the forcing, the constraint rows,
T, U, L, the accelerations, the multipliers, the momenta, H, Hamilton's equations, the conserved
quantities — with references written out by hand below. Nothing here depends on how the code
lays an expression out, only on what it is equal to, so the tests stay valid when the layout or
the algorithms change.

Every reference is derived on paper in the comment above it (Goldstein's equations, the Lorentz
force, Cramer's rule on 2×2 systems); none comes from the code under test.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import pytest
import sympy as sp
from oracles import POLAR, N, sample

from lagrange_cli import rigid3d, trigpoly
from lagrange_cli.conserved import conserved_quantities
from lagrange_cli.hamiltonian import hamiltonian, momentum_symbol
from lagrange_cli.mechanics import (
    Derivation,
    derive,
    equations_of_motion,
    kinetic_energy,
)
from lagrange_cli.model import System, parse_system
from lagrange_cli.simplification import (
    LAYOUT_BUDGET,
    Budget,
    equation,
    expand,
    ops,
    quotient,
    readable,
    smallest,
    tidy,
    tidy_ratio,
)
from lagrange_cli.trigpoly import Ring, add_into

pytestmark = pytest.mark.core

# -- the systems ------------------------------------------------------------------------------

#: Explicit time in ``kinetic``: the lab velocity of the mass is x' − a w sin(w t).
SHAKEN = """
coordinates: [x]
parameters: [m, a, w, k]
kinetic: m*(x_dot - a*w*sin(w*t))**2/2
potential: k*x**2/2
"""

#: A generalized potential of velocities and time: U = −q v·A, A = B(t)/2 (−y, x, 0).
CHARGE = """
coordinates: [x, y]
parameters:
  m: 1
  q: {value: -1.5, positive: false}
  B0: 2
  B1: 0.5
  w: 3
definitions:
  B: B0 + B1*sin(w*t)
particles:
  charge: {mass: m, position: [x, y]}
potential: -q*B*(x*y_dot - y*x_dot)/2
"""

#: A pendulum whose pivot is shaken horizontally (a position with explicit time), with a torque
#: that depends on the velocity and on time, and viscous damping at the pivot.
DRIVEN_PENDULUM = """
coordinates: [theta]
parameters: [m, l, g, a, w, b, tau]
definitions:
  x: a*cos(w*t) + l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y
dissipation: b*theta_dot**2/2
forces: {theta: tau*cos(w*t)*theta_dot}
"""

#: A bead on a wire turning at omega (a moving constraint), with friction along the wire.
WIRE = """
coordinates: [x, y]
parameters: [m, omega, c]
definitions:
  slide: x_dot*cos(omega*t) + y_dot*sin(omega*t)
particles:
  bead: {mass: m, position: [x, y]}
dissipation: c*slide**2/2
constraints:
  - x*sin(omega*t) - y*cos(omega*t)
"""

#: Two masses coupled by springs (a full 2×2 problem, no trigonometry), one pulled by a force.
COUPLED = """
coordinates: [x1, x2]
parameters: [m1, m2, k1, k2, F]
particles:
  a: {mass: m1, position: [x1]}
  b: {mass: m2, position: [x2]}
potential: k1*x1**2/2 + k2*(x2 - x1)**2/2
forces: {x2: F}
"""

#: A point mass at the end of a massless rod on a cart (inertia coupling with cos θ).
CART_PENDULUM = """
coordinates: [s, theta]
parameters: [M, m, l, g]
particles:
  cart: {mass: M, position: [s, 0]}
  bob: {mass: m, position: ['s + l*sin(theta)', '-l*cos(theta)']}
potential: -m*g*l*cos(theta)
"""

#: A planar body (a rod turning about its centre) carrying a ring that slides along it, the
#: ring's mass lumped into the rod's moment of inertia I(r) = I0 + mu*r**2. The file format wants
#: constant inertias, so the test puts I(r) into the parsed system (the library accepts it).
VARIABLE_INERTIA = """
coordinates: [r, theta]
parameters: [M, I0, mu, k]
rigid_bodies:
  rod: {mass: M, position: [0, 0], inertia: I0, angle: theta}
kinetic: mu*r_dot**2/2
potential: k*r**2/2
"""

#: Two rods: the first one's inertia grows with time, I(t) = I0 (1 + t) (set in the test),
#: the second, on the same axle, has a constant one: (I(t) + J) θ'' = −I0 θ' − k θ.
GROWING_INERTIA = """
coordinates: [theta]
parameters: [I0, J, k]
rigid_bodies:
  growing: {mass: 1, position: [0, 0], inertia: I0, angle: theta}
  fixed: {mass: 1, position: [0, 0], inertia: J, angle: theta}
potential: k*theta**2/2
"""

#: A cart with no inertia in one coordinate: the mass matrix is singular.
SINGULAR = """
coordinates: [x, y]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*(x - y)**2/2
"""

#: A particle on a slope x = y cot α written with a fixed constraint (a Lagrange multiplier).
SLOPE = """
coordinates: [x, y]
parameters: [m, g, alpha]
particles:
  p: {mass: m, position: [x, y]}
potential: m*g*y
constraints:
  - x*sin(alpha) - y*cos(alpha)
"""

_CACHE: dict[tuple[str, str, bool], Derivation] = {}


def system(text: str) -> System:
    out = parse_system(text, "<core>")
    if text == VARIABLE_INERTIA:
        (rod,) = out.rigid_bodies
        mu, r = (next(p.symbol for p in out.parameters if p.name == "mu"), out.state.q[0])
        varying = dataclasses.replace(rod, inertia=rod.inertia + mu * r**2)
        out = dataclasses.replace(out, rigid_bodies=(varying,))
    if text == GROWING_INERTIA:
        growing, fixed = out.rigid_bodies
        varying = dataclasses.replace(growing, inertia=growing.inertia * (1 + out.state.time))
        out = dataclasses.replace(out, rigid_bodies=(varying, fixed))
    return out


def derived(text: str, solve: str = "auto", simplify: bool = True) -> Derivation:
    """The derivation of ``text`` (once per test process: the mutant runs in a fresh one)."""
    key = (text, solve, simplify)
    if key not in _CACHE:
        _CACHE[key] = derive(system(text), solve=solve, simplify=simplify)
    return _CACHE[key]


def same(ours: sp.Expr, ref: sp.Expr) -> bool:
    """``ours`` equals ``ref``: their values agree to 1e-15 at three points of all symbols
    (cheaper than a proof, and a wrong sign or factor is never that close)."""
    a, b = sp.sympify(ours), sp.sympify(ref)
    symbols = a.free_symbols | b.free_symbols
    for k in range(3):
        point = {s: sample(s, k) for s in symbols}
        u, v = complex(a.xreplace(point).evalf(25)), complex(b.xreplace(point).evalf(25))
        if not abs(u - v) <= 1e-15 * max(1.0, abs(u), abs(v)):  # NaN or ∞ is never equal
            return False
    return True


def assert_matrix(ours: sp.MatrixBase, ref: list[list[sp.Expr]], what: str) -> None:
    ref_m = sp.Matrix(ref)
    assert ours.shape == ref_m.shape, f"{what}: shape {ours.shape}, expected {ref_m.shape}"
    for i in range(ref_m.rows):
        for k in range(ref_m.cols):
            assert same(ours[i, k], ref_m[i, k]), (
                f"{what}[{i},{k}] = {ours[i, k]}, not {ref_m[i, k]}"
            )


def assert_accelerations(d: Derivation, ref: dict[str, sp.Expr]) -> None:
    assert d.accelerations is not None, d.solve_status
    ours = {q.name: e for q, e in d.accelerations.items()}
    assert set(ours) == set(ref)
    for q, e in ref.items():
        assert same(ours[q], e), f"{q}'' = {ours[q]}, expected {e}"


def assert_equations(d: Derivation, residuals: list[sp.Expr]) -> None:
    """Each printed equation is a positive multiple of the hand-derived residual M q'' − F − Aᵀλ:
    the ratio is positive and the same at two points that differ only in q'' and λ."""
    free = [*d.state.qdd, *d.multipliers]
    assert len(d.equations) == len(residuals)
    for eq, r in zip(d.equations, residuals, strict=True):
        others = sorted((eq.free_symbols | r.free_symbols) - set(free), key=sp.default_sort_key)
        base = {s: sp.Float(0.37 + 0.11 * i, 30) for i, s in enumerate(others)}
        ratios = []
        for shift in (0.0, 1.7):
            point = {**base, **{s: sp.Float(0.5 + 0.3 * i - shift, 30) for i, s in enumerate(free)}}
            ratios.append(float(eq.xreplace(point).evalf(30) / r.xreplace(point).evalf(30)))
        assert ratios[0] > 0, f"{eq} has the opposite sign of {r}"
        assert abs(ratios[0] - ratios[1]) <= 1e-12 * ratios[0], f"{eq} is not a multiple of {r}"


# -- mechanics: M, F, T, L, accelerations ---------------------------------------------------------


def test_explicit_time_in_kinetic_drives_with_the_right_sign() -> None:
    # L = m (x' − a w sin wt)²/2 − k x²/2, p = m (x' − a w sin wt), dp/dt = m x'' − m a w² cos wt
    d = derived(SHAKEN)
    s = N(d)
    drive = s.a * s.w**2 * sp.cos(s.w * s.t)
    assert_accelerations(d, {"x": drive - s.k * s.x / s.m})
    assert_matrix(d.mass_matrix, [[s.m]], "M")
    assert_matrix(d.forcing, [[s.m * drive - s.k * s.x]], "F")
    T = s.m * (s.x_dot - s.a * s.w * sp.sin(s.w * s.t)) ** 2 / 2
    assert same(d.kinetic, T)
    assert same(d.potential, s.k * s.x**2 / 2)
    assert same(d.lagrangian, T - s.k * s.x**2 / 2)
    assert_equations(d, [s.m * s.x_ddot - s.m * drive + s.k * s.x])


def test_velocity_and_time_dependent_potential_gives_the_lorentz_force() -> None:
    # U = −q B(t)/2 (x y' − y x'); m x'' = q (B y' + B' y/2), m y'' = −q (B x' + B' x/2)
    d = derived(CHARGE)
    s = N(d)
    B = s.B0 + s.B1 * sp.sin(s.w * s.t)
    Bt = s.B1 * s.w * sp.cos(s.w * s.t)
    Fx = s.q * (B * s.y_dot + Bt * s.y / 2)
    Fy = -s.q * (B * s.x_dot + Bt * s.x / 2)
    assert_accelerations(d, {"x": Fx / s.m, "y": Fy / s.m})
    assert_matrix(d.mass_matrix, [[s.m, 0], [0, s.m]], "M")
    assert_matrix(d.forcing, [[Fx], [Fy]], "F")
    U = -s.q * B * (s.x * s.y_dot - s.y * s.x_dot) / 2
    assert same(d.potential, U)
    assert same(d.kinetic, s.m * (s.x_dot**2 + s.y_dot**2) / 2)
    assert same(d.lagrangian, s.m * (s.x_dot**2 + s.y_dot**2) / 2 - U)
    assert_equations(d, [s.m * s.x_ddot - Fx, s.m * s.y_ddot - Fy])


def test_shaken_pivot_with_damping_and_a_velocity_and_time_dependent_torque() -> None:
    # bob at (a cos wt + l sin θ, −l cos θ): T = m/2 (l²θ'² − 2 a w l θ' sin wt cos θ
    # + a² w² sin² wt); m l² θ'' = m a w² l cos wt cos θ − m g l sin θ − b θ' + τ cos(wt) θ'
    d = derived(DRIVEN_PENDULUM)
    s = N(d)
    th, wt = s.theta, s.w * s.t
    F = (
        s.m * s.a * s.w**2 * s.l * sp.cos(wt) * sp.cos(th)
        - s.m * s.g * s.l * sp.sin(th)
        - s.b * s.theta_dot
        + s.tau * sp.cos(wt) * s.theta_dot
    )
    assert_accelerations(d, {"theta": F / (s.m * s.l**2)})
    assert_matrix(d.mass_matrix, [[s.m * s.l**2]], "M")
    assert_matrix(d.forcing, [[F]], "F")
    T = (
        s.m
        / 2
        * (
            s.l**2 * s.theta_dot**2
            - 2 * s.a * s.w * s.l * s.theta_dot * sp.sin(wt) * sp.cos(th)
            + s.a**2 * s.w**2 * sp.sin(wt) ** 2
        )
    )
    assert same(d.kinetic, T)
    assert same(d.lagrangian, T + s.m * s.g * s.l * sp.cos(th))
    assert_equations(d, [s.m * s.l**2 * s.theta_ddot - F])


def test_kinetic_energy_of_a_moving_position() -> None:
    d = derived(DRIVEN_PENDULUM)
    s = N(d)
    wt = s.w * s.t
    v2 = (-s.a * s.w * sp.sin(wt) + s.l * sp.cos(s.theta) * s.theta_dot) ** 2 + (
        s.l * sp.sin(s.theta) * s.theta_dot
    ) ** 2
    assert same(kinetic_energy(d.system), s.m * v2 / 2)


def test_moving_constraint_with_friction() -> None:
    # f = x sin θ − y cos θ (θ = ωt): A = (sin θ, −cos θ), b = f'' at q'' = 0 = 2 ω r' − ω² f
    # with r' = x' cos θ + y' sin θ; λ = −m b, q'' = −(c/m) r' (cos θ, sin θ) − b (sin θ, −cos θ)
    d = derived(WIRE)
    s = N(d)
    th = s.omega * s.t
    slide = s.x_dot * sp.cos(th) + s.y_dot * sp.sin(th)
    f = s.x * sp.sin(th) - s.y * sp.cos(th)
    b = 2 * s.omega * slide - s.omega**2 * f
    assert_matrix(d.constraint_jacobian, [[sp.sin(th), -sp.cos(th)]], "A")
    assert_matrix(d.constraint_bias, [[b]], "b")
    assert_matrix(d.mass_matrix, [[s.m, 0], [0, s.m]], "M")
    Fx, Fy = -s.c * slide * sp.cos(th), -s.c * slide * sp.sin(th)
    assert_matrix(d.forcing, [[Fx], [Fy]], "F")
    assert_accelerations(d, {"x": Fx / s.m - b * sp.sin(th), "y": Fy / s.m + b * sp.cos(th)})
    lam = s.lambda_1
    assert d.multipliers == (lam,)
    residuals = [
        s.m * s.x_ddot - Fx - lam * sp.sin(th),
        s.m * s.y_ddot - Fy + lam * sp.cos(th),
    ]
    for ours, ref in zip(d.residuals, residuals, strict=True):
        assert same(ours, ref)
    assert_equations(d, residuals)


def test_coupled_springs_solved_by_cramers_rule() -> None:
    # M = diag(m1, m2), F = (−k1 x1 + k2 (x2 − x1), −k2 (x2 − x1) + F)
    d = derived(COUPLED)
    s = N(d)
    F1 = -s.k1 * s.x1 + s.k2 * (s.x2 - s.x1)
    F2 = -s.k2 * (s.x2 - s.x1) + s.F
    assert_matrix(d.mass_matrix, [[s.m1, 0], [0, s.m2]], "M")
    assert_matrix(d.forcing, [[F1], [F2]], "F")
    assert_accelerations(d, {"x1": F1 / s.m1, "x2": F2 / s.m2})
    assert_equations(d, [s.m1 * s.x1_ddot - F1, s.m2 * s.x2_ddot - F2])


def test_cart_pendulum_full_mass_matrix() -> None:
    # M = [[M + m, m l cos θ], [m l cos θ, m l²]], F = (m l θ'² sin θ, −m g l sin θ);
    # Cramer: det = m l² (M + m sin² θ)
    d = derived(CART_PENDULUM)
    s = N(d)
    c, sn = sp.cos(s.theta), sp.sin(s.theta)
    Mm = [[s.M + s.m, s.m * s.l * c], [s.m * s.l * c, s.m * s.l**2]]
    F = [s.m * s.l * s.theta_dot**2 * sn, -s.m * s.g * s.l * sn]
    assert_matrix(d.mass_matrix, Mm, "M")
    assert_matrix(d.forcing, [[F[0]], [F[1]]], "F")
    det = Mm[0][0] * Mm[1][1] - Mm[0][1] * Mm[1][0]
    s_dd = (F[0] * Mm[1][1] - Mm[0][1] * F[1]) / det
    th_dd = (Mm[0][0] * F[1] - Mm[1][0] * F[0]) / det
    assert_accelerations(d, {"s": s_dd, "theta": th_dd})
    T = ((s.M + s.m) * s.s_dot**2 + 2 * s.m * s.l * c * s.s_dot * s.theta_dot) / 2 + (
        s.m * s.l**2 * s.theta_dot**2 / 2
    )
    assert same(d.kinetic, T)
    residuals = [
        Mm[0][0] * s.s_ddot + Mm[0][1] * s.theta_ddot - F[0],
        Mm[1][0] * s.s_ddot + Mm[1][1] * s.theta_ddot - F[1],
    ]
    assert_equations(d, residuals)
    M2, F2 = equations_of_motion(d.system)
    assert_matrix(M2, Mm, "equations_of_motion M")
    assert_matrix(F2, [[F[0]], [F[1]]], "equations_of_motion F")


def test_a_moment_of_inertia_that_depends_on_a_coordinate() -> None:
    # T = ½ (I0 + mu r²) θ'² + ½ mu r'²: mu r'' = mu r θ'² − k r,
    # (I0 + mu r²) θ'' = −2 mu r r' θ'
    d = derived(VARIABLE_INERTIA)
    s = N(d)
    inertia = s.I0 + s.mu * s.r**2
    assert_matrix(d.mass_matrix, [[s.mu, 0], [0, inertia]], "M")
    Fr = s.mu * s.r * s.theta_dot**2 - s.k * s.r
    Fth = -2 * s.mu * s.r * s.r_dot * s.theta_dot
    assert_matrix(d.forcing, [[Fr], [Fth]], "F")
    assert_accelerations(d, {"r": Fr / s.mu, "theta": Fth / inertia})
    assert same(d.kinetic, inertia * s.theta_dot**2 / 2 + s.mu * s.r_dot**2 / 2)


def test_a_moment_of_inertia_that_grows_with_time() -> None:
    # L = ½ (I0 (1 + t) + J) θ'² − ½ k θ²: d/dt ∂L/∂θ' = (I0 (1 + t) + J) θ'' + I0 θ'
    d = derived(GROWING_INERTIA)
    s = N(d)
    inertia = s.I0 * (1 + s.t) + s.J
    assert_matrix(d.mass_matrix, [[inertia]], "M")
    assert_matrix(d.forcing, [[-s.I0 * s.theta_dot - s.k * s.theta]], "F")
    assert same(d.kinetic, inertia * s.theta_dot**2 / 2)
    assert_accelerations(d, {"theta": (-s.I0 * s.theta_dot - s.k * s.theta) / inertia})


def test_the_expansion_budget_keeps_the_mass_matrix_form(monkeypatch: pytest.MonkeyPatch) -> None:
    # the cart pendulum's determinant m l² (M + m sin²θ) has 3 terms in the ring
    from lagrange_cli import mechanics

    monkeypatch.setattr(mechanics, "EXPANSION_BUDGET", 2)
    d = derive(system(CART_PENDULUM), solve="always")
    assert d.accelerations is None and d.solve_status == "skipped"
    assert any("exceeds 3 terms (budget 2)" in note for note in d.notes)
    monkeypatch.setattr(mechanics, "EXPANSION_BUDGET", 3)
    assert derive(system(CART_PENDULUM), solve="always").solve_status == "solved"


def test_two_constraints_leave_a_line() -> None:
    # f1 = x − y, f2 = z − c x: the particle moves along (1, 1, c) under gravity −g ẑ, so
    # q'' = −g c (1, 1, c)/(2 + c²); Aᵀλ = m q'' − F gives λ1 = m g c/(2 + c²), λ2 = 2 m g/(2 + c²)
    text = """
coordinates: [x, y, z]
parameters: [m, g, c]
particles:
  p: {mass: m, position: [x, y, z]}
potential: m*g*z
constraints: [x - y, z - c*x]
"""
    d = derived(text)
    s = N(d)
    k = s.g * s.c / (2 + s.c**2)
    assert_accelerations(d, {"x": -k, "y": -k, "z": -k * s.c})
    assert_matrix(d.constraint_jacobian, [[1, -1, 0], [-s.c, 0, 1]], "A")
    at = {
        s.x_ddot: -k,
        s.y_ddot: -k,
        s.z_ddot: -k * s.c,
        s.lambda_1: s.m * k,
        s.lambda_2: 2 * s.m * s.g / (2 + s.c**2),
    }
    for r in d.residuals:
        assert same(r.xreplace(at), 0), r
    # multipliers are state, never a parameter to collect terms under: −λ1 + c λ2, not
    # −(λ1 − c λ2)
    first = d.equations[0]
    for lam in (s.lambda_1, s.lambda_2):
        holding = [a for a in sp.Add.make_args(first) if a.has(lam)]
        assert len(holding) == 1, first
        other = s.lambda_2 if lam == s.lambda_1 else s.lambda_1
        assert not holding[0].has(other), f"{first}: {lam} and {other} in one term"


def test_a_kinetic_energy_with_only_a_cross_term() -> None:
    # L = m x'y' − k x y: d/dt(m y') + k y = 0 and d/dt(m x') + k x = 0, though M has a zero
    # diagonal
    text = """
coordinates: [x, y]
parameters: [m, k]
kinetic: m*x_dot*y_dot
potential: k*x*y
"""
    d = derived(text)
    s = N(d)
    assert_matrix(d.mass_matrix, [[0, s.m], [s.m, 0]], "M")
    assert_accelerations(d, {"x": -s.k * s.x / s.m, "y": -s.k * s.y / s.m})


def test_fixed_constraint_multiplier_is_the_normal_force() -> None:
    # slope: A = (sin α, −cos α), b = 0; m q'' = (0, −m g) + λ A, A q'' = 0:
    # λ = −m g cos α; x'' = −g sin α cos α, y'' = −g sin² α
    d = derived(SLOPE)
    s = N(d)
    al = s.alpha
    assert_matrix(d.constraint_jacobian, [[sp.sin(al), -sp.cos(al)]], "A")
    assert_matrix(d.constraint_bias, [[0]], "b")
    assert_accelerations(d, {"x": -s.g * sp.sin(al) * sp.cos(al), "y": -s.g * sp.sin(al) ** 2})


def test_singular_mass_matrix_is_reported() -> None:
    d = derived(SINGULAR)
    assert d.accelerations is None
    assert d.solve_status == "singular"
    assert any("singular" in note for note in d.notes)
    s = N(d)
    assert_matrix(d.mass_matrix, [[s.m, 0], [0, 0]], "M")
    assert_matrix(d.forcing, [[-s.k * (s.x - s.y)], [s.k * (s.x - s.y)]], "F")


def test_solve_options() -> None:
    d = derived(CART_PENDULUM, solve="never")
    assert d.accelerations is None and d.solve_status == "not requested"
    d = derived(CART_PENDULUM, solve="always")
    assert d.solve_status == "solved" and d.accelerations is not None
    with pytest.raises(ValueError, match="solve must be"):
        derive(system(COUPLED), solve="sometimes")


def test_without_simplification_the_values_are_the_same() -> None:
    for text in (CART_PENDULUM, WIRE, SHAKEN):
        plain, tidy = derived(text, simplify=False), derived(text)
        assert plain.accelerations is not None and tidy.accelerations is not None
        for q in tidy.state.q:
            assert same(plain.accelerations[q], tidy.accelerations[q])
        for a, b in zip(plain.equations, tidy.equations, strict=True):
            ratio = sp.cancel(sp.together(a / b))  # the positive factors divided out
            assert ratio != 0 and not ratio.free_symbols & {*tidy.state.qdd, *tidy.multipliers}
            assert ratio.free_symbols <= {p.symbol for p in tidy.system.parameters}


def test_without_simplification_expressions_are_flat_sums() -> None:
    # simplify=False lays nothing out: every shown expression is its own expansion
    plain, tidy = derived(CART_PENDULUM, simplify=False), derived(CART_PENDULUM)
    shown = [plain.kinetic, plain.lagrangian, *plain.mass_matrix, *plain.forcing]
    assert all(e == sp.expand(e) for e in shown), shown
    assert any(e != sp.expand(e) for e in [tidy.kinetic, tidy.lagrangian]), tidy.kinetic


def test_large_coupled_systems_keep_the_mass_matrix_form() -> None:
    # six coupled unknowns under solve="auto": the note explains, M q'' = F is still exact
    text = """
coordinates: [a, b, c, d, e, f]
parameters: [m, k]
particles:
  p: {mass: m, position: ['a + b', 'b + c', 'c + d']}
  r: {mass: m, position: ['d + e', 'e + f', 'f + a']}
potential: k*(a**2 + b**2 + c**2 + d**2 + e**2 + f**2)/2
"""
    d = derive(system(text))
    assert d.solve_status == "skipped"
    assert d.accelerations is None
    assert any(
        "6 unknown accelerations and multipliers" in note and "mass-matrix form" in note
        for note in d.notes
    )


def test_the_solve_budget_decides_auto(monkeypatch: pytest.MonkeyPatch) -> None:
    # the cart pendulum's determinant has 3 terms: solved up to a budget of 3, not below
    from lagrange_cli import mechanics

    monkeypatch.setattr(mechanics, "SOLVE_BUDGET", 3)
    assert derive(system(CART_PENDULUM)).solve_status == "solved"
    monkeypatch.setattr(mechanics, "SOLVE_BUDGET", 2)
    d = derive(system(CART_PENDULUM))
    assert d.solve_status == "skipped" and d.accelerations is None
    assert any("the determinant of M has 3 terms" in note for note in d.notes)
    assert derive(system(CART_PENDULUM), solve="always").solve_status == "solved"


# -- the Hamiltonian -------------------------------------------------------------------------------


def momenta(d: Derivation) -> list[sp.Symbol]:
    return [momentum_symbol(q) for q in d.state.q]


def assert_hamiltonian(
    d: Derivation,
    H: sp.Expr,
    velocities: list[sp.Expr],
    rates: list[sp.Expr],
    momentum_expressions: list[sp.Expr],
) -> None:
    h = hamiltonian(d)
    assert h.note == ""
    assert h.momenta == tuple(momenta(d))
    for ours, ref in zip(h.momentum_expressions, momentum_expressions, strict=True):
        assert same(ours, ref), f"p = {ours}, expected {ref}"
    assert h.hamiltonian is not None and h.velocities is not None
    assert h.momentum_rates is not None
    assert same(h.hamiltonian, H), f"H = {h.hamiltonian}, expected {H}"
    for ours, ref in zip(h.velocities, velocities, strict=True):
        assert same(ours, ref), f"q' = {ours}, expected {ref}"
    assert len(h.momentum_rates) == len(rates)
    for ours, ref in zip(h.momentum_rates, rates, strict=True):
        assert same(ours, ref), f"p' = {ours}, expected {ref}"


def test_hamiltonian_with_explicit_time_in_kinetic() -> None:
    # p = m (x' − u), u = a w sin wt: H = p²/2m + p u + k x²/2, x' = p/m + u, p' = −k x
    d = derived(SHAKEN)
    s = N(d)
    (p,) = momenta(d)
    u = s.a * s.w * sp.sin(s.w * s.t)
    assert_hamiltonian(
        d,
        p**2 / (2 * s.m) + p * u + s.k * s.x**2 / 2,
        [p / s.m + u],
        [-s.k * s.x],
        [s.m * (s.x_dot - u)],
    )


def test_hamiltonian_of_a_charge_is_the_minimal_coupling_one() -> None:
    # p = m v + q A: H = (p − q A)²/2m with A = B/2 (−y, x)
    d = derived(CHARGE)
    s = N(d)
    px, py = momenta(d)
    B = s.B0 + s.B1 * sp.sin(s.w * s.t)
    kx, ky = px + s.q * B * s.y / 2, py - s.q * B * s.x / 2  # m v
    assert_hamiltonian(
        d,
        (kx**2 + ky**2) / (2 * s.m),
        [kx / s.m, ky / s.m],
        [ky * s.q * B / (2 * s.m), -kx * s.q * B / (2 * s.m)],
        [s.m * s.x_dot - s.q * B * s.y / 2, s.m * s.y_dot + s.q * B * s.x / 2],
    )


def test_hamiltonian_carries_dissipation_and_forces() -> None:
    # p = m l² θ' + β with β = −m a w l sin(wt) cos θ; H = (p − β)²/(2 m l²) − L₀,
    # L₀ = m a² w² sin²(wt)/2 + m g l cos θ; p' = −∂H/∂θ + (τ cos wt − b) θ'(θ, p, t)
    d = derived(DRIVEN_PENDULUM)
    s = N(d)
    (p,) = momenta(d)
    th, wt = s.theta, s.w * s.t
    beta = -s.m * s.a * s.w * s.l * sp.sin(wt) * sp.cos(th)
    L0 = s.m * s.a**2 * s.w**2 * sp.sin(wt) ** 2 / 2 + s.m * s.g * s.l * sp.cos(th)
    H = (p - beta) ** 2 / (2 * s.m * s.l**2) - L0
    velocity = (p - beta) / (s.m * s.l**2)
    rate = -sp.diff(H, th) + (s.tau * sp.cos(wt) - s.b) * velocity
    assert_hamiltonian(d, H, [velocity], [rate], [s.m * s.l**2 * s.theta_dot + beta])


def test_hamiltonian_with_a_moving_constraint() -> None:
    # H = (px² + py²)/2m; p' = −∂R/∂q' + λ A with r' = (px cos θ + py sin θ)/m
    d = derived(WIRE)
    s = N(d)
    px, py = momenta(d)
    th = s.omega * s.t
    slide = (px * sp.cos(th) + py * sp.sin(th)) / s.m
    lam = s.lambda_1
    assert_hamiltonian(
        d,
        (px**2 + py**2) / (2 * s.m),
        [px / s.m, py / s.m],
        [
            -s.c * slide * sp.cos(th) + lam * sp.sin(th),
            -s.c * slide * sp.sin(th) - lam * sp.cos(th),
        ],
        [s.m * s.x_dot, s.m * s.y_dot],
    )


def test_hamiltonian_with_a_full_mass_matrix() -> None:
    # H = ½ pᵀ M⁻¹ p + U, q' = M⁻¹ p, p' = −∂H/∂q (M⁻¹ of the hand-written M)
    d = derived(CART_PENDULUM)
    s = N(d)
    p = sp.Matrix(momenta(d))
    c = sp.cos(s.theta)
    M = sp.Matrix([[s.M + s.m, s.m * s.l * c], [s.m * s.l * c, s.m * s.l**2]])
    inverse = M.inv()
    H = (p.T * inverse * p)[0] / 2 - s.m * s.g * s.l * c
    v = inverse * p
    assert_hamiltonian(
        d,
        H,
        list(v),
        [-sp.diff(H, s.s), -sp.diff(H, s.theta)],
        [
            (s.M + s.m) * s.s_dot + s.m * s.l * c * s.theta_dot,
            s.m * s.l * c * s.s_dot + s.m * s.l**2 * s.theta_dot,
        ],
    )


def test_hamiltons_equations_say_when_they_carry_non_conservative_terms() -> None:
    from lagrange_cli.hamiltonian import section

    def note(text: str) -> str:
        return " ".join(section(hamiltonian(derived(text)), "text").text_notes)

    for text in (DRIVEN_PENDULUM, WIRE, COUPLED):  # damped and forced, damped, forced
        assert "plus the non-conservative terms" in note(text), text
    for text in (SHAKEN, CHARGE, CART_PENDULUM):
        assert "non-conservative" not in note(text), text
    assert "multipliers" in note(WIRE) and "multipliers" not in note(COUPLED)


def test_no_hamiltonian_where_the_mass_matrix_is_singular() -> None:
    h = hamiltonian(derived(SINGULAR))
    assert h.hamiltonian is None and h.velocities is None and h.momentum_rates is None
    assert "singular" in h.note


def test_hamiltonian_of_a_lagrangian_not_quadratic_in_the_velocity() -> None:
    # L = m x'²/2 + e x'⁴/4 − k x²/2 has no unique inverse of p = m x' + e x'³ → no H;
    # L = x' exp(x)... : here a cubic with one real root is refused as not unique.
    text = """
coordinates: [x]
parameters: [m, e, k]
kinetic: m*x_dot**2/2 + e*x_dot**4/4
potential: k*x**2/2
"""
    h = hamiltonian(derive(system(text)))
    assert h.hamiltonian is None
    assert "not quadratic" in h.note
    assert len(h.momentum_expressions) == 1
    s = N(derive(system(text)))
    assert same(h.momentum_expressions[0], s.m * s.x_dot + s.e * s.x_dot**3)


# -- conserved quantities --------------------------------------------------------------------------


def quantities(text: str) -> dict[str, tuple[sp.Expr, bool | None]]:
    report = conserved_quantities(derived(text))
    return {c.name: (c.expression, c.equals_total_energy) for c in report.quantities}


def test_cyclic_angle_and_energy_of_a_central_force() -> None:
    d = derived(POLAR)
    s = N(d)
    found = quantities(POLAR)
    assert set(found) == {"p_phi", "h"}
    assert same(found["p_phi"][0], s.m * s.r**2 * s.phi_dot)
    T = s.m * (s.r_dot**2 + s.r**2 * s.phi_dot**2) / 2
    assert same(found["h"][0], T + s.k * s.r**2 / 2)
    assert found["h"][1] is True


def test_nothing_is_conserved_under_time_dependence_forces_and_friction() -> None:
    for text in (SHAKEN, CHARGE, DRIVEN_PENDULUM, WIRE, COUPLED):
        assert quantities(text) == {}, text
    report = conserved_quantities(derived(WIRE))
    assert any(r.startswith("p_x is not conserved") for r in report.remarks)
    assert any(r.startswith("h is not conserved") for r in report.remarks)


def test_energy_function_of_a_rotating_tube_is_not_the_total_energy() -> None:
    # bead in a tube turning at omega: L = m (r'² + ω² r²)/2, h = m (r'² − ω² r²)/2 ≠ T + U
    text = """
coordinates: [r]
parameters: [m, omega]
particles:
  bead: {mass: m, position: ['r*cos(omega*t)', 'r*sin(omega*t)']}
"""
    d = derived(text)
    s = N(d)
    found = quantities(text)
    assert set(found) == {"h"}
    assert same(found["h"][0], s.m * (s.r_dot**2 - s.omega**2 * s.r**2) / 2)
    assert found["h"][1] is False


def test_a_cyclic_coordinate_with_a_force_or_damping_is_not_conserved() -> None:
    # a free particle in a plane: both momenta conserved; pushing x or damping y stops each
    base = """
coordinates: [x, y]
parameters: [m, c, F]
particles:
  p: {mass: m, position: [x, y]}
"""
    free = quantities(base)
    d = derived(base)
    s = N(d)
    assert set(free) == {"p_x", "p_y", "h"}
    assert same(free["p_x"][0], s.m * s.x_dot) and same(free["p_y"][0], s.m * s.y_dot)
    assert set(quantities(base + "forces: {x: F}\n")) == {"p_y"}
    assert set(quantities(base + "dissipation: c*y_dot**2/2\n")) == {"p_x"}
    assert set(quantities(base + "constraints: ['x - y']\n")) == {"h"}


def test_energy_of_a_static_velocity_dependent_potential() -> None:
    # constant B: L = m v²/2 + q B (x y' − y x')/2 has no explicit time: h = T (U is linear in
    # the velocities, so h ≠ T + U)
    text = CHARGE.replace("B: B0 + B1*sin(w*t)", "B: B0")
    d = derived(text)
    s = N(d)
    found = quantities(text)
    assert set(found) == {"h"}
    assert same(found["h"][0], s.m * (s.x_dot**2 + s.y_dot**2) / 2)
    assert found["h"][1] is False


# -- the trigonometric-polynomial ring -------------------------------------------------------------

_x, _y = sp.symbols("x y", real=True)
_a, _b, _c = sp.symbols("a b c", positive=True)
_th1, _th2 = sp.symbols("theta1 theta2", real=True)

#: Expressions of every kind the ring reads: rationals, sums, products, integer powers of either
#: sign, roots, symbolic powers, sines and cosines of linear combinations (rational multiples,
#: sums and differences, negative leading multipliers), of other arguments (the Pythagoras
#: rule), and other functions.
RING_CASES = [
    sp.Rational(3, 4) * _a * _x**2 - 5 * _b * _y + 7,
    (_a * _x + _b * _y) ** 3,
    _a / (_x**2 * _b**3),
    1 / (_x + _a) ** 2 + _y / (_a + _b),
    sp.sqrt(_x**2 + _y**2) * _a,
    (_x**2 + _a) ** sp.Rational(3, 2),
    _x**_a + _y,
    sp.sin(_th1) * sp.cos(_th2) - sp.cos(2 * _th1 - _th2) * sp.sin(-_th1 / 2),
    sp.sin(_th1 - _th2) ** 2 * _a + sp.cos(_th2 - _th1) * _b * sp.sin(3 * _th2),
    sp.cos(_th1) ** 3 * sp.sin(_th2) ** 2 - sp.sin(_th1 + 2 * _th2) * sp.cos(_th1 - _th2) ** 2,
    sp.sin(_x**2) * sp.cos(_x**2) ** 3 + sp.cos(_x**2) ** 2 * _a,
    sp.exp(_a * _x) * sp.atan2(_y, _x) + sp.Abs(_x - _a),
    sp.cos(-_th1 + sp.pi / 2) + sp.sin(_th1 * 0) + sp.cos(_th1 - _th1),
    (sp.sin(_th1) * _x + sp.cos(_th1) * _y) / _a - _b * sp.sin(_th1 / 3) ** 2,
]

_POINTS = [
    {
        _x: sp.Rational(7, 10),
        _y: sp.Rational(-13, 10),
        _a: sp.Rational(3, 2),
        _b: sp.Rational(2, 3),
        _th1: sp.Rational(4, 10),
        _th2: sp.Rational(-11, 10),
        _c: sp.Rational(5, 4),
    },
    {
        _x: sp.Rational(-3, 10),
        _y: sp.Rational(9, 10),
        _a: sp.Rational(5, 7),
        _b: sp.Rational(9, 4),
        _th1: sp.Rational(23, 10),
        _th2: sp.Rational(6, 10),
        _c: sp.Rational(1, 3),
    },
]


def value_equal(ours: sp.Expr, ref: sp.Expr) -> bool:
    for point in _POINTS:
        u = complex(sp.sympify(ours).xreplace(point).evalf(30))
        v = complex(sp.sympify(ref).xreplace(point).evalf(30))
        if abs(u - v) > 1e-20 * max(1.0, abs(v)):
            return False
    return True


def ring() -> Ring:
    return Ring(state=[_x, _y, _th1, _th2], angles=[_th1, _th2])


@pytest.mark.parametrize("index", range(len(RING_CASES)))
def test_ring_round_trip_derivatives_and_products(index: int) -> None:
    e = RING_CASES[index]
    r = ring()
    p = r.poly(e)
    assert value_equal(r.expr(p), e)
    assert value_equal(r.expr(p, readable=False), e)
    assert value_equal(r.expr(p, pull_state=True), e)
    assert value_equal(r.layout(p), e)
    for s in (_x, _y, _a, _th1, _th2):
        assert value_equal(r.expr(r.diff(p, s)), sp.diff(e, s)), f"d/d{s} of {e}"
    other = RING_CASES[(index + 3) % len(RING_CASES)]
    q = r.poly(other)
    assert value_equal(r.expr(r.mul(p, q)), e * other)
    assert value_equal(r.expr(trigpoly.mul(p, q)), e * other) or r._cosine_of
    assert value_equal(r.expr(r.power(p, 3)), e**3)
    assert value_equal(r.expr(trigpoly.add(p, q, q)), e + 2 * other)
    assert value_equal(r.expr(trigpoly.scale(p, Fraction(-2, 3))), -sp.Rational(2, 3) * e)
    assert trigpoly.scale(p, 0) == {}
    copy = dict(p)
    add_into(copy, q, -1)
    add_into(copy, q, 1)
    assert copy == p
    add_into(copy, p, -1)
    assert copy == {}


def test_ring_is_canonical() -> None:
    r = ring()
    assert r.poly(sp.sin(_th1) ** 2 + sp.cos(_th1) ** 2) == trigpoly.constant(1)
    assert (
        r.poly(sp.sin(_th1 - _th2) - sp.sin(_th1) * sp.cos(_th2) + sp.cos(_th1) * sp.sin(_th2))
        == {}
    )
    assert r.poly(sp.cos(2 * _th1)) == r.poly(1 - 2 * sp.sin(_th1) ** 2)
    assert r.poly(sp.sin(_th2 - _th1)) == trigpoly.scale(r.poly(sp.sin(_th1 - _th2)), -1)
    assert r.poly(sp.cos(_x**2) ** 2 + sp.sin(_x**2) ** 2) == trigpoly.constant(1)
    assert r.poly((_x + _a) * (_x - _a)) == r.poly(_x**2 - _a**2)
    assert r.poly(_x / _x) == trigpoly.constant(1)
    assert trigpoly.size(r.poly(_x + _y + 1)) == 3
    assert trigpoly.constant(0) == {}


def test_ring_constants_and_state() -> None:
    r = ring()
    r.poly(_a * _x)
    assert r.is_constant(r.atom(_a)) and not r.is_constant(r.atom(_x))
    assert r.atom(_a) == r.atom(_a)


def test_monomial_helpers() -> None:
    r = ring()
    num = r.poly(_a**2 * _x**3 * _y + _a * _x**2)
    den = r.poly(_a**3 * _x**2)
    common = trigpoly.monomial_gcd([num, den])
    assert value_equal(r.expr({(common, trigpoly.ONE): 1}), _a * _x**2)
    assert value_equal(r.expr(trigpoly.divide_monomial(num, common, 3)), (_a * _x * _y + 1) / 3)
    assert trigpoly.monomial_gcd([]) == ()
    terms = r.terms(r.poly(-6 * _a**2 * _x - 4 * _a * _x**2))
    c, m = trigpoly.term_content(terms)
    assert c == 2 and value_equal(r.expr({(m, trigpoly.ONE): 1}), _a * _x)
    assert trigpoly.exact_div(6, 3) == 2 and isinstance(trigpoly.exact_div(6, 3), int)
    assert trigpoly.exact_div(1, 3) == Fraction(1, 3)
    assert trigpoly.exact_div(Fraction(4, 3), Fraction(2, 3)) == 2
    assert trigpoly.merge_mono(((0, 1),), ((0, -1), (1, 2))) == ((1, 2),)


def test_ring_layouts_the_documentation_promises() -> None:
    # double angles back as squares: m1 + m2*sin(θ1 − θ2)**2, not 2*m1 + m2 − m2*cos(2θ1 − 2θ2)
    m1, m2, g, k = sp.symbols("m1 m2 g k", positive=True)
    r = ring()
    e = r.expr(r.poly(2 * m1 + m2 - m2 * sp.cos(2 * _th1 - 2 * _th2)))
    assert e == 2 * (m1 + m2 * sp.sin(_th1 - _th2) ** 2)
    # a sign pulled out of the parameter polynomial: g*x*(m1 - m2)
    assert r.expr(r.poly(g * _x * m1 - g * _x * m2)) == g * _x * (m1 - m2)
    # coordinates are not pulled out of an energy, parameters and numbers are
    e = r.expr(r.poly(_x**2 * k + _x**3 * g))
    assert e == g * _x**3 + k * _x**2
    assert r.expr(r.poly(_x**2 * k + _x**3 * g), pull_state=True) == _x**2 * (g * _x + k)
    # terms collected on the state part, a small parameter polynomial factored
    e = r.expr(r.poly((m1**2 + 2 * m1 * m2 + m2**2) * _x + _y))
    assert e == _x * (m1 + m2) ** 2 + _y
    assert r.expr({}) == 0 and r.layout({}) == 0


# -- simplification --------------------------------------------------------------------------------


def test_quotients_keep_their_value_and_cancel_common_factors() -> None:
    m, g, length = _a, _b, _c
    th = _th1
    cases = [
        (m * g * length * sp.sin(th), m * length**2),  # a monomial denominator
        (g * sp.sin(th) * sp.cos(th), sp.sin(th)),  # a common trigonometric factor
        (_x * m + _y * g, 2 * m + 2 * m * sp.sin(th) ** 2),  # content 2 out of the denominator
        (_x, -(m + g * sp.cos(th))),  # the denominator's sign out
        (sp.Integer(0), m + _x),
    ]
    for num, den in cases:
        r = ring()
        value = quotient(r, r.poly(num), r.poly(den))
        assert value_equal(value, num / den), (num, den, value)
        value = tidy_ratio(num, den)
        assert value_equal(value, num / den), (num, den, value)
    r = ring()
    assert tidy_ratio(g * sp.sin(th) * sp.cos(th), sp.sin(th)) == g * sp.cos(th)
    assert tidy_ratio(m * g * _x, m * length) == g * _x / length
    assert sp.fraction(tidy_ratio(_x, -(m + g * _y)))[1] in (m + g * _y, -(m + g * _y))
    with pytest.raises(ZeroDivisionError):
        quotient(r, r.poly(_x), {})


def test_equations_are_divided_by_positive_factors_only() -> None:
    m, g, length = sp.symbols("m g l", positive=True)
    th, thd, thdd = sp.symbols("theta theta_dot theta_ddot", real=True)
    r = Ring(state=[th, thd, thdd], angles=[th])
    residual = r.poly(-(m * length**2 * thdd + m * g * length * sp.sin(th)) * 6)
    e = equation(r, residual, [thdd], [th])
    assert sp.expand(e - (length * thdd + g * sp.sin(th))) == 0
    # a coordinate factor is divided out, a velocity is not
    residual = r.poly(th * thdd + th**2 * m)
    assert sp.expand(equation(r, residual, [thdd], [th]) - (thdd + m * th)) == 0
    residual = r.poly(thd * thdd + thd**2 * m)
    assert sp.expand(equation(r, residual, [thdd], [th]) - (thd * thdd + m * thd**2)) == 0
    # the first acceleration with a coefficient gets a positive sign, even when a later one has
    a, b = sp.symbols("a_ddot b_ddot", real=True)
    r = Ring(state=[th, a, b], angles=[th])
    e = equation(r, r.poly(-2 * a + 3 * b - sp.sin(th)), [a, b])
    assert sp.expand(e - (2 * a - 3 * b + sp.sin(th))) == 0
    e = equation(r, r.poly(-sp.sin(th) - m), [a, b])
    assert sp.expand(e - (sp.sin(th) + m)) == 0
    assert equation(r, {}, [a]) == 0


def test_tidy_is_the_value_in_a_short_form() -> None:
    m = sp.Symbol("m", positive=True)
    for e in RING_CASES[:10]:
        assert value_equal(tidy(e), e)
    assert tidy(sp.sin(_th1) ** 2 + sp.cos(_th1) ** 2 + m) == m + 1
    assert tidy(_x) == _x and tidy(sp.Integer(3)) == 3
    assert ops(_x + _y * m) == 2
    assert smallest([_x + _x * _y, _x * (1 + _y), _y]) == _y
    assert smallest([_x * (1 + _y), _x + _x * _y]) == _x * (1 + _y)
    assert expand((_x + 1) * sp.exp(_x + _y)) == _x * sp.exp(_x + _y) + sp.exp(_x + _y)
    assert expand(sp.exp(_x + _y) * sp.log(_x * _y)) == sp.exp(_x + _y) * sp.log(_x * _y)


def test_budgets_say_what_was_cut_short() -> None:
    b = Budget()
    assert b.notes() == []
    b.layout, b.cancel = 2, 1
    notes = b.notes()
    assert len(notes) == 2 and "2 large" in notes[0] and "1 quotient" in notes[1]
    r = ring()
    big = r.poly(sum(_x**i * _y ** (i % 3) for i in range(LAYOUT_BUDGET + 5)))
    budget = Budget()
    assert value_equal(readable(r, big, budget), r.expr(big, readable=False))
    assert budget.layout == 1
    budget = Budget()
    assert value_equal(quotient(r, big, r.poly(_x + 1), budget), r.expr(big) / (_x + 1))
    assert budget.layout >= 1


# -- rigid bodies in three dimensions --------------------------------------------------------------

#: A symmetric top with its tip fixed (ZXZ Euler angles): Goldstein §5.7,
#: T = ½ I1 (θ'² + φ'² sin²θ) + ½ I3 (ψ' + φ' cos θ)², U = M g l cos θ.
TOP = """
coordinates: [phi, theta, psi]
parameters: [M, g, l, I1, I3]
rigid_bodies:
  top:
    mass: M
    position: ['l*sin(theta)*sin(phi)', '-l*sin(theta)*cos(phi)', 'l*cos(theta)']
    orientation: {sequence: ZXZ, angles: [phi, theta, psi]}
    inertia: [I1, I1, I3]
potential: M*g*l*cos(theta)
"""

#: A body turning about the fixed z axis, given by its rotation matrix, with products of
#: inertia: only Izz matters, T = ½ Izz φ'².
TURNTABLE = """
coordinates: [phi]
parameters: [Ixx, Iyy, Izz, Ixy, Iyz, Izx, k]
rigid_bodies:
  table:
    mass: 1
    position: [0, 0, 0]
    orientation:
      matrix: [['cos(phi)', '-sin(phi)', 0], ['sin(phi)', 'cos(phi)', 0], [0, 0, 1]]
    inertia: [Ixx, Iyy, Izz, Ixy, Iyz, Izx]
potential: k*phi**2/2
"""


def test_symmetric_top_kinetic_energy_and_equations() -> None:
    d = derived(TOP, solve="never")
    s = N(d)
    th = s.theta
    T_rot = (
        s.I1 * (s.theta_dot**2 + s.phi_dot**2 * sp.sin(th) ** 2) / 2
        + s.I3 * (s.psi_dot + s.phi_dot * sp.cos(th)) ** 2 / 2
    )
    T = T_rot + s.M * s.l**2 * (s.theta_dot**2 + s.phi_dot**2 * sp.sin(th) ** 2) / 2
    assert same(d.kinetic, T)
    assert same(kinetic_energy(d.system), T)
    A = s.I1 + s.M * s.l**2  # the moment about the tip
    # M from ∂²T/∂q'²; F from the general rule, written out for θ (the simplest row):
    # F_θ = ∂L/∂θ = A φ'² sin θ cos θ − I3 ω3 φ' sin θ + M g l sin θ, ω3 = ψ' + φ' cos θ
    Mm = [
        [A * sp.sin(th) ** 2 + s.I3 * sp.cos(th) ** 2, 0, s.I3 * sp.cos(th)],
        [0, A, 0],
        [s.I3 * sp.cos(th), 0, s.I3],
    ]
    assert_matrix(d.mass_matrix, Mm, "M")
    w3 = s.psi_dot + s.phi_dot * sp.cos(th)
    F_theta = (
        A * s.phi_dot**2 * sp.sin(th) * sp.cos(th)
        - s.I3 * w3 * s.phi_dot * sp.sin(th)
        + s.M * s.g * s.l * sp.sin(th)
    )
    assert same(d.forcing[1], F_theta)
    # φ and ψ are cyclic: p_φ = (A sin²θ + I3 cos²θ) φ' + I3 cos θ ψ', p_ψ = I3 ω3
    found = {c.name: c.expression for c in conserved_quantities(d).quantities}
    assert set(found) == {"p_phi", "p_psi", "h"}
    assert same(found["h"], T + s.M * s.g * s.l * sp.cos(th))
    assert same(found["p_phi"], Mm[0][0] * s.phi_dot + Mm[0][2] * s.psi_dot)
    assert same(found["p_psi"], s.I3 * w3)


def test_products_of_inertia_and_a_rotation_matrix() -> None:
    d = derived(TURNTABLE)
    s = N(d)
    assert same(d.kinetic, s.Izz * s.phi_dot**2 / 2)
    assert_accelerations(d, {"phi": -s.k * s.phi / s.Izz})


def test_angular_velocity_of_every_sequence_matches_sympy_mechanics() -> None:
    # ω of B in N in B's axes, from sympy.physics.mechanics' orient_body_fixed, for all 12
    from sympy.physics import mechanics as me

    from lagrange_cli.symbols import State

    st = State.make("t", ["q1", "q2", "q3"])
    q, qd = st.q, st.qd
    f = me.dynamicsymbols("f1:4")
    back = {**{fi.diff(): v for fi, v in zip(f, qd, strict=True)}, **dict(zip(f, q, strict=True))}
    point = {q[0]: 0.3, q[1]: -0.7, q[2]: 1.1, qd[0]: 0.5, qd[1]: -1.3, qd[2]: 0.8}
    for seq in rigid3d.SEQUENCES:
        N_ = me.ReferenceFrame("N")
        B = me.ReferenceFrame("B")
        B.orient_body_fixed(N_, tuple(f), seq)
        w = B.ang_vel_in(N_)
        ref = [me.msubs(w.dot(axis), back) for axis in (B.x, B.y, B.z)]
        R = rigid3d.sequence_rotation(seq, q)
        assert (R - me.msubs(N_.dcm(B), back)).applyfunc(lambda e: e.xreplace(point)).norm() < 1e-12
        for ours in (
            rigid3d.sequence_angular_velocity(seq, q, st),
            rigid3d.angular_velocity(R, st) if seq in ("ZXZ", "XYZ", "YZX") else None,
        ):
            if ours is None:
                continue
            for o, r in zip(ours, ref, strict=True):
                assert abs(float((o - r).xreplace(point))) < 1e-12, (seq, o, r)


def test_inertia_tensors_and_rotation_checks() -> None:
    a, b, c, d, e, f = sp.symbols("a b c d e f")
    assert rigid3d.inertia_matrix((a, b, c)) == sp.diag(a, b, c)
    assert rigid3d.inertia_matrix((a, b, c, d, e, f)) == sp.Matrix(
        [[a, d, f], [d, b, e], [f, e, c]]
    )
    with pytest.raises(ValueError):
        rigid3d.inertia_matrix((a, b))
    with pytest.raises(ValueError):
        rigid3d.sequence_rotation("ZZX", (a, b, c))
    with pytest.raises(ValueError):
        rigid3d.sequence_rotation("ZXZ", (a, b))
    th = sp.Symbol("theta", real=True)
    assert rigid3d.rotation_problem(rigid3d.sequence_rotation("ZYX", (th, 2 * th, a))) is None
    assert rigid3d.rotation_problem(sp.eye(3)) is None
    stretched = sp.Matrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]])
    assert "not orthogonal" in (rigid3d.rotation_problem(stretched) or "")
    mirror = sp.Matrix([[-1, 0, 0], [0, 1, 0], [0, 0, 1]])
    assert "determinant" in (rigid3d.rotation_problem(mirror) or "")
    assert rigid3d.axis_rotation("x", th) == sp.Matrix(
        [[1, 0, 0], [0, sp.cos(th), -sp.sin(th)], [0, sp.sin(th), sp.cos(th)]]
    )
    assert rigid3d.axis_rotation("Y", th) == sp.Matrix(
        [[sp.cos(th), 0, sp.sin(th)], [0, 1, 0], [-sp.sin(th), 0, sp.cos(th)]]
    )


def test_body_kinetic_energies() -> None:
    d = derived(TOP, solve="never")
    s = N(d)
    (top,) = d.system.rigid_bodies
    th = s.theta
    trans = s.M * s.l**2 * (s.theta_dot**2 + s.phi_dot**2 * sp.sin(th) ** 2) / 2
    assert same(rigid3d.translational_kinetic_energy(top, d.state), trans)
    rot = (
        s.I1 * (s.theta_dot**2 + s.phi_dot**2 * sp.sin(th) ** 2) / 2
        + s.I3 * (s.psi_dot + s.phi_dot * sp.cos(th)) ** 2 / 2
    )
    assert same(rigid3d.rotational_kinetic_energy(top, d.state), rot)
    assert same(rigid3d.body_kinetic_energy(top, d.state), trans + rot)
    assert same(rigid3d.rotational_energy(d.system), rot)
    assert set(rigid3d.rotation_matrices(d.system)) == {"top"}
    assert rigid3d.rotation_matrix(top) is top.rotation
    planar = derived(CART_PENDULUM).system.bodies[0]
    assert rigid3d.rotational_kinetic_energy(planar, d.state) == 0
    assert rigid3d.body_angular_velocity(planar, d.state) is None
    for e in (sp.sin(th) ** 2 * s.M + sp.cos(th) ** 2 * s.M, s.M * (1 - sp.cos(th) ** 2)):
        assert same(rigid3d.short(e), e)
    assert rigid3d.short(s.M * sp.sin(th) ** 2 + s.M * sp.cos(th) ** 2) == s.M


def test_energy_function_when_t_is_not_a_quadratic_form() -> None:
    # T with a term linear in the velocities and none free of them: h = T₂ + U ≠ T + U
    linear = """
coordinates: [x, y]
parameters: [m, b, k]
kinetic: m*(x_dot**2 + y_dot**2)/2 + b*x*y_dot
potential: k*x**2/2
"""
    s = N(derived(linear))
    h, total = quantities(linear)["h"]
    assert total is False
    assert same(h, s.m * (s.x_dot**2 + s.y_dot**2) / 2 + s.k * s.x**2 / 2)
    # T quartic in the velocity (M depends on it): h = Σ q'∂L/∂q' − L = m x'²/2 + 3 e x'⁴/4 + U
    quartic = """
coordinates: [x]
parameters: [m, e, k]
kinetic: m*x_dot**2/2 + e*x_dot**4/4
potential: k*x**2/2
"""
    s = N(derived(quartic))
    h, total = quantities(quartic)["h"]
    assert total is False
    assert same(h, s.m * s.x_dot**2 / 2 + 3 * s.e * s.x_dot**4 / 4 + s.k * s.x**2 / 2)


def test_energy_function_left_undecided_past_the_budget(monkeypatch: pytest.MonkeyPatch) -> None:
    # a tube turning at omega: T at rest is m ω² r²/2, too large to decide with a budget of 1
    from lagrange_cli import conserved

    monkeypatch.setattr(conserved, "TIDY_BUDGET", 1)
    text = """
coordinates: [r]
parameters: [m, omega]
particles:
  bead: {mass: m, position: ['r*cos(omega*t)', 'r*sin(omega*t)']}
"""
    report = conserved.conserved_quantities(derived(text))
    (h,) = report.quantities
    assert h.name == "h" and h.equals_total_energy is None
    s = N(derived(text))
    assert same(h.expression, s.m * (s.r_dot**2 - s.omega**2 * s.r**2) / 2)


def test_hamiltonian_of_a_lagrangian_solved_for_the_velocity() -> None:
    # L = m exp(x') − k x²/2: p = m exp(x'), x' = log(p/m), H = p log(p/m) − p + k x²/2, p' = −k x
    text = """
coordinates: [x]
parameters: [m, k]
kinetic: m*exp(x_dot)
potential: k*x**2/2
"""
    d = derived(text)
    s = N(d)
    (p,) = momenta(d)
    assert_hamiltonian(
        d,
        p * sp.log(p / s.m) - p + s.k * s.x**2 / 2,
        [sp.log(p / s.m)],
        [-s.k * s.x],
        [s.m * sp.exp(s.x_dot)],
    )
