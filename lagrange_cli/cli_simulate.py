"""The commands ``lagrange simulate``, ``lagrange codegen`` and ``lagrange animate``.

Options in, calls to :mod:`~lagrange_cli.numeric`, :mod:`~lagrange_cli.simulate`,
:mod:`~lagrange_cli.codegen` and :mod:`~lagrange_cli.animate`, data out. SymPy, NumPy, SciPy
and matplotlib are imported inside the commands, so ``lagrange --help`` stays fast.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from . import limits
from .cli import EXIT_CODES_HELP, emit, report_errors, timeout_option, warn
from .errors import InputError, Location

if TYPE_CHECKING:
    from .mechanics import Derivation

_SOLVE = click.option(
    "--solve",
    type=click.Choice(["auto", "always", "never"]),
    default="auto",
    show_default=True,
    help="Explicit accelerations, or 'never': solve M q̈ = F numerically at each step.",
)
_SET = click.option(
    "--set",
    "assignments",
    multiple=True,
    metavar="NAME=VALUE",
    help="Set a parameter's value (repeatable), e.g. --set k=50.",
)
_INITIAL = click.option(
    "--initial",
    "initial",
    multiple=True,
    metavar="NAME=VALUE",
    help="Set an initial coordinate or velocity (repeatable), e.g. --initial theta=0.3.",
)
_OUTPUT = click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, allow_dash=True),
    default=None,
    help="Write to PATH (atomically) instead of stdout.",
)
_FILE = click.argument("file", type=click.Path(dir_okay=False, allow_dash=True))


def _derive(file: str, solve: str) -> Derivation:
    from .degenerate import coordinate_warnings
    from .mechanics import derive
    from .model import load_system

    system = load_system(file)
    for diagnostic in coordinate_warnings(system):  # coordinates without inertia, named
        click.echo(str(diagnostic), err=True)
    derivation = derive(system, solve=solve)
    where = "<stdin>" if file == "-" else file
    for note in _notes(derivation):
        warn(where, note)
    return derivation


def _notes(derivation: Derivation) -> list[str]:
    """The derivation's notes as the numerical commands print them."""
    out = []
    for note in derivation.notes:
        if derivation.solve_status == "skipped":
            note = (
                "the system is large: solving M q̈ = F numerically at each step"
                " (--solve always for explicit accelerations)"
            )
        out.append(note)
    return out


@click.command(epilog=EXIT_CODES_HELP)
@_FILE
@click.option("--t-end", type=float, default=10.0, show_default=True, help="End time.")
@click.option("--dt", type=float, default=0.01, show_default=True, help="Output sample step.")
@_SET
@_INITIAL
@click.option(
    "--method",
    type=click.Choice(["DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA"]),
    default="DOP853",
    show_default=True,
    help="solve_ivp method (Radau or BDF for stiff systems).",
)
@click.option("--rtol", type=float, default=1e-11, show_default=True, help="Relative tolerance.")
@click.option("--atol", type=float, default=1e-12, show_default=True, help="Absolute tolerance.")
@_SOLVE
@click.option(
    "--backend",
    type=click.Choice(["auto", "c", "numpy"]),
    default="auto",
    show_default=True,
    help="Right-hand side compiled from the generated C (cached; 'auto' falls back to NumPy,"
    " with a note, where there is no C compiler) or generated Python with NumPy.",
)
@_OUTPUT
@click.option(
    "--plot",
    "plot_path",
    is_flag=False,
    flag_value="",
    default=None,
    metavar="[PNG]",
    help="Plot coordinates, phase portrait and paths to PNG (no value: show a window).",
)
@report_errors
@timeout_option
def simulate(
    file: str,
    t_end: float,
    dt: float,
    assignments: tuple[str, ...],
    initial: tuple[str, ...],
    method: str,
    rtol: float,
    atol: float,
    solve: str,
    backend: str,
    output: str | None,
    plot_path: str | None,
) -> None:
    """Integrate the equations of motion of FILE and write t, q, q_dot, energy as CSV.

    The output format follows the extension of -o: .csv (default, also stdout), .json, .npz.
    Parameters and initial state come from the file; missing velocities are 0. A summary
    (steps, energy drift, constraint drift) goes to stderr.
    """
    from . import simulate as sim

    for name, value in (("--rtol", rtol), ("--atol", atol)):
        if not value > 0:
            raise InputError(Location(name), f"the tolerance must be positive, not {value:g}")
    if plot_path == "":
        import os

        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise InputError(Location("--plot"), "no display to show a window: give a file")
    where = "<stdin>" if file == "-" else file
    result = None
    if backend != "numpy" and plot_path is None:  # a file simulated before: no SymPy at all
        from .simcache import recall

        recalled = recall(file, solve, assignments, initial)
        if recalled is not None:
            fast: Any = recalled.model  # the attributes of a Model that simulating reads
            try:
                result = sim.simulate(fast, recalled.y0, t_end, dt, method=method, rtol=rtol,
                                      atol=atol)  # fmt: skip
            except (AttributeError, NotImplementedError):  # it needs what only a derivation has
                result = None
            except InputError:
                for note in recalled.warnings:
                    warn(where, note)
                raise
            else:
                for note in recalled.warnings:
                    warn(where, note)
    if result is None:
        from . import numeric

        derivation = _derive(file, solve)
        system = derivation.system
        values = numeric.resolve_parameters(
            system, assignments, needed=numeric.needed_parameters(derivation)
        )
        y0 = numeric.resolve_initial(system, initial)
        with limits.phase("compiling the right-hand side"):
            model = numeric.build_model(derivation, values, backend=backend)
        for note in model.notes:
            warn(where, note)
        if model.library is not None:
            from .simcache import remember

            remember(derivation, solve, model.library, _notes(derivation))
        with limits.phase("integrating the motion"):
            result = sim.simulate(model, y0, t_end, dt, method=method, rtol=rtol, atol=atol)
    for message in result.messages:
        warn(where, message)
    with limits.phase("writing the result"):
        text = sim.write_result(result, output)
    if text is not None:
        click.echo(text, nl=False)
    if plot_path is not None:
        with limits.phase("plotting"):
            sim.plot(result, plot_path or None)
    click.echo(result.summary(), err=True)


@click.command(epilog=EXIT_CODES_HELP)
@_FILE
@click.option(
    "--lang",
    "language",
    type=click.Choice(["python", "c", "octave", "julia", "js"]),
    required=True,
    help="Target language.",
)
@_SOLVE
@_OUTPUT
@report_errors
@timeout_option
def codegen(file: str, language: str, solve: str, output: str | None) -> None:
    """Emit the ODE right-hand side rhs(t, y, params) of FILE in a programming language.

    The state order is y = (q..., q_dot...), documented in the header comment; helpers give
    the file's parameters and initial state. Octave output is a function file for ode45,
    named after -o's file name.
    """
    from .codegen import generate

    derivation = _derive(file, solve)
    name = ""
    if language == "octave" and output not in (None, "-"):
        name = Path(str(output)).stem
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name):
            raise InputError(
                Location(str(output)),
                f"an Octave function file must be named like a function, not '{name}'",
            )
    with limits.phase("generating code"):
        text = generate(derivation, language, name=name)
    emit(text, output)


@click.command(epilog=EXIT_CODES_HELP)
@_FILE
@_SET
@_INITIAL
@_SOLVE
@_OUTPUT
@report_errors
@timeout_option
def animate(
    file: str,
    assignments: tuple[str, ...],
    initial: tuple[str, ...],
    solve: str,
    output: str | None,
) -> None:
    """Write one self-contained HTML page that animates FILE in the browser.

    The page integrates the generated JavaScript right-hand side with RK4 and draws every
    body, its rod or spring and a trail; sliders change parameters and initial values.
    """
    from .animate import NOTHING_TO_DRAW, page

    derivation = _derive(file, solve)
    if not derivation.system.bodies:
        warn("<stdin>" if file == "-" else file, NOTHING_TO_DRAW)
    with limits.phase("generating the page"):
        text = page(derivation, assignments, initial)
    emit(text, output)
