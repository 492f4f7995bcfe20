"""Output folders that a command owns: safe names, ownership markers, staged writes and locks.

The rules every command that writes a folder follows:

- every name that becomes a path is one safe path component (:func:`check_name`);
- a command writes only into a folder it creates, an empty one, or one it wrote before and can
  recognise by its marker ``.cosim-folder.json`` (:func:`claim`); any other non-empty folder is
  refused unless the user forces it, and then only the files the command writes are replaced;
- a run writes into a staging folder inside the output folder and moves its files in only once it
  is complete (:class:`Staged`), so a killed run never leaves a folder that looks finished and never
  mixes the files of two runs;
- one process at a time writes a folder (:class:`FolderLock`, an ``flock`` on ``.cosim-lock``).
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import re
import shutil
import socket
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from sapcosim.sap.errors import InputError

MARKER = ".cosim-folder.json"
LOCK = ".cosim-lock"
PARTIAL_PREFIX = ".cosim-partial-"
_SAFE = re.compile(r"[A-Za-z0-9][A-Za-z0-9._+-]{0,119}")


def check_name(name: str, what: str) -> str:
    """``name`` if it is one safe path component (letters, digits, ``._+-``), else InputError."""
    if not isinstance(name, str) or not _SAFE.fullmatch(name) or ".." in name:
        raise InputError(f"{what} {name!r} cannot be a folder or file name (use letters, digits and "
                         f"._+- only, at most 120 characters, no '..')")
    return name


def safe_name(text: str) -> str:
    """``text`` made into one safe path component (other characters become ``_``)."""
    name = re.sub(r"[^A-Za-z0-9._+-]", "_", text).lstrip(".-_+")[:120]
    return name if name and ".." not in name else "run"


def read_marker(folder: Path) -> dict[str, Any] | None:
    """The folder's marker, or None when it has none (or an unreadable one)."""
    try:
        data = json.loads((folder / MARKER).read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) and data.get("tool") == "sap-cosim" else None


def is_complete(folder: Path, command: str) -> bool:
    """True when ``command`` finished writing ``folder`` (its marker says so)."""
    m = read_marker(Path(folder))
    return m is not None and m.get("command") == command and m.get("state") == "complete"


def write_marker(folder: Path, command: str, state: str, files: list[str],
                 kept: list[str] | None = None) -> None:
    """Write ``folder``'s marker (atomically): ``command`` wrote it, ``state`` is ``complete`` or
    ``incomplete``, ``files`` the names of what it wrote.  ``kept``: the names the folder held
    when ``command`` took it over (given ``--force``, from another command or from no command),
    which it never removes as its own stale files; None keeps the marker's list where the marker
    is ``command``'s."""
    if kept is None:
        old = read_marker(folder) or {}
        kept = list(old.get("kept", [])) if old.get("command") == command else []
    data: dict[str, Any] = {"tool": "sap-cosim", "command": command, "state": state,
                            "files": sorted(files),
                            "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    if kept:
        data["kept"] = sorted(kept)
    tmp = folder / f"{MARKER}.{os.getpid()}.tmp"
    tmp.write_text(json.dumps(data, indent=1) + "\n")
    os.replace(tmp, folder / MARKER)


def mark_incomplete(folder: Path, command: str) -> None:
    """Say in the marker that ``command`` is (re)writing ``folder`` in place (its old files stay)."""
    old = read_marker(folder) or {}
    write_marker(folder, command, "incomplete", list(old.get("files", [])))


def _visible(folder: Path) -> list[Path]:
    return [p for p in folder.iterdir() if p.name not in (MARKER, LOCK)
            and not p.name.startswith(PARTIAL_PREFIX)]


def check_claim(folder: str | Path, command: str, force: bool = False,
                recognise: Callable[[Path], bool] | None = None, option: str = "--out") -> bool:
    """Whether ``command`` may write ``folder`` (see :func:`claim`), without touching it.

    Returns True when the folder does not exist yet; raises InputError when it may not be used.
    """
    path = Path(folder)
    if path.exists() and not path.is_dir():
        raise InputError(f"{option} {path}: exists and is not a folder")
    if not path.exists():
        return True
    marker = read_marker(path)
    if marker is not None and marker.get("command") == command:
        return False
    if not _visible(path) or force or (marker is None and recognise is not None and recognise(path)):
        return False
    whose = (f"was written by `cosim {marker['command']}`, not `cosim {command}`" if marker
             else "was not written by cosim")
    raise InputError(f"{option} {path}: the folder is not empty and {whose} "
                     f"(choose a new folder, or give --force to write into it; "
                     f"only the files `cosim {command}` writes are then replaced)")


def claim(folder: str | Path, command: str, force: bool = False,
          recognise: Callable[[Path], bool] | None = None, option: str = "--out") -> Path:
    """Make ``folder`` this command's output folder, or refuse with InputError.

    Accepted: a folder that does not exist (created), an empty folder, one whose marker names
    ``command``, one that ``recognise`` identifies as written by an earlier version of the command,
    or, with ``force``, any folder (only the files the command writes are then replaced).
    """
    path = Path(folder)
    if check_claim(path, command, force, recognise, option):
        path.mkdir(parents=True, exist_ok=True)
        write_marker(path, command, "incomplete", [])
        return path
    marker = read_marker(path)
    if marker is None or marker.get("command") != command:
        # another command's folder, or none's, taken over: what it holds is not this command's
        # to remove as stale (only replaced, where this command writes a file of that name)
        write_marker(path, command, "incomplete", [], kept=[p.name for p in _visible(path)])
    return path


def _holds(lock_path: Path) -> bool:
    """True when some live process holds the flock on ``lock_path``."""
    try:
        fd = os.open(lock_path, os.O_RDWR)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return True
    finally:
        os.close(fd)
    return False


def clean_stale_partials(folder: Path) -> list[str]:
    """Remove staging folders left by processes that died (no one holds their lock)."""
    removed = []
    for p in folder.glob(f"{PARTIAL_PREFIX}*"):
        if p.is_dir() and (p / LOCK).is_file() and not _holds(p / LOCK):
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p.name)
    return removed


class Staged:
    """A staging folder inside an output folder; :meth:`commit` moves its files in.

    Use as a context manager: on any exception (KeyboardInterrupt and termination included) the
    staging folder is removed and the output folder keeps what it had (its marker then says
    ``incomplete`` only if the move had started).  ``completion`` names the file whose presence
    says that a run finished: the old one is removed first and the new one moved in last.
    """

    def __init__(self, folder: Path, command: str, completion: str) -> None:
        self.folder = Path(folder)
        self.command = command
        self.completion = completion
        clean_stale_partials(self.folder)
        self.work = self.folder / f"{PARTIAL_PREFIX}{os.getpid()}-{time.time_ns() % 10**9}"
        self.work.mkdir()
        self._lock_fd = os.open(self.work / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        fcntl.flock(self._lock_fd, fcntl.LOCK_EX)

    def __enter__(self) -> Staged:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Release the staging lock and remove the staging folder with whatever it still holds."""
        if self._lock_fd >= 0:
            os.close(self._lock_fd)
            self._lock_fd = -1
        if self.work.exists():
            shutil.rmtree(self.work, ignore_errors=True)

    def commit(self) -> list[str]:
        """Move the staged files into the folder, replacing only this command's files."""
        new = sorted(p.name for p in self.work.iterdir() if p.name != LOCK)
        if any((self.work / n).is_dir() for n in new):
            raise RuntimeError("a staged output may hold files only")
        old = read_marker(self.folder) or {}
        stale = [n for n in old.get("files", [])
                 if n not in new and n not in old.get("kept", [])] if old.get(
            "command") == self.command else []
        write_marker(self.folder, self.command, "incomplete", new)
        for name in [self.completion, *stale]:
            target = self.folder / name
            if target.is_file() or target.is_symlink():
                target.unlink()
        for name in sorted(new, key=lambda n: n == self.completion):
            os.replace(self.work / name, self.folder / name)
        write_marker(self.folder, self.command, "complete", new)
        self.close()
        return new


class FolderLock:
    """An exclusive lock on a folder (``.cosim-lock``) for one writing process.

    A second process gets InputError naming the holder (pid, host, command, start time).  The lock
    is an ``flock``: it ends with the process, however that ends.
    """

    def __init__(self, folder: Path, what: str) -> None:
        self.path = Path(folder) / LOCK
        self.what = what
        self.fd = -1

    def __enter__(self) -> FolderLock:
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = ""
            with contextlib.suppress(OSError):
                holder = os.read(self.fd, 400).decode("utf-8", "replace").strip()
            os.close(self.fd)
            self.fd = -1
            raise InputError(f"{self.path.parent} is in use by another process "
                             f"({holder or 'unknown holder'}); wait for it to end") from None
        os.ftruncate(self.fd, 0)
        info = (f"pid {os.getpid()} on {socket.gethostname()}, {self.what}, since "
                f"{time.strftime('%Y-%m-%d %H:%M:%S')}")
        os.pwrite(self.fd, info.encode(), 0)
        return self

    def __exit__(self, *exc: object) -> None:
        if self.fd >= 0:
            with contextlib.suppress(OSError):
                os.ftruncate(self.fd, 0)
            os.close(self.fd)
            self.fd = -1


@contextlib.contextmanager
def staged_output(folder: str | Path, command: str, completion: str, force: bool = False,
                  recognise: Callable[[Path], bool] | None = None) -> Iterator[Staged]:
    """Claim ``folder``, lock it, and yield a :class:`Staged` area whose files land on commit.

    A folder that this call created is removed again if nothing was committed into it; one that
    was empty gets its emptiness back (the marker and the lock file go, the folder stays).
    """
    created = not Path(folder).exists()
    was_empty = not created and Path(folder).is_dir() and not any(Path(folder).iterdir())
    path = claim(folder, command, force=force, recognise=recognise)
    committed = locked = False
    try:
        with FolderLock(path, f"cosim {command}"):
            locked = True
            with Staged(path, command, completion) as st:
                yield st
                committed = not st.work.exists()
    finally:
        if (created or was_empty) and locked and not committed:
            # (a process refused the lock cleans nothing)
            for name in (MARKER, LOCK):
                with contextlib.suppress(OSError):
                    (path / name).unlink()
            if created:
                with contextlib.suppress(OSError):
                    path.rmdir()
