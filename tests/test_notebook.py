"""docs/notebook.ipynb runs from top to bottom in a fresh kernel, and shows what it promises:
the derivation in the CLI's layout, the modes, the simulation's summary and a plot."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from lagrange_cli import derive, load_system
from lagrange_cli.document import document
from lagrange_cli.hamiltonian import hamiltonian, section
from lagrange_cli.modes import analyse, sections
from lagrange_cli.render import render

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "docs" / "notebook.ipynb"
ELASTIC = ROOT / "systems" / "elastic_pendulum.yaml"


def test_results_display_in_the_cli_layout() -> None:
    d = derive(load_system(ELASTIC))
    assert d._repr_markdown_() == document(d, "markdown")
    assert d._repr_latex_() == document(d, "latex")
    assert "\\begin{align*}" in d._repr_latex_() and "$$" in d._repr_markdown_()
    a = analyse(d)
    assert a._repr_markdown_() == render(d, "markdown", sections=sections(a, "markdown"))
    assert "## Normal modes" in a._repr_markdown_()
    assert a._repr_latex_() == render(d, "latex", sections=sections(a, "latex"))
    h = hamiltonian(d)
    assert h._repr_markdown_() == render(d, "markdown", sections=[section(h, "markdown")])
    assert "p_{\\theta}" in h._repr_latex_()


@pytest.mark.timeout(600)
def test_the_notebook_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    # A kernel of this very Python (its packages, this checkout), whatever else is installed.
    spec = tmp_path / "kernels" / "lagrange-test"
    spec.mkdir(parents=True)
    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    spec.joinpath("kernel.json").write_text(
        json.dumps({"argv": argv, "display_name": "lagrange-test", "language": "python"})
    )
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path))
    monkeypatch.setenv("JUPYTER_PLATFORM_DIRS", "1")
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(
        notebook,
        kernel_name="lagrange-test",
        timeout=300,
        resources={"metadata": {"path": str(ROOT / "docs")}},
    )
    client.execute()

    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    markdown = [o.data["text/markdown"] for o in outputs if "text/markdown" in o.get("data", {})]
    d = derive(load_system(ELASTIC))
    assert markdown[0] == document(d, "markdown")  # the derivation, as `lagrange derive` prints
    assert any("## Normal modes" in m for m in markdown)
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "simulated elastic_pendulum to t = 5" in text
    assert any("image/png" in o.get("data", {}) for o in outputs)  # the plot
    assert any("Derivative" in str(o.get("data", {}).get("text/plain", "")) for o in outputs)
