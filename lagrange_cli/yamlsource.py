"""Reading a YAML file into a node tree whose every node knows where it stands in the file.

We validate the node tree (not a loaded dict) so that every problem has a line and column, refuse
duplicate keys (PyYAML silently keeps the last), refuse tags (nothing is ever constructed as a
Python object) and read every scalar as text, so ``1e3`` or ``on`` surprise no one.
"""

from __future__ import annotations

from dataclasses import dataclass

import yaml

from .errors import Diagnostic, InputError, Location

MAX_FILE_BYTES = 1 << 20  # 1 MiB: far more than any system file needs
MAX_NODES = 20_000  # counted through aliases, so an alias bomb cannot blow up the walk

_STANDARD_TAGS = {
    "tag:yaml.org,2002:" + name
    for name in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp", "merge")
}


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

        Exact for scalars whose source text is their value (plain, or quoted without escapes);
        otherwise the start of the node, which is still the right place to look.
        """
        start = node.start_mark.index
        raw = self.text[start : node.end_mark.index]
        style = getattr(node, "style", None)
        value = node.value
        if style in ("'", '"') and raw[1:-1] == value:
            return self._at(start + 1 + offset)
        if style is None and raw == value:
            return self._at(start + offset)
        if style in ("|", ">"):
            # block scalar: value lines are the source lines after the indicator, indented
            lines = value.split("\n")
            before = value[:offset].count("\n")
            column = offset - (value.rfind("\n", 0, offset) + 1)
            src_lines = self.text[start:].split("\n")[1:]
            content = [s for s in src_lines if s.strip()]
            indent = len(content[0]) - len(content[0].lstrip(" ")) if content else 0
            if before < len(lines):
                return Location(
                    self.name, node.start_mark.line + 2 + before, indent + column + 1
                )
        return self.location(node)

    def _at(self, index: int) -> Location:
        line = self.text.count("\n", 0, index)
        column = index - (self.text.rfind("\n", 0, index) + 1)
        return Location(self.name, line + 1, column + 1)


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
    if len(data) > MAX_FILE_BYTES:
        raise InputError(Location(name), f"file is larger than {MAX_FILE_BYTES} bytes")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise InputError(
            Location(name), f"file is not UTF-8 text (byte {error.start})"
        ) from None
    return Source(name, text)


def compose(source: Source) -> yaml.Node | None:
    """Parse ``source`` into a YAML node tree (``None`` for an empty document)."""
    if len(source.text.encode("utf-8")) > MAX_FILE_BYTES:
        raise InputError(Location(source.name), f"file is larger than {MAX_FILE_BYTES} bytes")
    if "\x00" in source.text:
        raise InputError(Location(source.name), "file contains a NUL character")
    try:
        root = yaml.compose(source.text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        problem = error.problem or error.context or "invalid YAML"
        if mark is None:
            raise InputError(Location(source.name), f"YAML syntax error: {problem}") from None
        where = Location(source.name, mark.line + 1, mark.column + 1)
        raise InputError(where, f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as error:
        raise InputError(Location(source.name), f"YAML error: {error}") from None
    except RecursionError:
        raise InputError(Location(source.name), "YAML nesting is too deep") from None
    if root is not None:
        _check_tree(source, root)
    return root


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
                source.location(root), f"file has more than {MAX_NODES} YAML nodes"
            )
        if node.tag not in _STANDARD_TAGS:
            problems.append(
                Diagnostic(source.location(node), f"YAML tag '{node.tag}' is not allowed")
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
                        Diagnostic(source.location(key), "merge keys ('<<') are not supported")
                    )
                    continue
                if key.value in seen:
                    first = source.location(seen[key.value])
                    problems.append(
                        Diagnostic(
                            source.location(key),
                            f"duplicate key '{key.value}' (first given at line {first.line})",
                        )
                    )
                else:
                    seen[key.value] = key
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
        return "empty"
    if tag == "str":
        return "text"
    return {"int": "a number", "float": "a number", "bool": "a boolean"}.get(tag, tag)
