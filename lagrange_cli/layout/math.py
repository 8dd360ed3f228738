r"""Expressions as boxes, and the two expression printers (Unicode text and LaTeX).

An expression is laid out as a small tree of boxes — a sum of signed terms, a product of
factors, a fraction, a bracketed group, an unbreakable leaf — built once from the SymPy
expression with the typographic rules written here:

- the terms of a sum in reading order: those with the ``leading`` symbols (the accelerations)
  first, then terms with velocities, then the rest; an acceleration hidden in a factored sum is
  brought out after its coefficient;
- the factors of a product coefficients first, state variables after: numbers, parameters
  (masses first), time, coordinates, velocities and momenta, accelerations and multipliers,
  then functions, then bracketed sums — ``m l^2 \ddot\theta``, not ``l^2 m \ddot\theta``;
- ``\sin\theta`` for a function of one symbol, ``\cos(\theta_1 - \theta_2)`` otherwise, plain
  parentheses (``\left(`` only around a fraction);
- in LaTeX a rational coefficient of a product without denominator stands in front,
  ``\frac{1}{2} m l^2 \dot\theta^2``.

The boxes print flat (:meth:`Style.flat`) or broken into lines (:mod:`.breaking`). The printers
never change an expression's value: they only choose the order and the form of what they write.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.str import StrPrinter

from .names import SUPERSCRIPT, latex_name, momentum_base, split_name, unicode_name


# -- boxes --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Leaf:
    """An unbreakable piece: an expression printed as a whole, or verbatim text."""

    expr: Any


@dataclass(frozen=True)
class Sum:
    """Signed terms ``(negative, box)`` in reading order."""

    terms: tuple[tuple[bool, Any], ...]


@dataclass(frozen=True)
class Prod:
    """Factors written side by side (LaTeX) or joined by · (text)."""

    factors: tuple[Any, ...]


@dataclass(frozen=True)
class Frac:
    numerator: Any
    denominator: Any


@dataclass(frozen=True)
class Group:
    """A bracketed box."""

    inner: Any


@dataclass(frozen=True)
class Root:
    """The square root of a box (``\\sqrt{…}``; broken as ``\\Bigl( … \\Bigr)^{1/2}``)."""

    inner: Any


@dataclass(frozen=True)
class Verbatim:
    """Text already in the output's notation (a label, a preformatted value)."""

    text: str


Box = Leaf | Sum | Prod | Frac | Group | Root | Verbatim


# -- reading order ------------------------------------------------------------------------------
#: A sum coefficient longer than this is printed as it is (``factor_terms`` grows with its size).
FACTOR_TERMS_LIMIT = 12


def _flat_terms(expr: sp.Expr, leading: tuple[sp.Symbol, ...] = ()) -> list[sp.Expr]:
    """The terms of a sum, ready to be read one by one.

    A number times a sum is distributed (``3*(a + b)`` → 3a, 3b), and so is a product whose
    sum factor hides a leading symbol: ``(m1 + m2)*(g*sin(θ1) + l1*θ̈1)`` is read as
    ``(m1 + m2)*l1*θ̈1 + (m1 + m2)*g*sin(θ1)``, so every acceleration stands after its coefficient.
    """
    from sympy.core.mul import _keep_coeff

    out: list[sp.Expr] = []
    for term in sp.Add.make_args(expr):
        coefficient, rest = term.as_coeff_Mul()
        if rest.is_Add and coefficient.is_Rational:
            out.extend(_flat_terms(sp.Add(*[coefficient * t for t in rest.args]), leading))
            continue
        hidden = [
            f
            for f in sp.Mul.make_args(term)
            if f.is_Add and any(a in f.free_symbols for a in leading)
        ]
        if hidden:
            others = sp.Mul(*[f for f in sp.Mul.make_args(rest) if f is not hidden[0]])
            # keep the number outside: (m1 + m2)/2, not m1/2 + m2/2
            pieces = [_keep_coeff(coefficient, others * t) for t in hidden[0].args]
            out.extend(p for piece in pieces for p in _flat_terms(piece, leading))
            continue
        out.append(term)
    return out


def ordered_terms(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
) -> list[sp.Expr]:
    """The terms of a sum in reading order: those with the ``leading`` symbols first (in their
    order), then terms with velocities, then the rest, each group in SymPy's usual order."""
    terms = _flat_terms(expr, leading + split)
    ordered = list(sp.Add(*terms, evaluate=False).as_ordered_terms()) if len(terms) > 1 else terms

    def rank(term: sp.Expr) -> int:
        free = term.free_symbols
        for i, a in enumerate(leading):
            if a in free:
                return i
        if any(s.name.endswith("_dot") for s in free if isinstance(s, sp.Symbol)):
            return len(leading)
        return len(leading) + 1

    return sorted(ordered, key=rank)


def _coefficient(term: sp.Expr, symbol: sp.Symbol) -> sp.Expr | None:
    """``term / symbol`` where ``symbol`` is a plain factor of ``term``, else None.

    Read off the product's factors (no ``cancel``: a 20-link chain must stay cheap); a sum
    coefficient gets its common factors pulled out, 2*(M + m) not 2*M + 2*m.
    """
    factors = list(sp.Mul.make_args(term))
    if symbol not in factors:
        return None
    factors.remove(symbol)
    coefficient = sp.Mul(*factors)
    if symbol in coefficient.free_symbols:
        return None
    if coefficient.is_Add and len(coefficient.args) <= FACTOR_TERMS_LIMIT:
        coefficient = sp.factor_terms(coefficient)
    return coefficient


# -- factor order -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Context:
    """What the printers know of the system: which names are coordinates, and the time."""

    coordinates: frozenset[str] = frozenset()
    time: str = "t"


def _symbol_rank(symbol: sp.Symbol, context: Context) -> tuple[int, int]:
    name = symbol.name
    if name.endswith("_ddot") or name.startswith("lambda_"):
        return 5, 0
    if name.endswith("_dot") or momentum_base(name):
        return 4, 0
    if name in context.coordinates:
        return 3, 0
    if name == context.time:
        return 2, 0
    base = split_name(name)[0]
    return 1, (0 if base in ("m", "M") else 1)


def factor_key(factor: sp.Expr, context: Context) -> tuple[Any, ...]:
    """Where ``factor`` stands in a product (coefficients first, state variables after)."""
    if factor.is_Number:
        return (0,)
    base, exponent = factor.as_base_exp()
    if isinstance(base, sp.Symbol):
        group, rank = _symbol_rank(base, context)
        return (group, rank, base.name, 0, sp.default_sort_key(exponent))
    if isinstance(base, sp.Function) or isinstance(factor, sp.Function):
        return (6, 0, sp.default_sort_key(factor))
    if base.is_Add:
        state = any(
            _symbol_rank(x, context)[0] > 2 for x in base.free_symbols if isinstance(x, sp.Symbol)
        )
        # a sum of parameters leads, (m_1 + m_2) l_1; a sum of state variables follows
        return (
            (7, 0, sp.default_sort_key(factor)) if state else (1, -1, sp.default_sort_key(factor))
        )
    return (8, 0, sp.default_sort_key(factor))


def ordered_factors(factors: Iterable[sp.Expr], context: Context) -> list[sp.Expr]:
    return sorted(factors, key=lambda f: factor_key(f, context))


# -- building boxes -----------------------------------------------------------------------------
def _split_fraction(expr: sp.Expr) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """The factors of a product above and below the fraction bar (numbers split p/q)."""
    above: list[sp.Expr] = []
    below: list[sp.Expr] = []
    for f in sp.Mul.make_args(expr):
        if f.is_Rational and not f.is_Integer:
            if f.p != 1:
                above.append(sp.Integer(f.p))
            below.append(sp.Integer(f.q))
        elif f.is_Pow and f.exp.is_Number and f.exp < 0:
            below.append(f.base if f.exp == -1 else sp.Pow(f.base, -f.exp))
        else:
            above.append(f)
    return above, below


@dataclass
class Builder:
    """Builds the boxes of expressions for one notation (``latex`` or not) and context."""

    latex: bool
    context: Context = field(default_factory=Context)

    def build(
        self,
        expr: Any,
        leading: tuple[sp.Symbol, ...] = (),
        split: tuple[sp.Symbol, ...] = (),
    ) -> Box:
        """The box of ``expr``: a sum in reading order, a product, a fraction or a leaf."""
        if isinstance(expr, str):
            return Verbatim(expr)
        expr = sp.sympify(expr)
        coefficient, rest = expr.as_coeff_Mul()
        distributable = rest.is_Add and coefficient.is_Rational
        if not expr.is_Add and not distributable:
            if expr.could_extract_minus_sign():
                return Sum(((True, self.term(-expr, leading)),))
            return self.term(expr, leading)
        items = []
        for term in ordered_terms(expr, leading, split):
            negative = bool(term.could_extract_minus_sign())
            items.append((negative, self.term(-term if negative else term, leading)))
        return Sum(tuple(items)) if len(items) != 1 or items[0][0] else items[0][1]

    def term(self, term: sp.Expr, leading: tuple[sp.Symbol, ...] = ()) -> Box:
        """One positive term; a leading symbol stands after its (bracketed sum) coefficient."""
        for a in leading:
            if a not in term.free_symbols:
                continue
            coefficient = _coefficient(term, a)
            if coefficient is None:
                break
            if coefficient.is_Add:
                return Prod((Group(self.build(coefficient)), Leaf(a)))
            if coefficient.could_extract_minus_sign():  # factor_terms may leave −(…)
                break
            return self.plain(coefficient * a) if coefficient != 1 else Leaf(a)
        return self.plain(term)

    def plain(self, expr: sp.Expr) -> Box:
        """A positive product, fraction or leaf in the typographic order of its factors."""
        if expr.is_Add:
            return self.build(expr)
        if not expr.is_Mul:
            if expr.is_Rational and not expr.is_Integer:
                return Frac(Leaf(sp.Integer(expr.p)), Leaf(sp.Integer(expr.q)))
            if expr.is_Pow and expr.exp.is_Number and expr.exp < 0:
                return Frac(Leaf(sp.S.One), self.product([expr.base ** (-expr.exp)]))
            if expr.is_Pow and expr.exp == sp.S.Half and expr.base.is_Add:
                return Root(self.build(expr.base))
            return Leaf(expr)
        above, below = _split_fraction(expr)
        if not below:
            return self.product(above)  # type: ignore[no-any-return]
        if self.latex and all(b.is_Integer for b in below) and any(not a.is_Number for a in above):
            number = sp.Mul(*[a for a in above if a.is_Number]) / sp.Mul(*below)
            rest = [a for a in above if not a.is_Number]
            return Prod((self.plain(number), *self.product(rest, flatten=True)))  # ½ m l²
        numerator = self.product(above, bare=True) if above else Leaf(sp.S.One)
        return Frac(numerator, self.product(below, bare=True))

    def product(self, factors: list[sp.Expr], flatten: bool = False, bare: bool = False) -> Any:
        """Factors in order; sums bracketed. ``flatten``: the tuple of boxes, not a box;
        ``bare``: a lone sum unbracketed (a fraction's numerator or denominator)."""
        if bare and len(factors) == 1 and factors[0].is_Add:
            return self.build(factors[0])
        boxes = tuple(
            Group(self.build(f))
            if f.is_Add
            else Root(self.build(f.base))
            if f.is_Pow and f.exp == sp.S.Half and f.base.is_Add
            else Leaf(f)
            for f in ordered_factors(factors, self.context)
        )
        if flatten:
            return boxes
        return boxes[0] if len(boxes) == 1 else Prod(boxes)


# -- printing flat ------------------------------------------------------------------------------
_FUNCTIONS = {"sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "coth", "log"}


class _Latex(LatexPrinter):  # type: ignore[misc]
    """SymPy's LaTeX printer with our names, factor order and parentheses."""

    def __init__(self, context: Context):
        super().__init__({"mul_symbol": None})
        self.context = context
        self._memo: dict[int, tuple[Box, str]] = {}
        self.builder = Builder(True, context)

    def _print_Symbol(self, expr: sp.Symbol, style: str = "plain") -> str:
        base = momentum_base(expr.name)
        if base is not None:
            return f"p_{{{latex_name(base)}}}"
        return latex_name(expr.name)

    def _print(self, expr: Any, **kwargs: Any) -> str:
        if expr is sp.E:  # before Exp1._latex, which the base printer would ask first
            return "\\mathrm{e}"  # Euler's number upright: a user's e and E are plain names
        return str(super()._print(expr, **kwargs))

    def _print_ExpBase(self, expr: sp.Expr, exp: Any = None) -> str:
        return str(self._do_exponent(f"\\mathrm{{e}}^{{{self._print(expr.args[0])}}}", exp))

    def _add_parens(self, s: str) -> str:
        return f"\\left({s}\\right)" if "\\frac" in s or "\\begin" in s else f"({s})"

    def _add_parens_lspace(self, s: str) -> str:
        return self._add_parens(s)

    def _print_Mul(self, expr: sp.Expr) -> str:
        if expr.could_extract_minus_sign():
            return "- " + self.flat(self.builder.plain(-expr))
        return self.flat(self.builder.plain(expr))

    def _print_Function(self, expr: sp.Expr, exp: Any = None) -> str:
        name = expr.func.__name__
        if name not in _FUNCTIONS or len(expr.args) != 1:
            return str(super()._print_Function(expr, exp))
        head = f"\\{name}" + (f"^{{{exp}}}" if exp is not None else "")
        (arg,) = expr.args
        inner = self._print(arg)
        if isinstance(arg, sp.Symbol):
            return str(head + (" " if inner[:1].isalnum() else "") + inner)
        return str(head + self._add_parens(inner))

    def flat(self, box: Box) -> str:
        key = id(box)
        hit = self._memo.get(key)
        if hit is not None and hit[0] is box:
            return hit[1]
        text = self._flat(box)
        self._memo[key] = (box, text)
        return text

    def _flat(self, box: Box) -> str:
        if isinstance(box, Verbatim):
            return box.text
        if isinstance(box, Leaf):
            return str(self._print(box.expr))
        if isinstance(box, Sum):
            parts = []
            for k, (negative, term) in enumerate(box.terms):
                text = self.flat(term)
                if k == 0:
                    parts.append(f"- {text}" if negative else text)
                else:
                    parts.append(f" - {text}" if negative else f" + {text}")
            return "".join(parts)
        if isinstance(box, Prod):
            return " ".join(self.flat(f) for f in box.factors)
        if isinstance(box, Frac):
            return f"\\frac{{{self.flat(box.numerator)}}}{{{self.flat(box.denominator)}}}"
        if isinstance(box, Group):
            return self._add_parens(self.flat(box.inner))
        if isinstance(box, Root):
            return f"\\sqrt{{{self.flat(box.inner)}}}"
        raise TypeError(box)


class _Text(StrPrinter):  # type: ignore[misc]
    """SymPy's str printer with Unicode names and our factor order (``*``, ``**`` syntax)."""

    def __init__(self, context: Context):
        super().__init__({"order": None})
        self.context = context
        self.builder = Builder(False, context)

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        base = momentum_base(expr.name)
        if base is not None:
            return "p_" + unicode_name(base)
        return unicode_name(expr.name)

    def _print_Pi(self, expr: sp.Expr) -> str:
        return "π"

    def _print_Exp1(self, expr: sp.Expr) -> str:
        return "ℯ"  # Euler's number, never the name E

    def _print_Mul(self, expr: sp.Expr) -> str:
        if expr.could_extract_minus_sign():
            return "-" + self.flat(self.builder.plain(-expr), strong=True)
        return self.flat(self.builder.plain(expr))

    def flat(self, box: Box, strong: bool = False) -> str:
        """``strong``: bracket a fraction's numerator that is a sum (after a minus sign)."""
        if isinstance(box, Verbatim):
            return box.text
        if isinstance(box, Leaf):
            return (
                str(self.parenthesize(box.expr, 50)) if box.expr.is_Add else self._print(box.expr)
            )
        if isinstance(box, Sum):
            parts = []
            for k, (negative, term) in enumerate(box.terms):
                text = self.flat(term)
                if k == 0:
                    parts.append(f"-{text}" if negative else text)
                else:
                    parts.append(f" - {text}" if negative else f" + {text}")
            text = "".join(parts)
            return f"({text})" if strong and len(box.terms) > 1 else text
        if isinstance(box, Prod):
            return "*".join(self.flat(f) for f in box.factors)
        if isinstance(box, Frac):
            numerator = self.flat(box.numerator, strong=True)
            if isinstance(box.numerator, Sum) and not numerator.startswith("("):
                numerator = f"({numerator})"
            denominator = self.flat(box.denominator)
            if isinstance(box.denominator, (Prod, Sum, Frac)):
                denominator = f"({denominator})"
            elif isinstance(box.denominator, Leaf) and box.denominator.expr.is_Pow:
                denominator = denominator if "/" not in denominator else f"({denominator})"
            return f"{numerator}/{denominator}"
        if isinstance(box, Group):
            return f"({self.flat(box.inner)})"
        if isinstance(box, Root):
            return f"sqrt({self.flat(box.inner)})"
        raise TypeError(box)


def unicode_text(s: str) -> str:
    """StrPrinter syntax as the text output writes it: ``·``, superscripts, ``−``."""
    s = s.replace("**", "^")
    s = re.sub(r"\^(\d+)", lambda m: m.group(1).translate(SUPERSCRIPT), s)
    s = s.replace("*", "·").replace(" - ", " − ")
    return re.sub(r"(^|[(\s\[])-", lambda m: m.group(1) + "−", s)


class Style:
    """One notation's flat printing and measuring of boxes: ``latex`` or Unicode text."""

    def __init__(self, latex: bool, context: Context | None = None):
        self.latex = latex
        self.context = context or Context()
        self.printer: Any = _Latex(self.context) if latex else _Text(self.context)
        self.builder = self.printer.builder
        self._flat: dict[int, tuple[Box, str]] = {}
        self._widths: dict[str, float] = {}

    def box(
        self, expr: Any, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
    ) -> Box:
        return self.builder.build(expr, leading, split)

    def flat(self, box: Box) -> str:
        """``box`` on one line (memoized: the breaker asks for a subtree's text at each level)."""
        key = id(box)
        hit = self._flat.get(key)
        if hit is not None and hit[0] is box:
            return hit[1]
        text = self.printer.flat(box)
        text = text if self.latex or isinstance(box, Verbatim) else unicode_text(text)
        self._flat[key] = (box, text)
        return text

    def expr(self, expr: Any) -> str:
        """``expr`` printed flat (no reading order)."""
        if isinstance(expr, str):
            return expr
        text = str(self.printer.doprint(sp.sympify(expr)))
        return text if self.latex else unicode_text(text)

    def width(self, text: str) -> float:
        """Points (LaTeX, 10 pt Computer Modern) or characters (text) of ``text``."""
        if self.latex:
            from .metrics import latex_width

            width = self._widths.get(text)
            if width is None:
                width = self._widths[text] = latex_width(text)
            return width
        import unicodedata

        return float(sum(1 for c in text if not unicodedata.combining(c)))
