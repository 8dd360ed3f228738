r"""One printer per output format, over the records of :mod:`.document`.

SymPy-printing style: :class:`Printer` dispatches on the record's class to ``_print_<Class>``;
:class:`TextPrinter`, :class:`LatexPrinter` and :class:`MarkdownPrinter` say how each is
written. Settings (the width, standalone) are given once, to the printer.

The LaTeX rules, written once for every command:

- each block is one ``align*``; its left column is as wide as its widest short left-hand side;
- a right-hand side too wide for the line is broken (:mod:`.breaking`): continuation lines
  ``&\quad + …`` start with the operator, indented past the ``=``;
- a long left-hand side stands on a line of its own, the right-hand side after it;
- a long fraction whose denominator is long too names the denominator once, ``D = …``;
- a matrix wider than the line is written entry by entry (``M_{11} = …``), a vector component
  by component;
- an aside (``remark``) is set on its own line, never after ``\qquad``; prose notes are
  paragraphs between the displays.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import sympy as sp

from .breaking import Breaker, Line
from .document import Block, Document, Eq, Parameter, Prose
from .escape import latex_escape
from .math import Box, Context, Frac, Group, Leaf, Prod, Style, Sum, Verbatim

#: Text widths in points (10 pt Computer Modern): ``article`` at 10 pt, one column of
#: ``twocolumn``, and a ``beamer`` frame (307 pt at 11 pt, so 279 pt of 10 pt type).
WIDTHS = {"article": 345.0, "twocolumn": 229.5, "beamer": 279.0}
DEFAULT_WIDTH = WIDTHS["article"]
#: The estimate of :mod:`.metrics` is within a few per cent: this share of each line is kept free.
SAFETY = 0.035
QUAD = 10.0
#: A display of more lines than this may break across pages (``\\allowdisplaybreaks`` in a group).
LONG_DISPLAY = 24
#: A left-hand side wider than this share of the line stands on a line of its own.
LONG_LHS = 0.35


def parse_width(value: str) -> float:
    """``--width``: points (``300``, ``300pt``) or a name (``article``, ``twocolumn``,
    ``beamer``)."""
    text = value.strip().lower()
    if text in WIDTHS:
        return WIDTHS[text]
    number = text[:-2] if text.endswith("pt") else text
    try:
        width = float(number)
    except ValueError:
        names = ", ".join(WIDTHS)
        raise ValueError(f"--width takes points or one of {names}, not {value!r}") from None
    if not 50 <= width <= 5000:
        raise ValueError(f"--width {value}: expected between 50 and 5000 points")
    return width


class Printer:
    """Dispatch on the record type; subclasses write ``_print_<Record>``."""

    def __init__(self, width: float | None = None):
        self.width = width

    def doprint(self, node: Any) -> str:
        method = getattr(self, f"_print_{type(node).__name__}")
        return str(method(node))

    def style(self, doc: Document) -> Style:
        raise NotImplementedError


# -- text ---------------------------------------------------------------------------------------
class TextPrinter(Printer):
    """Unicode text: ``  lhs = rhs``, one equation per line unless ``width`` (characters)
    asks for long ones to wrap at top-level + and − with a hanging indent."""

    def _print_Document(self, doc: Document) -> str:
        self._style = Style(False, Context(frozenset(doc.coordinates), doc.time))
        head = doc.name + (f" — {doc.title}" if doc.title and doc.title != doc.name else "")
        lines = [head]
        if doc.subtitle:
            lines.append(doc.subtitle)
        lines.append("")
        for block in doc.blocks:
            lines += self.block(block)
            lines.append("")
        return "\n".join(lines[:-1]) + "\n"

    def block(self, block: Block) -> list[str]:
        lines = [block.title] if block.title else []
        for row in block.rows:
            lines += self.row(row)
        lines += [f"  {note.text}" for note in block.notes]
        return lines

    def side(self, x: Any, leading: tuple[sp.Symbol, ...] = (), split: Any = ()) -> Box:
        return Verbatim(x) if isinstance(x, str) else self._style.box(x, leading, split)

    def row(self, row: Eq) -> list[str]:
        style = self._style
        if isinstance(row.rhs, sp.MatrixBase):
            head = f"  {self.name(row.lhs)} = "
            return self.matrix(row.rhs, head)
        if isinstance(row.rhs, tuple):
            return [f"  {self.name(row.lhs)} = (" + ", ".join(style.expr(x) for x in row.rhs) + ")"]
        if not isinstance(row.lhs, str) and row.rhs == 0 and not isinstance(row.rhs, str):
            head, box, tail = "  ", self.side(row.lhs, row.leading, row.split), " = 0"
        else:
            head = f"  {self.name(row.lhs)} = "
            box, tail = self.side(row.rhs, row.leading, row.split), ""
        remark = f"   {row.remark}" if row.remark else ""
        flat = style.flat(box)
        if self.width is None or len(head) + style.width(flat + tail) <= self.width:
            return [head + flat + tail + remark]
        breaker = Breaker(style, max(20.0, self.width - len(head) - len(tail)), 2.0)
        lines = breaker.lines(box, breaker.width)
        out = [head + lines[0][1]]
        out += [" " * (len(head) + 2 * level) + text for level, text in lines[1:]]
        out[-1] += tail + remark
        return out

    def name(self, x: Any) -> str:
        return x if isinstance(x, str) else self._style.expr(x)

    def matrix(self, m: sp.MatrixBase, head: str) -> list[str]:
        cells = [[self._style.expr(m[i, k]) for k in range(m.shape[1])] for i in range(m.shape[0])]
        widths = [max(len(row[k]) for row in cells) for k in range(m.shape[1])]
        lines = ["[ " + ",  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) + " ]"
                 for row in cells]  # fmt: skip
        return [head + lines[0], *[" " * len(head) + line for line in lines[1:]]]


# -- LaTeX --------------------------------------------------------------------------------------
class LatexPrinter(Printer):
    """LaTeX for pdflatex with amsmath and amssymb: a fragment, or a whole ``article``."""

    def __init__(self, width: float | None = None, standalone: bool = False):
        super().__init__(DEFAULT_WIDTH if width is None else width)
        self.standalone = standalone

    @property
    def line(self) -> float:
        assert self.width is not None
        return self.width * (1 - SAFETY) - 2.0

    def _print_Document(self, doc: Document) -> str:
        self._style = Style(True, Context(frozenset(doc.coordinates), doc.time))
        self._used = self.used_names(doc)
        self._subsections = doc.subsections
        body = "".join(self.block(b) for b in doc.blocks)
        if not self.standalone:
            return f"% {doc.name}: {doc.comment}\n" + body
        title = latex_escape(doc.title or doc.name) + (f": {doc.subtitle}" if doc.subtitle else "")
        description = f"\n{latex_escape(doc.description)}\n" if doc.description else ""
        return (
            "\\documentclass{article}\n"
            "\\usepackage[utf8]{inputenc}\n"
            "\\usepackage{amsmath}\n"
            "\\usepackage{amssymb}\n"
            "\\allowdisplaybreaks\n"
            "\\begin{document}\n"
            f"\\section*{{\\raggedright {title}}}\n{description}\n"
            f"{self.parameters(doc)}"
            f"{body}"
            "\\end{document}\n"
        )

    def used_names(self, doc: Document) -> set[str]:
        names: set[str] = set()
        for block in doc.blocks:
            for row in block.rows:
                for side in (row.lhs, row.rhs):
                    if isinstance(side, sp.Basic):
                        names |= {s.name for s in side.free_symbols if isinstance(s, sp.Symbol)}
        return names

    def parameters(self, doc: Document) -> str:
        """The parameters as a table: symbol, value, unit (when declared), description; the
        description column wraps to the room the others leave."""
        if not doc.parameters:
            return ""
        from .metrics import latex_width, text_width
        from .names import latex_name

        head = ["symbol", "value", *(["unit"] if doc.units else []), "description"]
        rows = []
        widths = [text_width(h) for h in head[:-1]]
        for p in doc.parameters:
            cells = [f"${latex_name(p.name)}$", "" if p.value is None else f"{p.value:g}"]
            if doc.units:
                from ..units import latex_unit

                cells.append(f"${latex_unit(p.unit)}$" if p.unit else "")
            for k, cell in enumerate(cells):
                plain = cell.strip("$")
                w = latex_width(plain) if cell.startswith("$") else text_width(cell)
                widths[k] = max(widths[k], w)
            rows.append(" & ".join([*cells, latex_escape(p.description)]) + " \\\\")
        assert self.width is not None
        room = self.width - sum(widths) - 12.0 * len(head) - 4.0
        spec = "l" * (len(head) - 1) + f"p{{{max(room, 60.0):.0f}pt}}"
        table = "\n".join([f"\\begin{{tabular}}{{{spec}}}", " & ".join(head) + " \\\\ \\hline",
                           *rows, "\\end{tabular}"])  # fmt: skip
        return f"\\begin{{center}}\n{table}\n\\end{{center}}\n\n"

    def block(self, block: Block) -> str:
        parts = []
        if block.title:
            parts.append(self.heading(block))
        if block.rows:
            lines = self.rows(block)
            display = "\\begin{align*}\n" + self.join(lines) + "\n\\end{align*}\n"
            if len(lines) > LONG_DISPLAY:  # may break across pages, in this display only
                display = "\\begingroup\\allowdisplaybreaks\n" + display + "\\endgroup\n"
            parts.append(display)
        if block.latex_notes:
            parts += [self.prose(n) + "\n\n" for n in block.notes]
        return "".join(parts)

    def heading(self, block: Block) -> str:
        # a title with mathematics is LaTeX already
        title = block.title if "$" in block.title else latex_escape(block.title)
        if self._subsections:
            return f"\\subsection*{{\\raggedright {title}}}\n"
        return f"\\noindent {title}:\n"

    def prose(self, note: Prose) -> str:
        return note.latex or latex_escape(note.text)

    @staticmethod
    def join(lines: list[str]) -> str:
        r"""Rows of an ``align*``: each ends in ``\\`` but the last and an ``\intertext``."""
        out = []
        for i, line in enumerate(lines):
            last = i == len(lines) - 1 or line.startswith("\\intertext")
            out.append("  " + line + ("" if last else " \\\\"))
        return "\n".join(out)

    def remark(self, remark: str, column: float) -> list[str]:
        """An aside on a line of its own: in the display where it fits, else as a paragraph."""
        if self._style.width("{}\\quad " + remark) <= self.line - column:
            return [f"&\\quad {remark}"]
        return [f"\\intertext{{\\quad {as_text(remark)}}}"]

    # rows
    def rows(self, block: Block) -> list[str]:
        """The lines of the block's ``align*`` (without the ``\\\\``)."""
        style = self._style
        short = LONG_LHS * self.line
        lefts: list[tuple[Eq, str | None]] = []
        for row in block.rows:
            lefts.append((row, self.left(row)))
        equations = {
            id(r): style.flat(style.box(r.lhs, r.leading, r.split)) for r, t in lefts if t is None
        }
        # equations expr = 0 all start at the alignment point once one of them is long;
        # otherwise each sets its expression in the left column, before "= 0"
        self._long_equations = any(style.width(t) > short for t in equations.values())
        widths = []
        for row, t in lefts:
            if t is None:
                if self._long_equations:
                    continue
                t = equations[id(row)]
            if style.width(t) <= short:
                widths.append(style.width(t))
        column = max(widths, default=0.0)
        equals = style.width("{}={}")
        out: list[str] = []
        named: dict[str, tuple[str, Box]] = {}
        for row, left in lefts:
            out += self.row(
                row, left, column, equals, short, named if block.name_denominators else None
            )
        for name, box in named.values():
            out += self.place(name, box, column, equals, short)
        return out

    def left(self, row: Eq) -> str | None:
        """The left-hand side; None for an equation ``expr = 0``."""
        if isinstance(row.lhs, str):
            return row.lhs
        if isinstance(row.rhs, (sp.MatrixBase, tuple)) or not (
            isinstance(row.rhs, sp.Basic) and row.rhs == 0
        ):
            return style_expr(self._style, row.lhs)
        return None

    def row(
        self,
        row: Eq,
        left: str | None,
        column: float,
        equals: float,
        short: float,
        named: dict[str, tuple[str, Box]] | None,
    ) -> list[str]:
        style = self._style
        remark = self.remark(row.remark, column) if row.remark else []
        if left is None:  # an equation expr = 0
            box = style.box(row.lhs, row.leading, row.split)
            flat = style.flat(box)
            if not self._long_equations:
                return [f"{flat} &= 0", *remark]
            breaker = Breaker(style, self.line - column - style.width("{}=0"), QUAD)
            lines = breaker.lines(box, breaker.width)
            lines[-1] = (lines[-1][0], lines[-1][1] + " = 0")
            return [*self.continued(lines, "& "), *remark]
        if isinstance(row.rhs, sp.MatrixBase):
            return [*self.matrix(left, row.rhs, row.label, column, equals, short), *remark]
        if isinstance(row.rhs, tuple):
            return [*self.vector(left, row.rhs, column, equals, short), *remark]
        box = (
            Verbatim(row.rhs)
            if isinstance(row.rhs, str)
            else style.box(row.rhs, row.leading, row.split)
        )
        if named is not None:
            box = self.name_denominator(box, column, equals, named)
        return [*self.place(left, box, column, equals, short), *remark]

    def place(self, left: str, box: Box, column: float, equals: float, short: float) -> list[str]:
        """``left &= box``, broken; a long ``left`` on a line of its own."""
        style = self._style
        breaker = Breaker(style, self.line - column, QUAD)
        if style.width(left) > short:
            lines = breaker.lines(box, breaker.width - equals)
            return [f"& {left}", *self.continued(lines, "&= ", level_offset=0)]
        lines = breaker.lines(box, breaker.width - equals)
        return self.continued(lines, f"{left} &= ")

    def continued(self, lines: list[Line], head: str, level_offset: int = 0) -> list[str]:
        out = [head + lines[0][1]]
        for level, text in lines[1:]:
            out.append("&" + "\\quad " * (level + level_offset) + text)
        return out

    def name_denominator(
        self, box: Box, column: float, equals: float, named: dict[str, tuple[str, Box]]
    ) -> Box:
        """Fractions too long for the line whose denominators are long too, anywhere in the
        sums and products of ``box``: ``N/D``, with each long denominator named once."""
        style = self._style
        room = self.line - column - equals

        def rename(b: Box) -> Box:
            if isinstance(b, Sum):
                return Sum(tuple((negative, rename(t)) for negative, t in b.terms))
            if isinstance(b, Prod):
                return Prod(tuple(rename(f) for f in b.factors))
            if isinstance(b, Group):
                return Group(rename(b.inner))
            if not isinstance(b, Frac):
                return b
            denominator = style.flat(b.denominator)
            if style.width(style.flat(b)) <= room or style.width(denominator) < 0.3 * room:
                return b
            return Frac(rename(b.numerator), name(b.denominator))

        def name(d: Box) -> Box:
            """``d`` with its long sums named: 2 (X) → 2 D and X² → D², one D for one X."""
            if isinstance(d, Prod):
                return Verbatim(" ".join(style.flat(name(f)) for f in d.factors))
            power = d.expr if isinstance(d, Leaf) else None
            if power is not None and power.is_Pow and power.base.is_Add and power.exp.is_Integer:
                base = name(Group(style.box(power.base)))
                return Verbatim(f"{style.flat(base)}^{{{power.exp}}}")
            inner = d.inner if isinstance(d, Group) else d
            text = style.flat(inner)
            if not isinstance(inner, Sum) or style.width(text) < 0.3 * room:
                return d
            if text not in named:
                named[text] = (self.fresh_name(len(named)), inner)
            return Verbatim(named[text][0])

        if style.width(style.flat(box)) <= room:
            return box
        return rename(box)

    def fresh_name(self, k: int) -> str:
        for candidate in ("D", "\\Delta", "Q"):
            if candidate.strip("\\") not in self._used:
                return candidate if k == 0 else f"{candidate}_{{{k + 1}}}"
        return f"D'_{{{k + 1}}}"

    def matrix(
        self, left: str, m: sp.MatrixBase, label: str, column: float, equals: float, short: float
    ) -> list[str]:
        style = self._style
        cells = [[style.expr(m[i, k]) for k in range(m.shape[1])] for i in range(m.shape[0])]
        rows = " \\\\ ".join(" & ".join(row) for row in cells)
        flat = f"\\begin{{pmatrix}} {rows} \\end{{pmatrix}}"
        if style.width(left) <= short and style.width(flat) <= self.line - column - equals:
            return [f"{left} &= {flat}"]
        name = label or left
        if "_" in name:  # R_{\mathrm{top}} → (R_{\mathrm{top}})_{11}
            name = f"({name})"
        out = []
        n, c = m.shape
        symmetric = n == c and m == m.T
        for i in range(n):
            for k in range(i if symmetric else 0, c):
                index = f"{i + 1}{k + 1}" if max(n, c) < 10 else f"{i + 1},{k + 1}"
                if c == 1:
                    index = str(i + 1)
                if m[i, k] == 0 and symmetric:
                    continue
                out += self.place(f"{name}_{{{index}}}", style.box(m[i, k]), column, equals, short)
        if symmetric and n > 1:
            zero = any(m[i, k] == 0 for i in range(n) for k in range(i, c))
            note = f"{name}_{{ki}} = {name}_{{ik}}" + (
                "\\text{; the others are } 0" if zero else ""
            )
            out.append(f"&\\quad \\text{{(}}{note}\\text{{)}}")
        return out

    def vector(
        self, left: str, items: Sequence[Any], column: float, equals: float, short: float
    ) -> list[str]:
        style = self._style
        texts = [style_expr(style, x) for x in items]
        inner = ",\\ ".join(texts)
        flat = f"\\left({inner}\\right)" if "\\frac" in inner else f"({inner})"
        room = self.line - column - equals
        if style.width(left) <= short and style.width(flat) <= room:
            return [f"{left} &= {flat}"]
        breaker = Breaker(style, self.line - column, QUAD)
        lines: list[Line] = []
        for k, x in enumerate(items):
            opening = "\\bigl(" if k == 0 else ""
            closing = "\\bigr)" if k == len(items) - 1 else ","
            pad = style.width(opening + closing)
            level = 0 if k == 0 else 1
            piece = breaker.lines(style.box(x), (room if k == 0 else breaker.room(1)) - pad, level)
            piece[0] = (piece[0][0], opening + piece[0][1])
            piece[-1] = (piece[-1][0], piece[-1][1] + closing)
            lines += piece
        if style.width(left) > short:
            return [f"& {left}", *self.continued(lines, "&= ")]
        return self.continued(lines, f"{left} &= ")


def as_text(math: str) -> str:
    r"""Math-mode LaTeX as paragraph text: ``\text{…}`` opened, the rest as ``$…$``."""
    out, i = [], 0
    while i < len(math):
        j = math.find("\\text{", i)
        if j < 0:
            j = len(math)
        if math[i:j].strip():
            out.append(f"${math[i:j].strip()}$")
        if j == len(math):
            break
        depth, k = 1, j + len("\\text{")
        while k < len(math) and depth:
            depth += {"{": 1, "}": -1}.get(math[k], 0)
            k += 1
        out.append(math[j + len("\\text{") : k - 1])
        i = k
    text = re.sub(r"\s+", " ", " ".join(out))
    return text.replace("( ", "(").replace(" )", ")")


def style_expr(style: Style, x: Any) -> str:
    if isinstance(x, str):
        return x
    return style.flat(style.box(x)) if isinstance(x, sp.Basic) else str(x)


# -- Markdown -----------------------------------------------------------------------------------
class MarkdownPrinter(LatexPrinter):
    """Markdown with ``$$`` math: each block's equations in one ``aligned``, broken as LaTeX."""

    def _print_Document(self, doc: Document) -> str:
        from .names import latex_name

        self._style = Style(True, Context(frozenset(doc.coordinates), doc.time))
        self._used = self.used_names(doc)
        self._subsections = doc.subsections
        parts = [f"# {doc.title or doc.name}" + (f": {doc.subtitle}" if doc.subtitle else ""), ""]
        if doc.description:
            parts += [doc.description.strip(), ""]
        if doc.coordinates and not doc.subtitle:
            parts += [
                "Coordinates: " + ", ".join(f"${latex_name(q)}$" for q in doc.coordinates),
                "",
            ]
        parts += self.table(doc.parameters, doc.units)
        for block in doc.blocks:
            parts += [f"## {block.title}", ""]
            if block.rows:
                parts += [self.math(self.rows(block)), ""]
            if block.notes:
                parts += [*(n.text for n in block.notes), ""]
        return "\n".join(parts)

    def remark(self, remark: str, column: float) -> list[str]:
        return [f"&\\quad {remark}"]  # MathJax and KaTeX have no \intertext in aligned

    def math(self, lines: list[str]) -> str:
        if (
            len(lines) == 1
            and lines[0].count("&") == 1
            and " &= " in lines[0]
            and not self._subsections
        ):
            return "$$" + lines[0].replace(" &= ", " = ") + "$$"
        return "$$\n\\begin{aligned}\n" + " \\\\\n".join(lines) + "\n\\end{aligned}\n$$"

    @staticmethod
    def table(parameters: Sequence[Parameter], units: bool) -> list[str]:
        from .names import latex_name

        if not parameters:
            return []
        if units:
            out = ["| parameter | value | unit | description |", "|---|---|---|---|"]
        else:
            out = ["| parameter | value | description |", "|---|---|---|"]
        for p in parameters:
            value = "" if p.value is None else f"{p.value:g}"
            unit = f" {p.unit} |" if units else ""
            out.append(f"| ${latex_name(p.name)}$ | {value} |{unit} {p.description} |")
        return [*out, ""]
