"""SAP-LIAP's value-change predictor: a GATv2 network over the road graph (paper Sec. "GNN Structure").

Inputs for one UGV in one belief:
- node features ``[is_start, is_goal]`` per regular vertex;
- edge features ``[length / mean_length, p]`` per road, each road stored once (``u -> v``) and
  reversed inside :meth:`ValueChangeGNN.forward`; ``p`` is the belief's blocking probability: the
  prior for an unknown PBP, 0 for a road known open (or certain), 1 for one known blocked;
- with ``features="paths"`` (an extension of the paper's inputs) the shortest-path features of
  :mod:`sap.gnn.features` are appended to both; they drive a one-way road (stored in its driving
  direction, :attr:`GraphTensors.oneway`) in that direction only;
- with ``features="cities"`` also the room below the Monte Carlo estimator's cost
  cap (:func:`sap.pruning.estimator_penalty`, in metres: the one input that is not scale-free;
  500 m on the paper's graphs, where the labels saturate past it, and none, ``inf``, on graphs
  with 64 PBPs or more, where the estimator is uncapped) and the detours of the optimistic route
  (see :mod:`sap.gnn.features`);
- with ``features="cities2"`` also the route-cut and detour-cut flags of
  :mod:`sap.gnn.features`; the uncapped estimator gives a route cut exactly 0, and so does the
  predictor;
- with ``features="cities3"`` also each road's route share, sampled slack and least
  sampled slack over :data:`~sap.gnn.features.ROUTE_SAMPLES` worlds drawn from the belief (how
  often, and how nearly, the road is on the UGV's shortest route);
- with ``features="cities4"`` (the default) also a small Monte Carlo estimate of the label itself:
  :func:`sap.pruning.value_change` over :data:`MC_SAMPLES` worlds of the belief, drawn from a
  generator seeded by the robot's start, its goal and the graph's size (:func:`mc_estimate`), as
  ``log1p(v / mean_length)`` and a flag ``v > 0``.  On a city that estimate is cheap (3-10 ms per
  robot on the districts of ``benchmarks/liap_eval.py``, since the uncapped estimator skips the
  worlds in which the robot cannot reach its goal) and ranks the roads better than any network
  trained on the earlier inputs; with ``residual`` the network corrects it.  It needs the graph
  and the belief, not only the tensors: the training shards carry it (key ``"mc"``).

Architecture: linear encoders to ``d`` dimensions with ReLU; ``L`` GATv2 layers with edge features,
each followed by a residual connection and LayerNorm; an edge decoder MLP on
``[h_u, h_v, e_uv]`` evaluated in both orientations and averaged (so that swapping a road's
direction gives the same prediction), then Softplus.  Roads with ``p`` in {0, 1} are masked to
exactly 0.  With ``gate`` the decoder has a second output, the logit of ``v_c > 0``, trained by
cross-entropy beside the Huber loss; at prediction time a rejected road's value is exactly 0 (the
Monte Carlo labels are 0 for almost half the unknown roads, and a regression alone ranks those
arbitrarily).  The output is ``v_c / mean_length``; :meth:`LIAPPredictor.team_value_change`
returns metres.

Files: weights and training shards are read with ``torch.load(weights_only=True)`` only
(:func:`load_tensor_file`), so a planted file cannot run code; they hold plain tensors, dicts,
lists, strings and numbers.  The weights file is ``{"config": dict, "state_dict": tensors,
"meta": dict}`` with ``meta`` also in a sidecar ``.json``.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import pickle
import pickletools
import sys
import tempfile
import warnings
import zipfile
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn
from torch_geometric.nn import GATv2Conv

from sapcosim.sap.errors import InputError
from sapcosim.sap.gnn.features import (
    CAP_EDGE_EXTRA,
    CAP_NODE_EXTRA,
    CUT_EDGE_EXTRA,
    EDGE_EXTRA,
    NODE_EXTRA,
    ROUTE_SAMPLES,
    SAMPLED_EDGE_EXTRA,
    path_features,
)
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.paths import BatchedPaths
from sapcosim.sap.pruning import estimator_penalty, value_change
from sapcosim.sap.status import BLOCKED, OPEN, UNKNOWN, UgvPos

WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2.pt"
#: the weights SAP-LIAP used before the city-trained ones (``reports/paper_table1`` and
#: ``reports/liap_vs_iap`` were made with them); select them with ``SAP_LIAP_WEIGHTS``
PAPER_WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2_paper.pt"
#: the weights shipped before those with the cut flags (inputs ``"cities"``): the SAP-LIAP rows of
#: ``reports/districts`` were made with them
CITIES_WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2_cities.pt"
#: the weights shipped before those with the sampled routes (inputs ``"cities2"``): the SAP-LIAP
#: rows of ``reports/table1`` and ``reports/team_grid`` were made with them
CITIES2_WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2_cities2.pt"
#: the weights shipped before those with the Monte Carlo input (inputs ``"cities3"``): the SAP-LIAP
#: rows of ``reports/liap_cities3_1ugv`` and ``reports/team5x3_settled`` were made with them
CITIES3_WEIGHTS = Path(__file__).parent / "weights" / "liap_gatv2_cities3.pt"
#: environment variable naming the weights file SAP-LIAP loads when none is given
WEIGHTS_ENV = "SAP_LIAP_WEIGHTS"
#: Predicted value changes below this (in units of the mean road length) count as exactly 0: the
#: Monte Carlo labels are clipped at 0 and the Softplus output never reaches it.
RESOLUTION = 0.02
#: A slack below this (in units of the route length) puts a road on the route (rounding).
ON_ROUTE = 1e-6


#: the worlds of the ``"cities4"`` inputs' own Monte Carlo estimate, per robot
MC_SAMPLES = 256
#: the road columns of that estimate (``log1p`` of it, and whether it is positive)
MC_EDGE_EXTRA = 2
#: the last entry of that estimate's generator seed (the others: graph size, start, goal)
MC_SEED = 1717

#: the input sets and their extra (vertex, road) columns beside the paper's two
_EXTRA = {"paper": (0, 0), "paths": (NODE_EXTRA, EDGE_EXTRA),
          "cities": (NODE_EXTRA + CAP_NODE_EXTRA, EDGE_EXTRA + CAP_EDGE_EXTRA),
          "cities2": (NODE_EXTRA + CAP_NODE_EXTRA, EDGE_EXTRA + CAP_EDGE_EXTRA + CUT_EDGE_EXTRA),
          "cities3": (NODE_EXTRA + CAP_NODE_EXTRA,
                      EDGE_EXTRA + CAP_EDGE_EXTRA + CUT_EDGE_EXTRA + SAMPLED_EDGE_EXTRA),
          "cities4": (NODE_EXTRA + CAP_NODE_EXTRA, EDGE_EXTRA + CAP_EDGE_EXTRA + CUT_EDGE_EXTRA
                      + SAMPLED_EDGE_EXTRA + MC_EDGE_EXTRA)}
#: the input sets that take the estimator's cost cap
CAPPED_INPUTS = ("cities", "cities2", "cities3", "cities4")
#: the input sets with the route-cut and detour-cut flags
CUT_INPUTS = ("cities2", "cities3", "cities4")
#: the input sets with the sampled routes
SAMPLED_INPUTS = ("cities3", "cities4")
#: the input sets with the Monte Carlo estimate (:func:`mc_estimate`)
MC_INPUTS = ("cities4",)
#: the road column of ``log1p`` of that estimate (the next one flags it positive)
MC_COLUMN = 2 + EDGE_EXTRA + CAP_EDGE_EXTRA + CUT_EDGE_EXTRA + SAMPLED_EDGE_EXTRA
#: the road column of the route-cut flag in the ``"cities2"`` inputs
ROUTE_CUT = 2 + EDGE_EXTRA + CAP_EDGE_EXTRA
FEATURES = tuple(_EXTRA)


@dataclass
class GNNConfig:
    """Model size: ``hidden`` = d, ``layers`` = L, ``heads`` attention heads per layer.

    ``features``: ``"paper"`` (the paper's inputs alone), ``"paths"`` (plus the shortest-path
    features of :mod:`sap.gnn.features`), ``"cities"`` (plus the room below the estimator's
    cost cap and the detours), ``"cities2"`` (plus the route-cut and detour-cut flags),
    ``"cities3"`` (plus the sampled routes) or ``"cities4"`` (plus a small Monte Carlo estimate,
    :func:`mc_estimate`).
    ``gate``: also predict whether ``v_c`` is positive at all
    (almost half of the Monte Carlo labels are exactly 0 on small graphs, most on cities).
    """

    hidden: int = 64
    layers: int = 4
    heads: int = 4
    features: str = "cities4"
    #: a second decoder output, the logit of ``v_c > 0``; predictions it rejects are exactly 0
    gate: bool = True
    #: with the ``"cities4"`` inputs (ignored with the others): the decoder corrects the Monte
    #: Carlo estimate (the prediction is ``softplus(estimate + decoder output)``) instead of
    #: predicting afresh
    residual: bool = True

    @property
    def node_dim(self) -> int:
        """Width of the model's vertex input (2, plus the path features, plus the room)."""
        return 2 + _EXTRA.get(self.features, (0, 0))[0]

    @property
    def edge_dim(self) -> int:
        """Width of the model's road input (2, plus the path features, plus the room)."""
        return 2 + _EXTRA.get(self.features, (0, 0))[1]


def _drop_template_files() -> None:
    """Remove the files torch-geometric writes its generated ``GATv2Conv`` methods to.

    Each process writes two (``propagate``, ``edge_updater``) into the temporary folder the first
    time it builds the layer, and never removes them: a batch of thousands of SAP-LIAP runs left
    thousands.  The modules are loaded by then (they stay in ``sys.modules``) and nothing here
    reads their source again, so the files can go at once."""
    tmp = Path(tempfile.gettempdir()).resolve()
    for name, module in list(sys.modules.items()):
        if not name.startswith(f"{GATv2Conv.__module__}_{GATv2Conv.__name__}_"):
            continue
        file = Path(getattr(module, "__file__", None) or "")
        if file.name.startswith(f"{name}_") and file.parent.resolve() == tmp:
            with contextlib.suppress(OSError):
                file.unlink()


class ValueChangeGNN(nn.Module):
    """GATv2 edge regressor of the value change ``v_c`` (in units of the mean road length)."""

    def __init__(self, cfg: GNNConfig | None = None) -> None:
        super().__init__()
        self.cfg = cfg or GNNConfig()
        d, heads = self.cfg.hidden, self.cfg.heads
        if self.cfg.features not in FEATURES:
            raise ValueError(f"unknown GNN features {self.cfg.features!r}")
        #: whether the decoder corrects the Monte Carlo input (``residual`` with those inputs)
        self.residual = self.cfg.residual and self.cfg.features in MC_INPUTS
        self.node_enc = nn.Linear(self.cfg.node_dim, d)
        self.edge_enc = nn.Linear(self.cfg.edge_dim, d)
        self.convs = nn.ModuleList(
            GATv2Conv(d, d // heads, heads=heads, edge_dim=d, add_self_loops=False)
            for _ in range(self.cfg.layers))
        _drop_template_files()
        self.norms = nn.ModuleList(nn.LayerNorm(d) for _ in range(self.cfg.layers))
        self.decoder = nn.Sequential(nn.Linear(3 * d, d), nn.ReLU(), nn.Linear(d, d // 2),
                                     nn.ReLU(), nn.Linear(d // 2, 2 if self.cfg.gate else 1))
        self.out = nn.Softplus()

    def forward(self, x: torch.Tensor, edge_index: torch.Tensor, edge_attr: torch.Tensor,
                with_gate: bool = False) -> torch.Tensor | tuple[torch.Tensor, torch.Tensor]:
        """``(E,)`` predictions for ``E`` roads given once as ``edge_index`` ``(2, E)``.

        ``with_gate``: also return the ``(E,)`` logits of ``v_c > 0`` (zeros without a gate);
        the predictions themselves are never gated here.
        """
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
        both_dirs = 0.5 * (fwd + rev)
        raw = both_dirs[:, 0]
        if self.residual:
            raw = raw + torch.expm1(edge_attr[:, MC_COLUMN])
        pred = self.out(raw)
        p = edge_attr[:, 1]
        uncertain = (p > 0) & (p < 1)
        pred = torch.where(uncertain, pred, torch.zeros_like(pred))
        if not with_gate:
            return pred
        logit = both_dirs[:, 1] if self.cfg.gate else torch.zeros_like(pred)
        return pred, logit


@dataclass
class GraphTensors:
    """The per-belief tensors of one road graph (node features filled per robot)."""

    edge_index: torch.Tensor
    edge_attr: torch.Tensor
    scale: float
    road_pbp: NDArray[np.int64]  # (E,) PBP index of each road, -1 for roads without one
    #: (E,) roads drivable only from edge_index[0] to edge_index[1]
    oneway: NDArray[np.bool_] = field(default_factory=lambda: np.zeros(0, dtype=bool))


def _pbp_oneway(graph: RoadGraph) -> NDArray[np.bool_]:
    """``(K,)`` whether each PBP's road is one-way (all False where the graph cannot say so)."""
    flags = getattr(graph, "pbp_oneway", None)
    if flags is None or len(flags) != graph.n_pbps:
        return np.zeros(graph.n_pbps, dtype=bool)
    return np.asarray(flags, dtype=bool)


def graph_tensors(graph: RoadGraph, status: NDArray[np.int8]) -> GraphTensors:
    """Road list, edge features and length scale of ``graph`` under belief ``status``.

    Each road appears once, ``u -> v``; a one-way road in its driving direction (``oneway``).
    """
    n = graph.n_vertices
    roads: list[tuple[int, int, float, float, int, bool]] = []
    for a in range(n):
        for b, length in graph.adj[a]:
            if b < n and (a < b or not graph.has_edge(b, a)):  # each road once
                roads.append((a, b, length, 0.0, -1, not graph.has_edge(b, a)))
    pbp_oneway = _pbp_oneway(graph)
    for k in range(graph.n_pbps):
        u, v = (int(x) for x in graph.pbp_ends[k])
        st = status[k]
        p = graph.pbp_p[k] if st == UNKNOWN else (0.0 if st == OPEN else 1.0)
        roads.append((u, v, 2.0 * float(graph.pbp_half[k]), float(p), k, bool(pbp_oneway[k])))
    # the columns as arrays (no tensor built from nested lists)
    cols: list[tuple[Any, ...]] = list(zip(*roads, strict=True)) if roads else [()] * 6
    src, dst, road_pbp = (np.array(cols[i], dtype=np.int64) for i in (0, 1, 4))
    lengths, p_col = (np.array(cols[i], dtype=np.float64) for i in (2, 3))
    scale = float(lengths.mean()) if lengths.size else 1.0
    ei = torch.from_numpy(np.stack([src, dst]))
    ea = torch.from_numpy(np.stack([lengths / scale, p_col], axis=1).astype(np.float32))
    return GraphTensors(ei, ea.reshape(-1, 2), scale, road_pbp, np.array(cols[5], dtype=bool))


def node_features(n: int, start: int, goal: int) -> torch.Tensor:
    """The paper's ``(n, 2)`` vertex features ``[is_start, is_goal]`` of one robot."""
    x = torch.zeros(n, 2)
    x[start, 0] = 1.0
    x[goal, 1] = 1.0
    return x


def model_inputs(features: str, x: torch.Tensor, edge_index: torch.Tensor,
                 edge_attr: torch.Tensor,
                 oneway: NDArray[np.bool_] | torch.Tensor | None = None,
                 penalty: float | None = None,
                 mc: NDArray[np.floating[Any]] | torch.Tensor | None = None
                 ) -> tuple[torch.Tensor, torch.Tensor]:
    """The model's ``(x, edge_attr)`` from the paper's inputs of one robot's graph.

    ``x`` = ``[is_start, is_goal]``, ``edge_attr`` = ``[length, p]``; with ``"paths"`` the
    shortest-path features are appended (``p`` stays column 1, the mask), computed with the
    one-way roads ``oneway`` (``(E,)``, None: every road two-way) driven in their direction only;
    with ``"cities"`` also the room below the cost cap ``penalty`` (in the unit of the lengths in
    ``edge_attr``, required); with ``"cities2"`` also the cut flags; with ``"cities3"`` also the
    sampled routes; with ``"cities4"`` also the Monte Carlo estimate ``mc`` (``(E,)`` per road, in
    units of the mean road length, :func:`mc_estimate`; required).
    """
    if features == "paper":
        return x, edge_attr
    start = int(torch.argmax(x[:, 0]))
    goal = int(torch.argmax(x[:, 1]))
    ea = edge_attr.numpy()
    ow = None if oneway is None else np.asarray(oneway, dtype=bool)
    if features in CAPPED_INPUTS and penalty is None:
        raise ValueError(f'the "{features}" inputs need the cost cap (penalty)')
    if features in MC_INPUTS and mc is None:
        raise ValueError(f'the "{features}" inputs need the Monte Carlo estimate (mc)')
    node, edge = path_features(x.size(0), edge_index.numpy(), ea[:, 0].astype(float),
                               ea[:, 1].astype(float), start, goal, ow,
                               penalty if features in CAPPED_INPUTS else None,
                               cuts=features in CUT_INPUTS,
                               samples=ROUTE_SAMPLES if features in SAMPLED_INPUTS else 0)
    cols = [edge_attr, torch.from_numpy(edge)]
    if features in MC_INPUTS:
        v = torch.as_tensor(np.asarray(mc, dtype=np.float32)).reshape(-1, 1)
        cols.append(torch.cat([torch.log1p(torch.clamp(v, min=0.0)), (v > 0).float()], dim=1))
    return torch.cat([x, torch.from_numpy(node)], dim=1), torch.cat(cols, dim=1)


def mc_value_change(graph: RoadGraph, status: NDArray[np.int8], pos: UgvPos, goal: int,
                    paths: BatchedPaths | None = None) -> NDArray[np.float64]:
    """``(K,)`` the ``"cities4"`` inputs' Monte Carlo value change of every PBP (metres) for one
    robot at ``pos``.

    :func:`sap.pruning.value_change` (capped or not as the graph says) over :data:`MC_SAMPLES`
    worlds from a generator seeded by the graph's size, the robot's start vertex
    (:func:`start_vertex`), its goal and :data:`MC_SEED`: the same belief always gets the same
    estimate, independent of any generator of the caller's (the training labels are drawn apart
    from it).
    """
    start = start_vertex(graph, pos, status)
    rng = np.random.default_rng([graph.n_vertices, start, goal, MC_SEED])
    return value_change(graph, status, pos, goal, rng, MC_SAMPLES, paths)


def mc_estimate(graph: RoadGraph, status: NDArray[np.int8], pos: UgvPos, goal: int,
                gt: GraphTensors, paths: BatchedPaths | None = None) -> NDArray[np.float32]:
    """``(E,)`` :func:`mc_value_change` on each road of ``gt`` (in units of its mean road length,
    0 on roads without a PBP), as the ``"cities4"`` inputs take it."""
    vc = mc_value_change(graph, status, pos, goal, paths)
    out = np.zeros(gt.road_pbp.size, dtype=np.float32)
    has = gt.road_pbp >= 0
    out[has] = vc[gt.road_pbp[has]] / gt.scale
    return out


def start_vertex(graph: RoadGraph, pos: UgvPos, status: NDArray[np.int8]) -> int:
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


def _pickle_names_code(path: Path | str) -> bool:
    """Whether ``path`` is a plain pickle (not torch's archive) that names a class or function:
    read opcode by opcode (:mod:`pickletools`), nothing is unpickled."""
    try:
        with open(path, "rb") as f:
            return any(op.name in ("GLOBAL", "STACK_GLOBAL", "INST", "OBJ", "REDUCE")
                       for op, _, _ in pickletools.genops(f))
    except Exception:  # (not a pickle stream at all: corrupt or another format)
        return False


def load_tensor_file(path: Path | str, hint: str = "") -> Any:
    """``torch.load(path, weights_only=True)``; a file that is not plain tensors is InputError.

    Nothing in the file is ever unpickled as code: a pickle that names any class or function
    beyond torch's tensor allow-list is refused.  ``hint`` is appended to the one-line message.
    """
    reason = "not a readable torch tensor file (corrupt, truncated or another format)"
    try:
        with warnings.catch_warnings():  # (torch warns of a plain pickle's protocol first)
            warnings.simplefilter("ignore")
            return torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        # a torch.save archive, or a pickle naming a class or function: code that was refused
        if ("GLOBAL" in str(exc) or "allowlisted" in str(exc) or zipfile.is_zipfile(path)
                or _pickle_names_code(path)):
            reason = "not a plain tensor file (refused to unpickle code)"
    except OSError as exc:
        reason = f"cannot read ({exc.strerror or exc})"
    except Exception:  # torch raises many types for a corrupt or truncated file
        pass
    raise InputError(f"{path}: {reason}{hint}")


def _check_weights(path: Path,
                   blob: Any) -> tuple[GNNConfig, dict[str, torch.Tensor], dict[str, Any]]:
    """The config, state dict and metadata of a loaded weights file, or InputError."""
    bad = f"{path}: not a GNN weights file (expected config, state_dict and meta)"
    if not isinstance(blob, dict) or not isinstance(blob.get("config"), dict) \
            or not isinstance(blob.get("state_dict"), dict) \
            or not isinstance(blob.get("meta", {}), dict):
        raise InputError(bad)
    state = blob["state_dict"]
    if not all(isinstance(k, str) and isinstance(v, torch.Tensor) for k, v in state.items()):
        raise InputError(bad)
    known = {f.name for f in fields(GNNConfig)}
    unknown = sorted(str(k) for k in blob["config"] if k not in known)
    if unknown:
        raise InputError(f"{path}: unknown GNN config keys {unknown}")
    # weights saved before the feature option existed use the paper's inputs
    # (and before the Monte Carlo input, no residual)
    cfg = GNNConfig(**{"features": "paper", "gate": False, "residual": False, **blob["config"]})
    for key in ("hidden", "layers", "heads"):
        value = getattr(cfg, key)
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise InputError(f"{path}: GNN config {key} must be an integer >= 1, not {value!r}")
    if cfg.hidden % cfg.heads:
        raise InputError(f"{path}: GNN config hidden ({cfg.hidden}) must be a multiple of heads "
                         f"({cfg.heads})")
    for name, tensor in state.items():  # (NaN weights planned on NaN value changes)
        if tensor.is_floating_point() and not bool(torch.isfinite(tensor).all()):
            raise InputError(f"{path}: weight {name} holds a number that is not finite")
    return cfg, state, blob.get("meta", {})


def on_a_route(edge_attr: NDArray[np.floating[Any]]) -> NDArray[np.bool_]:
    """``(E,)`` the uncertain roads that the ``"cities"`` inputs ``edge_attr`` put on the UGV's
    optimistic route or on a detour of it (:mod:`sap.gnn.features`) with room below the cost cap.

    The Monte Carlo estimator gives such a road a positive value whenever a sampled world has its
    route open up to it; on city graphs this is almost exactly the set of roads with a value, and
    :meth:`LIAPPredictor.team_value_change` never sets them to 0.
    """
    p = edge_attr[:, 1]
    route = (edge_attr[:, 2] < ON_ROUTE) & (edge_attr[:, 2 + EDGE_EXTRA] > 0.0)
    detour = (edge_attr[:, 3 + EDGE_EXTRA] < ON_ROUTE) & (edge_attr[:, 4 + EDGE_EXTRA] > 0.0)
    out: NDArray[np.bool_] = (p > 0.0) & (p < 1.0) & (route | detour)
    return out


def _group_max(graph: RoadGraph, per: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(R, K)`` per-robot values with each hazard group's PBPs given the largest of them.

    The Monte Carlo estimator blocks a hazard group (the two carriageways of a divided road, say)
    as a whole; a UGV drives one of them, so the group is worth about what its best PBP is worth.
    A graph whose PBPs share no hazard is returned as it is.
    """
    if not getattr(graph, "grouped", False):
        return per
    groups = np.asarray(graph.pbp_group, dtype=np.int64)
    best = np.zeros((per.shape[0], int(groups.max()) + 1))
    np.maximum.at(best, (np.arange(per.shape[0])[:, None], groups[None, :]), per)
    grouped: NDArray[np.float64] = best[:, groups]
    return grouped


def weights_file(path: Path | str | None = None) -> Path:
    """The weights file SAP-LIAP loads: ``path``, else the file ``$SAP_LIAP_WEIGHTS`` names, else
    the shipped one."""
    return Path(path) if path else Path(os.environ.get(WEIGHTS_ENV) or WEIGHTS)


def weights_record(path: Path | str | None = None) -> dict[str, str]:
    """``{"file", "sha256"}`` of the weights :func:`weights_file` names (what a run folder records,
    so that its SAP-LIAP rows can be told from those of other weights); a file that is missing
    records ``"sha256": "missing"``."""
    file = weights_file(path).resolve()
    try:
        digest = hashlib.sha256(file.read_bytes()).hexdigest()
    except OSError:
        digest = "missing"
    return {"file": str(file), "sha256": digest}


class LIAPPredictor:
    """Loads the weights once (``path``, else the file ``$SAP_LIAP_WEIGHTS`` names, else the
    shipped ones) and predicts ``v_c`` per PBP (metres)."""

    def __init__(self, path: Path | str | None = None) -> None:
        path = weights_file(path)
        if not path.is_file():
            raise FileNotFoundError(f"GNN weights not found: {path} (cosim train-gnn makes them)")
        cfg, state, meta = _check_weights(path, load_tensor_file(path))
        try:
            self.model = ValueChangeGNN(cfg)
            self.model.load_state_dict(state)
        except (ValueError, TypeError, RuntimeError) as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise InputError(f"{path}: the weights do not fit their model config ({first})") \
                from None
        self.model.eval()
        self.meta = meta
        #: the batched paths of the last graph an estimate was made on (``"cities4"`` inputs)
        self._paths: tuple[RoadGraph, BatchedPaths] | None = None
        torch.set_num_threads(1)

    def _paths_of(self, graph: RoadGraph, paths: BatchedPaths | None) -> BatchedPaths:
        """``paths`` where given, else those of ``graph``, built once while it is the last one."""
        if paths is not None:
            return paths
        if self._paths is None or self._paths[0] is not graph:
            self._paths = (graph, BatchedPaths(graph))
        return self._paths[1]

    def team_value_change(self, graph: RoadGraph, status: NDArray[np.int8],
                          robots: list[tuple[UgvPos, int]],
                          paths: BatchedPaths | None = None) -> NDArray[np.float64]:
        """``(K,)`` summed predicted ``v_c`` over ``robots`` = ``[(position, goal)]``, metres."""
        total: NDArray[np.float64] = self.robot_value_change(graph, status, robots, paths).sum(0)
        return total

    @torch.no_grad()
    def robot_value_change(self, graph: RoadGraph, status: NDArray[np.int8],
                           robots: list[tuple[UgvPos, int]],
                           paths: BatchedPaths | None = None) -> NDArray[np.float64]:
        """``(R, K)`` predicted ``v_c`` of each of ``robots`` = ``[(position, goal)]``, metres
        (one batched pass; 0 for known PBPs).  ``paths``: the graph's batched paths, for the
        ``"cities4"`` inputs' estimate (built here, once per graph, where not given)."""
        out = np.zeros((len(robots), graph.n_pbps))
        if not robots or not (status == UNKNOWN).any():
            return out
        gt = graph_tensors(graph, status)
        n = graph.n_vertices
        feats = self.model.cfg.features
        bp = self._paths_of(graph, paths) if feats in MC_INPUTS else None
        inputs = [model_inputs(feats, node_features(n, start_vertex(graph, pos, status), goal),
                               gt.edge_index, gt.edge_attr, gt.oneway,
                               estimator_penalty(graph) / gt.scale,
                               mc_estimate(graph, status, pos, goal, gt, bp)
                               if feats in MC_INPUTS else None) for pos, goal in robots]
        # one batched forward pass: the robots' copies of the graph side by side
        r = len(inputs)
        x = torch.cat([xi for xi, _ in inputs], dim=0)
        ei = torch.cat([gt.edge_index + i * n for i in range(r)], dim=1)
        ea = torch.cat([ai for _, ai in inputs], dim=0)
        pred, logit = self.model(x, ei, ea, with_gate=True)
        # the labels are clipped at 0: a prediction the gate rejects, or below the resolution,
        # means "no change"
        zero = (pred < RESOLUTION) | (logit < 0) if self.model.cfg.gate else pred < RESOLUTION
        if feats in CAPPED_INPUTS:
            # a road on the route or on a detour below the cap is worth something (see
            # on_a_route): never "no change", at least the resolution; the inputs with a Monte
            # Carlo estimate know better (where that estimate is 0, most such roads are worth 0)
            sure = torch.from_numpy(on_a_route(ea.numpy()) if feats not in MC_INPUTS
                                    else np.zeros(ea.shape[0], dtype=bool))
            if feats in CUT_INPUTS and not np.isfinite(estimator_penalty(graph)):
                # ... except a route cut, which the uncapped estimator values at exactly 0 (from a
                # vertex; a UGV inside a road may still turn back)
                cut = torch.from_numpy(np.concatenate(
                    [(ai[:, ROUTE_CUT] > 0.5).numpy() & (pos[1] < 0 and pos[0] < n)
                     for (_, ai), (pos, _) in zip(inputs, robots, strict=True)]))
                sure &= ~cut
                zero |= cut
            zero &= ~sure
            pred = torch.where(sure, torch.clamp(pred, min=RESOLUTION), pred)
        pred = torch.where(zero, torch.zeros_like(pred), pred).reshape(r, -1).numpy()
        has = gt.road_pbp >= 0
        per = np.zeros((r, graph.n_pbps))
        per[:, gt.road_pbp[has]] = pred[:, has] * gt.scale
        grouped: NDArray[np.float64] = _group_max(graph, per)
        grouped[:, status != UNKNOWN] = 0.0
        return grouped


def save_weights(model: ValueChangeGNN, path: Path | str, meta: dict[str, Any]) -> None:
    """Write the weights (plain tensors and JSON-able dicts, see :func:`load_tensor_file`).

    ``meta`` goes through JSON first, so that only plain types reach the file (``torch.__version__``
    is a ``str`` subclass that a weights-only load refuses); both files are replaced atomically.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(meta, indent=1) + "\n"
    blob = {"config": asdict(model.cfg), "state_dict": model.state_dict(),
            "meta": json.loads(text)}
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    torch.save(blob, tmp)
    os.replace(tmp, path)
    side = path.with_suffix(".json")
    tmp = side.with_name(f".{side.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, side)
