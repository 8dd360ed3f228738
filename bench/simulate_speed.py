"""Simulation speed: the right-hand side per call, integrations, whole ``lagrange simulate`` runs.

For the N-link chain (``bench.families.chain``) at each N, all in one run, CPU seconds:

1. **Right-hand side per call** (µs, median of the repeats) at one random state:
   ours compiled (:mod:`lagrange_cli.compiled`: the generated C through ctypes), ours NumPy
   (the generated Python, ``numpy.linalg.solve``), PyDy's Cython ``ODEFunctionGenerator``
   (``pydy.codegen.ode_function_generators.generate_ode_function(..., generator="cython")``,
   from the same M and F), and ``sympy.lambdify`` of M and F + ``numpy.linalg.solve``.
2. **Integration over T seconds** (DOP853, rtol 1e-11, atol 1e-12, dense output sampled every
   0.01 s, as ``lagrange simulate`` does): ours with the integrator in C, ours compiled through
   SciPy's ``solve_ivp``, ours NumPy, PyDy + ``solve_ivp``, lambdify + ``solve_ivp``.
3. **Whole processes** (CPU of the child and its children, the compiler included):
   ``lagrange derive``, ``lagrange simulate --backend numpy``, ``--backend c`` with an empty
   cache (compile included) and with the library cached.

Ratios are against ours compiled. PyDy is optional (``pip install '.[bench]'``); where it or its
Cython build is missing, its columns say why. The machine may be shared: the contenders run
side by side (interleaved) in each repetition and the median is shown.

Run: ``python -m bench.simulate_speed [--sizes 2 6 12 20] [--repeat 3] [--t-end 10]``.
"""

from __future__ import annotations

import argparse
import functools
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from bench.families import chain
from bench.rhs_speed import reference_rhs
from lagrange_cli import numeric
from lagrange_cli.mechanics import derive
from lagrange_cli.model import parse_system

ROOT = Path(__file__).resolve().parent.parent
RTOL, ATOL, DT = 1e-11, 1e-12, 0.01


def cpu_per_call(function: Callable[[], Any], repeat: int, budget: float = 0.2) -> float:
    """CPU µs per call: calls in batches of about ``budget`` s, the median of ``repeat`` batches."""
    number = 1
    while True:
        start = time.process_time()
        for _ in range(number):
            function()
        spent = time.process_time() - start
        if spent > budget / 4 or number > 1_000_000:
            break
        number *= 4
    number = max(1, int(number * budget / max(spent, 1e-9)))
    runs = []
    for _ in range(repeat):
        start = time.process_time()
        for _ in range(number):
            function()
        runs.append((time.process_time() - start) / number)
    return statistics.median(runs) * 1e6


def pydy_rhs(d: Any) -> tuple[Callable[[float, Any], Any] | None, str, float]:
    """PyDy's Cython right-hand side of M q̈ = F, or None and why not; and its build seconds."""
    try:
        import sympy as sp
        from pydy.codegen.ode_function_generators import generate_ode_function
    except ImportError as error:
        return None, f"pydy not installed ({error.name})", 0.0
    s = d.system.state
    constants = [p.symbol for p in d.system.parameters]
    values = np.array([p.value for p in d.system.parameters], dtype=float)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.process_time()
    try:
        with tempfile.TemporaryDirectory() as scratch:
            cwd = os.getcwd()
            os.chdir(scratch)  # PyDy writes its build files into the working directory
            try:
                f = generate_ode_function(
                    d.forcing,
                    list(s.q),
                    list(s.qd),
                    constants,
                    mass_matrix=d.mass_matrix,
                    coordinate_derivatives=sp.Matrix(list(s.qd)),
                    generator="cython",
                )
            finally:
                os.chdir(cwd)
    except Exception as error:  # a failed Cython build: report it, go on
        return None, f"Cython build failed: {type(error).__name__}: {error}"[:120], 0.0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    build = time.process_time() - start
    build += (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)

    def rhs(t: float, y: Any) -> Any:
        return f(y, t, values)

    return rhs, "", build


def copying(rhs: Callable[[float, Any], Any]) -> Callable[[float, Any], Any]:
    """``rhs`` returning a fresh array: PyDy's Cython function returns one buffer at every call,
    which SciPy's integrators (they keep the previous derivative) must not see overwritten."""

    def fresh(t: float, y: Any) -> Any:
        return np.array(rhs(t, y))

    return fresh


def integrate(rhs: Callable[[float, Any], Any], y0: Any, t_end: float) -> tuple[Any, int]:
    from scipy.integrate import solve_ivp

    grid = np.linspace(0.0, t_end, round(t_end / DT) + 1)
    solution = solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=RTOL, atol=ATOL,
                         dense_output=True)  # fmt: skip
    return solution.sol(grid).T, int(solution.nfev)


def child_cpu(args: list[str], env: dict[str, str]) -> float:
    """CPU seconds of ``python -m lagrange_cli ARGS`` and of its children (the C compiler)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-m", "lagrange_cli", *args], cwd=ROOT, env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _fmt_us(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


def _fmt_s(value: float | None) -> str:
    return "–" if value is None else f"{value:.3f}"


def _ratio(value: float | None, ours: float) -> str:
    return "–" if value is None else f"{value / ours:.1f}x"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[2, 6, 12, 20])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--t-end", type=float, default=10.0)
    parser.add_argument("--skip-processes", action="store_true")
    args = parser.parse_args(argv)
    per_call: list[str] = []
    runs: list[str] = []
    processes: list[str] = []
    notes: list[str] = []
    scratch = Path(tempfile.mkdtemp(prefix="lagrange-bench-"))
    import scipy.integrate  # noqa: F401  (imported before any timing)

    cache = scratch / "cache"
    for n in args.sizes:
        text = chain(n)
        path = scratch / f"chain_{n}.yaml"
        path.write_text(text)
        system = parse_system(text, path.name)
        d = derive(system)  # the mass-matrix form from N = 4 on, explicit below
        never = d if d.accelerations is None else derive(system, solve="never")
        values = system.parameter_values()
        os.environ["LAGRANGE_CACHE_DIR"] = str(cache)
        ours = numeric.build_model(d, values, backend="c")
        slow = numeric.build_model(d, values, backend="numpy")
        reference = reference_rhs(never)
        pydy, why, pydy_build = pydy_rhs(never)
        if pydy is None:
            notes.append(f"chain {n}: PyDy: {why}")
        else:
            notes.append(f"chain {n}: PyDy's Cython build took {pydy_build:.1f} s CPU")
        y = np.random.default_rng(0).uniform(-1, 1, 2 * n)
        expected = np.asarray(slow.rhs(0.0, y))
        for label, f in (("compiled", ours.rhs), ("pydy", pydy), ("lambdify", reference)):
            if f is not None:
                error = np.linalg.norm(np.asarray(f(0.0, y)) - expected)
                if error > 1e-9 * np.linalg.norm(expected):
                    notes.append(f"chain {n}: {label} differs from ours NumPy by {error:.1e}")
        contenders: dict[str, Callable[[float, Any], Any] | None] = {
            "c": ours.rhs, "numpy": slow.rhs, "pydy": pydy, "lambdify": reference,
        }  # fmt: skip
        timings = {k: cpu_per_call(functools.partial(f, 0.0, y), args.repeat) if f else None
                   for k, f in contenders.items()}  # fmt: skip
        c = timings["c"] or 1.0
        per_call.append(
            f"| chain {n:<2} | {_fmt_us(timings['c'])} | {_fmt_us(timings['numpy'])} | "
            f"{_fmt_us(timings['pydy'])} | {_fmt_us(timings['lambdify'])} | "
            f"{_ratio(timings['numpy'], c)} | {_ratio(timings['pydy'], c)} | "
            f"{_ratio(timings['lambdify'], c)} |"
        )
        # whole integrations, side by side in each repetition
        y0 = np.asarray(numeric.resolve_initial(system), dtype=float)
        grid = np.linspace(0.0, args.t_end, round(args.t_end / DT) + 1)
        jobs: dict[str, Callable[[], Any]] = {
            "c-integrator": functools.partial(ours.library.integrate, y0, grid, RTOL, ATOL),
            "c+solve_ivp": functools.partial(integrate, ours.rhs, y0, args.t_end),
            "numpy": functools.partial(integrate, slow.rhs, y0, args.t_end),
        }
        if pydy is not None:
            jobs["pydy"] = functools.partial(integrate, copying(pydy), y0, args.t_end)
        jobs["lambdify"] = functools.partial(integrate, reference, y0, args.t_end)
        spent: dict[str, list[float]] = {k: [] for k in jobs}
        for _ in range(args.repeat):
            for k, job in jobs.items():
                start = time.process_time()
                job()
                spent[k].append(time.process_time() - start)
        med = {k: statistics.median(v) for k, v in spent.items()}
        base = med["c-integrator"]
        runs.append(
            f"| chain {n:<2} | {_fmt_s(med['c-integrator'])} | {_fmt_s(med['c+solve_ivp'])} | "
            f"{_fmt_s(med['numpy'])} | {_fmt_s(med.get('pydy'))} | {_fmt_s(med['lambdify'])} | "
            f"{_ratio(med['numpy'], base)} | {_ratio(med.get('pydy'), base)} | "
            f"{_ratio(med['lambdify'], base)} |"
        )
        if args.skip_processes:
            continue
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        simulate = ["simulate", str(path), "--t-end", f"{args.t_end:g}", "-o", os.devnull]
        cpu: dict[str, list[float]] = {"derive": [], "numpy": [], "c first": [], "c cached": []}
        for r in range(args.repeat):
            fresh = {**env, "LAGRANGE_CACHE_DIR": str(scratch / f"fresh_{n}_{r}")}
            cpu["derive"].append(child_cpu(["derive", str(path)], env))
            cpu["numpy"].append(child_cpu([*simulate, "--backend", "numpy"], env))
            cpu["c first"].append(child_cpu([*simulate, "--backend", "c"], fresh))
            cpu["c cached"].append(child_cpu([*simulate, "--backend", "c"], fresh))
        m = {k: statistics.median(v) for k, v in cpu.items()}
        processes.append(
            f"| chain {n:<2} | {m['derive']:.2f} s | {m['numpy']:.2f} s | {m['c first']:.2f} s |"
            f" {m['c cached']:.2f} s | {m['numpy'] / m['c cached']:.1f}x |"
            f" {m['c cached'] / m['derive']:.2f} |"
        )
    print(f"Right-hand side, CPU µs per call (median of {args.repeat})\n")
    print("| system | ours compiled | ours NumPy | PyDy Cython | lambdify | NumPy / compiled |"
          " PyDy / compiled | lambdify / compiled |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(per_call))
    print(f"\nIntegration over {args.t_end:g} s, CPU seconds (median of {args.repeat})\n")
    print("| system | ours, C integrator | ours compiled + solve_ivp | ours NumPy + solve_ivp |"
          " PyDy + solve_ivp | lambdify + solve_ivp | NumPy / C | PyDy / C |"
          " lambdify / C |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(runs))
    if processes:
        print(f"\nWhole processes, CPU seconds (median of {args.repeat})\n")
        print("| system | `derive` | `simulate` NumPy | `simulate` C, compiling | `simulate` C,"
              " cached | NumPy / C cached | C cached / derive |")  # fmt: skip
        print("|---|---|---|---|---|---|---|")
        print("\n".join(processes))
    print()
    for note in notes:
        print(note)


if __name__ == "__main__":
    main()
