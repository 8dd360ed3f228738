"""The command ``lagrange modes``: equilibria, stability, linearization and normal modes.

Options in, a call to :func:`lagrange_cli.modes.analyse`, the derivation and its analysis out
through :func:`lagrange_cli.render.render` in every format. ``--about`` values are read with
the safe expression parser (numbers, parameters, ``pi``; never ``eval``). SymPy, NumPy and
SciPy are imported inside the command, so ``lagrange --help`` stays fast.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import click

from . import limits
from .cli import (
    EXIT_CODES_HELP,
    display_name,
    emit,
    output_format,
    output_options,
    output_width,
    report_errors,
    timeout_option,
    warn,
)
from .errors import Diagnostic, InputError, Location


def split_assignments(text: str) -> list[tuple[str, int]]:
    """``theta=0,l=l0+m*g/k`` → its items and their offsets (commas inside brackets kept)."""
    items: list[tuple[str, int]] = []
    depth = 0
    start = 0
    for i, c in enumerate(text):
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif c == "," and depth == 0:
            items.append((text[start:i], start))
            start = i + 1
    items.append((text[start:], start))
    return [(item, offset) for item, offset in items if item.strip()]


def _columns(where: str, first: int) -> Callable[[int], Location]:
    """Locations of the characters of an option value whose first character is column ``first``."""
    return lambda offset: Location(where, 1, first + offset)


def parse_about(items: Sequence[str], derivation: Any) -> dict[Any, Any]:
    """The point of ``--about NAME=EXPR[,NAME=EXPR...]``: coordinate symbol → expression."""
    from .expressions import parse_expression, suggest

    s = derivation.state
    coordinates = {q.name: q for q in s.q}
    scope = {p.name: p.symbol for p in derivation.system.parameters}
    point: dict[Any, Any] = {}
    problems: list[Diagnostic] = []
    for option in items:
        for item, offset in split_assignments(option):
            where = Location(f"--about {option}", 1, offset + 1)
            name, sep, text = item.partition("=")
            if not sep or not name.strip():
                problems.append(
                    Diagnostic(where, "expected COORDINATE=VALUE, e.g. --about theta=0")
                )
                continue
            name = name.strip()
            if name not in coordinates:
                hint = suggest(name, sorted(coordinates))
                problems.append(Diagnostic(where, f"'{name}' is not a coordinate{hint}"))
                continue
            if coordinates[name] in point:
                problems.append(Diagnostic(where, f"'{name}' is given twice"))
                continue
            try:
                value = parse_expression(
                    text, scope, _columns(f"--about {option}", offset + len(item) - len(text) + 1)
                )
            except InputError as error:
                problems.extend(error.diagnostics)
                continue
            point[coordinates[name]] = value
    if problems:
        raise InputError(problems)
    return point


def parse_settings(assignments: Sequence[str], system: Any) -> dict[Any, Any]:
    """``--set NAME=VALUE`` as exact numbers substituted for parameters (symbol → number)."""
    import sympy as sp

    from .numeric import parse_assignments, resolve_parameters

    items = [piece for a in assignments for piece, _ in split_assignments(a)]
    resolve_parameters(system, items, needed=set())  # checks names and signs
    by_name = {p.name: p.symbol for p in system.parameters}
    return {
        by_name[name]: sp.Rational(repr(value)) if value != int(value) else sp.Integer(int(value))
        for name, value, _ in parse_assignments(items, "--set")
    }


@click.command(epilog=EXIT_CODES_HELP)
@click.argument("file", type=click.Path(dir_okay=False, allow_dash=True))
@click.option(
    "--about",
    multiple=True,
    metavar="Q=EXPR[,Q=EXPR...]",
    help="Linearize about this equilibrium (repeatable), e.g. --about theta=0,l=l0+m*g/k."
    " Default: the first stable equilibrium found.",
)
@click.option(
    "--set",
    "assignments",
    multiple=True,
    metavar="NAME=VALUE",
    help="Give a parameter a value (repeatable), substituted before solving, e.g. --set k=50.",
)
@output_options
@report_errors
@timeout_option
def modes(
    file: str,
    about: tuple[str, ...],
    assignments: tuple[str, ...],
    fmt: str | None,
    as_latex: bool,
    standalone: bool,
    output: str | None,
    width: str | None = None,
) -> None:
    """Equilibria of FILE, their stability, and the normal modes about one of them.

    Equilibria solve ∂U_eff/∂q = 0 at rest (U_eff = −L(q, q̇ = 0)), symbolically where
    possible, else numerically from the parameter values; the linearization
    M₀ δq̈ + C₀ δq̇ + K₀ δq = 0 and the modes det(K₀ − ω² M₀) = 0 are given about the
    equilibrium chosen with --about (or the first stable one). FILE may be - (stdin).
    """
    fmt = output_format(fmt, as_latex, standalone)
    line_width = output_width(width, fmt, output)

    from .mechanics import derive
    from .model import load_system
    from .modes import NotAnEquilibrium, analyse, sections
    from .render import render

    system = load_system(file)
    settings = parse_settings(assignments, system)
    derivation = derive(system)
    where = display_name(file)
    for note in derivation.notes:
        warn(where, note)
    point = parse_about(about, derivation) if about else None
    try:
        with limits.phase("finding the equilibria and normal modes"):
            analysis = analyse(derivation, about=point, settings=settings)
    except NotAnEquilibrium as error:
        raise InputError(Location("--about " + ",".join(about)), str(error)) from None
    with limits.phase("printing the analysis"):
        text = render(
            derivation,
            fmt,
            standalone=standalone,
            sections=sections(analysis, fmt),
            width=line_width,
        )
    emit(text, output)
