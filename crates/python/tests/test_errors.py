"""Errors are exceptions with what and where; nothing crashes the interpreter."""

import numpy as np
import pytest

import rcpso
from conftest import MAPS

SQUARE = [(10, 10), (20, 10), (20, 20), (10, 20)]


def test_map_error_names_file_line_obstacle_vertex():
    text = (MAPS / "paper.toml").read_text().replace("[40, 288]", "[40, nan]", 1)
    with pytest.raises(rcpso.MapError) as e:
        rcpso.Map.from_toml(text, "broken.toml")
    assert isinstance(e.value, ValueError)
    assert e.value.file == "broken.toml"
    assert isinstance(e.value.line, int) and e.value.line > 1
    assert "broken.toml" in str(e.value)


def test_obstacle_and_vertex_of_polygons():
    bad = [SQUARE, [(30, 30), (40, 30), (40, float("inf")), (30, 40)]]
    with pytest.raises(rcpso.MapError) as e:
        rcpso.Map.from_polygons(bad, start=(1, 1), goal=(45, 45), bounds=(0, 0, 50, 50))
    assert (e.value.obstacle, e.value.vertex) == (1, 2)
    assert e.value.line is None
    self_crossing = [SQUARE, [(30, 30), (40, 40), (40, 30), (30, 40)]]
    with pytest.raises(rcpso.MapError) as e:
        rcpso.Map.from_polygons(self_crossing, start=(1, 1), goal=(45, 45), bounds=(0, 0, 50, 50))
    assert e.value.obstacle == 1
    with pytest.raises(rcpso.MapError) as e:
        rcpso.Map.from_polygons([SQUARE], start=(15, 15), goal=(45, 45), bounds=(0, 0, 50, 50))
    assert e.value.obstacle == 0 and "start" in str(e.value)


def test_bad_files():
    with pytest.raises(FileNotFoundError):
        rcpso.Map.load(MAPS / "no-such-map.toml")
    with pytest.raises(rcpso.MapError) as e:
        rcpso.Map.load(MAPS / "room.pgm", format="mesh")
    assert e.value.file.endswith("room.pgm")
    with pytest.raises(ValueError, match="format"):
        rcpso.Map.load(MAPS / "paper.toml", format="png")
    with pytest.raises(rcpso.MapError, match="robot"):
        rcpso.Map.load(MAPS / "paper.toml", robot_radius=1.0)


@pytest.mark.parametrize(
    "obstacles",
    [
        [[(0, 0), (1, 1)]],
        [[(0, 0, 0), (1, 1, 1), (2, 0, 1)]],
        [["a", "b", "c"]],
        [np.zeros((0, 2))],
        42,
        [[[[1, 2]]]],
    ],
)
def test_garbage_polygons_raise_value_errors(obstacles):
    with pytest.raises(ValueError):
        rcpso.Map.from_polygons(obstacles, start=(1, 1), goal=(2, 2), bounds=(0, 0, 50, 50))


def test_bad_plan_arguments():
    m = rcpso.Map.load(MAPS / "paper.toml")
    for kwargs in [
        {"optimizer": "nope"},
        {"corridor": "nope"},
        {"optimizer": "exact", "seed": 3},
        {"optimizer": "acs", "c1": 0.5},
        {"w_min": 0.1},
        {"inertia": "linear", "w": 0.3},
        {"random_factors": "sometimes"},
        {"particles": 0},
        {"iterations": 0},
        {"c1": float("nan")},
        {"decomposition": "mesh"},
        {"decomposition": 3},
        {"start": (float("nan"), 0), "goal": (1, 1)},
        {"start": (50, 250), "goal": (315, 35)},
    ]:
        with pytest.raises(ValueError):
            rcpso.plan(m, **kwargs)
    with pytest.raises(TypeError):
        rcpso.plan(m, no_such_setting=1)
    with pytest.raises(ValueError, match="max_work"):
        rcpso.plan(m, optimizer="acs", particles=10_000, max_work=1000)


def test_no_path_between_components():
    # A wall of obstacle across the room: two components.
    wall = [(0, 40), (100, 40), (100, 60), (0, 60)]
    m = rcpso.Map.from_polygons([wall], boundary=[(0, 0), (100, 0), (100, 100), (0, 100)], start=(50, 10), goal=(50, 90))
    with pytest.raises(rcpso.NoPathError):
        rcpso.plan(m)
    nav = rcpso.Navigator(m)
    with pytest.raises(rcpso.NoPathError):
        nav.shortest_path((50, 10), (50, 90))
    lengths = nav.lengths(np.array([[50, 10], [10, 10]], float), np.array([[50, 90], [90, 10]], float))
    assert np.isinf(lengths[0]) and lengths[1] == 80.0
    with pytest.raises(ValueError, match="pair 1"):
        nav.lengths(np.array([[50, 10], [50, 50]], float), np.array([[90, 10], [90, 10]], float))
    with pytest.raises(ValueError):
        nav.lengths(np.zeros((2, 3)), np.zeros((2, 3)))
    with pytest.raises(ValueError):
        nav.lengths(np.zeros((2, 2)), np.zeros((3, 2)))


def test_optimizer_arguments_and_cost_errors():
    from rcpso import optimize

    sphere = lambda X: (X**2).sum(axis=1)  # noqa: E731
    for kwargs in [
        {"variant": "nope"},
        {"random_factors": "x"},
        {"n_particles": 0},
        {"w": float("inf")},
        {"dimensions": 0},
        {"dimensions": 10**9},
        {"bounds": ([0, 0], [1, 1, 1])},
        {"bounds": (1.0, 0.0)},
    ]:
        args = {"dimensions": 3, "bounds": (-1.0, 1.0), **kwargs}
        with pytest.raises(ValueError):
            optimize.pso(sphere, **args)

    def failing(X):
        raise KeyError("from the cost")

    with pytest.raises(KeyError, match="from the cost"):
        optimize.pso(failing, 3, (-1.0, 1.0))
    with pytest.raises(ValueError, match="one number per row"):
        optimize.pso(lambda X: X, 3, (-1.0, 1.0))
    with pytest.raises(ValueError, match="callable"):
        optimize.pso(42, 3, (-1.0, 1.0))
