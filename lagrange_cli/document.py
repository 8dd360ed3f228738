"""What ``lagrange derive`` prints for a derivation, in one place.

The equations (:mod:`render`), the conserved quantities that are always reported, and on request
the Hamiltonian or the step-by-step transcript. ``lagrange derive`` and ``lagrange batch`` both
call :func:`document`, so a batch output is byte for byte what ``derive`` prints for that file.
"""

from __future__ import annotations

from .mechanics import Derivation


def document(
    derivation: Derivation,
    fmt: str,
    *,
    standalone: bool = False,
    hamiltonian: bool = False,
    steps: bool = False,
    width: float | None = None,
) -> str:
    """The full output of ``lagrange derive`` for ``derivation`` in format ``fmt``.

    ``width``: the line width (points for LaTeX and Markdown, characters for text)."""
    from .conserved import derive_sections
    from .render import render

    sections = derive_sections(derivation, fmt, hamiltonian=hamiltonian)
    if steps:
        from .steps import render_steps

        return render_steps(derivation, fmt, standalone=standalone, sections=sections, width=width)
    return render(derivation, fmt, standalone=standalone, sections=sections, width=width)
