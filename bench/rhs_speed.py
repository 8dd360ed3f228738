"""Right-hand-side evaluations: ``lagrange simulate``'s model against ``sympy.lambdify``.

For N-link chains (``bench.families.chain``) derived to the mass-matrix form, time one call of

- ours: :func:`lagrange_cli.numeric.build_model`'s ``rhs(t, y)`` (CSE'd Python on floats,
  ``numpy.linalg.solve`` of M q̈ = F), and, where explicit accelerations exist, the same
  for them;
- the reference: ``sympy.lambdify`` of M and F (NumPy module) at the same parameter values,
  then ``numpy.linalg.solve``.

Run: ``python -m bench.rhs_speed [N ...]`` from the repository root (default N = 2 4 6).
Prints a table of microseconds per call (median of 7 repeats) and the ratio.
"""

from __future__ import annotations

import statistics
import sys
import timeit
from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp

from bench.families import chain
from lagrange_cli import numeric
from lagrange_cli.mechanics import derive
from lagrange_cli.model import parse_system


def reference_rhs(d: Any) -> Callable[[float, Any], Any]:
    """lambdify(M, F) + numpy.linalg.solve, the usual SymPy workflow."""
    s = d.system.state
    values = {p.symbol: p.value for p in d.system.parameters}
    args = (s.time, *s.q, *s.qd)
    M = sp.lambdify(args, d.mass_matrix.xreplace(values), modules="numpy")
    F = sp.lambdify(args, d.forcing.xreplace(values), modules="numpy")
    n = s.n

    def rhs(t: float, y: Any) -> Any:
        acc = np.linalg.solve(M(t, *y), F(t, *y)).ravel()
        return np.concatenate([y[n:], acc])

    return rhs


def per_call(function: Callable[[float, Any], Any], t: float, y: Any, number: int = 2000) -> float:
    runs = timeit.repeat(lambda: function(t, y), number=number, repeat=7)
    return statistics.median(runs) / number * 1e6


def main(sizes: list[int]) -> None:
    print(f"{'N':>3} {'form':>8} {'ours µs':>9} {'lambdify µs':>12} {'ratio':>7}  max |diff|")
    for n in sizes:
        system = parse_system(chain(n), f"chain_{n}.yaml")
        rng = np.random.default_rng(0)
        y = rng.uniform(-1, 1, 2 * n)
        never = derive(system, solve="never")
        reference = reference_rhs(never)
        forms = [("M q̈ = F", never)]
        if n <= 3:
            forms.append(("explicit", derive(system, solve="always")))
        for label, d in forms:
            model = numeric.build_model(d, system.parameter_values())
            ours = per_call(model.rhs, 0.0, y)
            theirs = per_call(reference, 0.0, y)
            diff = np.max(np.abs(np.asarray(model.rhs(0.0, y)) - reference(0.0, y)))
            print(f"{n:>3} {label:>8} {ours:9.1f} {theirs:12.1f} {theirs / ours:7.2f}  {diff:.1e}")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [2, 4, 6])
