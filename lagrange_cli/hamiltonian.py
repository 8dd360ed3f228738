"""The Hamiltonian picture: generalized momenta, the Legendre transform and Hamilton's equations.

With p_i = ∂L/∂q̇_i, a Lagrangian quadratic in the velocities, L = ½ q̇ᵀ M q̇ + bᵀ q̇ + L₀, gives
p = M q̇ + b, so where M is invertible (Goldstein §8.1)

    q̇ = M⁻¹ (p − b),      H(q, p, t) = ½ (p − b)ᵀ M⁻¹ (p − b) − L₀,

and Hamilton's equations, with the non-conservative terms of the Euler–Lagrange equations
(dissipation R, generalized forces Q, constraint forces Σ_j λ_j ∂f_j/∂q) carried over, read

    q̇_i = ∂H/∂p_i,      ṗ_i = −∂H/∂q_i − ∂R/∂q̇_i + Q_i + Σ_j λ_j ∂f_j/∂q_i,

the velocities in R and Q replaced by q̇(q, p, t). A Lagrangian that is not quadratic in the
velocities is inverted with ``solve`` when that is small and has one solution. Momentum symbols
are ``p_<coordinate>`` (names starting ``p_`` are reserved in the file format for this).

This module also owns how momenta are displayed (p_θ, ``p_{\\theta}``) and the small helpers
that print an expression or a matrix in the text or LaTeX style of a :class:`render.Section`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from . import limits
from .display import Displayable
from .mechanics import Derivation
from .simplification import expand, ops, tidy, tidy_ratio

#: Past this many coordinates (a diagonal M: MAX_DIAGONAL), or this size of M, the Legendre
#: transform is not attempted: M⁻¹ of a full 6×6 trigonometric matrix takes minutes.
MAX_COORDINATES = 4
MAX_DIAGONAL = 40
INVERSE_BUDGET = 3_000
#: Hamilton's equations for ṗ are tidied only below this size (cancelling is superlinear).
TIDY_BUDGET = 6_000
#: p = ∂L/∂q̇ of a Lagrangian not quadratic in q̇ is handed to ``solve`` only up to this size.
SOLVE_BUDGET = 200


def momentum_symbol(q: sp.Symbol) -> sp.Symbol:
    """The momentum ``p_q`` conjugate to coordinate ``q``."""
    return sp.Symbol(f"p_{q.name}", real=True)


@dataclass(frozen=True)
class Hamiltonian(Displayable):
    """Momenta, and where the Legendre transform exists, H and Hamilton's equations."""

    derivation: Derivation
    momenta: tuple[sp.Symbol, ...]
    momentum_expressions: tuple[sp.Expr, ...]  # p_i = ∂L/∂q̇_i in q, q̇, t
    hamiltonian: sp.Expr | None = None  # H(q, p, t)
    velocities: tuple[sp.Expr, ...] | None = None  # q̇_i = ∂H/∂p_i in q, p, t
    momentum_rates: tuple[sp.Expr, ...] | None = None  # ṗ_i in q, p, t (and λ_j)
    note: str = ""


def hamiltonian(d: Derivation) -> Hamiltonian:
    """Momenta, H(q, p, t) and Hamilton's equations of the derivation ``d``."""
    s = d.state
    n = s.n
    L = d.lagrangian
    momenta = tuple(momentum_symbol(q) for q in s.q)
    if limits.too_large_to_analyse(d):
        return Hamiltonian(
            d,
            momenta,
            tuple(sp.diff(L, v) for v in s.qd),
            note="the system is large (L, M and F have too many tree nodes for their size,"
            " see 'Limits' in docs/system-file.md): the Legendre transform was not attempted",
        )
    p_of_v = tuple(tidy(sp.diff(L, v)) for v in s.qd)
    base = Hamiltonian(d, momenta, p_of_v)
    limit = MAX_DIAGONAL if d.mass_matrix.is_diagonal() else MAX_COORDINATES
    if n > limit or sum(ops(e) for e in d.mass_matrix) > INVERSE_BUDGET:
        return _with_note(
            base,
            f"the system is large ({n} coordinates): the Legendre transform was not attempted",
        )
    M = sp.Matrix(d.mass_matrix)
    extras = [
        f - sp.diff(d.system.dissipation, v) for f, v in zip(d.system.forces, s.qd, strict=True)
    ]
    if not (M.free_symbols & set(s.qd)):
        quadratic = _quadratic_inverse(d, M)
        if quadratic is None:
            return _with_note(
                base,
                "the mass matrix is singular: the momenta do not determine the velocities,"
                " so there is no Hamiltonian (the Legendre transform is not invertible)",
            )
        velocities, parts, rest = quadratic
        at = dict(zip(s.qd, velocities, strict=True))
        H = sp.Add(*(tidy_ratio(N, D) for N, D in parts), tidy(-rest))
        rates = []
        for i, q in enumerate(s.q):
            # −∂H/∂q of H = Σ N/D − L₀, term by term: −N_q/D + N D_q/D² + ∂L₀/∂q.
            terms = [tidy(sp.diff(rest, q))]
            for N, D in parts:
                terms.append(tidy_ratio(-sp.diff(N, q), D))
                dD = sp.diff(D, q)
                if dD != 0:
                    terms.append(tidy_ratio(N * dD, D) / D)
            if extras[i] != 0:
                terms.append(_tidy_rational(extras[i].xreplace(at)))
            rates.append(sp.Add(*terms))
    else:
        solved = _solve_velocities(d, momenta, p_of_v)
        if solved is None:
            return _with_note(
                base,
                "L is not quadratic in the velocities and p = ∂L/∂q̇ could not be solved"
                " for q̇ uniquely: no Hamiltonian",
            )
        velocities = solved
        at = dict(zip(s.qd, velocities, strict=True))
        H = sum((p * v for p, v in zip(momenta, velocities, strict=True)), sp.S.Zero)
        H = _tidy_rational(H - L.xreplace(at))
        rates = [_tidy_rational(-sp.diff(H, q) + extras[i].xreplace(at)) for i, q in enumerate(s.q)]
    for i in range(n):
        for j, lam in enumerate(d.multipliers):
            if d.constraint_jacobian[j, i] != 0:
                rates[i] += lam * d.constraint_jacobian[j, i]
    return Hamiltonian(
        d,
        momenta,
        p_of_v,
        hamiltonian=H,
        velocities=tuple(velocities),
        momentum_rates=tuple(rates),
    )


def _with_note(h: Hamiltonian, note: str) -> Hamiltonian:
    return Hamiltonian(h.derivation, h.momenta, h.momentum_expressions, note=note)


def _tidy_rational(expr: sp.Expr) -> sp.Expr:
    """A rational function of momenta in its shortest usual form, within a budget."""
    if ops(expr) > TIDY_BUDGET:
        return expr
    numerator, denominator = sp.fraction(sp.together(expr))
    return tidy_ratio(sp.expand(numerator), denominator)


def _quadratic_inverse(
    d: Derivation, M: sp.Matrix
) -> tuple[list[sp.Expr], list[tuple[sp.Expr, sp.Expr]], sp.Expr] | None:
    """For L = ½ q̇ᵀ M q̇ + bᵀ q̇ + L₀: q̇ = M⁻¹ (p − b), the parts N/D of ½ (p − b)ᵀ M⁻¹ (p − b)
    and L₀; or None where M is singular."""
    s = d.state
    n = s.n
    at_rest = {v: 0 for v in s.qd}
    rest = tidy(d.lagrangian.xreplace(at_rest))
    b = [tidy(sp.diff(d.lagrangian, v).xreplace(at_rest)) for v in s.qd]
    shifted = [momentum_symbol(q) - bi for q, bi in zip(s.q, b, strict=True)]
    if M.is_diagonal():
        diagonal = [tidy(M[i, i]) for i in range(n)]
        if any(x == 0 for x in diagonal):
            return None
        velocities = [tidy_ratio(shifted[i], diagonal[i]) for i in range(n)]
        parts = [(expand(shifted[i] ** 2), 2 * diagonal[i]) for i in range(n) if shifted[i] != 0]
        return velocities, parts, rest
    det = tidy(M.det(method="berkowitz"))
    if det == 0:
        return None
    adjugate = M.adjugate(method="berkowitz").applyfunc(tidy)
    velocities = []
    for i in range(n):
        numerator = sum((adjugate[i, k] * shifted[k] for k in range(n)), sp.S.Zero)
        velocities.append(tidy_ratio(tidy(numerator), det))
    form = sum(
        (adjugate[i, k] * shifted[i] * shifted[k] for i in range(n) for k in range(n)), sp.S.Zero
    )
    return velocities, [(tidy(form), 2 * det)], rest


def _solve_velocities(
    d: Derivation, momenta: Sequence[sp.Symbol], p_of_v: Sequence[sp.Expr]
) -> list[sp.Expr] | None:
    """Solve p = ∂L/∂q̇ for q̇ when that is small and has exactly one solution."""
    s = d.state
    if s.n > 2 or sum(ops(e) for e in p_of_v) > SOLVE_BUDGET:
        return None
    equations = [p - e for p, e in zip(momenta, p_of_v, strict=True)]
    try:
        solutions = sp.solve(equations, list(s.qd), dict=True)
    except (NotImplementedError, ValueError):
        return None
    if len(solutions) != 1 or set(solutions[0]) != set(s.qd):
        return None
    return [tidy(solutions[0][v]) for v in s.qd]


# -- display ------------------------------------------------------------------------------------
def show(expr: Any, style: str) -> str:
    """``expr`` printed in ``style`` ("text" or "latex"), momenta as p_θ / ``p_{\\theta}``."""
    from .render import latex_sum, text_sum

    return str(text_sum(expr) if style == "text" else latex_sum(expr))


def show_name(name: str, style: str, dots: int = 0) -> str:
    """The name ``name`` (a coordinate, ``p_q`` or ``h``) with ``dots`` time derivatives."""
    if name.startswith("p_") and len(name) > 2:
        from .render import latex_name, unicode_name

        base = name[2:]
        if style == "text":
            p = "p" + ("\u0307" if dots == 1 else "\u0308" if dots == 2 else "")
            return f"{p}_{unicode_name(base)}"
        p = "p" if not dots else ("\\dot{p}" if dots == 1 else "\\ddot{p}")
        return f"{p}_{{{latex_name(base)}}}"
    suffix = "" if not dots else ("_dot" if dots == 1 else "_ddot")
    return show(sp.Symbol(name + suffix), style)


def show_matrix(matrix: Any, style: str) -> str:
    """A matrix (or column) in ``style``: ``[a, b; c, d]`` as text, a pmatrix in LaTeX."""
    m = sp.Matrix(matrix)
    if style == "text":
        return (
            "["
            + "; ".join(", ".join(show(x, style) for x in m.row(i)) for i in range(m.rows))
            + "]"
        )
    body = " \\\\ ".join(" & ".join(show(x, style) for x in m.row(i)) for i in range(m.rows))
    return f"\\begin{{pmatrix}} {body} \\end{{pmatrix}}"


def style_of(fmt: str) -> str:
    """The display style of an output format: "text" for text, else "latex"."""
    return "text" if fmt == "text" else "latex"


# -- the section added to `derive --hamiltonian` ------------------------------------------------
def section(h: Hamiltonian, fmt: str) -> Any:
    """The Hamiltonian as a :class:`render.Section` for output format ``fmt``."""
    from .render import Section, json_expr

    d = h.derivation
    s = d.state
    style = style_of(fmt)
    rows: list[tuple[str, Any]] = []
    for p, e in zip(h.momenta, h.momentum_expressions, strict=True):
        rows.append((show_name(p.name, style), e))
    notes: list[str] = []
    if h.hamiltonian is not None:
        assert h.velocities is not None and h.momentum_rates is not None
        rows.append(("H", h.hamiltonian))
        for q, v in zip(s.q, h.velocities, strict=True):
            rows.append((show_name(q.name, style, dots=1), v))
        for p, r in zip(h.momenta, h.momentum_rates, strict=True):
            rows.append((show_name(p.name, style, dots=1), r))
        notes.append(
            "Hamilton's equations: q̇ = ∂H/∂p, ṗ = −∂H/∂q"
            + (" plus the non-conservative terms" if _nonconservative(d) else "")
            + (" (λ: the constraint multipliers)" if d.multipliers else "")
        )
        held = _velocity_constraints(h)
        for g in held:
            rows.append((show(g, style), "0"))
        if held:
            notes.append(
                "The velocity constraints hold with q̇ = ∂H/∂p (the rows = 0 above); they"
                " determine their multipliers, which enter ṗ as λ·a"
            )
    else:
        notes.append(f"No Hamiltonian: {h.note}.")
    if style == "latex":
        notes = [n.replace("q̇", "$\\dot{q}$").replace("ṗ", "$\\dot{p}$") for n in notes]
    json: dict[str, Any] = {
        "momenta": {
            p.name: json_expr(e) for p, e in zip(h.momenta, h.momentum_expressions, strict=True)
        },
        "hamiltonian": None if h.hamiltonian is None else json_expr(h.hamiltonian),
        "hamilton_equations": None,
    }
    if h.velocities is not None and h.momentum_rates is not None:
        equations = {q.name + "_dot": json_expr(v) for q, v in zip(s.q, h.velocities, strict=True)}
        equations.update(
            {
                p.name + "_dot": json_expr(r)
                for p, r in zip(h.momenta, h.momentum_rates, strict=True)
            }
        )
        json["hamilton_equations"] = equations
    if d.velocity_constraints:
        json["hamilton_velocity_constraints"] = [json_expr(g) for g in _velocity_constraints(h)]
    if h.note:
        json["hamiltonian_note"] = h.note
    return Section("Hamiltonian", rows=tuple(rows), text_notes=tuple(notes), json=json)


def _velocity_constraints(h: Hamiltonian) -> list[sp.Expr]:
    """The velocity constraints a·q̇ + b with q̇ = q̇(q, p, t) (empty without a Hamiltonian)."""
    d = h.derivation
    if h.velocities is None or not d.velocity_constraints:
        return []
    at = dict(zip(d.state.qd, h.velocities, strict=True))
    return [_tidy_rational(g.xreplace(at)) for g in d.velocity_constraints]


def _nonconservative(d: Derivation) -> bool:
    return d.system.dissipation != 0 or any(f != 0 for f in d.system.forces)
