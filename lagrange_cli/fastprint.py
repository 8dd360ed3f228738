"""``sympy.sstr(expr, order=None)``, byte for byte, in a fraction of the time (Euler's number
excepted: it is printed ``exp(1)``, since ``E`` is a name a file may use).

SymPy's string printer orders the terms of every sum with ``Expr.as_ordered_terms``, which
decomposes each term (``Expr.as_terms``) and converts every numerical coefficient to a Python
complex through ``evalf``: most of the time of printing a large mass matrix. :func:`sstr` prints
with the same printer and the same order, but reads a term's coefficient and powers directly
where that is exact: a rational coefficient (its float is ``p / q``, correctly rounded like
``evalf`` at 53 bits) times commutative, non-numerical factors. Any other term (a float
coefficient, a numerical factor such as ``sqrt(2)`` or ``pi``, a non-commutative factor, an
``Order``) makes the whole sum go through SymPy's own ordering, so the output never differs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import sympy as sp

_PRINTER: Any = None
#: after every (index, −exponent) pair of a sparse monomial: a monomial that stops earlier has
#: zeros where the other has a positive exponent, so it sorts after it, as the dense one does
_END = (float("inf"), 0)
_SORT_KEYS: dict[Any, Any] = {}


def _sort_key(default_sort_key: Any) -> Any:
    """``default_sort_key``, remembered per expression (printing asks for the same atoms often)."""

    def key(expr: Any) -> Any:
        found = _SORT_KEYS.get(expr)
        if found is None:
            if len(_SORT_KEYS) > 100_000:
                _SORT_KEYS.clear()
            found = _SORT_KEYS[expr] = default_sort_key(expr)
        return found

    return key


def sstr(expr: sp.Basic) -> str:
    """The same text as ``sympy.sstr(expr, order=None)``, with Euler's number as ``exp(1)``."""
    global _PRINTER
    if _PRINTER is None:
        _PRINTER = _make_printer()
    return str(_PRINTER.doprint(expr))


def _make_printer() -> Any:
    from sympy.printing.str import StrPrinter

    class _Printer(StrPrinter):  # type: ignore[misc]
        def _as_ordered_terms(self, expr: Any, order: Any = None) -> list[Any]:
            if (order or self.order) is None:
                fast = ordered_terms(expr)
                if fast is not None:
                    return fast
            return list(super()._as_ordered_terms(expr, order=order))

        def _print_Exp1(self, expr: Any) -> str:
            return "exp(1)"  # Euler's number: 'E' is a user's name like any other

    return _Printer({"order": None})


def ordered_terms(expr: Any) -> list[Any] | None:
    """``expr.as_ordered_terms()`` for a sum of plain terms, None where a term is not plain."""
    from sympy import Add, Mul, S
    from sympy.core.exprtools import decompose_power
    from sympy.core.numbers import Number, NumberSymbol
    from sympy.core.sorting import default_sort_key

    if not expr.is_Add:
        return None
    args = Add.make_args(expr)
    # SymPy's special case: a positive number plus a negative number times something
    numbers = [a for a in args if isinstance(a, (Number, NumberSymbol))]
    if len(args) == 2 and len(numbers) == 1:
        return None
    gens: set[Any] = set()
    decomposed = []
    for term in args:
        coeff, rest = term.as_coeff_Mul()
        if not coeff.is_Rational:
            return None
        cpart: dict[Any, int] = {}
        if rest is not S.One:
            for factor in Mul.make_args(rest):
                if factor.is_number or not factor.is_commutative or factor.is_Order:
                    return None
                base, exp = decompose_power(factor)
                cpart[base] = exp
                gens.add(base)
        value = coeff.p / coeff.q if coeff.q != 1 else float(coeff.p)
        decomposed.append((term, value, cpart))
    order = sorted(gens, key=_sort_key(default_sort_key))
    index = {g: i for i, g in enumerate(order)}
    sparse = all(e > 0 for _, _, cpart in decomposed for e in cpart.values())
    keyed = []
    for term, value, cpart in decomposed:
        # Expr._parse_order(None): lex on the negated monomial, then no nc part, then the coeff
        if sparse:  # the same order as the dense monomials when every exponent is positive
            pairs = sorted((index[base], -exp) for base, exp in cpart.items())
            monom: tuple[Any, ...] = (*pairs, _END)
        else:
            dense = [0] * len(index)
            for base, exp in cpart.items():
                dense[index[base]] = -exp
            monom = tuple(dense)
        keyed.append(((monom, (), ((False, 0.0), (value, 0.0))), term))
    keyed.sort(key=lambda pair: pair[0])
    return [term for _, term in keyed]
