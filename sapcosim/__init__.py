"""sap-cosim: Scout-Assisted Planning with a SUMO co-simulation, in one namespace.

- :mod:`sapcosim.sap`: the planning core (a plain library: no SUMO);
- :mod:`sapcosim.networks`: SUMO networks <-> planning graphs;
- :mod:`sapcosim.osm_import`: ``cosim import-osm``;
- :mod:`sapcosim.cosim`: the applications (the ``cosim`` command, the co-simulation, batches).

Each imports only those before it.  The public Python API: ``from sapcosim import sap`` (then
``sap.Problem``) and ``from sapcosim.cosim.api import sumo_problem``.
"""
