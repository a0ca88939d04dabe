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


def _parts(geo: dict) -> List[Any]:
    """The polygons of a geometry: itself, or a multi-geometry's or collection's."""
    kind = geo.get("type")
    if kind in ("Polygon", "LinearRing", "LineString"):
        return [geo]
    if kind == "MultiPolygon":
        return [{"type": "Polygon", "coordinates": p} for p in geo["coordinates"]]
    if kind == "GeometryCollection":
        return [p for g in geo["geometries"] for p in _parts(_geo(g) or g)]
    if kind == "FeatureCollection":
        return [p for f in geo["features"] for p in _parts(_geo(f["geometry"]) or {})]
    if kind == "Feature":
        return _parts(_geo(geo["geometry"]) or {})
    raise ValueError(f"obstacles: a {kind} geometry holds no polygons")


def polygons(obj: Any) -> List[np.ndarray]:
    """Obstacles, in order: a sequence of rings (sequences of ``(x, y)`` or ``(k, 2)``
    arrays) or polygon geometries, a ``(n, k, 2)`` array, or a MultiPolygon,
    GeometryCollection or FeatureCollection; multi-geometries in a sequence count one
    obstacle per polygon."""
    geo = _geo(obj)
    if geo is not None:
        items: List[Any] = _parts(geo)
    else:
        try:
            given = list(obj)
        except TypeError:
            raise ValueError("obstacles: expected a sequence of polygons") from None
        items = []
        for item in given:
            g = _geo(item)
            items.extend(_parts(g) if g is not None else [item])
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
