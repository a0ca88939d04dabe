"""The benchmark script's smoke mode runs (so that it does not rot) and its peers agree
with rcpso's lengths on the paper map."""

import re
import subprocess
import sys

import pytest

from conftest import ROOT

for peer in ["pyswarms", "pyvisgraph", "extremitypathfinder"]:
    pytest.importorskip(peer)


def test_smoke_run():
    out = subprocess.run(
        [sys.executable, str(ROOT / "crates/python/bench/compare.py"), "--smoke"],
        check=True, capture_output=True, text=True, timeout=300,
    ).stdout
    assert "pyswarms GlobalBestPSO" in out and "built-in cost" in out
    rows = [l for l in out.splitlines() if l.startswith("| paper (6 obstacles) |")]
    assert [r.split("|")[2].strip().split(" ")[0] for r in rows] == ["rcpso", "pyvisgraph", "extremitypathfinder"]
    # The peers' lengths equal rcpso's to 1e-9.
    for r in rows[1:]:
        assert float(r.split("|")[-2]) <= 1e-9, r
    # RCPSO reaches the corridor's exact optimum with every cost.
    assert len(re.findall(r"rcpso RCPSO.*\| 439\.0011 \|", out)) == 4
