"""Every system in every LaTeX variant fits the page: pdflatex reports no Overfull \\hbox > 1 pt.

One pdflatex run per variant and document class holds every system (blocks separated by
markers, see :mod:`latex_check`), so the suite compiles 15 documents, not 375; each variant is
one test, so its derivations are computed once. The values laid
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
from typing import Any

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


@functools.cache
def parts(name: str, variant: str) -> tuple[Derivation, Any, Any] | None:
    """The derivation, its extra sections and (for --steps) its transcript, computed once."""
    from lagrange_cli.conserved import derive_sections
    from lagrange_cli.steps import transcript

    d = derivation(name, variant == "mass-matrix")
    if variant == "modes":
        from lagrange_cli.modes import analyse, sections

        try:
            analysis = analyse(d)
        except InputError:  # constrained or driven: modes does not apply
            return None
        return d, tuple(sections(analysis, "latex")), None
    extra = tuple(derive_sections(d, "latex", hamiltonian=variant == "hamiltonian"))
    return d, extra, transcript(d) if variant == "steps" else None


def output(name: str, variant: str, standalone: bool, width: float | None = None) -> str | None:
    """What ``derive`` (or ``modes``) prints for the variant, in LaTeX."""
    from lagrange_cli.render import render
    from lagrange_cli.steps import render_steps

    found = parts(name, variant)
    if found is None:
        return None
    d, extra, steps = found
    if steps is not None:
        return render_steps(
            d, "latex", standalone=standalone, sections=extra, steps=steps, width=width
        )
    return render(d, "latex", standalone=standalone, sections=extra, width=width)


KINDS = {
    "standalone": None,
    "fragment": "\\documentclass{article}\n\\usepackage{amsmath,amssymb}",
    "twocolumn": "\\documentclass[twocolumn]{article}\n\\usepackage{amsmath,amssymb}",
}


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("variant", VARIANTS)
def test_every_system_fits_the_page(variant: str) -> None:
    """Standalone, the fragment in ``article`` and ``--width twocolumn`` in a two-column
    ``article``: three pdflatex runs, each over every system of the variant."""
    over: dict[str, dict[str, float]] = {}
    for kind, preamble in KINDS.items():
        blocks: dict[str, str] = {}
        for name in SYSTEMS:
            width = 229.5 if kind == "twocolumn" else None
            text = output(name, variant, kind == "standalone", width)
            if text is None:
                continue
            if kind == "standalone":
                preamble, blocks[name] = standalone_body(text)
            else:
                blocks[name] = text
        assert preamble is not None and blocks
        widest, _ = widest_overfull(blocks, preamble, timeout=600)
        over[kind] = {name: w for name, w in widest.items() if w > TOLERANCE}
    assert over == {kind: {} for kind in KINDS}, f"Overfull \\hbox over {TOLERANCE} pt: {over}"


# -- values -------------------------------------------------------------------------------------
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789", strict=True))


_NAME_CHAR = r"[^\W_⁰¹²³⁴⁵⁶⁷⁸⁹]|[\u0300-\u036f]|_"  # a letter, subscript or mark; not ²


def parse_text(text: str, symbols: dict[str, sp.Symbol]) -> sp.Expr:
    """An expression of the text output read back into SymPy (our own output, in a test).

    Names are replaced as whole words (``c`` is not the c of ``cos``), longest first."""
    names = sorted(symbols, key=len, reverse=True)
    local = {}
    for k, shown in enumerate(names):
        pattern = f"(?<!{_NAME_CHAR}){re.escape(shown)}(?!{_NAME_CHAR})"
        text = re.sub(pattern, f" S{k}_ ", text)
        local[f"S{k}_"] = symbols[shown]
    text = re.sub(
        r"[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: "**" + "".join(_SUPERSCRIPTS[c] for c in m.group(0)), text
    )
    text = text.replace("·", "*").replace("−", "-").replace("^", "**").replace("π", "pi")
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
