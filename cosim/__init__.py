"""cosim: the command line (and, later, the libsumo co-simulation loop and the batch runner)."""
