#!/usr/bin/env bash
# Set up everything the test suite needs on a fresh Debian machine, then run it.
#   scripts/test.sh            # the whole suite (what .ci/run runs)
#   scripts/test.sh -k latex   # extra arguments go to pytest
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian packages the tests use: a LaTeX engine (pdflatex), a browser for the animation page,
# Octave for generated MATLAB/Octave code. Installed only where missing.
packages=()
command -v pdflatex >/dev/null 2>&1 || packages+=(texlive-latex-base)
command -v chromium >/dev/null 2>&1 || packages+=(chromium)
command -v octave-cli >/dev/null 2>&1 || packages+=(octave)
if ((${#packages[@]})); then
  sudo=""
  if [ "$(id -u)" != 0 ]; then sudo="sudo"; fi
  echo "scripts/test.sh: installing ${packages[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${packages[@]}" >/dev/null
fi

python3 -m pip install --quiet --disable-pip-version-check -e '.[test]'
exec python3 -m pytest -n 2 "$@"
