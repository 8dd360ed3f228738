"""Trigonometric polynomials: the fast, canonical algebra under M, F and their determinants.

The entries of M and F, the Lagrangian and the determinants of Cramer's rule are, for almost
every system a textbook poses, sums of terms

    c · a₁^e₁ ⋯ aₖ^eₖ · cos(f·θ)   or   c · a₁^e₁ ⋯ aₖ^eₖ · sin(f·θ),

with c rational, atoms aᵢ (symbols, or any other expression such as ``sqrt(x**2 + y**2)``) to
integer (possibly negative) powers, and f·θ a linear combination of symbols with rational
coefficients. Products of sines and cosines are turned into sums at once (``cos a cos b =
(cos(a − b) + cos(a + b))/2``, …), so every such expression has exactly one representation: like
terms cancel, ``sin² + cos² = 1`` holds without being looked for, and zero is recognized.
Differentiation is exact and term by term; an opaque atom is differentiated once by SymPy.

:class:`Ring` owns the table of atoms for one derivation and converts from SymPy
(:meth:`Ring.poly`) and back (:meth:`Ring.expr`, in a readable form: parameters pulled out,
terms collected on the state, double angles rewritten as squares where that is shorter).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from fractions import Fraction
from math import gcd

import sympy as sp

from . import limits

Coeff = int | Fraction
Mono = tuple[tuple[int, int], ...]  # (atom id, nonzero exponent), sorted by id
Freq = tuple[tuple[int, Coeff], ...]  # (symbol id, nonzero multiplier), first one positive
Mode = tuple[int, Freq]  # (0, f): cos(f·θ); (1, f): sin(f·θ); (0, ()) is the constant 1
Key = tuple[Mono, Mode]
Poly = dict[Key, Coeff]

COS, SIN = 0, 1
#: A parameter polynomial is offered to ``sympy.factor`` only up to these sizes.
FACTOR_TERMS = 8
FACTOR_VARIABLES = 4
#: ... and degree: ``factor(m**100 + m**50*k**50 + k**100)`` takes minutes.
FACTOR_DEGREE = 12
#: The argument of an opaque atom (``sqrt(...)``, ``exp(...)``) is laid out by comparing
#: candidate forms only up to this many terms.
CANONICAL_TERMS = 120
ONE: Mode = (COS, ())
UNIT: Mono = ()


class Unsupported(Exception):
    """An expression the ring cannot represent (never raised for SymPy input; kept for safety)."""


def _norm(c: Coeff) -> Coeff:
    if isinstance(c, Fraction) and c.denominator == 1:
        return c.numerator
    return c


def add_into(target: Poly, p: Mapping[Key, Coeff], factor: Coeff = 1) -> None:
    """``target += factor * p`` in place."""
    for k, c in p.items():
        v = target.get(k, 0) + c * factor
        if v:
            target[k] = _norm(v)
        else:
            target.pop(k, None)


def add(*ps: Mapping[Key, Coeff]) -> Poly:
    """The sum of ``ps``."""
    out: Poly = {}
    for p in ps:
        add_into(out, p)
    return out


def scale(p: Mapping[Key, Coeff], factor: Coeff) -> Poly:
    """``factor * p``."""
    if not factor:
        return {}
    return {k: _norm(c * factor) for k, c in p.items()}


def constant(c: Coeff) -> Poly:
    return {(UNIT, ONE): c} if c else {}


def _merge_mono(a: Mono, b: Mono) -> Mono:
    if not a:
        return b
    if not b:
        return a
    d = dict(a)
    for i, e in b:
        v = d.get(i, 0) + e
        if v:
            d[i] = v
        else:
            del d[i]
    return tuple(sorted(d.items()))


def _freq_combine(a: Freq, b: Freq, sign: int) -> tuple[Freq, int]:
    """a + sign·b, normalized so its first multiplier is positive; and the sign flip (±1)."""
    d: dict[int, Coeff] = dict(a)
    for i, x in b:
        v = d.get(i, 0) + sign * x
        if v:
            d[i] = _norm(v)
        else:
            del d[i]
    items = tuple(sorted(d.items()))
    if items and items[0][1] < 0:
        return tuple((i, -x) for i, x in items), -1
    return items, 1


_HALF = Fraction(1, 2)
#: Extra term products charged for a product of two sines or cosines (see :func:`mul`).
TRIG_COST = 9
MODE_CACHE_SIZE = 200_000
_MODE_CACHE: dict[tuple[Mode, Mode], tuple[tuple[Mode, Coeff], ...]] = {}


def _mode_mul(a: Mode, b: Mode) -> tuple[tuple[Mode, Coeff], ...]:
    """The product of two modes as a sum of modes (product-to-sum formulas)."""
    if a == ONE:
        return ((b, 1),)
    if b == ONE:
        return ((a, 1),)
    cached = _MODE_CACHE.get((a, b))
    if cached is not None:
        return cached
    (ka, fa), (kb, fb) = a, b
    diff, sd = _freq_combine(fa, fb, -1)
    summ, ss = _freq_combine(fa, fb, 1)
    # (kind of result, freq, sign flip from normalizing, coefficient)
    if ka == COS and kb == COS:
        parts = [(COS, diff, 1, _HALF), (COS, summ, 1, _HALF)]
    elif ka == SIN and kb == SIN:
        parts = [(COS, diff, 1, _HALF), (COS, summ, 1, -_HALF)]
    elif ka == SIN:  # sin a cos b
        parts = [(SIN, summ, ss, _HALF), (SIN, diff, sd, _HALF)]
    else:  # cos a sin b
        parts = [(SIN, summ, ss, _HALF), (SIN, diff, sd, -_HALF)]
    out: dict[Mode, Coeff] = {}
    for kind, f, flip, c in parts:
        if not f:
            if kind == SIN:
                continue
            mode = ONE
        else:
            mode = (kind, f)
            if kind == SIN:
                c = c * flip
        v = out.get(mode, 0) + c
        if v:
            out[mode] = v
        else:
            out.pop(mode, None)
    result = tuple((m, _norm(c)) for m, c in out.items())
    if len(_MODE_CACHE) > MODE_CACHE_SIZE:  # many angles to high powers: bound the memory
        _MODE_CACHE.clear()
    _MODE_CACHE[(a, b)] = result
    return result


_DOUBLED: dict[tuple[Mode, Mode], tuple[tuple[Mode, int], ...]] = {}


def _mode_mul_doubled(a: Mode, b: Mode) -> tuple[tuple[Mode, int], ...]:
    """:func:`_mode_mul` with coefficients doubled (integers: ±1 for each half, 2 for a 1)."""
    got = _DOUBLED.get((a, b))
    if got is None:
        got = tuple((m, int(2 * c)) for m, c in _mode_mul(a, b))
        if len(_DOUBLED) > MODE_CACHE_SIZE:
            _DOUBLED.clear()
        _DOUBLED[(a, b)] = got
    return got


def _half(c: Coeff) -> Coeff:
    if isinstance(c, int):
        return c >> 1 if not c & 1 else Fraction(c, 2)
    return _norm(c / 2)


def mul(p: Mapping[Key, Coeff], q: Mapping[Key, Coeff]) -> Poly:
    """The product of two polynomials."""
    if len(p) > len(q):
        p, q = q, p
    # the size budget, charged before the work: a product of two sines or cosines costs about
    # ten times a product of monomials (two terms, rational halves, a new pair of angles)
    trig_p = sum(1 for _, mode in p if mode != ONE)
    trig_q = sum(1 for _, mode in q if mode != ONE) if trig_p else 0
    limits.charge(len(p) * len(q) + TRIG_COST * trig_p * trig_q)
    out: Poly = {}
    get = out.get
    for (ma, ka), ca in p.items():
        if len(out) > limits.MAX_TERMS:
            limits.check_terms(len(out))
        for (mb, kb), cb in q.items():
            mono = _merge_mono(ma, mb)
            c = ca * cb
            # coefficients are accumulated doubled, so that the halves of the product-to-sum
            # formulas stay integers (exact rationals are several times slower)
            for mode, f in _mode_mul_doubled(ka, kb):
                key = (mono, mode)
                v = get(key, 0) + c * f
                if v:
                    out[key] = v
                else:
                    out.pop(key, None)
    limits.check_terms(len(out))
    return {k: _half(c) for k, c in out.items()}


def power(p: Poly, n: int) -> Poly:
    """``p**n`` for a nonnegative integer ``n``."""
    result = constant(1)
    base = p
    while n:
        if n & 1:
            result = mul(result, base)
        n >>= 1
        if n:
            base = mul(base, base)
    return result


def size(p: Mapping[Key, Coeff]) -> int:
    """Number of terms."""
    return len(p)


class Ring:
    """Atoms of one derivation, and conversion between SymPy expressions and polynomials.

    ``state`` symbols (coordinates, velocities, accelerations, time, multipliers) are the
    variables; every other atom is a constant (a parameter) and may be pulled out of a sum.
    """

    def __init__(self, state: Iterable[sp.Symbol] = (), angles: Sequence[sp.Symbol] = ()):
        self.atoms: list[sp.Expr] = []
        self.index: dict[sp.Expr, int] = {}
        self.state = frozenset(state)
        self._constant: list[bool] = []
        self._memo: dict[sp.Expr, Poly] = {}
        self._datom: dict[tuple[int, int], Poly] = {}
        self._cosine_of: dict[int, int] = {}  # opaque cos(X) atom -> sin(X) atom
        self._factored: dict[tuple[tuple[Coeff, Mono], ...], sp.Expr] = {}
        self._expr_cache: dict[object, sp.Expr] = {}
        self._atom_nodes: list[int] = []
        #: expression -> what it is ("definition 'b'"), named when its expansion is too large
        self.labels: dict[sp.Expr, str] = {}
        for a in angles:  # coordinates first: their order fixes the sign of sin(θ1 − θ2)
            self.atom(a)

    # -- atoms ---------------------------------------------------------------------------------
    def atom(self, expr: sp.Expr) -> int:
        """The id of atom ``expr`` (registered on first use)."""
        i = self.index.get(expr)
        if i is None:
            i = len(self.atoms)
            self.atoms.append(expr)
            self.index[expr] = i
            self._constant.append(not (expr.free_symbols & self.state))
            self._atom_nodes.append(limits.tree_size(expr))
        return i

    def mul(self, p: Mapping[Key, Coeff], q: Mapping[Key, Coeff]) -> Poly:
        """The product, with cos(X)² = 1 − sin(X)² for an argument X that is not an angle."""
        out = mul(p, q)
        if self._cosine_of:
            out = self._pythagoras(out)
        return out

    def power(self, p: Poly, n: int) -> Poly:
        """``p**n`` for a nonnegative integer ``n``."""
        result = constant(1)
        base = p
        while n:
            if n & 1:
                result = self.mul(result, base)
            n >>= 1
            if n:
                base = self.mul(base, base)
        return result

    def _pythagoras(self, p: Poly) -> Poly:
        cos = self._cosine_of
        if not any(i in cos and e >= 2 for (mono, _) in p for i, e in mono):
            return p
        out: Poly = {}
        for (mono, mode), c in p.items():
            hit = next(((i, e) for i, e in mono if i in cos and e >= 2), None)
            if hit is None:
                add_into(out, {(mono, mode): c})
                continue
            i, e = hit
            rest = tuple((j, x) for j, x in mono if j != i)
            if e % 2:
                rest = _merge_mono(rest, ((i, 1),))
            square: Poly = {(UNIT, ONE): 1, (((cos[i], 2),), ONE): -1}  # 1 - sin(X)**2
            add_into(out, self._pythagoras(mul({(rest, mode): c}, power(square, e // 2))))
        return out

    def depends_on(self, p: Mapping[Key, Coeff]) -> set[sp.Expr]:
        """The symbols ``p`` depends on (a derivative by any other is zero)."""
        ids: set[int] = set()
        for mono, (_, freq) in p:
            ids.update(i for i, _ in mono)
            ids.update(i for i, _ in freq)
        out: set[sp.Expr] = set()
        for i in ids:
            out |= self.atoms[i].free_symbols
        return out

    def symbol(self, s: sp.Symbol) -> Poly:
        return {(((self.atom(s), 1),), ONE): 1}

    def is_constant(self, i: int) -> bool:
        return self._constant[i]

    # -- SymPy -> polynomial -------------------------------------------------------------------
    def poly(self, expr: sp.Expr) -> Poly:
        """The polynomial of a SymPy expression."""
        expr = sp.sympify(expr)
        got = self._memo.get(expr)
        if got is not None:
            return got
        label = self.labels.get(expr)
        if label is None:
            result = self._convert(expr)
        else:
            with limits.subject(label):
                result = self._convert(expr)
        if len(self._memo) < 20_000:
            self._memo[expr] = result
        return result

    def _convert(self, e: sp.Expr) -> Poly:
        if e.is_Rational:
            return constant(Fraction(int(e.p), int(e.q)) if e.q != 1 else int(e.p))
        if e.is_Symbol:
            return self.symbol(e)
        if e.is_Add:
            out: Poly = {}
            for a in e.args:
                add_into(out, self.poly(a))
            return out
        if e.is_Mul:
            result = constant(1)
            for a in e.args:
                result = self.mul(result, self.poly(a))
            return result
        if e.is_Pow:
            base, exponent = e.args
            if exponent.is_Integer:
                n = int(exponent)
                pb = self.poly(base)
                if n >= 0:
                    return self.power(pb, n)
                return self._inverse_power(pb, -n)
            if exponent.is_Rational:
                root = self.atom(self._canonical_pow(base, sp.Rational(1, int(exponent.q))))
                return {(((root, int(exponent.p)),), ONE): 1}
            return {(((self.atom(self._canonical_pow(base, exponent)), 1),), ONE): 1}
        if isinstance(e, sp.sin | sp.cos):
            arg = self._canonical(self.poly(e.args[0]))
            freq = self._freq(arg)
            if freq is None:
                value = type(e)(arg)
                if not isinstance(value, sp.sin | sp.cos):  # sin(-x) is -sin(x), cos(pi/2) = 0
                    return self.poly(value)
                x = value.args[0]
                sine, cosine = self.atom(sp.sin(x)), self.atom(sp.cos(x))
                if cosine not in self._cosine_of:
                    self._cosine_of[cosine] = sine
                    self._memo.clear()  # earlier products may hold unreduced squares
                return {(((sine if isinstance(value, sp.sin) else cosine, 1),), ONE): 1}
            f, flip = _freq_combine(freq, (), 1)
            if not f:
                return constant(0 if isinstance(e, sp.sin) else 1)
            if isinstance(e, sp.cos):
                return {(UNIT, (COS, f)): 1}
            return {(UNIT, (SIN, f)): flip}
        if e.args and isinstance(e, sp.Function):
            canon = e.func(*[self._canonical(self.poly(a)) for a in e.args])
            if canon != e:
                return self.poly(canon)
        return {(((self.atom(e), 1),), ONE): 1}

    def _canonical_pow(self, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        return sp.Pow(self._canonical(self.poly(base)), exponent)

    def _canonical(self, p: Poly) -> sp.Expr:
        """The canonical SymPy form of an atom's argument (no layouts compared when large)."""
        return self.expr(p) if len(p) <= CANONICAL_TERMS else self.layout(p)

    def nodes(self, p: Mapping[Key, Coeff]) -> int:
        """About how many tree nodes ``p`` has as a SymPy expression (its printed size)."""
        atom_nodes = self._atom_nodes
        total = 1
        for (mono, mode), c in p.items():
            # a long number prints like a node per ten digits
            digits = (
                c.bit_length()
                if isinstance(c, int)
                else c.numerator.bit_length() + c.denominator.bit_length()
            )
            total += 2 + len(mode[1]) + digits // 32
            for i, _ in mono:
                total += 1 + atom_nodes[i]
        return total

    def _inverse_power(self, pb: Poly, n: int) -> Poly:
        if not pb:
            raise ZeroDivisionError("division by zero")
        if len(pb) == 1:
            ((mono, mode), c) = next(iter(pb.items()))
            if mode == ONE:
                return {(tuple((i, -e * n) for i, e in mono), ONE): _norm(Fraction(1, 1) / c**n)}
        base = self.expr(pb)
        i = self.atom(base)
        return {(((i, -n),), ONE): 1}

    def _freq(self, arg: sp.Expr) -> Freq | None:
        """``arg`` as a linear combination of symbols with rational multipliers, else None."""
        terms = sp.Add.make_args(arg)
        out: dict[int, Coeff] = {}
        for t in terms:
            c, rest = t.as_coeff_Mul()
            if not (c.is_Rational and rest.is_Symbol):
                return None
            i = self.atom(rest)
            out[i] = _norm(out.get(i, 0) + (Fraction(int(c.p), int(c.q)) if c.q != 1 else int(c.p)))
        return tuple(sorted((i, x) for i, x in out.items() if x))

    # -- calculus ------------------------------------------------------------------------------
    def diff(self, p: Poly, s: sp.Symbol) -> Poly:
        """∂p/∂s, exactly."""
        limits.charge(len(p))
        si = self.index.get(s)
        out: Poly = {}
        for (mono, mode), c in p.items():
            kind, f = mode
            if f and si is not None:
                x = dict(f).get(si)
                if x:
                    new = (COS, f) if kind == SIN else (SIN, f)
                    factor = x if kind == SIN else -x
                    add_into(out, {(mono, new): _norm(c * factor)})
            for j, (i, e) in enumerate(mono):
                da = self._atom_derivative(i, s)
                if not da:
                    continue
                rest = mono[:j] + mono[j + 1 :]
                lowered = _merge_mono(rest, ((i, e - 1),) if e != 1 else ())
                add_into(out, self.mul({(lowered, mode): c * e}, da))
        return out

    def _atom_derivative(self, i: int, s: sp.Symbol) -> Poly:
        key = (i, self.atom(s))
        got = self._datom.get(key)
        if got is None:
            a = self.atoms[i]
            if a == s:
                got = constant(1)
            elif s not in a.free_symbols:
                got = {}
            else:
                derivative = sp.diff(a, s)
                limits.charge_sympy(limits.tree_size(derivative, limits.MAX_SYMPY_NODES))
                got = self.poly(derivative)
            self._datom[key] = got
        return got

    # -- polynomial -> SymPy -------------------------------------------------------------------
    def expr(
        self, p: Mapping[Key, Coeff], *, readable: bool = True, pull_state: bool = False
    ) -> sp.Expr:
        """A SymPy expression equal to ``p``; ``readable`` chooses among short layouts.

        ``pull_state`` also pulls common powers of coordinates and velocities and a common
        sine or cosine out of the sum (right for a quotient, not for an energy).
        """
        if not p:
            return sp.S.Zero
        terms = self.terms(p)
        if not readable:
            return self._flat(terms)
        return self.format(self.choose(terms), pull_state=pull_state)

    def layout(self, p: Mapping[Key, Coeff]) -> sp.Expr:
        """``p`` in the first readable layout only (no candidates compared: for large ``p``)."""
        if not p:
            return sp.S.Zero
        return self.format(self.terms(p))

    def terms(self, p: Mapping[Key, Coeff]) -> list[Term]:
        """The terms of ``p`` as (coefficient, monomial, trigonometric factor)."""
        return [(c, mono, _trig(mode)) for (mono, mode), c in p.items()]

    def choose(self, terms: list[Term]) -> list[Term]:
        """The terms with double angles rewritten as squares where that is not longer."""
        rewritten = self._squares(terms)
        return terms if rewritten is None else rewritten

    def _trig_expr(self, trig: Trig) -> sp.Expr:
        got = self._expr_cache.get(trig)
        if got is None:
            factors = []
            for kind, f, n in trig:
                arg = sp.Add(*[_rational(x) * self.atoms[i] for i, x in f])
                sign = 1
                if arg.could_extract_minus_sign():  # what sin/cos would do, done once here
                    arg, sign = -arg, (-1 if kind == SIN else 1)
                # a linear combination of symbols: evaluating sin/cos would find nothing more
                func = sp.cos(arg, evaluate=False) if kind == COS else sp.sin(arg, evaluate=False)
                factors.append((sign * func) ** n)
            got = self._expr_cache[trig] = sp.Mul(*factors)
        return got

    def _mono_expr(self, mono: Mono) -> sp.Expr:
        got = self._expr_cache.get(mono)
        if got is None:
            got = self._expr_cache[mono] = sp.Mul(*[self.atoms[i] ** e for i, e in mono])
        return got

    def _flat(self, terms: Sequence[Term]) -> sp.Expr:
        return sp.Add(
            *[
                _rational(c) * self._mono_expr(mono) * self._trig_expr(trig)
                for c, mono, trig in terms
            ]
        )

    def format(self, terms: Sequence[Term], pull_state: bool = False) -> sp.Expr:
        """Constants and denominators pulled out; terms collected on the state.

        The state part of a term is its trigonometric factor times its powers of state atoms;
        terms with the same state part share one coefficient (a polynomial in the parameters),
        and state parts with the same coefficient (up to sign) are summed under it.
        """
        if not terms:
            return sp.S.Zero
        if len(terms) == 1:
            return self._flat(terms)
        content_c, content_m = self._content(terms, pull_state)
        common_trig: Trig = ()
        if pull_state and terms[0][2] and all(t[2] == terms[0][2] for t in terms):
            common_trig = terms[0][2]
        groups: dict[tuple[Mono, Trig], list[tuple[Coeff, Mono]]] = defaultdict(list)
        for c, mono, trig in terms:
            c = _exact_div(c, content_c)
            rest = _divide_mono(mono, content_m)
            state = tuple((i, e) for i, e in rest if not self._constant[i])
            params = tuple((i, e) for i, e in rest if self._constant[i])
            groups[(state, () if common_trig else trig)].append((_norm(c), params))
        # the coefficient polynomial of each state part, made primitive (content and sign out)
        buckets: dict[tuple[tuple[Coeff, Mono], ...], list[tuple[Coeff, Mono, Mono, Trig]]]
        buckets = defaultdict(list)
        for (state, trig), coeffs in groups.items():
            cc, cm = _content_of(coeffs)
            prim = tuple(
                sorted(
                    ((_exact_div(c, cc), _divide_mono(m, cm)) for c, m in coeffs), key=_coeff_key
                )
            )
            if prim[0][0] < 0:
                prim = tuple((-c, m) for c, m in prim)
                cc = -cc
            buckets[prim].append((_norm(cc), cm, state, trig))
        parts = []
        for prim, members in buckets.items():
            poly_expr = self._parameter_polynomial(prim)
            if poly_expr.could_extract_minus_sign():  # g*x*(m_1 - m_2), not -g*x*(-m_1 + m_2)
                poly_expr = self._parameter_polynomial(tuple((-c, m) for c, m in prim))
                members = [(-cc, cm, state, trig) for cc, cm, state, trig in members]
            inner = sp.Add(
                *[
                    _rational(cc) * self._mono_expr(_merge_mono(cm, state)) * self._trig_expr(trig)
                    for cc, cm, state, trig in members
                ]
            )
            parts.append(poly_expr * inner)
        body = sp.Add(*parts)
        return (
            _rational(content_c) * self._mono_expr(content_m) * self._trig_expr(common_trig) * body
        )

    def _parameter_polynomial(self, prim: tuple[tuple[Coeff, Mono], ...]) -> sp.Expr:
        """A polynomial in the parameters; factored when it is small, nonlinear and factors."""
        got = self._factored.get(prim)
        if got is not None:
            return got
        flat = sp.Add(*[_rational(c) * self._mono_expr(m) for c, m in prim])
        result = flat
        variables = {i for _, m in prim for i, _ in m}
        if (
            3 <= len(prim) <= FACTOR_TERMS
            and len(variables) <= FACTOR_VARIABLES
            and all(e > 0 for _, m in prim for _, e in m)
            and all(sum(e for _, e in m) <= FACTOR_DEGREE for _, m in prim)
            and any(sum(e for _, e in m) >= 2 for _, m in prim)
        ):
            factored = sp.factor(flat)
            if factored != flat and _ops(factored) < _ops(flat):
                result = factored
        self._factored[prim] = result
        return result

    def _content(self, terms: Sequence[Term], pull_state: bool = False) -> tuple[Coeff, Mono]:
        """Common rational factor (negative if every term is) and common monomial factor.

        Only constants (parameters) and denominators of state atoms are pulled out, unless
        ``pull_state``: ``l*(k*l/2 - g*m*cos(theta))`` reads worse than its expansion.
        """
        c, m = _content_of([(c, mono) for c, mono, _ in terms])
        if pull_state:
            return c, m
        kept = tuple((i, e) for i, e in m if self._constant[i] or e < 0)
        return c, kept

    def _squares(self, terms: Sequence[Term]) -> list[Term] | None:
        """Double angles back as squares: cos 2u = 1 − 2 sin²u, sin 2u = 2 sin u cos u.

        Each half-angle u is rewritten in whichever way is shortest (a square wins a tie:
        ``m1 + m2*sin(θ1 − θ2)**2``, not ``2*m1 + m2 - m2*cos(2*θ1 - 2*θ2)``); None if none
        applies.
        """
        halves: set[Freq] = set()
        for _, _, trig in terms:
            if len(trig) == 1:
                _, f, n = trig[0]
                if n == 1 and all(x.denominator == 1 and x.numerator % 2 == 0 for _, x in f):
                    halves.add(tuple((i, x.numerator // 2) for i, x in f))
        if not halves:
            return None
        current = list(terms)
        best_ops = _ops(self.format(current))
        changed = False
        for u in sorted(halves):
            double = tuple((i, x * 2) for i, x in u)
            for group in (("sin2", "cos2"), ("sincos",)):  # cos 2u one way, sin 2u the other
                base = current
                for option in group:
                    candidate = _rewrite(base, double, u, option)
                    if candidate is None:
                        continue
                    n = _ops(self.format(candidate)) if candidate else 0
                    if n <= best_ops:
                        current, best_ops, changed = candidate, n, True
        return current if changed else None


Trig = tuple[tuple[int, Freq, int], ...]  # product of cos/sin(f)**n
Term = tuple[Coeff, Mono, Trig]

# cos 2u -> 1 - 2 sin²u | 2 cos²u - 1 ; sin 2u -> 2 sin u cos u
_OPTIONS = ("sin2", "cos2", "sincos")


def _rewrite(terms: Sequence[Term], double: Freq, u: Freq, option: str) -> list[Term] | None:
    out: dict[tuple[Mono, Trig], Coeff] = {}
    hit = False

    def put(c: Coeff, mono: Mono, trig: Trig) -> None:
        v = out.get((mono, trig), 0) + c
        if v:
            out[(mono, trig)] = v
        else:
            out.pop((mono, trig), None)

    for c, mono, trig in terms:
        if len(trig) == 1 and trig[0][1] == double and trig[0][2] == 1:
            kind = trig[0][0]
            if kind == COS and option == "sin2":
                put(c, mono, ())
                put(-2 * c, mono, ((SIN, u, 2),))
                hit = True
                continue
            if kind == COS and option == "cos2":
                put(-c, mono, ())
                put(2 * c, mono, ((COS, u, 2),))
                hit = True
                continue
            if kind == SIN and option == "sincos":
                put(2 * c, mono, ((COS, u, 1), (SIN, u, 1)))
                hit = True
                continue
        put(c, mono, trig)
    if not hit:
        return None
    return [(_norm(c), mono, trig) for (mono, trig), c in out.items()]


def _trig(mode: Mode) -> Trig:
    return () if mode == ONE else ((mode[0], mode[1], 1),)


def _exact_div(a: Coeff, b: Coeff) -> Coeff:
    if isinstance(a, int) and isinstance(b, int) and a % b == 0:
        return a // b
    return _norm(Fraction(a) / b)


def _rational(c: Coeff) -> sp.Expr:
    if isinstance(c, Fraction):
        return sp.Rational(c.numerator, c.denominator)
    return sp.Integer(c)


def _divide_mono(a: Mono, b: Mono) -> Mono:
    return _merge_mono(a, tuple((i, -e) for i, e in b))


def _coeff_key(cm: tuple[Coeff, Mono]) -> tuple[Mono, Coeff]:
    return (cm[1], cm[0])


def _content_of(pairs: Sequence[tuple[Coeff, Mono]]) -> tuple[Coeff, Mono]:
    """Rational gcd (signed: negative if all are) and monomial gcd (min exponents) of terms."""
    num = 0
    den = 1
    for c, _ in pairs:
        if isinstance(c, int):
            num = gcd(num, c)
        else:
            num = gcd(num, c.numerator)
            den = den * c.denominator // gcd(den, c.denominator)
    rational: Coeff = _norm(Fraction(num, den)) if num else 1
    if all(c < 0 for c, _ in pairs):
        rational = -rational
    total = len(pairs)
    low: dict[int, int] = {}
    high: dict[int, int] = {}
    count: dict[int, int] = {}
    for _, m in pairs:
        for i, e in m:
            count[i] = count.get(i, 0) + 1
            if e < low.get(i, e + 1):
                low[i] = e
            if e > high.get(i, e - 1):
                high[i] = e
    common = {}
    for i, n in count.items():
        if n == total:  # in every term: a common factor if all exponents share a sign
            if low[i] > 0:
                common[i] = low[i]
            elif high[i] < 0:
                common[i] = high[i]
    return rational, tuple(sorted((i, e) for i, e in common.items() if e))


def _ops(e: sp.Expr) -> int:
    return int(sp.count_ops(e))


def monomial_gcd(polys: Sequence[Poly]) -> Mono:
    """The monomial whose division leaves every term of ``polys`` with exponents ≥ 0, sharing none.

    Exponent by exponent the minimum over all terms (missing atoms count as exponent 0): dividing
    numerator and denominator by it cancels common monomials and clears denominators at once.
    """
    monos = [mono for p in polys for (mono, _) in p]
    if not monos:
        return UNIT
    ids = {i for m in monos for i, _ in m}
    out = []
    for i in sorted(ids):
        e = min(dict(m).get(i, 0) for m in monos)
        if e:
            out.append((i, e))
    return tuple(out)


def term_content(terms: Sequence[Term]) -> tuple[Coeff, Mono]:
    """Positive rational gcd and common monomial (shared sign of exponent) of ``terms``."""
    c, m = _content_of([(c, mono) for c, mono, _ in terms])
    return (-c if c < 0 else c), m


def exact_div(a: Coeff, b: Coeff) -> Coeff:
    """``a / b`` for rational coefficients, an ``int`` where it is whole."""
    return _exact_div(a, b)


def merge_mono(a: Mono, b: Mono) -> Mono:
    """The product of two monomials."""
    return _merge_mono(a, b)


def divide_monomial(p: Poly, mono: Mono, c: Coeff = 1) -> Poly:
    """``p / (c · mono)``."""
    inv = tuple((i, -e) for i, e in mono)
    return {(_merge_mono(m, inv), mode): _norm(Fraction(v) / c) for (m, mode), v in p.items()}
