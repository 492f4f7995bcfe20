"""Soak test of the SUMO co-simulation: many seeded random missions, every fault counted.

    python benchmarks/soak.py [--missions 200] [--workers 2] [--out DIR] [--seed 0] [--rollouts 200]
                              [--shared ../shared/data] [--district austin_downtown]

Each mission is a seeded random draw (``--seed``) of a network (the bundled ``bridges``,
``islands`` and ``random``; one shared OSM district, imported once into ``DIR/districts/<name>``;
the shared Bologna network, unpacked into ``DIR/nets``), a planner (ctp, sap-dap, sap-iap,
sap-liap), 1-3 UGVs, 1-2 UAVs (none for ctp), 0-200 background vehicles (the runner caps them at
one per 40 m of lane) and a mission seed.  A shared network that is missing is skipped with a note.
Missions run in ``--workers`` processes (:func:`cosim.pool.run_pool`); an exception in a mission
or a dead worker is a crash row, never the end of the soak.

Writes ``DIR/soak.csv`` (one row per mission, flushed as rows arrive) and prints a summary:
missions, crashes, teleports, collisions (all / with a UGV), UGV emergency-braking episodes,
gridlocks, failed missions, per-network counts and wall time, and the exact command line.

Targets: 0 crashes, 0 teleports, 0 collisions, 0 gridlocks, 0 failed missions.
Map data © OpenStreetMap contributors (ODbL).
"""

from __future__ import annotations

import argparse
import csv
import gzip
import os
import shlex
import shutil
import sys
import time
import traceback
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from sapcosim.cosim.mission import CosimConfig
from sapcosim.cosim.pool import run_pool
from sapcosim.cosim.runner import MissionSpec, run_mission
from sapcosim.networks.sumo_net import bundled_net
from sapcosim.osm_import.importer import NET_NAME, import_osm
from sapcosim.sap.errors import InputError
from sapcosim.sap.folders import claim

PLANNERS = ("ctp", "sap-dap", "sap-iap", "sap-liap")
BUNDLED = ("bridges", "islands", "random")
BOLOGNA = "bologna_joined"
MAX_BACKGROUND = 200
COLUMNS = ["network", "planner", "ugvs", "uavs", "background", "seed", "reached", "error", "teleports",
           "collisions", "ugv_collisions", "emergency_braking", "background_removed", "cost_m",
           "mission_time_s", "wall_s"]
CRASH = "crash: "
DEFAULT_SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"

_threads_set = False


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, exit 2
        print(f"soak.py: error: {message}", file=sys.stderr)
        sys.exit(2)


def _at_least(minimum: int) -> Any:
    """An argparse type: an integer >= ``minimum``."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be at least {minimum}, got {value}")
        return value
    return parse


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    ap = _Parser(description=__doc__.split("\n\n")[0] if __doc__ else None)
    ap.add_argument("--missions", type=_at_least(1), default=200, help="missions to run (default 200)")
    ap.add_argument("--workers", type=_at_least(1), default=2, help="worker processes (default 2)")
    ap.add_argument("--out", type=Path, default=Path("runs/soak"),
                    help="output folder: new, empty, or an earlier soak's (default runs/soak)")
    ap.add_argument("--seed", type=_at_least(0), default=0, help="seed of every random draw (default 0)")
    ap.add_argument("--rollouts", type=_at_least(1), default=200, help="MCTS rollouts (default 200)")
    ap.add_argument("--shared", type=Path, default=DEFAULT_SHARED,
                    help="shared data folder with osm/ and nets/ (default: the repo's ../shared/data)")
    ap.add_argument("--district", default="austin_downtown",
                    help="OSM district under SHARED/osm (<name>.osm.gz; default austin_downtown)")
    args = ap.parse_args(argv)
    if args.out.exists() and not args.out.is_dir():
        ap.error(f"--out {args.out} exists and is not a folder")
    if not args.district or "/" in args.district:
        ap.error(f"--district must be a file name without folders, got {args.district!r}")
    return args


def _networks(args: argparse.Namespace) -> dict[str, Path]:
    """Name -> .net.xml of every network of the soak (shared ones prepared in ``--out``)."""
    nets = {name: bundled_net(name) for name in BUNDLED}
    osm = args.shared / "osm" / f"{args.district}.osm.gz"
    if osm.is_file():
        t0 = time.perf_counter()
        meta = import_osm(osm, args.out / "districts" / args.district)
        nets[args.district] = args.out / "districts" / args.district / NET_NAME
        print(f"imported {osm.name}: {meta['junctions']} junctions, {meta['roads']} roads, "
              f"{meta['uncertain_roads']} uncertain ({time.perf_counter() - t0:.1f} s)", flush=True)
    else:
        print(f"note: no OSM district {osm}: skipped", flush=True)
    packed = args.shared / "nets" / f"{BOLOGNA}.net.xml.gz"
    if packed.is_file():
        net = args.out / "nets" / f"{BOLOGNA}.net.xml"  # our reader takes uncompressed XML only
        net.parent.mkdir(parents=True, exist_ok=True)
        tmp = net.with_suffix(".xml.part")
        with gzip.open(packed, "rb") as src, tmp.open("wb") as dst:
            shutil.copyfileobj(src, dst)
        tmp.replace(net)
        nets[BOLOGNA] = net
    else:
        print(f"note: no Bologna network {packed}: skipped", flush=True)
    return nets


def draw_tasks(nets: dict[str, Path], n: int, seed: int, rollouts: int) -> list[dict[str, Any]]:
    """The soak's missions, drawn from ``seed`` alone (independent of the worker count)."""
    rng = np.random.default_rng([seed, 5041])
    names = list(nets)
    tasks = []
    for i in range(n):
        name = names[int(rng.integers(len(names)))]
        planner = PLANNERS[int(rng.integers(len(PLANNERS)))]
        ugvs = int(rng.integers(1, 4))
        uavs = 0 if planner == "ctp" else int(rng.integers(1, 3))
        tasks.append({"index": i, "network": name, "net": str(nets[name]), "planner": planner,
                      "ugvs": ugvs, "uavs": uavs, "background": int(rng.integers(0, MAX_BACKGROUND + 1)),
                      "seed": int(rng.integers(0, 1_000_000)), "rollouts": rollouts})
    return tasks


def _row(task: dict[str, Any], **values: Any) -> dict[str, Any]:
    row: dict[str, Any] = {k: task[k] for k in ("network", "planner", "ugvs", "uavs", "background", "seed")}
    row.update({"reached": False, "error": "", "teleports": 0, "collisions": 0, "ugv_collisions": 0,
                "emergency_braking": 0, "background_removed": 0, "cost_m": "", "mission_time_s": "",
                "wall_s": 0.0})
    row.update(values)
    return row


def run_one(task: dict[str, Any]) -> dict[str, Any]:
    """One mission in a worker: a row, also when the mission raises (a crash row)."""
    global _threads_set
    t0 = time.perf_counter()
    try:
        if not _threads_set:
            os.environ.setdefault("OMP_NUM_THREADS", "1")
            import torch

            torch.set_num_threads(1)
            _threads_set = True
        cfg = CosimConfig(background_vehicles=int(task["background"]))
        spec = MissionSpec(task["net"], task["planner"], task["ugvs"], task["uavs"], task["seed"],
                           rollouts=task["rollouts"], cosim=cfg)
        res, _ = run_mission(spec)
    except Exception as exc:
        last = traceback.extract_tb(exc.__traceback__)[-1]
        where = f" at {Path(last.filename).name}:{last.lineno}"
        msg = f"{CRASH}{type(exc).__name__}: {exc}{where}".replace("\n", " ")
        return _row(task, error=msg, wall_s=round(time.perf_counter() - t0, 2))
    return _row(task, reached=bool(res.reached), error=res.error.replace("\n", " "),
                teleports=res.teleports, collisions=res.collisions, ugv_collisions=res.ugv_collisions,
                emergency_braking=res.emergency_braking, background_removed=res.background_removed,
                cost_m=round(res.cost, 1),
                mission_time_s=round(res.mission_time_s, 2), wall_s=round(res.wall_s, 2))


def _on_death(task: dict[str, Any], reason: str) -> dict[str, Any]:
    return _row(task, error=f"{CRASH}{reason}")


def summarise(rows: list[dict[str, Any]], nets: list[str], wall: float) -> list[str]:
    def count(pred: Any) -> int:
        return sum(1 for r in rows if pred(r))

    crashes = count(lambda r: str(r["error"]).startswith(CRASH))
    lines = [
        f"missions: {len(rows)} in {wall:.0f} s wall",
        f"crashes (exceptions): {crashes}",
        f"teleports: {sum(int(r['teleports']) for r in rows)}",
        f"collisions: {sum(int(r['collisions']) for r in rows)} all / "
        f"{sum(int(r['ugv_collisions']) for r in rows)} with a UGV",
        f"emergency braking (UGV episodes): {sum(int(r['emergency_braking']) for r in rows)}",
        f"background vehicles removed after a jam: {sum(int(r['background_removed']) for r in rows)}",
        f"gridlocks: {count(lambda r: 'gridlock' in str(r['error']))}",
        f"failed missions (not reached): {count(lambda r: not r['reached'])}",
        f"{'network':18} {'missions':>8} {'reached':>7} {'failed':>6} {'crashes':>7} {'wall s':>8}",
    ]
    for name in nets:
        mine = [r for r in rows if r["network"] == name]
        lines.append(f"{name:18} {len(mine):8d} {sum(bool(r['reached']) for r in mine):7d} "
                     f"{sum(not r['reached'] for r in mine):6d} "
                     f"{sum(str(r['error']).startswith(CRASH) for r in mine):7d} "
                     f"{sum(float(r['wall_s']) for r in mine):8.1f}")
    return lines


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    os.environ["OMP_NUM_THREADS"] = "1"  # inherited by the spawned workers
    try:
        claim(args.out, "soak", recognise=lambda p: (p / "soak.csv").is_file())
    except InputError as exc:
        print(f"soak.py: error: {exc}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    nets = _networks(args)
    tasks = draw_tasks(nets, args.missions, args.seed, args.rollouts)
    rows: list[dict[str, Any]] = []
    path = args.out / "soak.csv"
    with path.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        fh.flush()

        def emit(row: dict[str, Any]) -> None:
            rows.append(row)
            writer.writerow(row)
            fh.flush()
            status = "reached" if row["reached"] else f"FAILED {row['error']}"
            print(f"[{len(rows)}/{len(tasks)}] {row['network']} {row['planner']} {row['ugvs']}+"
                  f"{row['uavs']} bg {row['background']} seed {row['seed']}: {status} "
                  f"({float(row['wall_s']):.1f} s)", flush=True)

        run_pool(tasks, run_one, args.workers, emit, _on_death)
    print(f"\nwrote {path}")
    for line in summarise(rows, list(nets), time.perf_counter() - t0):
        print(line)
    print("command: " + shlex.join([sys.executable, *sys.argv]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
