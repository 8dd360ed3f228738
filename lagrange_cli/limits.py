"""Bounded work: size budgets checked as expressions grow, the phase tracker, time and memory.

Every place whose cost depends on the input checks a budget while it works, so that no file the
format accepts can make a command run for minutes or fill the memory. Budgets are sizes (terms,
term products, tree nodes), never times, so the output is the same on every machine:

- :data:`MAX_TERMS`: terms of one polynomial of the trigonometric ring (a definition, a
  position, an entry of M or F, a determinant);
- :data:`MAX_WORK`: term products one derivation may spend in the ring (each product of two
  terms counts once per sine or cosine it yields);
- :data:`MAX_SHOWN`: tree nodes of the expressions one derivation lays out for printing;
- :data:`MAX_SYMPY_NODES`: tree nodes SymPy may build for the derivatives of atoms that are
  not polynomials (``sqrt(1 + sqrt(x + y))``), summed over a derivation.

Past a budget the core raises :class:`TooLarge`; where a smaller form exists (the mass-matrix
form instead of explicit accelerations) the caller falls back with a note, otherwise the file is
refused at the expression that grew. :func:`metered` opens one derivation's account;
:func:`subject` names what is being expanded, for the message.

The *phase tracker* (:func:`phase`, :func:`current_phase`) names what the core is doing
("expanding the Lagrangian"), so that a command stopped by ``--timeout`` (:func:`time_limit`)
or by the memory bound (:func:`memory_limit`) can say where it was.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections.abc import Callable, Iterator
from types import FrameType

#: Terms of one polynomial in the trigonometric ring.
MAX_TERMS = 40_000
#: Term products (one per sine or cosine produced) in the ring during one derivation.
MAX_WORK = 1_000_000
#: Of :data:`MAX_WORK`, what explicit accelerations (Cramer's rule) may spend: past it the
#: mass-matrix form is shown instead.
MAX_SOLVE_WORK = 400_000
#: Tree nodes laid out for printing (energies, M, F, equations, accelerations) per derivation:
#: printing costs about as much as a node per ten bytes of output.
MAX_SHOWN = 100_000
#: The same, estimated from the polynomials before they are laid out (an upper bound, as
#: laying out collects terms): laying out costs about as much as printing.
MAX_LAYOUT = 400_000
#: Tree nodes of SymPy derivatives of non-polynomial atoms, summed over one derivation.
MAX_SYMPY_NODES = 200_000
#: Tree nodes of L, M and F beyond which the analyses built on them in SymPy (the Hamiltonian,
#: the modes, the step-by-step transcript) are not attempted: their cost grows much faster.
MAX_ANALYSED = 20_000
#: ... and beyond this many nodes times coordinates.
MAX_ANALYSED_WORK = 150_000
#: Tree nodes of the expressions given to ``sympy.cse`` (code generation, the numerical model):
#: past it the code is emitted without common subexpressions.
MAX_CSE = 60_000
#: Resident memory a command may use (bytes): past it the command stops with one line.
MEMORY_LIMIT = 2 * 1024**3
#: Seconds past ``--timeout`` after which a command stuck where Python cannot interrupt it
#: (one long call in C) is ended for good.
HARD_TIMEOUT_GRACE = 3.0


class TooLarge(Exception):
    """A size budget was exceeded. ``message`` says what grew and how far."""

    def __init__(self, growth: str, subject: str | None = None):
        self.growth = growth  # e.g. "expands to more than 40,000 terms"
        self.subject = subject  # e.g. "definition 'b'" (the innermost known)
        super().__init__(self.message)

    @property
    def message(self) -> str:
        return f"{self.subject or 'the system'} {self.growth}"


class Meter:
    """One derivation's account: work spent, nodes shown, and what is being expanded."""

    def __init__(self) -> None:
        self.work = 0
        self.shown = 0
        self.layout = 0
        self.sympy_nodes = 0
        self.subjects: list[str] = []
        self.cap = MAX_WORK  # lowered inside :func:`spending`
        self.cap_note = ""

    def subject(self) -> str | None:
        return self.subjects[-1] if self.subjects else None


_meter: Meter | None = None


@contextlib.contextmanager
def metered() -> Iterator[Meter]:
    """Open an account for one derivation (nested calls share the outer one)."""
    global _meter
    if _meter is not None:
        yield _meter
        return
    _meter = Meter()
    try:
        yield _meter
    finally:
        _meter = None


@contextlib.contextmanager
def subject(name: str) -> Iterator[None]:
    """Name what is being expanded (``"definition 'b'"``) for a :class:`TooLarge` message."""
    meter = _meter
    if meter is None:
        yield
        return
    meter.subjects.append(name)
    try:
        yield
    except TooLarge as error:
        if error.subject is None:
            error.subject = name
            error.args = (error.message,)
        raise
    finally:
        meter.subjects.pop()


def _fail(growth: str) -> TooLarge:
    return TooLarge(growth, _meter.subject() if _meter is not None else None)


def check_terms(count: int) -> None:
    """Refuse a polynomial of more than :data:`MAX_TERMS` terms (checked as it grows)."""
    if count > MAX_TERMS:
        raise _fail(f"expands to more than {MAX_TERMS:,} terms")


def charge(products: int) -> None:
    """Spend ``products`` term products of the current derivation's :data:`MAX_WORK`."""
    meter = _meter
    if meter is None:
        if products > MAX_WORK:
            raise _fail(f"needs more than {MAX_WORK:,} term products to expand")
        return
    meter.work += products
    if meter.work > meter.cap:
        if meter.cap_note:
            raise _fail(meter.cap_note)
        raise _fail(f"needs more than {MAX_WORK:,} term products to expand")


@contextlib.contextmanager
def spending(limit: int, growth: str) -> Iterator[None]:
    """Spend at most ``limit`` term products inside (a :class:`TooLarge` saying ``growth``)."""
    meter = _meter
    if meter is None:
        yield
        return
    saved = meter.cap, meter.cap_note
    if meter.work + limit < meter.cap:
        meter.cap, meter.cap_note = meter.work + limit, growth
    try:
        yield
    finally:
        meter.cap, meter.cap_note = saved


def charge_sympy(nodes: int) -> None:
    """Spend ``nodes`` of :data:`MAX_SYMPY_NODES` (SymPy derivatives of atoms)."""
    meter = _meter
    spent = nodes if meter is None else meter.sympy_nodes + nodes
    if meter is not None:
        meter.sympy_nodes = spent
    if spent > MAX_SYMPY_NODES:
        raise _fail(f"has derivatives of more than {MAX_SYMPY_NODES:,} tree nodes")


def room_to_show(nodes: int, estimated: bool = False) -> bool:
    """Whether ``nodes`` more tree nodes fit in :data:`MAX_SHOWN` (spent if they do).

    ``estimated``: nodes estimated before the layout, counted against :data:`MAX_LAYOUT`.
    """
    meter = _meter
    limit = MAX_LAYOUT if estimated else MAX_SHOWN
    if meter is None:
        return nodes <= limit
    spent = (meter.layout if estimated else meter.shown) + nodes
    if spent > limit:
        return False
    if estimated:
        meter.layout = spent
    else:
        meter.shown = spent
    return True


def show(nodes: int, estimated: bool = False) -> None:
    """Spend ``nodes`` of :data:`MAX_SHOWN` (or :data:`MAX_LAYOUT`); refuse past it."""
    if not room_to_show(nodes, estimated):
        limit = MAX_LAYOUT if estimated else MAX_SHOWN
        raise _fail(f"gives equations of more than {limit:,} tree nodes to print")


def too_large_to_analyse(d: object) -> bool:
    """Whether L, M and F exceed :data:`MAX_ANALYSED` nodes, or :data:`MAX_ANALYSED_WORK`
    nodes times coordinates (the analyses differentiate them once per coordinate)."""
    size = derivation_size(d)
    n = len(getattr(getattr(d, "system", None), "coordinates", ())) or 1
    return size > MAX_ANALYSED or n * size > MAX_ANALYSED_WORK


def derivation_size(d: object, limit: int = MAX_ANALYSED) -> int:
    """Tree nodes of a derivation's L, M and F (counting stops just above ``limit``)."""
    parts = [
        getattr(d, "lagrangian", 0),
        *getattr(d, "mass_matrix", ()),
        *getattr(d, "forcing", ()),
    ]
    total = 0
    for part in parts:
        total += tree_size(part, limit - total)
        if total > limit:
            break
    return total


def cse_allowed(exprs: object) -> bool:
    """Whether ``sympy.cse`` may run on ``exprs`` (within :data:`MAX_CSE` tree nodes)."""
    total = 0
    for e in exprs:  # type: ignore[attr-defined]
        total += tree_size(e, MAX_CSE - total)
        if total > MAX_CSE:
            return False
    return True


def tree_size(expr: object, limit: int = 10**7) -> int:
    """Nodes of a SymPy tree (counting stops just above ``limit``), without recursion."""
    size = 0
    stack = [expr]
    while stack and size <= limit:
        node = stack.pop()
        size += 1
        stack.extend(getattr(node, "args", ()))
    return size


# -- the phase tracker --------------------------------------------------------------------------
_phases: list[str] = []
_failed_in: list[str] = []  # the innermost phase an exception left (for the message)


@contextlib.contextmanager
def phase(name: str) -> Iterator[None]:
    """Mark the work inside as phase ``name`` (a gerund: "expanding the Lagrangian")."""
    _phases.append(name)
    del _failed_in[:]  # a new phase: an exception before it was handled
    try:
        yield
    except BaseException:
        if not _failed_in:
            _failed_in.append(name)
        raise
    finally:
        _phases.pop()


def current_phase() -> str:
    """The innermost phase running now (``"starting up"`` outside any)."""
    return _phases[-1] if _phases else "starting up"


def failed_phase() -> str:
    """The innermost phase the last exception came out of (``"starting up"`` if none)."""
    return _failed_in[0] if _failed_in else current_phase()


_files: list[str] = []
_failed_file: list[str] = []


@contextlib.contextmanager
def working_on(path: str) -> Iterator[None]:
    """Name the file a command of many files is working on (for a stop's message)."""
    _files.append(path)
    del _failed_file[:]
    try:
        yield
    except BaseException:
        _failed_file[:] = [path]
        raise
    finally:
        _files.pop()


def current_file() -> str | None:
    """The file of the innermost :func:`working_on` (or the one an exception came out of)."""
    if _files:
        return _files[-1]
    return _failed_file[0] if _failed_file else None


# -- time ---------------------------------------------------------------------------------------
class TimedOut(BaseException):
    """Raised by the alarm of :func:`time_limit`; a BaseException so no handler swallows it."""

    def __init__(self, seconds: float, during: str):
        self.seconds = seconds
        self.during = during
        super().__init__(f"timed out after {seconds:g} s while {during}")


@contextlib.contextmanager
def time_limit(
    seconds: float | None, where: Callable[[], str] | None = None, status: int = 1
) -> Iterator[None]:
    """Raise :class:`TimedOut` in the main thread once ``seconds`` have passed.

    SIGALRM interrupts any Python code. If the main thread is stuck in one call that does not
    return to Python, a watchdog thread writes the one-line message (``where()``: the file) and
    ends the process with ``status`` one second later; where that call does not even release
    the interpreter, ``faulthandler`` ends it :data:`HARD_TIMEOUT_GRACE` seconds later (exit
    status 1). Without ``seconds``, outside the main thread or without ``setitimer``, no limit
    applies.
    """
    del _failed_in[:], _failed_file[:]
    usable = (
        seconds
        and hasattr(signal, "setitimer")
        and threading.current_thread() is threading.main_thread()
    )
    if not usable:
        yield
        return
    assert seconds is not None
    import faulthandler

    def on_alarm(signum: int, frame: FrameType | None) -> None:
        assert seconds is not None
        raise TimedOut(seconds, current_phase())

    def hard_stop() -> None:
        assert seconds is not None
        place = where() if where is not None else "lagrange"
        line = f"{place}: error: {TimedOut(seconds, current_phase())}\n"
        with contextlib.suppress(OSError):
            os.write(2, line.encode("utf-8", "replace"))
        os._exit(status)

    previous = signal.signal(signal.SIGALRM, on_alarm)
    devnull = open(os.devnull, "w")  # noqa: SIM115 - closed below
    watchdog = threading.Timer(seconds + 1.0, hard_stop)
    watchdog.daemon = True
    try:
        signal.setitimer(signal.ITIMER_REAL, seconds)
        faulthandler.dump_traceback_later(seconds + HARD_TIMEOUT_GRACE, exit=True, file=devnull)
        watchdog.start()
        yield
    finally:
        watchdog.cancel()
        signal.setitimer(signal.ITIMER_REAL, 0)
        faulthandler.cancel_dump_traceback_later()
        signal.signal(signal.SIGALRM, previous)
        devnull.close()


# -- memory -------------------------------------------------------------------------------------
class OutOfMemory(BaseException):
    """Raised in the main thread when the resident memory passes :data:`MEMORY_LIMIT`."""

    def __init__(self, during: str):
        self.during = during
        super().__init__(memory_message(during))


def _resident_bytes() -> int | None:
    try:
        with open("/proc/self/statm", "rb") as handle:
            return int(handle.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return None


@contextlib.contextmanager
def memory_limit(limit: int = MEMORY_LIMIT) -> Iterator[None]:
    """Keep the command's resident memory below ``limit`` bytes.

    A watchdog thread reads the resident size ten times a second and interrupts the main
    thread (:class:`OutOfMemory`) past ``limit``; as a last line of defence the address space
    is capped at what it was plus 3 GiB (:data:`MEMORY_LIMIT` and a half), so that an allocation
    fails with ``MemoryError`` instead of exhausting the machine. Linux only; elsewhere nothing
    is done.
    """
    if threading.current_thread() is not threading.main_thread() or _resident_bytes() is None:
        yield
        return
    import _thread

    stop = threading.Event()
    tripped: list[str] = []
    previous_handler = signal.getsignal(signal.SIGUSR2)

    def on_signal(signum: int, frame: FrameType | None) -> None:
        if tripped:
            raise OutOfMemory(tripped[0])

    def watch() -> None:
        while not stop.wait(0.1):
            resident = _resident_bytes()
            if resident is not None and resident > limit:
                tripped.append(current_phase())
                _thread.interrupt_main(signal.SIGUSR2)
                return

    signal.signal(signal.SIGUSR2, on_signal)
    restore = _cap_address_space(MEMORY_LIMIT + MEMORY_LIMIT // 2)
    watcher = threading.Thread(target=watch, name="lagrange-memory", daemon=True)
    watcher.start()
    try:
        yield
    finally:
        stop.set()
        watcher.join()
        restore()
        signal.signal(signal.SIGUSR2, previous_handler)


def _cap_address_space(extra: int) -> Callable[[], None]:
    try:
        import resource
    except ImportError:  # pragma: no cover - not on POSIX
        return lambda: None
    try:
        with open("/proc/self/statm", "rb") as handle:
            size = int(handle.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        cap = size + extra
        if soft != resource.RLIM_INFINITY and soft <= cap:
            return lambda: None
        if hard != resource.RLIM_INFINITY:
            cap = min(cap, hard)
        resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    except (OSError, ValueError):
        return lambda: None

    def restore() -> None:
        with contextlib.suppress(OSError, ValueError):
            resource.setrlimit(resource.RLIMIT_AS, (soft, hard))

    return restore


def memory_message(during: str) -> str:
    """The one line for a ``MemoryError`` (the address-space cap was hit)."""
    return f"ran out of memory (more than {MEMORY_LIMIT // 1024**3} GiB) while {during}"
