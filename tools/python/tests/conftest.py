"""Shared pieces of the spinfin Python tests: the CLI executable to compare against, the source
tree, and helpers that put the module's results and the CLI's JSON side by side."""
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

# The test-only study kinds (sleep, rosenbrock) for the CLI children and the module alike.
os.environ["SPINFIN_TEST_EVALUATORS"] = "1"

SOURCE = Path(os.environ.get("SPINFIN_SOURCE_DIR") or Path(__file__).resolve().parents[3])
EXE = os.environ.get("SPINFIN_EXE") or str(SOURCE / "build" / "spinfin")


def cli(*args, cwd=None):
    """Runs the spinfin executable; returns the CompletedProcess (text)."""
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def cli_json(*args):
    r = cli(*args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_error(*args):
    """The CLI's one-line error message (without "spinfin: error: ") and its exit code."""
    r = cli(*args)
    assert r.returncode != 0, r.stdout
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("spinfin: error: "), r.stderr
    return line[len("spinfin: error: "):], r.returncode


def plain(v):
    """A module result as the CLI's JSON reads: arrays as lists, NaN as null."""
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, np.ndarray):
        return [None if math.isnan(x) else float(x) for x in v.tolist()]
    if isinstance(v, list):
        return [plain(x) for x in v]
    return v


@pytest.fixture
def source():
    return SOURCE
