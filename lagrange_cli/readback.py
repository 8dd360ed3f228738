"""Reading an expression of the JSON output back as SymPy, with the derivation's own symbols.

The JSON contract writes names as the file wrote them: ``I`` (a moment of inertia), ``E``,
``lambda``. ``sympy.parse_expr`` would read ``I`` as the imaginary unit, ``E`` as Euler's number
and fail on the keyword ``lambda``; :func:`read_expression` reads the text with the same safe
parser as the system file (nothing is evaluated), each name resolved to the symbol the
derivation uses (coordinates, velocities, accelerations, parameters, time, multipliers
``lambda_1``…, momenta ``p_q``), ``pi`` to π and ``exp(1)`` to Euler's number.
"""

from __future__ import annotations

import sympy as sp

from .errors import Location
from .expressions import parse_expression
from .hamiltonian import momentum_symbol
from .mechanics import Derivation

#: The file's limits on one expression, times this: the tool's own output of a large system (a
#: 20-link chain's mass matrix) is far longer than anything a person writes in a file.
READ_SCALE = 200


def expression_names(derivation: Derivation) -> dict[str, sp.Symbol]:
    """Every name a JSON expression of ``derivation`` may hold, mapped to its symbol."""
    s = derivation.state
    names: dict[str, sp.Symbol] = {}
    for sym in (s.time, *s.q, *s.qd, *s.qdd, *derivation.multipliers):
        names[sym.name] = sym
    names.update({momentum_symbol(q).name: momentum_symbol(q) for q in s.q})
    names.update({p.name: p.symbol for p in derivation.system.parameters})
    return names


def read_expression(text: str, derivation: Derivation) -> sp.Expr:
    """The SymPy expression that ``text``, an expression of ``derivation``'s JSON, denotes.

    ``read_expression(data["accelerations"]["theta"], d) == d.accelerations[theta]`` holds for
    every expression the JSON holds. Raises :class:`~lagrange_cli.errors.InputError` on text
    that is not such an expression (an unknown name, bad syntax).
    """
    return parse_expression(
        text,
        expression_names(derivation),
        lambda offset: Location("<expression>", 1, offset + 1),
        time_name=derivation.state.time.name,
        scale=READ_SCALE,
    )
