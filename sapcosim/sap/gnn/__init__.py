"""SAP-LIAP's value-change GNN (needs torch): model, input features, training data, training, weights.

- :mod:`sap.gnn.model`: the GATv2 network, its inputs and :class:`LIAPPredictor` (what SAP-LIAP
  calls), and the weights files (the shipped ones in ``sap/gnn/weights/``);
- :mod:`sap.gnn.features`: the shortest-path input features (numpy / scipy only);
- :mod:`sap.gnn.data`: labelled examples on the GNN's own random training graphs, stored as shards;
- :mod:`sap.gnn.train`: the fit.

The planners import this package only when SAP-LIAP is asked for, so the other planners run
without torch.
"""

from sapcosim.sap.gnn.model import LIAPPredictor

__all__ = ["LIAPPredictor"]
