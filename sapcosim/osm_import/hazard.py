"""Hazard model: blocking probabilities of roads from what OpenStreetMap says about them.

Each road gets ``p = 1 - prod(1 - p_i)`` over the reasons that apply to it: its road class (OSM
``highway``), ``bridge=*``, ``tunnel=*``, ``ford=*``, and closeness to water (waterways, riverbanks,
coastlines, water bodies). Every road with ``p >= min_p`` keeps its p (at most ``max_uncertain`` of
them, the most hazardous, when a cap is set; by default there is none), one-way roads included (a
UGV turned back on one reverses to the junction it came from); every other road is certain. All
defaults can be overridden by a TOML file with the same tables as :func:`hazard_tables`:
probabilities are numbers in [0, 1], ``distance_m`` a finite number >= 0, ``max_uncertain`` a whole
number >= 0 (booleans are not numbers; ``inf`` and ``nan`` are refused).
"""

from __future__ import annotations

import math
from copy import deepcopy
from dataclasses import dataclass
from difflib import get_close_matches
from pathlib import Path
from typing import Any

from sapcosim.networks.sumo_tools import NetworkError
from sapcosim.sap.documents import check_keys, read_document


def hazard_tables() -> dict[str, Any]:
    """The default hazard tables (probabilities in [0, 1], distances in metres)."""
    return {
        "road_class": {  # base p by OSM highway class (netconvert type ``highway.<class>``)
            "motorway": 0.02, "motorway_link": 0.03, "trunk": 0.03, "trunk_link": 0.04,
            "primary": 0.05, "primary_link": 0.05, "secondary": 0.07, "secondary_link": 0.07,
            "tertiary": 0.09, "tertiary_link": 0.09, "unclassified": 0.12, "residential": 0.12,
            "living_street": 0.12, "service": 0.15, "track": 0.2, "default": 0.1,
        },
        "features": {"bridge": 0.5, "tunnel": 0.35, "ford": 0.6},  # p of the structure itself
        "water": {"distance_m": 50.0, "p": 0.25},  # roads this close to water: flooding, debris
        "selection": {"max_uncertain": None, "min_p": 0.1},  # None: no cap
    }


def check_max_uncertain(value: object, what: str) -> int:
    """``value`` as the number of uncertain roads: a whole number >= 0, else NetworkError."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise NetworkError(f"{what} must be a whole number >= 0, got {value!r}")
    if value < 0:
        raise NetworkError(f"{what} must be a whole number >= 0, got {value}")
    return value


def _check_value(table: str, key: str, value: object, where: str) -> float | int:
    """``value`` if it is valid for ``[table] key`` of a hazard file, else NetworkError."""
    what = f"{where}[{table}] {key}"
    if table == "selection" and key == "max_uncertain":
        return check_max_uncertain(value, what)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise NetworkError(f"{what} must be a number, got {value!r}")
    if not math.isfinite(value):
        raise NetworkError(f"{what} must be a finite number, got {value!r}")
    if table in ("road_class", "features") or key in ("p", "min_p"):
        if not 0.0 <= value <= 1.0:
            raise NetworkError(f"{what}={value} is outside [0, 1]")
    elif value < 0:
        raise NetworkError(f"{what}={value} must not be negative")
    return value


#: OSM ``highway`` values a passenger car may drive besides the tables' own (a key of
#: ``[road_class]`` close to one of these, or to a default, and not one itself, is a typo)
OSM_ROAD_CLASSES = ("road", "busway", "escape", "raceway", "bus_guideway", "construction",
                    "services", "rest_area")


def _check_road_classes(values: dict[str, Any], where: str) -> None:
    """Refuse ``[road_class]`` keys that cannot be an OSM highway value: netconvert's type
    (``highway.residential``) and near-misses of a known class (``residentail``), which were
    taken as classes no road has, and so ignored.  Other keys stay: OSM has more classes."""
    known = [*hazard_tables()["road_class"], *OSM_ROAD_CLASSES]
    for key in values:
        if key in known:
            continue
        if "." in key:
            raise NetworkError(f"{where}: {key!r} is not an OSM highway value (write "
                               f"{key.rsplit('.', 1)[-1]!r}, without the netconvert type)")
        near = get_close_matches(key, known, 1, 0.8)
        if near:
            raise NetworkError(f"{where}: unknown road class {key!r} (did you mean "
                               f"{near[0]!r}?)")


def load_hazard(path: str | Path | None) -> dict[str, Any]:
    """Default tables updated by a TOML file (unknown tables or keys, or bad values, are an error)."""
    cfg = hazard_tables()
    if path is None:
        return cfg
    p = Path(path)
    user = read_document(p, "hazard", "toml", NetworkError)
    merged = deepcopy(cfg)
    for table, values in user.items():
        if table not in cfg:
            raise NetworkError(f"{p.name}: unknown hazard table [{table}]")
        if not isinstance(values, dict):
            raise NetworkError(f"{p.name}: {table} must be a table ([{table}] and its keys)")
        if table != "road_class":
            check_keys(values, cfg[table], f"[{table}] of {p.name}", error=NetworkError)
        else:
            _check_road_classes(values, f"[road_class] of {p.name}")
        for key, value in values.items():
            merged[table][key] = _check_value(table, key, value, f"{p.name}: ")
    return merged


@dataclass
class RoadHazard:
    """Hazard of one road (a SUMO edge and its opposite): p and the reasons, water distance in m."""

    edge: str
    name: str
    reasons: list[str]
    p: float
    two_way: bool
    water_m: float


def road_hazard(edge: str, name: str, road_class: str, tags: dict[str, str], water_m: float,
                two_way: bool, cfg: dict[str, Any]) -> RoadHazard:
    """Combine the reasons that apply to one road: ``p = 1 - prod(1 - p_i)``, rounded to 4 places.

    ``road_class`` is the OSM ``highway`` value, ``tags`` the edge's OSM tags (SUMO edge params),
    ``water_m`` its distance to the nearest water (metres).
    """
    parts: list[tuple[str, float]] = []
    base = cfg["road_class"].get(road_class, cfg["road_class"].get("default", 0.1))
    parts.append((road_class or "road", float(base)))
    for feat, pf in cfg["features"].items():
        val = tags.get(feat, "no")
        if val not in ("no", "", "0"):
            parts.append((feat, float(pf)))
    if water_m <= cfg["water"]["distance_m"]:
        parts.append((f"water {water_m:.0f} m", float(cfg["water"]["p"])))
    keep = 1.0
    for _, pi in parts:
        keep *= 1.0 - pi
    return RoadHazard(edge, name, [r for r, _ in parts], round(1.0 - keep, 4), two_way, water_m)


def select_uncertain(roads: list[RoadHazard], cfg: dict[str, Any],
                     max_uncertain: int | None = None) -> list[RoadHazard]:
    """The roads with ``p >= min_p``, highest p first: all of them, or the K most hazardous.

    K is ``max_uncertain`` if given, else ``cfg["selection"]["max_uncertain"]`` (None: no cap).
    """
    cap = cfg["selection"]["max_uncertain"] if max_uncertain is None else max_uncertain
    k = None if cap is None else check_max_uncertain(cap, "max_uncertain")
    cands = [r for r in roads if r.p >= cfg["selection"]["min_p"]]
    cands.sort(key=lambda r: (-r.p, r.water_m, r.edge))
    return cands if k is None else cands[:k]
