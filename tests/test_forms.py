"""The printed form of expressions (``forms.display``): one fraction level, compact, same value.

Checked at the printer level (the LaTeX of every ``systems/`` document has no ``\\frac`` inside a
``\\frac``, the text no ``/`` inside a numerator or denominator), by value (every printed
expression of every system equals the derivation's at random states), and by size against
textbook forms derived independently (by hand, and with ``sympy.physics.mechanics`` frames).
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
import sympy as sp

from lagrange_cli import forms
from lagrange_cli.document import document
from lagrange_cli.mechanics import derive
from lagrange_cli.model import load_system, parse_system
from lagrange_cli.render import latex_expr, text_expr
from lagrange_cli.simplification import ops

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))


# -- a brace-aware reading of LaTeX, and of the text printer's parentheses -----------------------
def _group(s: str, i: int) -> int:
    """Index just past the brace group opening at ``s[i]`` (``s[i] == "{"``)."""
    depth = 0
    for j in range(i, len(s)):
        if s[j] == "\\":
            continue
        if s[j] == "{" and (j == 0 or s[j - 1] != "\\"):
            depth += 1
        elif s[j] == "}" and s[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return j + 1
    raise ValueError(f"unbalanced braces in {s!r}")


def frac_depth(s: str) -> int:
    """The deepest nesting of ``\\frac`` in LaTeX ``s``; exponents (``^{…}``) are skipped."""
    best = 0
    i = 0
    while i < len(s):
        if s.startswith("\\frac", i) or s.startswith("\\dfrac", i) or s.startswith("\\tfrac", i):
            i = s.index("{", i)
            a_end = _group(s, i)
            b_end = _group(s, a_end)
            inner = max(frac_depth(s[i + 1 : a_end - 1]), frac_depth(s[a_end + 1 : b_end - 1]))
            best = max(best, 1 + inner)
            i = b_end
        elif s[i] == "^" and i + 1 < len(s) and s[i + 1] == "{":
            i = _group(s, i + 1)
        else:
            i += 1
    return best


def _paren_end(s: str, i: int) -> int:
    depth = 0
    for j in range(i, len(s)):
        if s[j] == "(":
            depth += 1
        elif s[j] == ")":
            depth -= 1
            if depth == 0:
                return j + 1
    raise ValueError(f"unbalanced parentheses in {s!r}")


def _paren_start(s: str, j: int) -> int:
    depth = 0
    for i in range(j, -1, -1):
        if s[i] == ")":
            depth += 1
        elif s[i] == "(":
            depth -= 1
            if depth == 0:
                return i
    raise ValueError(f"unbalanced parentheses in {s!r}")


def _slashes(s: str) -> list[int]:
    """Positions of ``/`` outside exponents (``^(3/2)``)."""
    out = []
    i = 0
    while i < len(s):
        if s[i] == "^" and i + 1 < len(s) and s[i + 1] == "(":
            i = _paren_end(s, i + 1)
            continue
        if s[i] == "/":
            out.append(i)
        i += 1
    return out


def text_nested(s: str) -> bool:
    """Whether a ``/`` stands in the parenthesized numerator or denominator of another."""
    for k in _slashes(s):
        if k > 0 and s[k - 1] == ")":
            start = _paren_start(s, k - 1)
            if start > 0 and s[start - 1] == "^":
                continue
            if _slashes(s[start + 1 : k - 1]):
                return True
        if k + 1 < len(s) and s[k + 1] == "(":
            end = _paren_end(s, k + 1)
            if _slashes(s[k + 2 : end - 1]):
                return True
    return False


def test_the_parsers_find_nested_fractions() -> None:
    x, y, z = sp.symbols("x y z")
    nested = (x / 2 + y) / z
    assert frac_depth(sp.latex(nested)) == 2
    assert frac_depth(sp.latex(x / z + y / 2)) == 1
    assert frac_depth("r^{\\frac{3}{2}}") == 0
    assert frac_depth("\\frac{x}{r^{\\frac{3}{2}}}") == 1
    assert text_nested(sp.sstr(nested))
    assert text_nested("x/(y + z/2)")
    assert not text_nested("x/2 + y/(z + 1)")
    assert not text_nested("G·M·x/(x² + y²)^(3/2)")
    assert forms.nested(nested) and not forms.nested(forms.display(nested))


# -- one level of fractions ------------------------------------------------------------------------
DAMPED_DRIVEN_PENDULUM = """\
name: damped_driven_pendulum
coordinates: [theta]
parameters: {m: {value: 1}, l: {value: 1}, g: {value: 9.81}, b: {value: 0.1},
             tau0: {value: 1}, omega: {value: 2}}
particles:
  bob: {mass: m, position: [l*sin(theta), -l*cos(theta)]}
potential: -m*g*l*cos(theta)
dissipation: b*theta_dot^2/2
forces: {theta: tau0*cos(omega*t)}
"""


def _documents(path: Path) -> list[tuple[str, str]]:
    """Every document of one system: LaTeX and text, plain, --hamiltonian, mass-matrix form."""
    system = load_system(path)
    d = derive(system)
    out = []
    for fmt in ("latex", "text", "markdown"):
        out.append((fmt, document(d, fmt, hamiltonian=True)))
    mass = derive(system, solve="never")
    out.append(("latex", document(mass, "latex")))
    out.append(("text", document(mass, "text")))
    return out


def _nested_in(fmt: str, text: str) -> list[str]:
    bad = []
    for line in text.splitlines():
        if fmt == "text":
            if "/" in line and text_nested(line):
                bad.append(line)
        elif "\\frac" in line and frac_depth(line) > 1:
            bad.append(line)
    return bad


@pytest.mark.timeout(600)
@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_no_fraction_inside_a_fraction(path: Path) -> None:
    for fmt, text in _documents(path):
        assert _nested_in(fmt, text) == [], (fmt, path.stem)


@pytest.mark.timeout(600)
@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_steps_have_one_fraction_level(path: Path) -> None:
    d = derive(load_system(path))
    for fmt in ("latex", "text"):
        assert _nested_in(fmt, document(d, fmt, steps=True)) == [], fmt


def test_damped_driven_pendulum_over_one_denominator() -> None:
    d = derive(parse_system(DAMPED_DRIVEN_PENDULUM))
    (acc,) = d.accelerations.values()
    assert forms.nested(acc)  # the derivation's own layout: (−b θ̇/(l m) − …)/l
    shown = forms.display(acc)
    assert not forms.nested(shown)
    assert frac_depth(latex_expr(acc)) == 1
    assert not text_nested(text_expr(acc))
    m, l, g, b, tau0, omega, t, th, thd = sp.symbols("m l g b tau0 omega t theta theta_dot")  # noqa: E741
    textbook = (tau0 * sp.cos(omega * t) - b * thd - g * l * m * sp.sin(th)) / (l**2 * m)
    names = {s.name: s for s in acc.free_symbols}
    assert (
        sp.simplify(shown - textbook.subs({s: names.get(s.name, s) for s in textbook.free_symbols}))
        == 0
    )
    assert ops(shown) <= ops(textbook)


def test_a_number_inside_a_numerator_moves_to_the_denominator() -> None:
    x, y, z = sp.symbols("x y z", positive=True)
    shown = forms.display((-x / 2 + y) / z)
    n, d = sp.fraction(shown)
    assert d == 2 * z and sp.expand(n) == 2 * y - x
    # a top-level half stays where a textbook writes it: m l² θ̇²/2 + …
    m, l, g = sp.symbols("m l g", positive=True)  # noqa: E741
    th, thd = sp.symbols("theta theta_dot", real=True)
    lag = m * l**2 * thd**2 / 2 + m * g * l * sp.cos(th)
    assert forms.display(lag) == lag


# -- values never change ---------------------------------------------------------------------------
def _random_point(exprs: list[sp.Expr], rng: random.Random) -> dict[sp.Symbol, float]:
    symbols: set[sp.Symbol] = set()
    for e in exprs:
        symbols |= e.free_symbols
    return {s: rng.uniform(0.3, 1.7) for s in symbols}


def _close(a: sp.Expr, b: sp.Expr, point: dict[sp.Symbol, float]) -> bool:
    va, vb = complex(a.evalf(subs=point)), complex(b.evalf(subs=point))
    return abs(va - vb) <= 1e-9 * max(1.0, abs(va))


@pytest.mark.timeout(600)
@pytest.mark.parametrize("path", SYSTEMS, ids=[p.stem for p in SYSTEMS])
def test_values_unchanged(path: Path) -> None:
    d = derive(load_system(path))
    exprs = [d.lagrangian, *d.equations, *d.mass_matrix, *d.forcing]
    if d.accelerations is not None:
        exprs += list(d.accelerations.values())
    rng = random.Random(path.stem)
    for _ in range(2):
        point = _random_point(exprs, rng)
        for e in exprs:
            assert _close(e, forms.display(e), point), e


# -- compact forms against the textbook ------------------------------------------------------------
def _double_pendulum_textbook() -> dict[str, sp.Expr]:
    """The double pendulum as textbooks print it (e.g. myphysicslab's, after Lagrange)."""
    m1, m2, l1, l2, g = sp.symbols("m1 m2 l1 l2 g", positive=True)
    t1, t2, w1, w2 = sp.symbols("theta1 theta2 theta1_dot theta2_dot", real=True)
    den = 2 * m1 + m2 - m2 * sp.cos(2 * t1 - 2 * t2)
    a1 = (
        -g * (2 * m1 + m2) * sp.sin(t1)
        - m2 * g * sp.sin(t1 - 2 * t2)
        - 2 * sp.sin(t1 - t2) * m2 * (w2**2 * l2 + w1**2 * l1 * sp.cos(t1 - t2))
    ) / (l1 * den)
    a2 = (
        2
        * sp.sin(t1 - t2)
        * (w1**2 * l1 * (m1 + m2) + g * (m1 + m2) * sp.cos(t1) + w2**2 * l2 * m2 * sp.cos(t1 - t2))
    ) / (l2 * den)
    lag = (
        (m1 + m2) * l1**2 * w1**2 / 2
        + m2 * l2**2 * w2**2 / 2
        + m2 * l1 * l2 * w1 * w2 * sp.cos(t1 - t2)
        + (m1 + m2) * g * l1 * sp.cos(t1)
        + m2 * g * l2 * sp.cos(t2)
    )
    return {"L": lag, "theta1": a1, "theta2": a2}


def _by_name(d_expr: sp.Expr, ref: sp.Expr) -> sp.Expr:
    names = {s.name: s for s in d_expr.free_symbols}
    return ref.xreplace({s: names[s.name] for s in ref.free_symbols if s.name in names})


def _results(d) -> dict[str, sp.Expr]:  # type: ignore[no-untyped-def]
    out = {"L": d.lagrangian}
    for q, a in (d.accelerations or {}).items():
        out[q.name] = a
    return out


def test_double_pendulum_no_longer_than_the_textbook() -> None:
    d = derive(load_system(ROOT / "systems" / "double_pendulum.yaml"))
    textbook = _double_pendulum_textbook()
    rng = random.Random(1)
    for key, value in _results(d).items():
        shown = forms.display(value)
        ref = _by_name(value, textbook[key])
        point = _random_point([value, ref], rng)
        assert _close(shown, ref, point), key
        assert ops(shown) <= ops(ref), (key, ops(shown), ops(ref), shown)
        assert not forms.nested(shown)


def _foucault_by_hand() -> tuple[sp.Expr, dict[str, sp.Expr], tuple[sp.Symbol, ...]]:
    """The Foucault pendulum from ``sympy.physics.mechanics`` frames, and L written by hand.

    The laboratory frame B turns at Ω about the Earth's axis, which lies in B's y–z plane at the
    latitude λ from the horizontal: ω_B = Ω (cos λ ŷ + sin λ ẑ). The bob is at r = l (sin θ cos φ,
    sin θ sin φ, −cos θ) in B; its inertial velocity is the derivative in the inertial frame N.
    """
    from sympy.physics import mechanics as me

    m, l, g, W, lat = sp.symbols("m l g Omega lat", positive=True)  # noqa: E741
    th, ph = me.dynamicsymbols("theta phi")
    n_frame = me.ReferenceFrame("N")
    b_frame = me.ReferenceFrame("B")
    b_frame.set_ang_vel(n_frame, W * (sp.cos(lat) * b_frame.y + sp.sin(lat) * b_frame.z))
    r = l * (
        sp.sin(th) * sp.cos(ph) * b_frame.x
        + sp.sin(th) * sp.sin(ph) * b_frame.y
        - sp.cos(th) * b_frame.z
    )
    v = r.dt(b_frame) + b_frame.ang_vel_in(n_frame).cross(r)
    lag_mech = m * v.dot(v) / 2 - m * g * r.dot(b_frame.z)
    # plain symbols for the comparison
    thp, php, thd, phd = sp.symbols("theta phi theta_dot phi_dot", real=True)
    mt = me.dynamicsymbols._t
    lag_mech = lag_mech.subs({th.diff(mt): thd, ph.diff(mt): phd}).subs({th: thp, ph: php})
    s, c = sp.sin, sp.cos
    by_hand = (
        m * l**2 / 2 * (thd**2 + phd**2 * s(thp) ** 2)
        + W
        * l**2
        * m
        * (phd * s(thp) * (s(lat) * s(thp) + c(lat) * s(php) * c(thp)) - thd * c(lat) * c(php))
        + W**2 * l**2 * m / 2 * (1 - (c(lat) * s(thp) * s(php) - s(lat) * c(thp)) ** 2)
        + m * g * l * c(thp)
    )
    # accelerations from the Euler–Lagrange equations of the hand Lagrangian, by sympy alone
    q = (thp, php)
    qd = (thd, phd)
    qdd = sp.symbols("theta_ddot phi_ddot", real=True)
    eqs = []
    for i in range(2):
        dl = sp.diff(by_hand, qd[i])
        total = sum(sp.diff(dl, q[k]) * qd[k] + sp.diff(dl, qd[k]) * qdd[k] for k in range(2))
        eqs.append(total - sp.diff(by_hand, q[i]))
    a, b = sp.linear_eq_to_matrix(eqs, qdd)
    sol = a.LUsolve(b)
    accs = {"theta": sol[0], "phi": sol[1]}
    return lag_mech - by_hand, {"L": by_hand, **accs}, (m, l, g, W, lat)


def _foucault_textbook_accelerations() -> dict[str, sp.Expr]:
    """θ̈ and φ̈ written by hand from the hand Lagrangian (compact products, as in a textbook)."""
    l, g, W, lat = sp.symbols("l g Omega lat", positive=True)  # noqa: E741
    th, ph, thd, phd = sp.symbols("theta phi theta_dot phi_dot", real=True)
    s, c = sp.sin, sp.cos
    u = c(lat) * s(th) * s(ph) - s(lat) * c(th)  # (W·r)/(Ω l)
    du_dth = c(lat) * c(th) * s(ph) + s(lat) * s(th)
    du_dph = c(lat) * s(th) * c(ph)
    theta_dd = (
        s(th) * c(th) * phd**2
        + 2 * W * phd * s(th) * (s(lat) * c(th) - c(lat) * s(ph) * s(th))
        - W**2 * u * du_dth
        - g / l * s(th)
    )
    phi_dd = (
        -2 * thd * phd * c(th) * s(th)
        - 2 * W * thd * s(th) * (s(lat) * c(th) - c(lat) * s(ph) * s(th))
        - W**2 * u * du_dph
    ) / s(th) ** 2
    return {"theta": theta_dd, "phi": phi_dd}


@pytest.mark.timeout(600)
def test_foucault_pendulum_no_longer_than_a_hand_derivation() -> None:
    rest, hand, _ = _foucault_by_hand()
    written = _foucault_textbook_accelerations()
    d = derive(load_system(ROOT / "systems" / "foucault_pendulum.yaml"))
    rng = random.Random(2)
    for key, value in _results(d).items():
        shown = forms.display(value)
        ref = _by_name(value, hand[key])
        point = _random_point([value, ref, rest], rng)
        assert abs(float(_by_name(value, rest).evalf(subs=point))) < 1e-9  # frames = by hand
        assert _close(value, ref, point), key  # the derivation agrees with the hand one
        assert _close(shown, ref, point), key
        assert not forms.nested(shown)
        if key in written:
            book = _by_name(value, written[key])
            assert _close(book, ref, point), key  # the written-out form is right
            assert ops(shown) <= ops(book), (key, ops(shown), ops(book), shown)
        else:
            assert ops(shown) <= ops(ref), (key, ops(shown), ops(ref), shown)
