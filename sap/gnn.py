"""SAP-LIAP's value-change predictor: a GATv2 network over the road graph (paper Sec. "GNN Structure").

Inputs for one UGV in one belief:
- node features ``[is_start, is_goal]`` per regular vertex;
- edge features ``[length / mean_length, p]`` per road, each road stored once (``u -> v``) and
  reversed inside :meth:`ValueChangeGNN.forward`; ``p`` is the belief's blocking probability: the
  prior for an unknown PBP, 0 for a road known open (or certain), 1 for one known blocked.

Architecture: linear encoders to ``d`` dimensions with ReLU; ``L`` GATv2 layers with edge features,
each followed by a residual connection and LayerNorm; an edge decoder MLP on
``[h_u, h_v, e_uv]`` evaluated in both orientations and averaged (so that swapping a road's
direction gives the same prediction), then Softplus.  Roads with ``p`` in {0, 1} are masked to
exactly 0.  The output is ``v_c / mean_length``; :func:`predict_value_change` returns metres.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn
from torch_geometric.nn import GATv2Conv

from sap.belief import BLOCKED, OPEN, UNKNOWN, UgvPos
from sap.graph import RoadGraph

WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2.pt"


@dataclass
class GNNConfig:
    """Model size: ``hidden`` = d, ``layers`` = L, ``heads`` attention heads per layer."""

    hidden: int = 64
    layers: int = 8
    heads: int = 4


class ValueChangeGNN(nn.Module):
    """GATv2 edge regressor of the value change ``v_c`` (in units of the mean road length)."""

    def __init__(self, cfg: GNNConfig | None = None) -> None:
        super().__init__()
        self.cfg = cfg or GNNConfig()
        d, heads = self.cfg.hidden, self.cfg.heads
        self.node_enc = nn.Linear(2, d)
        self.edge_enc = nn.Linear(2, d)
        self.convs = nn.ModuleList(
            GATv2Conv(d, d // heads, heads=heads, edge_dim=d, add_self_loops=False)
            for _ in range(self.cfg.layers))
        self.norms = nn.ModuleList(nn.LayerNorm(d) for _ in range(self.cfg.layers))
        self.decoder = nn.Sequential(nn.Linear(3 * d, d), nn.ReLU(), nn.Linear(d, d // 2),
                                     nn.ReLU(), nn.Linear(d // 2, 1))
        self.out = nn.Softplus()

    def forward(self, x: torch.Tensor, edge_index: torch.Tensor,
                edge_attr: torch.Tensor) -> torch.Tensor:
        """``(E,)`` predictions for ``E`` roads given once as ``edge_index`` ``(2, E)``."""
        n_e = edge_index.size(1)
        both = torch.cat([edge_index, edge_index.flip(0)], dim=1)
        e = torch.relu(self.edge_enc(torch.cat([edge_attr, edge_attr], dim=0)))
        h = torch.relu(self.node_enc(x))
        for conv, norm in zip(self.convs, self.norms, strict=True):
            h = norm(h + conv(h, both, e))
        e_sym = 0.5 * (e[:n_e] + e[n_e:])
        hu, hv = h[edge_index[0]], h[edge_index[1]]
        fwd = self.decoder(torch.cat([hu, hv, e_sym], dim=-1))
        rev = self.decoder(torch.cat([hv, hu, e_sym], dim=-1))
        pred = self.out(0.5 * (fwd + rev)).squeeze(-1)
        p = edge_attr[:, 1]
        return torch.where((p > 0) & (p < 1), pred, torch.zeros_like(pred))


@dataclass
class GraphTensors:
    """The per-belief tensors of one road graph (node features filled per robot)."""

    edge_index: torch.Tensor
    edge_attr: torch.Tensor
    scale: float
    road_pbp: np.ndarray  # (E,) PBP index of each road, -1 for roads without one


def graph_tensors(graph: RoadGraph, status: np.ndarray) -> GraphTensors:
    """Road list, edge features and length scale of ``graph`` under belief ``status``."""
    n = graph.n_vertices
    roads: list[tuple[int, int, float, float, int]] = []
    for a in range(n):
        for b, length in graph.adj[a]:
            if b < n and (a < b or not graph.has_edge(b, a)):  # each road once
                roads.append((a, b, length, 0.0, -1))
    for k in range(graph.n_pbps):
        u, v = (int(x) for x in graph.pbp_ends[k])
        st = status[k]
        p = graph.pbp_p[k] if st == UNKNOWN else (0.0 if st == OPEN else 1.0)
        roads.append((u, v, 2.0 * float(graph.pbp_half[k]), float(p), k))
    lengths = np.array([r[2] for r in roads])
    scale = float(lengths.mean()) if lengths.size else 1.0
    ei = torch.tensor([[r[0] for r in roads], [r[1] for r in roads]], dtype=torch.long)
    ea = torch.tensor([[r[2] / scale, r[3]] for r in roads], dtype=torch.float32)
    return GraphTensors(ei, ea.reshape(-1, 2), scale, np.array([r[4] for r in roads]))


def node_features(n: int, start: int, goal: int) -> torch.Tensor:
    x = torch.zeros(n, 2)
    x[start, 0] = 1.0
    x[goal, 1] = 1.0
    return x


def start_vertex(graph: RoadGraph, pos: UgvPos, status: np.ndarray) -> int:
    """The regular vertex a UGV's prediction starts from: where it is, or the nearer road end.

    A UGV on a PBP or inside a road is represented by the end of its road it is closest to (along
    the road) that it can still reach.
    """
    a, b, d = pos
    n = graph.n_vertices
    if b < 0 and a < n:
        return a
    if b < 0:  # standing on an open PBP: the nearer end is either
        return int(graph.pbp_ends[a - n][0])
    ends: list[tuple[float, int]] = []
    for node, off in ((a, d), (b, graph.length(a, b) - d)):
        if node < n:
            ends.append((off, node))
        else:  # a PBP: continue to its road's far end, unless it is blocked
            k = node - n
            if status[k] == BLOCKED:
                continue
            u, v = (int(x) for x in graph.pbp_ends[k])
            other = a if node == b else b
            far = v if other == u else u
            ends.append((off + float(graph.pbp_half[k]), far))
    return min(ends)[1] if ends else (a if a < n else int(graph.pbp_ends[a - n][0]))


class LIAPPredictor:
    """Loads the shipped weights once and predicts ``v_c`` per PBP (metres)."""

    def __init__(self, path: Path | str | None = None) -> None:
        path = Path(path) if path else WEIGHTS
        if not path.is_file():
            raise FileNotFoundError(f"GNN weights not found: {path} (cosim train-gnn makes them)")
        blob = torch.load(path, map_location="cpu", weights_only=False)
        self.model = ValueChangeGNN(GNNConfig(**blob["config"]))
        self.model.load_state_dict(blob["state_dict"])
        self.model.eval()
        self.meta = blob.get("meta", {})
        torch.set_num_threads(1)

    @torch.no_grad()
    def team_value_change(self, graph: RoadGraph, status: np.ndarray,
                          robots: list[tuple[UgvPos, int]]) -> np.ndarray:
        """``(K,)`` summed predicted ``v_c`` over ``robots`` = ``[(position, goal)]``, metres."""
        out = np.zeros(graph.n_pbps)
        if not robots or not (status == UNKNOWN).any():
            return out
        gt = graph_tensors(graph, status)
        n = graph.n_vertices
        xs = [node_features(n, start_vertex(graph, pos, status), goal) for pos, goal in robots]
        # one batched forward pass: the robots' copies of the graph side by side
        r = len(xs)
        x = torch.cat(xs, dim=0)
        ei = torch.cat([gt.edge_index + i * n for i in range(r)], dim=1)
        ea = gt.edge_attr.repeat(r, 1)
        pred = self.model(x, ei, ea).reshape(r, -1).sum(0).numpy() * gt.scale
        has = gt.road_pbp >= 0
        out[gt.road_pbp[has]] = pred[has]
        out[status != UNKNOWN] = 0.0
        return out


def save_weights(model: ValueChangeGNN, path: Path | str, meta: dict) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    torch.save({"config": asdict(model.cfg), "state_dict": model.state_dict(), "meta": meta}, path)
    Path(path).with_suffix(".json").write_text(json.dumps(meta, indent=1) + "\n")
