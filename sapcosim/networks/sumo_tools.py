"""SUMO conventions and tools: the parameters the project keeps in networks, SUMO's binaries (run
so that a child never outlives the caller), SUMO's id rule, and the network layer's error.

Blocking probabilities travel inside a ``.net.xml`` as the edge parameter ``pbp.p``; a scenario's
UGV starts and goals as the junction parameters ``sap.starts`` / ``sap.goals`` (the indices of the
UGVs that start / end there, ``;``-separated).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import signal
import subprocess
import threading
from collections.abc import Callable
from pathlib import Path
from types import FrameType
from typing import Any

from sapcosim.sap.errors import InputError
from sapcosim.sap.processes import child_preexec

PBP_PARAM = "pbp.p"
HAZARD_PARAM = "pbp.hazard"  # edges naming the same value share one PBP status (a divided road)
STARTS_PARAM = "sap.starts"
GOALS_PARAM = "sap.goals"
VCLASS = "passenger"


class NetworkError(InputError):
    """Bad network input; the message is one line naming the problem."""


# a Python-level signal handler, as ``signal.signal`` takes it
_Handler = Callable[[int, FrameType | None], Any]


def sumo_binary(name: str) -> str:
    """Path of a SUMO binary (``netconvert``, ``sumo``): from the eclipse-sumo wheel, else PATH."""
    try:
        import sumo  # the eclipse-sumo wheel

        cand = Path(sumo.SUMO_HOME) / "bin" / name
        if cand.exists():
            return str(cand)
    except ImportError:
        pass
    found = shutil.which(name)
    if found is None:
        raise NetworkError(f"SUMO binary {name!r} not found (pip install eclipse-sumo)")
    return found


def _hold_signals(pending: list[tuple[int, FrameType | None]]) -> dict[int, _Handler]:
    """Replace Python SIGINT / SIGTERM handlers by one that records the signal (main thread only)."""
    held: dict[int, _Handler] = {}
    if threading.current_thread() is not threading.main_thread():
        return held  # Python runs signal handlers in the main thread only: nothing can land here
    for sig in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(sig)
        if callable(handler):
            held[sig] = handler
            signal.signal(sig, lambda s, f: pending.append((s, f)))
    return held


def _release_signals(held: dict[int, _Handler], pending: list[tuple[int, FrameType | None]]) -> None:
    """Put the handlers back and run them for what arrived meanwhile (they may raise)."""
    for sig, handler in held.items():
        signal.signal(sig, handler)
    while pending:
        sig, frame = pending.pop(0)
        held[sig](sig, frame)


def sumo_tool(name: str) -> Path:
    """Path of one of SUMO's Python tools (``randomTrips.py``) in the eclipse-sumo wheel or under
    ``$SUMO_HOME/tools``."""
    homes: list[str] = []
    try:
        import sumo  # the eclipse-sumo wheel

        homes.append(str(sumo.SUMO_HOME))
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        homes.append(os.environ["SUMO_HOME"])
    for home in homes:
        cand = Path(home) / "tools" / name
        if cand.is_file():
            return cand
    raise NetworkError(f"SUMO tool {name!r} not found (pip install eclipse-sumo)")


def run_tool(cmd: list[str], cwd: str | Path,
             env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """Run a SUMO tool, capturing its output as text (``env``: its environment, default this
    process's); it never outlives the caller.

    The child dies with this process (``PR_SET_PDEATHSIG``: SIGKILL included).  An exception while
    it runs (KeyboardInterrupt, or the exception the CLI raises on SIGTERM) kills and reaps it before
    going on; a SIGINT / SIGTERM that arrives while the child is being started is held until the
    child can be killed (``subprocess.run`` would leave it running when interrupted inside ``Popen``).
    """
    pending: list[tuple[int, FrameType | None]] = []
    held = _hold_signals(pending)
    try:
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, preexec_fn=child_preexec())
    except BaseException:
        _release_signals(held, pending)
        raise
    try:
        _release_signals(held, pending)
        out, err = proc.communicate()
    except BaseException:
        proc.kill()
        proc.wait()
        for stream in (proc.stdout, proc.stderr):
            if stream is not None:
                stream.close()
        raise
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)


def netconvert_message(output: str) -> str:
    """The line of netconvert's output that names the problem (its first ``Error:``), one line."""
    lines = [ln.strip() for ln in (output or "").splitlines() if ln.strip()]
    errors = [ln.removeprefix("Error:").strip() for ln in lines if ln.startswith("Error:")]
    if errors:
        return errors[0]
    rest = [ln for ln in lines if not ln.startswith(("Warning:", "Quitting"))]
    return rest[-1] if rest else "unknown failure"


# SUMO's rule for ids (SUMOXMLDefinitions::isValidNetID): none of these characters, no leading ':'
_BAD_ID_CHARS = set(" \t\n\r|\\'\";,<>&")


def check_sumo_id(value: str, what: str) -> str:
    """``value`` if netconvert accepts it as an id, else NetworkError naming it and why."""
    if not value:
        raise NetworkError(f"{what} id is empty (SUMO needs a non-empty id)")
    bad = sorted({c for c in value if c in _BAD_ID_CHARS or ord(c) < 32 or ord(c) == 127})
    if bad:
        shown = ", ".join(repr(c) for c in bad)
        raise NetworkError(f"{what} id {value!r} cannot be a SUMO id (it contains {shown}; SUMO ids "
                           f"may not hold whitespace, control characters, quotes, backslashes or "
                           f"any of | ; , < > &)")
    if value.startswith(":"):
        raise NetworkError(f"{what} id {value!r} cannot be a SUMO id (a leading ':' marks SUMO's "
                           f"internal junctions)")
    return value




def sha256_file(path: Path) -> str:
    """SHA-256 of a file (hex), read in 1 MiB chunks: recorded with networks and OSM sources."""
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
