r"""How wide a piece of LaTeX mathematics is set, in points, from Computer Modern metrics.

A small table of glyph widths at 10 pt — ``cmmi10`` for italic letters and Greek, ``cmr10`` for
digits, upright text and function names, ``cmsy10`` for operators — with the spacing rules of
the TeXbook (ch. 18: a medium space around a binary operator, a thick one around a relation, a
thin one after an operator name) and sub/superscripts set at 70 %. An estimate, meant to err on
the wide side: the line breaker compares it with the text width (345 pt for ``article``).
"""

from __future__ import annotations

import re

#: cmmi10 advance widths (pt at 10 pt) of the italic letters.
_ITALIC = dict(
    zip(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ",
        [5.29, 4.29, 4.33, 5.20, 4.66, 4.90, 4.77, 5.76, 3.45, 4.12, 5.21, 2.98, 8.78,
         6.00, 4.85, 5.03, 4.46, 4.51, 4.69, 3.61, 5.72, 4.85, 7.16, 5.72, 4.90, 4.65,
         7.50, 7.59, 7.15, 8.28, 7.38, 6.43, 7.86, 8.31, 4.40, 5.55, 8.49, 6.81, 9.70,
         8.03, 7.63, 6.42, 7.91, 7.59, 6.13, 5.84, 6.83, 5.83, 9.44, 8.28, 5.81, 6.83],
        strict=True,
    )
)  # fmt: skip
#: cmr10 widths of upright letters, digits and punctuation.
_ROMAN = dict(
    zip(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789",
        [5.00, 5.56, 4.44, 5.56, 4.44, 3.06, 5.00, 5.56, 2.78, 3.06, 5.28, 2.78, 8.33,
         5.56, 5.00, 5.56, 5.28, 3.92, 3.94, 3.89, 5.56, 5.28, 7.22, 5.28, 5.28, 4.44,
         7.50, 7.08, 7.22, 7.64, 6.81, 6.53, 7.85, 7.50, 3.61, 5.14, 7.78, 6.25, 9.17,
         7.50, 7.78, 6.81, 7.78, 7.36, 5.56, 7.22, 7.50, 7.50, 10.28, 7.50, 7.50, 6.11]
        + [5.00] * 10,
        strict=True,
    )
)  # fmt: skip
_ROMAN.update({" ": 3.33, ".": 2.78, ",": 2.78, ";": 2.78, ":": 2.78, "(": 3.89, ")": 3.89,
               "[": 2.78, "]": 2.78, "-": 3.33, "'": 2.78, "/": 5.00, "=": 7.78, "+": 7.78,
               "!": 2.78, "?": 4.72, "*": 5.00, "<": 7.78, ">": 7.78, "|": 2.78})  # fmt: skip
#: Greek letters (cmmi10) and other symbols, by command name.
_COMMANDS = {
    "alpha": 6.40, "beta": 5.66, "gamma": 5.18, "delta": 4.44, "epsilon": 4.06,
    "varepsilon": 4.66, "zeta": 4.38, "eta": 4.97, "theta": 4.69, "vartheta": 5.91,
    "iota": 3.54, "kappa": 5.76, "lambda": 5.83, "mu": 6.03, "nu": 4.94, "xi": 4.38,
    "omicron": 4.85, "pi": 5.70, "varpi": 8.28, "rho": 5.17, "varrho": 5.17, "sigma": 5.71,
    "tau": 4.37, "upsilon": 5.40, "phi": 5.96, "varphi": 6.54, "chi": 6.26, "psi": 6.51,
    "omega": 6.22, "Gamma": 6.25, "Delta": 8.33, "Theta": 7.78, "Lambda": 6.94, "Xi": 6.67,
    "Pi": 7.50, "Sigma": 7.22, "Upsilon": 7.78, "Phi": 7.22, "Psi": 7.78, "Omega": 7.22,
    "partial": 5.67, "infty": 10.0, "ell": 4.17, "hbar": 5.56, "nabla": 8.33,
    "ldots": 13.4, "cdots": 13.4, "dots": 13.4, "prime": 2.75, "circ": 5.0, "textbar": 2.78,
    "%": 8.33, "&": 7.78, "#": 8.33, "$": 5.0, "_": 3.33, "{": 5.0, "}": 5.0, "|": 5.0,
}  # fmt: skip
#: Binary operators and relations (cmsy10 / cmr10): glyph width; spacing is added apart.
_BINARY = {"+": 7.78, "-": 7.78, "cdot": 2.78, "times": 7.78, "pm": 7.78, "mp": 7.78}
_RELATION = {"=": 7.78, "<": 7.78, ">": 7.78, "approx": 7.78, "neq": 7.78, "ne": 7.78,
             "le": 7.78, "ge": 7.78, "leq": 7.78, "geq": 7.78, "to": 10.0, "equiv": 7.78,
             "sim": 7.78, "propto": 7.78}  # fmt: skip
_SPACES = {",": 1.67, ":": 2.22, ";": 2.78, "!": -1.67, " ": 3.33, "quad": 10.0, "qquad": 20.0}
_OPERATORS = {"sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "coth",
              "log", "ln", "exp", "arcsin", "arccos", "arctan", "det", "max", "min",
              "sgn", "operatorname"}  # fmt: skip
_ACCENTS = {"dot", "ddot", "tilde", "hat", "bar", "vec", "overline", "widehat", "widetilde"}
_DELIMITER = {"(": 3.89, ")": 3.89, "[": 2.78, "]": 2.78, "|": 2.78, ".": 0.0,
              "\\{": 5.0, "\\}": 5.0, "\\|": 5.0, "\\lbrace": 5.0, "\\rbrace": 5.0}  # fmt: skip
#: Growth of a delimiter with its size (\bigl … \Biggl), and of \left( around a tall formula.
_SIZES = {"big": 1.2, "Big": 1.55, "bigg": 1.9, "Bigg": 2.3}
SCRIPT = 0.8  # cmr7/cmmi7 are wider than 70 % of the 10 pt glyphs
SCRIPTSCRIPT = 0.6
MEDIUM, THICK, THIN = 2.22, 2.78, 1.67
NULL_DELIMITER = 1.2  # \nulldelimiterspace on each side of a fraction
ITALIC_CORRECTION = 1.06  # an italic letter's width plus its italic correction, on average

_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[{}^_&]|\s+|.", re.S)


def tokens(latex: str) -> list[str]:
    """``latex`` cut into commands (``\\frac``), braces, scripts and single characters."""
    return _TOKEN.findall(latex)


class _Measure:
    """A recursive reader of a token list: widths in points at 10 pt, ``scale`` for scripts."""

    def __init__(self, items: list[str]):
        self.items = items
        self.i = 0

    def peek(self, spaces: bool = False) -> str | None:
        """The next token; spaces are skipped unless ``spaces`` (in text they are glue)."""
        while not spaces and self.i < len(self.items) and self.items[self.i].isspace():
            self.i += 1
        return self.items[self.i] if self.i < len(self.items) else None

    def take(self, spaces: bool = False) -> str:
        token = self.peek(spaces)
        assert token is not None
        self.i += 1
        return token

    def group(self, scale: float, style: str = "math") -> float:
        """The next argument: a braced group or a single token."""
        token = self.peek()
        if token is None:
            return 0.0
        if token == "{":
            self.take()
            return self.until("}", scale, style)
        return self.atoms(scale, style, single=True)

    def raw_group(self) -> str:
        """The text of the next braced argument (for environment names)."""
        if self.peek() != "{":
            return self.take()
        self.take()
        depth, out = 0, []
        while self.i < len(self.items):
            token = self.items[self.i]
            self.i += 1
            if token == "{":
                depth += 1
            elif token == "}":
                if depth == 0:
                    break
                depth -= 1
            out.append(token)
        return "".join(out)

    def until(self, stop: str, scale: float, style: str = "math") -> float:
        width = self.atoms(scale, style, stop=stop)
        if self.peek() == stop:
            self.take()
        return width

    def atoms(
        self, scale: float, style: str, stop: str | None = None, single: bool = False
    ) -> float:
        """Atoms up to ``stop`` (or one atom), with TeX's spacing between them."""
        total = 0.0
        previous = "start"  # the class of the last atom: start, ord, op, bin, rel, open, punct
        last_width = 0.0
        while True:
            token = self.peek(spaces=style == "text")
            if token is None or token == stop:
                break
            if token in ("}",):
                if stop is None:
                    break
                self.take()
                continue
            width, kind = self.atom(scale, style)
            if kind == "script":  # attaches to the previous atom
                total += max(0.0, width - 0.0)
                continue
            if style == "text":
                total += width
                previous = kind
                if single:
                    break
                continue
            if kind == "bin" and previous in ("start", "bin", "rel", "open", "punct", "op"):
                kind = "ord"  # a unary minus
            if scale >= 1.0:
                total += _space(previous, kind)
            total += width
            last_width = width
            previous = kind
            if single:
                break
        del last_width
        return total

    def atom(self, scale: float, style: str) -> tuple[float, str]:
        token = self.take(spaces=style == "text")
        if style == "text":
            return self.text_atom(token, scale)
        if token in ("^", "_"):
            first = self.group(scale * (SCRIPT if scale >= 1.0 else SCRIPTSCRIPT / SCRIPT))
            other = "_" if token == "^" else "^"
            if self.peek() == other:
                self.take()
                first = max(
                    first, self.group(scale * (SCRIPT if scale >= 1.0 else SCRIPTSCRIPT / SCRIPT))
                )
            return first + 0.5 * scale + 0.3, "script"
        if token == "{":
            return self.until("}", scale), "ord"
        if token == "&":
            return 0.0, "start"
        if token.startswith("\\"):
            return self.command(token[1:], scale)
        if token in "+-":
            return _BINARY[token] * scale, "bin"
        if token in "=<>":
            return _RELATION[token] * scale, "rel"
        if token in "([":
            return _DELIMITER[token] * scale, "open"
        if token in ")]":
            return _DELIMITER[token] * scale, "close"
        if token in ",;":
            return 2.78 * scale, "punct"
        if token == "|":
            return 2.78 * scale, "ord"
        if token == "'":
            return 2.75 * scale, "script"
        if token.isdigit() or token in "./!?*":
            return _ROMAN.get(token, 5.0) * scale, "ord"
        return _ITALIC.get(token, 5.5) * scale * ITALIC_CORRECTION, "ord"

    def text_atom(self, token: str, scale: float) -> tuple[float, str]:
        if token == "{":
            return self.until("}", scale, "text"), "ord"
        if token == "$":
            return self.until("$", scale), "ord"
        if token.startswith("\\") and len(token) > 2:
            name = token[1:]
            if name in ("textbar", "textbackslash", "textless", "textgreater"):
                return 5.0 * scale, "ord"
            if name in ("ldots",):
                return 13.4 * scale, "ord"
            if name in ("quad", "qquad"):
                return _SPACES[name] * scale, "ord"
            if name in ("mathrm", "textit", "emph", "textbf", "mathit"):
                return self.group(scale, "text"), "ord"
            return 5.0 * scale, "ord"
        if token.startswith("\\"):
            return _COMMANDS.get(token[1:], _ROMAN.get(token[1:], 5.0)) * scale, "ord"
        if token.isspace():
            return 3.33 * scale, "ord"
        return _ROMAN.get(token, 5.0) * scale, "ord"

    def command(self, name: str, scale: float) -> tuple[float, str]:
        if name == "frac" or name == "dfrac" or name == "tfrac":
            inner = scale if name != "tfrac" and scale >= 1.0 else scale * SCRIPT
            numerator = self.group(inner)
            denominator = self.group(inner)
            return max(numerator, denominator) + 2 * NULL_DELIMITER * scale, "ord"
        if name in ("left", "right", "middle"):
            delimiter = self.take()
            if delimiter == "\\":
                delimiter += self.take()
            width = _DELIMITER.get(delimiter, 3.89) * scale * 1.3
            return width, "open" if name == "left" else "close"
        if name.rstrip("lrm") in _SIZES and name[-1:] in "lrm":
            delimiter = self.take()
            width = _DELIMITER.get(delimiter, 3.89) * scale * _SIZES[name.rstrip("lrm")]
            return width, "open" if name.endswith("l") else "close"
        if name in _ACCENTS:
            return self.group(scale), "ord"
        if name in ("mathrm", "text", "mathsf", "textrm", "operatorname"):
            width = self.group(scale, "text")
            return width, ("op" if name == "operatorname" else "ord")
        if name in ("mathbf", "boldsymbol", "textbf"):
            return 1.15 * self.group(scale, "text" if name != "boldsymbol" else "math"), "ord"
        if name in ("mathit", "mathnormal"):
            return self.group(scale), "ord"
        if name == "sqrt":
            return self.group(scale) + 8.33 * scale, "ord"
        if name in ("intertext", "phantom", "hphantom"):
            return self.group(scale, "text" if name == "intertext" else "math"), "ord"
        if name == "begin":
            return self.environment(self.raw_group(), scale), "ord"
        if name == "end":
            self.raw_group()
            return 0.0, "ord"
        if name in _OPERATORS:
            return sum(_ROMAN.get(c, 5.0) for c in name) * scale, "op"
        if name in _BINARY:
            return _BINARY[name] * scale, "bin"
        if name in _RELATION:
            return _RELATION[name] * scale, "rel"
        if name in _SPACES:
            return _SPACES[name] * scale, "space"
        if name in ("lbrace", "{"):
            return 5.0 * scale, "open"
        if name in ("rbrace", "}"):
            return 5.0 * scale, "close"
        if name in ("\\",):
            return 0.0, "start"
        return _COMMANDS.get(name, 7.0) * scale, "ord"

    def environment(self, name: str, scale: float) -> float:
        """A ``pmatrix`` (or other array): the widest cell of each column, and the parentheses."""
        if name not in ("pmatrix", "bmatrix", "matrix", "array", "smallmatrix"):
            return 0.0
        if name == "array":
            self.raw_group()
        columns: list[float] = []
        row: list[float] = []
        rows = 1
        end = self.i
        depth = 0
        cell_start = self.i
        while end < len(self.items):
            token = self.items[end]
            if token == "{":
                depth += 1
            elif token == "}":
                depth -= 1
            elif depth == 0 and token in ("&", "\\\\", "\\end"):
                width = measure(self.items[cell_start:end], scale)
                row.append(width)
                cell_start = end + 1
                if token != "&":
                    rows += token == "\\\\"
                    for k, w in enumerate(row):
                        if k < len(columns):
                            columns[k] = max(columns[k], w)
                        else:
                            columns.append(w)
                    row = []
                if token == "\\end":
                    break
            end += 1
        self.i = end
        # both delimiters, as pdflatex sets them around 1, 2, 3-4 and more rows (measured)
        tall = (9.2, 14.8, 17.6, 17.6, 18.2)[min(rows, 5) - 1]
        parentheses = tall * scale if name != "matrix" else 0.0
        return sum(columns) + 10.0 * scale * max(0, len(columns) - 1) + parentheses


def _space(left: str, right: str) -> float:
    """TeX's inter-atom space (display style) between atoms of classes ``left`` and ``right``."""
    if left == "start" or right == "space" or left == "space":
        return 0.0
    if right == "bin" or left == "bin":
        return MEDIUM
    if right == "rel" or left == "rel":
        return THICK if left != "open" and right != "close" else 0.0
    if left == "op" and right in ("ord", "op"):
        return THIN
    if right == "op" and left in ("ord", "close"):
        return THIN
    if left == "punct":
        return THIN
    return 0.0


def measure(items: list[str], scale: float = 1.0) -> float:
    return _Measure(items).atoms(scale, "math")


def latex_width(latex: str) -> float:
    """The width in points (10 pt Computer Modern) of ``latex`` set in display mathematics."""
    return measure(tokens(latex))


def text_width(text: str) -> float:
    """The width in points of ``text`` set in cmr10 (a heading, an ``\\intertext``)."""
    return _Measure(tokens(text)).atoms(1.0, "text")
