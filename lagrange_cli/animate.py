"""The animation page: one self-contained HTML file that integrates and draws a system.

:func:`page` writes the generated JavaScript right-hand side (:mod:`lagrange_cli.codegen`),
the energy and body positions as JavaScript functions, a classical RK4 integrator and a canvas
drawing into the template below: no network, no CDN, no build step. The page exposes
``window.lagrangeState`` ({t, q, qdot, energy, conserved}) and ``window.lagrangeStep(dt, n)``
(n RK4 steps of size dt, deterministic) for tests and scripting.

Drawing: a body's position is projected onto the page as (x, y) for planar positions, (x, z)
for three components (z is usually the vertical) and (x, 0) on a line. Each body is joined to
its pivot — the earlier body whose relative position depends on fewer coordinates, or else the
part of its own position that depends on no coordinate (the origin, or a driven support) —
by a rod where their distance is constant, or by a zig-zag spring where it varies and the
potential has a quadratic term in the coordinates it depends on. A 3-D rigid body also shows
its three body axes (the columns of R, generated as the JavaScript ``bodyAxes``) in the same
oblique projection as ``simulate --plot`` (:data:`lagrange_cli.simulate.OBLIQUE`).
"""

from __future__ import annotations

import html
import json
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from . import limits

#: A body's squared distance to its pivot is simplified (to recognize a rod) only up to this
#: many tree nodes: ``trigsimp`` of a long Fourier series takes minutes.
TRIGSIMP_BUDGET = 120

if TYPE_CHECKING:
    import sympy as sp

    from .bodies import Body
    from .mechanics import Derivation
    from .model import System


#: What ``lagrange animate`` says of a system given by ``kinetic`` alone (no bodies).
NOTHING_TO_DRAW = (
    "nothing to draw: the system has no particles or rigid bodies (only 'kinetic'); the page"
    " plots the coordinates against time instead"
)


def project(body: Body) -> tuple[sp.Expr, sp.Expr]:
    """The two coordinates a body is drawn at: (x, y), (x, z) or (x, 0)."""
    import sympy as sp

    p = body.position
    if len(p) >= 3:
        return (p[0], p[2])
    if len(p) == 2:
        return (p[0], p[1])
    return (p[0], sp.S.Zero)


def links(system: System) -> list[dict[str, Any]]:
    """For each body, its pivot (another body's index, or -1 for its own anchor) and the link
    kind: ``rod``, ``spring`` or ``none``."""
    import sympy as sp

    coords = set(system.state.q)
    points = [project(b) for b in system.bodies]
    out = []
    for i, body in enumerate(system.bodies):
        own = _free(points[i]) & coords
        best: tuple[int, int] | None = None
        for j in range(len(points)):
            if j == i:
                continue
            deps = _free((points[i][0] - points[j][0], points[i][1] - points[j][1])) & coords
            if deps and len(deps) < len(own) and (best is None or len(deps) < best[0]):
                best = (len(deps), j)
        pivot = best[1] if best is not None else -1
        anchor = anchor_point(points[i], coords)
        other = points[pivot] if pivot >= 0 else anchor
        d = (points[i][0] - other[0], points[i][1] - other[1])
        distance2 = d[0] ** 2 + d[1] ** 2
        if limits.tree_size(distance2, TRIGSIMP_BUDGET) <= TRIGSIMP_BUDGET:  # else: no rod
            distance2 = sp.trigsimp(sp.expand(distance2))
        deps = distance2.free_symbols & coords
        if not deps and distance2 != 0 and system.state.time not in distance2.free_symbols:
            kind = "rod"
        elif deps and len(body.position) >= 2 and _has_spring(system.potential, deps):
            kind = "spring"
        else:
            kind = "none"
        out.append({"body": i, "pivot": pivot, "kind": kind})
    return out


def hinges(system: System, values: dict[str, float]) -> list[dict[str, Any] | None]:
    """For each planar rigid body, the point of it that stays fixed or rides on another body.

    A body at centre c(q) turned by φ(q) hangs from the point c + R(σφ) d of it, d constant in
    the body, when that point is a fixed anchor a (c + R d = a), another body's point
    (c_j + R(σφ_j) e) or a particle's position p_j; σ = ±1 is the sense of φ. Each case is
    linear in the unknowns (d and a, e), so it is solved by least squares at random states and
    accepted when the residual vanishes. Returns ``{"d": [dx, dy], "sense": σ, "on": j}``
    (``on`` −1 for a fixed anchor) or None (a particle, a 3-D body, or no such point).
    """
    import numpy as np
    import sympy as sp

    s = system.state
    bodies = system.bodies
    planar = [b.angle is not None and b.rotation is None for b in bodies]
    if not any(planar):
        return [None] * len(bodies)
    subs = {p.symbol: sp.Float(values[p.name]) for p in system.parameters if p.name in values}
    points = [project(b) for b in bodies]
    exprs: list[sp.Expr] = []
    for b, point in zip(bodies, points, strict=True):
        exprs += [point[0], point[1], b.angle if b.angle is not None else sp.S.Zero]
    exprs = [sp.sympify(e).xreplace(subs) for e in exprs]
    args = (s.time, *s.q)
    if any(e.free_symbols - set(args) for e in exprs):
        return [None] * len(bodies)
    function = sp.lambdify(args, exprs, modules="numpy")
    rng = np.random.default_rng(7)
    samples = []
    for _ in range(8):
        state = rng.uniform(-math.pi, math.pi, len(args))
        with np.errstate(all="ignore"):
            samples.append(np.asarray(function(*state), dtype=float).reshape(len(bodies), 3))
    if not all(np.all(np.isfinite(v)) for v in samples):
        return [None] * len(bodies)

    def rot(phi: float) -> Any:
        return np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])

    def solve(i: int, j: int, sense: float) -> Any:
        rows, rhs = [], []
        for v in samples:
            block = [rot(sense * v[i, 2])]
            if j == -1:
                block.append(-np.eye(2))  # unknown fixed anchor a
                target = -v[i, :2]
            elif planar[j]:
                block.append(-rot(sense * v[j, 2]))  # unknown point e of body j
                target = v[j, :2] - v[i, :2]
            else:
                target = v[j, :2] - v[i, :2]  # a particle's position
            rows.append(np.hstack(block))
            rhs.append(target)
        matrix, vector = np.vstack(rows), np.concatenate(rhs)
        x, *_ = np.linalg.lstsq(matrix, vector, rcond=None)
        scale = max(float(np.max(np.abs(vector))), 1.0)
        if np.max(np.abs(matrix @ x - vector)) > 1e-9 * scale:
            return None
        return x[:2]

    out: list[dict[str, Any] | None] = []
    for i in range(len(bodies)):
        found = None
        if planar[i]:
            for j in (-1, *[k for k in range(i) if k != i], *range(i + 1, len(bodies))):
                for sense in (1.0, -1.0):
                    d = solve(i, j, sense)
                    if d is not None and float(np.hypot(*d)) > 1e-9:
                        found = {"d": [float(d[0]), float(d[1])], "sense": sense, "on": j}
                        break
                if found is not None:
                    break
        out.append(found)
    return out


def anchor_point(point: tuple[sp.Expr, sp.Expr], coords: set[Any]) -> tuple[sp.Expr, sp.Expr]:
    """The part of a position that depends on no coordinate (the pivot it hangs from)."""
    import sympy as sp

    def fixed(e: sp.Expr) -> sp.Expr:
        terms = sp.Add.make_args(sp.expand(e))
        return sp.Add(*[term for term in terms if not (term.free_symbols & coords)])

    return (fixed(point[0]), fixed(point[1]))


def _free(exprs: Sequence[sp.Expr]) -> set[Any]:
    out: set[Any] = set()
    for e in exprs:
        out |= e.free_symbols
    return out


def _has_spring(potential: sp.Expr, deps: set[Any]) -> bool:
    """Whether U has a term that is a quadratic polynomial in exactly the coordinates ``deps``."""
    import sympy as sp

    for term in sp.Add.make_args(sp.expand(potential)):
        if not term.free_symbols & deps:
            continue
        if term.is_polynomial(*deps) and sp.Poly(term, *deps).total_degree() == 2:
            return True
    return False


def _slider(name: str, value: float, kind: str, positive: bool = False) -> dict[str, Any]:
    """A slider's range around ``value``."""
    if kind == "parameter":
        if positive:
            low, high = value / 10, value * 3
        else:
            span = max(abs(value) * 3, 1.0)
            low, high = -span, span
    else:
        span = max(abs(value) * 2, 1.0 if kind == "velocity" else math.pi)
        low, high = value - span, value + span
    return {"name": name, "value": value, "min": low, "max": high, "kind": kind}


def page(
    derivation: Derivation, assignments: Sequence[str] = (), initial: Sequence[str] = ()
) -> str:
    """The HTML text of the animation page for ``derivation``."""
    import sympy as sp

    from .codegen import build_program, emit_js, emit_js_function
    from .numeric import (
        check_initial_velocities,
        conserved_of,
        needed_parameters,
        resolve_initial,
        resolve_parameters,
    )
    from .render import unicode_name
    from .rigid3d import rotation_matrices
    from .simulate import AXIS_COLORS, OBLIQUE

    system = derivation.system
    values = resolve_parameters(system, assignments, needed=needed_parameters(derivation))
    y0 = resolve_initial(system, initial)
    y0, _ = check_initial_velocities(derivation, values, y0)  # rounding removed, else refused
    program = build_program(derivation, "js")
    rhs = emit_js(program, module_footer=False)
    coords = set(system.state.q)
    points = [project(b) for b in system.bodies]
    flat: list[sp.Expr] = []
    for point in points:
        flat += [point[0], point[1]]
    for point in points:
        flat += list(anchor_point(point, coords))
    positions = emit_js_function(system, "positions", flat or [sp.S.Zero])
    rotations = rotation_matrices(system)
    frames = [i for i, b in enumerate(system.bodies) if b.name in rotations]
    entries: list[sp.Expr] = []
    for i in frames:
        entries += list(rotations[system.bodies[i].name])  # row-major R, columns = body axes
    axes = emit_js_function(system, "bodyAxes", entries or [sp.S.Zero])
    # a planar rigid body is drawn turned by its angle (0 for particles and 3-D bodies)
    turns = [b.angle if b.angle is not None and b.rotation is None else sp.S.Zero
             for b in system.bodies]  # fmt: skip
    angles = emit_js_function(system, "bodyAngles", turns or [sp.S.Zero])
    body_hinges = hinges(system, values)
    energy = emit_js_function(system, "energy", [derivation.kinetic + derivation.potential])
    quantities = conserved_of(derivation)
    conserved = emit_js_function(
        system, "conserved", [c.expression for c in quantities] or [sp.S.Zero]
    )
    readouts = [
        {
            "name": c.name,
            "label": "h" if c.name == "h" else "p_" + unicode_name(c.name[2:]),
            "totalEnergy": bool(c.equals_total_energy),
        }
        for c in quantities
    ]
    n = system.state.n
    names = [q.name for q in (*system.state.q, *system.state.qd)]
    sliders = [
        _slider(p.name, values.get(p.name, 1.0), "parameter", bool(p.symbol.is_positive))
        for p in system.parameters
    ]
    sliders += [
        _slider(name, y0[i], "coordinate" if i < n else "velocity") for i, name in enumerate(names)
    ]
    config = {
        "name": system.name,
        "title": system.title or system.name,
        "n": n,
        "names": names,
        "parameters": {p.name: values.get(p.name, 1.0) for p in system.parameters},
        "initial": y0,
        "bodies": [
            {
                "name": b.name,
                "mass": _number_or_one(b.mass, values, system),
                "rigid": b.inertia is not None,
            }
            for b in system.bodies
        ],
        "links": [
            {**link, "kind": "none"} if hinge is not None else link
            for link, hinge in zip(links(system), body_hinges, strict=True)
        ],
        "hinges": body_hinges,
        "axes": frames,
        "oblique": [OBLIQUE[0][1], OBLIQUE[1][1]],
        "axisColors": list(AXIS_COLORS),
        "sliders": sliders,
        "conservesEnergy": any(c["totalEnergy"] for c in readouts),
        "plotCoordinates": not system.bodies,  # nothing to draw: q(t) instead
        "coordinates": [q.name for q in system.state.q],
        "conserved": readouts,
        "mode": program.mode,
    }
    script = "\n".join([rhs, positions, axes, angles, energy, conserved])
    text = _TEMPLATE.replace("@@TITLE@@", html.escape(system.title or system.name))
    text = text.replace("/*@@CONFIG@@*/", _script_json(config))
    # User text reaches the script only in comments; keep it from ending or re-opening a script.
    for bad, good in (("</", "<\\/"), ("<!--", "<\\!--"), ("<script", "<\\script")):
        script = script.replace(bad, good)
    return text.replace("/*@@GENERATED@@*/", script)


def _number_or_one(expr: sp.Expr, values: dict[str, float], system: System) -> float:
    """A body's mass at the parameter values (1 where it is not a plain number)."""
    import sympy as sp

    substituted = sp.sympify(expr).xreplace(
        {p.symbol: values[p.name] for p in system.parameters if p.name in values}
    )
    try:
        value = float(substituted)
    except (TypeError, ValueError):
        return 1.0
    return value if math.isfinite(value) and value > 0 else 1.0


def _script_json(data: object) -> str:
    """JSON safe inside a <script> element."""
    text = json.dumps(data, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


_TEMPLATE = r"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>@@TITLE@@</title>
<style>
  body { font: 14px/1.4 system-ui, sans-serif; margin: 0; background: #f6f6f3; color: #222; }
  main { display: flex; flex-wrap: wrap; gap: 16px; padding: 16px; }
  canvas { background: #fff; border: 1px solid #ccc; border-radius: 4px; max-width: 100%; }
  #panel { min-width: 260px; max-width: 360px; }
  h1 { font-size: 18px; margin: 0 0 8px; }
  .row { display: grid; grid-template-columns: 90px 1fr 70px; gap: 6px; align-items: center; }
  .row output { font-variant-numeric: tabular-nums; text-align: right; }
  fieldset { border: 1px solid #ddd; margin: 8px 0; padding: 6px 8px; }
  button { margin-right: 6px; padding: 4px 10px; }
  #readout { font-variant-numeric: tabular-nums; margin: 8px 0; white-space: pre; }
  #error { color: #b00; }
</style>
</head>
<body>
<main>
  <canvas id="view" width="640" height="520"></canvas>
  <div id="panel">
    <h1 id="title"></h1>
    <div>
      <button id="play" type="button">Pause</button>
      <button id="reset" type="button">Reset</button>
    </div>
    <div class="row"><label for="speed">speed</label>
      <input id="speed" type="range" min="0.05" max="4" step="0.05" value="1">
      <output id="speed-value">1.00×</output></div>
    <div id="readout"></div>
    <div id="error"></div>
    <fieldset id="parameters"><legend>parameters</legend></fieldset>
    <fieldset id="initial"><legend>initial state (applied on change)</legend></fieldset>
  </div>
</main>
<script>
"use strict";
const CONFIG = /*@@CONFIG@@*/;
/*@@GENERATED@@*/
(function () {
  const n = CONFIG.n;
  const H = 1e-3;             // RK4 step of the animation (s)
  const TRAIL = 400;          // samples kept per body
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const params = Object.assign({}, CONFIG.parameters);
  let y0 = CONFIG.initial.slice();
  let y = y0.slice();
  let t = 0;
  let running = true;
  let speed = 1;
  let trails = CONFIG.bodies.map(() => []);
  let view = { cx: 0, cy: 0, scale: 100 };
  let failed = "";

  function rk4(tt, yy, h) {
    const k1 = rhs(tt, yy, params);
    const y2 = yy.map((v, i) => v + 0.5 * h * k1[i]);
    const k2 = rhs(tt + 0.5 * h, y2, params);
    const y3 = yy.map((v, i) => v + 0.5 * h * k2[i]);
    const k3 = rhs(tt + 0.5 * h, y3, params);
    const y4 = yy.map((v, i) => v + h * k3[i]);
    const k4 = rhs(tt + h, y4, params);
    return yy.map((v, i) => v + (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]));
  }

  function advance(h, steps) {
    for (let s = 0; s < steps; s++) {
      const next = rk4(t, y, h);
      if (!next.every(Number.isFinite)) {
        failed = "the motion reached a singular state at t = " + t.toFixed(4);
        running = false;
        break;
      }
      y = next;
      t += h;
    }
  }

  function points(tt, yy) {
    const flat = positions(tt, yy, params);
    const m = CONFIG.bodies.length;
    const out = [];
    for (let i = 0; i < m; i++) {
      const a = 2 * m + 2 * i;
      out.push({ x: flat[2 * i], y: flat[2 * i + 1], ax: flat[a], ay: flat[a + 1] });
    }
    return out;
  }

  function fitView() {
    // Run a silent preview of 10 s to find the extent of the motion.
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    const grow = (px, py) => {
      if (!Number.isFinite(px) || !Number.isFinite(py)) return;
      lo = [Math.min(lo[0], px), Math.min(lo[1], py)];
      hi = [Math.max(hi[0], px), Math.max(hi[1], py)];
    };
    let tt = 0, yy = y0.slice();
    for (let s = 0; s <= 1000; s++) {
      for (const p of points(tt, yy)) { grow(p.x, p.y); grow(p.ax, p.ay); }
      const next = rk4(tt, yy, 0.01);
      if (!next.every(Number.isFinite)) break;
      yy = next; tt += 0.01;
    }
    if (!Number.isFinite(lo[0])) { lo = [-1, -1]; hi = [1, 1]; }
    const w = Math.max(hi[0] - lo[0], 1e-3), h = Math.max(hi[1] - lo[1], 1e-3);
    const size = Math.max(w, h, 0.1);
    view = {
      cx: (lo[0] + hi[0]) / 2,
      cy: (lo[1] + hi[1]) / 2,
      scale: 0.8 * Math.min(
        canvas.width / Math.max(w, size * 0.2), canvas.height / Math.max(h, size * 0.2)),
    };
  }

  const toX = (x) => canvas.width / 2 + (x - view.cx) * view.scale;
  const toY = (v) => canvas.height / 2 - (v - view.cy) * view.scale;

  function spring(x1, y1, x2, y2) {
    const dx = x2 - x1, dy = y2 - y1, len = Math.hypot(dx, dy);
    if (len < 1e-9) return;
    const ux = dx / len, uy = dy / len, coils = 12, amp = 6;
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    const lead = 0.1 * len;
    ctx.lineTo(x1 + ux * lead, y1 + uy * lead);
    for (let k = 0; k < coils; k++) {
      const s = lead + (k + 0.5) * (len - 2 * lead) / coils;
      const side = k % 2 ? -amp : amp;
      ctx.lineTo(x1 + ux * s - uy * side, y1 + uy * s + ux * side);
    }
    ctx.lineTo(x2 - ux * lead, y2 - uy * lead);
    ctx.lineTo(x2, y2);
    ctx.stroke();
  }

  // A 3-D body's axes: the columns of R, projected like the plot's (x right, z up, y receding
  // at 45 degrees, half length), AXIS px long, from the body's drawn centre.
  const AXIS = 60;
  function axesNow() {
    const flat = bodyAxes(t, y, params);
    return CONFIG.axes.map((body, k) => ({ body: body, R: flat.slice(9 * k, 9 * k + 9) }));
  }

  function drawAxes(ps) {
    if (CONFIG.axes.length === 0) return;
    ctx.lineWidth = 3;
    for (const frame of axesNow()) {
      const p = ps[frame.body], sx = toX(p.x), sy = toY(p.y), R = frame.R;
      for (let k = 0; k < 3; k++) {
        const u = R[k] + CONFIG.oblique[0] * R[3 + k];
        const v = R[6 + k] + CONFIG.oblique[1] * R[3 + k];
        ctx.strokeStyle = CONFIG.axisColors[k];
        ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(sx + AXIS * u, sy - AXIS * v); ctx.stroke();
      }
    }
  }

  const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b"];

  // Nothing to draw (only 'kinetic'): each coordinate against time, the last WINDOW seconds.
  const WINDOW = 10;
  let history = [];
  function drawPlot() {
    history.push([t, y.slice(0, n)]);
    while (history.length > 2 && history[0][0] < t - WINDOW) history.shift();
    let lo = Infinity, hi = -Infinity;
    for (const [, q] of history) for (const v of q) {
      if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    }
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const pad = 40, w = canvas.width - 2 * pad, h = canvas.height - 2 * pad;
    const t0 = Math.max(0, t - WINDOW);
    const px = (tt) => pad + w * (tt - t0) / WINDOW;
    const py = (v) => pad + h * (1 - (v - lo) / (hi - lo));
    ctx.strokeStyle = "#999"; ctx.lineWidth = 1;
    ctx.strokeRect(pad, pad, w, h);
    ctx.fillStyle = "#444"; ctx.font = "12px system-ui, sans-serif";
    ctx.fillText(hi.toPrecision(3), 4, pad + 4);
    ctx.fillText(lo.toPrecision(3), 4, pad + h);
    const span = "t = " + t0.toFixed(1) + " … " + (t0 + WINDOW).toFixed(1) + " s";
    ctx.fillText(span, pad, pad + h + 24);
    CONFIG.coordinates.forEach((name, i) => {
      ctx.strokeStyle = COLORS[i % COLORS.length]; ctx.lineWidth = 2;
      ctx.beginPath();
      history.forEach(([tt, q], k) => {
        if (k === 0) ctx.moveTo(px(tt), py(q[i])); else ctx.lineTo(px(tt), py(q[i]));
      });
      ctx.stroke();
      ctx.fillStyle = COLORS[i % COLORS.length];
      ctx.fillText(name, pad + w - 80, pad + 16 + 16 * i);
    });
  }

  function draw() {
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (CONFIG.plotCoordinates) {
      drawPlot();
      readout();
      return;
    }
    const ps = points(t, y);
    // trails
    ps.forEach((p, i) => {
      const trail = trails[i];
      trail.push([p.x, p.y]);
      if (trail.length > TRAIL) trail.shift();
      for (let k = 1; k < trail.length; k++) {
        ctx.strokeStyle = COLORS[i % COLORS.length];
        ctx.globalAlpha = 0.6 * k / trail.length;
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(toX(trail[k - 1][0]), toY(trail[k - 1][1]));
        ctx.lineTo(toX(trail[k][0]), toY(trail[k][1]));
        ctx.stroke();
      }
    });
    ctx.globalAlpha = 1;
    // links
    ctx.strokeStyle = "#444";
    ctx.lineWidth = 2;
    for (const link of CONFIG.links) {
      if (link.kind === "none") continue;
      const p = ps[link.body];
      const q = link.pivot >= 0 ? ps[link.pivot] : { x: p.ax, y: p.ay };
      const x1 = toX(q.x), y1 = toY(q.y), x2 = toX(p.x), y2 = toY(p.y);
      if (link.kind === "rod") {
        ctx.beginPath(); ctx.moveTo(x1, y1); ctx.lineTo(x2, y2); ctx.stroke();
      } else {
        spring(x1, y1, x2, y2);
      }
      if (link.pivot < 0) {
        ctx.fillStyle = "#444";
        ctx.fillRect(x1 - 4, y1 - 4, 8, 8);
      }
    }
    // bodies
    const maxMass = Math.max(...CONFIG.bodies.map((b) => b.mass), 1e-12);
    drawAxes(ps);
    const turns = bodyAngles(t, y, params);
    ps.forEach((p, i) => {
      const r = 6 + 8 * Math.cbrt(CONFIG.bodies[i].mass / maxMass);
      ctx.fillStyle = COLORS[i % COLORS.length];
      ctx.beginPath();
      const hinge = CONFIG.hinges[i];
      if (CONFIG.bodies[i].rigid && hinge) {
        // a bar from the point it hangs from, through its centre, as far again
        const phi = hinge.sense * turns[i], c = Math.cos(phi), s = Math.sin(phi);
        const dx = c * hinge.d[0] - s * hinge.d[1], dy = s * hinge.d[0] + c * hinge.d[1];
        ctx.strokeStyle = COLORS[i % COLORS.length];
        ctx.lineWidth = 8;
        ctx.lineCap = "round";
        ctx.beginPath();
        ctx.moveTo(toX(p.x + dx), toY(p.y + dy));
        ctx.lineTo(toX(p.x - dx), toY(p.y - dy));
        ctx.stroke();
        ctx.lineCap = "butt";
        if (hinge.on < 0) {
          ctx.fillStyle = "#444";
          ctx.fillRect(toX(p.x + dx) - 4, toY(p.y + dy) - 4, 8, 8);
        }
        return;
      }
      if (CONFIG.bodies[i].rigid) {
        // a disc with a spoke, turned by its angle
        const phi = turns[i];
        ctx.arc(toX(p.x), toY(p.y), r, 0, 2 * Math.PI);
        ctx.fill();
        ctx.strokeStyle = "#fff";
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(toX(p.x), toY(p.y));
        ctx.lineTo(toX(p.x) + r * Math.cos(phi), toY(p.y) - r * Math.sin(phi));
        ctx.stroke();
        return;
      } else {
        ctx.arc(toX(p.x), toY(p.y), r, 0, 2 * Math.PI);
      }
      ctx.fill();
    });
    readout();
  }

  function readout() {
    // the conserved quantities, each with its drift from t = 0; T + U only where it is h
    const now = conserved(t, y, params);
    const lines = ["t = " + t.toFixed(3) + " s"];
    CONFIG.conserved.forEach((c, i) => {
      const label = c.name === "h" ? (c.totalEnergy ? "h = T + U" : "h (≠ T + U)") : c.label;
      const scale = Math.abs(start[i]) > 1e-12 ? Math.abs(start[i]) : 1;
      const drift = Math.abs(now[i] - start[i]) / scale;
      lines.push(label + " = " + now[i].toPrecision(10) +
        "  (drift " + drift.toExponential(1) + ")");
    });
    if (CONFIG.conserved.length === 0) lines.push("(nothing is conserved here)");
    document.getElementById("readout").textContent = lines.join("\n");
    document.getElementById("error").textContent = failed;
  }

  let last = null;
  function frame(now) {
    if (running && last !== null) {
      const elapsed = Math.min((now - last) / 1000, 0.05) * speed;
      const steps = Math.max(1, Math.round(elapsed / H));
      advance(elapsed / steps, steps);
    }
    last = now;
    draw();
    requestAnimationFrame(frame);
  }

  let start = [];
  function reset() {
    y = y0.slice();
    t = 0;
    history = [];
    start = conserved(0, y, params);
    failed = "";
    trails = CONFIG.bodies.map(() => []);
    fitView();
    draw();
  }

  function setRunning(on) {
    running = on;
    document.getElementById("play").textContent = on ? "Pause" : "Play";
  }

  function addSlider(spec) {
    const box = document.getElementById(spec.kind === "parameter" ? "parameters" : "initial");
    const row = document.createElement("div");
    row.className = "row";
    const label = document.createElement("label");
    label.textContent = spec.name;
    const input = document.createElement("input");
    input.type = "range";
    input.min = String(spec.min);
    input.max = String(spec.max);
    input.step = String((spec.max - spec.min) / 500);
    input.value = String(spec.value);
    input.dataset.name = spec.name;
    const out = document.createElement("output");
    out.textContent = Number(spec.value).toPrecision(4);
    input.addEventListener("input", () => {
      const v = Number(input.value);
      out.textContent = v.toPrecision(4);
      if (spec.kind === "parameter") {
        params[spec.name] = v;
        start = conserved(t, y, params);  // a new system: drift counts from here
      } else {
        y0[CONFIG.names.indexOf(spec.name)] = v;
        reset();
      }
    });
    row.append(label, input, out);
    box.append(row);
  }

  document.getElementById("title").textContent = CONFIG.title;
  document.getElementById("play").addEventListener("click", () => setRunning(!running));
  document.getElementById("reset").addEventListener("click", reset);
  document.getElementById("speed").addEventListener("input", (ev) => {
    speed = Number(ev.target.value);
    document.getElementById("speed-value").textContent = speed.toFixed(2) + "×";
  });
  CONFIG.sliders.forEach(addSlider);

  Object.defineProperty(window, "lagrangeState", {
    get: () => {
      const values = conserved(t, y, params);
      const named = {};
      CONFIG.conserved.forEach((c, i) => { named[c.name] = values[i]; });
      return { t: t, q: y.slice(0, n), qdot: y.slice(n), energy: energy(t, y, params)[0],
               conserved: named };
    },
  });
  // Deterministic stepping for tests and scripts: pause, then n RK4 steps of size dt.
  window.lagrangeStep = function (dt, count) {
    setRunning(false);
    advance(dt, count);
    draw();
    return window.lagrangeState;
  };
  window.lagrangeReset = function () { reset(); return window.lagrangeState; };
  window.lagrangePause = function () { setRunning(false); };
  window.lagrangeParameters = params;
  // Each 3-D body's rotation matrix R (row-major) at the current state.
  window.lagrangeAxes = function () { return axesNow(); };

  reset();
  requestAnimationFrame(frame);
})();
</script>
</body>
</html>
"""
