"""Fast oracles for :mod:`lagrange_cli.rigid3d`: the orthonormality check, body energies, forms.

What is checked, and against what:

- ``rotation_problem``: matrices whose answer is known by hand — exact rotations written with
  rounded numbers (3-4-5 triangles, cos 45° to twelve digits), a cos 30° rounded to three digits
  (RᵀR − 1 ≈ 8e-5), matrices that are a reflection on one side of zero only, matrices that are
  not real on part of the range; the point the message names is checked to be one where
  RᵀR ≠ 1 really holds (and where a positive parameter is positive).
- Kinetic energies of single bodies: a compound pendulum (½ m d² θ̇² + ½ I θ̇², by hand), a
  symmetric top (½ I₁ (θ̇² + φ̇² sin²θ) + ½ I₃ (ψ̇ + φ̇ cos θ)², Goldstein §5.7, with ω from
  Goldstein (4.87)), a body with products of inertia (½ ωᵀ I ω as a matrix product here).
- The textbook forms that ``short`` promises (the module docstring): sin² + cos² = 1 used in the
  direction that shortens, constant factors pulled out.
- The messages a library user gets for a bad sequence or inertia.

Values are compared at fixed points, forms by structural equality with hand-written forms.
"""

from __future__ import annotations

import random
import re

import pytest
import sympy as sp

from lagrange_cli import rigid3d
from lagrange_cli.bodies import Body
from lagrange_cli.simplification import tidy
from lagrange_cli.symbols import State

pytestmark = pytest.mark.core

X = sp.Symbol("x", real=True)
L = sp.Symbol("L", positive=True)
ELL = sp.Symbol("l", positive=True)  # a distance
ORIGIN = (sp.S.Zero, sp.S.Zero, sp.S.Zero)
EULER = State.make("t", ["phi", "theta", "psi"])  # Goldstein's φ, θ, ψ
I1, I3, M = sp.symbols("I1 I3 M", positive=True)


def diag3(entry: sp.Expr) -> sp.Matrix:
    """diag(1, 1, entry): a rotation exactly where ``entry`` is 1."""
    return sp.Matrix([[1, 0, 0], [0, 1, 0], [0, 0, entry]])


def value(expr: sp.Expr, point: dict[sp.Symbol, float]) -> float:
    return float(sp.sympify(expr).xreplace({s: sp.Float(v, 30) for s, v in point.items()}))


def agree(a: sp.Expr, b: sp.Expr) -> bool:
    """``a`` and ``b`` have the same value at three fixed points (angles off 0 and π/2)."""
    a, b = sp.sympify(a), sp.sympify(b)
    symbols = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    for k in range(3):
        point = {s: 0.3 + 0.37 * i + 0.21 * k for i, s in enumerate(symbols)}
        if value(a, point) != pytest.approx(value(b, point), rel=1e-12, abs=1e-12):
            return False
    return True


# -- the textbook forms of ``short`` --------------------------------------------------------------
def test_short_uses_sin2_plus_cos2_in_the_direction_that_shortens() -> None:
    (x, th, psi), (pd, td, _) = EULER.q, EULER.qd
    s, c = sp.sin(x), sp.cos(x)
    # M − M cos²x = M sin²x and M − M sin²x = M cos²x
    assert rigid3d.short(M - M * c**2) == M * s**2
    assert rigid3d.short(M - M * s**2) == M * c**2
    # sin³x + sin x cos²x = sin x (sin²x + cos²x); (sin²x + cos²x)² = 1
    assert rigid3d.short(s**3 + s * c**2) == s
    assert rigid3d.short(s**4 + 2 * s**2 * c**2 + c**4) == 1
    # the squares of ω₁, ω₂ of Goldstein (4.87), ψ drops out; M l²/2 comes out as a factor
    w1 = pd * sp.sin(th) * sp.sin(psi) + td * sp.cos(psi)
    w2 = pd * sp.sin(th) * sp.cos(psi) - td * sp.sin(psi)
    assert rigid3d.short(M * ELL**2 * (w1**2 + w2**2) / 2) == (
        M * ELL**2 * (pd**2 * sp.sin(th) ** 2 + td**2) / 2
    )
    # a number or a symbol is returned as it is, even a product that could be expanded
    assert rigid3d.short(sp.Rational(3, 2)) == sp.Rational(3, 2)
    root2 = sp.sqrt(2) * (1 + sp.sqrt(2))
    assert rigid3d.short(root2) == root2
    assert rigid3d.short(M) == M


def test_short_rewrites_one_angle_at_a_time_and_any_power() -> None:
    # The rewrite must find an angle that appears only in a sine, or only in a cosine, and
    # use sin²ψ + cos²ψ = 1 on any power: sⁿ = (1 − c²)^(n//2) s^(n%2).
    (_, th, psi), (pd, _, _) = EULER.q, EULER.qd
    x = EULER.q[0]
    k = ELL * pd**2 * sp.sin(th) ** 2  # a factor the rewrite leaves alone
    s, c = sp.sin(psi), sp.cos(psi)
    assert rigid3d.short(k * (1 - s**2)) == k * c**2  # ψ only in a sine
    assert rigid3d.short(ELL * pd**2 * sp.cos(th) ** 2 * (1 - c**2)) == (
        ELL * pd**2 * sp.cos(th) ** 2 * s**2
    )  # ψ only in a cosine
    # s³ − s = s (s² − 1) = −s c²
    assert rigid3d.short(k * s**3 - k * s) == -k * s * c**2
    # (1 − cos²x)² = sin⁴x
    assert rigid3d.short(M * (1 - sp.cos(x) ** 2) ** 2) == M * sp.sin(x) ** 4
    # cos³x − cos x = −cos x sin²x is no shorter: the expression is kept as written
    assert rigid3d.short(M * sp.cos(x) ** 3 - M * sp.cos(x)) == M * sp.cos(x) ** 3 - M * sp.cos(x)


def test_short_pulls_out_constant_factors_and_keeps_powers_whole() -> None:
    x = EULER.q[0]
    (_, th, psi), (pd, _, _) = EULER.q, EULER.qd
    # M cos⁴x − M = M (cos⁴x − 1): the positive constant M comes out
    assert rigid3d.short(M * sp.cos(x) ** 4 - M) == M * (sp.cos(x) ** 4 - 1)
    # a power whose exponent is a sum (a mass growing as a^(k t + 1)) is not split into
    # a · a^(k t) while sin²ψ + cos²ψ = 1 is used
    a, k = sp.symbols("a k", positive=True)
    t = EULER.time
    grown = M * a ** (k * t + 1) * pd**2 * sp.sin(th) ** 2
    assert rigid3d.short(grown * (1 - sp.cos(psi) ** 2)) == grown * sp.sin(psi) ** 2


def test_short_leaves_expressions_past_its_budget_to_tidy(monkeypatch: pytest.MonkeyPatch) -> None:
    # tidy writes sin²ψ sin²θ with double angles; the Pythagorean form keeps the squares.
    (_, th, psi), (pd, _, _) = EULER.q, EULER.qd
    expr = M * pd**2 * sp.sin(th) ** 2 * (1 - sp.cos(psi) ** 2)
    pythagorean = M * pd**2 * sp.sin(th) ** 2 * sp.sin(psi) ** 2
    assert tidy(expr) != pythagorean
    size = sp.count_ops(expr)
    monkeypatch.setattr(rigid3d, "SHORT_BUDGET", size)  # the budget is inclusive
    assert rigid3d.short(expr) == pythagorean
    monkeypatch.setattr(rigid3d, "SHORT_BUDGET", size - 1)
    assert rigid3d.short(expr) == tidy(expr)


# -- the orthonormality check ---------------------------------------------------------------------
def test_rotations_written_with_rounded_numbers_are_accepted() -> None:
    # 0.6² + 0.8² = 1 exactly: a rotation by atan(4/3) about z
    assert rigid3d.rotation_problem(sp.Matrix([[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1]])) is None
    # cos 45° = 0.70710678118654…, cut to twelve digits: RᵀR − 1 ≈ −1e-12 (below the 1e-9
    # tolerance) and det R = 2 c² ≈ 1 − 1.1e-12, a hair under 1 but a rotation all the same
    c = sp.Float("0.707106781186", 30)
    assert rigid3d.rotation_problem(sp.Matrix([[c, -c, 0], [c, c, 0], [0, 0, 1]])) is None


def test_a_rotation_rounded_to_three_digits_is_not_orthogonal() -> None:
    # cos 30° written 0.866: 0.866² + 0.5² − 1 = −8.44e-5, far above the 1e-9 tolerance.
    # The matrix is constant, so the message names no point.
    c, s = sp.Float("0.866", 30), sp.Float("0.5", 30)
    rounded = sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    assert rigid3d.rotation_problem(rounded) == (
        "the orientation matrix is not orthogonal (RᵀR ≠ 1): its columns must be the body"
        " axes, unit vectors at right angles"
    )


def _point(message: str | None) -> dict[str, float]:
    assert message is not None and "not orthogonal" in message, message
    found = re.search(r"≠ 1 at ([^)]*)\)", message)
    assert found, message
    pairs = (item.split("=") for item in found.group(1).split(", "))
    return {name: float(v) for name, v in pairs}


def test_the_message_names_a_point_where_the_matrix_is_not_orthogonal() -> None:
    # R_z(x) with its first column stretched by a length L > 0: |first column|² = L², so
    # RᵀR ≠ 1 wherever L ≠ 1. The point in the message must be such a point, with L > 0.
    stretched = sp.Matrix(
        [[L * sp.cos(X), -sp.sin(X), 0], [L * sp.sin(X), sp.cos(X), 0], [0, 0, 1]]
    )
    message = rigid3d.rotation_problem(stretched)
    point = _point(message)
    assert set(point) == {"L", "x"}
    assert list(point) == ["L", "x"]  # in the order of the names
    assert point["L"] > 0
    assert abs(point["L"] ** 2 - 1) > 1e-3  # three significant digits shown
    # the same matrix gives the same message: the points are drawn reproducibly
    assert rigid3d.rotation_problem(stretched) == message
    # drawn by random.Random(8): a positive symbol uniformly in [0.5, 2], a real one in [−2, 2],
    # one draw per symbol in the order of their names
    rng = random.Random(8)
    drawn = {"L": rng.uniform(0.5, 2.0), "x": rng.uniform(-2.0, 2.0)}
    assert message.endswith(
        f"(RᵀR ≠ 1 at L={drawn['L']:.3g}, x={drawn['x']:.3g}): its columns must be the body axes,"
        " unit vectors at right angles"
    )


def test_a_reflection_on_either_side_of_zero_is_found() -> None:
    # x/|x| is +1 for x > 0 and −1 for x < 0: diag(1, 1, x/|x|) has determinant −1 (a
    # reflection) for x < 0 only, diag(1, 1, −x/|x|) for x > 0 only. Both must be found, so
    # the check samples a real coordinate on both sides of zero, and at more than one point.
    for sign in (1, -1):
        problem = rigid3d.rotation_problem(diag3(sign * X / sp.Abs(X)))
        assert problem is not None and "determinant −1" in problem, sign


def test_points_where_the_matrix_is_not_real_are_skipped() -> None:
    # √x/√|x| is 1 for x > 0 and i for x < 0: a rotation wherever the matrix is real.
    assert rigid3d.rotation_problem(diag3(sp.sqrt(X) / sp.sqrt(sp.Abs(X)))) is None
    # 1 + √x is real only for x ≥ 0, and then not 1 (for x > 0): a non-real sample must not
    # end the search, and the point named is a real one, x > 0
    assert _point(rigid3d.rotation_problem(diag3(1 + sp.sqrt(X))))["x"] > 0
    # √(−1 − x²) is never real: no point can be checked, the question is left open
    assert rigid3d.rotation_problem(diag3(sp.sqrt(-1 - X**2))) is None


def test_messages_for_a_bad_sequence_or_inertia() -> None:
    a = sp.Symbol("a")
    with pytest.raises(ValueError, match=r"^bad rotation sequence 'ZXZ' with 2 angles$"):
        rigid3d.sequence_rotation("ZXZ", (a, a))
    with pytest.raises(ValueError, match=r"^an inertia tensor has 3 or 6 components, not 4$"):
        rigid3d.inertia_matrix((a, a, a, a))


# -- kinetic energies of single bodies ------------------------------------------------------------
def test_planar_compound_pendulum_kinetic_energy() -> None:
    # A rod swinging about a pivot, its centre at distance d: x = d sin θ, y = −d cos θ, so
    # v² = d² θ̇²; T = ½ m d² θ̇² + ½ I θ̇² (I about the centre). No 3-D rotation.
    st = State.make("t", ["theta"])
    (th,), (thd,) = st.q, st.qd
    m, d, inertia = sp.symbols("m d I", positive=True)
    rod = Body("rod", m, (d * sp.sin(th), -d * sp.cos(th)), inertia=inertia, angle=th)
    T = rigid3d.body_kinetic_energy(rod, st)
    assert sp.simplify(T - (m * d**2 + inertia) * thd**2 / 2) == 0
    assert rigid3d.translational_kinetic_energy(rod, st) == m * d**2 * thd**2 / 2
    assert rigid3d.rotational_kinetic_energy(rod, st) == 0
    # a point mass (no inertia, no angle) has the translational part only
    bob = Body("bob", m, (d * sp.sin(th), -d * sp.cos(th)))
    assert rigid3d.body_kinetic_energy(bob, st) == m * d**2 * thd**2 / 2


def test_symmetric_top_rotational_energy_in_textbook_form() -> None:
    # Goldstein (4.87): ω = (φ̇ sin θ sin ψ + θ̇ cos ψ, φ̇ sin θ cos ψ − θ̇ sin ψ, φ̇ cos θ + ψ̇),
    # so ω₁² + ω₂² = φ̇² sin²θ + θ̇² (the ψ terms cancel by sin²ψ + cos²ψ = 1) and
    # ½ ωᵀ diag(I₁, I₁, I₃) ω = ½ I₁ (θ̇² + φ̇² sin²θ) + ½ I₃ (ψ̇ + φ̇ cos θ)² (Goldstein §5.7).
    # The same body given by its sequence and by its matrix alone.
    (phi, th, _), (pd, td, sd) = EULER.q, EULER.qd
    textbook = I1 * (td**2 + pd**2 * sp.sin(th) ** 2) / 2 + I3 * (sd + pd * sp.cos(th)) ** 2 / 2
    R = rigid3d.sequence_rotation("ZXZ", EULER.q)
    tensor = rigid3d.inertia_matrix((I1, I1, I3))
    by_sequence = Body("top", M, ORIGIN, rotation=R, inertia_tensor=tensor,
                       rotation_sequence=("ZXZ", EULER.q))  # fmt: skip
    by_matrix = Body("top", M, ORIGIN, rotation=R, inertia_tensor=tensor)
    for top in (by_sequence, by_matrix):
        assert rigid3d.rotational_kinetic_energy(top, EULER) == textbook
        assert rigid3d.body_kinetic_energy(top, EULER) == textbook  # its centre is at rest
    # a top with its centre on the figure axis at distance l: v² = l² (θ̇² + φ̇² sin²θ)
    tip = (ELL * sp.sin(th) * sp.sin(phi), -ELL * sp.sin(th) * sp.cos(phi), ELL * sp.cos(th))
    heavy = Body("top", M, tip, rotation=R, inertia_tensor=tensor,
                 rotation_sequence=("ZXZ", EULER.q))  # fmt: skip
    T_trans = M * ELL**2 * (td**2 + pd**2 * sp.sin(th) ** 2) / 2
    assert rigid3d.translational_kinetic_energy(heavy, EULER) == T_trans
    assert agree(rigid3d.body_kinetic_energy(heavy, EULER), T_trans + textbook)


def test_products_of_inertia_enter_as_omega_transpose_i_omega() -> None:
    # R = R_z(φ) R_x(θ) given as a matrix: ω = R_xᵀ e_z φ̇ + e_x θ̇ = (θ̇, φ̇ sin θ, φ̇ cos θ)
    # (the third row of R_x is (0, sin θ, cos θ)); T = ½ ωᵀ I ω with every product of inertia.
    st = State.make("t", ["phi", "theta"])
    (phi, th), (pd, td) = st.q, st.qd
    c = sp.symbols("Ixx Iyy Izz Ixy Iyz Izx")
    I_full = sp.Matrix([[c[0], c[3], c[5]], [c[3], c[1], c[4]], [c[5], c[4], c[2]]])
    R = sp.Matrix([[sp.cos(phi), -sp.sin(phi), 0], [sp.sin(phi), sp.cos(phi), 0], [0, 0, 1]])
    R = R * sp.Matrix([[1, 0, 0], [0, sp.cos(th), -sp.sin(th)], [0, sp.sin(th), sp.cos(th)]])
    body = Body("gimbal", M, ORIGIN, rotation=sp.ImmutableMatrix(R),
                inertia_tensor=rigid3d.inertia_matrix(c))  # fmt: skip
    w = sp.Matrix([td, pd * sp.sin(th), pd * sp.cos(th)])
    assert rigid3d.body_angular_velocity(body, st) == tuple(w)
    T = rigid3d.rotational_kinetic_energy(body, st)
    assert agree(T, (w.T * I_full * w)[0] / 2)
