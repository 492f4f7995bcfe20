"""osm_import: ``cosim import-osm``, an OpenStreetMap extract -> a SUMO network with hazards.

- :mod:`osm_import.osm_read`: checks and scans an extract (``.osm``, ``.osm.gz``, ``.osm.pbf``) with
  osmium: counts, and the water as lon/lat polylines;
- :mod:`osm_import.hazard`: the hazard model, a blocking probability per road from its OSM tags and its
  distance to water (metres), tables overridable by a TOML file;
- :mod:`osm_import.importer`: netconvert, the hazard model, ``pbp.p`` on the uncertain roads, and the
  output folder (network, netconvert configuration and log, hazard tables, preview, ``import.json``);
- :mod:`osm_import.preview`: ``preview.png`` of the imported district.
"""
