"""Rewrite the README's "Under the paper's model" subsection from the committed reports.

    python scripts/readme_tables.py [--check]

Reads ``reports/paper_table1_sumo/reductions.md``, ``reports/paper_table1/reductions.md``,
``reports/paper_table1/shares.md`` (its SAP-IAP and SAP-LIAP rows), ``reports/liap_vs_iap/reductions.md``
and ``reports/liap_vs_iap/compare.md`` (rebuild them first with ``cosim report DIR``) and replaces the
subsection, which ends where the next heading of level 1 to 3 starts.  ``--check`` writes nothing and exits
1 where the README's subsection differs from what the reports give.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HEADING = "### Under the paper's model: `reports/paper_table1/`"
#: the shares table keeps the rows of these planners
SHARE_PLANNERS = ("SAP-IAP", "SAP-LIAP")


def _table(path: Path) -> str:
    """The markdown table of a ``reductions.md`` / ``compare.md`` (its first line is a caption)."""
    return path.read_text().strip().split("\n", 2)[2].strip()


def _shares(path: Path) -> str:
    """The first table of a ``shares.md``, with the rows of :data:`SHARE_PLANNERS` only."""
    lines = path.read_text().split("\n")
    start = next(i for i, line in enumerate(lines) if line.startswith("| UGVs x UAVs"))
    table: list[str] = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(table) < 2 or cells[1] in SHARE_PLANNERS:
            table.append(line)
    return "\n".join(table)


def section() -> str:
    rep = ROOT / "reports"
    sumo = _table(rep / "paper_table1_sumo" / "reductions.md")
    graph = (rep / "paper_table1" / "reductions.md").read_text().strip()
    shares = _shares(rep / "paper_table1" / "shares.md")
    bound = _table(rep / "liap_vs_iap" / "reductions.md")
    cmp_ = (rep / "liap_vs_iap" / "compare.md").read_text().strip().split("\n", 2)[2].strip()
    cmp_ = cmp_.replace("### ", "#### ", 1)
    return f"""{HEADING}

The paper's Table 1 reproduced under its own model, for comparison with its figures (in
parentheses): `reports/paper_table1/` (graph simulator) and `reports/paper_table1_sumo/` (SUMO),
with the paper's joint tree over the team's actions, every rollout, UGVs that never hold, top-1
drone targets and the paper-era SAP-LIAP weights. Both grids are kept reproducible
(`experiments/paper_table1.toml`, `experiments/paper_table1_sumo.toml`).

SUMO co-simulation, 20 seeds per cell (all missions reached):

{sumo}

Graph simulator (`reports/paper_table1/`, 50 seeds per cell, 4500 runs, all reached):

{graph}

The share of the clairvoyant bound's saving that each planner achieves on the same worlds
(`reports/paper_table1/shares.md`, written by `cosim report`: 100 * sum(CTP - planner) /
sum(CTP - bound) over the seeds, in square brackets a 95% paired bootstrap interval; issue 16's
yardstick):

{shares}

Our CTP baseline is close to optimal (within 1.3% of the exact optimum on the small reference
scenarios), so the room left for scouting is bounded by the clairvoyant rows. On the 50 seeds of
the 1 x 1 and 2 x 1 cells (`reports/liap_vs_iap/`) the bound sits below or just above several of the
paper's SAP-IAP reductions (1 x 1: bridges 37.7%, islands 37.3%; 2 x 1: bridges 44.4%, islands
44.6%), which no planner could reach against this CTP on these worlds:

{bound}

SAP-LIAP against SAP-IAP on the same 50 seeds (`reports/liap_vs_iap/compare.md`; positive: SAP-LIAP
drives further):

{cmp_}

"""


def rewritten(text: str) -> str:
    """``text`` (the README) with its subsection replaced by :func:`section`: up to the next
    heading of level 1 to 3."""
    start = text.index(HEADING)
    nxt = re.search(r"\n#{1,3} ", text[start + len(HEADING):])
    if nxt is None:
        raise ValueError(f"README.md: nothing follows {HEADING!r}")
    end = start + len(HEADING) + nxt.start() + 1
    return text[:start] + section() + text[end:]


def main() -> None:
    readme = ROOT / "README.md"
    text = readme.read_text()
    new = rewritten(text)
    if "--check" in sys.argv[1:]:
        if new != text:
            print("README.md: the paper's Table 1 subsection differs from the reports")
            sys.exit(1)
        return
    readme.write_text(new)


if __name__ == "__main__":
    main()
