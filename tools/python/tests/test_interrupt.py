"""A study stopped from Python (Ctrl-C, or a progress callback that raises) keeps the rows so
far as a prefix of the complete results.csv, raises KeyboardInterrupt, and resumes to the bytes
of an uninterrupted CLI run."""
import _thread
import json
import threading

import pytest

import spinfin
from conftest import cli


def slow_study(rows=400, sleep_ms=5.0):
    return {"name": "slow", "kind": "sleep", "base": {"sleep_ms": sleep_ms},
            "parameters": [{"path": "x", "range": {"from": 0, "to": rows - 1, "step": 1}}]}


@pytest.fixture
def cli_bytes(tmp_path):
    path = tmp_path / "slow.json"
    path.write_text(json.dumps(slow_study()))
    r = cli("study", path, "--out", tmp_path / "cli", "--quiet", "--threads", "2")
    assert r.returncode == 0, r.stderr
    return (tmp_path / "cli" / "results.csv").read_bytes()


def check_prefix_then_resume(out, expected):
    kept = (out / "results.csv").read_bytes()
    assert 0 < kept.count(b"\n") - 1 < 400, "rows kept, but not all of them"
    assert expected.startswith(kept) and kept.endswith(b"\n")
    s = spinfin.study(slow_study(), out=out, threads=2, resume=True, quiet=True)
    assert s.run["resumed"] > 0 and s.run["resumed"] + s.run["evaluated"] == 400
    assert (out / "results.csv").read_bytes() == expected


def test_ctrl_c_keeps_the_rows_and_resumes_to_the_cli_bytes(tmp_path, cli_bytes):
    timer = threading.Timer(0.3, _thread.interrupt_main)  # what Ctrl-C does: SIGINT's handler in the main thread
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        spinfin.study(slow_study(), out=tmp_path / "py", threads=2, quiet=True)
    timer.join()
    check_prefix_then_resume(tmp_path / "py", cli_bytes)


def test_a_raising_progress_callback_stops_the_study_the_same_way(tmp_path, cli_bytes):
    def stop_at_100(done, total, failed):
        if done >= 100:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        spinfin.study(slow_study(), out=tmp_path / "py", threads=2, progress=stop_at_100)
    check_prefix_then_resume(tmp_path / "py", cli_bytes)
