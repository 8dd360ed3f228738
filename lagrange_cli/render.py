"""Rendering a derivation: readable Unicode text, LaTeX, Markdown and the JSON contract.

Every function here is pure: a :class:`~lagrange_cli.mechanics.Derivation` in, a string out.
Time derivatives are shown as dots (θ̇, l̈; ``\\dot{\\theta}``, ``\\ddot{l}``), Greek names as
letters, ``theta_1`` as θ₁ / ``\\theta_{1}``. JSON expressions use SymPy's own syntax with our
plain names (``theta_dot``), so ``sympy.parse_expr`` reads them back.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp
from sympy.printing.str import StrPrinter

from .forms import display
from .mechanics import Derivation

FORMATS = ("text", "latex", "json", "markdown")
JSON_FORMAT_VERSION = 1

GREEK = [
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "zeta",
    "eta",
    "theta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "omicron",
    "pi",
    "rho",
    "sigma",
    "tau",
    "upsilon",
    "phi",
    "chi",
    "psi",
    "omega",
]
_GREEK_UNICODE = dict(zip(GREEK, "αβγδεζηθικλμνξοπρστυφχψω", strict=True))
_GREEK_UNICODE.update(
    {n.capitalize(): u for n, u in zip(GREEK, "ΑΒΓΔΕΖΗΘΙΚΛΜΝΞΟΠΡΣΤΥΦΧΨΩ", strict=True)}
)
_LATEX_GREEK_UPPER = {"Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon",
                      "Phi", "Psi", "Omega"}  # fmt: skip
_SUBSCRIPT = str.maketrans("0123456789+-()", "₀₁₂₃₄₅₆₇₈₉₊₋₍₎")
_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


@dataclass(frozen=True)
class Section:
    """An extra block of results (the Hamiltonian, conserved quantities, modes, …) that a
    feature adds to every format. ``rows`` are ``(lhs, rhs)`` pairs of SymPy expressions or
    strings (strings are printed as they are); ``json`` is merged into the JSON object (new keys
    only: the contract never changes a key)."""

    title: str
    rows: tuple[tuple[Any, Any], ...] = ()
    text_notes: tuple[str, ...] = ()
    json: dict[str, Any] = field(default_factory=dict)


def _text_side(x: Any) -> str:
    return x if isinstance(x, str) else text_sum(x)


def _latex_side(x: Any) -> str:
    return x if isinstance(x, str) else latex_sum(x)


# -- names --------------------------------------------------------------------------------------
def _split(name: str) -> tuple[str, list[str], int]:
    """``theta_1_ddot`` → ("theta", ["1"], 2): base, subscripts, number of dots."""
    dots = 0
    if name.endswith("_ddot"):
        name, dots = name[: -len("_ddot")], 2
    elif name.endswith("_dot"):
        name, dots = name[: -len("_dot")], 1
    parts = name.split("_")
    base, subs = parts[0], [p for p in parts[1:] if p]
    match = re.fullmatch(r"([A-Za-z]+?)(\d+)", base)
    if match and not subs:
        base, subs = match.group(1), [match.group(2)]
    return base, subs, dots


def unicode_name(name: str) -> str:
    """θ̇₁ for ``theta_1_dot``."""
    base, subs, dots = _split(name)
    text = _GREEK_UNICODE.get(base, base)
    if dots:
        text = text + ("\u0307" if dots == 1 else "\u0308")
    for sub in subs:
        text += sub.translate(_SUBSCRIPT) if sub.isdigit() else "_" + sub
    return text


def latex_name(name: str) -> str:
    r"""``\dot{\theta}_{1}`` for ``theta_1_dot``."""
    base, subs, dots = _split(name)
    if base in GREEK or base in _LATEX_GREEK_UPPER:
        text = "\\" + base
    elif base == "lambda":
        text = "\\lambda"
    elif len(base) == 1:
        text = base
    else:
        text = f"\\mathrm{{{base}}}"
    if dots:
        text = ("\\dot{" if dots == 1 else "\\ddot{") + text + "}"
    if subs:
        text += (
            "_{"
            + ",".join(s if s.isdigit() or len(s) == 1 else f"\\mathrm{{{s}}}" for s in subs)
            + "}"
        )
    return text


# -- expression printers ------------------------------------------------------------------------
class _UnicodePrinter(StrPrinter):  # type: ignore[misc]
    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return unicode_name(expr.name)

    def _print_Pi(self, expr: sp.Expr) -> str:
        return "π"


def text_expr(expr: sp.Expr) -> str:
    """One-line Unicode form: ``g·cos(θ) − k·l/m + l·θ̇²``."""
    return _text(display(expr))


def _text(expr: sp.Expr) -> str:
    s = _UnicodePrinter({"order": None}).doprint(expr)
    s = s.replace("**", "^")
    s = re.sub(r"\^(\d+)", lambda m: m.group(1).translate(_SUPERSCRIPT), s)
    s = s.replace("*", "·").replace(" - ", " − ")
    return re.sub(r"(^|[(\s])-", lambda m: m.group(1) + "−", s)


def latex_expr(expr: sp.Expr) -> str:
    """LaTeX with dots for time derivatives and our subscripts."""
    return _latex(display(expr))


def _latex(expr: sp.Expr) -> str:
    names = {s: latex_name(s.name) for s in sp.sympify(expr).free_symbols}
    return str(sp.latex(expr, symbol_names=names, mul_symbol=None))


def json_expr(expr: sp.Expr) -> str:
    """SymPy syntax that ``sympy.parse_expr`` reads back (no ``^``)."""
    return str(sp.sstr(expr, order=None))


def _flat_terms(expr: sp.Expr, leading: tuple[sp.Symbol, ...] = ()) -> list[sp.Expr]:
    """The terms of a sum, ready to be read one by one.

    A number times a sum is distributed (``3*(a + b)`` → 3a, 3b), and so is a product whose
    sum factor hides a leading symbol: ``(m1 + m2)*(g*sin(θ1) + l1*θ̈1)`` is read as
    ``(m1 + m2)*l1*θ̈1 + (m1 + m2)*g*sin(θ1)``, so every acceleration stands after its coefficient.
    """
    out: list[sp.Expr] = []
    for term in sp.Add.make_args(expr):
        coefficient, rest = term.as_coeff_Mul()
        if rest.is_Add and coefficient.is_Rational:
            out.extend(_flat_terms(sp.Add(*[coefficient * t for t in rest.args]), leading))
            continue
        hidden = [
            f
            for f in sp.Mul.make_args(term)
            if f.is_Add and any(a in f.free_symbols for a in leading)
        ]
        if hidden:
            from sympy.core.mul import _keep_coeff

            others = sp.Mul(*[f for f in sp.Mul.make_args(rest) if f is not hidden[0]])
            # keep the number outside: (m1 + m2)/2, not m1/2 + m2/2
            pieces = [_keep_coeff(coefficient, others * t) for t in hidden[0].args]
            out.extend(p for piece in pieces for p in _flat_terms(piece, leading))
            continue
        out.append(term)
    return out


def _ordered_terms(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...], split: tuple[sp.Symbol, ...] = ()
) -> list[sp.Expr]:
    """The terms of a sum in reading order: those with the ``leading`` symbols first (in their
    order), then terms with velocities, then the rest, each group in SymPy's usual order."""
    terms = _flat_terms(expr, leading + split)
    ordered = list(sp.Add(*terms, evaluate=False).as_ordered_terms()) if len(terms) > 1 else terms

    def rank(term: sp.Expr) -> int:
        free = term.free_symbols
        for i, a in enumerate(leading):
            if a in free:
                return i
        if any(s.name.endswith("_dot") for s in free if isinstance(s, sp.Symbol)):
            return len(leading)
        return len(leading) + 1

    return sorted(ordered, key=rank)


def _sum(
    expr: sp.Expr,
    leading: tuple[sp.Symbol, ...],
    printer: Any,
    latex: bool,
    split: tuple[sp.Symbol, ...] = (),
) -> str:
    """Print a sum term by term in reading order, each acceleration after its coefficient.

    Sums hiding a ``split`` symbol are distributed too (the Lagrangian's velocities), without
    moving the symbol."""
    expr = display(sp.sympify(expr))
    coefficient, rest = expr.as_coeff_Mul()
    distributable = rest.is_Add and coefficient.is_Rational
    if not expr.is_Add and not distributable and not any(a in expr.free_symbols for a in leading):
        return str(printer(expr))
    minus = "-" if latex else "−"
    parts: list[str] = []
    for term in _ordered_terms(expr, leading, split):
        negative = term.could_extract_minus_sign()
        magnitude = -term if negative else term
        text = _term(magnitude, leading, printer, latex)
        if not parts:
            parts.append(f"{minus}{text}" if negative else text)
        else:
            parts.append(f" {minus} {text}" if negative else f" + {text}")
    return "".join(parts)


def _coefficient(term: sp.Expr, symbol: sp.Symbol) -> sp.Expr | None:
    """``term / symbol`` where ``symbol`` is a plain factor of ``term``, else None.

    Read off the product's factors (no ``cancel``: rendering a 20-link chain term by term must
    stay cheap); a sum coefficient gets its common factors pulled out, 2*(M + m) not 2*M + 2*m.
    """
    factors = list(sp.Mul.make_args(term))
    if symbol not in factors:
        return None
    factors.remove(symbol)
    coefficient = sp.Mul(*factors)
    if symbol in coefficient.free_symbols:
        return None
    if coefficient.is_Add and len(coefficient.args) <= FACTOR_TERMS_LIMIT:
        coefficient = sp.factor_terms(coefficient)
    return coefficient


#: A sum coefficient longer than this is printed as it is (``factor_terms`` grows with its size).
FACTOR_TERMS_LIMIT = 12


def _term(term: sp.Expr, leading: tuple[sp.Symbol, ...], printer: Any, latex: bool) -> str:
    """One positive term; a leading symbol is written after its coefficient (m·l̈, not l̈·m)."""

    def wrap(x: str) -> str:
        return f"\\left({x}\\right)" if latex else f"({x})"

    for a in leading:
        if a not in term.free_symbols:
            continue
        coefficient = _coefficient(term, a)
        if coefficient is None:
            break
        if coefficient == 1:
            return str(printer(a))
        numerator, denominator = sp.fraction(coefficient)
        if denominator == 1:
            numerator = coefficient  # fraction() rebuilds 2*(M + m) as 2*M + 2*m
        if latex:
            c = printer(coefficient)
            return f"{wrap(c) if coefficient.is_Add else c} {printer(a)}"
        if numerator == 1:
            return f"{printer(a)}/{printer(denominator)}"
        n = printer(numerator)
        n = wrap(n) if numerator.is_Add else n
        tail = ""
        if denominator != 1:
            d = printer(denominator)
            tail = "/" + (wrap(d) if denominator.is_Add or denominator.is_Mul else d)
        return f"{n}·{printer(a)}{tail}"
    text = str(printer(term))
    return wrap(text) if term.is_Add else text


def text_sum(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
) -> str:
    """Unicode text of a sum in reading order (accelerations first)."""
    return _sum(expr, leading, _text, latex=False, split=split)


def latex_sum(
    expr: sp.Expr, leading: tuple[sp.Symbol, ...] = (), split: tuple[sp.Symbol, ...] = ()
) -> str:
    """LaTeX of a sum in reading order (accelerations first)."""
    return _sum(expr, leading, _latex, latex=True, split=split)


# -- sections -----------------------------------------------------------------------------------
def _acceleration_pairs(d: Derivation) -> list[tuple[sp.Symbol, sp.Expr]]:
    if d.accelerations is None:
        return []
    return [(qdd, d.accelerations[q]) for q, qdd in zip(d.state.q, d.state.qdd, strict=True)]


def _mass_matrix_entries(d: Derivation) -> list[tuple[str, sp.Expr]]:
    n = d.state.n
    out = []
    for i in range(n):
        for k in range(i, n):
            if d.mass_matrix[i, k] != 0:
                out.append(
                    (f"{i + 1}{k + 1}" if n < 10 else f"{i + 1},{k + 1}", d.mass_matrix[i, k])
                )
    return out


def _mass_matrix_equation(d: Derivation) -> str:
    r"""``M q̈ = F (+ Aᵀ λ)`` as one ``pmatrix`` row, for ``--form mass-matrix`` (issue 5)."""

    def column(items: Sequence[str]) -> str:
        return "\\begin{pmatrix} " + " \\\\ ".join(items) + " \\end{pmatrix}"

    n = d.state.n
    rows = [" & ".join(latex_expr(d.mass_matrix[i, k]) for k in range(n)) for i in range(n)]
    lhs = column(rows) + " " + column([latex_name(a.name) for a in d.state.qdd])
    rhs = column([latex_expr(f) for f in d.forcing])
    if d.multipliers:
        transposed = [
            " & ".join(latex_expr(d.constraint_jacobian[j, i]) for j in range(len(d.multipliers)))
            for i in range(n)
        ]
        rhs += (
            " + " + column(transposed) + " " + column([latex_name(m.name) for m in d.multipliers])
        )
    return f"{lhs} &= {rhs}"


def _lead(d: Derivation, i: int) -> tuple[sp.Symbol, ...]:
    """The accelerations, equation ``i``'s own first: the order its terms are read in."""
    own = d.state.qdd[i]
    return (own, *[a for a in d.state.qdd if a != own], *d.multipliers)


def _title(d: Derivation) -> str:
    return d.system.title or d.system.name


def render_text(d: Derivation, sections: Sequence[Section] = ()) -> str:
    s = d.system
    lines = [f"{s.name}" + (f" — {s.title}" if s.title and s.title != s.name else ""), ""]
    lines += ["Lagrangian", f"  L = {text_sum(d.lagrangian, split=d.state.qd)}", ""]
    lines.append("Euler–Lagrange equations")
    lines += [f"  {text_sum(e, _lead(d, i))} = 0" for i, e in enumerate(d.equations)]
    if d.multipliers:
        lines += ["", "Constraints"]
        lines += [f"  {text_expr(c)} = 0" for c in s.constraints]
    lines.append("")
    if d.accelerations is not None:
        lines.append("Accelerations")
        lines += [
            f"  {unicode_name(qdd.name)} = {text_expr(a)}" for qdd, a in _acceleration_pairs(d)
        ]
    else:
        lines.append("Mass-matrix form  M·q̈ = F" + ("" if not d.multipliers else " + Aᵀ·λ"))
        lines.append("  q = (" + ", ".join(unicode_name(q.name) for q in d.state.q) + ")")
        lines += [f"  M{idx} = {text_expr(e)}" for idx, e in _mass_matrix_entries(d)]
        lines += [f"  F{i + 1} = {text_expr(e)}" for i, e in enumerate(d.forcing)]
    for section in sections:
        lines += ["", section.title]
        lines += [f"  {_text_side(a)} = {_text_side(b)}" for a, b in section.rows]
        lines += [f"  {note}" for note in section.text_notes]
    return "\n".join(lines) + "\n"


def _latex_rows(d: Derivation, sections: Sequence[Section] = ()) -> list[str]:
    rows = [f"L &= {latex_sum(d.lagrangian, split=d.state.qd)}"]
    rows.append("\\intertext{Euler--Lagrange equations:}")
    rows += [f"{latex_sum(e, _lead(d, i))} &= 0" for i, e in enumerate(d.equations)]
    if d.multipliers:
        rows.append("\\intertext{Constraints:}")
        rows += [f"{latex_expr(c)} &= 0" for c in d.system.constraints]
    if d.accelerations is not None:
        rows.append("\\intertext{Accelerations:}")
        rows += [f"{latex_name(qdd.name)} &= {latex_expr(a)}" for qdd, a in _acceleration_pairs(d)]
    else:
        rows.append(
            "\\intertext{Mass-matrix form $M\\ddot{q} = F$, with $q = ("
            + ", ".join(latex_name(q.name) for q in d.state.q)
            + ")$:}"
        )
        if d.solve_status == "not requested":  # --form mass-matrix: the matrix equation
            rows.append(_mass_matrix_equation(d))
        else:
            rows += [f"M_{{{idx}}} &= {latex_expr(e)}" for idx, e in _mass_matrix_entries(d)]
            rows += [f"F_{{{i + 1}}} &= {latex_expr(e)}" for i, e in enumerate(d.forcing)]
    for section in sections:
        if section.rows:
            rows.append(f"\\intertext{{{_latex_escape(section.title)}:}}")
            rows += [f"{_latex_side(a)} &= {_latex_side(b)}" for a, b in section.rows]
    return rows


def _join_rows(rows: list[str]) -> str:
    r"""Rows of an ``align*``: each equation ends in ``\`` except the last; ``\intertext``
    lines stand between two equations and end in nothing."""
    out: list[str] = []
    for i, row in enumerate(rows):
        last = i == len(rows) - 1
        if row.startswith("\\intertext") or last:
            out.append("  " + row)
        else:
            out.append("  " + row + " \\\\")
    return "\n".join(out)


def render_latex(d: Derivation, standalone: bool = False, sections: Sequence[Section] = ()) -> str:
    body = "\\begin{align*}\n" + _join_rows(_latex_rows(d, sections)) + "\n\\end{align*}\n"
    if not standalone:
        return f"% {d.system.name}: Lagrangian, equations of motion, accelerations\n" + body
    title = _latex_escape(_title(d))
    description = f"\n{_latex_escape(d.system.description)}\n" if d.system.description else ""
    return (
        "\\documentclass{article}\n"
        "\\usepackage[utf8]{inputenc}\n"
        "\\usepackage{amsmath}\n"
        "\\usepackage[margin=2cm]{geometry}\n"
        "\\allowdisplaybreaks\n"
        "\\begin{document}\n"
        f"\\section*{{{title}}}\n{description}\n"
        f"{_latex_parameters(d)}"
        f"{body}"
        "\\end{document}\n"
    )


def _latex_parameters(d: Derivation) -> str:
    """The parameters as a table: symbol, value, unit (when units are declared), description."""
    s = d.system
    if not s.parameters:
        return ""
    from .units import latex_unit

    head = ["symbol", "value", *(["unit"] if s.units else []), "description"]
    rows = [" & ".join(head) + " \\\\ \\hline"]
    for p in s.parameters:
        cells = [f"${latex_name(p.name)}$", "" if p.value is None else f"{p.value:g}"]
        if s.units:
            cells.append(f"${latex_unit(p.unit)}$" if p.unit else "")
        rows.append(" & ".join([*cells, _latex_escape(p.description)]) + " \\\\")
    table = "\n".join([f"\\begin{{tabular}}{{{'l' * len(head)}}}", *rows, "\\end{tabular}"])
    return f"\\begin{{center}}\n{table}\n\\end{{center}}\n\n"


_LATEX_TEXT = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
    "_": r"\_", "%": r"\%", "^": r"\^{}", "~": r"\~{}", "<": r"\textless{}", ">": r"\textgreater{}",
    "·": r"$\cdot$", "−": "-", "–": "--", "—": "---", "×": r"$\times$", "²": r"$^2$",
    "³": r"$^3$", "≤": r"$\le$", "≥": r"$\ge$", "≈": r"$\approx$", "°": r"$^\circ$",
    "’": "'", "‘": "`", "“": "``", "”": "''", "…": r"\ldots{}", "→": r"$\to$",
}  # fmt: skip


def _latex_escape(text: str) -> str:
    """Plain text safe for pdflatex: specials escaped, Greek letters as math, accents dropped.

    pdflatex with the standard fonts has no glyph for most of Unicode, so a description written
    with θ or é must still compile: Greek becomes ``$\\theta$``, accents are removed (NFKD).
    """
    import unicodedata

    greek = {u: n for n, u in _GREEK_UNICODE.items() if n[0].islower() or n in _LATEX_GREEK_UPPER}
    out = []
    for char in text:
        if char in _LATEX_TEXT:
            out.append(_LATEX_TEXT[char])
        elif char in greek:
            out.append(f"$\\{greek[char]}$")
        elif ord(char) < 128:
            out.append(char)
        elif unicodedata.combining(char):
            continue
        else:
            plain = "".join(
                c for c in unicodedata.normalize("NFKD", char) if not unicodedata.combining(c)
            )
            out.append(plain if plain.isascii() and plain else "?")
    return "".join(out)


def render_markdown(d: Derivation, sections: Sequence[Section] = ()) -> str:
    s = d.system
    parts = [f"# {_title(d)}", ""]
    if s.description:
        parts += [s.description.strip(), ""]
    parts += [
        "Coordinates: " + ", ".join(f"${latex_name(q.name)}$" for q in d.state.q),
        "",
    ]
    if s.parameters and s.units:  # a unit column when the file declares units (issue 7)
        parts += ["| parameter | value | unit | description |", "|---|---|---|---|"]
        for p in s.parameters:
            value = "" if p.value is None else f"{p.value:g}"
            parts.append(f"| ${latex_name(p.name)}$ | {value} | {p.unit} | {p.description} |")
        parts.append("")
    elif s.parameters:
        parts += ["| parameter | value | description |", "|---|---|---|"]
        for p in s.parameters:
            value = "" if p.value is None else f"{p.value:g}"
            parts.append(f"| ${latex_name(p.name)}$ | {value} | {p.description} |")
        parts.append("")
    parts += ["## Lagrangian", "", f"$$L = {latex_sum(d.lagrangian, split=d.state.qd)}$$", ""]
    parts += ["## Euler–Lagrange equations", ""]
    parts += [
        _md_block([f"{latex_sum(e, _lead(d, i))} &= 0" for i, e in enumerate(d.equations)]),
        "",
    ]
    if d.multipliers:
        parts += ["## Constraints", ""]
        parts += [_md_block([f"{latex_expr(c)} &= 0" for c in s.constraints]), ""]
    if d.accelerations is not None:
        parts += ["## Accelerations", ""]
        parts += [
            _md_block(
                [f"{latex_name(qdd.name)} &= {latex_expr(a)}" for qdd, a in _acceleration_pairs(d)]
            ),
            "",
        ]
    else:
        parts += ["## Mass-matrix form $M\\ddot{q} = F$", ""]
        rows = [f"M_{{{idx}}} &= {latex_expr(e)}" for idx, e in _mass_matrix_entries(d)]
        rows += [f"F_{{{i + 1}}} &= {latex_expr(e)}" for i, e in enumerate(d.forcing)]
        if d.solve_status == "not requested":  # --form mass-matrix: the matrix equation
            rows = [_mass_matrix_equation(d)]
        parts += [_md_block(rows), ""]
    for section in sections:
        parts += [f"## {section.title}", ""]
        if section.rows:
            parts += [
                _md_block([f"{_latex_side(a)} &= {_latex_side(b)}" for a, b in section.rows]),
                "",
            ]
        parts += [*section.text_notes, ""] if section.text_notes else []
    return "\n".join(parts)


def _md_block(rows: list[str]) -> str:
    if len(rows) == 1:
        return "$$" + rows[0].replace(" &= ", " = ") + "$$"
    return "$$\n\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}\n$$"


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
        "solve_status": d.solve_status,
        "parameter_values": {p.name: p.value for p in s.parameters if p.value is not None},
        "initial": dict(s.initial),
        "notes": list(d.notes),
        "units": dict(s.units),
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
    d: Derivation, fmt: str, *, standalone: bool = False, sections: Sequence[Section] = ()
) -> str:
    """The derivation ``d`` in format ``fmt`` (one of :data:`FORMATS`), with extra sections."""
    if fmt == "text":
        return render_text(d, sections)
    if fmt == "latex":
        return render_latex(d, standalone=standalone, sections=sections)
    if fmt == "json":
        return render_json(d, sections)
    if fmt == "markdown":
        return render_markdown(d, sections)
    raise ValueError(f"unknown format {fmt!r}")
