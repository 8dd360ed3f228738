"""The command line: options in, calls to the library, text out and an exit status.

Exit status: 0 success; 1 a check found differences or a file failed in a batch; 2 bad input
or usage (``FILE:LINE:COL: error: message`` on stderr); 3 an internal error (one line; the
traceback with ``--traceback``); 4 stopped by ``--timeout``; 5 stopped by the memory bound
(:mod:`lagrange_cli.limits`); 130 interrupted. stdout carries only data; warnings, notes and
summaries go to stderr. SymPy is imported only inside commands that need it, so ``--help`` is fast.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar

import click

from . import __version__
from .errors import InputError

if TYPE_CHECKING:
    from .model import System

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_INPUT = 2
EXIT_INTERNAL = 3
EXIT_TIMEOUT = 4
EXIT_MEMORY = 5
EXIT_INTERRUPTED = 130

EXIT_CODES_HELP = (
    "Exit status: 0 success; 1 check failed or some file failed; 2 bad input or usage "
    "(FILE:LINE:COL: error: ...); 3 internal error; 4 timed out (--timeout); 5 out of memory "
    "(more than 2 GiB); 130 interrupted."
)

F = TypeVar("F", bound=Callable[..., Any])

#: Packages of the ``numerics`` extra: commands that need them say how to install them.
OPTIONAL_MODULES = frozenset({"numpy", "scipy", "matplotlib"})


def report_errors(function: F) -> F:
    """Turn exceptions into messages on stderr and exit statuses, in one place."""

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        context = click.get_current_context()
        traceback = bool(context.find_root().params.get("traceback"))
        from . import limits

        try:
            return function(*args, **kwargs)
        except limits.TimedOut as error:
            click.echo(f"{_where(kwargs)}: error: {error}", err=True)
            sys.exit(EXIT_TIMEOUT)
        except limits.OutOfMemory as error:
            click.echo(f"{_where(kwargs)}: error: {error}", err=True)
            sys.exit(EXIT_MEMORY)
        except MemoryError:
            message = limits.memory_message(limits.failed_phase())
            click.echo(f"{_where(kwargs)}: error: {message}", err=True)
            sys.exit(EXIT_MEMORY)
        except InputError as error:
            for diagnostic in error.diagnostics:
                click.echo(str(diagnostic), err=True)
            sys.exit(EXIT_INPUT)
        except click.exceptions.Exit:
            raise
        except click.ClickException:
            raise
        except KeyboardInterrupt:
            click.echo("lagrange: interrupted", err=True)
            sys.exit(EXIT_INTERRUPTED)
        except BrokenPipeError:
            sys.exit(EXIT_OK)
        except Exception as error:
            if traceback:
                raise
            missing = getattr(error, "name", None) or ""
            if isinstance(error, ModuleNotFoundError) and missing.split(".")[0] in OPTIONAL_MODULES:
                click.echo(
                    f"lagrange: '{context.info_name}' needs {missing.split('.')[0]}, which is not"
                    " installed: pip install 'lagrange-cli[numerics]'",
                    err=True,
                )
                sys.exit(EXIT_INTERNAL)
            message = str(error).splitlines()[0] if str(error) else ""
            click.echo(
                f"lagrange: internal error: {type(error).__name__}"
                + (f": {message}" if message else "")
                + " (run with --traceback for details)",
                err=True,
            )
            sys.exit(EXIT_INTERNAL)

    return wrapper  # type: ignore[return-value]


def _where(kwargs: dict[str, Any]) -> str:
    """The file a command was working on, for a one-line message."""
    from . import limits

    file = limits.current_file() or kwargs.get("file")
    return display_name(file) if isinstance(file, str) else "lagrange"


def timeout_option(function: F) -> F:
    """``--timeout SECONDS`` (past it: one line, exit 4), and the memory bound (exit 5).

    Put it just under :func:`report_errors`, which turns the stop into the message.
    """

    @functools.wraps(function)
    def wrapper(*args: Any, timeout: float | None = None, **kwargs: Any) -> Any:
        from . import limits

        def where() -> str:
            return _where(kwargs)

        with limits.time_limit(timeout, where, EXIT_TIMEOUT), limits.memory_limit():
            return function(*args, **kwargs)

    option = click.option(
        "--timeout",
        type=click.FloatRange(min=0, min_open=True),
        default=None,
        metavar="SECONDS",
        help="Stop after SECONDS with one line and exit status 4 (default: no limit).",
    )
    return option(wrapper)  # type: ignore[return-value]


def warn(where: str, message: str) -> None:
    """A warning on stderr, in the same shape as errors."""
    click.echo(f"{where}: warning: {message}", err=True)


#: Commands that live in their own modules, imported only when used (or listed by --help).
#: Each module keeps its heavy imports inside the command function.
LAZY_COMMANDS: dict[str, str] = {
    "batch": "lagrange_cli.cli_batch:batch",
    "check": "lagrange_cli.cli_batch:check",
    "simulate": "lagrange_cli.cli_simulate:simulate",
    "codegen": "lagrange_cli.cli_simulate:codegen",
    "animate": "lagrange_cli.cli_simulate:animate",
    "modes": "lagrange_cli.cli_modes:modes",
    "schema": "lagrange_cli.cli_tools:schema",
}


class _Group(click.Group):
    """A group whose commands beyond ``derive`` are imported lazily from their modules."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted({*super().list_commands(ctx), *LAZY_COMMANDS})

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name in LAZY_COMMANDS:
            import importlib

            module_name, attribute = LAZY_COMMANDS[cmd_name].split(":")
            command = getattr(importlib.import_module(module_name), attribute)
            assert isinstance(command, click.Command)
            return command
        return super().get_command(ctx, cmd_name)


@click.group(
    cls=_Group, epilog=EXIT_CODES_HELP, context_settings={"help_option_names": ["-h", "--help"]}
)
@click.version_option(__version__, "--version", prog_name="lagrange")
@click.option("--traceback", is_flag=True, help="Show the traceback of an internal error.")
def main(traceback: bool) -> None:
    """Equations of motion from a short YAML description of a mechanical system."""


def output_options(command: F) -> F:
    """The options every command that prints a derivation shares: format and destination."""
    options = [
        click.option(
            "--format",
            "fmt",
            type=click.Choice(["text", "latex", "json", "markdown"]),
            default=None,
            help="Output format (default: text).",
        ),
        click.option("--latex", "as_latex", is_flag=True, help="Same as --format latex."),
        click.option(
            "--standalone",
            is_flag=True,
            help="With LaTeX: a complete document that compiles with pdflatex.",
        ),
        click.option(
            "--width",
            default=None,
            metavar="WIDTH",
            help="Line width: LaTeX/Markdown in points or article (345, the default), twocolumn,"
            " beamer; text in characters (default: the terminal's width on a terminal, else"
            " no wrapping).",
        ),
        click.option(
            "-o",
            "--output",
            type=click.Path(dir_okay=False, allow_dash=True),
            default=None,
            help="Write to PATH (atomically) instead of stdout.",
        ),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def output_format(fmt: str | None, as_latex: bool, standalone: bool) -> str:
    """The format asked for by --format, --latex and --standalone (which imply LaTeX)."""
    if as_latex:
        if fmt not in (None, "latex"):
            raise click.UsageError(f"--latex contradicts --format {fmt}")
        fmt = "latex"
    if standalone:
        if fmt not in (None, "latex"):
            raise click.UsageError("--standalone goes with LaTeX output (--latex)")
        fmt = "latex"
    return fmt or "text"


def output_width(width: str | None, fmt: str, output: str | None) -> float | None:
    """The line width asked for by --width for ``fmt``: points for LaTeX and Markdown,
    characters for text; text on a terminal defaults to the terminal's width."""
    if fmt == "json":
        return None
    if width is None:
        if fmt == "text" and (output is None or output == "-") and sys.stdout.isatty():
            import shutil

            return float(shutil.get_terminal_size().columns)
        return None
    if fmt == "text":
        if not width.isdigit() or int(width) < 20:
            raise click.UsageError(f"--width {width}: text takes a number of characters (>= 20)")
        return float(width)
    from .layout import parse_width

    try:
        return parse_width(width)
    except ValueError as error:
        raise click.UsageError(str(error)) from None


def display_name(file: str) -> str:
    """How a FILE argument is named in messages."""
    return "<stdin>" if file == "-" else file


def _complete_example(ctx: click.Context, param: click.Parameter, incomplete: str) -> list[str]:
    from .examples import names

    return [name for name in names() if name.startswith(incomplete)]


def example_option(command: F) -> F:
    """``--example NAME``: a worked example shipped with the package, instead of FILE."""
    return click.option(
        "--example",
        metavar="NAME",
        default=None,
        shell_complete=_complete_example,
        help="Use the shipped example NAME instead of FILE (an unknown NAME lists them).",
    )(command)


def load_file_or_example(file: str | None, example: str | None) -> tuple[System, str]:
    """The system of FILE or of ``--example NAME``, and how messages name it."""
    from .model import load_system, parse_system

    if example is not None:
        if file is not None:
            raise click.UsageError("give FILE or --example NAME, not both")
        from .examples import example_text

        text = example_text(example)
        return parse_system(text, f"{example}.yaml", default_name=example), f"{example}.yaml"
    if file is None:
        raise click.UsageError("missing argument FILE (or --example NAME)")
    return load_system(file), display_name(file)


@main.command(epilog=EXIT_CODES_HELP)
@click.argument("file", type=click.Path(dir_okay=False, allow_dash=True), required=False)
@example_option
@output_options
@click.option(
    "--solve",
    type=click.Choice(["auto", "always", "never"]),
    default="auto",
    show_default=True,
    help="Explicit accelerations: 'auto' keeps the mass-matrix form for large systems.",
)
@click.option(
    "--strict-units",
    is_flag=True,
    help="A coordinate or parameter without a unit is an error, not a warning (docs/units.md).",
)
@click.option(
    "--steps",
    is_flag=True,
    help="A step-by-step transcript: velocities, energies, each derivative (docs/steps.md).",
)
@click.option(
    "--hamiltonian",
    is_flag=True,
    help="Also the momenta, the Hamiltonian H(q, p, t) and Hamilton's equations.",
)
@click.option(
    "--form",
    type=click.Choice(["accelerations", "mass-matrix"]),
    default="accelerations",
    show_default=True,
    help="Solved accelerations, or M(q) q̈ = F(q, q̇, t) (a matrix in LaTeX).",
)
@report_errors
@timeout_option
def derive(
    file: str | None,
    fmt: str | None,
    as_latex: bool,
    standalone: bool,
    solve: str,
    output: str | None,
    width: str | None = None,
    strict_units: bool = False,
    steps: bool = False,
    hamiltonian: bool = False,
    form: str = "accelerations",
    example: str | None = None,
) -> None:
    """Derive the Lagrangian, Euler–Lagrange equations and accelerations of FILE.

    FILE is a system file (YAML), or - for standard input; or, with --example NAME, one of the
    worked examples shipped with the package (lagrange derive --example elastic_pendulum).
    """
    fmt = output_format(fmt, as_latex, standalone)
    line_width = output_width(width, fmt, output)
    if form == "mass-matrix":  # the mass-matrix form: M q̈ = F instead of the solved accelerations
        if solve == "always":
            raise click.UsageError("--form mass-matrix contradicts --solve always")
        solve = "never"

    from .mechanics import derive as derive_system

    system, where = load_file_or_example(file, example)
    from .units import enforce_units  # the dimensional check, when units are declared

    for diagnostic in enforce_units(system, strict_units):
        click.echo(str(diagnostic), err=True)
    from .degenerate import coordinate_warnings  # coordinates without inertia, named

    for diagnostic in coordinate_warnings(system):
        click.echo(str(diagnostic), err=True)
    derivation = derive_system(system, solve=solve)
    for note in derivation.notes:
        warn(where, note)
    from .document import document

    text = document(
        derivation,
        fmt,
        standalone=standalone,
        hamiltonian=hamiltonian,
        steps=steps,
        width=line_width,
    )
    emit(text, output)


def emit(text: str, output: str | None) -> None:
    """Write ``text`` to stdout, or atomically to ``output``."""
    if output is None or output == "-":
        click.echo(text, nl=False)
        return
    from .fsutil import atomic_write

    try:
        atomic_write(output, text)
    except OSError as error:
        from .errors import Location

        raise InputError(Location(output), f"cannot write output: {error.strerror}") from None


if __name__ == "__main__":  # pragma: no cover
    main()
