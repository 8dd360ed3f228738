"""Hostile input: a system file is never trusted.

- Golden files: each ``tests/data/invalid/*.yaml`` starts with ``# expect: LINE:COL: error: ...``
  lines, exactly the diagnostics :func:`load_system` must raise, in order.
- Locations inside every kind of YAML scalar, checked character by character.
- Size limits (a 2 MB file, deep nesting) refused quickly: each test has a pytest timeout.
- A seeded mutation fuzzer: a mangled valid file gives a System or an InputError, nothing else.
- Nothing in a file is evaluated: ``eval``/``sympify``/``parse_expr`` on a string is a failure.
"""

from __future__ import annotations

import builtins
import random
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import sympy as sp
import yaml

from lagrange_cli.errors import InputError
from lagrange_cli.model import System, load_system, parse_system
from lagrange_cli.yamlsource import MAX_FILE_BYTES, Source, compose

ROOT = Path(__file__).resolve().parent.parent
INVALID = sorted((ROOT / "tests" / "data" / "invalid").glob("*.yaml"))
SYSTEMS = sorted((ROOT / "systems").glob("*.yaml"))
EXPECT = b"# expect: "


def expected(path: Path) -> list[str]:
    """The ``# expect:`` lines that open ``path`` (the header is UTF-8 even if the rest is not)."""
    lines = []
    for raw in path.read_bytes().splitlines():
        if not raw.startswith(EXPECT):
            break
        lines.append(raw[len(EXPECT) :].decode("utf-8"))
    return lines


def diagnostics(error: InputError) -> list[str]:
    return [str(d) for d in error.diagnostics]


# -- golden invalid files --------------------------------------------------------------------------
def test_there_are_golden_files_for_every_kind_of_bad_input() -> None:
    assert len(INVALID) >= 35
    assert all(expected(p) for p in INVALID), "every golden file opens with '# expect:' lines"


@pytest.mark.timeout(20)
@pytest.mark.parametrize("path", INVALID, ids=[p.stem for p in INVALID])
def test_golden_invalid_file_gives_exactly_its_expected_errors(path: Path) -> None:
    with pytest.raises(InputError) as caught:
        load_system(path)
    assert diagnostics(caught.value) == [f"{path}:{line}" for line in expected(path)]


def test_golden_errors_are_sorted_by_position() -> None:
    for path in INVALID:
        places = [tuple(int(n) for n in line.split(":")[:2]) for line in expected(path)]
        assert places == sorted(places), path.name


# -- locations inside scalars ---------------------------------------------------------------------
def scalar_nodes(text: str) -> list[yaml.ScalarNode]:
    root = compose(Source("f.yaml", text))
    assert root is not None
    out, stack = [], [root]
    while stack:
        node = stack.pop()
        if isinstance(node, yaml.ScalarNode):
            out.append(node)
        elif isinstance(node, yaml.MappingNode):
            stack.extend(v for _, v in node.value)
        else:
            stack.extend(node.value)
    return out


def line_col(text: str, index: int) -> tuple[int, int]:
    """An independent 1-based line/column of ``text[index]`` (lines end at '\\n' only)."""
    before = text[:index]
    return before.count("\n") + 1, index - (before.rfind("\n") + 1) + 1


LOCATION_CASES = {
    "plain": "e: k*x**2 + m*g*y\n",
    "single-quoted": "e: 'k*x**2 + m*g*y'\n",
    "single-quoted with ''": "e: 'a'' + k*x'\n",
    "double-quoted": 'e: "k*x**2 + m*g*y"\n',
    "flow mapping": "p: {mass: m*g, position: [x + y, l*sin(theta)]}\n",
    "flow, after a comma": "e: [a, b + c]\n",
    "multi-line plain": "e: k*x**2\n   + m*g*y\n   - c\n",
    "multi-line plain, blank line": "e: k*x\n\n  + y\n",
    "multi-line double-quoted": 'e: "k*x\n  + y"\n',
    "literal block": "e: |\n  k*x**2\n    + m*g*y\n",
    "literal block, indentation indicator": "e: |2\n    k*x\n   + y\n",
    "literal block, comment after indicator": "e: |- # the energy\n  k*x\n  + y\n",
    "folded block": "e: >\n  k*x**2\n  + m*g*y\n\n  - c\n",
    "anchor and tag": "e: &a !!str k*x + y\n",
    "crlf line ends": "e: |\r\n  k*x\r\n  + y\r\n",
    "non-ASCII before": "title: Pendel θ\ne: k*x + y\n",
}


@pytest.mark.parametrize("text", LOCATION_CASES.values(), ids=LOCATION_CASES.keys())
def test_every_character_of_a_scalar_is_located_exactly(text: str) -> None:
    source = Source("f.yaml", text)
    for node in scalar_nodes(text):
        if node.value in ("e", "p", "mass", "position", "title"):
            continue
        for offset, char in enumerate(node.value):
            if char.isspace():
                continue
            where = source.location_in(node, offset)
            # the character found at that line and column of the file is the value's character
            line = text.replace("\r\n", "\n").split("\n")[where.line - 1]
            assert line[where.column - 1] == char, (node.value, offset, where)


def test_end_of_a_value_is_just_after_its_last_character() -> None:
    text = "e: 'k*x +'\n"
    (node,) = [n for n in scalar_nodes(text) if n.value != "e"]
    assert node.value == "k*x +"
    where = Source("f.yaml", text).location_in(node, len(node.value))
    assert (where.line, where.column) == line_col(text, text.index("'\n"))


def test_after_an_escape_a_double_quoted_scalar_falls_back_to_its_start() -> None:
    text = 'e: "a\\tb + c"\n'
    (node,) = [n for n in scalar_nodes(text) if n.value != "e"]
    source = Source("f.yaml", text)
    assert (source.location_in(node, 0).line, source.location_in(node, 0).column) == (1, 5)
    fallback = source.location_in(node, node.value.index("c"))
    assert (fallback.line, fallback.column) == (1, 4)  # the opening quote


def test_an_expression_error_points_inside_a_folded_block() -> None:
    text = "coordinates: [x]\nkinetic: >\n  x_dot**2\n  + 3 x\n"
    with pytest.raises(InputError) as caught:
        parse_system(text, "f.yaml")
    (d,) = caught.value.diagnostics
    assert (d.location.line, d.location.column) == line_col(text, text.index("x\n", 40))


def test_a_name_in_a_comma_separated_list_is_located() -> None:
    with pytest.raises(InputError) as caught:
        parse_system("coordinates: x,  y,sin\nkinetic: x_dot**2\n", "f.yaml")
    assert diagnostics(caught.value) == [
        "f.yaml:1:20: error: 'sin' is reserved: it is a function; choose another name"
    ]


# -- sizes -----------------------------------------------------------------------------------------
@pytest.mark.timeout(10)
def test_a_two_megabyte_file_is_refused_before_it_is_parsed(tmp_path: Path) -> None:
    big = tmp_path / "big.yaml"
    big.write_bytes(b"coordinates: [x]\nkinetic: x_dot**2\n" + b"# padding\n" * 200_000)
    assert big.stat().st_size > 2_000_000
    with pytest.raises(InputError) as caught:
        load_system(big)
    assert diagnostics(caught.value) == [
        f"{big}:1:1: error: file is larger than 1024 KiB: a system file needs a few kilobytes"
    ]


@pytest.mark.timeout(10)
def test_a_large_text_is_refused_by_parse_system_too() -> None:
    with pytest.raises(InputError) as caught:
        parse_system("coordinates: [x]\n" + "#" * (MAX_FILE_BYTES + 1), "f.yaml")
    assert diagnostics(caught.value) == [
        "f.yaml:1:1: error: file is larger than 1024 KiB: a system file needs a few kilobytes"
    ]


@pytest.mark.timeout(10)
def test_deep_block_nesting_is_refused() -> None:
    text = "".join("  " * i + f"k{i}:\n" for i in range(200))
    with pytest.raises(InputError) as caught:
        parse_system(text, "f.yaml")
    assert diagnostics(caught.value) == [
        "f.yaml:50:99: error: YAML nesting is deeper than 50 levels"
    ]


@pytest.mark.timeout(10)
def test_a_recursive_alias_is_refused() -> None:
    with pytest.raises(InputError) as caught:
        parse_system("coordinates: &a [x, *a]\n", "f.yaml")
    assert diagnostics(caught.value) == [
        "f.yaml:1:1: error: file has more than 5000 YAML nodes once aliases ('*name') are expanded"
    ]


@pytest.mark.timeout(20)
def test_a_long_chain_of_definitions_is_refused_before_sympy_recurses_too_deep() -> None:
    chain = "".join(f"  d{i}: d{i - 1}*x + 1\n" for i in range(1, 400))
    with pytest.raises(InputError) as caught:
        parse_system(f"coordinates: [x]\nkinetic: x_dot**2\ndefinitions:\n  d0: x\n{chain}", "f")
    assert diagnostics(caught.value) == [
        "f:54:8: error: expression nests deeper than 100 levels once definitions are substituted"
        " (here, 'd49')"
    ]


# -- values that YAML would read as something else ---------------------------------------------
def test_yaml_numbers_and_booleans_are_read_as_text_where_expressions_are_expected() -> None:
    system = parse_system(
        "name: 1e3\ntitle: on\ncoordinates: [x]\nparameters: {m: 1e3, k: 0.5}\n"
        "particles:\n  p: {mass: 1e3, position: [x]}\npotential: 0.1*k*x**2\n"
        "initial: {x: 1e-3, x_dot: .5}\n",
        "f.yaml",
    )
    assert system.name == "1e3"
    assert system.title == "on"
    assert system.particles[0].mass == sp.Integer(1000)
    assert system.parameter_values() == {"m": 1000.0, "k": 0.5}
    k, x = sp.Symbol("k", positive=True), sp.Symbol("x", real=True)
    assert system.potential == k * x**2 / 10  # 0.1 is exactly 1/10
    assert dict(system.initial) == {"x": 0.001, "x_dot": 0.5}


def test_a_parameter_value_may_use_the_values_given_before_it() -> None:
    system = parse_system(
        "coordinates: [x]\nparameters: {g: 9.81, l: 2, w: 'sqrt(g/l)'}\nkinetic: x_dot**2\n", "f"
    )
    assert system.parameter_values()["w"] == pytest.approx((9.81 / 2) ** 0.5, rel=1e-15)


# -- fuzzing ---------------------------------------------------------------------------------------
TOKENS = [
    ":", ": ", "-", "- ", "[", "]", "{", "}", ",", "'", '"', "#", "&a ", "*a", "!!python/object ",
    "!!str ", "|", ">", "\n", "\n  ", "\t", "? ", "<<: ", "---\n", "%YAML 1.1\n", "~", "null",
    "on", "1e3", "1e999", "0x1F", "99999999999999999999999999999999999999999999", "**", "^",
    "**99999", "/0", "/(x-x)", "(", ")", "((((((((((", "diff(", "diff(x, t)", ", t, 2)", "x_dot",
    "x_ddot", "lambda", "lambda_1", "sin", "sin(", "pi", "E", "t", "__import__", ".real", "θ", "²",
    "\x00", "\x1b", "\x85", "\u2028", "\ufeff", "é", "\\", "$", "=", "==", "and", "not ", "@",
]  # fmt: skip


def mutate(text: str, rng: random.Random) -> str:
    """``text`` with 1 to 6 random edits: characters or tokens deleted, inserted or repeated."""
    for _ in range(rng.randint(1, 6)):
        i = rng.randrange(len(text) + 1)
        j = min(len(text), i + rng.randint(1, 12))
        kind = rng.randrange(7)
        if kind == 0:
            text = text[:i] + text[j:]  # delete a span
        elif kind == 1:
            text = text[:i] + rng.choice(TOKENS) + text[i:]  # insert a token
        elif kind == 2:
            text = text[:i] + text[i:j] * rng.randint(2, 4) + text[j:]  # repeat a span
        elif kind == 3:
            text = text[:i] + chr(rng.randrange(32, 127)) + text[i:]  # insert a character
        elif kind == 4 and text:
            lines = text.split("\n")
            k = rng.randrange(len(lines))
            lines.insert(rng.randrange(len(lines) + 1), lines[k])  # duplicate a line
            text = "\n".join(lines)
        elif kind == 5 and text:
            lines = text.split("\n")
            del lines[rng.randrange(len(lines))]  # delete a line
            text = "\n".join(lines)
        else:
            text = text[:i] + text[i:j][::-1] + text[j:]  # reverse a span
    return text


SEEDS = [p.read_text(encoding="utf-8") for p in SYSTEMS] or ["coordinates: [x]\nkinetic: x_dot\n"]
FUZZ_CASES = 300


@pytest.mark.timeout(20)
@pytest.mark.parametrize("case", range(FUZZ_CASES))
def test_a_mangled_file_gives_a_system_or_an_input_error(case: int) -> None:
    rng = random.Random(f"lagrange-fuzz-{case}")
    text = mutate(rng.choice(SEEDS), rng)
    try:
        result = parse_system(text, "fuzz.yaml")
    except InputError as error:
        assert error.diagnostics
        for d in error.diagnostics:
            assert d.location.file == "fuzz.yaml"
            assert d.message and "\n" not in d.message
            assert d.location.line >= 1 and d.location.column >= 1
    else:
        assert isinstance(result, System)


# -- nothing is evaluated --------------------------------------------------------------------------
def _refuse_strings(original: Callable[..., Any], name: str) -> Callable[..., Any]:
    def guarded(*args: Any, **kwargs: Any) -> Any:
        if any(isinstance(a, str) for a in (*args, *kwargs.values())):
            raise AssertionError(f"{name} called on a string: {args!r:.200}")
        return original(*args, **kwargs)

    return guarded


def valid_test_files() -> list[Path]:
    data = ROOT / "tests" / "data"
    return sorted(p for p in data.rglob("*.yaml") if "invalid" not in p.parts)


def _load_all(files: list[Path]) -> int:
    loaded = 0
    for path in files:
        try:
            load_system(path)
            loaded += 1
        except InputError:
            pass  # some test data are meant to fail later checks; loading must still not eval
    return loaded


def test_loading_never_evaluates_file_text(monkeypatch: pytest.MonkeyPatch) -> None:
    import sympy.parsing.sympy_parser

    files = [*SYSTEMS, *valid_test_files()]
    assert len(SYSTEMS) >= 12
    # a first pass imports whatever loading imports lazily (sympy.physics.units calls
    # sympify('yotta') when it is first imported: constant text, not the file's)
    assert _load_all(files) >= len(SYSTEMS)

    targets = {
        id(sys.modules["sympy.core.sympify"].sympify): "sympify",
        id(sympy.parsing.sympy_parser.parse_expr): "parse_expr",
        id(builtins.eval): "eval",
        id(builtins.exec): "exec",
    }
    # patch every module-level reference (SymPy binds sympify by name in many modules)
    for module in list(sys.modules.values()):
        for attr, value in list(getattr(module, "__dict__", {}).items()):
            if id(value) in targets and callable(value):
                monkeypatch.setattr(module, attr, _refuse_strings(value, targets[id(value)]))
    monkeypatch.setattr(
        type(sp.S), "__call__", _refuse_strings(type(sp.S).__call__, "S()"), raising=True
    )
    assert _load_all(files) >= len(SYSTEMS)
    # and the guard itself works
    with pytest.raises(AssertionError, match="sympify called on a string"):
        sympy.sympify("1 + 1")
