"""A scenario as a SUMO network, through netconvert (plain node / edge XML in, ``.net.xml`` out).

Every road is a pair of opposite one-lane edges ``e<i>`` / ``-e<i>`` (a one-way road only ``e<i>``)
with the road's length; an uncertain road carries its blocking probability as ``pbp.p`` on both
edges, and the UGVs' starts and goals are junction parameters (see :mod:`networks.sumo_tools`).
"""

from __future__ import annotations

import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from sapcosim.networks.sumo_tools import (
    GOALS_PARAM,
    HAZARD_PARAM,
    PBP_PARAM,
    STARTS_PARAM,
    VCLASS,
    NetworkError,
    check_sumo_id,
    netconvert_message,
    run_tool,
    sumo_binary,
)
from sapcosim.sap.scenario import Scenario

DEFAULT_SPEED = 13.89  # m/s, 50 km/h


def _node_xml(scn: Scenario) -> ET.Element:
    """netconvert's plain ``<nodes>``: coordinates in metres, UGV starts and goals as params."""
    root = ET.Element("nodes")
    starts: dict[int, list[int]] = {}
    goals: dict[int, list[int]] = {}
    for i, (s, g) in enumerate(scn.ugvs):
        starts.setdefault(s, []).append(i)
        goals.setdefault(g, []).append(i)
    for i, nid in enumerate(scn.node_ids):
        node = ET.SubElement(root, "node", id=nid, x=f"{scn.xy[i, 0]:.3f}", y=f"{scn.xy[i, 1]:.3f}",
                             type="priority")
        for key, table in ((STARTS_PARAM, starts), (GOALS_PARAM, goals)):
            if i in table:
                ET.SubElement(node, "param", key=key, value=";".join(map(str, table[i])))
    return root


def _edge_xml(scn: Scenario, speed: float) -> ET.Element:
    """netconvert's plain ``<edges>``: one-lane edges ``e<i>`` / ``-e<i>`` (length in metres, speed in
    m/s), ``pbp.p`` on uncertain roads, ``pbp.hazard`` on roads that share a hazard."""
    root = ET.Element("edges")
    for i, e in enumerate(scn.edges):
        pairs = [(f"e{i}", e.u, e.v)] + ([] if e.oneway else [(f"-e{i}", e.v, e.u)])
        for eid, u, v in pairs:
            edge = ET.SubElement(root, "edge", id=eid, attrib={"from": scn.node_ids[u]},
                                 to=scn.node_ids[v], numLanes="1", speed=f"{speed:.2f}",
                                 length=f"{e.length:.3f}", allow=VCLASS)
            if e.p > 0.0:
                ET.SubElement(edge, "param", key=PBP_PARAM, value=f"{e.p:.6g}")
            if e.hazard:
                ET.SubElement(edge, "param", key=HAZARD_PARAM, value=e.hazard)
    return root


def scenario_to_net(scn: Scenario, out: str | Path, speed: float = DEFAULT_SPEED,
                    internal_links: bool = False) -> Path:
    """Write ``scn`` as a SUMO network through netconvert; returns the ``.net.xml`` path.

    ``speed`` is every lane's speed limit in m/s.  Coordinates are kept as they are (no offset), so the
    network's frame is the scenario's frame (metres).  ``internal_links``: junctions get internal
    lanes, as on networks from OSM (where SUMO lets no vehicle into a junction it cannot leave);
    the bundled networks have none.
    """
    out = Path(out)
    for nid in scn.node_ids:  # netconvert would only say "Invalid node id" on stderr
        check_sumo_id(nid, f"scenario {scn.name!r}: node")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="sap-net-") as tmp:
        nod = Path(tmp) / "plain.nod.xml"
        edg = Path(tmp) / "plain.edg.xml"
        ET.ElementTree(_node_xml(scn)).write(nod, encoding="utf-8", xml_declaration=True)
        ET.ElementTree(_edge_xml(scn, speed)).write(edg, encoding="utf-8", xml_declaration=True)
        cmd = [sumo_binary("netconvert"), "--node-files", nod.name, "--edge-files", edg.name,
               "--output-file", out.name, "--offset.disable-normalization", "true",
               "--no-turnarounds", "false", "--no-turnarounds.geometry", "false",
               "--junctions.corner-detail", "0", "--no-warnings", "true",
               "--default.junctions.radius", "1",
               "--no-internal-links", "false" if internal_links else "true"]
        proc = run_tool(cmd, tmp)
        if proc.returncode != 0 or not (Path(tmp) / out.name).exists():
            msg = netconvert_message(proc.stderr or proc.stdout)
            raise NetworkError(f"netconvert failed on scenario {scn.name}: {msg}")
        shutil.move(str(Path(tmp) / out.name), out)
    return out
