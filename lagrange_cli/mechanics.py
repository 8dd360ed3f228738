"""Lagrangian mechanics: from a :class:`~lagrange_cli.model.System` to its equations of motion.

With L = T − U, dissipation R(q, q̇) and generalized forces Q, the Euler–Lagrange equations with
holonomic constraints f_j(q, t) = 0 and multipliers λ_j are (Goldstein §1.4, §2.4)

    d/dt ∂L/∂q̇_i − ∂L/∂q_i + ∂R/∂q̇_i − Q_i − Σ_j λ_j ∂f_j/∂q_i = 0.

Because L contains no accelerations, each equation is linear in them, so we build the mass matrix
M and forcing F of  M(q, t) q̈ = F(q, q̇, t) + Aᵀλ  directly, never calling ``solve``:

- a point mass m at position x(q, t) (and a planar body's rotation, with weight I, angle φ(q, t))
  is a "component" c with weight w and kinetic energy ½ w ċ². With the Jacobian J = ∂c/∂q and
  the acceleration at zero q̈, a⁰ = d/dt(J q̇ + ∂c/∂t)|q̈=0, its contribution is
  M += w Jᵀ J and F −= w Jᵀ a⁰ — the equations of motion projected, no second derivatives of T;
- any other part of L (an extra ``kinetic``, the potential, a component whose weight varies)
  goes through the general rule with p = ∂L/∂q̇:  M += ∂p/∂q̇,
  F += ∂L/∂q − (∂p/∂q) q̇ − ∂p/∂t;
- F −= ∂R/∂q̇ and F += Q;
- constraints: A = ∂f/∂q, and f̈ = A q̈ + b = 0 gives the rows that eliminate λ.

Accelerations solve [[M, −Aᵀ], [A, 0]] [q̈; λ] = [F; −b] by Cramer's rule over a simplified
determinant, so that the common denominator is simplified once.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import sympy as sp

from . import rigid3d
from .model import System
from .simplification import normalize_equation, ops, tidy, tidy_ratio
from .symbols import State, multiplier

#: Above this total size of M and F, ``solve="auto"`` keeps the mass-matrix form.
SOLVE_BUDGET = 2_500


@dataclass(frozen=True)
class Derivation:
    """Everything derived from a system; immutable.

    ``equations[i] = 0`` is the Euler–Lagrange equation of coordinate i (tidied, divided by
    common positive factors); ``mass_matrix * q̈ = forcing + constraint_jacobianᵀ λ`` holds
    exactly; ``accelerations`` maps each coordinate to q̈ (multipliers eliminated), or is None
    where M is singular or the explicit form was not asked for (see ``solve_status``).
    """

    system: System
    kinetic: sp.Expr
    potential: sp.Expr
    lagrangian: sp.Expr
    mass_matrix: sp.ImmutableMatrix
    forcing: sp.ImmutableMatrix
    equations: tuple[sp.Expr, ...]
    multipliers: tuple[sp.Symbol, ...] = ()
    constraint_jacobian: sp.ImmutableMatrix = field(default_factory=lambda: sp.ImmutableMatrix())
    constraint_bias: sp.ImmutableMatrix = field(default_factory=lambda: sp.ImmutableMatrix())
    accelerations: dict[sp.Symbol, sp.Expr] | None = None
    solve_status: str = "solved"  # "solved", "singular", "skipped" or "not requested"
    notes: tuple[str, ...] = ()

    @property
    def state(self) -> State:
        return self.system.state

    @property
    def residuals(self) -> tuple[sp.Expr, ...]:
        """The exact residuals M q̈ − F − Aᵀλ (not divided by any factor)."""
        s = self.state
        qdd = sp.Matrix(s.qdd)
        r = self.mass_matrix * qdd - self.forcing
        if self.multipliers:
            r -= self.constraint_jacobian.T * sp.Matrix(self.multipliers)
        return tuple(r)


def kinetic_energy(system: System) -> sp.Expr:
    """T: ½ m v·v of every particle and body, ½ I ω² of every body, plus ``kinetic``."""
    s = system.state
    total = system.kinetic
    for weight, component in _components(system):
        total += weight * s.dt(component) ** 2 / 2
    total += rigid3d.rotational_energy(system)  # 3-D bodies: ½ ωᵀ I ω (issue 8)
    return total


def _components(system: System) -> list[tuple[sp.Expr, sp.Expr]]:
    out: list[tuple[sp.Expr, sp.Expr]] = []
    for body in system.bodies:
        out.extend((body.mass, x) for x in body.position)
        if body.inertia is not None and body.angle is not None:
            out.append((body.inertia, body.angle))
    return out


def equations_of_motion(
    system: System,
) -> tuple[sp.Matrix, sp.Matrix, sp.Expr]:
    """M and F of M q̈ = F (constraint forces excluded), unsimplified, and the general part of L."""
    s = system.state
    n = s.n
    M = sp.zeros(n, n)
    F = sp.zeros(n, 1)
    general = system.kinetic - system.potential
    general += rigid3d.rotational_energy(system)  # 3-D bodies: ½ ωᵀ I ω, by the general rule
    moving = set(s.q) | set(s.qd) | {s.time}
    for weight, c in _components(system):
        if weight.free_symbols & moving:
            general += weight * s.dt(c) ** 2 / 2
            continue
        J = [sp.diff(c, q) for q in s.q]
        velocity = sum((j * qd for j, qd in zip(J, s.qd, strict=True)), sp.diff(c, s.time))
        a0 = _at_rest_acceleration(s, velocity)
        for i in range(n):
            if J[i] == 0:
                continue
            F[i] -= weight * J[i] * a0
            for k in range(i, n):
                if J[k] != 0:
                    M[i, k] += weight * J[i] * J[k]
    for i in range(n):
        for k in range(i):
            M[i, k] = M[k, i]
    if general != 0:
        p = [sp.diff(general, qd) for qd in s.qd]
        for i in range(n):
            F[i] += sp.diff(general, s.q[i]) - sp.diff(p[i], s.time)
            for k in range(n):
                M[i, k] += sp.diff(p[i], s.qd[k])
                F[i] -= sp.diff(p[i], s.q[k]) * s.qd[k]
    if system.dissipation != 0:
        for i in range(n):
            F[i] -= sp.diff(system.dissipation, s.qd[i])
    for i in range(n):
        F[i] += system.forces[i]
    return M, F, general


def _at_rest_acceleration(s: State, velocity: sp.Expr) -> sp.Expr:
    """d/dt of ``velocity`` (a function of q, q̇, t) with every q̈ set to zero."""
    free = velocity.free_symbols
    result: sp.Expr = sp.diff(velocity, s.time) if s.time in free else sp.S.Zero
    for q, qd in zip(s.q, s.qd, strict=True):
        if q in free:
            result += sp.diff(velocity, q) * qd
    return result


def derive(system: System, *, solve: str = "auto", simplify: bool = True) -> Derivation:
    """Derive the equations of motion of ``system``.

    ``solve``: "always" computes explicit accelerations, "never" keeps the mass-matrix form,
    "auto" solves unless M and F together exceed :data:`SOLVE_BUDGET` operations.
    """
    if solve not in ("always", "auto", "never"):
        raise ValueError(f"solve must be 'always', 'auto' or 'never', not {solve!r}")
    s = system.state
    n = s.n
    notes: list[str] = []
    clean = tidy if simplify else (lambda e: e)
    T = kinetic_energy(system)
    U = system.potential
    M, F, _ = equations_of_motion(system)
    M = M.applyfunc(clean)
    F = F.applyfunc(clean)

    lambdas = tuple(multiplier(j + 1) for j in range(len(system.constraints)))
    A = sp.zeros(len(lambdas), n)
    b = sp.zeros(len(lambdas), 1)
    for j, f in enumerate(system.constraints):
        for i, q in enumerate(s.q):
            A[j, i] = clean(sp.diff(f, q))
        rate = sum((A[j, i] * s.qd[i] for i in range(n)), sp.diff(f, s.time))
        b[j] = clean(_at_rest_acceleration(s, rate))

    equations = []
    for i in range(n):
        r = sum((M[i, k] * s.qdd[k] for k in range(n)), -F[i])
        r -= sum((lambdas[j] * A[j, i] for j in range(len(lambdas))), sp.S.Zero)
        order = [s.qdd[i], *[a for a in s.qdd if a != s.qdd[i]]]
        equations.append(normalize_equation(r, order) if simplify else r)

    size = sum(ops(e) for e in M) + sum(ops(e) for e in F)
    accelerations: dict[sp.Symbol, sp.Expr] | None = None
    status = "solved"
    if solve == "never":
        status = "not requested"
    elif solve == "auto" and size > SOLVE_BUDGET:
        status = "skipped"
        notes.append(
            f"the system is large (M and F have {size} operations): showing the mass-matrix form"
            " M q̈ = F; use --solve always for explicit accelerations"
        )
    else:
        solved = _solve(M, F, A, b, clean, simplify)
        if solved is None:
            status = "singular"
            notes.append(
                "the mass matrix is singular: the accelerations are not determined by these"
                " equations (a coordinate without inertia, or dependent coordinates)"
            )
        else:
            accelerations = dict(zip(s.q, solved, strict=True))

    L = clean(T - U)
    return Derivation(
        system=system,
        kinetic=clean(T),
        potential=clean(U),
        lagrangian=L,
        mass_matrix=sp.ImmutableMatrix(M),
        forcing=sp.ImmutableMatrix(F),
        equations=tuple(equations),
        multipliers=lambdas,
        constraint_jacobian=sp.ImmutableMatrix(A),
        constraint_bias=sp.ImmutableMatrix(b),
        accelerations=accelerations,
        solve_status=status,
        notes=tuple(notes),
    )


def _solve(
    M: sp.Matrix,
    F: sp.Matrix,
    A: sp.Matrix,
    b: sp.Matrix,
    clean: object,
    simplify: bool,
) -> Sequence[sp.Expr] | None:
    """q̈ from [[M, −Aᵀ], [A, 0]] [q̈; λ] = [F; −b] by Cramer's rule, or None if singular."""
    n = M.shape[0]
    m = A.shape[0]
    if m:
        K = sp.zeros(n + m, n + m)
        K[:n, :n] = M
        K[:n, n:] = -A.T
        K[n:, :n] = A
        rhs = sp.Matrix.vstack(F, -b)
    else:
        K, rhs = M, F
    size = n + m
    tidy_fn = clean if callable(clean) else (lambda e: e)
    if size == 1:
        det = tidy_fn(K[0, 0])
        if det == 0:
            return None
        return [tidy_ratio(rhs[0], det) if simplify else rhs[0] / det]
    if K.is_diagonal():
        diag = [tidy_fn(K[i, i]) for i in range(size)]
        if any(d == 0 for d in diag):
            return None
        return [tidy_ratio(rhs[i], diag[i]) if simplify else rhs[i] / diag[i] for i in range(n)]
    det = tidy_fn(K.det(method="berkowitz"))
    if det == 0:
        return None
    out = []
    for i in range(n):
        Ki = K.copy()
        Ki[:, i] = rhs
        numerator = tidy_fn(Ki.det(method="berkowitz"))
        out.append(tidy_ratio(numerator, det) if simplify else numerator / det)
    return out
