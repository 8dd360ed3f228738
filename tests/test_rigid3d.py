"""3-D rigid bodies (issue 8): rotations, angular velocity, inertia, and textbook oracles.

References are independent: ``sympy.physics.mechanics`` (ReferenceFrame.orient_body_fixed,
RigidBody, LagrangesMethod) built here, converted to our plain symbols by name; and the
textbook results (Goldstein §5.5-5.7) for the heavy top, the free body, the gyroscope and the
compound pendulum.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from sympy.physics import mechanics as me

from lagrange_cli import rigid3d
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import System, load_system, parse_system
from lagrange_cli.symbols import State

SYSTEMS = Path(__file__).resolve().parent.parent / "systems"
T = me.dynamicsymbols._t


# -- helpers --------------------------------------------------------------------------------------
def by_name(system: System) -> dict[str, sp.Symbol]:
    st = system.state
    table = {s.name: s for s in (st.time, *st.q, *st.qd, *st.qdd)}
    table.update({p.name: p.symbol for p in system.parameters})
    return table


def plain(expr: sp.Expr, state: State) -> sp.Expr:
    """A ``sympy.physics.mechanics`` expression with q(t), q'(t), q''(t) as our plain symbols."""
    mapping: dict[sp.Expr, sp.Expr] = {}
    for q, qd, qdd in zip(state.q, state.qd, state.qdd, strict=True):
        f = me.dynamicsymbols(q.name)
        mapping[f.diff(T, 2)] = qdd
        mapping[f.diff(T)] = qd
        mapping[f] = q
    mapping[T] = state.time
    return sp.sympify(expr).xreplace(mapping)


def random_values(system: System, rng: random.Random) -> dict[str, float]:
    """Values by name: angles in (0.3, 1.2) (off the Euler-angle singularities), rates in ±2."""
    st = system.state
    values = {st.time.name: rng.uniform(0, 1)}
    values.update({q.name: rng.uniform(0.3, 1.2) for q in st.q})
    values.update({v.name: rng.uniform(-2, 2) for v in (*st.qd, *st.qdd)})
    values.update({p.name: rng.uniform(0.5, 2.0) for p in system.parameters})
    return values


def at(expr: sp.Expr, values: dict[str, float]) -> float:
    e = sp.sympify(expr)
    return float(e.xreplace({s: sp.Float(values[s.name], 30) for s in e.free_symbols}).evalf(30))


def same(a: sp.Expr, b: sp.Expr, system: System, points: int = 4) -> bool:
    """``a`` and ``b`` agree at random states (trigonometric identities need no simplifier)."""
    rng = random.Random(11)
    for _ in range(points):
        values = random_values(system, rng)
        if at(a, values) != pytest.approx(at(b, values), rel=1e-12, abs=1e-12):
            return False
    return True


def matrix_at(m: sp.Matrix, values: dict[str, float]) -> np.ndarray:
    return np.array([[at(m[i, k], values) for k in range(m.shape[1])] for i in range(m.shape[0])])


def reference(
    system: System, sequence: str, offset: tuple[sp.Expr, sp.Expr, sp.Expr]
) -> tuple[sp.Matrix, sp.Matrix]:
    """M and F of the system's single 3-D body built with ``sympy.physics.mechanics``.

    The body is rotated by ``sequence`` through the coordinates, its centre of mass at
    ``offset`` (body axes) from a fixed point, the potential taken from the file.
    """
    st = system.state
    (body,) = system.rigid_bodies
    assert body.inertia_tensor is not None
    qs = [me.dynamicsymbols(q.name) for q in st.q]
    to_fn = dict(zip(st.q, qs, strict=True))
    N = me.ReferenceFrame("N")
    B = me.ReferenceFrame("B")
    B.orient_body_fixed(N, tuple(qs), sequence)
    pivot = me.Point("O")
    pivot.set_vel(N, 0)
    G = pivot.locatenew("G", offset[0] * B.x + offset[1] * B.y + offset[2] * B.z)
    G.v2pt_theory(pivot, N, B)
    i = body.inertia_tensor
    dyadic = me.inertia(B, i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[1, 2], i[2, 0])
    rb = me.RigidBody(body.name, G, B, body.mass, (dyadic, G))
    rb.potential_energy = system.potential.xreplace(to_fn)
    lm = me.LagrangesMethod(me.Lagrangian(N, rb), qs)
    lm.form_lagranges_equations()
    return plain(lm.mass_matrix, st), plain(lm.forcing, st)


def accelerations_at(d: Derivation, values: dict[str, float]) -> dict[str, float]:
    """q̈ at a state, by solving M q̈ = F numerically."""
    M = matrix_at(d.mass_matrix, values)
    F = matrix_at(d.forcing, values)[:, 0]
    qdd = np.linalg.solve(M, F)
    return {a.name: float(x) for a, x in zip(d.state.qdd, qdd, strict=True)}


@pytest.fixture(scope="module")
def top() -> Derivation:
    return derive(load_system(SYSTEMS / "heavy_top.yaml"))


@pytest.fixture(scope="module")
def free_body() -> Derivation:
    return derive(load_system(SYSTEMS / "free_asymmetric_body.yaml"), solve="never")


@pytest.fixture(scope="module")
def gyroscope() -> Derivation:
    return derive(load_system(SYSTEMS / "gyroscope.yaml"))


@pytest.fixture(scope="module")
def pendulum3d() -> Derivation:
    return derive(load_system(SYSTEMS / "compound_pendulum_3d.yaml"), solve="never")


# -- rotations and angular velocity ---------------------------------------------------------------
@pytest.mark.parametrize("sequence", rigid3d.SEQUENCES)
def test_rotation_and_angular_velocity_match_orient_body_fixed(sequence: str) -> None:
    state = State.make("t", ["q1", "q2", "q3"])
    R = rigid3d.sequence_rotation(sequence, state.q)
    generic = rigid3d.angular_velocity(R, state)  # from Rᵀ Ṙ, simplified
    exact = rigid3d.sequence_angular_velocity(sequence, state.q, state)  # by the product rule
    qs = me.dynamicsymbols("q1 q2 q3")
    N, B = me.ReferenceFrame("N"), me.ReferenceFrame("B")
    B.orient_body_fixed(N, tuple(qs), sequence)
    R_ref = plain(N.dcm(B), state)
    w_ref = plain(B.ang_vel_in(N).to_matrix(B), state)
    rng = random.Random(sequence)
    for _ in range(2):
        values = {s.name: rng.uniform(-2, 2) for s in (*state.q, *state.qd)}
        assert np.allclose(matrix_at(R, values), matrix_at(R_ref, values), atol=1e-13)
        for w in (generic, exact):
            ours = np.array([at(x, values) for x in w])
            assert np.allclose(ours, matrix_at(w_ref, values)[:, 0], atol=1e-13)


def test_angular_velocity_is_short_for_euler_angles() -> None:
    state = State.make("t", ["phi", "theta", "psi"])
    phi, theta, psi = state.q
    pd, td, sd = state.qd
    # Goldstein (4.87), body components of ω for the x-convention Euler angles
    textbook = (
        pd * sp.sin(theta) * sp.sin(psi) + td * sp.cos(psi),
        pd * sp.sin(theta) * sp.cos(psi) - td * sp.sin(psi),
        pd * sp.cos(theta) + sd,
    )
    assert rigid3d.sequence_angular_velocity("ZXZ", state.q, state) == textbook
    assert rigid3d.angular_velocity(rigid3d.sequence_rotation("ZXZ", state.q), state) == textbook
    # angles may be any expressions: a disc spun at a constant rate w about its tilted axis
    w = sp.Symbol("w", positive=True)
    spun = rigid3d.sequence_angular_velocity("ZXZ", (phi, theta, w * state.time), state)
    assert spun[2] == pd * sp.cos(theta) + w


def test_axis_rotation_is_right_handed() -> None:
    a = sp.Symbol("a")
    assert rigid3d.axis_rotation("Z", a) * sp.Matrix([1, 0, 0]) == sp.Matrix(
        [sp.cos(a), sp.sin(a), 0]
    )
    assert rigid3d.axis_rotation("x", a) * sp.Matrix([0, 1, 0]) == sp.Matrix(
        [0, sp.cos(a), sp.sin(a)]
    )
    with pytest.raises(ValueError, match="bad rotation sequence"):
        rigid3d.sequence_rotation("ZZX", (a, a, a))


def test_inertia_matrix_follows_sympy_inertia_convention() -> None:
    c = sp.symbols("xx yy zz xy yz zx")
    B = me.ReferenceFrame("B")
    assert rigid3d.inertia_matrix(c) == me.inertia(B, *c).to_matrix(B)
    assert rigid3d.inertia_matrix(c[:3]) == sp.diag(*c[:3])
    with pytest.raises(ValueError):
        rigid3d.inertia_matrix(c[:4])


FULL_TENSOR = """
coordinates: [a, b, c]
parameters: [M, A, B, C, D, E1, F]
rigid_bodies:
  slab:
    mass: M
    position: [a, 0, 0]
    orientation: {sequence: YZX, angles: [a, b, c]}
    inertia: [A, B, C, D, E1, F]
"""


def test_six_component_inertia_kinetic_energy_matches_rigid_body() -> None:
    system = parse_system(FULL_TENSOR)
    st = system.state
    (body,) = system.rigid_bodies
    names = by_name(system)
    qs = me.dynamicsymbols("a b c")
    N, B = me.ReferenceFrame("N"), me.ReferenceFrame("B")
    B.orient_body_fixed(N, tuple(qs), "YZX")
    G = me.Point("G")
    G.set_vel(N, qs[0].diff(T) * N.x)
    p = [names[n] for n in ("A", "B", "C", "D", "E1", "F")]
    rb = me.RigidBody("slab", G, B, names["M"], (me.inertia(B, *p), G))
    reference_T = plain(rb.kinetic_energy(N), st)
    ours = rigid3d.body_kinetic_energy(body, st)
    rng = random.Random(6)
    for _ in range(4):
        values = random_values(system, rng)
        assert at(ours, values) == pytest.approx(at(reference_T, values), rel=1e-12)


def test_matrix_orientation_gives_the_same_body_as_the_sequence() -> None:
    seq = load_system(SYSTEMS / "heavy_top.yaml")
    R = seq.rigid_bodies[0].rotation
    assert R is not None
    rows = "[" + ", ".join("[" + ", ".join(str(R[i, k]) for k in range(3)) + "]" for i in range(3))
    text = (SYSTEMS / "heavy_top.yaml").read_text()
    text = text.replace("{sequence: ZXZ, angles: [phi, theta, psi]}", "{matrix: " + rows + "]}")
    assert "matrix" in text
    mat = parse_system(text, "top.yaml")
    (body,) = mat.rigid_bodies
    assert body.rotation == R
    assert (
        sp.simplify(
            rigid3d.rotational_kinetic_energy(body, mat.state)
            - rigid3d.rotational_kinetic_energy(seq.rigid_bodies[0], seq.state)
        )
        == 0
    )


def test_rotation_matrices_for_drawing_body_axes() -> None:
    system = load_system(SYSTEMS / "gyroscope.yaml")
    axes = rigid3d.rotation_matrices(system)
    assert list(axes) == ["disc"]
    a, b, c = system.state.q
    expected = (
        rigid3d.axis_rotation("Z", a)
        * rigid3d.axis_rotation("Y", b)
        * rigid3d.axis_rotation("X", c)
    )
    assert axes["disc"] == expected
    assert rigid3d.rotation_matrix(system.rigid_bodies[0]) == expected
    planar = load_system(SYSTEMS / "rolling_disc.yaml")
    assert rigid3d.rotation_matrices(planar) == {}
    assert rigid3d.rotational_energy(planar) == 0


# -- the heavy symmetric top (Lagrange top) -------------------------------------------------------
def test_top_kinetic_energy_in_textbook_form(top: Derivation) -> None:
    s = by_name(top.system)
    (body,) = top.system.rigid_bodies
    th, thd, phd, psd = s["theta"], s["theta_dot"], s["phi_dot"], s["psi_dot"]
    I1, I3, M, arm = s["I1"], s["I3"], s["M"], s["l"]
    nutation = thd**2 + phd**2 * sp.sin(th) ** 2
    spin = psd + phd * sp.cos(th)
    # Goldstein (5.63): T = ½ I₁ (θ̇² + φ̇² sin²θ) + ½ I₃ (ψ̇ + φ̇ cos θ)², with I₁ about the tip
    assert (
        rigid3d.rotational_kinetic_energy(body, top.state) == I1 * nutation / 2 + I3 * spin**2 / 2
    )
    assert rigid3d.body_kinetic_energy(body, top.state) == (
        I1 * nutation / 2 + I3 * spin**2 / 2 + M * arm**2 * nutation / 2
    )
    textbook = (I1 + M * arm**2) * nutation / 2 + I3 * spin**2 / 2
    assert same(top.kinetic, textbook, top.system)
    assert top.potential == M * s["g"] * arm * sp.cos(th)


def test_top_cyclic_momenta_and_energy_are_conserved(top: Derivation) -> None:
    s = by_name(top.system)
    st = top.state
    L = top.lagrangian
    th, phd, psd = s["theta"], s["phi_dot"], s["psi_dot"]
    I1, I3, M, arm = s["I1"], s["I3"], s["M"], s["l"]
    assert sp.diff(L, s["phi"]) == 0 and sp.diff(L, s["psi"]) == 0
    p_psi = sp.diff(L, psd)
    p_phi = sp.diff(L, phd)
    assert same(p_psi, I3 * (psd + phd * sp.cos(th)), top.system)
    expected_p_phi = (I1 + M * arm**2) * phd * sp.sin(th) ** 2 + I3 * sp.cos(th) * (
        psd + phd * sp.cos(th)
    )
    assert same(p_phi, expected_p_phi, top.system)
    energy = top.kinetic + top.potential
    assert top.accelerations is not None
    solved = {qdd: top.accelerations[q] for q, qdd in zip(st.q, st.qdd, strict=True)}
    rng = random.Random(5)
    for quantity in (p_phi, p_psi, energy):
        rate = st.dt(quantity).xreplace(solved)
        for _ in range(3):
            assert abs(at(rate, random_values(top.system, rng))) < 1e-20


def test_top_matches_sympy_mechanics(top: Derivation) -> None:
    s = by_name(top.system)
    M_ref, F_ref = reference(top.system, "ZXZ", (0, 0, s["l"]))
    rng = random.Random(1)
    for _ in range(3):
        values = random_values(top.system, rng)
        assert np.allclose(matrix_at(top.mass_matrix, values), matrix_at(M_ref, values), atol=1e-12)
        assert np.allclose(matrix_at(top.forcing, values), matrix_at(F_ref, values), atol=1e-12)


def test_top_sleeping_and_steady_precession(top: Derivation) -> None:
    """Steady precession at nutation angle θ: M g l = φ̇ (I₃ ω₃ − I₁' φ̇ cos θ) (Goldstein §5.7)."""
    s = by_name(top.system)
    assert top.accelerations is not None
    values = {"M": 1.0, "l": 0.2, "g": 9.81, "I1": 0.01, "I3": 0.004, "t": 0.0}
    theta, w3 = 0.6, 300.0
    I1p = values["I1"] + values["M"] * values["l"] ** 2
    # the slow root of I₁' cos θ φ̇² − I₃ ω₃ φ̇ + M g l = 0
    a, b, c = I1p * math.cos(theta), -values["I3"] * w3, values["M"] * values["g"] * values["l"]
    phd = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    values.update(phi=0.3, theta=theta, psi=0.1, phi_dot=phd, theta_dot=0.0)
    values["psi_dot"] = w3 - phd * math.cos(theta)
    for q in top.state.q:
        assert abs(at(top.accelerations[q], values)) < 1e-9
    assert s["theta"] in top.accelerations


# -- the free asymmetric body: Euler's equations, and the tennis-racket instability ---------------
def test_free_body_obeys_eulers_equations(free_body: Derivation) -> None:
    st = free_body.state
    (body,) = free_body.system.rigid_bodies
    assert body.rotation is not None and body.inertia_tensor is not None
    w = rigid3d.body_angular_velocity(body, st)
    assert w is not None
    moments_ = [body.inertia_tensor[i, i] for i in range(3)]
    rng = random.Random(3)
    for _ in range(4):
        values = random_values(free_body.system, rng)
        values.update(accelerations_at(free_body, values))
        omega = [at(x, values) for x in w]
        rate = [at(st.dt(x), values) for x in w]
        moments = [at(x, values) for x in moments_]
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            # Euler (Goldstein 5.39): I_i ω̇_i = (I_j − I_k) ω_j ω_k
            lhs = moments[i] * rate[i]
            rhs = (moments[j] - moments[k]) * omega[j] * omega[k]
            assert lhs == pytest.approx(rhs, rel=1e-10, abs=1e-12)


def test_free_body_matches_sympy_mechanics(free_body: Derivation) -> None:
    M_ref, F_ref = reference(free_body.system, "ZXZ", (0, 0, 0))
    rng = random.Random(2)
    for _ in range(3):
        values = random_values(free_body.system, rng)
        assert np.allclose(matrix_at(free_body.mass_matrix, values), matrix_at(M_ref, values))
        assert np.allclose(matrix_at(free_body.forcing, values), matrix_at(F_ref, values))


def _simulate(d: Derivation, y0: list[float], t_end: float) -> tuple[np.ndarray, np.ndarray]:
    """Integrate M q̈ = F numerically; returns times and the body-frame ω along the path."""
    st = d.state
    values = d.system.parameter_values()
    params = {p.symbol: values[p.name] for p in d.system.parameters}
    args = (*st.q, *st.qd)
    M = sp.lambdify(args, d.mass_matrix.xreplace(params), "numpy")
    F = sp.lambdify(args, d.forcing.xreplace(params), "numpy")
    (body,) = d.system.rigid_bodies
    assert body.rotation is not None
    w = sp.lambdify(args, sp.Matrix(rigid3d.body_angular_velocity(body, st)), "numpy")
    n = st.n

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        qdd = np.linalg.solve(np.array(M(*y), dtype=float), np.array(F(*y), dtype=float)[:, 0])
        return np.concatenate([y[n:], qdd])

    sol = solve_ivp(rhs, (0, t_end), y0, rtol=1e-10, atol=1e-12, dense_output=True)
    assert sol.success
    times = np.linspace(0, t_end, 600)
    ys = sol.sol(times)
    omega = np.array([np.array(w(*ys[:, i]), dtype=float)[:, 0] for i in range(len(times))])
    return times, omega


def test_intermediate_axis_is_unstable_and_the_major_axis_stable(free_body: Derivation) -> None:
    initial = dict(free_body.system.initial)
    assert initial["theta"] == pytest.approx(math.pi / 2)
    # ZXZ at θ = π/2, ψ = 0: ω = (θ̇, φ̇, ψ̇). Spin 2 about the intermediate axis, nudged:
    y0 = [0.0, math.pi / 2, 0.0, 2.0, 0.01, 0.0]
    _, omega = _simulate(free_body, y0, 12.0)
    assert omega[0, 1] == pytest.approx(2.0)
    assert omega[:, 1].min() < -1.9  # the spin has flipped over
    moments = np.array([1.0, 2.0, 3.0])
    energy = 0.5 * (moments * omega**2).sum(axis=1)
    momentum = np.linalg.norm(moments * omega, axis=1)
    assert np.ptp(energy) < 1e-7 and np.ptp(momentum) < 1e-7
    # the same nudge to a spin about the major axis (body z) stays a small wobble
    _, omega = _simulate(free_body, [0.0, math.pi / 2, 0.0, 0.0, 0.01, 2.0], 12.0)
    assert omega[:, 2].min() > 1.99
    assert np.abs(omega[:, :2]).max() < 0.05


# -- the gyroscope: a disc on a massless axle -----------------------------------------------------
def test_gyroscope_precesses_steadily_at_mgl_over_spin_momentum(gyroscope: Derivation) -> None:
    s = by_name(gyroscope.system)
    assert gyroscope.accelerations is not None
    M, r, arm, g = s["M"], s["r"], s["l"], s["g"]
    spin = sp.Symbol("spin", positive=True)
    precession = M * g * arm / (M * r**2 / 2 * spin)  # Ω = M g l / (I_s ω_s)
    steady = {s["b"]: 0, s["b_dot"]: 0, s["a_dot"]: precession, s["c_dot"]: spin}
    for q in gyroscope.state.q:
        assert sp.simplify(gyroscope.accelerations[q].xreplace(steady)) == 0
    # a slower precession lets the axle dip (b grows: b̈ > 0)
    slower = {**steady, s["a_dot"]: precession / 2}
    assert sp.simplify(gyroscope.accelerations[s["b"]].xreplace(slower)).is_positive
    values = {p.symbol: p.value for p in gyroscope.system.parameters}
    expected = float(precession.xreplace({spin: 500, **values}))
    assert dict(gyroscope.system.initial)["a_dot"] == pytest.approx(expected, rel=1e-5)


def test_gyroscope_matches_sympy_mechanics(gyroscope: Derivation) -> None:
    s = by_name(gyroscope.system)
    M_ref, F_ref = reference(gyroscope.system, "ZYX", (s["l"], 0, 0))
    rng = random.Random(4)
    for _ in range(3):
        values = random_values(gyroscope.system, rng)
        assert np.allclose(matrix_at(gyroscope.mass_matrix, values), matrix_at(M_ref, values))
        assert np.allclose(matrix_at(gyroscope.forcing, values), matrix_at(F_ref, values))


# -- the compound pendulum swinging in 3-D --------------------------------------------------------
def test_compound_pendulum_3d_matches_sympy_mechanics(pendulum3d: Derivation) -> None:
    s = by_name(pendulum3d.system)
    M_ref, F_ref = reference(pendulum3d.system, "XYZ", (0, 0, -s["l"]))
    rng = random.Random(7)
    for _ in range(3):
        values = random_values(pendulum3d.system, rng)
        assert np.allclose(matrix_at(pendulum3d.mass_matrix, values), matrix_at(M_ref, values))
        assert np.allclose(matrix_at(pendulum3d.forcing, values), matrix_at(F_ref, values))


def test_compound_pendulum_3d_small_swings_have_huygens_frequencies(
    pendulum3d: Derivation,
) -> None:
    st = pendulum3d.state
    s = by_name(pendulum3d.system)
    rest = {x: 0 for x in (*st.q, *st.qd)}
    M0 = pendulum3d.mass_matrix.xreplace(rest)
    K = -pendulum3d.forcing.jacobian(st.q).xreplace(rest)
    Ml2 = s["M"] * s["l"] ** 2
    assert sp.diag(s["Ix"] + Ml2, s["Iy"] + Ml2, s["Iz"]) == M0
    assert sp.diag(s["M"] * s["g"] * s["l"], s["M"] * s["g"] * s["l"], 0) == K
    # swinging in the plane b = c = 0, it is the planar compound pendulum
    planar = {s["b"]: 0, s["c"]: 0, s["b_dot"]: 0, s["c_dot"]: 0}
    M1 = pendulum3d.mass_matrix.xreplace(planar)
    F1 = pendulum3d.forcing.xreplace(planar)
    assert sp.simplify(F1[0] / M1[0, 0]) == -s["M"] * s["g"] * s["l"] * sp.sin(s["a"]) / (
        s["Ix"] + Ml2
    )


# -- the file format ------------------------------------------------------------------------------
BASE = """coordinates: [a, b, c]
parameters: [m, I1, I2, I3]
rigid_bodies:
  body:
    mass: m
    position: [0, 0, 0]
"""

INVALID = [
    (
        "    angle: a\n    orientation: {sequence: ZXZ, angles: [a, b, c]}\n"
        "    inertia: [I1, I2, I3]\n",
        "f.yaml:7:12: error: a body has either 'angle' (planar) or 'orientation' (3-D), not both",
    ),
    (
        "    inertia: I1\n",
        "f.yaml:5:5: error: a rigid body needs 'angle' (planar) or 'orientation' (3-D)",
    ),
    (
        "    angle: a\n    inertia: [I1, I2, I3]\n",
        "f.yaml:8:14: error: a list of moments of inertia needs 'orientation' (a 3-D body);"
        " a planar body, with 'angle', has one moment of inertia",
    ),
    (
        "    orientation: {sequence: ZXZ, angles: [a, b, c]}\n    inertia: I1\n",
        "f.yaml:8:14: error: a 3-D body's inertia is a list of 3 principal moments [I1, I2, I3]"
        " or of 6 components [Ixx, Iyy, Izz, Ixy, Iyz, Izx], got text",
    ),
    (
        "    orientation: {sequence: ZXZ, angles: [a, b, c]}\n    inertia: [I1, I2, I3, I1]\n",
        "f.yaml:8:14: error: a 3-D body's inertia is a list of 3 principal moments [I1, I2, I3]"
        " or of 6 components [Ixx, Iyy, Izz, Ixy, Iyz, Izx], got 4 entries",
    ),
    (
        "    orientation: {sequence: ZZX, angles: [a, b, c]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:29: error: 'ZZX' is not a rotation sequence: use three of X, Y, Z with no axis"
        " twice in a row, e.g. ZXZ (Euler angles) or ZYX (Tait–Bryan angles)",
    ),
    (
        "    orientation: {sequence: ZXZ, angles: [a, b]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:42: error: expected a list of 3 angles, got 2",
    ),
    (
        "    orientation: {sequence: ZXZ, matrix: [[1,0,0],[0,1,0],[0,0,1]]}\n"
        "    inertia: [I1, I2, I3]\n",
        "f.yaml:7:18: error: give either 'sequence' and 'angles', or 'matrix', not both",
    ),
    (
        "    orientation: {matrix: [[1,0,0],[0,1,0]]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:27: error: a rotation matrix is a list of 3 rows of 3 expressions",
    ),
    (
        "    orientation: {matrix: [[cos(a),sin(a),0],[sin(a),cos(a),0],[0,0,1]]}\n"
        "    inertia: [I1, I2, I3]\n",
        "f.yaml:7:18: error: the orientation matrix is not orthogonal (RᵀR ≠ 1 at a=-1.09):"
        " its columns must be the body axes, unit vectors at right angles",
    ),
    (
        "    orientation: {matrix: [[1,0,0],[0,1,0],[0,0,-1]]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:18: error: the orientation matrix has determinant −1: a reflection, not a"
        " rotation (its columns must be right-handed body axes; swap two or negate one)",
    ),
    (
        "    orientation: {sequence: zyx, angles: [a, b_dot, c]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:46: error: orientation of 'body' cannot depend on velocities (b_dot)",
    ),
    (
        "    orientation: {sequense: ZXZ, angles: [a, b, c]}\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:19: error: unknown key of orientation 'sequense' (did you mean 'sequence'?)",
    ),
    (
        "    orientation: {sequence: ZXZ, angles: [a, b, c]}\n    inertia: [I1, I2*a, I3]\n",
        "f.yaml:8:19: error: inertia of 'body' must be constant (numbers and parameters), but it"
        " depends on a",
    ),
    (
        "    orientation: ZXZ\n    inertia: [I1, I2, I3]\n",
        "f.yaml:7:18: error: expected a mapping {sequence, angles} or {matrix}, got text",
    ),
]


@pytest.mark.parametrize(("body", "message"), INVALID)
def test_invalid_3d_bodies_are_reported_where_they_are(body: str, message: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_system(BASE + body, "f.yaml")
    assert [str(d) for d in caught.value.diagnostics] == [message]


@pytest.mark.parametrize("sequence", [*rigid3d.SEQUENCES, "zxz", "Xyz"])
def test_every_rotation_sequence_is_accepted(sequence: str) -> None:
    body = (
        f"    orientation: {{sequence: {sequence}, angles: [a, b, c]}}\n    inertia: [I1, I2, I3]\n"
    )
    system = parse_system(BASE + body, "f.yaml")
    a, b, c = system.state.q
    assert system.rigid_bodies[0].rotation == rigid3d.sequence_rotation(sequence, (a, b, c))


def test_orthogonal_matrix_of_numbers_and_parameters_is_accepted() -> None:
    body = (
        "    orientation: {matrix: [[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1]]}\n"
        "    inertia: [I1, I2, I3, 0, 0, I1/10]\n"
    )
    system = parse_system(BASE + body, "f.yaml")
    (b,) = system.rigid_bodies
    assert b.inertia_tensor is not None and b.inertia_tensor[0, 2] == b.inertia_tensor[2, 0]
    assert rigid3d.rotational_kinetic_energy(b, system.state) == 0  # it does not move
    # an undecidable matrix (entries not real at any sample) is not refused
    assert (
        rigid3d.rotation_problem(sp.Matrix(3, 3, [sp.sqrt(-1 - sp.Symbol("k", positive=True))] * 9))
        is None
    )


def test_3d_examples_load() -> None:
    for name in ("heavy_top", "free_asymmetric_body", "gyroscope", "compound_pendulum_3d"):
        system = load_system(SYSTEMS / f"{name}.yaml")
        (body,) = system.rigid_bodies
        assert body.rotation is not None and body.inertia_tensor is not None
        assert rigid3d.rotation_problem(body.rotation) is None
