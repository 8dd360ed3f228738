"""Conserved quantities read off the Lagrangian: cyclic momenta and the energy function.

- A coordinate q is *cyclic* when ∂L/∂q = 0, no generalized force or dissipation acts on it and
  no constraint involves it; then its Euler–Lagrange equation is d/dt ∂L/∂q̇ = 0, so the
  momentum p_q = ∂L/∂q̇ is conserved (Goldstein §2.6).
- The *energy function* h = Σ q̇_i ∂L/∂q̇_i − L obeys dh/dt = −∂L/∂t + Σ q̇_i (Q_i − ∂R/∂q̇_i)
  + Σ_j λ_j ∂f_j/∂t (Goldstein §2.7), so it is conserved when L has no explicit time
  dependence, nothing dissipates, the generalized forces do no work (Σ Q_i q̇_i ≡ 0: none, or a
  magnetic or gyroscopic force) and the constraints are fixed in time.
  A velocity constraint a·q̇ + b = 0 adds the power λ a·q̇ = −λ b: none when b = 0, even where
  a depends on time (ideal constraints; Neimark & Fufaev ch. III). Its force λ a_q also acts on a
  cyclic q whose velocity it involves, so p_q is then not conserved (the Chaplygin sled's x).
  h = T + U exactly when T is a homogeneous quadratic form in the velocities and U does not
  depend on them — not, for example, on a hoop spinning at a fixed rate, where h = T₂ − T₀ + U.

All checks are structural or on small expressions (within :data:`TIDY_BUDGET`), so this runs on
every derivation at negligible cost.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .mechanics import Derivation
from .simplification import ops, tidy

#: Expressions larger than this are not simplified here (shown as they are, or not decided).
TIDY_BUDGET = 3_000
#: Only below this size of L is a coordinate that appears in it tested for ∂L/∂q = 0 anyway.
CYCLIC_BUDGET = 200


@dataclass(frozen=True)
class Conserved:
    """One conserved quantity: its name (``p_phi`` or ``h``), expression and why it is conserved."""

    name: str
    expression: sp.Expr
    reason: str
    kind: str  # "momentum" or "energy"
    equals_total_energy: bool | None = None  # for the energy: whether h = T + U


@dataclass(frozen=True)
class Report:
    """The conserved quantities of a derivation, and why others are not."""

    quantities: tuple[Conserved, ...]
    remarks: tuple[str, ...] = ()


def _is_zero(expr: sp.Expr) -> bool | None:
    """Whether ``expr`` vanishes identically: True, False, or None when too large to tell."""
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    if ops(expr) > TIDY_BUDGET:
        return None
    return bool(tidy(expr) == 0)


def _small_tidy(expr: sp.Expr) -> sp.Expr:
    return tidy(expr) if ops(expr) <= TIDY_BUDGET else expr


def _partials(L: sp.Expr) -> Callable[[sp.Symbol], sp.Expr]:
    """∂L/∂x, differentiating only the terms of L that contain x (many coordinates: O(n))."""
    terms: dict[sp.Symbol, list[sp.Expr]] = {}
    for term in sp.Add.make_args(L):
        for symbol in term.free_symbols:
            terms.setdefault(symbol, []).append(term)
    return lambda x: sp.Add(*[sp.diff(t, x) for t in terms.get(x, ())])


def conserved_quantities(d: Derivation) -> Report:
    """The cyclic momenta and, when conserved, the energy function of the derivation ``d``."""
    s = d.state
    system = d.system
    L = d.lagrangian
    found: list[Conserved] = []
    remarks: list[str] = []
    small = ops(L) <= CYCLIC_BUDGET
    partial = _partials(L)
    for i, (q, v) in enumerate(zip(s.q, s.qd, strict=True)):
        # L is tidied: a coordinate still in a large L is taken to be really there.
        if q in L.free_symbols and not (small and _is_zero(partial(q))):
            continue
        blockers = []
        if system.forces[i] != 0:
            blockers.append("a generalized force acts on it")
        if system.dissipation != 0 and sp.diff(system.dissipation, v) != 0:
            blockers.append("it is damped")
        if any(q in f.free_symbols for f in system.constraints):
            blockers.append("a constraint involves it")
        if any(v in g.free_symbols for g in system.velocity_constraints):
            # the force λ_k a_k of a velocity constraint has a component along q: ṗ_q = λ_k a_kq
            blockers.append(
                f"a velocity constraint involves its velocity (its force acts along {q.name})"
            )
        if blockers:
            remarks.append(
                f"p_{q.name} is not conserved: {q.name} is cyclic, but {' and '.join(blockers)}"
            )
            continue
        found.append(
            Conserved(
                f"p_{q.name}",
                _small_tidy(partial(v)),
                f"{q.name} is cyclic: L does not depend on {q.name} and no force acts on it",
                "momentum",
            )
        )
    energy, why_not = _energy(d)
    if energy is not None:
        found.append(energy)
    else:
        remarks.append(f"h is not conserved: {why_not}")
    return Report(tuple(found), tuple(remarks))


def _energy(d: Derivation) -> tuple[Conserved | None, str]:
    s = d.state
    system = d.system
    L = d.lagrangian
    reasons = []
    if s.time in L.free_symbols:
        zero = _is_zero(sp.diff(L, s.time))
        if zero is not True:
            reasons.append(
                "L depends explicitly on time" if zero is False else "L may depend on time"
            )
    if system.dissipation != 0:
        reasons.append("the system is damped (R ≠ 0)")
    forced = [q.name for q, f in zip(s.q, system.forces, strict=True) if f != 0]
    # dh/dt gains the power P = Σ Q_i q̇_i of the generalized forces: a force that does no work
    # (P ≡ 0, a magnetic force q B (ẏ, −ẋ), a gyroscopic coupling) leaves h conserved
    power = sum((f * v for f, v in zip(system.forces, s.qd, strict=True)), sp.S.Zero)
    work_free = bool(forced) and _is_zero(power) is True
    if forced and not work_free:
        reasons.append("a generalized force acts on " + ", ".join(forced))
    if any(s.time in f.free_symbols for f in system.constraints):
        reasons.append("a constraint moves with time")
    # a velocity constraint a·q̇ + b = 0 does work λ·a·q̇ = −λ·b: none when b = 0, even when a
    # depends on time (the force stays perpendicular to every allowed velocity)
    rest = {v: sp.S.Zero for v in s.qd}
    if any(_is_zero(g.xreplace(rest)) is not True for g in system.velocity_constraints):
        reasons.append(
            "a velocity constraint a·q̇ + b = 0 has a part b ≠ 0 without velocities, so its"
            " force does work (power −λ·b)"
        )
    if reasons:
        return None, "; ".join(reasons)
    cause = "L does not depend on time, and no dissipation, force or moving constraint acts"
    if work_free:
        cause = (
            "L does not depend on time, no dissipation or moving constraint acts, and the"
            f" generalized forces on {', '.join(forced)} do no work (Σ Q·q̇ = 0)"
        )
    if system.velocity_constraints:
        moving = any(s.time in g.free_symbols for g in system.velocity_constraints)
        cause += (
            "; the velocity constraints a·q̇ = 0 have no part without velocities (b = 0), so"
            " their forces do no work (power λ·a·q̇ = 0)"
            + (", though a depends on time" if moving else "")
        )
    total = _is_total_energy(d)
    if total is True:
        expression = d.kinetic + d.potential
        return Conserved(
            "h", expression, cause + "; h = T + U, the total energy", "energy", True
        ), ""
    partial = _partials(L)
    h = sp.Add(*[v * partial(v) for v in s.qd]) - L
    if total is False:
        note = "; h ≠ T + U, because T is not a quadratic form in the velocities alone"
        if any(sp.diff(d.potential, v) != 0 for v in s.qd):
            note = "; h ≠ T + U, because the potential depends on the velocities"
    else:
        note = "; whether h = T + U was not decided (large expressions)"
    return Conserved("h", _small_tidy(h), cause + note, "energy", total), ""


def _is_total_energy(d: Derivation) -> bool | None:
    """Whether h = T + U: T a homogeneous quadratic form in the velocities, U free of them.

    Cheap tests only: T is quadratic when M = ∂²T/∂q̇² has no velocities; it has no part of
    degree 0 when T(q, 0, t) = 0, and none of degree 1 when T(q, −q̇, t) = T(q, q̇, t), which
    SymPy sees without expanding because (−a)(−b) = ab and (−a)² = a² are automatic.
    """
    s = d.state
    velocities = set(s.qd)
    if d.potential.free_symbols & velocities:
        return False
    if d.mass_matrix.free_symbols & velocities:
        return False
    T = d.kinetic
    degree0 = _is_zero(T.xreplace({v: sp.S.Zero for v in s.qd}))
    odd = T - T.xreplace({v: -v for v in s.qd})
    degree1 = True if odd == 0 else _is_zero(odd)
    if degree0 is False or degree1 is False:
        return False
    if degree0 is None or degree1 is None:
        return None
    return True


# -- presentation -------------------------------------------------------------------------------
def section(report: Report, d: Derivation, fmt: str) -> Any:
    """The conserved quantities as a :class:`render.Section` for output format ``fmt``."""
    from .hamiltonian import show_name, style_of
    from .render import Section, json_expr, unicode_name

    style = style_of(fmt)
    rows = []
    notes = []
    for c in report.quantities:
        remark = ""
        if style == "latex":  # a short reason, on a line of its own below the value
            if c.kind == "momentum":
                remark = f"\\text{{(}}{show_name(c.name[2:], style)}\\text{{ cyclic)}}"
            elif c.equals_total_energy is not None:
                relation = "=" if c.equals_total_energy else "\\neq"
                remark = f"\\text{{(energy function, }} h {relation} T + U\\text{{)}}"
        rows.append((show_name(c.name, style), c.expression, remark))
        label = "h" if c.name == "h" else "p_" + unicode_name(c.name[2:])
        notes.append(f"{label}: {letters(c.reason, d)}")
    if not report.quantities:
        notes.append("None found.")
    notes += [letters(r, d) + "." for r in report.remarks]
    json = {
        "conserved": [
            {
                "name": c.name,
                "expression": json_expr(c.expression),
                "reason": c.reason,
                "kind": c.kind,
                **({"equals_total_energy": c.equals_total_energy} if c.kind == "energy" else {}),
            }
            for c in report.quantities
        ]
    }
    return Section("Conserved quantities", rows=tuple(rows), text_notes=tuple(notes), json=json)


def letters(text: str, d: Derivation) -> str:
    """``text`` with the coordinate names in it as letters (θ for theta), for text and Markdown."""
    import re

    from .render import unicode_name

    names = {q.name for q in d.state.q}

    def letters(word: str) -> str:
        if word in names:
            return unicode_name(word)
        if word.startswith("p_") and word[2:] in names:
            return "p_" + unicode_name(word[2:])
        return word

    return re.sub(r"\b[A-Za-z][A-Za-z0-9_]*\b", lambda m: letters(m.group(0)), text)


def derive_sections(d: Derivation, fmt: str, *, hamiltonian: bool = False) -> list[Any]:
    """What the analyses add to ``lagrange derive``: the Hamiltonian (with ``--hamiltonian``) and
    the conserved quantities (always), as :class:`render.Section` objects for ``fmt``."""
    out = []
    if hamiltonian:
        from . import hamiltonian as legendre

        out.append(legendre.section(legendre.hamiltonian(d), fmt))
    out.append(section(conserved_quantities(d), d, fmt))
    return out
