"""Equilibria, their stability, the linearized equations and the normal modes about one of them.

For a system whose equations do not depend explicitly on time, M(q) q̈ = F(q, q̇). At rest
(q̇ = 0) the generalized force is G(q) = F(q, 0); for a conservative system G = −∂U_eff/∂q with
the effective potential U_eff(q) = −L(q, q̇ = 0) (= U for a fixed frame; on a hoop spinning at ω
it includes the centrifugal term −½ m R² ω² sin²θ). Equilibria solve G(q) = 0 — symbolically
with ``solve`` where that is small, otherwise numerically from the parameter values.

About an equilibrium q₀, with δq = q − q₀ (Goldstein §6.1–6.2):

    M₀ δq̈ + C₀ δq̇ + K₀ δq = 0,   M₀ = M(q₀),  C₀ = −∂F/∂q̇ (q₀, 0),  K₀ = −∂F/∂q (q₀, 0),

where K₀ is the Hessian of U_eff for a conservative system; q₀ is stable when it is positive
definite (Sylvester's criterion where the signs are decided symbolically, else the eigenvalues
at the parameter values). The normal modes solve det(K₀ − ω² M₀) = 0 and (K₀ − ω² M₀) a = 0:
symbolically for one or two coordinates (and where the determinant factors into small pieces),
numerically otherwise.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from . import limits
from .display import Displayable
from .errors import InputError, Location
from .mechanics import Derivation
from .simplification import ops, tidy, tidy_ratio

#: ``solve`` is tried on the equilibrium equations only below these sizes.
SOLVE_COORDINATES = 4
SOLVE_BUDGET = 400
#: Symbolic roots of det(K₀ − ω² M₀) beyond two coordinates only when it factors below this.
FACTOR_BUDGET = 2_000
#: Number of starting points of the numerical search for equilibria.
NUMERIC_STARTS = 60
#: ``solve`` is tried only on systems of Bézout size up to this (one equation: its degree).
SOLVE_BEZOUT = 2
SOLVE_DEGREE = 4
#: Determinants and Sylvester's minors are taken symbolically up to this many rows.
SYMBOLIC_MATRIX = 3
#: Linear equilibrium equations with parameters are solved in closed form up to this size.
LINEAR_COORDINATES = 6
#: At most this many equilibria are listed (a chain of N pendulums has 2^N).
MAX_EQUILIBRIA = 64
#: A symbolic mode shape larger than this is shown by its values only.
SHAPE_BUDGET = 60
#: Significant digits of floating-point results (so that output is the same on every machine).
DIGITS = 12

STABILITY = ("stable", "marginal", "unknown", "unstable")


class NotAnEquilibrium(ValueError):
    """The point given with ``--about`` does not satisfy G(q) = 0."""


@dataclass(frozen=True)
class Equilibrium:
    """A point q₀ with G(q₀) = 0; coordinates in ``free`` are arbitrary (absent from G)."""

    point: dict[sp.Symbol, sp.Expr]
    free: tuple[sp.Symbol, ...]
    stability: str  # "stable", "unstable", "marginal" or "unknown"
    decided: str  # "symbolic", "numeric" or ""
    hessian: sp.ImmutableMatrix
    values: dict[sp.Symbol, float] | None = None  # the point at the parameter values
    condition: tuple[sp.Expr, ...] = ()  # stable where all of these are positive
    neutral: tuple[sp.Symbol, ...] = ()  # coordinates whose row and column of K₀ vanish
    found: str = "symbolic"  # how the point was found: "symbolic", "numeric" or "given"
    singular: bool = False  # M(q₀) is singular: a coordinate singularity (l = 0 in polar form)


@dataclass(frozen=True)
class Mode:
    """One normal mode: ω² (symbolic where possible), its value, and its shape."""

    omega_squared: sp.Expr
    value: float | None = None
    shape: tuple[sp.Expr, ...] | None = None
    shape_values: tuple[float, ...] | None = None

    @property
    def omega(self) -> float | None:
        """The angular frequency ω in rad/s (None for ω² ≤ 0 or without values)."""
        if self.value is None or self.value <= 0:
            return None
        return _round(math.sqrt(self.value))

    @property
    def period(self) -> float | None:
        """The period 2π/ω in s."""
        omega = self.omega
        return None if omega is None else _round(2 * math.pi / omega)


@dataclass(frozen=True)
class Analysis(Displayable):
    """Equilibria of a derivation, and the linearization and normal modes about one of them."""

    derivation: Derivation
    equilibria: tuple[Equilibrium, ...]
    chosen: Equilibrium | None = None
    M0: sp.ImmutableMatrix | None = None
    C0: sp.ImmutableMatrix | None = None
    K0: sp.ImmutableMatrix | None = None
    modes: tuple[Mode, ...] = ()
    eigenvalues: tuple[complex, ...] = ()  # of the damped or gyroscopic linear system
    settings: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    conservative: bool = True  # no generalized forces (after --set): G = −∂U_eff/∂q
    searched: bool = True  # False: the equations were neither solved nor searched numerically


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


def _where(d: Derivation) -> Location:
    source = d.system.source
    return Location(source.name if source is not None else d.system.name)


class _Problem:
    """The equations of a derivation at rest, with ``--set`` values substituted."""

    def __init__(self, d: Derivation, settings: Mapping[sp.Symbol, sp.Expr]):
        self.d = d
        s = d.state
        self.q = s.q
        self.settings = dict(settings)
        sub = dict(settings)
        self.M = sp.Matrix(d.mass_matrix).xreplace(sub)
        self.F = sp.Matrix(d.forcing).xreplace(sub)
        self.L = d.lagrangian.xreplace(sub)
        rest = {v: 0 for v in s.qd}
        self.rest = rest
        self.G = [tidy(f.xreplace(rest)) for f in self.F]
        self.U_eff = tidy(-self.L.xreplace(rest))
        self.conservative = all(tidy(f.xreplace(sub)) == 0 for f in d.system.forces)
        values: dict[sp.Symbol, sp.Expr] = {}
        missing = []
        for p in d.system.parameters:
            if p.symbol in sub:
                continue
            if p.value is None:
                missing.append(p.name)
            else:
                values[p.symbol] = sp.Float(p.value, 20)
        self.values = None if missing else values
        self.missing = tuple(missing)
        self.angles = tuple(q for q in self.q if self._is_angle(q))
        self.searched = True

    def _is_angle(self, q: sp.Symbol) -> bool:
        """A coordinate that appears only inside trigonometric functions (of M, G and U_eff)."""
        exprs = [*self.G, self.U_eff, *self.M]
        if not any(q in e.free_symbols for e in exprs):
            return False
        for e in exprs:
            trig = {a: sp.Dummy() for a in e.atoms(sp.sin, sp.cos, sp.tan)}
            if q in e.xreplace(trig).free_symbols:
                return False
        return True

    def number(self, expr: sp.Expr) -> complex | None:
        """``expr`` at the parameter values, or None if a value is missing."""
        if self.values is None:
            return None
        e = sp.sympify(expr).xreplace(self.values)
        if e.free_symbols:
            return None
        value = complex(sp.N(e, 20))
        return value

    def reduce_angle(self, q: sp.Symbol, value: sp.Expr) -> sp.Expr:
        """An angle's value moved into (−π, π] by whole turns (when its value is known)."""
        if q not in self.angles:
            return value
        x = self.number(value)
        if x is None or abs(x.imag) > 1e-12:
            return value
        turns = round((x.real - math.pi * 1e-12) / (2 * math.pi))
        if x.real - 2 * math.pi * turns <= -math.pi:
            turns -= 1
        return tidy(value - 2 * sp.pi * turns) if turns else value


def _stop_driving(problem: _Problem, time: sp.Symbol) -> str:
    """How to make the equations autonomous with ``--set``: the parameters that, set to zero
    one at a time, take the time out of M and F (a driving amplitude such as tau0)."""
    timed = [e for e in (*problem.M, *problem.F) if time in e.free_symbols]
    settable = {p.symbol for p in problem.d.system.parameters} - set(problem.settings)
    if time not in problem.M.free_symbols:
        settable -= problem.M.free_symbols  # not the masses and lengths of an inertia
    candidates = sorted({x for e in timed for x in e.free_symbols} & settable, key=str)
    enough = []
    for p in candidates:
        stopped = [tidy(e.xreplace({p: sp.S.Zero})) for e in timed]
        if all(time not in e.free_symbols and not e.has(*_NOT_FINITE) for e in stopped):
            enough.append(p.name)
    positive = {p.name for p in problem.d.system.parameters if p.symbol.is_positive}
    free = [name for name in enough if name not in positive]
    if free:
        options = " or ".join(f"--set {name}=0" for name in free)
        return f"stop the driving with {options}"
    if enough:
        name = enough[0]
        return (
            f"stop the driving with --set {name}=0, after giving '{name}' 'positive: false'"
            " in the file"
        )
    if candidates:
        names = ", ".join(p.name for p in candidates)
        return f"set driving terms to zero with --set; time enters with {names}"
    return "set driving terms to zero with --set"


_NOT_FINITE = (sp.zoo, sp.nan, sp.oo, -sp.oo)


def analyse(
    d: Derivation,
    *,
    about: Mapping[sp.Symbol, sp.Expr] | None = None,
    settings: Mapping[sp.Symbol, sp.Expr] | None = None,
) -> Analysis:
    """Equilibria of ``d``, and the linearization and normal modes about ``about`` (an
    equilibrium given by the user) or else about the first stable equilibrium found."""
    s = d.state
    if limits.too_large_to_analyse(d):
        raise InputError(
            _where(d),
            "the system is too large for the modes analysis (L, M and F have more than"
            f" {limits.MAX_ANALYSED:,} tree nodes, or {limits.MAX_ANALYSED_WORK:,} counted once"
            " per coordinate): simplify it or fix some coordinates",
        )
    if d.velocity_constraints:
        raise InputError(
            _where(d),
            "equilibria and normal modes are not computed with velocity constraints: they"
            " confine the velocities to a subspace that moves with the state, and linearizing"
            " M q̈ = F without them would give wrong modes (an integrable one can be written"
            " under 'constraints' and eliminated)",
        )
    if d.multipliers:
        raise InputError(
            _where(d),
            "equilibria and normal modes need independent coordinates: eliminate the"
            " constraints (describe the system in coordinates that satisfy them)",
        )
    problem = _Problem(d, settings or {})
    moving = (set(problem.M.free_symbols) | set(problem.F.free_symbols)) & {s.time}
    if moving:
        raise InputError(
            _where(d),
            f"the equations of motion depend explicitly on time ({s.time.name}): a driven or"
            f" moving system has no fixed equilibria ({_stop_driving(problem, s.time)})",
        )
    notes: list[str] = []
    equilibria = _equilibria(problem, notes)
    chosen: Equilibrium | None = None
    if about is not None:
        chosen = _given(problem, dict(about))
    else:
        chosen = next((e for e in equilibria if e.stability == "stable"), None)
        if chosen is None and equilibria:
            chosen = equilibria[0]
    if chosen is None:
        return Analysis(
            d,
            equilibria,
            settings=problem.settings,
            notes=tuple(notes),
            conservative=problem.conservative,
            searched=problem.searched,
        )
    return _linearize(problem, equilibria, chosen, notes)


# -- equilibria ---------------------------------------------------------------------------------
def _equilibria(problem: _Problem, notes: list[str]) -> tuple[Equilibrium, ...]:
    G = problem.G
    q = problem.q
    involved = [x for x in q if any(x in g.free_symbols for g in G)]
    free = tuple(x for x in q if x not in involved)
    equations = [g for g in G if g != 0]
    if not equations:
        notes.append("Every configuration is an equilibrium: no force acts at rest")
        return (_classify(problem, {}, free, "symbolic"),)
    points: list[dict[sp.Symbol, sp.Expr]] | None = None
    found = "symbolic"
    if any(not g.free_symbols & set(q) for g in equations):
        points = []  # a force at rest that no configuration balances (unless parameters vanish)
    else:
        points = _structured(equations, involved, notes)
        small = (
            len(involved) <= SOLVE_COORDINATES and sum(ops(g) for g in equations) <= SOLVE_BUDGET
        )
        if points is None and small:
            points = _solve(equations, involved)
    if not points and problem.values is not None:
        numeric = [tidy(g.xreplace(problem.values)) for g in equations]
        numeric = [g for g in numeric if g.is_zero is not True]
        involved_n = [x for x in involved if any(x in g.free_symbols for g in numeric)]
        if not numeric:
            points, found = [{}], "numeric"
        elif all(g.free_symbols for g in numeric):
            rational = [sp.nsimplify(g, rational=True) for g in numeric]
            exact = _structured(rational, involved_n, notes)
            if exact is None and len(involved_n) <= SOLVE_COORDINATES:
                exact = _solve(rational, involved_n)
            if exact:
                points, found = exact, "numeric"
            else:
                points, found = _search(problem, numeric, involved_n), "numeric"
        if found == "numeric":
            free = tuple(x for x in q if x not in involved_n)
    elif points is None:
        problem.searched = False
    out: list[Equilibrium] = []
    seen: set[Any] = set()
    for point in points or []:
        point = {x: problem.reduce_angle(x, v) for x, v in point.items()}
        values = {x: problem.number(v) for x, v in point.items()}
        if any(v is not None and abs(v.imag) > 1e-9 * (1 + abs(v)) for v in values.values()):
            continue  # not real at the parameter values
        if all(v is not None for v in values.values()):
            key: Any = tuple(round(values[x].real, 8) + 0.0 for x in sorted(point, key=str))  # type: ignore[union-attr]
        else:
            key = tuple(sorted((str(x), sp.srepr(v)) for x, v in point.items()))
        if key in seen:
            continue
        seen.add(key)
        out.append(_classify(problem, point, free, found))
    return tuple(sorted(out, key=lambda e: _order(problem, e)))


def _order(problem: _Problem, e: Equilibrium) -> tuple[Any, ...]:
    """Stable first, then by effective potential, then closest to q = 0 (positive first)."""
    energy = problem.number(problem.U_eff.xreplace(_full_point(e)))
    names = sorted(e.point, key=str)
    if e.values is not None:
        position: tuple[Any, ...] = (
            _round(sum(abs(e.values[x]) for x in names)),
            tuple(-e.values[x] for x in names),
        )
    else:
        position = (0.0, tuple(str(e.point[x]) for x in names))
    return (
        STABILITY.index(e.stability),
        e.singular,
        float(f"{energy.real:.9g}") if energy is not None else 0.0,
        *position,
    )


def _full_point(e: Equilibrium) -> dict[sp.Symbol, sp.Expr]:
    """The point with every free coordinate taken as 0."""
    return {**{x: sp.S.Zero for x in e.free}, **e.point}


def _structured(
    equations: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol], notes: list[str]
) -> list[dict[sp.Symbol, sp.Expr]] | None:
    """Solutions of equations that SymPy handles at any size: linear ones (``linsolve``), and
    separable ones (each equation in one unknown of its own, as for a chain of pendulums: every
    combination of the roots, at most :data:`MAX_EQUILIBRIA`). None for any other shape."""
    x = list(unknowns)
    if all(not (sp.diff(g, u).free_symbols & set(x)) for g in equations for u in x):
        symbolic = any(g.free_symbols - set(x) for g in equations)
        if symbolic and len(x) > LINEAR_COORDINATES:
            return None  # the closed form grows fast: solved from the parameter values instead
        solutions = sp.linsolve(list(equations), x)
        if not solutions:
            return []
        (solution,) = solutions
        if any(v.free_symbols & set(x) for v in solution):
            return None  # a line of equilibria: left to solve() or the numerical search
        return [{u: tidy(v) for u, v in zip(x, solution, strict=True)}]
    own = [[u for u in x if u in g.free_symbols] for g in equations]
    if not all(len(o) == 1 for o in own) or len({o[0] for o in own}) != len(own):
        return None
    roots: list[list[sp.Expr]] = []
    for g, (u,) in zip(equations, own, strict=True):
        single = _solve([g], [u])
        if single is None or any(ops(g) > SOLVE_BUDGET for g in equations):
            return None
        roots.append([s[u] for s in single])
    count = math.prod(len(r) for r in roots)
    if count > MAX_EQUILIBRIA:
        notes.append(
            f"{count} combinations solve the equilibrium equations: the first {MAX_EQUILIBRIA}"
            " are listed"
        )
    points = []
    for combination in itertools.islice(itertools.product(*roots), MAX_EQUILIBRIA):
        points.append({o[0]: v for o, v in zip(own, combination, strict=True)})
    return points


def _bezout(equations: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol]) -> int:
    """A Bézout-like size of the system: the product of the equations' total degrees, with the
    sines and cosines of the unknowns counted as one more variable, raised to the multiplicity of
    their argument (a large number when not polynomial, or an argument not linear in them).

    ``solve`` on two cubic-ish equations takes from half a minute to forever, so systems above
    :data:`SOLVE_BEZOUT` go to the numerical search instead."""
    x = set(unknowns)
    total = 1
    for e in equations:
        # sin(2θ + φ) is of degree 3 in the sines and cosines of θ and φ once expanded: an atom
        # counts as a variable to the power of its argument's multiplicity in the unknowns
        marker = sp.Dummy()
        trig = {}
        for a in e.atoms(sp.sin, sp.cos, sp.tan):
            if not a.free_symbols & x:
                continue
            try:
                argument = sp.Poly(a.args[0], *unknowns)
            except sp.PolynomialError:
                return 10**6
            if argument.total_degree() > 1:
                return 10**6
            multiplicity = sum(abs(argument.coeff_monomial(u)) for u in unknowns)
            if not multiplicity.is_Integer:
                return 10**6
            trig[a] = marker ** int(multiplicity)
        plain = sp.fraction(sp.together(e.xreplace(trig)))[0]  # the zeros of the numerator
        generators = [*unknowns, *([marker] if trig else [])]
        try:
            degree = sp.Poly(plain, *generators).total_degree()
        except sp.PolynomialError:
            return 10**6
        total *= max(1, int(degree))
    return total


def _solve(
    equations: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol]
) -> list[dict[sp.Symbol, sp.Expr]] | None:
    """Real solutions of ``equations`` = 0 by ``solve``, or None when it gives up (or would take
    too long: see :func:`_bezout`)."""
    if _bezout(equations, unknowns) > (SOLVE_DEGREE if len(unknowns) == 1 else SOLVE_BEZOUT):
        return None
    factored = [sp.factor_terms(e) for e in equations]
    try:
        solutions = sp.solve(factored, list(unknowns), dict=True)
    except (NotImplementedError, ValueError, TypeError):
        return None
    out = []
    for solution in solutions:
        if set(solution) != set(unknowns):
            return None  # a curve of equilibria, or solve could not separate the unknowns
        if any(v.is_real is False for v in solution.values()):
            continue  # complex for every parameter value
        out.append({x: tidy(v) for x, v in solution.items()})
    return out


def _search(
    problem: _Problem, equations: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol]
) -> list[dict[sp.Symbol, sp.Expr]]:
    """Roots of ``equations`` (numbers only) from many starting points (scipy's ``root``)."""
    import numpy as np
    from scipy.optimize import root

    if not unknowns or len(equations) < 1:
        return []
    x = list(unknowns)
    f = sp.lambdify([x], list(equations), "numpy")
    sizes = sp.lambdify(
        [x],
        [sp.Add(*(sp.Abs(t) for t in sp.Add.make_args(sp.expand(e)))) for e in equations],
        "numpy",
    )
    jacobian = sp.Matrix(equations).jacobian(x)
    j = sp.lambdify([x], jacobian, "numpy")
    square = len(equations) == len(x)
    initial = dict(problem.d.system.initial)
    scale = max([1.0, *(abs(v) for v in initial.values())])
    rng = np.random.default_rng(0)
    starts = [np.zeros(len(x)), np.array([initial.get(c.name, 0.0) for c in x], dtype=float)]
    for _ in range(NUMERIC_STARTS):
        starts.append(
            np.array(
                [
                    rng.uniform(-math.pi, math.pi)
                    if c in problem.angles
                    else rng.uniform(-2, 2) * scale
                    for c in x
                ]
            )
        )
    points: list[dict[sp.Symbol, sp.Expr]] = []
    seen: set[tuple[float, ...]] = set()
    for start in starts:
        with np.errstate(all="ignore"):
            if square:
                result = root(
                    lambda v: np.asarray(f(v), dtype=float),
                    start,
                    jac=lambda v: np.asarray(j(v), dtype=float),
                    method="hybr",
                )
            else:
                result = root(lambda v: np.asarray(f(v), dtype=float), start, method="lm")
            residual = np.abs(np.asarray(f(result.x), dtype=float))
            size = np.asarray(sizes(result.x), dtype=float)
        # A root, not a point far away where the force merely fades (Kepler's 1/r² as r → ∞):
        # the residual must be small against the terms it is made of, inside a bounded box.
        if (
            not np.all(np.isfinite(result.x))
            or not np.all(np.isfinite(size))
            or np.max(np.abs(result.x)) > 1e3 * scale
            or np.any(residual > 1e-10 * size + 1e-300)
        ):
            continue
        values = []
        for c, v in zip(x, result.x, strict=True):
            v = float(v)
            if c in problem.angles:
                v = math.remainder(v, 2 * math.pi)
                if v <= -math.pi + 1e-12:
                    v += 2 * math.pi
            values.append(_round(v) + 0.0)
        key = tuple(round(v, 7) + 0.0 for v in values)
        if key in seen:
            continue
        seen.add(key)
        points.append({c: sp.Float(v, DIGITS) for c, v in zip(x, values, strict=True)})
    return points


def _given(problem: _Problem, about: dict[sp.Symbol, sp.Expr]) -> Equilibrium:
    """The user's point, checked to be an equilibrium."""
    point = {x: tidy(v.xreplace(problem.settings)) for x, v in about.items()}
    involved = [x for x in problem.q if any(x in g.free_symbols for g in problem.G)]
    free = tuple(x for x in problem.q if x not in point and x not in involved)
    missing = [x.name for x in involved if x not in point]
    if missing:
        raise NotAnEquilibrium(f"give a value for {', '.join(missing)} too")
    full = {**{x: sp.S.Zero for x in free}, **point}
    for x, g in zip(problem.q, problem.G, strict=True):
        residual = tidy(g.xreplace(full))
        if residual == 0:
            continue
        value = problem.number(residual)
        scale = _scale(problem, g, full)
        if value is not None and scale is not None and abs(value) <= 1e-9 * scale:
            continue
        from .render import text_expr

        raise NotAnEquilibrium(
            f"not an equilibrium: the generalized force on {x.name} at rest is"
            f" {text_expr(residual)}, not 0"
        )
    return _classify(problem, point, free, "given")


def _scale(problem: _Problem, g: sp.Expr, point: Mapping[sp.Symbol, sp.Expr]) -> float | None:
    """The size of the terms of ``g`` at ``point`` (to judge a numerical zero)."""
    total = 1e-300
    for term in sp.Add.make_args(sp.expand(g)):
        value = problem.number(term.xreplace(dict(point)))
        if value is None:
            return None
        total += abs(value)
    return total


# -- stability ----------------------------------------------------------------------------------
def _hessian(problem: _Problem, point: Mapping[sp.Symbol, sp.Expr]) -> sp.Matrix:
    """K₀ = −∂G/∂q at ``point`` (the Hessian of U_eff for a conservative system)."""
    n = len(problem.q)
    K = sp.zeros(n, n)
    at = dict(point)
    for i, g in enumerate(problem.G):
        for k, x in enumerate(problem.q):
            K[i, k] = tidy(-sp.diff(g, x).xreplace(at))
    return K


def _classify(
    problem: _Problem, point: dict[sp.Symbol, sp.Expr], free: tuple[sp.Symbol, ...], found: str
) -> Equilibrium:
    full = {**{x: sp.S.Zero for x in free}, **point}
    K = _hessian(problem, full)
    inexact = any(v.has(sp.Float) for v in point.values())
    if inexact and problem.values is not None:  # a point in decimals: K in numbers too
        K = K.xreplace(problem.values).applyfunc(lambda x: sp.Float(x, DIGITS) if x != 0 else x)
    n = K.rows
    neutral = tuple(
        x for i, x in enumerate(problem.q) if all(K[i, k] == 0 and K[k, i] == 0 for k in range(n))
    )
    keep = [i for i, x in enumerate(problem.q) if x not in neutral]
    values = None
    numbers = {x: problem.number(v) for x, v in point.items()}
    if all(v is not None for v in numbers.values()):
        values = {x: _round(v.real) + 0.0 for x, v in numbers.items()}  # type: ignore[union-attr]
    stability, decided, condition = _definiteness(
        problem, K.extract(keep, keep) if keep else sp.zeros(0, 0)
    )
    return Equilibrium(
        point=point,
        free=free,
        stability=stability,
        decided=decided,
        hessian=sp.ImmutableMatrix(K),
        values=values,
        condition=condition,
        neutral=neutral,
        found=found,
        singular=_singular_mass(problem, full),
    )


def _singular_mass(problem: _Problem, point: Mapping[sp.Symbol, sp.Expr]) -> bool:
    """Whether M(q₀) is singular."""
    return _singular_matrix(problem, problem.M.xreplace(dict(point)))


def _singular_matrix(problem: _Problem, M: sp.Matrix) -> bool:
    """Whether M is singular: symbolically up to :data:`SYMBOLIC_MATRIX` rows (or diagonal),
    else by its rank at the parameter values (False when they are missing)."""
    if M.is_diagonal():
        return any(tidy(M[i, i]) == 0 for i in range(M.rows))
    if M.rows <= SYMBOLIC_MATRIX:
        return bool(tidy(M.det(method="berkowitz")) == 0)
    numbers = _numeric_matrix(problem, M)
    if numbers is None:
        return False
    import numpy as np

    return bool(np.linalg.matrix_rank(numbers) < M.rows)


def _definiteness(problem: _Problem, K: sp.Matrix) -> tuple[str, str, tuple[sp.Expr, ...]]:
    """Stability from K (reduced): Sylvester's criterion where SymPy can decide the signs,
    else K's eigenvalues at the parameter values. Also the conditions for stability."""
    n = K.rows
    if n == 0:
        return "marginal", "symbolic", ()
    symmetric = all(tidy(K[i, k] - K[k, i]) == 0 for i in range(n) for k in range(i))
    condition: list[sp.Expr] = []
    if K.is_diagonal():  # the minors are products of the diagonal: decide entry by entry
        diagonal = [K[i, i] for i in range(n)]
        if all(x.is_positive for x in diagonal):
            return "stable", "symbolic", ()
        if any(x.is_negative for x in diagonal):
            return "unstable", "symbolic", ()
        for x in diagonal:
            essential = _essential(x)
            if not x.is_positive and not essential.is_number and essential not in condition:
                condition.append(essential)
    elif symmetric and n <= SYMBOLIC_MATRIX:
        minors = [
            tidy(K.extract(list(range(k)), list(range(k))).det(method="berkowitz"))
            for k in range(1, n + 1)
        ]
        if all(m.is_positive for m in minors):
            return "stable", "symbolic", ()
        if any(K[i, i].is_negative for i in range(n)):
            return "unstable", "symbolic", ()
        for k, m in enumerate(minors):
            if m.is_negative and all(x.is_positive for x in minors[:k]):
                return "unstable", "symbolic", ()
            if not m.is_positive:
                break
        for m in minors:
            essential = _essential(m)
            if not m.is_positive and not essential.is_number and essential not in condition:
                condition.append(essential)
    numbers = K.xreplace(problem.values) if problem.values is not None else None
    if numbers is None or numbers.free_symbols:
        return "unknown", "", tuple(condition)
    import numpy as np

    matrix = np.array(numbers.evalf(), dtype=float)
    eig = (
        np.linalg.eigvalsh((matrix + matrix.T) / 2) if symmetric else np.linalg.eigvals(matrix).real
    )
    tol = 1e-9 * max(1.0, float(np.max(np.abs(eig))))
    if np.all(eig > tol):
        stability = "stable"
    elif np.any(eig < -tol):
        stability = "unstable"
    else:
        stability = "marginal"
    return stability, "numeric", tuple(condition)


def _essential(expr: sp.Expr) -> sp.Expr:
    """``expr`` without its factors that are positive for every parameter value."""
    factored = sp.factor(expr) if ops(expr) < 200 else expr
    coeff, factors = factored.as_coeff_mul()
    kept = [f for f in factors if not f.is_positive]
    result = sp.Mul(*kept)
    if coeff.is_negative:
        result = -result
    return result if kept else factored


# -- linearization and modes --------------------------------------------------------------------
def _linearize(
    problem: _Problem, equilibria: tuple[Equilibrium, ...], chosen: Equilibrium, notes: list[str]
) -> Analysis:
    s = problem.d.state
    full = _full_point(chosen)
    if chosen.free:
        names = ", ".join(x.name for x in chosen.free)
        notes.append(
            f"At this equilibrium {names} {'is' if len(chosen.free) == 1 else 'are'} arbitrary:"
            " taken as 0"
        )
    at = {**full, **problem.rest}
    M0 = problem.M.xreplace(at).applyfunc(tidy)
    K0 = sp.Matrix(chosen.hessian)
    n = len(problem.q)
    C0 = sp.zeros(n, n)
    for i, f in enumerate(problem.F):
        for k, v in enumerate(s.qd):
            C0[i, k] = tidy(-sp.diff(f, v).xreplace(at))
    modes, eigenvalues = _modes(problem, M0, C0, K0, notes)
    return Analysis(
        problem.d,
        equilibria,
        chosen=chosen,
        M0=sp.ImmutableMatrix(M0),
        C0=sp.ImmutableMatrix(C0),
        K0=sp.ImmutableMatrix(K0),
        modes=modes,
        eigenvalues=eigenvalues,
        settings=problem.settings,
        notes=tuple(notes),
        conservative=problem.conservative,
        searched=problem.searched,
    )


def _numeric_matrix(problem: _Problem, m: sp.Matrix) -> Any:
    import numpy as np

    if problem.values is None:
        return None
    numbers = m.xreplace(problem.values)
    if numbers.free_symbols:
        return None
    return np.array(numbers.evalf(), dtype=float)


def _modes(
    problem: _Problem, M0: sp.Matrix, C0: sp.Matrix, K0: sp.Matrix, notes: list[str]
) -> tuple[tuple[Mode, ...], tuple[complex, ...]]:
    """The normal modes; coordinates absent from M₀, C₀ and K₀ alike (φ of a spherical
    pendulum at θ = 0, a coordinate singularity) are left out, their entries 0 in the shapes."""
    n = M0.rows
    absent = [
        i
        for i in range(n)
        if all(m[i, k] == 0 and m[k, i] == 0 for m in (M0, C0, K0) for k in range(n))
    ]
    keep = [i for i in range(n) if i not in absent]
    if not absent or not keep:
        return _modes_of(problem, M0, C0, K0, notes)
    names = ", ".join(problem.q[i].name for i in absent)
    notes.append(
        f"{names} drops out of the linearization here (no entry in M₀, C₀ or K₀: a coordinate"
        " singularity); the modes are those of the other coordinates"
    )
    modes, eigenvalues = _modes_of(
        problem, M0.extract(keep, keep), C0.extract(keep, keep), K0.extract(keep, keep), notes
    )

    def pad(shape: Sequence[Any] | None, zero: Any) -> tuple[Any, ...] | None:
        if shape is None:
            return None
        full = [zero] * n
        for i, x in zip(keep, shape, strict=True):
            full[i] = x
        return tuple(full)

    padded = tuple(
        Mode(m.omega_squared, m.value, pad(m.shape, sp.S.Zero), pad(m.shape_values, 0.0))
        for m in modes
    )
    return padded, eigenvalues


def _modes_of(
    problem: _Problem, M0: sp.Matrix, C0: sp.Matrix, K0: sp.Matrix, notes: list[str]
) -> tuple[tuple[Mode, ...], tuple[complex, ...]]:
    import numpy as np
    import scipy.linalg

    n = M0.rows
    if _singular_matrix(problem, M0):
        notes.append(
            "The mass matrix is singular at this equilibrium (a coordinate singularity or a"
            " coordinate without inertia): no normal modes"
        )
        return (), ()
    lam = sp.Symbol("omega2")
    symbolic = _symbolic_roots(M0, K0, lam)
    Mn, Kn, Cn = (_numeric_matrix(problem, m) for m in (M0, K0, C0))
    numeric: list[tuple[float, tuple[float, ...]]] = []
    if Mn is not None and Kn is not None:
        w, vectors = scipy.linalg.eig(Kn, Mn)
        order = np.argsort(w.real)
        for i in order:
            vec = vectors[:, i].real
            vec = vec / np.max(np.abs(vec))
            vec[np.abs(vec) < 1e-12] = 0.0
            vec = vec / vec[np.flatnonzero(vec)[0]]  # first nonzero entry 1, as symbolically
            numeric.append(
                (_round(float(w[i].real)) + 0.0, tuple(_round(float(x)) + 0.0 for x in vec))
            )
    elif symbolic is None:
        notes.append("ω² could not be found symbolically, and some parameters have no value")
        return (), ()
    modes: list[Mode] = []
    if symbolic is not None:
        pairs = []
        for root in symbolic:
            value = problem.number(root)
            pairs.append((root, None if value is None else _round(value.real) + 0.0))
        if all(v is not None for _, v in pairs):
            pairs.sort(key=lambda rv: rv[1])  # type: ignore[arg-type, return-value]
        for k, (root, value) in enumerate(pairs):
            shape = _symbolic_shape(K0 - root * M0) if n <= 2 else None
            shape_values = numeric[k][1] if numeric and len(numeric) == len(pairs) else None
            if shape is not None and Mn is not None and Kn is not None:
                values = _shape_values(problem, shape)
                if values is None or not _is_mode(Kn, Mn, value, values):
                    shape = None  # not decided symbolically: keep the numerical shape
                else:
                    shape_values = values
            modes.append(Mode(root, value, shape, shape_values))
    else:
        for value, vec in numeric:
            modes.append(Mode(sp.Float(value, DIGITS), value, None, vec))
    eigenvalues: tuple[complex, ...] = ()
    if any(x != 0 for x in C0):
        notes.append(
            "C₀ ≠ 0 (damping or gyroscopic terms): ω² above are those of det(K₀ − ω² M₀) = 0,"
            " without C₀; the eigenvalues s of det(M₀ s² + C₀ s + K₀) = 0 include it"
        )
        if Mn is not None and Kn is not None and Cn is not None:
            A = np.block(
                [
                    [np.zeros((n, n)), np.eye(n)],
                    [-np.linalg.solve(Mn, Kn), -np.linalg.solve(Mn, Cn)],
                ]
            )
            s_values = np.linalg.eigvals(A)
            ordered = sorted(s_values, key=lambda z: (round(z.imag, 9), round(z.real, 9)))
            eigenvalues = tuple(
                complex(_round(z.real) + 0.0, _round(z.imag) + 0.0) for z in ordered
            )
    return tuple(modes), eigenvalues


def _symbolic_roots(M0: sp.Matrix, K0: sp.Matrix, lam: sp.Symbol) -> list[sp.Expr] | None:
    """The roots ω² of det(K₀ − ω² M₀) = 0 in closed form, or None."""
    n = M0.rows
    if M0.is_diagonal() and K0.is_diagonal():
        return [tidy_ratio(K0[i, i], M0[i, i]) for i in range(n)]
    if n > 3 or (n == 3 and sum(ops(x) for x in (*M0, *K0)) > FACTOR_BUDGET):
        return None
    polynomial = sp.expand((K0 - lam * M0).det(method="berkowitz"))
    if n > 2:
        _, factors = sp.factor_list(polynomial, lam)
        if any(sp.degree(f, lam) > 2 for f, _ in factors):
            return None
    try:
        roots = sp.roots(sp.Poly(polynomial, lam), multiple=True)
    except Exception:  # mpmath's NoConvergence on awkward coefficients: numerically instead
        return None
    if len(roots) != n:
        return None
    return [_tidy_root(r) for r in roots]


def _tidy_root(root: sp.Expr) -> sp.Expr:
    """A root or ratio with square roots in its shortest form (within budgets)."""
    candidates = [tidy(root)]
    if ops(root) < 150:
        candidates.append(sp.factor(root))
        radicals = [p for p in root.atoms(sp.Pow) if not p.exp.is_Integer]
        if all(p.base.is_number for p in radicals):  # radsimp crawls on symbolic radicands
            candidates.append(sp.radsimp(sp.factor_terms(root)))
    return min(candidates, key=ops)


def _symbolic_shape(A: sp.Matrix) -> tuple[sp.Expr, ...] | None:
    """A null vector of the singular matrix A (one or two coordinates), first entry 1."""
    n = A.rows
    if n == 1:
        return (sp.S.One,)
    for r in range(n):
        a, b = _tidy_root(A[r, 0]), _tidy_root(A[r, 1])
        if b != 0:
            ratio = _tidy_root(-a / b)
            return (sp.S.One, ratio) if ops(ratio) <= SHAPE_BUDGET else None
        if a != 0:
            return (sp.S.Zero, sp.S.One)
    return None


def _is_mode(K: Any, M: Any, value: float | None, shape: Sequence[float]) -> bool:
    """Whether (K − ω² M) a ≈ 0 numerically for the shape a."""
    import numpy as np

    if value is None:
        return False
    a = np.array(shape, dtype=float)
    residual = (K - value * M) @ a
    size = (np.abs(K) + abs(value) * np.abs(M)) @ np.abs(a)
    return bool(np.all(np.abs(residual) <= 1e-8 * (size + 1e-300)))


def _shape_values(problem: _Problem, shape: Sequence[sp.Expr]) -> tuple[float, ...] | None:
    numbers = [problem.number(x) for x in shape]
    if any(v is None for v in numbers):
        return None
    return tuple(_round(v.real) + 0.0 for v in numbers)  # type: ignore[union-attr]


# -- presentation -------------------------------------------------------------------------------
def sections(a: Analysis, fmt: str) -> list[Any]:
    """The analysis as three :class:`render.Section` objects for output format ``fmt``
    (written by :mod:`lagrange_cli.modes_render`, laid out by the layout layer)."""
    from .modes_render import sections as _sections

    return _sections(a, fmt)
