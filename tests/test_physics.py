"""Physics oracles: our equations of motion against references that do not come from our code.

Three kinds of reference (issue 2, "What it must get right"):

(a) textbook accelerations written out by hand below, compared exactly (``sympy.simplify``) and
    numerically at random states;
(b) ``sympy.physics.mechanics.LagrangesMethod`` built here from frames, points, particles and
    rigid bodies, compared numerically at random states;
(c) the equations themselves: our accelerations satisfy our equations, each equation is a
    multiple of the exact residual M q̈ − F − Aᵀλ, and along a numerical integration the energy
    function h = Σ q̇ ∂L/∂q̇ − L changes only by the work of dissipation, forces and explicit time
    dependence (for a conservative system: not at all).

Every file in ``systems/`` goes through (a), (b) and (c); a few more textbook systems are written
inline. Random states are drawn with fixed seeds and evaluated with 30 significant digits.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from pathlib import Path

import pytest
import sympy as sp
from physics_refs import (
    Mech,
    Names,
    assert_close,
    at,
    exactly_zero,
    lagranges_accelerations,
    points,
    real,
    term_scale,
)
from sympy.physics import mechanics as me

from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import System, load_system, parse_system

SYSTEMS = Path(__file__).resolve().parent.parent / "systems"
FILES = sorted(SYSTEMS.glob("*.yaml"))
NAMES = [f.stem for f in FILES]

#: The planar examples of issue 2, each checked below against a hand-derived reference and
#: LagrangesMethod. Any other file in systems/ (the 3-D bodies, new additions) still goes through
#: every generic check, under the slow mark, since its derivation may take many seconds.
QUICK = {
    "atwood_machine",
    "bead_on_rotating_hoop",
    "cart_pole",
    "cartesian_pendulum",
    "damped_driven_oscillator",
    "double_pendulum",
    "double_rod_pendulum",
    "elastic_pendulum",
    "elastic_pendulum_natural_length",
    "free_fall",
    "kapitza_pendulum",
    "kepler",
    "particle_on_cone",
    "rigid_spring_pendulum",
    "rolling_disc",
    "rolling_disc_constrained",
    "simple_pendulum",
    "spherical_pendulum",
    "spring_chain",
    "two_particles",
    # the paths no other example exercises: explicit time in ``kinetic``, a velocity- and
    # time-dependent potential, forces of velocity and time, a moving constraint with friction
    "shaken_frame_oscillator",
    "charge_in_changing_field",
    "drag_in_gusting_wind",
    "bead_on_rotating_wire",
}
EXAMPLES = [n if n in QUICK else pytest.param(n, marks=pytest.mark.slow) for n in NAMES]


def test_the_examples_of_issue_2_are_present() -> None:
    assert len(NAMES) >= 16
    assert set(NAMES) >= QUICK


@functools.cache
def derived(name: str) -> Derivation:
    """The derivation of ``systems/<name>.yaml`` (once per test process)."""
    return derive(load_system(SYSTEMS / f"{name}.yaml"))


@functools.cache
def derived_text(text: str) -> Derivation:
    return derive(parse_system(text, "<inline>"))


def accelerations(d: Derivation) -> dict[str, sp.Expr]:
    assert d.accelerations is not None, f"{d.system.name}: no accelerations ({d.solve_status})"
    return {q.name: e for q, e in d.accelerations.items()}


# =================================================================================================
# (a) hand-derived textbook accelerations
# =================================================================================================

Reference = Callable[[Names], dict[str, sp.Expr]]
HAND: dict[str, Reference] = {}


def hand(name: str) -> Callable[[Reference], Reference]:
    def register(f: Reference) -> Reference:
        HAND[name] = f
        return f

    return register


@hand("free_fall")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"x": sp.S.Zero, "y": -s.g}


@hand("two_particles")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"x1": sp.S.Zero, "y1": -s.g, "x2": sp.S.Zero, "y2": -s.g}


@hand("simple_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"theta": -s.g / s.l * sp.sin(s.theta)}


@hand("elastic_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # the blog post's result: l'' = g cos θ + l θ'² − k l/m, θ'' = −(2 l' θ' + g sin θ)/l
    return {
        "l": s.g * sp.cos(s.theta) + s.l * s.theta_dot**2 - s.k * s.l / s.m,
        "theta": -(2 * s.l_dot * s.theta_dot + s.g * sp.sin(s.theta)) / s.l,
    }


@hand("elastic_pendulum_natural_length")
def _(s: Names) -> dict[str, sp.Expr]:
    return {
        "l": s.l * s.theta_dot**2 + s.g * sp.cos(s.theta) - s.k * (s.l - s.l0) / s.m,
        "theta": -(2 * s.l_dot * s.theta_dot + s.g * sp.sin(s.theta)) / s.l,
    }


@hand("rigid_spring_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # bob at r = a + l0 + s on the rod's line; the rod's inertia about the pivot is M a²/3:
    # (M a²/3 + m r²) θ'' + 2 m r r' θ' + (M a/2 + m r) g sin θ = 0,
    # m r'' = m r θ'² + m g cos θ − k s
    r = s.a + s.l0 + s.s
    pivot_inertia = s.M * s.a**2 / 3 + s.m * r**2
    return {
        "theta": -(
            2 * s.m * r * s.s_dot * s.theta_dot + (s.M * s.a / 2 + s.m * r) * s.g * sp.sin(s.theta)
        )
        / pivot_inertia,
        "s": r * s.theta_dot**2 + s.g * sp.cos(s.theta) - s.k * s.s / s.m,
    }


@hand("double_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # the usual closed form (e.g. Wikipedia "Double pendulum", point masses)
    m1, m2, l1, l2, g = s.m1, s.m2, s.l1, s.l2, s.g
    t1, t2, w1, w2 = s.theta1, s.theta2, s.theta1_dot, s.theta2_dot
    den = 2 * m1 + m2 - m2 * sp.cos(2 * t1 - 2 * t2)
    return {
        "theta1": (
            -g * (2 * m1 + m2) * sp.sin(t1)
            - m2 * g * sp.sin(t1 - 2 * t2)
            - 2 * sp.sin(t1 - t2) * m2 * (w2**2 * l2 + w1**2 * l1 * sp.cos(t1 - t2))
        )
        / (l1 * den),
        "theta2": (
            2
            * sp.sin(t1 - t2)
            * (
                w1**2 * l1 * (m1 + m2)
                + g * (m1 + m2) * sp.cos(t1)
                + w2**2 * l2 * m2 * sp.cos(t1 - t2)
            )
        )
        / (l2 * den),
    }


@hand("double_rod_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # compound double pendulum, written as the 2×2 system of the textbook and solved here:
    # (m1/3 + m2) a1² θ1'' + m2 a1 a2/2 cos(θ1−θ2) θ2'' = −m2 a1 a2/2 θ2'² sin(θ1−θ2)
    #                                                      − (m1/2 + m2) g a1 sin θ1
    # m2 a1 a2/2 cos(θ1−θ2) θ1'' + m2 a2²/3 θ2'' = m2 a1 a2/2 θ1'² sin(θ1−θ2) − m2 g a2/2 sin θ2
    m1, m2, a1, a2, g = s.m1, s.m2, s.a1, s.a2, s.g
    t1, t2, w1, w2 = s.theta1, s.theta2, s.theta1_dot, s.theta2_dot
    c, sn = sp.cos(t1 - t2), sp.sin(t1 - t2)
    M = sp.Matrix(
        [[(m1 / 3 + m2) * a1**2, m2 * a1 * a2 / 2 * c], [m2 * a1 * a2 / 2 * c, m2 * a2**2 / 3]]
    )
    F = sp.Matrix(
        [
            -m2 * a1 * a2 / 2 * w2**2 * sn - (m1 / 2 + m2) * g * a1 * sp.sin(t1),
            m2 * a1 * a2 / 2 * w1**2 * sn - m2 * g * a2 / 2 * sp.sin(t2),
        ]
    )
    x = M.LUsolve(F)
    return {"theta1": x[0], "theta2": x[1]}


@hand("spherical_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    th = s.theta
    return {
        "theta": sp.sin(th) * sp.cos(th) * s.phi_dot**2 - s.g / s.l * sp.sin(th),
        "phi": -2 * s.theta_dot * s.phi_dot * sp.cos(th) / sp.sin(th),
    }


@hand("atwood_machine")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"x": (s.m1 - s.m2) * s.g / (s.m1 + s.m2 + s.M / 2)}


@hand("cart_pole")
def _(s: Names) -> dict[str, sp.Expr]:
    # Barto, Sutton & Anderson (1983) as corrected by Florian (2007), no friction; h = half length
    M, m, g, F, h = s.M, s.m, s.g, s.F, s.l / 2
    th, w = s.theta, s.theta_dot
    theta_ddot = (g * sp.sin(th) + sp.cos(th) * (-F - m * h * w**2 * sp.sin(th)) / (M + m)) / (
        h * (sp.Rational(4, 3) - m * sp.cos(th) ** 2 / (M + m))
    )
    x_ddot = (F + m * h * (w**2 * sp.sin(th) - theta_ddot * sp.cos(th))) / (M + m)
    return {"x": x_ddot, "theta": theta_ddot}


@hand("bead_on_rotating_hoop")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"theta": sp.sin(s.theta) * (s.omega**2 * sp.cos(s.theta) - s.g / s.R)}


@hand("kapitza_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # in the pivot's frame gravity is g + ÿ_pivot = g − a w² cos(w t)
    return {"theta": -(s.g - s.a * s.w**2 * sp.cos(s.w * s.t)) * sp.sin(s.theta) / s.l}


@hand("kepler")
def _(s: Names) -> dict[str, sp.Expr]:
    return {
        "r": s.r * s.phi_dot**2 - s.G * s.M / s.r**2,
        "phi": -2 * s.r_dot * s.phi_dot / s.r,
    }


@hand("particle_on_cone")
def _(s: Names) -> dict[str, sp.Expr]:
    return {
        "r": s.r * s.phi_dot**2 * sp.sin(s.alpha) ** 2 - s.g * sp.cos(s.alpha),
        "phi": -2 * s.r_dot * s.phi_dot / s.r,
    }


@hand("spring_chain")
def _(s: Names) -> dict[str, sp.Expr]:
    return {
        "x1": (-s.k1 * s.x1 + s.k2 * (s.x2 - s.x1)) / s.m1,
        "x2": (-s.k2 * (s.x2 - s.x1) + s.k3 * (s.x3 - s.x2)) / s.m2,
        "x3": (-s.k3 * (s.x3 - s.x2) - s.k4 * s.x3) / s.m3,
    }


@hand("damped_driven_oscillator")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"x": (s.F0 * sp.cos(s.w * s.t) - s.c * s.x_dot - s.k * s.x) / s.m}


@hand("rolling_disc")
def _(s: Names) -> dict[str, sp.Expr]:
    return {"s": sp.Rational(2, 3) * s.g * sp.sin(s.alpha)}


@hand("rolling_disc_constrained")
def _(s: Names) -> dict[str, sp.Expr]:
    a = sp.Rational(2, 3) * s.g * sp.sin(s.alpha)
    return {"s": a, "phi": a / s.R}


@hand("cartesian_pendulum")
def _(s: Names) -> dict[str, sp.Expr]:
    # m x'' = 2 λ x, m y'' = −m g + 2 λ y and (x² + y²)'' = 0 give, exactly (also off the circle),
    # 2 λ/m = (g y − v²)/(x² + y²)
    rate = (s.g * s.y - s.x_dot**2 - s.y_dot**2) / (s.x**2 + s.y**2)
    return {"x": s.x * rate, "y": -s.g + s.y * rate}


@hand("shaken_frame_oscillator")
def _(s: Names) -> dict[str, sp.Expr]:
    # the lab position is X = x + a cos(w t) and m X'' = −k x
    return {"x": s.a * s.w**2 * sp.cos(s.w * s.t) - s.k * s.x / s.m}


@hand("charge_in_changing_field")
def _(s: Names) -> dict[str, sp.Expr]:
    # Lorentz force q (E + v × B), B = B(t) ẑ, E = −∂A/∂t = B'/2 (y, −x), by hand
    B = s.B0 + s.B1 * sp.sin(s.w * s.t)
    rate = s.B1 * s.w * sp.cos(s.w * s.t)
    return {
        "x": s.q * (B * s.y_dot + rate * s.y / 2) / s.m,
        "y": -s.q * (B * s.x_dot + rate * s.x / 2) / s.m,
    }


@hand("drag_in_gusting_wind")
def _(s: Names) -> dict[str, sp.Expr]:
    return {
        "x": -s.c * (s.x_dot - s.u * sp.cos(s.w * s.t)) / s.m,
        "y": -s.g - s.c * s.y_dot / s.m,
    }


@hand("bead_on_rotating_wire")
def _(s: Names) -> dict[str, sp.Expr]:
    # wire direction e = (cos θ, sin θ), normal A = (sin θ, −cos θ), θ = ω t, f = A·(x, y).
    # m q'' = −c (e·q') e + λ A and A·q'' = −(2 ω e·q' − ω² f) give, exactly (also off the
    # wire), λ = −m (2 ω e·q' − ω² f) and q'' = −(c/m)(e·q') e + (λ/m) A; on the wire
    # r'' = ω² r − c r'/m.
    th = s.omega * s.t
    slide = s.x_dot * sp.cos(th) + s.y_dot * sp.sin(th)
    f = s.x * sp.sin(th) - s.y * sp.cos(th)
    normal = -(2 * s.omega * slide - s.omega**2 * f)
    return {
        "x": -s.c * slide * sp.cos(th) / s.m + normal * sp.sin(th),
        "y": -s.c * slide * sp.sin(th) / s.m - normal * sp.cos(th),
    }


@pytest.mark.parametrize("name", sorted(HAND))
def test_accelerations_match_textbook_exactly(name: str) -> None:
    d = derived(name)
    ours = accelerations(d)
    ref = HAND[name](Names(d))
    assert set(ours) == set(ref)
    for q, expected in ref.items():
        assert exactly_zero(ours[q] - expected), f"{name}: {q}'' = {ours[q]}, textbook {expected}"


@pytest.mark.parametrize("name", sorted(HAND))
def test_accelerations_match_textbook_numerically(name: str) -> None:
    d = derived(name)
    ours = accelerations(d)
    ref = HAND[name](Names(d))
    for point in points(d, 5):
        for q, expected in ref.items():
            assert_close(real(at(ours[q], point)), real(at(expected, point)), f"{name} {q}''")


def test_every_planar_example_has_a_textbook_reference() -> None:
    assert set(HAND) == QUICK


# -- exact forms of the equations ------------------------------------------------------------------


def test_elastic_pendulum_equations_are_the_posts() -> None:
    # the post's MATLAB result, as residuals: m l'' + k l − m l θ'² − m g cos θ = 0 and
    # l θ'' + 2 l' θ' + g sin θ = 0 (the core makes the first acceleration's coefficient positive)
    d = derived("elastic_pendulum")
    s = Names(d)
    expected = (
        s.m * s.l_ddot + s.k * s.l - s.m * s.l * s.theta_dot**2 - s.m * s.g * sp.cos(s.theta),
        s.l * s.theta_ddot + 2 * s.l_dot * s.theta_dot + s.g * sp.sin(s.theta),
    )
    assert len(d.equations) == 2
    for ours, ref in zip(d.equations, expected, strict=True):
        assert sp.expand(ours - ref) == 0, f"{ours} != {ref}"


def test_elastic_pendulum_accelerations_are_the_posts_exactly() -> None:
    d = derived("elastic_pendulum")
    s = Names(d)
    ours = accelerations(d)
    assert (
        sp.expand(ours["l"] - (s.g * sp.cos(s.theta) + s.l * s.theta_dot**2 - s.k * s.l / s.m)) == 0
    )
    assert sp.expand(ours["theta"] + (2 * s.l_dot * s.theta_dot + s.g * sp.sin(s.theta)) / s.l) == 0


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("simple_pendulum", lambda s: [s.l * s.theta_ddot + s.g * sp.sin(s.theta)]),
        ("free_fall", lambda s: [s.x_ddot, s.y_ddot + s.g]),
        ("two_particles", lambda s: [s.x1_ddot, s.y1_ddot + s.g, s.x2_ddot, s.y2_ddot + s.g]),
        (
            "damped_driven_oscillator",
            lambda s: [s.m * s.x_ddot + s.c * s.x_dot + s.k * s.x - s.F0 * sp.cos(s.w * s.t)],
        ),
    ],
)
def test_equation_forms(name: str, expected: Callable[[Names], list[sp.Expr]]) -> None:
    d = derived(name)
    for ours, ref in zip(d.equations, expected(Names(d)), strict=True):
        assert sp.expand(ours - ref) == 0, f"{name}: equation {ours}, expected {ref}"


def _is_harmless_factor(expr: sp.Expr, d: Derivation) -> bool:
    """A nonzero function of the parameters times powers of coordinates: what an equation may
    be multiplied by without changing its solutions where it is regular."""
    st = d.state
    if expr.free_symbols & {st.time, *st.qd, *st.qdd, *d.multipliers}:
        return False
    coordinates = set(st.q)
    rest = [f for f in sp.Mul.make_args(sp.factor(expr)) if f.as_base_exp()[0] not in coordinates]
    constant = sp.Mul(*rest)
    return not constant.free_symbols & coordinates and constant != 0


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("atwood_machine", lambda s: [(s.m1 + s.m2 + s.M / 2) * s.x_ddot - (s.m1 - s.m2) * s.g]),
        (
            "kepler",
            lambda s: [
                s.r_ddot - s.r * s.phi_dot**2 + s.G * s.M / s.r**2,
                s.r * s.phi_ddot + 2 * s.r_dot * s.phi_dot,
            ],
        ),
        (
            "particle_on_cone",
            lambda s: [
                s.r_ddot - s.r * s.phi_dot**2 * sp.sin(s.alpha) ** 2 + s.g * sp.cos(s.alpha),
                s.r * s.phi_ddot + 2 * s.r_dot * s.phi_dot,
            ],
        ),
    ],
)
def test_equation_forms_up_to_a_factor(
    name: str, expected: Callable[[Names], list[sp.Expr]]
) -> None:
    # where the textbook equation has fractions or constant factors the core may clear them:
    # ours must be the textbook equation times parameters and powers of coordinates
    d = derived(name)
    for ours, ref in zip(d.equations, expected(Names(d)), strict=True):
        ratio = sp.cancel(ours / ref)
        assert _is_harmless_factor(ratio, d), f"{name}: {ours} is not {ref} times a constant"


def test_multipliers_are_the_constraint_forces() -> None:
    # cartesian pendulum: λ from m x'' = 2 λ x is m (g y − v²)/(2 (x² + y²)); rolling disc:
    # the friction force m s'' − m g sin α = −m g sin α/3
    for name, reference in (
        (
            "cartesian_pendulum",
            lambda s: s.m * (s.g * s.y - s.x_dot**2 - s.y_dot**2) / (2 * (s.x**2 + s.y**2)),
        ),
        ("rolling_disc_constrained", lambda s: -s.m * s.g * sp.sin(s.alpha) / 3),
    ):
        d = derived(name)
        assert len(d.multipliers) == 1
        for point in points(d, 3):
            lam = solve_multipliers(d, point)
            assert_close(lam[0], real(at(reference(Names(d)), point)), f"{name} lambda_1")


# =================================================================================================
# (b) sympy.physics.mechanics.LagrangesMethod, built from frames, points and bodies
# =================================================================================================

Oracle = Callable[[], tuple[Mech, me.LagrangesMethod]]
ORACLES: dict[str, Oracle] = {}


def oracle(name: str) -> Callable[[Oracle], Oracle]:
    def register(f: Oracle) -> Oracle:
        ORACLES[name] = f
        return f

    return register


def params(names: str) -> list[sp.Symbol]:
    return list(sp.symbols(names, positive=True))


def down(frame: me.ReferenceFrame) -> me.Vector:
    """The downward vertical of the planar examples (y up)."""
    return -frame.y


@oracle("free_fall")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "y"])
    m, g = params("m g")
    x, y = k.q
    ball = k.particle("ball", m, x * k.N.x + y * k.N.y)
    return k, k.method([ball], m * g * y)


@oracle("two_particles")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x1", "y1", "x2", "y2"])
    m1, m2, g = params("m1 m2 g")
    x1, y1, x2, y2 = k.q
    a = k.particle("a", m1, x1 * k.N.x + y1 * k.N.y)
    b = k.particle("b", m2, x2 * k.N.x + y2 * k.N.y)
    return k, k.method([a, b], m1 * g * y1 + m2 * g * y2)


def _pendulum_frame(k: Mech, angle: sp.Expr, name: str) -> me.ReferenceFrame:
    """A frame turned by ``angle`` about N.z: its −y axis is the rod, pointing down at angle 0."""
    return k.N.orientnew(name, "Axis", [angle, k.N.z])


@oracle("simple_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta"])
    m, length, g = params("m l g")
    (theta,) = k.q
    A = _pendulum_frame(k, theta, "A")
    bob = k.particle("bob", m, length * down(A))
    return k, k.method([bob], m * g * bob.point.pos_from(k.O).dot(k.N.y))


@oracle("elastic_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["l", "theta"])
    m, g, kk = params("m g k")
    length, theta = k.q
    A = _pendulum_frame(k, theta, "A")
    bob = k.particle("bob", m, length * down(A))
    height = bob.point.pos_from(k.O).dot(k.N.y)
    return k, k.method([bob], m * g * height + kk * length**2 / 2)


@oracle("elastic_pendulum_natural_length")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["l", "theta"])
    m, kk, l0, g = params("m k l0 g")
    length, theta = k.q
    A = _pendulum_frame(k, theta, "A")
    bob = k.particle("bob", m, length * down(A))
    height = bob.point.pos_from(k.O).dot(k.N.y)
    return k, k.method([bob], m * g * height + kk * (length - l0) ** 2 / 2)


@oracle("rigid_spring_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta", "s"])
    m, M, a, l0, kk, g = params("m M a l0 k g")
    theta, s = k.q
    A = _pendulum_frame(k, theta, "A")
    rod = k.rod("rod", M, a / 2 * down(A), theta, M * a**2 / 12)
    bob = k.particle("bob", m, (a + l0 + s) * down(A))
    U = (
        M * g * rod.masscenter.pos_from(k.O).dot(k.N.y)
        + m * g * bob.point.pos_from(k.O).dot(k.N.y)
        + kk * s**2 / 2
    )
    return k, k.method([rod, bob], U)


def _two_link(k: Mech) -> tuple[me.ReferenceFrame, me.ReferenceFrame]:
    t1, t2 = k.q
    return _pendulum_frame(k, t1, "A"), _pendulum_frame(k, t2, "B")


@oracle("double_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta1", "theta2"])
    m1, m2, l1, l2, g = params("m1 m2 l1 l2 g")
    A, B = _two_link(k)
    p1 = k.particle("p1", m1, l1 * down(A))
    p2 = k.particle("p2", m2, l1 * down(A) + l2 * down(B))
    U = sum(p.mass * g * p.point.pos_from(k.O).dot(k.N.y) for p in (p1, p2))
    return k, k.method([p1, p2], U)


@oracle("double_rod_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta1", "theta2"])
    m1, m2, a1, a2, g = params("m1 m2 a1 a2 g")
    A, B = _two_link(k)
    t1, t2 = k.q
    r1 = k.rod("r1", m1, a1 / 2 * down(A), t1, m1 * a1**2 / 12)
    r2 = k.rod("r2", m2, a1 * down(A) + a2 / 2 * down(B), t2, m2 * a2**2 / 12)
    U = sum(r.mass * g * r.masscenter.pos_from(k.O).dot(k.N.y) for r in (r1, r2))
    return k, k.method([r1, r2], U)


@oracle("spherical_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta", "phi"])
    m, length, g = params("m l g")
    theta, phi = k.q
    # N.z up here; turn about z by phi, then about the new y by theta: the rod is −z of B
    A = k.N.orientnew("A", "Axis", [phi, k.N.z])
    B = A.orientnew("B", "Axis", [-theta, A.y])
    bob = k.particle("bob", m, -length * B.z)
    return k, k.method([bob], m * g * bob.point.pos_from(k.O).dot(k.N.z))


@oracle("atwood_machine")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x"])
    m1, m2, M, R, c, g = params("m1 m2 M R c g")
    (x,) = k.q
    first = k.particle("first", m1, -R * k.N.x - x * k.N.y)
    second = k.particle("second", m2, R * k.N.x + (x - c) * k.N.y)
    pulley = k.rod("pulley", M, 0 * k.N.x, x / R, M * R**2 / 2)
    U = m1 * g * (-x) + m2 * g * (x - c)
    return k, k.method([first, second, pulley], U)


@oracle("cart_pole")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "theta"])
    M, m, length, g = params("M m l g")
    F = sp.Symbol("F", real=True)
    x, theta = k.q
    cart = k.particle("cart", M, x * k.N.x)
    P = k.N.orientnew("P", "Axis", [-theta, k.N.z])  # the pole leans towards +x for theta > 0
    pole = k.rod("pole", m, x * k.N.x + length / 2 * P.y, -theta, m * length**2 / 12)
    U = m * g * pole.masscenter.pos_from(k.O).dot(k.N.y)
    return k, k.method([cart, pole], U, forces=[(cart.point, F * k.N.x)])


@oracle("bead_on_rotating_hoop")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta"])
    m, R, omega, g = params("m R omega g")
    (theta,) = k.q
    hoop = k.N.orientnew("H", "Axis", [omega * k.t, k.N.z])  # spins about the vertical N.z
    B = hoop.orientnew("B", "Axis", [-theta, hoop.y])
    bead = k.particle("bead", m, -R * B.z)
    return k, k.method([bead], m * g * bead.point.pos_from(k.O).dot(k.N.z))


@oracle("kapitza_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["theta"])
    m, length, a, w, g = params("m l a w g")
    (theta,) = k.q
    A = _pendulum_frame(k, theta, "A")
    bob = k.particle("bob", m, a * sp.cos(w * k.t) * k.N.y + length * down(A))
    return k, k.method([bob], m * g * bob.point.pos_from(k.O).dot(k.N.y))


@oracle("kepler")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["r", "phi"])
    m, M, G = params("m M G")
    r, phi = k.q
    A = k.N.orientnew("A", "Axis", [phi, k.N.z])
    planet = k.particle("planet", m, r * A.x)
    return k, k.method([planet], -G * M * m / r)


@oracle("particle_on_cone")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["r", "phi"])
    m, alpha, g = params("m alpha g")
    r, phi = k.q
    A = k.N.orientnew("A", "Axis", [phi, k.N.z])
    generator = A.orientnew("C", "Axis", [alpha, A.y])  # A.z tilted by alpha towards A.x
    particle = k.particle("p", m, r * generator.z)
    return k, k.method([particle], m * g * particle.point.pos_from(k.O).dot(k.N.z))


@oracle("spring_chain")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x1", "x2", "x3"])
    m1, m2, m3, k1, k2, k3, k4 = params("m1 m2 m3 k1 k2 k3 k4")
    x1, x2, x3 = k.q
    bodies = [
        k.particle(f"p{i}", mi, xi * k.N.x)
        for i, (mi, xi) in enumerate(zip((m1, m2, m3), k.q, strict=True))
    ]
    U = (k1 * x1**2 + k2 * (x2 - x1) ** 2 + k3 * (x3 - x2) ** 2 + k4 * x3**2) / 2
    return k, k.method(bodies, U)


@oracle("damped_driven_oscillator")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x"])
    m, kk, c, w = params("m k c w")
    F0 = sp.Symbol("F0", real=True)
    (x,) = k.q
    mass = k.particle("mass", m, x * k.N.x)
    force = (F0 * sp.cos(w * k.t) - c * x.diff(k.t)) * k.N.x  # drive and viscous drag
    return k, k.method([mass], kk * x**2 / 2, forces=[(mass.point, force)])


@oracle("shaken_frame_oscillator")
def _() -> tuple[Mech, me.LagrangesMethod]:
    # a particle at x + a cos(w t) in the lab, on a spring of length x to the shaken anchor
    k = Mech(["x"])
    m, kk, a, w = params("m k a w")
    (x,) = k.q
    mass = k.particle("mass", m, (x + a * sp.cos(w * k.t)) * k.N.x)
    return k, k.method([mass], kk * x**2 / 2)


@oracle("charge_in_changing_field")
def _() -> tuple[Mech, me.LagrangesMethod]:
    # no generalized potential here: the Lorentz force q (E + v × B) as an applied force
    k = Mech(["x", "y"])
    m, B0, B1, w = params("m B0 B1 w")
    q = sp.Symbol("q", real=True)
    x, y = k.q
    B = B0 + B1 * sp.sin(w * k.t)
    A = B / 2 * (-y * k.N.x + x * k.N.y)
    charge = k.particle("charge", m, x * k.N.x + y * k.N.y)
    E = -A.diff(k.t, k.N).subs({x.diff(k.t): 0, y.diff(k.t): 0})  # ∂A/∂t at a fixed point
    lorentz = q * (E + charge.point.vel(k.N).cross(B * k.N.z))
    return k, k.method([charge], forces=[(charge.point, lorentz)])


@oracle("drag_in_gusting_wind")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "y"])
    m, g, c, u, w = params("m g c u w")
    x, y = k.q
    p = k.particle("projectile", m, x * k.N.x + y * k.N.y)
    wind = u * sp.cos(w * k.t) * k.N.x
    drag = -c * (p.point.vel(k.N) - wind)
    return k, k.method([p], m * g * y, forces=[(p.point, drag)])


@oracle("bead_on_rotating_wire")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "y"])
    m, omega, c = params("m omega c")
    x, y = k.q
    wire = k.N.orientnew("W", "Axis", [omega * k.t, k.N.z])  # W.x along the wire
    bead = k.particle("bead", m, x * k.N.x + y * k.N.y)
    slide = bead.point.vel(k.N).dot(wire.x)
    return k, k.method(
        [bead],
        forces=[(bead.point, -c * slide * wire.x)],
        constraints=[x * sp.sin(omega * k.t) - y * sp.cos(omega * k.t)],
    )


def _incline(k: Mech, alpha: sp.Expr) -> me.ReferenceFrame:
    return k.N.orientnew("I", "Axis", [-alpha, k.N.z])  # I.x points down the slope


@oracle("rolling_disc")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["s"])
    m, R, alpha, g = params("m R alpha g")
    (s,) = k.q
    incline = _incline(k, alpha)
    disc = k.rod("disc", m, s * incline.x, s / R, m * R**2 / 2)
    return k, k.method([disc], m * g * disc.masscenter.pos_from(k.O).dot(k.N.y))


@oracle("rolling_disc_constrained")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["s", "phi"])
    m, R, alpha, g = params("m R alpha g")
    s, phi = k.q
    incline = _incline(k, alpha)
    disc = k.rod("disc", m, s * incline.x, phi, m * R**2 / 2)
    U = m * g * disc.masscenter.pos_from(k.O).dot(k.N.y)
    return k, k.method([disc], U, constraints=[s - R * phi])


@oracle("cartesian_pendulum")
def _() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "y"])
    m, length, g = params("m l g")
    x, y = k.q
    bob = k.particle("bob", m, x * k.N.x + y * k.N.y)
    return k, k.method([bob], m * g * y, constraints=[x**2 + y**2 - length**2])


@oracle("heavy_top")
def _() -> tuple[Mech, me.LagrangesMethod]:
    # Lagrange's top: tip fixed at O, body frame by ZXZ Euler angles, centre of mass l up B.z
    k = Mech(["phi", "theta", "psi"])
    M, length, g, I1, I3 = params("M l g I1 I3")
    B = k.N.orientnew("B", "Body", k.q, "ZXZ")
    centre = k.point("C", length * B.z)
    top = me.RigidBody("top", centre, B, M, (me.inertia(B, I1, I1, I3), centre))
    return k, k.method([top], M * g * centre.pos_from(k.O).dot(k.N.z))


def _compare_with_oracle(d: Derivation, build: Oracle, count: int = 4) -> None:
    mech, lm = build()
    ours = accelerations(d)
    for point in points(d, count, seed=7):
        qdd, _ = lagranges_accelerations(mech, lm, point)
        for name, value in zip(mech.coordinates, qdd, strict=True):
            assert_close(real(at(ours[name], point)), value, f"{d.system.name} {name}''")


@pytest.mark.parametrize(
    "name", [n if n in QUICK else pytest.param(n, marks=pytest.mark.slow) for n in sorted(ORACLES)]
)
def test_accelerations_match_lagranges_method(name: str) -> None:
    _compare_with_oracle(derived(name), ORACLES[name])


def test_every_planar_example_has_a_lagranges_method_reference() -> None:
    assert QUICK <= set(ORACLES) <= set(NAMES)


# -- more textbook systems, written inline -------------------------------------------------------

CHARGE_IN_FIELD = """
title: Charged particle in a uniform magnetic field
coordinates: [x, y, z]
parameters:
  m: 1.0
  q: {value: -1.0, positive: false}
  B: 2.0
particles:
  p: {mass: m, position: [x, y, z]}
potential: -q*B/2*(x*y_dot - y*x_dot)
"""

ROTATING_TUBE = """
time: tau
coordinates: [r]
parameters: {m: 1.0, omega: 3.0}
particles:
  bead: {mass: m, position: ['r*cos(omega*tau)', 'r*sin(omega*tau)']}
"""

SHAKEN_PIVOT = """
coordinates: [theta]
parameters: {m: 1, l: 1, a: 0.1, w: 10, g: 9.81}
definitions:
  x: a*cos(w*t) + l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y
"""

DAMPED_PENDULUM = """
coordinates: [theta]
parameters: {m: 1, l: 1, b: 0.3, g: 9.81}
particles:
  bob: {mass: m, position: ['l*sin(theta)', '-l*cos(theta)']}
potential: -m*g*l*cos(theta)
dissipation: b*theta_dot**2/2
"""

ATWOOD_CONSTRAINED = """
coordinates: [y1, y2]
parameters: {m1: 2, m2: 1, c: 3, g: 9.81}
particles:
  a: {mass: m1, position: [y1]}
  b: {mass: m2, position: [y2]}
potential: m1*g*y1 + m2*g*y2
constraints: [y1 + y2 + c]
"""

DUMBBELL = """
coordinates: [x1, y1, x2, y2]
parameters: {m1: 1, m2: 2, d: 1, g: 9.81}
particles:
  a: {mass: m1, position: [x1, y1]}
  b: {mass: m2, position: [x2, y2]}
potential: m1*g*y1 + m2*g*y2
constraints: ['(x1 - x2)**2 + (y1 - y2)**2 - d**2']
"""

INLINE_HAND: list[tuple[str, Reference]] = [
    # Lorentz force m a = q v × B with B = B ẑ (A = B/2 (−y, x, 0), U = −q v·A)
    (
        CHARGE_IN_FIELD,
        lambda s: {"x": s.q * s.B / s.m * s.y_dot, "y": -s.q * s.B / s.m * s.x_dot, "z": sp.S.Zero},
    ),
    # bead in a tube turning at omega in a horizontal plane: r'' = r omega²
    (ROTATING_TUBE, lambda s: {"r": s.r * s.omega**2}),
    # pivot shaken horizontally as a cos(w t): θ'' = −(g sin θ + ẍ_pivot cos θ)/l
    (
        SHAKEN_PIVOT,
        lambda s: {
            "theta": -(s.g * sp.sin(s.theta) - s.a * s.w**2 * sp.cos(s.w * s.t) * sp.cos(s.theta))
            / s.l
        },
    ),
    # linear damping torque b θ': m l² θ'' = −m g l sin θ − b θ'
    (
        DAMPED_PENDULUM,
        lambda s: {"theta": -s.g / s.l * sp.sin(s.theta) - s.b * s.theta_dot / (s.m * s.l**2)},
    ),
    # Atwood with the string as a constraint: y1'' = −y2'' = −(m1 − m2) g/(m1 + m2)
    (
        ATWOOD_CONSTRAINED,
        lambda s: {
            "y1": -(s.m1 - s.m2) * s.g / (s.m1 + s.m2),
            "y2": (s.m1 - s.m2) * s.g / (s.m1 + s.m2),
        },
    ),
]


@pytest.mark.parametrize("index", range(len(INLINE_HAND)))
def test_inline_textbook_systems(index: int) -> None:
    text, reference = INLINE_HAND[index]
    d = derived_text(text)
    ours = accelerations(d)
    ref = reference(Names(d))
    assert set(ours) == set(ref)
    for q, expected in ref.items():
        assert exactly_zero(ours[q] - expected), f"{q}'' = {ours[q]}, textbook {expected}"


def test_atwood_string_tension_is_the_multiplier() -> None:
    # m1 y1'' = −m1 g + λ: the multiplier is the tension 2 m1 m2 g/(m1 + m2)
    d = derived_text(ATWOOD_CONSTRAINED)
    s = Names(d)
    for point in points(d, 2):
        (lam,) = solve_multipliers(d, point)
        tension = 2 * s.m1 * s.m2 * s.g / (s.m1 + s.m2)
        assert_close(lam, real(at(tension, point)), "tension")


def _charge_oracle() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x", "y", "z"])
    m, B = params("m B")
    q = sp.Symbol("q", real=True)
    x, y, z = k.q
    p = k.particle("p", m, x * k.N.x + y * k.N.y + z * k.N.z)
    A = B / 2 * (-y * k.N.x + x * k.N.y)
    return k, k.method([p], extra=q * p.point.vel(k.N).dot(A))


def _dumbbell_oracle() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["x1", "y1", "x2", "y2"])
    m1, m2, dd, g = params("m1 m2 d g")
    x1, y1, x2, y2 = k.q
    a = k.particle("a", m1, x1 * k.N.x + y1 * k.N.y)
    b = k.particle("b", m2, x2 * k.N.x + y2 * k.N.y)
    U = m1 * g * y1 + m2 * g * y2
    return k, k.method([a, b], U, constraints=[(x1 - x2) ** 2 + (y1 - y2) ** 2 - dd**2])


def _tube_oracle() -> tuple[Mech, me.LagrangesMethod]:
    k = Mech(["r"], time="tau")
    m, omega = params("m omega")
    (r,) = k.q
    A = k.N.orientnew("A", "Axis", [omega * k.t, k.N.z])
    return k, k.method([k.particle("bead", m, r * A.x)])


@pytest.mark.parametrize(
    ("text", "build"),
    [
        pytest.param(CHARGE_IN_FIELD, _charge_oracle, id="charge_in_field"),
        pytest.param(DUMBBELL, _dumbbell_oracle, id="dumbbell"),
        pytest.param(ROTATING_TUBE, _tube_oracle, id="rotating_tube"),
    ],
)
def test_inline_systems_match_lagranges_method(text: str, build: Oracle) -> None:
    _compare_with_oracle(derived_text(text), build)


# =================================================================================================
# (c) the equations themselves, for every example
# =================================================================================================


def solve_multipliers(d: Derivation, point: dict[str, sp.Expr]) -> list[float]:
    """λ at ``point`` from our equations with our accelerations substituted (least squares)."""
    point = {
        **point,
        **dict(zip((a.name for a in d.state.qdd), kkt_solve(d, point)[0], strict=True)),
    }
    lambdas = list(d.multipliers)
    rows = [sp.expand(eq) for eq in d.equations]
    C = sp.Matrix([[at(r.coeff(lam), point) for lam in lambdas] for r in rows])
    c0 = sp.Matrix([at(r.subs(dict.fromkeys(lambdas, 0)), point) for r in rows])
    solution = (C.T * C).LUsolve(-C.T * c0)
    return [real(x) for x in solution]


def kkt_solve(d: Derivation, point: dict[str, sp.Expr]) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """q̈ and λ at ``point`` from our M q̈ = F + Aᵀλ and A q̈ + b = 0, solved numerically."""
    n, m = d.state.n, len(d.multipliers)
    K = sp.zeros(n + m, n + m)
    K[:n, :n] = d.mass_matrix
    rhs = sp.Matrix.vstack(
        sp.Matrix(d.forcing), -sp.Matrix(d.constraint_bias) if m else sp.zeros(0, 1)
    )
    if m:
        K[:n, n:] = -d.constraint_jacobian.T
        K[n:, :n] = d.constraint_jacobian
    solution = K.applyfunc(lambda e: at(e, point)).LUsolve(rhs.applyfunc(lambda e: at(e, point)))
    return list(solution[:n]), list(solution[n:])


def numeric_accelerations(d: Derivation, point: dict[str, sp.Expr]) -> list[sp.Expr]:
    """q̈ at ``point``: our explicit accelerations, or the mass-matrix form solved numerically."""
    if d.accelerations is None:
        return kkt_solve(d, point)[0]
    return [at(d.accelerations[q], point) for q in d.state.q]


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_derives_and_accelerations_satisfy_equations(name: str) -> None:
    d = derived(name)
    st = d.state
    assert len(d.equations) == st.n
    if name in QUICK:
        assert d.solve_status == "solved"
    else:  # a large system may keep the mass-matrix form under solve="auto"
        assert d.solve_status in ("solved", "skipped")
    if d.accelerations is not None:
        assert list(d.accelerations) == list(st.q)
        allowed = {*st.q, *st.qd, st.time, *(p.symbol for p in d.system.parameters)}
        for q, e in d.accelerations.items():
            assert e.free_symbols <= allowed, f"{name}: {q}'' has {e.free_symbols - allowed}"
    for point in points(d, 3, seed=11):
        qdd = numeric_accelerations(d, point)
        if d.accelerations is not None:  # the explicit form solves the mass-matrix form
            for q, ours, ref in zip(st.q, qdd, kkt_solve(d, point)[0], strict=True):
                assert_close(real(ours), real(ref), f"{name}: {q}'' against M q'' = F")
        point.update(zip((a.name for a in st.qdd), qdd, strict=True))
        if d.multipliers:
            for lam, value in zip(d.multipliers, solve_multipliers(d, point), strict=True):
                point[lam.name] = sp.Float(value, 30)
        for i, eq in enumerate(d.equations):
            residual = real(at(eq, point))
            assert abs(residual) <= 1e-12 * term_scale(eq, point), (
                f"{name}: equation {i} gives {residual}"
            )
        for r in d.residuals:
            value = real(at(r, point))
            assert abs(value) <= 1e-12 * term_scale(r, point), f"{name}: M q'' - F - A^T lambda"


@pytest.mark.parametrize("name", EXAMPLES)
def test_equations_are_multiples_of_the_exact_residuals(name: str) -> None:
    # each normalized equation must be c(q, q', t) times the exact Euler–Lagrange residual:
    # their ratio, at fixed q, q', t, does not depend on the accelerations or multipliers
    d = derived(name)
    a, b = points(d, 2, seed=3)
    free = [s.name for s in (*d.state.qdd, *d.multipliers)]
    b = {**a, **{k: b[k] for k in free}}  # same state, other accelerations and multipliers
    for i, (eq, r) in enumerate(zip(d.equations, d.residuals, strict=True)):
        ratio_a = real(at(eq, a)) / real(at(r, a))
        ratio_b = real(at(eq, b)) / real(at(r, b))
        assert ratio_a != 0, f"{name}: equation {i} vanishes"
        assert_close(ratio_a, ratio_b, f"{name}: equation {i} {eq} is not a multiple of {r}")


@pytest.mark.parametrize("name", EXAMPLES)
def test_equations_have_no_common_numerical_factor(name: str) -> None:
    # "as clean as MATLAB's" (issue 2): 2 r'' + 2 g cos α − … is r'' + g cos α − … times 2
    d = derived(name)
    for i, eq in enumerate(d.equations):
        content, _ = sp.factor_terms(sp.expand(eq)).as_coeff_Mul()
        assert abs(content) == 1, f"{name}: equation {i} has the common factor {content}: {eq}"


@pytest.mark.parametrize("name", EXAMPLES)
def test_examples_are_complete(name: str) -> None:
    system = load_system(SYSTEMS / f"{name}.yaml")
    assert system.title and system.description
    assert system.name == name
    for p in system.parameters:
        assert p.value is not None and p.description, f"{name}: parameter {p.name}"
    st = system.state
    expected = {q.name for q in st.q} | {v.name for v in st.qd}
    assert {k for k, _ in system.initial} == expected
    # the initial state satisfies the constraints and moves along them
    values = {**system.parameter_values(), **dict(system.initial), st.time.name: 0.0}
    for f in system.constraints:
        rate = st.dt(f)
        for expr in (f, rate):
            value = real(at(expr, {k: sp.Float(v) for k, v in values.items()}))
            assert abs(value) < 1e-12, f"{name}: initial state violates {f}"


def _acceleration_function(d: Derivation, args: list[sp.Symbol]) -> Callable[..., list[float]]:
    """q̈(t, q, q̇) as a fast numerical function, from the explicit or the mass-matrix form."""
    system = d.system
    if d.accelerations is not None:
        exprs = [_numeric(system, d.accelerations[q]) for q in d.state.q]
        return sp.lambdify(args, exprs, "math")
    kkt = _kkt_function(d, args)
    return lambda *values: kkt(*values)[0]


def _kkt_function(
    d: Derivation, args: list[sp.Symbol]
) -> Callable[..., tuple[list[float], list[float]]]:
    """(q̈, λ)(t, q, q̇) from M q̈ = F + Aᵀλ, A q̈ + b = 0, solved numerically."""
    system = d.system
    np = pytest.importorskip("numpy")
    n, m = d.state.n, len(d.multipliers)
    K = sp.zeros(n + m, n + m)
    K[:n, :n] = d.mass_matrix
    rhs = sp.Matrix(d.forcing)
    if m:
        K[:n, n:] = -d.constraint_jacobian.T
        K[n:, :n] = d.constraint_jacobian
        rhs = sp.Matrix.vstack(rhs, -sp.Matrix(d.constraint_bias))
    K_of = sp.lambdify(args, _numeric(system, K), "numpy")
    rhs_of = sp.lambdify(args, _numeric(system, rhs), "numpy")

    def solve(*values: float) -> tuple[list[float], list[float]]:
        K_value = np.array(K_of(*values), dtype=float)
        rhs_value = np.array(rhs_of(*values), dtype=float).reshape(-1)
        solution = np.linalg.solve(K_value, rhs_value)
        return list(solution[:n]), list(solution[n:])

    return solve


def _numeric(system: System, expr: sp.Expr) -> sp.Expr:
    """``expr`` with the file's parameter values substituted."""
    values = {p.symbol: sp.Float(p.value) for p in system.parameters if p.value is not None}
    return sp.sympify(expr).xreplace(values)


@pytest.mark.parametrize("name", EXAMPLES)
def test_energy_balance_along_a_trajectory(name: str) -> None:
    # h = Σ q' ∂L/∂q' − L obeys dh/dt = −∂L/∂t + Σ (Q − ∂R/∂q') q' (Goldstein §2.7): integrate our
    # accelerations with the work term alongside and check h(t1) − h(t0) − W = 0. For a
    # conservative system W = 0 and this is conservation of T + U. A constraint that moves
    # with time does work too: its force Aᵀλ adds λᵀ A q' to the power.
    solve_ivp = pytest.importorskip("scipy.integrate").solve_ivp
    d = derived(name)
    system, st = d.system, d.state
    moving = any(sp.diff(f, st.time) != 0 for f in system.constraints)
    L = d.lagrangian
    h = sum((qd * sp.diff(L, qd) for qd in st.qd), sp.S.Zero) - L
    power = -sp.diff(L, st.time) + sum(
        (
            (Q - sp.diff(system.dissipation, qd)) * qd
            for Q, qd in zip(system.forces, st.qd, strict=True)
        ),
        sp.S.Zero,
    )
    args = [st.time, *st.q, *st.qd]
    power_of = sp.lambdify(args, _numeric(system, power), "math")
    h_of = sp.lambdify(args, _numeric(system, h), "math")
    size_of = sp.lambdify(args, _numeric(system, sp.Abs(d.kinetic) + sp.Abs(d.potential)), "math")
    qdd_of = _acceleration_function(d, args)
    n = st.n
    kkt_of = _kkt_function(d, args) if moving else None
    A_of = (
        sp.lambdify(args, _numeric(system, d.constraint_jacobian).tolist(), "math")
        if moving
        else None
    )

    def f(t: float, y: list[float]) -> list[float]:
        state = y[: 2 * n]
        power = power_of(t, *state)
        if kkt_of is not None and A_of is not None:
            _, lam = kkt_of(t, *state)
            A = A_of(t, *state)
            power += sum(lam[j] * A[j][i] * state[n + i] for j in range(len(lam)) for i in range(n))
        return [*y[n : 2 * n], *qdd_of(t, *state), power]

    start = dict(system.initial)
    y0 = [start[q.name] for q in st.q] + [start[v.name] for v in st.qd] + [0.0]
    sol = solve_ivp(f, (0.0, 1.0), y0, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=False)
    assert sol.success, sol.message
    end = sol.y[:, -1]
    h0 = h_of(0.0, *y0[: 2 * n])
    h1 = h_of(sol.t[-1], *end[: 2 * n])
    scale = max(size_of(t, *y[: 2 * n]) for t, y in zip(sol.t, sol.y.T, strict=True))
    scale = max(scale, abs(end[-1]))
    assert math.isfinite(h1) and scale > 0
    drift = abs(h1 - h0 - end[-1]) / scale
    assert drift < 1e-8, f"{name}: energy drifts by {drift:.2e} (h0={h0}, h1={h1}, W={end[-1]})"
