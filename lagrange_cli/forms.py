"""The printed form of an expression: what the layout layer lays out.

The derivation's expressions are exact; the form they are printed in is chosen here, once, for
every command and format. Values never change.

- **One level of fractions.** No fraction stands inside the numerator or denominator of another
  (exponents excepted): every denominator of a sum is cleared onto one common denominator,
  numbers included (``(−g m₂ sin(θ₁ − 2θ₂)/2 − …)/D`` becomes ``(−g m₂ sin(θ₁ − 2θ₂) − …)/(2D)``).
- **The shortest form** by operation count (:func:`lagrange_cli.simplification.ops`) among: the
  trigonometric ring's expanded and collected forms, common factors pulled out of groups of terms
  (``m₂ sin(θ₁ − θ₂) (l₁ θ̇₁² cos(θ₁ − θ₂) + l₂ θ̇₂²)``), and products folded back from the ring's
  product-to-sum form: the sines and cosines of combined angles (``sin(−2λ + φ + 2θ)``) written
  with sines and cosines of a few base angles (the single angles, or short combinations such as
  ``θ₁ − θ₂`` that already occur), reduced with ``sin² + cos² = 1`` and factored.

The search is bounded by sizes, never by times (:data:`NODE_BUDGET`, :data:`FOLD_TERMS`,
:data:`FACTOR_TERMS`, :data:`MAX_BASES`), so the output is the same on every machine; an
expression past the budgets only has its fractions cleared.
"""

from __future__ import annotations

import itertools
from collections import Counter
from fractions import Fraction
from math import gcd, lcm

import sympy as sp

from .simplification import default_ring, ops
from .trigpoly import COS, ONE, SIN, Poly, Ring

#: Expressions larger than this (nodes of the expression tree) only have their fractions cleared.
NODE_BUDGET = 1200
#: Folding back into products of single-angle sines and cosines is tried up to this many terms.
FOLD_TERMS = 48
#: A parameter polynomial (the coefficient of one state part) is factored up to this many terms.
FACTOR_TERMS = 8
#: Forms are searched for expressions in at most this many angles (a long chain's rows are not).
SEARCH_ANGLES = 4
#: Folding is tried for expressions in at most this many angles.
FOLD_ANGLES = 3
#: At most this many choices of base angles are folded into.
MAX_BASES = 3
#: A form replaces the derivation's own (one fraction level already) only when it is shorter by
#: more than this many operations (``m l̈ − l m θ̇² − g m cos θ + k l`` stays as it is).
MARGIN = 1
#: Common factors are searched among groups of terms of sums up to this many terms.
GROUP_TERMS = 64

_CACHE: dict[sp.Expr, sp.Expr] = {}
_CACHE_SIZE = 4096
_FACTORED: dict[sp.Expr, sp.Expr] = {}


def display(expr: sp.Expr) -> sp.Expr:
    """The form ``expr`` is printed in (same value): one fraction level, the shortest form."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(display)
    expr = sp.sympify(expr)
    if expr.is_Atom:
        return expr
    got = _CACHE.get(expr)
    if got is None:
        got = _display(expr)
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.clear()
        _CACHE[expr] = got
    return got


def _is_leading(s: sp.Symbol) -> bool:
    """Accelerations and multipliers: an equation is read as their coefficients."""
    name = str(s.name)
    return name.endswith("_ddot") or (
        name.startswith("lambda_") and name[len("lambda_") :].isdigit()
    )


def _display(expr: sp.Expr) -> sp.Expr:
    if _larger_than(expr, NODE_BUDGET) or _angles(expr) > SEARCH_ANGLES:
        return _cleared(expr) if nested(expr) else expr
    leading = sorted(
        (s for s in expr.free_symbols if isinstance(s, sp.Symbol) and _is_leading(s)),
        key=sp.default_sort_key,
    )
    if leading:
        # an equation, linear in its accelerations: each coefficient and the rest on their own
        zero = dict.fromkeys(leading, sp.S.Zero)
        rest = expr.xreplace(zero)
        coefficients = [sp.diff(expr, a).xreplace(zero) for a in leading]
        if all(not (c.free_symbols & set(leading)) for c in coefficients):
            # affine in the accelerations (constant partial derivatives): expr = Σ c·a + rest
            parts = [_keep(_compact(c), a) for c, a in zip(coefficients, leading, strict=True)]
            split = sp.Add(*parts, _compact(rest))
            return split if nested(expr) else _rather(expr, split)
    return _compact(expr)


def _keep(coefficient: sp.Expr, a: sp.Expr) -> sp.Expr:
    """``coefficient * a``, a number not distributed over a sum (SymPy would)."""
    if (coefficient.is_Number and a.is_Add) or (a.is_Number and coefficient.is_Add):
        return sp.Mul(coefficient, a, evaluate=False)
    return coefficient * a


# -- nesting ---------------------------------------------------------------------------------------
def fraction_depth(expr: sp.Expr) -> int:
    """How many fractions are nested in the printed ``expr`` (0: none, 1: one level).

    Mirrors SymPy's printers: a product with factors of negative power or a non-integer
    rational coefficient is a fraction; exponents do not count (``r^{3/2}``).
    """
    if expr.is_Atom:
        return 1 if expr.is_Rational and not expr.is_Integer else 0
    if expr.is_Pow:
        base, exponent = expr.args
        inner = fraction_depth(base)
        return 1 + inner if exponent.is_negative else inner
    if expr.is_Mul:
        inner = 0
        fraction = False
        for f in expr.args:
            if f.is_Rational:
                fraction = fraction or not f.is_Integer
                continue
            if f.is_Pow and f.exp.is_negative:
                fraction = True
                inner = max(inner, fraction_depth(f.base))
            else:
                inner = max(inner, fraction_depth(f))
        return inner + 1 if fraction else inner
    return max((fraction_depth(a) for a in expr.args), default=0)


def _larger_than(expr: sp.Expr, limit: int) -> bool:
    """Whether ``expr`` has more than ``limit`` nodes (stops counting there: cheap)."""
    return any(n >= limit for n, _ in enumerate(sp.preorder_traversal(expr)))


def nested(expr: sp.Expr) -> bool:
    """Whether a fraction stands inside another in the printed ``expr``."""
    return fraction_depth(expr) > 1


# -- the candidates --------------------------------------------------------------------------------
def _compact(expr: sp.Expr) -> sp.Expr:
    expr = sp.sympify(expr)
    if expr.is_Atom:
        return expr
    if _larger_than(expr, NODE_BUDGET) or _angles(expr) > SEARCH_ANGLES:
        return _cleared(expr) if nested(expr) else expr
    expr = expr.replace(_inverse_sum, _primitive_power)
    ring = default_ring(expr)
    p = ring.poly(expr)
    if not p:
        return sp.S.Zero
    if (len(p) <= 2 or len({mode for _, mode in p}) <= 1) and not nested(expr):
        return expr  # one sine or cosine: the ring's layout is the form (a mass matrix entry)
    num, den = _split(ring, p)
    candidates: list[sp.Expr] = []
    n_expr = _smallest(_numerators(ring, num))
    # a number common to the chosen numerator's terms cancels against the denominator's
    content, primitive = n_expr.as_content_primitive()
    if content != 1 and content.is_Rational:
        dc, drest = den.as_coeff_Mul()
        ratio = content / dc
        n_expr = _keep(sp.Integer(ratio.p), primitive) if ratio.p != 1 else primitive
        den = sp.Integer(ratio.q) * drest
    candidates.append(_quotient(n_expr, den))
    best = _smallest(candidates)
    return best if nested(expr) else _rather(expr, best)


def _rather(own: sp.Expr, other: sp.Expr) -> sp.Expr:
    """The derivation's own form unless ``other`` is shorter by more than :data:`MARGIN`."""
    return other if ops(other) < ops(own) - MARGIN else own


def _inverse_sum(e: sp.Basic) -> bool:
    return bool(e.is_Pow and e.exp.is_negative and e.base.is_Add)


def _primitive_power(e: sp.Expr) -> sp.Expr:
    """(a/3 + b)^−k as 3^k (a + 3b)^−k: no fraction inside a denominator, and equal
    denominators written alike (expanded) so that they combine."""
    n, d = sp.fraction(sp.together(e.base, deep=False))
    c, primitive = sp.expand(n).as_content_primitive()
    return sp.Mul(c**e.exp, primitive**e.exp, d ** (-e.exp))


def _angles(expr: sp.Expr) -> int:
    """How many symbols stand inside sines and cosines."""
    found: set[sp.Basic] = set()
    for f in expr.atoms(sp.sin, sp.cos):
        found |= f.args[0].free_symbols
    return len(found)


def _cleared(expr: sp.Expr) -> sp.Expr:
    """``expr`` over one common denominator, nothing else tried (large expressions)."""
    together = sp.together(expr, deep=False)
    n, d = sp.fraction(together)
    return _quotient(sp.expand(n) if not n.is_Add else n, d)


def _quotient(n: sp.Expr, d: sp.Expr) -> sp.Expr:
    if d == 1:
        return n
    c, rest = d.as_coeff_Mul()
    if rest == 1 and n.is_Add:  # (a + b)/2 would be distributed by SymPy into a/2 + b/2
        return sp.Mul(1 / c, n, evaluate=False)
    return n / d


def _split(ring: Ring, p: Poly) -> tuple[Poly, sp.Expr]:
    """``p = num / den``: num with integer coefficients and no negative powers, den a product."""
    low: dict[int, int] = {}
    for mono, _ in p:
        for i, e in mono:
            if e < 0 and e < low.get(i, 0):
                low[i] = e
    denominators = [Fraction(c).denominator for c in p.values()]
    scale = lcm(*denominators) if denominators else 1
    num: Poly = {}
    for (mono, mode), c in p.items():
        d = dict(mono)
        for i, e in low.items():
            d[i] = d.get(i, 0) - e
        m = tuple(sorted((i, e) for i, e in d.items() if e))
        v = Fraction(c) * scale
        num[(m, mode)] = v.numerator  # whole: scale is the common denominator
    content = 0
    for w in num.values():
        content = gcd(content, int(w))
    common = gcd(content, scale)
    if common > 1:
        num = {k: int(v) // common for k, v in num.items()}
        scale //= common
    den_factors = [sp.Integer(scale)]
    for i, e in sorted(low.items()):
        base = ring.atoms[i]
        den_factors.append(_display_atom(base) ** (-e))
    return num, sp.Mul(*den_factors)


def _display_atom(base: sp.Expr) -> sp.Expr:
    if base.is_Add and not _larger_than(base, NODE_BUDGET):
        return _compact(base)
    return base


def _numerators(ring: Ring, num: Poly) -> list[sp.Expr]:
    """Candidate forms of a numerator (a polynomial with integer coefficients)."""
    terms = ring.choose(ring.terms(num))
    plain = ring.format(terms)
    out = [plain, ring.format(terms, pull_state=True)]
    if len(num) <= GROUP_TERMS:
        out.append(grouped(ring._flat(terms)))
        out.append(grouped(plain))
    if 2 <= len(num) <= FOLD_TERMS:
        out.extend(folded(ring, num))
    return [c for c in out if not nested(c)]


def _smallest(candidates: list[sp.Expr]) -> sp.Expr:
    best = candidates[0]
    best_ops = ops(best)
    for c in candidates[1:]:
        n = ops(c)
        if n < best_ops:
            best, best_ops = c, n
    return best


# -- common factors of groups of terms -------------------------------------------------------------
def _factor_map(term: sp.Expr) -> dict[sp.Expr, sp.Expr]:
    """Base -> exponent of the non-numeric factors of a product."""
    out: dict[sp.Expr, sp.Expr] = {}
    for f in sp.Mul.make_args(term):
        if f.is_Number:
            continue
        b, e = f.as_base_exp()
        if not (e.is_Integer and e > 0):
            b, e = f, sp.S.One
        out[b] = out.get(b, 0) + e
    return out


def grouped(expr: sp.Expr) -> sp.Expr:
    """A sum with common factors pulled out of groups of its terms.

    The factor shared by most terms (the longest among equals) is pulled out of those terms, and
    so on inside and among the others; each inner sum gets its number and sign pulled out too.
    Pulling a factor out of k terms saves k − 1 copies of it, so no comparison is needed.
    """
    if expr.is_Mul:
        return sp.Mul(*[grouped(f) for f in expr.args])
    if expr.is_Pow and expr.exp.is_Integer:
        return sp.Pow(grouped(expr.base), expr.exp)
    if not expr.is_Add or len(expr.args) > GROUP_TERMS:
        return expr
    items = []
    for t in expr.args:
        c, rest = t.as_coeff_Mul()
        items.append((c, _factor_map(rest)))
    return _group(items, {})


def _group(
    items: list[tuple[sp.Expr, dict[sp.Expr, sp.Expr]]], sizes: dict[sp.Expr, int]
) -> sp.Expr:
    if len(items) == 1:
        c, m = items[0]
        return c * sp.Mul(*[b**e for b, e in m.items()])
    counts: Counter[sp.Expr] = Counter()
    for _, m in items:
        counts.update(m.keys())
    best = None
    for b, n in counts.items():
        if n < 2:
            continue
        size = sizes.get(b)
        if size is None:
            size = sizes[b] = sum(1 for _ in sp.preorder_traversal(b))
        key = (n, size, sp.default_sort_key(b))
        if best is None or key > best[0]:
            best = (key, b)
    if best is None:
        return sp.Add(*[c * sp.Mul(*[b**e for b, e in m.items()]) for c, m in items])
    base = best[1]
    inside = [(c, m) for c, m in items if base in m]
    others = [(c, m) for c, m in items if base not in m]
    e = min(m[base] for _, m in inside)
    reduced = []
    for c, m in inside:
        m2 = dict(m)
        if m2[base] == e:
            del m2[base]
        else:
            m2[base] = m2[base] - e
        reduced.append((c, m2))
    # the inner sum's number and sign come out too: 2*m*(a - b), -(a + b)
    content = sp.gcd_list([c for c, _ in reduced]) if len(reduced) > 1 else reduced[0][0]
    if content == 0:
        content = sp.S.One
    if all(c.is_negative for c, _ in reduced):
        content = -abs(content)
    inner = _group([(c / content, m) for c, m in reduced], sizes)
    pulled = inner * base**e
    if content != 1:
        pulled = sp.Mul(content, pulled, evaluate=False) if pulled.is_Add else content * pulled
    if not others:
        return pulled
    return sp.Add(pulled, _group(others, sizes))


# -- products folded back from product-to-sum sums -------------------------------------------------
def _frequencies(num: Poly) -> list[tuple[tuple[int, int | Fraction], ...]]:
    return sorted({mode[1] for _, mode in num if mode != ONE}, key=str)


def _bases(ring: Ring, num: Poly) -> list[list[dict[int, int]]]:
    """Choices of base angles (unimodular integer combinations of the angle symbols)."""
    freqs = _frequencies(num)
    symbols = sorted({i for f in freqs for i, _ in f})
    if not symbols or len(symbols) > FOLD_ANGLES:
        return []
    if any(Fraction(x).denominator != 1 for f in freqs for _, x in f):
        return []
    singles = [{i: 1} for i in symbols]
    short = []
    for f in freqs:
        d = {i: int(x) for i, x in f}
        if len(d) == 2 and all(abs(x) == 1 for x in d.values()) and d not in short:
            short.append(d)
    pool = singles + short
    out: list[list[dict[int, int]]] = [singles]
    k = len(symbols)
    for combo in itertools.combinations(pool, k):
        if len(out) >= MAX_BASES:
            break
        if list(combo) == singles:
            continue
        matrix = sp.Matrix([[row.get(i, 0) for i in symbols] for row in combo])
        if abs(matrix.det()) == 1:
            out.append(list(combo))
    return out


def folded(ring: Ring, num: Poly) -> list[sp.Expr]:
    """``num`` written with sines and cosines of base angles, reduced and factored."""
    if not any(len(mode[1]) > 1 or any(x != 1 for _, x in mode[1]) for _, mode in num):
        return []  # only sines and cosines of single angles: nothing to fold
    freqs = _frequencies(num)
    symbols = sorted({i for f in freqs for i, _ in f})
    out: list[sp.Expr] = []
    for basis in _bases(ring, num):
        k = len(basis)
        matrix = sp.Matrix([[row.get(i, 0) for i in symbols] for row in basis])
        inverse = matrix.inv()  # symbol r = sum_j inverse[r, j] * u_j
        column = {s: [int(inverse[r, j]) for j in range(k)] for r, s in enumerate(symbols)}
        body = _expand_angles(num, column, k)
        sines = [ring._trig_expr(((SIN, _freq_of(row, symbols), 1),)) for row in basis]
        cosines = [ring._trig_expr(((COS, _freq_of(row, symbols), 1),)) for row in basis]
        choices = [(0,) * k, (1,) * k]  # every cosine of degree <= 1, or every sine
        choices += [tuple(int(i == j) for i in range(k)) for j in range(k) if k > 1]
        reductions = sorted((_reduce(body, choice) for choice in choices), key=len)
        for reduced in reductions[:2]:  # the two with fewest terms
            flat = _fold_expr(ring, reduced, sines, cosines)
            out.append(grouped(flat))
            out.append(grouped(collected(ring, flat)))
    return out


FoldKey = tuple[tuple[tuple[int, int], ...], tuple[tuple[int, int], ...]]


def _freq_of(row: dict[int, int], symbols: list[int]) -> tuple[tuple[int, int], ...]:
    return tuple((i, row[i]) for i in symbols if row.get(i))


def _expand_angles(num: Poly, column: dict[int, list[int]], k: int) -> dict[FoldKey, Fraction]:
    """``num`` as a polynomial in sin u_j, cos u_j.

    cos(n·u) + i sin(n·u) = Π (cos u_j + i sin u_j)^n_j, expanded with Gaussian integers.
    """
    out: dict[FoldKey, Fraction] = {}
    for (mono, mode), c in num.items():
        if mode == ONE:
            _put(out, (mono, ((0, 0),) * k), Fraction(c))
            continue
        kind, f = mode
        n = [0] * k
        for i, x in f:
            for j in range(k):
                n[j] += int(x) * column[i][j]
        # a polynomial in (sin, cos) exponents with Gaussian-integer coefficients
        z: dict[tuple[tuple[int, int], ...], complex] = {((0, 0),) * k: 1}
        for j in range(k):
            sign = 1 if n[j] >= 0 else -1
            for _ in range(abs(n[j])):
                nz: dict[tuple[tuple[int, int], ...], complex] = {}
                for key, v in z.items():
                    sc = list(key)
                    s0, c0 = sc[j]
                    sc[j] = (s0, c0 + 1)
                    k1 = tuple(sc)
                    nz[k1] = nz.get(k1, 0) + v
                    sc[j] = (s0 + 1, c0)
                    k2 = tuple(sc)
                    nz[k2] = nz.get(k2, 0) + v * 1j * sign
                z = nz
        for key, v in z.items():
            part = v.real if kind == COS else v.imag
            if part:
                _put(out, (mono, key), Fraction(c) * round(part))
    return out


def _put(out: dict[FoldKey, Fraction], key: FoldKey, v: Fraction) -> None:
    total = out.get(key, Fraction(0)) + v
    if total:
        out[key] = total
    else:
        out.pop(key, None)


def _reduce(body: dict[FoldKey, Fraction], choice: tuple[int, ...]) -> dict[FoldKey, Fraction]:
    """sin² + cos² = 1: per base angle j, cosines (choice 0) or sines (1) of degree ≤ 1."""
    out: dict[FoldKey, Fraction] = {}
    for (mono, sc), c in body.items():
        expansions: list[tuple[tuple[tuple[int, int], ...], Fraction]] = [((), Fraction(c))]
        for j, (s0, c0) in enumerate(sc):
            high = c0 if choice[j] == 0 else s0
            low = s0 if choice[j] == 0 else c0
            half, rest = divmod(high, 2)
            # x^(2·half) = (1 − y²)^half
            pieces = []
            for r in range(half + 1):
                coeff = sp.binomial(half, r) * (-1) ** r
                y = low + 2 * r
                pieces.append(((y, rest) if choice[j] == 0 else (rest, y), int(coeff)))
            expansions = [((*e, p), v * w) for e, v in expansions for p, w in pieces]
        for e, v in expansions:
            _put(out, (mono, e), v)
    return out


def _fold_expr(
    ring: Ring,
    body: dict[FoldKey, Fraction],
    sines: list[sp.Expr],
    cosines: list[sp.Expr],
) -> sp.Expr:
    parts = []
    for (mono, sc), c in body.items():
        factors = [sp.Rational(c.numerator, c.denominator), ring._mono_expr(mono)]
        for j, (a, b) in enumerate(sc):
            if a:
                factors.append(sines[j] ** a)
            if b:
                factors.append(cosines[j] ** b)
        parts.append(sp.Mul(*factors))
    return sp.Add(*parts)


def collected(ring: Ring, expr: sp.Expr) -> sp.Expr:
    """Terms collected on their state part, each coefficient (a parameter polynomial) factored."""
    if not expr.is_Add:
        return expr
    groups: dict[sp.Expr, list[sp.Expr]] = {}
    for t in expr.args:
        state: list[sp.Expr] = []
        params: list[sp.Expr] = []
        for f in sp.Mul.make_args(t):
            (state if f.free_symbols & ring.state else params).append(f)
        groups.setdefault(sp.Mul(*state), []).append(sp.Mul(*params))
    parts = []
    for state, params in groups.items():
        poly = sp.Add(*params)
        if 1 < len(params) <= FACTOR_TERMS:
            got = _FACTORED.get(poly)
            if got is None:
                got = sp.factor(poly)
                if len(_FACTORED) < _CACHE_SIZE:
                    _FACTORED[poly] = got
            poly = got
        parts.append(_keep(poly, state))
    return sp.Add(*parts)
