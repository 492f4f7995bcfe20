"""``index.html``: a batch folder's study in the browser, one self-contained file.

Written by ``cosim report`` (and so at the end of ``cosim batch``) beside ``summary.csv``; it opens
from the file system with no server and no network (styles inlined, plots as ``data:`` images):

- the summary table, one row per cell (``<tr class="cell" data-env data-mode data-ugvs data-uavs
  data-planner data-rollouts>``): seeds, mean travel distance with its 95% CI (m), the paired
  reduction against CTP with its CI (%), the share of the clairvoyant bound's saving with its
  bootstrap interval (%, where CTP and the bound ran), decision and AP times (s), decisions,
  runs that reached, errors;
- the report's plots and the batch's hazard maps (the PNGs of the folder);
- links to the replay pages of the SUMO runs the batch kept (``keep_runs``: ``runs/*/replay.html``)
  and to the folder's tables.
"""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path
from typing import Any

import pandas as pd

from sapcosim.cosim.batch_config import KEPT_RUNS
from sapcosim.cosim.pages import asset, esc, page, png_data_uri
from sapcosim.cosim.results import write_atomic
from sapcosim.sap.stats import CI_NAME

#: the page's name in a batch folder
INDEX_PAGE = "index.html"
#: the plots shown, by file-name prefix, with their captions
PLOTS = [
    ("reduction_", "Travel-cost reduction against CTP on the same seeds (the headline)"),
    ("distance_", "Mean travel distance per planner"),
    ("decision_time_", "Mean decision time per planner"),
    ("map_", "Hazard map"),
]
#: the folder's files linked from the page, where present
TABLES = ["results.csv", "summary.csv", "table.md", "reductions.md", "compare.md", "shares.md"]
NAMES = {"ctp": "CTP", "sap": "SAP", "sap-dap": "SAP-DAP", "sap-iap": "SAP-IAP",
         "sap-liap": "SAP-LIAP", "optimistic": "optimistic", "exact": "exact",
         "clairvoyant": "clairvoyant (bound)"}
_CELL = ["env", "mode", "ugvs", "uavs", "planner", "rollouts"]


def _num(x: Any, digits: int) -> str:
    """``x`` with ``digits`` decimals; "–" for a missing value."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        return "–"
    return f"{v:.{digits}f}" if math.isfinite(v) else "–"


def _percent(x: Any) -> float:
    """A share (0 to 1) in %; NaN for a missing value."""
    try:
        return 100.0 * float(x)
    except (TypeError, ValueError):
        return math.nan


def _pm(mean: Any, ci: Any, digits: int) -> str:
    text = _num(mean, digits)
    half = _num(ci, digits)
    return text if text == "–" or half == "–" else f"{text} ± {half}"


def _batch_config(out: Path) -> dict[str, Any]:
    """The batch's ``config.toml`` as read (empty when missing or unreadable)."""
    try:
        raw = tomllib.loads((out / "config.toml").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return raw if isinstance(raw, dict) else {}


def _batch_name(out: Path) -> str:
    """The batch's ``name`` from its ``config.toml``, else the folder's name."""
    name = _batch_config(out).get("name")
    return name if isinstance(name, str) and name else out.resolve().name


def _share_of(shares: pd.DataFrame | None, row: Any) -> str:
    if shares is None or shares.empty:
        return ""
    hit = shares
    for key in _CELL:
        hit = hit[hit[key].astype(str) == str(getattr(row, key))]
    if hit.empty:
        return ""
    s = hit.iloc[0]
    text = _num(s.share_pct, 0)
    if text != "–" and _num(s.share_lo, 0) != "–":
        text += f" [{_num(s.share_lo, 0)}, {_num(s.share_hi, 0)}]"
    return text


def summary_table(summary: pd.DataFrame, shares: pd.DataFrame | None) -> str:
    """The summary table (HTML) of :func:`cosim.report.cell_table`'s rows."""
    head = ("<tr><th>mode</th><th>environment</th><th>UGVs</th><th>UAVs</th><th>planner</th>"
            "<th>rollouts</th><th>seeds</th><th>distance (m)</th><th>reduction vs CTP (%)</th>"
            "<th>paired seeds</th><th>share of the bound's saving (%)</th>"
            "<th>decision time (s)</th><th>AP time (s)</th><th>decisions</th><th>reached</th>"
            "<th>errors</th></tr>")
    rows = []
    for r in summary.itertuples(index=False):
        attrs = " ".join(f'data-{k}="{esc(getattr(r, k))}"' for k in _CELL)
        red = "" if r.planner == "ctp" else _pm(r.reduction_pct, r.reduction_ci95, 1)
        paired = _num(r.n_paired, 0) if red not in ("", "–") else ""  # (no reduction: no count)
        reached = _num(_percent(r.reached_rate), 0)
        rows.append(
            f'<tr class="cell" {attrs}><td>{esc(r.mode)}</td><td>{esc(r.env)}</td>'
            f"<td>{esc(r.ugvs)}</td><td>{esc(r.uavs)}</td>"
            f"<td>{esc(NAMES.get(str(r.planner), r.planner))}</td><td>{esc(r.rollouts)}</td>"
            f"<td>{esc(r.n)}</td><td class=\"distance\">{_pm(r.cost_mean, r.cost_ci95, 1)}</td>"
            f'<td class="reduction">{red}</td><td class="paired">{paired}</td>'
            f'<td class="share">{esc(_share_of(shares, r))}</td>'
            f"<td>{_num(r.plan_time_mean_s, 3)}</td><td>{_num(r.ap_time_mean_s, 4)}</td>"
            f"<td>{_num(r.decisions_mean, 1)}</td>"
            f'<td class="reached">{reached}{"%" if reached != "–" else ""}</td>'
            f"<td>{esc(r.errors)}</td></tr>")
    return (f'<div class="scroll"><table id="summary"><thead>{head}</thead>'
            f'<tbody>{"".join(rows)}</tbody></table></div>')


def kept_runs(out: Path) -> list[tuple[str, dict[str, Any]]]:
    """``(relative link, summary.json)`` of every kept run with a replay page, by folder name."""
    found = []
    for folder in sorted((out / KEPT_RUNS).glob("*/")):
        if not (folder / "replay.html").is_file():
            continue
        try:
            summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue  # (a run that did not finish)
        if isinstance(summary, dict):
            found.append((f"{KEPT_RUNS}/{folder.name}/replay.html", summary))
    return found


def _no_runs_note(out: Path) -> str:
    """Why a batch folder has no replay pages, and what would give it some."""
    cfg = _batch_config(out)
    modes = cfg.get("modes", ["graph"])
    modes = modes if isinstance(modes, list) else [modes]
    if cfg.get("keep_runs") is True and "sumo" not in modes:
        return ("<p>No replay pages: <code>keep_runs</code> is set, but only SUMO runs are kept "
                "(<code>modes</code> with <code>\"sumo\"</code>) and this batch has only "
                "graph runs.</p>")
    if cfg.get("keep_runs") is True:
        return ("<p>No replay pages yet: <code>keep_runs</code> is set, but no SUMO run has "
                f"finished into <code>{KEPT_RUNS}/</code> (runs done before it was set are not "
                "run again to keep them).</p>")
    return ("<p>No replay pages: set <code>keep_runs = true</code> in the batch config to keep "
            "each SUMO run's folder, with its <code>replay.html</code>, in "
            f"<code>{KEPT_RUNS}/</code>.</p>")


def _runs_section(out: Path) -> str:
    runs = kept_runs(out)
    if not runs:
        return _no_runs_note(out)
    rows = []
    for link, s in runs:
        name = link.split("/")[1]
        reached = "yes" if s.get("reached") else f"no ({s.get('error', '')})"
        rows.append(f'<tr class="run"><td><a class="replay" href="{esc(link)}">{esc(name)}</a></td>'
                    f"<td>{esc(s.get('planner', ''))}</td><td>{esc(s.get('seed', ''))}</td>"
                    f"<td>{esc(s.get('ugvs', ''))} x {esc(s.get('uavs', ''))}</td>"
                    f"<td>{_num(s.get('cost'), 1)}</td><td>{_num(s.get('mission_time_s'), 1)}</td>"
                    f"<td>{esc(reached)}</td></tr>")
    return ('<table id="runs"><thead><tr><th>run (replay page)</th><th>planner</th><th>seed</th>'
            "<th>team</th><th>cost (m)</th><th>mission (s)</th><th>reached</th></tr></thead>"
            f"<tbody>{''.join(rows)}</tbody></table>")


def _plots_section(out: Path) -> str:
    figures = []
    for prefix, caption in PLOTS:
        for png in sorted(out.glob(f"{prefix}*.png")):
            what = png.stem[len(prefix):]
            figures.append(f'<figure data-file="{esc(png.name)}"><img alt="{esc(png.name)}" '
                           f'src="{png_data_uri(png)}"><figcaption>{esc(caption)}: '
                           f"{esc(what)} (<code>{esc(png.name)}</code>)</figcaption></figure>")
    return "".join(figures) or "<p>No plots yet.</p>"


def index_html(out: Path, summary: pd.DataFrame, shares: pd.DataFrame | None) -> str:
    """The whole page of batch folder ``out`` (see the module docstring)."""
    name = _batch_name(out)
    links = " · ".join(f'<a href="{t}">{t}</a>' for t in TABLES if (out / t).is_file())
    n_runs = int(summary["n"].sum() + summary["errors"].sum()) if len(summary) else 0
    body = f"""<header><h1>Batch {esc(name)}</h1>
<p>{len(summary)} cells, {n_runs} runs. Files: {links}</p></header>
<main>
<section><h2>Summary</h2>
<p>Distance: mean travel cost of the team (m) ± {esc(CI_NAME)}. Reduction: paired against CTP
on the same seeds, in % of CTP's mean, ± {esc(CI_NAME)}. Share: 100 × sum(CTP − planner) /
sum(CTP − bound) over the seeds where CTP, the planner and the clairvoyant bound reached, in
brackets its 95% paired bootstrap interval.</p>
{summary_table(summary, shares)}</section>
<section><h2>Plots</h2>{_plots_section(out)}</section>
<section><h2>Kept SUMO runs</h2>{_runs_section(out)}</section>
</main>"""
    return page(f"Batch {name}", asset("index.css"), body)


def write_index_page(out: Path, summary: pd.DataFrame, shares: pd.DataFrame | None) -> Path:
    """Write :func:`index_html` to ``out/index.html`` in one rename (a kill leaves the old page or
    the new one, never part of one); returns its path."""
    path = out / INDEX_PAGE
    write_atomic(path, index_html(out, summary, shares))
    return path
