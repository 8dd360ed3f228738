"""Generated code: the first-order ODE right-hand side of a derivation in five languages.

The state is y = (q_1 … q_n, q̇_1 … q̇_n) and ``rhs(t, y, params)`` returns dy/dt = (q̇, q̈).
One language-neutral :class:`Program` is built from a :class:`~lagrange_cli.mechanics.Derivation`:

- explicit form, when the derivation has accelerations: q̈_i = a_i(q, q̇, t);
- solve form otherwise (a large system): K z = r is assembled and solved numerically at each
  call, with K = M and r = F, or for constrained systems the augmented
  K = [[M, −Aᵀ], [A, 0]], r = [F; −b], z = [q̈; λ].

Common subexpressions are eliminated once (``sympy.cse``) over everything the program computes.
Every user name becomes an identifier of the target language, renamed (``k`` → ``k_``) only
where it would clash with a keyword, a library function or a name of our own. The emitters
print with SymPy's printers (``pycode``, ``ccode``, ``octave_code``, ``julia_code``, ``jscode``).
"""

from __future__ import annotations

import builtins
import keyword
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from .errors import InputError, Location

if TYPE_CHECKING:
    import sympy as sp

    from .mechanics import Derivation
    from .model import System

LANGUAGES = ("python", "c", "octave", "julia", "js")
EXTENSIONS = {"python": ".py", "c": ".c", "octave": ".m", "julia": ".jl", "js": ".js"}

_OURS = {"t", "y", "params", "dydt", "rhs", "default_parameters", "initial_state"}
_OURS |= {"lg_K", "lg_r", "lg_z", "lg_solve", "lg_n", "lg_i", "lg_j", "lg_k", "lg_p"}
_MATH_FUNCTIONS = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log",
    "sqrt", "abs", "sign", "pow", "fabs", "floor", "ceil", "fmod", "log10", "hypot", "copysign",
    "j0", "j1", "jn", "y0", "y1", "yn", "gamma", "lgamma", "tgamma", "erf", "erfc", "cbrt",
    "round", "trunc", "exp2", "log2", "expm1", "log1p", "asinh", "acosh", "atanh", "fmin", "fmax",
    "signbit", "isnan", "isinf", "nan", "remainder", "div", "labs", "free", "malloc",
}  # fmt: skip
_RESERVED: dict[str, set[str]] = {
    "python": set(keyword.kwlist) | set(keyword.softkwlist) | set(dir(builtins))
    | {"math", "numpy", "np"},
    "c": {
        "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else",
        "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register",
        "restrict", "return", "short", "signed", "sizeof", "static", "struct", "switch",
        "typedef", "union", "unsigned", "void", "volatile", "while", "M_PI", "M_E", "NAN",
        "INFINITY", "bool", "true", "false", "main", "errno", "stdin", "stdout", "stderr",
        "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "EDOM", "ERANGE", "EILSEQ", "FP_NAN",
        "FP_INFINITE", "FP_ZERO", "FP_NORMAL", "FP_SUBNORMAL", "isfinite", "isnormal",
        "fpclassify", "M_LN2", "M_LN10", "M_SQRT2", "M_PI_2", "M_PI_4", "M_1_PI", "M_2_PI",
        "M_LOG2E", "M_LOG10E", "M_2_SQRTPI", "M_SQRT1_2", "complex",
    },
    "js": {
        "break", "case", "catch", "class", "const", "continue", "debugger", "default", "delete",
        "do", "else", "export", "extends", "finally", "for", "function", "if", "import", "in",
        "instanceof", "new", "return", "super", "switch", "this", "throw", "try", "typeof",
        "var", "void", "while", "with", "yield", "let", "static", "enum", "await",
        "implements", "package", "protected", "interface", "private", "public", "null", "true",
        "false", "Math", "Infinity", "NaN", "undefined", "module", "arguments", "eval",
        "exports", "require", "window", "Array", "Object", "Number", "globalThis",
    },
    "octave": {
        "break", "case", "catch", "continue", "do", "else", "elseif", "end", "end_try_catch",
        "end_unwind_protect", "endfor", "endfunction", "endif", "endparfor", "endswitch",
        "endwhile", "for", "function", "global", "if", "otherwise", "parfor", "persistent",
        "return", "switch", "try", "until", "unwind_protect", "unwind_protect_cleanup",
        "while", "classdef", "methods", "properties", "events", "enumeration", "pi", "e", "i",
        "j", "I", "J", "Inf", "inf", "NaN", "nan", "eps", "zeros", "ones", "struct", "nargin",
        "nargout", "isfield", "numel", "ans", "true", "false", "endclassdef", "endmethods",
        "NA", "realmax", "realmin", "exp",
    },
    "julia": {
        "baremodule", "begin", "break", "catch", "const", "continue", "do", "else", "elseif",
        "end", "export", "false", "finally", "for", "function", "global", "if", "import",
        "let", "local", "macro", "module", "quote", "return", "struct", "true", "try", "using",
        "while", "abstract", "mutable", "primitive", "type", "where", "in", "isa", "pi", "e",
        "im", "Inf", "NaN", "zeros", "Float64", "Vector", "Matrix", "NamedTuple", "nothing",
        "missing", "length", "outer",
    },
}  # fmt: skip
for _lang in _RESERVED:
    _RESERVED[_lang] |= _OURS | _MATH_FUNCTIONS


@dataclass(frozen=True)
class Program:
    """A language-neutral right-hand side: inputs, CSE temporaries and outputs.

    Symbols are already renamed to identifiers of the target language. ``mode`` is
    ``"explicit"`` (``accelerations``) or ``"solve"`` (``matrix`` · z = ``vector``; the first n
    entries of z are the accelerations).
    """

    language: str
    name: str
    title: str
    coordinates: tuple[str, ...]
    state_names: tuple[str, ...]
    parameter_names: tuple[str, ...]
    parameter_values: tuple[float | None, ...]
    parameter_docs: tuple[str, ...]
    initial: tuple[float | None, ...]
    time: sp.Symbol
    state: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...]
    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    mode: str
    accelerations: tuple[sp.Expr, ...] = ()
    matrix: tuple[tuple[sp.Expr, ...], ...] = ()
    vector: tuple[sp.Expr, ...] = ()

    @property
    def n(self) -> int:
        return len(self.coordinates)

    def identifier(self, symbol: sp.Symbol) -> str:
        return str(symbol.name)


def identifier_map(names: Sequence[str], language: str) -> dict[str, str]:
    """Each user name → an identifier of ``language`` that clashes with nothing we emit."""
    reserved = _RESERVED[language]
    taken: set[str] = set()
    out: dict[str, str] = {}
    for name in names:
        ident = name
        while ident in reserved or ident in taken or re.fullmatch(r"cse\d+", ident):
            ident += "_"
        taken.add(ident)
        out[name] = ident
    return out


def _rewrite(expr: sp.Expr) -> sp.Expr:
    """Rewrite functions some targets lack (sec, csc, cot) in terms of cos, sin, tan."""
    import sympy as sp

    return (
        expr.replace(sp.sec, lambda a: 1 / sp.cos(a))
        .replace(sp.csc, lambda a: 1 / sp.sin(a))
        .replace(sp.cot, lambda a: 1 / sp.tan(a))
    )


def _renaming(system: System, language: str) -> dict[sp.Basic, sp.Basic]:
    """Time → ``t``; each coordinate, velocity and parameter → its identifier in ``language``."""
    import sympy as sp

    s = system.state
    symbols = (*s.q, *s.qd, *(p.symbol for p in system.parameters))
    names = identifier_map([sym.name for sym in symbols], language)
    rename: dict[sp.Basic, sp.Basic] = {s.time: sp.Symbol("t", real=True)}
    for sym in symbols:
        rename[sym] = sp.Symbol(names[sym.name], **sym.assumptions0)
    return rename


def build_program(derivation: Derivation, language: str = "python", name: str = "") -> Program:
    """Turn ``derivation`` into a :class:`Program` for ``language`` (CSE applied once)."""
    import sympy as sp

    if language not in LANGUAGES:
        raise ValueError(f"unknown language {language!r}")
    system = derivation.system
    s = system.state
    n = s.n
    user_state = (*s.q, *s.qd)
    user_params = tuple(p.symbol for p in system.parameters)
    rename = _renaming(system, language)
    time = rename[s.time]

    def prepare(e: sp.Expr) -> sp.Expr:
        return _rewrite(sp.sympify(e).xreplace(rename))

    if derivation.accelerations is not None:
        mode = "explicit"
        outputs = [prepare(derivation.accelerations[q]) for q in s.q]
    elif derivation.solve_status == "singular":
        where = Location(system.source.name if system.source is not None else "<string>")
        spans = [n.split("; ", 1)[1] for n in derivation.notes if "; its null space" in n]
        raise InputError(
            where,
            "the mass matrix is singular: the accelerations are not determined by the"
            " equations, so there is no right-hand side to integrate"
            + (f" ({spans[0]})" if spans else ""),
        )
    else:
        mode = "solve"
        M = derivation.mass_matrix
        F = derivation.forcing
        A = derivation.constraint_jacobian
        b = derivation.constraint_bias
        m = len(derivation.multipliers)
        size = n + m
        K = sp.zeros(size, size)
        K[:n, :n] = M
        r = sp.zeros(size, 1)
        r[:n, 0] = F
        if m:
            K[:n, n:] = -A.T
            K[n:, :n] = A
            r[n:, 0] = -b
        outputs = [prepare(e) for e in K] + [prepare(e) for e in r]
    temporaries, reduced = _cse(outputs)
    program_name = name or _identifier(system.name)
    initial = dict(system.initial)
    common = {
        "language": language,
        "name": program_name,
        "title": system.title or system.name,
        "coordinates": tuple(q.name for q in s.q),
        "state_names": tuple(sym.name for sym in user_state),
        "parameter_names": tuple(p.name for p in system.parameters),
        "parameter_values": tuple(p.value for p in system.parameters),
        "parameter_docs": tuple(p.description for p in system.parameters),
        "initial": tuple(
            initial.get(sym.name, 0.0 if i >= n else None) for i, sym in enumerate(user_state)
        ),
        "time": time,
        "state": tuple(rename[sym] for sym in user_state),
        "params": tuple(rename[sym] for sym in user_params),
        "temporaries": tuple(temporaries),
        "mode": mode,
    }
    if mode == "explicit":
        return Program(**common, accelerations=tuple(reduced))
    size = n + len(derivation.multipliers)
    matrix = tuple(tuple(reduced[i * size + k] for k in range(size)) for i in range(size))
    vector = tuple(reduced[size * size :])
    return Program(**common, matrix=matrix, vector=vector)


def _identifier(name: str) -> str:
    ident = re.sub(r"\W", "_", name)
    if not ident or not (ident[0].isalpha()):
        ident = "system_" + ident
    return ident


def _number(value: float | None, nan: str) -> str:
    if value is None or not math.isfinite(value):
        return nan
    return repr(float(value))


def _header_lines(p: Program, comment: str) -> list[str]:
    """The header comment (each line starting with ``comment``): the state order, parameters."""
    lines = [
        f"{_one_line(p.title)}: first-order ODE right-hand side, generated by lagrange-cli.",
        "",
        "rhs(t, y, params) returns dy/dt for the state",
    ]
    for i, name in enumerate(p.state_names):
        lines.append(f"  y[{i}] = {name}")
    lines.append("parameters:")
    for name, value, doc in zip(
        p.parameter_names, p.parameter_values, p.parameter_docs, strict=True
    ):
        shown = "no value in the file" if value is None else repr(value)
        lines.append(f"  {name} = {shown}" + (f"  ({_one_line(doc)})" if doc else ""))
    if p.mode == "solve":
        lines.append("The accelerations are found by solving the mass-matrix system at each call.")
    if comment == " *":  # inside a C block comment
        lines = [line.replace("*/", "* /") for line in lines]
    return [(comment + " " + line).rstrip() for line in lines]


def _one_line(text: str) -> str:
    """User text (a title, a description) made safe for a one-line comment."""
    return " ".join(text.split())


# -- Python ------------------------------------------------------------------------------------
def emit_python(p: Program, *, baked: dict[str, float] | None = None) -> str:
    """Python source: ``rhs``, ``default_parameters`` and ``initial_state`` (``math`` only).

    With ``baked`` (parameter values by user name) the function is ``rhs(t, y)`` with the
    values written in, for :mod:`lagrange_cli.numeric`.
    """
    from sympy.printing.pycode import pycode

    def pr(e: sp.Expr) -> str:
        return str(pycode(e, fully_qualified_modules=True))

    doc = "\n".join(line[2:] for line in _header_lines(p, "#"))
    doc = doc.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    out = ['"""' + doc + '\n"""', ""]
    out += ["import math", ""]
    if p.mode == "solve":
        out += ["import numpy", ""]
    out.append("")
    signature = "rhs(t, y)" if baked is not None else "rhs(t, y, params)"
    out.append(f"def {signature}:")
    out.append('    """dy/dt at time t for state y."""')
    unpack = ", ".join(p.identifier(s) for s in p.state)
    out.append(f"    {unpack}{',' if len(p.state) == 1 else ''} = y")
    for sym, name in zip(p.params, p.parameter_names, strict=True):
        if baked is not None:
            out.append(f"    {p.identifier(sym)} = {_number(baked.get(name), 'math.nan')}")
        else:
            out.append(f"    {p.identifier(sym)} = params[{name!r}]")
    for sym, e in p.temporaries:
        out.append(f"    {sym} = {pr(e)}")
    velocities = [p.identifier(s) for s in p.state[p.n :]]
    if p.mode == "explicit":
        items = velocities + [pr(e) for e in p.accelerations]
        out.append("    return [")
        out += [f"        {item}," for item in items]
        out.append("    ]")
    else:
        out.append("    lg_K = numpy.array([")
        for row in p.matrix:
            out.append("        [" + ", ".join(pr(e) for e in row) + "],")
        out.append("    ])")
        out.append("    lg_r = numpy.array([" + ", ".join(pr(e) for e in p.vector) + "])")
        out.append(f"    lg_z = numpy.linalg.solve(lg_K, lg_r)[:{p.n}]")
        out.append("    return [" + ", ".join(velocities) + ", *lg_z.tolist()]")
    out += ["", ""]
    out.append("def default_parameters():")
    out.append('    """The parameter values of the system file (nan where it gives none)."""')
    out.append("    return {")
    for name, value in zip(p.parameter_names, p.parameter_values, strict=True):
        out.append(f"        {name!r}: {_number(value, 'math.nan')},")
    out.append("    }")
    out += ["", ""]
    out.append("def initial_state():")
    out.append('    """The initial state y of the system file (nan where it gives none)."""')
    out.append("    return [" + ", ".join(_number(v, "math.nan") for v in p.initial) + "]")
    return "\n".join(out) + "\n"


# -- C -----------------------------------------------------------------------------------------
_C_SOLVE = """\
/* Solve the n-by-n system K z = r in place (Gaussian elimination, partial pivoting); z in r. */
static int lg_solve(int lg_n, double *lg_K, double *lg_r)
{
    for (int lg_k = 0; lg_k < lg_n; lg_k++) {
        int lg_p = lg_k;
        for (int lg_i = lg_k + 1; lg_i < lg_n; lg_i++)
            if (fabs(lg_K[lg_i * lg_n + lg_k]) > fabs(lg_K[lg_p * lg_n + lg_k]))
                lg_p = lg_i;
        if (lg_K[lg_p * lg_n + lg_k] == 0.0)
            return -1;
        if (lg_p != lg_k) {
            for (int lg_j = 0; lg_j < lg_n; lg_j++) {
                double lg_s = lg_K[lg_k * lg_n + lg_j];
                lg_K[lg_k * lg_n + lg_j] = lg_K[lg_p * lg_n + lg_j];
                lg_K[lg_p * lg_n + lg_j] = lg_s;
            }
            double lg_s = lg_r[lg_k];
            lg_r[lg_k] = lg_r[lg_p];
            lg_r[lg_p] = lg_s;
        }
        for (int lg_i = lg_k + 1; lg_i < lg_n; lg_i++) {
            double lg_f = lg_K[lg_i * lg_n + lg_k] / lg_K[lg_k * lg_n + lg_k];
            for (int lg_j = lg_k; lg_j < lg_n; lg_j++)
                lg_K[lg_i * lg_n + lg_j] -= lg_f * lg_K[lg_k * lg_n + lg_j];
            lg_r[lg_i] -= lg_f * lg_r[lg_k];
        }
    }
    for (int lg_i = lg_n - 1; lg_i >= 0; lg_i--) {
        double lg_s = lg_r[lg_i];
        for (int lg_j = lg_i + 1; lg_j < lg_n; lg_j++)
            lg_s -= lg_K[lg_i * lg_n + lg_j] * lg_r[lg_j];
        lg_r[lg_i] = lg_s / lg_K[lg_i * lg_n + lg_i];
    }
    return 0;
}
"""


def emit_c(p: Program) -> str:
    """C99 source: ``NAME_rhs``, ``NAME_default_parameters``, ``NAME_initial_state``."""
    from sympy.printing.c import ccode

    def pr(e: sp.Expr) -> str:
        return str(ccode(e, standard="c99"))

    out = ["/*"]
    out += _header_lines(p, " *")
    out += [
        " *",
        f" * int {p.name}_rhs(double t, const double *y, const double *params, double *dydt);",
        f" * params[i] in the order above ({p.name.upper()}_N_PARAMS of them); returns 0, or -1",
        " * where the mass matrix is singular.",
        " */",
        "#include <math.h>",
        "",
        "#ifndef M_PI",
        "#define M_PI 3.14159265358979323846",
        "#endif",
        "#ifndef M_E",
        "#define M_E 2.71828182845904523536",
        "#endif",
        "",
        f"#define {p.name.upper()}_N_STATE {len(p.state)}",
        f"#define {p.name.upper()}_N_PARAMS {max(len(p.params), 1)}",
        "",
    ]
    if p.mode == "solve":
        out.append(_C_SOLVE)
    out.append(f"int {p.name}_rhs(double t, const double *y, const double *params, double *dydt)")
    out.append("{")
    out.append("    (void)t;")
    out.append("    (void)params;")
    for i, sym in enumerate(p.state):
        out.append(f"    const double {p.identifier(sym)} = y[{i}];")
    for i, sym in enumerate(p.params):
        out.append(f"    const double {p.identifier(sym)} = params[{i}];")
    used = _used_names(p)
    for sym in (*p.state, *p.params):
        if p.identifier(sym) not in used:
            out.append(f"    (void){p.identifier(sym)};")
    for sym, e in p.temporaries:
        out.append(f"    const double {sym} = {pr(e)};")
    n = p.n
    for i in range(n):
        out.append(f"    dydt[{i}] = {p.identifier(p.state[n + i])};")
    if p.mode == "explicit":
        for i, e in enumerate(p.accelerations):
            out.append(f"    dydt[{n + i}] = {pr(e)};")
    else:
        size = len(p.vector)
        out.append(f"    double lg_K[{size * size}];")
        out.append(f"    double lg_r[{size}];")
        for i, row in enumerate(p.matrix):
            for k, e in enumerate(row):
                out.append(f"    lg_K[{i * size + k}] = {pr(e)};")
        for i, e in enumerate(p.vector):
            out.append(f"    lg_r[{i}] = {pr(e)};")
        out.append(f"    if (lg_solve({size}, lg_K, lg_r) != 0)")
        out.append("        return -1;")
        for i in range(n):
            out.append(f"    dydt[{n + i}] = lg_r[{i}];")
    out.append("    return 0;")
    out.append("}")
    out.append("")
    out.append("/* The parameter values of the system file (NAN where it gives none). */")
    out.append(f"void {p.name}_default_parameters(double *params)")
    out.append("{")
    if not p.params:
        out.append("    (void)params;")
    for i, value in enumerate(p.parameter_values):
        out.append(f"    params[{i}] = {_number(value, 'NAN')};")
    out.append("}")
    out.append("")
    out.append("/* The initial state y of the system file (NAN where it gives none). */")
    out.append(f"void {p.name}_initial_state(double *y)")
    out.append("{")
    for i, value in enumerate(p.initial):
        out.append(f"    y[{i}] = {_number(value, 'NAN')};")
    out.append("}")
    return "\n".join(out) + "\n"


def _used_names(p: Program) -> set[str]:
    exprs: list[sp.Expr] = [e for _, e in p.temporaries]
    exprs += list(p.accelerations) + list(p.vector) + [e for row in p.matrix for e in row]
    used = {str(s.name) for e in exprs for s in e.free_symbols}
    used |= {p.identifier(s) for s in p.state[p.n :]}
    return used


# -- JavaScript --------------------------------------------------------------------------------
_JS_SOLVE = """\
// Solve K z = r (K an array of rows) by Gaussian elimination with partial pivoting.
function lg_solve(lg_K, lg_r) {
  const lg_n = lg_r.length;
  for (let lg_k = 0; lg_k < lg_n; lg_k++) {
    let lg_p = lg_k;
    for (let lg_i = lg_k + 1; lg_i < lg_n; lg_i++) {
      if (Math.abs(lg_K[lg_i][lg_k]) > Math.abs(lg_K[lg_p][lg_k])) lg_p = lg_i;
    }
    if (lg_K[lg_p][lg_k] === 0) throw new Error("singular mass matrix");
    [lg_K[lg_k], lg_K[lg_p]] = [lg_K[lg_p], lg_K[lg_k]];
    [lg_r[lg_k], lg_r[lg_p]] = [lg_r[lg_p], lg_r[lg_k]];
    for (let lg_i = lg_k + 1; lg_i < lg_n; lg_i++) {
      const lg_f = lg_K[lg_i][lg_k] / lg_K[lg_k][lg_k];
      for (let lg_j = lg_k; lg_j < lg_n; lg_j++) lg_K[lg_i][lg_j] -= lg_f * lg_K[lg_k][lg_j];
      lg_r[lg_i] -= lg_f * lg_r[lg_k];
    }
  }
  for (let lg_i = lg_n - 1; lg_i >= 0; lg_i--) {
    let lg_s = lg_r[lg_i];
    for (let lg_j = lg_i + 1; lg_j < lg_n; lg_j++) lg_s -= lg_K[lg_i][lg_j] * lg_r[lg_j];
    lg_r[lg_i] = lg_s / lg_K[lg_i][lg_i];
  }
  return lg_r;
}
"""


def emit_js(p: Program, *, module_footer: bool = True) -> str:
    """JavaScript (ES2015+): ``rhs``, ``defaultParameters``, ``initialState``."""
    from sympy.printing.jscode import jscode

    def pr(e: sp.Expr) -> str:
        return str(jscode(e))

    out = _header_lines(p, "//")
    out.append("")
    if p.mode == "solve":
        out.append(_JS_SOLVE)
    out.append("function rhs(t, y, params) {")
    for i, sym in enumerate(p.state):
        out.append(f"  const {p.identifier(sym)} = y[{i}];")
    for sym, name in zip(p.params, p.parameter_names, strict=True):
        out.append(f"  const {p.identifier(sym)} = params[{_js_string(name)}];")
    for sym, e in p.temporaries:
        out.append(f"  const {sym} = {pr(e)};")
    velocities = [p.identifier(s) for s in p.state[p.n :]]
    if p.mode == "explicit":
        out.append("  return [")
        out += [f"    {item}," for item in velocities + [pr(e) for e in p.accelerations]]
        out.append("  ];")
    else:
        out.append("  const lg_K = [")
        for row in p.matrix:
            out.append("    [" + ", ".join(pr(e) for e in row) + "],")
        out.append("  ];")
        out.append("  const lg_r = [" + ", ".join(pr(e) for e in p.vector) + "];")
        out.append("  const lg_z = lg_solve(lg_K, lg_r);")
        out.append(f"  return [{', '.join(velocities)}, ...lg_z.slice(0, {p.n})];")
    out.append("}")
    out.append("")
    out.append("// The parameter values of the system file (NaN where it gives none).")
    out.append("function defaultParameters() {")
    out.append("  return {")
    for name, value in zip(p.parameter_names, p.parameter_values, strict=True):
        out.append(f"    {_js_string(name)}: {_number(value, 'NaN')},")
    out.append("  };")
    out.append("}")
    out.append("")
    out.append("// The initial state y of the system file (NaN where it gives none).")
    out.append("function initialState() {")
    out.append("  return [" + ", ".join(_number(v, "NaN") for v in p.initial) + "];")
    out.append("}")
    if module_footer:
        out.append("")
        out.append('if (typeof module !== "undefined" && module.exports) {')
        out.append("  module.exports = { rhs, defaultParameters, initialState };")
        out.append("}")
    return "\n".join(out) + "\n"


def emit_js_function(system: System, name: str, exprs: Sequence[sp.Expr]) -> str:
    """A JavaScript ``function name(t, y, params)`` returning the array of ``exprs`` (with CSE)."""
    import sympy as sp
    from sympy.printing.jscode import jscode

    rename = _renaming(system, "js")
    s = system.state
    prepared = [_rewrite(sp.sympify(e).xreplace(rename)) for e in exprs]
    temporaries, reduced = _cse(prepared)
    out = [f"function {name}(t, y, params) {{"]
    for i, sym in enumerate((*s.q, *s.qd)):
        out.append(f"  const {rename[sym]} = y[{i}];")
    for p in system.parameters:
        out.append(f"  const {rename[p.symbol]} = params[{_js_string(p.name)}];")
    for sym, e in temporaries:
        out.append(f"  const {sym} = {jscode(e)};")
    out.append("  return [" + ", ".join(str(jscode(e)) for e in reduced) + "];")
    out.append("}")
    return "\n".join(out) + "\n"


def _js_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


# -- Octave / MATLAB ---------------------------------------------------------------------------
def emit_octave(p: Program) -> str:
    """An Octave/MATLAB function file ``NAME.m`` for ``ode45``.

    ``dydt = NAME(t, y, params)``; ``[params, y0] = NAME()`` returns the defaults.
    """
    from sympy.printing.octave import octave_code

    def pr(e: sp.Expr) -> str:
        return str(octave_code(e))

    out = [f"function [dydt, y0] = {p.name}(t, y, params)"]
    out += _header_lines(p, "%")
    out += [
        "%",
        f"% [params, y0] = {p.name}() returns the file's parameters (a struct) and initial",
        f"% state; then [tt, yy] = ode45(@(t, y) {p.name}(t, y, params), [0 10], y0);",
        "% Octave indexes from 1: y(1) is the first entry listed above.",
    ]
    out.append("  if nargin == 0")
    out.append("    dydt = struct();")
    for name, value in zip(p.parameter_names, p.parameter_values, strict=True):
        out.append(f"    dydt.{_octave_field(name)} = {_number(value, 'NaN')};")
    out.append("    y0 = [" + "; ".join(_number(v, "NaN") for v in p.initial) + "];")
    out.append("    return;")
    out.append("  end")
    out.append("  if nargin < 3")
    out.append(f"    params = {p.name}();")
    out.append("  end")
    for i, sym in enumerate(p.state):
        out.append(f"  {p.identifier(sym)} = y({i + 1});")
    for sym, name in zip(p.params, p.parameter_names, strict=True):
        out.append(f"  {p.identifier(sym)} = params.{_octave_field(name)};")
    for sym, e in p.temporaries:
        out.append(f"  {sym} = {pr(e)};")
    velocities = [p.identifier(s) for s in p.state[p.n :]]
    size = len(p.state)
    out.append(f"  dydt = zeros({size}, 1);")
    for i, v in enumerate(velocities):
        out.append(f"  dydt({i + 1}) = {v};")
    if p.mode == "explicit":
        for i, e in enumerate(p.accelerations):
            out.append(f"  dydt({p.n + i + 1}) = {pr(e)};")
    else:
        k = len(p.vector)
        out.append(f"  lg_K = zeros({k}, {k});")
        for i, row in enumerate(p.matrix):
            for j, e in enumerate(row):
                if e != 0:
                    out.append(f"  lg_K({i + 1}, {j + 1}) = {pr(e)};")
        out.append(f"  lg_r = zeros({k}, 1);")
        for i, e in enumerate(p.vector):
            out.append(f"  lg_r({i + 1}) = {pr(e)};")
        out.append("  lg_z = lg_K \\ lg_r;")
        out.append(f"  dydt({p.n + 1}:{2 * p.n}) = lg_z(1:{p.n});")
    out.append("  y0 = [];")
    out.append("end")
    return "\n".join(out) + "\n"


def _octave_field(name: str) -> str:
    return f'("{name}")' if name in _RESERVED["octave"] else name


# -- Julia -------------------------------------------------------------------------------------
def emit_julia(p: Program) -> str:
    """Julia: ``rhs(t, y, params)`` (a NamedTuple), ``default_parameters``, ``initial_state``."""
    from sympy.printing.julia import julia_code

    def pr(e: sp.Expr) -> str:
        return str(julia_code(e))

    out = _header_lines(p, "#")
    out += ["# Julia indexes from 1: y[1] is the first entry listed above.", ""]
    out += ["using Base.MathConstants: e", ""]
    out.append("function rhs(t, y, params)")
    for i, sym in enumerate(p.state):
        out.append(f"    {p.identifier(sym)} = y[{i + 1}]")
    for sym, name in zip(p.params, p.parameter_names, strict=True):
        out.append(f"    {p.identifier(sym)} = params.{_julia_field(name)}")
    for sym, e in p.temporaries:
        out.append(f"    {sym} = {pr(e)}")
    velocities = [p.identifier(s) for s in p.state[p.n :]]
    if p.mode == "explicit":
        out.append("    return [")
        out += [f"        {item}," for item in velocities + [pr(e) for e in p.accelerations]]
        out.append("    ]")
    else:
        out.append("    lg_K = [")
        for row in p.matrix:
            out.append("        " + " ".join(f"({pr(e)})" for e in row))
        out.append("    ]")
        out.append("    lg_r = [" + ", ".join(pr(e) for e in p.vector) + "]")
        out.append("    lg_z = lg_K \\ lg_r")
        out.append(f"    return [{', '.join(velocities)}; lg_z[1:{p.n}]]")
    out.append("end")
    out.append("")
    out.append("# The parameter values of the system file (NaN where it gives none).")
    fields = ", ".join(
        f"{_julia_field(name)} = {_number(v, 'NaN')}"
        for name, v in zip(p.parameter_names, p.parameter_values, strict=True)
    )
    out.append(f"default_parameters() = ({fields}{',' if len(p.parameter_names) == 1 else ''})")
    out.append("")
    out.append("# The initial state y of the system file (NaN where it gives none).")
    out.append("initial_state() = [" + ", ".join(_number(v, "NaN") for v in p.initial) + "]")
    return "\n".join(out) + "\n"


def _julia_field(name: str) -> str:
    return f'var"{name}"' if name in _RESERVED["julia"] else name


EMITTERS: dict[str, Callable[[Program], str]] = {
    "python": emit_python,
    "c": emit_c,
    "octave": emit_octave,
    "julia": emit_julia,
    "js": emit_js,
}


def generate(derivation: Derivation, language: str, name: str = "") -> str:
    """The source text of ``derivation``'s right-hand side in ``language``."""
    return EMITTERS[language](build_program(derivation, language, name))


def _cse(exprs: Sequence[Any]) -> tuple[list[tuple[Any, Any]], list[Any]]:
    """Common subexpressions of ``exprs`` (none past the size budget ``limits.MAX_CSE``)."""
    import sympy as sp

    from . import limits

    if not limits.cse_allowed(exprs):
        return [], list(exprs)
    temporaries, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols("cse", real=True))
    return list(temporaries), list(reduced)
