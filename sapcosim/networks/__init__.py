"""networks: the layer between SUMO networks and the planning graph.

- :mod:`networks.sumo_net`: any ``.net.xml`` -> the planning graph
  (:class:`~networks.sumo_net.NetGraph`, lengths in metres);
- :mod:`networks.net_check`: the validation pass that runs before sumolib reads a network;
- :mod:`networks.scenario_net`: a scenario -> ``.net.xml`` through netconvert;
- :mod:`networks.sumo_tools`: the parameters kept in networks, SUMO's binaries and ids, running
  SUMO tools safely (:func:`~networks.sumo_tools.run_tool`), the layer's ``NetworkError``;
- :mod:`networks.generators`: the paper's three environments (``bridges``, ``islands``, ``random``)
  as seeded scenario generators;
- :mod:`networks.team`: choosing the UGVs' start and goal junctions on a network;
- :mod:`networks.bundle` and ``networks/data/``: the bundled SUMO networks of the three environments
  (``python -m sapcosim.networks.bundle`` rebuilds them).
"""
