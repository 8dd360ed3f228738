"""Rigid bodies in three dimensions: rotation matrices, angular velocity, inertia, kinetic energy.

Conventions, the same as ``sympy.physics.mechanics``:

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
from typing import Protocol

import sympy as sp

from .bodies import Body
from .simplification import tidy
from .symbols import State


class System(Protocol):
    """What this module reads of a :class:`lagrange_cli.model.System`."""

    @property
    def rigid_bodies(self) -> tuple[Body, ...]: ...

    @property
    def state(self) -> State: ...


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


Omega = tuple[sp.Expr, sp.Expr, sp.Expr]


def angular_velocity(rotation: sp.Matrix, state: State) -> Omega:
    """ω in body axes, from ω̃ = Rᵀ Ṙ (Ṙ by the chain rule), each component simplified."""
    return _angular_velocity(sp.ImmutableMatrix(rotation), state)


@functools.lru_cache(maxsize=256)
def _angular_velocity(rotation: sp.ImmutableMatrix, state: State) -> Omega:
    rate = rotation.applyfunc(state.dt)
    w = rotation.T * rate  # skew-symmetric: ω̃ = [[0, −ω₃, ω₂], [ω₃, 0, −ω₁], [−ω₂, ω₁, 0]]
    return (short(w[2, 1]), short(w[0, 2]), short(w[1, 0]))


def sequence_angular_velocity(sequence: str, angles: tuple[sp.Expr, ...], state: State) -> Omega:
    """ω in body axes of R = R_a(α) R_b(β) R_c(γ): Rᵀ Ṙ by the product rule, term by term.

    Rᵀ Ṙ = Σ_k (R_k+1 … R_3)ᵀ (R_kᵀ Ṙ_k) (R_k+1 … R_3), and R_kᵀ Ṙ_k is the skew matrix of
    e_k times the k-th angle's rate, so ω = R_cᵀ R_bᵀ e_a α̇ + R_cᵀ e_b β̇ + e_c γ̇, exactly
    (no sin² + cos² left to simplify): the textbook form, e.g. ω₃ = ψ̇ + φ̇ cos θ.
    """
    axes = sequence.upper()
    omega = sp.zeros(3, 1)
    after = sp.eye(3)  # R_k+1 … R_3, built from the last rotation back
    for k in (2, 1, 0):
        unit = sp.zeros(3, 1)
        unit[_AXIS[axes[k]]] = 1
        omega += after.T * unit * state.dt(angles[k])
        after = axis_rotation(axes[k], angles[k]) * after
    return (omega[0], omega[1], omega[2])


def body_angular_velocity(body: Body, state: State) -> Omega | None:
    """ω in body axes of a 3-D body (None for other bodies)."""
    if body.rotation_sequence is not None:
        return sequence_angular_velocity(*body.rotation_sequence, state)
    if body.rotation is not None:
        return angular_velocity(body.rotation, state)
    return None


def rotational_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """½ ωᵀ I ω of a 3-D body (0 for a particle or a planar body), in textbook form."""
    w = body_angular_velocity(body, state)
    if w is None or body.inertia_tensor is None:
        return sp.S.Zero
    return _rotational(w, body.inertia_tensor)


@functools.lru_cache(maxsize=256)
def _rotational(w: Omega, inertia: sp.ImmutableMatrix) -> sp.Expr:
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
            total += moment * short(sp.Add(*[w[i] ** 2 for i in axes])) / 2
    for i, j in ((0, 1), (1, 2), (2, 0)):
        if inertia[i, j] != 0:
            total += inertia[i, j] * w[i] * w[j]
    return total


def rotational_energy(system: System) -> sp.Expr:
    """The rotational kinetic energy ½ ωᵀ I ω of all 3-D bodies of ``system``."""
    return sp.Add(*[rotational_kinetic_energy(b, system.state) for b in system.rigid_bodies])


def translational_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """½ m v·v of a body's centre of mass, simplified."""
    return short(body.mass * sp.Add(*[state.dt(x) ** 2 for x in body.position]) / 2)


def body_kinetic_energy(body: Body, state: State) -> sp.Expr:
    """A body's whole kinetic energy: ½ m v·v, plus ½ I φ̇² (planar) or ½ ωᵀ I ω (3-D)."""
    total = translational_kinetic_energy(body, state)
    if body.inertia is not None and body.angle is not None:
        total += short(body.inertia * state.dt(body.angle) ** 2 / 2)
    return total + rotational_kinetic_energy(body, state)


# -- a small, predictable simplifier for the textbook forms ---------------------------------------
SHORT_BUDGET = 3_000  # operations; larger expressions are left to ``tidy`` alone


def short(expr: sp.Expr) -> sp.Expr:
    """The shorter of :func:`~lagrange_cli.simplification.tidy` and a Pythagorean form.

    The Pythagorean form expands, then uses sin² + cos² = 1 in whichever direction shortens,
    and pulls out constant factors: ``M l² (φ̇² sin²θ + θ̇²)/2`` rather than a double angle.
    """
    expr = sp.sympify(expr)
    if expr.is_number or expr.is_Symbol:
        return expr
    candidates = []
    if sp.count_ops(expr) <= SHORT_BUDGET:
        e = _pythagoras(sp.expand(expr, power_exp=False, power_base=False, log=False))
        candidates += [_constants_out(e), e]
    candidates.append(tidy(expr))
    return min(candidates, key=sp.count_ops)  # the first of the shortest


def _pythagoras(expr: sp.Expr) -> sp.Expr:
    best, size = expr, sp.count_ops(expr)
    for x in sorted({f.args[0] for f in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key):
        for old, new in ((sp.sin(x), 1 - sp.cos(x) ** 2), (sp.cos(x), 1 - sp.sin(x) ** 2)):
            powers = {p: new ** (p.exp // 2) * old ** (p.exp % 2)
                      for p in best.atoms(sp.Pow)
                      if p.base == old and p.exp.is_Integer and p.exp >= 2}  # fmt: skip
            if not powers:
                continue
            candidate = sp.expand(best.xreplace(powers), power_exp=False, power_base=False)
            n = sp.count_ops(candidate)
            if n < size:
                best, size = candidate, n
    return best


def _constants_out(expr: sp.Expr) -> sp.Expr:
    """``factor_terms``, keeping it only if what comes out is free of the (real) state."""
    factored = sp.factor_terms(expr)
    _, factors = factored.as_coeff_mul()
    outside = [f for f in factors if not f.is_Add]
    if any(not s.is_positive for f in outside for s in f.free_symbols):
        return expr
    return factored
