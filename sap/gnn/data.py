"""Training data for the value-change GNN (paper Sec. "Data Generation").

Each example is one UGV's start and goal on one graph in one belief: graphs from a *graph sampler*
(random Delaunay graphs of 10-60 vertices, :func:`delaunay_graph`; ``cosim train-gnn`` mixes in the
three environment families), beliefs in which a random share of the PBPs is already known, and
labels from :func:`sap.pruning.value_change` with M = 1000 samples, clipped at 0.  Generation is
seeded per shard and runs in parallel processes.

:func:`delaunay_graph` is the GNN's own training-graph generator, not a study environment: it has
no meaningful team (one placeholder UGV) and its blocking probabilities are spread for label variety.
The paper's environments are :mod:`networks.generators` (which ``sap`` may not import).

Files under the data folder: ``shard-XXXX.pt``, each a ``torch.save`` of a list of examples, an
example a dict of four plain tensors (``x``, ``edge_index``, ``edge_attr``, ``y``), read back with
``weights_only=True`` (nothing is unpickled as code); ``shards.json``, the JSON index
``{"shard-0000.pt": [shard_seed, count, samples], ...}`` that says which shards can be reused.
A shard or index that cannot be read is refused with InputError naming the file (the folder is a
cache: delete the file to regenerate it).
"""

from __future__ import annotations

import itertools
import json
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import torch
from scipy.spatial import Delaunay

from sap.errors import InputError
from sap.gnn.model import graph_tensors, load_tensor_file, node_features
from sap.graph import RoadGraph, build_graph
from sap.paths import BatchedPaths, dijkstra
from sap.processes import die_with_parent
from sap.pruning import value_change
from sap.scenario import Edge, Scenario, components
from sap.status import BLOCKED, OPEN, at_node

Example = dict[str, torch.Tensor]
#: the tensors of one example, as stored in a shard
EXAMPLE_KEYS = ("x", "edge_index", "edge_attr", "y")
INDEX = "shards.json"
_REGENERATE = "; delete it to regenerate the shard data"


def delaunay_graph(rng: np.random.Generator, n: int, side: float | None = None) -> Scenario:
    """A random planar road graph: ``n`` points, Delaunay edges with the longest ones dropped.

    The GNN's training graphs (see the module docstring); coordinates and lengths in metres.
    """
    side = side or 25.0 * np.sqrt(n)
    for _ in range(1000):
        xy = rng.uniform(0, side, size=(n, 2))
        tri = Delaunay(xy)
        pairs = sorted({(min(a, b), max(a, b)) for s in tri.simplices
                        for a, b in itertools.combinations((int(i) for i in s), 2)})
        lengths = np.array([np.hypot(*(xy[a] - xy[b])) for a, b in pairs])
        keep = [p for p, length in zip(pairs, lengths, strict=True)
                if length <= np.quantile(lengths, rng.uniform(0.75, 1.0))]
        if len(set(components(n, keep))) != 1:
            continue
        certain = rng.uniform(0.2, 0.6)
        edges = []
        for a, b in keep:
            p = 0.0 if rng.random() < certain else float(rng.uniform(0.05, 0.85))
            edges.append(Edge(a, b, float(np.hypot(*(xy[a] - xy[b]))), p))
        return Scenario(f"delaunay-{n}", [f"v{i}" for i in range(n)], xy, edges, [(0, 1)], [])
    raise RuntimeError("could not build a connected random graph")


#: draws one training graph from a generator
GraphSampler = Callable[[np.random.Generator], Scenario]
#: one shard to write: ``(shard_seed, count, path, samples, sampler)``
_ShardJob = tuple[int, int, str, int, GraphSampler]


def sample_delaunay(rng: np.random.Generator) -> Scenario:
    """The default graph sampler: a random Delaunay road graph of 10-60 vertices."""
    return delaunay_graph(rng, int(rng.integers(10, 61)))


def sample_example(rng: np.random.Generator, scn: Scenario, g: RoadGraph, paths: BatchedPaths,
                   samples: int = 1000) -> Example | None:
    """One labelled example on graph ``g``: a random partly known belief and a start/goal pair."""
    n = g.n_vertices
    world = rng.random(g.n_pbps) < g.pbp_p
    status = g.initial_status()
    known = rng.random(g.n_pbps) < rng.uniform(0.0, 0.5)
    status[known] = np.where(world[known], BLOCKED, OPEN)
    start, goal = (int(v) for v in rng.choice(n, size=2, replace=False))
    dist, _ = dijkstra(g, {start: 0.0}, status == BLOCKED, target=goal)
    if not np.isfinite(dist[goal]):
        return None
    vc = value_change(g, status, at_node(start), goal, rng, samples, paths)
    gt = graph_tensors(g, status)
    y = np.zeros(gt.road_pbp.size)
    has = gt.road_pbp >= 0
    y[has] = vc[gt.road_pbp[has]] / gt.scale
    return {"x": node_features(n, start, goal), "edge_index": gt.edge_index,
            "edge_attr": gt.edge_attr, "y": torch.tensor(y, dtype=torch.float32)}


def make_shard(seed: int, count: int, sampler: GraphSampler = sample_delaunay, per_graph: int = 4,
               samples: int = 1000) -> list[Example]:
    """``count`` examples, ``per_graph`` beliefs/robots per sampled graph, seeded by ``seed``."""
    rng = np.random.default_rng([seed, 4242])
    out: list[Example] = []
    while len(out) < count:
        scn = sampler(rng)
        g = build_graph(scn)
        paths = BatchedPaths(g)
        for _ in range(per_graph):
            ex = sample_example(rng, scn, g, paths, samples)
            if ex is not None:
                out.append(ex)
    return out[:count]


def save_shard(examples: list[Example], path: Path | str) -> None:
    """Write ``examples`` as plain tensors (a list of dicts), replacing ``path`` atomically."""
    path = Path(path)
    plain = [{k: ex[k].detach().cpu().contiguous() for k in EXAMPLE_KEYS} for ex in examples]
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    torch.save(plain, tmp)
    os.replace(tmp, path)


def load_shard(path: Path | str) -> list[Example]:
    """The examples of one shard (weights-only load); a file of any other layout is InputError."""
    data = load_tensor_file(path, _REGENERATE)
    ok = isinstance(data, list) and all(
        isinstance(ex, dict) and set(ex) == set(EXAMPLE_KEYS)
        and all(isinstance(v, torch.Tensor) for v in ex.values()) for ex in data)
    if not ok:
        raise InputError(f"{path}: not a shard of GNN examples (a list of dicts of the tensors "
                         f"{', '.join(EXAMPLE_KEYS)}){_REGENERATE}")
    examples: list[Example] = data
    return examples


def read_index(index_file: Path) -> dict[str, list[int]]:
    """The shard index ``{name: [shard_seed, count, samples]}``; {} when there is none."""
    if not index_file.exists():
        return {}
    try:
        index = json.loads(index_file.read_text())
    except OSError as exc:
        raise InputError(f"{index_file}: cannot read ({exc.strerror or exc})") from None
    except UnicodeDecodeError:
        raise InputError(f"{index_file}: not a text file{_REGENERATE}") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{index_file}: not valid JSON (line {exc.lineno} column {exc.colno}: "
                         f"{exc.msg}){_REGENERATE}") from None
    ok = isinstance(index, dict) and all(
        isinstance(k, str) and isinstance(v, list) and len(v) == 3
        and all(isinstance(x, int) and not isinstance(x, bool) for x in v)
        for k, v in index.items())
    if not ok:
        raise InputError(f"{index_file}: not a shard index (expected an object "
                         f'{{"shard-0000.pt": [shard_seed, count, samples], ...}}){_REGENERATE}')
    checked: dict[str, list[int]] = index
    return checked


def _write_index(index_file: Path, index: dict[str, list[int]]) -> None:
    tmp = index_file.with_name(f".{index_file.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(index, indent=1) + "\n")
    os.replace(tmp, index_file)


def _write_shard(args: _ShardJob) -> str:
    """Make and save one shard (a worker's job); returns its path."""
    seed, count, path, samples, sampler = args
    save_shard(make_shard(seed, count, sampler, samples=samples), path)
    return path


def generate_dataset(out_dir: Path | str, examples: int, seed: int, workers: int = 2,
                     shard_size: int = 250, samples: int = 1000,
                     sampler: GraphSampler = sample_delaunay) -> list[Path]:
    """Write ``examples`` examples as shards ``shard-XXXX.pt`` under ``out_dir``.

    A shard depends only on ``(seed, index, size, samples)``; shards already present under that
    name (listed in ``out_dir/shards.json`` with the same parameters) are reused, so an interrupted
    generation resumes.  Delete ``out_dir`` to regenerate everything.  A corrupt index is
    InputError.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    index_file = out / INDEX
    index = read_index(index_file)
    jobs: list[_ShardJob] = []
    paths = []
    for i in range(0, examples, shard_size):
        count = min(shard_size, examples - i)
        path = out / f"shard-{i // shard_size:04d}.pt"
        key = [seed * 100_003 + i // shard_size, count, samples]
        paths.append(path)
        if path.exists() and index.get(path.name) == key:
            continue
        jobs.append((key[0], count, str(path), samples, sampler))
    def done(job: _ShardJob) -> None:
        index[Path(job[2]).name] = [job[0], job[1], job[3]]
        _write_index(index_file, index)

    if workers <= 1:
        for j in jobs:
            _write_shard(j)
            done(j)
    else:
        with ProcessPoolExecutor(workers, initializer=die_with_parent,
                                 initargs=(os.getpid(),)) as pool:
            for j, _ in zip(jobs, pool.map(_write_shard, jobs), strict=True):
                done(j)
    return paths


def load_dataset(paths: list[Path]) -> list[Example]:
    """The examples of all ``paths`` (see :func:`load_shard`)."""
    data: list[Example] = []
    for p in paths:
        data += load_shard(p)
    return data
