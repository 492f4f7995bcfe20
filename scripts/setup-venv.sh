#!/usr/bin/env bash
# Creates .venv (if needed) and installs sap-cosim with its extras (SAP_EXTRAS, default "test").
# torch is pinned and installed first: an unpinned torch would pull a multi-GB CUDA build.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q "torch==2.13.0"
.venv/bin/python -m pip install -q -e ".[${SAP_EXTRAS:-test}]"
