"""``python -m lagrange_cli``: the same as the ``lagrange`` command."""

from .cli import main

main(prog_name="lagrange")
