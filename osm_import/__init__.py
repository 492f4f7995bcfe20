"""osm_import: OpenStreetMap extract -> netconvert -> hazard model -> SUMO network with PBP parameters."""
