"""``Derivation.to_sympy()``: the equations in ``dynamicsymbols``, checked where users take them —
against ``sympy.physics.mechanics.LagrangesMethod`` built independently, through its
``Linearizer`` against our ``modes`` linearization, and through PyDy's ``ODEFunctionGenerator``
against our own simulation."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp
from sympy.physics import mechanics as me

from lagrange_cli import derive, load_system
from lagrange_cli.interop import MechanicsForm, to_sympy

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"
t = me.dynamicsymbols._t


def form(name: str) -> tuple[object, MechanicsForm]:
    d = derive(load_system(SYSTEMS / f"{name}.yaml"))
    return d, d.to_sympy()


def params(f: MechanicsForm) -> dict[str, sp.Symbol]:
    return {p.name: p for p in f.parameters}


def test_functions_of_time_in_the_mechanics_form() -> None:
    d, f = form("elastic_pendulum")
    r, theta = me.dynamicsymbols("l theta")
    assert f.q == (r, theta) and f.t is t
    assert f.qd == (r.diff(t), theta.diff(t))
    m, g, k = (params(f)[n] for n in ("m", "g", "k"))
    rd, thetad = r.diff(t), theta.diff(t)
    textbook = m * (rd**2 + r**2 * thetad**2) / 2 + m * g * r * sp.cos(theta) - k * r**2 / 2
    assert sp.simplify(f.lagrangian - textbook) == 0
    assert f.accelerations is not None
    theta_ddot = -(g * sp.sin(theta) + 2 * rd * thetad) / r
    assert sp.simplify(f.accelerations[theta] - theta_ddot) == 0
    assert any(isinstance(a, sp.Derivative) for e in f.equations for a in sp.preorder_traversal(e))
    assert not (set().union(*(e.free_symbols for e in f.equations)) & set(d.state.q))
    # back through the substitutions: the same residuals as the derivation's own
    assert f.substitutions is not None
    back = {v: k for k, v in f.substitutions.items()}
    assert [sp.expand(e.subs(back)) for e in f.equations] == [sp.expand(r) for r in d.residuals]
    assert to_sympy(d) == f


@pytest.mark.parametrize("name", ["elastic_pendulum", "double_pendulum"])
def test_equal_to_lagranges_method(name: str) -> None:
    """The same M and F as LagrangesMethod from a Lagrangian written by hand."""
    _, f = form(name)
    p = params(f)
    if name == "elastic_pendulum":
        r, theta = f.q
        m, g, k = p["m"], p["g"], p["k"]
        x, y = r * sp.sin(theta), -r * sp.cos(theta)
        T = m * (x.diff(t) ** 2 + y.diff(t) ** 2) / 2
        L = T - (m * g * y + k * r**2 / 2)
    else:
        th1, th2 = f.q
        m1, m2, l1, l2, g = (p[n] for n in ("m1", "m2", "l1", "l2", "g"))
        x1, y1 = l1 * sp.sin(th1), -l1 * sp.cos(th1)
        x2, y2 = x1 + l2 * sp.sin(th2), y1 - l2 * sp.cos(th2)
        T = (
            m1 * (x1.diff(t) ** 2 + y1.diff(t) ** 2) + m2 * (x2.diff(t) ** 2 + y2.diff(t) ** 2)
        ) / 2
        L = T - (m1 * g * y1 + m2 * g * y2)
    lm = me.LagrangesMethod(L, list(f.q))
    lm.form_lagranges_equations()
    assert sp.simplify(lm.mass_matrix - f.mass_matrix) == sp.zeros(len(f.q))
    assert sp.simplify(lm.forcing - f.forcing) == sp.zeros(len(f.q), 1)


@pytest.mark.parametrize(
    ("name", "about"),
    [("double_pendulum", None), ("elastic_pendulum", None), ("cart_pole", None)],
)
def test_the_mechanics_linearizer_agrees_with_modes(name: str, about: object) -> None:
    """A of  ẋ = A x  from sympy's Linearizer on our equations, and from ``modes``' M₀, C₀, K₀."""
    from lagrange_cli.modes import analyse

    d, f = form(name)
    analysis = analyse(d)  # type: ignore[arg-type]
    e = analysis.chosen
    assert e is not None and analysis.M0 is not None and analysis.K0 is not None
    assert f.substitutions is not None
    point = {f.substitutions[q]: v for q, v in e.point.items()}
    point |= {f.substitutions[q]: 0 for q in e.free}
    point |= {qd: 0 for qd in (*f.qd, *f.qdd)}  # at rest: velocities and accelerations 0
    A, B = f.to_linearizer().linearize(op_point=point, A_and_B=True)
    n = len(f.q)
    M0, K0 = sp.Matrix(analysis.M0), sp.Matrix(analysis.K0)
    C0 = sp.Matrix(analysis.C0) if analysis.C0 is not None else sp.zeros(n)
    ours = sp.zeros(2 * n)
    ours[:n, n:] = sp.eye(n)
    ours[n:, :n] = -M0.LUsolve(K0)
    ours[n:, n:] = -M0.LUsolve(C0)
    assert sp.simplify(A - ours) == sp.zeros(2 * n), (A, ours)
    assert B.shape[1] == 0
    # and a number: the frequencies of the linear system are the modes' frequencies
    values = {p: f.parameter_values[p] for p in f.parameters if p in f.parameter_values}
    import numpy as np

    eigen = np.linalg.eigvals(np.array(A.subs(values), dtype=float))
    omegas = sorted(z.imag for z in eigen if z.imag > 1e-9)  # the + of each ±iω pair
    ours_omegas = sorted(m.omega for m in analysis.modes if m.omega)
    assert ours_omegas and omegas == pytest.approx(ours_omegas, rel=1e-5)


def test_no_linearizer_with_constraints() -> None:
    _, f = form("cartesian_pendulum")
    assert f.multipliers == (me.dynamicsymbols("lambda_1"),)
    assert f.mass_matrix_full.shape == (5, 5) and f.forcing_full.shape == (5, 1)
    assert any(f.multipliers[0] in e.atoms(sp.Function) for e in f.equations)
    with pytest.raises(ValueError, match="constraints"):
        f.to_linearizer()


@pytest.mark.parametrize("name", ["double_pendulum", "elastic_pendulum", "heavy_top"])
def test_pydy_ode_function_gives_our_trajectory(name: str) -> None:
    """PyDy's ODEFunctionGenerator on mass_matrix_full/forcing_full, integrated by SciPy, and
    ``lagrange_cli.simulate`` on the same system: the same motion."""
    pytest.importorskip("pydy")
    import numpy as np
    from pydy.codegen.ode_function_generators import generate_ode_function
    from scipy.integrate import solve_ivp

    from lagrange_cli import numeric
    from lagrange_cli import simulate as sim

    d, f = form(name)
    system = d.system  # type: ignore[attr-defined]
    values = numeric.resolve_parameters(system, (), needed=numeric.needed_parameters(d))
    y0 = numeric.resolve_initial(system, ())
    ours = sim.simulate(numeric.build_model(d, values), y0, 2.0, 0.05)  # type: ignore[arg-type]

    rhs = generate_ode_function(
        f.forcing_full, list(f.q), list(f.u), list(f.parameters), mass_matrix=f.mass_matrix_full
    )
    constants = np.array([values[p.name] for p in f.parameters])
    theirs = solve_ivp(
        lambda time, x: rhs(x, time, constants),
        (0.0, 2.0),
        np.array(y0, dtype=float),
        t_eval=ours.t,
        rtol=1e-11,
        atol=1e-12,
        method="DOP853",
    )
    assert theirs.success
    assert np.max(np.abs(theirs.y.T - ours.y)) < 1e-7
    assert np.max(np.abs(ours.y[-1] - ours.y[0])) > 0.1  # it moved


def test_the_example_in_the_docs_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    """docs/interop.md's snippet, as a user pastes it in the project's folder."""
    pytest.importorskip("pydy")
    monkeypatch.chdir(ROOT)
    import re

    text = (ROOT / "docs" / "interop.md").read_text(encoding="utf-8")
    (code,) = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    scope: dict[str, object] = {}
    exec(compile(code, "docs/interop.md", "exec"), scope)
    A, motion = scope["A"], scope["motion"]
    assert motion.success  # type: ignore[attr-defined]
    assert A.shape == (4, 4)  # type: ignore[attr-defined]
