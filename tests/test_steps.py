"""The step-by-step transcript (``derive --steps``, issue 8), checked step by step.

Every expression of the transcript is compared with an independent computation made here the
way the blog post's MATLAB script makes it: coordinates as functions of time, velocities by
differentiating them, ∂L/∂q and ∂L/∂q̇ by standing symbols in for q(t) and q̇(t), and
d/dt ∂L/∂q̇ by differentiating the function of time. 3-D bodies use ``sympy.physics.mechanics``.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import subprocess
from pathlib import Path

import pytest
import sympy as sp
from click.testing import CliRunner
from sympy.parsing.sympy_parser import parse_expr
from sympy.physics import mechanics as me

from lagrange_cli.cli import main
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import System, load_system
from lagrange_cli.render import to_json_dict
from lagrange_cli.steps import Label, Step, render_steps, transcript

SYSTEMS = Path(__file__).resolve().parent.parent / "systems"
T = me.dynamicsymbols._t
CHECKED = ["elastic_pendulum", "heavy_top", "damped_driven_oscillator", "rolling_disc_constrained"]


@pytest.fixture(scope="module", params=CHECKED)
def case(request: pytest.FixtureRequest) -> tuple[Derivation, tuple[Step, ...]]:
    d = derive(load_system(SYSTEMS / f"{request.param}.yaml"))
    return d, transcript(d)


# -- an independent derivation, with functions of time --------------------------------------------
class Reference:
    """The post's method: q(t) as functions, velocities by diff, the substitution trick."""

    def __init__(self, system: System):
        st = system.state
        self.system = system
        self.f = {q: sp.Function(q.name)(T) for q in st.q}
        self.to_t: dict[sp.Expr, sp.Expr] = {st.time: T}
        self.back: dict[sp.Expr, sp.Expr] = {T: st.time}
        for q, qd, qdd in zip(st.q, st.qd, st.qdd, strict=True):
            f = self.f[q]
            self.to_t[q], self.to_t[qd] = f, f.diff(T)
            self.back[f.diff(T, 2)], self.back[f.diff(T)], self.back[f] = qdd, qd, q

    def of_t(self, expr: sp.Expr) -> sp.Expr:
        return sp.sympify(expr).xreplace(self.to_t)

    def plain(self, expr: sp.Expr) -> sp.Expr:
        return sp.sympify(expr).xreplace(self.back)

    def velocity(self, x: sp.Expr) -> sp.Expr:
        return self.plain(sp.diff(self.of_t(x), T))

    def body_energy(self, name: str) -> sp.Expr:
        (body,) = [b for b in self.system.bodies if b.name == name]
        v2 = sum(sp.diff(self.of_t(x), T) ** 2 for x in body.position)
        energy = body.mass * v2 / 2
        if body.inertia is not None and body.angle is not None:
            energy += body.inertia * sp.diff(self.of_t(body.angle), T) ** 2 / 2
        if body.rotation_sequence is not None and body.inertia_tensor is not None:
            sequence, angles = body.rotation_sequence
            N, B = me.ReferenceFrame("N"), me.ReferenceFrame("B")
            B.orient_body_fixed(N, tuple(self.of_t(a) for a in angles), sequence)
            w = B.ang_vel_in(N).to_matrix(B)
            energy += (w.T * body.inertia_tensor * w)[0, 0] / 2
        return self.plain(energy)

    def lagrangian(self) -> sp.Expr:
        s = self.system
        kinetic = sum((self.body_energy(b.name) for b in s.bodies), s.kinetic)
        return self.of_t(kinetic - s.potential)

    def partials(self, q: sp.Symbol) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """∂L/∂q, ∂L/∂q̇ and d/dt ∂L/∂q̇, as the MATLAB script computes them."""
        f = self.f[q]
        stand_q, stand_v = sp.Symbol("stand_q"), sp.Symbol("stand_v")
        L = self.lagrangian().subs(f.diff(T), stand_v).subs(f, stand_q)
        E1 = sp.diff(L, stand_q).subs({stand_q: f, stand_v: f.diff(T)})
        E2 = sp.diff(L, stand_v).subs({stand_q: f, stand_v: f.diff(T)})
        return self.plain(E1), self.plain(E2), self.plain(sp.diff(E2, T))


def values_for(d: Derivation, seed: int) -> dict[str, float]:
    rng = random.Random(seed)
    st = d.state
    values = {st.time.name: rng.uniform(0, 2)}
    values.update({s.name: rng.uniform(0.3, 1.2) for s in st.q})
    values.update({s.name: rng.uniform(-2, 2) for s in (*st.qd, *st.qdd, *d.multipliers)})
    values.update({p.name: rng.uniform(0.5, 2) for p in d.system.parameters})
    return values


def at(expr: sp.Expr, values: dict[str, float]) -> float:
    e = sp.sympify(expr)
    return float(e.xreplace({s: sp.Float(values[s.name], 30) for s in e.free_symbols}).evalf(30))


def agree(a: sp.Expr, b: sp.Expr, d: Derivation) -> bool:
    return all(
        at(a, v) == pytest.approx(at(b, v), rel=1e-11, abs=1e-11)
        for v in (values_for(d, seed) for seed in range(3))
    )


def step(steps: tuple[Step, ...], key: str) -> Step:
    (found,) = [s for s in steps if s.key == key]
    return found


def value(s: Step, key: str) -> object:
    (found,) = [r.value for r in s.rows if isinstance(r.lhs, Label) and r.lhs.key == key]
    return found


# -- each step against the reference --------------------------------------------------------------
def test_steps_come_in_the_order_of_the_post(case: tuple[Derivation, tuple[Step, ...]]) -> None:
    d, steps = case
    keys = [s.key for s in steps]
    expected = ["coordinates"]
    if d.system.definitions:
        expected.append("definitions")
    expected += ["positions", "body_kinetic", "lagrangian"]
    expected += [f"euler_lagrange_{q.name}" for q in d.state.q]
    expected.append("accelerations" if d.accelerations is not None else "mass_matrix")
    assert keys == expected
    assert value(steps[0], "q") == d.state.q and value(steps[0], "q_dot") == d.state.qd


def test_positions_velocities_and_energies(case: tuple[Derivation, tuple[Step, ...]]) -> None:
    d, steps = case
    ref = Reference(d.system)
    positions = step(steps, "positions")
    energies = step(steps, "body_kinetic")
    for body in d.system.bodies:
        assert value(positions, f"r_{body.name}") == body.position
        velocity = value(positions, f"v_{body.name}")
        assert isinstance(velocity, tuple)
        for v, x in zip(velocity, body.position, strict=True):
            assert agree(v, ref.velocity(x), d)
        energy = value(energies, f"T_{body.name}")
        assert isinstance(energy, sp.Expr)
        assert agree(energy, ref.body_energy(body.name), d)
        if body.angle is not None:
            assert agree(value(positions, f"omega_{body.name}"), ref.velocity(body.angle), d)
    energy_step = step(steps, "lagrangian")
    L = value(energy_step, "L")
    assert isinstance(L, sp.Expr)
    assert agree(L, ref.plain(ref.lagrangian()), d)
    assert agree(L, d.lagrangian, d)
    assert value(energy_step, "U") == d.system.potential


def test_partial_derivatives_and_euler_lagrange_equations(
    case: tuple[Derivation, tuple[Step, ...]],
) -> None:
    d, steps = case
    ref = Reference(d.system)
    for i, q in enumerate(d.state.q):
        s = step(steps, f"euler_lagrange_{q.name}")
        assert s.coordinate == q.name
        qd = d.state.qd[i]
        d_q, d_qd, d_dt = ref.partials(q)
        assert agree(value(s, f"dL/d{q.name}"), d_q, d)
        assert agree(value(s, f"dL/d{qd.name}"), d_qd, d)
        assert agree(value(s, f"d/dt dL/d{qd.name}"), d_dt, d)
        # d/dt ∂L/∂q̇ − ∂L/∂q + ∂R/∂q̇ − Q − Σ λ ∂f/∂q: the derivation's exact residual
        assert agree(value(s, "euler_lagrange"), d.residuals[i], d)
        equations = [r.lhs for r in s.rows if not isinstance(r.lhs, Label)]
        assert equations == [d.equations[i]]


def test_accelerations_are_the_derivations(case: tuple[Derivation, tuple[Step, ...]]) -> None:
    d, steps = case
    assert d.accelerations is not None
    last = steps[-1]
    for q, qdd in zip(d.state.q, d.state.qdd, strict=True):
        assert value(last, qdd.name) == d.accelerations[q]


def test_dissipation_forces_and_constraints_appear_in_their_equations() -> None:
    d = derive(load_system(SYSTEMS / "damped_driven_oscillator.yaml"))
    (el,) = [s for s in transcript(d) if s.key == "euler_lagrange_x"]
    names = {r.lhs.key: r for r in el.rows if isinstance(r.lhs, Label)}
    x_dot, c = sp.Symbol("x_dot", real=True), sp.Symbol("c", positive=True)
    assert names["dR/dx_dot"].value == c * x_dot
    assert "Q_x" in names
    assert names["euler_lagrange"].lhs.text == "d/dt ∂L/∂x\u0307 − ∂L/∂x + ∂R/∂x\u0307 − Q_x"
    d = derive(load_system(SYSTEMS / "rolling_disc_constrained.yaml"))
    steps = transcript(d)
    constraint_rows = [r for r in step(steps, "lagrangian").rows if not isinstance(r.lhs, Label)]
    assert [r.lhs for r in constraint_rows] == list(d.system.constraints)
    (el,) = [s for s in steps if s.key == "euler_lagrange_s"]
    (row,) = [r for r in el.rows if isinstance(r.lhs, Label) and r.lhs.key == "euler_lagrange"]
    assert row.lhs.text == "d/dt ∂L/∂s\u0307 − ∂L/∂s − λ₁·∂f1/∂s"


# -- formats --------------------------------------------------------------------------------------
def test_json_adds_a_steps_key_whose_expressions_read_back(
    case: tuple[Derivation, tuple[Step, ...]],
) -> None:
    d, steps = case
    data = json.loads(render_steps(d, "json", steps=steps))
    plain = to_json_dict(d)
    assert {k: data[k] for k in plain} == json.loads(json.dumps(plain))
    assert [s["key"] for s in data["steps"]] == [s.key for s in steps]
    assert [s["step"] for s in data["steps"]] == list(range(1, len(steps) + 1))
    names = {s.name: s for s in sp.sympify(d.lagrangian).free_symbols}
    names.update({s.name: s for s in (*d.state.q, *d.state.qd, *d.state.qdd, d.state.time)})
    names.update({p.name: p.symbol for p in d.system.parameters})
    names.update({m.name: m for m in d.multipliers})
    for s_json, s in zip(data["steps"], steps, strict=True):
        assert s_json["coordinate"] == s.coordinate
        for r_json, r in zip(s_json["rows"], s.rows, strict=True):
            if isinstance(r.lhs, Label):
                assert r_json["name"] == r.lhs.key
                ours = r.value
                if isinstance(ours, sp.MatrixBase):
                    ours = tuple(ours)
                    r_json["value"] = [x for row in r_json["value"] for x in row]
                if not isinstance(ours, tuple):
                    ours, r_json["value"] = (ours,), [r_json["value"]]
                back = [parse_expr(x, local_dict=names) for x in r_json["value"]]
                assert len(back) == len(ours)
                assert all(agree(a, b, d) for a, b in zip(back, ours, strict=True))
            else:
                assert r_json["name"] is None
                assert parse_expr(r_json["value"], local_dict=names) == r.lhs


def test_text_transcript_of_the_elastic_pendulum() -> None:
    d = derive(load_system(SYSTEMS / "elastic_pendulum.yaml"))
    text = render_steps(d, "text")
    lines = text.splitlines()
    assert lines[:2] == ["elastic_pendulum — Elastic pendulum", "Derivation, step by step"]
    headings = [line for line in lines if line[:1].isdigit()]
    assert headings == [
        "1. Coordinates and their velocities",
        "2. Definitions",
        "3. Positions and velocities",
        "4. Kinetic energy of each body",
        "5. Kinetic energy, potential energy, Lagrangian",
        "6. Euler–Lagrange equation for l",
        "7. Euler–Lagrange equation for θ",
        "8. Accelerations",
    ]
    for line in [
        "  q = (l, θ)",
        "  q̇ = (l̇, θ̇)",
        "  x = l·sin(θ)",
        "  y = −l·cos(θ)",
        "  r_bob = (l·sin(θ), −l·cos(θ))",
        "  ∂L/∂θ = −m·g·l·sin(θ)",
        "  d/dt ∂L/∂l̇ = m·l̈",
    ]:
        assert line in lines, line
    assert text.endswith("\n") and not text.endswith("\n\n")


def test_markdown_and_latex_have_every_step(case: tuple[Derivation, tuple[Step, ...]]) -> None:
    d, steps = case
    markdown = render_steps(d, "markdown", steps=steps)
    latex = render_steps(d, "latex", steps=steps)
    for number, s in enumerate(steps, 1):
        assert f"\n## {number}. {s.title}\n" in markdown
        assert f"\\subsection*{{\\raggedright {number}. " in latex
    assert markdown.count("\\begin{aligned}") == markdown.count("\\end{aligned}") == len(steps)
    assert latex.count("\\begin{align*}") == latex.count("\\end{align*}") == len(steps)
    assert "\\documentclass" not in latex
    assert latex.count("{") == latex.count("}")


def _pdflatex() -> str | None:
    found = shutil.which("pdflatex")
    if found is None and not os.environ.get("CI"):
        pytest.skip("pdflatex is not installed (set CI=1 to make this a failure)")
    assert found is not None, "pdflatex is required under CI (apt-get install texlive-latex-base)"
    return found


def test_standalone_latex_compiles_with_pdflatex(
    case: tuple[Derivation, tuple[Step, ...]], tmp_path: Path
) -> None:
    pdflatex = _pdflatex()
    d, steps = case
    document = render_steps(d, "latex", standalone=True, steps=steps)
    assert document.startswith("\\documentclass{article}")
    (tmp_path / "steps.tex").write_text(document, encoding="utf-8")
    result = subprocess.run(
        [str(pdflatex), "-interaction=nonstopmode", "-halt-on-error", "steps.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stdout[-2000:]
    assert (tmp_path / "steps.pdf").stat().st_size > 1000


# -- the command line -----------------------------------------------------------------------------
def test_cli_steps_in_every_format(tmp_path: Path) -> None:
    runner = CliRunner()
    path = str(SYSTEMS / "elastic_pendulum.yaml")
    result = runner.invoke(main, ["derive", path, "--steps"])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[1] == "Derivation, step by step"
    assert result.stderr == ""
    result = runner.invoke(main, ["derive", path, "--steps", "--format", "json"])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["steps"][0]["rows"][0] == {"name": "q", "value": ["l", "theta"]}
    assert data["accelerations"] is not None
    result = runner.invoke(main, ["derive", path, "--steps", "--format", "markdown"])
    assert result.exit_code == 0 and result.stdout.startswith("# Elastic pendulum: the derivation")
    out = tmp_path / "steps.tex"
    result = runner.invoke(main, ["derive", path, "--steps", "--standalone", "-o", str(out)])
    assert result.exit_code == 0 and result.stdout == ""
    assert out.read_text(encoding="utf-8").startswith("\\documentclass")
    plain = runner.invoke(main, ["derive", path])
    assert "Derivation, step by step" not in plain.stdout


def test_cli_steps_with_bad_input_exits_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("coordinates: [x]\nparticles:\n  p: {mass: m, position: [x]}\n")
    result = CliRunner().invoke(main, ["derive", str(bad), "--steps"])
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"{bad}:3:")


def test_mass_matrix_form_when_not_solved() -> None:
    d = derive(load_system(SYSTEMS / "elastic_pendulum.yaml"), solve="never")
    last = transcript(d)[-1]
    assert last.key == "mass_matrix"
    assert value(last, "M11") == d.mass_matrix[0, 0]
    assert value(last, "M22") == d.mass_matrix[1, 1]
    assert [value(last, f"F{i + 1}") for i in range(2)] == list(d.forcing)
    assert "not solved (not requested)" in last.note
    text = render_steps(d, "text")
    assert "8. Mass-matrix form" in text and "  M11 = m" in text
