"""The compiled backend of ``lagrange simulate``: the C right-hand side and integrator against
the NumPy path (generated Python, SciPy's ``solve_ivp``), the cache, the fallback and the CLI.

References here are the NumPy path, which shares only the derivation with the C: the C right-hand
side solves M q̈ = F by its own Gaussian elimination (NumPy calls LAPACK), and the C integrator is
an independent transcription of DOP853 (SciPy's is Python). The physics of the trajectories is
checked against analytic references in ``test_simulate.py``.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from click.testing import CliRunner

from bench import families
from lagrange_cli import compiled, numeric
from lagrange_cli.cli import main
from lagrange_cli.errors import InputError
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.simulate import simulate

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"

needs_cc = pytest.mark.skipif(compiled.compiler() is None, reason="no C compiler")

#: explicit and mass-matrix forms, constraints (Lagrange multipliers), 3-D rigid bodies,
#: explicit time dependence and dissipation
CASES = [
    "simple_pendulum",
    "double_pendulum",
    "damped_driven_oscillator",
    "cartesian_pendulum",
    "rolling_disc_constrained",
    "atwood_machine",
    "heavy_top",
    "compound_pendulum_3d",
    "free_asymmetric_body",
    "chain_6",
]


@functools.cache
def derivation(name: str) -> Derivation:
    if name.startswith("chain_"):
        n = int(name.split("_")[1])
        return derive(parse_system(families.chain(n), f"{name}.yaml"))
    return derive(load_system(SYSTEMS / f"{name}.yaml"))


def models(name: str) -> tuple[numeric.Model, numeric.Model, list[float]]:
    d = derivation(name)
    values = numeric.resolve_parameters(d.system, needed=numeric.needed_parameters(d))
    fast = numeric.build_model(d, values, backend="c")
    slow = numeric.build_model(d, values, backend="numpy")
    return fast, slow, numeric.resolve_initial(d.system)


@needs_cc
@pytest.mark.parametrize("name", CASES)
def test_right_hand_side_agrees_with_numpy_at_random_states(name: str) -> None:
    fast, slow, y0 = models(name)
    assert fast.backend == "c" and fast.library is not None
    assert slow.backend == "numpy" and slow.library is None
    rng = np.random.default_rng(7)
    n = len(y0)
    for _ in range(25):
        y = np.asarray(y0) + rng.uniform(-0.5, 0.5, n)
        t = float(rng.uniform(0, 5))
        a = np.asarray(fast.rhs(t, y))
        b = np.asarray(slow.rhs(t, y))
        assert a.shape == (n,)
        assert np.all(np.isfinite(b))
        assert np.linalg.norm(a - b) <= 1e-12 * np.linalg.norm(b)
        # a fresh array per call: SciPy keeps the previous derivative while asking for the next
        assert fast.rhs(t, y) is not fast.rhs(t, y)


@needs_cc
@pytest.mark.parametrize("name", CASES)
def test_trajectory_energy_and_constraints_agree_with_solve_ivp(name: str) -> None:
    fast, slow, y0 = models(name)
    t_end = 2.0 if name == "chain_6" else 5.0
    a = simulate(fast, y0, t_end, 0.01)
    b = simulate(slow, y0, t_end, 0.01)
    assert a.y.shape == b.y.shape == (len(b.t), len(y0))
    np.testing.assert_array_equal(a.t, b.t)
    scale = np.max(np.abs(b.y), axis=0) + 1.0
    # both integrate at rtol 1e-11, atol 1e-12: far inside 1e-7 over a few seconds
    assert np.max(np.abs(a.y - b.y) / scale) < 1e-7
    assert np.max(np.abs(a.energy - b.energy)) < 1e-7 * (np.max(np.abs(b.energy)) + 1)
    # the same method with the same step control: the same steps, within one or two
    assert abs(a.steps - b.steps) <= 2
    if b.energy_drift is None:
        assert a.energy_drift is None
    else:
        assert a.energy_drift is not None and a.energy_drift < 1e-8
    if b.constraint_drift is None:
        assert a.constraint_drift is None
    else:
        assert a.constraint_drift is not None and a.constraint_drift < 1e-8
        np.testing.assert_allclose(
            a.model.constraints(a.t, a.y), slow.constraints(a.t, a.y), atol=1e-12
        )


@needs_cc
def test_energy_along_a_trajectory_matches_numpy_to_rounding() -> None:
    fast, slow, y0 = models("heavy_top")
    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 50)
    Y = np.asarray(y0) + rng.uniform(-1, 1, (50, len(y0)))
    np.testing.assert_allclose(fast.energy(t, Y), slow.energy(t, Y), rtol=1e-12, atol=1e-12)


@needs_cc
def test_other_methods_call_the_compiled_right_hand_side_through_solve_ivp() -> None:
    fast, slow, y0 = models("double_pendulum")
    a = simulate(fast, y0, 3.0, 0.05, method="RK45", rtol=1e-9, atol=1e-10)
    b = simulate(slow, y0, 3.0, 0.05, method="RK45", rtol=1e-9, atol=1e-10)
    assert a.steps == b.steps and a.evaluations == b.evaluations
    assert np.max(np.abs(a.y - b.y)) < 1e-8


@needs_cc
def test_a_second_load_compiles_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(tmp_path))
    d = derivation("double_pendulum")
    values = d.system.parameter_values()
    first = compiled.load(d, values)
    libraries = sorted(tmp_path.rglob("*.so"))
    assert libraries == [first.path]
    stamp = first.path.stat().st_mtime_ns

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("compiled again")

    monkeypatch.setattr(compiled, "_build", refuse)
    monkeypatch.setattr(compiled, "c_source", refuse)
    again = compiled.load(d, {**values, "g": 1.62})  # other parameter values: the same library
    assert again.path == first.path and first.path.stat().st_mtime_ns == stamp
    y = np.array([0.3, -0.2, 0.1, 0.4])
    assert not np.allclose(again.rhs(0.0, y), first.rhs(0.0, y))  # g is passed, not baked in


@needs_cc
def test_a_damaged_library_is_rebuilt(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(tmp_path))
    d = derivation("simple_pendulum")
    command = compiled.compiler()
    assert command is not None
    key = compiled.library_key(d, command)
    path = tmp_path / "compiled" / key[:2] / f"{key}.so"
    path.parent.mkdir(parents=True)
    path.write_bytes(b"not a library")  # a library never loaded by this process
    again = compiled.load(d, d.system.parameter_values())
    assert again.path == path
    assert path.read_bytes()[:4] == b"\x7fELF"
    assert np.allclose(again.rhs(0.0, [0.5, 0.0]), [0.0, -9.81 * np.sin(0.5)])


def test_the_key_follows_the_file_and_the_form() -> None:
    d = derivation("double_pendulum")
    never = derive(d.system, solve="never")
    other = derive(parse_system(families.chain(2), "double_pendulum.yaml"))
    keys = {compiled.library_key(x, ["cc"]) for x in (d, never, other)}
    assert len(keys) == 3
    assert compiled.library_key(d, ["cc"]) != compiled.library_key(d, ["gcc"])
    fresh = derive(load_system(SYSTEMS / "double_pendulum.yaml"))  # derived again: the same key
    assert compiled.library_key(d, ["cc"]) == compiled.library_key(fresh, ["cc"])


def test_without_a_compiler_auto_falls_back_with_a_note(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CC", "no-such-compiler-here")
    d = derivation("simple_pendulum")
    values = d.system.parameter_values()
    model = numeric.build_model(d, values, backend="auto")
    assert model.backend == "numpy" and model.library is None
    assert model.notes == (
        "no C compiler found (cc or gcc; or set CC): simulating with NumPy"
        " (--backend numpy to choose it)",
    )
    with pytest.raises(InputError) as error:
        numeric.build_model(d, values, backend="c")
    assert str(error.value.diagnostics[0]) == (
        "--backend c: error: no C compiler found (cc or gcc; or set CC)"
    )


def test_a_failing_compiler_falls_back(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("CC", "false")  # runs, and fails
    d = derivation("simple_pendulum")
    model = numeric.build_model(d, d.system.parameter_values(), backend="auto")
    assert model.backend == "numpy"
    assert model.notes[0].startswith("the C compiler failed")
    assert not list(tmp_path.rglob("*.so"))


@needs_cc
def test_singular_mass_matrix_during_the_motion_is_an_input_error() -> None:
    # a bead on a rod whose inertia vanishes at r = 0: M = diag(m, m r²) is singular there
    text = (
        "coordinates: [r, phi]\n"
        "parameters: {m: {value: 1}}\n"
        "particles: {bead: {mass: m, position: [r*cos(phi), r*sin(phi)]}}\n"
        "potential: 0\n"
        "initial: {r: 0, phi: 0}\n"
    )
    d = derive(parse_system(text, "polar.yaml"), solve="never")
    model = numeric.build_model(d, {"m": 1.0}, backend="c")
    with pytest.raises(InputError) as error:
        simulate(model, [0.0, 0.0, 0.0, 0.0], 1.0, 0.1)
    assert str(error.value.diagnostics[0]) == (
        "polar.yaml: error: the mass matrix became singular during the simulation"
    )


@needs_cc
def test_cli_backends_write_the_same_trajectory(tmp_path: Path) -> None:
    runner = CliRunner()
    out = {}
    for backend in ("c", "numpy"):
        target = tmp_path / f"{backend}.json"
        args = ["simulate", str(SYSTEMS / "double_pendulum.yaml"), "--t-end", "3"]
        result = runner.invoke(main, [*args, "--backend", backend, "-o", str(target)])
        assert result.exit_code == 0, result.output
        assert "simulated double_pendulum to t = 3" in result.stderr
        out[backend] = json.loads(target.read_text())
    assert out["c"]["columns"] == out["numpy"]["columns"]
    for column in out["c"]["columns"]:
        np.testing.assert_allclose(out["c"]["values"][column], out["numpy"]["values"][column],
                                   rtol=1e-7, atol=1e-9)  # fmt: skip


def test_cli_backend_c_without_a_compiler_is_exit_2(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CC", "no-such-compiler-here")
    runner = CliRunner()
    path = str(SYSTEMS / "simple_pendulum.yaml")
    result = runner.invoke(main, ["simulate", path, "--backend", "c", "--t-end", "1"])
    assert result.exit_code == 2
    assert result.stderr == "--backend c: error: no C compiler found (cc or gcc; or set CC)\n"
    assert result.stdout == ""
    result = runner.invoke(main, ["simulate", path, "--t-end", "1"])
    assert result.exit_code == 0
    assert result.stderr.splitlines()[0] == (
        f"{path}: warning: no C compiler found (cc or gcc; or set CC): simulating with NumPy"
        " (--backend numpy to choose it)"
    )
    assert result.stdout.startswith("t [s],theta [rad],theta_dot [rad/s],energy [J],h [J]\n")


# -- a second run of the same file: recalled without deriving (lagrange_cli.simcache) ----------
def _simulate(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, ["simulate", *args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture
def counted(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> list[str]:
    """A fresh cache, and the list of files the simulate command derived."""
    from lagrange_cli import cli_simulate

    monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(tmp_path / "cache"))
    calls: list[str] = []
    real = cli_simulate._derive

    def derive_counted(file: str, solve: str) -> Derivation:
        calls.append(file)
        return real(file, solve)

    monkeypatch.setattr(cli_simulate, "_derive", derive_counted)
    return calls


@needs_cc
def test_a_second_run_recalls_the_model_and_writes_the_same_bytes(
    counted: list[str], tmp_path: Path
) -> None:
    path = tmp_path / "chain_4.yaml"
    path.write_text(families.chain(4))
    first = _simulate(str(path), "--t-end", "2")
    second = _simulate(str(path), "--t-end", "2")
    assert counted == [str(path)]  # derived once
    assert first[0] == second[0] == 0
    assert first[1] == second[1]  # the CSV, byte for byte
    assert first[2] == second[2]  # the warning about the mass-matrix form, and the summary
    assert first[2].startswith(f"{path}: warning: the system is large")
    # plain-number overrides are recalled too, and give what a derivation gives
    recalled = _simulate(str(path), "--t-end", "1", "--set", "g=1.62", "--initial", "theta_1=-0.2")
    assert counted == [str(path)]
    derived = _simulate(str(path), "--t-end", "1", "--set", "g=1.62", "--initial", "theta_1=-0.2",
                        "--backend", "numpy")  # fmt: skip
    assert counted == [str(path)] * 2
    a = np.loadtxt(recalled[1].splitlines()[1:], delimiter=",")
    b = np.loadtxt(derived[1].splitlines()[1:], delimiter=",")
    assert a[0, 1] == -0.2
    np.testing.assert_allclose(a, b, rtol=1e-8, atol=1e-10)


@needs_cc
@pytest.mark.parametrize(
    ("extra", "code", "message"),
    [
        (["--set", "g=4*pi^2"], 0, ""),  # an expression: the safe parser reads it
        (["--set", "k=1"], 2, "--set k=1: error: 'k' is not a parameter"),
        (["--set", "m_1=-1"], 2, "--set m_1=-1: error: parameter 'm_1' is positive"),
        (["--initial", "theta_9=1"], 2, "--initial theta_9=1: error: 'theta_9' is not a"),
        (["--solve", "never"], 0, ""),  # another form: another record
    ],
)
def test_anything_but_the_plain_case_derives(
    counted: list[str], tmp_path: Path, extra: list[str], code: int, message: str
) -> None:
    path = tmp_path / "chain_2.yaml"
    path.write_text(families.chain(2))
    assert _simulate(str(path), "--t-end", "0.5")[0] == 0
    result = _simulate(str(path), "--t-end", "0.5", *extra)
    assert counted == [str(path)] * 2
    assert result[0] == code
    assert message in result[2]


@needs_cc
def test_an_edited_file_is_derived_again(counted: list[str], tmp_path: Path) -> None:
    path = tmp_path / "chain_2.yaml"
    path.write_text(families.chain(2))
    first = _simulate(str(path), "--t-end", "0.5")
    path.write_text(families.chain(2).replace("g: 9.81", "g: 1.62"))
    second = _simulate(str(path), "--t-end", "0.5")
    assert counted == [str(path)] * 2
    assert first[1] != second[1]


@needs_cc
def test_a_recalled_run_imports_no_sympy(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    path = tmp_path / "pendulum.yaml"
    path.write_text((SYSTEMS / "simple_pendulum.yaml").read_text())
    script = (
        "import sys\n"
        "from lagrange_cli.cli import main\n"
        "try:\n"
        "    main(['simulate', sys.argv[1], '--t-end', '1', '-o', sys.argv[2]])\n"
        "except SystemExit:\n"
        "    pass\n"
        "print('sympy' in sys.modules)\n"
    )
    env = {**os.environ, "LAGRANGE_CACHE_DIR": str(tmp_path / "cache"),
           "PYTHONPATH": str(ROOT)}  # fmt: skip
    runs = []
    for i in range(2):
        out = tmp_path / f"run{i}.csv"
        done = subprocess.run([sys.executable, "-c", script, str(path), str(out)], env=env,
                              capture_output=True, text=True, timeout=300, check=True)  # fmt: skip
        runs.append(done.stdout.strip().splitlines()[-1])
    assert runs == ["True", "False"]
    assert (tmp_path / "run0.csv").read_bytes() == (tmp_path / "run1.csv").read_bytes()


@needs_cc
def test_a_recalled_model_that_falls_short_derives(
    counted: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from lagrange_cli import simulate as sim

    path = tmp_path / "chain_2.yaml"
    path.write_text(families.chain(2))
    first = _simulate(str(path), "--t-end", "0.5")
    real = sim.simulate

    def needs_a_derivation(model: Any, *args: Any, **kwargs: Any) -> Any:
        if not isinstance(model, numeric.Model):
            raise AttributeError("'_System' object has no attribute 'bodies'")
        return real(model, *args, **kwargs)

    monkeypatch.setattr(sim, "simulate", needs_a_derivation)
    second = _simulate(str(path), "--t-end", "0.5")
    assert counted == [str(path)] * 2
    assert first == second
