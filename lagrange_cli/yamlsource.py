"""Reading a YAML file into a node tree whose every node knows where it stands in the file.

We validate the node tree (not a loaded dict) so that every problem has a line and column, refuse
duplicate keys (PyYAML silently keeps the last), refuse tags (nothing is ever constructed as a
Python object) and read every scalar as text, so ``1e3`` or ``on`` surprise no one. Sizes are
bounded before and during composition: bytes, characters, nodes (an alias counts as often as
it is used, so a "billion laughs" file is refused after a few thousand steps) and nesting.

Locations are 1-based. Inside a scalar, :meth:`Source.location_in` maps a character of the
scalar's *value* back to the file, exactly for plain (also multi-line), single-quoted,
double-quoted and block (``|``, ``>``) scalars, in block and flow style. The one fallback, to
the start of the scalar, is for characters after an escape sequence (``\\t``, ``\\x41``, …) in a
double-quoted scalar, where value and source no longer run in step.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass
from functools import cached_property

import yaml

from .errors import Diagnostic, InputError, Location

MAX_FILE_BYTES = 1 << 20  # 1 MiB: far more than any system file needs
MAX_NODES = 5_000  # counted through aliases (an alias bomb stops here); a system needs ~100
MAX_DEPTH = 50  # nesting of mappings and lists

_STANDARD_TAGS = {
    "tag:yaml.org,2002:" + name
    for name in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp", "merge")
}
# Line breaks as PyYAML counts them, so that our lines agree with its marks.
_LINE_BREAK = re.compile("\r\n|[\r\n\x85\u2028\u2029]")
# Characters YAML does not allow in a stream (PyYAML's Reader refuses them with a bare position).
_NON_PRINTABLE = re.compile(
    "[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]"
)
_SPACE = " \t\r\n\x85\u2028\u2029"


@dataclass(frozen=True)
class Source:
    """The text of one input file and its display name (``-`` is shown as ``<stdin>``)."""

    name: str
    text: str

    def location(self, node: yaml.Node) -> Location:
        """Where ``node`` starts (1-based)."""
        mark = node.start_mark
        return Location(self.name, mark.line + 1, mark.column + 1)

    def location_in(self, node: yaml.Node, offset: int) -> Location:
        """Where character ``offset`` of the scalar ``node``'s value stands in the file.

        ``offset == len(value)`` means just after the last character. Falls back to the start
        of the node where the value does not follow the source (after an escape sequence).
        """
        index = self._index_in(node, offset)
        return self.location(node) if index is None else self.at(index)

    def at(self, index: int) -> Location:
        """The location of character ``index`` of the text."""
        line = bisect.bisect_right(self._line_starts, index) - 1
        return Location(self.name, line + 1, index - self._line_starts[line] + 1)

    @cached_property
    def _line_starts(self) -> list[int]:
        return [0] + [m.end() for m in _LINE_BREAK.finditer(self.text)]

    def _index_in(self, node: yaml.Node, offset: int) -> int | None:
        """Index in the text of character ``offset`` of the scalar's value, by walking both."""
        if not isinstance(node, yaml.ScalarNode):
            return None
        text, value, style = self.text, node.value, node.style
        i, end = node.start_mark.index, node.end_mark.index
        while i < end and text[i] in "&!":  # properties: an anchor '&a', a tag '!t'
            while i < end and text[i] not in _SPACE:
                i += 1
            while i < end and text[i] in _SPACE:
                i += 1
        if style in ("'", '"'):
            i += 1
        elif style in ("|", ">"):
            found = _LINE_BREAK.search(text, i, end)
            if found is None:
                return None
            i = found.end()
        offset = max(0, min(offset, len(value)))
        after = i  # index just after the last matched character
        for k in range(offset + 1):
            if k == len(value):
                return after
            char = value[k]
            if char in " \t\n":
                # whitespace of the value: itself, or what folding made of a line break
                if i >= end or text[i] not in _SPACE:
                    return None
            else:
                while i < end and text[i] in _SPACE:
                    i += 1
                if i >= end or text[i] != char or (style == '"' and char == "\\"):
                    return None
            if k == offset:
                return i
            i += 2 if style == "'" and char == "'" else 1  # '' stands for ' when single-quoted
            after = i
        return None  # pragma: no cover - the loop always returns


def read_source(path: str) -> Source:
    """Read ``path`` (``-`` for standard input) as UTF-8 text, bounded in size."""
    import sys

    name = "<stdin>" if path == "-" else path
    try:
        if path == "-":
            data = sys.stdin.buffer.read(MAX_FILE_BYTES + 1)
        else:
            with open(path, "rb") as handle:
                data = handle.read(MAX_FILE_BYTES + 1)
    except OSError as error:
        raise InputError(Location(name), f"cannot read file: {error.strerror}") from None
    return decode(data, name)


def decode(data: bytes, name: str) -> Source:
    """The source whose UTF-8 bytes are ``data``; an error locates the first bad byte."""
    if len(data) > MAX_FILE_BYTES:
        raise _too_large(name)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[: error.start].decode("utf-8")
        where = Source(name, before).at(len(before))
        raise InputError(
            where,
            f"file is not UTF-8 text: byte 0x{data[error.start]:02x} cannot be decoded"
            " (save the file as UTF-8)",
        ) from None
    return Source(name, text.removeprefix("\ufeff"))


def compose(source: Source) -> yaml.Node | None:
    """Parse ``source`` into a YAML node tree (``None`` for an empty document)."""
    text = source.text
    if len(text) > MAX_FILE_BYTES or len(text.encode("utf-8", "replace")) > MAX_FILE_BYTES:
        raise _too_large(source.name)
    bad = _NON_PRINTABLE.search(text)
    if bad:
        char = bad.group()
        if char == "\x00":
            message = "file contains a NUL byte (is it a binary file?)"
        else:
            message = f"character U+{ord(char):04X} is not allowed in a YAML file (not printable)"
        raise InputError(source.at(bad.start()), message)
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
    except _Limit as limit:
        raise InputError(_mark_location(source, limit.mark), limit.message) from None
    except yaml.MarkedYAMLError as error:
        raise _syntax_error(source, error) from None
    except yaml.YAMLError as error:  # pragma: no cover - marked errors cover PyYAML's parser
        raise InputError(Location(source.name, 1, 1), f"YAML error: {error}") from None
    finally:
        loader.dispose()
    if root is not None:
        _check_tree(source, root)
    return root


class _Limit(Exception):
    def __init__(self, mark: yaml.Mark, message: str):
        self.mark = mark
        self.message = message


class _Loader(yaml.SafeLoader):
    """PyYAML's safe composer with bounds on nodes and nesting (we never construct)."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self.nodes = 0
        self.depth = 0

    def compose_node(self, parent: yaml.Node | None, index: int) -> yaml.Node | None:
        mark = self.peek_event().start_mark  # type: ignore[no-untyped-call]
        self.nodes += 1
        if self.nodes > MAX_NODES:
            raise _Limit(mark, f"file has more than {MAX_NODES} YAML nodes")
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                raise _Limit(mark, f"YAML nesting is deeper than {MAX_DEPTH} levels")
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


def _mark_location(source: Source, mark: yaml.Mark) -> Location:
    return Location(source.name, mark.line + 1, mark.column + 1)


def _too_large(name: str) -> InputError:
    return InputError(
        Location(name, 1, 1),
        f"file is larger than {MAX_FILE_BYTES // 1024} KiB: a system file needs a few kilobytes",
    )


_SYNTAX_HINTS = {
    "cannot start any token": " (indent with spaces, not tabs)",
    "mapping values are not allowed here": " (quote a value that contains ': ')",
}


def _syntax_error(source: Source, error: yaml.MarkedYAMLError) -> InputError:
    mark = error.problem_mark or error.context_mark
    problem = error.problem or error.context or "invalid YAML"
    if problem == "but found another document":
        return InputError(
            Location(source.name, 1, 1) if mark is None else _mark_location(source, mark),
            "a system file holds one YAML document: remove this '---' and what follows,"
            " or put the system in a file of its own",
        )
    if problem.startswith("found character") and "\\t" in problem:
        problem = "found a tab character"
    hint = next((h for key, h in _SYNTAX_HINTS.items() if key in (error.problem or "")), "")
    if error.context and error.problem and error.context_mark is not None:
        cm = error.context_mark
        if error.problem_mark is None or cm.line != error.problem_mark.line:
            hint += f" ({error.context} at line {cm.line + 1})"
    where = Location(source.name, 1, 1) if mark is None else _mark_location(source, mark)
    return InputError(where, f"YAML syntax error: {problem}{hint}")


def _tag_text(tag: str) -> str:
    prefix = "tag:yaml.org,2002:"
    return "!!" + tag[len(prefix) :] if tag.startswith(prefix) else tag


def _check_tree(source: Source, root: yaml.Node) -> None:
    """Refuse tags, duplicate keys, merge keys and oversized (alias-expanded) trees."""
    problems: list[Diagnostic] = []
    count = 0
    stack = [root]
    while stack:
        node = stack.pop()
        count += 1
        if count > MAX_NODES:
            raise InputError(
                source.location(root),
                f"file has more than {MAX_NODES} YAML nodes once aliases ('*name') are expanded",
            )
        if node.tag not in _STANDARD_TAGS:
            problems.append(
                Diagnostic(
                    source.location(node),
                    f"YAML tag '{_tag_text(node.tag)}' is not allowed"
                    " (a system file holds only text, lists and mappings: remove the tag)",
                )
            )
            continue
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, yaml.Node] = {}
            for key, value in node.value:
                if not isinstance(key, yaml.ScalarNode):
                    problems.append(
                        Diagnostic(source.location(key), "a mapping key must be a plain name")
                    )
                    continue
                if key.tag == "tag:yaml.org,2002:merge":
                    problems.append(
                        Diagnostic(
                            source.location(key),
                            "merge keys ('<<') are not supported: write the keys out",
                        )
                    )
                    continue
                if key.value in seen:
                    first = source.location(seen[key.value])
                    problems.append(
                        Diagnostic(
                            source.location(key),
                            f"duplicate key '{key.value}' (first given at line {first.line};"
                            " remove one)",
                        )
                    )
                else:
                    seen[key.value] = key
                stack.append(key)
                stack.append(value)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
    if problems:
        raise InputError(sorted(set(problems), key=lambda d: (d.location, d.message)))


def kind(node: yaml.Node) -> str:
    """A user-facing word for what ``node`` is: mapping, list, or the scalar's type."""
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    tag = node.tag.rsplit(":", 1)[-1]
    if tag == "null":
        return "nothing"
    if tag == "str":
        return "text"
    return {"int": "a number", "float": "a number", "bool": "a boolean"}.get(tag, "text")
