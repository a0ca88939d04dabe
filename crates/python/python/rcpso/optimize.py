"""Particle swarm optimization over a box, as pyswarms' ``GlobalBestPSO.optimize``
takes a problem: a vectorized cost ``cost(X: (n_particles, dimensions)) ->
(n_particles,)``, or the built-in :class:`CorridorCost` (the paper's path length
through a corridor of links, evaluated without calling Python).

>>> import numpy as np, rcpso.optimize as ro
>>> r = ro.pso(lambda X: (X ** 2).sum(axis=1), 3, (-5.0, 5.0), seed=1)
>>> bool(r.cost < 1e-6)
True
"""

from ._rcpso import CorridorCost, PsoResult, pso

__all__ = ["CorridorCost", "PsoResult", "pso"]
