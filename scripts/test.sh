#!/usr/bin/env bash
# The whole test suite (with the linter and the type checker) in a fresh virtual environment.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
.venv/bin/ruff check .
.venv/bin/mypy
.venv/bin/python -m pytest "$@"
