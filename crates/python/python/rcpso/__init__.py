"""rcpso: global path planning for mobile robots among polygonal obstacles, after
"Robot Path Planning Based on Random Coding Particle Swarm Optimization".

- :class:`Map`: ``Map.load(path)`` (TOML, navigation meshes, Moving AI grids, ROS maps,
  GeoJSON) or ``Map.from_polygons(obstacles, ...)`` (lists, numpy arrays, shapely);
  ``map.decompose()`` gives the convex cells and free links as numpy arrays.
- :func:`plan`: one planning run as ``rcpso plan --json`` makes it (RCPSO, basic PSO,
  ACS or the exact corridor optimum), the same bits for the same seed.
- :class:`Navigator`: many global shortest-path queries on one map, batches in
  parallel with the GIL released.
- :mod:`rcpso.optimize`: the particle swarms over a vectorized Python cost (as
  pyswarms takes one) or the built-in corridor cost.

Errors are exceptions: :class:`MapError` (a ``ValueError``) for a refused map, with
``file``, ``line``, ``obstacle`` and ``vertex``; :class:`NoPathError` (a ``ValueError``)
where start and goal are not connected; ``ValueError`` for bad arguments.
"""

from ._rcpso import (
    Decomposition,
    Map,
    MapError,
    Navigator,
    NoPathError,
    Path,
    PlanResult,
    __version__,
    generate_toml,
    plan,
)
from . import optimize

__all__ = [
    "Decomposition",
    "Map",
    "MapError",
    "Navigator",
    "NoPathError",
    "Path",
    "PlanResult",
    "__version__",
    "generate_toml",
    "optimize",
    "plan",
]
