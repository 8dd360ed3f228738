"""Safe expressions: text from a system file turned into SymPy without ever calling ``eval``.

``sympify`` and ``parse_expr`` evaluate Python, so a file could run code through them. Instead we
parse the text with :func:`ast.parse` and walk the tree against a whitelist (numbers, names,
``+ - * / **``, ``^`` as power, calls of known functions), building SymPy objects directly.
Numbers become exact rationals (``0.5`` is 1/2). Sizes are bounded (length, nesting, literals,
exponents, the size of the built expression, the magnitude of constants) so no expression can
hang the machine; constants are evaluated with :func:`to_float`, never with ``evalf``, because
``N(exp(exp(exp(100))))`` does not return.

Offsets passed to ``where`` are 0-based indices into the expression text (``len(text)`` means
"just after the end"); the caller maps them to a line and column of the file.
"""

from __future__ import annotations

import ast
import difflib
import math
import re
import unicodedata
from collections.abc import Callable, Iterable, Mapping
from fractions import Fraction

import sympy as sp

from .errors import InputError, Location
from .symbols import CONSTANTS, FUNCTIONS, alias_keywords, real_name, unalias

MAX_LENGTH = 10_000  # characters of one expression
MAX_DEPTH = 60  # nesting of brackets, calls and powers (a + b + c ... counts as one level)
MAX_NODES = 5_000  # syntax-tree nodes of one expression
MAX_DIGITS = 40  # digits of a numeric literal
MAX_EXPONENT = 100  # |n| of a power with a constant exponent, and of a literal's e-notation
MAX_SUM_POWER = 12  # (a + b + ...)**n expands to a number of terms exponential in n
MAX_NUMBER_BITS = 400  # numerator/denominator of an exact constant (about 120 digits)
MAX_SIZE = 50_000  # tree nodes of a built expression, definitions substituted
MAX_TREE_DEPTH = 100  # levels of a built expression: SymPy recurses once (or more) per level

#: How a name in the text is resolved: name -> SymPy expression.
Scope = Mapping[str, sp.Expr]

_NUMBER = re.compile(r"(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?\Z")
_LONG_DIGITS = re.compile(rf"(?<![A-Za-z0-9_.])[0-9][0-9_]{{{MAX_DIGITS},}}")
_FORBIDDEN_CHARS = {
    "#": "'#' cannot appear in an expression (a YAML comment needs a space before '#')",
    "'": "quotes cannot appear inside an expression",
    '"': "quotes cannot appear inside an expression",
    "\\": "'\\' cannot appear in an expression",
    "`": "'`' cannot appear in an expression",
    "$": "'$' cannot appear in an expression (write plain names: theta, not $\\theta$)",
    "?": "'?' cannot appear in an expression",
}
_LOOKALIKES = {
    "−": "-",
    "–": "-",
    "×": "*",
    "·": "*",
    "⋅": "*",
    "÷": "/",
    "²": "**2",
    "³": "**3",
    "π": "pi",
}
_NOT_FINITE = (sp.zoo, sp.nan, sp.oo, sp.S.NegativeInfinity)


class _Fail(Exception):
    def __init__(self, offset: int, message: str):
        self.offset = offset
        self.message = message


def suggest(name: str, candidates: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` when a close candidate exists, else an empty string."""
    close = difflib.get_close_matches(name, [str(c) for c in candidates], n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def expression_size(expr: sp.Basic, limit: int = MAX_SIZE) -> int:
    """Number of nodes in the tree of ``expr``, counting stops just above ``limit``."""
    return _measure(expr, limit)[0]


def expression_depth(expr: sp.Basic, limit: int = MAX_TREE_DEPTH) -> int:
    """Levels of the tree of ``expr`` (an atom has 1), measuring stops just above ``limit``."""
    return _measure(expr, MAX_SIZE * 4, limit)[1]


def _measure(expr: sp.Basic, size_limit: int, depth_limit: int = 10**9) -> tuple[int, int]:
    """Size and depth of ``expr``'s tree, without recursion (SymPy's own walks recurse)."""
    size = deepest = 0
    stack = [(expr, 1)]
    while stack:
        node, depth = stack.pop()
        size += 1
        deepest = max(deepest, depth)
        if size > size_limit or deepest > depth_limit:
            break
        stack.extend((arg, depth + 1) for arg in node.args)
    return size, deepest


def parse_expression(
    text: str,
    scope: Scope,
    where: Callable[[int], Location],
    *,
    time_derivative: Callable[[sp.Expr], sp.Expr] | None = None,
    time_name: str = "t",
    unknown: Callable[[str], str | None] | None = None,
    scale: int = 1,
) -> sp.Expr:
    """Build the SymPy expression that ``text`` denotes.

    ``scope`` maps each name the text may use to its value; ``where(offset)`` gives the file
    location of character ``offset`` of ``text``; ``time_derivative`` implements ``diff(e, t)``
    (``diff`` is refused without it); ``unknown(name)`` may explain a name that is not in scope
    (for example, one defined later). ``scale`` multiplies the limits of length, parts and
    size (reading back the tool's own, possibly long, output). Raises :class:`InputError` at the
    offending character.
    """
    try:
        return _Builder(text, scope, time_derivative, time_name, unknown, scale).build()
    except _Fail as fail:
        raise InputError(where(fail.offset), fail.message) from None
    except RecursionError:  # a safety net: the depth bounds should keep SymPy well inside
        raise InputError(where(0), "expression is nested too deeply") from None


def names_in(text: str) -> set[str]:
    """The names that expression ``text`` uses (none if it does not parse); never evaluates."""
    if len(text) > MAX_LENGTH:
        return set()
    code, _ = _rewrite(text)
    try:
        tree = ast.parse(code.strip(), mode="eval")
    except (SyntaxError, RecursionError, MemoryError, ValueError):
        return set()
    return {real_name(node.id) for node in ast.walk(tree) if isinstance(node, ast.Name)}


# -- constants as floats ------------------------------------------------------------------------
def _sec(x: float) -> float:
    return 1 / math.cos(x)


def _csc(x: float) -> float:
    return 1 / math.sin(x)


def _cot(x: float) -> float:
    return math.cos(x) / math.sin(x)


def _sign(x: float) -> float:
    return 0.0 if x == 0 else math.copysign(1.0, x)


_FLOAT_FUNCTIONS: dict[type, Callable[..., float]] = {
    sp.sin: math.sin,
    sp.cos: math.cos,
    sp.tan: math.tan,
    sp.sec: _sec,
    sp.csc: _csc,
    sp.cot: _cot,
    sp.asin: math.asin,
    sp.acos: math.acos,
    sp.atan: math.atan,
    sp.atan2: math.atan2,
    sp.sinh: math.sinh,
    sp.cosh: math.cosh,
    sp.tanh: math.tanh,
    sp.exp: math.exp,
    sp.log: math.log,
    sp.Abs: abs,
    sp.sign: _sign,
}


def to_float(expr: sp.Expr) -> float:
    """The value of the constant ``expr`` in floating point; ``inf`` where it overflows.

    Raises ``ValueError`` if the value is not a real number and ``TypeError`` for a form we do
    not evaluate. Unlike ``evalf`` this takes time proportional to the size of ``expr``.
    """
    try:
        return _float(expr)
    except OverflowError:
        return math.inf
    except ZeroDivisionError:
        raise ValueError("not finite") from None


def _float(expr: sp.Basic) -> float:
    if expr.is_Rational:
        return float(Fraction(int(expr.p), int(expr.q)))
    if expr.is_Float:
        return float(expr)
    if expr is sp.pi:
        return math.pi
    if expr is sp.E:
        return math.e
    if expr.is_Add:
        return math.fsum(_float(a) for a in expr.args)
    if expr.is_Mul:
        product = 1.0
        for a in expr.args:
            product *= _float(a)
        if math.isnan(product):
            raise ValueError("not finite")
        return product
    if expr.is_Pow:
        base, exponent = (_float(a) for a in expr.args)
        return math.pow(base, exponent)
    function = _FLOAT_FUNCTIONS.get(type(expr))
    if function is not None:
        return function(*(_float(a) for a in expr.args))
    if expr in _NOT_FINITE or (expr.is_number and expr.is_real is False):
        raise ValueError("not a real number")
    raise TypeError(f"cannot evaluate {type(expr).__name__}")


# -- the builder --------------------------------------------------------------------------------
class _Builder:
    def __init__(
        self,
        text: str,
        scope: Scope,
        time_derivative: Callable[[sp.Expr], sp.Expr] | None,
        time_name: str,
        unknown: Callable[[str], str | None] | None,
        scale: int = 1,
    ):
        self.max_length = MAX_LENGTH * scale
        self.max_nodes = MAX_NODES * scale
        self.max_size = MAX_SIZE * scale
        self.original = text
        self.scope = scope
        self.time_derivative = time_derivative
        self.time_name = time_name
        self.unknown = unknown
        self.count = 0
        self.budget = 0  # tree size brought in by names (definitions)
        self.sizes: dict[str, int] = {}
        self.depths: dict[str, int] = {}

    def build(self) -> sp.Expr:
        text = self.original
        if not text.strip():
            raise _Fail(0, "expression is empty")
        if len(text) > self.max_length:
            raise _Fail(0, f"expression is longer than {self.max_length} characters")
        _check_characters(text)
        # '^' is power here; Python reads it as xor, with the wrong precedence, so it becomes
        # '**' (self.offsets maps back). Line breaks (block scalars) become spaces, so that the
        # whole text is one line of Python and an offset is a plain index.
        self.text, self.offsets = _rewrite(text)
        _check_depth(self.text, self.offsets)
        self.lead = len(self.text) - len(self.text.lstrip())
        self.code = self.text.strip()
        try:
            tree = ast.parse(self.code, mode="eval")
        except SyntaxError as error:
            offset, message = self._syntax(error)
            raise _Fail(offset, message) from None
        except (RecursionError, MemoryError, ValueError):
            raise _Fail(self.lead, "expression is too complex to parse") from None
        result = self.visit(tree.body, 0)
        size, depth = _measure(result, self.max_size, MAX_TREE_DEPTH)
        if size > self.max_size:
            raise _Fail(self.lead, f"expression grows beyond {self.max_size} terms")
        if depth > MAX_TREE_DEPTH:
            raise _Fail(self.lead, f"expression nests deeper than {MAX_TREE_DEPTH} levels")
        if result.has(*_NOT_FINITE):
            raise _Fail(self.lead, "expression divides by zero or is not finite")
        if result.has(sp.I):
            raise _Fail(self.lead, "expression is not real (a square root or log of a negative?)")
        return result

    # -- locations -------------------------------------------------------------------------
    def _at(self, index: int) -> int:
        """Offset in the original text of index ``index`` of the parsed code."""
        return self.offsets[min(self.lead + max(index, 0), len(self.offsets) - 1)]

    def _offset(self, node: ast.AST) -> int:
        return self._at(getattr(node, "col_offset", 0))

    def _syntax(self, error: SyntaxError) -> tuple[int, str]:
        code = self.code
        index = (error.offset or 0) - 1
        msg = error.msg or ""
        if "never closed" in msg:
            return self._at(index), f"'{code[index]}' is never closed" if index >= 0 else msg
        if msg.startswith("unmatched"):
            return self._at(index), f"unmatched '{code[index]}'"
        if "leading zeros" in msg:
            return self._at(index), "a number may not start with 0 (write 7, not 07)"
        if "decimal literal" in msg:
            return self._at(index), "invalid number (a product needs '*', as in 2*x)"
        if index < 0 or index >= len(code):
            last = len(code.rstrip()) - 1
            end = self._at(last) + 1
            tail = self.original[:end][-2:]
            tail = tail if tail in ("**", "//") else tail[-1:]
            return end - len(tail), f"incomplete expression: nothing follows '{tail}'"
        token = unalias(_token_at(code, index))
        offset = self._at(index)
        if token == "=":
            return offset, (
                "'=' is not allowed: give an expression (for a constraint a = b, write a - b)"
            )
        before = code[:index].rstrip()[-1:]
        if (before.isalnum() or before in "_)") and (token[:1].isalnum() or token[:1] in "_("):
            return offset, f"syntax error in expression at '{_shorten(token)}' (a missing '*'?)"
        return offset, f"syntax error in expression at '{_shorten(token)}'"

    # -- the walk --------------------------------------------------------------------------
    def visit(self, node: ast.AST, depth: int) -> sp.Expr:
        self.count += 1
        if self.count > self.max_nodes:
            raise _Fail(self._offset(node), f"expression has more than {self.max_nodes} parts")
        if depth > MAX_DEPTH:
            raise _Fail(self._offset(node), f"expression is nested deeper than {MAX_DEPTH}")
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            raise _Fail(self._offset(node), _unsupported(node))
        result: sp.Expr = method(node, depth + 1)
        return result

    def visit_Constant(self, node: ast.Constant, depth: int) -> sp.Expr:
        value = node.value
        segment = self.code[node.col_offset : node.end_col_offset]
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise _Fail(
                self._offset(node),
                f"'{_shorten(segment)}' cannot appear in an expression (numbers, names and"
                " functions only)",
            )
        return _number(segment.replace("_", ""), self._offset(node))

    def visit_Name(self, node: ast.Name, depth: int) -> sp.Expr:
        name = real_name(node.id)
        offset = self._offset(node)
        if name in self.scope:
            value = self.scope[name]
            if not value.is_Atom:
                if name not in self.sizes:
                    self.sizes[name], self.depths[name] = _measure(
                        value, MAX_SIZE - self.budget, MAX_TREE_DEPTH
                    )
                if self.depths[name] + depth > MAX_TREE_DEPTH:
                    raise _Fail(
                        offset,
                        f"expression nests deeper than {MAX_TREE_DEPTH} levels once definitions"
                        f" are substituted (here, '{name}')",
                    )
                self.budget += self.sizes[name]
                if self.budget > MAX_SIZE:
                    raise _Fail(
                        offset,
                        f"expression grows beyond {MAX_SIZE} terms once definitions are"
                        f" substituted (here, '{name}')",
                    )
            return value
        if name in CONSTANTS:
            return CONSTANTS[name]
        if name in FUNCTIONS or name == "diff":
            raise _Fail(offset, f"'{name}' is a function: call it as {name}(...)")
        if self.unknown is not None:
            why = self.unknown(name)
            if why:
                raise _Fail(offset, why)
        hint = suggest(name, [*self.scope, *CONSTANTS])
        if name == "E":
            hint = " (Euler's number is written exp(1); a quantity E is declared as a parameter)"
        raise _Fail(offset, f"undefined name '{_shorten(name, 64)}'{hint}")

    def visit_UnaryOp(self, node: ast.UnaryOp, depth: int) -> sp.Expr:
        if isinstance(node.op, ast.USub):
            return self._checked(-self.visit(node.operand, depth), node)
        if isinstance(node.op, ast.UAdd):
            return self.visit(node.operand, depth)
        raise _Fail(self._offset(node), _unsupported(node))

    def visit_BinOp(self, node: ast.BinOp, depth: int) -> sp.Expr:
        op = node.op
        if isinstance(op, ast.Add | ast.Sub):
            return self._chain(node, depth, (ast.Add, ast.Sub))
        if isinstance(op, ast.Mult | ast.Div):
            return self._chain(node, depth, (ast.Mult, ast.Div))
        if isinstance(op, ast.Pow):
            base = self.visit(node.left, depth)
            exponent = self.visit(node.right, depth)
            return self._checked(self._power(node, base, exponent), node)
        raise _Fail(self._between(node.left, node.right), _unsupported(node))

    def _between(self, left: ast.expr, right: ast.expr) -> int:
        """Offset of the operator between ``left`` and ``right`` (past closing brackets)."""
        start = left.end_col_offset or left.col_offset
        gap = self.code[start : right.col_offset]
        skipped = len(gap) - len(gap.lstrip(" \t)"))
        return self._at(start + skipped)

    def _operand(self, left: ast.expr, right: ast.expr) -> int:
        """Offset where operand ``right`` starts, with its opening brackets (AST spans omit)."""
        start = right.col_offset
        floor = left.end_col_offset or 0
        while start > floor and self.code[start - 1] in " \t(":
            start -= 1
        while self.code[start] in " \t":
            start += 1
        return self._at(start)

    def _chain(self, node: ast.BinOp, depth: int, ops: tuple[type, type]) -> sp.Expr:
        """``a + b - c + ...`` (or ``a * b / c ...``) as one level, so long sums nest flat."""
        spine: list[tuple[ast.operator, ast.expr, ast.expr]] = []
        head: ast.expr = node
        while isinstance(head, ast.BinOp) and isinstance(head.op, ops):
            spine.append((head.op, head.left, head.right))
            head = head.left
        first = self.visit(head, depth)
        if ops[0] is ast.Add:
            terms = [first]
            for op, _, right in reversed(spine):
                value = self.visit(right, depth)
                terms.append(value if isinstance(op, ast.Add) else -value)
            return self._checked(sp.Add(*terms), node)
        result = first
        for op, left, right in reversed(spine):
            value = self.visit(right, depth)
            if isinstance(op, ast.Div):
                if value == 0:
                    raise _Fail(self._operand(left, right), "division by zero")
                result = result / value
            else:
                result = result * value
            self._check_sum_powers(result, right)
        return self._checked(result, node)

    def _power(self, node: ast.BinOp, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        at = self._operand(node.left, node.right)
        if exponent.is_number:
            size = _magnitude(exponent)
            if exponent.is_Integer and base.is_Add and size > MAX_SUM_POWER:
                raise _Fail(
                    at, f"a sum may be raised to an integer power of at most {MAX_SUM_POWER}"
                )
            if size > MAX_EXPONENT:
                raise _Fail(at, f"exponent is larger than {MAX_EXPONENT}")
            if base == 0 and exponent.is_negative:
                raise _Fail(self._offset(node), "division by zero (zero to a negative power)")
            if base.is_Rational and base != 0 and size > 1:
                bits = max(int(base.p).bit_length(), int(base.q).bit_length())
                if bits * size > MAX_NUMBER_BITS:
                    raise _Fail(self._offset(node), "number is too large")
        result = sp.Pow(base, exponent)
        self._check_sum_powers(result, node.right)
        return result

    def _check_sum_powers(self, result: sp.Expr, node: ast.AST) -> None:
        """Refuse powers that grew by combination, like (a+b)**12 * (a+b)**12 → (a+b)**24."""
        factors = result.args if result.is_Mul else (result,)
        for f in factors:
            if f.is_Pow and f.exp.is_Number:
                size = _magnitude(f.exp)
                if f.base.is_Add and f.exp.is_Integer and size > MAX_SUM_POWER:
                    raise _Fail(
                        self._offset(node),
                        f"a sum may be raised to an integer power of at most {MAX_SUM_POWER}"
                        " (powers of the same sum are combined)",
                    )
                if size > MAX_EXPONENT:
                    raise _Fail(
                        self._offset(node),
                        f"exponent is larger than {MAX_EXPONENT} (powers are combined)",
                    )

    def _checked(self, result: sp.Expr, node: ast.AST) -> sp.Expr:
        """Refuse an infinite, complex or oversized constant where it is made."""
        if result.is_Rational:
            bits = max(int(result.p).bit_length(), int(result.q).bit_length())
            if bits > MAX_NUMBER_BITS:
                raise _Fail(self._offset(node), "number is too large")
            return result
        if result.is_Mul and result.args[0].is_Rational:
            self._checked(result.args[0], node)
        if not result.is_number:
            return result
        if result in _NOT_FINITE:
            raise _Fail(self._offset(node), "division by zero (the value is not finite)")
        try:
            value = to_float(result)
        except ValueError:
            raise _Fail(self._offset(node), "the value is not a real number") from None
        except TypeError:
            return result
        if math.isinf(value):
            raise _Fail(self._offset(node), "number is too large (beyond floating point range)")
        return result

    def visit_Call(self, node: ast.Call, depth: int) -> sp.Expr:
        func = node.func
        offset = self._offset(node)
        if not isinstance(func, ast.Name):
            raise _Fail(offset, "only named functions can be called, like sin(x)")
        name = real_name(func.id)
        if node.keywords:
            raise _Fail(offset, f"{name}() takes no keyword arguments")
        if any(isinstance(a, ast.Starred) for a in node.args):
            raise _Fail(offset, f"{name}() takes no starred arguments")
        if name == "diff":
            return self._diff(node, depth)
        if name not in FUNCTIONS:
            if name in self.scope or name in CONSTANTS:
                raise _Fail(offset, f"'{name}' is not a function (a product needs '*')")
            hint = suggest(name, [*FUNCTIONS, "diff"])
            if not hint:
                hint = f" (the functions are {', '.join(FUNCTIONS)} and diff)"
            raise _Fail(offset, f"unsupported function '{_shorten(name, 64)}'{hint}")
        function, arity = FUNCTIONS[name]
        if len(node.args) != arity:
            plural = "s" if arity != 1 else ""
            raise _Fail(offset, f"{name}() takes {arity} argument{plural}, got {len(node.args)}")
        args = [self.visit(a, depth) for a in node.args]
        if name == "log" and args[0] == 0:
            raise _Fail(offset, "log(0) is not finite")
        if name == "atan2" and args[0] == 0 and args[1] == 0:
            raise _Fail(offset, "atan2(0, 0) is undefined")
        result: sp.Expr = function(*args)  # type: ignore[operator]
        if result.has(*_NOT_FINITE):
            raise _Fail(offset, f"{name}() is not finite at this argument")
        return self._checked(result, node)

    def _diff(self, node: ast.Call, depth: int) -> sp.Expr:
        offset = self._offset(node)
        args = node.args
        t = self.time_name
        if len(args) not in (2, 3):
            raise _Fail(offset, f"diff() takes an expression and the time: diff(expr, {t})")
        if not (isinstance(args[1], ast.Name) and real_name(args[1].id) == t):
            raise _Fail(
                self._offset(args[1]),
                f"diff() differentiates with respect to time only: diff(expr, {t})",
            )
        order = 1
        if len(args) == 3:
            third = args[2]
            if not (isinstance(third, ast.Constant) and type(third.value) is int):
                raise _Fail(self._offset(third), "the order of diff() must be 1 or 2")
            order = third.value
            if order not in (1, 2):
                raise _Fail(self._offset(third), "the order of diff() must be 1 or 2")
        if self.time_derivative is None:
            raise _Fail(offset, "diff() is not allowed here (a number is expected)")
        result = self.visit(args[0], depth)
        for _ in range(order):
            result = self.time_derivative(result)
        size, levels = _measure(result, MAX_SIZE, MAX_TREE_DEPTH)
        if size > MAX_SIZE or levels > MAX_TREE_DEPTH:
            raise _Fail(offset, f"diff() grows beyond {MAX_SIZE} terms")
        return result

    def visit_Compare(self, node: ast.Compare, depth: int) -> sp.Expr:
        raise _Fail(
            self._between(node.left, node.comparators[0]),
            "comparisons are not expressions: write 'f' for the constraint f = 0",
        )

    def visit_Tuple(self, node: ast.Tuple, depth: int) -> sp.Expr:
        raise _Fail(
            self._offset(node),
            "',' separates nothing here: give one expression (a list is written [a, b] in YAML)",
        )


def _magnitude(number: sp.Expr) -> float:
    try:
        return abs(to_float(number))
    except (ValueError, TypeError):
        return math.inf


def _number(text: str, offset: int) -> sp.Expr:
    match = _NUMBER.match(text)
    if not match or not (match.group(1) or match.group(2)):
        shown = _shorten(text)
        raise _Fail(
            offset, f"unsupported number '{shown}' (write decimal numbers, like 0.5 or 1e3)"
        )
    digits = len(match.group(1)) + len(match.group(2))
    if digits > MAX_DIGITS:
        raise _Fail(offset, f"number has more than {MAX_DIGITS} digits")
    exponent = match.group(3)
    if exponent is not None and (len(exponent) > 5 or abs(int(exponent)) > MAX_EXPONENT):
        raise _Fail(offset, f"number's exponent is larger than {MAX_EXPONENT}")
    value = Fraction(text)  # exact: 0.5 is 1/2, so output shows 1/2, not 0.5
    return sp.Rational(value.numerator, value.denominator)


def _shorten(text: str, limit: int = 24) -> str:
    """``text`` for a message: long literals are cut, so that an error stays one short line."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _check_characters(text: str) -> None:
    for i, char in enumerate(text):
        if char in _FORBIDDEN_CHARS:
            raise _Fail(i, _FORBIDDEN_CHARS[char])
        if " " <= char <= "~" or char in "\t\n\r":
            continue
        hint = ""
        if char in _LOOKALIKES:
            hint = f": write '{_LOOKALIKES[char]}'"
        else:
            words = unicodedata.name(char, "").split()
            if words[:1] == ["GREEK"] and len(words) == 4 and words[2] == "LETTER":
                letter = words[3].lower() if words[1] == "SMALL" else words[3].title()
                hint = f": names are ASCII, write '{letter}'"
        code = f"U+{ord(char):04X}"
        shown = f"'{char}' ({code})" if char.isprintable() else code
        raise _Fail(i, f"character {shown} cannot appear in an expression{hint}")
    long = _LONG_DIGITS.search(text)
    if long:
        raise _Fail(long.start(), f"number has more than {MAX_DIGITS} digits")


def _rewrite(text: str) -> tuple[str, list[int]]:
    out: list[str] = []
    offsets: list[int] = []
    for i, char in enumerate(text):
        if char == "^":
            out.append("**")
            offsets.extend((i, i))
        else:
            out.append(" " if char in "\n\r" else char)
            offsets.append(i)
    offsets.append(len(text))
    # a keyword-name (lambda) becomes an alias of the same length: offsets are unchanged
    return alias_keywords("".join(out)), offsets


def _check_depth(text: str, offsets: list[int]) -> None:
    depth = 0
    for i, char in enumerate(text):
        if char in "([{":
            depth += 1
            if depth > MAX_DEPTH:
                raise _Fail(offsets[i], f"expression is nested deeper than {MAX_DEPTH}")
        elif char in ")]}":
            depth -= 1


def _token_at(code: str, index: int) -> str:
    match = re.compile(r"[A-Za-z0-9_.]+|\*\*|//|[=!<>]=|\S").match(code, index)
    return match.group(0) if match else code[index : index + 1]


_DESCRIPTIONS = {
    "Attribute": "attribute access ('.')",
    "Subscript": "indexing ('[...]')",
    "Lambda": "lambda",
    "BoolOp": "'and'/'or'",
    "IfExp": "'if ... else'",
    "List": "lists",
    "Dict": "dicts",
    "Set": "sets",
    "ListComp": "comprehensions",
    "SetComp": "comprehensions",
    "DictComp": "comprehensions",
    "GeneratorExp": "comprehensions",
    "JoinedStr": "strings",
    "NamedExpr": "':='",
    "Await": "await",
    "Yield": "yield",
    "YieldFrom": "yield",
    "Starred": "'*'",
    "Slice": "slices",
}


def _unsupported(node: ast.AST) -> str:
    if isinstance(node, ast.UnaryOp):
        symbol = {ast.Not: "not", ast.Invert: "~"}.get(type(node.op), "?")
        return f"unsupported operator '{symbol}' (use + - * / ** or ^)"
    if isinstance(node, ast.BinOp):
        symbol = {
            ast.FloorDiv: "//",
            ast.Mod: "%",
            ast.MatMult: "@",
            ast.BitOr: "|",
            ast.BitAnd: "&",
            ast.LShift: "<<",
            ast.RShift: ">>",
            ast.BitXor: "^",
        }.get(type(node.op), type(node.op).__name__)
        return f"unsupported operator '{symbol}' (use + - * / ** or ^)"
    what = _DESCRIPTIONS.get(type(node).__name__, type(node).__name__)
    return f"{what} not allowed in an expression"
