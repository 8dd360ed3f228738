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
- any other part of L (an extra ``kinetic``, the potential, a component whose weight varies,
  the rotational energy of 3-D bodies) goes through the general rule with p = ∂L/∂q̇:
  M += ∂p/∂q̇,  F += ∂L/∂q − (∂p/∂q) q̇ − ∂p/∂t;
- F −= ∂R/∂q̇ and F += Q;
- constraints: A = ∂f/∂q, and f̈ = A q̈ + b = 0 gives the rows that eliminate λ;
- velocity constraints g_k = a_k(q, t)·q̇ + b_k(q, t) = 0 (Lagrange–d'Alembert: their forces do
  no virtual work, Neimark & Fufaev ch. III; Bloch §1.3) add the rows a_k = ∂g_k/∂q̇ to A, with
  multipliers λ_{m+k} after the m holonomic ones, and ġ_k = a_k q̈ + b_k' = 0 with
  b_k' = ∂g_k/∂t + (∂g_k/∂q) q̇ gives their rows of the elimination. Integrable ones (the
  Frobenius condition ω∧dω = 0 of ω = a·dq + b dt) are accepted and noted.

All of this algebra runs in the trigonometric-polynomial ring of :mod:`lagrange_cli.trigpoly`
(exact, canonical, products of sines and cosines as sums), not on SymPy trees: SymPy only reads
the system and prints the result. Accelerations solve [[M, −Aᵀ], [A, 0]] [q̈; λ] = [F; −b] by
Cramer's rule: the determinant and the numerators are expanded in the ring (cofactors, each minor
computed once), common monomials are cancelled, and the common denominator is laid out once.
Explicit accelerations of a chain grow about 8x per link, so past :data:`SOLVE_BUDGET`
``solve="auto"`` keeps the mass-matrix form.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING

import sympy as sp

from . import limits, rigid3d
from .display import Displayable
from .errors import InputError, Location
from .model import System
from .simplification import Budget, equation, quotient, readable
from .symbols import State, multiplier
from .trigpoly import Poly, Ring, add_into, constant, scale

if TYPE_CHECKING:
    from .interop import MechanicsForm

#: ``solve="auto"`` keeps the mass-matrix form when the determinant of [[M, −Aᵀ], [A, 0]] has
#: more terms than this. The planar 3-link chain's has 7, the 4-link chain's 18 (and its explicit
#: accelerations some 1,300 operations): explicit accelerations up to about three links' worth.
SOLVE_BUDGET = 12
#: ``solve="auto"`` does not expand the determinant of more than this many unknowns (q̈ and λ).
AUTO_MAX_UNKNOWNS = 5
#: … not counting up to this many multipliers of velocity constraints, whose rows are sparse
#: (a few first-order terms each): the 3-D rolling disc and a two-wheeled robot have 2 and 3.
AUTO_VELOCITY_ROWS = 3
#: A determinant or numerator with more terms than this is not laid out (``solve="always"``).
EXPANSION_BUDGET = 40_000


@dataclass(frozen=True)
class Derivation(Displayable):
    """Everything derived from a system; immutable.

    ``equations[i] = 0`` is the Euler–Lagrange equation of coordinate i (tidied, divided by
    common positive factors); ``mass_matrix * q̈ = forcing + constraint_jacobianᵀ λ`` holds
    exactly, A (``constraint_jacobian``) holding ∂f/∂q of the holonomic constraints, then
    a = ∂g/∂q̇ of the velocity constraints, one row per multiplier, with A q̈ + b = 0
    (``constraint_bias``); ``accelerations`` maps each coordinate to q̈ (multipliers
    eliminated), or is None where M is singular or the explicit form was not asked for (see
    ``solve_status``).
    ``timings`` lists CPU seconds per phase (for ``bench/``; not part of the result's value).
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
    #: the velocity constraints a·q̇ + b (= 0) as derived; their rows of ``constraint_jacobian``
    #: and ``constraint_bias`` follow the holonomic ones
    velocity_constraints: tuple[sp.Expr, ...] = ()
    accelerations: dict[sp.Symbol, sp.Expr] | None = None
    solve_status: str = "solved"  # "solved", "singular", "skipped" or "not requested"
    notes: tuple[str, ...] = ()
    timings: tuple[tuple[str, float], ...] = field(default=(), compare=False, repr=False)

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

    def to_sympy(self) -> MechanicsForm:
        """The equations in ``dynamicsymbols`` q(t), for ``sympy.physics.mechanics`` and PyDy."""
        from .interop import to_sympy

        return to_sympy(self)


def kinetic_energy(system: System) -> sp.Expr:
    """T: ½ m v·v of every particle and body, ½ I ω² of every body, plus ``kinetic``."""
    s = system.state
    total = system.kinetic
    for weight, component in _components(system):
        total += weight * s.dt(component) ** 2 / 2
    total += rigid3d.rotational_energy(system)  # 3-D bodies: ½ ωᵀ I ω
    return total


def _components(system: System) -> list[tuple[sp.Expr, sp.Expr]]:
    return [(weight, c) for weight, c, _ in _labelled_components(system)]


def _labelled_components(system: System) -> list[tuple[sp.Expr, sp.Expr, str]]:
    """(weight, component, what it is) of every body: "position of 'bob'", "angle of 'rod'"."""
    out: list[tuple[sp.Expr, sp.Expr, str]] = []
    for body in system.bodies:
        out.extend((body.mass, x, f"position of '{body.name}'") for x in body.position)
        if body.inertia is not None and body.angle is not None:
            out.append((body.inertia, body.angle, f"angle of '{body.name}'"))
    return out


def location_of(system: System, what: str | None) -> Location:
    """Where ``what`` ("definition 'b'", "potential") is written in the system's file."""
    if what is not None and what in system.locations:
        return system.locations[what]
    return Location(system.source.name if system.source is not None else system.name)


def make_ring(system: System) -> Ring:
    """The polynomial ring of ``system``: its state symbols are the variables."""
    s = system.state
    count = len(system.constraints) + len(system.velocity_constraints)
    lambdas = [multiplier(j + 1) for j in range(count)]
    ring = Ring(state=[s.time, *s.q, *s.qd, *s.qdd, *lambdas], angles=s.q)
    for name, expr in system.definitions:  # a definition that grows too large is named
        ring.labels.setdefault(expr, f"definition '{name}'")
    return ring


def _dt(ring: Ring, s: State, p: Poly) -> Poly:
    """Total time derivative by the chain rule (q̈ terms included)."""
    out = ring.diff(p, s.time)
    depends = ring.depends_on(p)  # many coordinates: only those that appear
    for q, qd, qdd in zip(s.q, s.qd, s.qdd, strict=True):
        if q in depends:
            add_into(out, ring.mul(ring.diff(p, q), ring.symbol(qd)))
        if qd in depends:
            add_into(out, ring.mul(ring.diff(p, qd), ring.symbol(qdd)))
    return out


def _at_rest(ring: Ring, s: State, velocity: Poly) -> Poly:
    """d/dt of ``velocity`` (a function of q, q̇, t) with every q̈ set to zero."""
    out = ring.diff(velocity, s.time)
    depends = ring.depends_on(velocity)
    for q, qd in zip(s.q, s.qd, strict=True):
        if q in depends:
            add_into(out, ring.mul(ring.diff(velocity, q), ring.symbol(qd)))
    return out


def mass_matrix_and_forcing(ring: Ring, system: System) -> tuple[list[list[Poly]], list[Poly]]:
    """M and F of M q̈ = F (constraint forces excluded), as polynomials of ``ring``."""
    M, F, _ = _form(ring, system)
    return M, F


def _form(ring: Ring, system: System) -> tuple[list[list[Poly]], list[Poly], Poly]:
    """M, F and the kinetic energy T, as polynomials of ``ring``."""
    s = system.state
    n = s.n
    M: list[list[Poly]] = [[{} for _ in range(n)] for _ in range(n)]
    F: list[Poly] = [{} for _ in range(n)]
    with limits.subject("kinetic energy"):
        extra = ring.poly(system.kinetic + rigid3d.rotational_energy(system))
    T: Poly = dict(extra)
    with limits.subject("potential"):
        general = add_into_copy(extra, ring.poly(system.potential), -1)
    moving = set(s.q) | set(s.qd) | {s.time}
    for weight, c, what in _labelled_components(system):
        with limits.subject(what):
            _add_component(ring, system, weight, ring.poly(c), M, F, T, general, moving)
    with limits.subject("the Lagrangian"):
        _finish_form(ring, system, M, F, T, general)
    return M, F, T


def _add_component(
    ring: Ring,
    system: System,
    weight: sp.Expr,
    cp: Poly,
    M: list[list[Poly]],
    F: list[Poly],
    T: Poly,
    general: Poly,
    moving: set[sp.Symbol],
) -> None:
    """Add one component's ½ w ċ² to M, F and T (or to the general part of L)."""
    s = system.state
    n = s.n
    if weight.free_symbols & moving:
        rate = _dt(ring, s, cp)
        energy = ring.mul(ring.poly(weight / 2), ring.mul(rate, rate))
        add_into(general, energy)
        add_into(T, energy)
        return
    w = ring.poly(weight)
    depends = ring.depends_on(cp)
    J: list[Poly] = [ring.diff(cp, q) if q in depends else {} for q in s.q]
    velocity = ring.diff(cp, s.time)
    for j, qd in zip(J, s.qd, strict=True):
        if j:
            add_into(velocity, ring.mul(j, ring.symbol(qd)))
    if explicit := ring.diff(cp, s.time):  # ½ w (J q̇ + ∂c/∂t)²: the J q̇ part comes from M
        rest = add_into_copy(velocity, explicit, -1)
        add_into(T, ring.mul(w, ring.mul(rest, explicit)))
        add_into(T, ring.mul(w, ring.mul(explicit, explicit)), Fraction(1, 2))
    wa0 = ring.mul(w, _at_rest(ring, s, velocity))
    for i in range(n):
        if not J[i]:
            continue
        if wa0:
            add_into(F[i], ring.mul(J[i], wa0), -1)
        wj = ring.mul(w, J[i])
        for k in range(i, n):
            if J[k]:
                add_into(M[i][k], ring.mul(wj, J[k]))


def _finish_form(
    ring: Ring, system: System, M: list[list[Poly]], F: list[Poly], T: Poly, general: Poly
) -> None:
    """T of the components, the general rule for the rest of L, dissipation and forces."""
    s = system.state
    n = s.n
    for i in range(n):  # T of the components: ½ q̇ᵀ M q̇ (the rest was added above)
        for k in range(i, n):
            if M[i][k]:
                velocities = ring.mul(ring.symbol(s.qd[i]), ring.symbol(s.qd[k]))
                add_into(T, ring.mul(M[i][k], velocities), 1 if i < k else Fraction(1, 2))
    if general:
        p = [ring.diff(general, qd) for qd in s.qd]
        for i in range(n):
            add_into(F[i], ring.diff(general, s.q[i]))
            add_into(F[i], ring.diff(p[i], s.time), -1)
            for k in range(n):
                if i <= k:
                    add_into(M[i][k], ring.diff(p[i], s.qd[k]))
                add_into(F[i], ring.mul(ring.diff(p[i], s.q[k]), ring.symbol(s.qd[k])), -1)
    if system.dissipation != 0:
        with limits.subject("dissipation"):
            R = ring.poly(system.dissipation)
            for i in range(n):
                add_into(F[i], ring.diff(R, s.qd[i]), -1)
    for i in range(n):
        with limits.subject(f"force on '{s.q[i].name}'"):
            add_into(F[i], ring.poly(system.forces[i]))
    for i in range(n):
        for k in range(i):
            M[i][k] = M[k][i]


def equations_of_motion(system: System) -> tuple[sp.Matrix, sp.Matrix]:
    """M and F of M q̈ = F (constraint forces excluded) as SymPy matrices, laid out."""
    ring = make_ring(system)
    M, F = mass_matrix_and_forcing(ring, system)
    n = system.state.n
    return (
        sp.Matrix(n, n, lambda i, k: readable(ring, M[i][k])),
        sp.Matrix(n, 1, lambda i, _: readable(ring, F[i])),
    )


class _Timer:
    def __init__(self) -> None:
        self.phases: list[tuple[str, float]] = []

    @contextmanager
    def __call__(self, name: str) -> Iterator[None]:
        start = time.process_time()
        try:
            yield
        finally:
            self.phases.append((name, time.process_time() - start))


def derive(system: System, *, solve: str = "auto", simplify: bool = True) -> Derivation:
    """Derive the equations of motion of ``system``.

    ``solve``: "always" computes explicit accelerations, "never" keeps the mass-matrix form,
    "auto" solves unless the system's determinant exceeds :data:`SOLVE_BUDGET` terms.
    """
    if solve not in ("always", "auto", "never"):
        raise ValueError(f"solve must be 'always', 'auto' or 'never', not {solve!r}")
    with limits.metered():
        try:
            return _derive(system, solve, simplify)
        except limits.TooLarge as error:
            raise InputError(
                location_of(system, error.subject),
                f"{error.message}: too large to derive (simplify it or introduce a coordinate;"
                " see 'Limits' in docs/system-file.md)",
            ) from None


def _derive(system: System, solve: str, simplify: bool) -> Derivation:
    timer = _Timer()
    s = system.state
    n = s.n
    notes: list[str] = []
    budget = Budget()
    ring = make_ring(system)

    def show(p: Poly) -> sp.Expr:
        if not p:
            return sp.S.Zero
        limits.show(ring.nodes(p), estimated=True)  # the printed size, before the layout
        shown = readable(ring, p, budget) if simplify else ring.expr(p, readable=False)
        limits.show(limits.tree_size(shown, limits.MAX_SHOWN))  # and after it
        return shown

    with timer("form"), limits.phase("expanding the Lagrangian"):
        M, F, Tp = _form(ring, system)
        with limits.subject("potential"):
            Up = ring.poly(system.potential)
        Lp = add_into_copy(Tp, Up, -1)
        count = len(system.constraints) + len(system.velocity_constraints)
        lambdas = tuple(multiplier(j + 1) for j in range(count))
        A: list[list[Poly]] = []
        b: list[Poly] = []
        for number, f in enumerate(system.constraints, start=1):
            with limits.subject(f"constraint {number}"):
                fp = ring.poly(f)
                row = [ring.diff(fp, q) for q in s.q]
                rate = ring.diff(fp, s.time)
                for a, qd in zip(row, s.qd, strict=True):
                    add_into(rate, ring.mul(a, ring.symbol(qd)))
                A.append(row)
                b.append(_at_rest(ring, s, rate))
        for number, g in enumerate(system.velocity_constraints, 1):
            with limits.subject(f"velocity constraint {number}"):
                gp = ring.poly(g)
                row = [ring.diff(gp, qd) for qd in s.qd]
                A.append(row)
                b.append(_at_rest(ring, s, gp))  # dg/dt at q̈ = 0 (ȧ·q̇ + ḃ)
                if _integrable(ring, s, row, ring.poly(g.xreplace({v: 0 for v in s.qd}))):
                    notes.append(
                        f"velocity constraint {number} is integrable (a holonomic constraint in"
                        " disguise): it could be written as a constraint on the coordinates"
                    )

    with timer("tidy"), limits.phase("laying out the mass matrix and forcing"):
        M_expr = sp.ImmutableMatrix(n, n, [show(M[i][k]) for i in range(n) for k in range(n)])
        F_expr = sp.ImmutableMatrix(n, 1, [show(F[i]) for i in range(n)])
        A_expr = sp.ImmutableMatrix(len(A), n, [show(a) for row in A for a in row])
        b_expr = sp.ImmutableMatrix(len(b), 1, [show(x) for x in b])
        kinetic, potential, lagrangian = show(Tp), show(Up), show(Lp)
        velocity_constraints = tuple(
            show(ring.poly(g)) if simplify else g for g in system.velocity_constraints
        )

    with timer("equations"), limits.phase("forming the Euler–Lagrange equations"):
        equations = []
        for i in range(n):
            r: Poly = {}
            for k in range(n):
                if M[i][k]:
                    add_into(r, ring.mul(M[i][k], ring.symbol(s.qdd[k])))
            add_into(r, F[i], -1)
            for j, lam in enumerate(lambdas):
                if A[j][i]:
                    add_into(r, ring.mul(A[j][i], ring.symbol(lam)), -1)
            order = [s.qdd[i], *[a for a in s.qdd if a != s.qdd[i]]]
            if simplify:
                limits.show(ring.nodes(r), estimated=True)
                equations.append(equation(ring, r, order, s.q, budget))
                limits.show(limits.tree_size(equations[-1], limits.MAX_SHOWN))
            else:
                equations.append(show(r))

    accelerations: dict[sp.Symbol, sp.Expr] | None = None
    status = "solved"
    if solve == "never":
        status = "not requested"
    else:
        with timer("solve"), limits.phase("solving for the accelerations"):
            growth = f"needs more than {limits.MAX_SOLVE_WORK:,} term products to expand"
            with limits.spending(limits.MAX_SOLVE_WORK, growth):
                sparse = min(len(system.velocity_constraints), AUTO_VELOCITY_ROWS)
                solved = _cramer(ring, M, F, A, b, auto=solve == "auto", sparse_rows=sparse)
        if isinstance(solved, tuple):
            shown = sum(ring.nodes(p) for p in (*solved[0], *solved[1]))
            if not limits.room_to_show(shown, estimated=True):
                solved = (
                    f"explicit accelerations were not formed: they would print more than"
                    f" {limits.MAX_LAYOUT:,} tree nodes; showing the mass-matrix form M q̈ = F"
                )
        if solved is None:
            status = "singular"
            notes.append(_singular_note(M_expr, A_expr, s.q))
        elif isinstance(solved, str):
            status = "skipped"
            notes.append(solved)
        else:
            numerators, denominators = solved
            with timer("simplify"), limits.phase("simplifying the accelerations"):
                values = [
                    quotient(ring, num, den, budget)
                    if simplify
                    else ring.expr(num, readable=False) / ring.expr(den, readable=False)
                    for num, den in zip(numerators, denominators, strict=True)
                ]
            if limits.room_to_show(sum(limits.tree_size(v, limits.MAX_SHOWN) for v in values)):
                accelerations = dict(zip(s.q, values, strict=True))
            else:
                status = "skipped"
                notes.append(
                    f"explicit accelerations are not shown: they would print more than"
                    f" {limits.MAX_SHOWN:,} tree nodes; showing the mass-matrix form M q̈ = F"
                )
    notes.extend(budget.notes())
    return Derivation(
        system=system,
        kinetic=kinetic,
        potential=potential,
        lagrangian=lagrangian,
        mass_matrix=M_expr,
        forcing=F_expr,
        equations=tuple(equations),
        multipliers=lambdas,
        constraint_jacobian=A_expr,
        constraint_bias=b_expr,
        velocity_constraints=velocity_constraints,
        accelerations=accelerations,
        solve_status=status,
        notes=tuple(notes),
        timings=tuple(timer.phases),
    )


def _singular_note(M: sp.ImmutableMatrix, A: sp.ImmutableMatrix, q: tuple[sp.Symbol, ...]) -> str:
    """Why the accelerations are not determined, naming the coordinates M's null space spans."""
    from .degenerate import null_coordinates

    matrix = sp.Matrix(M)
    if A.rows:
        matrix = sp.Matrix(sp.BlockMatrix([[M, -A.T], [A, sp.zeros(A.rows, A.rows)]]))
    names = null_coordinates(matrix, q)
    note = (
        "the mass matrix is singular: the accelerations are not determined by these"
        " equations ("
        + (
            "a coordinate without inertia, dependent coordinates, or constraints that"
            " repeat one another)"
            if A.rows
            else "a coordinate without inertia, or dependent coordinates)"
        )
    )
    if names:
        what = "the coordinate" if len(names) == 1 else "the coordinates"
        note += f"; its null space is spanned by {what} {', '.join(names)}"
    elif names == [] and A.rows:
        note += "; the constraints are not independent"
    return note


def _integrable(ring: Ring, s: State, a: list[Poly], b: Poly) -> bool:
    """Whether ω = a·dq + b dt satisfies Frobenius' ω∧dω = 0 on (q, t): then the velocity
    constraint a·q̇ + b = 0 is h(q, t) = const for some h (locally), i.e. holonomic.

    Each component of ω∧dω is a_i (∂_j a_k − ∂_k a_j) + a_j (∂_k a_i − ∂_i a_k)
    + a_k (∂_i a_j − ∂_j a_i) over i < j < k; exact zero tests in the ring.
    """
    coefficients = [*a, b]
    variables = [*s.q, s.time]
    size = len(variables)
    if size < 3:
        return True  # every 1-form in two variables has an integrating factor

    def curl(i: int, j: int) -> Poly:
        return add_into_copy(
            ring.diff(coefficients[j], variables[i]), ring.diff(coefficients[i], variables[j]), -1
        )

    for i in range(size):
        for j in range(i + 1, size):
            for k in range(j + 1, size):
                total: Poly = {}
                add_into(total, ring.mul(coefficients[i], curl(j, k)))
                add_into(total, ring.mul(coefficients[j], curl(k, i)))
                add_into(total, ring.mul(coefficients[k], curl(i, j)))
                if total:
                    return False
    return True


def add_into_copy(p: Poly, q: Poly, factor: int | Fraction = 1) -> Poly:
    """``p + factor * q`` (a new polynomial)."""
    out = dict(p)
    add_into(out, q, factor)
    return out


def _cramer(
    ring: Ring,
    M: list[list[Poly]],
    F: list[Poly],
    A: list[list[Poly]],
    b: list[Poly],
    auto: bool = False,
    sparse_rows: int = 0,
) -> tuple[list[Poly], list[Poly]] | str | None:
    """q̈ = numerator/denominator from [[M, −Aᵀ], [A, 0]] [q̈; λ] = [F; −b] by Cramer's rule.

    None if the system is singular; a note (why not) if ``auto`` finds the system too large
    (:data:`AUTO_MAX_UNKNOWNS` beyond ``sparse_rows`` rows of velocity constraints,
    :data:`SOLVE_BUDGET`) or an expansion exceeds
    :data:`EXPANSION_BUDGET`.
    """
    n, m = len(M), len(A)
    size = n + m
    K: list[list[Poly]] = [[{} for _ in range(size)] for _ in range(size)]
    rhs: list[Poly] = [*F, *[scale(x, -1) for x in b]]
    for i in range(n):
        for k in range(n):
            K[i][k] = M[i][k]
        for j in range(m):
            K[i][n + j] = scale(A[j][i], -1)
            K[n + j][i] = A[j][i]
    if all(not K[i][k] for i in range(size) for k in range(size) if i != k):
        if any(not K[i][i] for i in range(size)):
            return None
        return [rhs[i] for i in range(n)], [K[i][i] for i in range(n)]
    large = (
        "the system is large ({}): showing the mass-matrix form M q̈ = F;"
        " use --solve always for explicit accelerations"
    )
    if auto and size - sparse_rows > AUTO_MAX_UNKNOWNS:
        return large.format(f"{size} unknown accelerations and multipliers, coupled")
    minors = _Minors(ring, K)
    try:
        det = minors.det(tuple(range(size)), tuple(range(size)))
        if not det:
            return None
        if auto and len(det) > SOLVE_BUDGET:
            return large.format(f"the determinant of M has {len(det)} terms")
        numerators = []
        for i in range(n):
            others = tuple(k for k in range(size) if k != i)
            num: Poly = {}
            for pos, r in enumerate(range(size)):
                if not rhs[r]:
                    continue
                rows = tuple(x for x in range(size) if x != r)
                minor = minors.det(rows, others)
                if minor:
                    sign = -1 if (pos + i) % 2 else 1
                    add_into(num, ring.mul(rhs[r], minor), sign)
                minors.check(num)
            numerators.append(num)
    except _TooLarge as error:
        return (
            f"explicit accelerations were not formed: their expansion exceeds {error.terms}"
            f" terms (budget {EXPANSION_BUDGET}); showing the mass-matrix form M q̈ = F"
        )
    except limits.TooLarge as error:
        return (
            f"explicit accelerations were not formed: the expansion {error.growth};"
            " showing the mass-matrix form M q̈ = F"
        )
    return numerators, [det] * n


class _TooLarge(Exception):
    def __init__(self, terms: int):
        self.terms = terms


class _Minors:
    """Determinants of submatrices of K by cofactor expansion along the first column, memoized."""

    def __init__(self, ring: Ring, K: list[list[Poly]]):
        self.ring = ring
        self.K = K
        self.memo: dict[tuple[tuple[int, ...], tuple[int, ...]], Poly] = {}

    def check(self, p: Poly) -> None:
        if len(p) > EXPANSION_BUDGET:
            raise _TooLarge(len(p))

    def det(self, rows: tuple[int, ...], cols: tuple[int, ...]) -> Poly:
        if not rows:
            return constant(1)
        key = (rows, cols)
        got = self.memo.get(key)
        if got is not None:
            return got
        if len(rows) == 1:
            result = self.K[rows[0]][cols[0]]
        else:
            result = {}
            c0, rest = cols[0], cols[1:]
            for pos, r in enumerate(rows):
                entry = self.K[r][c0]
                if not entry:
                    continue
                sub = self.det(rows[:pos] + rows[pos + 1 :], rest)
                if sub:
                    add_into(result, self.ring.mul(entry, sub), -1 if pos % 2 else 1)
                    self.check(result)
        self.memo[key] = result
        return result
