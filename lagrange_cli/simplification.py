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
:data:`COMPARE_BUDGET` terms an equation or numerator gets one layout (no candidates compared);
past :data:`LAYOUT_BUDGET` terms double angles are not searched either; past
:data:`CANCEL_BUDGET` operations ``sympy.cancel`` is not tried. :class:`Budget` records when a
limit was hit, and :func:`lagrange_cli.mechanics.derive` reports it in ``Derivation.notes``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp

from .trigpoly import (
    ONE,
    Poly,
    Ring,
    Term,
    divide_monomial,
    exact_div,
    merge_mono,
    monomial_gcd,
    scale,
    term_content,
)

#: Polynomials with more terms than this get one layout (no comparison of candidates).
LAYOUT_BUDGET = 120
#: Candidate layouts of an equation or numerator are compared only up to this many terms.
COMPARE_BUDGET = 60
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
    num = divide_monomial(num, common)
    den = divide_monomial(den, common)
    if len(den) == 1:
        ((mono, mode), coeff) = next(iter(den.items()))
        if mode == ONE:  # a monomial: divide it into every term
            return _numerator(ring, divide_monomial(num, mono, coeff), budget)
    large = len(num) > LAYOUT_BUDGET or len(den) > LAYOUT_BUDGET
    if large and budget is not None:
        budget.layout += 1
    den_terms = ring.terms(den) if large else ring.choose(ring.terms(den))
    c, _ = _term_content(den_terms)  # after squares: 2*M + 2*m*sin(θ)**2 has content 2
    if den_terms and den_terms[0][0] < 0:
        c = -c
    den_terms = [(_div(k, c), m, t) for k, m, t in den_terms]
    num = scale(num, Fraction(1) / c)
    n_expr = _numerator(ring, num, budget)
    d_expr = ring.format(den_terms)
    together = n_expr / d_expr
    if large:
        return together
    if not any(_varying_sum(f, ring) for f in sp.Mul.make_args(d_expr)):
        # a single-term denominator such as sin(θ)**2 (times parameters): look for a common
        # trigonometric factor, and a common polynomial in the parameters
        size = ops(n_expr) + ops(d_expr)
        if size > CANCEL_BUDGET:
            if budget is not None:
                budget.cancel += 1
            return together
        cancelled = sp.cancel(sp.expand_trig(n_expr) / d_expr)
        n2, d2 = sp.fraction(cancelled)
        if d2 != d_expr:
            r = fresh_ring(ring)
            alternative = _numerator(r, r.poly(n2)) / readable(r, r.poly(d2))
            return smallest([together, alternative])
    return together


def _varying_sum(factor: sp.Expr, ring: Ring) -> bool:
    base = factor.as_base_exp()[0]
    return bool(base.is_Add and base.free_symbols & ring.state)


def _numerator(ring: Ring, p: Poly, budget: Budget | None = None) -> sp.Expr:
    """A numerator: like :func:`readable`, but common state factors may be pulled out too."""
    if len(p) > COMPARE_BUDGET:
        return readable(ring, p, budget)
    terms = ring.choose(ring.terms(p))
    return smallest([ring.format(terms), ring.format(terms, pull_state=True)])


def fresh_ring(ring: Ring) -> Ring:
    """A new ring with the same state (a product form must not meet the first ring's memo)."""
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
    zero); a coordinate is not divided out of an equation without accelerations. The sign
    makes the first acceleration with a coefficient positive; terms are collected on
    accelerations.
    """
    if not residual:
        return sp.S.Zero
    large = len(residual) > LAYOUT_BUDGET
    if large and budget is not None:
        budget.layout += 1
    terms = ring.terms(residual) if large else ring.choose(ring.terms(residual))
    ids = {ring.index[a]: a for a in accelerations if a in ring.index}
    # a coordinate factor may go only where the equation has an acceleration: k*Y = 0 for a
    # coordinate Y without inertia says Y = 0, and divided by Y it would say 1 = 0
    dynamic = any(i in ids for _, mono, _ in terms for i, _ in mono)
    divisible = set(coordinates) if dynamic else set()
    rational, common = _term_content(terms)
    kept = tuple(
        (i, e)
        for i, e in common
        if (ring.atoms[i].is_positive and ring.is_constant(i)) or ring.atoms[i] in divisible
    )
    inverse = tuple((i, -e) for i, e in kept)
    terms = [(_div(c, rational), _mono_mul(m, inverse), t) for c, m, t in terms]
    parts: dict[sp.Symbol, list[Term]] = {}
    rest: list[Term] = []
    for c, mono, trig in terms:
        hit = [j for j, (i, e) in enumerate(mono) if i in ids]
        if len(hit) == 1 and mono[hit[0]][1] == 1:
            j = hit[0]
            parts.setdefault(ids[mono[j][0]], []).append((c, mono[:j] + mono[j + 1 :], trig))
        else:
            rest.append((c, mono, trig))
    flip = False
    for a in accelerations:
        if a in parts:
            flip = ring.format(parts[a]).could_extract_minus_sign()
            break
    else:
        flip = ring.format(rest).could_extract_minus_sign()
    if flip:
        terms = [(-c, m, t) for c, m, t in terms]
        parts = {a: [(-c, m, t) for c, m, t in ts] for a, ts in parts.items()}
        rest = [(-c, m, t) for c, m, t in rest]
    grouped = sp.Add(
        *[ring.format(parts[a]) * a for a in accelerations if a in parts],
        ring.format(rest),
    )
    if len(terms) > COMPARE_BUDGET:
        return grouped
    return smallest([grouped, ring.format(terms)])


_term_content = term_content
_div = exact_div
_mono_mul = merge_mono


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
