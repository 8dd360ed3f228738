r"""How results show themselves in Jupyter and IPython: the layout the command line prints.

:class:`Displayable` gives a result ``_repr_markdown_`` (what a notebook shows: the Markdown the
CLI writes, ``$$ … $$`` blocks that MathJax renders), ``_repr_latex_`` (the CLI's LaTeX, an
``align*`` block, which nbconvert's LaTeX and PDF exports use; MathJax in the browser has no
``\intertext``, hence Markdown for the screen). A derivation shows what ``lagrange derive``
prints, a modes analysis what ``lagrange modes`` prints, a Hamiltonian the derivation with its
Hamiltonian section. The rendering modules are imported on first display, so this module imports
nothing heavy.
"""

from __future__ import annotations

from typing import Any


def show(result: Any, fmt: str) -> str:
    """``result`` (a derivation, a modes analysis or a Hamiltonian) in format ``fmt``."""
    from .hamiltonian import Hamiltonian
    from .mechanics import Derivation
    from .modes import Analysis

    if isinstance(result, Derivation):
        from .document import document

        return document(result, fmt)
    from .render import render

    if isinstance(result, Analysis):
        from .modes import sections

        return render(result.derivation, fmt, sections=sections(result, fmt))
    if isinstance(result, Hamiltonian):
        from .hamiltonian import section

        return render(result.derivation, fmt, sections=[section(result, fmt)])
    raise TypeError(f"cannot display {type(result).__name__}")


class Displayable:
    """Rich display for Jupyter and IPython, in the command line's layout."""

    __slots__ = ()

    def _repr_markdown_(self) -> str:
        return show(self, "markdown")

    def _repr_latex_(self) -> str:
        return show(self, "latex")
