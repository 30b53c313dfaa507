#!/usr/bin/env bash
# Creates .venv (once) and installs the project with its test tools into it. Safe to re-run.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check --upgrade pip
.venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test]'
# The simulator's compiled fast path, compiled once now rather than during the first match.
.venv/bin/python -m coordination.sim.fast.warm
