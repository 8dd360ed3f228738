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
    from . import limits
    from .conserved import derive_sections
    from .render import render

    with limits.phase(
        "forming the Hamiltonian" if hamiltonian else "finding the conserved quantities"
    ):
        sections = derive_sections(derivation, fmt, hamiltonian=hamiltonian)
    if steps:
        from .steps import render_steps

        if limits.too_large_to_analyse(derivation):
            from .errors import InputError
            from .mechanics import location_of

            raise InputError(
                location_of(derivation.system, None),
                "the system is too large for --steps (L, M and F have more than"
                f" {limits.MAX_ANALYSED:,} tree nodes, or {limits.MAX_ANALYSED_WORK:,} counted"
                " once per coordinate): derive it without --steps",
            )

        with limits.phase("writing the steps of the derivation"):
            return render_steps(
                derivation, fmt, standalone=standalone, sections=sections, width=width
            )
    with limits.phase("printing the equations"):
        return render(derivation, fmt, standalone=standalone, sections=sections, width=width)
