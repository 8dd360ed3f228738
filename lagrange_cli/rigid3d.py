"""Rigid bodies in three dimensions: rotation matrices, angular velocity, inertia, kinetic energy.

Conventions (issue 8), the same as ``sympy.physics.mechanics``:

- A body's rotation matrix R maps body coordinates to fixed ones; its columns are the body axes
  written in the fixed frame. An Euler or Tait–Bryan ``sequence`` such as ``ZXZ`` with angles
  (α, β, γ) means successive *body-fixed* (intrinsic) rotations, so R = R_Z(α) R_X(β) R_Z(γ) —
  what ``B.orient_body_fixed(N, (α, β, γ), "ZXZ")`` gives as ``N.dcm(B)``.
- The angular velocity in the body frame comes from the skew matrix ω̃ = Rᵀ Ṙ (Ṙ by the chain
  rule, :meth:`~lagrange_cli.symbols.State.dt`): ω = (ω̃₃₂, ω̃₁₃, ω̃₂₁).
- The inertia tensor about the centre of mass, in body axes, is given by three principal moments
  or six components [Ixx, Iyy, Izz, Ixy, Iyz, Izx] that are the tensor's entries (Ixy = −Σ m x y),
  as in ``sympy.physics.mechanics.inertia``.
- T = ½ M v·v + ½ ωᵀ I ω. Moments that are equal are grouped before simplifying, so the
  symmetric top comes out as ½ I₁ (θ̇² + φ̇² sin²θ) + ½ I₃ (ψ̇ + φ̇ cos θ)² (Goldstein §5.7).
"""

from __future__ import annotations

import functools
import random
from typing import TYPE_CHECKING

import sympy as sp

from .simplification import tidy
from .symbols import State

if TYPE_CHECKING:
    from .model import Body, System

#: The six proper Euler sequences, then the six Tait–Bryan ones.
SEQUENCES: tuple[str, ...] = (
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
)  # fmt: skip

_AXIS = {"X": 0, "Y": 1, "Z": 2}


def axis_rotation(axis: str, angle: sp.Expr) -> sp.ImmutableMatrix:
    """The rotation by ``angle`` about the coordinate axis ``axis`` ("X", "Y" or "Z")."""
    i = _AXIS[axis.upper()]
    j, k = (i + 1) % 3, (i + 2) % 3
    c, s = sp.cos(angle), sp.sin(angle)
    m = sp.eye(3)
    m[j, j], m[j, k], m[k, j], m[k, k] = c, -s, s, c
    return sp.ImmutableMatrix(m)


def sequence_rotation(sequence: str, angles: tuple[sp.Expr, ...]) -> sp.ImmutableMatrix:
    """R of successive body-fixed rotations: R = R_a(α) R_b(β) R_c(γ) for sequence "abc"."""
    if sequence.upper() not in SEQUENCES or len(angles) != 3:
        raise ValueError(f"bad rotation sequence {sequence!r} with {len(angles)} angles")
    r = sp.eye(3)
    for axis, angle in zip(sequence.upper(), angles, strict=True):
        r = r * axis_rotation(axis, angle)
    return sp.ImmutableMatrix(r)


def inertia_matrix(components: tuple[sp.Expr, ...]) -> sp.ImmutableMatrix:
    """The inertia tensor from 3 principal moments or [Ixx, Iyy, Izz, Ixy, Iyz, Izx]."""
    if len(components) == 3:
        return sp.ImmutableMatrix(sp.diag(*components))
    if len(components) == 6:
        xx, yy, zz, xy, yz, zx = components
        return sp.ImmutableMatrix([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])
    raise ValueError(f"an inertia tensor has 3 or 6 components, not {len(components)}")


def rotation_problem(rotation: sp.Matrix, seed: int = 8) -> str | None:
    """Why ``rotation`` is not a rotation matrix, where that can be decided, else ``None``.

    RᵀR − 1 and det R − 1 are evaluated at a few random values of the symbols (positive ones
    kept positive). A point where the entries are not real numbers is skipped; if every point
    is skipped the question is left open.
    """
    symbols = sorted(rotation.free_symbols, key=lambda s: s.name)
    rng = random.Random(seed)
    points = 1 if not symbols else 4
    for _ in range(points):
        values = {
            s: sp.Float(rng.uniform(0.5, 2.0) if s.is_positive else rng.uniform(-2.0, 2.0), 30)
            for s in symbols
        }
        try:
            r = sp.Matrix(rotation).xreplace(values).evalf(30)
        except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - defensive
            continue
        if not all(x.is_real and x.is_finite for x in r):
            continue
        gram = r.T * r - sp.eye(3)
        if max(abs(x) for x in gram) > 1e-9:
            where = _point_text(values)
            return (
                "the orientation matrix is not orthogonal (RᵀR ≠ 1"
                + (f" at {where}" if where else "")
                + "): its columns must be the body axes, unit vectors at right angles"
            )
        if r.det() < 0:
            return (
                "the orientation matrix has determinant −1: a reflection, not a rotation"
                " (its columns must be right-handed body axes; swap two or negate one)"
            )
    return None


def _point_text(values: dict[sp.Symbol, sp.Float]) -> str:
    return ", ".join(f"{s.name}={float(v):.3g}" for s, v in values.items())


def rotation_matrix(body: Body) -> sp.ImmutableMatrix | None:
    """R(q, t) of a 3-D body (body axes as columns, in the fixed frame); None for other bodies."""
    return body.rotation


def rotation_matrices(system: System) -> dict[str, sp.ImmutableMatrix]:
    """The rotation matrix R(q, t) of every 3-D body, by body name (for drawing body axes)."""
    return {b.name: b.rotation for b in system.rigid_bodies if b.rotation is not None}


def angular_velocity(rotation: sp.Matrix, state: State) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """ω in body axes, from ω̃ = Rᵀ Ṙ (Ṙ by the chain rule), each component tidied."""
    return _angular_velocity(sp.ImmutableMatrix(rotation), state)


@functools.lru_cache(maxsize=256)
def _angular_velocity(
    rotation: sp.ImmutableMatrix, state: State
) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    rate = rotation.applyfunc(state.dt)
    w = rotation.T * rate  # skew-symmetric: ω̃ = [[0, −ω₃, ω₂], [ω₃, 0, −ω₁], [−ω₂, ω₁, 0]]
    return (tidy(w[2, 1]), tidy(w[0, 2]), tidy(w[1, 0]))


def rotational_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """½ ωᵀ I ω of a 3-D body (0 for a particle or a planar body), in textbook form."""
    if body.rotation is None or body.inertia_tensor is None:
        return sp.S.Zero
    return _rotational(body.rotation, body.inertia_tensor, state)


@functools.lru_cache(maxsize=256)
def _rotational(rotation: sp.ImmutableMatrix, inertia: sp.ImmutableMatrix, state: State) -> sp.Expr:
    w = _angular_velocity(rotation, state)
    # Equal moments are grouped: I₁(ω₁² + ω₂²) simplifies (θ̇² + φ̇² sin²θ for Euler angles),
    # while a lone axis keeps its square, (ψ̇ + φ̇ cos θ)², as textbooks write it.
    groups: dict[sp.Expr, list[int]] = {}
    for i in range(3):
        if inertia[i, i] != 0:
            groups.setdefault(inertia[i, i], []).append(i)
    total: sp.Expr = sp.S.Zero
    for moment, axes in groups.items():
        if len(axes) == 1:
            total += moment * w[axes[0]] ** 2 / 2
        else:
            total += moment * tidy(sp.Add(*[w[i] ** 2 for i in axes])) / 2
    for i, j in ((0, 1), (1, 2), (2, 0)):
        if inertia[i, j] != 0:
            total += inertia[i, j] * w[i] * w[j]
    return total


def rotational_energy(system: System) -> sp.Expr:
    """The rotational kinetic energy ½ ωᵀ I ω of all 3-D bodies of ``system``."""
    return sp.Add(*[rotational_kinetic_energy(b, system.state) for b in system.rigid_bodies])


def translational_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """½ m v·v of a body's centre of mass, tidied."""
    return tidy(body.mass * sp.Add(*[state.dt(x) ** 2 for x in body.position]) / 2)


def body_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """A body's whole kinetic energy: ½ m v·v, plus ½ I φ̇² (planar) or ½ ωᵀ I ω (3-D)."""
    total = translational_kinetic_energy(body, state)
    if body.inertia is not None and body.angle is not None:
        total += tidy(body.inertia * state.dt(body.angle) ** 2 / 2)
    return total + rotational_kinetic_energy(body, state)
