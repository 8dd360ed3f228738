"""Run the benchmark suite and print the tables (``python -m bench`` or ``python bench/run.py``).

For each family and size: our pipeline (:mod:`bench.worker`) and the ``LagrangesMethod``
reference (:mod:`bench.reference`), each in a fresh child process (cold caches), repeated and
reduced to the median. Times are CPU seconds of the child (the machine may be shared: CPU time is
what a quiet machine's wall clock would show); a phase that does not end within the timeout (wall
clock) is reported as ``> T s``. Sizes are ``sympy.count_ops`` of what each pipeline produced:
M and F, and the explicit accelerations.
"""

from __future__ import annotations

import argparse
import json
import queue
import statistics
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent

SIZES = {"chain": [1, 2, 3, 4, 6, 10, 20], "cart": [1, 2, 3, 6], "springs": [2, 5, 10, 20]}
QUICK = {"chain": [2, 3, 6, 20], "cart": [1], "springs": [5]}
OUR_PHASES = ["parse", "form", "tidy", "equations", "solve", "simplify", "render"]


@dataclass
class Run:
    """What one child process reported, and whether it timed out (and in which phase)."""

    records: dict[str, Any] = field(default_factory=dict)
    timed_out: str | None = None


def _child(args: list[str], timeout: float, phase_timeouts: dict[str, float] | None = None) -> Run:
    """Run ``python -m ARGS`` in ROOT; JSON lines in, a timeout per awaited phase."""
    proc = subprocess.Popen(
        [sys.executable, "-m", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    lines: queue.Queue[str | None] = queue.Queue()

    def pump() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=pump, daemon=True).start()
    run = Run()
    expected = list(phase_timeouts or {})
    deadline = time.monotonic() + (phase_timeouts or {}).get(
        expected[0] if expected else "", timeout
    )
    try:
        while True:
            try:
                line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                run.timed_out = expected[0] if expected else "run"
                break
            if line is None:
                break
            record = json.loads(line)
            phase = record.pop("phase", None)
            if phase is None:
                run.records.update(record)
                continue
            run.records[phase] = record
            if phase in expected:
                expected.remove(phase)
                if expected:
                    deadline = time.monotonic() + (phase_timeouts or {})[expected[0]]
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait()
    return run


def _median(values: list[float]) -> float | None:
    return statistics.median(values) if values else None


def ours(family: str, n: int, repeat: int, timeout: float) -> dict[str, Any]:
    """Median CPU seconds per phase of our pipeline, its sizes and status."""
    runs: list[Run] = []
    for _ in range(repeat):
        runs.append(_child(["bench.worker", family, str(n)], timeout))
        if runs[-1].timed_out is not None:
            break
    done = [r.records for r in runs if r.timed_out is None and r.records]
    if not done:
        return {"timed_out": True}
    out: dict[str, Any] = {"timed_out": False}
    for key in [*OUR_PHASES, "derive", "derive_wall"]:
        out[key] = _median([float(r[key]) for r in done if key in r])
    out["ops_mf"] = done[0].get("ops_mf")
    out["ops_acc"] = done[0].get("ops_acc")
    out["status"] = done[0].get("status")
    return out


def reference(
    family: str, n: int, repeat: int, timeout: float, simplify_timeout: float, simplify: bool
) -> dict[str, Any]:
    """Median CPU seconds of the reference phases; ``> T`` where a phase timed out."""
    args = ["bench.reference", family, str(n)]
    phases = {"form": timeout, "form_ops": timeout, "rhs": timeout}
    if n <= 3:
        args.append("--count-rhs")
        phases["rhs_ops"] = timeout
    if simplify:
        args.append("--simplify")
        phases["simplify"] = simplify_timeout
        phases["simplify_ops"] = timeout
    runs: list[Run] = []
    for _ in range(repeat):  # a run that timed out is not repeated: it would time out again
        runs.append(_child(args, timeout, phases))
        if runs[-1].timed_out is not None:
            break
    out: dict[str, Any] = {"timeouts": {}}
    for phase in ("form", "rhs", "simplify"):
        values = [r.records[phase]["cpu"] for r in runs if phase in r.records]
        out[phase] = _median(values)
        if not values and any(r.timed_out == phase for r in runs):
            out["timeouts"][phase] = phases[phase]
    for key in ("form_ops", "rhs_ops", "simplify_ops"):
        values = [r.records[key]["ops"] for r in runs if key in r.records]
        out[key] = values[0] if values else None
    return out


def _fmt(x: float | None, timeout: float | None = None) -> str:
    if x is None:
        return f"> {timeout:g} s" if timeout else "–"
    if x < 0.01:
        return f"{x * 1000:.1f} ms"
    return f"{x:.3f} s" if x < 10 else f"{x:.1f} s"


def _ratio(ref: float | None, mine: float | None, timeout: float | None = None) -> str:
    if mine is None or mine <= 0:
        return "–"
    if ref is None:
        return f"> {timeout / mine:.0f}x" if timeout else "–"
    return f"{ref / mine:.0f}x" if ref / mine >= 10 else f"{ref / mine:.1f}x"


def table(rows: list[list[str]], header: list[str]) -> str:
    """A Markdown table."""
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    line = "| " + " | ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)) + " |"
    rule = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    body = [
        "| " + " | ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) + " |" for r in rows
    ]
    return "\n".join([line, rule, *body])


def main(argv: list[str] | None = None) -> int:
    """Run the suite; print our phases and the comparison with the reference as Markdown."""
    parser = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    parser.add_argument("--quick", action="store_true", help="few sizes, one run each")
    parser.add_argument("--max-n", type=int, default=None, help="largest size to run")
    parser.add_argument("--families", default="chain,cart,springs", help="comma-separated")
    parser.add_argument("--sizes", default=None, help="comma-separated sizes (all families)")
    parser.add_argument("--repeat", type=int, default=None, help="runs per case (default 3)")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds per phase")
    parser.add_argument(
        "--simplify-timeout", type=float, default=None, help="seconds for simplify(rhs())"
    )
    parser.add_argument(
        "--simplify-max-n", type=int, default=3, help="largest N for simplify(rhs())"
    )
    parser.add_argument("--no-reference", action="store_true", help="our pipeline only")
    args = parser.parse_args(argv)
    repeat = args.repeat or (1 if args.quick else 3)
    simplify_timeout = args.simplify_timeout or (60.0 if args.quick else 120.0)
    families = [f for f in args.families.split(",") if f]
    phase_rows: list[list[str]] = []
    compare_rows: list[list[str]] = []
    for family in families:
        sizes = (
            [int(x) for x in args.sizes.split(",")]
            if args.sizes
            else (QUICK if args.quick else SIZES)[family]
        )
        for n in sizes:
            if args.max_n is not None and n > args.max_n:
                continue
            print(f"# {family} N={n} ...", file=sys.stderr, flush=True)
            mine = ours(family, n, repeat, args.timeout)
            label = f"{family} {n}"
            if mine.get("timed_out"):
                phase_rows.append([label, *["> timeout"] * (len(OUR_PHASES) + 2)])
                continue
            phase_rows.append(
                [label]
                + [_fmt(mine.get(p)) for p in OUR_PHASES]
                + [_fmt(mine["derive"]), _fmt(mine["derive_wall"]), str(mine["status"])]
            )
            if args.no_reference:
                continue
            ref = reference(
                family, n, repeat, args.timeout, simplify_timeout, n <= args.simplify_max_n
            )
            formed = (mine.get("form") or 0) + (mine.get("tidy") or 0)
            explicit = mine["derive"] if mine.get("ops_acc") is not None else None
            t_simp = ref["timeouts"].get("simplify")
            ref_explicit = (
                None if ref.get("simplify") is None else ref["simplify"] + (ref.get("rhs") or 0)
            )
            compare_rows.append(
                [
                    label,
                    _fmt(formed),
                    _fmt(ref.get("form"), ref["timeouts"].get("form")),
                    _ratio(ref.get("form"), formed, ref["timeouts"].get("form")),
                    f"{mine.get('ops_mf')} / {ref.get('form_ops') or '–'}",
                    _fmt(explicit),
                    _fmt(ref_explicit, t_simp) if n <= args.simplify_max_n else "not run",
                    _ratio(ref_explicit, explicit, t_simp) if n <= args.simplify_max_n else "–",
                    f"{mine.get('ops_acc') or '–'} / {ref.get('simplify_ops') or '–'}"
                    f" (rhs {ref.get('rhs_ops') or '–'})",
                ]
            )
    print(f"## Our pipeline: CPU seconds per phase (median of {repeat})\n")
    print(
        table(
            phase_rows,
            ["system", *OUR_PHASES, "derive", "derive (wall)", "accelerations"],
        )
    )
    if compare_rows:
        print("\n## Against sympy.physics.mechanics.LagrangesMethod (CPU seconds)\n")
        print(
            table(
                compare_rows,
                [
                    "system",
                    "ours M, F",
                    "ref M, F",
                    "ratio",
                    "ops M+F ours / ref",
                    "ours explicit",
                    "ref rhs+simplify",
                    "ratio",
                    "ops q̈ ours / ref simplified",
                ],
            )
        )
    print(f"\ncommand: python -m bench {' '.join(argv if argv is not None else sys.argv[1:])}")
    return 0


if __name__ == "__main__":
    if __package__ in (None, ""):
        sys.path.insert(0, str(ROOT))
    sys.exit(main())
