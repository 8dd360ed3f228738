"""``lagrange animate``: the page is self-contained, and in a real browser it moves like
``lagrange simulate``.

The browser tests open the page in headless Chromium (driven over the DevTools pipe, see
``tests/browser.py``), check that nothing was logged as an error, advance the page's own RK4
integrator deterministically with ``window.lagrangeStep`` and compare ``window.lagrangeState``
with ``lagrange simulate`` (DOP853 at rtol 1e-11) at the same time; a screenshot must show a
drawing. Without Chromium these tests skip, except under CI (``CI`` set), where they fail.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from browser import Browser, find_chromium
from click.testing import CliRunner

from lagrange_cli.animate import links
from lagrange_cli.cli import main
from lagrange_cli.mechanics import derive
from lagrange_cli.model import load_system, parse_system

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = ROOT / "systems"


def invoke(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.stdout, result.stderr


def write_page(tmp_path: Path, name: str, *extra: str) -> Path:
    target = tmp_path / f"{name}.html"
    code, out, err = invoke("animate", str(SYSTEMS / f"{name}.yaml"), "-o", str(target), *extra)
    assert code == 0, err
    assert out == ""
    return target


def test_page_is_one_self_contained_file(tmp_path: Path) -> None:
    text = write_page(tmp_path, "elastic_pendulum").read_text()
    assert text.startswith("<!DOCTYPE html>")
    assert not re.search(r"https?://|<link|\bsrc\s*=|import\s*\(|fetch\(", text)
    assert "function rhs(t, y, params)" in text
    assert "function positions(t, y, params)" in text
    assert "window.lagrangeStep" in text


def test_title_cannot_break_out_of_the_page(tmp_path: Path) -> None:
    path = tmp_path / "evil.yaml"
    path.write_text(
        "title: </title></script><!--<script>alert(1)</script>\ncoordinates: [x]\n"
        "parameters: {m: {value: 1}}\nparticles: {p: {mass: m, position: [x]}}\n"
        "initial: {x: 0}\n"
    )
    code, out, err = invoke("animate", str(path))
    assert code == 0, err
    assert out.count("<script") == 1 and out.count("</script") == 1 and "<!--" not in out
    assert "&lt;/title&gt;&lt;/script&gt;" in out  # the <title>


def test_missing_value_is_an_error(tmp_path: Path) -> None:
    code, out, err = invoke(
        "animate", str(SYSTEMS / "simple_pendulum.yaml"), "--initial", "theta_dt=1"
    )
    assert code == 2
    assert out == ""
    assert err.startswith("--initial theta_dt=1: error: 'theta_dt' is not a coordinate or velocity")


def test_links_follow_the_positions() -> None:
    def kinds(name: str) -> list[tuple[int, str]]:
        return [(link["pivot"], link["kind"]) for link in links(load_system(SYSTEMS / name))]

    assert kinds("elastic_pendulum.yaml") == [(-1, "spring")]
    assert kinds("double_pendulum.yaml") == [(-1, "rod"), (0, "rod")]
    assert kinds("cart_pole.yaml") == [(-1, "none"), (0, "rod")]  # the pole hangs on the cart
    assert kinds("kapitza_pendulum.yaml") == [(-1, "rod")]  # from the moving support
    assert kinds("kepler.yaml") == [(-1, "none")]  # gravity is not a spring
    free = parse_system(
        "coordinates: [x, y]\nparameters: {m: {value: 1}}\n"
        "particles: {p: {mass: m, position: [x, y]}}\npotential: 9.81*m*y\n",
        "f.yaml",
    )
    assert [link["kind"] for link in links(free)] == ["none"]


# -- in the browser ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    executable = find_chromium()
    if executable is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is required under CI (install it in .ci/run)")
        pytest.skip("chromium is not installed")
    b = Browser(executable)
    try:
        yield b
    finally:
        b.close()


def simulated(name: str, t_end: float, *extra: str) -> list[float]:
    code, out, err = invoke(
        "simulate", str(SYSTEMS / f"{name}.yaml"), "--t-end", str(t_end), "--dt", str(t_end),
        *extra,
    )  # fmt: skip
    assert code == 0, err
    return [float(v) for v in out.splitlines()[-1].split(",")]


@pytest.mark.parametrize(
    ("name", "extra"),
    [
        ("elastic_pendulum", ()),
        ("double_pendulum", ("--solve", "never")),  # the page solves M q̈ = F itself
        ("kapitza_pendulum", ()),  # explicit time dependence
        ("elastic_pendulum", ("--set", "k=30", "--initial", "theta_dot=0.4")),
        ("chaplygin_sled", ()),  # a velocity constraint
        ("differential_drive_robot", ("--solve", "never")),  # three, solved in the page
    ],
)
def test_page_matches_simulate(
    browser: Browser, tmp_path: Path, name: str, extra: tuple[str, ...]
) -> None:
    page = write_page(tmp_path, name, *extra)
    browser.events.clear()
    browser.open(page)
    assert browser.evaluate("typeof window.lagrangeStep") == "function"
    start = browser.evaluate("window.lagrangePause(), window.lagrangeReset()")
    assert start["t"] == 0
    t_end = 1.0
    h = 1e-4 if name == "kapitza_pendulum" else 1e-3  # the pivot of Kapitza's shakes at 200/s
    state = browser.evaluate(f"window.lagrangeStep({h}, {round(t_end / h)})")
    assert state["t"] == pytest.approx(t_end, abs=1e-9)
    sets = tuple(a for a in extra if a != "--solve" and a != "never")
    row = simulated(name, t_end, *sets)
    n = len(state["q"])
    np.testing.assert_allclose(state["q"] + state["qdot"], row[1 : 1 + 2 * n], rtol=0, atol=1e-6)
    assert state["energy"] == pytest.approx(row[1 + 2 * n], abs=1e-6)
    assert browser.errors() == []


def test_readout_shows_the_conserved_quantities(browser: Browser, tmp_path: Path) -> None:
    # a charge in a magnetic field: h is conserved, T + U is not, and the page says so
    browser.events.clear()
    browser.open(write_page(tmp_path, "charged_particle_magnetic"))
    state = browser.evaluate(
        "window.lagrangePause(), window.lagrangeReset(), window.lagrangeStep(1e-3, 1000)"
    )
    row = simulated("charged_particle_magnetic", 1.0)
    assert state["conserved"]["h"] == pytest.approx(row[-1], abs=1e-6)
    text = browser.evaluate("document.getElementById('readout').textContent")
    assert "h (≠ T + U) = " in text and "E = T + U" not in text
    assert browser.errors() == []


KINETIC_ONLY = """\
coordinates: [x, y]
parameters: {k: 1}
kinetic: x_dot**2/2 + y_dot**2
potential: k*x**2/2 + k*y**2
initial: {x: 1, y: 0.5}
"""


def test_nothing_to_draw_says_so_and_plots_the_coordinates(
    browser: Browser, tmp_path: Path
) -> None:
    from PIL import Image

    source = tmp_path / "kinetic.yaml"
    source.write_text(KINETIC_ONLY)
    target = tmp_path / "kinetic.html"
    code, out, err = invoke("animate", str(source), "-o", str(target))
    assert code == 0 and out == ""
    assert err == (
        f"{source}: warning: nothing to draw: the system has no particles or rigid bodies (only"
        " 'kinetic'); the page plots the coordinates against time instead\n"
    )
    browser.events.clear()
    browser.open(target)
    browser.evaluate(
        "window.lagrangePause(); window.lagrangeReset(); window.lagrangeStep(1e-2, 300); 0"
    )
    image = np.asarray(Image.open(io.BytesIO(browser.screenshot())).convert("RGB")).astype(int)
    canvas = image[20:530, 20:650]
    # the two curves: the first two colours of the palette, blue x and red y
    blue = (np.abs(canvas - [31, 119, 180]).sum(axis=-1) < 60).sum()
    red = (np.abs(canvas - [214, 39, 40]).sum(axis=-1) < 60).sum()
    assert blue > 300 and red > 300
    assert browser.errors() == []


def test_planar_rigid_bodies_hang_from_their_hinges() -> None:
    from lagrange_cli.animate import hinges

    # two uniform rods: the first hinged at the origin at half its length a1 = 1 from its centre,
    # the second at a2/2 = 0.35 from its centre, on the first rod
    d = derive(load_system(SYSTEMS / "double_rod_pendulum.yaml"))
    first, second = hinges(d.system, d.system.parameter_values())
    assert first is not None and second is not None
    assert (first["on"], second["on"]) == (-1, 0)
    np.testing.assert_allclose(first["d"], [0, 0.5], atol=1e-12)
    np.testing.assert_allclose(second["d"], [0, 0.35], atol=1e-12)
    # the pole of a cart-pole rides on the cart (a particle); a pulley turns about its centre
    d = derive(load_system(SYSTEMS / "cart_pole.yaml"))
    cart, pole = hinges(d.system, d.system.parameter_values())
    assert cart is None and pole is not None and pole["on"] == 0
    d = derive(load_system(SYSTEMS / "atwood_massive_pulley.yaml"))
    assert hinges(d.system, d.system.parameter_values()) == [None, None, None]


def test_screenshot_shows_a_drawing(browser: Browser, tmp_path: Path) -> None:
    from PIL import Image

    browser.events.clear()
    browser.open(write_page(tmp_path, "double_pendulum"))
    browser.evaluate(
        "window.lagrangePause(); window.lagrangeReset(); window.lagrangeStep(0.01, 50); 0"
    )
    image = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    canvas = np.asarray(image)[20:530, 20:650]  # the canvas, left of the controls
    white = np.all(canvas > 245, axis=-1)
    coloured = np.any(np.abs(np.diff(canvas.astype(int), axis=-1)) > 60, axis=-1)
    assert white.mean() > 0.5  # a white canvas ...
    assert 200 < coloured.sum() < 0.3 * coloured.size  # ... with coloured bodies and trails
    assert browser.errors() == []
    # it animates by itself too: after play, time moves on
    browser.evaluate("document.getElementById('play').click(); 0")
    t0 = browser.evaluate("window.lagrangeState.t")
    browser.call("Runtime.evaluate", expression="new Promise((ok) => setTimeout(ok, 300))",
                 awaitPromise=True)  # fmt: skip
    assert browser.evaluate("window.lagrangeState.t") > t0


# -- 3-D bodies: their body axes ------------------------------------------------------------------
def test_heavy_top_page_has_the_axes_drawing(tmp_path: Path) -> None:
    text = write_page(tmp_path, "heavy_top").read_text()
    assert "function bodyAxes(t, y, params)" in text
    assert "drawAxes(ps);" in text
    assert '"axes": [0]' in text
    assert '"axes": []' in write_page(tmp_path, "double_pendulum").read_text()


def test_heavy_top_axes_in_the_browser(browser: Browser, tmp_path: Path) -> None:
    from PIL import Image

    def rz(a: float) -> np.ndarray:
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    def rx(a: float) -> np.ndarray:
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    browser.events.clear()
    browser.open(write_page(tmp_path, "heavy_top"))
    for _ in range(3):
        state = browser.evaluate("window.lagrangePause(), window.lagrangeStep(1e-3, 150)")
        (frame,) = browser.evaluate("window.lagrangeAxes()")
        assert frame["body"] == 0
        r = np.array(frame["R"]).reshape(3, 3)
        np.testing.assert_allclose(r.T @ r, np.eye(3), rtol=0, atol=1e-12)
        phi, theta, psi = state["q"]
        np.testing.assert_allclose(r, rz(phi) @ rx(theta) @ rz(psi), rtol=0, atol=1e-12)
    # at t = 0 (θ = 0.4, φ = ψ = 0) body x is the fixed x axis, drawn 60 px long, and body y
    # leans up and to the right: both clear of the disc
    browser.evaluate("window.lagrangeReset(), window.lagrangeStep(1e-3, 0)")
    image = np.asarray(Image.open(io.BytesIO(browser.screenshot())).convert("RGB")).astype(int)
    canvas = image[20:530, 20:650]
    for colour in ((0xD6, 0x27, 0x28), (0x2C, 0xA0, 0x2C)):  # body x and y axes
        near = np.all(np.abs(canvas - np.array(colour)) < 30, axis=-1)
        assert near.sum() > 40  # 90 and 74 measured; 0 without the axes
    assert browser.errors() == []
