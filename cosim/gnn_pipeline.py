"""Data, training and shipped weights of SAP-LIAP's GNN (``cosim train-gnn``).

The graph mixture: half random Delaunay graphs of 10-60 vertices, half the paper's three
environment families (bridges, islands, random), each with a random seed.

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

from networks.generators import generate
from sap.folders import FolderLock, Staged, claim, mark_incomplete
from sap.gnn.data import INDEX, generate_dataset, load_dataset, sample_delaunay
from sap.gnn.model import WEIGHTS, save_weights
from sap.gnn.train import TrainConfig, train
from sap.scenario import Scenario


def mixed_sampler(rng: np.random.Generator) -> Scenario:
    """A training graph: Delaunay (10-60 vertices) or one of the paper's environment families."""
    kind = str(rng.choice(["delaunay", "delaunay", "delaunay", "bridges", "islands", "random"]))
    if kind == "delaunay":
        return sample_delaunay(rng)
    return generate(kind, int(rng.integers(0, 2**31 - 1)), 1, 0)


COMMAND = "train-gnn"
META = "meta.json"


def is_data_dir(folder: Path) -> bool:
    """True for a data folder written by an earlier version of ``cosim train-gnn``."""
    return (folder / INDEX).is_file() or (folder / META).is_file()


def train_gnn(seed: int, examples: int, data_dir: Path, out: Path | None, workers: int,
              cfg: TrainConfig, log: bool = True, force: bool = False) -> dict:
    """Regenerate the data set and the weights from ``seed``; returns the recorded metadata."""
    folder = claim(data_dir, COMMAND, force=force, recognise=is_data_dir, option="--data-dir")
    with FolderLock(folder, f"cosim {COMMAND}"), Staged(folder, COMMAND, META) as staged:
        # shards are (re)written in place: until the new meta.json lands the folder is incomplete
        mark_incomplete(folder, COMMAND)
        (folder / META).unlink(missing_ok=True)
        meta = _train(seed, examples, folder, out, workers, cfg, log)
        (staged.work / META).write_text(json.dumps(meta, indent=1) + "\n")
        staged.commit()
    return meta


def _train(seed: int, examples: int, data_dir: Path, out: Path | None, workers: int,
           cfg: TrainConfig, log: bool) -> dict:
    t0 = time.perf_counter()
    shards = generate_dataset(data_dir, examples, seed, workers, sampler=mixed_sampler)
    gen_s = time.perf_counter() - t0
    data = load_dataset(shards)
    if log:
        print(f"generated {len(data)} examples in {gen_s:.0f} s -> {data_dir}", flush=True)
    cfg.seed = seed
    model, hist = train(data, cfg, log=log)
    meta = {
        "command": f"cosim train-gnn --seed {seed} --examples {examples} --epochs {cfg.epochs}",
        "seed": seed, "examples": len(data), "label_samples": 1000,
        "graphs": "Delaunay 10-60 vertices (1/2), bridges / islands / random families (1/2)",
        "epochs_run": hist["epochs"], "best_val_loss": hist["best_val"],
        "data_seconds": round(gen_s, 1), "train_seconds": round(hist["seconds"], 1),
        "torch": str(torch.__version__), "python": platform.python_version(),
        "train_config": {k: v for k, v in vars(cfg).items() if k != "model"},
        "model_config": vars(cfg.model),
    }
    save_weights(model, out or WEIGHTS, meta)
    return meta
