"""Helpers for the physics oracle tests: symbols by name, random states, high-precision evaluation.

Our derivation uses plain real symbols (``q``, ``q_dot``, ``q_ddot``, parameters with assumptions);
references built with ``sympy.physics.mechanics`` use functions of time. Both are compared by
*name*: every free symbol of an expression is replaced by a value looked up by its name, and the
result is evaluated with 30 significant digits, so the comparisons below can be tight (1e-10).
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import sympy as sp
from sympy.physics import mechanics as me

from lagrange_cli.mechanics import Derivation

DIGITS = 30


class Names:
    """Attribute access to a derivation's symbols by name: ``s.theta``, ``s.theta_dot``, ``s.g``."""

    def __init__(self, d: Derivation):
        st = d.state
        table: dict[str, sp.Symbol] = {st.time.name: st.time}
        for sym in (*st.q, *st.qd, *st.qdd, *d.multipliers):
            table[sym.name] = sym
        for p in d.system.parameters:
            table[p.name] = p.symbol
        self._table = table

    def __getattr__(self, name: str) -> sp.Symbol:
        try:
            return self._table[name]
        except KeyError:
            raise AttributeError(f"no symbol named {name!r} in this system") from None


def random_point(d: Derivation, rng: random.Random) -> dict[str, sp.Float]:
    """A random state, time and parameter set, by name (coordinates kept away from zero)."""
    st = d.state
    point: dict[str, sp.Float] = {st.time.name: sp.Float(rng.uniform(0.0, 2.0), DIGITS)}
    for q in st.q:
        point[q.name] = sp.Float(rng.uniform(0.3, 1.5), DIGITS)
    for v in (*st.qd, *st.qdd, *d.multipliers):
        point[v.name] = sp.Float(rng.uniform(-1.0, 1.0), DIGITS)
    for p in d.system.parameters:
        low = 0.5 if p.symbol.is_positive else -2.0
        point[p.name] = sp.Float(rng.uniform(low, 2.0), DIGITS)
    return point


def points(d: Derivation, count: int = 4, seed: int = 2024) -> list[dict[str, sp.Float]]:
    """``count`` reproducible random points for derivation ``d``."""
    rng = random.Random(seed)
    return [random_point(d, rng) for _ in range(count)]


def at(expr: sp.Expr, point: Mapping[str, sp.Expr]) -> sp.Expr:
    """``expr`` with every free symbol replaced by ``point[name]``, evaluated to 30 digits."""
    expr = sp.sympify(expr)
    mapping = {s: point[s.name] for s in expr.free_symbols}
    return sp.sympify(expr.xreplace(mapping)).evalf(DIGITS)


def real(value: sp.Expr) -> float:
    """A numerical SymPy value as a float (it must be real)."""
    c = complex(value)
    assert abs(c.imag) <= 1e-20 * max(1.0, abs(c.real)), f"not real: {value}"
    return c.real


def assert_close(ours: float, ref: float, what: str, rel: float = 1e-10) -> None:
    """``ours`` equals ``ref`` to relative precision ``rel`` (absolute near zero)."""
    scale = max(1.0, abs(ref))
    assert abs(ours - ref) <= rel * scale, f"{what}: ours {ours!r} != reference {ref!r}"


def term_scale(expr: sp.Expr, point: Mapping[str, sp.Expr]) -> float:
    """The size of ``expr``'s terms at ``point``: the tolerance scale for a residual that is 0."""
    terms = sp.Add.make_args(sp.expand(expr))
    return max([1.0, *(abs(real(at(t, point))) for t in terms)])


# -- references from sympy.physics.mechanics ----------------------------------------------------


@dataclass
class Mech:
    """A small workbench for building a LagrangesMethod reference: frame, origin, coordinates."""

    coordinates: Sequence[str]
    time: str = "t"

    def __post_init__(self) -> None:
        self.t = me.dynamicsymbols._t
        self.q = list(me.dynamicsymbols(" ".join(self.coordinates), seq=True))
        self.N = me.ReferenceFrame("N")
        self.O = me.Point("O")
        self.O.set_vel(self.N, 0)

    def point(self, name: str, position: me.Vector) -> me.Point:
        """A point at ``position`` from the fixed origin, with its velocity in N."""
        p = self.O.locatenew(name, position)
        p.set_vel(self.N, position.dt(self.N))
        return p

    def particle(self, name: str, mass: sp.Expr, position: me.Vector) -> me.Particle:
        return me.Particle(name, self.point(name + "_P", position), mass)

    def rod(
        self, name: str, mass: sp.Expr, centre: me.Vector, angle: sp.Expr, inertia: sp.Expr
    ) -> me.RigidBody:
        """A planar rigid body turned by ``angle`` about N.z, ``inertia`` about its centre."""
        frame = self.N.orientnew(name + "_F", "Axis", [angle, self.N.z])
        centre_point = self.point(name + "_C", centre)
        dyadic = me.inertia(frame, 0, 0, inertia)
        return me.RigidBody(name, centre_point, frame, mass, (dyadic, centre_point))

    def method(
        self,
        bodies: Iterable[me.Particle | me.RigidBody],
        potential: sp.Expr = sp.S.Zero,
        *,
        extra: sp.Expr = sp.S.Zero,
        forces: Sequence[tuple[me.Point, me.Vector]] = (),
        constraints: Sequence[sp.Expr] = (),
    ) -> me.LagrangesMethod:
        """The LagrangesMethod for L = T(bodies) − potential + extra, with its equations formed."""
        L = me.Lagrangian(self.N, *bodies) - potential + extra
        lm = me.LagrangesMethod(
            L,
            self.q,
            forcelist=list(forces) or None,
            frame=self.N,
            hol_coneqs=list(constraints) or None,
        )
        lm.form_lagranges_equations()
        return lm

    def plain(self, expr: sp.Expr) -> sp.Expr:
        """``expr`` with q(t), q'(t), q''(t) and t replaced by plain symbols named like ours."""
        mapping: dict[sp.Expr, sp.Expr] = {}
        for name, q in zip(self.coordinates, self.q, strict=True):
            mapping[q.diff(self.t, 2)] = sp.Symbol(name + "_ddot")
            mapping[q.diff(self.t)] = sp.Symbol(name + "_dot")
            mapping[q] = sp.Symbol(name)
        out = me.msubs(expr, mapping)
        return sp.sympify(out).xreplace({self.t: sp.Symbol(self.time)})


def lagranges_accelerations(
    mech: Mech, lm: me.LagrangesMethod, point: Mapping[str, sp.Expr]
) -> tuple[list[float], list[float]]:
    """q̈ (and the multipliers) of ``lm`` at ``point``, from its full mass matrix, numerically."""
    M = mech.plain(lm.mass_matrix_full).applyfunc(lambda e: at(e, point))
    F = mech.plain(lm.forcing_full).applyfunc(lambda e: at(e, point))
    solution = M.LUsolve(F)
    n = len(mech.q)
    qdd = [real(solution[n + i]) for i in range(n)]
    lambdas = [real(x) for x in solution[2 * n :]]
    return qdd, lambdas


def exactly_zero(expr: sp.Expr) -> bool:
    """Whether ``expr``, a rational function of sines, cosines and symbols, is identically zero.

    Exact and complete for such expressions, and much faster than ``sympy.simplify``: angle sums
    are expanded, every sin(u), cos(u) becomes a pair of variables (s, c), and the numerator is
    reduced modulo the ideal of the relations s² + c² − 1 (a Gröbner basis as it stands).
    """
    e = sp.expand_trig(sp.sympify(expr))
    angles = sorted({f.args[0] for f in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    mapping: dict[sp.Expr, sp.Expr] = {}
    basis, gens = [], []
    for i, angle in enumerate(angles):
        s, c = sp.Dummy(f"s{i}"), sp.Dummy(f"c{i}")
        mapping[sp.sin(angle)] = s
        mapping[sp.cos(angle)] = c
        basis.append(s**2 + c**2 - 1)
        gens += [s, c]
    numerator = sp.expand(sp.fraction(sp.together(e.xreplace(mapping)))[0])
    if numerator == 0 or not basis:
        return bool(numerator == 0)
    others = sorted(numerator.free_symbols - set(gens), key=sp.default_sort_key)
    _, remainder = sp.reduced(numerator, basis, *gens, *others)
    return bool(sp.expand(remainder) == 0)
