"""rcpso against pyswarms, pyvisgraph and extremitypathfinder, in one Python process, on
the same problems.

    python crates/python/bench/compare.py [--repeats 20] [--queries 20] [--bound 120]
    python crates/python/bench/compare.py --part swarms   # or queries
    python crates/python/bench/compare.py --smoke         # a few seconds: paper map only

Swarms: the paper's corridor (the nine links of its Dijkstra path), 60 particles, 200
iterations, c1 = c2 = 0.2, w = 0.28, bounds [0, 1]^9, the same numpy cost function for
pyswarms' GlobalBestPSO and rcpso.optimize.pso (per-coordinate r1, r2 for both, as
pyswarms draws them; and rcpso per particle, the paper's reading), and rcpso with the
built-in corridor cost (no Python per evaluation). Median wall-clock time per run.

Queries: the paper map and random maps of 250 and 1,000 obstacles (`rcpso generate
--obstacles N --seed 7`); the same random free start/goal pairs for every library;
build (rcpso: load + decomposition + navigator; pyvisgraph: VisGraph.build;
extremitypathfinder: store + prepare) and query times, and the largest length
difference from rcpso's. A peer that runs over --bound seconds (build or queries) is
stopped (SIGALRM) and reported as over the bound.
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import statistics
import tempfile
import time
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

import rcpso
from rcpso import optimize

Pair = Tuple[Tuple[float, float], Tuple[float, float]]


class OverBound(Exception):
    pass


def bounded(seconds: float, f: Callable, *args):
    """f(*args), or OverBound once `seconds` pass (SIGALRM: pure-Python peers stop)."""

    def alarm(signum, frame):
        raise OverBound()

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return f(*args)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def timed(f: Callable, *args):
    t = time.perf_counter()
    out = f(*args)
    return out, time.perf_counter() - t


def median_time(f: Callable, repeats: int) -> Tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        out, dt = timed(f)
        times.append(dt)
    return statistics.median(times), out


# --- swarms -----------------------------------------------------------------------------


def corridor_cost(start, goal, links) -> Callable[[np.ndarray], np.ndarray]:
    """The paper's Eq. 3-5 in numpy, vectorized over particles."""
    a, b = links[:, 0, :], links[:, 1, :]
    start, goal = np.asarray(start, float), np.asarray(goal, float)

    def cost(X: np.ndarray) -> np.ndarray:
        n = X.shape[0]
        pts = a[None] + (b - a)[None] * X[:, :, None]
        full = np.concatenate([np.broadcast_to(start, (n, 1, 2)), pts, np.broadcast_to(goal, (n, 1, 2))], axis=1)
        return np.sqrt((np.diff(full, axis=1) ** 2).sum(axis=2)).sum(axis=1)

    return cost


def swarm_table(title: str, runs: dict, repeats: int) -> None:
    print(f"{title}\n")
    print("| run | time per run | pyswarms / this | median length |")
    print("|---|---|---|---|")
    base = None
    for name, run in runs.items():
        run()  # warm up
        times, lengths = [], []
        for _ in range(repeats):
            length, dt = timed(run)
            times.append(dt)
            lengths.append(length)
        t = statistics.median(times)
        base = base or t
        print(f"| {name} | {t * 1e3:.3f} ms | {base / t:.1f}x | {statistics.median(lengths):.4f} |")
    print()


def swarms(repeats: int) -> None:
    # pyswarms' reporter writes report.log into the working directory (from its import
    # on): keep it out of the caller's.
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as scratch:
        os.chdir(scratch)
        try:
            swarms_here(repeats)
        finally:
            os.chdir(here)


def swarms_here(repeats: int) -> None:
    import logging

    from pyswarms.single import GlobalBestPSO

    logging.getLogger("pyswarms").setLevel(logging.ERROR)
    m = rcpso.Map.load(rcpso_map("paper.toml"))
    d = rcpso.plan(m, optimizer="exact").dijkstra
    f = corridor_cost(m.start, m.goal, d["links"])
    builtin = optimize.CorridorCost(m.start, m.goal, d["links"])
    k = len(d["links"])
    exact, _ = builtin.exact()
    settings = dict(n_particles=60, iters=200, c1=0.2, c2=0.2, w=0.28)
    seed = iter(range(10**6))

    def pyswarms_run(cost):
        np.random.seed(next(seed))
        opt = GlobalBestPSO(
            n_particles=60, dimensions=k, options={"c1": 0.2, "c2": 0.2, "w": 0.28}, bounds=(np.zeros(k), np.ones(k))
        )
        return opt.optimize(cost, iters=200, verbose=False)[0]

    def ours(cost, variant, factors):
        return lambda: optimize.pso(
            cost, k, (0.0, 1.0), variant=variant, random_factors=factors, seed=next(seed), **settings
        ).cost

    def table(cost):
        return {
            "pyswarms GlobalBestPSO (r1, r2 per coordinate)": lambda: pyswarms_run(cost),
            "rcpso basic PSO, per coordinate": ours(cost, "basic", "per-coordinate"),
            "rcpso basic PSO, per particle": ours(cost, "basic", "per-particle"),
            "rcpso RCPSO, per coordinate": ours(cost, "rcpso", "per-coordinate"),
            "rcpso RCPSO, per particle (the paper's)": ours(cost, "rcpso", "per-particle"),
        }

    X = np.random.default_rng(0).uniform(size=(60, k))
    call = statistics.median(timed(f, X)[1] for _ in range(2000))
    print(f"## Swarms: the paper's corridor ({k} links, exact optimum {exact:.4f}), 60 particles x 200 iterations\n")
    print(
        f"Median of {repeats} runs each. One call of the numpy cost on 60 particles takes "
        f"{call * 1e6:.0f} µs (median of 2,000); pyswarms calls it 200 times, rcpso's basic PSO "
        "201 (the initial swarm too), RCPSO 401 (its crossover children are evaluated in a "
        "second call per iteration).\n"
    )
    swarm_table("### The same numpy cost function for both", table(f), repeats)
    zeros = lambda X: np.zeros(X.shape[0])  # noqa: E731
    swarm_table("### The swarm's own work: a cost that returns zeros", table(zeros), repeats)
    builtin_runs = {"pyswarms GlobalBestPSO, numpy cost": lambda: pyswarms_run(f)}
    builtin_runs.update({f"{name}, built-in cost": run for name, run in table(builtin).items() if "rcpso" in name})
    swarm_table("### rcpso's built-in corridor cost (no Python per evaluation)", builtin_runs, repeats)


# --- queries ----------------------------------------------------------------------------


def rcpso_map(name: str) -> str:
    from pathlib import Path

    return str(Path(__file__).resolve().parents[3] / "maps" / name)


def free_pairs(m: rcpso.Map, nav: rcpso.Navigator, n: int, seed: int) -> List[Pair]:
    rng = np.random.default_rng(seed)
    x0, y0, x1, y1 = m.bounds
    pairs: List[Pair] = []
    while len(pairs) < n:
        a, b = rng.uniform([x0, y0], [x1, y1], (2, 2))
        try:
            nav.shortest_path(tuple(a), tuple(b))
        except ValueError:
            continue
        pairs.append(((float(a[0]), float(a[1])), (float(b[0]), float(b[1]))))
    return pairs


def path_length(points: Sequence) -> float:
    return sum(math.dist(p, q) for p, q in zip(points, points[1:]))


def with_pyvisgraph(obstacles: List[np.ndarray], pairs: List[Pair], bound: float):
    import pyvisgraph as vg

    polys = [[vg.Point(float(x), float(y)) for x, y in o] for o in obstacles]

    def build():
        g = vg.VisGraph()
        g.build(polys, workers=1, status=False)
        return g

    g, t_build = timed(bounded, bound, build)

    def queries():
        return [path_length([(p.x, p.y) for p in g.shortest_path(vg.Point(*a), vg.Point(*b))]) for a, b in pairs]

    lengths, t_query = timed(bounded, bound, queries)
    return t_build, t_query, np.array(lengths)


def with_extremitypathfinder(m: rcpso.Map, obstacles: List[np.ndarray], pairs: List[Pair], bound: float):
    from extremitypathfinder import PolygonEnvironment

    x0, y0, x1, y1 = m.bounds
    boundary = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]  # counter-clockwise
    holes = [[tuple(map(float, v)) for v in o[::-1]] for o in obstacles]  # clockwise

    def build():
        env = PolygonEnvironment()
        env.store(boundary, holes, validate=False)
        env.prepare()
        return env

    env, t_build = timed(bounded, bound, build)

    def queries():
        return [env.find_shortest_path(a, b)[1] for a, b in pairs]

    lengths, t_query = timed(bounded, bound, queries)
    return t_build, t_query, np.array([math.inf if x is None else x for x in lengths])


def queries(n_queries: int, bound: float, sizes: Sequence[Optional[int]]) -> None:
    print(f"## Queries: {n_queries} random free start/goal pairs per map; peers bounded at {bound:.0f} s\n")
    print("| map | library | build | queries | build + queries | ratio to rcpso (build + queries) | largest length difference |")
    print("|---|---|---|---|---|---|---|")
    for n in sizes:
        if n is None:
            text = open(rcpso_map("paper.toml")).read()
            label = "paper (6 obstacles)"
        else:
            text = rcpso.generate_toml(n, seed=7)
            label = f"random, {n} obstacles"

        def build():
            m = rcpso.Map.from_toml(text)
            return m, rcpso.Navigator(m)

        (m, nav), t_build = timed(build)
        pairs = free_pairs(m, nav, n_queries, seed=11)
        starts = np.array([a for a, _ in pairs])
        goals = np.array([b for _, b in pairs])
        ours, t_query = timed(nav.lengths, starts, goals)
        _, t_seq = timed(lambda: [nav.shortest_path(a, b).length for a, b in pairs])
        ours_total = t_build + t_query
        print(
            f"| {label} | rcpso (batch on 2 cores; one by one {t_seq * 1e3:.1f} ms) | {t_build * 1e3:.1f} ms | "
            f"{t_query * 1e3:.2f} ms | {ours_total * 1e3:.1f} ms | 1 | 0 |"
        )
        obstacles = m.obstacles
        for name, run in [
            ("pyvisgraph", lambda: with_pyvisgraph(obstacles, pairs, bound)),
            ("extremitypathfinder", lambda: with_extremitypathfinder(m, obstacles, pairs, bound)),
        ]:
            try:
                tb, tq, lengths = run()
            except OverBound:
                print(f"| {label} | {name} | over {bound:.0f} s (stopped) | — | > {bound:.0f} s | > {bound / ours_total:.0f}x | — |")
                continue
            diff = float(np.max(np.abs(lengths - ours)))
            print(
                f"| {label} | {name} | {tb:.3f} s | {tq * 1e3:.1f} ms | {tb + tq:.3f} s | "
                f"{(tb + tq) / ours_total:.0f}x | {diff:.1e} |"
            )
    print()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--queries", type=int, default=20)
    parser.add_argument("--bound", type=float, default=120.0)
    parser.add_argument("--part", choices=["all", "swarms", "queries"], default="all")
    parser.add_argument("--smoke", action="store_true", help="paper map only, 3 repeats")
    args = parser.parse_args()
    if args.smoke:
        swarms(3)
        queries(5, 30.0, [None])
        return
    if args.part in ("all", "swarms"):
        swarms(args.repeats)
    if args.part in ("all", "queries"):
        queries(args.queries, args.bound, [None, 250, 1000])


if __name__ == "__main__":
    main()
