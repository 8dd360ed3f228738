#!/usr/bin/env bash
# Set up everything the test suite needs on a fresh Debian machine, then run it.
#   scripts/test.sh            # the whole suite (what .ci/run runs)
#   scripts/test.sh -k latex   # extra arguments go to pytest
# Python packages go into the active virtual environment, or into .venv (created here) when none
# is active: a distribution's own python3 refuses 'pip install' outside one (PEP 668).
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian packages the tests use: a LaTeX engine (pdflatex), a browser for the animation page,
# Octave for generated MATLAB/Octave code, and venv support for python3 (Debian ships it apart).
# Installed only where missing.
packages=()
command -v pdflatex >/dev/null 2>&1 || packages+=(texlive-latex-base)
command -v chromium >/dev/null 2>&1 || packages+=(chromium)
command -v octave-cli >/dev/null 2>&1 || packages+=(octave)
if [ -z "${VIRTUAL_ENV:-}${CONDA_PREFIX:-}" ] && [ ! -x .venv/bin/python ] \
  && ! python3 -c 'import ensurepip, venv' >/dev/null 2>&1; then
  packages+=(python3-venv python3-pip)
fi
if ((${#packages[@]})); then
  sudo=""
  if [ "$(id -u)" != 0 ]; then sudo="sudo"; fi
  echo "scripts/test.sh: installing ${packages[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${packages[@]}" >/dev/null
fi

# The Python that runs the suite: the active virtual environment's, or .venv's.
if [ -n "${VIRTUAL_ENV:-}" ]; then
  python="$VIRTUAL_ENV/bin/python"
elif [ -n "${CONDA_PREFIX:-}" ]; then
  python="$CONDA_PREFIX/bin/python"
else
  if [ ! -x .venv/bin/python ]; then
    echo "scripts/test.sh: creating .venv (no virtual environment is active)" >&2
    python3 -m venv .venv
  fi
  python=.venv/bin/python
fi

"$python" -m pip install --quiet --disable-pip-version-check -e '.[test,docs]'

# The YAML language server that editors run (VS Code, Neovim, ...), for the editor test of the
# JSON Schema (tests/test_editor.py); with node's npm, into .cache/node.
if command -v npm >/dev/null 2>&1 && [ ! -x .cache/node/node_modules/.bin/yaml-language-server ]; then
  npm install --silent --no-audit --no-fund --prefix .cache/node yaml-language-server@1 >/dev/null
fi
exec "$python" -m pytest -n 2 "$@"
