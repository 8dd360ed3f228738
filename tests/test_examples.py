"""``lagrange derive --example NAME``: the shipped worked examples, named by their file stems."""

from __future__ import annotations

from pathlib import Path

from click.testing import CliRunner

from lagrange_cli.cli import main
from lagrange_cli.examples import names

ROOT = Path(__file__).resolve().parent.parent


def test_the_examples_are_the_systems_folder() -> None:
    assert names() == sorted(p.stem for p in (ROOT / "systems").glob("*.yaml"))


def test_an_example_derives_as_its_file_does() -> None:
    runner = CliRunner()
    by_name = runner.invoke(main, ["derive", "--example", "double_pendulum", "--format", "json"])
    by_file = runner.invoke(main, ["derive", "systems/double_pendulum.yaml", "--format", "json"])
    assert by_name.exit_code == 0, by_name.output
    assert by_name.stdout == by_file.stdout


def test_an_unknown_example_lists_them_all() -> None:
    result = CliRunner().invoke(main, ["derive", "--example", "duble_pendulum"])
    assert result.exit_code == 2
    first = result.stderr.splitlines()[0]
    assert first.startswith(
        "--example: error: no example named 'duble_pendulum' (did you mean 'double_pendulum'?);"
        " the examples are: atwood_machine, "
    )
    assert all(name in first for name in names())


def test_file_or_example_not_both_nor_neither() -> None:
    runner = CliRunner()
    both = runner.invoke(main, ["derive", "systems/free_fall.yaml", "--example", "free_fall"])
    assert both.exit_code == 2 and "give FILE or --example NAME, not both" in both.stderr
    neither = runner.invoke(main, ["derive"])
    assert neither.exit_code == 2 and "missing argument FILE (or --example NAME)" in neither.stderr
