#!/usr/bin/env bash
# The whole test suite (and the linter) in a fresh virtual environment.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
.venv/bin/ruff check .
.venv/bin/python -m pytest "$@"
