"""Turns what users pass (lists, numpy arrays, shapely geometries or anything with
``__geo_interface__``) into the float64 arrays the native module takes."""

from __future__ import annotations

from typing import Any, List, Optional, Tuple

import numpy as np


def _geo(obj: Any) -> Optional[dict]:
    geo = getattr(obj, "__geo_interface__", None)
    if geo is None and isinstance(obj, dict) and "type" in obj:
        geo = obj
    return geo


def ring(obj: Any, what: str) -> np.ndarray:
    """One ring as a ``(k, 2)`` float64 array (a closing vertex equal to the first is
    dropped). A polygon geometry gives its exterior ring."""
    geo = _geo(obj)
    if geo is not None:
        kind = geo.get("type")
        if kind == "Polygon":
            coords = geo["coordinates"][0]
        elif kind in ("LinearRing", "LineString"):
            coords = geo["coordinates"]
        else:
            raise ValueError(f"{what}: a {kind} geometry is not a polygon")
    else:
        coords = obj
    try:
        a = np.array(coords, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected a sequence of (x, y) points ({e})") from None
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"{what}: expected shape (k, 2), got {a.shape}")
    if len(a) > 1 and np.array_equal(a[0], a[-1]):
        a = a[:-1]
    return np.ascontiguousarray(a)


def polygons(obj: Any) -> List[np.ndarray]:
    """Obstacles: a sequence of rings or polygons, a MultiPolygon or a
    GeometryCollection / FeatureCollection of polygons."""
    geo = _geo(obj)
    if geo is not None:
        kind = geo.get("type")
        if kind == "Polygon":
            return [ring(geo, "obstacle 0")]
        if kind == "MultiPolygon":
            return [
                ring({"type": "Polygon", "coordinates": p}, f"obstacle {i}")
                for i, p in enumerate(geo["coordinates"])
            ]
        if kind == "GeometryCollection":
            return [ring(g, f"obstacle {i}") for i, g in enumerate(geo["geometries"])]
        if kind == "FeatureCollection":
            return [ring(f["geometry"], f"obstacle {i}") for i, f in enumerate(geo["features"])]
        raise ValueError(f"obstacles: a {kind} geometry holds no polygons")
    if isinstance(obj, np.ndarray) and obj.ndim == 3:
        return [ring(r, f"obstacle {i}") for i, r in enumerate(obj)]
    try:
        items = list(obj)
    except TypeError:
        raise ValueError("obstacles: expected a sequence of polygons") from None
    return [ring(r, f"obstacle {i}") for i, r in enumerate(items)]


def point(obj: Any, what: str) -> Optional[Tuple[float, float]]:
    """A point as ``(x, y)``: a pair, a numpy array or a Point geometry."""
    if obj is None:
        return None
    geo = _geo(obj)
    if geo is not None:
        if geo.get("type") != "Point":
            raise ValueError(f"{what}: a {geo.get('type')} geometry is not a point")
        obj = geo["coordinates"]
    try:
        a = np.asarray(obj, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected (x, y) ({e})") from None
    if a.shape != (2,):
        raise ValueError(f"{what}: expected (x, y), got {a.size} numbers")
    return (float(a[0]), float(a[1]))


def read(path: Any) -> Tuple[str, bytes]:
    """The file's name as messages show it, and its bytes."""
    import os

    shown = os.fspath(path)
    with open(shown, "rb") as f:
        return shown, f.read()


def read_beside(path: str, name: str) -> bytes:
    """A file named in a map file (a ROS map's image), relative to the map file."""
    import os

    with open(os.path.join(os.path.dirname(path) or ".", name), "rb") as f:
        return f.read()
