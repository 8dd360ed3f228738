"""Helpers shared by the oracle tests: a system they all use, a derivation's symbols by name,
sample values."""

from __future__ import annotations

import random

import sympy as sp

from lagrange_cli.hamiltonian import momentum_symbol
from lagrange_cli.mechanics import Derivation

#: A particle in a plane in polar coordinates, on a spring of stiffness k to the origin:
#: L = m (ṙ² + r² φ̇²)/2 − k r²/2; φ is cyclic (p_φ = m r² φ̇ is conserved).
POLAR = """
coordinates: [r, phi]
parameters: [m, k]
particles:
  p: {mass: m, position: ['r*cos(phi)', 'r*sin(phi)']}
potential: k*r**2/2
"""


class N:
    """Symbols by name, as the derivation has them (assumptions included); with ``momenta``,
    the momenta ``p_<coordinate>`` of the Hamiltonian too."""

    def __init__(self, d: Derivation, momenta: bool = False):
        st = d.state
        self.table = {st.time.name: st.time}
        for sym in (*st.q, *st.qd, *st.qdd, *d.multipliers):
            self.table[sym.name] = sym
        if momenta:
            for q in st.q:
                self.table[f"p_{q.name}"] = momentum_symbol(q)
        for p in d.system.parameters:
            self.table[p.name] = p.symbol

    def __getattr__(self, name: str) -> sp.Symbol:
        return self.__dict__["table"][name]


def sample(symbol: sp.Symbol, k: int) -> sp.Float:
    """A reproducible value for ``symbol`` at point ``k`` (positive where the symbol is)."""
    rng = random.Random(f"{symbol.name}/{k}")
    v = rng.uniform(0.35, 1.65)
    if not symbol.is_positive and rng.random() < 0.5:
        v = -v
    return sp.Float(v, 25)
