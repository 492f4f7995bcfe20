"""Rewrite the README's "The paper's Table 1" section from the committed reports.

    python scripts/readme_tables.py

Reads ``reports/paper_table1_sumo/reductions.md``, ``reports/paper_table1/reductions.md``,
``reports/liap_vs_iap/reductions.md`` and ``reports/liap_vs_iap/compare.md`` (rebuild them first with
``cosim report DIR``) and replaces the section, which ends where the next ``## `` heading starts.
"""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HEADING = "## The paper's Table 1"
NEXT = "## Model (see"


def _table(path: Path) -> str:
    """The markdown table of a ``reductions.md`` / ``compare.md`` (its first line is a caption)."""
    return path.read_text().strip().split("\n", 2)[2].strip()


def section() -> str:
    rep = ROOT / "reports"
    sumo = _table(rep / "paper_table1_sumo" / "reductions.md")
    graph = (rep / "paper_table1" / "reductions.md").read_text().strip()
    bound = _table(rep / "liap_vs_iap" / "reductions.md")
    cmp_ = (rep / "liap_vs_iap" / "compare.md").read_text().strip().split("\n", 2)[2].strip()
    return f"""{HEADING}

`cosim batch experiments/paper_table1.toml --out reports/paper_table1` (graph simulator) and
`cosim batch experiments/paper_table1_sumo.toml --out reports/paper_table1_sumo` (SUMO, the 1-UGV
rows) produce the tables below; the paper's Table 1 value is in brackets. `table.md` in each folder
has the full layout (distances, AP and plan times, decisions). Seed `s` is one generated
environment and its hidden world, the same for every planner; reductions are paired against CTP on
the same seeds, in percent of CTP's mean, ± 95% CI. The `clairvoyant (bound)` rows are a UGV that
knows every road's status: the most any scouting could save against our CTP on those worlds.

SUMO co-simulation, 20 seeds per cell (all missions reached):

{sumo}

Graph simulator (`reports/paper_table1/`, 50 seeds per cell, 4500 runs, all reached):

{graph}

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


def main() -> None:
    readme = ROOT / "README.md"
    text = readme.read_text()
    end = text.index(NEXT)
    start = text.index(HEADING) if HEADING in text else end
    readme.write_text(text[:start] + section() + text[end:])


if __name__ == "__main__":
    main()
