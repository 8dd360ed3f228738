"""The trigonometric-polynomial ring, operation by operation, against references of its own.

Every expression of a derivation goes through :mod:`lagrange_cli.trigpoly`, so this file checks
each operation of the ring on small inputs against a reference that does not come from it:

- the representation itself (the module docstring: a term is ``c · a₁^e₁ ⋯ · cos/sin(f·θ)``, the
  first multiplier of an angle positive, a coefficient an ``int`` where it is whole), written out
  by hand from the product-to-sum formulas and the derivative rules;
- SymPy doing the same thing on the expression (``sp.diff``, ``sp.expand``, numerical values at
  points away from any symmetry), for random sums of products of the kinds the ring reads;
- the printed forms the documentation promises, for inputs small enough to lay out by hand:
  parameters and denominators pulled out, terms collected on the state, double angles as squares
  where that is not longer, small parameter polynomials factored;
- the size budgets: the work charged for a product, the term limit, what a refusal names.
"""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import pytest
import sympy as sp

from lagrange_cli import limits, trigpoly
from lagrange_cli.trigpoly import COS, ONE, SIN, UNIT, Ring

pytestmark = pytest.mark.core

x, y = sp.symbols("x y", real=True)
a, b, c, d, e = sp.symbols("a b c d e", positive=True)
m1, m2, g = sp.symbols("m1 m2 g", positive=True)
t1, t2 = sp.symbols("theta1 theta2", real=True)
STATE = [x, y, t1, t2]

#: Points away from any symmetry of the expressions below (no angle a multiple of another).
POINTS = [
    {
        x: "0.7",
        y: "-1.3",
        a: "1.5",
        b: "0.6",
        c: "1.25",
        d: "0.35",
        e: "2.1",
        t1: "0.4",
        t2: "-1.1",
    },
    {x: "-0.3", y: "0.9", a: "0.7", b: "2.25", c: "0.3", d: "1.7", e: "0.45", t1: "2.3", t2: "0.6"},
    {x: "1.9", y: "0.2", a: "2.6", b: "1.1", c: "0.8", d: "0.55", e: "1.3", t1: "-0.9", t2: "2.7"},
]


def ring() -> Ring:
    """θ1 and θ2 are the angles (ids 0 and 1, in that order); x, y the other coordinates."""
    return Ring(state=STATE, angles=[t1, t2])


_SYMBOLS = list(POINTS[0])


def values(expr: sp.Expr) -> list[complex]:
    """Values at the points, to 30 digits (terms of the sums may cancel), by mpmath."""
    f = sp.lambdify(_SYMBOLS, sp.sympify(expr), modules="mpmath")
    with mpmath.workdps(30):
        return [complex(f(*[mpmath.mpf(p[s]) for s in _SYMBOLS])) for p in POINTS]


def same_value(ours: sp.Expr, ref: sp.Expr) -> bool:
    return all(
        abs(u - v) <= 1e-20 * max(1.0, abs(v))
        for u, v in zip(values(ours), values(ref), strict=True)
    )


def ints_where_whole(p: dict) -> bool:
    """Every coefficient is an ``int`` or a ``Fraction`` that is not whole."""
    return all(type(v) is int or (type(v) is Fraction and v.denominator != 1) for v in p.values())


def h(n: int, dd: int = 1) -> Fraction:
    return Fraction(n, dd)


# ids of the angles in ring(): the sine and cosine of f·θ are keyed by f = ((id, multiplier), ...)
T1, T2 = 0, 1
SUM = ((T1, 1), (T2, 1))  # θ1 + θ2
DIFF = ((T1, 1), (T2, -1))  # θ1 − θ2


def trig(kind: int, freq: tuple, coeff: object = 1) -> dict:
    return {(UNIT, (kind, freq)): coeff}


# -- the representation ---------------------------------------------------------------------------


def test_products_of_sines_and_cosines_are_sums_of_angles() -> None:
    # cos a cos b = (cos(a − b) + cos(a + b))/2,  sin a sin b = (cos(a − b) − cos(a + b))/2,
    # sin a cos b = (sin(a + b) + sin(a − b))/2,  cos a sin b = (sin(a + b) − sin(a − b))/2
    ca, cb = trig(COS, ((T1, 1),)), trig(COS, ((T2, 1),))
    sa, sb = trig(SIN, ((T1, 1),)), trig(SIN, ((T2, 1),))
    half = h(1, 2)
    cos_diff, cos_sum = (UNIT, (COS, DIFF)), (UNIT, (COS, SUM))
    sin_diff, sin_sum = (UNIT, (SIN, DIFF)), (UNIT, (SIN, SUM))
    assert trigpoly.mul(ca, cb) == {cos_diff: half, cos_sum: half}
    assert trigpoly.mul(sa, sb) == {cos_diff: half, cos_sum: -half}
    assert trigpoly.mul(sa, cb) == {sin_sum: half, sin_diff: half}
    assert trigpoly.mul(ca, sb) == {sin_sum: half, sin_diff: -half}
    # the other order: θ2 − θ1 is written −(θ1 − θ2), sin(θ2 − θ1) = −sin(θ1 − θ2)
    assert trigpoly.mul(sb, ca) == {sin_sum: half, sin_diff: -half}
    assert trigpoly.mul(cb, sa) == {sin_sum: half, sin_diff: half}
    assert trigpoly.mul(sb, sa) == {cos_diff: half, cos_sum: -half}
    # equal angles: cos² = (1 + cos 2a)/2, sin² = (1 − cos 2a)/2, sin a cos a = sin(2a)/2
    double = ((T1, 2),)
    assert trigpoly.mul(ca, ca) == {(UNIT, ONE): half, (UNIT, (COS, double)): half}
    assert trigpoly.mul(sa, sa) == {(UNIT, ONE): half, (UNIT, (COS, double)): -half}
    assert trigpoly.mul(sa, ca) == {(UNIT, (SIN, double)): half}
    assert trigpoly.mul(ca, sa) == {(UNIT, (SIN, double)): half}
    # a constant times a mode, on either side
    assert trigpoly.mul(trigpoly.constant(3), sb) == trig(SIN, ((T2, 1),), 3)
    assert trigpoly.mul(sb, trigpoly.constant(h(3, 2))) == trig(SIN, ((T2, 1),), h(3, 2))


def test_products_in_the_ring_reach_the_hand_expansion() -> None:
    r = ring()
    half = h(1, 2)
    sin_diff, sin_sum = (UNIT, (SIN, DIFF)), (UNIT, (SIN, SUM))
    # sin θ2 cos θ1 = (sin(θ1 + θ2) − sin(θ1 − θ2))/2, whichever factor SymPy puts first
    assert r.poly(sp.sin(t2) * sp.cos(t1)) == {sin_sum: half, sin_diff: -half}
    # 2 sin θ1 cos θ1 = sin 2θ1 (an integer coefficient), 4 cos² θ1 = 2 + 2 cos 2θ1
    p = r.poly(2 * sp.sin(t1) * sp.cos(t1))
    assert p == {(UNIT, (SIN, ((T1, 2),))): 1} and ints_where_whole(p)
    p = r.poly(4 * sp.cos(t1) ** 2)
    assert p == {(UNIT, ONE): 2, (UNIT, (COS, ((T1, 2),))): 2} and ints_where_whole(p)
    # cos³θ = (3 cos θ + cos 3θ)/4
    p = r.poly(sp.cos(t1) ** 3)
    assert p == {(UNIT, (COS, ((T1, 1),))): h(3, 4), (UNIT, (COS, ((T1, 3),))): h(1, 4)}
    # sin³θ = (3 sin θ − sin 3θ)/4;  sin⁴θ = (3 − 4 cos 2θ + cos 4θ)/8
    p = r.poly(sp.sin(t1) ** 3)
    assert p == {(UNIT, (SIN, ((T1, 1),))): h(3, 4), (UNIT, (SIN, ((T1, 3),))): h(-1, 4)}
    p = r.poly(sp.sin(t1) ** 4)
    assert p == {
        (UNIT, ONE): h(3, 8),
        (UNIT, (COS, ((T1, 2),))): h(-1, 2),
        (UNIT, (COS, ((T1, 4),))): h(1, 8),
    }
    # the monomials multiply too: x² · x⁻¹ · a = a x; atoms are numbered as they are met
    p = r.poly(a * x**2 / x * sp.cos(t2))
    ia, ix = r.atom(a), r.atom(x)
    assert p == {(tuple(sorted([(ia, 1), (ix, 1)])), (COS, ((T2, 1),))): 1}


def test_sines_and_cosines_of_linear_combinations() -> None:
    r = ring()
    # the first multiplier of an angle is made positive: sin(−2θ1 + θ2) = −sin(2θ1 − θ2)
    f = ((T1, 2), (T2, -1))
    assert r.poly(sp.sin(-2 * t1 + t2)) == trig(SIN, f, -1)
    assert r.poly(sp.cos(-2 * t1 + t2)) == trig(COS, f, 1)
    assert r.poly(sp.sin(t2 - t1)) == trig(SIN, DIFF, -1)
    # rational multipliers, kept exact; a whole one is an int
    p = r.poly(sp.cos(t1 / 2 + 3 * t2))
    assert p == trig(COS, ((T1, h(1, 2)), (T2, 3)))
    freq = next(iter(p))[1][1]
    assert type(freq[0][1]) is Fraction and type(freq[1][1]) is int
    # any symbol may be an angle: a later atom gets a later id
    p = r.poly(sp.sin(2 * x - t1))
    assert p == trig(SIN, ((T1, 1), (r.atom(x), -2)), -1)
    # sin 0 = 0 and cos 0 = 1 (SymPy evaluates them first); cos(θ − θ) = 1
    assert r.poly(sp.cos(t1 - t1)) == {(UNIT, ONE): 1}


def test_sines_of_other_arguments_are_atoms() -> None:
    r = ring()
    # not a linear combination with rational multipliers: an opaque atom
    for arg in (x**2, x * y, sp.pi * t1, a * t1, t1 + 1):
        p = r.poly(sp.sin(arg))
        assert p == {(((r.atom(sp.sin(arg)), 1),), ONE): 1}, arg
    # an odd sine, an even cosine and a quarter turn, as SymPy evaluates them
    s = r.atom(sp.sin(x**2))
    assert r.poly(sp.sin(-(x**2))) == {(((s, 1),), ONE): -1}
    cosine = r.poly(sp.cos(-(x**2)))
    assert cosine == {(((r.atom(sp.cos(x**2)), 1),), ONE): 1}
    assert r.poly(sp.cos(x**2 + sp.pi / 2)) == {(((s, 1),), ONE): -1}
    # the argument is put in its canonical form first: cos(x(a + b)) = cos(a x + b x)
    assert r.poly(sp.cos(x * (a + b))) == r.poly(sp.cos(a * x + b * x))
    assert r.poly(sp.cos(x * (a + b)) - sp.cos(a * x + b * x)) == {}


def test_the_square_of_an_opaque_cosine_is_one_minus_the_sine_squared() -> None:
    r = ring()
    s, co = r.atom(sp.sin(x**2)), r.atom(sp.cos(x**2))
    one, sin2 = (UNIT, ONE), (((s, 2),), ONE)
    assert r.poly(sp.cos(x**2) ** 2) == {one: 1, sin2: -1}
    # cos³ = cos (1 − sin²);  cos⁴ = 1 − 2 sin² + sin⁴;  the lowest power of the rest is kept
    assert r.poly(sp.cos(x**2) ** 3) == {(((co, 1),), ONE): 1, (((s, 2), (co, 1)), ONE): -1}
    assert r.poly(sp.cos(x**2) ** 4) == {one: 1, sin2: -2, (((s, 4),), ONE): 1}
    assert r.poly(a * sp.cos(x**2) ** 2 + a * sp.sin(x**2) ** 2) == {(((r.atom(a), 1),), ONE): 1}
    # and with the cosine met first, in a product with other factors
    r = ring()
    p = r.poly(y * sp.cos(y**3) ** 2 * sp.cos(t1))
    s, iy = r.atom(sp.sin(y**3)), r.atom(y)
    assert p == {
        (((iy, 1),), (COS, ((T1, 1),))): 1,
        (tuple(sorted([(iy, 1), (s, 2)])), (COS, ((T1, 1),))): -1,
    }
    # mul of the module leaves the square alone, the ring's mul reduces it
    q = r.poly(sp.cos(y**3))
    co = r.atom(sp.cos(y**3))
    assert trigpoly.mul(q, q) == {(((co, 2),), ONE): 1}
    assert r.mul(q, q) == {(UNIT, ONE): 1, (((s, 2),), ONE): -1}
    assert r.power(q, 2) == r.mul(q, q)
    # whatever the powers in its factors: cos³ = cos − cos sin², cos⁵ = cos (1 − sin²)²
    one = {(UNIT, ONE): 1}
    cos_sin2 = (tuple(sorted([(s, 2), (co, 1)])), ONE)
    assert r.mul(trigpoly.power(q, 3), one) == {(((co, 1),), ONE): 1, cos_sin2: -1}
    assert r.mul(one, trigpoly.power(q, 5)) == {
        (((co, 1),), ONE): 1,
        cos_sin2: -2,
        (tuple(sorted([(s, 4), (co, 1)])), ONE): 1,
    }


def test_coefficients_are_integers_where_whole() -> None:
    r = ring()
    for expr in (
        x / 2 + x / 2,
        sp.Rational(3, 2) * x * 4,
        2 * sp.sin(t1) * sp.cos(t1),
        (sp.cos(t1) + sp.sin(t1)) ** 2,
        8 * sp.cos(t1) ** 4,
        (x + y / 3) * 3,
        1 / (x / 2) ** 2,
        sp.sin(t1) ** 2 + sp.cos(t1) ** 2,
    ):
        p = r.poly(expr)
        assert ints_where_whole(p), (expr, p)
        assert ints_where_whole(r.diff(p, t1)) and ints_where_whole(r.diff(p, x))
    p = r.poly(x / 2 + y / 3)
    assert ints_where_whole(p) and set(p.values()) == {h(1, 2), h(1, 3)}
    assert ints_where_whole(trigpoly.scale(p, 6)) and set(trigpoly.scale(p, 6).values()) == {3, 2}
    target = dict(p)
    trigpoly.add_into(target, p)
    assert ints_where_whole(target) and set(target.values()) == {1, h(2, 3)}
    assert trigpoly.add(p, p, p) == trigpoly.scale(p, 3)
    assert ints_where_whole(trigpoly.add(p, p, p))


def test_sums_scaling_and_cancellation() -> None:
    r = ring()
    p, q = r.poly(x + 2 * y), r.poly(3 * x - y)
    ix, iy = r.atom(x), r.atom(y)
    kx, ky = (((ix, 1),), ONE), (((iy, 1),), ONE)
    assert trigpoly.add(p, q) == {kx: 4, ky: 1}
    assert trigpoly.add(p) == p and trigpoly.add() == {}
    target = dict(p)
    trigpoly.add_into(target, q, 2)  # x + 2y + 6x − 2y = 7x
    assert target == {kx: 7}
    trigpoly.add_into(target, q, h(-7, 3))  # 7x − 7x + 7y/3
    assert target == {ky: h(7, 3)}
    trigpoly.add_into(target, {ky: 1}, h(-7, 3))
    assert target == {}
    trigpoly.add_into(target, p, 0)  # target += 0 · p
    assert target == {}
    assert trigpoly.scale(p, h(1, 2)) == {kx: h(1, 2), ky: 1}
    assert trigpoly.scale(p, 0) == {} and trigpoly.scale({}, 3) == {}
    assert trigpoly.constant(h(2, 3)) == {(UNIT, ONE): h(2, 3)} and trigpoly.constant(0) == {}
    assert trigpoly.size(r.poly(x + y + sp.sin(t1) + 1)) == 4


def test_powers() -> None:
    r = ring()
    p = r.poly(x + sp.cos(t1))
    for n in range(6):
        ref = r.poly(sp.expand((x + sp.cos(t1)) ** n)) if n else {(UNIT, ONE): 1}
        assert trigpoly.power(p, n) == ref, n
        assert r.power(p, n) == ref, n
    assert trigpoly.power({}, 0) == {(UNIT, ONE): 1} and trigpoly.power({}, 3) == {}
    # (x − 1)⁵ = x⁵ − 5x⁴ + 10x³ − 10x² + 5x − 1
    q = r.poly(x - 1)
    ix = r.atom(x)
    assert trigpoly.power(q, 5) == {
        (((ix, 5),), ONE): 1,
        (((ix, 4),), ONE): -5,
        (((ix, 3),), ONE): 10,
        (((ix, 2),), ONE): -10,
        (((ix, 1),), ONE): 5,
        (UNIT, ONE): -1,
    }


# -- conversion from SymPy ------------------------------------------------------------------------


def test_negative_powers_of_a_monomial_and_of_a_sum() -> None:
    r = ring()
    ia, ix = r.atom(a), r.atom(x)
    # 1/(2 a x²)³ = a⁻³ x⁻⁶ / 8: a monomial is inverted term by term
    p = r.poly(sp.Pow(2 * a * x**2, -3, evaluate=False))
    assert p == {(((ia, -3), (ix, -6)), ONE): h(1, 8)}
    assert r.poly(sp.Pow(x, -1)) == {(((ix, -1),), ONE): 1}
    # 1/(x + a)² and 1/sin θ1: the base is an atom to a negative power
    p = r.poly(1 / (x + a) ** 2)
    assert p == {(((r.atom(a + x), -2),), ONE): 1}
    p = r.poly(3 / sp.sin(t1))
    assert p == {(((r.atom(sp.sin(t1)), -1),), ONE): 3}
    # (x + a)⁻¹ (x + a) is the same atom: a x·(x+a)⁻¹ + a·(x+a)⁻¹
    q = r.poly((x + a) / (x + a) ** 2)
    assert q == {(((r.atom(a + x), -1),), ONE): 1}
    with pytest.raises(ZeroDivisionError, match="division by zero"):
        r.poly(sp.Pow(sp.Integer(0), -2, evaluate=False))


def test_roots_and_symbolic_powers_are_atoms() -> None:
    r = ring()
    root = r.atom(sp.sqrt(x**2 + y**2))
    # (x² + y²)^(3/2) is the square root to the power 3
    assert r.poly((x**2 + y**2) ** sp.Rational(3, 2)) == {(((root, 3),), ONE): 1}
    assert r.poly((x**2 + y**2) ** sp.Rational(-1, 2)) == {(((root, -1),), ONE): 1}
    # the base in its canonical form: (a x + b x + y)^(2/3) = ((a + b) x + y)^(2/3)
    cube = r.atom(sp.cbrt(x * (a + b) + y))
    assert r.poly((a * x + b * x + y) ** sp.Rational(2, 3)) == {(((cube, 2),), ONE): 1}
    # a symbolic exponent: the power is one atom, its base in canonical form
    p = r.poly((a * x + b * x) ** c)
    assert p == r.poly((x * (a + b)) ** c) and len(p) == 1
    assert next(iter(p))[0][0][1] == 1
    # other functions: their arguments canonical, the call an atom
    assert r.poly(sp.exp(a * x + b * x)) == r.poly(sp.exp(x * (a + b)))
    p = r.poly(sp.atan2(y, x))
    assert p == {(((r.atom(sp.atan2(y, x)), 1),), ONE): 1}


def test_rationals_and_symbols() -> None:
    r = ring()
    assert r.poly(sp.Rational(-3, 7)) == {(UNIT, ONE): h(-3, 7)}
    assert r.poly(sp.Integer(5)) == {(UNIT, ONE): 5}
    assert type(r.poly(sp.Integer(5))[(UNIT, ONE)]) is int
    assert r.poly(sp.Integer(0)) == {}
    # an unevaluated zeroth power is 1, of a monomial or of a sum
    assert r.poly(sp.Pow(x, 0, evaluate=False)) == {(UNIT, ONE): 1}
    assert r.poly(sp.Pow(x + a, 0, evaluate=False)) == {(UNIT, ONE): 1}
    assert r.poly(x) == r.symbol(x) == {(((r.atom(x), 1),), ONE): 1}
    # the memo returns the same value for the same expression
    assert r.poly(x * y + 1) == r.poly(x * y + 1)


def test_atoms_state_and_dependence() -> None:
    r = ring()
    assert r.atoms[:2] == [t1, t2] and r.index[t1] == 0 and r.index[t2] == 1
    assert r.atom(t1) == 0
    i = r.atom(a)
    assert r.atom(a) == i and r.atoms[i] == a and len(r.atoms) == 3
    assert r.is_constant(i) and not r.is_constant(r.atom(x)) and not r.is_constant(0)
    assert not r.is_constant(r.atom(sp.sqrt(x**2 + a))) and r.is_constant(r.atom(sp.sqrt(a + b)))
    p = r.poly(a * x * sp.sin(t1 - t2) + sp.sqrt(y**2 + b))
    assert r.depends_on(p) == {a, x, t1, t2, y, b}
    assert r.depends_on(r.poly(sp.cos(t2) * c)) == {t2, c}
    assert r.depends_on({}) == set()
    # the sign of sin(θ1 − θ2) follows the order of the angles
    reverse = Ring(state=STATE, angles=[t2, t1])
    assert reverse.poly(sp.sin(t1 - t2)) == {(UNIT, (SIN, ((0, 1), (1, -1)))): -1}
    assert Ring().state == frozenset() and Ring().atoms == []


# -- derivatives ----------------------------------------------------------------------------------


def test_derivatives_by_hand() -> None:
    r = ring()
    f = ((T1, 2), (T2, -1))
    p = r.poly(sp.sin(2 * t1 - t2))
    # d/dθ1 sin(2θ1 − θ2) = 2 cos(2θ1 − θ2), d/dθ2 = −cos(2θ1 − θ2)
    assert r.diff(p, t1) == trig(COS, f, 2)
    assert r.diff(p, t2) == trig(COS, f, -1)
    # d/dθ1 cos(θ1/2) = −sin(θ1/2)/2
    assert r.diff(r.poly(sp.cos(t1 / 2)), t1) == trig(SIN, ((T1, h(1, 2)),), h(-1, 2))
    # d/dθ1 (3 cos(2θ1 − θ2)) = −6 sin(2θ1 − θ2)
    assert r.diff(r.poly(3 * sp.cos(2 * t1 - t2)), t1) == trig(SIN, f, -6)
    ix, iy = r.atom(x), r.atom(y)
    # d/dx (x³ y) = 3 x² y;  d/dx x⁻² = −2 x⁻³;  d/dx x = 1
    assert r.diff(r.poly(x**3 * y), x) == {(((ix, 2), (iy, 1)), ONE): 3}
    assert r.diff(r.poly(x**-2), x) == {(((ix, -3),), ONE): -2}
    assert r.diff(r.poly(x), x) == {(UNIT, ONE): 1}
    # d/dx (x² sin θ1) = 2 x sin θ1, and by θ1: x² cos θ1
    q = r.poly(x**2 * sp.sin(t1))
    assert r.diff(q, x) == {(((ix, 1),), (SIN, ((T1, 1),))): 2}
    assert r.diff(q, t1) == {(((ix, 2),), (COS, ((T1, 1),))): 1}
    # by a symbol the polynomial does not hold, or never seen: zero
    assert r.diff(q, y) == {} and r.diff(q, sp.Symbol("z")) == {}
    assert r.diff(r.poly(a * t1), a) == {(((T1, 1),), ONE): 1}


def test_derivatives_of_atoms_go_through_sympy() -> None:
    r = ring()
    root = sp.sqrt(x**2 + y**2)
    p = r.poly(a * root)
    # d/dx a √(x² + y²) = a x / √(x² + y²)
    ia, ix, ir = r.atom(a), r.atom(x), r.atom(root)
    assert r.diff(p, x) == {(tuple(sorted([(ia, 1), (ix, 1), (ir, -1)])), ONE): 1}
    # d/dx √(x² + y²)³ = 3 x √(x² + y²)
    assert r.diff(r.poly(root**3), x) == {(tuple(sorted([(ix, 1), (ir, 1)])), ONE): 3}
    # d/dx sin(x²)² = 4 x sin(x²) cos(x²)
    s = r.poly(sp.sin(x**2) ** 2)
    got = r.expr(r.diff(s, x))
    assert sp.expand(got - 4 * x * sp.sin(x**2) * sp.cos(x**2)) == 0
    # d/dx cos(x²)² = −4 x sin(x²) cos(x²), in the ring 1 − sin(x²)² first
    got = r.expr(r.diff(r.poly(sp.cos(x**2) ** 2), x))
    assert sp.expand(got + 4 * x * sp.sin(x**2) * sp.cos(x**2)) == 0
    assert r.diff(r.poly(sp.exp(a)), x) == {}


def test_derivative_of_an_atom_costs_its_tree() -> None:
    r = ring()
    p = r.poly(sp.sqrt(x**2 + y**2) + sp.sqrt(x**3 + y**3))
    with limits.metered() as meter:
        r.diff(p, x)
        # ∂√(x² + y²)/∂x = x (x² + y²)^(−1/2): Mul(x, Pow(Add(Pow(x, 2), Pow(y, 2)), −1/2)):
        # 11 nodes; ∂√(x³ + y³)/∂x = 3 x²(x³ + y³)^(−1/2)/2: 14 nodes
        ref = sum(limits.tree_size(sp.diff(sp.sqrt(x**k + y**k), x)) for k in (2, 3))
        assert meter.sympy_nodes == ref
        assert meter.work >= len(p)
        spent = meter.sympy_nodes
        r.diff(p, x)  # derivatives of atoms are kept
        assert meter.sympy_nodes == spent


def test_identities_hold_without_being_looked_for() -> None:
    r = ring()
    assert r.poly(sp.sin(t1) ** 2 + sp.cos(t1) ** 2) == {(UNIT, ONE): 1}
    lhs = sp.cos(t1 - t2) - sp.cos(t1) * sp.cos(t2) - sp.sin(t1) * sp.sin(t2)
    assert r.poly(lhs) == {}
    assert r.poly(sp.sin(2 * t1) - 2 * sp.sin(t1) * sp.cos(t1)) == {}
    assert r.poly(sp.cos(3 * t1) - 4 * sp.cos(t1) ** 3 + 3 * sp.cos(t1)) == {}
    assert r.poly(sp.sin(t1 + t2) ** 2 + sp.cos(t1 + t2) ** 2 - 1) == {}
    assert r.poly(sp.sin(x**2) ** 2 + sp.cos(x**2) ** 2) == {(UNIT, ONE): 1}


# -- back to SymPy: the printed forms -------------------------------------------------------------


def test_flat_form_is_the_plain_sum() -> None:
    r = ring()
    p = r.poly(a * x / 2 + a * y / 2 + 3 * sp.sin(t1 - t2) * x**2)
    assert r.expr(p, readable=False) == a * x / 2 + a * y / 2 + 3 * x**2 * sp.sin(t1 - t2)
    # a double angle stays one in the flat form
    p = r.poly(sp.sin(t1) * sp.cos(t1))
    assert r.expr(p, readable=False) == sp.sin(2 * t1) / 2
    assert r.expr({}, readable=False) == 0
    assert r.expr(r.poly(x)) == x and r.expr(r.poly(-2 * x * a)) == -2 * a * x


def test_parameters_and_denominators_are_pulled_out() -> None:
    r = ring()
    assert r.expr(r.poly(a * x / 2 + a * y / 2)) == a * (x + y) / 2
    assert r.expr(r.poly(x / y + 1 / y)) == (x + 1) / y
    assert r.layout(r.poly(a * x / 2 + a * y / 2)) == a * (x + y) / 2
    # 6 a x² / 5 − 4 a y / 15 = 2 a (9 x² − 2 y)/15
    e = r.expr(r.poly(sp.Rational(6, 5) * a * x**2 - sp.Rational(4, 15) * a * y))
    assert e == sp.Rational(2, 15) * a * (9 * x**2 - 2 * y)
    # every term negative: the sign comes out with the content
    assert r.expr(r.poly(-2 * a * x - 4 * a * y)) == -2 * a * (x + 2 * y)
    assert r.expr(r.poly(-a * x - b * y)) == -a * x - b * y
    # coordinates stay in an energy (k x² + g x³), come out of a quotient with pull_state
    assert r.expr(r.poly(x**2 * c + x**3 * g)) == c * x**2 + g * x**3
    assert r.expr(r.poly(x**2 * c + x**3 * g), pull_state=True) == x**2 * (c + g * x)
    assert r.layout(r.poly(x**2 * c + x**3 * g)) == c * x**2 + g * x**3
    # the common sine comes out too, with pull_state only
    p = r.poly(x * sp.sin(t1) + a * sp.sin(t1))
    assert r.expr(p, pull_state=True) == (a + x) * sp.sin(t1)
    assert r.expr(p) == a * sp.sin(t1) + x * sp.sin(t1)
    # ... only when every term has it
    p = r.poly(x * sp.sin(t1) + a * sp.sin(t1) + x)
    assert r.expr(p, pull_state=True) == a * sp.sin(t1) + x * sp.sin(t1) + x


def test_terms_are_collected_on_the_state() -> None:
    r = ring()
    # the same parameter polynomial under two state parts, up to sign
    assert r.expr(r.poly(a * x + b * x + a * y + b * y)) == (a + b) * (x + y)
    assert r.expr(r.poly(a * x + b * x - a * y - b * y)) == (a + b) * (x - y)
    # a (x − y) − b (x − y): the two state parts share a − b, up to sign
    assert r.expr(r.poly(a * x - b * x - a * y + b * y)) == (a - b) * (x - y)
    # two different ones
    e = r.expr(r.poly(a * x + b * x + 2 * a * y))
    assert e == x * (a + b) + 2 * a * y
    # a sign pulled out of the parameter polynomial, whichever parameter was met first
    r = ring()
    r.atom(m2)
    assert r.expr(r.poly(g * x * m1 - g * x * m2)) == g * x * (m1 - m2)
    r = ring()
    assert r.expr(r.poly(g * x * m1 - g * x * m2)) == g * x * (m1 - m2)
    # not every term negative: no sign comes out of the sum, each state part keeps its own
    assert r.expr(r.poly(g * x * m2 - g * x * m1 - g * y)) == g * (-x * (m1 - m2) - y)
    # the trigonometric factor is part of the state
    e = r.expr(r.poly(a * sp.cos(t1) + b * sp.cos(t1) + a * sp.sin(t2)))
    assert e == (a + b) * sp.cos(t1) + a * sp.sin(t2)


def test_small_parameter_polynomials_are_factored() -> None:
    r = ring()
    assert r.expr(r.poly((a + b) ** 2 * x)) == x * (a + b) ** 2
    assert r.expr(r.poly((a + b) * (c + d) * x)) == x * (a + b) * (c + d)
    assert r.expr(r.poly((a + b) ** 3 * x + y)) == x * (a + b) ** 3 + y
    # degree 12 is factored, degree 14 is not
    assert r.expr(r.poly((a**6 + b) ** 2 * x)) == x * (a**6 + b) ** 2
    assert r.expr(r.poly((a**7 + b) ** 2 * x)) == x * sp.expand((a**7 + b) ** 2)
    # two terms, five parameters, ten terms, negative powers: left expanded
    assert r.expr(r.poly((m1**2 - m2**2) * x)) == x * (m1**2 - m2**2)
    assert r.expr(r.poly((a + b) * (c + d + e) * x)) == x * sp.expand((a + b) * (c + d + e))
    assert r.expr(r.poly((a + b + c + d) ** 2 * x)) == x * sp.expand((a + b + c + d) ** 2)
    assert r.expr(r.poly((a + 1 / c) ** 2 * x)) == x * sp.expand((a + 1 / c) ** 2)
    # (a + b)⁷ has eight terms: factored; a⁴ + a²b² + b⁴ = (a² − ab + b²)(a² + ab + b²) is longer
    assert r.expr(r.poly((a + b) ** 7 * x)) == x * (a + b) ** 7
    assert r.expr(r.poly((a**4 + a**2 * b**2 + b**4) * x)) == x * (a**4 + a**2 * b**2 + b**4)
    # (a + b + c)² has six terms of three parameters: factored
    assert r.expr(r.poly((a + b + c) ** 2 * y)) == y * (a + b + c) ** 2
    # a² + 3ab + 2b² = (a + b)(a + 2b), shorter; a² + ab + b² does not factor
    assert r.expr(r.poly((a**2 + 3 * a * b + 2 * b**2) * x)) == x * (a + b) * (a + 2 * b)
    assert r.expr(r.poly((a**2 + a * b + b**2) * x)) == x * (a**2 + a * b + b**2)


def test_double_angles_become_squares_where_not_longer() -> None:
    r = ring()
    # a (1 + cos 2θ) = 2 a cos² θ and a (1 − cos 2θ) = 2 a sin² θ: a tie goes to the square
    assert r.expr(r.poly(a + a * sp.cos(2 * t1))) == 2 * a * sp.cos(t1) ** 2
    assert r.expr(r.poly(a - a * sp.cos(2 * t1))) == 2 * a * sp.sin(t1) ** 2
    # a sin θ cos θ = a sin(2θ)/2: the product wins the tie
    assert r.expr(r.poly(a * sp.sin(t1) * sp.cos(t1))) == a * sp.sin(t1) * sp.cos(t1)
    # each double angle its own way: the product for the sine, as it is for the cosine
    e = r.expr(r.poly(a * sp.sin(t1) * sp.cos(t1) + b * sp.cos(2 * t1)))
    assert e == a * sp.sin(t1) * sp.cos(t1) + b * sp.cos(2 * t1)
    e = r.expr(r.poly(a * sp.sin(2 * t1) + b * sp.cos(2 * t1) + b))
    assert e == a * sp.sin(2 * t1) + 2 * b * sp.cos(t1) ** 2
    # one double angle alone is shorter as it is
    assert r.expr(r.poly(a * sp.sin(2 * t1))) == a * sp.sin(2 * t1)
    assert r.expr(r.poly(sp.cos(2 * t1))) == sp.cos(2 * t1)
    # the double pendulum's 2 m1 + m2 − m2 cos(2θ1 − 2θ2) = 2 (m1 + m2 sin²(θ1 − θ2))
    e = r.expr(r.poly(2 * m1 + m2 - m2 * sp.cos(2 * t1 - 2 * t2)))
    assert e == 2 * (m1 + m2 * sp.sin(t1 - t2) ** 2)
    # x² cos² θ1 comes back as it went in (the ring holds x²/2 + x² cos(2θ1)/2)
    assert r.expr(r.poly(x**2 * sp.cos(t1) ** 2)) == x**2 * sp.cos(t1) ** 2
    assert r.expr(r.poly(x**2 * sp.sin(t2) ** 2)) == x**2 * sp.sin(t2) ** 2
    # an odd multiple and a half angle have no half to square
    assert r.expr(r.poly(a + a * sp.cos(3 * t1))) == a * (sp.cos(3 * t1) + 1)
    assert r.expr(r.poly(a + a * sp.cos(t1))) == a * (sp.cos(t1) + 1)
    assert r.expr(r.poly(a + a * sp.cos(t1 / 2))) == a * (sp.cos(t1 / 2) + 1)
    # the layout for large polynomials compares nothing: the double angle stays
    assert r.layout(r.poly(a + a * sp.cos(2 * t1))) == a * (sp.cos(2 * t1) + 1)


def test_choose_rewrites_the_terms() -> None:
    r = ring()
    terms = r.terms(r.poly(a + a * sp.cos(2 * t1)))
    ia = r.atom(a)
    assert sorted(terms) == sorted([(1, ((ia, 1),), ()), (1, ((ia, 1),), ((COS, ((T1, 2),), 1),))])
    assert r.choose(terms) == [(2, ((ia, 1),), ((COS, ((T1, 1),), 2),))]
    terms = r.terms(r.poly(a - a * sp.cos(2 * t1)))
    assert r.choose(terms) == [(2, ((ia, 1),), ((SIN, ((T1, 1),), 2),))]
    terms = r.terms(r.poly(a * sp.sin(2 * t1)))
    assert r.choose(terms) == terms
    terms = r.terms(r.poly(a * sp.sin(t1) * sp.cos(t1)))
    assert r.choose(terms) == [(1, ((ia, 1),), ((COS, ((T1, 1),), 1), (SIN, ((T1, 1),), 1)))]
    assert r.choose([]) == []


def test_angles_are_printed_with_the_sign_sympy_gives_them() -> None:
    # with θ2 registered first, θ1 − θ2 is held as −(θ2 − θ1); SymPy writes sin(θ2 − θ1) as
    # −sin(θ1 − θ2) and cos(θ2 − θ1) as cos(θ1 − θ2)
    r = Ring(state=STATE, angles=[t2, t1])
    for expr in (
        sp.sin(t1 - t2),
        sp.cos(t1 - t2),
        a * sp.sin(t2 - t1) ** 2 * x,
        sp.sin(t1 - t2) ** 3,
        sp.sin(2 * t1 - 2 * t2) * b + b,
    ):
        p = r.poly(expr)
        ours = r.expr(p)
        assert ours == r.expr(r.poly(ours)) and same_value(ours, expr)
    assert r.expr(r.poly(sp.sin(t1 - t2))) == sp.sin(t1 - t2)
    assert r.expr(r.poly(sp.cos(t1 - t2))) == sp.cos(t1 - t2)
    assert str(r.expr(r.poly(sp.sin(t1 - t2)))) == "-sin(theta2 - theta1)" or str(
        r.expr(r.poly(sp.sin(t1 - t2)))
    ) == str(sp.sin(t1 - t2))
    assert r.expr(r.poly(a * x * sp.sin(t1 - t2) ** 2)) == a * x * sp.sin(t1 - t2) ** 2
    assert r.expr(r.poly(b - b * sp.cos(2 * t1 - 2 * t2))) == 2 * b * sp.sin(t1 - t2) ** 2


def test_opaque_arguments_are_laid_out_once() -> None:
    r = ring()
    # the argument of an atom is printed in its readable form
    p = r.poly(sp.sqrt(a + a * sp.cos(2 * t1)))
    atom = r.atoms[next(iter(p))[0][0][0]]
    assert atom == sp.sqrt(2 * a * sp.cos(t1) ** 2)
    assert r.expr(r.poly(sp.exp(a * x + b * x))) == sp.exp(x * (a + b))


def test_large_arguments_are_laid_out_without_comparing(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(trigpoly, "CANONICAL_TERMS", 2)
    r = ring()
    two = r.poly(sp.sqrt(a + a * sp.cos(2 * t1)))
    assert r.atoms[next(iter(two))[0][0][0]] == sp.sqrt(2 * a * sp.cos(t1) ** 2)
    three = r.poly(sp.sqrt(a + a * sp.cos(2 * t1) + b))
    assert r.atoms[next(iter(three))[0][0][0]] == sp.sqrt(a * sp.cos(2 * t1) + a + b)


# -- helpers on terms and monomials ---------------------------------------------------------------


def test_contents_of_terms() -> None:
    r = ring()
    ia, ix, iy = r.atom(a), r.atom(x), r.atom(y)
    # gcd of 3/4 and 1/6 is 1/12; of 2 and 1/3 is 1/3; x is in both, y in one
    terms = r.terms(r.poly(sp.Rational(3, 4) * x * y + x**2 / 6))
    assert trigpoly.term_content(terms) == (h(1, 12), ((ix, 1),))
    terms = r.terms(r.poly(2 * x + y / 3))
    assert trigpoly.term_content(terms) == (h(1, 3), ())
    terms = r.terms(r.poly(-6 * a**2 * x - 4 * a * x**2))
    assert trigpoly.term_content(terms) == (2, ((ia, 1), (ix, 1)))
    assert type(trigpoly.term_content(terms)[0]) is int
    # common negative powers: x⁻² from x⁻² and x⁻³; x and x⁻¹ share nothing
    terms = r.terms(r.poly(a / x**2 + y / x**3))
    assert trigpoly.term_content(terms) == (1, ((ix, -2),))
    terms = r.terms(r.poly(a * x + y / x))
    assert trigpoly.term_content(terms) == (1, ())
    terms = r.terms(r.poly(-sp.Rational(3, 2) * x))
    assert trigpoly.term_content(terms) == (h(3, 2), ((ix, 1),))
    terms = r.terms(r.poly(-4 * x * y**2 + 6 * x**3 * y))
    assert trigpoly.term_content(terms) == (2, ((ix, 1), (iy, 1)))
    assert trigpoly.term_content([]) == (1, ())
    # in any order of the terms: 2/3 and 4/3 share 2/3, 2 and 4/3 too; x⁻² and x⁻³ share x⁻²
    for pair in (
        [(h(2, 3), ((ix, -2),), ()), (h(4, 3), ((ix, -3),), ())],
        [(2, ((ix, -2),), ()), (h(4, 3), ((ix, -3),), ())],
    ):
        assert trigpoly.term_content(pair) == (h(2, 3), ((ix, -2),))
        assert trigpoly.term_content(pair[::-1]) == (h(2, 3), ((ix, -2),))
    # x² and x³ share x²; x and x⁻¹ nothing
    pair = [(1, ((ix, 3),), ()), (1, ((ix, 2),), ())]
    assert trigpoly.term_content(pair) == trigpoly.term_content(pair[::-1]) == (1, ((ix, 2),))
    pair = [(1, ((ix, 1),), ()), (1, ((ix, -1),), ())]
    assert trigpoly.term_content(pair) == trigpoly.term_content(pair[::-1]) == (1, ())


def test_monomial_gcd_clears_denominators() -> None:
    r = ring()
    ia, ix, iy = r.atom(a), r.atom(x), r.atom(y)
    num = r.poly(a**2 * x**3 * y + a * x**2)
    den = r.poly(a**3 * x**2 / y)
    # exponent by exponent the minimum, a missing atom counting 0: a¹ x² y⁻¹
    assert trigpoly.monomial_gcd([num, den]) == ((ia, 1), (ix, 2), (iy, -1))
    assert trigpoly.monomial_gcd([r.poly(x + 1)]) == ()
    assert trigpoly.monomial_gcd([r.poly(x / y + x**2 / y**3)]) == ((ix, 1), (iy, -3))
    assert trigpoly.monomial_gcd([]) == () and trigpoly.monomial_gcd([{}]) == ()
    # p / (c · mono)
    got = trigpoly.divide_monomial(num, ((ia, 1), (ix, 2)), 3)
    assert got == {(((ia, 1), (ix, 1), (iy, 1)), ONE): h(1, 3), (UNIT, ONE): h(1, 3)}
    got = trigpoly.divide_monomial(num, ((ix, 2),))
    assert got == {(((ia, 2), (ix, 1), (iy, 1)), ONE): 1, (((ia, 1),), ONE): 1}
    assert ints_where_whole(got)
    got = trigpoly.divide_monomial(r.poly(4 * x * sp.cos(t1)), ((ix, -1),), h(2, 3))
    assert got == {(((ix, 2),), (COS, ((T1, 1),))): 6} and ints_where_whole(got)


def test_exact_division_and_monomial_products() -> None:
    assert trigpoly.exact_div(6, 3) == 2 and type(trigpoly.exact_div(6, 3)) is int
    assert trigpoly.exact_div(-6, 4) == h(-3, 2)
    assert trigpoly.exact_div(h(4, 3), h(2, 3)) == 2
    assert type(trigpoly.exact_div(h(4, 3), h(2, 3))) is int
    assert trigpoly.exact_div(3, h(1, 2)) == 6 and type(trigpoly.exact_div(3, h(1, 2))) is int
    assert trigpoly.exact_div(1, 3) == h(1, 3)
    assert trigpoly.merge_mono(((0, 1),), ((0, -1), (1, 2))) == ((1, 2),)
    assert trigpoly.merge_mono((), ((1, 2),)) == ((1, 2),)
    assert trigpoly.merge_mono(((1, 2),), ()) == ((1, 2),)
    assert trigpoly.merge_mono(((2, 1), (5, 3)), ((0, 4), (5, -1))) == ((0, 4), (2, 1), (5, 2))


# -- sizes and budgets ----------------------------------------------------------------------------


def test_nodes_estimate_the_printed_size() -> None:
    r = ring()
    # one for the sum; per term two, one per angle in its argument, one per 32 bits of the
    # coefficient, and per atom one plus the atom's own tree
    assert r.nodes({}) == 1
    assert r.nodes(r.poly(x)) == 1 + 2 + (1 + 1)
    assert r.nodes(r.poly(3 * sp.sin(t1 - t2))) == 1 + (2 + 2)
    root = sp.sqrt(x**2 + y**2)  # Pow(Add(Pow(x, 2), Pow(y, 2)), 1/2): 9 nodes
    assert limits.tree_size(root) == 9
    assert r.nodes(r.poly(a * root + 1)) == 1 + (2 + (1 + 1) + (1 + 9)) + 2
    # 2**40 has 41 bits, 2**30 has 31
    assert r.nodes(r.poly(sp.Integer(2) ** 40 * x)) == 1 + (2 + 1 + (1 + 1))
    assert r.nodes(r.poly(sp.Integer(2) ** 30 * x)) == 1 + (2 + 0 + (1 + 1))
    # a fraction: the numerator's and the denominator's bits together, 33 + 2 and 29 + 2
    assert r.nodes(r.poly(sp.Rational(2**32, 3) * x)) == 1 + (2 + 1 + (1 + 1))
    assert r.nodes(r.poly(sp.Rational(2**28, 3) * x)) == 1 + (2 + 0 + (1 + 1))


def test_a_product_is_charged_before_the_work() -> None:
    # a term product costs 1, a product of two sines or cosines TRIG_COST more
    r = ring()
    p = r.poly(x + y + sp.sin(t1))  # three terms, one of them trigonometric
    q = r.poly(a + sp.cos(t2) + sp.sin(t1 - t2) + sp.sin(t2))  # four, three trigonometric
    with limits.metered() as meter:
        trigpoly.mul(p, q)
        assert meter.work == 3 * 4 + trigpoly.TRIG_COST * 1 * 3
        trigpoly.mul(q, p)
        assert meter.work == 2 * (3 * 4 + trigpoly.TRIG_COST * 3)
    plain = r.poly(x + y)
    with limits.metered() as meter:
        trigpoly.mul(plain, q)
        assert meter.work == 2 * 4
        trigpoly.mul(q, plain)
        assert meter.work == 2 * 2 * 4
    with limits.metered() as meter:
        r.diff(q, t2)
        assert meter.work == 4


def test_the_term_limit_refuses_a_large_product(monkeypatch: pytest.MonkeyPatch) -> None:
    r = ring()
    p = r.poly(x + y + a + 1)
    q = r.poly(x**2 + b + c)
    monkeypatch.setattr(limits, "MAX_TERMS", 12)
    assert len(trigpoly.mul(p, q)) == 12  # at the limit: allowed
    monkeypatch.setattr(limits, "MAX_TERMS", 11)
    with pytest.raises(limits.TooLarge, match="more than 11 terms"):
        trigpoly.mul(p, q)
    # a product past the limit is stopped while it grows, before the last row
    monkeypatch.setattr(limits, "MAX_TERMS", 4)
    calls = []
    real = limits.check_terms

    def spy(n: int) -> None:
        calls.append(n)
        real(n)

    monkeypatch.setattr(limits, "check_terms", spy)
    with pytest.raises(limits.TooLarge):
        trigpoly.mul(r.poly(x + y + a + b + c), r.poly(x + y + a + b + c + d))
    assert len(calls) == 1 and calls[0] > 4


def test_a_refused_expansion_names_what_was_expanded(monkeypatch: pytest.MonkeyPatch) -> None:
    r = ring()
    big = (x + y + a + b) ** 3
    r.labels[big] = "definition 'big'"
    monkeypatch.setattr(limits, "MAX_TERMS", 10)
    with limits.metered(), pytest.raises(limits.TooLarge) as error:
        r.poly(big)
    assert error.value.subject == "definition 'big'"
    assert str(error.value).startswith("definition 'big' expands to more than 10 terms")
    r = ring()
    with limits.metered(), pytest.raises(limits.TooLarge) as error:
        r.poly(big)
    assert error.value.subject is None


@pytest.mark.parametrize("seed", range(4))
def test_random_sums_against_sympy(seed: int) -> None:
    rng = random.Random(seed)
    factors = [
        x,
        y,
        a,
        b,
        1 / a,
        x**2,
        sp.sin(t1),
        sp.cos(t2),
        sp.sin(t1 - t2),
        sp.cos(2 * t1 + t2),
        sp.sin(t1 / 2),
        sp.cos(x**2),
        sp.sin(x**2),
        sp.sqrt(x**2 + a),
        1 / (y + b),
    ]

    def term() -> sp.Expr:
        k = rng.randint(1, 3)
        coeff = sp.Rational(rng.choice([-3, -2, -1, 1, 2, 5]), rng.choice([1, 1, 2, 3]))
        return coeff * sp.Mul(*[rng.choice(factors) for _ in range(k)])

    expr = sp.Add(*[term() for _ in range(rng.randint(2, 5))])
    other = sp.Add(*[term() for _ in range(2)])
    r = ring()
    p, q = r.poly(expr), r.poly(other)
    assert same_value(r.expr(p), expr)
    assert same_value(r.expr(p, readable=False), expr)
    assert same_value(r.expr(p, pull_state=True), expr)
    assert same_value(r.layout(p), expr)
    assert r.poly(r.expr(p)) == p  # the round trip is exact
    assert r.poly(r.expr(p, readable=False)) == p
    for s in (x, y, a, t1, t2):
        assert same_value(r.expr(r.diff(p, s)), sp.diff(expr, s)), s
    assert same_value(r.expr(r.mul(p, q)), expr * other)
    assert same_value(r.expr(r.power(q, 3)), other**3)
    assert same_value(r.expr(trigpoly.add(p, trigpoly.scale(q, -2))), expr - 2 * other)
    assert r.poly(expr - expr) == {}
    assert trigpoly.add(p, trigpoly.scale(p, -1)) == {}


def test_a_long_coefficient_counts_a_node_per_32_bits() -> None:
    # the printed-size estimate of a constant: 1 for the sum, 2 for the term, and a node per
    # 32 bits of the coefficient (a long number prints like a node per ten digits)
    r = ring()
    assert r.nodes({(UNIT, ONE): 2**31 - 1}) == 3  # 31 bits
    assert r.nodes({(UNIT, ONE): 2**31}) == 4  # 32 bits
    assert r.nodes({(UNIT, ONE): Fraction(2**31, 3)}) == 4  # 32 + 2 bits
