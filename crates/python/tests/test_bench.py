"""The benchmark script's smoke mode runs (so that it does not rot) and its peers agree
with rcpso's lengths on the paper map."""

import importlib.util
import re
import subprocess
import sys

import pytest

from conftest import ROOT

# Not imported here: pyswarms sets up logging into report.log on import.
MISSING = [p for p in ["pyswarms", "pyvisgraph", "extremitypathfinder"] if importlib.util.find_spec(p) is None]


@pytest.mark.skipif(bool(MISSING), reason=f"not installed: {MISSING}")
def test_smoke_run(tmp_path):
    out = subprocess.run(
        [sys.executable, str(ROOT / "crates/python/bench/compare.py"), "--smoke"],
        check=True, capture_output=True, text=True, timeout=300, cwd=tmp_path,
    ).stdout
    assert not (tmp_path / "report.log").exists()
    assert "pyswarms GlobalBestPSO" in out and "built-in cost" in out
    rows = [l for l in out.splitlines() if l.startswith("| paper (6 obstacles) |")]
    assert [r.split("|")[2].strip().split(" ")[0] for r in rows] == ["rcpso", "pyvisgraph", "extremitypathfinder"]
    # The peers' lengths equal rcpso's to 1e-9.
    for r in rows[1:]:
        assert float(r.split("|")[-2]) <= 1e-9, r
    # RCPSO reaches the corridor's exact optimum with every cost.
    assert len(re.findall(r"rcpso RCPSO.*\| 439\.0011 \|", out)) == 4
