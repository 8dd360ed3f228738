"""Oracles for the parts of ``mechanics`` the core subset leaves open.

Checked here, each against a reference worked out by hand in the comment above it:

- the note on a singular system names the null space of [[M, −Aᵀ], [A, 0]] (found by hand for
  a coordinate without inertia, two dependent coordinates, and two repeated constraints);
- whether a velocity constraint a·q̇ + b = 0 is integrable, by Frobenius' ω∧dω = 0 (exact
  differentials are integrable; x dy + dt and the Chaplygin sled's blade are not);
- ``--solve auto`` counts velocity-constraint rows as sparse (four and five coordinates with one
  velocity constraint are solved, by hand, with Cramer's rule);
- where a "too large" error points: the file location of the expression being expanded, and the
  phase a derivation was in;
- what a derivation counts: its multipliers, the expressions past the layout budget, the printed
  size against its limits, and the forms with and without simplification (the cart pendulum's
  accelerations as Cramer's quotients, by hand).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import pytest
import sympy as sp
from oracles import N

from lagrange_cli import limits
from lagrange_cli.errors import InputError, Location
from lagrange_cli.mechanics import Derivation, derive, location_of
from lagrange_cli.model import System, parse_system

pytestmark = pytest.mark.core

SINGULAR_HEAD = (
    "the mass matrix is singular: the accelerations are not determined by these equations ("
)
FREE_CAUSES = "a coordinate without inertia, or dependent coordinates)"
CONSTRAINED_CAUSES = (
    "a coordinate without inertia, dependent coordinates, or constraints that repeat one another)"
)


def system(text: str) -> System:
    return parse_system(text, "s.yaml")


def derived(text: str, solve: str = "auto") -> Derivation:
    return derive(system(text), solve=solve)


def singular_note(d: Derivation) -> str:
    assert d.solve_status == "singular"
    notes = [n for n in d.notes if n.startswith("the mass matrix is singular")]
    assert len(notes) == 1, d.notes
    return notes[0]


# -- the null space named by the singular note ------------------------------------------------


def test_a_coordinate_without_inertia_is_named_alone() -> None:
    # T = ½ m ẋ²: M = diag(m, 0), whose null space is spanned by (0, 1), i.e. by y alone
    d = derived(
        "coordinates: [x, y]\nparameters: [m, k]\n"
        "particles: {p: {mass: m, position: [x]}}\npotential: k*(x - y)**2/2\n"
    )
    assert singular_note(d) == (
        SINGULAR_HEAD + FREE_CAUSES + "; its null space is spanned by the coordinate y"
    )


def test_dependent_coordinates_are_named_together() -> None:
    # T = ½ m ((ẋ + ẏ)² + ż²): M = m [[1, 1, 0], [1, 1, 0], [0, 0, 1]], null vector (1, −1, 0)
    d = derived(
        "coordinates: [x, y, z]\nparameters: [m]\nparticles: {p: {mass: m, position: [x + y, z]}}\n"
    )
    assert singular_note(d) == (
        SINGULAR_HEAD + FREE_CAUSES + "; its null space is spanned by the coordinates x, y"
    )


def test_a_constrained_system_with_a_coordinate_without_inertia_names_it() -> None:
    # M = diag(m, m, 0), A = [1, −1, 0]. [[M, −Aᵀ], [A, 0]] (v, μ) = 0: v = (a, a, c) from
    # A v = 0, then m a − μ = 0 and m a + μ = 0, so a = μ = 0: the null space is (0, 0, 1, 0), z
    d = derived(
        "coordinates: [x, y, z]\nparameters: [m, k]\n"
        "particles: {p: {mass: m, position: [x, y]}}\npotential: k*z**2/2\n"
        "constraints: [x - y]\n"
    )
    assert singular_note(d) == (
        SINGULAR_HEAD + CONSTRAINED_CAUSES + "; its null space is spanned by the coordinate z"
    )


def test_repeated_constraints_are_reported_as_not_independent() -> None:
    # M = m I, A = [[s, −c], [s, −c]] (a slope written twice): A v = 0 gives v ∥ (c, s), then
    # m v = Aᵀμ = (μ1 + μ2) (s, −c) ⟂ v, so v = 0 and μ1 = −μ2: the null space (0, 0, 1, −1)
    # lies on the multipliers alone
    d = derived(
        "coordinates: [x, y]\nparameters: [m, g, alpha]\n"
        "particles: {p: {mass: m, position: [x, y]}}\npotential: m*g*y\n"
        "constraints:\n  - x*sin(alpha) - y*cos(alpha)\n  - x*sin(alpha) - y*cos(alpha)\n"
    )
    assert singular_note(d) == (
        SINGULAR_HEAD + CONSTRAINED_CAUSES + "; the constraints are not independent"
    )


# -- integrable velocity constraints ---------------------------------------------------------

INTEGRABLE_NOTE = (
    "velocity constraint 1 is integrable (a holonomic constraint in disguise): it could be"
    " written as a constraint on the coordinates"
)


def velocity_constrained(coordinates: str, constraint: str) -> Derivation:
    names = [c.strip() for c in coordinates.split(",")]
    position = ", ".join(names)
    return derived(
        f"coordinates: [{coordinates}]\nparameters: [m, v]\n"
        f"particles: {{p: {{mass: m, position: [{position}]}}}}\n"
        f"velocity_constraints: ['{constraint}']\n",
        solve="never",
    )


@pytest.mark.parametrize(
    ("coordinates", "constraint"),
    [
        ("x", "x_dot - v"),  # ẋ = v: x − v t = const (one coordinate and t)
        ("x, y", "x_dot + y_dot"),  # d(x + y)/dt = 0
        ("x, y", "y*x_dot + x*y_dot - v"),  # d(x y − v t)/dt = 0
        ("x, y, z", "y*z*x_dot + x*z*y_dot + x*y*z_dot"),  # d(x y z)/dt = 0
    ],
)
def test_an_exact_velocity_constraint_is_integrable(coordinates: str, constraint: str) -> None:
    assert INTEGRABLE_NOTE in velocity_constrained(coordinates, constraint).notes


@pytest.mark.parametrize(
    ("coordinates", "constraint"),
    [
        # ω = x dy + dt: dω = dx∧dy, ω∧dω = dt∧dx∧dy ≠ 0
        ("x, y", "x*y_dot + 1"),
        # ω = −sin θ dx + cos θ dy: dω = −cos θ dθ∧dx − sin θ dθ∧dy, and
        # ω∧dω = (sin²θ + cos²θ) dx∧dy∧dθ ≠ 0 (the knife edge of the Chaplygin sled)
        ("x, y, theta", "-x_dot*sin(theta) + y_dot*cos(theta)"),
    ],
)
def test_a_non_integrable_velocity_constraint_is_not_flagged(
    coordinates: str, constraint: str
) -> None:
    d = velocity_constrained(coordinates, constraint)
    assert not any("integrable" in note for note in d.notes)


# -- solving with velocity constraints under --solve auto -------------------------------------


# -- where a "too large" error points -------------------------------------------------------

BIG = "(x + y + 1)**6"  # 28 terms, past the lowered limit of 20


def too_large(text: str, monkeypatch: pytest.MonkeyPatch) -> tuple[System, Location, str]:
    monkeypatch.setattr(limits, "MAX_TERMS", 20)
    s = system(text)
    with pytest.raises(InputError) as caught:
        derive(s, solve="never")
    (diagnostic,) = caught.value.diagnostics
    assert limits.failed_phase() == "expanding the Lagrangian"  # what "timed out while" names
    return s, diagnostic.location, diagnostic.message


HEAD = "coordinates: [x, y]\nparameters: [m, k]\n"
PARTICLE = "particles: {p: {mass: m, position: [x, y]}}\n"


@pytest.mark.parametrize(
    ("text", "what"),
    [
        (HEAD + PARTICLE + f"potential: k*{BIG}\n", "potential"),
        (HEAD + PARTICLE + f"kinetic: m*{BIG}*x_dot**2\n", "kinetic energy"),
        (HEAD + f"particles: {{p: {{mass: m, position: ['{BIG}', y]}}}}\n", "position of 'p'"),
        (HEAD + PARTICLE + f"dissipation: k*{BIG}*x_dot**2\n", "dissipation"),
        (HEAD + PARTICLE + f"forces: {{y: 'k*{BIG}'}}\n", "force on 'y'"),
        (HEAD + PARTICLE + f"definitions: {{b: '{BIG}'}}\npotential: k*b\n", "definition 'b'"),
        (HEAD + PARTICLE + f"constraints: ['{BIG}', x - y]\n", "constraint 1"),
        (HEAD + PARTICLE + f"constraints: [x - y, '{BIG}']\n", "constraint 2"),
        (HEAD + PARTICLE + f"velocity_constraints: ['{BIG}*x_dot']\n", "velocity constraint 1"),
        (
            HEAD + PARTICLE + f"velocity_constraints: [x_dot - y_dot, '{BIG}*y_dot']\n",
            "velocity constraint 2",
        ),
    ],
)
def test_a_too_large_expression_is_reported_where_it_is_written(
    text: str, what: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    s, location, message = too_large(text, monkeypatch)
    assert location == s.locations[what]
    assert location.line > 0
    assert message.startswith(f"{what} expands to more than 20 terms: too large to derive")


def test_location_of_falls_back_to_the_file_or_the_system_name() -> None:
    s = system(HEAD + PARTICLE + "potential: k*x**2\n")
    assert location_of(s, "potential") == s.locations["potential"]
    assert location_of(s, None) == Location("s.yaml")
    assert location_of(s, "the Lagrangian") == Location("s.yaml")  # no place in the file
    unnamed = dataclasses.replace(s, source=None, name="spring")
    assert location_of(unnamed, None) == Location("spring")


def test_the_size_before_the_layout_is_charged_to_the_layout_budget(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # the estimated size of every shown expression counts against MAX_LAYOUT (the laid out
    # one against MAX_SHOWN): a layout budget of 2 nodes refuses T = m ẋ²/2 already
    monkeypatch.setattr(limits, "MAX_LAYOUT", 2)
    with pytest.raises(InputError) as caught:
        derive(system(HEAD + PARTICLE + "potential: k*x**2/2\n"), simplify=False)
    assert "more than 2 tree nodes to print" in str(caught.value)


# -- the sympy.physics.mechanics form ---------------------------------------------------------


def test_to_sympy_writes_the_oscillator_in_dynamicsymbols() -> None:
    # m ẍ = −k x, with x a function x(t) of sympy's mechanics time
    from sympy.physics.mechanics import dynamicsymbols

    d = derived(
        "coordinates: [x]\nparameters: [m, k]\n" + "kinetic: m*x_dot**2/2\npotential: k*x**2/2\n"
    )
    form = d.to_sympy()
    x = dynamicsymbols("x")
    assert form.q == (x,)
    ((acceleration, value),) = form.accelerations.items()
    symbol = {s.name: s for s in value.free_symbols}
    assert acceleration == x  # keyed by the coordinate: the value is its ẍ
    assert sp.simplify(value + symbol["k"] * x / symbol["m"]) == 0


def test_a_sum_too_large_on_no_single_line_is_reported_on_the_file(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # 21 components x**a, a = 2..22, each of one term: M = m Σ a² x^(2a−2) has 21 distinct
    # terms, and so has T = ½ M ẋ², formed once all components are in
    monkeypatch.setattr(limits, "MAX_TERMS", 20)
    particles = "".join(
        f"  p{i}: {{mass: m, position: [x**{3 * i + 2}, x**{3 * i + 3}, x**{3 * i + 4}]}}\n"
        for i in range(7)
    )
    s = system("coordinates: [x]\nparameters: [m]\nparticles:\n" + particles)
    with pytest.raises(InputError) as caught:
        derive(s, solve="never")
    (diagnostic,) = caught.value.diagnostics
    assert diagnostic.location == Location("s.yaml")
    assert diagnostic.message.startswith("the Lagrangian expands to more than 20 terms")


def test_a_null_space_that_cannot_be_sampled_is_not_blamed_on_the_constraints() -> None:
    # M = diag(m √(x − 2), m, 0): z has no inertia, but √(x − 2) is not real at the sample
    # point (0.4 < x < 1.3), so no null space is read: the note claims neither z nor the
    # constraints
    d = derived(
        "coordinates: [x, y, z]\nparameters: [m, k]\n"
        "kinetic: m*sqrt(x - 2)*x_dot**2/2 + m*y_dot**2/2\npotential: k*z**2/2\n"
        "constraints: [x - y]\n"
    )
    assert singular_note(d) == SINGULAR_HEAD + CONSTRAINED_CAUSES


# -- what a derivation counts: multipliers, the layout budget, the printed size -----------------

SPRING = HEAD.replace("[x, y]", "[x]") + "particles: {p: {mass: m, position: [x]}}\n"


def test_each_constraint_of_either_kind_has_its_multiplier() -> None:
    # f = z − 2x (λ1) and g = ẏ − 3ẋ (λ2), U = m g z: A = [[−2, 0, 1], [−3, 1, 0]],
    #   m ẍ + 2λ1 + 3λ2 = 0,  m ÿ − λ2 = 0,  m z̈ + m g − λ1 = 0,  z̈ = 2ẍ,  ÿ = 3ẍ
    # so m ẍ + 2(2m ẍ + m g) + 9m ẍ = 0: ẍ = −g/7, ÿ = −3g/7, z̈ = −2g/7.
    d = derived(
        "coordinates: [x, y, z]\nparameters: [m, g]\n"
        "particles: {p: {mass: m, position: [x, y, z]}}\npotential: m*g*z\n"
        "constraints: [z - 2*x]\nvelocity_constraints: [y_dot - 3*x_dot]\n"
    )
    s = N(d)
    assert d.multipliers == (s.lambda_1, s.lambda_2)
    assert d.constraint_jacobian.tolist() == [[-2, 0, 1], [-3, 1, 0]]
    expected = [
        s.m * s.x_ddot + 2 * s.lambda_1 + 3 * s.lambda_2,
        s.m * s.y_ddot - s.lambda_2,
        s.m * s.z_ddot + s.m * s.g - s.lambda_1,
    ]
    assert all(sp.expand(a - b) == 0 for a, b in zip(d.equations, expected, strict=True))
    assert d.accelerations == {s.x: -s.g / 7, s.y: -3 * s.g / 7, s.z: -2 * s.g / 7}


def test_every_expression_past_the_layout_budget_is_counted(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # With a budget of one term, L = m ẋ²/2 − k x²/2 and the equation m ẍ + k x = 0 have two
    # terms each, and everything else (T, U, M = m, F = −k x) one: two expressions.
    from lagrange_cli import simplification

    monkeypatch.setattr(simplification, "LAYOUT_BUDGET", 1)
    d = derived(SPRING + "potential: k*x**2/2\n", solve="never")
    assert d.notes == (
        "2 large expression(s) were laid out without comparing candidate forms (more than 1 terms)",
    )


def test_the_printed_size_is_the_tree_nodes_of_everything_printed(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # T = m ẋ²/2 and U = k x²/2 are Mul(1/2, m, Pow(ẋ, 2)): 6 nodes each; L = 13; M = m: 1;
    # F = −k x: 4; the equation k x + m ẍ: 7. In all 37: a limit of 37 passes, 36 refuses.
    text = SPRING + "potential: k*x**2/2\n"
    monkeypatch.setattr(limits, "MAX_SHOWN", 37)
    d = derived(text, solve="never")
    printed = [d.kinetic, d.potential, d.lagrangian, *d.mass_matrix, *d.forcing, *d.equations]
    assert [limits.tree_size(e) for e in printed] == [6, 6, 13, 1, 4, 7]
    monkeypatch.setattr(limits, "MAX_SHOWN", 36)
    with pytest.raises(InputError) as caught:
        derived(text, solve="never")
    assert "gives equations of more than 36 tree nodes to print" in str(caught.value)
    assert limits.failed_phase() == "forming the Euler–Lagrange equations"  # its last 7 nodes


def test_each_phase_of_a_derivation_is_named_where_it_fails(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # M = m (1 node) and F = −k x (4) are laid out first, then T (6): a limit of 5 stops there.
    text = SPRING + "potential: k*x**2/2\n"
    monkeypatch.setattr(limits, "MAX_SHOWN", 5)
    with pytest.raises(InputError):
        derived(text, solve="never")
    assert limits.failed_phase() == "laying out the mass matrix and forcing"
    # Cramer's rule and the quotients run inside their own phases (what a timeout names)
    from lagrange_cli import mechanics, simplification

    seen: list[str] = []

    def recording(function: Callable[..., object]) -> Callable[..., object]:
        def run(*args: object, **kwargs: object) -> object:
            seen.append(limits.current_phase())
            return function(*args, **kwargs)

        return run

    monkeypatch.setattr(limits, "MAX_SHOWN", 100_000)
    monkeypatch.setattr(mechanics, "_cramer", recording(mechanics._cramer))
    monkeypatch.setattr(mechanics, "quotient", recording(simplification.quotient))
    derived(HEAD + "particles: {p: {mass: m, position: [x + y, y]}}\npotential: k*x*y\n")
    assert seen == ["solving for the accelerations", *["simplifying the accelerations"] * 2]


#: Two masses moving together, U = (m1 + m2) g x: M = m1 + m2, F = −(m1 + m2) g, so ẍ = −g once
#: the common factor m1 + m2 is cancelled, (−g m1 − g m2)/(m1 + m2) as Cramer's rule gives it.
TOGETHER = (
    "coordinates: [x]\nparameters: [m1, m2, g]\n"
    "particles: {a: {mass: m1, position: [x]}, b: {mass: m2, position: [x]}}\n"
    "potential: (m1 + m2)*g*x\n"
)


def test_accelerations_are_simplified_only_when_asked() -> None:
    s = N(d := derived(TOGETHER))
    assert d.accelerations == {s.x: -s.g}
    raw = derive(system(TOGETHER), simplify=False)
    assert raw.accelerations == {s.x: (-s.g * s.m1 - s.g * s.m2) / (s.m1 + s.m2)}


def test_the_quotients_count_against_the_layout_budget(monkeypatch: pytest.MonkeyPatch) -> None:
    # with a budget of one term, solving adds one expression past it: the quotient of two
    # two-term polynomials (−g m1 − g m2)/(m1 + m2)
    from lagrange_cli import simplification

    monkeypatch.setattr(simplification, "LAYOUT_BUDGET", 1)
    unsolved, solved = derived(TOGETHER, solve="never"), derived(TOGETHER)
    note = (
        "{} large expression(s) were laid out without comparing candidate forms (more than 1 terms)"
    )
    assert (unsolved.notes, solved.notes) == ((note.format(6),), (note.format(7),))


def test_velocity_constraints_are_kept_as_written_or_laid_out() -> None:
    # g = (1 + x²)(ẋ − ẏ): laid out as the ring writes it, x²ẋ − x²ẏ + ẋ − ẏ; without
    # simplification the expression of the file itself
    text = (
        HEAD.replace("[m, k]", "[m]")
        + PARTICLE
        + "velocity_constraints: ['(1 + x**2)*(x_dot - y_dot)']\n"
    )
    d = derived(text)
    s = N(d)
    assert d.velocity_constraints == (s.x**2 * s.x_dot - s.x**2 * s.y_dot + s.x_dot - s.y_dot,)
    raw = derive(d.system, simplify=False)
    assert raw.velocity_constraints == d.system.velocity_constraints
    assert raw.velocity_constraints == ((1 + s.x**2) * (s.x_dot - s.y_dot),)


def test_accelerations_too_large_to_lay_out_are_not_formed(monkeypatch: pytest.MonkeyPatch) -> None:
    # The smallest layout budget that derives M q̈ = F leaves no room for the accelerations'
    # estimated size: they are skipped with a note, and the mass-matrix form stands.
    def derives(limit: int) -> bool:
        monkeypatch.setattr(limits, "MAX_LAYOUT", limit)
        try:
            derived(TOGETHER, solve="never")
        except InputError:
            return False
        return True

    smallest = next(n for n in range(1, 1000) if derives(n))
    monkeypatch.setattr(limits, "MAX_LAYOUT", smallest)
    d = derived(TOGETHER)
    assert (d.solve_status, d.accelerations) == ("skipped", None)
    assert d.notes == (
        "explicit accelerations were not formed: they would print more than"
        f" {smallest:,} tree nodes; showing the mass-matrix form M q̈ = F",
    )
    # They are formed once the budget also holds their estimate, that of Cramer's numerator
    # F = −g m1 − g m2 and denominator M = m1 + m2.
    from lagrange_cli.mechanics import make_ring

    ring, s = make_ring(d.system), N(d)
    estimate = ring.nodes(ring.poly(-s.g * (s.m1 + s.m2))) + ring.nodes(ring.poly(s.m1 + s.m2))

    def solves(limit: int) -> bool:
        monkeypatch.setattr(limits, "MAX_LAYOUT", limit)
        return derived(TOGETHER).solve_status == "solved"

    assert next(n for n in range(smallest, smallest + 1000) if solves(n)) == smallest + estimate


def test_a_solve_budget_of_nothing_leaves_the_mass_matrix_form(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(limits, "MAX_SOLVE_WORK", 0)
    d = derived(HEAD + "particles: {p: {mass: m, position: [x + y, y]}}\npotential: k*x*y\n")
    assert (d.solve_status, d.accelerations) == ("skipped", None)
    assert d.notes == (
        "explicit accelerations were not formed: the expansion needs more than 0 term products"
        " to expand; showing the mass-matrix form M q̈ = F",
    )


@pytest.mark.parametrize("free", [["c", "d"], ["c", "d", "e"]])
def test_a_velocity_row_is_not_counted_against_the_automatic_limit(free: list[str]) -> None:
    # 5 or 6 unknowns (q̈ and one λ), one of them a velocity row: within the automatic limit of 5
    # either way. m a'' = −k a + λ, m b'' = −k b − λ, a'' = b'' (ȧ = ḃ): 2 m a'' = −k (a + b);
    # the others are free oscillators.
    names = ["a", "b", *free]
    d = derived(
        f"coordinates: [{', '.join(names)}]\nparameters: [m, k]\n"
        "particles: {p: {mass: m, position: [a, b]}, "
        f"q: {{mass: m, position: [{', '.join(free)}]}}}}\n"
        f"potential: k*({' + '.join(f'{q}**2' for q in names)})/2\n"
        "velocity_constraints: [a_dot - b_dot]\n"
    )
    s = N(d)
    assert d.accelerations is not None, d.notes
    both = -s.k * (s.a + s.b) / (2 * s.m)
    expected = {s.a: both, s.b: both} | {s.table[q]: -s.k * s.table[q] / s.m for q in free}
    assert set(d.accelerations) == set(expected)
    assert all(sp.simplify(d.accelerations[q] - v) == 0 for q, v in expected.items())


def test_unsimplified_accelerations_are_cramers_quotients_in_flat_form() -> None:
    # Cart M at x, bob m at (x + l sin θ, −l cos θ): M = [[M + m, m l cos θ], [m l cos θ, m l²]],
    # F = (m l θ̇² sin θ, −m g l sin θ). det M = M m l² + m² l²/2 − m² l² cos 2θ/2, and by
    # Cramer's rule, in products of sines and cosines written as sums (sin θ cos θ = sin 2θ/2):
    #   num ẍ = F_x m l² − m l cos θ F_θ = l³ m² θ̇² sin θ + g l² m² sin 2θ/2
    #   num θ̈ = (M + m) F_θ − m l cos θ F_x = −M g l m sin θ − g l m² sin θ − l² m² θ̇² sin 2θ/2
    d = derive(
        system(
            "coordinates: [x, theta]\nparameters: [M, m, l, g]\n"
            "particles: {cart: {mass: M, position: [x, 0]},"
            " bob: {mass: m, position: ['x + l*sin(theta)', '-l*cos(theta)']}}\n"
            "potential: -m*g*l*cos(theta)\n"
        ),
        simplify=False,
    )
    s = N(d)
    M, m, ell, g, th, th_dot = s.M, s.m, s.l, s.g, s.theta, s.theta_dot
    det = M * ell**2 * m + ell**2 * m**2 / 2 - ell**2 * m**2 * sp.cos(2 * th) / 2
    num_x = ell**3 * m**2 * th_dot**2 * sp.sin(th) + g * ell**2 * m**2 * sp.sin(2 * th) / 2
    num_th = (
        -M * g * ell * m * sp.sin(th)
        - g * ell * m**2 * sp.sin(th)
        - ell**2 * m**2 * th_dot**2 * sp.sin(2 * th) / 2
    )
    assert d.accelerations == {s.x: num_x / det, th: num_th / det}


def test_accelerations_too_large_to_print_are_not_shown(monkeypatch: pytest.MonkeyPatch) -> None:
    # ẍ = −g is Mul(−1, g): 3 nodes on top of everything else printed.
    everything = derived(TOGETHER, solve="never")
    printed = [everything.kinetic, everything.potential, everything.lagrangian]
    printed += [*everything.mass_matrix, *everything.forcing, *everything.equations]
    before = sum(limits.tree_size(e) for e in printed)
    monkeypatch.setattr(limits, "MAX_SHOWN", before + 3)
    assert derived(TOGETHER).solve_status == "solved"
    monkeypatch.setattr(limits, "MAX_SHOWN", before + 2)
    d = derived(TOGETHER)
    assert (d.solve_status, d.accelerations) == ("skipped", None)
    assert d.notes == (
        f"explicit accelerations are not shown: they would print more than {before + 2:,} tree"
        " nodes; showing the mass-matrix form M q̈ = F",
    )
