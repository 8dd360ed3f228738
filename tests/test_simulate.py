"""``lagrange simulate``: accuracy against analytic and independent references, and the CLI.

References: the exact pendulum period 4 √(l/g) K(sin²(θ0/2)) (complete elliptic integral of
the first kind); the damped driven oscillator integrated from a hand-written right-hand side;
energy conservation of the elastic pendulum; the Cartesian pendulum's constraint.
"""

from __future__ import annotations

import functools
import json
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from scipy.integrate import solve_ivp
from scipy.special import ellipk

from lagrange_cli import numeric
from lagrange_cli import simulate as sim
from lagrange_cli.cli import main
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.simulate import Result, simulate

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"


@functools.cache
def derivation(name: str, solve: str = "auto") -> Derivation:
    return derive(load_system(SYSTEMS / f"{name}.yaml"), solve=solve)


def run(
    name: str,
    t_end: float = 10.0,
    dt: float = 0.01,
    solve: str = "auto",
    sets: tuple[str, ...] = (),
    initial: tuple[str, ...] = (),
) -> Result:
    d = derivation(name, solve)
    values = numeric.resolve_parameters(d.system, sets, needed=numeric.needed_parameters(d))
    model = numeric.build_model(d, values)
    return simulate(model, numeric.resolve_initial(d.system, initial), t_end, dt)


def test_elastic_pendulum_conserves_energy_over_10_s() -> None:
    result = run("elastic_pendulum")
    assert result.t[-1] == 10.0
    assert result.energy_drift is not None
    assert result.energy_drift < 1e-8
    # the motion is not trivial: the spring stretches and the angle swings through zero
    assert np.ptp(result.y[:, 0]) > 0.3
    assert result.y[:, 1].min() < 0 < result.y[:, 1].max()


@pytest.mark.parametrize("theta0", [0.1, 0.5])
def test_simple_pendulum_period_matches_elliptic_integral(theta0: float) -> None:
    g, length = 9.81, 1.0
    period = 4 * math.sqrt(length / g) * ellipk(math.sin(theta0 / 2) ** 2)
    periods = 5
    result = run(
        "simple_pendulum", t_end=periods * period, dt=period / 50, initial=(f"theta={theta0!r}",)
    )
    assert result.t[-1] == pytest.approx(periods * period, abs=1e-15)
    # At a whole number of periods the pendulum is back at its turning point. Near it
    # theta_dot(t) ≈ theta_ddot0 (t − t_turn), so the measured period error is:
    theta_ddot0 = -(g / length) * math.sin(theta0)
    error = result.y[-1, 1] / theta_ddot0 / periods
    assert abs(error) / period < 1e-6
    assert result.y[-1, 0] == pytest.approx(theta0, abs=1e-8)
    # the small-angle formula is not what we match: it is off by about theta0²/16
    small_angle = 2 * math.pi * math.sqrt(length / g)
    assert abs(small_angle - period) / period > theta0**2 / 20


def test_damped_driven_oscillator_matches_hand_written_rhs() -> None:
    # m x'' + c x' + k x = F0 cos(w t): forces, dissipation and explicit time dependence
    m, k, c, f0, w = 1.0, 4.0, 0.4, 1.0, 1.8
    result = run("damped_driven_oscillator", t_end=20.0, dt=0.1)

    def reference(t: float, y: list[float]) -> list[float]:
        return [y[1], (f0 * math.cos(w * t) - c * y[1] - k * y[0]) / m]

    expected = solve_ivp(
        reference, (0, 20), [0.0, 0.0], t_eval=result.t, rtol=1e-12, atol=1e-13, method="DOP853"
    ).y.T
    assert np.max(np.abs(result.y - expected)) < 1e-8
    assert result.energy_drift is None
    assert result.summary().endswith(
        "energy not conserved (dissipation, forces or explicit time dependence)"
    )


def test_constrained_pendulum_keeps_its_constraint_and_swings_like_a_pendulum() -> None:
    result = run("cartesian_pendulum", t_end=5.0, dt=0.05)
    assert result.constraint_drift is not None
    assert result.constraint_drift < 1e-8
    assert result.energy_drift is not None and result.energy_drift < 1e-8
    theta = np.arctan2(result.y[:, 0], -result.y[:, 1])
    theta0 = math.atan2(0.6, 0.8)
    pendulum = run("simple_pendulum", t_end=5.0, dt=0.05, initial=(f"theta={theta0!r}",))
    assert np.max(np.abs(theta - pendulum.y[:, 0])) < 1e-8


@pytest.mark.parametrize("name", ["double_pendulum", "cartesian_pendulum", "kapitza_pendulum"])
def test_mass_matrix_form_matches_explicit_accelerations(name: str) -> None:
    explicit = run(name, t_end=2.0, dt=0.1)
    numeric_solve = run(name, t_end=2.0, dt=0.1, solve="never")
    assert numeric_solve.model.mode == "solve"
    assert explicit.model.mode == "explicit"
    assert np.max(np.abs(explicit.y - numeric_solve.y)) < 1e-8


def test_overrides_change_the_motion() -> None:
    # a stiffer spring oscillates faster: period of the radial mode ~ 2π √(m/k)
    soft = run("elastic_pendulum", t_end=1.0, sets=("k=10",), initial=("theta=0", "l=1.5"))
    stiff = run("elastic_pendulum", t_end=1.0, sets=("k=4*pi^2*4",), initial=("theta=0", "l=1.5"))
    # with theta = 0 the motion is 1-D: l'' = g − k l / m; l(t) = g/k + (l0 − g/k) cos(√k t)
    for result, k in ((soft, 10.0), (stiff, 16 * math.pi**2)):
        t = result.t
        expected = 9.81 / k + (1.5 - 9.81 / k) * np.cos(np.sqrt(k) * t)
        assert np.max(np.abs(result.y[:, 0] - expected)) < 1e-9
        assert np.max(np.abs(result.y[:, 1])) == 0.0


def test_missing_velocity_defaults_to_zero_and_missing_coordinate_is_an_error() -> None:
    system = parse_system(
        "coordinates: [x, y]\nparameters: {m: {value: 2}}\n"
        "particles: {p: {mass: m, position: [x, y]}}\ninitial: {x: 1}\n",
        "two.yaml",
    )
    with pytest.raises(Exception) as error:
        numeric.resolve_initial(system)
    assert str(error.value) == (
        "two.yaml: error: initial value of coordinate 'y' is missing: give it under 'initial'"
        " in the file or use --initial y=VALUE"
    )
    assert numeric.resolve_initial(system, ["y=2", "x_dot=pi"]) == [1.0, 2.0, math.pi, 0.0]


# -- the command line ----------------------------------------------------------------------------
def invoke(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def test_cli_writes_csv_to_stdout_with_summary_on_stderr() -> None:
    code, out, err = invoke(
        "simulate", str(SYSTEMS / "simple_pendulum.yaml"), "--t-end", "1", "--dt", "0.5"
    )
    assert code == 0, err
    lines = out.splitlines()
    assert lines[0] == "t [s],theta [rad],theta_dot [rad/s],energy [J],h [J]"
    assert len(lines) == 4
    t, theta, theta_dot, energy, h = map(float, lines[1].split(","))
    assert h == energy  # h = T + U here
    assert (t, theta, theta_dot) == (0.0, 1.0, 0.0)
    assert energy == pytest.approx(-9.81 * math.cos(1.0), rel=1e-15)
    assert "simulated simple_pendulum to t = 1: 3 samples" in err
    assert "relative energy drift" in err


def test_cli_json_npz_and_plot(tmp_path: Path) -> None:
    system = str(SYSTEMS / "elastic_pendulum.yaml")
    code, out, err = invoke(
        "simulate", system, "--t-end", "2", "-o", str(tmp_path / "a.json"),
        "--plot", str(tmp_path / "p.png"),
    )  # fmt: skip
    assert code == 0, err
    assert out == ""
    data = json.loads((tmp_path / "a.json").read_text())
    assert data["columns"] == ["t", "l", "theta", "l_dot", "theta_dot", "energy", "h"]
    assert len(data["values"]["t"]) == 201
    assert data["parameters"] == {"m": 1.0, "g": 9.81, "k": 40.0}
    assert data["energy_drift"] < 1e-8
    png = (tmp_path / "p.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 20_000
    code, _, err = invoke("simulate", system, "--t-end", "2", "-o", str(tmp_path / "a.npz"))
    assert code == 0, err
    with np.load(tmp_path / "a.npz") as arrays:
        assert sorted(arrays.files) == sorted(data["columns"])
        np.testing.assert_allclose(arrays["theta"], data["values"]["theta"], rtol=0, atol=0)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--set", "zeta=3"), "--set zeta=3: error: 'zeta' is not a parameter\n"),
        (("--set", "k"), "--set k: error: expected NAME=VALUE after --set, e.g. --set k=50"),
        (("--set", "k=__import__('os')"), "--set k=__import__('os'): error:"),
        (("--set", "k=-2"), "--set k=-2: error: parameter 'k' is positive, but the value is -2"),
        (
            ("--initial", "thetaa=1"),
            "--initial thetaa=1: error: 'thetaa' is not a coordinate or velocity"
            " (did you mean 'theta'?)",
        ),
        (("--t-end", "-1"), "--t-end: error: the end time must be positive, not -1"),
        (("--rtol", "0"), "--rtol: error: the tolerance must be positive, not 0"),
        (("--plot",), "--plot: error: no display to show a window: give a file"),
    ],
)
def test_cli_bad_options_exit_2(
    args: tuple[str, ...], message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    target = tmp_path / "out.csv"
    code, out, err = invoke(
        "simulate", str(SYSTEMS / "elastic_pendulum.yaml"), "-o", str(target), *args
    )
    assert code == 2
    assert out == ""
    assert err.startswith(message)
    assert not target.exists()


def test_cli_missing_parameter_value_is_named(tmp_path: Path) -> None:
    path = tmp_path / "spring.yaml"
    path.write_text(
        "coordinates: [x]\nparameters: {m: {value: 1}, k: {}}\n"
        "particles: {p: {mass: m, position: [x]}}\npotential: k*x**2/2\ninitial: {x: 1}\n"
    )
    code, _, err = invoke("simulate", str(path))
    assert code == 2
    assert err == (
        f"{path}: error: parameter 'k' has no value: give it a 'value' in the file or use"
        " --set k=VALUE\n"
    )
    code, out, err = invoke("simulate", str(path), "--set", "k=4", "--t-end", "1", "--dt", "1")
    assert code == 0, err
    assert float(out.splitlines()[-1].split(",")[1]) == pytest.approx(math.cos(2.0), abs=1e-10)


# -- units in the output (issue 7) --------------------------------------------------------------
UNITLESS_SPRING = (
    "coordinates: [x]\nparameters: {m: {value: 1}, k: {value: 4}}\n"
    "particles: {p: {mass: m, position: [x]}}\npotential: k*x**2/2\ninitial: {x: 1}\n"
)


def test_csv_header_and_json_carry_the_declared_units(tmp_path: Path) -> None:
    system = str(SYSTEMS / "elastic_pendulum.yaml")
    code, out, err = invoke("simulate", system, "--t-end", "0.5", "--dt", "0.5")
    assert code == 0, err
    assert out.splitlines()[0] == (
        "t [s],l [m],theta [rad],l_dot [m/s],theta_dot [rad/s],energy [J],h [J]"
    )
    code, _, err = invoke("simulate", system, "--t-end", "0.5", "-o", str(tmp_path / "a.json"))
    assert code == 0, err
    data = json.loads((tmp_path / "a.json").read_text())
    assert data["units"] == {
        "t": "s", "l": "m", "theta": "rad", "l_dot": "m/s", "theta_dot": "rad/s", "energy": "J",
        "h": "J",
    }  # fmt: skip
    assert data["columns"] == ["t", "l", "theta", "l_dot", "theta_dot", "energy", "h"]
    code, _, err = invoke("simulate", system, "--t-end", "0.5", "-o", str(tmp_path / "a.npz"))
    assert code == 0, err
    with np.load(tmp_path / "a.npz", allow_pickle=False) as arrays:
        assert sorted(arrays.files) == sorted(data["columns"])


def test_a_file_without_units_keeps_the_plain_header(tmp_path: Path) -> None:
    path = tmp_path / "spring.yaml"
    path.write_text(UNITLESS_SPRING)
    code, out, err = invoke("simulate", str(path), "--t-end", "1", "--dt", "1")
    assert code == 0, err
    assert out.splitlines()[0] == "t,x,x_dot,energy,h"
    assert float(out.splitlines()[-1].split(",")[1]) == pytest.approx(math.cos(2.0), abs=1e-10)
    code, _, err = invoke("simulate", str(path), "--t-end", "1", "-o", str(tmp_path / "a.json"))
    assert code == 0, err
    assert json.loads((tmp_path / "a.json").read_text())["units"] == {}


def _plotted_labels(
    result: Result, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> list[tuple[str, str]]:
    import matplotlib.pyplot as plt

    close = plt.close
    figures: list[object] = []
    monkeypatch.setattr(plt, "close", figures.append)
    sim.plot(result, str(tmp_path / "p.png"))
    assert (tmp_path / "p.png").read_bytes().startswith(b"\x89PNG")
    (figure,) = figures
    labels = [(ax.get_xlabel(), ax.get_ylabel()) for ax in figure.axes[:2]]  # type: ignore[attr-defined]
    close(figure)  # type: ignore[arg-type]
    return labels


def test_plot_axes_are_labelled_with_units(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    labels = _plotted_labels(run("elastic_pendulum", t_end=0.5, dt=0.1), tmp_path, monkeypatch)
    assert labels == [("t [s]", "l [m], θ [rad]"), ("l [m], θ [rad]", "l̇ [m/s], θ̇ [rad/s]")]


def test_plot_of_a_file_without_units_keeps_its_labels(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    d = derive(parse_system(UNITLESS_SPRING, "spring.yaml"))
    model = numeric.build_model(d, numeric.resolve_parameters(d.system, ()))
    result = simulate(model, numeric.resolve_initial(d.system, ()), 0.5, 0.1)
    assert _plotted_labels(result, tmp_path, monkeypatch) == [("t", ""), ("q", "q_dot")]


# -- 3-D bodies: the plot draws their body axes ---------------------------------------------------
def test_heavy_top_plot_draws_orthonormal_body_axes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import matplotlib.pyplot as plt

    from lagrange_cli.rigid3d import rotation_matrices
    from lagrange_cli.simulate import OBLIQUE, body_axes, plot

    result = run("heavy_top", t_end=1.0, dt=0.01)
    (frames,) = body_axes(result)
    assert frames.name == "top"
    assert frames.samples.tolist() == [0, 50, 100]

    # R at the sampled states is a rotation, and equals R(φ, θ, ψ) = R_z(φ) R_x(θ) R_z(ψ)
    # built here by hand from the sampled angles
    def rz(a: float) -> np.ndarray:
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    def rx(a: float) -> np.ndarray:
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    for k, index in enumerate(frames.samples):
        phi, theta, psi = result.y[index, :3]
        r = frames.rotation[k]
        np.testing.assert_allclose(r.T @ r, np.eye(3), rtol=0, atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_allclose(r, rz(phi) @ rx(theta) @ rz(psi), rtol=0, atol=1e-12)
        # the symmetry axis (body z) points from the tip to the centre of mass, l = 0.2
        np.testing.assert_allclose(0.2 * r[:, 2], frames.centre[index], rtol=0, atol=1e-12)
    # the segments are the projected axes, from the projected centre
    segments = frames.segments()
    projection = np.array(OBLIQUE)
    start = projection @ frames.centre[100]
    for axis in range(3):
        np.testing.assert_allclose(segments[2, axis, 0], start, atol=1e-12)
        expected = start + frames.length * projection @ frames.rotation[2][:, axis]
        np.testing.assert_allclose(segments[2, axis, 1], expected, atol=1e-12)
    assert set(rotation_matrices(result.model.derivation.system)) == {"top"}
    # the figure gets a fourth panel with the centre path and 3 × 3 axis segments
    figures: list[object] = []
    monkeypatch.setattr(plt, "close", figures.append)
    plot(result, str(tmp_path / "top.png"))
    (figure,) = figures
    panels = figure.axes  # type: ignore[attr-defined]
    assert len(panels) == 4
    assert panels[3].get_title() == "body axes (oblique x, y, z)"
    lines = panels[3].get_lines()
    assert len(lines) == 1 + 1 + 9  # the pivot mark, the centre path, the axes
    last = lines[-1].get_xydata()
    np.testing.assert_allclose(last, segments[2, 2], atol=1e-12)
    plt.close(figure)  # type: ignore[arg-type]
    # a system without 3-D bodies keeps three panels
    assert body_axes(run("elastic_pendulum", t_end=0.1)) == []
