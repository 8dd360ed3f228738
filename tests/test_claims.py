"""What the tool says about the physics is true: what is conserved, and what drifts.

References, none from the code under test: the Lorentz force and the cyclotron circle of a
charge in a magnetic field (x(t) in closed form); the Atwood machine with a massive pulley,
a = (m1 − m2) g / (m1 + m2 + I/R²) (Halliday–Resnick); the bead on a rotating parabolic wire,
(1 + 4a²r²) r̈ + 4a² r ṙ² + (2ga − ω²) r = 0, small oscillations at √(2ga − ω²); its energy
function h = T₂ − T₀ + U written out by hand.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from click.testing import CliRunner

from lagrange_cli import numeric
from lagrange_cli.animate import page
from lagrange_cli.cli import main
from lagrange_cli.conserved import conserved_quantities
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.simulate import Result, simulate

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"


def load(name: str) -> Derivation:
    return derive(load_system(SYSTEMS / f"{name}.yaml"))


def run(d: Derivation, t_end: float, dt: float = 0.01, initial: tuple[str, ...] = ()) -> Result:
    values = numeric.resolve_parameters(d.system, (), needed=numeric.needed_parameters(d))
    model = numeric.build_model(d, values)
    return simulate(model, numeric.resolve_initial(d.system, initial), t_end, dt)


def symbols(d: Derivation) -> dict[str, sp.Symbol]:
    s = d.state
    out = {p.name: p.symbol for p in d.system.parameters}
    out.update({q.name: q for q in (*s.q, *s.qd)})
    return out


# -- the new example systems, each against its textbook reference ---------------------------
def test_atwood_machine_with_a_pulley_of_inertia_I() -> None:
    d = load("atwood_massive_pulley")
    n = symbols(d)
    m1, m2, g, I, R = n["m1"], n["m2"], n["g"], n["I"], n["R"]  # noqa: E741
    assert d.accelerations is not None
    (a,) = d.accelerations.values()
    assert sp.simplify(a - (m1 - m2) * g / (m1 + m2 + I / R**2)) == 0
    assert not a.has(sp.I)
    result = run(d, 1.0)
    want = 1.0 + 0.5 * (2.0 - 1.5) * 9.81 / (2.0 + 1.5 + 0.004 / 0.01) * result.t**2
    np.testing.assert_allclose(result.y[:, 0], want, rtol=0, atol=1e-9)


def test_charged_particle_feels_the_lorentz_force_and_drifts_on_a_cycloid() -> None:
    d = load("charged_particle_magnetic")
    n = symbols(d)
    m, Q, B, E = n["m"], n["Q"], n["B"], n["E"]
    assert d.accelerations is not None
    x, y = d.state.q
    assert sp.simplify(d.accelerations[x] - Q * B * n["y_dot"] / m) == 0
    assert sp.simplify(d.accelerations[y] - (Q * E - Q * B * n["x_dot"]) / m) == 0
    result = run(d, 5.0)
    w, drift = 0.5 * 4.0 / 1.0, 2.0 / 4.0  # cyclotron frequency Q B / m, drift velocity E / B
    t = result.t
    np.testing.assert_allclose(result.y[:, 0], drift * (t - np.sin(w * t) / w), atol=1e-8)
    np.testing.assert_allclose(result.y[:, 1], drift / w * (1 - np.cos(w * t)), atol=1e-8)


def test_bead_on_rotating_parabola_equation_and_small_oscillations() -> None:
    d = load("bead_on_rotating_parabola")
    n = symbols(d)
    r, rd, a, g, w = n["r"], n["r_dot"], n["a"], n["g"], n["omega"]
    assert d.accelerations is not None
    (acc,) = d.accelerations.values()
    want = -(4 * a**2 * r * rd**2 + (2 * g * a - w**2) * r) / (1 + 4 * a**2 * r**2)
    assert sp.simplify(acc - want) == 0
    result = run(d, 10.0, 0.001, initial=("r=0.001",))
    crossings = np.where(np.diff(np.sign(result.y[:, 0])) != 0)[0]
    period = 2 * float(np.mean(np.diff(result.t[crossings])))
    assert period == pytest.approx(2 * math.pi / math.sqrt(2 * 9.81 * 2.0 - 25.0), rel=1e-4)


# -- what is conserved ------------------------------------------------------------------------
def energy_of(d: Derivation) -> object:
    (h,) = [c for c in conserved_quantities(d).quantities if c.kind == "energy"]
    return h


def test_velocity_dependent_potential_conserves_h_not_t_plus_u() -> None:
    d = load("charged_particle_magnetic")
    h = energy_of(d)
    n = symbols(d)
    by_hand = n["m"] * (n["x_dot"] ** 2 + n["y_dot"] ** 2) / 2 - n["Q"] * n["E"] * n["y"]
    assert h.equals_total_energy is False  # type: ignore[attr-defined]
    assert sp.simplify(h.expression - by_hand) == 0  # type: ignore[attr-defined]


MAGNETIC_FORCE = """\
coordinates: [x, y]
parameters: {m: 1.0, q: 0.5, B: 4.0}
particles: {p: {mass: m, position: [x, y]}}
forces: {x: q*B*y_dot, y: -q*B*x_dot}
initial: {x: 1, y: 0, x_dot: 0, y_dot: 1}
"""


def test_a_force_that_does_no_work_leaves_h_conserved() -> None:
    d = derive(parse_system(MAGNETIC_FORCE, "magnetic.yaml"))
    report = conserved_quantities(d)
    (h,) = [c for c in report.quantities if c.name == "h"]
    assert h.equals_total_energy is True
    assert "do no work" in h.reason
    assert not any(r.startswith("h is not conserved") for r in report.remarks)
    # x and y are cyclic, but a force acts on each: no momentum is claimed
    assert {c.name for c in report.quantities} == {"h"}
    result = run(d, 5.0)
    assert result.energy_drift is not None and result.energy_drift < 1e-9
    # and a force that works does spoil h
    working = MAGNETIC_FORCE.replace("q*B*y_dot,", "q*B*y_dot + q,")
    report = conserved_quantities(derive(parse_system(working, "working.yaml")))
    assert "h is not conserved: a generalized force acts on x, y" in report.remarks


def test_a_force_on_one_coordinate_spoils_only_its_momentum() -> None:
    text = """\
coordinates: [x, y]
parameters: {m: 1.0, F: 0.3}
particles: {p: {mass: m, position: [x, y]}}
forces: {x: F}
"""
    report = conserved_quantities(derive(parse_system(text, "f.yaml")))
    assert [c.name for c in report.quantities] == ["p_y"]
    assert report.remarks == (
        "p_x is not conserved: x is cyclic, but a generalized force acts on it",
        "h is not conserved: a generalized force acts on x",
    )


# -- simulate reports the drift of each conserved quantity ------------------------------------
def test_simulate_reports_the_drift_of_h_where_t_plus_u_is_not_conserved() -> None:
    d = load("bead_on_rotating_parabola")
    result = run(d, 10.0)
    assert result.energy_drift is None  # T + U is not conserved: no claim about it
    assert result.conserved_drift["h"] < 1e-8
    assert "T + U not conserved (h ≠ T + U); relative drift of h" in result.summary()
    assert "relative energy drift" not in result.summary()
    # the h column against h = m/2 ((1 + 4a²r²) ṙ² − ω² r²) + m g a r² by hand
    r, rd = result.y[:, 0], result.y[:, 1]
    h = 0.5 * ((1 + 16 * r**2) * rd**2 - 25 * r**2) + 9.81 * 2 * r**2
    np.testing.assert_allclose(result.conserved["h"], h, rtol=0, atol=1e-12)
    # T + U really does change: the motor works on the bead
    assert np.ptp(result.energy) > 0.1


def test_simulate_reports_momentum_drift_and_writes_every_column(tmp_path: Path) -> None:
    path = SYSTEMS / "kepler.yaml"
    out = tmp_path / "k.json"
    runner = CliRunner()
    result = runner.invoke(main, ["simulate", str(path), "--t-end", "2", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "relative energy drift" in result.stderr and "relative drift of p_phi" in result.stderr
    data = json.loads(out.read_text())
    assert data["columns"][-3:] == ["energy", "p_phi", "h"]
    assert set(data["conserved_drift"]) == {"p_phi", "h"}
    assert data["conserved_drift"]["p_phi"] < 1e-9
    assert data["energy_drift"] == pytest.approx(data["conserved_drift"]["h"])
    p = np.array(data["values"]["p_phi"])
    assert np.ptp(p) < 1e-9 and abs(p[0]) > 0.1
    csv = runner.invoke(main, ["simulate", str(path), "--t-end", "1", "--dt", "0.5"])
    assert csv.stdout.splitlines()[0].endswith(",energy [J],p_phi,h [J]")
    npz = tmp_path / "k.npz"
    runner.invoke(main, ["simulate", str(path), "--t-end", "1", "-o", str(npz)])
    with np.load(npz) as arrays:
        assert {"energy", "p_phi", "h"} <= set(arrays.files)


def test_energy_drift_is_not_claimed_for_a_charge_in_a_magnetic_field(tmp_path: Path) -> None:
    out = tmp_path / "c.json"
    path = SYSTEMS / "charged_particle_magnetic.yaml"
    result = CliRunner().invoke(main, ["simulate", str(path), "--t-end", "5", "-o", str(out)])
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    assert data["energy_drift"] is None
    assert data["conserved_drift"]["h"] < 1e-8
    energy = np.array(data["values"]["energy"])
    assert np.ptp(energy) > 0.1  # T + U drifts, as the claim says (h stays 0)


def test_animation_page_claims_only_what_is_conserved() -> None:
    d = load("charged_particle_magnetic")
    text = page(d)
    config = json.loads(text.split("const CONFIG = ", 1)[1].split(";\n", 1)[0])
    assert config["conservesEnergy"] is False
    assert config["conserved"] == [{"name": "h", "label": "h", "totalEnergy": False}]
    assert "E = T + U" not in text and "h (≠ T + U)" in text
    kepler = page(load("kepler"))
    config = json.loads(kepler.split("const CONFIG = ", 1)[1].split(";\n", 1)[0])
    assert config["conservesEnergy"] is True
    assert [c["name"] for c in config["conserved"]] == ["p_phi", "h"]
    assert kepler.count("function conserved(") == 1
