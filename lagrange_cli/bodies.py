"""A body of a system: a point mass, a planar rigid body or a 3-D one, as SymPy expressions.

Its own module so that the modules computing with bodies (:mod:`lagrange_cli.rigid3d`) need
not import the model that builds them: the import graph stays one-way.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Body:
    """A point mass (``inertia`` is None), a planar rigid body, or a 3-D one (``rotation``)."""

    name: str
    mass: sp.Expr
    position: tuple[sp.Expr, ...]
    inertia: sp.Expr | None = None
    angle: sp.Expr | None = None
    rotation: sp.ImmutableMatrix | None = None  # 3-D: R(q, t), body axes as columns
    inertia_tensor: sp.ImmutableMatrix | None = None  # 3-D: about the centre, in body axes
    rotation_sequence: tuple[str, tuple[sp.Expr, ...]] | None = None  # 3-D: (ZXZ, angles)
