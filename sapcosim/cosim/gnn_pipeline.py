"""Data, training and shipped weights of SAP-LIAP's GNN (``cosim train-gnn``).

The graph mixture: ``examples`` examples on small graphs, half random Delaunay graphs of 10-60
vertices, half the paper's three environment families (bridges, islands, random), each with a
random seed (``shard-XXXX.pt``); and ``examples / CITY_SHARE`` more on city-like street networks
of 100-400 junctions (:func:`sap.gnn.data.street_graph`, ``city-XXXX.pt``), and as many again on
street networks whose one-way streets are uncertain too (``cityow-XXXX.pt``), so that the
predictor knows graphs of the imported districts' size and make-up (none of the districts is
trained on).  ``--osm-hazard-cities`` adds as many again on street networks of 100-600 junctions
with the hazard ``cosim import-osm`` gives (:func:`osm_street_hazard`, ``cityosm-XXXX.pt``); it
is off by default: weights trained with it (2026-12-22, 42,000 examples) ranked the districts'
roads no better than the shipped ones (``benchmarks/liap_eval.py --districts``: Spearman 0.804
against 0.803, top-1 65.0% against 66.2%).

The data folder (``--data-dir``) is this command's (:func:`sap.folders.claim`): a new or empty
folder, one it wrote before, or one an earlier version wrote (it has ``shards.json`` or
``meta.json``); any other non-empty folder is refused unless ``force``.  One process at a time
writes it; ``meta.json`` is written last, through a staging folder.
"""

from __future__ import annotations

import json
import platform
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sapcosim.networks.generators import generate
from sapcosim.osm_import.hazard import hazard_tables, road_hazard
from sapcosim.sap.folders import FolderLock, Staged, claim, mark_incomplete
from sapcosim.sap.gnn.data import (
    INDEX,
    StreetRoad,
    generate_dataset,
    load_dataset,
    sample_delaunay,
    sample_streets,
    sample_streets_oneway,
    street_graph,
)
from sapcosim.sap.gnn.model import WEIGHTS, save_weights
from sapcosim.sap.gnn.train import TrainConfig, train
from sapcosim.sap.scenario import Scenario


def mixed_sampler(rng: np.random.Generator) -> Scenario:
    """A training graph: Delaunay (10-60 vertices) or one of the paper's environment families."""
    kind = str(rng.choice(["delaunay", "delaunay", "delaunay", "bridges", "islands", "random"]))
    if kind == "delaunay":
        return sample_delaunay(rng)
    return generate(kind, int(rng.integers(0, 2**31 - 1)), 1, 0)


#: OSM road classes of a street line: the minor ones (most of them uncertain under the default
#: hazard tables) and the major ones (certain under them), with their shares
MINOR_CLASSES = {"residential": 0.6, "unclassified": 0.15, "living_street": 0.05, "service": 0.15,
                 "track": 0.05}
MAJOR_CLASSES = {"tertiary": 0.4, "secondary": 0.3, "primary": 0.2, "trunk": 0.1}


def osm_street_hazard(rng: np.random.Generator, roads: list[StreetRoad]) -> list[float]:
    """The hazard ``cosim import-osm`` would give a :func:`sap.gnn.data.street_graph` network.

    Half the networks use the default tables (:func:`osm_import.hazard.hazard_tables`: most
    uncertain roads p = 0.12, the district imports' make-up), the other half tables with every
    probability scaled by U(0.6, 1.6) (at most 0.95) and the water distance by U(0.5, 3), as a
    user's hazard file might have; then :func:`street_class_hazard`.
    """
    cfg = hazard_tables()
    if rng.random() < 0.5:
        for table in ("road_class", "features"):
            cfg[table] = {k: min(0.95, v * rng.uniform(0.6, 1.6)) for k, v in cfg[table].items()}
        cfg["water"]["p"] = min(0.95, cfg["water"]["p"] * rng.uniform(0.6, 1.6))
        cfg["water"]["distance_m"] *= rng.uniform(0.5, 3.0)
    return street_class_hazard(rng, roads, cfg)


def street_class_hazard(rng: np.random.Generator, roads: list[StreetRoad],
                        cfg: dict[str, Any]) -> list[float]:
    """p of every road under the hazard tables ``cfg`` (those of :func:`osm_import.hazard`).

    Every street line gets an OSM road class: a minor one (:data:`MINOR_CLASSES`) with probability
    U(0.3, 0.85) per network, else a major one (:data:`MAJOR_CLASSES`); a diagonal draws its own, a
    dead-end stub is ``service`` (60%) or ``residential``.  A road's p combines its class,
    ``bridge`` on bridges and closeness to the river as :func:`osm_import.hazard.road_hazard` does;
    roads below ``min_p`` are certain (0), one-way roads alike.
    """
    minor = rng.uniform(0.3, 0.85)

    def draw_class() -> str:
        table = MINOR_CLASSES if rng.random() < minor else MAJOR_CLASSES
        return str(rng.choice(list(table), p=list(table.values())))

    line_class: dict[tuple[str, int], str] = {}
    probs = []
    for road in roads:
        if road.stub:
            klass = "service" if rng.random() < 0.6 else "residential"
        elif road.line is None:
            klass = draw_class()
        else:
            if road.line not in line_class:
                line_class[road.line] = draw_class()
            klass = line_class[road.line]
        tags = {"bridge": "yes"} if road.bridge else {}
        p = road_hazard("", "", klass, tags, road.water_m, not road.oneway, cfg).p
        probs.append(p if p >= cfg["selection"]["min_p"] else 0.0)
    return probs


def sample_streets_osm(rng: np.random.Generator) -> Scenario:
    """A street network of 100-600 junctions with the hazard of an OSM import
    (:func:`osm_street_hazard`)."""
    return street_graph(rng, int(rng.integers(100, 601)), hazard=osm_street_hazard)


#: one street-network example per this many small-graph examples
CITY_SHARE = 4
#: the street networks' shards are seeded apart from the small graphs' (see generate_dataset)
CITY_OFFSET = 50_000
#: ... and those with uncertain one-way streets apart from both
CITY_ONEWAY_OFFSET = 70_000
#: ... and those with the hazard of an OSM import apart from all three
CITY_OSM_OFFSET = 90_000
GRAPHS = ("Delaunay 10-60 vertices (1/2), bridges / islands / random families (1/2); plus 1 in "
          f"{CITY_SHARE} as many on street networks of 100-400 junctions (sap.gnn.data.street_graph)"
          ", and as many again on street networks with uncertain one-way streets "
          "(street_graph(oneway_hazard=True))")
#: what :data:`GRAPHS` gains with ``--osm-hazard-cities``
OSM_GRAPHS = (", and as many again on street networks of 100-600 junctions with the hazard of an "
              "OSM import (cosim.gnn_pipeline.osm_street_hazard)")
COMMAND = "train-gnn"
META = "meta.json"


def is_data_dir(folder: Path) -> bool:
    """True for a data folder written by an earlier version of ``cosim train-gnn``."""
    return (folder / INDEX).is_file() or (folder / META).is_file()


def train_gnn(seed: int, examples: int, data_dir: Path, out: Path | None, workers: int,
              cfg: TrainConfig, log: bool = True, force: bool = False,
              city_examples: int | None = None, osm_hazard: bool = False) -> dict:
    """Regenerate the data set and the weights from ``seed``; returns the recorded metadata.

    ``city_examples``: street-network examples beside the ``examples`` small ones (default
    ``examples // CITY_SHARE``), of each of the street-network families; ``osm_hazard``: a third
    family, with the hazard of an OSM import (:func:`osm_street_hazard`).
    """
    folder = claim(data_dir, COMMAND, force=force, recognise=is_data_dir, option="--data-dir")
    with FolderLock(folder, f"cosim {COMMAND}"), Staged(folder, COMMAND, META) as staged:
        def rewriting() -> None:
            # shards are (re)written in place: until the new meta.json lands the folder is
            # incomplete (a run refused before it writes any, or that reuses them all, leaves
            # the folder as it was)
            mark_incomplete(folder, COMMAND)
            (folder / META).unlink(missing_ok=True)

        cities = examples // CITY_SHARE if city_examples is None else city_examples
        meta = _train(seed, examples, cities, folder, out, workers, cfg, log, osm_hazard,
                      rewriting)
        (staged.work / META).write_text(json.dumps(meta, indent=1) + "\n")
        staged.commit()
    return meta


def _train(seed: int, examples: int, cities: int, data_dir: Path, out: Path | None, workers: int,
           cfg: TrainConfig, log: bool, osm_hazard: bool = False,
           before_write: Callable[[], None] | None = None) -> dict:
    t0 = time.perf_counter()
    shards = generate_dataset(data_dir, examples, seed, workers, sampler=mixed_sampler,
                              before_write=before_write)
    small_s = time.perf_counter() - t0
    if cities:
        shards += generate_dataset(data_dir, cities, seed, workers, shard_size=100,
                                   sampler=sample_streets, prefix="city", offset=CITY_OFFSET,
                                   before_write=before_write)
        shards += generate_dataset(data_dir, cities, seed, workers, shard_size=100,
                                   sampler=sample_streets_oneway, prefix="cityow",
                                   offset=CITY_ONEWAY_OFFSET, before_write=before_write)
        if osm_hazard:
            shards += generate_dataset(data_dir, cities, seed, workers, shard_size=100,
                                       sampler=sample_streets_osm, prefix="cityosm",
                                       offset=CITY_OSM_OFFSET, before_write=before_write)
    gen_s = time.perf_counter() - t0
    data = load_dataset(shards)
    if log:
        print(f"generated {len(data)} examples in {gen_s:.0f} s -> {data_dir}", flush=True)
    cfg.seed = seed
    model, hist = train(data, cfg, log=log)
    command = f"cosim train-gnn --seed {seed} --examples {examples} --epochs {cfg.epochs}"
    if cfg.seconds != TrainConfig().seconds:
        command += f" --minutes {cfg.seconds / 60:g}"
    if osm_hazard:
        command += " --osm-hazard-cities"
    default = TrainConfig()
    other = {k: v for k, v in vars(cfg).items()  # (settings the CLI has no option for)
             if k not in ("epochs", "seconds", "seed", "model") and v != getattr(default, k)}
    if cities != examples // CITY_SHARE or other or cfg.model != default.model:
        # not the CLI's mixture or settings: the Python call that makes these weights
        settings = "".join(f", {k}={v!r}" for k, v in other.items())
        arch = f", model={cfg.model!r}" if cfg.model != default.model else ""
        command = (f"cosim.gnn_pipeline.train_gnn(seed={seed}, examples={examples}, "
                   f"city_examples={cities}, cfg=TrainConfig(epochs={cfg.epochs}, "
                   f"seconds={cfg.seconds:g}{settings}{arch}), osm_hazard={osm_hazard})")
    seeds = (f"small shard i: {seed} * 100003 + i; street-network shard i: "
             f"{seed} * 100003 + {CITY_OFFSET} + i; with uncertain one-way streets: "
             f"{seed} * 100003 + {CITY_ONEWAY_OFFSET} + i")
    if osm_hazard:
        seeds += f"; with an OSM import's hazard: {seed} * 100003 + {CITY_OSM_OFFSET} + i"
    meta = {
        "command": command,
        "seed": seed, "examples": len(data), "small_examples": examples, "city_examples": cities,
        "city_oneway_examples": cities, "city_osm_examples": cities if osm_hazard else 0,
        "label_samples": 1000, "graphs": GRAPHS + (OSM_GRAPHS if osm_hazard else ""),
        "shard_seeds": f"{seeds} (sap.gnn.data.make_shard)",
        "epochs_run": hist["epochs"], "best_val_loss": hist["best_val"],
        "stopped_by_time_cap": hist["seconds"] > cfg.seconds,
        "small_data_seconds": round(small_s, 1), "workers": workers,
        "data_seconds": round(gen_s, 1), "train_seconds": round(hist["seconds"], 1),
        "torch": str(torch.__version__), "python": platform.python_version(),
        "train_config": {k: v for k, v in vars(cfg).items() if k != "model"},
        "model_config": vars(cfg.model),
    }
    save_weights(model, out or WEIGHTS, meta)
    return meta
