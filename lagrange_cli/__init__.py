"""lagrange-cli: equations of motion from a short YAML description of a mechanical system.

The library is usable without the CLI::

    from lagrange_cli import load_system, derive
    derivation = derive(load_system("systems/elastic_pendulum.yaml"))
    derivation.accelerations  # {Symbol('l'): ..., Symbol('theta'): ...}

Heavy imports (SymPy) happen on first use of these names, so ``lagrange --help`` stays fast.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

__all__ = ["__version__", "derive", "load_system", "parse_system", "read_expression"]


def __getattr__(name: str) -> Any:
    if name in ("load_system", "parse_system"):
        from . import model

        return getattr(model, name)
    if name == "derive":
        from .mechanics import derive

        return derive
    if name == "read_expression":
        from .readback import read_expression

        return read_expression
    raise AttributeError(name)
