"""Names and symbols: the one boundary between the user's names and SymPy symbols.

A coordinate ``q`` is the plain real symbol ``q``; its velocity is ``q_dot`` and its acceleration
``q_ddot``; constraint multipliers are ``lambda_1``, ``lambda_2``, … . Nothing here is a SymPy
``Function`` of time: a time derivative is taken with the chain rule,

    d f(q, q_dot, t)/dt = Σ_i (∂f/∂q_i q_dot_i + ∂f/∂q_dot_i q_ddot_i) + ∂f/∂t,

which is exact and far cheaper than differentiating ``Function`` objects.
"""

from __future__ import annotations

import keyword
import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
MAX_NAME_LENGTH = 64

#: Functions an expression may call: name -> (SymPy callable, number of arguments).
FUNCTIONS: dict[str, tuple[object, int]] = {
    "sin": (sp.sin, 1),
    "cos": (sp.cos, 1),
    "tan": (sp.tan, 1),
    "sec": (sp.sec, 1),
    "csc": (sp.csc, 1),
    "cot": (sp.cot, 1),
    "asin": (sp.asin, 1),
    "acos": (sp.acos, 1),
    "atan": (sp.atan, 1),
    "atan2": (sp.atan2, 2),
    "sinh": (sp.sinh, 1),
    "cosh": (sp.cosh, 1),
    "tanh": (sp.tanh, 1),
    "exp": (sp.exp, 1),
    "log": (sp.log, 1),
    "sqrt": (sp.sqrt, 1),
    "Abs": (sp.Abs, 1),
    "sign": (sp.sign, 1),
}
#: The one constant an expression may name. Euler's number is ``exp(1)``: ``E`` is a name like
#: any other (Young's modulus, a field), a plain symbol, never SymPy's ``E``.
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi}

#: Python keywords a physicist writes as a name (a line density λ). Expressions are read as
#: Python syntax, so before ``ast.parse`` each such word becomes an alias of the same length
#: (columns in messages stay right) that no user name can be, since user names start with a
#: letter; names read back from the tree are mapped back with :func:`real_name`.
KEYWORD_ALIASES: dict[str, str] = {"lambda": "_lmbda"}
_KEYWORD_NAMES = {alias: word for word, alias in KEYWORD_ALIASES.items()}
# a whole word (expressions have no quotes or comments, so a word is a NAME token), not the
# parameter list of a Python lambda expression ("lambda x: ..."), which stays refused as such
_KEYWORD_WORD = re.compile(
    r"(?<![A-Za-z0-9_.])(" + "|".join(KEYWORD_ALIASES) + r")(?![A-Za-z0-9_])(?![\w\s,]*:)"
)

# Names a user may not give to a coordinate, parameter, definition, particle or time: our own
# functions and constants, Python keywords (expressions are Python syntax) other than those in
# KEYWORD_ALIASES, and SymPy's infinities. Every other name is a plain real symbol: ``I``, ``E``,
# ``S``, ``N``, ``O``, ``Q`` included (read JSON back with :func:`lagrange_cli.read_expression`).
_SYMPY_CLASHES = {"oo", "zoo", "nan", "diff"}
RESERVED = (set(FUNCTIONS) | set(CONSTANTS) | _SYMPY_CLASHES | set(keyword.kwlist)) - set(
    KEYWORD_ALIASES
)
_RESERVED_PATTERNS = (
    (re.compile(r".*_d+ot\Z"), "names ending in '_dot' or '_ddot' are reserved for velocities"),
    (re.compile(r"lambda_\d+\Z"), "names 'lambda_N' are reserved for constraint multipliers"),
    (
        re.compile(r"lambda\d+\Z"),
        "names 'lambdaN' print as the constraint multipliers 'lambda_N' (λ₁); choose another",
    ),
    (re.compile(r"p_.+\Z"), "names starting 'p_' are reserved for generalized momenta"),
)
_GREEK_LETTERS = {
    chr(c): unicodedata.name(chr(c)).split()[-1]
    for c in range(0x391, 0x3CA)
    if unicodedata.name(chr(c), "").startswith("GREEK")
}


def name_problem(name: str) -> str | None:
    """Why ``name`` cannot name a user's quantity, or ``None`` if it can."""
    if len(name) > MAX_NAME_LENGTH:
        return f"name is longer than {MAX_NAME_LENGTH} characters"
    if not NAME_PATTERN.match(name):
        hint = ""
        if name in _GREEK_LETTERS:
            letter = _GREEK_LETTERS[name]
            hint = f": write '{letter.lower() if name.islower() else letter.title()}'"
        return f"'{name}' is not a valid name (an ASCII letter, then letters, digits or '_'){hint}"
    if name in FUNCTIONS or name == "diff":
        return f"'{name}' is reserved: it is a function; choose another name"
    if name in CONSTANTS:
        return f"'{name}' is reserved: it is a constant; choose another name"
    if keyword.iskeyword(name) and name not in KEYWORD_ALIASES:
        return (
            f"'{name}' is reserved: it is a Python keyword, and expressions are read as Python"
            " syntax; choose another name"
        )
    if name in RESERVED:
        return f"'{name}' is reserved: SymPy reads it as one of its own objects; choose another"
    for pattern, why in _RESERVED_PATTERNS:
        if pattern.match(name):
            return f"'{name}' is reserved: {why}"
    return None


def alias_keywords(text: str) -> str:
    """``text`` with each keyword-name (``lambda``) replaced by its same-length alias."""
    return _KEYWORD_WORD.sub(lambda m: KEYWORD_ALIASES[m.group(1)], text)


def real_name(identifier: str) -> str:
    """The user's name behind an identifier read from an aliased text (``_lmbda`` → ``lambda``)."""
    return _KEYWORD_NAMES.get(identifier, identifier)


def unalias(text: str) -> str:
    """``text`` (a fragment of aliased code, for a message) with the user's words put back."""
    for alias, word in _KEYWORD_NAMES.items():
        text = text.replace(alias, word)
    return text


def velocity_name(name: str) -> str:
    """The name of the velocity of coordinate ``name``."""
    return f"{name}_dot"


def acceleration_name(name: str) -> str:
    """The name of the acceleration of coordinate ``name``."""
    return f"{name}_ddot"


def multiplier(index: int) -> sp.Symbol:
    """The ``index``-th (1-based) constraint multiplier."""
    return sp.Symbol(f"lambda_{index}", real=True)


@dataclass(frozen=True)
class State:
    """The symbols of a system's state: time, coordinates, velocities and accelerations."""

    time: sp.Symbol
    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    qdd: tuple[sp.Symbol, ...]

    @classmethod
    def make(cls, time: str, coordinates: Sequence[str]) -> State:
        return cls(
            sp.Symbol(time, real=True),
            tuple(sp.Symbol(c, real=True) for c in coordinates),
            tuple(sp.Symbol(velocity_name(c), real=True) for c in coordinates),
            tuple(sp.Symbol(acceleration_name(c), real=True) for c in coordinates),
        )

    @property
    def n(self) -> int:
        return len(self.q)

    def dt(self, expr: sp.Expr) -> sp.Expr:
        """Total time derivative of ``expr``, a function of q, q_dot and t (chain rule).

        Accelerations in ``expr`` are refused by the callers; here they would be treated as
        constants, which is why they must not be there.
        """
        free = expr.free_symbols
        result: sp.Expr = sp.diff(expr, self.time) if self.time in free else sp.S.Zero
        for q, qd, qdd in zip(self.q, self.qd, self.qdd, strict=True):
            if q in free:
                result += sp.diff(expr, q) * qd
            if qd in free:
                result += sp.diff(expr, qd) * qdd
        return result

    def names(self) -> dict[str, sp.Symbol]:
        """Every state name an expression may use, mapped to its symbol."""
        out = {self.time.name: self.time}
        for s in (*self.q, *self.qd):
            out[s.name] = s
        return out
