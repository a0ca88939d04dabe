"""Shared fixtures: the repository's maps, the reference numbers (read from
crates/reference, never copied), and the command line built by cargo."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
MAPS = ROOT / "maps"


def reference(name: str) -> float:
    """A number of crates/reference/src/lib.rs (`pub const NAME: f64 = ...;`, or usize)."""
    text = (ROOT / "crates/reference/src/lib.rs").read_text()
    m = re.search(rf"pub const {name}: (?:f64|usize) = ([0-9.e+_-]+);", text)
    assert m, f"no numeric constant {name} in crates/reference"
    return float(m.group(1).replace("_", ""))


def without_time(record: dict) -> dict:
    """A `rcpso plan --json` record without the optimizer's wall-clock time."""
    record = dict(record)
    record["result"] = {k: v for k, v in record["result"].items() if k != "elapsed_ms"}
    return record


def table_ii(name: str) -> float:
    """A length of Table II (`name: "ACS", length: 440.233`)."""
    text = (ROOT / "crates/reference/src/lib.rs").read_text()
    m = re.search(rf'name: "{name}",\s*length: ([0-9.]+)', text)
    assert m, f"no Table II row {name}"
    return float(m.group(1))


@pytest.fixture(scope="session")
def cli() -> str:
    """The `rcpso` binary: $RCPSO_CLI, else target/debug/rcpso (which `cargo test
    --workspace` builds), else built now with cargo."""
    given = os.environ.get("RCPSO_CLI")
    if given:
        return given
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    binary = target / "debug" / "rcpso"
    if not binary.exists():
        if shutil.which("cargo") is None:
            pytest.skip("no rcpso binary and no cargo to build one")
        subprocess.run(["cargo", "build", "-q", "-p", "rcpso-cli"], cwd=ROOT, check=True)
    return str(binary)
