#!/usr/bin/env bash
# The main job: one SUMO co-simulated mission (SAP-LIAP, 1 UGV + 1 UAV) on the bundled river city;
# its last line is the path of runs/demo/replay.html, the mission replayed in any web browser.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
.venv/bin/cosim run --planner sap-liap --ugvs 1 --uavs 1 --seed 0 --out runs/demo "$@"
