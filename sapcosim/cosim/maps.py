"""Hazard maps of a batch's real environments: ``map_<label>.png`` beside its reports.

An imported OSM district's is the import's own ``preview.png`` (roads, water, uncertain roads
coloured by p); a SUMO network's is drawn the same way (no water) with the hazard of seed 0: a
network without ``pbp.p`` draws its default hazard per seed, which the title says.  Generated and
bundled environments (the paper's) get none.  Map data © OpenStreetMap contributors (ODbL), on
every map, and in the batch folder's ``ATTRIBUTION.txt`` wherever a map (or the folder's
``districts/``) comes from OpenStreetMap data.  A network of a real place whose file does not say
where its data come from (georeferenced, no OSM trace: e.g. SUMO's Bologna scenario, built from
OSM and edited by hand) is listed there apart, as such.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from sapcosim.cosim.batch_config import BatchConfig
from sapcosim.cosim.runner import ATTRIBUTION_FILE, OSM_ATTRIBUTION, georeferenced, osm_origin
from sapcosim.networks.sumo_net import read_net
from sapcosim.osm_import.preview import preview_png


def hazard_maps(cfg: BatchConfig, out: Path) -> list[Path]:
    """Write ``out/map_<label>.png`` for every ``osm`` and ``net`` environment of ``cfg``; the
    maps written (an OSM district not imported yet is skipped).  Where any of them is drawn from
    OpenStreetMap data, or from a network of a real place whose file records no source,
    ``out/ATTRIBUTION.txt`` says so (:func:`attribution_text`)."""
    written: list[Path] = []
    sources: list[tuple[str, str]] = []  # (map, its OSM source)
    unknown: list[tuple[str, str]] = []  # (map, a georeferenced network of no recorded source)
    for env in cfg.environments:
        path = out / f"map_{env.label}.png"
        if env.kind == "osm":
            preview = out / "districts" / env.label / "preview.png"
            if preview.is_file():
                shutil.copyfile(preview, path)
                written.append(path)
                sources.append((path.name, Path(env.value).name))
        elif env.kind == "net":
            ng = read_net(Path(env.value), hazard_seed=0)
            uncertain = sum(1 for r in ng.roads if r.p > 0.0)
            title = f"{env.label}: {uncertain} uncertain roads of {len(ng.roads)}"
            if ng.hazard != "net":
                title += "\n(default hazard, drawn for seed 0; every seed draws its own)"
            preview_png(ng, [], path, title)
            written.append(path)
            origin = osm_origin(Path(env.value))
            if origin is not None:
                sources.append((path.name, origin or Path(env.value).name))
            elif georeferenced(Path(env.value)):
                unknown.append((path.name, Path(env.value).name))
    if sources or unknown:
        (out / ATTRIBUTION_FILE).write_text(attribution_text(sources, unknown),
                                            encoding="utf-8")
    return written


def attribution_text(sources: list[tuple[str, str]],
                     unknown: list[tuple[str, str]] | None = None) -> str:
    """A batch folder's ``ATTRIBUTION.txt``: the ODbL notice, each map drawn from OpenStreetMap data
    with the extract or network it comes from (``[(map file, source)]``), then the maps of
    networks of real places whose source their file does not record (``unknown``)."""
    lines = [f"Map data {OSM_ATTRIBUTION}, Open Database License (ODbL) 1.0."]
    if sources:
        lines.append("These hazard maps, and the networks imported into districts/, are derived "
                     "from OpenStreetMap data:")
        lines += [f"- {name}: {source}" for name, source in sources]
    if unknown:
        lines.append("These maps are of networks of real places whose files do not record where "
                     "their data come from; most such networks are built from OpenStreetMap "
                     "data, and then the notice above applies to them:")
        lines += [f"- {name}: {source}" for name, source in unknown]
    return "\n".join(lines) + "\n"
