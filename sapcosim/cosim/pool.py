"""A process pool that survives its workers: a worker that dies costs one task, not the batch.

``concurrent.futures.ProcessPoolExecutor`` breaks as a whole when one worker is killed (OOM, kill
-9) and cannot say which task it was running.  Here every worker has its own pipe, the parent knows
which task each one runs, a dead worker's task is reported through ``on_death`` and a new worker
takes its place.  Workers ask the kernel to kill them when the parent dies (``PR_SET_PDEATHSIG``),
so killing the batch never leaves workers running.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
from collections.abc import Callable
from multiprocessing.connection import Connection, wait
from typing import Any

from sapcosim.sap.processes import die_with_parent

Task = dict[str, Any]
Row = dict[str, Any]


def _worker(conn: Connection, fn: Callable[[Task], Row], parent: int) -> None:
    die_with_parent(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides what an interrupt means
    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        if task is None:
            return
        conn.send(fn(task))


class _Slot:
    def __init__(self, ctx: Any, fn: Callable[[Task], Row]) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, fn, os.getpid()), daemon=True)
        self.proc.start()
        child.close()
        self.task: Task | None = None

    def stop(self, now: bool = False) -> None:
        """End the worker: politely when idle, at once (``now``) when the batch is interrupted."""
        if now:
            self.proc.kill()
        with contextlib.suppress(OSError, ValueError):
            self.conn.send(None)
        self.proc.join(timeout=5)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def death_reason(exitcode: int | None) -> str:
    """Why a worker ended, in words (``exitcode < 0``: killed by that signal)."""
    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"worker process killed by {name}" + (" (out of memory?)" if name == "SIGKILL" else "")
    return f"worker process exited with code {exitcode}"


def run_pool(tasks: list[Task], fn: Callable[[Task], Row], workers: int,
             emit: Callable[[Row], None], on_death: Callable[[Task, str], Row]) -> None:
    """Run ``fn`` on every task in ``workers`` processes; ``emit`` each row as it arrives.

    ``fn`` must be a module-level function (workers are started with ``spawn``).  A worker that
    dies while running a task gives ``on_death(task, reason)`` instead of a row.
    """
    ctx = mp.get_context("spawn")
    todo = list(reversed(tasks))
    slots = [_Slot(ctx, fn) for _ in range(min(workers, len(tasks)))]
    finished = False
    try:
        for s in slots:
            if todo:
                s.task = todo.pop()
                with contextlib.suppress(OSError):
                    s.conn.send(s.task)
        while any(s.task is not None for s in slots):
            busy = [s for s in slots if s.task is not None]
            ready = wait([s.conn for s in busy] + [s.proc.sentinel for s in busy])
            for i, s in enumerate(slots):
                if s.task is None or (s.conn not in ready and s.proc.sentinel not in ready):
                    continue
                row: Row | None = None
                try:
                    if s.conn.poll():
                        row = s.conn.recv()
                except (EOFError, OSError):
                    row = None
                if row is None:  # the worker died with its task
                    s.proc.join(timeout=5)
                    emit(on_death(s.task, death_reason(s.proc.exitcode)))
                    s.conn.close()
                    s = slots[i] = _Slot(ctx, fn)
                else:
                    emit(row)
                s.task = todo.pop() if todo else None
                if s.task is not None:
                    with contextlib.suppress(OSError):  # died just now: its sentinel reports it
                        s.conn.send(s.task)
        finished = True
    finally:
        for s in slots:
            s.stop(now=not finished)
