#!/usr/bin/env bash
# The main job: a seeded demo mission set on a generated river-city environment.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
.venv/bin/cosim sim --env bridges --env-seed 0 --planner ctp --trials 5 --seed 0 \
    --out runs/demo/results.csv
