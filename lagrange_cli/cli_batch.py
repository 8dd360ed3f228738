"""The ``lagrange batch`` and ``lagrange check`` commands: many files, built for CI.

Options in, a call to :mod:`lagrange_cli.batch`, messages on stderr and an exit status out.
SymPy is imported only by the workers (and by ``check`` when it loads a file), so a run that
finds everything in the cache never imports it.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from types import FrameType

import click

from .cli import EXIT_CODES_HELP, EXIT_INPUT, EXIT_OK, report_errors, timeout_option


def _formats(ctx: click.Context, param: click.Parameter, value: str) -> tuple[str, ...]:
    from .batch import FORMATS

    names = [name.strip() for name in value.split(",") if name.strip()]
    unknown = [name for name in names if name not in FORMATS]
    if unknown or not names:
        raise click.BadParameter(
            f"{value!r}: a comma-separated list of {', '.join(FORMATS)}", ctx=ctx, param=param
        )
    return tuple(dict.fromkeys(names))


class _Progress:
    """A one-line progress bar on stderr; other messages clear it first."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.shown = False

    def update(self, done: int, total: int) -> None:
        if not self.enabled or total == 0:
            return
        width = 30
        filled = width * done // total
        bar = "#" * filled + "-" * (width - filled)
        sys.stderr.write(f"\r[{bar}] {done}/{total}")
        sys.stderr.flush()
        self.shown = True

    def clear(self) -> None:
        if self.shown:
            sys.stderr.write("\r\x1b[K")
            sys.stderr.flush()
            self.shown = False

    def echo(self, line: str) -> None:
        self.clear()
        click.echo(line, err=True)


@contextlib.contextmanager
def _terminate_as_interrupt() -> Iterator[None]:
    """Treat SIGTERM (a cancelled CI job) like Ctrl-C, so writes in progress are cleaned up."""

    def interrupt(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, interrupt)
    except ValueError:  # not in the main thread
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


BATCH_HELP_EPILOG = (
    "Summary on stderr: 'N derived, N failed, N unchanged' (derived: outputs written; "
    "unchanged: already up to date). " + EXIT_CODES_HELP
)


@click.command(epilog=BATCH_HELP_EPILOG)
@click.argument("paths", nargs=-1, required=True, type=click.Path())
@click.option(
    "-o",
    "--output-dir",
    "outdir",
    required=True,
    type=click.Path(file_okay=False),
    metavar="OUTDIR",
    help="Write OUTDIR/<name>.<ext>, mirroring sub-folders, plus index.md (and all.tex).",
)
@click.option(
    "--format",
    "formats",
    default="latex,json",
    show_default=True,
    callback=_formats,
    metavar="LIST",
    help="Comma-separated output formats: latex, json, markdown, text.",
)
@click.option(
    "-j",
    "--jobs",
    type=click.IntRange(min=1),
    default=None,
    metavar="N",
    help="Worker processes (default: the number of CPUs).",
)
@click.option(
    "--timeout",
    type=click.FloatRange(min=0, min_open=True),
    default=None,
    metavar="SECONDS",
    help="A system that takes longer fails (default: no limit).",
)
@click.option(
    "--solve",
    type=click.Choice(["auto", "always", "never"]),
    default="auto",
    show_default=True,
    help="Explicit accelerations, as for 'lagrange derive'.",
)
@click.option(
    "--exclude",
    multiple=True,
    metavar="GLOB",
    help="Skip files in folders whose relative path, or a component of it, matches (repeatable).",
)
@click.option(
    "--shard",
    metavar="K/N",
    default=None,
    help="Only the K-th of N slices of the sorted files (shard 1 also writes the index).",
)
@click.option("--check", is_flag=True, help="Write nothing; exit 1 if any output is out of date.")
@click.option("--diff", is_flag=True, help="Like --check, and print unified diffs on stdout.")
@click.option("--no-cache", is_flag=True, help="Derive every system, ignoring the cache.")
@click.option(
    "--strict-units",
    is_flag=True,
    help="A coordinate or parameter without a unit is an error (as for 'lagrange derive').",
)
@click.option("-q", "--quiet", is_flag=True, help="Only errors (and, with --check, stale files).")
@click.option("-v", "--verbose", is_flag=True, help="Say what became of each file.")
@report_errors
def batch(
    paths: tuple[str, ...],
    outdir: str,
    formats: tuple[str, ...],
    jobs: int | None,
    timeout: float | None,
    solve: str,
    exclude: tuple[str, ...],
    shard: str | None,
    check: bool,
    diff: bool,
    no_cache: bool,
    strict_units: bool,
    quiet: bool,
    verbose: bool,
) -> None:
    """Derive every system file in PATHS (folders are searched for *.yaml, *.yml) into OUTDIR.

    One bad file never stops the others: its errors are printed as FILE:LINE:COL: error: ...,
    the other outputs are written, and the exit status is 1. Outputs are written atomically
    and only when they change. Unchanged systems come from the cache
    ($LAGRANGE_CACHE_DIR, default ~/.cache/lagrange-cli).
    """
    from . import batch as core
    from .cache import Cache

    if quiet and verbose:
        raise click.UsageError("--quiet and --verbose contradict each other")
    check = check or diff
    target = Path(outdir)
    try:
        found = core.discover(paths, exclude)
        core.check_outputs(found, formats)
        shard_k, shard_n = core.parse_shard(shard) if shard else (1, 1)
    except core.UsageError as error:
        raise click.UsageError(str(error)) from None
    selected = core.select_shard(found, shard_k, shard_n)

    progress = _Progress(sys.stderr.isatty() and not quiet and bool(selected))
    settings = core.Settings(
        outdir=target,
        formats=formats,
        solve=solve,
        jobs=jobs or os.cpu_count() or 1,
        timeout=timeout,
        check=check,
        diff=diff,
        strict_units=strict_units,
        cache=Cache(enabled=not no_cache),
    )
    report = core.Report(progress.echo, check=check, verbose=verbose, quiet=quiet)
    with _terminate_as_interrupt():
        try:
            core.run(
                selected,
                settings,
                report,
                index_jobs=found if shard_k == 1 else None,
                out=lambda text: click.echo(text, nl=False),
                progress=progress.update,
            )
        finally:
            progress.clear()
    if not found and not quiet:
        click.echo("no system files found", err=True)
    elif not quiet:
        click.echo(report.summary(), err=True)
    sys.exit(report.return_code)


@click.command(epilog=EXIT_CODES_HELP)
@click.argument("paths", nargs=-1, required=True, type=click.Path())
@click.option("--exclude", multiple=True, metavar="GLOB", help="As for 'lagrange batch'.")
@click.option(
    "--strict-units",
    is_flag=True,
    help="A coordinate or parameter without a unit is an error (as for 'lagrange derive').",
)
@click.option("-v", "--verbose", is_flag=True, help="Name each file that passes.")
@report_errors
@timeout_option
def check(
    paths: tuple[str, ...], exclude: tuple[str, ...], strict_units: bool, verbose: bool
) -> None:
    """Validate system files without deriving them: parse, schema, names, expressions, units.

    Folders are searched for *.yaml and *.yml. Every error is printed as
    FILE:LINE:COL: error: message; the exit status is 2 if any file has an error. Made for
    pre-commit (see .pre-commit-hooks.yaml).
    """
    from . import batch as core
    from . import limits

    bad = False
    for job in core.discover(paths, exclude):
        with limits.working_on(job.source):
            diagnostics = core.check_file(job.source, strict_units)
        for diagnostic in diagnostics:
            click.echo(str(diagnostic), err=True)
        if any(d.severity == "error" for d in diagnostics):
            bad = True
        elif verbose:
            click.echo(f"{job.source}: ok", err=True)
    sys.exit(EXIT_INPUT if bad else EXIT_OK)
