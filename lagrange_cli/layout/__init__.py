"""The layout layer: every command's output, laid out once for text, LaTeX and Markdown.

Analyses hand over data (:mod:`.document`: documents of blocks of equations ``Eq``, prose);
:mod:`.math` turns expressions into boxes in textbook order and form (after
:func:`lagrange_cli.forms.display`, which chooses the form of the value); :mod:`.breaking`
breaks long right-hand sides; :mod:`.metrics` measures LaTeX in Computer Modern points;
:mod:`.printer` writes each format. JSON is written by :mod:`lagrange_cli.render` as it is.
"""

from __future__ import annotations

from .document import Block, Document, Eq, Parameter, Prose
from .printer import DEFAULT_WIDTH, WIDTHS, LatexPrinter, MarkdownPrinter, TextPrinter, parse_width

__all__ = [
    "DEFAULT_WIDTH",
    "WIDTHS",
    "Block",
    "Document",
    "Eq",
    "LatexPrinter",
    "MarkdownPrinter",
    "Parameter",
    "Prose",
    "TextPrinter",
    "parse_width",
]
