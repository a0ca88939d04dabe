"""Navigator: the global optimum for every query, batches in parallel and deterministic."""

import os
import subprocess
import sys

import numpy as np
import pytest

import rcpso
from conftest import MAPS, reference


def scen(path):
    rows = [l.split("\t") for l in path.read_text().splitlines()[1:] if l.strip()]
    a = np.array([[float(r[4]), float(r[5])] for r in rows])
    b = np.array([[float(r[6]), float(r[7])] for r in rows])
    return a, b, np.array([float(r[8]) for r in rows])


def test_mesh_scenario_lengths():
    m = rcpso.Map.load(MAPS / "l-corridor.mesh")
    a, b, optimal = scen(MAPS / "l-corridor.mesh.scen")
    lengths = rcpso.Navigator(m).lengths(a, b)
    # The scenario file prints 9 decimals.
    assert np.all(np.abs(lengths - optimal) < 1e-8)


def test_grid_scenario_never_longer_than_octile():
    m = rcpso.Map.load(MAPS / "warehouse.map")
    a, b, octile = scen(MAPS / "warehouse.map.scen")
    lengths = rcpso.Navigator(m).lengths(a + 0.5, b + 0.5)
    assert np.all(np.isfinite(lengths))
    assert np.all(lengths <= octile + 1e-8)
    # Any-angle paths beat octile ones somewhere, and never the straight line.
    assert np.any(lengths < octile - 1e-3)
    assert np.all(lengths >= np.hypot(*(b - a).T) - 1e-9)


def random_pairs(m, n, seed):
    rng = np.random.default_rng(seed)
    nav = rcpso.Navigator(m)
    x0, y0, x1, y1 = m.bounds
    pairs = []
    while len(pairs) < n:
        a = rng.uniform([x0, y0], [x1, y1])
        b = rng.uniform([x0, y0], [x1, y1])
        try:
            nav.shortest_path(tuple(a), tuple(b))
        except ValueError:
            continue  # a point in an obstacle
        pairs.append((a, b))
    return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])


def test_lengths_are_the_global_optimum_of_plan():
    m = rcpso.Map.from_toml(rcpso.generate_toml(40, seed=3))
    starts, goals = random_pairs(m, 12, 1)
    lengths = rcpso.Navigator(m).lengths(starts, goals)
    for a, b, length in zip(starts, goals, lengths):
        r = rcpso.plan(m, start=tuple(a), goal=tuple(b), corridor="global", optimizer="exact")
        assert r.length == pytest.approx(length, abs=1e-9)
        assert r.length <= r.dijkstra["length"] + 1e-9


def test_paper_map_from_every_decomposition():
    m = rcpso.Map.load(MAPS / "paper.toml")
    for method in ["maklink", "cdt"]:
        nav = rcpso.Navigator(m, m.decompose(method))
        assert abs(nav.shortest_path(m.start, m.goal).length - reference("GLOBAL_OPTIMUM")) < reference("TOLERANCE")
    assert "Navigator" in repr(rcpso.Navigator(m, "cdt"))


def test_a_query_over_its_work_budget_raises_value_error():
    m = rcpso.Map.load(MAPS / "paper.toml")
    with pytest.raises(ValueError, match=r"the global search stopped after \d+ units .* budget of 10 \(max_work\)"):
        rcpso.Navigator(m, max_work=10).shortest_path(m.start, m.goal)
    starts, goals = np.array([m.start]), np.array([m.goal])
    with pytest.raises(ValueError, match="pair 0: the global search stopped"):
        rcpso.Navigator(m, max_work=10).lengths(starts, goals)
    within = rcpso.Navigator(m, max_work=10_000).shortest_path(m.start, m.goal).length
    assert within == rcpso.Navigator(m).shortest_path(m.start, m.goal).length


def test_batches_equal_single_queries():
    m = rcpso.Map.from_toml(rcpso.generate_toml(100, seed=5))
    starts, goals = random_pairs(m, 50, 2)
    nav = rcpso.Navigator(m)
    paths = nav.shortest_paths(starts, goals)
    singles = [nav.shortest_path(tuple(a), tuple(b)) for a, b in zip(starts, goals)]
    assert [p.length for p in paths] == [p.length for p in singles]
    assert all(np.array_equal(p.points, q.points) for p, q in zip(paths, singles))
    assert np.array_equal(nav.lengths(starts, goals), np.array([p.length for p in paths]))
    assert all(np.array_equal(p.points[0], a) and np.array_equal(p.points[-1], b) for p, a, b in zip(paths, starts, goals))


SCRIPT = """
import numpy as np, rcpso, sys
m = rcpso.Map.from_toml(rcpso.generate_toml(100, seed=5))
rng = np.random.default_rng(4)
a = rng.uniform(0, 360, (400, 2)); b = rng.uniform(0, 360, (400, 2))
nav = rcpso.Navigator(m)
free = []
for i in range(400):
    try:
        nav.shortest_path(tuple(a[i]), tuple(b[i])); free.append(i)
    except ValueError:
        pass
sys.stdout.write(nav.lengths(a[free], b[free]).tobytes().hex())
"""


def test_same_bits_for_any_number_of_threads():
    outs = set()
    for threads in ["1", "2", "3"]:
        env = dict(os.environ, RAYON_NUM_THREADS=threads)
        out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, check=True, capture_output=True, text=True).stdout
        outs.add(out)
    assert len(outs) == 1 and len(next(iter(outs))) > 1000
