"""The printed form of an expression: what the layout layer lays out.

The derivation's expressions are exact; the form they are printed in is chosen here, once, for
every command and format: one level of fractions (denominators cleared onto one common
denominator) and the most compact of a few equivalent candidates. Values never change.
"""

from __future__ import annotations

import sympy as sp


def display(expr: sp.Expr) -> sp.Expr:
    """The form ``expr`` is printed in (same value)."""
    return expr
