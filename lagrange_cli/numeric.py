"""Numbers for a derivation: parameter and initial values, and fast numerical functions.

:func:`resolve_parameters` and :func:`resolve_initial` merge the file's values with command-line
overrides (``k=50``, read with the safe expression parser: numbers and the constants ``pi``, ``E``
only) and name every value that is missing. :func:`build_model` turns a
:class:`~lagrange_cli.mechanics.Derivation` into a :class:`Model`: the right-hand side
``f(t, y)`` of the first-order system y = (q, q̇), generated as Python with common
subexpressions eliminated (:mod:`lagrange_cli.codegen`), either from the explicit accelerations
or, for large systems, by solving M q̈ = F (or the augmented system with constraints)
numerically at each call; plus vectorized energy, constraint and body-position functions for
the whole trajectory. NumPy and SymPy are imported inside the functions.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from .errors import Diagnostic, InputError, Location
from .expressions import parse_expression, suggest
from .symbols import velocity_name

if TYPE_CHECKING:
    from .mechanics import Derivation
    from .model import System


def parse_assignments(items: Sequence[str], option: str) -> list[tuple[str, float, Location]]:
    """``NAME=VALUE`` items of a command-line option; VALUE is a constant expression."""
    out = []
    for item in items:
        where = Location(f"{option} {item}")
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise InputError(where, f"expected NAME=VALUE after {option}, e.g. {option} k=50")
        expr = parse_expression(text, {}, _constant_location(where))
        try:
            value = float(expr)
        except (TypeError, ValueError):
            raise InputError(where, f"value of '{name}' must be a real number") from None
        if not math.isfinite(value):
            raise InputError(where, f"value of '{name}' must be finite")
        out.append((name, value, where))
    return out


def _constant_location(where: Location) -> Callable[[int], Location]:
    return lambda offset: where


def _file_location(system: System) -> Location:
    return Location(system.source.name if system.source is not None else "<string>")


def resolve_parameters(
    system: System, overrides: Sequence[str] = (), needed: set[str] | None = None
) -> dict[str, float]:
    """The file's parameter values with ``--set`` overrides; every needed one must have one."""
    values = system.parameter_values()
    by_name = {p.name: p for p in system.parameters}
    problems: list[Diagnostic] = []
    for name, value, where in parse_assignments(overrides, "--set"):
        if name not in by_name:
            hint = suggest(name, sorted(by_name))
            problems.append(Diagnostic(where, f"'{name}' is not a parameter{hint}"))
            continue
        if by_name[name].symbol.is_positive and value <= 0:
            problems.append(
                Diagnostic(where, f"parameter '{name}' is positive, but the value is {value:g}")
            )
            continue
        values[name] = value
    wanted = [p.name for p in system.parameters if needed is None or p.name in needed]
    for name in wanted:
        if name not in values:
            problems.append(
                Diagnostic(
                    _file_location(system),
                    f"parameter '{name}' has no value: give it a 'value' in the file"
                    f" or use --set {name}=VALUE",
                )
            )
    if problems:
        raise InputError(problems)
    return values


def resolve_initial(system: System, overrides: Sequence[str] = ()) -> list[float]:
    """The initial state y0 = (q, q̇): the file's ``initial`` with ``--initial`` overrides.

    A missing coordinate is an error; a missing velocity is 0.
    """
    s = system.state
    allowed = [q.name for q in s.q] + [velocity_name(q.name) for q in s.q]
    values = dict(system.initial)
    problems: list[Diagnostic] = []
    for name, value, where in parse_assignments(overrides, "--initial"):
        if name not in allowed:
            hint = suggest(name, allowed)
            problems.append(Diagnostic(where, f"'{name}' is not a coordinate or velocity{hint}"))
            continue
        values[name] = value
    for q in s.q:
        if q.name not in values:
            problems.append(
                Diagnostic(
                    _file_location(system),
                    f"initial value of coordinate '{q.name}' is missing: give it under"
                    f" 'initial' in the file or use --initial {q.name}=VALUE",
                )
            )
    if problems:
        raise InputError(problems)
    return [values.get(name, 0.0) for name in allowed]


#: Initial velocities within this of every velocity constraint (|a·q̇ + b| relative to
#: 1 + max |q̇|) are on them; up to :data:`PROJECTION_TOLERANCE` off (rounded values) they are
#: projected onto them, with a warning; further off they are refused.
VELOCITY_TOLERANCE = 1e-9
PROJECTION_TOLERANCE = 1e-6


def check_initial_velocities(
    derivation: Derivation, parameters: dict[str, float], y0: Sequence[float]
) -> tuple[list[float], str]:
    """``y0`` with its velocities on the velocity constraints, and a note when they were moved.

    The equations keep a·q̇ + b constant along the motion (ġ = 0 is what they enforce), so a
    start with g ≠ 0 would be a different, wrong motion: a violation beyond rounding is refused,
    naming the constraint. A small one is removed by the smallest change of the velocities in
    the kinetic-energy metric, Δq̇ = −M⁻¹aᵀ (a M⁻¹ aᵀ)⁻¹ g (the velocity jump an impulsive
    constraint force would give).
    """
    import numpy as np
    import sympy as sp

    from .render import text_expr

    system = derivation.system
    s = system.state
    out = [float(v) for v in y0]
    if not derivation.velocity_constraints:
        return out, ""
    values: dict[Any, Any] = {p.symbol: sp.Float(parameters[p.name]) for p in system.parameters
                              if p.name in parameters}  # fmt: skip
    values.update(zip((*s.q, *s.qd), (sp.Float(v) for v in y0), strict=True))
    values[s.time] = sp.S.Zero
    scale = 1.0 + max((abs(v) for v in out[s.n :]), default=0.0)
    places = system.velocity_constraint_locations

    def evaluate(e: Any) -> complex:
        return complex(sp.sympify(sp.sympify(e).xreplace(values)).evalf())

    g = [evaluate(e) for e in derivation.velocity_constraints]

    def refuse(k: int) -> InputError:
        value = g[k]
        shown = f"{value.real:.6g}" if value.imag == 0 else f"{value:.6g}"
        return InputError(
            places[k] if k < len(places) else _file_location(system),
            f"the initial velocities violate velocity constraint {k + 1},"
            f" {text_expr(derivation.velocity_constraints[k])} = 0: it is {shown} at t = 0"
            " (choose initial velocities that satisfy every velocity constraint; a missing"
            " velocity is 0)",
        )

    for k, value in enumerate(g):
        if not abs(value) <= PROJECTION_TOLERANCE * scale:  # a NaN is refused too
            raise refuse(k)
    if all(abs(value) <= VELOCITY_TOLERANCE * scale for value in g):
        return out, ""
    m = len(system.constraints)
    n = s.n
    try:
        M = np.array([[evaluate(x).real for x in row] for row in derivation.mass_matrix.tolist()])
        A = np.array(
            [[evaluate(derivation.constraint_jacobian[m + k, i]).real for i in range(n)]
             for k in range(len(g))]
        )  # fmt: skip
        W = np.linalg.solve(M, A.T)  # M⁻¹ aᵀ
        change = -W @ np.linalg.solve(A @ W, np.array([v.real for v in g]))
    except np.linalg.LinAlgError:
        raise refuse(max(range(len(g)), key=lambda k: abs(g[k]))) from None
    for i in range(n):
        out[n + i] += float(change[i])
    moved = [s.qd[i].name for i in range(n) if abs(change[i]) > 0]
    worst = max(abs(v) for v in g)
    note = (
        f"the initial velocities were off the velocity constraints by up to {worst:.2g}"
        f" (rounded values?): projected onto them, changing {', '.join(moved)} by at most"
        f" {float(np.max(np.abs(change))):.2g}"
    )
    return out, note


def conserves_energy(derivation: Derivation) -> bool:
    """True when T + U is a constant of the motion: when it is the conserved energy function h.

    Not where h is conserved but differs from T + U (a velocity-dependent potential, a rotating
    frame): there the drift of h, not of T + U, measures the integration.
    """
    return any(c.kind == "energy" and c.equals_total_energy for c in conserved_of(derivation))


def conserved_of(derivation: Derivation) -> tuple[Any, ...]:
    """The conserved quantities of ``derivation`` (:func:`.conserved.conserved_quantities`)."""
    from .conserved import conserved_quantities

    return conserved_quantities(derivation).quantities


def needed_parameters(derivation: Derivation) -> set[str]:
    """Names of the parameters that the motion, energy, constraints or positions depend on."""
    system = derivation.system
    exprs: list[Any] = [derivation.kinetic, derivation.potential, *system.constraints]
    exprs += list(derivation.velocity_constraints)
    if derivation.accelerations is not None:
        exprs += list(derivation.accelerations.values())
    else:
        exprs += [*derivation.mass_matrix, *derivation.forcing]
        exprs += [*derivation.constraint_jacobian, *derivation.constraint_bias]
    for body in system.bodies:
        exprs += list(body.position)
    free: set[Any] = set()
    for e in exprs:
        free |= e.free_symbols
    return {p.name for p in system.parameters if p.symbol in free}


@dataclass(frozen=True)
class Model:
    """Numerical functions of one system at fixed parameter values.

    ``rhs(t, y)`` → dy/dt (a list); the others take an array of times (N,) and of states
    (N, 2n) and return arrays: ``energy`` (N,), ``constraints`` (m, N), ``positions`` one
    (N, dim) array per body, ``velocity_constraints`` (k, N) the values of a·q̇ + b.
    """

    derivation: Derivation
    parameters: dict[str, float]
    names: tuple[str, ...]
    mode: str
    rhs: Callable[[float, Any], list[float]]
    energy: Callable[[Any, Any], Any]
    constraints: Callable[[Any, Any], Any]
    positions: Callable[[Any, Any], list[Any]]
    conserves_energy: bool
    source: str
    #: names of the conserved quantities (``h``, ``p_phi``), and ``conserved(t, Y)`` → their
    #: values along a trajectory, an array (len(conserved_names), N)
    conserved_names: tuple[str, ...] = ()
    conserved: Callable[[Any, Any], Any] | None = None
    #: where h is conserved: whether h = T + U (None: not decided, large expressions)
    h_is_total_energy: bool | None = None
    velocity_constraints: Callable[[Any, Any], Any] | None = None
    #: "numpy" or "c"; ``library`` is the loaded :class:`~lagrange_cli.compiled.Library` for "c"
    backend: str = "numpy"
    library: Any = None
    #: what the caller should tell the user (why the compiled backend is not used)
    notes: tuple[str, ...] = ()

    @property
    def n(self) -> int:
        return len(self.names) // 2


def build_model(
    derivation: Derivation, parameters: dict[str, float], backend: str = "numpy"
) -> Model:
    """Fast numerical functions of ``derivation`` at the parameter values ``parameters``.

    ``backend`` "c" compiles the generated C (:mod:`lagrange_cli.compiled`; an error where
    there is no C compiler), "auto" does so where a compiler is found and otherwise notes why
    not and uses "numpy", the generated Python.
    """
    notes: tuple[str, ...] = ()
    if backend in ("auto", "c"):
        from .compiled import Unavailable

        try:
            return _compiled_model(derivation, parameters)
        except Unavailable as error:
            if backend == "c":
                raise InputError(Location("--backend c"), str(error)) from None
            notes = (f"{error}: simulating with NumPy (--backend numpy to choose it)",)
    elif backend != "numpy":
        raise ValueError(f"unknown backend {backend!r}")
    from .codegen import build_program, emit_python

    system = derivation.system
    program = build_program(derivation, "python")
    source = emit_python(program, baked=parameters)
    namespace: dict[str, Any] = {"__name__": f"lagrange_generated_{program.name}"}
    exec(compile(source, f"<lagrange rhs of {system.name}>", "exec"), namespace)  # our own code
    generated = namespace["rhs"]

    def rhs(t: float, y: Any) -> list[float]:
        result: list[float] = generated(t, y.tolist() if hasattr(y, "tolist") else y)
        return result

    s = system.state
    args = (s.time, *s.q, *s.qd)
    values = {p.symbol: parameters[p.name] for p in system.parameters if p.name in parameters}
    energy_fn = _vectorized([derivation.kinetic + derivation.potential], args, values)
    quantities = conserved_of(derivation)
    conserved_fn = _vectorized([c.expression for c in quantities], args, values)
    constraint_fn = _vectorized(list(system.constraints), args, values)
    velocity_fn = _vectorized(list(derivation.velocity_constraints), args, values)
    bodies = system.bodies
    position_fns = [_vectorized(list(b.position), args, values) for b in bodies]

    def energy(t: Any, Y: Any) -> Any:
        return energy_fn(t, Y)[0]

    def positions(t: Any, Y: Any) -> list[Any]:
        import numpy as np

        return [np.stack(f(t, Y), axis=-1) for f in position_fns]

    return Model(
        derivation=derivation,
        parameters=dict(parameters),
        names=tuple(q.name for q in (*s.q, *s.qd)),
        mode=program.mode,
        rhs=rhs,
        energy=energy,
        constraints=constraint_fn,
        positions=positions,
        conserves_energy=any(c.kind == "energy" and c.equals_total_energy for c in quantities),
        source=source,
        notes=notes,
        conserved_names=tuple(c.name for c in quantities),
        conserved=conserved_fn,
        h_is_total_energy=next(
            (c.equals_total_energy for c in quantities if c.kind == "energy"), None
        ),
        velocity_constraints=velocity_fn,
    )


def _compiled_model(derivation: Derivation, parameters: dict[str, float]) -> Model:
    """The model of the compiled backend: right-hand side, energy and constraints in C."""
    from .compiled import load

    library = load(derivation, parameters)
    system = derivation.system
    s = system.state
    args = (s.time, *s.q, *s.qd)
    values = {p.symbol: parameters[p.name] for p in system.parameters if p.name in parameters}
    position_fns: list[Callable[[Any, Any], Any]] = []
    quantities = conserved_of(derivation)

    def positions(t: Any, Y: Any) -> list[Any]:
        import numpy as np

        if not position_fns:  # only plots need them: built on first use
            position_fns.extend(_vectorized(list(b.position), args, values) for b in system.bodies)
        return [np.stack(f(t, Y), axis=-1) for f in position_fns]

    return Model(
        derivation=derivation,
        parameters=dict(parameters),
        names=tuple(q.name for q in (*s.q, *s.qd)),
        mode="explicit" if derivation.accelerations is not None else "solve",
        rhs=library.rhs,
        energy=library.energy,
        constraints=library.constraints,
        positions=positions,
        conserves_energy=any(c.kind == "energy" and c.equals_total_energy for c in quantities),
        source=library.path.with_suffix(".c").read_text(encoding="utf-8")
        if library.path.with_suffix(".c").exists()
        else "",
        backend="c",
        library=library,
        conserved_names=tuple(c.name for c in quantities),
        conserved=library.conserved,
        h_is_total_energy=next(
            (c.equals_total_energy for c in quantities if c.kind == "energy"), None
        ),
        velocity_constraints=library.velocity_constraints,
    )


def _vectorized(
    exprs: list[Any], args: tuple[Any, ...], values: dict[Any, float]
) -> Callable[[Any, Any], Any]:
    """f(t, Y) → array (len(exprs), N) of ``exprs`` along a trajectory (N times, N × 2n states)."""
    import numpy as np
    import sympy as sp

    if not exprs:
        return lambda t, Y: np.zeros((0, len(np.atleast_1d(t))))
    substituted = [sp.sympify(e).xreplace(values) for e in exprs]
    from . import limits

    # common subexpressions within the size budget (sympy.cse is superlinear)
    function = sp.lambdify(args, substituted, modules="numpy", cse=limits.cse_allowed(substituted))

    def evaluate(t: Any, Y: Any) -> Any:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        Y = np.atleast_2d(np.asarray(Y, dtype=float))
        raw = function(t, *Y.T)
        return np.stack([np.broadcast_to(np.asarray(r, dtype=float), t.shape) for r in raw])

    return evaluate
