"""The worked examples shipped with the package: ``lagrange derive --example NAME``.

A wheel installs the project's ``systems/*.yaml`` as the package ``lagrange_cli.systems``
(``pyproject.toml`` maps that package to the ``systems/`` folder), so a user who installed only
the wheel has something to try. In a source checkout they are read from ``systems/`` itself.
"""

from __future__ import annotations

from importlib import resources
from importlib.abc import Traversable
from pathlib import Path

from .errors import InputError, Location


def folder() -> Traversable:
    """Where the examples are: the installed package, or a checkout's ``systems/``."""
    try:
        return resources.files("lagrange_cli.systems")
    except ModuleNotFoundError:
        return Path(__file__).resolve().parent.parent / "systems"


def names() -> list[str]:
    """The examples' names (their file stems), sorted."""
    return sorted(
        entry.name.removesuffix(".yaml")
        for entry in folder().iterdir()
        if entry.name.endswith(".yaml")
    )


def example_text(name: str) -> str:
    """The system file of example ``name``; an unknown name is an error that lists them all."""
    available = names()
    if name not in available:
        from .expressions import suggest

        hint = suggest(name, available)
        raise InputError(
            Location("--example"),
            f"no example named '{name}'{hint}; the examples are: {', '.join(available)}",
        )
    return folder().joinpath(f"{name}.yaml").read_text(encoding="utf-8")
