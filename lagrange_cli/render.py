"""Rendering a derivation: readable Unicode text, LaTeX, Markdown and the JSON contract.

Every function here is pure: a :class:`~lagrange_cli.mechanics.Derivation` in, a string out.
Text, LaTeX and Markdown are laid out by :mod:`lagrange_cli.layout` (line breaking, textbook
order and forms); this module says what a derivation's document holds. Time derivatives are
shown as dots (θ̇, l̈; ``\\dot{\\theta}``, ``\\ddot{l}``), Greek names as letters, ``theta_1``
as θ₁ / ``\\theta_{1}``. JSON expressions use SymPy's own syntax with our plain names
(``theta_dot``), so ``sympy.parse_expr`` reads them back.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from . import forms
from .layout import (
    Block,
    Document,
    Eq,
    LatexPrinter,
    MarkdownPrinter,
    Parameter,
    Prose,
    TextPrinter,
)
from .layout.math import Style
from .layout.names import GREEK, latex_name, unicode_name
from .mechanics import Derivation

__all__ = [
    "FORMATS",
    "GREEK",
    "Section",
    "json_expr",
    "latex_expr",
    "latex_name",
    "latex_sum",
    "render",
    "text_expr",
    "text_sum",
    "to_json_dict",
    "unicode_name",
]

FORMATS = ("text", "latex", "json", "markdown")
JSON_FORMAT_VERSION = 1


@dataclass(frozen=True)
class Section:
    """An extra block of results (the Hamiltonian, conserved quantities, modes, …) that a
    feature adds to every format. ``rows`` are ``(lhs, rhs)`` pairs of SymPy expressions or
    strings (strings are printed as they are, in the section's format), ``(lhs, rhs, remark)``
    triples (a remark is an aside set on a line of its own) or :class:`layout.Eq` rows;
    ``text_notes`` are prose (strings or :class:`layout.Prose`); ``json`` is merged into the
    JSON object (new keys only: the contract never changes a key)."""

    title: str
    #: ``(lhs, rhs)`` pairs, ``(lhs, rhs, remark)`` triples or :class:`layout.Eq` rows
    rows: tuple[Any, ...] = ()
    text_notes: tuple[str, ...] = ()
    json: dict[str, Any] = field(default_factory=dict)


# -- expressions ---------------------------------------------------------------------------------
def text_expr(expr: sp.Expr) -> str:
    """One-line Unicode form: ``g·cos(θ) − k·l/m + l·θ̇²``."""
    return Style(False).expr(forms.display(sp.sympify(expr)))


def latex_expr(expr: sp.Expr) -> str:
    """LaTeX with dots for time derivatives and our subscripts (``\\sin\\theta``)."""
    return Style(True).expr(forms.display(sp.sympify(expr)))


def json_expr(expr: sp.Expr) -> str:
    """SymPy syntax that ``sympy.parse_expr`` reads back (no ``^``; Euler's number as ``exp(1)``),
    printed by :func:`lagrange_cli.fastprint.sstr` (``sympy.sstr(expr, order=None)``, faster)."""
    from .fastprint import sstr

    return sstr(expr)


def text_sum(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
) -> str:
    """Unicode text of a sum in reading order (accelerations first)."""
    style = Style(False)
    return style.flat(style.box(forms.display(sp.sympify(expr)), leading, split))


def latex_sum(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
) -> str:
    """LaTeX of a sum in reading order (accelerations first)."""
    style = Style(True)
    return style.flat(style.box(forms.display(sp.sympify(expr)), leading, split))


# -- the document of a derivation ------------------------------------------------------------------
def _lead(d: Derivation, i: int) -> tuple[sp.Symbol, ...]:
    """The accelerations, equation ``i``'s own first: the order its terms are read in."""
    own = d.state.qdd[i]
    return (own, *[a for a in d.state.qdd if a != own], *d.multipliers)


def shown(expr: Any) -> Any:
    """What the layout layer lays out for ``expr``: its display form (same value)."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(forms.display)
    if isinstance(expr, tuple):
        return tuple(shown(x) for x in expr)
    if isinstance(expr, sp.Basic):
        return forms.display(expr)
    return expr


def eq(lhs: Any, rhs: Any = sp.S.Zero, **kw: Any) -> Eq:
    """A row with both sides in display form."""
    return Eq(shown(lhs), shown(rhs), **kw)


def section_block(section: Section, latex_notes: bool = False) -> Block:
    """A :class:`Section` as a block of the layout layer."""
    rows = []
    for row in section.rows:
        if isinstance(row, Eq):
            rows.append(Eq(shown(row.lhs), shown(row.rhs), row.leading, row.split,
                           row.remark, row.label))  # fmt: skip
        elif len(row) == 3:
            rows.append(eq(row[0], row[1], remark=row[2]))
        else:
            rows.append(eq(row[0], row[1]))
    notes = tuple(n if isinstance(n, Prose) else Prose(n) for n in section.text_notes)
    return Block(section.title, tuple(rows), notes, latex_notes=latex_notes,
                 name_denominators=True)  # fmt: skip


def _roles(d: Derivation, name: Any) -> str:
    """`` (λ₁: holonomic; λ₂: velocity)``, the multipliers' roles, with velocity constraints."""
    if not d.velocity_constraints:
        return ""
    m = len(d.system.constraints)
    groups = [(d.multipliers[:m], "holonomic"), (d.multipliers[m:], "velocity")]
    parts = [", ".join(name(x.name) for x in lams) + f": {what}" for lams, what in groups if lams]
    return " (" + "; ".join(parts) + ")"


def _qdd_name(d: Derivation) -> str:
    return ", ".join(unicode_name(q.name) for q in d.state.q)


def derivation_document(
    d: Derivation,
    fmt: str,
    sections: Sequence[Section] = (),
    *,
    comment: str = "",
    width: float | None = None,
) -> Document:
    """The blocks of a derivation's output (Lagrangian, equations, accelerations, sections)."""
    s = d.system
    st = d.state
    latex = fmt != "text"
    blocks = [Block("" if latex else "Lagrangian", (eq("L", d.lagrangian, split=st.qd),))]
    if fmt == "markdown":
        blocks[0] = Block("Lagrangian", blocks[0].rows)
    equations = tuple(eq(e, leading=_lead(d, i)) for i, e in enumerate(d.equations))
    blocks.append(Block("Euler–Lagrange equations", equations))
    if d.multipliers:
        every = (*s.constraints, *d.velocity_constraints)
        roles = _roles(d, unicode_name if not latex else lambda m: f"${latex_name(m)}$")
        blocks.append(Block("Constraints" + roles, tuple(eq(c) for c in every)))
    if d.accelerations is not None:
        rows = tuple(eq(qdd, d.accelerations[q]) for q, qdd in zip(st.q, st.qdd, strict=True))
        blocks.append(Block("Accelerations", rows, name_denominators=True))
    else:
        blocks.append(_mass_matrix_block(d, fmt, width))
    for section in sections:
        if latex and fmt == "latex" and not section.rows:
            continue
        blocks.append(section_block(section))
    return Document(
        name=s.name,
        title=s.title,
        blocks=tuple(blocks),
        description=s.description,
        parameters=tuple(Parameter(p.name, p.value, p.unit, p.description) for p in s.parameters),
        units=bool(s.units),
        coordinates=tuple(q.name for q in st.q),
        time=st.time.name,
        comment=comment or "Lagrangian, equations of motion, accelerations",
    )


def _matrix_equation(d: Derivation) -> tuple[str, str] | None:
    r"""``M q̈ = F (+ Aᵀ λ)`` as ``pmatrix`` LaTeX: the two sides of one row."""
    style = Style(True)

    def column(items: Sequence[str]) -> str:
        return "\\begin{pmatrix} " + " \\\\ ".join(items) + " \\end{pmatrix}"

    n = d.state.n

    def show(x: Any) -> str:
        return style.expr(shown(x))

    rows = [" & ".join(show(d.mass_matrix[i, k]) for k in range(n)) for i in range(n)]
    lhs = column(rows) + " " + column([latex_name(a.name) for a in d.state.qdd])
    rhs = column([show(f) for f in d.forcing])
    if d.multipliers:
        k = len(d.multipliers)
        transposed = [
            " & ".join(show(d.constraint_jacobian[j, i]) for j in range(k)) for i in range(n)
        ]
        rhs += (
            " + " + column(transposed) + " " + column([latex_name(m.name) for m in d.multipliers])
        )
    return lhs, rhs


def _fits(equation: tuple[str, str], width: float | None) -> bool:
    from .layout.metrics import latex_width
    from .layout.printer import DEFAULT_WIDTH, SAFETY

    line = (width or DEFAULT_WIDTH) * (1 - SAFETY) - 2.0
    return latex_width(equation[0] + " = " + equation[1]) <= line


def _mass_matrix_block(d: Derivation, fmt: str, width: float | None = None) -> Block:
    """``M q̈ = F (+ Aᵀ λ)``: the matrix equation with ``--form mass-matrix`` (entry by entry
    where it does not fit), else the non-zero entries of M and F."""
    st = d.state
    n = st.n
    qs = ", ".join((unicode_name if fmt == "text" else latex_name)(q.name) for q in st.q)
    if fmt == "text":
        title = "Mass-matrix form  M·q̈ = F" + ("" if not d.multipliers else " + Aᵀ·λ")
        rows = [Eq("q", f"({qs})")]
    elif fmt == "markdown":
        title = "Mass-matrix form $M\\ddot{q} = F$"
        rows = []
    else:
        title = "Mass-matrix form"
        rows = []
    matrix_form = d.solve_status == "not requested" and fmt != "text"
    if matrix_form:  # M q̈ = F as matrices where it fits the line, else entry by entry
        equation = _matrix_equation(d)
        if equation is not None and _fits(equation, width):
            rows.append(Eq(*equation))
        else:
            rows.append(eq("M", sp.ImmutableMatrix(d.mass_matrix), label="M"))
            rows.append(eq("F", sp.ImmutableMatrix(n, 1, list(d.forcing)), label="F"))
            if d.multipliers:
                rows.append(eq("A", sp.ImmutableMatrix(d.constraint_jacobian), label="A"))
    else:
        for i in range(n):
            for k in range(i, n):
                if d.mass_matrix[i, k] != 0:
                    index = f"{i + 1}{k + 1}" if n < 10 else f"{i + 1},{k + 1}"
                    name = f"M{index}" if fmt == "text" else f"M_{{{index}}}"
                    rows.append(eq(name, d.mass_matrix[i, k]))
        for i, f in enumerate(d.forcing):
            rows.append(eq(f"F{i + 1}" if fmt == "text" else f"F_{{{i + 1}}}", f))
    if fmt == "latex":
        form = "M \\ddot{q} = F" + (" + A^{\\mathsf{T}} \\lambda" if d.multipliers else "")
        title = f"Mass-matrix form ${form}$, with $q = ({qs})$"
    return Block(title, tuple(rows))


def _printer(fmt: str, standalone: bool, width: float | None) -> TextPrinter | LatexPrinter:
    if fmt == "text":
        return TextPrinter(int(width) if width else None)
    if fmt == "latex":
        return LatexPrinter(width, standalone=standalone)
    if fmt == "markdown":
        return MarkdownPrinter(width)
    raise ValueError(f"unknown format {fmt!r}")


def render_text(d: Derivation, sections: Sequence[Section] = (), width: float | None = None) -> str:
    return _printer("text", False, width).doprint(derivation_document(d, "text", sections))


def render_latex(
    d: Derivation,
    standalone: bool = False,
    sections: Sequence[Section] = (),
    width: float | None = None,
) -> str:
    doc = derivation_document(d, "latex", sections, width=width)
    return _printer("latex", standalone, width).doprint(doc)


def render_markdown(
    d: Derivation, sections: Sequence[Section] = (), width: float | None = None
) -> str:
    doc = derivation_document(d, "markdown", sections, width=width)
    return _printer("markdown", False, width).doprint(doc)


def to_json_dict(d: Derivation) -> dict[str, Any]:
    """The JSON contract (format v1). Keys are only ever added, never changed or removed."""
    s = d.system
    st = d.state
    accelerations = None
    if d.accelerations is not None:
        accelerations = {q.name: json_expr(d.accelerations[q]) for q in st.q}
    return {
        "name": s.name,
        "time": st.time.name,
        "coordinates": [q.name for q in st.q],
        "parameters": sorted(p.name for p in s.parameters),
        "lagrangian": json_expr(d.lagrangian),
        "equations": [json_expr(e) for e in d.equations],
        "accelerations": accelerations,
        "format_version": JSON_FORMAT_VERSION,
        "title": s.title,
        "velocities": [q.name for q in st.qd],
        "multipliers": [m.name for m in d.multipliers],
        "kinetic": json_expr(d.kinetic),
        "potential": json_expr(d.potential),
        "mass_matrix": [[json_expr(d.mass_matrix[i, k]) for k in range(st.n)] for i in range(st.n)],
        "forcing": [json_expr(e) for e in d.forcing],
        "constraints": [json_expr(c) for c in s.constraints],
        "constraint_jacobian": [
            [json_expr(d.constraint_jacobian[j, i]) for i in range(st.n)]
            for j in range(len(d.multipliers))
        ],
        "constraint_bias": [json_expr(e) for e in d.constraint_bias],
        **_velocity_json(d),
        "solve_status": d.solve_status,
        "parameter_values": {p.name: p.value for p in s.parameters if p.value is not None},
        "initial": dict(s.initial),
        "notes": list(d.notes),
        "units": dict(s.units),
    }


def _velocity_json(d: Derivation) -> dict[str, Any]:
    """The velocity constraints g = a·q̇ + b: as derived, a = ∂g/∂q̇ (rows m+1 … of
    ``constraint_jacobian``) and b = g at q̇ = 0."""
    st = d.state
    m = len(d.system.constraints)
    rest = {v: sp.S.Zero for v in st.qd}
    return {
        "velocity_constraints": [json_expr(g) for g in d.velocity_constraints],
        "velocity_constraint_jacobian": [
            [json_expr(d.constraint_jacobian[m + k, i]) for i in range(st.n)]
            for k in range(len(d.velocity_constraints))
        ],
        "velocity_constraint_offset": [json_expr(g.xreplace(rest)) for g in d.velocity_constraints],
    }


def render_json(d: Derivation, sections: Sequence[Section] = ()) -> str:
    data = to_json_dict(d)
    for section in sections:
        clash = set(section.json) & set(data)
        if clash:
            raise ValueError(f"section {section.title!r} would overwrite JSON keys {sorted(clash)}")
        data.update(section.json)
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def render(
    d: Derivation,
    fmt: str,
    *,
    standalone: bool = False,
    sections: Sequence[Section] = (),
    width: float | None = None,
) -> str:
    """The derivation ``d`` in format ``fmt`` (one of :data:`FORMATS`), with extra sections.

    ``width``: LaTeX and Markdown lines in points (default 345, ``article``); text lines in
    characters (default: no wrapping)."""
    if fmt == "text":
        return render_text(d, sections, width)
    if fmt == "latex":
        return render_latex(d, standalone=standalone, sections=sections, width=width)
    if fmt == "json":
        return render_json(d, sections)
    if fmt == "markdown":
        return render_markdown(d, sections, width)
    raise ValueError(f"unknown format {fmt!r}")
