"""The compiled backend: a system's generated C, built into a shared library and called by ctypes.

:func:`load` turns a :class:`~lagrange_cli.mechanics.Derivation` into a :class:`Library`. The C
is what ``lagrange codegen --lang c`` writes (:func:`lagrange_cli.codegen.emit_c`: the explicit
accelerations, or M q̈ = F and the augmented system with constraints assembled and solved by
Gaussian elimination with partial pivoting, all in C), followed by the energy T + U and the
constraint functions f_j(q, t) evaluated along a whole trajectory, and the DOP853 integrator of
:mod:`lagrange_cli.dop853`. It is compiled with the system's C compiler (``$CC``, else ``cc``,
else ``gcc``; ``-O2 -shared -fPIC``) and loaded with :mod:`ctypes` (standard library).

Libraries are cached by content in the cache directory of :mod:`lagrange_cli.cache`, under
``compiled/``: the key is the SHA-256 of the system file's text, the system's name, the form
of the derivation (explicit or M q̈ = F), this package's version and source fingerprint, SymPy's
version, the compiler and the flags. A second run of the same system compiles nothing and
generates no code; parameter values are passed at each call, so ``--set`` does not recompile.
A library that cannot be loaded is rebuilt; a cache directory that cannot be written is
replaced by a temporary one. :class:`Unavailable` says why there is no library (no compiler,
or it failed), for the caller to fall back to NumPy.
"""

from __future__ import annotations

import contextlib
import ctypes
import hashlib
import json
import os
import platform
import shlex
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import sympy as sp

    from .mechanics import Derivation
    from .model import System

BACKENDS = ("auto", "c", "numpy")
FLAGS = ("-O2", "-shared", "-fPIC")
#: Bumped whenever the library's C interface changes; older libraries then simply miss.
ENTRY_VERSION = 1
#: The generated right-hand side is ``lg_model_rhs`` (``codegen.emit_c`` names it NAME_rhs).
PROGRAM = "lg_model"
#: Status codes of ``lg_integrate`` and ``lg_model_rhs``.
SINGULAR = -1
STEP_TOO_SMALL = -3


class Unavailable(Exception):
    """There is no compiled backend here: no C compiler, or it failed (the message says which)."""


class SingularMatrix(ArithmeticError):
    """The mass matrix (or the augmented system) had a zero pivot at some state."""


class StepTooSmall(ArithmeticError):
    """The step size fell below the spacing of floating-point numbers at time ``t``."""

    def __init__(self, t: float):
        super().__init__("Required step size is less than spacing between numbers.")
        self.t = t


def compiler() -> list[str] | None:
    """The C compiler command (``$CC``, else ``cc``, else ``gcc``); None when there is none."""
    explicit = os.environ.get("CC", "").strip()
    candidates = [shlex.split(explicit)] if explicit else [["cc"], ["gcc"]]
    for words in candidates:
        path = shutil.which(words[0]) if words else None
        if path is not None:
            return [path, *words[1:]]
    return None


# -- the C source ------------------------------------------------------------------------------
def c_source(derivation: Derivation) -> str:
    """The whole C text of the library: right-hand side, energy, constraints, integrator."""
    from . import dop853
    from .codegen import build_program, emit_c
    from .numeric import conserved_of

    system = derivation.system
    program = build_program(derivation, "c", name=PROGRAM)
    parts = [emit_c(program)]
    parts.append(_grid_function(system, "lg_energy", [derivation.kinetic + derivation.potential]))
    parts.append(_grid_function(system, "lg_constraints", list(system.constraints)))
    conserved = [c.expression for c in conserved_of(derivation)]
    parts.append(_grid_function(system, "lg_conserved", conserved))
    parts.append(
        _grid_function(system, "lg_velocity_constraints", list(derivation.velocity_constraints))
    )
    parts.append(dop853.SOURCE)
    return "\n".join(parts)


def _grid_function(system: System, name: str, exprs: Sequence[sp.Expr]) -> str:
    """``NAME(t, y, params, out)`` of ``exprs`` (CSE'd) and ``NAME_grid`` along a trajectory."""
    import sympy as sp
    from sympy.printing.c import ccode

    from .codegen import _renaming, _rewrite

    rename = _renaming(system, "c")
    s = system.state
    prepared = [_rewrite(sp.sympify(e).xreplace(rename)) for e in exprs]
    temporaries, reduced = sp.cse(prepared, symbols=sp.numbered_symbols("cse", real=True))
    out = [f"static void {name}(double t, const double *y, const double *params, double *out)"]
    out += ["{", "    (void)t;", "    (void)y;", "    (void)params;", "    (void)out;"]
    for i, sym in enumerate((*s.q, *s.qd)):
        out.append(f"    const double {rename[sym]} = y[{i}];")
        out.append(f"    (void){rename[sym]};")
    for i, p in enumerate(system.parameters):
        out.append(f"    const double {rename[p.symbol]} = params[{i}];")
        out.append(f"    (void){rename[p.symbol]};")
    for sym, e in temporaries:
        out.append(f"    const double {sym} = {ccode(e, standard='c99')};")
    for i, e in enumerate(reduced):
        out.append(f"    out[{i}] = {ccode(e, standard='c99')};")
    out.append("}")
    out.append("")
    width = len(exprs)
    out.append(
        f"void {name}_grid(long count, const double *t, const double *Y, const double *params,"
        " double *out)"
    )
    out.append("{")
    out.append("    for (long k = 0; k < count; k++)")
    out.append(f"        {name}(t[k], Y + k * {2 * s.n}, params, out + k * {max(width, 1)});")
    out.append("}")
    return "\n".join(out) + "\n"


# -- the cache ---------------------------------------------------------------------------------
def build_header(command: Sequence[str]) -> dict[str, Any]:
    """What every key of a compiled library (or of a run recalled with it) depends on besides
    the system: this tool's version and code, SymPy's version, the compiler and the platform."""
    from . import __version__
    from .cache import code_fingerprint, sympy_version

    return {
        "entry": ENTRY_VERSION,
        "lagrange": __version__,
        "code": code_fingerprint(),
        "sympy": sympy_version(),
        "compiler": list(command),
        "flags": list(FLAGS),
        "platform": [sys.platform, platform.machine()],
    }


def library_key(derivation: Derivation, command: Sequence[str]) -> str:
    """The content key of ``derivation``'s library built by ``command`` (see the module doc)."""
    system = derivation.system
    header = {
        **build_header(command),
        "name": system.name,
        "form": "explicit" if derivation.accelerations is not None else "solve",
        "solve_status": derivation.solve_status,
        "multipliers": [m.name for m in derivation.multipliers],
    }
    digest = hashlib.sha256(json.dumps(header, sort_keys=True).encode())
    digest.update(b"\0")
    if system.source is not None:
        digest.update(b"file\0" + system.source.text.encode())
    else:  # a system built in memory: the generated code itself is the content
        digest.update(b"code\0" + c_source(derivation).encode())
    return digest.hexdigest()


def library_dir() -> Path:
    """Where compiled libraries are kept: ``compiled/`` in the cache directory."""
    from .cache import cache_dir

    return cache_dir() / "compiled"


def _build(source: str, command: Sequence[str], target: Path) -> None:
    """Compile ``source`` into the shared library ``target`` (written atomically)."""
    workdir = Path(tempfile.mkdtemp(prefix=".build-", dir=target.parent))
    try:
        (workdir / "lib.c").write_text(source, encoding="utf-8")
        args = [*command, *FLAGS, "-o", str(workdir / "lib.so"), str(workdir / "lib.c"), "-lm"]
        try:
            done = subprocess.run(args, capture_output=True, text=True, timeout=600, check=False)
        except (OSError, subprocess.TimeoutExpired) as error:
            raise Unavailable(f"the C compiler could not be run ({error})") from None
        if done.returncode != 0:
            first = next((line for line in done.stderr.splitlines() if "error" in line), "")
            raise Unavailable(f"the C compiler failed: {first.strip() or done.returncode}")
        os.replace(workdir / "lib.c", target.with_suffix(".c"))
        os.replace(workdir / "lib.so", target)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def load(derivation: Derivation, parameters: dict[str, float]) -> Library:
    """The compiled library of ``derivation`` at ``parameters``, built only on a cache miss.

    Raises :class:`Unavailable` when there is no C compiler or it fails.
    """
    command = compiler()
    if command is None:
        raise Unavailable("no C compiler found (cc or gcc; or set CC)")
    key = library_key(derivation, command)
    directory = library_dir() / key[:2]
    target = directory / f"{key}.so"
    handle = None
    if target.exists():
        with contextlib.suppress(OSError):
            handle = ctypes.CDLL(str(target))
    if handle is None:
        source = c_source(derivation)
        try:
            directory.mkdir(parents=True, exist_ok=True)
            _build(source, command, target)
            handle = ctypes.CDLL(str(target))
        except OSError:  # an unwritable cache: build in a temporary directory, load, remove
            with tempfile.TemporaryDirectory(prefix="lagrange-") as scratch:
                temporary = Path(scratch) / f"{key}.so"
                _build(source, command, temporary)
                handle = ctypes.CDLL(str(temporary))
    from .numeric import conserved_of

    system = derivation.system
    names = [p.name for p in system.parameters]
    return Library(
        handle,
        target,
        2 * system.state.n,
        names,
        len(system.constraints),
        parameters,
        conserved_count=len(conserved_of(derivation)),
        velocity_constraint_count=len(derivation.velocity_constraints),
    )


class Library:
    """A loaded library of one system at fixed parameter values.

    ``rhs(t, y)`` → dy/dt (a new array each call, for SciPy's integrators); ``integrate`` runs
    DOP853 in C; ``energy``, ``constraints``, ``conserved`` and ``velocity_constraints`` evaluate
    along a trajectory, like
    :class:`~lagrange_cli.numeric.Model`'s.
    """

    def __init__(self, handle: Any, path: Path, size: int, parameter_names: Sequence[str],
                 constraint_count: int, parameters: dict[str, float], *,
                 conserved_count: int = 0, velocity_constraint_count: int = 0):  # fmt: skip
        import numpy as np

        self.path = path
        self.size = size
        self.constraint_count = constraint_count
        self.conserved_count = conserved_count
        self.velocity_constraint_count = velocity_constraint_count
        self.params = np.array(
            [parameters.get(name, np.nan) for name in parameter_names] or [0.0], dtype=float
        )
        self._handle = handle
        void = ctypes.c_void_p
        rhs = getattr(handle, f"{PROGRAM}_rhs")
        rhs.argtypes = (ctypes.c_double, void, void, void)
        rhs.restype = ctypes.c_int
        self._rhs = rhs
        self._y = np.zeros(self.size)
        self._dydt = np.zeros(self.size)
        self._pointers = (void(self._y.ctypes.data), void(self.params.ctypes.data),
                          void(self._dydt.ctypes.data))  # fmt: skip
        integrate = handle.lg_integrate
        integrate.argtypes = (void, void, ctypes.c_int, void, ctypes.c_double, ctypes.c_double,
                              void, void, void)  # fmt: skip
        integrate.restype = ctypes.c_int
        self._integrate = integrate
        self._grid: dict[str, Any] = {}
        for name in ("lg_energy_grid", "lg_constraints_grid", "lg_conserved_grid",
                     "lg_velocity_constraints_grid"):  # fmt: skip
            function = getattr(handle, name)
            function.argtypes = (ctypes.c_long, void, void, void, void)
            function.restype = None
            self._grid[name] = function

    def rhs(self, t: float, y: Any) -> Any:
        """dy/dt at ``t``, ``y`` (a fresh array); raises :class:`SingularMatrix`."""
        y_pointer, params_pointer, out_pointer = self._pointers
        self._y[:] = y
        if self._rhs(t, y_pointer, params_pointer, out_pointer) != 0:
            raise SingularMatrix("singular mass matrix")
        return self._dydt.copy()

    def integrate(self, y0: Any, grid: Any, rtol: float, atol: float) -> tuple[Any, int, int]:
        """The states at the times ``grid`` (from ``grid[0]``), the steps and the evaluations.

        DOP853 with SciPy's coefficients and step control, in C (:mod:`lagrange_cli.dop853`).
        Raises :class:`SingularMatrix` or :class:`StepTooSmall`.
        """
        import numpy as np

        y0 = np.ascontiguousarray(y0, dtype=float)
        grid = np.ascontiguousarray(grid, dtype=float)
        out = np.empty((len(grid), self.size))
        counts = np.zeros(2, dtype=np.int64 if ctypes.sizeof(ctypes.c_long) == 8 else np.int32)
        reached = ctypes.c_double(0.0)
        status = self._integrate(self.params.ctypes.data, y0.ctypes.data, len(grid),
                                 grid.ctypes.data, rtol, atol, out.ctypes.data,
                                 counts.ctypes.data, ctypes.byref(reached))  # fmt: skip
        if status == SINGULAR:
            raise SingularMatrix("singular mass matrix")
        if status == STEP_TOO_SMALL:
            raise StepTooSmall(reached.value)
        return out, int(counts[0]), int(counts[1])

    def _along(self, name: str, width: int, t: Any, Y: Any) -> Any:
        import numpy as np

        t = np.ascontiguousarray(np.atleast_1d(np.asarray(t, dtype=float)))
        Y = np.ascontiguousarray(np.atleast_2d(np.asarray(Y, dtype=float)))
        Y = np.ascontiguousarray(np.broadcast_to(Y, (len(t), self.size)))
        out = np.empty((len(t), max(width, 1)))
        self._grid[name](len(t), t.ctypes.data, Y.ctypes.data, self.params.ctypes.data,
                           out.ctypes.data)  # fmt: skip
        return out[:, :width].T

    def energy(self, t: Any, Y: Any) -> Any:
        """T + U at each sample: (N,)."""
        return self._along("lg_energy_grid", 1, t, Y)[0]

    def constraints(self, t: Any, Y: Any) -> Any:
        """f_j(q, t) at each sample: (m, N)."""
        return self._along("lg_constraints_grid", self.constraint_count, t, Y)

    def conserved(self, t: Any, Y: Any) -> Any:
        """The conserved quantities (:func:`~lagrange_cli.numeric.conserved_of`) at each sample."""
        return self._along("lg_conserved_grid", self.conserved_count, t, Y)

    def velocity_constraints(self, t: Any, Y: Any) -> Any:
        """a_k·q̇ + b_k at each sample: (k, N)."""
        return self._along("lg_velocity_constraints_grid", self.velocity_constraint_count, t, Y)
