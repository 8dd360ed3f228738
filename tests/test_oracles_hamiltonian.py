"""The Hamiltonian picture checked against Legendre transforms done by hand.

Each system below is small enough to invert on paper: p = ∂L/∂q̇ is solved for q̇, H = Σ p q̇ − L
is written out, and Hamilton's equations q̇ = ∂H/∂p, ṗ = −∂H/∂q − ∂R/∂q̇ + Q + Σ λ ∂f/∂q are
derived in the comment above each test (Goldstein §8.1; the minimal-coupling and full-mass-matrix
cases are in ``test_core_oracles.py``). The cases here are the ones those leave out: a diagonal
mass matrix that depends on the coordinates (polar coordinates, T = x x'²/4), unit entries and unit
determinants (M = 1, det M = 1, a force of exactly 1, a constraint row of ±1), a full singular
mass matrix, non-conservative terms on a Lagrangian that is not quadratic in the velocities, the
size limits of the transform, and how the section of ``derive --hamiltonian`` names, orders and
prints its rows (hand-written forms of small inputs; the JSON values are read back and compared
by value).

Comparisons are by value at three fixed points of all symbols, as in ``test_core_oracles.py``.
"""

from __future__ import annotations

import pytest
import sympy as sp
from oracles import POLAR, N, sample

from lagrange_cli import hamiltonian as hmod
from lagrange_cli import limits
from lagrange_cli.hamiltonian import (
    Hamiltonian,
    hamiltonian,
    momentum_symbol,
    section,
    show,
    show_matrix,
    show_name,
    style_of,
)
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import parse_system
from lagrange_cli.simplification import ops

pytestmark = pytest.mark.core

# -- the systems ------------------------------------------------------------------------------

#: An oscillator of unit mass and unit stiffness, pushed by a unit constant force.
UNIT_OSCILLATOR = """
coordinates: [x]
kinetic: x_dot**2/2
potential: x**2/2
forces: {x: 1}
"""

#: An inertia that grows with the coordinate, T = x x'²/4 (M = x/2).
GROWING = """
coordinates: [x]
kinetic: x*x_dot**2/4
"""

#: A full mass matrix of unit determinant, M = [[2, 1], [1, 1]].
UNIT_DETERMINANT = """
coordinates: [x, y]
parameters: [k]
kinetic: x_dot**2 + x_dot*y_dot + y_dot**2/2
potential: k*x**2/2
"""

#: A full singular mass matrix, M = m [[1, 1], [1, 1]] (only x + y has inertia), with a
#: velocity constraint.
FULL_SINGULAR = """
coordinates: [x, y]
parameters: [m, w]
kinetic: m*(x_dot + y_dot)**2/2
velocity_constraints:
  - x_dot - w*y
"""

#: Two masses joined by a rigid link of length l, the first on a spring: f = x − y − l.
LINKED = """
coordinates: [x, y]
parameters: [m1, m2, k, l]
particles:
  a: {mass: m1, position: [x]}
  b: {mass: m2, position: [y]}
potential: k*x**2/2
constraints:
  - x - y - l
"""

#: A bead in a plane whose x velocity is tied to its y position: x' − w y = 0.
TIED = """
coordinates: [x, y]
parameters: [m, w]
particles:
  bead: {mass: m, position: [x, y]}
velocity_constraints:
  - x_dot - w*y
"""

#: A Lagrangian exponential in the velocity, with viscous damping.
EXP_DAMPED = """
coordinates: [x]
parameters: [m, k, b]
kinetic: m*exp(x_dot)
potential: k*x**2/2
dissipation: b*x_dot**2/2
"""

#: The same kinetic term in two coordinates, coupled by a spring.
EXP_TWO = """
coordinates: [x, y]
parameters: [m, k]
kinetic: m*exp(x_dot) + m*exp(y_dot)
potential: k*(x - y)**2/2
"""

#: ... and in three.
EXP_THREE = """
coordinates: [x, y, z]
parameters: [m]
kinetic: m*exp(x_dot) + m*exp(y_dot) + m*exp(z_dot)
"""


#: A Lagrangian exponential in the velocity whose momentum m exp(x') P(x) has a polynomial P of
#: 50 terms: past the size below which p = ∂L/∂q̇ is handed to ``solve``.
BIG_MOMENTUM = f"""
coordinates: [x]
parameters: [{", ".join(f"a{k}" for k in range(1, 51))}]
kinetic: exp(x_dot)*(1 + {" + ".join(f"a{k}*x**{k}" for k in range(1, 51))})
"""


def chain(n: int, coupled: bool) -> str:
    """n unit masses on unit springs; ``coupled`` adds (Σ q̇)²/2, so M = 1 + 𝟙𝟙ᵀ (full)."""
    names = [f"x{i}" for i in range(1, n + 1)]
    kinetic = " + ".join(f"{q}_dot**2/2" for q in names)
    if coupled:
        kinetic += " + (" + " + ".join(f"{q}_dot" for q in names) + ")**2/2"
    potential = " + ".join(f"{q}**2/2" for q in names)
    return f"coordinates: [{', '.join(names)}]\nkinetic: {kinetic}\npotential: {potential}\n"


# -- helpers ----------------------------------------------------------------------------------

_CACHE: dict[str, Derivation] = {}


def derived(text: str) -> Derivation:
    if text not in _CACHE:
        _CACHE[text] = derive(parse_system(text, "<hamiltonian>"))
    return _CACHE[text]


def same(ours: object, ref: object) -> bool:
    """Equal values to 1e-15 at three points of all symbols (momenta positive or not)."""
    a, b = sp.sympify(ours), sp.sympify(ref)
    symbols = a.free_symbols | b.free_symbols
    for k in range(3):
        point = {s: sample(s, k) for s in symbols}
        u, v = complex(a.xreplace(point).evalf(25)), complex(b.xreplace(point).evalf(25))
        if not abs(u - v) <= 1e-15 * max(1.0, abs(u), abs(v)):
            return False
    return True


def assert_all_same(ours: object, refs: list[sp.Expr], what: str) -> None:
    assert ours is not None, what
    ours = list(ours)  # type: ignore[call-overload]
    assert len(ours) == len(refs), what
    for a, b in zip(ours, refs, strict=True):
        assert same(a, b), f"{what}: {a}, expected {b}"


def assert_transform(
    h: Hamiltonian, H: sp.Expr, velocities: list[sp.Expr], rates: list[sp.Expr]
) -> None:
    assert h.note == "", h.note
    assert h.hamiltonian is not None and same(h.hamiltonian, H), f"H = {h.hamiltonian}, not {H}"
    assert_all_same(h.velocities, velocities, "q'")
    assert_all_same(h.momentum_rates, rates, "p'")


# -- the Legendre transform by hand ------------------------------------------------------------


def test_momenta_are_real_symbols_named_after_their_coordinates() -> None:
    d = derived(POLAR)
    s = N(d, momenta=True)
    assert momentum_symbol(s.phi) == sp.Symbol("p_phi", real=True)
    assert momentum_symbol(s.r).is_real is True
    assert hamiltonian(d).momenta == (sp.Symbol("p_r", real=True), sp.Symbol("p_phi", real=True))


def test_polar_coordinates_give_the_centrifugal_term() -> None:
    # T = m (r'² + r² φ'²)/2: p_r = m r', p_φ = m r² φ' (M = diag(m, m r²) depends on r).
    # H = p_r²/2m + p_φ²/(2 m r²) + k r²/2, so r' = p_r/m, φ' = p_φ/(m r²),
    # ṗ_r = −∂H/∂r = p_φ²/(m r³) − k r, ṗ_φ = 0 (φ is cyclic).
    d = derived(POLAR)
    s = N(d, momenta=True)
    m, r = s.m, s.r
    h = hamiltonian(d)
    assert_all_same(h.momentum_expressions, [m * s.r_dot, m * r**2 * s.phi_dot], "p")
    assert_transform(
        h,
        s.p_r**2 / (2 * m) + s.p_phi**2 / (2 * m * r**2) + s.k * r**2 / 2,
        [s.p_r / m, s.p_phi / (m * r**2)],
        [s.p_phi**2 / (m * r**3) - s.k * r, sp.S.Zero],
    )
    assert h.momentum_rates is not None and h.momentum_rates[1] == 0


def test_hamiltons_equations_are_the_derivatives_of_H() -> None:
    # q̇ = ∂H/∂p and, without non-conservative terms, ṗ = −∂H/∂q: checked on the output itself.
    for text in (POLAR, UNIT_DETERMINANT, EXP_TWO):
        d = derived(text)
        h = hamiltonian(d)
        assert h.hamiltonian is not None, text
        dH_dp = [sp.diff(h.hamiltonian, p) for p in h.momenta]
        dH_dq = [-sp.diff(h.hamiltonian, q) for q in d.state.q]
        assert_all_same(h.velocities, dH_dp, text)
        assert_all_same(h.momentum_rates, dH_dq, text)


def test_an_inertia_that_depends_on_the_coordinate() -> None:
    # T = x x'²/4: p = x x'/2, x' = 2p/x, H = p x' − T = 2p²/x − p²/x = p²/x,
    # ṗ = −∂H/∂x = p²/x² (the ∂(1/M)/∂x term of −∂H/∂q).
    d = derived(GROWING)
    s = N(d, momenta=True)
    assert_transform(hamiltonian(d), s.p_x**2 / s.x, [2 * s.p_x / s.x], [s.p_x**2 / s.x**2])


def test_unit_oscillator_pushed_by_a_unit_force() -> None:
    # L = x'²/2 − x²/2 (M = 1), Q = 1: p = x', H = p²/2 + x²/2, x' = p, ṗ = −x + 1.
    d = derived(UNIT_OSCILLATOR)
    s = N(d, momenta=True)
    assert_transform(hamiltonian(d), s.p_x**2 / 2 + s.x**2 / 2, [s.p_x], [1 - s.x])


def test_full_mass_matrix_of_unit_determinant() -> None:
    # p_x = 2x' + y', p_y = x' + y': M = [[2, 1], [1, 1]], det M = 1, M⁻¹ = [[1, −1], [−1, 2]].
    # x' = p_x − p_y, y' = 2 p_y − p_x, H = (p_x² − 2 p_x p_y + 2 p_y²)/2 + k x²/2,
    # ṗ_x = −k x, ṗ_y = 0.
    d = derived(UNIT_DETERMINANT)
    s = N(d, momenta=True)
    px, py = s.p_x, s.p_y
    h = hamiltonian(d)
    assert_all_same(h.momentum_expressions, [2 * s.x_dot + s.y_dot, s.x_dot + s.y_dot], "p")
    assert_transform(
        h,
        (px**2 - 2 * px * py + 2 * py**2) / 2 + s.k * s.x**2 / 2,
        [px - py, 2 * py - px],
        [-s.k * s.x, sp.S.Zero],
    )


def test_full_singular_mass_matrix_has_no_hamiltonian_but_keeps_the_momenta() -> None:
    # p_x = p_y = m (x' + y'): the momenta cannot give x' and y' apart.
    d = derived(FULL_SINGULAR)
    s = N(d, momenta=True)
    h = hamiltonian(d)
    assert h.hamiltonian is None and h.velocities is None and h.momentum_rates is None
    assert "singular" in h.note
    assert h.derivation is d
    assert h.momenta == (s.p_x, s.p_y)
    p = s.m * (s.x_dot + s.y_dot)
    assert_all_same(h.momentum_expressions, [p, p], "p")


def test_a_rigid_link_adds_its_multiplier_with_unit_coefficients() -> None:
    # f = x − y − l, ∂f/∂(x, y) = (1, −1): H = p_x²/2m₁ + p_y²/2m₂ + k x²/2,
    # ṗ_x = −k x + λ, ṗ_y = −λ.
    d = derived(LINKED)
    s = N(d, momenta=True)
    lam = s.lambda_1
    assert_transform(
        hamiltonian(d),
        s.p_x**2 / (2 * s.m1) + s.p_y**2 / (2 * s.m2) + s.k * s.x**2 / 2,
        [s.p_x / s.m1, s.p_y / s.m2],
        [-s.k * s.x + lam, -lam],
    )


def test_a_velocity_constraint_adds_its_multiplier_to_p_dot() -> None:
    # g = x' − w y, ∂g/∂q̇ = (1, 0): H = (p_x² + p_y²)/2m, ṗ_x = λ, ṗ_y = 0.
    d = derived(TIED)
    s = N(d, momenta=True)
    assert_transform(
        hamiltonian(d),
        (s.p_x**2 + s.p_y**2) / (2 * s.m),
        [s.p_x / s.m, s.p_y / s.m],
        [s.lambda_1, sp.S.Zero],
    )


def test_damping_on_a_lagrangian_not_quadratic_in_the_velocity() -> None:
    # L = m exp(x') − k x²/2: p = m exp(x'), x' = log(p/m), H = p log(p/m) − p + k x²/2;
    # R = b x'²/2 adds −∂R/∂x' = −b x' = −b log(p/m) to ṗ = −k x.
    d = derived(EXP_DAMPED)
    s = N(d, momenta=True)
    v = sp.log(s.p_x / s.m)
    assert_transform(
        hamiltonian(d),
        s.p_x * v - s.p_x + s.k * s.x**2 / 2,
        [v],
        [-s.k * s.x - s.b * v],
    )


def test_a_lagrangian_not_quadratic_in_two_velocities_is_solved() -> None:
    # p_x = m exp(x'), p_y = m exp(y'): x' = log(p_x/m), y' = log(p_y/m),
    # H = Σ (p log(p/m) − p) + k (x − y)²/2, ṗ_x = −k (x − y) = −ṗ_y.
    d = derived(EXP_TWO)
    s = N(d, momenta=True)
    vx, vy = sp.log(s.p_x / s.m), sp.log(s.p_y / s.m)
    assert_transform(
        hamiltonian(d),
        s.p_x * vx - s.p_x + s.p_y * vy - s.p_y + s.k * (s.x - s.y) ** 2 / 2,
        [vx, vy],
        [-s.k * (s.x - s.y), s.k * (s.x - s.y)],
    )


def test_a_lagrangian_not_quadratic_in_three_velocities_is_not_solved() -> None:
    # solve is tried on one or two coordinates only; the momenta are still given.
    d = derived(EXP_THREE)
    s = N(d, momenta=True)
    h = hamiltonian(d)
    assert h.hamiltonian is None and h.velocities is None
    assert "not quadratic" in h.note
    expected = [s.m * sp.exp(v) for v in (s.x_dot, s.y_dot, s.z_dot)]
    assert_all_same(h.momentum_expressions, expected, "p")


def test_a_momentum_past_the_size_budget_is_not_solved() -> None:
    # p = m exp(x') P(x) could be solved (x' = log(p/P)), but p has more than 200 nodes.
    h = hamiltonian(derived(BIG_MOMENTUM))
    assert h.hamiltonian is None and h.velocities is None
    assert "not quadratic" in h.note
    assert ops(h.momentum_expressions[0]) > hmod.SOLVE_BUDGET


def test_the_solve_budget_is_inclusive(monkeypatch: pytest.MonkeyPatch) -> None:
    # p = m exp(x'), solved for x' = log(p/m) when its size is exactly the budget, not above.
    d = derived(EXP_DAMPED)
    size = sum(ops(e) for e in hamiltonian(d).momentum_expressions)
    assert size > 0
    monkeypatch.setattr(hmod, "SOLVE_BUDGET", size)
    assert hamiltonian(d).velocities is not None
    monkeypatch.setattr(hmod, "SOLVE_BUDGET", size - 1)
    h = hamiltonian(d)
    assert h.hamiltonian is None and h.velocities is None and "not quadratic" in h.note


# -- size limits --------------------------------------------------------------------------------


def test_the_transform_stops_beyond_four_coordinates_with_a_full_mass_matrix() -> None:
    # M = 1 + 𝟙𝟙ᵀ (n × n) has M⁻¹ = 1 − 𝟙𝟙ᵀ/(n + 1): H = (Σ p² − (Σ p)²/(n + 1))/2 + Σ x²/2.
    d4 = derived(chain(4, coupled=True))
    p = [momentum_symbol(q) for q in d4.state.q]
    H4 = (sum(pi**2 for pi in p) - sum(p) ** 2 / 5) / 2 + sum(q**2 for q in d4.state.q) / 2
    h4 = hamiltonian(d4)
    assert h4.note == "" and h4.hamiltonian is not None and same(h4.hamiltonian, H4)
    h5 = hamiltonian(derived(chain(5, coupled=True)))
    assert h5.hamiltonian is None and h5.velocities is None
    assert "the system is large (5 coordinates)" in h5.note
    assert len(h5.momentum_expressions) == 5


def test_a_diagonal_mass_matrix_is_inverted_beyond_four_coordinates() -> None:
    # M = 1 (5 × 5): H = Σ (p² + x²)/2, ṗ = −x.
    d = derived(chain(5, coupled=False))
    q = d.state.q
    p = [momentum_symbol(x) for x in q]
    H = sum((pi**2 + x**2) / 2 for pi, x in zip(p, q, strict=True))
    assert_transform(hamiltonian(d), H, p, [-x for x in q])


def test_the_mass_matrix_budget_is_inclusive(monkeypatch: pytest.MonkeyPatch) -> None:
    # M = diag(m, m r²) has 4 nodes (m; m·r² is Mul(m, Pow(r, 2))): a constant M would have 0,
    # and a budget of −1 could not tell the count from no count.
    d = derived(POLAR)
    size = sum(ops(e) for e in d.mass_matrix)
    assert size > 0
    monkeypatch.setattr(hmod, "INVERSE_BUDGET", size)
    assert hamiltonian(d).hamiltonian is not None
    monkeypatch.setattr(hmod, "INVERSE_BUDGET", size - 1)
    h = hamiltonian(d)
    assert h.hamiltonian is None and "the system is large (2 coordinates)" in h.note


def test_a_system_too_large_to_analyse_still_has_its_momenta(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # Past the analysis budget only p = ∂L/∂q̇ is given: p_r = m r', p_φ = m r² φ'.
    d = derived(POLAR)
    s = N(d, momenta=True)
    # One node below the size of this derivation (an empty derivation counts 1, the constant 0).
    monkeypatch.setattr(limits, "MAX_ANALYSED", limits.derivation_size(d) - 1)
    h = hamiltonian(d)
    assert h.hamiltonian is None and h.velocities is None and h.momentum_rates is None
    assert h.derivation is d and h.momenta == (s.p_r, s.p_phi)
    assert "the system is large (L, M and F have too many tree nodes" in h.note
    assert_all_same(h.momentum_expressions, [s.m * s.r_dot, s.m * s.r**2 * s.phi_dot], "p")


def test_a_rational_function_is_put_over_one_denominator_within_the_budget(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # a/m + b/m = (a + b)/m; an expression of exactly TIDY_BUDGET nodes is still tidied,
    # one past it is returned as it is.
    a, b, m = sp.symbols("a b m", positive=True)
    expr = a / m + b / m
    assert isinstance(expr, sp.Add)
    monkeypatch.setattr(hmod, "TIDY_BUDGET", ops(expr))
    tidied = hmod._tidy_rational(expr)
    assert sp.fraction(tidied) == (a + b, m)
    monkeypatch.setattr(hmod, "TIDY_BUDGET", ops(expr) - 1)
    assert hmod._tidy_rational(expr) == expr


# -- display ------------------------------------------------------------------------------------


def test_momenta_print_as_p_with_the_coordinate_as_subscript() -> None:
    # p_θ, ṗ_θ, p̈_θ: the dots sit on the p (a combining dot above, U+0307, or diaeresis, U+0308)
    assert show_name("p_theta", "text") == "p_θ"
    assert show_name("p_theta", "text", dots=1) == "p\u0307_θ"
    assert show_name("p_theta", "text", dots=2) == "p\u0308_θ"
    assert show_name("p_x", "text", dots=1) == "p\u0307_x"
    assert show_name("p_theta", "latex") == "p_{\\theta}"
    assert show_name("p_theta", "latex", dots=1) == "\\dot{p}_{\\theta}"
    assert show_name("p_theta", "latex", dots=2) == "\\ddot{p}_{\\theta}"
    assert show_name("p_x", "latex", dots=1) == "\\dot{p}_{x}"


def test_other_names_print_with_dots_over_them() -> None:
    assert show_name("theta", "text") == "θ"
    assert show_name("theta", "text", dots=1) == "θ\u0307"
    assert show_name("theta", "text", dots=2) == "θ\u0308"
    assert show_name("theta", "latex") == "\\theta"
    assert show_name("theta", "latex", dots=1) == "\\dot{\\theta}"
    assert show_name("x", "latex", dots=2) == "\\ddot{x}"
    assert show_name("h", "text") == "h"


def test_expressions_print_in_each_style() -> None:
    p = sp.Symbol("p_theta", real=True)
    m = sp.Symbol("m", positive=True)
    assert show(p**2 / (2 * m), "text") == "p_θ²/(2·m)"
    assert show(p**2 / (2 * m), "latex") == "\\frac{p_{\\theta}^{2}}{2 m}"
    assert show(sp.Symbol("theta_dot"), "text") == "θ\u0307"
    assert show(sp.Symbol("theta_dot"), "latex") == "\\dot{\\theta}"


def test_matrices_print_by_rows() -> None:
    m, l_ = sp.symbols("m l", positive=True)
    M = [[m, 0], [0, m * l_**2]]
    assert show_matrix(M, "text") == "[m, 0; 0, m·l²]"
    assert show_matrix(M, "latex") == "\\begin{pmatrix} m & 0 \\\\ 0 & m l^{2} \\end{pmatrix}"
    column = sp.Matrix([sp.Symbol("p_theta", real=True), sp.Symbol("theta_dot")])
    assert show_matrix(column, "text") == "[p_θ; θ\u0307]"
    assert show_matrix(column, "latex") == (
        "\\begin{pmatrix} p_{\\theta} \\\\ \\dot{\\theta} \\end{pmatrix}"
    )


def test_only_the_text_format_prints_in_the_text_style() -> None:
    assert style_of("text") == "text"
    assert [style_of(f) for f in ("latex", "markdown", "json")] == ["latex"] * 3


# -- the section of `derive --hamiltonian` -----------------------------------------------------


def test_section_rows_are_the_momenta_H_and_hamiltons_equations() -> None:
    # TIED: p = m q̇, H = (p_x² + p_y²)/2m, q̇ = p/m, ṗ_x = λ, ṗ_y = 0, and the constraint
    # x' − w y = 0 written with x' = p_x/m.
    d = derived(TIED)
    s = N(d, momenta=True)
    h = hamiltonian(d)
    values = [
        s.m * s.x_dot,
        s.m * s.y_dot,
        (s.p_x**2 + s.p_y**2) / (2 * s.m),
        s.p_x / s.m,
        s.p_y / s.m,
        s.lambda_1,
        sp.S.Zero,
    ]
    held = s.p_x / s.m - s.w * s.y
    labels = {
        "text": ["p_x", "p_y", "H", "x\u0307", "y\u0307", "p\u0307_x", "p\u0307_y"],
        "latex": ["p_{x}", "p_{y}", "H", "\\dot{x}", "\\dot{y}", "\\dot{p}_{x}", "\\dot{p}_{y}"],
    }
    for fmt, style in (("text", "text"), ("latex", "latex"), ("markdown", "latex")):
        rows = section(h, fmt).rows
        assert [row[0] for row in rows[:-1]] == labels[style], fmt
        assert_all_same([row[1] for row in rows[:-1]], values, fmt)
        assert rows[-1] == (show(held, style), "0"), fmt
    assert section(h, "text").rows[-1] == ("−w·y + p_x/m", "0")


def test_section_notes_name_the_equations_and_the_velocity_constraints() -> None:
    text = section(hamiltonian(derived(TIED)), "text")
    assert text.title == "Hamiltonian"
    assert text.text_notes == (
        "Hamilton's equations: q̇ = ∂H/∂p, ṗ = −∂H/∂q (λ: the constraint multipliers)",
        "The velocity constraints hold with q̇ = ∂H/∂p (the rows = 0 above); they determine"
        " their multipliers, which enter ṗ as λ·a",
    )
    latex = section(hamiltonian(derived(TIED)), "latex")
    assert latex.text_notes == (
        "Hamilton's equations: $\\dot{q}$ = ∂H/∂p, $\\dot{p}$ = −∂H/∂q"
        " (λ: the constraint multipliers)",
        "The velocity constraints hold with $\\dot{q}$ = ∂H/∂p (the rows = 0 above); they"
        " determine their multipliers, which enter $\\dot{p}$ as λ·a",
    )
    assert section(hamiltonian(derived(POLAR)), "text").text_notes == (
        "Hamilton's equations: q̇ = ∂H/∂p, ṗ = −∂H/∂q",
    )


def test_section_json_reads_back_to_the_hand_derived_values() -> None:
    d = derived(TIED)
    s = N(d, momenta=True)
    data = section(hamiltonian(d), "json").json

    def back(text: str) -> sp.Expr:
        return sp.parse_expr(text, local_dict=dict(s.table))

    assert set(data) == {
        "momenta",
        "hamiltonian",
        "hamilton_equations",
        "hamilton_velocity_constraints",
    }
    assert list(data["momenta"]) == ["p_x", "p_y"]
    assert_all_same(
        [back(e) for e in data["momenta"].values()], [s.m * s.x_dot, s.m * s.y_dot], "p"
    )
    assert same(back(data["hamiltonian"]), (s.p_x**2 + s.p_y**2) / (2 * s.m))
    equations = data["hamilton_equations"]
    assert list(equations) == ["x_dot", "y_dot", "p_x_dot", "p_y_dot"]
    expected = [s.p_x / s.m, s.p_y / s.m, s.lambda_1, sp.S.Zero]
    assert_all_same([back(e) for e in equations.values()], expected, "Hamilton's equations")
    (held,) = data["hamilton_velocity_constraints"]
    assert same(back(held), s.p_x / s.m - s.w * s.y)


def test_section_without_a_hamiltonian_gives_the_momenta_and_the_reason() -> None:
    d = derived(FULL_SINGULAR)
    s = N(d, momenta=True)
    h = hamiltonian(d)
    for fmt, labels in (("text", ["p_x", "p_y"]), ("latex", ["p_{x}", "p_{y}"])):
        out = section(h, fmt)
        assert [row[0] for row in out.rows] == labels
        p = s.m * (s.x_dot + s.y_dot)
        assert_all_same([row[1] for row in out.rows], [p, p], fmt)
        assert out.text_notes == (f"No Hamiltonian: {h.note}.",)
    data = section(h, "json").json
    assert data["hamiltonian"] is None and data["hamilton_equations"] is None
    assert data["hamilton_velocity_constraints"] == []
    assert data["hamiltonian_note"] == h.note
    assert list(data["momenta"]) == ["p_x", "p_y"]
