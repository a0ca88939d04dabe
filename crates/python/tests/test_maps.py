"""Every format, numpy and shapely inputs, and the map's own accessors."""

import json

import numpy as np
import pytest

import rcpso
from conftest import MAPS, reference, without_time

TOL = reference("TOLERANCE")

# The paper's obstacles, as maps/paper.toml lists them.
PAPER = rcpso.Map.load(MAPS / "paper.toml")


@pytest.mark.parametrize(
    "name,kwargs,rectangular,endpoints",
    [
        ("paper.toml", {}, True, True),
        ("l-room.toml", {}, False, True),
        ("warehouse.toml", {}, False, True),
        ("l-room.geojson", {"robot_radius": 0.3}, False, True),
        ("warehouse.map", {}, False, False),
        ("room.yaml", {"robot_radius": 0.15}, False, False),
        ("l-corridor.mesh", {}, False, False),
    ],
)
def test_every_format_loads_and_plans(name, kwargs, rectangular, endpoints):
    m = rcpso.Map.load(MAPS / name, **kwargs)
    assert m.is_rectangular == rectangular
    assert (m.start is not None) == endpoints
    d = m.decompose()
    assert len(d.cells) > 0
    if endpoints:
        r = rcpso.plan(m, optimizer="exact", with_global=True)
        assert r.global_path["length"] <= r.length + 1e-9 <= r.dijkstra["length"] + 2e-9
    else:
        with pytest.raises(ValueError, match="no start and goal"):
            rcpso.plan(m)


def test_format_argument_overrides_the_extension(tmp_path):
    copy = tmp_path / "paper.txt"
    copy.write_bytes((MAPS / "paper.toml").read_bytes())
    with pytest.raises(ValueError, match="extension"):
        rcpso.Map.load(copy)
    m = rcpso.Map.load(copy, format="toml")
    assert m.name == "paper"


def paper_obstacles():
    return [o for o in PAPER.obstacles]


def test_from_polygons_lists_and_arrays_give_the_paper_map():
    # No pinned links: MAKLINK's own 23 links (README), Dijkstra differs from the paper's.
    lists = [o.tolist() for o in paper_obstacles()]
    kwargs = dict(start=(15, 335), goal=(315, 35), bounds=(0, 0, 360, 360))
    a = rcpso.Map.from_polygons(lists, **kwargs)
    b = rcpso.Map.from_polygons(paper_obstacles(), **kwargs)
    assert len(a.decompose()) == reference("LINKS_UNPINNED")
    assert a.to_toml() == b.to_toml()
    ra, rb = rcpso.plan(a, corridor="global", optimizer="exact"), rcpso.plan(b, corridor="global", optimizer="exact")
    assert without_time(json.loads(ra.to_json())) == without_time(json.loads(rb.to_json()))
    assert abs(ra.length - reference("GLOBAL_OPTIMUM")) < TOL
    assert abs(rcpso.plan(a, optimizer="exact").dijkstra["length"] - reference("DIJKSTRA_UNPINNED_LENGTH")) < 1e-3


def test_pinned_links_give_the_papers_dijkstra_path():
    text = (MAPS / "paper.toml").read_text()
    m = rcpso.Map.from_toml(text, "paper.toml")
    assert m.to_toml() == rcpso.Map.from_toml(m.to_toml()).to_toml()
    assert abs(rcpso.plan(m, optimizer="exact").dijkstra["length"] - reference("DIJKSTRA_LENGTH")) < TOL


def test_shapely_geometries():
    shapely = pytest.importorskip("shapely.geometry")
    polys = [shapely.Polygon(o) for o in paper_obstacles()]
    kwargs = dict(bounds=(0, 0, 360, 360))
    start, goal = shapely.Point(15, 335), shapely.Point(315, 35)
    a = rcpso.Map.from_polygons(polys, start=start, goal=goal, **kwargs)
    b = rcpso.Map.from_polygons(shapely.MultiPolygon(polys), start=(15, 335), goal=(315, 35), **kwargs)
    c = rcpso.Map.from_polygons([o.tolist() for o in paper_obstacles()], start=(15, 335), goal=(315, 35), **kwargs)
    assert a.to_toml() == b.to_toml() == c.to_toml()
    assert abs(rcpso.Navigator(a).shortest_path(a.start, a.goal).length - reference("GLOBAL_OPTIMUM")) < TOL


def test_shapely_boundary_and_radius_match_the_geojson_loader():
    shapely = pytest.importorskip("shapely.geometry")
    doc = json.loads((MAPS / "l-room.geojson").read_text())
    boundary = [f for f in doc["features"] if f["properties"].get("rcpso") == "boundary"][0]
    obstacles = [
        shapely.shape(f["geometry"])
        for f in doc["features"]
        if f["geometry"]["type"] in ("Polygon", "MultiPolygon") and f["properties"].get("rcpso") != "boundary"
    ]
    m = rcpso.Map.from_polygons(obstacles, boundary=shapely.shape(boundary["geometry"]), start=(1, 9), goal=(11, 2), robot_radius=0.3)
    assert not m.is_rectangular
    loaded = rcpso.Map.load(MAPS / "l-room.geojson", robot_radius=0.3)
    a = rcpso.Navigator(m).shortest_path((1, 9), (11, 2)).length
    b = rcpso.Navigator(loaded).shortest_path((1, 9), (11, 2)).length
    # Both grow by the same radius, each through its own path (spec or GeoJSON): the same
    # free space up to the boolean library's grid.
    assert abs(a - b) < 1e-6 * 12


def test_map_without_endpoints_plans_with_them():
    m = rcpso.Map.from_polygons(paper_obstacles(), bounds=(0, 0, 360, 360))
    assert m.start is None and m.goal is None
    with pytest.raises(ValueError, match="no start and goal"):
        rcpso.plan(m)
    r = rcpso.plan(m, start=(15, 335), goal=(315, 35), corridor="global", optimizer="exact")
    assert abs(r.length - reference("GLOBAL_OPTIMUM")) < TOL
    m2 = m.with_endpoints((15, 335), (315, 35))
    assert m2.start == (15.0, 335.0)
    with pytest.raises(ValueError):
        m.to_toml()


def test_accessors():
    assert PAPER.bounds == (0.0, 0.0, 360.0, 360.0)
    assert PAPER.robot_radius == 0.0
    assert len(PAPER.obstacles) == 6 and PAPER.obstacles[0].shape[1] == 2
    assert "Map(" in repr(PAPER)
    assert isinstance(rcpso.generate_toml(5, seed=1), str)
    g = rcpso.Map.from_toml(rcpso.generate_toml(250, seed=7))
    assert len(g.obstacles) == 250
