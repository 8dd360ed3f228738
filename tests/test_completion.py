"""Shell completion (click's): the scripts for bash, zsh and fish, and completions of commands,
options and example names through click's environment protocol, and in a real bash."""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from lagrange_cli.cli import main


def values(answer: str) -> set[str]:
    """The values of bash's ``type,value`` answer lines."""
    return {line.split(",")[1] for line in answer.split()}


def complete(shell: str, words: str, env: dict[str, str] | None = None) -> str:
    """What ``lagrange`` answers a shell asking to complete ``words`` (the last one partial)."""
    parts = words.split(" ")
    protocol = {
        "_LAGRANGE_COMPLETE": f"{shell}_complete",
        "COMP_WORDS": words,
        # fish passes the partial word itself; bash and zsh its index
        "COMP_CWORD": parts[-1] if shell == "fish" else str(len(parts) - 1),
        **(env or {}),
    }
    result = CliRunner().invoke(main, [], prog_name="lagrange", env=protocol)
    assert result.exit_code == 0, result.output
    return result.stdout


@pytest.mark.parametrize(
    ("shell", "marker"),
    [("bash", "complete -o nosort -F _lagrange_completion lagrange"), ("zsh", "#compdef lagrange"),
     ("fish", "complete --no-files --command lagrange")],
)  # fmt: skip
def test_each_shell_gets_a_script(shell: str, marker: str) -> None:
    result = CliRunner().invoke(
        main, [], prog_name="lagrange", env={"_LAGRANGE_COMPLETE": f"{shell}_source"}
    )
    assert result.exit_code == 0
    assert marker in result.stdout
    assert "_LAGRANGE_COMPLETE" in result.stdout


def test_commands_complete() -> None:
    answer = complete("bash", "lagrange d")
    assert answer.split() == ["plain,derive"]
    every = values(complete("bash", "lagrange "))
    assert {"derive", "modes", "simulate", "codegen", "animate", "batch", "check"} <= every
    assert "schema" in every


def test_options_and_choices_complete() -> None:
    options = values(complete("bash", "lagrange derive --fo"))
    assert options == {"--format", "--form"}
    formats = values(complete("bash", "lagrange derive --format "))
    assert formats == {"text", "latex", "json", "markdown"}


def test_example_names_complete() -> None:
    names = values(complete("bash", "lagrange derive --example elas"))
    assert names == {"elastic_pendulum", "elastic_pendulum_natural_length"}


def test_zsh_and_fish_answers() -> None:
    zsh = complete("zsh", "lagrange sch").splitlines()
    assert zsh[:2] == ["plain", "schema"]
    fish = complete("fish", "lagrange sch").splitlines()
    assert fish[0].startswith("plain,schema")


@pytest.mark.timeout(120)
def test_completion_in_a_real_bash(tmp_path: Path) -> None:
    """The bash script, sourced, fills COMPREPLY by running the lagrange on PATH."""
    bash = shutil.which("bash")
    if bash is None:
        pytest.skip("no bash")
    wrapper = tmp_path / "bin" / "lagrange"
    wrapper.parent.mkdir()
    wrapper.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m lagrange_cli "$@"\n')
    wrapper.chmod(wrapper.stat().st_mode | stat.S_IEXEC)
    script = (
        'eval "$(_LAGRANGE_COMPLETE=bash_source lagrange)"\n'
        "COMP_WORDS=(lagrange derive --example double_); COMP_CWORD=3\n"
        '_lagrange_completion lagrange; printf "%s\\n" "${COMPREPLY[@]}"\n'
    )
    env = {**os.environ, "PATH": f"{wrapper.parent}{os.pathsep}{os.environ['PATH']}"}
    done = subprocess.run(
        [bash, "--norc", "-c", script], env=env, capture_output=True, text=True, timeout=100
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["double_pendulum", "double_rod_pendulum"]
