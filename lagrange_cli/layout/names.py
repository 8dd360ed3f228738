"""How a symbol's name is written: ``theta_1_dot`` as θ̇₁ in text and ``\\dot{\\theta}_{1}`` in
LaTeX, ``p_theta`` (a momentum) as p_θ and ``p_{\\theta}``."""

from __future__ import annotations

import re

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
GREEK_UNICODE = dict(zip(GREEK, "αβγδεζηθικλμνξοπρστυφχψω", strict=True))
GREEK_UNICODE.update(
    {n.capitalize(): u for n, u in zip(GREEK, "ΑΒΓΔΕΖΗΘΙΚΛΜΝΞΟΠΡΣΤΥΦΧΨΩ", strict=True)}
)
LATEX_GREEK_UPPER = {"Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon",
                     "Phi", "Psi", "Omega"}  # fmt: skip
SUBSCRIPT = str.maketrans("0123456789+-()", "₀₁₂₃₄₅₆₇₈₉₊₋₍₎")
SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def split_name(name: str) -> tuple[str, list[str], int]:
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
    base, subs, dots = split_name(name)
    text = GREEK_UNICODE.get(base, base)
    if dots:
        text = text + ("\u0307" if dots == 1 else "\u0308")
    for sub in subs:
        text += sub.translate(SUBSCRIPT) if sub.isdigit() else "_" + sub
    return text


def latex_name(name: str) -> str:
    r"""``\dot{\theta}_{1}`` for ``theta_1_dot``."""
    base, subs, dots = split_name(name)
    if base in GREEK or base in LATEX_GREEK_UPPER:
        text = "\\" + base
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


def momentum_base(name: str) -> str | None:
    """The coordinate of a momentum name ``p_theta`` (names starting ``p_`` are momenta)."""
    return name[2:] if name.startswith("p_") and len(name) > 2 else None
