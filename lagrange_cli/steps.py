"""The step-by-step transcript of a derivation (``lagrange derive FILE --steps``).

The steps follow the order of the blog post's MATLAB script: the coordinates and their
velocities; the definitions; each body's position and velocity (and orientation and angular
velocity); each body's kinetic energy; T, U and L = T − U; then for each coordinate q

    ∂L/∂q,   ∂L/∂q̇,   d/dt ∂L/∂q̇   (by the chain rule, :meth:`State.dt`),

the Euler–Lagrange equation d/dt ∂L/∂q̇ − ∂L/∂q + ∂R/∂q̇ − Q_q − Σ_j λ_j ∂f_j/∂q = 0, and last
the accelerations. :func:`transcript` computes the steps (pure: a derivation in, steps out);
:func:`render_steps` prints them as text, Markdown, LaTeX or JSON (the derivation's JSON with a
``steps`` key added), laid out by :mod:`lagrange_cli.layout` like every other output.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TypeAlias

import sympy as sp

from . import rigid3d
from .layout import Block, Document, Eq, Prose
from .layout.escape import latex_escape as latex_text  # plain text made safe for pdflatex
from .mechanics import Derivation
from .render import Section, json_expr, latex_name, render, section_block, shown, unicode_name
from .rigid3d import short as tidy  # tidy, or a Pythagorean form where shorter

Value: TypeAlias = "sp.Expr | tuple[sp.Expr, ...] | sp.ImmutableMatrix"


@dataclass(frozen=True)
class Label:
    """The left-hand side of a row, in each notation: Unicode text, LaTeX, and a JSON name."""

    text: str
    latex: str
    key: str


@dataclass(frozen=True)
class Row:
    """``lhs = value``. An expression as ``lhs`` is an equation ``lhs = 0`` (``value`` is 0)."""

    lhs: Label | sp.Expr
    value: Value
    leading: tuple[sp.Symbol, ...] = ()  # symbols whose terms are printed first


@dataclass(frozen=True)
class Step:
    """One step of the transcript: a titled list of rows (about one coordinate, or all)."""

    key: str
    title: str
    rows: tuple[Row, ...]
    coordinate: str | None = None
    note: str = ""
    latex_note: str = ""  # the note in LaTeX, where plain text would lose its symbols


def _name(name: str) -> Label:
    return Label(unicode_name(name), latex_name(name), name)


def _body_label(prefix: str, latex_prefix: str, body: str, key: str = "") -> Label:
    """``r_bob``; ``key`` names it in JSON where ``prefix`` is not ASCII (φ → angle)."""
    latex = f"{latex_prefix}_{{\\mathrm{{{latex_text(body)}}}}}"
    return Label(f"{prefix}_{body}", latex, f"{key or prefix}_{body}")


def _partial(of: str, by: sp.Symbol, time: str = "") -> Label:
    """∂L/∂q, or d/dt ∂L/∂q when ``time`` is given."""
    text = f"∂{of}/∂{unicode_name(by.name)}"
    latex = f"\\frac{{\\partial {of}}}{{\\partial {latex_name(by.name)}}}"
    key = f"d{of}/d{by.name}"
    if time:
        text = f"d/d{unicode_name(time)} {text}"
        latex = f"\\frac{{d}}{{d{latex_name(time)}}} {latex}"
        key = f"d/d{time} {key}"
    return Label(text, latex, key)


def transcript(d: Derivation) -> tuple[Step, ...]:
    """The steps of the derivation of ``d``, each expression computed afresh and tidied."""
    system = d.system
    st = d.state
    steps: list[Step] = [
        Step(
            "coordinates",
            "Coordinates and their velocities",
            (
                Row(Label("q", "q", "q"), tuple(st.q)),
                Row(Label("q̇", "\\dot{q}", "q_dot"), tuple(st.qd)),
            ),
        )
    ]
    if system.definitions:
        defined = tuple(Row(_name(name), expr) for name, expr in system.definitions)
        steps.append(Step("definitions", "Definitions", defined))

    positions: list[Row] = []
    energies: list[Row] = []
    body_energy: list[sp.Expr] = []
    for body in system.bodies:
        positions.append(Row(_body_label("r", "\\mathbf{r}", body.name), body.position))
        velocity = tuple(tidy(st.dt(x)) for x in body.position)
        positions.append(Row(_body_label("v", "\\mathbf{v}", body.name), velocity))
        if body.angle is not None:
            positions.append(Row(_body_label("φ", "\\varphi", body.name, "angle"), body.angle))
            positions.append(
                Row(_body_label("ω", "\\omega", body.name, "omega"), tidy(st.dt(body.angle)))
            )
        if body.rotation is not None:
            positions.append(Row(_body_label("R", "R", body.name), body.rotation))
            omega = rigid3d.body_angular_velocity(body, st)
            positions.append(
                Row(_body_label("ω", "\\boldsymbol{\\omega}", body.name, "omega"), omega)
            )
        energy = rigid3d.body_kinetic_energy(body, st)
        body_energy.append(energy)
        energies.append(Row(_body_label("T", "T", body.name), energy))
    if positions:
        note = (
            "ω of a 3-D body is in body axes, from ω̃ = RᵀṘ"
            if any(b.rotation is not None for b in system.bodies)
            else ""
        )
        latex_note = (
            ""
            if not note
            else (
                "$\\boldsymbol{\\omega}$ of a 3-D body is in body axes, from"
                " $\\tilde{\\omega} = R^{\\mathsf{T}} \\dot{R}$"
            )
        )
        steps.append(
            Step(
                "positions",
                "Positions and velocities",
                tuple(positions),
                note=note,
                latex_note=latex_note,
            )
        )
    if system.kinetic != 0:
        energies.append(Row(Label("T_extra", "T_{\\mathrm{extra}}", "T_extra"), system.kinetic))
        body_energy.append(system.kinetic)
    if energies:
        steps.append(Step("body_kinetic", "Kinetic energy of each body", tuple(energies)))

    kinetic = sp.Add(*body_energy)
    lagrangian = kinetic - system.potential
    energy_rows = [
        Row(Label("T", "T", "T"), kinetic),
        Row(Label("U", "U", "U"), system.potential),
        Row(Label("L = T − U", "L = T - U", "L"), lagrangian),
    ]
    if system.dissipation != 0:
        energy_rows.append(Row(Label("R", "R", "R"), system.dissipation))
    for f in (*system.constraints, *d.velocity_constraints):
        energy_rows.append(Row(f, sp.S.Zero))
    title = "Kinetic energy, potential energy, Lagrangian"
    holonomic = len(system.constraints)
    if system.constraints:
        title += "; constraints, with multipliers " + ", ".join(
            unicode_name(m.name) for m in d.multipliers[:holonomic]
        )
    if d.velocity_constraints:
        title += "; velocity constraints g_k = 0, with multipliers " + ", ".join(
            unicode_name(m.name) for m in d.multipliers[holonomic:]
        )
    steps.append(Step("lagrangian", title, tuple(energy_rows)))

    time = st.time.name
    for i, (q, qd) in enumerate(zip(st.q, st.qd, strict=True)):
        d_q = tidy(sp.diff(lagrangian, q))
        d_qd = tidy(sp.diff(lagrangian, qd))
        d_dt = tidy(st.dt(d_qd))
        rows = [
            Row(_partial("L", q), d_q),
            Row(_partial("L", qd), d_qd),
            Row(_partial("L", qd, time), d_dt, leading=st.qdd),
        ]
        residual = d_dt - d_q
        text = f"d/d{unicode_name(time)} ∂L/∂{unicode_name(qd.name)} − ∂L/∂{unicode_name(q.name)}"
        latex = f"\\frac{{d}}{{d{latex_name(time)}}} \\frac{{\\partial L}}"
        latex += f"{{\\partial {latex_name(qd.name)}}} - \\frac{{\\partial L}}"
        latex += f"{{\\partial {latex_name(q.name)}}}"
        if system.dissipation != 0:
            d_r = tidy(sp.diff(system.dissipation, qd))
            rows.append(Row(_partial("R", qd), d_r))
            residual += d_r
            text += f" + ∂R/∂{unicode_name(qd.name)}"
            latex += f" + \\frac{{\\partial R}}{{\\partial {latex_name(qd.name)}}}"
        if system.forces[i] != 0:
            force = Label(f"Q_{q.name}", f"Q_{{{latex_name(q.name)}}}", f"Q_{q.name}")
            rows.append(Row(force, system.forces[i]))
            residual -= system.forces[i]
            text += f" − {force.text}"
            latex += f" - {force.latex}"
        for j, m in enumerate(d.multipliers):
            rate = d.constraint_jacobian[j, i]
            if rate == 0:
                continue
            residual -= m * rate
            if j < holonomic:
                name = f"∂f{j + 1}/∂{unicode_name(q.name)}"
                text += f" − {unicode_name(m.name)}·{name}"
                latex += f" - {latex_name(m.name)} \\frac{{\\partial f_{{{j + 1}}}}}"
                latex += f"{{\\partial {latex_name(q.name)}}}"
            else:  # a velocity constraint g_k: its coefficient a_k = ∂g_k/∂q̇
                k = j - holonomic + 1
                name = f"∂g{k}/∂{unicode_name(qd.name)}"
                text += f" − {unicode_name(m.name)}·{name}"
                latex += f" - {latex_name(m.name)} \\frac{{\\partial g_{{{k}}}}}"
                latex += f"{{\\partial {latex_name(qd.name)}}}"
        lead = (st.qdd[i], *[a for a in st.qdd if a != st.qdd[i]], *d.multipliers)
        rows.append(Row(Label(text, latex, "euler_lagrange"), tidy(residual), leading=lead))
        rows.append(Row(d.equations[i], sp.S.Zero, leading=lead))
        steps.append(
            Step(
                f"euler_lagrange_{q.name}",
                f"Euler–Lagrange equation for {unicode_name(q.name)}",
                tuple(rows),
                coordinate=q.name,
            )
        )

    if d.accelerations is not None:
        rows = [
            Row(_name(qdd.name), d.accelerations[q]) for q, qdd in zip(st.q, st.qdd, strict=True)
        ]
        note = "the multipliers eliminated with the constraints" if d.multipliers else ""
        steps.append(Step("accelerations", "Accelerations", tuple(rows), note=note))
    else:
        rows = []
        for r in range(st.n):
            for c in range(r, st.n):
                if d.mass_matrix[r, c] != 0:
                    idx = f"{r + 1}{c + 1}" if st.n < 10 else f"{r + 1},{c + 1}"
                    rows.append(
                        Row(Label(f"M{idx}", f"M_{{{idx}}}", f"M{idx}"), d.mass_matrix[r, c])
                    )
        for r in range(st.n):
            rows.append(Row(Label(f"F{r + 1}", f"F_{{{r + 1}}}", f"F{r + 1}"), d.forcing[r]))
        note = f"accelerations not solved ({d.solve_status}): M·q̈ = F" + (
            " + Aᵀ·λ" if d.multipliers else ""
        )
        latex_note = f"accelerations not solved ({d.solve_status}): $M \\ddot{{q}} = F" + (
            " + A^{\\mathsf{T}} \\lambda$" if d.multipliers else "$"
        )
        steps.append(
            Step("mass_matrix", "Mass-matrix form", tuple(rows), note=note, latex_note=latex_note)
        )
    return tuple(steps)


# -- printing ---------------------------------------------------------------------------------
def _eq(row: Row, latex: bool) -> Eq:
    """A step's row as a row of the layout layer, in display form."""
    if not isinstance(row.lhs, Label):
        return Eq(shown(row.lhs), sp.S.Zero, leading=row.leading)
    lhs = row.lhs.latex if latex else row.lhs.text
    return Eq(lhs, shown(row.value), leading=row.leading, label=row.lhs.latex if latex else "")


def steps_document(
    d: Derivation, steps: Sequence[Step], sections: Sequence[Section], fmt: str
) -> Document:
    """The transcript as a document of the layout layer: one numbered block per step."""
    latex = fmt != "text"
    blocks = []
    for number, step in enumerate(steps, 1):
        notes: tuple[Prose, ...] = ()
        if step.note:
            notes = (Prose(f"({step.note})", f"({step.latex_note or latex_text(step.note)})"),)
        rows = tuple(_eq(r, latex) for r in step.rows)
        blocks.append(Block(f"{number}. {step.title}", rows, notes, latex_notes=True))
    blocks += [section_block(section, latex_notes=True) for section in sections]
    s = d.system
    return Document(
        name=s.name,
        title=s.title,
        blocks=tuple(blocks),
        description=s.description,
        coordinates=tuple(q.name for q in d.state.q),
        time=d.state.time.name,
        subtitle="Derivation, step by step" if fmt == "text" else "the derivation, step by step",
        comment="the derivation, step by step",
        subsections=True,
    )


def _json_value(value: Value) -> Any:
    if isinstance(value, sp.MatrixBase):
        return [
            [json_expr(value[i, k]) for k in range(value.shape[1])] for i in range(value.shape[0])
        ]
    if isinstance(value, tuple):
        return [json_expr(x) for x in value]
    return json_expr(value)


def steps_json(steps: Sequence[Step]) -> list[dict[str, Any]]:
    """The steps as JSON-ready data: ``[{step, title, coordinate, rows: [{name, value}]}]``.

    A row without a name (``"name": null``) is an equation ``value = 0``.
    """
    out = []
    for number, step in enumerate(steps, 1):
        rows = []
        for row in step.rows:
            if isinstance(row.lhs, Label):
                rows.append({"name": row.lhs.key, "value": _json_value(row.value)})
            else:
                rows.append({"name": None, "value": json_expr(row.lhs)})
        out.append(
            {
                "step": number,
                "key": step.key,
                "title": step.title,
                "coordinate": step.coordinate,
                "rows": rows,
                "note": step.note,
            }
        )
    return out


def render_steps(
    d: Derivation,
    fmt: str,
    *,
    standalone: bool = False,
    sections: Sequence[Section] = (),
    steps: Sequence[Step] | None = None,
    width: float | None = None,
) -> str:
    """The transcript of ``d`` in ``fmt``; JSON is the derivation's JSON plus a ``steps`` key.

    ``steps`` is :func:`transcript` of ``d``, computed here if not given.
    """
    steps = transcript(d) if steps is None else steps
    if fmt in ("text", "latex", "markdown"):
        from .render import _printer

        return str(
            _printer(fmt, standalone, width).doprint(steps_document(d, steps, sections, fmt))
        )
    if fmt == "json":
        section = Section("Steps", json={"steps": steps_json(steps)})
        return render(d, "json", sections=(*sections, section))
    raise ValueError(f"unknown format {fmt!r}")
