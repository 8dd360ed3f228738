"""The batch cache: rendered outputs keyed by everything that determines them.

A key is the SHA-256 of the system file's bytes, its path as shown (the default system name comes
from it), the output format and options, ``lagrange_cli.__version__``, the SymPy version and a
fingerprint of this package's source (so a development checkout never serves output of older
code under an unchanged version number). An entry is one JSON file per key, written atomically
and carrying a checksum of its own content. An entry that cannot be read, does not parse, has the
wrong shape or the wrong checksum is ignored (a miss), never trusted. The cache is only an
accelerator: failures to read or write it are silent.

Location: ``$LAGRANGE_CACHE_DIR``, else ``$XDG_CACHE_HOME/lagrange-cli``, else
``~/.cache/lagrange-cli`` (``%LOCALAPPDATA%\\lagrange-cli\\cache`` on Windows).
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import __version__

#: Bumped whenever the entry layout changes; older entries then simply miss.
ENTRY_VERSION = 1


def cache_dir() -> Path:
    """Where the cache lives (see the module docstring); the directory may not exist yet."""
    explicit = os.environ.get("LAGRANGE_CACHE_DIR")
    if explicit:
        return Path(explicit)
    if sys.platform == "win32":  # pragma: no cover - not exercised on Linux CI
        base = os.environ.get("LOCALAPPDATA") or str(Path.home() / "AppData" / "Local")
        return Path(base) / "lagrange-cli" / "cache"
    xdg = os.environ.get("XDG_CACHE_HOME")
    base_dir = Path(xdg) if xdg and os.path.isabs(xdg) else Path.home() / ".cache"
    return base_dir / "lagrange-cli"


@functools.cache
def sympy_version() -> str:
    """``sympy.__version__``, read without importing SymPy (a cached run never imports it)."""
    if "sympy" in sys.modules:
        return str(sys.modules["sympy"].__version__)
    import importlib.util
    import re

    spec = importlib.util.find_spec("sympy")  # finds the package, does not run it
    if spec is not None and spec.origin:
        with contextlib.suppress(OSError):
            release = (Path(spec.origin).parent / "release.py").read_text(encoding="utf-8")
            match = re.search(r"""^__version__\s*=\s*["']([^"']+)["']""", release, re.M)
            if match:
                return match.group(1)
    from importlib.metadata import PackageNotFoundError, version

    try:  # pragma: no cover - SymPy has kept its version in release.py since 2011
        return version("sympy")
    except PackageNotFoundError:  # pragma: no cover - sympy is a dependency
        return "unknown"


@functools.cache
def code_fingerprint() -> str:
    """SHA-256 of this package's Python sources (cheap: a few dozen small files)."""
    digest = hashlib.sha256()
    package = Path(__file__).resolve().parent
    for path in sorted(package.glob("*.py")):
        digest.update(path.name.encode() + b"\0")
        with contextlib.suppress(OSError):
            digest.update(path.read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def make_key(data: bytes, source: str, fmt: str, options: Mapping[str, str]) -> str:
    """The cache key of rendering file bytes ``data`` (shown as ``source``) in format ``fmt``."""
    header = {
        "entry": ENTRY_VERSION,
        "lagrange": __version__,
        "sympy": sympy_version(),
        "code": code_fingerprint(),
        "source": source,
        "format": fmt,
        "options": dict(sorted(options.items())),
    }
    digest = hashlib.sha256(json.dumps(header, sort_keys=True).encode())
    digest.update(b"\0")
    digest.update(data)
    return digest.hexdigest()


@dataclass(frozen=True)
class Entry:
    """One cached output: the rendered text and what the batch index needs about the system."""

    output: str
    meta: Mapping[str, Any]


def _checksum(key: str, output: str, meta: Mapping[str, Any]) -> str:
    payload = json.dumps([key, output, meta], sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(payload.encode()).hexdigest()


def _valid_meta(meta: object) -> bool:
    if not isinstance(meta, dict):
        return False
    strings = ("name", "title")
    lists = ("coordinates", "notes", "warnings")
    return (
        all(isinstance(meta.get(k), str) for k in strings)
        and all(
            isinstance(meta.get(k), list) and all(isinstance(x, str) for x in meta[k])
            for k in lists
        )
        and set(meta) == {*strings, *lists}
    )


class Cache:
    """Entries in one directory; a disabled cache misses always and stores nothing."""

    def __init__(self, directory: Path | None = None, enabled: bool = True):
        self.directory = directory if directory is not None else cache_dir()
        self.enabled = enabled

    def path(self, key: str) -> Path:
        """The file of entry ``key``."""
        return self.directory / f"v{ENTRY_VERSION}" / key[:2] / f"{key}.json"

    def get(self, key: str) -> Entry | None:
        """The entry stored under ``key``, or None when absent, unreadable or not valid."""
        if not self.enabled:
            return None
        try:
            data = json.loads(self.path(key).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if not (
            isinstance(data, dict)
            and set(data) == {"entry", "key", "output", "meta", "sha256"}
            and data["entry"] == ENTRY_VERSION
            and data["key"] == key
            and isinstance(data["output"], str)
            and _valid_meta(data["meta"])
            and data["sha256"] == _checksum(key, data["output"], data["meta"])
        ):
            return None
        return Entry(data["output"], data["meta"])

    def put(self, key: str, entry: Entry) -> None:
        """Store ``entry`` under ``key`` atomically; errors (read-only disk, ...) are ignored."""
        if not self.enabled:
            return
        from .fsutil import atomic_write

        meta = dict(entry.meta)
        record = {
            "entry": ENTRY_VERSION,
            "key": key,
            "output": entry.output,
            "meta": meta,
            "sha256": _checksum(key, entry.output, meta),
        }
        with contextlib.suppress(OSError):
            atomic_write(self.path(key), json.dumps(record, ensure_ascii=False) + "\n")
