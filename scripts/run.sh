#!/usr/bin/env bash
# Sets up .venv, then opens the field editor (127.0.0.1; the URL is printed) on
# ./my-playbook.yaml in the directory you run this from, made from the shipped playbook the
# first time. Arguments go to `playbook edit`, e.g. `bash scripts/run.sh my.yaml --port 8081`;
# a relative FILE is taken from the directory you run this in.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
bash "$ROOT/scripts/setup.sh"
exec "$ROOT/.venv/bin/playbook" edit "$@"
