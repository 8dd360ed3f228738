"""mkdocs hooks: the CLI reference page (docs/reference.md) gets every command's ``--help``.

The help is generated from click at build time, so the site cannot drift from the program:
the marker line in docs/reference.md is replaced by one section per command.
"""

from __future__ import annotations

from typing import Any

import click

MARKER = "<!-- lagrange-help:"
WIDTH = 100


def help_text(command: click.Command, name: str, parent: click.Context | None) -> str:
    """``lagrange NAME --help`` as printed in a terminal WIDTH columns wide."""
    context = click.Context(
        command, info_name=name, parent=parent, terminal_width=WIDTH, max_content_width=WIDTH
    )
    return command.get_help(context)


def reference() -> str:
    """One section per command: its usage, description and options."""
    from lagrange_cli.cli import main

    root = click.Context(
        main,
        info_name="lagrange",
        terminal_width=WIDTH,
        max_content_width=WIDTH,
        **main.context_settings,  # -h as well as --help
    )
    parts = ["## `lagrange`", "", "```text", main.get_help(root), "```", ""]
    for name in main.list_commands(root):
        command = main.get_command(root, name)
        if command is None or command.hidden:
            continue
        parts += [f"## `lagrange {name}`", "", "```text", help_text(command, name, root), "```", ""]
    return "\n".join(parts)


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    if page.file.src_uri != "reference.md":
        return markdown
    lines = markdown.splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith(MARKER))
    return "\n".join([*lines[:at], reference(), *lines[at + 1 :]]) + "\n"
