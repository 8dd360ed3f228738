"""Simulation: integrate a :class:`~lagrange_cli.numeric.Model` and write or plot the result.

:func:`simulate` calls SciPy's ``solve_ivp`` (default DOP853, an explicit 8th-order method, at
rtol 1e-11, atol 1e-12), samples the solution on a regular grid through the method's dense
output and measures the drift of each conserved quantity (the energy function h, whether or not
it equals T + U, and each conserved momentum), the energy drift (only where T + U is that h),
the constraint drift and the drift of each velocity constraint (initial velocities off them
are refused, or projected when only rounded).
:func:`write_result` writes CSV, JSON or NPZ by the file's extension (always atomically);
:func:`plot` draws coordinates against time, phase portraits and particle paths with
matplotlib's headless Agg backend.
"""

from __future__ import annotations

import io
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from . import limits
from .errors import InputError, Location

if TYPE_CHECKING:
    from .numeric import Model

DEFAULT_METHOD = "DOP853"
DEFAULT_RTOL = 1e-11
DEFAULT_ATOL = 1e-12
METHODS = ("DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA")


@dataclass(frozen=True)
class Result:
    """A sampled trajectory and what was measured on it."""

    model: Model
    t: Any  # (N,)
    y: Any  # (N, 2n)
    energy: Any  # (N,)
    steps: int
    evaluations: int
    method: str
    rtol: float
    atol: float
    energy_drift: float | None  # max |E − E0| / scale, None where T + U is not the conserved h
    constraint_drift: float | None  # max |f_j(q, t)| over the trajectory, None without constraints
    messages: tuple[str, ...] = field(default=())
    #: conserved quantity (``h``, ``p_phi``) → its values (N,), and → its relative drift
    conserved: dict[str, Any] = field(default_factory=dict)
    conserved_drift: dict[str, float] = field(default_factory=dict)
    #: max |a_k·q̇ + b_k| over the trajectory, one per velocity constraint
    velocity_constraint_drift: tuple[float, ...] = ()

    @property
    def columns(self) -> tuple[str, ...]:
        return ("t", *self.model.names, "energy", *self.conserved_columns.values())

    @property
    def conserved_columns(self) -> dict[str, str]:
        """Conserved quantity → its column: its own name (``h``, ``p_phi``), except that ``h``
        is ``energy_function`` where a coordinate is named h."""
        taken = set(self.model.names) | {"t", "energy"}
        return {name: "energy_function" if name in taken else name for name in self.conserved}

    def table(self) -> Any:
        """The (N, 2n + 2 + k) array of the columns (k conserved quantities)."""
        import numpy as np

        return np.column_stack([self.t, self.y, self.energy, *self.conserved.values()])

    def summary(self) -> str:
        """One line for stderr: samples, steps, final time, drifts."""
        name = self.model.derivation.system.name
        parts = [
            f"simulated {name} to t = {self.t[-1]:g}: {len(self.t)} samples, {self.steps} steps,"
            f" {self.evaluations} evaluations"
            f" ({self.method}, rtol {self.rtol:g}, atol {self.atol:g})"
        ]
        if self.energy_drift is not None:
            parts.append(f"relative energy drift {self.energy_drift:.2e}")
        elif "h" in self.conserved and self.model.h_is_total_energy is None:
            parts.append("whether T + U is conserved was not decided (is h = T + U?)")
        elif "h" in self.conserved:
            parts.append("T + U not conserved (h ≠ T + U)")
        else:
            parts.append("energy not conserved (dissipation, forces or explicit time dependence)")
        for name, drift in self.conserved_drift.items():
            if name == "h" and self.energy_drift is not None:
                continue  # h = T + U: said as the energy drift
            parts.append(f"relative drift of {name} {drift:.2e}")
        if self.constraint_drift is not None:
            parts.append(f"constraint drift {self.constraint_drift:.2e}")
        if self.velocity_constraint_drift:
            drifts = ", ".join(f"{x:.2e}" for x in self.velocity_constraint_drift)
            parts.append(f"velocity constraint drift {drifts}")
        return "; ".join(parts)


def time_grid(t_end: float, dt: float) -> Any:
    """0, dt, 2 dt, … up to and including ``t_end``."""
    import numpy as np

    if not (math.isfinite(t_end) and t_end > 0):
        raise InputError(Location("--t-end"), f"the end time must be positive, not {t_end:g}")
    if not (math.isfinite(dt) and dt > 0):
        raise InputError(Location("--dt"), f"the output step must be positive, not {dt:g}")
    count = t_end / dt
    if count > 10_000_000:
        raise InputError(Location("--dt"), f"{count:.0f} samples are too many: raise --dt")
    steps = max(round(count), 1)  # an end time far below dt is still one step
    if abs(steps - count) < 1e-9 * max(count, 1):
        return np.linspace(0.0, t_end, steps + 1)
    grid = np.arange(0.0, t_end, dt)
    return np.append(grid, t_end)


def simulate(
    model: Model,
    y0: list[float],
    t_end: float = 10.0,
    dt: float = 0.01,
    *,
    method: str = DEFAULT_METHOD,
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
) -> Result:
    """Integrate ``model`` from ``y0`` at t = 0 to ``t_end``, sampled every ``dt``."""
    import numpy as np

    grid = time_grid(t_end, dt)
    y0_array = np.asarray(y0, dtype=float)
    messages: list[str] = []
    if model.derivation.system.constraints:
        initial = np.abs(model.constraints(grid[:1], y0_array[None, :])[:, 0])
        worst = float(initial.max())
        if worst > 1e-8:
            messages.append(
                f"the initial state violates a constraint by {worst:.3g}; the motion keeps"
                " the violation (choose initial values that satisfy every constraint)"
            )
    velocity = model.velocity_constraints
    if model.derivation.velocity_constraints:
        from .numeric import check_initial_velocities

        projected, note = check_initial_velocities(model.derivation, model.parameters, y0)
        if note:
            messages.append(note)
            y0_array = np.asarray(projected, dtype=float)
    y, steps, evaluations = _integrate(model, y0_array, grid, method, rtol, atol)
    y[0] = y0_array
    energy = model.energy(grid, y)
    energy_drift = None
    if model.conserves_energy:
        energy_drift = relative_drift(energy)
    conserved: dict[str, Any] = {}
    if model.conserved is not None and model.conserved_names:
        values = model.conserved(grid, y)
        conserved = {name: values[i] for i, name in enumerate(model.conserved_names)}
    conserved_drift = {name: relative_drift(v) for name, v in conserved.items()}
    constraint_drift = None
    if model.derivation.system.constraints:
        constraint_drift = float(np.max(np.abs(model.constraints(grid, y))))
    velocity_drift: tuple[float, ...] = ()
    if velocity is not None and model.derivation.velocity_constraints:
        velocity_drift = tuple(float(x) for x in np.max(np.abs(velocity(grid, y)), axis=1))
    return Result(
        model=model,
        t=grid,
        y=y,
        energy=energy,
        steps=steps,
        evaluations=evaluations,
        method=method,
        rtol=rtol,
        atol=atol,
        energy_drift=energy_drift,
        constraint_drift=constraint_drift,
        messages=tuple(messages),
        conserved=conserved,
        conserved_drift=conserved_drift,
        velocity_constraint_drift=velocity_drift,
    )


def relative_drift(values: Any) -> float:
    """max |v(t) − v(0)| / |v(0)|, or / max(max |v|, 1) where v(0) is (nearly) zero."""
    import numpy as np

    scale = abs(float(values[0]))
    if scale < 1e-12:
        scale = max(float(np.max(np.abs(values))), 1.0)
    return float(np.max(np.abs(values - values[0]))) / scale


def _integrate(
    model: Model, y0: Any, grid: Any, method: str, rtol: float, atol: float
) -> tuple[Any, int, int]:
    """The states at the times ``grid``, the steps taken and the right-hand-side evaluations.

    DOP853 on the compiled backend runs in C (:mod:`lagrange_cli.dop853`, SciPy's method step
    for step); everything else calls SciPy's ``solve_ivp`` with ``model.rhs``.
    """
    import numpy as np

    from .compiled import SingularMatrix, StepTooSmall

    where = Location(_system_file(model))
    singular = "the mass matrix became singular during the simulation"
    if model.library is not None and method == "DOP853":
        try:
            with np.errstate(all="ignore"):
                return model.library.integrate(y0, grid, rtol, atol)  # type: ignore[no-any-return]
        except SingularMatrix:
            raise InputError(where, singular) from None
        except StepTooSmall as error:
            raise InputError(
                where, f"the integration stopped at t = {error.t:g}: {error}"
            ) from None
    from scipy.integrate import solve_ivp

    try:
        with np.errstate(all="ignore"):
            solution = solve_ivp(
                model.rhs,
                (0.0, float(grid[-1])),
                y0,
                method=method,
                rtol=rtol,
                atol=atol,
                dense_output=True,
            )
    except (np.linalg.LinAlgError, SingularMatrix):
        raise InputError(where, singular) from None
    except (ZeroDivisionError, OverflowError, ValueError) as error:
        raise InputError(
            where,
            f"the right-hand side could not be evaluated ({error}): the motion reached a"
            " singular state",
        ) from None
    if solution.status != 0:
        raise InputError(
            where, f"the integration stopped at t = {solution.t[-1]:g}: {solution.message}"
        )
    return solution.sol(grid).T, len(solution.t) - 1, int(solution.nfev)


def _system_file(model: Model) -> str:
    source = model.derivation.system.source
    return source.name if source is not None else "<string>"


# -- output ------------------------------------------------------------------------------------
ENERGY_UNIT = "J"


def column_units(result: Result) -> dict[str, str]:
    """Column → unit string for the columns that have one; empty when the file declares no units."""
    system = result.model.derivation.system
    units = system.units
    if not units:
        return {}
    out = {"t": units.get(system.state.time.name, "")}
    out.update({name: units.get(name, "") for name in result.model.names})
    out["energy"] = ENERGY_UNIT
    if "h" in result.conserved:
        out[result.conserved_columns["h"]] = ENERGY_UNIT
    return {name: unit for name, unit in out.items() if unit}


def header_cells(result: Result) -> list[str]:
    """The CSV header: ``name [unit]`` where a column has a unit, the bare name otherwise."""
    units = column_units(result)
    return [f"{name} [{units[name]}]" if name in units else name for name in result.columns]


def to_csv(result: Result) -> str:
    """The trajectory as CSV: a header row of column names (with units), then one row per sample."""
    out = io.StringIO()
    out.write(",".join(header_cells(result)) + "\n")
    for row in result.table().tolist():
        out.write(",".join(repr(v) for v in row) + "\n")
    return out.getvalue()


def to_json(result: Result) -> str:
    """The trajectory as JSON: columns, values by column, parameters, initial state, summary."""
    table = result.table()
    data = {
        "system": result.model.derivation.system.name,
        "columns": list(result.columns),
        "values": {name: table[:, i].tolist() for i, name in enumerate(result.columns)},
        "parameters": result.model.parameters,
        "initial": dict(zip(result.model.names, result.y[0].tolist(), strict=True)),
        "method": result.method,
        "rtol": result.rtol,
        "atol": result.atol,
        "steps": result.steps,
        "evaluations": result.evaluations,
        "energy_drift": result.energy_drift,
        "constraint_drift": result.constraint_drift,
        "conserved_drift": result.conserved_drift,
        "conserved_columns": result.conserved_columns,
        "velocity_constraint_drift": list(result.velocity_constraint_drift),
        "units": column_units(result),
    }
    return json.dumps(data, allow_nan=False) + "\n"


def write_result(result: Result, path: str | None) -> str | None:
    """Write ``result`` to ``path`` (CSV, ``.json`` or ``.npz``); stdout CSV text if ``path``
    is None or ``-`` (returned for the caller to print)."""
    from .fsutil import atomic_write

    if path is None or path == "-":
        return to_csv(result)
    suffix = Path(path).suffix.lower()
    try:
        if suffix == ".json":
            atomic_write(path, to_json(result))
        elif suffix == ".npz":
            _write_npz(result, path)
        else:
            atomic_write(path, to_csv(result))
    except OSError as error:
        raise InputError(Location(path), f"cannot write output: {error.strerror}") from None
    return None


def _write_npz(result: Result, path: str) -> None:
    import numpy as np

    buffer = io.BytesIO()
    table = result.table()
    np.savez(buffer, **{name: table[:, i] for i, name in enumerate(result.columns)})
    write_bytes(path, buffer.getvalue())


def write_bytes(path: str, data: bytes) -> None:
    """Replace the file at ``path`` by ``data`` all at once (a temporary file, then rename)."""
    import contextlib
    import tempfile

    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    directory.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise


# -- plots -------------------------------------------------------------------------------------
def axis_label(names: list[str] | tuple[str, ...], units: dict[str, str]) -> str:
    """An axis label for ``names``: ``θ [rad]``, or ``l [m], θ [rad]`` for several."""
    from .render import unicode_name

    return ", ".join(
        f"{unicode_name(name)} [{units[name]}]" if name in units else unicode_name(name)
        for name in names
    )


def plot(result: Result, path: str | None) -> None:
    """Coordinates against time, phase portraits and particle paths; to ``path`` or a window."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    model = result.model
    n = model.n
    system = model.derivation.system
    positions = model.positions(result.t, result.y)
    planar = [(b.name, p) for b, p in zip(system.bodies, positions, strict=True) if p.shape[1] >= 2]
    frames = body_axes(result)
    panels = (3 if planar else 2) + (1 if frames else 0)
    figure, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.4), layout="constrained")
    if frames:
        draw_body_axes(axes[-1], frames)
    for i in range(n):
        axes[0].plot(result.t, result.y[:, i], label=model.names[i], linewidth=1.2)
        axes[1].plot(result.y[:, i], result.y[:, n + i], label=model.names[i], linewidth=1.0)
    units = column_units(result)
    time = system.state.time.name
    axes[0].set_xlabel(axis_label([time], {time: units["t"]}) if "t" in units else time)
    if units:
        axes[0].set_ylabel(axis_label(model.names[:n], units))
    axes[0].set_title("coordinates")
    axes[0].legend(loc="best", fontsize="small")
    axes[1].set_xlabel(axis_label(model.names[:n], units) if units else "q")
    axes[1].set_ylabel(axis_label(model.names[n:], units) if units else "q_dot")
    axes[1].set_title("phase portrait")
    axes[1].legend(loc="best", fontsize="small")
    if planar:
        ax = axes[2]
        ax.plot([0], [0], marker="+", color="black", markersize=10, linestyle="none")
        for name, p in planar:
            y_index = 2 if p.shape[1] == 3 else 1
            ax.plot(p[:, 0], p[:, y_index], label=name, linewidth=1.0)
            ax.plot(p[-1, 0], p[-1, y_index], marker="o", color=ax.lines[-1].get_color())
        three = any(p.shape[1] == 3 for _, p in planar)
        ax.set_title("paths (x, z)" if three else "paths")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(loc="best", fontsize="small")
    figure.suptitle(system.title or system.name)
    if path is None:
        plt.show()
        return
    try:
        buffer = io.BytesIO()
        figure.savefig(buffer, format=Path(path).suffix.lstrip(".").lower() or "png", dpi=110)
        write_bytes(path, buffer.getvalue())
    except (OSError, ValueError) as error:
        raise InputError(Location(path), f"cannot write the plot: {error}") from None
    finally:
        plt.close(figure)


# -- 3-D bodies drawn as their body axes ---------------------------------------------------------
#: Cabinet (oblique) projection of fixed-frame (x, y, z) onto the page: x to the right, z up,
#: y receding at 45° at half length. Used by the plot and the animation page alike.
OBLIQUE = ((1.0, 0.5 * math.cos(math.pi / 4), 0.0), (0.0, 0.5 * math.sin(math.pi / 4), 1.0))
AXIS_COLORS = ("#d62728", "#2ca02c", "#1f77b4")  # body x, y, z


def oblique(points: Any) -> Any:
    """The page coordinates (…, 2) of fixed-frame points or vectors (…, 3), by :data:`OBLIQUE`."""
    import numpy as np

    return np.asarray(points, dtype=float) @ np.asarray(OBLIQUE).T


@dataclass(frozen=True)
class BodyFrames:
    """A 3-D body along a trajectory: its centre of mass and rotation at sampled times."""

    name: str
    centre: Any  # (N, 3) centre of mass at every sample
    samples: Any  # (k,) indices of the sampled times
    rotation: Any  # (k, 3, 3) R at the sampled times, columns the body axes
    length: float  # length the axes are drawn with

    def segments(self) -> Any:
        """(k, 3, 2, 2): for each sampled time and body axis, the projected segment's two ends."""
        import numpy as np

        start = oblique(self.centre[self.samples])  # (k, 2)
        ends = start[:, None, :] + self.length * oblique(np.swapaxes(self.rotation, 1, 2))
        return np.stack([np.broadcast_to(start[:, None, :], ends.shape), ends], axis=2)


def body_axes(result: Result, count: int = 3) -> list[BodyFrames]:
    """Each 3-D body's centre path and rotation at ``count`` evenly spread sample times."""
    import numpy as np
    import sympy as sp

    from .rigid3d import rotation_matrices

    model = result.model
    system = model.derivation.system
    rotations = rotation_matrices(system)
    if not rotations:
        return []
    s = system.state
    args = (s.time, *s.q, *s.qd)
    values = {p.symbol: model.parameters[p.name] for p in system.parameters
              if p.name in model.parameters}  # fmt: skip
    samples = np.unique(np.linspace(0, len(result.t) - 1, count).round().astype(int))
    positions = model.positions(result.t, result.y)
    out = []
    for body, centre in zip(system.bodies, positions, strict=True):
        if body.name not in rotations:
            continue
        entries = [sp.sympify(e).xreplace(values) for e in rotations[body.name]]
        function = sp.lambdify(args, entries, modules="numpy", cse=limits.cse_allowed(entries))
        t = result.t[samples]
        raw = function(t, *result.y[samples].T)
        flat = np.stack([np.broadcast_to(np.asarray(r, dtype=float), t.shape) for r in raw])
        rotation = flat.T.reshape(len(samples), 3, 3)
        centre = np.broadcast_to(np.asarray(centre, dtype=float), (len(result.t), 3))
        reach = float(np.max(np.linalg.norm(centre, axis=1)))
        extent = float(np.max(np.ptp(centre, axis=0)))
        size = max(reach, extent)
        out.append(
            BodyFrames(body.name, centre, samples, rotation, 0.5 * size if size > 1e-9 else 1.0)
        )
    return out


def draw_body_axes(ax: Any, frames: list[BodyFrames]) -> None:
    """The centre paths and body axes (faded at earlier times) in oblique projection."""
    ax.plot([0], [0], marker="+", color="black", markersize=10, linestyle="none")
    for frame in frames:
        path = oblique(frame.centre)
        ax.plot(path[:, 0], path[:, 1], color="0.5", linewidth=0.8, label=f"{frame.name} centre")
        segments = frame.segments()
        k = len(segments)
        for i, axes_at in enumerate(segments):
            alpha = 0.25 + 0.75 * (i + 1) / k
            for axis, (a, b) in enumerate(axes_at):
                label = f"{frame.name} body {'xyz'[axis]}" if i == k - 1 else None
                ax.plot([a[0], b[0]], [a[1], b[1]], color=AXIS_COLORS[axis], alpha=alpha,
                        linewidth=1.8, label=label)  # fmt: skip
    ax.set_title("body axes (oblique x, y, z)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize="small")
