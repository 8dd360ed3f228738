"""Safe expressions: text from a system file turned into SymPy without ever calling ``eval``.

``sympify`` and ``parse_expr`` evaluate Python, so a file could run code through them. Instead we
parse the text with :func:`ast.parse` and walk the tree against a whitelist (numbers, names,
``+ - * / **``, ``^`` as power, calls of known functions), building SymPy objects directly. Sizes
are bounded (length, nesting, literals, exponents) so no expression can hang the machine.
"""

from __future__ import annotations

import ast
import difflib
import re
from collections.abc import Callable, Mapping

import sympy as sp

from .errors import InputError, Location
from .symbols import CONSTANTS, FUNCTIONS

MAX_LENGTH = 10_000  # characters of one expression
MAX_DEPTH = 60  # nesting of brackets and operators
MAX_NODES = 5_000  # syntax-tree nodes of one expression
MAX_DIGITS = 40  # digits of a numeric literal
MAX_EXPONENT = 100  # |n| of a literal integer power, and of a literal's e-notation
MAX_SUM_POWER = 12  # (a + b + ...)**n expands to a number of terms exponential in n
MAX_OPS = 50_000  # operations in a built expression (definitions substituted)

#: How a name in the text is resolved: to a SymPy expression, or by calling back for an error.
Scope = Mapping[str, sp.Expr]

_NUMBER = re.compile(r"(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?\Z")


class _Fail(Exception):
    def __init__(self, offset: int, message: str):
        self.offset = offset
        self.message = message


def suggest(name: str, candidates: object) -> str:
    """`` (did you mean 'x'?)`` when a close candidate exists, else an empty string."""
    names = [str(c) for c in candidates]  # type: ignore[attr-defined]
    close = difflib.get_close_matches(name, names, n=1, cutoff=0.7)
    return f" (did you mean '{close[0]}'?)" if close else ""


def parse_expression(
    text: str,
    scope: Scope,
    where: Callable[[int], Location],
    *,
    time_derivative: Callable[[sp.Expr], sp.Expr] | None = None,
    time_name: str = "t",
    unknown: Callable[[str], str | None] | None = None,
) -> sp.Expr:
    """Build the SymPy expression that ``text`` denotes.

    ``scope`` maps each name the text may use to its value; ``where(offset)`` gives the file
    location of character ``offset`` of ``text``; ``time_derivative`` implements ``diff(e, t)``;
    ``unknown(name)`` may explain a name that is not in scope (for example, one defined later).
    Raises :class:`InputError` at the offending character.
    """
    try:
        return _Builder(text, scope, time_derivative, time_name, unknown).build()
    except _Fail as fail:
        raise InputError(where(fail.offset), fail.message) from None


class _Builder:
    def __init__(
        self,
        text: str,
        scope: Scope,
        time_derivative: Callable[[sp.Expr], sp.Expr] | None,
        time_name: str,
        unknown: Callable[[str], str | None] | None,
    ):
        self.original = text
        self.scope = scope
        self.time_derivative = time_derivative
        self.time_name = time_name
        self.unknown = unknown
        self.count = 0
        # '^' is power here; Python would read it as xor with the wrong precedence, so it is
        # rewritten to '**' before parsing, remembering how offsets move.
        self.text, self.offsets = _rewrite_caret(text)
        self.line_starts = [0] + [m.end() for m in re.finditer("\n", self.text)]

    def build(self) -> sp.Expr:
        text = self.original
        if not text.strip():
            raise _Fail(0, "expression is empty")
        if len(text) > MAX_LENGTH:
            raise _Fail(0, f"expression is longer than {MAX_LENGTH} characters")
        _check_depth(self.text, self.offsets)
        try:
            tree = ast.parse(self.text.strip(" \t\r\n"), mode="eval")
        except SyntaxError as error:
            raise _Fail(self._syntax_offset(error), _syntax_message(error)) from None
        except (RecursionError, MemoryError, ValueError):
            raise _Fail(0, "expression is too complex to parse") from None
        self.lead = len(self.text) - len(self.text.lstrip(" \t\r\n"))
        result = self.visit(tree.body, 0)
        if result.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            raise _Fail(0, "expression divides by zero or is not finite")
        if sp.count_ops(result) > MAX_OPS:
            raise _Fail(0, f"expression grows beyond {MAX_OPS} operations")
        return result

    # -- locations -------------------------------------------------------------------------
    def _offset(self, node: ast.AST) -> int:
        line = getattr(node, "lineno", 1)
        col_bytes = getattr(node, "col_offset", 0)
        start = self.line_starts[min(line - 1, len(self.line_starts) - 1)] + self.lead * (line == 1)
        rest = self.text[start:]
        col = len(rest.encode("utf-8")[:col_bytes].decode("utf-8", "ignore"))
        return self.offsets[min(start + col, len(self.offsets) - 1)]

    def _syntax_offset(self, error: SyntaxError) -> int:
        line = (error.lineno or 1) - 1
        col = max((error.offset or 1) - 1, 0)
        lead = len(self.text) - len(self.text.lstrip(" \t\r\n"))
        start = self.line_starts[min(line, len(self.line_starts) - 1)] + (lead if line == 0 else 0)
        return self.offsets[min(start + col, len(self.offsets) - 1)]

    # -- the walk --------------------------------------------------------------------------
    def visit(self, node: ast.AST, depth: int) -> sp.Expr:
        self.count += 1
        if self.count > MAX_NODES:
            raise _Fail(self._offset(node), f"expression has more than {MAX_NODES} parts")
        if depth > MAX_DEPTH:
            raise _Fail(self._offset(node), f"expression is nested deeper than {MAX_DEPTH}")
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            raise _Fail(self._offset(node), _unsupported(node))
        result: sp.Expr = method(node, depth + 1)
        return result

    def visit_Constant(self, node: ast.Constant, depth: int) -> sp.Expr:
        value = node.value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise _Fail(self._offset(node), f"unsupported literal {ast.unparse(node)}")
        segment = ast.get_source_segment(self.text.strip(" \t\r\n"), node) or repr(value)
        return _number(segment.replace("_", ""), self._offset(node))

    def visit_Name(self, node: ast.Name, depth: int) -> sp.Expr:
        name = node.id
        if name in self.scope:
            return self.scope[name]
        if name in CONSTANTS:
            return CONSTANTS[name]
        offset = self._offset(node)
        if name in FUNCTIONS:
            raise _Fail(offset, f"'{name}' is a function: call it as {name}(...)")
        if self.unknown is not None:
            why = self.unknown(name)
            if why:
                raise _Fail(offset, why)
        hint = suggest(name, [*self.scope, *CONSTANTS])
        raise _Fail(offset, f"undefined name '{name}'{hint}")

    def visit_UnaryOp(self, node: ast.UnaryOp, depth: int) -> sp.Expr:
        operand = self.visit(node.operand, depth)
        if isinstance(node.op, ast.USub):
            return -operand
        if isinstance(node.op, ast.UAdd):
            return operand
        raise _Fail(self._offset(node), _unsupported(node))

    def visit_BinOp(self, node: ast.BinOp, depth: int) -> sp.Expr:
        left = self.visit(node.left, depth)
        right = self.visit(node.right, depth)
        op = node.op
        if isinstance(op, ast.Add):
            result = left + right
        elif isinstance(op, ast.Sub):
            result = left - right
        elif isinstance(op, ast.Mult):
            result = left * right
        elif isinstance(op, ast.Div):
            if right == 0:
                raise _Fail(self._offset(node.right), "division by zero")
            result = left / right
        elif isinstance(op, ast.Pow):
            result = self._power(node, left, right)
        else:
            raise _Fail(self._offset(node), _unsupported(node))
        return result

    def _power(self, node: ast.BinOp, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        if exponent.is_Number:
            if abs(exponent) > MAX_EXPONENT:
                raise _Fail(
                    self._offset(node.right), f"exponent is larger than {MAX_EXPONENT}"
                )
            if exponent.is_Integer and abs(exponent) > MAX_SUM_POWER and base.is_Add:
                raise _Fail(
                    self._offset(node.right),
                    f"a sum may be raised to an integer power of at most {MAX_SUM_POWER}",
                )
            if base == 0 and exponent.is_negative:
                raise _Fail(self._offset(node), "division by zero (zero to a negative power)")
        if base.is_Number and exponent.is_Number and abs(base) > 1 and abs(exponent) > 1:
            digits = float(abs(exponent)) * len(str(abs(sp.Integer(int(abs(base))))))
            if digits > 2 * MAX_DIGITS:
                raise _Fail(self._offset(node), "number is too large")
        return sp.Pow(base, exponent)

    def visit_Call(self, node: ast.Call, depth: int) -> sp.Expr:
        func = node.func
        offset = self._offset(node)
        if not isinstance(func, ast.Name):
            raise _Fail(offset, "only named functions can be called, like sin(x)")
        name = func.id
        if node.keywords:
            raise _Fail(offset, f"{name}() takes no keyword arguments")
        if any(isinstance(a, ast.Starred) for a in node.args):
            raise _Fail(offset, f"{name}() takes no starred arguments")
        if name == "diff":
            return self._diff(node, depth)
        if name not in FUNCTIONS:
            if name in self.scope:
                raise _Fail(offset, f"'{name}' is not a function")
            hint = suggest(name, [*FUNCTIONS, "diff"])
            raise _Fail(offset, f"unsupported function '{name}'{hint}")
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
        return result

    def _diff(self, node: ast.Call, depth: int) -> sp.Expr:
        offset = self._offset(node)
        args = node.args
        if len(args) not in (2, 3):
            raise _Fail(offset, "diff() takes an expression and the time: diff(expr, t)")
        if not (isinstance(args[1], ast.Name) and args[1].id == self.time_name):
            raise _Fail(
                self._offset(args[1]),
                f"diff() differentiates with respect to time only: diff(expr, {self.time_name})",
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
            raise _Fail(offset, "diff() is not allowed here")
        result = self.visit(args[0], depth)
        for _ in range(order):
            result = self.time_derivative(result)
        return result

    def visit_Compare(self, node: ast.Compare, depth: int) -> sp.Expr:
        raise _Fail(
            self._offset(node),
            "comparisons are not expressions: write 'f' for the constraint f = 0",
        )


def _number(text: str, offset: int) -> sp.Expr:
    match = _NUMBER.match(text)
    if not match or not (match.group(1) or match.group(2)):
        raise _Fail(offset, f"unsupported number '{text}'")
    digits = len(match.group(1)) + len(match.group(2))
    if digits > MAX_DIGITS:
        raise _Fail(offset, f"number has more than {MAX_DIGITS} digits")
    if match.group(3) is not None and abs(int(match.group(3))) > MAX_EXPONENT:
        raise _Fail(offset, f"number's exponent is larger than {MAX_EXPONENT}")
    return sp.Rational(text)  # exact: 0.5 is 1/2, so output shows 1/2, not 0.5


def _rewrite_caret(text: str) -> tuple[str, list[int]]:
    out: list[str] = []
    offsets: list[int] = []
    for i, char in enumerate(text):
        if char == "^":
            out.append("**")
            offsets.extend((i, i))
        else:
            out.append(char)
            offsets.append(i)
    offsets.append(len(text))
    return "".join(out), offsets


def _check_depth(text: str, offsets: list[int]) -> None:
    depth = 0
    for i, char in enumerate(text):
        if char in "([{":
            depth += 1
            if depth > MAX_DEPTH:
                raise _Fail(offsets[i], f"expression is nested deeper than {MAX_DEPTH}")
        elif char in ")]}":
            depth -= 1


def _syntax_message(error: SyntaxError) -> str:
    msg = (error.msg or "invalid syntax").removeprefix("invalid syntax. ")
    if msg.startswith("invalid syntax"):
        return "syntax error in expression"
    return f"syntax error in expression: {msg}"


_DESCRIPTIONS = {
    "Attribute": "attribute access ('.')",
    "Subscript": "indexing ('[...]')",
    "Lambda": "lambda",
    "BoolOp": "'and'/'or'",
    "IfExp": "'if ... else'",
    "List": "lists",
    "Tuple": "tuples",
    "Dict": "dicts",
    "Set": "sets",
    "ListComp": "comprehensions",
    "GeneratorExp": "comprehensions",
    "JoinedStr": "strings",
    "NamedExpr": "':='",
    "Await": "await",
    "Starred": "'*'",
    "Slice": "slices",
}


def _unsupported(node: ast.AST) -> str:
    if isinstance(node, ast.UnaryOp):
        return f"unsupported operator '{ast.unparse(node)[:1]}'"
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
