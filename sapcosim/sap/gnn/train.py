"""Training the value-change GNN: weighted Huber loss, validation split, early stopping.

Loss (paper Eq. 13-14): ``(1/|E|) sum_e w_e * Huber_delta(v_hat_e, v_e)`` with ``w_e = 1`` on
uncertain roads and ``lambda`` on certain ones (labels in units of the mean road length).
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field
from typing import NotRequired, TypedDict

import numpy as np
import torch

from sapcosim.sap.errors import InputError
from sapcosim.sap.gnn.data import Example
from sapcosim.sap.gnn.model import MC_INPUTS, GNNConfig, ValueChangeGNN, model_inputs


@dataclass
class TrainConfig:
    """Optimiser settings; ``seconds`` caps the wall time of the whole fit."""

    epochs: int = 60
    batch_size: int = 32
    lr: float = 2e-3
    weight_decay: float = 1e-5
    delta: float = 1.0
    certain_weight: float = 0.05
    val_fraction: float = 0.1
    patience: int = 10
    #: weight of the gate's cross-entropy beside the Huber loss
    gate_weight: float = 0.5
    seed: int = 0
    seconds: float = 1200.0
    model: GNNConfig = field(default_factory=GNNConfig)


class TrainHistory(TypedDict):
    """What :func:`train` reports: the per-epoch mean losses and the fit's outcome."""

    train: list[float]  # mean training loss of each epoch
    val: list[float]  # validation loss after each epoch
    epochs: int  # epochs run
    best_val: NotRequired[float]  # the best validation loss (that of the returned model)
    seconds: NotRequired[float]  # wall time of the fit


def collate(batch: list[Example]) -> tuple[torch.Tensor, ...]:
    """Concatenate graphs into one disconnected graph (node indices offset)."""
    xs, eis, eas, ys = [], [], [], []
    offset = 0
    for ex in batch:
        xs.append(ex["x"])
        eis.append(ex["edge_index"] + offset)
        eas.append(ex["edge_attr"])
        ys.append(ex["y"])
        offset += ex["x"].size(0)
    return torch.cat(xs), torch.cat(eis, dim=1), torch.cat(eas), torch.cat(ys)


def with_model_inputs(data: list[Example], features: str) -> list[Example]:
    """Examples as the model takes them (the shards store the paper's inputs alone)."""
    if features == "paper":
        return data
    if features in MC_INPUTS and any("mc" not in ex for ex in data):
        raise InputError(f'the "{features}" inputs need shards with the Monte Carlo estimate '
                         '("mc"), which shards of earlier versions lack: regenerate them')
    out = []
    for ex in data:
        cap = ex.get("penalty")
        x, ea = model_inputs(features, ex["x"], ex["edge_index"], ex["edge_attr"],
                             ex.get("oneway"), None if cap is None else float(cap), ex.get("mc"))
        out.append({**ex, "x": x, "edge_attr": ea})
    return out


def weighted_huber(pred: torch.Tensor, y: torch.Tensor, p: torch.Tensor, delta: float,
                   certain_weight: float) -> torch.Tensor:
    """Mean Huber loss (threshold ``delta``) over the roads, those with ``p`` in {0, 1} weighted
    ``certain_weight`` (paper Eq. 13-14)."""
    w = torch.where((p > 0) & (p < 1), torch.ones_like(p), torch.full_like(p, certain_weight))
    loss = torch.nn.functional.huber_loss(pred, y, reduction="none", delta=delta)
    return (w * loss).mean()


def gate_loss(logit: torch.Tensor, y: torch.Tensor, p: torch.Tensor) -> torch.Tensor:
    """Binary cross-entropy of ``v_c > 0`` on the uncertain roads (the others are masked)."""
    unc = (p > 0) & (p < 1)
    if not unc.any():
        return logit.sum() * 0.0
    return torch.nn.functional.binary_cross_entropy_with_logits(logit[unc], (y[unc] > 0).float())


def loss_of(model: ValueChangeGNN, x: torch.Tensor, ei: torch.Tensor, ea: torch.Tensor,
            y: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    """The training loss of one batch: :func:`weighted_huber`, plus ``cfg.gate_weight`` times
    :func:`gate_loss` for a gated model (``ea[:, 1]`` is the roads' ``p``)."""
    pred, logit = model(x, ei, ea, with_gate=True)
    loss = weighted_huber(pred, y, ea[:, 1], cfg.delta, cfg.certain_weight)
    if model.cfg.gate:
        loss = loss + cfg.gate_weight * gate_loss(logit, y, ea[:, 1])
    return loss


def evaluate(model: ValueChangeGNN, data: list[Example], cfg: TrainConfig) -> float:
    """:func:`loss_of` over ``data`` in batches without gradients, the batches weighted by their
    number of roads; puts the model in eval mode (and gives ``data`` the model's inputs first)."""
    model.eval()
    data = with_model_inputs(data, model.cfg.features) if data and \
        data[0]["x"].size(1) != model.cfg.node_dim else data
    total, count = 0.0, 0
    with torch.no_grad():
        for i in range(0, len(data), cfg.batch_size):
            x, ei, ea, y = collate(data[i:i + cfg.batch_size])
            total += float(loss_of(model, x, ei, ea, y, cfg)) * y.numel()
            count += y.numel()
    return total / max(count, 1)


def train(data: list[Example], cfg: TrainConfig | None = None,
          log: bool = False) -> tuple[ValueChangeGNN, TrainHistory]:
    """Fit a model; returns the best-on-validation model and its :class:`TrainHistory`."""
    cfg = cfg or TrainConfig()
    if not data:
        raise InputError("no training examples")
    data = with_model_inputs(data, cfg.model.features)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(cfg.seed)
    order = rng.permutation(len(data))
    n_val = max(1, round(cfg.val_fraction * len(data))) if len(data) > 1 else 0
    val = [data[i] for i in order[:n_val]]
    tr = [data[i] for i in order[n_val:]] or val
    model = ValueChangeGNN(cfg.model)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=cfg.epochs)
    best, best_state, bad = float("inf"), copy.deepcopy(model.state_dict()), 0
    hist: TrainHistory = {"train": [], "val": [], "epochs": 0}
    t0 = time.perf_counter()
    for epoch in range(cfg.epochs):
        model.train()
        perm = rng.permutation(len(tr))
        run, cnt = 0.0, 0
        for i in range(0, len(tr), cfg.batch_size):
            x, ei, ea, y = collate([tr[j] for j in perm[i:i + cfg.batch_size]])
            loss = loss_of(model, x, ei, ea, y, cfg)
            opt.zero_grad()
            loss.backward()  # type: ignore[no-untyped-call]  # torch leaves Tensor.backward unannotated
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            opt.step()
            run += float(loss.detach()) * y.numel()
            cnt += y.numel()
        sched.step()
        v = evaluate(model, val, cfg) if val else run / cnt
        hist["train"].append(run / max(cnt, 1))
        hist["val"].append(v)
        hist["epochs"] = epoch + 1
        if log:
            print(f"epoch {epoch + 1:3d}  train {run / max(cnt, 1):.4f}  val {v:.4f}  "
                  f"{time.perf_counter() - t0:6.1f} s", flush=True)
        if v < best - 1e-5:
            best, best_state, bad = v, copy.deepcopy(model.state_dict()), 0
        else:
            bad += 1
            if bad >= cfg.patience:
                break
        if time.perf_counter() - t0 > cfg.seconds:
            break
    if not math.isfinite(best):  # (no epoch gave a finite loss: the weights are untrained)
        raise InputError(f"training diverged: no epoch gave a finite validation loss (the last "
                         f"{hist['val'][-1] if hist['val'] else float('nan'):g}); check the data "
                         f"or lower the learning rate ({cfg.lr:g})")
    model.load_state_dict(best_state)
    model.eval()
    hist["best_val"] = best
    hist["seconds"] = time.perf_counter() - t0
    return model, hist
