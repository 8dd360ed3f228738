"""A second ``lagrange simulate`` of the same file, without SymPy and without deriving again.

After a run on the compiled backend, :func:`remember` stores beside the compiled library
(:mod:`lagrange_cli.compiled`) what the command needed from the derivation: the system's name,
coordinates and velocities, units, parameters (values, which are positive, which are needed),
initial state, number of constraints, whether energy is conserved, the names of the conserved
quantities (evaluated in C), and the warnings it printed. A system with velocity constraints is
never recorded (checking its initial velocities needs the derivation).
The key is the SHA-256 of the file's text, the name it would get from its path, ``--solve``, the
tool's version and source fingerprint, SymPy's version and the compiler, so any change to the
file or the code misses.

:func:`recall` rebuilds the model from that record and the cached library. It declines (returns
None, and the command derives as usual) for anything but the plain case: no record, a library
that cannot be loaded, an override that is not a plain number, an unknown name, a value that a
full run would refuse. A recalled model has no :class:`~lagrange_cli.mechanics.Derivation`, only
the few attributes of one that :mod:`lagrange_cli.simulate` reads (``system.name``,
``system.constraints``, ``system.source.name``, ``system.units``, ``system.state.time.name``).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .compiled import Library
    from .mechanics import Derivation

#: Bumped whenever the record's layout changes; older records then simply miss.
RECORD_VERSION = 2
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def run_key(text: str, stem: str, solve: str, command: Sequence[str]) -> str:
    """The key of a run of the file with ``text`` at a path with ``stem`` under ``--solve``."""
    from .compiled import build_header

    header = {
        "record": RECORD_VERSION,
        **build_header(command),
        "stem": stem,
        "solve": solve,
    }
    digest = hashlib.sha256(json.dumps(header, sort_keys=True).encode())
    digest.update(b"\0" + text.encode())
    return digest.hexdigest()


def _record_path(key: str) -> Path:
    from .compiled import library_dir

    return library_dir() / key[:2] / f"{key}.run.json"


def _stem(path: str) -> str:
    return Path(path).stem


def remember(derivation: Derivation, solve: str, library: Library, warnings: Sequence[str]) -> None:
    """Store what a later run of the same file needs (silently nothing where that fails)."""
    from .compiled import compiler
    from .fsutil import atomic_write
    from .numeric import conserved_of, conserves_energy, needed_parameters

    system = derivation.system
    command = compiler()
    if system.source is None or command is None or system.source.name == "<stdin>":
        return
    if derivation.velocity_constraints:
        return  # a run checks the initial velocities against them: that needs the derivation
    s = system.state
    needed = needed_parameters(derivation)
    quantities = conserved_of(derivation)
    record = {
        "record": RECORD_VERSION,
        "library": library.path.name,
        "name": system.name,
        "time": s.time.name,
        "names": [q.name for q in (*s.q, *s.qd)],
        "coordinates": [q.name for q in s.q],
        "mode": "explicit" if derivation.accelerations is not None else "solve",
        "units": dict(system.units),
        "parameters": [
            {
                "name": p.name,
                "value": p.value,
                "positive": bool(p.symbol.is_positive),
                "needed": p.name in needed,
            }
            for p in system.parameters
        ],
        "initial": dict(system.initial),
        "constraints": len(system.constraints),
        "conserves_energy": conserves_energy(derivation),
        "conserved_names": [c.name for c in quantities],
        "h_is_total_energy": next(
            (c.equals_total_energy for c in quantities if c.kind == "energy"), None
        ),
        "warnings": list(warnings),
    }
    key = run_key(system.source.text, _stem(system.source.name), solve, command)
    with contextlib.suppress(OSError, TypeError, ValueError):
        atomic_write(_record_path(key), json.dumps(record, allow_nan=False) + "\n")


@dataclass(frozen=True)
class _Named:
    name: str


@dataclass(frozen=True)
class _State:
    time: _Named


@dataclass(frozen=True)
class _System:
    name: str
    constraints: tuple[None, ...]
    source: _Named
    units: dict[str, str]
    state: _State


@dataclass(frozen=True)
class _Derivation:
    system: _System
    velocity_constraints: tuple[None, ...] = ()


@dataclass(frozen=True)
class RecalledModel:
    """The attributes of :class:`~lagrange_cli.numeric.Model` that simulating and writing use."""

    derivation: Any
    parameters: dict[str, float]
    names: tuple[str, ...]
    mode: str
    rhs: Any
    energy: Any
    constraints: Any
    conserves_energy: bool
    library: Any
    source: str = ""
    backend: str = "c"
    notes: tuple[str, ...] = field(default=())
    conserved_names: tuple[str, ...] = ()
    conserved: Any = None
    h_is_total_energy: bool | None = None
    velocity_constraints: Any = None

    @property
    def n(self) -> int:
        return len(self.names) // 2

    def positions(self, t: Any, Y: Any) -> list[Any]:
        raise NotImplementedError("a recalled model has no body positions (plots derive)")


@dataclass(frozen=True)
class Recalled:
    """A recalled run: the model, the initial state and the warnings the first run printed."""

    model: RecalledModel
    y0: list[float]
    warnings: tuple[str, ...]


def recall(
    path: str, solve: str, assignments: Sequence[str], initial: Sequence[str]
) -> Recalled | None:
    """The model of a file simulated before with the same code, or None (see the module doc)."""
    import ctypes

    from .compiled import Library, compiler, library_dir

    command = compiler()
    if path == "-" or command is None:
        return None
    try:
        text = Path(path).read_bytes().decode("utf-8").removeprefix("\ufeff")
        key = run_key(text, _stem(path), solve, command)
        record = json.loads(_record_path(key).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    try:
        if record["record"] != RECORD_VERSION:
            return None
        values = _parameters(record, assignments)
        y0 = _initial(record, initial)
        if values is None or y0 is None:
            return None
        library_path = library_dir() / str(record["library"])[:2] / str(record["library"])
        handle = ctypes.CDLL(str(library_path))
        names = [str(p["name"]) for p in record["parameters"]]
        size = len(record["names"])
        conserved_names = tuple(str(n) for n in record["conserved_names"])
        library = Library(handle, library_path, size, names, int(record["constraints"]), values,
                          conserved_count=len(conserved_names))  # fmt: skip
        system = _System(
            name=str(record["name"]),
            constraints=(None,) * int(record["constraints"]),
            source=_Named(path),
            units={str(k): str(v) for k, v in record["units"].items()},
            state=_State(_Named(str(record["time"]))),
        )
        model = RecalledModel(
            derivation=_Derivation(system),
            parameters=values,
            names=tuple(str(n) for n in record["names"]),
            mode=str(record["mode"]),
            rhs=library.rhs,
            energy=library.energy,
            constraints=library.constraints,
            conserves_energy=bool(record["conserves_energy"]),
            library=library,
            conserved_names=conserved_names,
            conserved=library.conserved,
            h_is_total_energy=record["h_is_total_energy"],
        )
        return Recalled(model, y0, tuple(str(w) for w in record["warnings"]))
    except (OSError, KeyError, TypeError, ValueError, AttributeError):
        return None


def _number(text: str) -> float | None:
    text = text.strip()
    if not _NUMBER.fullmatch(text):
        return None
    value = float(text)
    return value if math.isfinite(value) else None


def _assignment(item: str) -> tuple[str, float] | None:
    """``NAME=NUMBER`` of ``--set``/``--initial`` as (name, value), None for anything else."""
    name, sep, text = item.partition("=")
    value = _number(text)
    return (name.strip(), value) if sep and value is not None else None


def _parameters(record: dict[str, Any], assignments: Sequence[str]) -> dict[str, float] | None:
    """The values ``resolve_parameters`` would give, or None where it would say anything."""
    known = {str(p["name"]): p for p in record["parameters"]}
    values = {name: float(p["value"]) for name, p in known.items() if p["value"] is not None}
    for item in assignments:
        pair = _assignment(item)
        if pair is None or pair[0] not in known:
            return None
        name, value = pair
        if known[name]["positive"] and value <= 0:
            return None
        values[name] = value
    if any(p["needed"] and name not in values for name, p in known.items()):
        return None
    return values


def _initial(record: dict[str, Any], overrides: Sequence[str]) -> list[float] | None:
    """The initial state ``resolve_initial`` would give, or None where it would say anything."""
    names = [str(n) for n in record["names"]]
    values = {str(k): float(v) for k, v in record["initial"].items()}
    for item in overrides:
        pair = _assignment(item)
        if pair is None or pair[0] not in names:
            return None
        values[pair[0]] = pair[1]
    if any(q not in values for q in record["coordinates"]):
        return None
    return [values.get(name, 0.0) for name in names]
