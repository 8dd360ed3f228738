"""How the results of ``lagrange modes`` are presented: the analysis of :mod:`.modes` as
:class:`render.Section` rows and notes for each output format (equilibria with their stability,
the linearization's matrices, the normal modes), which the layout layer lays out.

Pure presentation: nothing here solves or simplifies beyond tidying what is shown.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy as sp

from .modes import Analysis, Equilibrium, Mode, _full_point
from .simplification import tidy

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _number(x: float, style: str) -> str:
    """``x`` to six significant digits (``1.2·10^-5`` / ``1.2 \\cdot 10^{-5}``)."""
    text = f"{x:.6g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        power = str(int(exponent))
        text = f"{mantissa}·10^{power}" if style == "text" else f"{mantissa} \\cdot 10^{{{power}}}"
    return text.replace("-", "−") if style == "text" else text


def _words(text: str, style: str) -> str:
    return text if style == "text" else f"\\text{{{text}}}"


def _tuple(items: Sequence[str], style: str) -> str:
    if len(items) == 1:
        return items[0]
    inner = ", ".join(items)
    return f"({inner})" if style == "text" or "\\frac" not in inner else f"\\left({inner}\\right)"


def _about(style: str) -> str:
    return " ≈ " if style == "text" else " \\approx "


def _label(text: str, latex: str, style: str) -> str:
    return text if style == "text" else latex


def _plain(value: sp.Expr) -> bool:
    """A value that needs no decimal approximation: rational, or a rational multiple of π."""
    return bool(value.is_Rational or (value / sp.pi).is_Rational)


def _point(e: Equilibrium, q: Sequence[sp.Symbol], style: str) -> tuple[str, str]:
    """``(θ₁, θ₂)`` and ``(0, π)``, with decimals where the values are not plain."""
    from .hamiltonian import show

    names = [x for x in q if x in e.point]
    if not names:
        return "q", _words("any configuration", style)
    lhs = _tuple([show(x, style) for x in names], style)
    shown = [
        _number(float(v), style) if v.is_Float else show(v, style)
        for v in (e.point[x] for x in names)
    ]
    rhs = _tuple(shown, style)
    if e.values is not None and not all(_plain(e.point[x]) or e.point[x].is_Float for x in names):
        rhs += _about(style) + _tuple([_number(e.values[x], style) for x in names], style)
    return lhs, rhs


def _stability(e: Equilibrium, style: str) -> str:
    """``stable at the parameter values; stable where R·ω² − g > 0``."""
    from .hamiltonian import show

    def names(xs: Sequence[sp.Symbol]) -> str:  # inside \\text{}: math mode for the letters
        return ", ".join(show(x, "text") if style == "text" else f"${show(x, style)}$" for x in xs)

    words = e.stability + (" at the parameter values" if e.decided == "numeric" else "")
    if e.neutral:
        words += f" (neutral in {names(e.neutral)})"
    if e.free and e.point:
        words = f"{names(e.free)} arbitrary; " + words
    if e.singular:
        words += "; M is singular here (a coordinate singularity)"
    if not e.condition:
        return _words(words, style)
    need = " and ".join(show(c, style) + " > 0" for c in e.condition)
    if style == "text":
        return f"{words}; stable where {need}"
    return f"\\text{{{words}; stable where }} {need}"


def sections(a: Analysis, fmt: str) -> list[Any]:
    """The analysis as three :class:`render.Section` objects for output format ``fmt``."""
    from .hamiltonian import style_of

    style = style_of(fmt)
    return [_equilibria_section(a, style), _linear_section(a, style), _modes_section(a, style)]


def _equilibria_section(a: Analysis, style: str) -> Any:
    from .render import Section, json_expr

    d = a.derivation
    q = d.state.q
    rows: list[tuple[Any, ...]] = []
    notes: list[str] = []
    if a.conservative:
        rest = {v: sp.S.Zero for v in d.state.qd}
        U_eff = tidy(-d.lagrangian.xreplace(rest).xreplace(a.settings))
        rows.append((_label("U_eff", "U_{\\mathrm{eff}}", style), U_eff))
        notes.append(
            "Equilibria solve ∂U_eff/∂q = 0 with U_eff = −L(q, q̇ = 0); stable where the Hessian"
            " K₀ of U_eff is positive definite."
        )
    else:
        notes.append(
            "Equilibria solve F(q, q̇ = 0) = 0; stable where K₀ = −∂F/∂q is positive definite."
        )
    for e in a.equilibria:
        lhs, rhs = _point(e, q, style)
        rows.append((lhs, rhs, _stability(e, style)))  # the stability as an aside
    if not a.equilibria and a.searched:
        notes.append("No equilibrium found: no configuration balances the forces at rest.")
    elif not a.searched:
        notes.append(
            "Not solved: the equations are too large for a closed form, and without values for"
            " every parameter there is no numerical search (give them in the file or with --set)."
        )
    if any(e.found == "numeric" for e in a.equilibria):
        notes.append("Some equilibria were found numerically, from the parameter values.")
    settings = {x.name: json_expr(v) for x, v in sorted(a.settings.items(), key=str)}
    if settings:
        notes.append("With " + ", ".join(f"{k} = {v}" for k, v in settings.items()) + " (--set).")
    return Section(
        "Equilibria",
        rows=tuple(rows),
        text_notes=tuple(notes),
        json={
            "equilibria": [_equilibrium_json(e, q) for e in a.equilibria],
            "equilibria_searched": a.searched,
            "set_parameters": settings,
        },
    )


def _linear_section(a: Analysis, style: str) -> Any:
    from .hamiltonian import show_matrix
    from .layout import Eq
    from .render import Section, json_expr, unicode_name

    chosen = a.chosen
    if chosen is None or a.M0 is None or a.K0 is None or a.C0 is None:
        return Section(
            "Linearization",
            text_notes=("No equilibrium to linearize about.",),
            json={"linearization": None},
        )
    q = a.derivation.state.q
    lhs, rhs = _point(chosen, q, style)
    damped = any(x != 0 for x in a.C0)
    rows: list[Any]
    if style == "text":
        title = f"Linearization about {lhs} = {rhs}"
        equation = "M₀·δq̈ + " + ("C₀·δq̇ + " if damped else "") + "K₀·δq"
        rows = []
    else:
        title = "Linearization"
        equation = "M_{0} \\delta\\ddot{q} + " + ("C_{0} \\delta\\dot{q} + " if damped else "")
        equation += "K_{0} \\delta q"
        rows = [(lhs, rhs)]
    rows.append((equation, "0"))
    for text, latex, m in [("M₀", "M_{0}", a.M0), ("C₀", "C_{0}", a.C0), ("K₀", "K_{0}", a.K0)]:
        if text == "C₀" and not damped:
            continue
        if style == "text":
            rows.append((text, show_matrix(m, style)))
        else:  # a matrix: the layout layer writes it entry by entry where it does not fit
            rows.append(Eq(latex, sp.ImmutableMatrix(m), label=latex.replace("_{0}", "^{0}")))
    dq = _tuple(["δ" + unicode_name(x.name) for x in q], "text")
    return Section(
        title,
        rows=tuple(rows),
        text_notes=(f"δq = q − q₀ = {dq}.",),
        json={
            "linearization": {
                "about": {x.name: json_expr(v) for x, v in _full_point(chosen).items()},
                "M0": _matrix_json(a.M0),
                "C0": _matrix_json(a.C0),
                "K0": _matrix_json(a.K0),
            }
        },
    )


def _modes_section(a: Analysis, style: str) -> Any:
    from .hamiltonian import show
    from .render import Section

    q = a.derivation.state.q
    rows: list[tuple[Any, ...]] = []
    notes: list[str] = []
    if a.modes:
        notes.append(
            "ω² are the roots of det(K₀ − ω² M₀) = 0 and a the mode shapes, (K₀ − ω² M₀) a = 0,"
            " components in the order " + _tuple([show(x, "text") for x in q], "text") + "."
        )
    largest = max([1.0, *(abs(m.value) for m in a.modes if m.value is not None)])
    for k, m in enumerate(a.modes, start=1):
        sub = str(k).translate(_SUBSCRIPTS)
        symbolic = not m.omega_squared.is_Float
        value: Any = m.omega_squared if symbolic else _number(m.value or 0.0, style)
        about = ""
        if m.value is not None and symbolic and not m.omega_squared.is_Rational:
            about = _about(style).strip() + " " + _number(m.value, style)
        if style == "text":  # text keeps the approximation beside the value
            value, about = (
                (show(value, style) if symbolic else value) + (" " + about if about else ""),
                "",
            )
        rows.append((_label(f"ω{sub}²", f"\\omega_{{{k}}}^{{2}}", style), value, about))
        if m.omega is not None and m.period is not None:
            w, T = _number(m.omega, style), _number(m.period, style)
            if style == "text":
                rows.append((f"ω{sub}", f"{w} rad/s   (period T{sub} = {T} s)"))
            else:
                period = f"\\text{{period }} T_{{{k}}} = {T}\\ \\mathrm{{s}}"
                rows.append((f"\\omega_{{{k}}}", f"{w}\\ \\mathrm{{rad/s}}", period))
        elif m.value is not None and abs(m.value) <= 1e-9 * largest:
            notes.append(f"Mode {k}: ω² = 0, no restoring force (a free drift).")
        elif m.value is not None and m.value < 0:
            notes.append(f"Mode {k}: ω² < 0, the motion grows as exp(√(−ω²) t): unstable.")
        if m.shape is not None:
            shape = _tuple(
                [_number(float(x), style) if x.is_Float else show(x, style) for x in m.shape], style
            )
        elif m.shape_values is not None:
            shape = _tuple([_number(x, style) for x in m.shape_values], style)
        else:
            continue
        rows.append((_label(f"a{sub}", f"a_{{{k}}}", style), shape))
    if a.eigenvalues:  # one row each: a list of them would not break across lines
        for k, z in enumerate(a.eigenvalues, 1):
            sub = str(k).translate(_SUBSCRIPTS)
            rows.append((_label(f"s{sub}", f"s_{{{k}}}", style), _complex(z, style)))
        notes.append("s: the eigenvalues of the linearization with C₀, δq ∝ exp(s t).")
    from .conserved import letters

    notes += [letters(n, a.derivation) + "." for n in a.notes]
    if a.chosen is None:
        notes.append("None: there is no equilibrium to oscillate about.")
    return Section(
        "Normal modes",
        rows=tuple(rows),
        text_notes=tuple(notes),
        json={
            "normal_modes": [_mode_json(m) for m in a.modes],
            "linear_eigenvalues": [[z.real, z.imag] for z in a.eigenvalues],
            "modes_notes": list(a.notes),
        },
    )


def _complex(z: complex, style: str) -> str:
    if z.imag == 0:
        return _number(z.real, style)
    sign = "+" if z.imag > 0 else ("−" if style == "text" else "-")
    i = "i" if style == "text" else "\\,i"
    return f"{_number(z.real, style)} {sign} {_number(abs(z.imag), style)}{i}"


def _matrix_json(m: sp.Matrix) -> list[list[str]]:
    from .render import json_expr

    return [[json_expr(m[i, k]) for k in range(m.cols)] for i in range(m.rows)]


def _equilibrium_json(e: Equilibrium, q: Sequence[sp.Symbol]) -> dict[str, Any]:
    from .render import json_expr

    return {
        "point": {x.name: json_expr(e.point[x]) for x in q if x in e.point},
        "values": None if e.values is None else {x.name: e.values[x] for x in q if x in e.point},
        "free": [x.name for x in e.free],
        "stability": e.stability,
        "decided": e.decided,
        "stable_where_positive": [json_expr(c) for c in e.condition],
        "neutral": [x.name for x in e.neutral],
        "found": e.found,
        "singular_mass_matrix": e.singular,
        "hessian": _matrix_json(e.hessian),
    }


def _mode_json(m: Mode) -> dict[str, Any]:
    from .render import json_expr

    return {
        "omega_squared": json_expr(m.omega_squared),
        "omega_squared_value": m.value,
        "omega": m.omega,
        "period": m.period,
        "shape": None if m.shape is None else [json_expr(x) for x in m.shape],
        "shape_values": None if m.shape_values is None else list(m.shape_values),
    }
