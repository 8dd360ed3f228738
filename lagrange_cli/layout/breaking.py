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

from .math import Box, Frac, Group, Prod, Style, Sum

Line = tuple[int, str]


@dataclass
class Breaker:
    """Lines of at most ``width`` (points, or characters for text) for boxes in ``style``.

    ``first``: room on the first line; ``indent``: the room a continuation level takes.
    """

    style: Style
    width: float
    indent: float

    def room(self, level: int, first: float) -> float:
        return first if level == 0 else self.width - self.indent * level

    def measure(self, text: str, level: int) -> float:
        # A continuation line starts with an operator set as binary (amsmath puts {} first).
        return self.style.width("{}" + text if self.style.latex and level else text)

    def fits(self, text: str, level: int, first: float) -> bool:
        return self.measure(text, level) <= self.room(level, first)

    def lines(self, box: Box, first: float, level: int = 0) -> list[Line]:
        """``box`` broken into lines; the first has ``first`` room at ``level``."""
        flat = self.style.flat(box)
        if self.fits(flat, level, first):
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
        return [(level, flat)]

    def _prefixed(self, prefix: str, box: Box, first: float, level: int) -> list[Line]:
        head = f"{prefix} " if self.style.latex else prefix
        out = self.lines(box, self.room(level, first) - self.style.width(head), level)
        return [(out[0][0], head + out[0][1]), *out[1:]]

    def _sum(self, box: Sum, first: float, level: int) -> list[Line]:
        """Terms packed greedily; a term too long for a line of its own is broken itself."""
        minus = "-" if self.style.latex else "−"
        out: list[Line] = []
        current = ""
        current_level = level
        for k, (negative, term) in enumerate(box.terms):
            text = self.style.flat(term)
            if k == 0:
                piece = (f"{minus} " if self.style.latex else minus) + text if negative else text
            else:
                piece = f"{minus if negative else '+'} {text}"
            joined = f"{current} {piece}" if current else piece
            if self.fits(joined, current_level, first):
                current = joined
                continue
            if current:
                out.append((current_level, current))
                current_level = level + 1
                current = ""
            if self.fits(piece, current_level, first):
                current = piece
                continue
            op = "" if k == 0 and not negative else (minus if negative else "+")
            sub_first = self.room(current_level, first) - (self.style.width(op + " ") if op else 0)
            pieces = self.lines(term, sub_first, current_level)
            head = f"{op} {pieces[0][1]}" if op else pieces[0][1]
            pieces = [(current_level, head), *pieces[1:]]
            out.extend(pieces[:-1])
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
        pad = self.style.width(opening + " " if self.style.latex else opening)
        close = self.style.width(closing)
        out = self.lines(inner, self.room(level, first) - pad - close, level)
        sep = " " if self.style.latex else ""
        out[0] = (out[0][0], opening + sep + out[0][1])
        out[-1] = (out[-1][0], out[-1][1] + sep + closing)
        if len(out) > 1 and not self.fits(out[-1][1], out[-1][0], first):
            last_level, last = out[-1]
            out[-1] = (last_level, last[: -len(sep + closing)])
            out.append((last_level, closing))
        return out

    def _product(self, box: Prod, first: float, level: int) -> list[Line]:
        """Factors packed greedily, a continuation line starting with ``\\times``."""
        out: list[Line] = []
        current = ""
        current_level = level
        for factor in box.factors:
            text = self.style.flat(factor)
            joined = f"{current} {text}" if current else text
            if self.fits(joined, current_level, first):
                current = joined
                continue
            if isinstance(factor, (Group, Frac)) and current:
                # open the bracket on this line if its first term fits after what is there
                room = self.room(current_level, first) - self.measure(current + " ", current_level)
                pieces = self.lines(factor, room, current_level)
                if len(pieces) > 1 and self.fits(f"{current} {pieces[0][1]}", current_level, first):
                    out.append((current_level, f"{current} {pieces[0][1]}"))
                    out.extend(pieces[1:-1])
                    current_level, current = pieces[-1]
                    continue
            if current:
                out.append((current_level, current))
                current_level = level + 1
                current = ""
            prefix = "\\times " if out else ""
            if self.fits(prefix + text, current_level, first):
                current = prefix + text
                continue
            pieces = self.lines(
                factor, self.room(current_level, first) - self.style.width(prefix), current_level
            )
            pieces[0] = (pieces[0][0], prefix + pieces[0][1])
            out.extend(pieces[:-1])
            current_level, current = pieces[-1]
        if current:
            out.append((current_level, current))
        return out
