"""The Python side of the co-simulation and the ``mrpquad`` command line."""
