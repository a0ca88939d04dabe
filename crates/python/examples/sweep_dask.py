"""A sweep (maps x seeds) on a Dask cluster, with records identical to the sequential run.

    python crates/python/examples/sweep_dask.py [--workers 2] [--seeds 10] MAP...

Each task loads its map (once per worker process) and returns the `rcpso plan --json`
record as a dict, without the optimizer's wall-clock time; each run owns its random
generator, so where it runs does not matter: the records equal the sequential run's
for any number of workers. Run with no maps, it sweeps maps/paper.toml and
maps/random-200.toml.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from pathlib import Path
from typing import Any, Dict, List, Sequence

import rcpso

ROOT = Path(__file__).resolve().parents[3]


@functools.lru_cache(maxsize=None)
def load(path: str) -> rcpso.Map:
    """The map, loaded once per process (its decomposition is kept with it)."""
    return rcpso.Map.load(path)


def run(path: str, seed: int, settings: Dict[str, Any]) -> Dict[str, Any]:
    """One planning run's record, without the wall-clock time."""
    record = json.loads(rcpso.plan(load(path), seed=seed, **settings).to_json())
    del record["result"]["elapsed_ms"]
    return record


def tasks(maps: Sequence[str], seeds: Sequence[int]) -> List[tuple]:
    return [(m, s) for m in maps for s in seeds]


def sequential(maps: Sequence[str], seeds: Sequence[int], **settings: Any) -> List[Dict[str, Any]]:
    return [run(m, s, settings) for m, s in tasks(maps, seeds)]


def on_dask(client: Any, maps: Sequence[str], seeds: Sequence[int], **settings: Any) -> List[Dict[str, Any]]:
    """The same records, in the same order, computed on the cluster."""
    futures = [client.submit(run, m, s, settings, pure=False) for m, s in tasks(maps, seeds)]
    return client.gather(futures)


def main(argv: Sequence[str]) -> int:
    from dask.distributed import Client, LocalCluster

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("maps", nargs="*", default=[str(ROOT / "maps/paper.toml"), str(ROOT / "maps/random-200.toml")])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seeds", type=int, default=10)
    args = parser.parse_args(argv)
    seeds = list(range(args.seeds))
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True) as cluster, Client(cluster) as client:
        records = on_dask(client, args.maps, seeds)
    assert records == sequential(args.maps, seeds), "the cluster's records differ from the sequential run's"
    for (m, s), r in zip(tasks(args.maps, seeds), records):
        print(f"{Path(m).name:>20} seed {s:>3}: {r['result']['length']:.4f} (corridor optimum {r['corridor_optimum']:.4f})")
    print(f"{len(records)} records, identical to the sequential run")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
