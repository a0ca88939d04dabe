"""The paper's numbers from Python (the constants of crates/reference)."""

import numpy as np
import pytest

import rcpso
from conftest import MAPS, reference, table_ii

TOL = reference("TOLERANCE")


@pytest.fixture(scope="module")
def paper():
    return rcpso.Map.load(MAPS / "paper.toml")


def test_dijkstra_and_exact_corridor_optimum(paper):
    r = rcpso.plan(paper, optimizer="exact")
    assert abs(r.dijkstra["length"] - reference("DIJKSTRA_LENGTH")) < TOL
    assert round(r.dijkstra["length"], 3) == table_ii("Dijkstra")
    assert abs(r.length - reference("EXACT_OPTIMUM")) < TOL
    assert r.length == r.corridor_optimum
    assert len(r.p) == 9 and r.convergence.size == 0


def test_rcpso_reaches_the_exact_optimum(paper):
    r = rcpso.plan(paper, seed=0)
    assert r.length - reference("EXACT_OPTIMUM") < 1e-3
    assert r.length >= r.corridor_optimum - 1e-9
    assert r.points.shape[1] == 2 and r.points.dtype == np.float64
    assert np.array_equal(r.points[0], [15.0, 335.0])
    assert np.array_equal(r.points[-1], [315.0, 35.0])
    assert r.convergence.shape == (200,)
    assert np.all(np.diff(r.convergence) <= 0)
    assert set(r.statistics) == {"E", "D"} and r.statistics["E"].shape == (200,)
    # RCPSO stays under the paper's own result (439.248).
    assert r.length < table_ii("RCPSO")


def test_global_optimum(paper):
    r = rcpso.plan(paper, corridor="global", optimizer="exact")
    assert abs(r.length - reference("GLOBAL_OPTIMUM")) < TOL
    g = rcpso.plan(paper, with_global=True)
    assert abs(g.global_path["length"] - reference("GLOBAL_OPTIMUM")) < TOL
    nav = rcpso.Navigator(paper)
    path = nav.shortest_path(paper.start, paper.goal)
    assert abs(path.length - reference("GLOBAL_OPTIMUM")) < TOL
    # The navigator's path is the global optimum, bit for bit.
    assert path.length == r.length


def test_acs_on_the_grid(paper):
    r = rcpso.plan(paper, optimizer="acs", seed=0)
    assert abs(r.length - reference("GRID_OPTIMUM")) < TOL
    assert round(r.length, 3) == table_ii("ACS")


def test_basic_pso_is_worse_than_rcpso(paper):
    best_basic = min(rcpso.plan(paper, optimizer="pso", seed=s).length for s in range(5))
    assert best_basic > reference("EXACT_OPTIMUM") + 1e-3


def test_decomposition_arrays(paper):
    d = paper.decompose()
    assert d.links.shape == (int(reference_links()), 2, 2)
    assert len(d.link_kinds) == len(d)
    assert d.link_kinds[:9] == ["pinned"] * 9
    assert all(c.ndim == 2 and c.shape[1] == 2 for c in d.cells)
    assert len(d.cell_links) == len(d.cells)
    # Every link bounds exactly two cells.
    counts = np.bincount(np.concatenate([np.array(c, dtype=int) for c in d.cell_links]))
    assert np.all(counts == 2)


def reference_links() -> int:
    import re

    from conftest import ROOT

    text = (ROOT / "crates/reference/src/lib.rs").read_text()
    nine = re.search(r"NINE_LINKS: \[Link; (\d+)\]", text).group(1)
    other = re.search(r"OTHER_LINKS: \[Link; (\d+)\]", text).group(1)
    return int(nine) + int(other)
