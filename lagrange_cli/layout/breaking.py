r"""Breaking a long right-hand side into lines (TeXbook ch. 19; black's ``delimiter_split``).

A box that fits is written on one line. One that does not is split at its loosest delimiter
first, and a piece is split further only when it still does not fit, measuring before choosing:

1. a sum breaks before a top-level + or −, the operator starting the continuation line;
2. a fraction, which cannot break across lines, becomes ``\frac{1}{D}`` times a bracketed
   numerator that can (in text: the bracketed numerator breaks, ``/D`` follows it);
3. a product breaks between factors, the continuation starting with ``\times``;
4. a bracketed sum breaks inside ``\Bigl(`` … ``\Bigr)``.

Lines are ``(level, text)``: ``level`` 0 is the first line (after ``lhs =``), a continuation at
level k is indented k quads (LaTeX) or k steps (text) past the start of the right-hand side.
Text breaks only at + and − (hanging indent), as ``--width`` promises for the text output.
"""

from __future__ import annotations

from dataclasses import dataclass

from .math import Box, Frac, Group, Prod, Root, Style, Sum

Line = tuple[int, str]


@dataclass
class Breaker:
    """Lines for boxes in ``style``: a continuation line at level k has ``width − k·indent``
    room (points, or characters for text); the first line's room is given to :meth:`lines`."""

    style: Style
    width: float
    indent: float

    def room(self, level: int) -> float:
        """The room of a continuation line at ``level``."""
        return self.width - self.indent * level

    def measure(self, text: str) -> float:
        # A line may start with an operator, set as binary (amsmath puts {} first in a cell).
        return self.style.width("{}" + text if self.style.latex else text)

    def operator(self, op: str) -> float:
        """The width an operator adds in front of a term (with its spaces)."""
        return self.style.width("{}" + op + "{}") if self.style.latex else len(op) + 1

    def lines(self, box: Box, first: float, level: int = 0) -> list[Line]:
        """``box`` broken into lines: the first has ``first`` room at ``level``, the others are
        continuations at ``level + 1`` (deeper inside brackets)."""
        flat = self.style.flat(box)
        if self.measure(flat) <= first:
            return [(level, flat)]
        if isinstance(box, Sum) and len(box.terms) > 1:
            return self._sum(box, first, level)
        if not self.style.latex:
            if isinstance(box, Frac):
                return self._text_fraction(box, first, level)
            if isinstance(box, Sum) and box.terms[0][0]:
                return self._prefixed("−", box.terms[0][1], first, level)
            if isinstance(box, Group) and isinstance(box.inner, Sum):
                return self._bracketed("(", ")", box.inner, first, level)
            return [(level, flat)]
        if isinstance(box, Sum):  # one negative term
            return self._prefixed("-", box.terms[0][1], first, level)
        if isinstance(box, Frac):
            return self._fraction(box, first, level)
        if isinstance(box, Prod):
            return self._product(box, first, level)
        if isinstance(box, Group):
            return self._bracketed("\\Bigl(", "\\Bigr)", box.inner, first, level)
        if isinstance(box, Root):
            return self._bracketed("\\Bigl(", "\\Bigr)^{1/2}", box.inner, first, level)
        return [(level, flat)]

    def _prefixed(self, prefix: str, box: Box, first: float, level: int) -> list[Line]:
        head = f"{prefix} " if self.style.latex else prefix
        out = self.lines(box, first - self.style.width(head), level)
        return [(out[0][0], head + out[0][1]), *out[1:]]

    def _sum(self, box: Sum, first: float, level: int) -> list[Line]:
        """Terms packed greedily; a term too long for a line of its own is broken itself."""
        minus = "-" if self.style.latex else "−"
        out: list[Line] = []
        current, current_level, room = "", level, first
        for k, (negative, term) in enumerate(box.terms):
            text = self.style.flat(term)
            if k == 0:
                piece = (f"{minus} " if self.style.latex else minus) + text if negative else text
            else:
                piece = f"{minus if negative else '+'} {text}"
            joined = f"{current} {piece}" if current else piece
            if self.measure(joined) <= room:
                current = joined
                continue
            if current:
                out.append((current_level, current))
                current, current_level = "", level + 1
                room = self.room(current_level)
            if self.measure(piece) <= room:
                current = piece
                continue
            op = "" if k == 0 and not negative else (minus if negative else "+")
            pieces = self.lines(term, room - (self.operator(op) if op else 0.0), current_level)
            space = " " if self.style.latex or k > 0 else ""
            head = f"{op}{space}{pieces[0][1]}" if op else pieces[0][1]
            pieces = [(current_level, head), *pieces[1:]]
            out.extend(pieces[:-1])
            if len(pieces) > 1:
                room = self.room(pieces[-1][0])
            current_level, current = pieces[-1]
        if current:
            out.append((current_level, current))
        return out

    def _fraction(self, box: Frac, first: float, level: int) -> list[Line]:
        """``\\frac{1}{D} \\Bigl[ … \\Bigr]``: the numerator breaks, the denominator stays whole."""
        prefix = f"\\frac{{1}}{{{self.style.flat(box.denominator)}}}"
        numerator = box.numerator
        inner = numerator.inner if isinstance(numerator, Group) else numerator
        if self.style.flat(inner) == "1":
            return [(level, self.style.flat(box))]
        return self._bracketed(prefix + " \\Bigl[", "\\Bigr]", inner, first, level)

    def _text_fraction(self, box: Frac, first: float, level: int) -> list[Line]:
        denominator = self.style.flat(box.denominator)
        if isinstance(box.denominator, (Prod, Sum, Frac)):
            denominator = f"({denominator})"
        numerator = box.numerator
        inner = numerator.inner if isinstance(numerator, Group) else numerator
        if not isinstance(inner, Sum):
            return [(level, self.style.flat(box))]
        return self._bracketed("(", ")/" + denominator, inner, first, level)

    def _bracketed(
        self, opening: str, closing: str, inner: Box, first: float, level: int
    ) -> list[Line]:
        sep = " " if self.style.latex else ""
        close = self.style.width(sep + closing)
        out = self.lines(inner, first - self.style.width(opening + sep) - close, level)
        out[0] = (out[0][0], opening + sep + out[0][1])
        last_level, last = out[-1]
        room = first if len(out) == 1 else self.room(last_level)
        if self.measure(last + sep + closing) <= room or len(out) == 1:
            out[-1] = (last_level, last + sep + closing)
        else:
            out.append((last_level, closing))
        return out

    def _product(self, box: Prod, first: float, level: int) -> list[Line]:
        """Factors packed greedily, a continuation line starting with ``\\times``."""
        out: list[Line] = []
        current, current_level, room = "", level, first
        for factor in box.factors:
            text = self.style.flat(factor)
            joined = f"{current} {text}" if current else text
            if self.measure(joined) <= room:
                current = joined
                continue
            if isinstance(factor, (Group, Frac, Root)) and current:
                # open the bracket on this line when its first piece fits after what is there
                pieces = self.lines(factor, room - self.measure(current + " "), current_level)
                head = f"{current} {pieces[0][1]}"
                if len(pieces) > 1 and self.measure(head) <= room:
                    out.append((current_level, head))
                    out.extend(pieces[1:-1])
                    current_level, current = pieces[-1]
                    room = self.room(current_level)
                    continue
            if current:
                out.append((current_level, current))
                current, current_level = "", level + 1
                room = self.room(current_level)
            prefix = "\\times " if out else ""
            if self.measure(prefix + text) <= room:
                current = prefix + text
                continue
            pad = self.operator("\\times") if prefix else 0.0
            pieces = self.lines(factor, room - pad, current_level)
            pieces[0] = (pieces[0][0], prefix + pieces[0][1])
            out.extend(pieces[:-1])
            if len(pieces) > 1:
                room = self.room(pieces[-1][0])
            current_level, current = pieces[-1]
        if current:
            out.append((current_level, current))
        return out
