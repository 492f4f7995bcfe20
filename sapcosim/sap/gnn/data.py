"""Training data for the value-change GNN (paper Sec. "Data Generation").

Each example is one UGV's start and goal on one graph in one belief: graphs from a *graph sampler*
(random Delaunay graphs of 10-60 vertices, :func:`delaunay_graph`; ``cosim train-gnn`` mixes in the
three environment families), beliefs in which a random share of the PBPs is already known, and
labels from :func:`sap.pruning.value_change` with M = 1000 samples, clipped at 0.  Generation is
seeded per shard and runs in parallel processes.

:func:`delaunay_graph` is the GNN's own training-graph generator, not a study environment: it has
no meaningful team (one placeholder UGV) and its blocking probabilities are spread for label variety.
The paper's environments are :mod:`networks.generators` (which ``sap`` may not import).

:func:`street_graph` is the second training family, city-like street networks of 100-400 junctions
(``cosim train-gnn`` adds them to the mixture, see :mod:`cosim.gnn_pipeline`).

Files under the data folder: ``shard-XXXX.pt`` (and ``city-XXXX.pt`` for the street networks), each
a ``torch.save`` of a list of examples, an example a dict of plain tensors (``x``, ``edge_index``,
``edge_attr``, ``y``, ``penalty``: the estimator's cost cap in units of the mean road length, shape
``(1,)``, ``inf`` where the labels are uncapped (graphs with 64 PBPs or more,
:func:`sap.pruning.estimator_penalty`; layout 3 on), ``oneway``, the one-way roads, on
graphs that have any, and ``mc``, the ``"cities4"`` inputs' Monte Carlo estimate per road
(:func:`sap.gnn.model.mc_estimate`; layout 4 on)), read back with ``weights_only=True``
(nothing is unpickled as code);
``shards.json``, the JSON index ``{"shard-0000.pt": [shard_seed, count, samples, layout], ...}``
that says which shards can be reused (``layout`` is :data:`LAYOUT`; an entry of another layout,
or without one, from before the layout had ``penalty``, is regenerated).
A shard or index that cannot be read is refused with InputError naming the file (the folder is a
cache: delete the file to regenerate it).
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import signal
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import Delaunay

from sapcosim.sap.errors import InputError
from sapcosim.sap.gnn.model import graph_tensors, load_tensor_file, mc_estimate, node_features
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.paths import BatchedPaths, dijkstra
from sapcosim.sap.processes import die_with_parent
from sapcosim.sap.pruning import estimator_penalty, value_change
from sapcosim.sap.scenario import Edge, Scenario, components
from sapcosim.sap.status import BLOCKED, OPEN, at_node

Example = dict[str, torch.Tensor]
#: the tensors every example has, as stored in a shard
EXAMPLE_KEYS = ("x", "edge_index", "edge_attr", "y")
#: tensors an example may have as well (see the module docstring)
OPTIONAL_KEYS = ("penalty", "oneway", "mc")
#: the layout of the examples this version writes (the index's fourth number)
LAYOUT = 4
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


def _strongly_connected(n: int, edges: list[Edge]) -> bool:
    """Whether every vertex can drive to every other (one-way roads forward only)."""
    src = [e.u for e in edges] + [e.v for e in edges if not e.oneway]
    dst = [e.v for e in edges] + [e.u for e in edges if not e.oneway]
    mat = csr_matrix((np.ones(len(src)), (src, dst)), shape=(n, n))
    count, _ = connected_components(mat, directed=True, connection="strong")
    return int(count) == 1


class StreetRoad(NamedTuple):
    """What a hazard model may know of one road of :func:`street_graph` (distances in metres).

    ``line``: the street line it belongs to (``("h", row)`` / ``("v", column)``), None for a
    diagonal or a dead-end stub; ``stub``: a dead-end stub; ``bridge``: it crosses the river;
    ``water_m``: distance of its midpoint to the river (inf without one); ``oneway``.
    """

    line: tuple[str, int] | None
    stub: bool
    bridge: bool
    water_m: float
    oneway: bool


#: a hazard model of :func:`street_graph`: p of every road (0 = certain) from the roads
StreetHazard = Callable[[np.random.Generator, list[StreetRoad]], list[float]]


def street_graph(rng: np.random.Generator, n: int, oneway_hazard: bool = False,
                 hazard: StreetHazard | None = None) -> Scenario:
    """A random city-like street network of about ``n`` junctions (a GNN training graph).

    Unlike :func:`delaunay_graph` (mean degree about 5) it has the make-up of the imported city
    districts: about 1.3-1.5 roads per junction, a quarter of the junctions dead ends, three- and
    four-way crossings, short links beside long roads, one-way streets.  A jittered street grid
    (blocks of 50-150 m, anisotropic) loses 10-35% of its streets and gains a few diagonals; with
    probability 1/2 a river (40-150 m wide) crosses it with 1-4 bridges; 0-10% of the streets get
    an extra junction part-way along; dead-end stubs are added; whole street lines (10-80% of them)
    become one-way in one direction, road by road as long as every junction can still reach every
    other.  Hazard: bridges p ~ U(0.3, 0.8); of the other two-way roads a share U(0.1, 0.6) is certain and
    the rest has p ~ U(0.08, 0.3) (60%) or U(0.3, 0.75); one-way roads are certain, unless
    ``oneway_hazard``: then they are drawn as the two-way roads are (the imported districts have
    uncertain one-way streets).  ``hazard``: another hazard model, given the roads as
    :class:`StreetRoad` (``oneway_hazard`` is then ignored).  Coordinates and lengths in metres (a
    road 0-15% longer than the straight line).
    """
    stub_share = rng.uniform(0.1, 0.35)
    split_share = rng.uniform(0.0, 0.1)
    grid = max(9.0, n / (1.0 + stub_share + 1.3 * split_share))
    aspect = rng.uniform(0.5, 2.0)
    rows = int(max(3, round(np.sqrt(grid * aspect))))
    cols = int(max(3, round(grid / rows)))
    dx = rng.uniform(50.0, 150.0)
    dy = dx * rng.uniform(0.6, 1.6)
    ii, jj = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    xy = np.stack([jj.ravel() * dx, ii.ravel() * dy], axis=1).astype(float)
    xy += rng.normal(0.0, 0.12 * min(dx, dy), size=xy.shape)

    def at(i: int, j: int) -> int:
        return i * cols + j

    # streets: (u, v, line) with line = ("h", row) / ("v", column) / None (a diagonal)
    streets: list[tuple[int, int, tuple[str, int] | None]] = []
    for i in range(rows):
        for j in range(cols):
            if j + 1 < cols:
                streets.append((at(i, j), at(i, j + 1), ("h", i)))
            if i + 1 < rows:
                streets.append((at(i, j), at(i + 1, j), ("v", j)))
    diagonal = rng.uniform(0.0, 0.08)
    for i in range(rows - 1):
        for j in range(cols - 1):
            if rng.random() < diagonal:
                a, b = ((at(i, j), at(i + 1, j + 1)) if rng.random() < 0.5
                        else (at(i, j + 1), at(i + 1, j)))
                streets.append((a, b, None))
    drop = rng.uniform(0.1, 0.35)
    streets = [st for st in streets if rng.random() >= drop]
    bridges: set[tuple[int, int]] = set()
    river: tuple[float, float] | None = None
    if rng.random() < 0.5 and rows >= 4:
        cut = int(rng.integers(rows // 3, max(rows // 3 + 1, 2 * rows // 3)))  # between cut, cut+1
        crossing = [st for st in streets if (st[0] // cols <= cut) != (st[1] // cols <= cut)]
        keep: list[int] = [int(k) for k in rng.choice(
            len(crossing), size=min(len(crossing), int(rng.integers(1, 5))), replace=False)
        ] if crossing else []
        bridges = {crossing[int(k)][:2] for k in keep}
        streets = [st for st in streets if st not in crossing or st[:2] in bridges]
        width = rng.uniform(40.0, 150.0)
        xy[ii.ravel() > cut, 1] += width
        river = ((cut + 0.5) * dy + 0.5 * width, 0.5 * width)  # its middle (y) and half-width
    # the largest connected part only
    labels = np.array(components(len(xy), [(a, b) for a, b, _ in streets]))
    big = int(np.bincount(labels).argmax())
    keep_v = np.flatnonzero(labels == big)
    new = {int(v): i for i, v in enumerate(keep_v)}
    pts = [xy[v] for v in keep_v]
    roads = [(new[a], new[b], line, (a, b) in bridges) for a, b, line in streets
             if labels[a] == big and labels[b] == big]
    # junctions part-way along some streets (not on bridges), then dead-end stubs
    split: list[tuple[int, int, tuple[str, int] | None, bool]] = []
    for a, b, line, bridge in roads:
        if not bridge and rng.random() < split_share:
            t = rng.uniform(0.1, 0.9)
            pts.append(pts[a] + t * (pts[b] - pts[a]))
            m = len(pts) - 1
            split += [(a, m, line, False), (m, b, line, False)]
        else:
            split.append((a, b, line, bridge))
    roads = split
    n_streets = len(roads)
    for v in rng.choice(len(keep_v), size=round(stub_share * len(keep_v)), replace=False):
        angle = rng.uniform(0.0, 2 * np.pi)
        pts.append(pts[int(v)] + rng.uniform(0.3, 1.0) * dx * np.array([np.cos(angle),
                                                                        np.sin(angle)]))
        roads.append((int(v), len(pts) - 1, None, False))
    pos = np.array(pts)
    lengths = [float(np.hypot(*(pos[a] - pos[b]))) * rng.uniform(1.0, 1.15) for a, b, _, _ in roads]
    # one-way street lines (each in one direction), a road at a time while the network stays
    # strongly connected
    lines = sorted({line for _, _, line, bridge in roads if line is not None and not bridge})
    share = rng.uniform(0.1, 0.8)
    forward = {line: bool(rng.random() < 0.5) for line in lines if rng.random() < share}
    degree = np.bincount([x for a, b, _, _ in roads for x in (a, b)], minlength=len(pos))
    edges = [Edge(a, b, length, 0.0) for (a, b, _, _), length in zip(roads, lengths, strict=True)]
    candidates = [i for i, (a, b, line, bridge) in enumerate(roads)
                  if line in forward and not bridge and min(degree[a], degree[b]) > 1]
    for i in rng.permutation(len(candidates)):
        k = candidates[int(i)]
        a, b, line, _ = roads[k]
        u, v = (a, b) if line is not None and forward[line] else (b, a)
        trial = [*edges[:k], Edge(u, v, lengths[k], 0.0, True), *edges[k + 1:]]
        if _strongly_connected(len(pos), trial):
            edges = trial
    if hazard is not None:
        mids = [0.5 * (pos[e.u] + pos[e.v]) for e in edges]
        water = [max(0.0, abs(float(m[1]) - river[0]) - river[1]) if river else float("inf")
                 for m in mids]
        info = [StreetRoad(line, k >= n_streets, bridge, w, e.oneway)
                for k, ((_, _, line, bridge), w, e) in enumerate(zip(roads, water, edges,
                                                                      strict=True))]
        probs = hazard(rng, info)
    else:
        certain = rng.uniform(0.1, 0.6)
        probs = []
        for e, (_, _, _, bridge) in zip(edges, roads, strict=True):
            if bridge:
                p = float(rng.uniform(0.3, 0.8))
            elif (e.oneway and not oneway_hazard) or rng.random() < certain:
                p = 0.0
            else:
                p = float(rng.uniform(0.08, 0.3) if rng.random() < 0.6
                          else rng.uniform(0.3, 0.75))
            probs.append(p)
    hazard_edges = [Edge(e.u, e.v, e.length, round(float(p), 4), e.oneway)
                    for e, p in zip(edges, probs, strict=True)]
    return Scenario(f"streets-{len(pos)}", [f"v{i}" for i in range(len(pos))], pos, hazard_edges,
                    [(0, 1)], [])


#: draws one training graph from a generator
GraphSampler = Callable[[np.random.Generator], Scenario]
#: one shard to write: ``(shard_seed, count, path, samples, sampler)``
_ShardJob = tuple[int, int, str, int, GraphSampler]


def sample_delaunay(rng: np.random.Generator) -> Scenario:
    """The default graph sampler: a random Delaunay road graph of 10-60 vertices."""
    return delaunay_graph(rng, int(rng.integers(10, 61)))


def sample_streets(rng: np.random.Generator) -> Scenario:
    """The city graph sampler: a random street network (:func:`street_graph`) of 100-400
    junctions."""
    return street_graph(rng, int(rng.integers(100, 401)))


def sample_streets_oneway(rng: np.random.Generator) -> Scenario:
    """:func:`sample_streets` with uncertain one-way streets too (``oneway_hazard``)."""
    return street_graph(rng, int(rng.integers(100, 401)), oneway_hazard=True)


def group_leads(graph: RoadGraph) -> NDArray[np.int64] | None:
    """``(K,)`` the first PBP of each PBP's hazard group, or None where no PBPs share a hazard.

    A belief drawn PBP by PBP becomes one of whole groups by giving every PBP its lead's draw.
    """
    if not getattr(graph, "grouped", False):
        return None
    return np.array([graph.mates(k)[0] for k in range(graph.n_pbps)], dtype=np.int64)


def sample_example(rng: np.random.Generator, scn: Scenario, g: RoadGraph, paths: BatchedPaths,
                   samples: int = 1000) -> Example | None:
    """One labelled example on graph ``g``: a random partly known belief and a start/goal pair."""
    n = g.n_vertices
    world = rng.random(g.n_pbps) < g.pbp_p
    status = g.initial_status()
    known = rng.random(g.n_pbps) < rng.uniform(0.0, 0.5)
    leads = group_leads(g)
    if leads is not None:
        world, known = world[leads], known[leads]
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
    ex = {"x": node_features(n, start, goal), "edge_index": gt.edge_index,
          "edge_attr": gt.edge_attr, "y": torch.tensor(y, dtype=torch.float32),
          "penalty": torch.tensor([estimator_penalty(g) / gt.scale], dtype=torch.float64),
          "mc": torch.from_numpy(mc_estimate(g, status, at_node(start), goal, gt, paths))}
    if gt.oneway.any():
        ex["oneway"] = torch.from_numpy(gt.oneway)
    return ex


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
    plain = [{k: ex[k].detach().cpu().contiguous() for k in (*EXAMPLE_KEYS, *OPTIONAL_KEYS)
              if k in ex} for ex in examples]
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    torch.save(plain, tmp)
    os.replace(tmp, path)


def load_shard(path: Path | str) -> list[Example]:
    """The examples of one shard (weights-only load); a file of any other layout is InputError."""
    data = load_tensor_file(path, _REGENERATE)
    ok = isinstance(data, list) and all(
        isinstance(ex, dict) and set(EXAMPLE_KEYS) <= set(ex)
        and set(ex) <= {*EXAMPLE_KEYS, *OPTIONAL_KEYS}
        and all(isinstance(v, torch.Tensor) for v in ex.values()) for ex in data)
    if not ok:
        raise InputError(f"{path}: not a shard of GNN examples (a list of dicts of the tensors "
                         f"{', '.join(EXAMPLE_KEYS)}, and maybe {', '.join(OPTIONAL_KEYS)})"
                         f"{_REGENERATE}")
    for i, ex in enumerate(data):  # (a NaN label trained nothing, and the run said complete)
        for key, value in ex.items():  # (a penalty may be infinite: no cap on a city)
            if value.is_floating_point() and bool(
                    (torch.isnan(value) if key != "y" else ~torch.isfinite(value)).any()):
                raise InputError(f"{path}: example {i}'s {key} holds a number that is not finite"
                                 f"{_REGENERATE}")
    examples: list[Example] = data
    return examples


def read_index(index_file: Path) -> dict[str, list[int]]:
    """The shard index ``{name: [shard_seed, count, samples(, layout)]}``; {} when there is
    none."""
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
        isinstance(k, str) and isinstance(v, list) and len(v) in (3, 4)
        and all(isinstance(x, int) and not isinstance(x, bool) for x in v)
        for k, v in index.items())
    if not ok:
        raise InputError(f"{index_file}: not a shard index (expected an object "
                         f'{{"shard-0000.pt": [shard_seed, count, samples, layout], ...}})'
                         f'{_REGENERATE}')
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
                     sampler: GraphSampler = sample_delaunay, prefix: str = "shard",
                     offset: int = 0, before_write: Callable[[], None] | None = None
                     ) -> list[Path]:
    """Write ``examples`` examples as shards ``<prefix>-XXXX.pt`` under ``out_dir``.

    Shard ``i`` is seeded ``seed * 100003 + offset + i`` (give each sampler of one data set its own
    ``prefix`` and an ``offset`` of 50000 or more apart).  A shard depends only on
    ``(seed, offset, index, size, samples)`` and :data:`LAYOUT`; shards already present under that
    name (listed in ``out_dir/shards.json`` with the same parameters) are reused, so an interrupted
    generation resumes.  Delete ``out_dir`` to regenerate everything.  A corrupt index is
    InputError.  ``before_write`` is called once before the first shard is (re)written.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    index_file = out / INDEX
    index = read_index(index_file)
    jobs: list[_ShardJob] = []
    paths = []
    for i in range(0, examples, shard_size):
        count = min(shard_size, examples - i)
        path = out / f"{prefix}-{i // shard_size:04d}.pt"
        key = [seed * 100_003 + offset + i // shard_size, count, samples, LAYOUT]
        paths.append(path)
        if path.exists() and index.get(path.name) == key:
            continue
        jobs.append((key[0], count, str(path), samples, sampler))
    if jobs and before_write is not None:
        before_write()

    def done(job: _ShardJob) -> None:
        index[Path(job[2]).name] = [job[0], job[1], job[3], LAYOUT]
        _write_index(index_file, index)

    if workers <= 1:
        for j in jobs:
            _write_shard(j)
            done(j)
    else:
        pool = ProcessPoolExecutor(workers, initializer=_pool_worker, initargs=(os.getpid(),))
        try:
            for j, _ in zip(jobs, pool.map(_write_shard, jobs), strict=True):
                done(j)
        except BaseException:  # (Ctrl-C, SIGTERM, a failed shard: the workers go at once; a
            # shutdown that waits for them hung on an interrupt)
            for proc in list(getattr(pool, "_processes", {}).values()):
                with contextlib.suppress(OSError):
                    proc.kill()
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown()
    return paths


def _pool_worker(parent: int) -> None:
    """A shard worker: it dies with its parent and leaves Ctrl-C to it."""
    die_with_parent(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def load_dataset(paths: list[Path]) -> list[Example]:
    """The examples of all ``paths`` (see :func:`load_shard`)."""
    data: list[Example] = []
    for p in paths:
        data += load_shard(p)
    return data
