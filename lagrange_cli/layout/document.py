"""What the layout layer lays out: documents of titled blocks of equations and notes.

Analyses say *what* to print — expressions, matrices, vectors, labelled rows, prose — as these
small frozen records; :mod:`lagrange_cli.layout.printer` says *how*, once for every command.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp


@dataclass(frozen=True)
class Eq:
    """``lhs = rhs``. ``lhs``/``rhs``: a SymPy expression, a matrix, a tuple (a vector), or a
    string already in the output's notation. An expression ``lhs`` with ``rhs`` 0 is an
    equation ``lhs = 0``. ``leading`` symbols' terms are read first, each after its coefficient;
    sums hiding a ``split`` symbol are distributed. ``remark``: a short aside in the output's
    notation (LaTeX: math mode), set on its own line. ``label``: the letter naming a matrix's
    entries when it is written entry by entry (``M`` → ``M_{11} = …``)."""

    lhs: Any
    rhs: Any = sp.S.Zero
    leading: tuple[sp.Symbol, ...] = ()
    split: tuple[sp.Symbol, ...] = ()
    remark: str = ""
    label: str = ""


@dataclass(frozen=True)
class Prose:
    """A sentence: plain Unicode ``text`` (escaped for LaTeX), or its own ``latex``."""

    text: str
    latex: str = ""


@dataclass(frozen=True)
class Block:
    """A titled group of equations with notes after it. ``title`` is plain text."""

    title: str
    rows: tuple[Eq, ...] = ()
    notes: tuple[Prose, ...] = ()
    #: LaTeX and Markdown print the notes (text always does)
    latex_notes: bool = False
    #: name a long shared denominator once (D = …) instead of repeating it
    name_denominators: bool = True


@dataclass(frozen=True)
class Parameter:
    name: str
    value: float | None
    unit: str
    description: str


@dataclass(frozen=True)
class Document:
    """A whole output: a heading, the system's description and parameters, then blocks."""

    name: str
    title: str
    blocks: tuple[Block, ...]
    description: str = ""
    parameters: tuple[Parameter, ...] = ()
    units: bool = False
    coordinates: tuple[str, ...] = ()
    time: str = "t"
    #: what follows the title in the LaTeX heading and comment ("the derivation, step by step")
    subtitle: str = ""
    comment: str = ""
    #: LaTeX: block titles as ``\\subsection*`` (the step-by-step transcript)
    subsections: bool = False
    extra: dict[str, Any] = field(default_factory=dict)
