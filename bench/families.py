"""Scalable benchmark families, written as system files (format v1).

Each family is a function ``N -> YAML text`` of a system whose size grows with N:

- ``chain``: a planar N-link pendulum of point masses (the issue's main case);
- ``springs``: N masses on a line joined by springs between two walls;
- ``cart``: an N-link pendulum of point masses hanging from a cart on a rail.

The same physics is built independently for the reference pipeline in :mod:`bench.reference`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path


def _parameters(names: list[tuple[str, float]]) -> list[str]:
    return [f"  {name}: {value}" for name, value in names]


def chain(n: int) -> str:
    """Planar N-link pendulum of point masses m_i on massless rods l_i, angles from the vertical."""
    q = [f"theta_{i}" for i in range(1, n + 1)]
    params = [("g", 9.81)]
    for i in range(1, n + 1):
        params += [(f"m_{i}", 1.0), (f"l_{i}", 1.0)]
    lines = [
        f"name: chain_{n}",
        f"title: Planar {n}-link pendulum",
        f"coordinates: [{', '.join(q)}]",
        "parameters:",
        *_parameters(params),
        "definitions:",
    ]
    for i in range(1, n + 1):
        x = f"l_{i}*sin(theta_{i})"
        y = f"-l_{i}*cos(theta_{i})"
        if i > 1:
            x = f"x_{i - 1} + {x}"
            y = f"y_{i - 1} {y.replace('-', '- ', 1)}"
        lines += [f"  x_{i}: {x}", f"  y_{i}: {y}"]
    lines.append("particles:")
    for i in range(1, n + 1):
        lines.append(f"  bob_{i}: {{mass: m_{i}, position: [x_{i}, y_{i}]}}")
    lines.append("potential: " + " + ".join(f"m_{i}*g*y_{i}" for i in range(1, n + 1)))
    init = ", ".join([f"theta_{i}: {0.1 * i:.1f}" for i in range(1, n + 1)])
    lines.append(f"initial: {{{init}}}")
    return "\n".join(lines) + "\n"


def springs(n: int) -> str:
    """N masses m_i at positions x_i on a line; springs k_i (N + 1 of them) to two walls."""
    q = [f"x_{i}" for i in range(1, n + 1)]
    params = [(f"m_{i}", 1.0) for i in range(1, n + 1)]
    params += [(f"k_{i}", 10.0) for i in range(1, n + 2)]
    params += [("a", 1.0)]  # rest spacing; walls at 0 and (N + 1) a
    lines = [
        f"name: springs_{n}",
        f"title: Chain of {n} masses and {n + 1} springs",
        f"coordinates: [{', '.join(q)}]",
        "parameters:",
        *_parameters(params),
        "particles:",
    ]
    for i in range(1, n + 1):
        lines.append(f"  mass_{i}: {{mass: m_{i}, position: [x_{i}]}}")
    terms = []
    for i in range(1, n + 2):
        if i == 1:
            stretch = "x_1 - a"
        elif i == n + 1:
            stretch = f"{n}*a - x_{n}"
        else:
            stretch = f"x_{i} - x_{i - 1} - a"
        terms.append(f"k_{i}*({stretch})**2/2")
    lines.append("potential: " + " + ".join(terms))
    init = ", ".join([f"x_{i}: {i + 0.1:.1f}" for i in range(1, n + 1)])
    lines.append(f"initial: {{{init}}}")
    return "\n".join(lines) + "\n"


def cart(n: int) -> str:
    """A cart of mass M at x on a rail, carrying a planar N-link pendulum of point masses."""
    q = ["x"] + [f"theta_{i}" for i in range(1, n + 1)]
    params = [("g", 9.81), ("M", 2.0)]
    for i in range(1, n + 1):
        params += [(f"m_{i}", 1.0), (f"l_{i}", 1.0)]
    lines = [
        f"name: cart_{n}",
        f"title: Cart with a {n}-link pendulum",
        f"coordinates: [{', '.join(q)}]",
        "parameters:",
        *_parameters(params),
        "definitions:",
    ]
    for i in range(1, n + 1):
        prev_x = "x" if i == 1 else f"x_{i - 1}"
        y = f"-l_{i}*cos(theta_{i})" if i == 1 else f"y_{i - 1} - l_{i}*cos(theta_{i})"
        lines.append(f"  x_{i}: {prev_x} + l_{i}*sin(theta_{i})")
        lines.append(f"  y_{i}: {y}")
    lines.append("particles:")
    lines.append("  cart: {mass: M, position: [x, 0]}")
    for i in range(1, n + 1):
        lines.append(f"  bob_{i}: {{mass: m_{i}, position: [x_{i}, y_{i}]}}")
    lines.append("potential: " + " + ".join(f"m_{i}*g*y_{i}" for i in range(1, n + 1)))
    init = ", ".join(["x: 0"] + [f"theta_{i}: {0.1 * i:.1f}" for i in range(1, n + 1)])
    lines.append(f"initial: {{{init}}}")
    return "\n".join(lines) + "\n"


FAMILIES: dict[str, Callable[[int], str]] = {"chain": chain, "springs": springs, "cart": cart}


def write(directory: Path, family: str, sizes: list[int]) -> list[Path]:
    """Write ``family`` at each size into ``directory``; return the paths."""
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    for n in sizes:
        path = directory / f"{family}_{n}.yaml"
        path.write_text(FAMILIES[family](n))
        out.append(path)
    return out
