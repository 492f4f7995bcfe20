"""SAP-LIAP predictor evaluation against the Monte Carlo value change (SAP-IAP's estimator).

    python benchmarks/liap_eval.py [--beliefs 200] [--large 40] [--seed 12345]
    python benchmarks/liap_eval.py --districts [--district-beliefs 60] [--min-uncertain 100]
                                   [--shared ../shared/data] [--cache /tmp/sap-liap-districts]

Default mode: on fresh graphs (a seed range never used in training) prints the mean per-belief
Spearman correlation between predicted and Monte Carlo v_c over the unknown PBPs, and how often the
top-1 drone action (IAP score with a UAV at a random vertex) agrees; then the same on larger
Delaunay graphs (100-200 vertices) than any in training, and the median predictor time per call.

``--districts``: the same measures on real city networks instead, none of them used in training:
the three OSM extracts ``<shared>/osm/*.osm.gz``, imported with ``cosim import-osm`` (no cap:
every hazardous road uncertain) into ``--cache`` (never the repository), and the SUMO networks
``<shared>/nets/bologna*.net.xml.gz`` (unpacked into the cache; without ``pbp.p`` they get the
seeded default hazard of :func:`networks.sumo_net.read_net`).  A district whose own hazard makes
fewer than ``--min-uncertain`` roads uncertain is *topped up* (:func:`top_up`, seeded, printed):
certain two-way roads first, then one-way roads (made two-way where the scenario model lets no
one-way road carry a PBP), each with p ~ U(0.1, 0.6), the default hazard's distribution.  Beliefs
and start/goal pairs are drawn as in the default mode (60 per district, every PBP of a hazard
group sharing its status); as there, a belief in which no unknown PBP has a Monte Carlo value is
skipped (on a city most routes are longer than the estimator's cost cap ``--penalty``, 500 m,
and then nothing has one).  Per district and overall: mean Spearman, top-1 agreement, the Monte
Carlo IAP score of the predictor's top-1 over the best one (mean; 100% where they agree), beliefs,
mean unknown PBPs, median predictor time; ``--ceiling`` also compares a second, independent Monte
Carlo estimate with the first (the agreement the estimator has with itself, an upper bound of
what a predictor can show).  ``--json F`` writes the figures to ``F``.

``--input-estimate``: evaluate, in place of the network, the small Monte Carlo estimate that the
``"cities4"`` inputs hand it (:func:`sap.gnn.model.mc_estimate`: the same worlds, the same seed),
so that what the network adds to its own input can be read off.
"""

from __future__ import annotations

import argparse
import dataclasses
import gzip
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from scipy.stats import spearmanr

from sapcosim.cosim.gnn_pipeline import mixed_sampler
from sapcosim.sap.belief import TeamState
from sapcosim.sap.gnn import LIAPPredictor
from sapcosim.sap.gnn.data import delaunay_graph, group_leads
from sapcosim.sap.gnn.model import mc_value_change
from sapcosim.sap.graph import RoadGraph, build_graph
from sapcosim.sap.paths import BatchedPaths, dijkstra
from sapcosim.sap.pruning import iap_scores, value_change
from sapcosim.sap.scenario import Scenario
from sapcosim.sap.status import OPEN, UNKNOWN, UgvPos, at_node
from sapcosim.sap.worlds import UNREACHABLE_PENALTY

#: the OSM extracts of the district mode (``<shared>/osm/<name>.osm.gz``)
OSM_DISTRICTS = ("austin_downtown", "bad_hersfeld_centre", "helsinki_centre")
#: the SUMO networks of the district mode (``<shared>/nets/<name>.net.xml.gz``)
NET_DISTRICTS = ("bologna_joined",)
#: p of a topped-up road ~ U(P_RANGE), the distribution of the default hazard
P_RANGE = (0.1, 0.6)

#: one evaluation graph drawn by a generator: the planning graph and its batched paths
GraphDraw = Callable[[np.random.Generator], tuple[RoadGraph, BatchedPaths]]


class InputEstimate:
    """The ``"cities4"`` inputs' Monte Carlo estimate alone, as a predictor (metres per PBP,
    :func:`sap.gnn.model.mc_value_change`)."""

    def __init__(self) -> None:
        self._paths: tuple[RoadGraph, BatchedPaths] | None = None

    def team_value_change(self, graph: RoadGraph, status: NDArray[np.int8],
                          robots: list[tuple[UgvPos, int]]) -> NDArray[np.float64]:
        """``(K,)`` the summed estimate over ``robots`` = ``[(position, goal)]``, metres."""
        if self._paths is None or self._paths[0] is not graph:
            self._paths = (graph, BatchedPaths(graph))
        out = np.zeros(graph.n_pbps)
        for pos, goal in robots:
            out += mc_value_change(graph, status, pos, goal, self._paths[1])
        return out


def from_sampler(sampler: Callable[[np.random.Generator], Scenario]) -> GraphDraw:
    """A :data:`GraphDraw` that builds a fresh graph from every scenario ``sampler`` draws."""
    def draw(rng: np.random.Generator) -> tuple[RoadGraph, BatchedPaths]:
        g = build_graph(sampler(rng))
        return g, BatchedPaths(g)
    return draw


def fixed_graph(graph: RoadGraph) -> GraphDraw:
    """A :data:`GraphDraw` that always returns ``graph`` (its paths built once)."""
    paths = BatchedPaths(graph)
    return lambda rng: (graph, paths)


def _agreement(g: RoadGraph, status: NDArray[np.int8], s: int, goal: int, uav: int,
               a: NDArray[np.float64], b: NDArray[np.float64],
               unk: NDArray[np.intp]) -> tuple[float, bool, float]:
    """Spearman of ``a`` and ``b`` over ``unk``, whether their top-1 IAP drone actions agree, and
    the IAP score under ``a`` of ``b``'s top-1 over that of ``a``'s own (1 where they agree)."""
    rho = spearmanr(b[unk], a[unk]).statistic
    st = TeamState(status, [at_node(s)], [goal], [False], [tuple(g.xy[uav])])
    score_a = iap_scores(g, st, 0, a, 3.0)
    top_a = int(np.argmax(score_a))
    top_b = int(np.argmax(iap_scores(g, st, 0, b, 3.0)))
    ratio = float(score_a[top_b] / score_a[top_a]) if score_a[top_a] > 0 else 1.0
    return (0.0 if np.isnan(rho) else float(rho)), top_a == top_b, ratio


def run(draw: GraphDraw, beliefs: int, rng: np.random.Generator,
        pred: LIAPPredictor | InputEstimate,
        ceiling: np.random.Generator | None = None,
        penalty: float = UNREACHABLE_PENALTY) -> dict:
    """Predictor against Monte Carlo on ``beliefs`` random beliefs of graphs from ``draw``.

    ``ceiling``: also a second Monte Carlo estimate from this generator against the first
    (``spearman_mc``, ``top1_mc``); ``rng`` draws the same beliefs with or without it.
    ``penalty``: the estimator's cost cap (metres, :func:`sap.pruning.value_change`).
    """
    rhos: list[float] = []
    agree: list[bool] = []
    times: list[float] = []
    mc_rhos: list[float] = []
    mc_agree: list[bool] = []
    unknown: list[int] = []
    ratios: list[float] = []
    while len(rhos) < beliefs:
        g, paths = draw(rng)
        world = rng.random(g.n_pbps) < g.pbp_p
        status = g.initial_status()
        known = rng.random(g.n_pbps) < rng.uniform(0.0, 0.5)
        leads = group_leads(g)
        if leads is not None:  # a hazard group is blocked, open and known as a whole
            world, known = world[leads], known[leads]
        status[known] = np.where(world[known], 2, OPEN)
        s, goal = (int(v) for v in rng.choice(g.n_vertices, 2, replace=False))
        dist, _ = dijkstra(g, {s: 0.0}, status == 2, target=goal)
        if not np.isfinite(dist[goal]):
            continue
        mc = value_change(g, status, at_node(s), goal, rng, 1000, paths, penalty)
        t0 = time.perf_counter()
        pv = pred.team_value_change(g, status, [(at_node(s), goal)])
        times.append(time.perf_counter() - t0)
        unk = np.flatnonzero(status == UNKNOWN)
        if unk.size < 3 or np.ptp(mc[unk]) == 0:
            continue
        uav = int(rng.integers(g.n_vertices))
        rho, same, ratio = _agreement(g, status, s, goal, uav, mc, pv, unk)
        rhos.append(rho)
        agree.append(same)
        ratios.append(ratio)
        unknown.append(int(unk.size))
        if ceiling is not None:
            mc2 = value_change(g, status, at_node(s), goal, ceiling, 1000, paths, penalty)
            rho2, same2, _ = _agreement(g, status, s, goal, uav, mc, mc2, unk)
            mc_rhos.append(rho2)
            mc_agree.append(same2)
    out = {"spearman": float(np.mean(rhos)), "top1": float(np.mean(agree)),
           "ms": 1e3 * float(np.median(times)), "n": len(rhos), "rhos": rhos, "agree": agree,
           "times": times, "unknown": float(np.mean(unknown)), "ratios": ratios,
           "iap_ratio": float(np.mean(ratios))}
    if ceiling is not None:
        out |= {"spearman_mc": float(np.mean(mc_rhos)), "top1_mc": float(np.mean(mc_agree))}
    return out


# ------------------------------------------------------------------------------------------------
# district mode


def one_way_pbps() -> bool:
    """Whether this version's planning graph lets a one-way road carry a PBP."""
    return "pbp_oneway" in {f.name for f in dataclasses.fields(RoadGraph)}


def top_up(scn: Scenario, minimum: int, rng: np.random.Generator,
           oneway_pbps: bool | None = None) -> tuple[Scenario, dict[str, int]]:
    """``scn`` with at least ``minimum`` uncertain roads (where it has that many roads).

    Certain two-way roads become uncertain first, in a random order, then one-way roads; every new
    one gets p ~ U(:data:`P_RANGE`) (rounded to 4 decimals).  A one-way road becomes two-way unless
    ``oneway_pbps`` (default: :func:`one_way_pbps`), since the scenario model may not let it carry
    a PBP.  Roads known blocked (p = 1) and loops stay as they are.  Returns the scenario and the
    counts ``{"own", "two_way", "one_way"}`` (uncertain before, and added of each kind).
    """
    keep_one_way = one_way_pbps() if oneway_pbps is None else oneway_pbps
    edges = list(scn.edges)
    own = sum(1 for e in edges if 0.0 < e.p < 1.0)
    free = [i for i, e in enumerate(edges) if e.p == 0.0 and e.u != e.v]
    two = [i for i in free if not edges[i].oneway]
    one = [i for i in free if edges[i].oneway]
    order = [*(two[i] for i in rng.permutation(len(two))), *(one[i] for i in rng.permutation(len(one)))]
    added = order[:max(0, minimum - own)]
    for i in added:
        p = round(float(rng.uniform(*P_RANGE)), 4)
        edges[i] = dataclasses.replace(edges[i], p=p, oneway=edges[i].oneway and keep_one_way)
    counts = {"own": own, "two_way": sum(1 for i in added if i in set(two)),
              "one_way": sum(1 for i in added if i in set(one))}
    return dataclasses.replace(scn, edges=edges), counts


def _import(osm: Path, out: Path) -> Path:
    """``out/district.net.xml`` of ``cosim import-osm osm --out out`` (no cap).

    Imported afresh every time (a few seconds): an import cached from an earlier version of the
    importer could hold another hazard.
    """
    subprocess.run([sys.executable, "-m", "sapcosim.cosim", "import-osm", str(osm), "--out", str(out),
                    "--force"], check=True, stdout=subprocess.DEVNULL)
    return out / "district.net.xml"


def _unpack(src: Path, cache: Path) -> Path:
    """``src`` (a ``.net.xml.gz``) unpacked into ``cache`` once (atomically)."""
    net = cache / src.name.removesuffix(".gz")
    if not net.is_file():
        part = net.with_name(f".{net.name}.{os.getpid()}.part")
        with gzip.open(src, "rb") as fin, part.open("wb") as fout:
            shutil.copyfileobj(fin, fout)
        os.replace(part, net)
    return net


def district_graphs(shared: Path, cache: Path, minimum: int,
                    seed: int) -> list[tuple[str, RoadGraph, str]]:
    """``(name, planning graph, hazard text)`` of every district (see the module docstring)."""
    from sapcosim.networks.sumo_net import read_net  # the planning core never imports networks

    cache.mkdir(parents=True, exist_ok=True)
    nets = [(name, _import(shared / "osm" / f"{name}.osm.gz", cache / name))
            for name in OSM_DISTRICTS]
    nets += [(name, _unpack(shared / "nets" / f"{name}.net.xml.gz", cache)) for name in NET_DISTRICTS]
    out = []
    for i, (name, path) in enumerate(nets):
        ng = read_net(path)
        scn, counts = top_up(ng.scenario, minimum, np.random.default_rng([seed, 7, i]))
        g = build_graph(scn)
        source = "import-osm" if name in OSM_DISTRICTS else ng.hazard
        text = f"{g.n_pbps} uncertain of {len(scn.edges)} roads ({counts['own']} from {source}"
        if counts["two_way"] or counts["one_way"]:
            text += (f"; topped up: {counts['two_way']} two-way and {counts['one_way']} one-way"
                     f"{'' if one_way_pbps() else ' made two-way'}")
        out.append((name, g, text + ")"))
    return out


def _line(label: str, r: dict) -> str:
    text = (f"{label}: mean Spearman {r['spearman']:.3f}, top-1 agreement {100 * r['top1']:.1f}% "
            f"over {r['n']} beliefs (mean {r['unknown']:.0f} unknown PBPs; its top-1 gets "
            f"{100 * r['iap_ratio']:.1f}% of the best Monte Carlo IAP score), median predictor "
            f"call {r['ms']:.2f} ms")
    if "spearman_mc" in r:
        text += (f"; Monte Carlo against itself: {r['spearman_mc']:.3f}, "
                 f"{100 * r['top1_mc']:.1f}%")
    return text


def districts(args: argparse.Namespace,
              pred: LIAPPredictor | InputEstimate) -> dict[str, dict]:
    """The district mode: one line per district, then the overall figures (returned too)."""
    results: dict[str, dict] = {}
    graphs = district_graphs(args.shared, args.cache, args.min_uncertain, args.seed)
    for i, (name, g, hazard) in enumerate(graphs):
        ceiling = np.random.default_rng([args.seed, 9, i]) if args.ceiling else None
        r = run(fixed_graph(g), args.district_beliefs, np.random.default_rng([args.seed, 3, i]),
                pred, ceiling, args.penalty)
        results[name] = r
        print(_line(f"{name} ({g.n_vertices} vertices, {hazard})", r), flush=True)
    pooled: dict = {"rhos": [], "agree": [], "times": [], "ratios": []}
    for r in results.values():
        for key in pooled:
            pooled[key] += r[key]
    total = {"spearman": float(np.mean(pooled["rhos"])), "top1": float(np.mean(pooled["agree"])),
             "ms": 1e3 * float(np.median(pooled["times"])), "n": len(pooled["rhos"]),
             "iap_ratio": float(np.mean(pooled["ratios"])),
             "unknown": float(np.average([r["unknown"] for r in results.values()],
                                         weights=[r["n"] for r in results.values()]))}
    if args.ceiling:
        total["spearman_mc"] = float(np.average([r["spearman_mc"] for r in results.values()],
                                                weights=[r["n"] for r in results.values()]))
        total["top1_mc"] = float(np.average([r["top1_mc"] for r in results.values()],
                                            weights=[r["n"] for r in results.values()]))
    results["overall"] = total
    print(_line("overall", total), flush=True)
    return results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--beliefs", type=int, default=200)
    ap.add_argument("--large", type=int, default=40)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--weights", default=None)
    ap.add_argument("--districts", action="store_true",
                    help="evaluate on the shared city networks instead (see the module docstring)")
    ap.add_argument("--district-beliefs", type=int, default=60, help="beliefs per district")
    ap.add_argument("--min-uncertain", type=int, default=100,
                    help="top a district up to this many uncertain roads (0: its own hazard)")
    ap.add_argument("--shared", type=Path,
                    default=Path(__file__).resolve().parents[1].parent / "shared" / "data")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "sap-liap-districts",
                    help="where the districts are imported (outside the repository)")
    ap.add_argument("--ceiling", action="store_true",
                    help="also compare a second Monte Carlo estimate with the first")
    ap.add_argument("--penalty", type=float, default=UNREACHABLE_PENALTY,
                    help="the Monte Carlo estimator's cost cap in metres (value_change's penalty)")
    ap.add_argument("--json", type=Path, default=None, help="write the figures to this file")
    ap.add_argument("--input-estimate", action="store_true",
                    help="evaluate the network's Monte Carlo input alone, not the network")
    args = ap.parse_args()
    pred: LIAPPredictor | InputEstimate = (InputEstimate() if args.input_estimate
                                           else LIAPPredictor(args.weights))
    if args.districts:
        res = districts(args, pred)
        if args.json:
            slim = {k: {m: v for m, v in r.items() if m not in ("rhos", "agree", "times", "ratios")}
                    for k, r in res.items()}
            args.json.write_text(json.dumps(slim, indent=1) + "\n")
        return
    fresh = run(from_sampler(mixed_sampler), args.beliefs, np.random.default_rng([args.seed, 1]),
                pred)
    print(f"fresh graphs (10-60 vertices and the three families): mean Spearman "
          f"{fresh['spearman']:.3f}, top-1 agreement {100 * fresh['top1']:.1f}% over {fresh['n']} "
          f"beliefs, median predictor call {fresh['ms']:.2f} ms")
    large = run(from_sampler(lambda r: delaunay_graph(r, int(r.integers(100, 201)))), args.large,
                np.random.default_rng([args.seed, 2]), pred)
    print(f"large graphs (100-200 vertices): mean Spearman {large['spearman']:.3f}, top-1 "
          f"agreement {100 * large['top1']:.1f}% over {large['n']} beliefs, median predictor call "
          f"{large['ms']:.2f} ms")
    if args.json:
        slim = {k: {m: v for m, v in r.items() if m not in ("rhos", "agree", "times", "ratios")}
                for k, r in (("fresh", fresh), ("large", large))}
        args.json.write_text(json.dumps(slim, indent=1) + "\n")


if __name__ == "__main__":
    main()
