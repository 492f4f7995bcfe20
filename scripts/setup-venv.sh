#!/usr/bin/env bash
# Creates .venv (if needed) and installs sap-cosim with its extras (SAP_EXTRAS, default "test").
# torch is pinned and installed first: an unpinned torch would pull a multi-GB CUDA build.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# TORCH_INDEX_URL (e.g. https://download.pytorch.org/whl/cpu) names the index torch comes from;
# unset, pip's configured indexes are used
.venv/bin/python -m pip install -q ${TORCH_INDEX_URL:+--index-url "$TORCH_INDEX_URL"} "torch==2.13.0"
.venv/bin/python -m pip install -q -e ".[${SAP_EXTRAS:-test}]"
