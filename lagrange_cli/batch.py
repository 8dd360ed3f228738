"""Batch conversion: find system files, derive them in a process pool, write outputs, report.

The pipeline of one system is ``load_system → derive → document`` (in a worker process); the
parent reads the cache, compares every output with what is on disk, writes only what changed
(atomically, so an interrupted run leaves each file old or new) and keeps the counts and the
exit status in a :class:`Report` (black's ``Report``). Outputs are
``OUTDIR/<path relative to the folder, without .yaml>.<ext>``; the parent handles results in the
sorted order of the files, so messages and outputs are the same for any ``--jobs``.

Sharding: the files are sorted by output path and shard ``K/N`` takes every N-th file starting at
the K-th (``files[K-1::N]``), so shards are balanced and their union is the whole set. The index
(``index.md``, ``all.tex``) is a whole-collection file: shard 1 (or an unsharded run) writes it.

A system that runs over ``timeout`` is stopped by a ``SIGALRM`` raised in its worker; if the
worker is stuck where no Python code runs, ``faulthandler`` ends the process a little later, the
pool breaks, and the unfinished systems are run again one by one so the culprit is named.
"""

from __future__ import annotations

import contextlib
import fnmatch
import functools
import os
import signal
import sys
from collections.abc import Callable, Generator, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from concurrent.futures import Future, ProcessPoolExecutor
    from multiprocessing.context import BaseContext

# multiprocessing, concurrent.futures and the like are imported where they are used: a run
# that finds every system in the cache starts no process and should not pay for them.

from .cache import Cache, Entry, make_key
from .errors import Diagnostic, InputError, Location

#: Output formats and the extension of their files.
FORMATS: dict[str, str] = {"latex": ".tex", "json": ".json", "markdown": ".md", "text": ".txt"}
DEFAULT_FORMATS = ("latex", "json")
SUFFIXES = (".yaml", ".yml")
INDEX_MD = "index.md"
ALL_TEX = "all.tex"
#: Seconds past ``timeout`` after which a worker that ignored SIGALRM is ended for good.
HARD_TIMEOUT_GRACE = 3.0


class UsageError(Exception):
    """A problem with the command line (not with a system file): exit status 2."""


# --- which files ---------------------------------------------------------------------------


@dataclass(frozen=True, order=True)
class Job:
    """One system file: its output path stem relative to OUTDIR, and its path as shown."""

    rel: str  # posix, without suffix: "mechanics/pendulum"
    source: str  # as the user would type it: "systems/mechanics/pendulum.yaml"


def _excluded(rel: Path, patterns: Sequence[str]) -> bool:
    text = rel.as_posix()
    return any(
        fnmatch.fnmatchcase(text, p) or any(fnmatch.fnmatchcase(part, p) for part in rel.parts)
        for p in patterns
    )


def discover(paths: Iterable[str], exclude: Sequence[str] = ()) -> list[Job]:
    """The system files named by ``paths`` (files, or folders searched recursively), sorted.

    In folders: ``*.yaml``/``*.yml``, skipping hidden files and folders and those matching an
    ``exclude`` glob (matched against the path relative to the folder and against each of its
    components). A file named explicitly is always taken. A missing path is an InputError.
    """
    jobs: list[Job] = []
    seen: set[str] = set()

    def add(job: Job) -> None:
        key = os.path.realpath(job.source)
        if key not in seen:
            seen.add(key)
            jobs.append(job)

    for arg in paths:
        top = Path(arg)
        if top.is_dir():
            for found in sorted(top.rglob("*")):
                rel = found.relative_to(top)
                if (
                    found.suffix in SUFFIXES
                    and not any(part.startswith(".") for part in rel.parts)
                    and not _excluded(rel, exclude)
                    and found.is_file()
                ):
                    source = os.path.normpath(os.path.join(arg, rel))
                    add(Job(rel.with_suffix("").as_posix(), source))
        elif top.exists():
            add(Job(top.stem, os.path.normpath(arg)))
        else:
            raise InputError(Location(arg), "no such file or directory")
    return sorted(jobs)


def output_path(outdir: Path, job: Job, fmt: str) -> Path:
    """Where format ``fmt`` of ``job`` is written."""
    return outdir / (job.rel + FORMATS[fmt])


def check_outputs(jobs: Sequence[Job], formats: Sequence[str]) -> None:
    """Refuse two systems writing the same output, or a system writing over the index."""
    owners: dict[str, str] = {}
    reserved = {INDEX_MD: "the index"}
    if "latex" in formats:
        reserved[ALL_TEX] = "the LaTeX collection"
    for job in jobs:
        for fmt in formats:
            name = job.rel + FORMATS[fmt]
            if name in reserved:
                raise UsageError(f"{job.source} would be written to {name}, {reserved[name]}")
            if name in owners:
                raise UsageError(f"{owners[name]} and {job.source} would both be written to {name}")
            owners[name] = job.source


def parse_shard(text: str) -> tuple[int, int]:
    """``"K/N"`` → (K, N) with 1 ≤ K ≤ N."""
    k, sep, n = text.partition("/")
    if not (sep and k.strip().isdigit() and n.strip().isdigit()):
        raise UsageError(f"--shard must be K/N (for example 2/4), not {text!r}")
    shard, count = int(k), int(n)
    if not 1 <= shard <= count:
        raise UsageError(f"--shard {text}: K must be between 1 and N")
    return shard, count


def select_shard(jobs: Sequence[Job], shard: int, count: int) -> list[Job]:
    """The ``shard``-th of ``count`` slices of the sorted ``jobs``: every count-th from shard."""
    return sorted(jobs)[shard - 1 :: count]


# --- the work of one system (in a worker process) -----------------------------------------


@dataclass(frozen=True)
class Outcome:
    """What became of one system: outputs by format and index data, or error lines."""

    job: Job
    outputs: Mapping[str, str] = field(default_factory=dict)
    meta: Mapping[str, Any] | None = None
    errors: tuple[str, ...] = ()
    cached: bool = False

    @property
    def ok(self) -> bool:
        return not self.errors and self.meta is not None


class _Timeout(BaseException):
    """Raised by SIGALRM in a worker; a BaseException so no ``except Exception`` swallows it."""


def _on_alarm(signum: int, frame: FrameType | None) -> None:
    raise _Timeout


_devnull: IO[str] | None = None


def _init_worker() -> None:
    """Worker start-up: the parent handles Ctrl-C; import the heavy modules before any timing."""
    global _devnull
    import multiprocessing
    import threading

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _devnull = open(os.devnull, "w")  # noqa: SIM115 - lives as long as the worker
    parent = multiprocessing.parent_process()
    if parent is not None and parent.sentinel is not None:
        # A pool's workers outlive a killed parent (kill -9): end with it instead.
        sentinel = parent.sentinel
        threading.Thread(target=_exit_with_parent, args=(sentinel,), daemon=True).start()
    from . import conserved, document, mechanics, model, render, units  # noqa: F401


def _exit_with_parent(sentinel: int) -> None:
    import multiprocessing.connection

    multiprocessing.connection.wait([sentinel])
    os._exit(1)


def _meta(system: Any) -> dict[str, Any]:
    from .render import latex_name

    return {
        "name": system.name,
        "title": system.title or system.name,
        "coordinates": [latex_name(q.name) for q in system.coordinates],
        "notes": [],
        "warnings": [],
    }


def work(
    job: Job,
    formats: Sequence[str],
    solve: str,
    derive: bool = True,
    strict_units: bool = False,
) -> Outcome:
    """Load, check, derive and render ``job`` (``derive=False``: only load it, for the index).

    The checks are those of ``lagrange derive``: the dimensional check when the file
    declares units (or ``strict_units``); its warnings are kept in the outcome's meta.
    """
    from .document import document
    from .mechanics import derive as derive_system
    from .model import load_system
    from .units import enforce_units

    try:
        system = load_system(job.source)
        meta = _meta(system)
        if not derive:
            return Outcome(job, meta=meta)
        meta["warnings"] = [str(d) for d in enforce_units(system, strict_units)]
        meta["warnings"] += [str(d) for d in _coordinate_warnings(system)]
        derivation = derive_system(system, solve=solve)
        meta["notes"] = list(derivation.notes)
        outputs = {fmt: document(derivation, fmt) for fmt in formats}  # what derive prints
        return Outcome(job, outputs=outputs, meta=meta)
    except InputError as error:
        return Outcome(job, errors=tuple(str(d) for d in error.diagnostics))
    except (Exception, RecursionError, MemoryError) as error:
        return Outcome(job, errors=(_internal(job, error),))


@dataclass(frozen=True)
class Timed:
    """A picklable worker: ``function(job)`` under a timer of ``timeout`` seconds (None: none).

    SIGALRM raises :class:`_Timeout` wherever Python code runs; if it cannot (a long call in C,
    or the signal blocked), ``faulthandler`` ends the process ``grace`` seconds later and
    :func:`run_pool` reports the job as failed.
    """

    function: Callable[[Job], Outcome]
    timeout: float | None = None
    grace: float = HARD_TIMEOUT_GRACE

    def __call__(self, job: Job) -> Outcome:
        if not self.timeout or not hasattr(signal, "setitimer"):
            return self.function(job)
        import faulthandler

        previous = signal.signal(signal.SIGALRM, _on_alarm)
        try:
            try:
                signal.setitimer(signal.ITIMER_REAL, self.timeout)
                faulthandler.dump_traceback_later(
                    self.timeout + self.grace, exit=True, file=_devnull or sys.stderr
                )
                return self.function(job)
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
                faulthandler.cancel_dump_traceback_later()
        except _Timeout:
            return Outcome(
                job, errors=(f"{job.source}: error: timed out after {self.timeout:g} s",)
            )
        finally:
            signal.signal(signal.SIGALRM, previous)


def _internal(job: Job, error: BaseException) -> str:
    message = str(error).splitlines()[0] if str(error) else ""
    return f"{job.source}: error: internal error: {type(error).__name__}" + (
        f": {message}" if message else ""
    )


def _coordinate_warnings(system: Any) -> list[Diagnostic]:
    """Coordinates without inertia, or appearing nowhere (:mod:`.degenerate`)."""
    from .degenerate import coordinate_warnings

    return coordinate_warnings(system)


#: Further checks ``lagrange check`` runs on a loaded system, after ``load_system`` (parse,
#: schema, names, expressions) and the dimensional check. Each returns diagnostics (errors or
#: warnings); a new check that ``lagrange derive`` also makes belongs in :func:`work` as well.
SYSTEM_CHECKS: list[Callable[[Any], Iterable[Diagnostic]]] = [_coordinate_warnings]


def check_file(path: str, strict_units: bool = False) -> tuple[Diagnostic, ...]:
    """Validate the system file ``path`` without deriving it: its diagnostics (empty when ok)."""
    from .model import load_system
    from .units import check_dimensions

    try:
        system = load_system(path)
    except InputError as error:
        return error.diagnostics
    diagnostics = list(check_dimensions(system, strict_units))  # the dimensional check
    for run_check in SYSTEM_CHECKS:
        diagnostics.extend(run_check(system))
    return tuple(diagnostics)


# --- the process pool -----------------------------------------------------------------------


def _executor(workers: int) -> ProcessPoolExecutor:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context: BaseContext
    if "forkserver" in multiprocessing.get_all_start_methods():
        # fork is unsafe in a threaded parent; a fork server that has already imported SymPy
        # starts each worker in milliseconds.
        server = multiprocessing.get_context("forkserver")
        server.set_forkserver_preload(["lagrange_cli.mechanics", "lagrange_cli.document"])
        context = server
    else:  # pragma: no cover - Windows
        context = multiprocessing.get_context("spawn")
    return ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_init_worker)


def _stop(executor: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers now (on Ctrl-C or an error)."""
    # ProcessPoolExecutor has no public way to end running calls; its process table is stable.
    workers = dict(getattr(executor, "_processes", None) or {})
    for process in workers.values():
        with contextlib.suppress(Exception):
            process.terminate()
    executor.shutdown(wait=True, cancel_futures=True)


Worker = Callable[[Job], Outcome]


def run_pool(jobs: Sequence[Job], worker: Worker, workers: int) -> Iterator[Outcome]:
    """Run ``worker`` on every job in a process pool; outcomes in the order they finish.

    A job whose worker process dies (a crash, or past the hard timeout) breaks the pool; the
    jobs that had not finished are then run again each in a process of its own (``workers`` at
    a time), so that only the culprit is reported failed.
    """
    if not jobs:
        return
    from concurrent.futures import as_completed

    broken: list[Job] = []
    executor = _executor(max(1, min(workers, len(jobs))))
    try:
        futures: dict[Future[Outcome], Job] = {executor.submit(worker, job): job for job in jobs}
        for future in as_completed(futures):
            outcome = _result(future, futures[future])
            if outcome is None:
                broken.append(futures[future])
            else:
                yield outcome
    except BaseException:
        _stop(executor)
        raise
    executor.shutdown(wait=True)
    yield from _isolated(sorted(broken), worker, workers)


def _isolated(jobs: Sequence[Job], worker: Worker, workers: int) -> Iterator[Outcome]:
    """Run each job in a one-process pool of its own, ``workers`` at a time."""
    from concurrent.futures import FIRST_COMPLETED, wait

    pending = list(jobs)
    running: dict[Future[Outcome], tuple[Job, ProcessPoolExecutor]] = {}
    try:
        while pending or running:
            while pending and len(running) < max(1, workers):
                job = pending.pop(0)
                executor = _executor(1)
                running[executor.submit(worker, job)] = (job, executor)
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in done:
                job, executor = running.pop(future)
                executor.shutdown(wait=True)
                outcome = _result(future, job)
                yield outcome or Outcome(
                    job,
                    errors=(
                        f"{job.source}: error: the worker process died (a crash, or it ran past"
                        " --timeout where it could not be interrupted)",
                    ),
                )
    except BaseException:
        for _, executor in running.values():
            _stop(executor)
        raise


def _result(future: Future[Outcome], job: Job) -> Outcome | None:
    """The outcome of a finished future; None when its worker process died."""
    from concurrent.futures.process import BrokenProcessPool

    try:
        return future.result()
    except BrokenProcessPool:
        return None
    except (Exception, _Timeout) as error:
        return Outcome(job, errors=(_internal(job, error),))


# --- the index ----------------------------------------------------------------------------


def _md_cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def index_markdown(entries: Sequence[tuple[Job, Mapping[str, Any]]], formats: Sequence[str]) -> str:
    """``index.md``: a table of the systems, their coordinates and a link to each output."""
    from urllib.parse import quote

    lines = [
        "# Systems",
        "",
        "Generated by `lagrange batch`; do not edit by hand.",
        "",
        "| system | coordinates | " + " | ".join(formats) + " |",
        "|---|---|" + "---|" * len(formats),
    ]
    for job, meta in entries:
        coordinates = ", ".join(f"${c}$" for c in meta["coordinates"])
        links = [f"[{job.rel}{FORMATS[f]}]({quote(job.rel + FORMATS[f])})" for f in formats]
        lines.append(f"| {_md_cell(meta['title'])} | {coordinates} | " + " | ".join(links) + " |")
    return "\n".join(lines) + "\n"


_TEX_SPECIAL = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
    "_": r"\_", "%": r"\%", "^": r"\^{}", "~": r"\~{}",
    "–": "--", "—": "---", "‘": "`", "’": "'", "“": "``", "”": "''", "…": r"\ldots{}",
}  # fmt: skip


def tex_text(text: str) -> str:
    """Plain text for pdflatex: specials escaped, Greek letters as math, other symbols as '?'."""
    import unicodedata

    out = []
    for c in " ".join(text.split()):
        if c in _TEX_SPECIAL:
            out.append(_TEX_SPECIAL[c])
        elif ord(c) < 128:
            out.append(c)
        elif ord(c) < 256 and c.isalpha():
            out.append(c)  # Latin-1 letters: inputenc utf8 + T1 know them
        else:
            name = unicodedata.name(c, "")
            if name.startswith("GREEK SMALL LETTER ") and name.count(" ") == 3:
                out.append(f"\\ensuremath{{\\{name.rsplit(' ', 1)[1].lower()}}}")
            elif name.startswith("GREEK CAPITAL LETTER ") and name.count(" ") == 3:
                out.append(f"\\ensuremath{{\\{name.rsplit(' ', 1)[1].capitalize()}}}")
            else:
                out.append("?")
    return "".join(out)


def all_tex(entries: Sequence[tuple[Job, Mapping[str, Any]]]) -> str:
    """``all.tex``: one document that inputs every system's ``.tex`` (run pdflatex in OUTDIR)."""
    parts = [
        "% Generated by lagrange batch; do not edit by hand. Compile with: pdflatex all.tex",
        "\\documentclass{article}",
        "\\usepackage[utf8]{inputenc}",
        "\\usepackage[T1]{fontenc}",
        "\\usepackage{amsmath}",
        "\\usepackage{amssymb}",  # the text width of article: what the fragments are laid out for
        "\\allowdisplaybreaks",
        "\\begin{document}",
    ]
    for job, meta in entries:
        name = job.rel + FORMATS["latex"]
        parts += [
            "",
            f"\\section{{{tex_text(meta['title'])}}}",
            f"\\InputIfFileExists{{{name}}}{{}}{{\\textit{{(missing: {tex_text(name)})}}}}",
        ]
    parts += ["", "\\end{document}"]
    return "\n".join(parts) + "\n"


# --- the run ------------------------------------------------------------------------------


def _read(path: Path) -> str | None:
    try:
        return path.read_bytes().decode("utf-8")
    except (OSError, UnicodeDecodeError):
        return None


def unified_diff(path: Path, old: str | None, new: str) -> str:
    """A unified diff from the file at ``path`` (``old``; None when missing) to ``new``."""
    import difflib

    a = (old or "").splitlines(keepends=True)
    b = new.splitlines(keepends=True)
    lines = difflib.unified_diff(
        a, b, "/dev/null" if old is None else f"{path}\t(current)", f"{path}\t(regenerated)"
    )
    out = []
    for line in lines:
        out.append(line if line.endswith("\n") else line + "\n\\ No newline at end of file\n")
    return "".join(out)


class Report:
    """Counts of a batch run, its messages and its exit status (black's ``Report``)."""

    def __init__(
        self,
        echo: Callable[[str], None],
        *,
        check: bool = False,
        verbose: bool = False,
        quiet: bool = False,
    ):
        self.echo = echo
        self.check = check
        self.verbose = verbose
        self.quiet = quiet
        self.changed = 0  # systems whose outputs were written (or would be, with check)
        self.unchanged = 0
        self.failed = 0
        self.stale_files: list[str] = []

    def failure(self, outcome: Outcome) -> None:
        """A system that failed: its error lines (always shown, even with --quiet)."""
        self.failed += 1
        for line in outcome.errors:
            self.echo(line)

    def done(self, outcome: Outcome, changed: Sequence[tuple[Path, bool]]) -> None:
        """A system whose outputs are written (``changed``: each path and whether it existed)."""
        assert outcome.meta is not None
        if not self.quiet:
            for line in outcome.meta["warnings"]:
                self.echo(line)
            for note in outcome.meta["notes"]:
                self.echo(f"{outcome.job.source}: warning: {note}")
        self.files(changed)
        if changed:
            self.changed += 1
            if self.verbose and not self.check:
                written = ", ".join(str(path) for path, _ in changed)
                self.echo(f"{outcome.job.source}: wrote {written}")
        else:
            self.unchanged += 1
            if self.verbose:
                cached = " (cached)" if outcome.cached else ""
                self.echo(f"{outcome.job.source}: unchanged{cached}")

    def files(self, changed: Sequence[tuple[Path, bool]]) -> None:
        """Files that differ from what is on disk; with check, listed (even with --quiet)."""
        if self.check:
            for path, existed in changed:
                self.stale_files.append(str(path))
                self.echo(
                    f"would update {path} (out of date)"
                    if existed
                    else f"would create {path} (missing)"
                )
        elif self.verbose:
            for path, _ in changed:
                if path.name in (INDEX_MD, ALL_TEX):
                    self.echo(f"wrote {path}")

    @property
    def return_code(self) -> int:
        """1 when a system failed or (with check) an output is out of date, else 0."""
        return 1 if self.failed or self.stale_files else 0

    def summary(self) -> str:
        """``12 derived, 1 failed, 3 unchanged`` (with check: ``2 out of date, ...``)."""
        first = "out of date" if self.check else "derived"
        return f"{self.changed} {first}, {self.failed} failed, {self.unchanged} unchanged"


@dataclass(frozen=True)
class Settings:
    """What a batch run does, from the command line."""

    outdir: Path
    formats: tuple[str, ...] = DEFAULT_FORMATS
    solve: str = "auto"
    jobs: int = 1
    timeout: float | None = None
    check: bool = False
    diff: bool = False
    strict_units: bool = False
    cache: Cache = field(default_factory=lambda: Cache(enabled=False))


def _keys(job: Job, settings: Settings) -> dict[str, str] | None:
    try:
        data = Path(job.source).read_bytes()
    except OSError:
        return None  # the worker reports it, in the usual form
    # everything that changes an output, or whether there is one
    options = {"solve": settings.solve, "strict_units": str(settings.strict_units)}
    return {fmt: make_key(data, job.source, fmt, options) for fmt in settings.formats}


def _from_cache(job: Job, keys: Mapping[str, str] | None, cache: Cache) -> Outcome | None:
    if keys is None:
        return None
    outputs: dict[str, str] = {}
    meta: Mapping[str, Any] | None = None
    for fmt, key in keys.items():
        entry = cache.get(key)
        if entry is None:
            return None
        outputs[fmt] = entry.output
        meta = entry.meta
    return Outcome(job, outputs=outputs, meta=meta, cached=True)


def derive_all(
    jobs: Sequence[Job], settings: Settings, index_only: Sequence[Job] = ()
) -> Generator[Outcome, None, None]:
    """Outcomes of deriving ``jobs`` (and of only loading ``index_only``), as they finish."""
    full = functools.partial(
        work, formats=settings.formats, solve=settings.solve, strict_units=settings.strict_units
    )
    light = functools.partial(full, derive=False)
    only = frozenset(job.source for job in index_only)
    dispatch = _Dispatch(Timed(full, settings.timeout), Timed(light, settings.timeout), only)
    yield from run_pool([*jobs, *index_only], dispatch, settings.jobs)


@dataclass(frozen=True)
class _Dispatch:
    """A picklable worker: derive a job, or only load it when it is in ``light_sources``."""

    full: Callable[[Job], Outcome]
    light: Callable[[Job], Outcome]
    light_sources: frozenset[str]

    def __call__(self, job: Job) -> Outcome:
        return (self.light if job.source in self.light_sources else self.full)(job)


def run(
    jobs: Sequence[Job],
    settings: Settings,
    report: Report,
    *,
    index_jobs: Sequence[Job] | None = None,
    out: Callable[[str], None] = lambda text: None,
    progress: Callable[[int, int], None] | None = None,
) -> Report:
    """Bring OUTDIR up to date for ``jobs`` (or with ``settings.check`` only compare it).

    ``index_jobs``: the systems the index lists (all shards' files), or None to write no index;
    when a system fails, the index is left as it was (it would lose the failed system).
    ``out`` receives unified diffs (with ``settings.diff``); ``progress(done, total)``.
    """
    jobs = sorted(jobs)
    index_jobs = sorted(index_jobs) if index_jobs is not None else None
    cache = settings.cache
    keys = {job: _keys(job, settings) for job in jobs}
    ready: dict[Job, Outcome] = {}
    misses: list[Job] = []
    for job in jobs:
        hit = _from_cache(job, keys[job], cache)
        if hit is not None:
            ready[job] = hit
        else:
            misses.append(job)
    extra: list[Job] = []
    metas: dict[Job, Mapping[str, Any]] = {}
    if index_jobs is not None:
        own = set(jobs)
        for job in index_jobs:
            if job in own:
                continue
            hit = _from_cache(job, _keys(job, settings), cache)
            if hit is not None and hit.meta is not None:
                metas[job] = hit.meta
            else:
                extra.append(job)

    total = len(jobs)
    position = 0

    def handle(outcome: Outcome) -> None:
        if not outcome.ok:
            report.failure(outcome)
            return
        assert outcome.meta is not None
        metas[outcome.job] = outcome.meta
        changed = []
        for fmt in settings.formats:
            path = output_path(settings.outdir, outcome.job, fmt)
            changed += _update(path, outcome.outputs[fmt], settings, out)
        report.done(outcome, changed)

    def flush() -> None:
        nonlocal position
        while position < total and jobs[position] in ready:
            handle(ready.pop(jobs[position]))
            position += 1
            if progress is not None:
                progress(position, total)

    if progress is not None:
        progress(0, total)
    flush()
    if misses or extra:
        extra_set = set(extra)
        with contextlib.closing(derive_all(misses, settings, extra)) as outcomes:
            for outcome in outcomes:
                job = outcome.job
                if job in extra_set:
                    if outcome.ok and outcome.meta is not None:
                        metas[job] = outcome.meta
                    continue
                job_keys = keys[job]
                if outcome.ok and outcome.meta is not None and job_keys is not None:
                    for fmt, key in job_keys.items():
                        cache.put(key, Entry(outcome.outputs[fmt], outcome.meta))
                ready[job] = outcome
                flush()
    flush()
    if index_jobs is not None and not report.failed:  # a failed system keeps the old index
        entries = [(job, metas[job]) for job in index_jobs if job in metas]
        changed = _update(
            settings.outdir / INDEX_MD, index_markdown(entries, settings.formats), settings, out
        )
        if "latex" in settings.formats:
            changed += _update(settings.outdir / ALL_TEX, all_tex(entries), settings, out)
        report.files(changed)
    return report


def _update(
    path: Path, text: str, settings: Settings, out: Callable[[str], None]
) -> list[tuple[Path, bool]]:
    """Write ``text`` to ``path`` unless it is already there: [(path, existed)] when it differs."""
    old = _read(path)
    if old == text:
        return []
    if settings.check:
        if settings.diff:
            out(unified_diff(path, old, text))
    else:
        from .fsutil import atomic_write

        try:
            atomic_write(path, text)
        except OSError as error:
            raise InputError(
                Location(str(path)), f"cannot write output: {error.strerror}"
            ) from None
    return [(path, old is not None or path.exists())]
