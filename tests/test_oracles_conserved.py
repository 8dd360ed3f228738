"""Conserved quantities: every claim the tool makes, against hand-derived references.

``conserved.conserved_quantities`` claims that a cyclic coordinate's momentum p_q = ∂L/∂q̇ is
conserved, that the energy function h = Σ q̇ ∂L/∂q̇ − L is (and whether h = T + U), and, when it
claims nothing, says why. Each claim is checked twice, against references that do not come from
the code under test:

- the value, derived on paper in the comment above each system (Goldstein §2.6–2.7);
- dC/dt = 0 along the equations of motion, which :func:`rate` builds here from a Lagrangian
  written out by hand (Euler–Lagrange with the forces Q, Rayleigh's R and the constraints as
  multipliers, solved at points that satisfy the constraints). Where the tool says a quantity is
  *not* conserved, the same rate is non-zero.

The reasons and remarks are printed to the user, so their words are checked as written here; the
section that prints them (text, LaTeX, JSON) is checked against hand-written forms of a small
case. Every test is quick: the file runs against every mutant of ``conserved.py``.
"""

from __future__ import annotations

import random
from collections.abc import Sequence

import pytest
import sympy as sp
from oracles import POLAR, N

from lagrange_cli import conserved
from lagrange_cli.conserved import conserved_quantities, derive_sections, letters, section
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import parse_system
from lagrange_cli.simplification import ops

pytestmark = pytest.mark.core

_CACHE: dict[str, Derivation] = {}


def derived(text: str) -> Derivation:
    if text not in _CACHE:
        _CACHE[text] = derive(parse_system(text, "<conserved>"))
    return _CACHE[text]


def _number(name: str, k: int) -> sp.Float:
    rng = random.Random(f"{name}/{k}")
    return sp.Float(rng.uniform(0.35, 1.65) * rng.choice((1, -1)), 30)


def same(a: sp.Expr, b: sp.Expr) -> bool:
    """Equal values at three points of all their symbols (a wrong sign or factor never is)."""
    a, b = sp.sympify(a), sp.sympify(b)
    for k in range(3):
        point = {s: _number(s.name, k) for s in a.free_symbols | b.free_symbols}
        u, v = complex(a.xreplace(point).evalf(30)), complex(b.xreplace(point).evalf(30))
        if not abs(u - v) <= 1e-20 * max(1.0, abs(u), abs(v)):
            return False
    return True


def rate(
    d: Derivation,
    C: sp.Expr,
    L: sp.Expr,
    *,
    Q: Sequence[sp.Expr] = (),
    R: sp.Expr = sp.S.Zero,
    g: Sequence[sp.Expr] = (),
    solve_for: Sequence[sp.Symbol] = (),
) -> list[float]:
    """dC/dt along the motion of L at two points, from the equations written out here.

    Euler–Lagrange with generalized forces Q, Rayleigh's function R and constraints g = a·q̇ + b
    = 0 (a holonomic f(q, t) = 0 enters as ḟ): M q̈ = F + aᵀλ, a·q̈ + ∂g/∂q·q̇ + ∂g/∂t = 0, where
    M = ∂²L/∂q̇², F = ∂L/∂q − ∂²L/∂q̇∂q q̇ − ∂²L/∂q̇∂t + Q − ∂R/∂q̇. At each point the
    velocities ``solve_for`` are chosen so that every g vanishes.
    """
    st = d.state
    q, v, t = list(st.q), list(st.qd), st.time
    n = len(q)
    Q = list(Q) or [sp.S.Zero] * n
    M = sp.Matrix(n, n, lambda i, j: sp.diff(L, v[i], v[j]))
    F = [
        sp.diff(L, q[i])
        - sum(sp.diff(L, v[i], q[j]) * v[j] for j in range(n))
        - sp.diff(L, v[i], t)
        + Q[i]
        - sp.diff(R, v[i])
        for i in range(n)
    ]
    A = sp.Matrix(len(g), n, lambda k, i: sp.diff(g[k], v[i]))
    c = [sum(sp.diff(gk, q[j]) * v[j] for j in range(n)) + sp.diff(gk, t) for gk in g]
    out = []
    for k in range(2):
        free = (C.free_symbols | L.free_symbols | M.free_symbols | A.free_symbols) | set(q) | {t}
        for e in (*F, *g, *c):
            free |= e.free_symbols
        point = {s: _number(s.name, k) for s in free - set(solve_for)}
        if g:  # g is linear in the velocities solved for: G w = −g(w = 0)
            at = [gk.xreplace(point) for gk in g]
            G = sp.Matrix([[sp.diff(r, w) for w in solve_for] for r in at])
            rest = sp.Matrix([r.xreplace({w: 0 for w in solve_for}) for r in at])
            held = G.evalf(30).LUsolve(-rest.evalf(30))
            point.update(zip(solve_for, held, strict=True))
        m = len(g)
        big = sp.zeros(n + m, n + m)
        big[:n, :n] = M.xreplace(point)
        big[:n, n:] = -A.T.xreplace(point)
        big[n:, :n] = A.xreplace(point)
        rhs = sp.Matrix([*(f.xreplace(point) for f in F), *(-ck.xreplace(point) for ck in c)])
        qdd = big.evalf(30).LUsolve(rhs.evalf(30))[:n]
        dC = sum(sp.diff(C, q[j]) * v[j] + sp.diff(C, v[j]) * qdd[j] for j in range(n))
        dC += sp.diff(C, t)
        out.append(float(sp.sympify(dC).xreplace(point).evalf(30)))
    return out


def conserved_along(*rates: float) -> bool:
    return all(abs(r) < 1e-20 for r in rates)


def drifts(*rates: float) -> bool:
    return any(abs(r) > 1e-3 for r in rates)


def found(text: str) -> dict[str, conserved.Conserved]:
    return {c.name: c for c in conserved_quantities(derived(text)).quantities}


def remarks(text: str) -> tuple[str, ...]:
    return conserved_quantities(derived(text)).remarks


#: The reason given when nothing spoils the energy.
PLAIN = "L does not depend on time, and no dissipation, force or moving constraint acts"
TOTAL = "; h = T + U, the total energy"
NOT_QUADRATIC = "; h ≠ T + U, because T is not a quadratic form in the velocities alone"


def cyclic_reason(q: str) -> str:
    return f"{q} is cyclic: L does not depend on {q} and no force acts on it"


# -- the systems --------------------------------------------------------------------------------

#: A free particle in a plane: L = m (ẋ² + ẏ²)/2, both coordinates cyclic.
PLANE = """
coordinates: [x, y]
parameters: [m, F, c, k, u, omega, q, B]
particles:
  p: {mass: m, position: [x, y]}
"""

#: POLAR with a term the tidying cannot remove: the wrapped angle atan2(sin φ, cos φ) = φ − 2πn
#: minus φ is constant between its jumps, so φ stays cyclic though it is still written in L.
WRAPPED = """
coordinates: [r, phi]
parameters: [m, k, c]
particles:
  p: {mass: m, position: ['r*cos(phi)', 'r*sin(phi)']}
potential: k*r**2/2 + c*(atan2(sin(phi), cos(phi)) - phi)
"""

#: A bead in a tube turning at the fixed rate ω: L = m (ṙ² + ω² r²)/2 (T₀ = m ω² r²/2 ≠ 0), so
#: h = ṙ ∂L/∂ṙ − L = m (ṙ² − ω² r²)/2 = T₂ − T₀ ≠ T + U.
TUBE = """
coordinates: [r]
parameters: [m, omega]
particles:
  bead: {mass: m, position: ['r*cos(omega*t)', 'r*sin(omega*t)']}
"""

#: T with a part linear in the velocities (a magnetic field in the Landau gauge):
#: L = m (ẋ² + ẏ²)/2 + b x ẏ − k x²/2. y is cyclic: p_y = m ẏ + b x; h = m (ẋ² + ẏ²)/2 + k x²/2.
LINEAR = """
coordinates: [x, y]
parameters: [m, b, k]
kinetic: m*(x_dot**2 + y_dot**2)/2 + b*x*y_dot
potential: k*x**2/2
"""

#: T quartic in the velocity: L = m ẋ²/2 + e ẋ⁴/4 − k x²/2, h = m ẋ²/2 + 3 e ẋ⁴/4 + k x²/2.
QUARTIC = """
coordinates: [x]
parameters: [m, e, k]
kinetic: m*x_dot**2/2 + e*x_dot**4/4
potential: k*x**2/2
"""

#: A charge in a constant field B along z, through the potential U = −q B (x ẏ − y ẋ)/2:
#: L = m (ẋ² + ẏ²)/2 + q B (x ẏ − y ẋ)/2 and h = m (ẋ² + ẏ²)/2 = T ≠ T + U.
STATIC_FIELD = """
coordinates: [x, y]
parameters: [m, q, B]
particles:
  p: {mass: m, position: [x, y]}
potential: -q*B*(x*y_dot - y*x_dot)/2
"""

#: The guiding-centre Lagrangian of a charge in crossed fields (the massless limit), first order
#: in the velocities: L = q B x ẏ + q E y. ẋ is not in L; its equations q B ẏ = 0, q B ẋ = q E
#: are the E×B drift, and h = ẏ q B x − L = −q E y (M = 0: no accelerations).
GUIDING_CENTRE = """
coordinates: [x, y]
parameters: [q, B, E]
kinetic: q*B*x*y_dot
potential: -q*E*y
"""

#: A spring whose frame is shaken: L = m (ẋ − a w sin w t)²/2 − k x²/2 depends on t.
SHAKEN = """
coordinates: [x]
parameters: [m, a, w, k]
kinetic: m*(x_dot - a*w*sin(w*t))**2/2
potential: k*x**2/2
"""

#: An oscillator with a clock term the tidying cannot remove: atan2(sin w t, cos w t) − w t is
#: constant between its jumps, so t is written in L but ∂L/∂t = 0; h = m ẋ²/2 + U.
CLOCK = """
coordinates: [x]
parameters: [m, k, c, w]
particles:
  p: {mass: m, position: [x]}
potential: k*x**2/2 + c*(atan2(sin(w*t), cos(w*t)) - w*t)
"""

#: A free rotor driven by a torque: L = I φ̇²/2, Q_φ = τ; φ is cyclic but p_φ grows.
ROTOR = """
coordinates: [phi]
parameters: [I, tau]
kinetic: I*phi_dot**2/2
forces: {phi: tau}
"""

#: The Chaplygin sled: L = m [(ẋ − a θ̇ sin θ)² + (ẏ + a θ̇ cos θ)²]/2 + J θ̇²/2 with the blade
#: condition g = −ẋ sin θ + ẏ cos θ = 0 (b = 0): h = T; x and y are cyclic in L, but the
#: blade's force λ (−sin θ, cos θ) acts along them.
SLED = """
coordinates: [x, y, theta]
parameters: [m, J, a]
rigid_bodies:
  sled: {mass: m, position: [x + a*cos(theta), y + a*sin(theta)], inertia: J, angle: theta}
velocity_constraints:
  - -x_dot*sin(theta) + y_dot*cos(theta)
"""

#: A skate whose blade is turned at the fixed rate ω: g = −ẋ sin ω t + ẏ cos ω t = 0. a depends
#: on t but b = 0: the blade's force stays perpendicular to the velocity, h = m (ẋ² + ẏ²)/2.
STEERED = (
    PLANE
    + """
velocity_constraints:
  - -x_dot*sin(omega*t) + y_dot*cos(omega*t)
"""
)

#: A pendulum on a cart that a belt drives at the speed u: g = ṡ − u (b = −u ≠ 0). s is cyclic
#: in L = (M + m) ṡ²/2 + m l cos θ ṡ θ̇ + m l² θ̇²/2 + m g l cos θ, but the belt's force λ acts
#: along it and does the work λ u.
BELT = """
coordinates: [s, theta]
parameters: [M, m, l, g, u]
particles:
  cart: {mass: M, position: [s, 0]}
  bob: {mass: m, position: ['s + l*sin(theta)', '-l*cos(theta)']}
potential: -m*g*l*cos(theta)
velocity_constraints: ['s_dot - u']
"""

#: A bead on a wire turning at ω through the origin: f = x sin ω t − y cos ω t = 0 moves.
TURNING_WIRE = (
    PLANE
    + """
constraints: ['x*sin(omega*t) - y*cos(omega*t)']
"""
)


def plane_L(s: N) -> sp.Expr:
    return s.m * (s.x_dot**2 + s.y_dot**2) / 2


# -- cyclic momenta -----------------------------------------------------------------------------


def test_a_free_particle_conserves_both_momenta_and_its_energy() -> None:
    d = derived(PLANE)
    s = N(d)
    got = found(PLANE)
    assert list(got) == ["p_x", "p_y", "h"]
    assert same(got["p_x"].expression, s.m * s.x_dot)
    assert same(got["p_y"].expression, s.m * s.y_dot)
    assert same(got["h"].expression, plane_L(s))
    assert got["p_x"].reason == cyclic_reason("x") and got["p_y"].reason == cyclic_reason("y")
    assert got["p_x"].kind == "momentum" and got["p_x"].equals_total_energy is None
    assert got["h"].kind == "energy" and got["h"].equals_total_energy is True
    assert got["h"].reason == PLAIN + TOTAL
    assert remarks(PLANE) == ()
    for c in got.values():
        assert conserved_along(*rate(d, c.expression, plane_L(s)))


def test_the_cyclic_angle_of_a_central_force() -> None:
    # r is in L (∂L/∂r = m r φ̇² − k r ≠ 0): only p_φ = m r² φ̇ and h = T + U
    d = derived(POLAR)
    s = N(d)
    L = s.m * (s.r_dot**2 + s.r**2 * s.phi_dot**2) / 2 - s.k * s.r**2 / 2
    got = found(POLAR)
    assert list(got) == ["p_phi", "h"]
    assert same(got["p_phi"].expression, s.m * s.r**2 * s.phi_dot)
    assert same(got["h"].expression, L + s.k * s.r**2)
    for c in got.values():
        assert conserved_along(*rate(d, c.expression, L))
    assert drifts(*rate(d, s.m * s.r_dot, L))  # p_r is not conserved


def test_a_coordinate_still_written_in_l_is_cyclic_when_its_derivative_vanishes() -> None:
    d = derived(WRAPPED)
    s = N(d)
    assert s.phi in d.lagrangian.free_symbols
    wrap = s.c * (sp.atan2(sp.sin(s.phi), sp.cos(s.phi)) - s.phi)
    L = s.m * (s.r_dot**2 + s.r**2 * s.phi_dot**2) / 2 - s.k * s.r**2 / 2 - wrap
    got = found(WRAPPED)
    assert list(got) == ["p_phi", "h"]
    assert same(got["p_phi"].expression, s.m * s.r**2 * s.phi_dot)
    assert same(got["h"].expression, L + 2 * (s.k * s.r**2 / 2 + wrap))
    assert got["h"].equals_total_energy is True
    for c in got.values():
        assert conserved_along(*rate(d, c.expression, L))


def test_the_size_budget_of_the_cyclic_test(monkeypatch: pytest.MonkeyPatch) -> None:
    # a coordinate written in an L larger than the budget is taken to be really there; one that
    # is not written in L is cyclic at any size; the budget is inclusive
    size = ops(derived(WRAPPED).lagrangian)
    monkeypatch.setattr(conserved, "CYCLIC_BUDGET", size)
    assert list(found(WRAPPED)) == ["p_phi", "h"]
    monkeypatch.setattr(conserved, "CYCLIC_BUDGET", size - 1)
    assert list(found(WRAPPED)) == ["h"]
    monkeypatch.setattr(conserved, "CYCLIC_BUDGET", 0)
    assert list(found(POLAR)) == ["p_phi", "h"]


def test_a_momentum_with_a_velocity_term_of_the_coordinates() -> None:
    # LINEAR: p_y = ∂L/∂ẏ = m ẏ + b x (a canonical, not a kinetic, momentum)
    d = derived(LINEAR)
    s = N(d)
    L = s.m * (s.x_dot**2 + s.y_dot**2) / 2 + s.b * s.x * s.y_dot - s.k * s.x**2 / 2
    got = found(LINEAR)
    assert list(got) == ["p_y", "h"]
    assert same(got["p_y"].expression, s.m * s.y_dot + s.b * s.x)
    assert conserved_along(*rate(d, got["p_y"].expression, L))
    assert drifts(*rate(d, s.m * s.y_dot, L))  # the kinetic momentum is not conserved


def test_a_constant_force_makes_a_coordinate_not_cyclic() -> None:
    # U = −x (a unit force along x): ∂L/∂x = 1, ṗ_x = 1; y stays cyclic
    text = PLANE + "potential: -x\n"
    d = derived(text)
    s = N(d)
    got = found(text)
    assert list(got) == ["p_y", "h"]
    assert drifts(*rate(d, s.m * s.x_dot, plane_L(s) + s.x))
    assert same(got["h"].expression, plane_L(s) - s.x)


def test_a_force_damping_or_constraint_on_a_cyclic_coordinate_stops_its_momentum() -> None:
    s = N(derived(PLANE))
    L = plane_L(s)
    pushed = PLANE + "forces: {x: F}\n"
    assert list(found(pushed)) == ["p_y"]
    assert remarks(pushed) == (
        "p_x is not conserved: x is cyclic, but a generalized force acts on it",
        "h is not conserved: a generalized force acts on x",
    )
    Q = [s.F, 0]
    assert drifts(*rate(derived(pushed), s.m * s.x_dot, L, Q=Q))
    assert drifts(*rate(derived(pushed), L, L, Q=Q))
    assert conserved_along(*rate(derived(pushed), s.m * s.y_dot, L, Q=Q))

    damped = PLANE + "dissipation: c*y_dot**2/2\n"
    assert list(found(damped)) == ["p_x"]
    assert remarks(damped) == (
        "p_y is not conserved: y is cyclic, but it is damped",
        "h is not conserved: the system is damped (R ≠ 0)",
    )
    R = s.c * s.y_dot**2 / 2
    assert conserved_along(*rate(derived(damped), s.m * s.x_dot, L, R=R))
    assert drifts(*rate(derived(damped), s.m * s.y_dot, L, R=R))

    both = PLANE + "forces: {x: F}\ndissipation: c*x_dot**2/2\n"
    assert list(found(both)) == ["p_y"]
    assert remarks(both) == (
        "p_x is not conserved: x is cyclic, but a generalized force acts on it and it is damped",
        "h is not conserved: the system is damped (R ≠ 0); a generalized force acts on x",
    )

    # the particle on the fixed line y = x: the line's force acts along x and y, h is conserved
    line = PLANE + "constraints: ['x - y']\n"
    got = found(line)
    assert list(got) == ["h"]
    assert remarks(line) == (
        "p_x is not conserved: x is cyclic, but a constraint involves it",
        "p_y is not conserved: y is cyclic, but a constraint involves it",
    )
    g = [s.x_dot - s.y_dot]
    d = derived(line)
    assert got["h"].reason == PLAIN + TOTAL
    assert conserved_along(*rate(d, got["h"].expression, L, g=g, solve_for=[s.y_dot]))
    assert drifts(*rate(d, s.m * s.x_dot, L + s.x, g=g, solve_for=[s.y_dot]))


# -- the energy function ------------------------------------------------------------------------


def test_work_free_forces_leave_the_energy_conserved() -> None:
    # the Lorentz force of a field B along z as generalized forces, Q = q B (ẏ, −ẋ): its power
    # Q·q̇ = q B (ẏ ẋ − ẋ ẏ) = 0, so h = T + U with U = −q E y is conserved, though Q acts on x
    text = PLANE.replace("[m, F,", "[m, E, F,") + (
        "potential: -q*E*y\nforces: {x: q*B*y_dot, y: -q*B*x_dot}\n"
    )
    d = derived(text)
    s = N(d)
    L = plane_L(s) + s.q * s.E * s.y
    Q = [s.q * s.B * s.y_dot, -s.q * s.B * s.x_dot]
    got = found(text)
    assert list(got) == ["h"]
    h = got["h"]
    assert same(h.expression, plane_L(s) - s.q * s.E * s.y) and h.equals_total_energy is True
    assert h.reason == (
        "L does not depend on time, no dissipation or moving constraint acts, and the generalized"
        " forces on x, y do no work (Σ Q·q̇ = 0)" + TOTAL
    )
    assert remarks(text) == (
        "p_x is not conserved: x is cyclic, but a generalized force acts on it",
    )
    assert conserved_along(*rate(d, h.expression, L, Q=Q))
    # a force along the velocity does work: a drag Q_x = −c ẋ
    drag = PLANE + "forces: {x: -c*x_dot}\n"
    assert list(found(drag)) == ["p_y"]
    assert remarks(drag)[-1] == "h is not conserved: a generalized force acts on x"
    assert drifts(*rate(derived(drag), plane_L(s), plane_L(s), Q=[-s.c * s.x_dot, 0]))


def test_explicit_time_spoils_the_energy() -> None:
    d = derived(SHAKEN)
    s = N(d)
    L = s.m * (s.x_dot - s.a * s.w * sp.sin(s.w * s.t)) ** 2 / 2 - s.k * s.x**2 / 2
    assert found(SHAKEN) == {}
    assert remarks(SHAKEN) == ("h is not conserved: L depends explicitly on time",)
    h = s.x_dot * sp.diff(L, s.x_dot) - L
    assert drifts(*rate(d, h, L))  # dh/dt = −∂L/∂t ≠ 0


def test_time_written_in_l_without_a_dependence_on_it() -> None:
    d = derived(CLOCK)
    s = N(d)
    assert s.t in d.lagrangian.free_symbols
    U = s.k * s.x**2 / 2 + s.c * (sp.atan2(sp.sin(s.w * s.t), sp.cos(s.w * s.t)) - s.w * s.t)
    L = s.m * s.x_dot**2 / 2 - U
    got = found(CLOCK)
    assert list(got) == ["h"]
    assert same(got["h"].expression, s.m * s.x_dot**2 / 2 + U)
    assert got["h"].reason == PLAIN + TOTAL
    assert conserved_along(*rate(d, got["h"].expression, L))


def test_a_constraint_that_moves_does_work() -> None:
    # dh/dt = λ ∂f/∂t ≠ 0 on the turning wire; p_x, p_y are stopped by the constraint
    d = derived(TURNING_WIRE)
    s = N(d)
    assert found(TURNING_WIRE) == {}
    assert remarks(TURNING_WIRE) == (
        "p_x is not conserved: x is cyclic, but a constraint involves it",
        "p_y is not conserved: y is cyclic, but a constraint involves it",
        "h is not conserved: a constraint moves with time",
    )
    f = s.x * sp.sin(s.omega * s.t) - s.y * sp.cos(s.omega * s.t)
    g = [s.x_dot * sp.diff(f, s.x) + s.y_dot * sp.diff(f, s.y) + sp.diff(f, s.t)]
    assert drifts(*rate(d, plane_L(s), plane_L(s), g=g, solve_for=[s.y_dot]))


def test_every_reason_the_energy_is_not_conserved_is_given_in_order() -> None:
    text = TURNING_WIRE + (
        "kinetic: m*t*x_dot**2/2\ndissipation: c*y_dot**2/2\nforces: {x: F}\n"
        "velocity_constraints: ['x_dot - u']\n"
    )
    assert remarks(text)[-1] == (
        "h is not conserved: L depends explicitly on time; the system is damped (R ≠ 0);"
        " a generalized force acts on x; a constraint moves with time; a velocity constraint"
        " a·q̇ + b = 0 has a part b ≠ 0 without velocities, so its force does work (power −λ·b)"
    )


def test_velocity_constraints_without_a_free_part_do_no_work() -> None:
    d = derived(SLED)
    s = N(d)
    th = s.theta
    T = s.m * ((s.x_dot - s.a * s.theta_dot * sp.sin(th)) ** 2) / 2
    T += s.m * (s.y_dot + s.a * s.theta_dot * sp.cos(th)) ** 2 / 2 + s.J * s.theta_dot**2 / 2
    g = [-s.x_dot * sp.sin(th) + s.y_dot * sp.cos(th)]
    got = found(SLED)
    assert list(got) == ["h"]
    h = got["h"]
    assert same(h.expression, T) and h.equals_total_energy is True
    assert h.reason == (
        PLAIN + "; the velocity constraints a·q̇ = 0 have no part without velocities (b = 0), so"
        " their forces do no work (power λ·a·q̇ = 0)" + TOTAL
    )
    assert remarks(SLED) == (
        "p_x is not conserved: x is cyclic, but a velocity constraint involves its velocity"
        " (its force acts along x)",
        "p_y is not conserved: y is cyclic, but a velocity constraint involves its velocity"
        " (its force acts along y)",
    )
    assert conserved_along(*rate(d, h.expression, T, g=g, solve_for=[s.y_dot]))
    p_x = sp.diff(T, s.x_dot)
    assert drifts(*rate(d, p_x, T, g=g, solve_for=[s.y_dot]))


def test_a_velocity_constraint_turned_with_time_still_does_no_work() -> None:
    d = derived(STEERED)
    s = N(d)
    g = [-s.x_dot * sp.sin(s.omega * s.t) + s.y_dot * sp.cos(s.omega * s.t)]
    got = found(STEERED)
    assert list(got) == ["h"]
    assert same(got["h"].expression, plane_L(s))
    assert got["h"].reason == (
        PLAIN + "; the velocity constraints a·q̇ = 0 have no part without velocities (b = 0), so"
        " their forces do no work (power λ·a·q̇ = 0), though a depends on time" + TOTAL
    )
    assert conserved_along(*rate(d, got["h"].expression, plane_L(s), g=g, solve_for=[s.y_dot]))


def test_a_velocity_constraint_with_a_free_part_does_work() -> None:
    d = derived(BELT)
    s = N(d)
    th = s.theta
    T = (s.M + s.m) * s.s_dot**2 / 2 + s.m * s.l * sp.cos(th) * s.s_dot * s.theta_dot
    T += s.m * s.l**2 * s.theta_dot**2 / 2
    L = T + s.m * s.g * s.l * sp.cos(th)
    g = [s.s_dot - s.u]
    assert found(BELT) == {}
    assert remarks(BELT) == (
        "p_s is not conserved: s is cyclic, but a velocity constraint involves its velocity"
        " (its force acts along s)",
        "h is not conserved: a velocity constraint a·q̇ + b = 0 has a part b ≠ 0 without"
        " velocities, so its force does work (power −λ·b)",
    )
    h = T - s.m * s.g * s.l * sp.cos(th)
    assert drifts(*rate(d, h, L, g=g, solve_for=[s.s_dot]))
    assert drifts(*rate(d, sp.diff(L, s.s_dot), L, g=g, solve_for=[s.s_dot]))
    # a cyclic coordinate whose velocity the belt does not involve keeps its momentum
    text = PLANE + "velocity_constraints: ['x_dot - u']\n"
    assert list(found(text)) == ["p_y"]


# -- h and T + U --------------------------------------------------------------------------------


def test_energy_function_of_a_turning_tube_is_not_the_total_energy() -> None:
    d = derived(TUBE)
    s = N(d)
    L = s.m * (s.r_dot**2 + s.omega**2 * s.r**2) / 2
    (h,) = found(TUBE).values()
    reference = s.m * (s.r_dot**2 - s.omega**2 * s.r**2) / 2
    assert same(h.expression, reference)
    assert not same(h.expression, d.kinetic + d.potential)
    assert h.kind == "energy" and h.equals_total_energy is False
    assert h.reason == PLAIN + NOT_QUADRATIC
    assert conserved_along(*rate(d, h.expression, L))
    # shown reduced: no longer than the form written here
    assert sp.count_ops(h.expression) <= sp.count_ops(reference)


def test_energy_function_when_t_has_a_part_linear_in_the_velocities() -> None:
    d = derived(LINEAR)
    s = N(d)
    L = s.m * (s.x_dot**2 + s.y_dot**2) / 2 + s.b * s.x * s.y_dot - s.k * s.x**2 / 2
    h = found(LINEAR)["h"]
    assert same(h.expression, s.m * (s.x_dot**2 + s.y_dot**2) / 2 + s.k * s.x**2 / 2)
    assert h.equals_total_energy is False and h.reason == PLAIN + NOT_QUADRATIC
    assert conserved_along(*rate(d, h.expression, L))


def test_energy_function_when_t_is_quartic_in_the_velocity() -> None:
    d = derived(QUARTIC)
    s = N(d)
    L = s.m * s.x_dot**2 / 2 + s.e * s.x_dot**4 / 4 - s.k * s.x**2 / 2
    h = found(QUARTIC)["h"]
    assert same(h.expression, s.m * s.x_dot**2 / 2 + 3 * s.e * s.x_dot**4 / 4 + s.k * s.x**2 / 2)
    assert h.equals_total_energy is False and h.reason == PLAIN + NOT_QUADRATIC
    assert conserved_along(*rate(d, h.expression, L))


def test_energy_function_of_a_velocity_dependent_potential() -> None:
    d = derived(STATIC_FIELD)
    s = N(d)
    L = plane_L(s) + s.q * s.B * (s.x * s.y_dot - s.y * s.x_dot) / 2
    got = found(STATIC_FIELD)
    assert list(got) == ["h"]
    h = got["h"]
    assert same(h.expression, plane_L(s)) and h.equals_total_energy is False
    assert h.reason == PLAIN + "; h ≠ T + U, because the potential depends on the velocities"
    assert conserved_along(*rate(d, h.expression, L))


def test_energy_function_of_a_lagrangian_first_order_in_the_velocities() -> None:
    d = derived(GUIDING_CENTRE)
    s = N(d)
    got = found(GUIDING_CENTRE)
    assert list(got) == ["h"]
    h = got["h"]
    assert same(h.expression, -s.q * s.E * s.y)
    assert h.equals_total_energy is False and h.reason == PLAIN + NOT_QUADRATIC
    # along the drift (ẏ = 0 from x's equation q B ẏ = 0): dh/dt = −q E ẏ = 0
    assert same(sp.diff(h.expression, s.y), -s.q * s.E) and sp.diff(h.expression, s.x) == 0


# -- the size budget of the tidying -------------------------------------------------------------


def test_past_the_budget_h_is_shown_as_computed_and_left_undecided(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(conserved, "TIDY_BUDGET", 1)
    d = derived(TUBE)
    s = N(d)
    (h,) = found(TUBE).values()
    assert h.equals_total_energy is None
    assert h.reason == PLAIN + "; whether h = T + U was not decided (large expressions)"
    L = d.lagrangian
    assert h.expression == s.r_dot * sp.diff(L, s.r_dot) - L  # as computed, not tidied
    assert same(h.expression, s.m * (s.r_dot**2 - s.omega**2 * s.r**2) / 2)
    # T's linear part undecided: LINEAR's T(−q̇) ≠ T(q̇) is too large to test
    assert found(LINEAR)["h"].equals_total_energy is None
    # ∂L/∂t too large to test: the energy is not claimed
    assert remarks(SHAKEN) == ("h is not conserved: L may depend on time",)


def test_the_tidying_budget_is_inclusive(monkeypatch: pytest.MonkeyPatch) -> None:
    d = derived(TUBE)
    s = N(d)
    L = d.lagrangian
    raw = s.r_dot * sp.diff(L, s.r_dot) - L
    monkeypatch.setattr(conserved, "TIDY_BUDGET", ops(raw))
    (h,) = found(TUBE).values()
    assert h.expression != raw and same(h.expression, raw)
    # T at rest, m ω² r²/2, exactly at the budget is still decided non-zero
    monkeypatch.setattr(conserved, "TIDY_BUDGET", ops(d.kinetic.xreplace({s.r_dot: 0})))
    (h,) = found(TUBE).values()
    assert h.equals_total_energy is False


# -- the section printed by `lagrange derive` ---------------------------------------------------


def test_the_section_in_text() -> None:
    d = derived(POLAR)
    s = N(d)
    out = section(conserved_quantities(d), d, "text")
    assert out.title == "Conserved quantities"
    assert [(lhs, remark) for lhs, _, remark in out.rows] == [("p_φ", ""), ("h", "")]
    assert same(out.rows[0][1], s.m * s.r**2 * s.phi_dot)
    assert out.text_notes == (
        "p_φ: φ is cyclic: L does not depend on φ and no force acts on it",
        "h: " + PLAIN + TOTAL,
    )


def test_the_section_in_latex_says_why_in_a_short_remark() -> None:
    d = derived(POLAR)
    out = section(conserved_quantities(d), d, "latex")
    assert [(lhs, remark) for lhs, _, remark in out.rows] == [
        ("p_{\\phi}", "\\text{(}\\phi\\text{ cyclic)}"),
        ("h", "\\text{(energy function, } h = T + U\\text{)}"),
    ]
    tube = derived(TUBE)
    ((_, _, remark),) = section(conserved_quantities(tube), tube, "latex").rows
    assert remark == "\\text{(energy function, } h \\neq T + U\\text{)}"


def test_the_section_in_latex_says_nothing_of_an_undecided_relation(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(conserved, "TIDY_BUDGET", 1)
    d = derived(TUBE)
    ((lhs, _, remark),) = section(conserved_quantities(d), d, "latex").rows
    assert (lhs, remark) == ("h", "")


def test_the_section_in_json() -> None:
    d = derived(POLAR)
    s = N(d)
    out = section(conserved_quantities(d), d, "json")
    momentum, energy = out.json["conserved"]
    assert momentum == {
        "name": "p_phi",
        "expression": momentum["expression"],
        "reason": cyclic_reason("phi"),
        "kind": "momentum",
    }
    assert energy == {
        "name": "h",
        "expression": energy["expression"],
        "reason": PLAIN + TOTAL,
        "kind": "energy",
        "equals_total_energy": True,
    }
    names = {str(x): x for x in s.table.values()}
    assert same(sp.parse_expr(momentum["expression"], local_dict=names), s.m * s.r**2 * s.phi_dot)
    T = s.m * (s.r_dot**2 + s.r**2 * s.phi_dot**2) / 2
    assert same(sp.parse_expr(energy["expression"], local_dict=names), T + s.k * s.r**2 / 2)


def test_the_section_when_nothing_is_conserved() -> None:
    d = derived(ROTOR)
    out = section(conserved_quantities(d), d, "text")
    assert out.rows == () and out.json == {"conserved": []}
    assert out.text_notes == (
        "None found.",
        "p_φ is not conserved: φ is cyclic, but a generalized force acts on it.",
        "h is not conserved: a generalized force acts on φ.",
    )
    belt = derived(BELT)
    notes = section(conserved_quantities(belt), belt, "markdown").text_notes
    assert notes[1] == (
        "p_s is not conserved: s is cyclic, but a velocity constraint involves its velocity"
        " (its force acts along s)."
    )


def test_coordinate_names_are_written_as_letters() -> None:
    d = derived(POLAR)
    assert letters("p_phi and phi, not r_phi, phi_dot or p_r", d) == (
        "p_φ and φ, not r_phi, phi_dot or p_r"
    )
    assert letters("alpha or omega", d) == "alpha or omega"  # not coordinates


def test_derive_adds_the_hamiltonian_only_when_asked() -> None:
    d = derived(POLAR)
    s = N(d)
    (only,) = derive_sections(d, "latex")
    assert only == section(conserved_quantities(d), d, "latex")
    first, second = derive_sections(d, "text", hamiltonian=True)
    assert second == section(conserved_quantities(d), d, "text")
    assert first.title == "Hamiltonian"
    rows: dict[str, sp.Expr] = {lhs: rhs for lhs, rhs, *_ in first.rows}
    assert set(rows) >= {"p_r", "p_φ", "H"}  # the names of the text format
    # H = p_r²/(2m) + p_φ²/(2 m r²) + k r²/2, in the momenta of the section's own symbols
    p_phi, p_r = sorted(rows["H"].free_symbols - set(s.table.values()), key=str)
    reference = p_phi**2 / (2 * s.m * s.r**2) + p_r**2 / (2 * s.m) + s.k * s.r**2 / 2
    assert same(rows["H"], reference)
    assert same(rows["p_φ"], s.m * s.r**2 * s.phi_dot)
