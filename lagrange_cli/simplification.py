"""Simplification with a budget: small, predictable steps instead of a blind ``simplify``.

``sympy.simplify`` on a whole solved acceleration is what makes the usual scripts crawl (minutes at
three links). We simplify the small pieces instead — each entry of M and F, the determinant — with
cheap, targeted rewrites, and choose among candidate forms by operation count:

- ``expand`` (without touching powers, exponentials or logarithms);
- Pythagoras, ``sin(x)**2 + cos(x)**2 = 1``, applied in whichever direction shortens;
- products of sines and cosines back into sums and differences of angles (``fu.TR10i``):
  ``cos(a)cos(b) + sin(a)sin(b) = cos(a - b)``;
- common factors pulled out (``factor_terms``) and rational functions cancelled.

Every step is skipped for expressions larger than its budget, so time stays bounded.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import sympy as sp
from sympy.simplify.fu import TR10i

#: Operation counts past which a step is skipped (its cost grows faster than linearly).
EXPAND_BUDGET = 200_000
TRIG_BUDGET = 4_000
CANCEL_BUDGET = 20_000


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


def pythagoras(expr: sp.Expr) -> sp.Expr:
    """Use sin² + cos² = 1 (and cosh² − sinh² = 1) in whichever direction shortens ``expr``."""
    best = expr
    best_ops = ops(expr)
    arguments = sorted(
        {f.args[0] for f in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key
    )
    for x in arguments:
        s, c = sp.sin(x), sp.cos(x)
        if not (best.has(s**2) or best.has(c**2)) and not _has_even_power(best, s, c):
            continue
        for old, new in ((s, 1 - c**2), (c, 1 - s**2)):
            candidate = expand(_replace_squares(best, old, new))
            n = ops(candidate)
            if n < best_ops:
                best, best_ops = candidate, n
    return best


def _has_even_power(expr: sp.Expr, *bases: sp.Expr) -> bool:
    return any(
        p.base in bases and p.exp.is_Integer and p.exp >= 2 for p in expr.atoms(sp.Pow)
    )


def _replace_squares(expr: sp.Expr, base: sp.Expr, square: sp.Expr) -> sp.Expr:
    """Replace base**(2k) by square**k and base**(2k+1) by square**k * base."""
    mapping = {}
    for p in expr.atoms(sp.Pow):
        if p.base == base and p.exp.is_Integer and p.exp >= 2:
            k, r = divmod(int(p.exp), 2)
            mapping[p] = square**k * base**r
    return expr.xreplace(mapping) if mapping else expr


def trig_combine(expr: sp.Expr) -> sp.Expr:
    """Products of sines and cosines back into functions of sums and differences of angles."""
    if not expr.has(sp.sin, sp.cos):
        return expr
    combined = TR10i(expr)
    return combined if ops(combined) <= ops(expr) else expr


def tidy(expr: sp.Expr) -> sp.Expr:
    """A short, canonical form of a polynomial-in-trig expression (an entry of M or F)."""
    expr = sp.sympify(expr)
    if expr.is_number or expr.is_Symbol:
        return expr
    size = ops(expr)
    if size > EXPAND_BUDGET:
        return expr
    e = expand(expr)
    if ops(e) <= TRIG_BUDGET and e.has(sp.sin, sp.cos):
        e = pythagoras(e)
        e = trig_combine(e)
        e = pythagoras(expand(e)) if e.has(sp.Pow) else e
    return smallest([_factor_constants(e), e])


def _factor_constants(expr: sp.Expr) -> sp.Expr:
    """``factor_terms``, but only pulling out factors free of coordinates and velocities.

    ``m*(l**2*theta_dot**2 + l_dot**2)/2`` reads well; ``l*(k*l/2 - g*m*cos(theta))`` does not.
    Symbols with real (not positive) assumptions are the state; parameters are positive.
    """
    factored = sp.factor_terms(expr)
    coeff, factors = factored.as_coeff_mul()
    outside = [f for f in factors if not f.is_Add]
    if any(not s.is_positive for f in outside for s in f.free_symbols):
        return expr
    return factored


def tidy_ratio(numerator: sp.Expr, denominator: sp.Expr) -> sp.Expr:
    """``numerator / denominator`` with common factors cancelled, in its shortest usual form."""
    if denominator == 1:
        return tidy(numerator)
    ratio = numerator / denominator
    if ops(numerator) + ops(denominator) > CANCEL_BUDGET:
        return ratio
    cancelled = sp.cancel(ratio)
    n, d = sp.fraction(cancelled)
    n, d = tidy(n), tidy(d)
    together = n / d
    candidates = [together]
    if ops(n) < TRIG_BUDGET:
        split = sp.Add(*[sp.factor_terms(term / d) for term in sp.Add.make_args(expand(n))])
        candidates.append(split)
        candidates.append(sp.factor_terms(together))
    return smallest(candidates)


def normalize_equation(expr: sp.Expr, accelerations: Sequence[sp.Symbol] = ()) -> sp.Expr:
    """An equation ``expr = 0`` in its most readable form, divided by its common factors.

    Removed: numbers, positive symbols (parameters) and powers of symbols that multiply every
    term — as MATLAB divides ``m*l**2*theta_ddot + 2*m*l*l_dot*theta_dot + m*g*l*sin(theta)`` by
    ``m*l``. Where such a factor vanishes the equation is singular anyway (its row of M is zero).
    The sign is chosen so that the first acceleration with a coefficient has a positive one.
    """
    e = expand(tidy(expr))
    if e == 0:
        return e
    coeff, factors = sp.factor_terms(e).as_coeff_mul()
    kept = [sp.sign(coeff) if coeff.is_Rational else coeff]
    for f in factors:
        base = f.as_base_exp()[0]
        if not f.is_Add and (base.is_positive or base.is_Symbol):
            continue
        kept.append(f)
    e = expand(sp.Mul(*kept))
    for a in accelerations:
        c = e.coeff(a)
        if c != 0:
            if c.could_extract_minus_sign():
                e = -e
            break
    else:
        if e.could_extract_minus_sign():
            e = -e
    return smallest([_grouped(e, accelerations), e, sp.factor_terms(e)])


def _grouped(expr: sp.Expr, accelerations: Sequence[sp.Symbol]) -> sp.Expr:
    """``expr`` collected on the accelerations, each coefficient with its factors pulled out."""
    if not accelerations:
        return expr
    parts = sp.collect(expr, list(accelerations), evaluate=False)
    return sp.Add(*[sp.factor_terms(c) * k for k, c in parts.items()])
