"""Both cores (or more) for one decision: a decoupled team's per-UGV trees searched side by side.

A decoupled team (:mod:`sap.decoupled`) searches one tree per UGV, and the trees share nothing
while they search: the decision's value change and the team's positions go in, each tree's route
and its UAV visit shares come out.  :class:`TreeWorkers` keeps ``jobs`` worker processes, each
holding a replica of the planner with the trees of its UGVs (UGV ``i`` in worker ``i % jobs``,
always the same one, so that a tree's world pool carries over from one decision to the next as it
does in one process).

Each tree draws from a stream of its own, seeded from the decision's generator
(:func:`tree_seeds`).  So a decision depends on the seed, not on how many workers searched it:
``jobs = 1`` (the trees in turn, in this process) and any larger ``jobs`` decide alike.  It is not
the stream of the planners without jobs, in which the trees take turns on the decision's
generator itself; those runs stay as they were.

Workers are started with ``spawn`` (a fresh interpreter: nothing of SUMO or torch is inherited)
when the planner is given its jobs, so that the first decision is timed like the others, and
stopped by :meth:`TreeWorkers.close` or when the process exits.  A script that gives a planner
jobs needs the ``if __name__ == "__main__":`` guard, as any program that spawns processes.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
import sys
import time
import traceback
from collections.abc import Iterator
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from sapcosim.sap.belief import TeamState
from sapcosim.sap.decoupled import PerUgvTrees, TreeResult, sub_state
from sapcosim.sap.errors import InputError
from sapcosim.sap.graph import RoadGraph
from sapcosim.sap.mcts import MCTSConfig
from sapcosim.sap.processes import die_with_parent
from sapcosim.sap.status import UgvPos

#: seconds a worker may take to answer one decision before the planner gives up on it
ANSWER_TIMEOUT_S = 3600.0
#: seconds :meth:`TreeWorkers.close` waits for all the workers to stop before it terminates them
CLOSE_TIMEOUT_S = 5.0


def check_jobs(jobs: int | None) -> int | None:
    """``jobs`` if it is None or a whole number >= 1 (else an :class:`InputError`)."""
    if jobs is None:
        return None
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"jobs must be a whole number >= 1, not {jobs!r}")
    return jobs


def tree_seeds(rng: np.random.Generator, n_ugvs: int) -> list[int]:
    """One seed per UGV of the team for this decision's trees, drawn from the decision's
    generator (the same draw whatever the number of workers)."""
    return [int(s) for s in rng.integers(0, 2**63 - 1, size=n_ugvs)]


class TreeHost(Protocol):
    """A planner whose decoupled trees :class:`TreeWorkers` can search: its trees, and what they
    read of it during a decision."""

    team: PerUgvTrees

    def tree_decision(self) -> None:
        """A new decision begins: what the planner keeps for one decision starts afresh."""
        ...

    def tree_context(self, vc: NDArray[np.float64] | None,
                     others: list[UgvPos | None]) -> None:
        """Set what UGV ``i``'s tree reads of the planner: the team value change ``vc`` and the
        positions DAP sums (``others``: None in UGV i's slot)."""
        ...

    def tree_ap_time(self) -> float:
        """Seconds spent choosing drone candidates since the last :meth:`tree_context`."""
        ...

    def tree_value_change(self, state: TeamState, i: int, rng: np.random.Generator
                          ) -> NDArray[np.float64]:
        """UGV ``i``'s value change over the particles its tree drew for ``state`` (SAP-IAP on a
        city)."""
        ...


@dataclass(frozen=True)
class PlannerRecipe:
    """How to build a planner's replica in a worker: its kind (``"ctp"`` or ``"sap"``), the
    graph, the search settings and, for SAP, its pruning and what its drone candidates read.
    A SAP-LIAP replica does not load its GNN (the value change comes from the parent)."""

    kind: str
    graph: RoadGraph
    config: MCTSConfig
    pruning: str = "none"
    top_k: int = 1
    iap_samples: int = 1000
    iap_particles: int = 0

    def settings(self) -> tuple[object, ...]:
        """Everything of the recipe but the graph (which a planner never changes)."""
        return (self.kind, self.config, self.pruning, self.top_k, self.iap_samples,
                self.iap_particles)

    def build(self) -> TreeHost:
        """The replica (imported here: the worker's own process)."""
        from sapcosim.sap.planners import CTPPlanner, SAPPlanner

        if self.kind == "ctp":
            return CTPPlanner(self.graph, self.config)
        return SAPPlanner(self.graph, self.config, self.pruning, self.top_k, self.iap_samples,
                          iap_particles=self.iap_particles, load_gnn=False)


class UsesJobs:
    """What a tree-searching planner needs to search its decoupled trees in worker processes:
    :meth:`use_jobs`, :meth:`close`, and the :class:`TreeHost` hooks, here those of a planner
    whose trees read nothing of it (CTP's); :meth:`_recipe` says how a worker builds a replica."""

    team: PerUgvTrees
    #: a decoupled team's trees searched side by side (:meth:`use_jobs`); None: in turn
    workers: TreeWorkers | None = None

    def _recipe(self) -> PlannerRecipe:
        raise NotImplementedError

    def use_jobs(self, jobs: int | None) -> None:
        """Search a decoupled team's trees in ``jobs`` processes (None: in turn on the
        decision's generator, as without the option)."""
        self.close()
        self.workers = None
        if check_jobs(jobs) is not None:
            assert jobs is not None
            self.workers = TreeWorkers(self._recipe(), jobs, self)
            self.workers.start()

    def close(self) -> None:
        """Stop the worker processes, if any (a later decision starts them again)."""
        if self.workers is not None:
            self.workers.close()

    def tree_decision(self) -> None:
        """(:class:`TreeHost`) A new decision begins; nothing is kept for one."""

    def tree_context(self, vc: NDArray[np.float64] | None,
                     others: list[UgvPos | None]) -> None:
        """(:class:`TreeHost`) The trees read nothing of the planner."""

    def tree_ap_time(self) -> float:
        """(:class:`TreeHost`) No drone candidates."""
        return 0.0

    def tree_value_change(self, state: TeamState, i: int, rng: np.random.Generator
                          ) -> NDArray[np.float64]:
        """(:class:`TreeHost`) No value change is estimated."""
        raise NotImplementedError("this planner estimates no value change")


@dataclass
class TreeJob:
    """One UGV's search in one decision: its seed, and what its tree reads of the planner."""

    ugv: int
    seed: int
    others: list[UgvPos | None] = field(default_factory=list)


class TreeRunner:
    """Searches some UGVs' trees of one planner, in the calling process (a worker's, or the
    parent's for ``jobs = 1``).  Keeps each tree's generator between the two phases of a decision
    whose trees first draw their particles (:meth:`value_changes`)."""

    def __init__(self, host: TreeHost) -> None:
        self.host = host
        self._rngs: dict[int, np.random.Generator] = {}
        self._subs: dict[int, TeamState] = {}

    def value_changes(self, state: TeamState, jobs: list[TreeJob]
                      ) -> dict[int, NDArray[np.float64]]:
        """Each job's tree draws its particles for ``state`` and estimates its UGV's value change
        over them (metres); its :meth:`plan` then searches those particles."""
        out: dict[int, NDArray[np.float64]] = {}
        for job in jobs:
            rng = self._rngs[job.ugv] = np.random.default_rng(job.seed)
            sub = self._subs[job.ugv] = sub_state(state, job.ugv)
            self.host.team.prepare_one(job.ugv, sub, rng)
            out[job.ugv] = self.host.tree_value_change(state, job.ugv, rng)
        return out

    def plan(self, state: TeamState, jobs: list[TreeJob], vc: NDArray[np.float64] | None
             ) -> tuple[dict[int, TreeResult], float]:
        """Search each job's tree; the results by UGV and the seconds spent on drone candidates."""
        results: dict[int, TreeResult] = {}
        ap = 0.0
        self.host.tree_decision()
        for job in jobs:
            rng = self._rngs.pop(job.ugv, None)
            sub = self._subs.pop(job.ugv, None)
            if rng is None or sub is None:
                rng, sub = np.random.default_rng(job.seed), sub_state(state, job.ugv)
            self.host.tree_context(vc, job.others)
            results[job.ugv] = self.host.team.plan_one(job.ugv, sub, rng)
            ap += self.host.tree_ap_time()
        self._rngs.clear()  # (what this decision's first phase kept is spent)
        self._subs.clear()
        return results, ap


@contextlib.contextmanager
def _main_module_hidden() -> Iterator[None]:
    """While a worker is spawned, the program's ``__main__`` does not say where it comes from, so
    the worker does not import it again (the worker's code is all in this package).  Importing
    it again costs 2 s for ``cosim`` (its whole CLI) and 5 s for ``benchmarks/scale.py``, each
    worker at once, before the first decision."""
    main = sys.modules.get("__main__")
    if main is None:
        yield
        return
    saved: dict[str, Any] = {k: main.__dict__[k] for k in ("__spec__", "__file__")
                             if k in main.__dict__}
    main.__dict__["__spec__"] = None
    main.__dict__.pop("__file__", None)
    try:
        yield
    finally:
        main.__dict__.pop("__spec__", None)
        main.__dict__.update(saved)


def _serve(conn: Connection, recipe: PlannerRecipe, parent: int) -> None:
    """A worker: build the replica, then answer requests until told to stop (or until the parent
    process ``parent`` dies: the worker never outlives it)."""
    die_with_parent(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    try:
        runner = TreeRunner(recipe.build())
        conn.send(("ready", None))
    except Exception:
        conn.send(("error", traceback.format_exc()))
        return
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):  # the parent went away
            return
        if msg[0] == "close":
            return
        try:
            if msg[0] == "value_changes":
                answer: tuple[str, Any] = ("ok", runner.value_changes(msg[1], msg[2]))
            else:
                answer = ("ok", runner.plan(msg[1], msg[2], msg[3]))
        except Exception:
            answer = ("error", traceback.format_exc())
        try:
            conn.send(answer)
        except OSError:  # the parent stopped listening (it closed the workers)
            return


class TreeWorkers:
    """``jobs`` processes searching a decoupled planner's trees (see the module's docstring);
    ``jobs = 1`` searches them here, with the same streams."""

    def __init__(self, recipe: PlannerRecipe, jobs: int, local: TreeHost) -> None:
        self.recipe = recipe
        self.jobs = jobs
        #: ``jobs = 1``: the planner's own trees, searched here
        self._local = TreeRunner(local) if jobs == 1 else None
        self._procs: list[Any] = []
        self._conns: list[Connection] = []

    def start(self) -> None:
        """Start the workers now (each builds its replica: a second or two), unless they run or
        ``jobs = 1``; the first decision starts them otherwise."""
        if self._conns or self._local is not None:
            return
        if mp.current_process().daemon:
            raise InputError("jobs: this process is a daemonic worker (e.g. of a "
                             "multiprocessing.Pool), which may not start processes; leave jobs "
                             "unset there")
        ctx = mp.get_context("spawn")
        for _ in range(self.jobs):
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_serve, args=(child, self.recipe, os.getpid()),
                               daemon=True)
            with _main_module_hidden():
                proc.start()
            child.close()
            self._procs.append(proc)
            self._conns.append(parent)
        for conn in self._conns:
            self._answer(conn)

    def _send(self, conn: Connection, msg: tuple[Any, ...]) -> None:
        try:
            conn.send(msg)
        except OSError:  # (a broken pipe: the worker died)
            self.close()
            raise RuntimeError("a planning worker stopped without answering") from None

    def _answer(self, conn: Connection) -> Any:
        deadline = time.monotonic() + ANSWER_TIMEOUT_S
        while not conn.poll(1.0):
            if time.monotonic() > deadline or not all(p.is_alive() for p in self._procs):
                self.close()
                raise RuntimeError("a planning worker stopped without answering")
        try:
            kind, payload = conn.recv()
        except (EOFError, OSError):  # it died while searching (killed, out of memory)
            self.close()
            raise RuntimeError("a planning worker stopped without answering") from None
        if kind == "error":
            self.close()
            raise RuntimeError(f"a planning worker failed:\n{payload}")
        return payload

    def _split(self, jobs: list[TreeJob]) -> list[list[TreeJob]]:
        parts: list[list[TreeJob]] = [[] for _ in range(max(self.jobs, 1))]
        for job in jobs:
            parts[job.ugv % self.jobs].append(job)
        return parts

    def value_changes(self, state: TeamState, jobs: list[TreeJob]
                      ) -> dict[int, NDArray[np.float64]]:
        """:meth:`TreeRunner.value_changes` over the workers."""
        self.start()
        if self._local is not None:
            return self._local.value_changes(state, jobs)
        parts = self._split(jobs)
        for conn, part in zip(self._conns, parts, strict=True):
            if part:
                self._send(conn, ("value_changes", state, part))
        out: dict[int, NDArray[np.float64]] = {}
        for conn, part in zip(self._conns, parts, strict=True):
            if part:
                out.update(self._answer(conn))
        return out

    def plan(self, state: TeamState, jobs: list[TreeJob], vc: NDArray[np.float64] | None
             ) -> tuple[dict[int, TreeResult], float]:
        """:meth:`TreeRunner.plan` over the workers (the seconds on drone candidates summed)."""
        self.start()
        if self._local is not None:
            return self._local.plan(state, jobs, vc)
        parts = self._split(jobs)
        for conn, part in zip(self._conns, parts, strict=True):
            if part:
                self._send(conn, ("plan", state, part, vc))
        results: dict[int, TreeResult] = {}
        ap = 0.0
        for conn, part in zip(self._conns, parts, strict=True):
            if part:
                res, t = self._answer(conn)
                results.update(res)
                ap += t
        return results, ap

    def close(self) -> None:
        """Stop the workers (a later decision starts new ones, with fresh trees)."""
        for conn in self._conns:
            with contextlib.suppress(OSError, ValueError):
                conn.send(("close",))
            conn.close()
        deadline = time.monotonic() + CLOSE_TIMEOUT_S
        for proc in self._procs:
            proc.join(timeout=max(deadline - time.monotonic(), 0.0))
            if proc.is_alive():
                proc.terminate()
        self._procs, self._conns = [], []
