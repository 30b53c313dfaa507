#!/usr/bin/env bash
# Sets up .venv, then opens the field editor on the shipped playbook (127.0.0.1; the URL is
# printed). Arguments go to `playbook edit`, e.g. `bash scripts/run.sh my.yaml --port 8081`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/playbook edit "$@"
