"""Compile many LaTeX blocks in one pdflatex run and report each block's widest overfull line.

Blocks are separated by ``\\typeout`` markers; pdflatex's log names the input line of every
Overfull \\hbox, so each overflow is charged to the block whose lines hold it.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
from pathlib import Path

_OVERFULL = re.compile(r"Overfull \\hbox \(([\d.]+)pt too wide\)[^\n]*?lines? (\d+)")


def widest_overfull(
    blocks: dict[str, str], preamble: str, timeout: float = 300
) -> tuple[dict[str, float], str]:
    """``{name: widest Overfull \\hbox in pt}`` of each block set in one document, and the log.

    Raises RuntimeError when pdflatex fails (the log's error lines in the message)."""
    lines = [preamble, "\\begin{document}"]
    spans: list[tuple[str, int, int]] = []
    for name, body in blocks.items():
        start = len("\n".join(lines).splitlines()) + 1
        lines += [f"\\clearpage\\typeout{{BLOCK {name}}}", body]
        end = len("\n".join(lines).splitlines())
        spans.append((name, start, end))
    lines.append("\\end{document}")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "check.tex"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        run = subprocess.run(
            ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", path.name],
            cwd=tmp,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        log = (Path(tmp) / "check.log").read_text(encoding="utf-8", errors="replace")
    if run.returncode != 0:
        errors = [line for line in log.splitlines() if line.startswith("!")]
        raise RuntimeError("pdflatex failed: " + "; ".join(errors[:5]))
    widest = {name: 0.0 for name in blocks}
    for match in _OVERFULL.finditer(log):
        width, line = float(match.group(1)), int(match.group(2))
        for name, start, end in spans:
            if start <= line <= end:
                widest[name] = max(widest[name], width)
    return widest, log


def standalone_body(tex: str) -> tuple[str, str]:
    """A standalone document cut into its preamble and its body."""
    head, _, rest = tex.partition("\\begin{document}")
    body, _, _ = rest.partition("\\end{document}")
    return head, body
