"""Plain text made safe for pdflatex: titles, descriptions, notes."""

from __future__ import annotations

import unicodedata

from .names import GREEK_UNICODE, LATEX_GREEK_UPPER

_LATEX_TEXT = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
    "_": r"\_", "%": r"\%", "^": r"\textasciicircum{}", "~": r"\textasciitilde{}",
    "<": r"\textless{}", ">": r"\textgreater{}",
    "|": r"\textbar{}", "·": r"$\cdot$", "−": "-", "–": "--", "—": "---", "×": r"$\times$",
    "²": r"$^2$", "³": r"$^3$", "≤": r"$\le$", "≥": r"$\ge$", "≈": r"$\approx$", "°": r"$^\circ$",
    "’": "'", "‘": "`", "“": "``", "”": "''", "…": r"\ldots{}", "→": r"$\to$", "≠": r"$\neq$",
    "∂": r"$\partial$", "ᵀ": r"$^{\mathsf{T}}$", "⁻": r"$^-$", "¹": r"$^1$", "√": r"$\surd$",
    "₀": r"$_0$", "₁": r"$_1$", "₂": r"$_2$", "₃": r"$_3$", "₄": r"$_4$", "∝": r"$\propto$",
    "±": r"$\pm$", "∞": r"$\infty$", "\u0307": "", "\u0308": "",
}  # fmt: skip


def latex_escape(text: str) -> str:
    """Plain text safe for pdflatex: specials escaped, Greek letters as math, accents dropped.

    pdflatex with the standard fonts has no glyph for most of Unicode, so a description written
    with θ or é must still compile: Greek becomes ``$\\theta$``, accents are removed (NFKD).
    ``p_phi`` prints as "p_phi", ``|`` as a bar.
    """
    greek = {u: n for n, u in GREEK_UNICODE.items() if n[0].islower() or n in LATEX_GREEK_UPPER}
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
