"""Plain helpers shared by several test modules (fixtures stay in ``conftest.py``)."""

from __future__ import annotations

import importlib.util
from functools import cache
from pathlib import Path
from types import ModuleType
from typing import Any

from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.scenario import Scenario, load_scenario, scenario_from_dict

DATA = Path(__file__).parent / "data"
BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


@cache
def benchmark(name: str) -> ModuleType:
    """The script ``benchmarks/<name>.py`` as a module (loaded once; the scripts are no package)."""
    spec = importlib.util.spec_from_file_location(name, BENCHMARKS / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load(name: str) -> tuple[Scenario, RoadGraph]:
    """A scenario file of ``tests/data`` and its planning graph."""
    scn = load_scenario(DATA / name)
    return scn, build_graph(scn)


def two_routes(p: float = 0.5, detour: float = 30.0) -> tuple[Scenario, RoadGraph]:
    """s-g direct (10 m, blocking probability p) beside a certain detour s-m-g of ``detour`` m."""
    scn = scenario_from_dict({
        "nodes": [{"id": "s", "x": 0, "y": 0}, {"id": "g", "x": 10, "y": 0},
                  {"id": "m", "x": 5, "y": -10}],
        "edges": [{"u": "s", "v": "g", "p": p},
                  {"u": "s", "v": "m", "length": detour / 2},
                  {"u": "m", "v": "g", "length": detour / 2}],
        "ugvs": [{"start": "s", "goal": "g"}],
        "uavs": [{"start": "s"}],
    })
    return scn, build_graph(scn)


def ring(p: float = 0.4) -> dict[str, Any]:
    """A one-way ring a->b->c->d->a (100 m sides) with a two-way uncertain chord a-c."""
    nodes = [{"id": k, "x": x, "y": y} for k, x, y in
             (("a", 0, 0), ("b", 100, 0), ("c", 100, 100), ("d", 0, 100))]
    edges = [{"u": u, "v": v, "oneway": True} for u, v in (("a", "b"), ("b", "c"), ("c", "d"),
                                                           ("d", "a"))]
    edges.append({"u": "a", "v": "c", "p": p})
    return {"nodes": nodes, "edges": edges, "ugvs": [{"start": "c", "goal": "b"}],
            "uavs": [{"start": "c"}]}


def add_row(out: Path, planner: str, env: str = "bridges", mode: str = "graph") -> None:
    """Append a made-up row of ``planner`` (1 x 1, seed 0) to ``out/results.csv``: a folder's
    rows as the settings checks read them."""
    from sapcosim.cosim.results import COLUMNS

    f = out / "results.csv"
    text = f.read_text() if f.exists() else ",".join(COLUMNS) + "\n"
    row = dict.fromkeys(COLUMNS, "") | {"env": env, "mode": mode, "planner": planner,
                                        "ugvs": "1", "uavs": "1", "rollouts": "1000",
                                        "seed": "0", "cost": "100.0", "reached": "True"}
    f.write_text(text + ",".join(row[c] for c in COLUMNS) + "\n")
