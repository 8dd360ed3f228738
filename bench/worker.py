"""Our pipeline on one benchmark system, run as a child process; prints one JSON object.

``python -m bench.worker FAMILY N [--solve auto|always|never]``: writes the system file, then times
``load_system`` (parse), ``derive`` (its own phases, from ``Derivation.timings``) and, once
``lagrange_cli.render`` exists, ``render(derivation, "json")``. Times are CPU seconds of this
process (``time.process_time``; the wall time of ``derive`` too); sizes are SymPy operation counts.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import tempfile
import time
from pathlib import Path

from bench.families import write


def main(argv: list[str] | None = None) -> int:
    """Time our pipeline on one family and size, printing a JSON object."""
    parser = argparse.ArgumentParser()
    parser.add_argument("family")
    parser.add_argument("n", type=int)
    parser.add_argument("--solve", default="auto", choices=["auto", "always", "never"])
    args = parser.parse_args(argv)

    import sympy as sp

    from lagrange_cli.mechanics import derive  # imported before timing: parse is parse only
    from lagrange_cli.model import load_system

    record: dict[str, object] = {}
    with tempfile.TemporaryDirectory() as tmp:
        (path,) = write(Path(tmp), args.family, [args.n])
        start = time.process_time()
        system = load_system(path)
        record["parse"] = time.process_time() - start
    start, wall = time.process_time(), time.perf_counter()
    derivation = derive(system, solve=args.solve)
    record["derive"] = time.process_time() - start
    record["derive_wall"] = time.perf_counter() - wall
    record.update(dict(getattr(derivation, "timings", ())))
    if importlib.util.find_spec("lagrange_cli.render") is not None:
        from lagrange_cli.render import render

        start = time.process_time()
        render(derivation, "json")
        record["render"] = time.process_time() - start
    record["status"] = derivation.solve_status
    record["notes"] = list(derivation.notes)
    record["ops_mf"] = int(sp.count_ops(derivation.mass_matrix)) + int(
        sp.count_ops(derivation.forcing)
    )
    if derivation.accelerations is not None:
        record["ops_acc"] = sum(int(sp.count_ops(e)) for e in derivation.accelerations.values())
    print(json.dumps(record), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
