"""Every system in every LaTeX variant fits the page: pdflatex reports no Overfull \\hbox > 1 pt.

One pdflatex run per variant and document class holds every system (blocks separated by
markers, see :mod:`latex_check`), so the suite compiles 15 documents, not 400. The values laid
out are checked against the derivation: the text output, parsed back, equals the derivation's
accelerations, M and F at random states.
"""

from __future__ import annotations

import functools
import random
import re
import shutil
import sys
from pathlib import Path

import pytest
import sympy as sp

sys.path.insert(0, str(Path(__file__).parent))
from latex_check import standalone_body, widest_overfull

from lagrange_cli.document import document
from lagrange_cli.errors import InputError
from lagrange_cli.layout.names import unicode_name
from lagrange_cli.mechanics import Derivation, derive
from lagrange_cli.model import load_system

ROOT = Path(__file__).resolve().parent.parent
SYSTEMS = sorted(p.stem for p in (ROOT / "systems").glob("*.yaml"))
VARIANTS = ["plain", "hamiltonian", "steps", "mass-matrix", "modes"]
TOLERANCE = 1.0  # pt
pytestmark = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="needs pdflatex")


@functools.cache
def derivation(name: str, mass_matrix: bool = False) -> Derivation:
    return derive(
        load_system(ROOT / "systems" / f"{name}.yaml"), solve="never" if mass_matrix else "auto"
    )


def output(name: str, variant: str, standalone: bool, width: float | None = None) -> str | None:
    d = derivation(name, variant == "mass-matrix")
    if variant == "modes":
        from lagrange_cli.modes import analyse, sections
        from lagrange_cli.render import render

        try:
            analysis = analyse(d)
        except InputError:  # constrained coordinates: modes does not apply
            return None
        return render(
            d, "latex", standalone=standalone, sections=sections(analysis, "latex"), width=width
        )
    return document(
        d,
        "latex",
        standalone=standalone,
        hamiltonian=variant == "hamiltonian",
        steps=variant == "steps",
        width=width,
    )


KINDS = {
    "standalone": None,
    "fragment": "\\documentclass{article}\n\\usepackage{amsmath,amssymb}",
    "twocolumn": "\\documentclass[twocolumn]{article}\n\\usepackage{amsmath,amssymb}",
}


@pytest.mark.timeout(900)
@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_system_fits_the_page(variant: str, kind: str) -> None:
    blocks: dict[str, str] = {}
    preamble = KINDS[kind]
    for name in SYSTEMS:
        text = output(name, variant, kind == "standalone", 229.5 if kind == "twocolumn" else None)
        if text is None:
            continue
        if kind == "standalone":
            preamble, body = standalone_body(text)
            blocks[name] = body
        else:
            blocks[name] = text
    assert preamble is not None
    widest, _ = widest_overfull(blocks, preamble, timeout=600)
    over = {name: w for name, w in widest.items() if w > TOLERANCE}
    assert over == {}, f"Overfull \\hbox over {TOLERANCE} pt ({variant}, {kind}): {over}"


# -- values -------------------------------------------------------------------------------------
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789", strict=True))


def parse_text(text: str, symbols: dict[str, sp.Symbol]) -> sp.Expr:
    """An expression of the text output read back into SymPy (our own output, in a test)."""
    names = sorted(symbols, key=len, reverse=True)
    for k, shown in enumerate(names):
        text = text.replace(shown, f" S{k}_ ")
    text = re.sub(
        r"[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: "**" + "".join(_SUPERSCRIPTS[c] for c in m.group(0)), text
    )
    text = text.replace("·", "*").replace("−", "-").replace("^", "**").replace("π", "pi")
    local = {f"S{k}_": symbols[shown] for k, shown in enumerate(names)}
    return sp.parse_expr(text, local_dict=local)


@pytest.mark.timeout(600)
@pytest.mark.parametrize("name", SYSTEMS)
def test_the_laid_out_values_are_the_derivation(name: str) -> None:
    d = derivation(name)
    text = document(d, "text")
    free = set(d.mass_matrix.free_symbols) | set(d.forcing.free_symbols) | {d.state.time}
    if d.accelerations is not None:
        for a in d.accelerations.values():
            free |= a.free_symbols
    symbols = {unicode_name(s.name): s for s in free if isinstance(s, sp.Symbol)}
    rng = random.Random(name)
    point = {s: sp.Float(rng.uniform(0.3, 1.7)) for s in symbols.values()}
    rows = dict(
        line[2:].split(" = ", 1)
        for line in text.splitlines()
        if line.startswith("  ") and " = " in line
    )
    checked = 0
    if d.accelerations is not None:
        for q, qdd in zip(d.state.q, d.state.qdd, strict=True):
            shown = parse_text(rows[unicode_name(qdd.name)], symbols)
            expected = d.accelerations[q].xreplace(point)
            assert complex(shown.xreplace(point)) == pytest.approx(
                complex(expected), rel=1e-9, abs=1e-9
            )
            checked += 1
    else:
        n = d.state.n
        for i in range(n):
            for k in range(i, n):
                key = f"M{i + 1}{k + 1}" if n < 10 else f"M{i + 1},{k + 1}"
                if d.mass_matrix[i, k] != 0:
                    shown = parse_text(rows[key], symbols)
                    expected = d.mass_matrix[i, k].xreplace(point)
                    assert complex(shown.xreplace(point)) == pytest.approx(
                        complex(expected), rel=1e-9
                    )
                    checked += 1
            shown = parse_text(rows[f"F{i + 1}"], symbols)
            assert complex(shown.xreplace(point)) == pytest.approx(
                complex(d.forcing[i].xreplace(point)), rel=1e-9, abs=1e-9
            )
            checked += 1
    assert checked >= d.state.n
