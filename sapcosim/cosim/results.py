"""A batch's ``results.csv``: its columns, the key of a run, and reading it line by line.

Lines that cannot be read (cut short by a kill, a second header, a wrong field count, a non-numeric
key or cost) are skipped and reported; :func:`repair_results` moves them to
``results.damaged.csv``.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sapcosim.cosim.batch_config import ConfigError
from sapcosim.cosim.rows import RESULT_COLUMNS

KEY = ["env", "mode", "planner", "ugvs", "uavs", "rollouts", "seed"]
COLUMNS = [*KEY, "env_kind", *RESULT_COLUMNS, "wall_s"]
TIMING = ("plan_time_mean_s", "plan_time_max_s", "ap_time_mean_s", "wall_s")
def run_key(row: dict[str, Any]) -> tuple:
    """The key of a run (a task or a ``results.csv`` row): env, mode, planner, team, rollouts,
    seed."""
    return (str(row["env"]), str(row["mode"]), str(row["planner"]), int(row["ugvs"]),
            int(row["uavs"]), int(row["rollouts"]), int(row["seed"]))


_INT_KEYS = ("ugvs", "uavs", "rollouts", "seed")
_FLOAT_KEYS = ("cost", "mission_time_s", "plan_time_mean_s", "plan_time_max_s", "ap_time_mean_s",
               "wall_s")


def _row_problem(row: dict[str, str]) -> str:
    """Why a parsed line of ``results.csv`` is not a row ('' when it is one)."""
    if any(row.get(k) in (None, "") for k in KEY):
        return "a key field is empty"
    for k in _INT_KEYS:
        try:
            int(row[k])
        except ValueError:
            return f"{k} is not an integer"
    for k in _FLOAT_KEYS:
        v = row.get(k)
        if v not in (None, ""):
            try:
                number = float(v)
            except ValueError:
                return f"{k} is not a number"
            if not math.isfinite(number):  # (no run writes one: a report read inf as a mean)
                return f"{k} is not a finite number"
    return ""


@dataclass
class Results:
    """The readable rows of a ``results.csv`` and the lines that are not (number, text, why)."""

    header: list[str]
    rows: list[dict[str, str]]
    bad: list[tuple[int, str, str]]

    def text(self) -> str:
        """The readable part as CSV text (header and rows, in file order)."""
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=self.header, extrasaction="ignore",
                           lineterminator="\n")
        w.writeheader()
        w.writerows(self.rows)
        return buf.getvalue()


def read_results(path: Path) -> list[dict[str, str]]:
    """The readable rows of ``results.csv`` (see :func:`parse_results`)."""
    return parse_results(path).rows


def parse_results(path: Path) -> Results:
    """Parse ``results.csv`` without changing it; damaged lines are set apart, never fatal.

    The header must hold at least the key columns and ``cost`` (else ConfigError naming the ones
    missing).  A line is damaged when it is cut short, has the wrong number of fields, repeats the
    header, has a key or a number that does not parse (or a number that is not finite), or
    repeats the key of a row before it (a batch never writes a run twice: a report counted both).
    """
    if not path.exists():
        return Results(list(COLUMNS), [], [])
    raw = path.read_bytes().decode("utf-8", errors="replace")
    lines = raw.split("\n")
    last_cut = not raw.endswith("\n")
    lines = lines[:-1] if raw.endswith("\n") else lines
    if not lines or not lines[0].strip():
        return Results(list(COLUMNS), [], [(i + 1, ln, "not a row") for i, ln in enumerate(lines)
                                           if ln.strip()])
    header = next(csv.reader([lines[0]]))
    missing = [c for c in [*KEY, "cost"] if c not in header]
    if missing:
        raise ConfigError(f"{path}: not a batch results file (columns missing: {', '.join(missing)})")
    rows: list[dict[str, str]] = []
    bad: list[tuple[int, str, str]] = []
    seen: dict[tuple, int] = {}  # run key -> its line
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        if last_cut and i == len(lines):
            bad.append((i, line, "cut short"))
            continue
        try:
            fields = next(csv.reader([line]))
        except csv.Error:
            bad.append((i, line, "not CSV"))
            continue
        if fields == header:
            bad.append((i, line, "a second header"))
            continue
        if len(fields) != len(header):
            bad.append((i, line, f"{len(fields)} fields, not {len(header)}"))
            continue
        row = dict(zip(header, fields, strict=True))
        why = _row_problem(row)
        if not why and run_key(row) in seen:
            why = f"the run of line {seen[run_key(row)]} again"
        if why:
            bad.append((i, line, why))
        else:
            seen[run_key(row)] = i
            rows.append(row)
    return Results(header, rows, bad)


def write_atomic(path: Path, text: str) -> None:
    """Replace ``path`` by ``text`` (UTF-8) in one rename (a kill leaves the old file or the new
    one)."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with tmp.open("w", encoding="utf-8", newline="") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def repair_results(path: Path, retry: set[tuple] | None = None,
                   res: Results | None = None) -> tuple[list[dict[str, str]], int, int]:
    """Make ``results.csv`` exactly header + readable rows, without the error rows to run again,
    every line ending in ``\n``.

    ``retry``: keys whose error rows are dropped (they are run again now).  Damaged lines are
    appended to ``results.damaged.csv`` (nothing is lost).  Returns (rows kept, damaged lines,
    error rows dropped); ``res``: the file already parsed.  Call it only while holding the
    folder lock.
    """
    res = res or parse_results(path)
    if not path.exists():
        return [], 0, 0
    if res.header != COLUMNS:
        raise ConfigError(f"{path}: its columns are not those of this version "
                          f"({', '.join(COLUMNS)}); use a new --out")
    keep = [r for r in res.rows if not (r.get("error") and run_key(r) in (retry or set()))]
    dropped = len(res.rows) - len(keep)
    if res.bad:
        with path.with_name("results.damaged.csv").open("a") as fh:
            for n, line, why in res.bad:
                fh.write(f"# line {n}: {why}\n{line}\n")
    crlf = b"\r\n" in path.read_bytes()  # (written by an earlier version: rows end in \n now)
    if res.bad or dropped or crlf:
        write_atomic(path, Results(res.header, keep, []).text())
    return keep, len(res.bad), dropped


def error_row(task: dict[str, Any], message: str) -> dict[str, Any]:
    """The row of a run that could not give a result (its error in the ``error`` column)."""
    row: dict[str, Any] = {k: task[k] for k in KEY} | {"env_kind": task["env_kind"]}
    return row | {"cost": "", "cost_per_ugv": "", "mission_time_s": "", "decisions": "",
                  "plan_time_mean_s": "", "plan_time_max_s": "", "ap_time_mean_s": "",
                  "reached": False, "error": message.replace("\n", " ")[:300], "wall_s": ""}


