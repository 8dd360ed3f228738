"""The layouts of :mod:`lagrange_cli.simplification`, and the size budgets that cut them short.

The module's contract is the *form* of an expression (its shortest readable layout: see the
module docstring), so most references here are hand-written expected forms for small inputs,
compared structurally (``==`` on SymPy trees, which is ``srepr`` equality), each derived in a
comment from the rules the docstrings state. Values are checked as well where a form alone would
not show an error of value. The budgets are sizes (terms, SymPy's ``count_ops``), so their
boundaries are checked on inputs whose sizes are counted by hand or by ``sympy.count_ops`` on the
expected form, and the counts reported in ``Budget`` are checked exactly.
"""

from __future__ import annotations

import pytest
import sympy as sp

from lagrange_cli.simplification import (
    CANCEL_BUDGET,
    COMPARE_BUDGET,
    LAYOUT_BUDGET,
    Budget,
    equation,
    expand,
    quotient,
    readable,
    tidy_ratio,
)
from lagrange_cli.trigpoly import Ring

pytestmark = pytest.mark.core

# parameters are positive (constants of the ring); coordinates and their derivatives are real
g, k, m, m1, m2 = sp.symbols("g k m m1 m2", positive=True)
x, y, th, a, b = sp.symbols("x y theta a b", real=True)
xdd, thdd = sp.symbols("x_ddot theta_ddot", real=True)
q = sp.Symbol("q", real=True)  # a parameter of unknown sign (a charge)
s, c = sp.sin(th), sp.cos(th)


def state_ring() -> Ring:
    return Ring(state=[x, y, th, xdd, thdd], angles=[th])


def powers(n: int) -> sp.Expr:
    """A sum of exactly ``n`` distinct state monomials x**i * y**(i % 3) (1 for i = 0)."""
    return sp.Add(*[x**i * y ** (i % 3) for i in range(n)])


def same_value(e1: sp.Expr, e2: sp.Expr) -> bool:
    """Equal at a few fixed points (every symbol given its own value)."""
    symbols = sorted(e1.free_symbols | e2.free_symbols, key=str)
    for shift in (0.0, 0.31, -0.52):
        point = {v: 0.2 + 0.137 * i + shift for i, v in enumerate(symbols)}
        if abs(complex(sp.N((e1 - e2).xreplace(point)))) > 1e-9:
            return False
    return True


# -- quotients ------------------------------------------------------------------------------------


def test_a_common_sine_is_cancelled_out_of_a_single_term_denominator() -> None:
    # sin³θ + sinθ cosθ = sinθ (sin²θ + cosθ): the ring holds sin³θ as (3 sinθ - sin 3θ)/4, so
    # only sympy.cancel on the trigonometrically expanded numerator finds the factor sinθ
    assert tidy_ratio(s**3 + s * c, s) == s**2 + c
    # what is left of the denominator stays below: m sin²θ / sinθ = m sinθ
    value = tidy_ratio(s**3 + s * c, m * s**2)
    assert value == (s**2 + c) / (m * s)
    assert same_value(value, (s**3 + s * c) / (m * s**2))


def test_a_common_parameter_polynomial_is_cancelled() -> None:
    # x (g² - m²) / ((g - m) sinθ) = x (g + m) / sinθ
    assert tidy_ratio(x * (g**2 - m**2), (g - m) * s) == x * (g + m) / s
    # the cancelled numerator is laid out on its state parts: x (g + m) + g y, not g x + g y + m x
    value = tidy_ratio((g - m) * (g * x + m * x + g * y), (g - m) * s)
    assert value == (x * (g + m) + g * y) / s


def test_a_denominator_has_no_content_and_a_positive_leading_term() -> None:
    # y / ((x + m)/2) = 2 y / (m + x): the content 1/2 goes to the numerator
    assert tidy_ratio(y, (x + m) / 2) == 2 * y / (m + x)
    # x / (-(m + g y)) = -x / (g y + m): the sign goes to the numerator
    assert tidy_ratio(x, -(m + g * y)) == -x / (g * y + m)


def test_the_state_of_a_quotient_comes_from_both_sides() -> None:
    # x and y are the state wherever they appear: terms collected on them, each with a
    # parameter polynomial (x (g + m) + g y, not g x + g y + m x), in the numerator ...
    assert tidy_ratio(g * x + m * x + g * y, k) == (x * (g + m) + g * y) / k
    # ... and in the denominator
    assert tidy_ratio(k, g * x + m * x + g * y) == k / (x * (g + m) + g * y)


def test_the_layout_of_a_denominator_does_not_depend_on_the_numerator() -> None:
    # the coordinates a, b are registered in sorted order, so sin(a - b) (not -sin(b - a)) is
    # the leading term of sin(a - b)/2 - 3 g, made positive with the content 1/2 taken out:
    # the same denominator whichever coordinate the numerator names first
    den = sp.sin(a - b) / 2 - 3 * g
    expected = sp.sin(a - b) - 6 * g
    assert tidy_ratio(b, den) == 2 * b / expected
    assert tidy_ratio(a, den) == 2 * a / expected


def test_a_quotient_by_zero_says_so() -> None:
    r = state_ring()
    with pytest.raises(ZeroDivisionError, match="quotient by zero"):
        quotient(r, r.poly(x), {})


# -- equations ------------------------------------------------------------------------------------


def test_an_equation_without_accelerations_keeps_its_coordinate_factor() -> None:
    # k Y = 0 says Y = 0 (divided by the positive k), never 1 = 0 (divided by Y too);
    # with an acceleration the coordinate factor goes: Y ẍ + k Y² = 0 is ẍ + k Y = 0
    yy = sp.Symbol("Y", real=True)
    r = Ring(state=[yy, xdd], angles=[yy])
    assert equation(r, r.poly(k * yy), [xdd], [yy]) == yy
    assert equation(r, r.poly(yy * xdd + k * yy**2), [xdd], [yy]) == xdd + k * yy


def test_an_equation_is_divided_by_positive_constants_only() -> None:
    # q of unknown sign stays: q ẍ + q x in its shorter form q (x + ẍ); k is removed
    r = state_ring()
    assert equation(r, r.poly(q * xdd + q * x), [xdd], [x]) == q * (x + xdd)
    assert equation(r, r.poly(k * xdd + k * x), [xdd], [x]) == x + xdd


def test_the_leading_acceleration_is_positive_in_the_shorter_ungrouped_form() -> None:
    # -(g + k)(ẍ + x): collected on ẍ it is (g + k) ẍ + (g + k) x (5 operations), ungrouped
    # (g + k)(x + ẍ) (3): the shorter one, with the sign that makes the coefficient of ẍ positive
    r = state_ring()
    assert equation(r, r.poly(-(g + k) * (xdd + x)), [xdd], [x]) == (g + k) * (x + xdd)


def test_an_equation_writes_double_angles_back_as_squares() -> None:
    # (m1 + m2 sin²θ) θ̈ + g sinθ: the ring holds sin²θ = (1 - cos 2θ)/2; the square is shorter
    r = state_ring()
    e = equation(r, r.poly(thdd * (m1 + m2 * s**2) + g * s), [thdd], [th])
    assert e == thdd * (m1 + m2 * s**2) + g * s


def test_an_equation_of_compare_budget_terms_still_compares_layouts() -> None:
    # (g + k)(ẍ + x + x² + ... + x²⁹) has 2·30 = COMPARE_BUDGET terms: still compared, so the
    # ungrouped form wins; one term more and only the collected form is made
    r = state_ring()
    tail = sp.Add(*[x**i for i in range(1, 30)])
    residual = r.poly((g + k) * (xdd + tail))
    assert len(residual) == COMPARE_BUDGET
    assert equation(r, residual, [xdd], [x]) == (g + k) * (xdd + tail)
    tail = tail + x**30
    residual = r.poly((g + k) * (xdd + tail))
    assert len(residual) == COMPARE_BUDGET + 2
    assert equation(r, residual, [xdd], [x]) == (g + k) * xdd + (g + k) * tail


def test_a_large_equation_is_counted_and_keeps_its_double_angles() -> None:
    r = state_ring()
    # (m1 + m2 sin²θ) ẍ = (m1 + m2/2 - m2 cos(2θ)/2) ẍ: 3 terms, plus LAYOUT_BUDGET - 3 more
    residual = r.poly(xdd * (m1 + m2 * s**2) + powers(LAYOUT_BUDGET - 3))
    assert len(residual) == LAYOUT_BUDGET
    budget = Budget()
    e = equation(r, residual, [xdd], [x], budget)
    assert budget.layout == 0  # at the budget: not large yet, squares searched
    assert e.coeff(xdd) == m1 + m2 * s**2
    residual = r.poly(xdd * (m1 + m2 * s**2) + powers(LAYOUT_BUDGET + 2))
    budget = Budget(layout=3)  # counts add up over one derivation
    e = equation(r, residual, [xdd], [x], budget)
    assert budget.layout == 4
    # past it no squares are searched: the double angle stays (content 1/2 taken out)
    assert e.coeff(xdd) == 2 * m1 + m2 - m2 * sp.cos(2 * th)
    assert same_value(e, 2 * (xdd * (m1 + m2 * s**2) + powers(LAYOUT_BUDGET + 2)))
    assert equation(r, residual, [xdd], [x]) == e  # no budget to count in: the same equation


# -- budgets of readable and quotient -------------------------------------------------------------


def test_readable_counts_only_polynomials_past_the_layout_budget() -> None:
    r = state_ring()
    budget = Budget(layout=2)
    readable(r, r.poly(powers(LAYOUT_BUDGET)), budget)
    assert budget.layout == 2
    readable(r, r.poly(powers(LAYOUT_BUDGET + 1)), budget)
    assert budget.layout == 3


def test_a_large_quotient_counts_each_side_laid_out_without_comparing() -> None:
    r = state_ring()
    big = r.poly(powers(LAYOUT_BUDGET + 5))
    # over a monomial: the numerator alone is laid out (one count)
    budget = Budget()
    value = quotient(r, big, r.poly(2 * m), budget)
    assert budget.layout == 1
    assert same_value(value, powers(LAYOUT_BUDGET + 5) / (2 * m))
    # over a sum: the denominator is not searched for squares either (two counts), on top of
    # what the budget already held
    budget = Budget(layout=3)
    value = quotient(r, big, r.poly(x + 1), budget)
    assert budget.layout == 5
    assert same_value(value, powers(LAYOUT_BUDGET + 5) / (x + 1))
    # a large numerator over a small one: still large
    budget = Budget()
    quotient(r, r.poly(x + 1), big, budget)
    assert budget.layout == 1
    # at the budget on either side: nothing counted
    budget = Budget()
    quotient(r, r.poly(powers(LAYOUT_BUDGET)), r.poly(x + 1), budget)
    quotient(r, r.poly(x + 2), r.poly(powers(LAYOUT_BUDGET)), budget)
    assert budget.layout == 0


def test_a_large_quotient_keeps_the_double_angles_of_its_denominator() -> None:
    # m1 + m2 sin²θ is held as m1 + m2/2 - m2 cos(2θ)/2; past the budget it is laid out as
    # that, times 2 (its content 1/2 out): 2 m1 + m2 - m2 cos 2θ
    r = state_ring()
    value = quotient(r, r.poly(powers(LAYOUT_BUDGET + 5)), r.poly(m1 + m2 * s**2))
    assert sp.fraction(value)[1] == 2 * m1 + m2 - m2 * sp.cos(2 * th)
    # below it, the square
    value = quotient(r, r.poly(x + y), r.poly(m1 + m2 * s**2))
    assert value == (x + y) / (m1 + m2 * s**2)


def test_a_numerator_of_compare_budget_terms_may_have_its_state_factor_pulled_out() -> None:
    # x (1 + y + ... + y⁵⁹)/2 has COMPARE_BUDGET terms: both layouts compared, the factored one
    # (x pulled out) is shorter; a numerator of one term more gets the plain layout
    tail = sp.Add(*[y**i for i in range(COMPARE_BUDGET)])
    assert tidy_ratio(x * tail, 2) == x * tail / 2
    tail = tail + y**COMPARE_BUDGET
    assert tidy_ratio(x * tail, 2) == sp.Add(*[x * y**i / 2 for i in range(COMPARE_BUDGET + 1)])


def cancel_case(numerator: sp.Expr) -> tuple[sp.Expr, Budget]:
    """``numerator / (P sinθ)`` with P a 100-term polynomial in g, k (342 operations)."""
    r = state_ring()
    p = sp.Add(*[g**i * k**j for i in range(10) for j in range(10)])
    budget = Budget(cancel=1)
    value = quotient(r, r.poly(numerator), r.poly(p * s), budget)
    assert sp.fraction(value) == (numerator, p * s)
    return sp.fraction(value)[1], budget


def test_sympy_cancel_is_tried_up_to_the_cancel_budget() -> None:
    # the size is that of numerator plus denominator: 1 + x + ... + x²⁹ + y is 29 + 28 + 1 = 58
    # operations, 1 + x + ... + x³⁰ is 59; with the denominator's 342 that is 400 and 401
    num = sp.Add(*[x**i for i in range(30)]) + y
    den, budget = cancel_case(num)
    assert sp.count_ops(num) + sp.count_ops(den) == CANCEL_BUDGET
    assert budget.cancel == 1  # at the budget: cancel tried, nothing counted
    num = sp.Add(*[x**i for i in range(31)])
    den, budget = cancel_case(num)
    assert sp.count_ops(num) + sp.count_ops(den) == CANCEL_BUDGET + 1
    assert budget.cancel == 2
    # a numerator far smaller than the denominator: still the sum of both sizes that counts
    num = sp.Add(*[x**i for i in range(40)])
    den, budget = cancel_case(num)
    assert sp.count_ops(num) < CANCEL_BUDGET and sp.count_ops(den) < CANCEL_BUDGET
    assert budget.cancel == 2
    r = state_ring()
    p = sp.Add(*[g**i * k**j for i in range(10) for j in range(10)])
    quotient(r, r.poly(num), r.poly(p * s))  # no budget to count in


def test_a_denominator_that_is_a_sum_of_the_state_is_not_counted_as_unchecked() -> None:
    # cancel is for single-term denominators: over x + 1 the note on unchecked quotients must
    # not count a large numerator (115 terms, over 400 operations)
    r = state_ring()
    num = sp.Add(*[(i + 2) * x**i * y ** (i % 3) for i in range(115)])
    budget = Budget()
    value = quotient(r, r.poly(num), r.poly(x + 1), budget)
    assert sp.count_ops(value) > CANCEL_BUDGET
    assert budget.cancel == 0 and budget.layout == 0


# -- expand ---------------------------------------------------------------------------------------


def test_expand_multiplies_out_sums_and_leaves_other_powers_and_logs_alone() -> None:
    e = sp.Symbol("e")
    assert expand((x + 1) * (m * x) ** e) == x * (m * x) ** e + (m * x) ** e
    assert expand((x + 1) * sp.log(g * m)) == x * sp.log(g * m) + sp.log(g * m)
