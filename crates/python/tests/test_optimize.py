"""rcpso.optimize.pso: a Python cost and the built-in corridor cost drive the same swarm."""

import numpy as np
import pytest

import rcpso
from conftest import MAPS, reference
from rcpso import optimize


@pytest.fixture(scope="module")
def corridor():
    m = rcpso.Map.load(MAPS / "paper.toml")
    d = rcpso.plan(m, optimizer="exact").dijkstra
    return optimize.CorridorCost(m.start, m.goal, d["links"]), m


def numpy_length(start, goal, links):
    """The paper's Eq. 3-5 in numpy: what a pyswarms user writes."""
    a, b = links[:, 0, :], links[:, 1, :]

    def cost(X):
        pts = a[None, :, :] + (b - a)[None, :, :] * X[:, :, None]
        n = X.shape[0]
        full = np.concatenate([np.broadcast_to(start, (n, 1, 2)), pts, np.broadcast_to(goal, (n, 1, 2))], axis=1)
        return np.sqrt((np.diff(full, axis=1) ** 2).sum(axis=2)).sum(axis=1)

    return cost


def test_builtin_cost_is_plan_bit_for_bit(corridor):
    cc, m = corridor
    assert cc.dimensions == 9
    for seed in [0, 3]:
        r = optimize.pso(cc, 9, (0.0, 1.0), seed=seed)
        p = rcpso.plan(m, seed=seed)
        assert np.array_equal(r.position, p.p)
        assert r.cost == p.length
        assert np.array_equal(r.convergence, p.convergence)
        assert r.evaluations == p.evaluations
    basic = optimize.pso(cc, 9, (0.0, 1.0), variant="basic", seed=7, random_factors="per-coordinate")
    p = rcpso.plan(m, optimizer="pso", seed=7, random_factors="per-coordinate")
    assert np.array_equal(basic.position, p.p) and basic.cost == p.length


def test_python_cost_gives_the_same_swarm(corridor):
    cc, _ = corridor
    calls = []

    def cost(X):
        calls.append(X.shape)
        assert X.flags.c_contiguous and X.dtype == np.float64
        return cc(X)

    a = optimize.pso(cost, 9, (np.zeros(9), np.ones(9)), seed=2, random_factors="per-coordinate")
    b = optimize.pso(cc, 9, (0.0, 1.0), seed=2, random_factors="per-coordinate")
    assert a.cost == b.cost and np.array_equal(a.position, b.position)
    assert np.array_equal(a.convergence, b.convergence)
    assert calls[0] == (60, 9) and len(calls) >= 200


def test_numpy_cost_reaches_the_exact_optimum(corridor):
    cc, m = corridor
    d = rcpso.plan(m, optimizer="exact").dijkstra
    f = numpy_length(np.array(m.start), np.array(m.goal), d["links"])
    X = np.random.default_rng(0).uniform(size=(7, 9))
    assert np.allclose(f(X), cc(X), rtol=1e-14, atol=0)
    r = optimize.pso(f, 9, (0.0, 1.0), seed=0)
    assert r.cost - reference("EXACT_OPTIMUM") < 1e-3
    length, p = cc.exact()
    assert abs(length - reference("EXACT_OPTIMUM")) < reference("TOLERANCE") and p.shape == (9,)


def test_seeds_and_readings():
    sphere = lambda X: (X**2).sum(axis=1)  # noqa: E731
    a = optimize.pso(sphere, 4, (-5.0, 5.0), seed=1)
    b = optimize.pso(sphere, 4, (-5.0, 5.0), seed=1)
    c = optimize.pso(sphere, 4, (-5.0, 5.0), seed=1, random_factors="per-coordinate")
    assert np.array_equal(a.position, b.position) and a.cost == b.cost
    assert not np.array_equal(a.position, c.position)
    assert a.cost < 1e-6 and c.cost < 1e-6
    cost, pos = a
    assert cost == a.cost and np.array_equal(pos, a.position)
    assert a.iterations == 200 and a.evaluations > 60 * 200
    assert "PsoResult" in repr(a)
    # Bounds per coordinate.
    shifted = optimize.pso(lambda X: ((X - 3.0) ** 2).sum(axis=1), 2, ([2.5, 2.5], [4.0, 4.0]), variant="basic", iters=100)
    assert np.allclose(shifted.position, 3.0, atol=1e-3)
