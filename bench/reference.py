"""The reference pipeline: ``sympy.physics.mechanics.LagrangesMethod`` from frames and particles.

Built independently of lagrange-cli (same physics as :mod:`bench.families`, same symbol names and
positive parameters), then ``mass_matrix``/``forcing``, ``rhs()`` and ``simplify(rhs())``.
Run as a child process (``python -m bench.reference FAMILY N [--simplify]``); it prints one JSON
object a line as each phase ends, so the parent can time out a phase that does not finish.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any


def _emit(**record: Any) -> None:
    print(json.dumps(record), flush=True)


class _Clock:
    """CPU and wall seconds since construction."""

    def __init__(self) -> None:
        self.cpu = time.process_time()
        self.wall = time.perf_counter()

    def record(self) -> dict[str, float]:
        return {"cpu": time.process_time() - self.cpu, "wall": time.perf_counter() - self.wall}


def build(family: str, n: int) -> tuple[Any, list[Any], dict[Any, Any]]:
    """The Lagrangian, coordinates (dynamicsymbols) and a map to plain symbols for counting."""
    import sympy as sp
    from sympy.physics.mechanics import (
        Lagrangian,
        Particle,
        Point,
        ReferenceFrame,
        dynamicsymbols,
    )

    def positive(name: str) -> Any:
        return sp.Symbol(name, positive=True)

    frame = ReferenceFrame("N")
    origin = Point("O")
    origin.set_vel(frame, 0)
    particles = []
    if family == "springs":
        q = list(dynamicsymbols(f"x_1:{n + 1}"))
        a = positive("a")
        stretches = [q[0] - a] + [q[i] - q[i - 1] - a for i in range(1, n)] + [n * a - q[-1]]
        for i in range(n):
            point = origin.locatenew(f"P{i}", q[i] * frame.x)
            point.set_vel(frame, q[i].diff(dynamicsymbols._t) * frame.x)
            particle = Particle(f"mass{i}", point, positive(f"m_{i + 1}"))
            energy = positive(f"k_{i + 1}") * stretches[i] ** 2 / 2
            if i == n - 1:
                energy += positive(f"k_{n + 1}") * stretches[n] ** 2 / 2
            particle.potential_energy = energy
            particles.append(particle)
    elif family in ("chain", "cart"):
        g = positive("g")
        angles = list(dynamicsymbols(f"theta_1:{n + 1}"))
        previous = origin
        q = angles
        if family == "cart":
            x = dynamicsymbols("x")
            q = [x, *angles]
            previous = origin.locatenew("C", x * frame.x)
            previous.set_vel(frame, x.diff(dynamicsymbols._t) * frame.x)
            cart = Particle("cart", previous, positive("M"))
            cart.potential_energy = 0
            particles.append(cart)
        for i in range(n):
            link = frame.orientnew(f"A{i}", "Axis", [angles[i], frame.z])
            point = previous.locatenew(f"P{i}", -positive(f"l_{i + 1}") * link.y)
            point.v2pt_theory(previous, frame, link)
            mass = positive(f"m_{i + 1}")
            particle = Particle(f"bob{i}", point, mass)
            particle.potential_energy = mass * g * point.pos_from(origin).dot(frame.y)
            particles.append(particle)
            previous = point
    else:
        raise SystemExit(f"unknown family {family!r}")
    lagrangian = Lagrangian(frame, *particles)
    t = dynamicsymbols._t
    plain: dict[Any, Any] = {}
    for c in q:
        name = c.func.__name__
        plain[c.diff(t)] = sp.Symbol(f"{name}_dot", real=True)
        plain[c] = sp.Symbol(name, real=True)
    return lagrangian, q, plain


def main(argv: list[str] | None = None) -> int:
    """Run the reference phases for one family and size, printing a JSON line per phase."""
    parser = argparse.ArgumentParser()
    parser.add_argument("family")
    parser.add_argument("n", type=int)
    parser.add_argument("--simplify", action="store_true", help="also time simplify(rhs())")
    parser.add_argument("--count-rhs", action="store_true", help="count operations of rhs()")
    args = parser.parse_args(argv)

    import sympy as sp
    from sympy.physics.mechanics import LagrangesMethod

    n = args.n
    clock = _Clock()
    lagrangian, q, plain = build(args.family, n)
    method = LagrangesMethod(lagrangian, q)
    method.form_lagranges_equations()
    mass_matrix = method.mass_matrix
    forcing = method.forcing
    _emit(phase="form", **clock.record())
    _emit(
        phase="form_ops",
        ops=int(sp.count_ops(mass_matrix.xreplace(plain)))
        + int(sp.count_ops(forcing.xreplace(plain))),
    )

    clock = _Clock()
    rhs = method.rhs()
    _emit(phase="rhs", **clock.record())
    dof = len(q)
    accelerations = rhs[dof:, :]
    if args.count_rhs:
        _emit(phase="rhs_ops", ops=int(sp.count_ops(accelerations.xreplace(plain))))
    if args.simplify:
        clock = _Clock()
        simplified = sp.simplify(rhs)
        _emit(phase="simplify", **clock.record())
        _emit(phase="simplify_ops", ops=int(sp.count_ops(simplified[dof:, :].xreplace(plain))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
