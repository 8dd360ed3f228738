"""Degenerate systems, named: coordinates without inertia, and what spans a singular M.

A coordinate q_i has inertia when T depends on q̇_i. With T = Σ ½ m |v|² + ½ I φ̇² + … and
v = Σ_j ∂x/∂q_j q̇_j + ∂x/∂t, the coefficient of q̇_i² is Σ ½ m |∂x/∂q_i|² + … ≥ 0, so T depends
on q̇_i exactly when some body's position or angle (or rotation) depends on q_i, or the
``kinetic`` term holds q̇_i. This is read off the expressions' symbols, without deriving: it runs
in ``lagrange check`` and ``lagrange derive`` alike. Without inertia, q_i has no second-order
equation and the mass matrix is singular; :func:`null_coordinates` names the coordinates that
span its null space, for the derivation's note.
"""

from __future__ import annotations

import random
from typing import TYPE_CHECKING, Any

from .errors import Diagnostic, InputError, Location

if TYPE_CHECKING:
    import sympy as sp

    from .model import System


def coordinate_warnings(system: System) -> list[Diagnostic]:
    """A warning at each coordinate that has no inertia, or that appears nowhere."""
    from .schema import validate

    s = system.state
    with_inertia: set[Any] = set(system.kinetic.free_symbols)
    for body in system.bodies:
        parts = [*body.position, *(x for x in (body.angle,) if x is not None)]
        if body.rotation is not None:
            parts += list(body.rotation)
        for part in parts:
            with_inertia |= part.free_symbols
    used: set[Any] = set(with_inertia)
    for expr in (system.potential, system.dissipation, *system.forces, *system.constraints):
        used |= expr.free_symbols
    constrained: set[Any] = set()
    for c in system.constraints:
        constrained |= c.free_symbols
    problems = []
    for q, v in zip(s.q, s.qd, strict=True):
        if q in with_inertia or v in with_inertia or q in constrained:
            continue
        if q in used or v in used:
            problems.append(
                (q.name, f"coordinate {q.name} has no inertia: T does not depend on {v.name}")
            )
        else:
            problems.append(
                (
                    q.name,
                    f"coordinate {q.name} appears nowhere: neither T, U nor a force depends on"
                    f" {q.name} or {v.name} (remove it)",
                )
            )
    if not problems or system.source is None:
        return [Diagnostic(Location(system.name), m, "warning") for _, m in problems]
    try:
        spec = validate(system.source, system.name)
    except InputError:
        spec = None
    where: dict[str, Location] = {}
    if spec is not None:
        for text in spec.coordinates:
            offset = getattr(text, "offset", 0)
            node = text.node
            where[text.value] = (
                system.source.location_in(node, offset) if offset else system.source.location(node)
            )
    fallback = Location(system.source.name)
    return [Diagnostic(where.get(name, fallback), m, "warning") for name, m in problems]


def null_coordinates(
    matrix: sp.Matrix, coordinates: tuple[sp.Symbol, ...], seed: int = 1
) -> list[str] | None:
    """The coordinates on which the null space of the (singular) ``matrix`` has weight.

    The first ``len(coordinates)`` rows and columns belong to the coordinates (further ones,
    of an augmented matrix, to multipliers). Read at a random point, where a structural null
    space shows: None when the matrix is not singular there or cannot be evaluated.
    """
    import numpy as np
    import sympy as sp

    rng = random.Random(seed)
    free = sorted(matrix.free_symbols, key=str)
    point = {x: sp.Float(rng.uniform(0.4, 1.3)) for x in free}
    try:
        values = np.array(matrix.xreplace(point).evalf(15), dtype=float)
    except (TypeError, ValueError):
        return None
    if values.size == 0 or not np.all(np.isfinite(values)):
        return None
    _, sigma, vt = np.linalg.svd(values)
    scale = max(float(sigma[0]), 1e-300)
    null = vt[sigma < 1e-10 * scale]
    if len(null) == 0:
        return None
    n = len(coordinates)
    weight = np.max(np.abs(null[:, :n]), axis=0)
    return [q.name for q, w in zip(coordinates, weight, strict=True) if w > 1e-8]
