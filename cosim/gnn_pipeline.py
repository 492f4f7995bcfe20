"""Data, training and shipped weights of SAP-LIAP's GNN (``cosim train-gnn``).

The graph mixture: half random Delaunay graphs of 10-60 vertices, half the paper's three
environment families (bridges, islands, random), each with a random seed.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
import torch

from networks.generators import generate
from sap.gnn import WEIGHTS, save_weights
from sap.gnn_data import generate_dataset, load_dataset, sample_delaunay
from sap.gnn_train import TrainConfig, train
from sap.scenario import Scenario


def mixed_sampler(rng: np.random.Generator) -> Scenario:
    """A training graph: Delaunay (10-60 vertices) or one of the paper's environment families."""
    kind = str(rng.choice(["delaunay", "delaunay", "delaunay", "bridges", "islands", "random"]))
    if kind == "delaunay":
        return sample_delaunay(rng)
    return generate(kind, int(rng.integers(0, 2**31 - 1)), 1, 0)


def train_gnn(seed: int, examples: int, data_dir: Path, out: Path | None, workers: int,
              cfg: TrainConfig, log: bool = True) -> dict:
    """Regenerate the data set and the weights from ``seed``; returns the recorded metadata."""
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
        "torch": torch.__version__, "python": platform.python_version(),
        "train_config": {k: v for k, v in vars(cfg).items() if k != "model"},
        "model_config": vars(cfg.model),
    }
    save_weights(model, out or WEIGHTS, meta)
    (Path(data_dir) / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
    return meta
