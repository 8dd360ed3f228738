"""The documentation site: ``mkdocs build --strict`` over docs/ succeeds, renders the gallery's
mathematics for MathJax and the help of every command, and fails on a broken link."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.timeout(600)


def build(config: Path, site: Path) -> subprocess.CompletedProcess[str]:
    pytest.importorskip("mkdocs")
    pytest.importorskip("material")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1", "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(config), "-d", str(site)],
        cwd=config.parent,
        env=env,
        capture_output=True,
        text=True,
        timeout=500,
    )


def test_the_site_builds_strictly(tmp_path: Path) -> None:
    done = build(ROOT / "mkdocs.yml", tmp_path / "site")
    assert done.returncode == 0, done.stderr[-3000:]
    site = tmp_path / "site"
    gallery = (site / "gallery" / "elastic_pendulum" / "index.html").read_text(encoding="utf-8")
    assert 'class="arithmatex"' in gallery and "\\ddot{l}" in gallery  # for MathJax
    assert (site / "gallery" / "index.html").exists()
    reference = (site / "reference" / "index.html").read_text(encoding="utf-8")
    import click

    from lagrange_cli.cli import main

    for name in main.list_commands(click.Context(main)):
        assert f"Usage: lagrange {name} [OPTIONS]" in reference, name
    assert "--example" in reference  # generated from click, so every option is there
    assert (site / "schema" / "system-file.schema.json").exists()


def test_a_broken_link_fails_the_build(tmp_path: Path) -> None:
    project = tmp_path / "project"
    shutil.copytree(ROOT / "docs", project / "docs")
    shutil.copy(ROOT / "mkdocs.yml", project / "mkdocs.yml")
    shutil.copytree(ROOT / "scripts", project / "scripts")
    page = project / "docs" / "units.md"
    page.write_text(page.read_text(encoding="utf-8") + "\nSee [the page](no-such-page.md).\n")
    done = build(project / "mkdocs.yml", tmp_path / "site")
    assert done.returncode != 0
    said = done.stdout + done.stderr
    assert "contains a link 'no-such-page.md', but the target is not found" in said
    assert "Aborted with 1 warnings in strict mode" in said
