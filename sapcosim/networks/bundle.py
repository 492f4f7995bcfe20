"""Rebuild the bundled SUMO networks of the paper's three environments (``networks/data/``).

``python -m sapcosim.networks.bundle`` converts ``generate(env, seed=0, n_ugvs=3)`` of each environment
through netconvert; the three UGVs' starts and goals travel as junction parameters.
"""

from __future__ import annotations

import sys
from pathlib import Path

from sapcosim.networks.generators import ENVIRONMENTS, generate
from sapcosim.networks.scenario_net import scenario_to_net

DATA = Path(__file__).parent / "data"
BUNDLE_SEED = 0
BUNDLE_UGVS = 3


def main() -> int:
    """Write ``networks/data/<env>.net.xml`` for every environment; returns the exit status (0)."""
    for env in ENVIRONMENTS:
        scn = generate(env, BUNDLE_SEED, BUNDLE_UGVS, 1)
        path = scenario_to_net(scn, DATA / f"{env}.net.xml")
        print(f"{env}: {len(scn.node_ids)} junctions, {len(scn.edges)} roads -> {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
