"""parse_expression: what each form means, and the exact message and offset for each bad form.

Offsets are shown as columns of a one-line file ``e`` (column = offset + 1), so the expected
strings read like the CLI's output.
"""

from __future__ import annotations

import math
from typing import Any

import pytest
import sympy as sp

from lagrange_cli import expressions
from lagrange_cli.errors import InputError, Location
from lagrange_cli.expressions import (
    MAX_DEPTH,
    expression_depth,
    expression_size,
    names_in,
    parse_expression,
    to_float,
)
from lagrange_cli.symbols import FUNCTIONS, State

STATE = State.make("t", ["x", "y"])
t, x, y = STATE.time, *STATE.q
x_dot, y_dot = STATE.qd
x_ddot = STATE.qdd[0]
a, b, c, m, w = sp.symbols("a b c m w", positive=True)
SCOPE: dict[str, sp.Expr] = {**STATE.names(), "a": a, "b": b, "c": c, "m": m, "w": w}


def where(offset: int) -> Location:
    return Location("e", 1, offset + 1)


def parse(text: str, scope: dict[str, sp.Expr] | None = None, **kw: Any) -> sp.Expr:
    return parse_expression(
        text, SCOPE if scope is None else scope, where, time_derivative=STATE.dt, **kw
    )


def error(text: str, scope: dict[str, sp.Expr] | None = None, **kw: Any) -> str:
    with pytest.raises(InputError) as caught:
        parse(text, scope, **kw)
    (d,) = caught.value.diagnostics
    return str(d).removeprefix("e:1:")


# -- what valid forms mean -------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("a + b^2", a + b**2),
        ("2^3^2", sp.Integer(512)),
        ("2**3**2", sp.Integer(512)),
        ("(2^3)^2", sp.Integer(64)),
        ("-a^2", -(a**2)),
        ("(-a)^2", a**2),
        ("-a*b", -a * b),
        ("a - -b", a + b),
        ("+a", a),
        ("a/b/c", a / (b * c)),
        ("a - b + c", a - b + c),
        ("a*b^-1", a / b),
        ("0.5", sp.Rational(1, 2)),
        ("0.1 + 0.2", sp.Rational(3, 10)),
        ("1e3", sp.Integer(1000)),
        ("2.5e-2", sp.Rational(1, 40)),
        (".5", sp.Rational(1, 2)),
        ("5.", sp.Integer(5)),
        ("1_000", sp.Integer(1000)),
        ("pi", sp.pi),
        ("exp(1)", sp.E),
        ("exp(1)^x", sp.exp(x)),
        ("x_dot*t", x_dot * t),
        ("  a +\n b  ", a + b),
        ("a\t*\tb", a * b),
        ("sqrt(4)", sp.Integer(2)),
        ("atan2(y, x)", sp.atan2(y, x)),
        ("Abs(x)*sign(x)", sp.Abs(x) * sp.sign(x)),
    ],
)
def test_valid_forms(text: str, value: sp.Expr) -> None:
    result = parse(text)
    assert result == value
    assert sp.srepr(result) == sp.srepr(value)  # exactly, not just numerically


def test_rationals_are_exact() -> None:
    assert parse("0.1").is_Rational
    assert parse("1.25*x") == sp.Rational(5, 4) * x
    assert not parse("0.3*x - 3*x/10")  # exact arithmetic: no 1e-17 left over


def test_a_long_sum_is_not_too_deep() -> None:
    terms = [f"a*x^{i % 10}*y^{i // 10}" for i in range(100)]  # more terms than MAX_DEPTH
    assert len(terms) > MAX_DEPTH
    expected = sum((a * x ** (i % 10) * y ** (i // 10) for i in range(100)), sp.S.Zero)
    assert parse(" + ".join(terms)) == expected


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_every_whitelisted_function(name: str) -> None:
    function, arity = FUNCTIONS[name]
    args = ", ".join(["x", "y"][:arity])
    assert parse(f"{name}({args})") == function(*[x, y][:arity])  # type: ignore[operator]
    wrong = ", ".join(["x"] * (arity + 1))
    plural = "s" if arity != 1 else ""
    assert error(f"{name}({wrong})") == (
        f"1: error: {name}() takes {arity} argument{plural}, got {arity + 1}"
    )
    assert error(f"{name}()") == f"1: error: {name}() takes {arity} argument{plural}, got 0"


def test_diff_is_the_total_time_derivative() -> None:
    assert parse("diff(x, t)") == x_dot
    assert parse("diff(x^2*y, t)") == 2 * x * x_dot * y + x**2 * y_dot
    assert parse("diff(sin(w*t)*x, t)") == w * sp.cos(w * t) * x + sp.sin(w * t) * x_dot
    assert parse("diff(x, t, 2)") == x_ddot
    assert parse("diff(sin(w*t), t, 2)") == -(w**2) * sp.sin(w * t)
    assert parse("diff(x_dot, t, 1)") == x_ddot
    assert parse("diff(a, t)") == 0


def test_diff_uses_the_systems_time_name() -> None:
    state = State.make("s", ["q"])
    scope: dict[str, sp.Expr] = dict(state.names())
    got = parse_expression("diff(q^2, s)", scope, where, time_derivative=state.dt, time_name="s")
    assert got == 2 * state.q[0] * state.qd[0]


# -- invalid forms: exact message and column -----------------------------------------------------
@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "1: error: expression is empty"),
        ("   ", "1: error: expression is empty"),
        ("k*x", "1: error: undefined name 'k'"),
        ("a + xx", "5: error: undefined name 'xx' (did you mean 'x'?)"),
        ("a + x_dto", "5: error: undefined name 'x_dto' (did you mean 'x_dot'?)"),
        ("a*sin", "3: error: 'sin' is a function: call it as sin(...)"),
        ("foo(x)", "1: error: unsupported function 'foo' (the functions are sin, cos, tan, sec,"
                   " csc, cot, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, Abs,"
                   " sign and diff)"),
        ("a + sinh(x) + coss(x)", "15: error: unsupported function 'coss' (did you mean 'cos'?)"),
        ("a(x)", "1: error: 'a' is not a function (a product needs '*')"),
        ("sin(x=1)", "1: error: sin() takes no keyword arguments"),
        ("sin(*x)", "1: error: sin() takes no starred arguments"),
        ("x.y(1)", "1: error: only named functions can be called, like sin(x)"),
        ("a + x.real", "5: error: attribute access ('.') not allowed in an expression"),
        ("a + x[0]", "5: error: indexing ('[...]') not allowed in an expression"),
        ("[x]", "1: error: lists not allowed in an expression"),
        ("{x}", "1: error: sets not allowed in an expression"),
        ("{x: 1}", "1: error: dicts not allowed in an expression"),
        ("x, y", "1: error: ',' separates nothing here: give one expression (a list is written"
                 " [a, b] in YAML)"),
        ("x if y else a", "1: error: 'if ... else' not allowed in an expression"),
        ("x and y", "1: error: 'and'/'or' not allowed in an expression"),
        ("not x", "1: error: unsupported operator 'not' (use + - * / ** or ^)"),
        ("~x", "1: error: unsupported operator '~' (use + - * / ** or ^)"),
        ("a % b", "3: error: unsupported operator '%' (use + - * / ** or ^)"),
        ("(a + b) // c", "9: error: unsupported operator '//' (use + - * / ** or ^)"),
        ("a @ b", "3: error: unsupported operator '@' (use + - * / ** or ^)"),
        ("a | b", "3: error: unsupported operator '|' (use + - * / ** or ^)"),
        ("a & b", "3: error: unsupported operator '&' (use + - * / ** or ^)"),
        ("a << b", "3: error: unsupported operator '<<' (use + - * / ** or ^)"),
        ("x < y", "3: error: comparisons are not expressions: write 'f' for the constraint f = 0"),
        ("x == y", "3: error: comparisons are not expressions: write 'f' for the constraint f = 0"),
        ("(x := 1)", "2: error: ':=' not allowed in an expression"),
        ("[i for i in x]", "1: error: comprehensions not allowed in an expression"),
        ("lambda: x", "1: error: lambda not allowed in an expression"),
        ("lambda x: x", "1: error: lambda not allowed in an expression"),
        ("E", "1: error: undefined name 'E' (Euler's number is written exp(1); a quantity E is"
              " declared as a parameter)"),
        ("I", "1: error: undefined name 'I'"),
        ("2*lambda +", "10: error: incomplete expression: nothing follows '+'"),
        ("lambda(x)", "1: error: unsupported function 'lambda' (the functions are sin, cos, tan,"
                      " sec, csc, cot, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt,"
                      " Abs, sign and diff)"),
        ("1j*x", "1: error: '1j' cannot appear in an expression (numbers, names and functions"
                 " only)"),
        ("None", "1: error: 'None' cannot appear in an expression (numbers, names and functions"
                 " only)"),
        ("0x1F", "1: error: unsupported number '0x1F' (write decimal numbers, like 0.5 or 1e3)"),
        ("x = 1", "3: error: '=' is not allowed: give an expression (for a constraint a = b,"
                  " write a - b)"),
    ],
)  # fmt: skip
def test_unsupported_forms(text: str, message: str) -> None:
    assert error(text) == message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a*x^2/", "6: error: incomplete expression: nothing follows '/'"),
        ("a +  ", "3: error: incomplete expression: nothing follows '+'"),
        ("a**", "2: error: incomplete expression: nothing follows '**'"),
        ("a^", "2: error: incomplete expression: nothing follows '^'"),
        ("a +* b", "4: error: syntax error in expression at '*'"),
        ("a ^* b", "4: error: syntax error in expression at '*'"),
        ("2 x", "3: error: syntax error in expression at 'x' (a missing '*'?)"),
        ("m g", "3: error: syntax error in expression at 'g' (a missing '*'?)"),
        ("a (b", "3: error: '(' is never closed"),
        ("sin(x", "4: error: '(' is never closed"),
        ("a + b)", "6: error: unmatched ')'"),
        ("2x", "1: error: invalid number (a product needs '*', as in 2*x)"),
        ("07", "1: error: a number may not start with 0 (write 7, not 07)"),
        ("x;y", "2: error: syntax error in expression at ';'"),
        ("  a +\n *b", "8: error: syntax error in expression at '*'"),
    ],
)
def test_syntax_errors_point_at_the_character(text: str, message: str) -> None:
    assert error(text) == message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a + 'b'", "5: error: quotes cannot appear inside an expression"),
        ('a + "b"', "5: error: quotes cannot appear inside an expression"),
        ("a # b", "3: error: '#' cannot appear in an expression (a YAML comment needs a space"
                  " before '#')"),
        ("a \\ b", "3: error: '\\' cannot appear in an expression"),
        ("a + $x$", "5: error: '$' cannot appear in an expression (write plain names: theta, not"
                    " $\\theta$)"),
        ("a + θ", "5: error: character 'θ' (U+03B8) cannot appear in an expression: names are"
                  " ASCII, write 'theta'"),
        ("Ω*a", "1: error: character 'Ω' (U+03A9) cannot appear in an expression: names are"
                " ASCII, write 'Omega'"),
        ("a − b", "3: error: character '−' (U+2212) cannot appear in an expression: write '-'"),
        ("a·b", "2: error: character '·' (U+00B7) cannot appear in an expression: write '*'"),
        ("x²", "2: error: character '²' (U+00B2) cannot appear in an expression: write '**2'"),
        ("a\x0cb", "2: error: character U+000C cannot appear in an expression"),
        ("ａ", "1: error: character 'ａ' (U+FF41) cannot appear in an expression"),
    ],
)  # fmt: skip
def test_characters_outside_the_language(text: str, message: str) -> None:
    assert error(text) == message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a/0", "3: error: division by zero"),
        ("a/(x - x)", "3: error: division by zero"),
        ("a/(2*x - x - x)", "3: error: division by zero"),
        ("a/(0.5 - 1/2)", "3: error: division by zero"),
        ("0^-1", "1: error: division by zero (zero to a negative power)"),
        ("x + 0**(-2)", "5: error: division by zero (zero to a negative power)"),
        ("log(0)", "1: error: log(0) is not finite"),
        ("x*log(x - x)", "3: error: log(0) is not finite"),
        ("atan2(0, 0)", "1: error: atan2(0, 0) is undefined"),
        ("tan(pi/2)", "1: error: tan() is not finite at this argument"),
        ("cot(0)", "1: error: cot() is not finite at this argument"),
        ("sqrt(-1)", "1: error: the value is not a real number"),
        ("x + log(-2)", "5: error: the value is not a real number"),
        ("asin(2)", "1: error: the value is not a real number"),
        ("(-8)^(1/3)", "1: error: the value is not a real number"),
    ],
)
def test_division_by_zero_and_values_that_are_not_real(text: str, message: str) -> None:
    assert error(text) == message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x**99999", "4: error: exponent is larger than 100"),
        ("x^101", "3: error: exponent is larger than 100"),
        ("x^-101", "3: error: exponent is larger than 100"),
        ("x**(10**3)", "4: error: exponent is larger than 100"),
        ("x**exp(5)", "4: error: exponent is larger than 100"),
        ("2**2**2**2**2", "4: error: exponent is larger than 100"),
        ("9**9**9", "4: error: exponent is larger than 100"),
        ("(a+b+c)**1000", "10: error: a sum may be raised to an integer power of at most 12"),
        ("(a+b)^13", "7: error: a sum may be raised to an integer power of at most 12"),
        ("(a+b)^12*(a+b)^12", "10: error: a sum may be raised to an integer power of at most 12"
                              " (powers of the same sum are combined)"),
        ("((x^60)^2)", "9: error: exponent is larger than 100 (powers are combined)"),
        ("99^100*x", "1: error: number is too large"),
        ("2^100*2^100*2^100*2^100*2^100", "1: error: number is too large"),
        ("10^70*10^70*x", "1: error: number is too large"),
        ("1" * 41, "1: error: number has more than 40 digits"),
        ("x + " + "9" * 5000, "5: error: number has more than 40 digits"),
        ("0." + "1" * 40, "1: error: number has more than 40 digits"),
        ("1e101*x", "1: error: number's exponent is larger than 100"),
        ("x*1e" + "9" * 5000, "3: error: number's exponent is larger than 100"),
        ("0x" + "f" * 5000, "1: error: unsupported number '0xfffffffffffffffffff...' (write"
                            " decimal numbers, like 0.5 or 1e3)"),
        ("a" * 5000, "1: error: undefined name '" + "a" * 61 + "...'"),
        ("1e-101*x", "1: error: number's exponent is larger than 100"),
        ("exp(1000)", "1: error: number is too large (beyond floating point range)"),
        ("x*exp(exp(exp(100)))", "7: error: number is too large (beyond floating point range)"),
        ("cosh(800)*x", "1: error: number is too large (beyond floating point range)"),
        ("(" * 61 + "x" + ")" * 61, "61: error: expression is nested deeper than 60"),
        ("(" * 1000 + "x" + ")" * 1000, "61: error: expression is nested deeper than 60"),
        ("sin(" * 61 + "x" + ")" * 61, "244: error: expression is nested deeper than 60"),
        ("x" + "**x" * 70, "181: error: expression is nested deeper than 60"),
        ("x" * 10_001, "1: error: expression is longer than 10000 characters"),
    ],
)  # fmt: skip
def test_sizes_are_bounded(text: str, message: str) -> None:
    assert error(text) == message


@pytest.mark.timeout(20)
def test_pathological_texts_are_refused_quickly() -> None:
    for text in ["-" * 5000 + "x", "x" + "**x" * 3000, "+".join(["x"] * 4999), "(" * 5000]:
        with pytest.raises(InputError):
            parse(text)


def test_the_number_of_parts_is_bounded() -> None:
    text = "+".join(["x*a"] * 2000)  # 6000 nodes, under the length limit
    assert len(text) < expressions.MAX_LENGTH
    assert error(text) == f"6665: error: expression has more than {expressions.MAX_NODES} parts"


def test_definitions_cannot_grow_an_expression_without_bound() -> None:
    big = sp.Add(*[sp.Mul(a, s, evaluate=False) for s in sp.symbols("s0:17000")], evaluate=False)
    scope = {**SCOPE, "d": big}
    assert error("a + d", scope) == (
        "5: error: expression grows beyond 50000 terms once definitions are substituted (here, 'd')"
    )
    deep = x
    for _ in range(120):
        deep = sp.sin(deep)
    assert error("a + d", {**SCOPE, "d": deep}) == (
        "5: error: expression nests deeper than 100 levels once definitions are substituted"
        " (here, 'd')"
    )


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("diff(x)", "1: error: diff() takes an expression and the time: diff(expr, t)"),
        ("diff(x, t, 2, 3)", "1: error: diff() takes an expression and the time: diff(expr, t)"),
        ("diff(x, y)", "9: error: diff() differentiates with respect to time only: diff(expr, t)"),
        ("diff(x, 2*t)", "9: error: diff() differentiates with respect to time only:"
                         " diff(expr, t)"),
        ("diff(x, t, 3)", "12: error: the order of diff() must be 1 or 2"),
        ("diff(x, t, 1.0)", "12: error: the order of diff() must be 1 or 2"),
        ("diff(x, t, n)", "12: error: the order of diff() must be 1 or 2"),
    ],
)  # fmt: skip
def test_diff_misuse(text: str, message: str) -> None:
    assert error(text) == message


def test_diff_needs_a_time_derivative() -> None:
    with pytest.raises(InputError) as caught:
        parse_expression("diff(x, t)", SCOPE, where)
    assert str(caught.value) == "e:1:1: error: diff() is not allowed here (a number is expected)"


def test_unknown_callback_explains_a_name() -> None:
    def unknown(name: str) -> str | None:
        return f"'{name}' is defined later" if name == "later" else None

    assert error("a + later", unknown=unknown) == "5: error: 'later' is defined later"
    assert error("a + other", unknown=unknown) == "5: error: undefined name 'other'"


# -- helpers -------------------------------------------------------------------------------------
def test_to_float_agrees_with_math() -> None:
    cases = {
        sp.sin(sp.Rational(1, 3)): math.sin(1 / 3),
        sp.sec(sp.Integer(2)): 1 / math.cos(2),
        sp.csc(sp.Integer(2)): 1 / math.sin(2),
        sp.cot(sp.Integer(2)): math.cos(2) / math.sin(2),
        sp.atan2(sp.Integer(1), sp.Integer(-3)): math.atan2(1, -3),
        sp.sqrt(2) * sp.pi: math.sqrt(2) * math.pi,
        sp.exp(sp.Integer(3)) - sp.E**2: math.exp(3) - math.e**2,
        sp.Abs(sp.log(sp.Rational(1, 5))): abs(math.log(0.2)),
        sp.sign(-sp.pi): -1.0,
        sp.Rational(7, 3) ** sp.Rational(5, 2): (7 / 3) ** 2.5,
        sp.tanh(sp.Integer(1)) + sp.acos(sp.Rational(1, 3)): math.tanh(1) + math.acos(1 / 3),
    }
    for expr, value in cases.items():
        assert to_float(expr) == pytest.approx(value, rel=1e-15), expr


def test_to_float_overflow_and_complex() -> None:
    assert to_float(sp.exp(sp.Integer(10) ** 4, evaluate=False)) == math.inf
    assert to_float(sp.Integer(10) ** 400) == math.inf
    with pytest.raises(ValueError):
        to_float(sp.I)
    with pytest.raises(ValueError):
        to_float(sp.acos(sp.Integer(2)))
    with pytest.raises(TypeError):
        to_float(sp.gamma(sp.Rational(1, 3)))


def test_tree_measures() -> None:
    assert expression_size(x) == 1
    assert expression_size(x + a * y) == 5  # Add(x, Mul(a, y))
    assert expression_depth(x + a * y) == 3
    assert expression_size(sp.Add(*sp.symbols("s0:100")), limit=10) == 11  # stops early


def test_names_in_reads_names_without_evaluating() -> None:
    assert names_in("a*x^2 + sin(b)") == {"a", "x", "b", "sin"}
    assert names_in("(a +") == set()
    assert names_in("__import__('os')") == {"__import__"}
