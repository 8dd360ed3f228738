"""A derivation in the form ``sympy.physics.mechanics`` and PyDy use: functions of time.

Inside lagrange-cli a coordinate ``q`` and its velocity ``q_dot`` are plain symbols (see
:mod:`lagrange_cli.symbols`). SymPy's mechanics tools — ``LagrangesMethod``, ``Linearizer`` and
``linearize``, ``msubs``, PyDy's ``System`` and ``ODEFunctionGenerator`` — work with
``dynamicsymbols``: ``q(t)``, ``Derivative(q(t), t)`` and ``Derivative(q(t), (t, 2))``, with the
time ``dynamicsymbols._t``. :func:`to_sympy` converts once, in one ``xreplace``, every
expression of a derivation, and lays out the first-order forms those tools take:

    M(q, t) q̈ = F(q, q̇, t) + Aᵀλ,  A q̈ + b = 0   (the derivation's own form), and, with the
    state x = (q, u) and generalized speeds u = q̇ (``LagrangesMethod.mass_matrix_full``),

    [I 0 0; 0 M −Aᵀ; 0 A 0] [q̇; u̇; λ] = [u; F; −b]   (the λ rows only with constraints).

Multipliers become ``dynamicsymbols`` ``lambda_1(t)``, …; parameters stay the file's symbols.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

if TYPE_CHECKING:
    from .mechanics import Derivation


@dataclass(frozen=True)
class MechanicsForm:
    """A derivation in ``dynamicsymbols``, ready for ``sympy.physics.mechanics`` and PyDy.

    ``equations[i] = 0`` are the Euler–Lagrange equations M q̈ − F − Aᵀλ (``residuals``, not
    divided by any factor); ``mass_matrix`` q̈ = ``forcing`` + Aᵀλ as in
    ``LagrangesMethod``; ``mass_matrix_full`` and ``forcing_full`` in the state (q, u) with the
    speeds ``u`` (``u_q(t)``, equal to q̇), the form ``ODEFunctionGenerator`` takes.
    """

    t: sp.Symbol
    q: tuple[Any, ...]  # q(t): AppliedUndef
    u: tuple[Any, ...]  # u_q(t), the generalized speeds u = q̇
    parameters: tuple[sp.Symbol, ...]
    parameter_values: dict[sp.Symbol, float]
    lagrangian: sp.Expr
    kinetic: sp.Expr
    potential: sp.Expr
    equations: tuple[sp.Expr, ...]
    mass_matrix: sp.ImmutableMatrix
    forcing: sp.ImmutableMatrix
    multipliers: tuple[Any, ...] = ()
    constraint_jacobian: sp.ImmutableMatrix = field(default_factory=sp.ImmutableMatrix)
    constraint_bias: sp.ImmutableMatrix = field(default_factory=sp.ImmutableMatrix)
    accelerations: dict[Any, sp.Expr] | None = None
    #: plain symbol (q, q_dot, q_ddot, t) -> its dynamicsymbols form, for the user's own expressions
    substitutions: dict[sp.Symbol, sp.Expr] | None = None

    @property
    def qd(self) -> tuple[sp.Expr, ...]:
        """The velocities Derivative(q(t), t)."""
        return tuple(q.diff(self.t) for q in self.q)

    @property
    def qdd(self) -> tuple[sp.Expr, ...]:
        """The accelerations Derivative(q(t), (t, 2))."""
        return tuple(q.diff(self.t, 2) for q in self.q)

    @property
    def states(self) -> tuple[Any, ...]:
        """The first-order state (q, u) of :attr:`mass_matrix_full`."""
        return (*self.q, *self.u)

    def speeds_for_velocities(self, expr: Any) -> Any:
        """``expr`` with q̈ → u̇ and q̇ → u (``msubs``), for first-order tools."""
        from sympy.physics.mechanics import msubs

        rules: dict[Any, Any] = {}
        for q, u in zip(self.q, self.u, strict=True):
            rules[q.diff(self.t, 2)] = u.diff(self.t)
            rules[q.diff(self.t)] = u
        return msubs(expr, rules)

    @property
    def mass_matrix_full(self) -> sp.ImmutableMatrix:
        """[I 0 0; 0 M −Aᵀ; 0 A 0] (the λ rows and columns only with constraints)."""
        n, m = len(self.q), len(self.multipliers)
        full = sp.zeros(2 * n + m, 2 * n + m)
        full[:n, :n] = sp.eye(n)
        full[n : 2 * n, n : 2 * n] = self.speeds_for_velocities(self.mass_matrix)
        if m:
            a = self.speeds_for_velocities(self.constraint_jacobian)
            full[n : 2 * n, 2 * n :] = -a.T
            full[2 * n :, n : 2 * n] = a
        return sp.ImmutableMatrix(full)

    @property
    def forcing_full(self) -> sp.ImmutableMatrix:
        """[u; F; −b] in the speeds u."""
        rows = [*self.u, *self.speeds_for_velocities(self.forcing)]
        rows += [-b for b in self.speeds_for_velocities(self.constraint_bias)]
        return sp.ImmutableMatrix(rows)

    def to_linearizer(self) -> Any:
        """A ``sympy.physics.mechanics.Linearizer`` of the equations, as ``LagrangesMethod``
        builds one: ``to_linearizer().linearize(op_point=..., A_and_B=True)`` gives A, B in the
        state (q, q̇). Systems with constraints: use ``LagrangesMethod`` with ``hol_coneqs``."""
        from sympy.physics.mechanics import Linearizer, find_dynamicsymbols

        if self.multipliers:
            raise ValueError(
                "to_linearizer() takes independent coordinates; with constraints, choose the"
                " dependent ones in sympy's LagrangesMethod(hol_coneqs=...).to_linearizer()"
            )
        qd = sp.Matrix(self.qd)
        f_2 = sp.Matrix(self.mass_matrix) * sp.Matrix(self.qdd)
        f_3 = -sp.Matrix(self.forcing)
        known = {*self.q, *self.qd, *self.qdd}
        r = sorted(find_dynamicsymbols(f_3, known), key=sp.default_sort_key)
        empty = sp.Matrix()
        return Linearizer(
            qd, -qd, f_2, f_3, sp.zeros(len(self.q), 1), empty, empty, empty,
            sp.Matrix(self.q), qd, q_i=sp.Matrix(self.q), q_d=empty, u_i=qd, u_d=empty,
            r=sp.Matrix(r) if r else empty, lams=empty,
        )  # fmt: skip


def to_sympy(d: Derivation) -> MechanicsForm:
    """``d`` in ``dynamicsymbols``: the form ``sympy.physics.mechanics`` and PyDy use."""
    from sympy.physics.mechanics import dynamicsymbols

    s = d.state
    t = dynamicsymbols._t
    q = tuple(dynamicsymbols(c.name) for c in s.q)
    u = tuple(dynamicsymbols("u_" + c.name) for c in s.q)
    lambdas = tuple(dynamicsymbols(m.name) for m in d.multipliers)
    rules: dict[sp.Symbol, sp.Expr] = {s.time: t}
    for plain, f, velocity, acceleration in zip(s.q, q, s.qd, s.qdd, strict=True):
        rules[plain] = f
        rules[velocity] = f.diff(t)
        rules[acceleration] = f.diff(t, 2)
    rules.update(zip(d.multipliers, lambdas, strict=True))

    def conv(expr: Any) -> Any:
        return sp.sympify(expr).xreplace(rules)

    params = tuple(p.symbol for p in d.system.parameters)
    accelerations = None
    if d.accelerations is not None:
        accelerations = {rules[k]: conv(v) for k, v in d.accelerations.items()}
    return MechanicsForm(
        t=t,
        q=q,
        u=u,
        parameters=params,
        parameter_values={p.symbol: p.value for p in d.system.parameters if p.value is not None},
        lagrangian=conv(d.lagrangian),
        kinetic=conv(d.kinetic),
        potential=conv(d.potential),
        equations=tuple(conv(r) for r in d.residuals),
        mass_matrix=sp.ImmutableMatrix(conv(d.mass_matrix)),
        forcing=sp.ImmutableMatrix(conv(d.forcing)),
        multipliers=lambdas,
        constraint_jacobian=sp.ImmutableMatrix(conv(d.constraint_jacobian)),
        constraint_bias=sp.ImmutableMatrix(conv(d.constraint_bias)),
        accelerations=accelerations,
        substitutions=rules,
    )
