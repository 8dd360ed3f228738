"""Simulation against closed-form motions and numbers worked out by hand.

What is checked, and against what:

- the time grid: its endpoints, spacing and length, written out by hand, and its refusals;
- ``relative_drift``: small arrays whose drift is computed by hand;
- ``simulate`` on motions known in closed form: the harmonic oscillator x = x0 cos ωt, a
  projectile (uniform motion across, free fall down), a bead sliding down a 45° line (a
  holonomic constraint, ẍ = ÿ = −g/2), the same line as a velocity constraint, and a runaway
  ẍ = x³ whose blow-up time is the complete elliptic integral K(1/2); the energy and the
  conserved momentum constant to the tolerance; the integrator's step and evaluation counts
  against SciPy's ``solve_ivp`` called here on a right-hand side written by hand;
- the compiled backend: DOP853 in C takes SciPy's steps (the same count and states), the other
  methods go through SciPy;
- the body axes of a 3-D body turning at a constant rate: R = R_z(φ) R_x(α) and the drawing
  length by hand, and the oblique projection of the unit vectors by hand.

Everything is small (one or two coordinates, a few seconds of model time), so the file runs in a
few seconds: mutation testing runs it against every mutant of ``simulate``.
"""

from __future__ import annotations

import functools
import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.special import ellipk

from lagrange_cli import numeric
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import parse_system
from lagrange_cli.simulate import (
    BodyFrames,
    body_axes,
    oblique,
    relative_drift,
    simulate,
    time_grid,
)

pytestmark = pytest.mark.core

# m ẍ = −k x with m = 2, k = 8: ω = √(k/m) = 2, x = x0 cos 2t, ẋ = −2 x0 sin 2t,
# E = ½ k x0² = 1 for x0 = 0.5.
OSCILLATOR = """\
name: oscillator
coordinates: [x]
parameters: {m: {value: 2}, k: {value: 8}}
particles: {p: {mass: m, position: [x]}}
potential: k*x**2/2
initial: {x: 0.5}
"""

# U = m g z: ẍ = 0, z̈ = −g. x is cyclic: p_x = m ẋ is conserved, and so is E.
PROJECTILE = """\
name: projectile
coordinates: [x, z]
parameters: {m: {value: 2}, g: {value: 9.81}}
particles: {p: {mass: m, position: [x, z]}}
potential: m*g*z
initial: {x: 0, z: 10, x_dot: 3, z_dot: 4}
"""

# A bead on the line x = y under gravity along −y. With the multiplier λ of x − y = 0:
# m ẍ = λ, m ÿ = −m g − λ, and ẍ = ÿ, so ẍ = ÿ = −g/2 and λ = −m g/2.
# From rest at x0 = y0 + c the constraint value c is kept: x − y = c for all t.
INCLINE = """\
name: incline
coordinates: [x, y]
parameters: {m: {value: 1}, g: {value: 9.81}}
particles: {p: {mass: m, position: [x, y]}}
potential: m*g*y
constraints: [x - y]
initial: {x: 0, y: 0}
"""

# The same line as a velocity constraint ẋ − ẏ = 0: again ẍ = ÿ = −g/2.
GUIDED = """\
name: guided
coordinates: [x, y]
parameters: {m: {value: 1}, g: {value: 9.81}}
particles: {p: {mass: m, position: [x, y]}}
potential: m*g*y
velocity_constraints: [x_dot - y_dot]
initial: {x: 0, y: 0, x_dot: 1, y_dot: 1}
"""

# ẍ = x³ from x = 1 at rest: ½ẋ² = (x⁴ − 1)/4, so x reaches infinity at
# t* = ∫₁^∞ dx / √((x⁴ − 1)/2) = K(1/2) = 1.854075 (K of parameter m = 1/2).
RUNAWAY = """\
name: runaway
coordinates: [x]
parameters: {m: {value: 1}}
particles: {p: {mass: m, position: [x]}}
potential: -x**4/4
initial: {x: 1}
"""

# T = ½ m x² ẋ²: the mass m x² vanishes at x = 0, where the motion starts.
DEGENERATE = """\
name: degenerate
coordinates: [x]
parameters: {m: {value: 1}}
kinetic: m*x**2*x_dot**2/2
potential: x**2/2
initial: {x: 0}
"""

# A bob and three 3-D bodies turning together about the vertical at φ̇ = 1 (no forces: φ = t).
# The arm is tilted by the fixed angle α about its own x axis: R = R_z(φ) R_x(α) R_z(0);
# the hub sits at the origin, the pin at 1e-9 from it.
ROTOR = """\
name: rotor
coordinates: [phi]
parameters:
  m: {value: 1}
  a: {value: 0.4}
  h: {value: 0.6}
  alpha: {value: 0.3}
  I: {value: 0.2}
  e: {value: 1.0e-9}
particles:
  bob: {mass: m, position: [a*cos(phi), a*sin(phi), -a]}
rigid_bodies:
  arm:
    mass: m
    position: [a*cos(phi), a*sin(phi), h]
    orientation: {sequence: ZXZ, angles: [phi, alpha, 0]}
    inertia: [I, I, I]
  hub:
    mass: m
    position: [0, 0, 0]
    orientation: {sequence: ZXZ, angles: [phi, 0, 0]}
    inertia: [I, I, I]
  pin:
    mass: m
    position: [e, 0, 0]
    orientation: {sequence: ZXZ, angles: [phi, 0, 0]}
    inertia: [I, I, I]
initial: {phi: 0, phi_dot: 1}
"""


@functools.cache
def derivation(text: str, solve: str = "auto") -> Derivation:
    name = text.split("\n", 1)[0].removeprefix("name: ")
    return derive(parse_system(text, f"{name}.yaml"), solve=solve)


def model_of(text: str, solve: str = "auto", backend: str = "numpy") -> numeric.Model:
    d = derivation(text, solve)
    return numeric.build_model(d, numeric.resolve_parameters(d.system, ()), backend=backend)


def error_of(excinfo: pytest.ExceptionInfo[InputError]) -> tuple[str, str]:
    (diagnostic,) = excinfo.value.diagnostics
    return diagnostic.location.file, diagnostic.message


# -- the time grid -------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("t_end", "dt", "expected"),
    [
        (1.0, 0.25, [0.0, 0.25, 0.5, 0.75, 1.0]),  # a whole number of steps
        (0.5, 0.5, [0.0, 0.5]),  # one step, both below 1
        (1.0, 0.3, [0.0, 0.3, 0.6, 0.9, 1.0]),  # not whole: a short last step of 0.1
        (0.3, 0.1, [0.0, 0.1, 0.2, 0.3]),  # 0.3/0.1 = 2.9999999999999996 counts as 3 steps
        (2.5, 1.0, [0.0, 1.0, 2.0, 2.5]),
    ],
)
def test_time_grid_runs_from_zero_to_t_end_in_steps_of_dt(
    t_end: float, dt: float, expected: list[float]
) -> None:
    grid = time_grid(t_end, dt)
    assert grid[0] == 0.0 and grid[-1] == t_end
    np.testing.assert_allclose(grid, expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("t_end", "dt", "samples"),
    [
        # the count t_end/dt is whole when within 1e-9 of an integer (relative above 1):
        (10.000000003, 0.01, 1001),  # 1000.0000003 steps: whole
        (10.00000003, 0.01, 1002),  # 1000.000003 steps: 1000 of dt, then one of 3e-8
        (1.0 + 5e-10, 1.0, 2),  # 1 + 5e-10 steps: whole
        (1.0 + 1.5e-9, 1.0, 3),  # 1 + 1.5e-9: not
    ],
)
def test_time_grid_rounds_a_nearly_whole_count_of_steps(
    t_end: float, dt: float, samples: int
) -> None:
    grid = time_grid(t_end, dt)
    assert len(grid) == samples
    assert grid[-1] == t_end
    np.testing.assert_allclose(np.diff(grid)[:-1], dt, rtol=1e-6)


def test_time_grid_ends_at_t_end_when_it_is_far_below_dt() -> None:
    # t_end / dt = 1e-10 rounds to zero steps: the grid is still the two points 0 and t_end
    grid = time_grid(1e-12, 0.01)
    assert list(grid) == [0.0, 1e-12]


def test_time_grid_takes_up_to_ten_million_steps() -> None:
    grid = time_grid(10_000_000.0, 1.0)
    assert len(grid) == 10_000_001 and grid[-1] == 10_000_000.0
    with pytest.raises(InputError) as excinfo:
        time_grid(10_000_001.0, 1.0)
    assert error_of(excinfo) == ("--dt", "10000001 samples are too many: raise --dt")


@pytest.mark.parametrize("t_end", [0.0, -1.0, math.inf, -math.inf, math.nan])
def test_time_grid_refuses_an_end_time_that_is_not_positive(t_end: float) -> None:
    with pytest.raises(InputError) as excinfo:
        time_grid(t_end, 0.1)
    assert error_of(excinfo) == ("--t-end", f"the end time must be positive, not {t_end:g}")


@pytest.mark.parametrize("dt", [0.0, -0.5, math.inf, math.nan])
def test_time_grid_refuses_a_step_that_is_not_positive(dt: float) -> None:
    with pytest.raises(InputError) as excinfo:
        time_grid(1.0, dt)
    assert error_of(excinfo) == ("--dt", f"the output step must be positive, not {dt:g}")


# -- relative drift --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("values", "drift"),
    [
        ([2.0, 2.5, 1.0], 0.5),  # max |v − 2| = 1, over |v(0)| = 2
        ([-4.0, -3.0, -5.0], 0.25),  # 1 / 4: the scale is |v(0)|
        ([3.0, 3.0, 3.0], 0.0),
        ([0.0, 0.5, -0.25], 0.5),  # v(0) = 0: over max(max |v|, 1) = 1
        ([0.0, 3.0, -4.0], 1.0),  # over max |v| = 4
        ([1e-13, 2.0, 1e-13], 1.0),  # |v(0)| below 1e-12 counts as zero: (2 − 1e-13)/2
        ([1e-12, 2e-12], 1.0),  # |v(0)| = 1e-12 is a scale: 1e-12/1e-12
    ],
)
def test_relative_drift_by_hand(values: list[float], drift: float) -> None:
    assert relative_drift(np.array(values)) == pytest.approx(drift, rel=1e-12)


# -- simulate: closed-form motions -------------------------------------------------------------
def test_harmonic_oscillator_follows_x0_cos_omega_t() -> None:
    model = model_of(OSCILLATOR)
    result = simulate(model, [0.5, 0.0], 3.0, 0.1)
    t = result.t
    np.testing.assert_array_equal(t, time_grid(3.0, 0.1))
    assert result.y.shape == (31, 2)
    assert result.y[0].tolist() == [0.5, 0.0]
    np.testing.assert_allclose(result.y[:, 0], 0.5 * np.cos(2 * t), rtol=0, atol=1e-10)
    np.testing.assert_allclose(result.y[:, 1], -np.sin(2 * t), rtol=0, atol=1e-10)
    # E = ½ m ẋ² + ½ k x² = ½ k x0² = 1 at every sample; h = E here
    np.testing.assert_allclose(result.energy, 1.0, rtol=0, atol=1e-10)
    assert list(result.conserved) == ["h"]
    np.testing.assert_allclose(result.conserved["h"], 1.0, rtol=0, atol=1e-10)
    assert result.energy_drift is not None and result.energy_drift < 1e-9
    assert result.energy_drift == relative_drift(result.energy)
    assert result.conserved_drift == {"h": relative_drift(result.conserved["h"])}
    assert result.constraint_drift is None
    assert result.velocity_constraint_drift == ()
    assert result.messages == ()


def test_integrator_counts_match_scipy_on_the_hand_written_right_hand_side() -> None:
    # ẍ = −4 x, the oscillator written by hand; default DOP853 at rtol 1e-11, atol 1e-12
    def rhs(t: float, y: list[float]) -> list[float]:
        return [y[1], -4.0 * y[0]]

    model = model_of(OSCILLATOR)
    for method, rtol, atol in [("DOP853", 1e-11, 1e-12), ("RK45", 1e-8, 1e-10)]:
        if method == "DOP853":
            result = simulate(model, [0.5, 0.0], 3.0, 0.1)
        else:
            result = simulate(model, [0.5, 0.0], 3.0, 0.1, method=method, rtol=rtol, atol=atol)
        expected = solve_ivp(
            rhs, (0.0, 3.0), [0.5, 0.0], method=method, rtol=rtol, atol=atol, dense_output=True
        )
        assert (result.method, result.rtol, result.atol) == (method, rtol, atol)
        assert result.steps == len(expected.t) - 1
        assert result.evaluations == expected.nfev
        np.testing.assert_allclose(result.y, expected.sol(result.t).T, rtol=0, atol=1e-14)


def test_default_span_is_ten_seconds_in_steps_of_a_hundredth() -> None:
    result = simulate(model_of(OSCILLATOR), [0.5, 0.0])
    assert len(result.t) == 1001 and result.t[-1] == 10.0
    assert result.t[1] == pytest.approx(0.01, abs=1e-15)
    assert result.y[-1, 0] == pytest.approx(0.5 * math.cos(20.0), abs=1e-9)


def test_projectile_moves_uniformly_across_and_falls_freely() -> None:
    m, g = 2.0, 9.81
    result = simulate(model_of(PROJECTILE), [0.0, 10.0, 3.0, 4.0], 2.0, 0.25)
    t = result.t
    expected = np.column_stack([3 * t, 10 + 4 * t - g * t**2 / 2, 3 + 0 * t, 4 - g * t])
    np.testing.assert_allclose(result.y, expected, rtol=0, atol=1e-10)
    # E = ½ m (3² + 4²) + m g 10 = 25 + 196.2; p_x = m ẋ = 6
    assert set(result.conserved) == {"h", "p_x"}
    np.testing.assert_allclose(result.energy, 25 + m * g * 10, rtol=1e-13)
    np.testing.assert_allclose(result.conserved["h"], 25 + m * g * 10, rtol=1e-13)
    np.testing.assert_allclose(result.conserved["p_x"], 6.0, rtol=1e-13)
    assert result.conserved_drift["p_x"] < 1e-12
    assert result.energy_drift is not None and result.energy_drift < 1e-12


def test_bead_on_a_line_slides_at_half_g_and_keeps_its_constraint() -> None:
    g = 9.81
    model = model_of(INCLINE)
    result = simulate(model, [0.0, 0.0, 0.0, 0.0], 1.0, 0.25)
    t = result.t
    fall = -g * t**2 / 4
    np.testing.assert_allclose(result.y[:, 0], fall, rtol=0, atol=1e-10)
    np.testing.assert_allclose(result.y[:, 1], fall, rtol=0, atol=1e-10)
    assert result.constraint_drift is not None and result.constraint_drift < 1e-12
    assert result.messages == ()


def test_an_initial_constraint_violation_is_reported_and_kept() -> None:
    g = 9.81
    model = model_of(INCLINE)
    result = simulate(model, [0.1, 0.0, 0.0, 0.0], 1.0, 0.25)
    assert result.messages == (
        "the initial state violates a constraint by 0.1; the motion keeps the violation"
        " (choose initial values that satisfy every constraint)",
    )
    # ẍ = ÿ still: x − y = 0.1 throughout
    np.testing.assert_allclose(result.y[:, 0] - result.y[:, 1], 0.1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.y[:, 1], -g * result.t**2 / 4, rtol=0, atol=1e-10)
    assert result.constraint_drift == pytest.approx(0.1, abs=1e-12)
    # a violation at the level of rounding is not worth a message
    assert simulate(model, [1e-8, 0.0, 0.0, 0.0], 0.5, 0.25).messages == ()


#: A mass on a line that moves at speed v: y − v t = 0 holds at t = 0 for y = 0 only.
MOVING_LINE = """\
name: moving_line
coordinates: [x, y]
parameters: {m: {value: 1}, v: {value: 2}}
particles: {p: {mass: m, position: [x, y]}}
constraints: [y - v*t]
"""


def test_a_moving_constraint_is_checked_at_t_zero() -> None:
    model = model_of(MOVING_LINE)
    assert simulate(model, [0.0, 0.0, 0.0, 2.0], 1.0, 0.25).messages == ()
    assert simulate(model, [0.0, 0.1, 0.0, 2.0], 1.0, 0.25).messages == (
        "the initial state violates a constraint by 0.1; the motion keeps the violation"
        " (choose initial values that satisfy every constraint)",
    )


#: ẍ = x³ from x = 1 at rest: ẋ²/2 − x⁴/4 = −1/4, so x reaches infinity at
#: T = √2 ∫₁^∞ dx/√(x⁴ − 1) = K(1/√2) = 1.854075 (K of modulus k, SciPy's ellipk(k²)).
BLOW_UP = """\
name: blow_up
coordinates: [x]
kinetic: x_dot**2/2
potential: -x**4/4
"""


def test_a_motion_that_blows_up_stops_where_it_does_without_a_warning() -> None:
    # the overflow on the way is the solver's business: no RuntimeWarning reaches the user
    blow_up = float(ellipk(0.5))
    assert f"{blow_up:g}" == "1.85407"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(InputError) as caught:
            simulate(model_of(BLOW_UP), [1.0, 0.0], 5.0, 0.1, method="RK45")
    assert error_of(caught) == (
        "blow_up.yaml",
        "the integration stopped at t = 1.85407: Required step size is less than spacing"
        " between numbers.",
    )


def test_a_velocity_constraint_holds_along_the_motion() -> None:
    g = 9.81
    result = simulate(model_of(GUIDED), [0.0, 0.0, 1.0, 1.0], 1.0, 0.25)
    t = result.t
    np.testing.assert_allclose(result.y[:, 0], t - g * t**2 / 4, rtol=0, atol=1e-10)
    np.testing.assert_allclose(result.y[:, 1], t - g * t**2 / 4, rtol=0, atol=1e-10)
    assert result.messages == ()
    (drift,) = result.velocity_constraint_drift
    assert drift < 1e-12
    assert result.constraint_drift is None


def test_rounded_initial_velocities_are_projected_onto_the_velocity_constraint() -> None:
    # ẋ − ẏ = −1e-8: beyond rounding (1e-9 of the speed) but not a real violation. The
    # smallest change in the metric M = m·1 moves both velocities by half of it, to 1 + 5e-9.
    result = simulate(model_of(GUIDED), [0.0, 0.0, 1.0, 1.0 + 1e-8], 1.0, 0.25)
    (message,) = result.messages
    assert message.startswith("the initial velocities were off the velocity constraints by")
    np.testing.assert_allclose(result.y[0, 2:], [1 + 5e-9, 1 + 5e-9], rtol=0, atol=1e-15)
    np.testing.assert_allclose(result.y[:, 2] - result.y[:, 3], 0.0, rtol=0, atol=1e-14)
    (drift,) = result.velocity_constraint_drift
    assert drift < 1e-14


def test_a_runaway_stops_at_the_blow_up_time_with_a_message() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # overflow on the way is not the user's business
        with pytest.raises(InputError) as excinfo:
            simulate(model_of(RUNAWAY), [1.0, 0.0], 3.0, 0.5)
    where, message = error_of(excinfo)
    assert where == "runaway.yaml"
    assert message.startswith(f"the integration stopped at t = {ellipk(0.5):g}: ")
    assert message.endswith("Required step size is less than spacing between numbers.")


@pytest.mark.parametrize(
    ("solve", "message"),
    [
        (
            "auto",
            "the right-hand side could not be evaluated (float division by zero): the motion"
            " reached a singular state",
        ),
        ("never", "the mass matrix became singular during the simulation"),
    ],
)
def test_a_vanishing_mass_is_reported_where_the_motion_starts(solve: str, message: str) -> None:
    with pytest.raises(InputError) as excinfo:
        simulate(model_of(DEGENERATE, solve), [0.0, 0.0], 1.0, 0.5)
    assert error_of(excinfo) == ("degenerate.yaml", message)


# -- the compiled backend -------------------------------------------------------------------------
@pytest.fixture
def compiled(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from lagrange_cli.compiled import compiler

    if compiler() is None:
        pytest.skip("no C compiler")
    monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(tmp_path / "cache"))


@pytest.mark.usefixtures("compiled")
def test_compiled_dop853_takes_scipys_steps_and_other_methods_use_scipy(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def rhs(t: float, y: list[float]) -> list[float]:
        return [y[1], -4.0 * y[0]]

    model = model_of(OSCILLATOR, backend="c")
    assert model.backend == "c"
    integrate = model.library.integrate
    calls: list[str] = []

    def spy(*args: Any) -> Any:
        calls.append(method)
        return integrate(*args)

    monkeypatch.setattr(model.library, "integrate", spy)
    for method, rtol, atol in [("DOP853", 1e-11, 1e-12), ("RK23", 1e-6, 1e-9)]:
        result = simulate(model, [0.5, 0.0], 3.0, 0.1, method=method, rtol=rtol, atol=atol)
        expected = solve_ivp(
            rhs, (0.0, 3.0), [0.5, 0.0], method=method, rtol=rtol, atol=atol, dense_output=True
        )
        assert result.steps == len(expected.t) - 1
        assert result.evaluations == expected.nfev
        np.testing.assert_allclose(result.y, expected.sol(result.t).T, rtol=0, atol=1e-13)
    assert calls == ["DOP853"]  # DOP853 ran in C; RK23 is SciPy's, on the C right-hand side
    result = simulate(model, [0.5, 0.0], 3.0, 0.1)
    np.testing.assert_allclose(result.y[:, 0], 0.5 * np.cos(2 * result.t), rtol=0, atol=1e-10)


@pytest.mark.usefixtures("compiled")
def test_compiled_backend_reports_a_singular_mass_matrix_and_a_runaway() -> None:
    with pytest.raises(InputError) as excinfo:
        simulate(model_of(DEGENERATE, "never", backend="c"), [0.0, 0.0], 1.0, 0.5)
    assert error_of(excinfo) == (
        "degenerate.yaml",
        "the mass matrix became singular during the simulation",
    )
    with pytest.raises(InputError) as excinfo:
        simulate(model_of(RUNAWAY, backend="c"), [1.0, 0.0], 3.0, 0.5)
    where, message = error_of(excinfo)
    assert where == "runaway.yaml"
    assert message.startswith(f"the integration stopped at t = {ellipk(0.5):g}: ")


# -- body axes -------------------------------------------------------------------------------------
def rz(a: float) -> np.ndarray:
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


def rx(a: float) -> np.ndarray:
    return np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])


#: A ball rolling along x while its frame is turned about z at the prescribed rate w:
#: R = Rz(w t), whatever x does.
DRIVEN_TURN = """\
name: driven_turn
coordinates: [x]
parameters: {m: {value: 1}, w: {value: 0.7}, I: {value: 0.2}}
rigid_bodies:
  ball:
    mass: m
    position: [x, 0, 0]
    orientation: {sequence: ZXZ, angles: [w*t, 0, 0]}
    inertia: [I, I, I]
"""


def test_body_axes_of_a_rotation_given_in_time_by_hand() -> None:
    result = simulate(model_of(DRIVEN_TURN), [0.0, 1.0], 2.0, 0.5)  # t = 0, 0.5, …, 2
    (ball,) = body_axes(result)
    assert ball.samples.tolist() == [0, 2, 4]
    for k, index in enumerate(ball.samples):
        t = result.t[index]
        np.testing.assert_allclose(ball.rotation[k], rz(0.7 * t), rtol=0, atol=1e-12)


def test_body_axes_of_a_turning_arm_by_hand() -> None:
    a, h, alpha = 0.4, 0.6, 0.3
    result = simulate(model_of(ROTOR), [0.0, 1.0], 2 * math.pi, math.pi / 4)  # 9 samples
    np.testing.assert_allclose(result.y[:, 0], result.t, rtol=0, atol=1e-12)  # φ = t
    arm, hub, pin = body_axes(result, count=5)  # the bob, a particle, has no axes
    assert (arm.name, hub.name, pin.name) == ("arm", "hub", "pin")
    assert arm.samples.tolist() == [0, 2, 4, 6, 8]  # 5 evenly spread of 0 … 8
    for k, index in enumerate(arm.samples):
        phi = result.t[index]
        np.testing.assert_allclose(arm.rotation[k], rz(phi) @ rx(alpha), rtol=0, atol=1e-12)
        np.testing.assert_allclose(hub.rotation[k], rz(phi), rtol=0, atol=1e-12)
    expected_centre = np.column_stack([a * np.cos(result.t), a * np.sin(result.t), np.full(9, h)])
    np.testing.assert_allclose(arm.centre, expected_centre, rtol=0, atol=1e-12)
    # drawn at half the larger of the farthest reach √(a² + h²) = 0.721 and the widest
    # extent along an axis, 2a = 0.8 (x and y run from −a to a): 0.4
    assert math.hypot(a, h) < 2 * a
    assert arm.length == pytest.approx(0.4, abs=1e-12)
    # the hub stays at the origin: no size to scale by, unit length
    np.testing.assert_array_equal(hub.centre, np.zeros((9, 3)))
    assert hub.length == 1.0
    # and so has a body that stays within 1e-9 of it
    assert pin.length == 1.0
    # the default is three samples: the first, the middle and the last
    assert [f.samples.tolist() for f in body_axes(result)] == [[0, 4, 8]] * 3


def test_oblique_projection_of_the_unit_vectors() -> None:
    # cabinet projection: x to the right, z up, y receding at 45° at half length
    q = math.sqrt(2) / 4  # ½ cos 45° = ½ sin 45°
    np.testing.assert_allclose(
        oblique(np.eye(3)), [[1.0, 0.0], [q, q], [0.0, 1.0]], rtol=0, atol=1e-15
    )
    np.testing.assert_allclose(oblique([1.0, 2.0, 3.0]), [1 + 2 * q, 2 * q + 3], atol=1e-15)


def test_body_frame_segments_run_from_the_centre_along_each_body_axis() -> None:
    q = math.sqrt(2) / 4
    frames = BodyFrames(
        name="b",
        centre=np.array([[9.0, 9.0, 9.0], [1.0, 2.0, 3.0]]),
        samples=np.array([1]),
        rotation=rz(math.pi / 2)[None],  # body axes: x → Y, y → −X, z → Z
        length=2.0,
    )
    segments = frames.segments()
    assert segments.shape == (1, 3, 2, 2)
    start = [1 + 2 * q, 2 * q + 3]
    for axis in range(3):
        np.testing.assert_allclose(segments[0, axis, 0], start, atol=1e-12)
    np.testing.assert_allclose(segments[0, 0, 1], [start[0] + 2 * q, start[1] + 2 * q], atol=1e-12)
    np.testing.assert_allclose(segments[0, 1, 1], [start[0] - 2, start[1]], atol=1e-12)
    np.testing.assert_allclose(segments[0, 2, 1], [start[0], start[1] + 2], atol=1e-12)
