"""Errors: the one exception for bad input, and how a problem's location is named.

Every problem the user can fix is an :class:`InputError` carrying one or more
:class:`Diagnostic`; the CLI prints each as ``FILE:LINE:COL: error: message`` and exits 2.
Lines and columns are 1-based.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class Location:
    """A place in a source file (1-based line and column; 0 means unknown)."""

    file: str
    line: int = 0
    column: int = 0

    def shifted(self, columns: int) -> Location:
        """The location ``columns`` characters further along the same line."""
        if self.line == 0:
            return self
        return Location(self.file, self.line, self.column + columns)

    def __str__(self) -> str:
        if self.line == 0:
            return self.file
        return f"{self.file}:{self.line}:{self.column}"


@dataclass(frozen=True)
class Diagnostic:
    """One problem at one place."""

    location: Location
    message: str
    severity: str = "error"

    def __str__(self) -> str:
        return f"{self.location}: {self.severity}: {self.message}"


class InputError(Exception):
    """Bad input: the user's file (or command line) is wrong. Exit status 2."""

    def __init__(self, diagnostics: Iterable[Diagnostic] | Location, message: str | None = None):
        if isinstance(diagnostics, Location):
            if message is None:
                raise TypeError("InputError(location, message) needs a message")
            diagnostics = [Diagnostic(diagnostics, message)]
        self.diagnostics: tuple[Diagnostic, ...] = tuple(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class Collector:
    """Gathers diagnostics so that a file's structural errors are reported in one pass."""

    def __init__(self) -> None:
        self.diagnostics: list[Diagnostic] = []

    def error(self, location: Location, message: str) -> None:
        self.diagnostics.append(Diagnostic(location, message))

    def extend(self, error: InputError) -> None:
        self.diagnostics.extend(error.diagnostics)

    def raise_if_any(self) -> None:
        if self.diagnostics:
            raise InputError(sorted(set(self.diagnostics), key=_order))


def _order(d: Diagnostic) -> tuple[int, int, str]:
    return (d.location.line, d.location.column, d.message)
