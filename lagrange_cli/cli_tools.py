"""Commands that serve the places users work: ``lagrange schema`` (for editors)."""

from __future__ import annotations

import click

from .cli import EXIT_CODES_HELP, emit, report_errors


@click.command(epilog=EXIT_CODES_HELP)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, allow_dash=True),
    default=None,
    help="Write to PATH (atomically) instead of stdout.",
)
@report_errors
def schema(output: str | None) -> None:
    """Print the JSON Schema (draft 2020-12) of the system file.

    Editors with a YAML language server (VS Code, Neovim, JetBrains) complete keys and flag
    mistakes as you type with it: put '# yaml-language-server: $schema=PATH' on the first line
    of a system file (docs/editors.md).
    """
    from .json_schema import json_schema, to_text

    emit(to_text(json_schema()), output)
