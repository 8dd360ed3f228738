"""Correctness of the scaling machinery (issue 6): the trigonometric-polynomial ring, Cramer's rule
over it, the solve budget and the benchmark families. No timings here: speed lives in ``bench/``.

References are independent of our code path: SymPy's own differentiation and ``expand_trig``,
closed forms of the N-link chain's M and F (textbook: M_ik = l_i l_k Σ_{j ≥ max(i,k)} m_j
cos(θ_i − θ_k)), and ``sympy.physics.mechanics.LagrangesMethod`` from ``bench/reference.py``.
"""

from __future__ import annotations

import random

import pytest
import sympy as sp

from bench import families
from bench.reference import build
from lagrange_cli.mechanics import SOLVE_BUDGET, derive
from lagrange_cli.model import parse_system
from lagrange_cli.simplification import tidy, tidy_ratio
from lagrange_cli.trigpoly import Ring

a, b, t = sp.symbols("a b t", real=True)
m, k, w = sp.symbols("m k w", positive=True)


def numeric_zero(expr: sp.Expr, symbols: list[sp.Symbol], seed: int = 6, tries: int = 4) -> bool:
    rng = random.Random(seed)
    for _ in range(tries):
        point = {s: sp.Float(rng.uniform(0.3, 1.7), 30) for s in symbols}
        value = complex(sp.N(expr.xreplace(point), 30))
        if abs(value) > 1e-20:
            return False
    return True


EXPRESSIONS = [
    sp.sin(a) ** 2 + sp.cos(a) ** 2,
    (m * sp.cos(a) * sp.cos(b) + m * sp.sin(a) * sp.sin(b)) ** 2,
    sp.sin(a) * sp.cos(a) * k / m - sp.sin(2 * a),
    sp.sqrt(a**2 + b**2) * sp.sin(a - b) + 1 / (m + k * sp.cos(a) ** 2),
    sp.sin(w * t) ** 2 * a + sp.cos(w * t) ** 2 * a + sp.exp(a) * sp.atan2(a, b),
    (a + b) ** 3 / (m * a) - sp.cos(a / 2) ** 2,
]


@pytest.mark.parametrize("expr", EXPRESSIONS)
def test_ring_round_trip_is_the_same_function(expr: sp.Expr) -> None:
    ring = Ring(state=[a, b, t], angles=[a, b])
    back = ring.expr(ring.poly(expr))
    assert numeric_zero(back - expr, [a, b, t, m, k, w]), back


@pytest.mark.parametrize("expr", EXPRESSIONS)
@pytest.mark.parametrize("var", [a, b, t])
def test_ring_derivative_matches_sympy(expr: sp.Expr, var: sp.Symbol) -> None:
    ring = Ring(state=[a, b, t], angles=[a, b])
    ours = ring.expr(ring.diff(ring.poly(expr), var))
    assert numeric_zero(ours - sp.diff(expr, var), [a, b, t, m, k, w]), ours


def test_ring_is_canonical() -> None:
    ring = Ring(state=[a, b], angles=[a, b])
    assert ring.poly(sp.sin(a) ** 2 + sp.cos(a) ** 2) == ring.poly(sp.S.One)
    # cos(a − b) expanded and the product-to-sum of its pieces are one polynomial
    assert ring.poly(sp.cos(a - b)) == ring.poly(sp.cos(a) * sp.cos(b) + sp.sin(a) * sp.sin(b))
    assert ring.poly(sp.sin(2 * a) - 2 * sp.sin(a) * sp.cos(a)) == {}
    # an argument that is not a linear combination of symbols: Pythagoras still holds
    assert ring.poly(sp.sin(w * t) ** 2 + sp.cos(w * t) ** 2 - 1) == {}


def test_tidy_shapes() -> None:
    l1, l2, m1, m2 = sp.symbols("l1 l2 m1 m2", positive=True)
    det = l1**2 * l2**2 * m2 * (m1 + m2) - (l1 * l2 * m2 * sp.cos(a - b)) ** 2
    assert tidy(det) == l1**2 * l2**2 * m2 * (m1 + m2 * sp.sin(a - b) ** 2)
    # the spherical pendulum's φ'': a common sine cancels
    phi_dot, theta_dot = sp.symbols("phi_dot theta_dot", real=True)
    ratio = tidy_ratio(-2 * sp.sin(a) * sp.cos(a) * theta_dot * phi_dot * m, m * sp.sin(a) ** 2)
    assert ratio == -2 * phi_dot * theta_dot * sp.cos(a) / sp.sin(a)


def chain_closed_form(n: int) -> tuple[sp.Matrix, sp.Matrix, dict[str, sp.Symbol]]:
    """M and F of the planar N-link chain of point masses, written out by hand."""
    names = {}
    for i in range(1, n + 1):
        for prefix, positive in (("m", True), ("l", True), ("theta", False)):
            name = f"{prefix}_{i}"
            names[name] = sp.Symbol(name, positive=True) if positive else sp.Symbol(name, real=True)
        names[f"theta_{i}_dot"] = sp.Symbol(f"theta_{i}_dot", real=True)
    g = names["g"] = sp.Symbol("g", positive=True)

    def tail(j: int) -> sp.Expr:  # the mass hanging from link j on
        return sp.Add(*[names[f"m_{r}"] for r in range(j, n + 1)])

    th = [names[f"theta_{i}"] for i in range(1, n + 1)]
    ln = [names[f"l_{i}"] for i in range(1, n + 1)]
    v = [names[f"theta_{i}_dot"] for i in range(1, n + 1)]
    M = sp.Matrix(n, n, lambda i, j: ln[i] * ln[j] * tail(max(i, j) + 1) * sp.cos(th[i] - th[j]))
    F = sp.Matrix(
        n,
        1,
        lambda i, _: (
            -ln[i]
            * sp.Add(
                *[ln[j] * tail(max(i, j) + 1) * sp.sin(th[i] - th[j]) * v[j] ** 2 for j in range(n)]
            )
            - g * ln[i] * tail(i + 1) * sp.sin(th[i])
        ),
    )
    return M, F, names


@pytest.mark.parametrize("n", [2, 5, 12])
def test_chain_mass_matrix_and_forcing_match_the_closed_form(n: int) -> None:
    d = derive(parse_system(families.chain(n)), solve="never")
    M, F, names = chain_closed_form(n)
    symbols = list(names.values())
    rng = random.Random(n)
    point = {s: sp.Float(rng.uniform(0.2, 1.9), 30) for s in symbols}
    by_name = {s.name: s for s in d.mass_matrix.free_symbols | d.forcing.free_symbols}
    ours = {by_name[name]: point[s] for name, s in names.items() if name in by_name}
    for i in range(n):
        assert abs(float(F[i].xreplace(point)) - float(d.forcing[i].xreplace(ours))) < 1e-12
        for j in range(n):
            got = float(d.mass_matrix[i, j].xreplace(ours))
            assert abs(float(M[i, j].xreplace(point)) - got) < 1e-12


@pytest.mark.parametrize(("family", "n"), [("chain", 3), ("cart", 2), ("springs", 4)])
def test_accelerations_match_lagranges_method(family: str, n: int) -> None:
    lagrangian, q, plain = build(family, n)
    method = sp.physics.mechanics.LagrangesMethod(lagrangian, q)
    method.form_lagranges_equations()
    rhs = method.rhs()[len(q) :, :].xreplace(plain)
    d = derive(parse_system(getattr(families, family)(n)), solve="always")
    assert d.accelerations is not None
    ours = list(d.accelerations.values())
    symbols = sorted(rhs.free_symbols, key=lambda s: s.name)
    by_name = {s.name: s for e in ours for s in e.free_symbols}
    rng = random.Random(7)
    for _ in range(3):
        point = {s: sp.Float(rng.uniform(0.2, 1.9), 30) for s in symbols}
        mine = {by_name[s.name]: v for s, v in point.items() if s.name in by_name}
        for ref, got in zip(rhs, ours, strict=True):
            assert abs(float(ref.xreplace(point)) - float(got.xreplace(mine))) < 1e-10


def test_solve_budget_lands_at_three_links() -> None:
    assert derive(parse_system(families.chain(3))).solve_status == "solved"
    four = derive(parse_system(families.chain(4)))
    assert four.solve_status == "skipped" and four.accelerations is None
    assert any("mass-matrix form" in note for note in four.notes), four.notes
    assert SOLVE_BUDGET < 18  # the 4-link chain's determinant has 18 terms
    # a large but uncoupled system still gets explicit accelerations
    assert derive(parse_system(families.springs(20))).solve_status == "solved"
    assert derive(parse_system(families.chain(4)), solve="always").solve_status == "solved"


def test_double_pendulum_form() -> None:
    d = derive(parse_system(families.chain(2)))
    assert d.accelerations is not None
    s = {x.name: x for e in d.accelerations.values() for x in e.free_symbols}
    den = s["l_1"] * (s["m_1"] + s["m_2"] * sp.sin(s["theta_1"] - s["theta_2"]) ** 2)
    first = next(iter(d.accelerations.values()))
    assert sp.fraction(first)[1] == den
    # no larger than sympy.simplify(LagrangesMethod.rhs()) gives: 77 operations (SymPy 1.14)
    assert sum(sp.count_ops(e) for e in d.accelerations.values()) <= 77


def test_large_chain_reports_its_budgets_and_is_deterministic() -> None:
    text = families.chain(20)
    d = derive(parse_system(text))
    assert d.solve_status == "skipped"
    assert any("20 unknown" in note for note in d.notes), d.notes
    again = derive(parse_system(text))
    assert str(d.mass_matrix) == str(again.mass_matrix)
    assert str(d.forcing) == str(again.forcing)
    assert d.equations == again.equations


def test_unsimplified_derivation_is_the_same_mechanics() -> None:
    system = parse_system(families.cart(1))
    plain = derive(system, simplify=False)
    tidy_ = derive(system)
    assert plain.accelerations is not None and tidy_.accelerations is not None
    symbols = sorted(system.state.q + system.state.qd, key=str) + [
        p.symbol for p in system.parameters
    ]
    for q in system.state.q:
        assert numeric_zero(plain.accelerations[q] - tidy_.accelerations[q], symbols)


@pytest.mark.parametrize("family", sorted(families.FAMILIES))
def test_families_write_loadable_files(family: str, tmp_path: object) -> None:
    from pathlib import Path

    from lagrange_cli.model import load_system

    (path,) = families.write(Path(str(tmp_path)), family, [3])
    system = load_system(path)
    assert system.state.n == (4 if family == "cart" else 3)
    assert dict(system.initial)


def test_expansion_budget_falls_back_to_the_mass_matrix_form(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from lagrange_cli import mechanics

    monkeypatch.setattr(mechanics, "EXPANSION_BUDGET", 5)
    d = derive(parse_system(families.chain(3)), solve="always")
    assert d.solve_status == "skipped" and d.accelerations is None
    assert any("budget 5" in note for note in d.notes), d.notes
    assert d.mass_matrix.shape == (3, 3)
