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


def conserves_energy(derivation: Derivation) -> bool:
    """True when T + U is a constant of the motion: no dissipation, forces or explicit time."""
    system = derivation.system
    time = system.state.time
    if system.dissipation != 0 or any(f != 0 for f in system.forces):
        return False
    if time in derivation.lagrangian.free_symbols:
        return False
    return not any(time in c.free_symbols for c in system.constraints)


def needed_parameters(derivation: Derivation) -> set[str]:
    """Names of the parameters that the motion, energy, constraints or positions depend on."""
    system = derivation.system
    exprs: list[Any] = [derivation.kinetic, derivation.potential, *system.constraints]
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
    (N, dim) array per body.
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

    @property
    def n(self) -> int:
        return len(self.names) // 2


def build_model(derivation: Derivation, parameters: dict[str, float]) -> Model:
    """Fast numerical functions of ``derivation`` at the parameter values ``parameters``."""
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
    constraint_fn = _vectorized(list(system.constraints), args, values)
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
        conserves_energy=conserves_energy(derivation),
        source=source,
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
