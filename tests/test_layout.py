"""The layout layer: widths, break points, typography and escaping, with exact outputs."""

from __future__ import annotations

import pytest
import sympy as sp

from lagrange_cli.layout import Block, Document, Eq, LatexPrinter, TextPrinter, parse_width
from lagrange_cli.layout.breaking import Breaker
from lagrange_cli.layout.escape import latex_escape
from lagrange_cli.layout.math import Context, Style
from lagrange_cli.layout.metrics import latex_width, text_width

a, b, c, d, x, y = sp.symbols("a b c d x y")
theta, theta1, theta2 = sp.symbols("theta theta_1 theta_2")
m, l, g = sp.symbols("m l g")  # noqa: E741
theta_dot, theta_ddot = sp.symbols("theta_dot theta_ddot")


def test_widths_follow_computer_modern() -> None:
    assert latex_width("x") == pytest.approx(5.72 * 1.06)
    # a binary + gets a medium space (2.22 pt) on each side: a + b = 5.29·1.06 + 4.29·1.06 + 12.22
    assert latex_width("a + b") == pytest.approx((5.29 + 4.29) * 1.06 + 7.78 + 2 * 2.22)
    # a unary minus gets none
    assert latex_width("- a") == pytest.approx(7.78 + 5.29 * 1.06)
    # a superscript is set smaller than the base letter
    assert latex_width("a^{2}") < latex_width("a 2")
    # a fraction is as wide as its wider part
    assert latex_width("\\frac{a + b}{c}") == pytest.approx(latex_width("a + b") + 2.4)
    assert text_width("ab") == pytest.approx(5.00 + 5.56)


def test_width_names_and_points() -> None:
    assert parse_width("article") == 345.0
    assert parse_width("twocolumn") == 229.5
    assert parse_width("300pt") == parse_width("300") == 300.0
    with pytest.raises(ValueError, match="points or one of article, twocolumn, beamer"):
        parse_width("wide")


def test_typography() -> None:
    style = Style(True, Context(frozenset({"theta", "theta_1", "theta_2"})))
    assert style.expr(sp.sin(theta)) == "\\sin\\theta"
    assert style.expr(sp.cos(theta1 - theta2)) == "\\cos(\\theta_{1} - \\theta_{2})"
    assert style.expr(sp.sin(theta) ** 2) == "\\sin^{2}\\theta"
    assert style.expr(l**2 * m * theta_ddot) == "m l^{2} \\ddot{\\theta}"
    assert style.expr(m * l**2 * theta_dot**2 / 2) == "\\frac{1}{2} m l^{2} \\dot{\\theta}^{2}"
    assert style.expr(-g * sp.sin(theta) / l) == "- \\frac{g \\sin\\theta}{l}"
    text = Style(False, Context(frozenset({"theta"})))
    assert text.expr(l**2 * m * theta_ddot) == "m·l²·θ̈"


def test_a_long_sum_breaks_before_its_operators() -> None:
    style = Style(True)
    terms = sp.Add(*[sp.Symbol(f"a_{k}") * sp.sin(sp.Symbol(f"x_{k}")) for k in range(1, 9)])
    box = style.box(terms)
    breaker = Breaker(style, 150.0, 10.0)
    lines = breaker.lines(box, 140.0)
    assert lines == [
        (0, "a_{1} \\sin x_{1} + a_{2} \\sin x_{2} + a_{3} \\sin x_{3}"),
        (1, "+ a_{4} \\sin x_{4} + a_{5} \\sin x_{5}"),
        (1, "+ a_{6} \\sin x_{6} + a_{7} \\sin x_{7}"),
        (1, "+ a_{8} \\sin x_{8}"),
    ]
    for k, (level, text) in enumerate(lines):
        assert breaker.measure(text) <= (140.0 if k == 0 else breaker.room(level))


def test_a_long_fraction_becomes_a_prefactor_times_a_bracket() -> None:
    style = Style(True)
    numerator = sp.Add(*[sp.Symbol(f"a_{k}") * sp.Symbol(f"b_{k}") for k in range(1, 7)])
    box = style.box(numerator / (c * d))
    lines = Breaker(style, 120.0, 10.0).lines(box, 110.0)
    assert lines == [
        (0, "\\frac{1}{c d} \\Bigl[ a_{1} b_{1} + a_{2} b_{2} + a_{3} b_{3}"),
        (1, "+ a_{4} b_{4} + a_{5} b_{5} + a_{6} b_{6} \\Bigr]"),
    ]


def test_a_long_product_breaks_between_factors() -> None:
    style = Style(True)
    s1 = sp.Add(*[sp.Symbol(f"a_{k}") for k in range(1, 6)])
    s2 = sp.Add(*[sp.Symbol(f"b_{k}") for k in range(1, 6)])
    lines = Breaker(style, 120.0, 10.0).lines(style.box(s1 * s2 * x), 110.0)
    assert lines == [
        (0, "(a_{1} + a_{2} + a_{3} + a_{4} + a_{5})"),
        (1, "\\times \\Bigl( b_{1} + b_{2} + b_{3} + b_{4}"),
        (2, "+ b_{5} \\Bigr) x"),
    ]


def _document(rows: tuple[Eq, ...]) -> Document:
    return Document("demo", "Demo", (Block("Rows", rows),), coordinates=("x", "y"))


def test_a_matrix_too_wide_is_written_entry_by_entry() -> None:
    long = sp.Add(*[sp.Symbol(f"a_{k}") * sp.cos(sp.Symbol(f"x_{k}")) for k in range(1, 7)])
    matrix = sp.ImmutableMatrix([[long, b], [b, long]])
    latex = LatexPrinter(345.0).doprint(_document((Eq("M", matrix, label="M"),)))
    assert "pmatrix" not in latex
    assert "  M_{11} &= " in latex and "  M_{12} &= b" in latex and "  M_{22} &= " in latex
    assert "M_{21}" not in latex  # symmetric: said once
    assert "\\text{(}M_{ki} = M_{ik}\\text{)}" in latex
    short = LatexPrinter(345.0).doprint(_document((Eq("M", sp.ImmutableMatrix([[a, b], [b, c]])),)))
    assert "M &= \\begin{pmatrix} a & b \\\\ b & c \\end{pmatrix}" in short


def test_a_remark_stands_on_its_own_line() -> None:
    latex = LatexPrinter().doprint(_document((Eq("h", x**2, remark="\\text{(energy)}"),)))
    assert "  h &= x^{2} \\\\\n  &\\quad \\text{(energy)}\n" in latex
    assert "\\qquad" not in latex


def test_text_wraps_only_when_asked() -> None:
    terms = sp.Add(*[sp.Symbol(f"a_{k}") * sp.Symbol(f"b_{k}") for k in range(1, 12)])
    doc = _document((Eq("y", terms),))
    one_line = TextPrinter().doprint(doc)
    assert "  y = a₁·b₁ + a₁₀·b₁₀ + a₁₁·b₁₁ + a₂·b₂ + a₃·b₃" in one_line
    assert len(one_line.splitlines()) == 4
    wrapped = TextPrinter(40).doprint(doc).splitlines()
    assert wrapped[3:] == [
        "  y = a₁·b₁ + a₁₀·b₁₀ + a₁₁·b₁₁ + a₂·b₂",
        "        + a₃·b₃ + a₄·b₄ + a₅·b₅ + a₆·b₆",
        "        + a₇·b₇ + a₈·b₈ + a₉·b₉",
    ]


def test_escaping_for_latex() -> None:
    assert latex_escape("p_phi") == "p\\_phi"
    assert latex_escape("a | b") == "a \\textbar{} b"
    assert latex_escape("50% & #1 $ ~ ^ \\ {x}") == (
        "50\\% \\& \\#1 \\$ \\textasciitilde{} \\textasciicircum{} \\textbackslash{} \\{x\\}"
    )


def test_cli_width() -> None:
    from pathlib import Path

    from click.testing import CliRunner

    from lagrange_cli.cli import main

    path = str(Path(__file__).resolve().parent.parent / "systems" / "double_pendulum.yaml")
    runner = CliRunner()
    plain = runner.invoke(main, ["derive", path]).stdout  # not a terminal: one equation a line
    assert (
        "  θ̈₁ = (−m₂·(l₁·θ̇₁²·sin(2·θ₁ − 2·θ₂) + 2·l₂·θ̇₂²·sin(θ₁ − θ₂) + g·sin(θ₁ − 2·θ₂))" in plain
    )
    wrapped = runner.invoke(main, ["derive", path, "--width", "70"]).stdout.splitlines()
    assert "  L = (m₁ + m₂)·l₁²·θ̇₁²/2 + m₂·l₁·l₂·θ̇₁·θ̇₂·cos(θ₁ − θ₂) + m₂·l₂²·θ̇₂²/2" in wrapped
    assert "        + (m₁ + m₂)·g·l₁·cos(θ₁) + m₂·g·l₂·cos(θ₂)" in wrapped
    narrow = runner.invoke(main, ["derive", path, "--latex", "--width", "twocolumn"]).stdout
    wide = runner.invoke(main, ["derive", path, "--latex"]).stdout
    assert narrow.count("\\\\\n") > wide.count("\\\\\n")
    bad = runner.invoke(main, ["derive", path, "--latex", "--width", "wide"])
    assert bad.exit_code == 2
    assert "--width takes points or one of article, twocolumn, beamer, not 'wide'" in bad.stderr
    text = runner.invoke(main, ["derive", path, "--width", "article"])
    assert text.exit_code == 2 and "text takes a number of characters" in text.stderr
