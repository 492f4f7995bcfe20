"""cosim: the applications on top of the planners.

- :mod:`cosim.cli`: the ``cosim`` command line (the one place that turns errors into exit codes);
- :mod:`cosim.mission`: the SUMO co-simulation of one mission (libsumo), a package;
- :mod:`cosim.pipeline`: the run pipeline shared by ``sim``, ``batch`` and ``run``;
- :mod:`cosim.rows`: the one result-row schema of a run;
- :mod:`cosim.runner`: ``cosim run``: a mission to a complete run folder;
- :mod:`cosim.run_config`: ``cosim run``'s configuration files (``-c``, ``--save-configuration``);
- :mod:`cosim.api`: the public Python API on a SUMO network (``sumo_problem``, ``run_sumo``);
- :mod:`cosim.batch`: ``cosim batch``: seeded experiment grids to ``results.csv``;
- :mod:`cosim.pool`: the process pool of the batch (Ray where a study outgrows one machine);
- :mod:`cosim.report`: ``cosim report``: tables and plots of a batch;
- :mod:`cosim.trajectory_plot`: the figure of one mission;
- :mod:`cosim.replay_page`, :mod:`cosim.index_page`: ``replay.html`` of a run folder and
  ``index.html`` of a batch, self-contained browser pages (:mod:`cosim.pages`: what they share;
  :mod:`cosim.page_geometry`: their simplified geometry; :mod:`cosim.fcd`: SUMO's FCD read);
- :mod:`cosim.uav`: UAV flight kinematics of the co-simulation;
- :mod:`cosim.gnn_pipeline`: ``cosim train-gnn``: the GNN's data and training.
"""
