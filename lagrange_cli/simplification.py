"""Simplification with a budget: canonical forms first, then a readable layout chosen by size.

``sympy.simplify`` on a whole solved acceleration is what makes the usual scripts crawl (minutes at
three links). We never call it. Every expression passes through the trigonometric-polynomial ring
of :mod:`lagrange_cli.trigpoly`, where products of sines and cosines are sums of sines and cosines
of combined angles: like terms cancel and ``sin² + cos² = 1`` holds by construction, at the cost
of a multiplication. What remains is layout, chosen by operation count among a few candidates:

- constants (parameters) and denominators pulled out of a sum, never coordinates
  (``l*(k*l/2 - g*m*cos(theta))`` reads worse than its expansion);
- terms collected on their state part (powers of coordinates and velocities times a sine or
  cosine), with one parameter polynomial each; parts sharing a polynomial summed under it;
- double angles written back as squares where shorter (``m1 + m2*sin(θ1 − θ2)**2``);
- a quotient: common monomials cancelled, a monomial denominator divided into each term, and
  common sine/cosine factors cancelled by ``sympy.cancel`` when the denominator is a single term.

Budgets are sizes, never times, so output is the same on every machine: past
:data:`LAYOUT_BUDGET` terms only the first layout is built (no candidates are compared); past
:data:`CANCEL_BUDGET` operations ``sympy.cancel`` is not tried. :class:`Budget` records when a
limit was hit, and :func:`lagrange_cli.mechanics.derive` reports it in ``Derivation.notes``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import sympy as sp

from .trigpoly import (
    ONE,
    Poly,
    Ring,
    add_into,
    divide_monomial,
    monomial_gcd,
    rational_content,
)

#: Polynomials with more terms than this get one layout (no comparison of candidates).
LAYOUT_BUDGET = 400
#: ``sympy.cancel`` of a quotient is tried only below this many operations.
CANCEL_BUDGET = 400


@dataclass
class Budget:
    """Counts of simplifications that were cut short by a size budget."""

    layout: int = 0
    cancel: int = 0
    messages: list[str] = field(default_factory=list)

    def notes(self) -> list[str]:
        """Human-readable notes on the limits hit (empty when none was)."""
        out = list(self.messages)
        if self.layout:
            out.append(
                f"{self.layout} large expression(s) were laid out without comparing candidate"
                f" forms (more than {LAYOUT_BUDGET} terms)"
            )
        if self.cancel:
            out.append(
                f"{self.cancel} quotient(s) were not checked for common trigonometric factors"
                f" (more than {CANCEL_BUDGET} operations)"
            )
        return out


def ops(expr: sp.Expr) -> int:
    """Size of ``expr``: SymPy's operation count."""
    return int(sp.count_ops(expr))


def smallest(candidates: Iterable[sp.Expr]) -> sp.Expr:
    """The candidate with the fewest operations (the first among equals)."""
    best: sp.Expr | None = None
    best_ops = 0
    for c in candidates:
        n = ops(c)
        if best is None or n < best_ops:
            best, best_ops = c, n
    assert best is not None
    return best


def expand(expr: sp.Expr) -> sp.Expr:
    """Multiply out products and integer powers of sums, leaving other functions alone."""
    return sp.expand(expr, power_exp=False, power_base=False, log=False)


def default_ring(*exprs: sp.Expr) -> Ring:
    """A ring for stand-alone use: symbols not known to be positive are the state."""
    symbols: set[sp.Symbol] = set()
    for e in exprs:
        symbols |= sp.sympify(e).free_symbols
    state = sorted((s for s in symbols if not s.is_positive), key=sp.default_sort_key)
    return Ring(state=state, angles=state)


# -- polynomial level (used by mechanics) ---------------------------------------------------------
def readable(ring: Ring, p: Poly, budget: Budget | None = None) -> sp.Expr:
    """``p`` as a SymPy expression in its shortest layout (within :data:`LAYOUT_BUDGET`)."""
    if len(p) > LAYOUT_BUDGET:
        if budget is not None:
            budget.layout += 1
        return ring.layout(p)
    return ring.expr(p)


def quotient(ring: Ring, num: Poly, den: Poly, budget: Budget | None = None) -> sp.Expr:
    """``num / den`` with common factors cancelled, in its shortest usual form."""
    if not den:
        raise ZeroDivisionError("quotient by zero")
    if not num:
        return sp.S.Zero
    common = monomial_gcd([num, den])
    c = rational_content(den)
    num = divide_monomial(num, common, c)
    den = divide_monomial(den, common, c)
    if len(den) == 1:
        ((mono, mode), coeff) = next(iter(den.items()))
        if mode == ONE:  # a monomial: divide it into every term
            return readable(ring, divide_monomial(num, mono, coeff), budget)
    n_expr = readable(ring, num, budget)
    d_expr = readable(ring, den, budget)
    if d_expr.could_extract_minus_sign():
        n_expr, d_expr = -n_expr, -d_expr
    together = n_expr / d_expr
    if len(den) > LAYOUT_BUDGET or len(num) > LAYOUT_BUDGET:
        return together
    if not any(f.is_Add for f in sp.Mul.make_args(d_expr)):
        # a single-term denominator such as sin(θ)**2: look for a common trigonometric factor
        size = ops(n_expr) + ops(d_expr)
        if size > CANCEL_BUDGET:
            if budget is not None:
                budget.cancel += 1
            return together
        cancelled = sp.cancel(sp.expand_trig(n_expr) / d_expr)
        n2, d2 = sp.fraction(cancelled)
        if d2 != d_expr:
            r = default_like(ring)
            alternative = readable(r, r.poly(n2)) / readable(r, r.poly(d2))
            return smallest([together, alternative])
    return together


def default_like(ring: Ring) -> Ring:
    """A fresh ring with the same state (a product form must not meet the first ring's memo)."""
    return Ring(state=ring.state, angles=[a for a in ring.atoms if a in ring.state])


def equation(
    ring: Ring,
    residual: Poly,
    accelerations: Sequence[sp.Symbol],
    coordinates: Sequence[sp.Symbol] = (),
    budget: Budget | None = None,
) -> sp.Expr:
    """A residual ``r = 0`` in its most readable form, divided by its common positive factors.

    Removed: numbers, positive constants (parameters) and powers of coordinates that multiply
    every term — as MATLAB divides ``m*l**2*theta_ddot + 2*m*l*l_dot*theta_dot + m*g*l*sin(theta)``
    by ``m*l``. Never a velocity, an acceleration, a multiplier or the time (``m*x_ddot`` stays
    ``x_ddot``). Where such a factor vanishes the equation is singular anyway (its row of M is
    zero). The sign makes the first acceleration with a coefficient positive; terms are
    collected on accelerations.
    """
    if not residual:
        return sp.S.Zero
    common = monomial_gcd([residual])
    divisible = set(coordinates)
    positive = tuple(
        (i, e)
        for i, e in common
        if (ring.atoms[i].is_positive and ring.is_constant(i)) or ring.atoms[i] in divisible
    )
    r = divide_monomial(residual, positive, rational_content(residual))
    parts: dict[sp.Symbol, Poly] = {}
    rest: Poly = {}
    ids = {ring.index.get(a): a for a in accelerations}
    for (mono, mode), c in r.items():
        hit = [(j, (i, e)) for j, (i, e) in enumerate(mono) if i in ids and e == 1]
        if len(hit) == 1 and sum(1 for i, _ in mono if i in ids) == 1:
            j, (i, _) = hit[0]
            add_into(parts.setdefault(ids[i], {}), {(mono[:j] + mono[j + 1 :], mode): c})
        else:
            add_into(rest, {(mono, mode): c})
    for a in accelerations:
        if a in parts:
            if ring.expr(parts[a]).could_extract_minus_sign():
                r = {k: -v for k, v in r.items()}
                parts = {k: {kk: -vv for kk, vv in v.items()} for k, v in parts.items()}
                rest = {k: -v for k, v in rest.items()}
            break
    else:
        if readable(ring, r).could_extract_minus_sign():
            r = {k: -v for k, v in r.items()}
            rest = r
    grouped = sp.Add(
        *[readable(ring, parts[a], budget) * a for a in accelerations if a in parts],
        readable(ring, rest, budget) if rest else sp.S.Zero,
    )
    if len(r) > LAYOUT_BUDGET:
        return grouped
    return smallest([grouped, ring.expr(r)])


# -- expression level (stand-alone helpers) -------------------------------------------------------
def tidy(expr: sp.Expr, ring: Ring | None = None) -> sp.Expr:
    """A short, canonical form of a polynomial-in-trig expression (an entry of M or F)."""
    expr = sp.sympify(expr)
    if expr.is_number or expr.is_Symbol:
        return expr
    ring = ring or default_ring(expr)
    return readable(ring, ring.poly(expr))


def tidy_ratio(numerator: sp.Expr, denominator: sp.Expr, ring: Ring | None = None) -> sp.Expr:
    """``numerator / denominator`` with common factors cancelled, in its shortest usual form."""
    ring = ring or default_ring(numerator, denominator)
    return quotient(ring, ring.poly(numerator), ring.poly(denominator))


def normalize_equation(
    expr: sp.Expr,
    accelerations: Sequence[sp.Symbol] = (),
    coordinates: Sequence[sp.Symbol] = (),
    ring: Ring | None = None,
) -> sp.Expr:
    """An equation ``expr = 0`` in its most readable form, divided by its common factors."""
    ring = ring or default_ring(expr, *accelerations)
    return equation(ring, ring.poly(expr), accelerations, coordinates)
