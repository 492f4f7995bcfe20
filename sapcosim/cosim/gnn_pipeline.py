"""Data, training and shipped weights of SAP-LIAP's GNN (``cosim train-gnn``).

The graph mixture: ``examples`` examples on small graphs, half random Delaunay graphs of 10-60
vertices, half the paper's three environment families (bridges, islands, random), each with a
random seed (``shard-XXXX.pt``); and ``examples / CITY_SHARE`` more on city-like street networks
of 100-400 junctions (:func:`sap.gnn.data.street_graph`, ``city-XXXX.pt``), and as many again on
street networks whose one-way streets are uncertain too (``cityow-XXXX.pt``), so that the
predictor knows graphs of the imported districts' size and make-up (none of the districts is
trained on).

The data folder (``--data-dir``) is this command's (:func:`sap.folders.claim`): a new or empty
folder, one it wrote before, or one an earlier version wrote (it has ``shards.json`` or
``meta.json``); any other non-empty folder is refused unless ``force``.  One process at a time
writes it; ``meta.json`` is written last, through a staging folder.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
import torch

from sapcosim.networks.generators import generate
from sapcosim.sap.folders import FolderLock, Staged, claim, mark_incomplete
from sapcosim.sap.gnn.data import (
    INDEX,
    generate_dataset,
    load_dataset,
    sample_delaunay,
    sample_streets,
    sample_streets_oneway,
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


#: one street-network example per this many small-graph examples
CITY_SHARE = 4
#: the street networks' shards are seeded apart from the small graphs' (see generate_dataset)
CITY_OFFSET = 50_000
#: ... and those with uncertain one-way streets apart from both
CITY_ONEWAY_OFFSET = 70_000
GRAPHS = ("Delaunay 10-60 vertices (1/2), bridges / islands / random families (1/2); plus 1 in "
          f"{CITY_SHARE} as many on street networks of 100-400 junctions (sap.gnn.data.street_graph)"
          ", and as many again on street networks with uncertain one-way streets "
          "(street_graph(oneway_hazard=True))")
COMMAND = "train-gnn"
META = "meta.json"


def is_data_dir(folder: Path) -> bool:
    """True for a data folder written by an earlier version of ``cosim train-gnn``."""
    return (folder / INDEX).is_file() or (folder / META).is_file()


def train_gnn(seed: int, examples: int, data_dir: Path, out: Path | None, workers: int,
              cfg: TrainConfig, log: bool = True, force: bool = False,
              city_examples: int | None = None) -> dict:
    """Regenerate the data set and the weights from ``seed``; returns the recorded metadata.

    ``city_examples``: street-network examples beside the ``examples`` small ones (default
    ``examples // CITY_SHARE``), of each of the two street-network families.
    """
    folder = claim(data_dir, COMMAND, force=force, recognise=is_data_dir, option="--data-dir")
    with FolderLock(folder, f"cosim {COMMAND}"), Staged(folder, COMMAND, META) as staged:
        # shards are (re)written in place: until the new meta.json lands the folder is incomplete
        mark_incomplete(folder, COMMAND)
        (folder / META).unlink(missing_ok=True)
        cities = examples // CITY_SHARE if city_examples is None else city_examples
        meta = _train(seed, examples, cities, folder, out, workers, cfg, log)
        (staged.work / META).write_text(json.dumps(meta, indent=1) + "\n")
        staged.commit()
    return meta


def _train(seed: int, examples: int, cities: int, data_dir: Path, out: Path | None, workers: int,
           cfg: TrainConfig, log: bool) -> dict:
    t0 = time.perf_counter()
    shards = generate_dataset(data_dir, examples, seed, workers, sampler=mixed_sampler)
    small_s = time.perf_counter() - t0
    if cities:
        shards += generate_dataset(data_dir, cities, seed, workers, shard_size=100,
                                   sampler=sample_streets, prefix="city", offset=CITY_OFFSET)
        shards += generate_dataset(data_dir, cities, seed, workers, shard_size=100,
                                   sampler=sample_streets_oneway, prefix="cityow",
                                   offset=CITY_ONEWAY_OFFSET)
    gen_s = time.perf_counter() - t0
    data = load_dataset(shards)
    if log:
        print(f"generated {len(data)} examples in {gen_s:.0f} s -> {data_dir}", flush=True)
    cfg.seed = seed
    model, hist = train(data, cfg, log=log)
    command = f"cosim train-gnn --seed {seed} --examples {examples} --epochs {cfg.epochs}"
    if cfg.seconds != TrainConfig().seconds:
        command += f" --minutes {cfg.seconds / 60:g}"
    if cities != examples // CITY_SHARE:  # not the CLI's mixture
        command = (f"cosim.gnn_pipeline.train_gnn(seed={seed}, examples={examples}, "
                   f"city_examples={cities}, cfg=TrainConfig(epochs={cfg.epochs}, "
                   f"seconds={cfg.seconds:g}))")
    meta = {
        "command": command,
        "seed": seed, "examples": len(data), "small_examples": examples, "city_examples": cities,
        "city_oneway_examples": cities,
        "label_samples": 1000, "graphs": GRAPHS,
        "shard_seeds": f"small shard i: {seed} * 100003 + i; street-network shard i: "
                       f"{seed} * 100003 + {CITY_OFFSET} + i; with uncertain one-way streets: "
                       f"{seed} * 100003 + {CITY_ONEWAY_OFFSET} + i (sap.gnn.data.make_shard)",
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
