"""Seeds give the command line's bits: `rcpso plan MAP --json` and `rcpso.plan(...).to_json()`
are the same document (but the optimizer's wall-clock time)."""

import contextlib
import json
import os
import subprocess

import pytest

import rcpso
from conftest import ROOT, without_time


def cli_record(cli, *args):
    out = subprocess.run(
        [cli, "plan", *map(str, args), "--json"], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout
    return json.loads(out)


@contextlib.contextmanager
def chdir(path):
    cwd = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(cwd)


CASES = [
    ("maps/paper.toml", [], {}, {}),
    ("maps/paper.toml", ["--seed", "3"], {"seed": 3}, {}),
    ("maps/paper.toml", ["--optimizer", "pso", "--seed", "7"], {"optimizer": "pso", "seed": 7}, {}),
    ("maps/paper.toml", ["--optimizer", "acs", "--seed", "2"], {"optimizer": "acs", "seed": 2}, {}),
    ("maps/paper.toml", ["--optimizer", "exact", "--corridor", "global"], {"optimizer": "exact", "corridor": "global"}, {}),
    (
        "maps/paper.toml",
        ["--random-factors", "per-coordinate", "--seed", "5", "--particles", "30", "--iterations", "50", "--w", "0.5"],
        {"random_factors": "per-coordinate", "seed": 5, "particles": 30, "iterations": 50, "w": 0.5},
        {},
    ),
    (
        "maps/paper.toml",
        ["--inertia", "exponential", "--w-min", "0.2", "--w-max", "0.8", "--global"],
        {"inertia": "exponential", "w_min": 0.2, "w_max": 0.8, "with_global": True},
        {},
    ),
    ("maps/random-200.toml", ["--seed", "1"], {"seed": 1}, {}),
    ("maps/warehouse.toml", ["--corridor", "global"], {"corridor": "global"}, {}),
    ("maps/l-room.geojson", ["--robot-radius", "0.3", "--seed", "4"], {"seed": 4}, {"robot_radius": 0.3}),
    ("maps/warehouse.map", ["--start", "1.5,1.5", "--goal", "22.5,14.5"], {"start": (1.5, 1.5), "goal": (22.5, 14.5)}, {}),
    (
        "maps/room.yaml",
        ["--start", "-1.7,-1.2", "--goal", "1.6,0.2", "--robot-radius", "0.15"],
        {"start": (-1.7, -1.2), "goal": (1.6, 0.2)},
        {"robot_radius": 0.15},
    ),
    ("maps/l-corridor.mesh", ["--start", "3.5,0.5", "--goal", "0.5,3.5", "--global"], {"start": (3.5, 0.5), "goal": (0.5, 3.5), "with_global": True}, {}),
    ("maps/l-room.geojson", ["--decomposition", "maklink"], {"decomposition": "maklink"}, {}),
]


@pytest.mark.parametrize("path,flags,kwargs,load", CASES, ids=[" ".join([c[0], *c[1]]) for c in CASES])
def test_same_record_as_the_cli(cli, path, flags, kwargs, load):
    expected = cli_record(cli, path, *flags)
    # Loaded by the same relative name as the command line's, so that names agree too.
    with chdir(ROOT):
        m = rcpso.Map.load(path, **load)
    got = json.loads(rcpso.plan(m, **kwargs).to_json())
    assert without_time(got) == without_time(expected)
    assert got["result"]["length"] == expected["result"]["length"]
