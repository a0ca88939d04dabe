"""A sweep on a Dask LocalCluster of worker processes gives the sequential run's records."""

import os
import sys

import pytest

from conftest import ROOT

distributed = pytest.importorskip("dask.distributed")

EXAMPLES = str(ROOT / "crates/python/examples")


def example():
    """The example module, importable by name here and in the worker processes (which
    inherit PYTHONPATH), so that its functions travel by reference."""
    if EXAMPLES not in sys.path:
        sys.path.insert(0, EXAMPLES)
    paths = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    if EXAMPLES not in paths:
        os.environ["PYTHONPATH"] = os.pathsep.join([EXAMPLES, *paths])
    import sweep_dask

    return sweep_dask


MAPS = [str(ROOT / "maps/paper.toml"), str(ROOT / "maps/random-200.toml")]
SEEDS = [0, 1, 2]


@pytest.fixture(scope="module")
def sweep():
    module = example()
    return module, module.sequential(MAPS, SEEDS, optimizer="rcpso", iterations=50)


@pytest.mark.parametrize("workers", [1, 2])
def test_local_cluster_records_equal_the_sequential_run(sweep, workers):
    module, expected = sweep
    assert len(expected) == len(MAPS) * len(SEEDS)
    assert len({r["result"]["length"] for r in expected}) > 1
    with distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == workers
        got = module.on_dask(client, MAPS, SEEDS, optimizer="rcpso", iterations=50)
    assert got == expected
