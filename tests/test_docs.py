"""The docs are written against the code: every key of the file format is documented (and nothing
else), every command is in the CLI reference, and every system YAML shown in the docs loads."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from lagrange_cli import schema
from lagrange_cli.model import parse_system

ROOT = Path(__file__).resolve().parent.parent
DOCS = [*sorted((ROOT / "docs").glob("**/*.md")), ROOT / "README.md"]
FILE_FORMAT = ROOT / "docs" / "system-file.md"


def table_keys(markdown: str, heading: str) -> set[str]:
    """The backticked names in the first column of the table under ``heading``."""
    lines = markdown.splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip() == heading)
    keys: set[str] = set()
    in_table = False
    for line in lines[start + 1 :]:
        if line.startswith("## "):
            break
        if line.startswith("|"):
            in_table = True
            match = re.match(r"\|\s*`([^`]+)`", line)
            if match:
                keys.add(match.group(1))
        elif in_table:
            break
    return keys


def headings(markdown: str) -> list[str]:
    return [line.strip() for line in markdown.splitlines() if line.startswith("## ")]


def test_top_level_keys_are_documented() -> None:
    text = FILE_FORMAT.read_text(encoding="utf-8")
    assert table_keys(text, "## Top-level keys") == {k.name for k in schema.KEYS}


@pytest.mark.parametrize("table", sorted(schema.SUBTABLES))
def test_every_key_table_is_documented(table: str) -> None:
    text = FILE_FORMAT.read_text(encoding="utf-8")
    matching = [h for h in headings(text) if h.endswith(f"(`{table}`)")]
    assert matching, f"docs/system-file.md needs a section '## ... (`{table}`)'"
    assert table_keys(text, matching[0]) == {k.name for k in schema.SUBTABLES[table]}


def test_every_key_has_a_one_line_doc() -> None:
    for table in (schema.KEYS, *schema.SUBTABLES.values()):
        for key in table:
            assert key.doc and "\n" not in key.doc, key.name


def yaml_blocks(path: Path) -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


SYSTEM_BLOCKS = [
    pytest.param(block, id=f"{path.relative_to(ROOT)}#{i}")
    for path in DOCS
    for i, block in enumerate(yaml_blocks(path))
    if re.search(r"^coordinates:", block, flags=re.M) and "# invalid" not in block
]


@pytest.mark.parametrize("block", SYSTEM_BLOCKS)
def test_yaml_shown_in_docs_loads(block: str) -> None:
    system = parse_system(block, "docs.yaml")
    assert system.state.n >= 1


def test_cli_reference_names_every_command() -> None:
    from click.testing import CliRunner

    from lagrange_cli.cli import main

    reference = (ROOT / "docs" / "cli.md").read_text(encoding="utf-8")
    ctx = main.make_context("lagrange", ["--help"], resilient_parsing=True)
    for name in main.list_commands(ctx):
        assert f"lagrange {name}" in reference, f"command '{name}' is not in docs/cli.md"
    assert CliRunner().invoke(main, ["--help"]).exit_code == 0
