"""The JSON expression printer (``lagrange_cli.fastprint``) against ``sympy.sstr(e, order=None)``:
byte for byte on every expression of every example system and benchmark family, and on sums
made to reach each of its fallbacks."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from bench import families
from lagrange_cli.fastprint import ordered_terms, sstr
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system

ROOT = Path(__file__).resolve().parent.parent


def expressions(d: Derivation) -> list[sp.Expr]:
    out = [d.lagrangian, d.kinetic, d.potential, *d.equations, *d.mass_matrix, *d.forcing]
    out += [*d.constraint_jacobian, *d.constraint_bias, *d.system.constraints]
    if d.accelerations is not None:
        out += list(d.accelerations.values())
    return out


@pytest.mark.parametrize("path", sorted((ROOT / "systems").glob("*.yaml")), ids=lambda p: p.stem)
def test_every_expression_of_the_example_systems(path: Path) -> None:
    system = load_system(path)
    for solve in ("auto", "never"):
        for e in expressions(derive(system, solve=solve)):
            assert sstr(e) == sp.sstr(e, order=None)


@pytest.mark.parametrize(("family", "n"), [("chain", 3), ("chain", 8), ("cart", 3), ("springs", 6)])
def test_every_expression_of_the_benchmark_families(family: str, n: int) -> None:
    d = derive(parse_system(families.FAMILIES[family](n), f"{family}_{n}.yaml"))
    for e in expressions(d):
        assert sstr(e) == sp.sstr(e, order=None)


x, y, z = sp.symbols("x y z")
a, b = sp.symbols("a b", commutative=False)
SUMS = [
    x + y + z,
    x**2 * y - 3 * x * y**2 + sp.Rational(1, 3) * z - 7,
    1 / x + x + x**-2 * y,  # negative exponents: the dense order
    x * sp.sqrt(2) + x + y,  # a numerical factor: SymPy's own order
    sp.pi + x + y,
    1.5 * x + y,  # a float coefficient
    2 - 3 * x,  # SymPy's special case of two terms
    x - 1,
    a * b + b * a + x,  # non-commutative
    sp.sin(x) ** 2 * sp.cos(y) + sp.sin(x) ** 2 + 1,
    sp.Rational(2**60 + 1, 3) * x + sp.Rational(2**60, 3) * x * y + x * y**2,
    sp.exp(2 * y / 3) + sp.sqrt(x) * y + x ** sp.Rational(3, 2) + sp.cos(x - y) / (x + 1),
    sp.Order(x**3) + x + 1,
]


@pytest.mark.parametrize("expr", SUMS, ids=str)
def test_constructed_sums(expr: sp.Expr) -> None:
    assert sstr(expr) == sp.sstr(expr, order=None)
    assert sstr(3 * y * (expr + z) ** 2) == sp.sstr(3 * y * (expr + z) ** 2, order=None)


def test_the_fast_order_is_taken_for_plain_sums_only() -> None:
    assert (
        ordered_terms(x**2 * y - 3 * x * y**2 + z)
        == (x**2 * y - 3 * x * y**2 + z).as_ordered_terms()
    )
    assert ordered_terms(1 / x + x) == (1 / x + x).as_ordered_terms()
    assert ordered_terms(x * sp.sqrt(2) + y) is None
    assert ordered_terms(1.5 * x + y) is None
    assert ordered_terms(2 - 3 * x) is None
    assert ordered_terms(x * y) is None
